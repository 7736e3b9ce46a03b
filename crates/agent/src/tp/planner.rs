//! The traditional planner's reasoning call: diagnose the history, plan from now.
//!
//! The program is the world's (the AL translation of the physical domain: the same
//! causal laws, state constraints and executability conditions the agent's mind and the
//! world simulator use), `domain/tp.lp`, the goal as `goal(I)`, the planner's history
//! (`obs/3`, `attempt/2`), `now(n)`, `step(0..n+max_len)` and `last(n+max_len)`. Its
//! optimal answer set (fewest unobserved exogenous actions, then the shortest plan)
//! gives the diagnosis (exogenous actions before now), the beliefs at every step from
//! now on, and the plan (the agent actions from now on, one per step). The beliefs
//! after each planned action are the planner's expectations: the loop checks its
//! observations against them without another call.

use crate::domain::Knowledge;
use crate::error::Error;
use crate::terms::binary_at;
use crate::trace::StepStats;
use aspire_engine::{Control, Options, Symbol};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::time::Instant;

/// The rules of the traditional planner (`domain/tp.lp`).
pub const TP_LP: &str = include_str!("../../../../domain/tp.lp");

/// The planner's history: what it observed and attempted, printed.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct PlanHistory {
    /// `obs(F, B, I)`: fluent, value, step.
    pub obs: Vec<(String, bool, u32)>,
    /// `attempt(A, I)`: action, step.
    pub attempts: Vec<(String, u32)>,
}

impl PlanHistory {
    fn facts(&self) -> String {
        let mut t = String::new();
        for (f, v, i) in &self.obs {
            let _ = writeln!(t, "obs({f},{v},{i}).");
        }
        for (a, i) in &self.attempts {
            let _ = writeln!(t, "attempt({a},{i}).");
        }
        t
    }
}

/// The outcome of one call.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Planned {
    /// Whether the program had an answer set (a consistent diagnosis and a plan within
    /// the horizon).
    pub found: bool,
    /// The plan: agent actions in order.
    pub plan: Vec<String>,
    /// The believed state (its true physical fluents) now and after each planned
    /// action: `plan.len() + 1` states.
    pub states: Vec<BTreeSet<String>>,
    /// The unobserved exogenous actions assumed, `(action, step)`, sorted.
    pub diagnosis: Vec<(String, u32)>,
    /// Measurements of the call.
    pub stats: StepStats,
}

/// `goal(I) :- …` for the goal's literals (`-f` for a negated fluent).
pub fn goal_rule(goal: &[(String, bool)]) -> String {
    let body: Vec<String> = goal
        .iter()
        .map(|(f, v)| {
            let sign = if *v { "" } else { "-" };
            format!("{sign}holds({f},I)")
        })
        .collect();
    format!("goal(I) :- step(I), {}.\n", body.join(", "))
}

/// Diagnoses `history` and plans from step `now` with plans of at most `max_len`
/// actions, for the goal rule `goal`.
pub fn plan(
    knowledge: &Knowledge,
    history: &PlanHistory,
    goal: &str,
    now: u32,
    max_len: u32,
) -> Result<Planned, Error> {
    let last = now + max_len;
    // Branch-and-bound: the plan-length level's lower bound is what core-guided search
    // spends its time proving on a horizon much longer than the plan (a 12-action plan
    // within 17 steps: about 60% less solving time here).
    let mut options = Options::default();
    options.solve.opt_strategy = aspire_solve::OptStrategy::Bb;
    let mut ctl = Control::with_symbols(options, knowledge.world_symbols.clone());
    ctl.add_ast(&knowledge.world);
    ctl.add_text("domain/tp.lp", TP_LP);
    ctl.add_text("<goal>", goal);
    let facts = format!(
        "{}now({now}).\nstep(0..{last}).\nlast({last}).\n",
        history.facts()
    );
    ctl.add_text("<history>", &facts);
    let t0 = Instant::now();
    if let Err(error) = ctl.ground() {
        return Err(Error::Reasoning {
            step: now,
            error,
            diagnostics: Some(ctl.diagnostics().render(ctl.sources())),
        });
    }
    let ground = t0.elapsed();
    let t1 = Instant::now();
    let mut best: Option<Vec<Symbol>> = None;
    ctl.solve(&[], &mut |c, m| {
        best = Some(c.shown(m));
        true
    })
    .map_err(|error| Error::Reasoning {
        step: now,
        error,
        diagnostics: None,
    })?;
    let stats = StepStats {
        ground,
        solve: t1.elapsed(),
        atoms: ctl.program().atom_count,
        rules: ctl.program().rules.len(),
        ..StepStats::default()
    };
    let Some(model) = best else {
        return Ok(Planned {
            stats,
            ..Planned::default()
        });
    };
    Ok(read(&ctl, knowledge, &model, now, stats))
}

/// The plan, the believed states and the diagnosis of the optimal model.
fn read(ctl: &Control, k: &Knowledge, model: &[Symbol], now: u32, stats: StepStats) -> Planned {
    let t = ctl.symbols();
    let now = now as i32;
    let mut plan: BTreeMap<i32, String> = BTreeMap::new();
    let mut states: BTreeMap<i32, BTreeSet<String>> = BTreeMap::new();
    let mut diagnosis = Vec::new();
    for &s in model {
        if let Some((a, i)) = binary_at(t, s, "occurs") {
            let text = t.to_string(a);
            if i >= now && k.agent_actions.contains(&text) {
                plan.insert(i, text);
            } else if i < now && k.exogenous_actions.contains(&text) {
                diagnosis.push((text, i as u32));
            }
        } else if let Some((f, i)) = binary_at(t, s, "holds")
            && i >= now
        {
            let text = t.to_string(f);
            if k.fluents.contains(&text) {
                states.entry(i).or_default().insert(text);
            }
        }
    }
    diagnosis.sort();
    let n = plan.len() as i32;
    Planned {
        found: true,
        plan: plan.into_values().collect(),
        states: (now..=now + n)
            .map(|i| states.remove(&i).unwrap_or_default())
            .collect(),
        diagnosis,
        stats,
    }
}
