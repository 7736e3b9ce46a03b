//! The one-shot reasoner: at every step, the whole mind grounded and solved anew.
//!
//! The program of step `k` is the mind (the AL translation of domain + TI + goal, then
//! `domain/aia.lp`), the history, `step(0..k+max_len+1)`, `current_step(k)` and
//! `explaining(k)`, with `max_len` and `max_name` (the activities started so far plus
//! one) as constants. Rules whose atoms nothing reads are not grounded (the grounder's
//! `drop_unused`: rule 41's count, quadratic in the history, is such a report). It is
//! the reference the incremental reasoner is tested against, the reasoner of a mind
//! that does not split into parts, and the one that decides the first step of an
//! incremental session while the session grounds in the background.

use crate::domain::Knowledge;
use crate::error::Error;
use crate::history::History;
use crate::reasoner::{self, Decision, Reasoner, read};
use crate::terms::{fact, int};
use crate::trace::StepStats;
use aspire_engine::{Control, Options, Symbol};
use aspire_syntax::ast::{Program, Term, TermKind};
use std::time::Instant;

/// The one-shot reasoner (it keeps nothing from one step to the next).
#[derive(Copy, Clone, Debug, Default)]
pub struct OneShot;

impl Reasoner for OneShot {
    fn decide(
        &mut self,
        knowledge: &Knowledge,
        history: &mut History,
        k: u32,
        max_len: u32,
    ) -> Result<Decision, Error> {
        decide(knowledge, history, k, max_len)
    }
}

/// Reasons at step `k` over `history`, grounding the whole program.
pub fn decide(
    knowledge: &Knowledge,
    history: &mut History,
    k: u32,
    max_len: u32,
) -> Result<Decision, Error> {
    let max_name = history.activities.len() as u32 + 1;
    let horizon = k + max_len + 1;
    let options = Options {
        consts: vec![
            ("max_len".into(), max_len.to_string()),
            ("max_name".into(), max_name.to_string()),
        ],
        // One-shot: rules whose atoms nothing reads are not grounded (see
        // aspire_ground's `unused`).
        ground: aspire_engine::GroundConfig {
            drop_unused: true,
            ..aspire_engine::GroundConfig::default()
        },
        ..Options::default()
    };
    let mut ctl = Control::with_symbols(options, knowledge.mind_symbols.clone());
    // The history and the step's facts first, then the mind (the order in which the
    // grounder takes them in).
    let strings = ctl.symbols_mut().strings_mut();
    let mut facts = history.facts(strings);
    let interval = Term {
        span: Default::default(),
        kind: TermKind::Interval(Box::new(int(0)), Box::new(int(horizon as i32))),
    };
    facts.push(fact(strings.intern("step"), vec![interval]));
    facts.push(fact(strings.intern("current_step"), vec![int(k as i32)]));
    facts.push(fact(strings.intern("explaining"), vec![int(k as i32)]));
    ctl.add_program(Program { statements: facts });
    ctl.add_ast(&knowledge.mind);
    let t0 = Instant::now();
    if let Err(error) = ctl.ground() {
        return Err(Error::Reasoning {
            step: k,
            error,
            diagnostics: Some(ctl.diagnostics().render(ctl.sources())),
        });
    }
    let ground = t0.elapsed();
    let t1 = Instant::now();
    let held = reasoner::held_symbols(history, ctl.symbols_mut());
    let held = reasoner::held_atoms(&held, |s| ctl.atom_of(s));
    let (best, times) = reasoner::solve_keeping(held.as_deref(), k, |assumptions, on_model| {
        ctl.solve(assumptions, &mut |_, m| on_model(m))
    })?;
    // Facts have no atom numbers: the output table (everything is shown unless the
    // program says otherwise, and aia.lp shows what the agent reads) has them all.
    let best: Option<(Vec<Symbol>, Vec<i64>)> = best.map(|m| (ctl.shown(&m), m.costs));
    let solve = t1.elapsed();
    let stats = StepStats {
        ground,
        solve,
        atoms: ctl.program().atom_count,
        rules: ctl.program().rules.len(),
        ..StepStats::default()
    }
    .split(times, std::time::Duration::ZERO);
    Ok(read(&ctl, knowledge, best, stats, k, history.symbols_mut()))
}
