//! One reasoning step: interpret the observations and find the intended action.
//!
//! The seed's AIA loop has two reasoning tasks per step, interpreting observations
//! (diagnosis, rules 39-41) and finding an intended action (rules 42-68). As NOTES.md
//! allows, both run in ONE call per step: the program is the mind (domain + TI + goal +
//! AIA), the history, `current_step(k)`, `explaining(k)` and the steps `0..k+max_len+1`,
//! and its optimal answer set — lexicographically fewest unobserved exogenous actions,
//! then the soft defaults, then no futility, then the shortest plan — gives
//!
//! - the diagnosis: the `unobserved(A, I)` atoms,
//! - the beliefs: the physical fluents that `holds(F, k)`,
//! - the intended action: `intended_action(A, k)`,
//! - for `start(AN)`: the new activity's plan, `activity_component(AN, K, A)`.
//!
//! `max_name` is the number of activities started so far plus one, so the candidate of
//! rule 54 is always a fresh name.

use crate::domain::Knowledge;
use crate::history::History;
use crate::world::unary_at;
use aspire_engine::{Control, Options, Symbol, SymbolRef};
use std::fmt::Write as _;
use std::time::{Duration, Instant};

/// The outcome of one reasoning step.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Decision {
    /// The intended action; `None` when the program has no answer set.
    pub intended: Option<String>,
    /// The unobserved exogenous actions assumed, `(action, step)`, sorted.
    pub diagnosis: Vec<(String, u32)>,
    /// The physical fluents believed to hold at the current step, sorted.
    pub beliefs: Vec<String>,
    /// For `start(AN)`: the plan of the new activity.
    pub plan: Vec<String>,
    /// The optimal cost vector (highest priority first).
    pub costs: Vec<i64>,
    /// Measurements of the call.
    pub stats: StepStats,
}

/// Per-step measurements (`--stats`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StepStats {
    /// Time the call waited for the second thread (see `session::Config`): for work
    /// begun before it (the session's first grounding, taking in the time step
    /// grounded ahead), and for the time step it grounds while this call solves.
    pub wait: Duration,
    /// Time the second thread spent on work for this call (not part of the call's
    /// latency but for the wait: it ran while the robot acted and observed, or while
    /// this call solved).
    pub ahead: Duration,
    /// Grounding time.
    pub ground: Duration,
    /// Solving time.
    pub solve: Duration,
    /// Ground atoms.
    pub atoms: u32,
    /// Ground rules.
    pub rules: usize,
}

impl StepStats {
    /// The step's reasoning latency: waiting, grounding and solving.
    pub fn latency(&self) -> Duration {
        self.wait + self.ground + self.solve
    }
}

/// Reasons at step `k` over `history`.
pub fn decide(
    knowledge: &Knowledge,
    history: &History,
    k: u32,
    max_len: u32,
) -> Result<Decision, String> {
    let max_name = history.activities.len() as u32 + 1;
    let horizon = k + max_len + 1;
    let options = Options {
        consts: vec![
            ("max_len".into(), max_len.to_string()),
            ("max_name".into(), max_name.to_string()),
        ],
        // One-shot: rules whose atoms nothing reads are not grounded (rule 41's count,
        // quadratic in the history, is such a report; see aspire_ground's `unused`).
        ground: aspire_engine::GroundConfig {
            drop_unused: true,
            ..aspire_engine::GroundConfig::default()
        },
        ..Options::default()
    };
    let mut ctl = Control::with_symbols(options, knowledge.mind_symbols.clone());
    ctl.add_ast(&knowledge.mind);
    let mut facts = history.facts();
    let _ = writeln!(
        facts,
        "step(0..{horizon}).\ncurrent_step({k}).\nexplaining({k})."
    );
    ctl.add_text("<history>", &facts);
    let t0 = Instant::now();
    if let Err(e) = ctl.ground() {
        return Err(format!(
            "reasoning at step {k}: {e}\n{}",
            ctl.diagnostics().render(ctl.sources())
        ));
    }
    let ground = t0.elapsed();
    let t1 = Instant::now();
    let mut best: Option<(Vec<Symbol>, Vec<i64>)> = None;
    ctl.solve(&[], &mut |c, m| {
        // Facts have no atom numbers: the output table (everything is shown unless the
        // program says otherwise, and aia.lp shows what the agent reads) has them all.
        best = Some((c.shown(m), m.costs.clone()));
        true
    })
    .map_err(|e| format!("reasoning at step {k}: {e}"))?;
    let solve = t1.elapsed();
    let stats = StepStats {
        ground,
        solve,
        atoms: ctl.program().atom_count,
        rules: ctl.program().rules.len(),
        ..StepStats::default()
    };
    Ok(read(&ctl, knowledge, best, stats, k))
}

/// The decision in the optimal model `best` (its shown symbols and costs) of a
/// reasoning call at step `k`; `None` when the program has no answer set.
pub(crate) fn read(
    ctl: &Control,
    knowledge: &Knowledge,
    best: Option<(Vec<Symbol>, Vec<i64>)>,
    stats: StepStats,
    k: u32,
) -> Decision {
    let Some((model, costs)) = best else {
        return Decision {
            stats,
            ..Decision::default()
        };
    };
    let mut d = Decision {
        costs,
        stats,
        ..Decision::default()
    };
    let k = k as i32;
    for &s in &model {
        if let Some((a, i)) = unary_at(ctl, s, "intended_action") {
            if i == k {
                d.intended = Some(a);
            }
        } else if let Some((a, i)) = unary_at(ctl, s, "unobserved") {
            d.diagnosis.push((a, i as u32));
        } else if let Some((f, i)) = unary_at(ctl, s, "holds")
            && i == k
            && knowledge.fluents.contains(&f)
        {
            d.beliefs.push(f);
        }
    }
    d.diagnosis.sort();
    d.diagnosis.dedup();
    d.beliefs.sort();
    d.beliefs.dedup();
    if let Some(a) = &d.intended
        && let Some(name) = a.strip_prefix("start(").and_then(|r| r.strip_suffix(')'))
    {
        d.plan = plan_of(ctl, &model, name);
    }
    d
}

/// The components `activity_component(AN, K, A)` of activity `name`, by `K`.
fn plan_of(ctl: &Control, model: &[Symbol], name: &str) -> Vec<String> {
    let t = ctl.symbols();
    let mut comps: Vec<(i32, String)> = Vec::new();
    for &s in model {
        if let SymbolRef::Fun {
            name: n,
            args,
            negative: false,
        } = t.get(s)
            && args.len() == 3
            && t.str(n) == "activity_component"
            && t.to_string(args[0]) == name
            && let Some(k) = args[1].as_int()
        {
            comps.push((k, t.to_string(args[2])));
        }
    }
    comps.sort();
    comps.into_iter().map(|(_, a)| a).collect()
}
