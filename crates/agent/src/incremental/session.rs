//! One incremental session: the split mind in an engine [`Cumulative`] control, each
//! reasoning step grounding only what is new.
//!
//! At reasoning step k a [`Session`]
//!
//! 1. adds the history recorded since its last call as the facts of a fresh part,
//! 2. grounds that part, `step(t)` for every time step not grounded yet up to the
//!    horizon `k + max_len + 1`, `past(i)` for the past steps not grounded yet, and
//!    `now(k)` (the AIA rules for `current_step(k)`),
//! 3. releases `current_step` of its previous call (the engine drops those rules) and
//!    sets `current_step(k)` true, and closes the definitions of the past steps'
//!    occurrences and impossibilities ([`Session::close_past`]),
//! 4. solves for the optimal answer set and reads the decision as the one-shot
//!    reasoner does ([`crate::reasoner::read`]).
//!
//! The activity names are `1..=max_name`; the reasoner makes a new session when a run
//! needs more. Grounding and solving can be taken apart ([`Session::ground`], then the
//! solving half lent by the control, then [`Session::read`]), and a session can ground
//! what a step needs before that step is decided elsewhere ([`Session::start`]), or
//! ground the time step the next step adds ahead of it ([`Session::ground_ahead`]).

use super::split::Split;
use crate::domain::Knowledge;
use crate::error::Error;
use crate::history::{History, Mark};
use crate::reasoner::{self, Decision};
use crate::trace::StepStats;
use aspire_base::Span;
use aspire_engine::{Cumulative, ExternalValue, Model, Options, Part, Symbol, SymbolRef};
use aspire_syntax::ast::{Ident, Program, ProgramDecl, Statement, StatementKind};
use std::collections::{BTreeMap, BTreeSet};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// One incremental grounding and solving session.
#[derive(Debug)]
pub struct Session {
    pub(super) ctl: Cumulative,
    /// The split mind; its program is added with the first history, after it.
    split: Arc<Split>,
    max_len: u32,
    /// The activity names are `1..=max_name`.
    pub(super) max_name: u32,
    /// The first time step whose part is not grounded yet.
    next_step: u32,
    /// The first past step whose part is not grounded yet.
    next_past: u32,
    /// How much of the history is grounded.
    recorded: Mark,
    /// `current_step(k)` of the last call.
    guard: Option<Symbol>,
    /// Whether `base` is grounded.
    started: bool,
    calls: u32,
    /// The atoms of the session already sorted into `closable`.
    scanned: usize,
    /// The externals over time (`occurs/2`, `impossible/2`), by time, not closed yet.
    closable: BTreeMap<i32, Vec<Symbol>>,
    /// The time a second thread spent on work for the next call (its first grounding,
    /// a time step ahead), reported in that call's [`StepStats::ahead`].
    pub(super) ahead: Duration,
}

impl Session {
    /// A session over `split` with activity names `1..=max_name`.
    pub fn new(split: Arc<Split>, max_len: u32, max_name: u32) -> Session {
        let options = Options {
            consts: vec![
                ("max_len".into(), max_len.to_string()),
                ("max_name".into(), max_name.to_string()),
            ],
            ..Options::default()
        };
        let mut ctl = Cumulative::with_symbols(options, split.symbols.clone());
        ctl.add_text("<mind parts>", split.declarations);
        Session {
            ctl,
            split,
            max_len,
            max_name,
            next_step: 0,
            next_past: 0,
            recorded: Mark::default(),
            guard: None,
            started: false,
            calls: 0,
            scanned: 0,
            closable: BTreeMap::new(),
            ahead: Duration::ZERO,
        }
    }

    /// Closes the definitions of the externals over the steps before `k`: no later
    /// reasoning step gives them rules (the AIA rules define the agent's occurrences and
    /// the impossibilities from the current step on, the history of a past step is
    /// grounded once), so the engine's kept fact propagation can count them false when
    /// they have no rule, and keep what follows from step to step
    /// (`Cumulative::close_external`). Occurrences of exogenous actions stay open: each
    /// step's diagnosis (rule 39) may assume them at any past step.
    fn close_past(&mut self, exogenous_actions: &BTreeSet<String>, k: u32) {
        let ctl = self.ctl.control();
        let names = &ctl.program().atom_names;
        let t = ctl.symbols();
        for &(_, s) in &names[self.scanned..] {
            if let SymbolRef::Fun {
                name,
                args,
                negative: false,
            } = t.get(s)
                && match (t.str(name), args.len()) {
                    // Rule 39 may explain any past step by an exogenous action, anew at
                    // every step: those occurrences stay open.
                    ("occurs", 2) => !exogenous_actions.contains(&t.to_string(args[0])),
                    ("impossible", 2) => true,
                    _ => false,
                }
                && let Some(i) = args.last().and_then(|a| a.as_int())
            {
                self.closable.entry(i).or_default().push(s);
            }
        }
        self.scanned = names.len();
        let keep = self.closable.split_off(&(k as i32));
        for (_, atoms) in std::mem::replace(&mut self.closable, keep) {
            for a in atoms {
                self.ctl.close_external(a);
            }
        }
    }

    /// The part of the history recorded since the last call: `#program name.` and the
    /// facts, in the session's names.
    fn history_part(&mut self, history: &History, name: &str) -> Program {
        let strings = self.ctl.symbols_mut().strings_mut();
        let span = Span::default();
        let decl = Statement {
            span,
            kind: StatementKind::Program(ProgramDecl {
                span,
                name: Ident {
                    span,
                    name: strings.intern(name),
                },
                params: Vec::new(),
            }),
        };
        let mut statements = vec![decl];
        statements.extend(history.facts_since(self.recorded, strings));
        self.recorded = history.mark();
        Program { statements }
    }

    /// Adds to `parts` the time steps up to the horizon of step `k` that are not grounded
    /// yet (counting them grounded).
    fn step_parts(&mut self, k: u32, parts: &mut Vec<Part>) {
        let step = self.ctl.symbols_mut().strings_mut().intern("step");
        let horizon = k + self.max_len + 1;
        for t in self.next_step..=horizon {
            parts.push(Part {
                name: step,
                args: vec![Symbol::int(t as i32)],
            });
        }
        self.next_step = self.next_step.max(horizon + 1);
    }

    /// Grounds the time steps that reasoning at step `k` needs beyond the ones grounded
    /// (one, `step(k + max_len + 1)`, after a call at step k-1), ahead of that call's
    /// history and now part (`reasoner::Config::ground_ahead`).
    pub fn ground_ahead(&mut self, k: u32) -> Result<(), Error> {
        if !self.started {
            return Ok(());
        }
        let mut parts = Vec::new();
        self.step_parts(k, &mut parts);
        if parts.is_empty() {
            return Ok(());
        }
        self.ctl
            .ground_parts(&parts)
            .map_err(|error| Error::GroundAhead {
                step: k,
                error,
                diagnostics: self.diagnostics(),
            })
    }

    /// The control's diagnostics, rendered.
    fn diagnostics(&self) -> String {
        let ctl = self.ctl.control();
        ctl.diagnostics().render(ctl.sources())
    }

    /// The grounding half of [`Session::decide`]: grounds step `k` (the new history,
    /// time steps and past steps, the now part) and switches the guards, so that the
    /// next solve call reasons at step `k`. `exogenous_actions` are the domain's
    /// (their occurrences stay open, see [`Session::close_past`]).
    pub fn ground(
        &mut self,
        exogenous_actions: &BTreeSet<String>,
        history: &History,
        k: u32,
    ) -> Result<(), Error> {
        self.ground_for(exogenous_actions, history, k, true, k)
    }

    /// What a session made for step `k` grounds while that step is decided one-shot
    /// (`reasoner::Config::background_start`): everything [`Session::ground`] would but
    /// the now part (released at the next step before any solve call: its rules would
    /// only be pruned), and the time steps up to the horizon of step `reach` (`k + 1`
    /// when the session grounds ahead).
    pub fn start(
        &mut self,
        exogenous_actions: &BTreeSet<String>,
        history: &History,
        k: u32,
        reach: u32,
    ) -> Result<(), Error> {
        self.ground_for(exogenous_actions, history, k, false, reach)
    }

    /// Grounds the history, the time steps up to the horizon of step `reach`, the past
    /// steps before `k`, and with `now` the now part of `k`, whose guard it sets.
    fn ground_for(
        &mut self,
        exogenous_actions: &BTreeSet<String>,
        history: &History,
        k: u32,
        now: bool,
        reach: u32,
    ) -> Result<(), Error> {
        self.calls += 1;
        let part_name = format!("aspire_history_{}", self.calls);
        let facts = self.history_part(history, &part_name);
        self.ctl.add_program(facts);
        let symbols = self.ctl.symbols_mut();
        let mut parts = Vec::new();
        if !self.started {
            parts.push(Part::base(symbols));
            self.started = true;
            // The grounder takes the mind in after the first history, as it took a
            // text of the history in before the programs given as trees.
            let split = Arc::clone(&self.split);
            self.ctl.add_ast(&split.program);
        }
        let symbols = self.ctl.symbols_mut();
        parts.push(Part {
            name: symbols.strings_mut().intern(&part_name),
            args: Vec::new(),
        });
        self.step_parts(reach, &mut parts);
        let symbols = self.ctl.symbols_mut();
        let past = symbols.strings_mut().intern("past");
        for i in self.next_past..k {
            parts.push(Part {
                name: past,
                args: vec![Symbol::int(i as i32)],
            });
        }
        self.next_past = self.next_past.max(k);
        if now {
            parts.push(Part {
                name: symbols.strings_mut().intern("now"),
                args: vec![Symbol::int(k as i32)],
            });
        }
        if let Err(error) = self.ctl.ground_parts(&parts) {
            return Err(Error::Reasoning {
                step: k,
                error,
                diagnostics: Some(self.diagnostics()),
            });
        }
        self.close_past(exogenous_actions, k);
        if !now {
            return Ok(());
        }
        let guard =
            self.ctl
                .symbols_mut()
                .function_str("current_step", &[Symbol::int(k as i32)], false);
        let err = |error| Error::Reasoning {
            step: k,
            error,
            diagnostics: None,
        };
        if let Some(old) = self.guard.take()
            && old != guard
        {
            self.ctl.release_external(old).map_err(err)?;
        }
        if !self
            .ctl
            .assign_external(guard, ExternalValue::True)
            .map_err(err)?
        {
            return Err(Error::NoGuard { step: k });
        }
        self.guard = Some(guard);
        Ok(())
    }

    /// Reasons at step `k` over `history` (which extends the history of earlier calls).
    pub fn decide(
        &mut self,
        knowledge: &Knowledge,
        history: &mut History,
        k: u32,
    ) -> Result<Decision, Error> {
        let t0 = Instant::now();
        self.ground(&knowledge.exogenous_actions, history, k)?;
        let ground = t0.elapsed();
        let t1 = Instant::now();
        let held = self.held(history);
        let ctl = &mut self.ctl;
        let (best, times) =
            reasoner::solve_keeping(held.as_deref(), k, |assumptions, on_model| {
                ctl.solve(assumptions, &mut |_, m| on_model(m))
            })?;
        let stats = StepStats {
            ahead: std::mem::take(&mut self.ahead),
            ground,
            solve: t1.elapsed(),
            ..StepStats::default()
        }
        .split(times, Duration::ZERO);
        Ok(self.read(knowledge, best, stats, k, history))
    }

    /// The atoms of the explanation `history` holds in the session's program, once the
    /// step is grounded (see [`reasoner::solve_keeping`]).
    pub fn held(&mut self, history: &History) -> Option<Vec<aspire_engine::Atom>> {
        let held = reasoner::held_symbols(history, self.ctl.symbols_mut());
        let ctl = self.ctl.control();
        reasoner::held_atoms(&held, |s| ctl.atom_of(s))
    }

    /// The decision of step `k` read from the best model of its solve call, with the
    /// session's sizes in `stats`, its terms in the history's table.
    pub fn read(
        &self,
        knowledge: &Knowledge,
        best: Option<Model>,
        mut stats: StepStats,
        k: u32,
        history: &mut History,
    ) -> Decision {
        let ctl = self.ctl.control();
        stats.atoms = ctl.program().atom_count;
        stats.rules = self.ctl.live_rules();
        let best = best.map(|m| (ctl.shown(&m), m.costs));
        reasoner::read(ctl, knowledge, best, stats, k, history.symbols_mut())
    }
}
