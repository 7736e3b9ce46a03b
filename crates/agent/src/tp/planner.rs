//! The traditional planner's reasoning calls: diagnose the history, then plan from what
//! it believes.
//!
//! Both are the world's program (the AL translation of the physical domain: the same
//! causal laws, state constraints and executability conditions the agent's mind and
//! the world simulator use) with `domain/tp.lp`:
//!
//! - [`diagnose`]: the history (`obs/3`, `attempt/2`), `now(n)`, `step(0..n)`; the
//!   optimal answer set (fewest unobserved exogenous actions, then the defaults at `n`)
//!   gives the diagnosis and the believed state at `n`: the fluents it believes true,
//!   those it believes false, and no others (what neither the observations nor the
//!   defaults place stays unknown);
//! - [`plan`]: the believed state as `obs(F, B, 0)` (nothing for an unknown fluent),
//!   `goal(I)`, `step(0..h)`,
//!   `last(h)` for growing horizons `h` (3, 6, 9, …, `max_len`), until one has an
//!   answer set: its plan is a shortest one (a shorter plan would have fitted an
//!   earlier horizon, and within a horizon the CR-rule keeps the plan shortest), its
//!   states the planner's expectations after each action, which the loop checks its
//!   observations against without another call.
//!
//! Two calls rather than one: in one call the tie between equally small diagnoses would
//! go to the one with the shortest plan (the book the robot misses has gone to the
//! library, so there is nothing left to do), and proving the lower bound on the plan
//! length on the longest horizon costs more than the growing horizons together (most
//! plans are much shorter than `max_len`). The authors' planner, too, diagnoses first
//! and lengthens its horizon.

use crate::domain::Knowledge;
use crate::error::Error;
use crate::terms::binary_at;
use crate::trace::StepStats;
use aspire_engine::{Control, Options, Symbol, SymbolRef, SymbolTable};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::time::Instant;

/// The rules of the traditional planner (`domain/tp.lp`).
pub const TP_LP: &str = include_str!("../../../../domain/tp.lp");

/// How much a planning horizon grows from one call to the next.
const HORIZON_STEP: u32 = 3;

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

/// The outcome of a diagnosis.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Diagnosed {
    /// Whether the history has an explanation.
    pub found: bool,
    /// The physical fluents it believes true now.
    pub beliefs: BTreeSet<String>,
    /// The physical fluents it believes false now (the others are unknown).
    pub disbeliefs: BTreeSet<String>,
    /// The unobserved exogenous actions assumed, `(action, step)`, sorted.
    pub diagnosis: Vec<(String, u32)>,
    /// Measurements of the call.
    pub stats: StepStats,
}

/// The outcome of planning.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Planned {
    /// Whether a plan of at most `max_len` actions was found.
    pub found: bool,
    /// The plan: agent actions in order.
    pub plan: Vec<String>,
    /// The expected state after each planned action: `plan.len()` states.
    pub states: Vec<BTreeSet<String>>,
    /// Measurements of the calls together (their number in `calls`).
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

/// One call: the world's program, `domain/tp.lp` and `facts`, solved for the optimal
/// answer set (none when it has no answer set).
fn call(
    knowledge: &Knowledge,
    facts: &str,
    step: u32,
) -> Result<(Control, Option<Vec<Symbol>>, StepStats), Error> {
    // Branch-and-bound: core-guided search spends its time proving the plan-length
    // level's lower bound, which the growing horizons already give.
    let mut options = Options::default();
    options.solve.opt_strategy = aspire_engine::OptStrategy::Bb;
    let mut ctl = Control::with_symbols(options, knowledge.world_symbols.clone());
    ctl.add_ast(&knowledge.world);
    ctl.add_text("domain/tp.lp", TP_LP);
    ctl.add_text("<planner>", facts);
    let t0 = Instant::now();
    if let Err(error) = ctl.ground() {
        return Err(Error::Reasoning {
            step,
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
        step,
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
    Ok((ctl, best, stats))
}

/// Explains `history` up to step `now` and says what the planner believes then.
pub fn diagnose(
    knowledge: &Knowledge,
    history: &PlanHistory,
    now: u32,
) -> Result<Diagnosed, Error> {
    let facts = format!("{}now({now}).\nstep(0..{now}).\n", history.facts());
    let (ctl, model, stats) = call(knowledge, &facts, now)?;
    let Some(model) = model else {
        return Ok(Diagnosed {
            stats,
            ..Diagnosed::default()
        });
    };
    let t = ctl.symbols();
    let mut d = Diagnosed {
        found: true,
        stats,
        ..Diagnosed::default()
    };
    for &s in &model {
        if let Some((a, i)) = binary_at(t, s, "occurs") {
            let text = t.to_string(a);
            if knowledge.exogenous_actions.contains(&text) {
                d.diagnosis.push((text, i as u32));
            }
        } else if let Some((f, i, positive)) = holds_at(t, s)
            && i == now as i32
        {
            let text = t.to_string(f);
            if knowledge.fluents.contains(&text) {
                if positive {
                    d.beliefs.insert(text);
                } else {
                    d.disbeliefs.insert(text);
                }
            }
        }
    }
    d.diagnosis.sort();
    Ok(d)
}

/// `holds(F, I)` or `-holds(F, I)` in a model: the fluent, the step, and whether it is
/// the positive atom.
fn holds_at(t: &SymbolTable, s: Symbol) -> Option<(Symbol, i32, bool)> {
    match t.get(s) {
        SymbolRef::Fun {
            name,
            args: &[f, i],
            negative,
        } if t.str(name) == "holds" => Some((f, i.as_int()?, !negative)),
        _ => None,
    }
}

/// A shortest plan of at most `max_len` actions from the believed state of `beliefs`
/// (a [`diagnose`]'s: the fluents believed true, those believed false, the others
/// unknown) to the goal of `goal` (a [`goal_rule`]); `now` names the step in errors.
pub fn plan(
    knowledge: &Knowledge,
    beliefs: &Diagnosed,
    goal: &str,
    max_len: u32,
    now: u32,
) -> Result<Planned, Error> {
    let mut state = String::new();
    for f in &beliefs.beliefs {
        let _ = writeln!(state, "obs({f},true,0).");
    }
    for f in &beliefs.disbeliefs {
        let _ = writeln!(state, "obs({f},false,0).");
    }
    let mut total = StepStats {
        calls: 0,
        ..StepStats::default()
    };
    let mut h = 0;
    while h < max_len {
        h = (h + HORIZON_STEP).min(max_len);
        let facts = format!("{state}{goal}now(0).\nstep(0..{h}).\nlast({h}).\n");
        let (ctl, model, stats) = call(knowledge, &facts, now)?;
        total.ground += stats.ground;
        total.solve += stats.solve;
        total.atoms = stats.atoms;
        total.rules = stats.rules;
        total.calls += 1;
        if let Some(model) = model {
            return Ok(read(&ctl, knowledge, &model, total));
        }
    }
    Ok(Planned {
        stats: total,
        ..Planned::default()
    })
}

/// The plan and the expected states of the optimal model of a planning call.
fn read(ctl: &Control, k: &Knowledge, model: &[Symbol], stats: StepStats) -> Planned {
    let t = ctl.symbols();
    let mut plan: BTreeMap<i32, String> = BTreeMap::new();
    let mut states: BTreeMap<i32, BTreeSet<String>> = BTreeMap::new();
    for &s in model {
        if let Some((a, i)) = binary_at(t, s, "occurs") {
            let text = t.to_string(a);
            if k.agent_actions.contains(&text) {
                plan.insert(i, text);
            }
        } else if let Some((f, i)) = binary_at(t, s, "holds") {
            let text = t.to_string(f);
            if k.fluents.contains(&text) {
                states.entry(i).or_default().insert(text);
            }
        }
    }
    let n = plan.len() as i32;
    Planned {
        found: true,
        plan: plan.into_values().collect(),
        states: (1..=n)
            .map(|i| states.remove(&i).unwrap_or_default())
            .collect(),
        stats,
    }
}
