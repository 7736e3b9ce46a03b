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
//!
//! Several explanations can be equally good: a door locked at step 1 or at step 2
//! explains a failed move at step 3 alike. The solver's choice between them could flip
//! from one step to the next with no new observation, and with it the trace and, in
//! principle, the agent's beliefs. So the agent keeps the explanation it holds
//! ([`History::explanation`], the last step's diagnosis) while it stays optimal: when
//! the best model does not contain it, a second solve call under the assumptions
//! `unobserved(A, I)` of the held explanation looks for a model that keeps (and perhaps
//! extends) it; if that model's cost vector is the optimum's, it is the step's decision
//! ([`solve_keeping`]). New observations that the held explanation no longer fits, or
//! fits only at a higher cost, replace it.
//!
//! Two reasoners make that call ([`Reasoner`]): the one-shot reasoner
//! ([`crate::one_shot`]) grounds the whole program at every step; the incremental one
//! ([`crate::incremental`], the default) grounds only what is new in one session per
//! run. The control loop picks one for a [`Config`]; both read the decision from the
//! best model the same way ([`read`]).

use crate::domain::Knowledge;
use crate::error::Error;
use crate::history::History;
use crate::terms::{binary_at, import};
use crate::trace::{SolveTimes, StepStats};
use aspire_engine::{Atom, AtomLit, Control, Model, SolveSummary, Symbol, SymbolRef, SymbolTable};

/// A reasoner: one decision per reasoning step.
pub trait Reasoner {
    /// Reasons at step `k` over `history` (which extends the history of earlier calls),
    /// with plans of at most `max_len` actions; the decision's terms are interned in
    /// the history's symbol table.
    fn decide(
        &mut self,
        knowledge: &Knowledge,
        history: &mut History,
        k: u32,
        max_len: u32,
    ) -> Result<Decision, Error>;
}

/// Options of the reasoner.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Config {
    /// Reason incrementally (one session per run) instead of grounding the whole
    /// program at every step. [default true: each step grounds only its history, the
    /// time step its horizon adds and its AIA rules, and the solver's program after
    /// fact propagation is smaller than the one-shot program; see docs/PERFORMANCE.md,
    /// "Agent step"]
    pub incremental: bool,
    /// Activity names a session has beyond the ones needed when it is made (each one
    /// makes every step's program bigger; a session without spare names is made anew
    /// when an activity starts, and its first step grounds everything). [default 2:
    /// the six scenarios start at most two activities] [range 0..]
    pub spare_names: u32,
    /// In incremental mode, decide the first step of a session one-shot while a second
    /// thread grounds in the new session what the next step needs
    /// (`incremental::Session::start`); the session takes over at the next step.
    /// [default true: a session's first step grounds everything it will extend, and
    /// its externals make that about three times the one-shot program of the step]
    pub background_start: bool,
    /// In incremental mode, ground the next step's new time step (`step(t)` for the
    /// horizon of step k+1) in a second thread while step k solves (its solving half
    /// lent, `aspire_engine::Cumulative::lend_solver`); the call waits for the thread
    /// after its search if the grounding is not done ([`StepStats::wait`]), and the
    /// thread takes the step into the session's program while the robot acts (the next
    /// call waits for that too). The time step's rules read the history only at their
    /// own times, past every recorded step, and no atom of the now part that is not
    /// external (the split's invariants, `incremental::split`), so grounded before the
    /// next step's history and now part they have the same instances; the atoms are
    /// numbered in another order (which changes the search), and a few atoms without
    /// rules (false) differ. [default true: grounded while the step solves, the time
    /// step costs the next step nothing but a wait that is rarely more than a few
    /// microseconds]
    pub ground_ahead: bool,
    /// Who acts, overriding the scenario's `controller`. [default: the scenario's]
    pub controller: Option<crate::scenario::Controller>,
}

impl Default for Config {
    fn default() -> Config {
        Config {
            incremental: true,
            spare_names: 2,
            background_start: true,
            ground_ahead: true,
            controller: None,
        }
    }
}

impl Config {
    /// The one-shot reasoner: the whole program grounded and solved at every step.
    pub fn one_shot() -> Config {
        Config {
            incremental: false,
            ..Config::default()
        }
    }
}

/// The outcome of one reasoning step; its terms are symbols of the history's table.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Decision {
    /// The intended action; `None` when the program has no answer set.
    pub intended: Option<Symbol>,
    /// The unobserved exogenous actions assumed, `(action, step)`, sorted by the
    /// printed action, then by step.
    pub diagnosis: Vec<(Symbol, u32)>,
    /// The physical fluents believed to hold at the current step, sorted as printed.
    pub beliefs: Vec<Symbol>,
    /// For `start(AN)`: the plan of the new activity.
    pub plan: Vec<Symbol>,
    /// The optimal cost vector (highest priority first).
    pub costs: Vec<i64>,
    /// Measurements of the call.
    pub stats: StepStats,
}

/// The decision in the optimal model `best` (its shown symbols and costs, of `ctl`'s
/// table) of a reasoning call at step `k`, its terms imported into `into`; a decision
/// without an intended action when the program has no answer set.
pub fn read(
    ctl: &Control,
    knowledge: &Knowledge,
    best: Option<(Vec<Symbol>, Vec<i64>)>,
    stats: StepStats,
    k: u32,
    into: &mut SymbolTable,
) -> Decision {
    let Some((model, costs)) = best else {
        return Decision {
            stats,
            ..Decision::default()
        };
    };
    let t = ctl.symbols();
    let k = k as i32;
    let mut intended = None;
    // Printed, to sort as the trace prints them.
    let mut diagnosis: Vec<(String, u32, Symbol)> = Vec::new();
    let mut beliefs: Vec<(String, Symbol)> = Vec::new();
    for &s in &model {
        if let Some((a, i)) = binary_at(t, s, "intended_action") {
            if i == k {
                intended = Some(a);
            }
        } else if let Some((a, i)) = binary_at(t, s, "unobserved") {
            diagnosis.push((t.to_string(a), i as u32, a));
        } else if let Some((f, i)) = binary_at(t, s, "holds")
            && i == k
        {
            let text = t.to_string(f);
            if knowledge.fluents.contains(&text) {
                beliefs.push((text, f));
            }
        }
    }
    diagnosis.sort_by(|x, y| (&x.0, x.1).cmp(&(&y.0, y.1)));
    diagnosis.dedup_by(|x, y| (&x.0, x.1) == (&y.0, y.1));
    beliefs.sort_by(|x, y| x.0.cmp(&y.0));
    beliefs.dedup_by(|x, y| x.0 == y.0);
    let plan = match intended.map(|a| t.get(a)) {
        Some(SymbolRef::Fun {
            name,
            args: &[activity],
            negative: false,
        }) if t.str(name) == "start" => plan_of(t, &model, activity),
        _ => Vec::new(),
    };
    Decision {
        intended: intended.map(|a| import(t, a, into)),
        diagnosis: diagnosis
            .into_iter()
            .map(|(_, i, a)| (import(t, a, into), i))
            .collect(),
        beliefs: beliefs
            .into_iter()
            .map(|(_, f)| import(t, f, into))
            .collect(),
        plan: plan.into_iter().map(|a| import(t, a, into)).collect(),
        costs,
        stats,
    }
}

/// The symbols `unobserved(A, I)` of the explanation `history` holds, in `symbols` (a
/// control's table).
pub fn held_symbols(history: &History, symbols: &mut SymbolTable) -> Vec<Symbol> {
    history
        .explanation
        .iter()
        .map(|&(a, i)| {
            let a = import(history.symbols(), a, symbols);
            symbols.function_str("unobserved", &[a, Symbol::int(i as i32)], false)
        })
        .collect()
}

/// The atoms of `held` (from [`held_symbols`]) in a control's program, by `atom_of`:
/// `None` when one of them has no atom (the explanation cannot hold any more).
pub fn held_atoms(held: &[Symbol], atom_of: impl Fn(Symbol) -> Option<Atom>) -> Option<Vec<Atom>> {
    held.iter().map(|&s| atom_of(s)).collect()
}

/// The best model of a reasoning call at step `k`, by `solve` (one solve call under the
/// given assumptions, each model reported), keeping the `held` explanation when an
/// optimal model does (see the module docs); and where the time went.
pub fn solve_keeping(
    held: Option<&[Atom]>,
    k: u32,
    mut solve: impl FnMut(
        &[AtomLit],
        &mut dyn FnMut(&Model) -> bool,
    ) -> Result<SolveSummary, aspire_engine::Error>,
) -> Result<(Option<Model>, SolveTimes), Error> {
    let (best, mut times) = best_model(|on_model| solve(&[], on_model), k)?;
    let (Some(found), Some(held)) = (&best, held) else {
        return Ok((best, times));
    };
    if held.iter().all(|&a| found.contains(a)) {
        return Ok((best, times));
    }
    let assumptions: Vec<AtomLit> = held.iter().map(|a| a.pos()).collect();
    let (kept, again) = best_model(|on_model| solve(&assumptions, on_model), k)?;
    times.optimise += again.search + again.optimise;
    Ok((
        match kept {
            Some(m) if m.costs == found.costs => Some(m),
            _ => best,
        },
        times,
    ))
}

/// The last (best) model a solve call reports, through `solve`, and where the time
/// went (before the last model, after it).
pub fn best_model(
    solve: impl FnOnce(&mut dyn FnMut(&Model) -> bool) -> Result<SolveSummary, aspire_engine::Error>,
    k: u32,
) -> Result<(Option<Model>, SolveTimes), Error> {
    let mut best = None;
    let started = std::time::Instant::now();
    let mut last = std::time::Duration::ZERO;
    solve(&mut |m| {
        best = Some(m.clone());
        last = started.elapsed();
        true
    })
    .map_err(|error| Error::Reasoning {
        step: k,
        error,
        diagnostics: None,
    })?;
    let total = started.elapsed();
    let search = if best.is_some() { last } else { total };
    Ok((
        best,
        SolveTimes {
            search,
            optimise: total - search,
        },
    ))
}

/// The components `activity_component(AN, K, A)` of activity `name`, by `K` (then as
/// printed).
fn plan_of(t: &SymbolTable, model: &[Symbol], name: Symbol) -> Vec<Symbol> {
    let mut comps: Vec<(i32, String, Symbol)> = Vec::new();
    for &s in model {
        if let SymbolRef::Fun {
            name: n,
            args: &[activity, k, a],
            negative: false,
        } = t.get(s)
            && t.str(n) == "activity_component"
            && activity == name
            && let Some(k) = k.as_int()
        {
            comps.push((k, t.to_string(a), a));
        }
    }
    comps.sort_by(|x, y| (x.0, &x.1).cmp(&(y.0, &y.1)));
    comps.into_iter().map(|(_, _, a)| a).collect()
}
