//! The solver: its state and its public interface.
//!
//! One [`Solver`] owns every part (assignment, clause arena, watches, weight
//! constraints, heuristic, propagators); each technique lives in its own module as an
//! `impl Solver` block (CaDiCaL's `Internal` with one file per technique), and
//! `search.rs` holds the top loop.
//!
//! Incremental use: variables, clauses, weight constraints and propagators can be added
//! between calls of [`Solver::solve`]; clauses can be added at any time (also while a
//! model is on the trail, for instance to block it, and from propagators). A solve call
//! under assumptions reports the failed assumptions when it is unsatisfiable.

use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

use crate::assign::{Assignment, Reason};
use crate::clause::{ClauseArena, ClauseRef};
use crate::config::Config;
use crate::domain::Domain;
use crate::heuristic::Heuristic;
use crate::lit::{Lit, Value, Var};
use crate::propagator::{Context, PropId, Propagator};
use crate::restart::RestartState;
use crate::rng::Rng;
use crate::stats::Stats;
use crate::watch::{BinWatches, Watch, Watches};
use crate::weight::WeightStore;

/// The outcome of a solve call.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum SolveResult {
    /// A model was found; it is on the trail (read it with [`Solver::value`]).
    Sat,
    /// No (further) model: the problem is unsatisfiable under the assumptions, or the
    /// enumeration is exhausted.
    Unsat,
    /// A limit or an interrupt stopped the search.
    Unknown,
}

/// How a weight constraint is tied to its reification literal.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Reification {
    /// `lit ↔ constraint`.
    Equivalent(Lit),
    /// `lit → constraint`.
    Implies(Lit),
    /// `constraint → lit`.
    ImpliedBy(Lit),
    /// The constraint must hold.
    None,
}

/// A violated constraint found by propagation.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Conflict {
    Binary(Lit, Lit),
    Long(ClauseRef),
    Weight(u32),
    /// A propagator's failed `assign`: the literal is false; explain it.
    Prop(Lit, u16, u32),
    /// The literals in `Solver::conflict_lits`.
    Lits,
}

pub(crate) struct PropSlot {
    pub(crate) p: Box<dyn Propagator>,
    pub(crate) scheduled: bool,
    pub(crate) priority: u32,
}

/// A CDCL solver over clauses, weight constraints and propagators.
pub struct Solver {
    pub(crate) config: Config,
    pub(crate) stats: Stats,
    pub(crate) assign: Assignment,
    /// Next trail index for unit propagation.
    pub(crate) qhead: usize,
    pub(crate) arena: ClauseArena,
    /// Learnt long clauses (garbage ones are dropped by `reduce`).
    pub(crate) learnts: Vec<ClauseRef>,
    /// Number of problem (irredundant) long clauses.
    pub(crate) num_long: usize,
    /// Number of binary clauses.
    pub(crate) num_binary: usize,
    pub(crate) watches: Watches,
    pub(crate) bins: BinWatches,
    pub(crate) weights: WeightStore,
    pub(crate) heur: Heuristic,
    /// The domain heuristic's modifications, once there are any (`domain.rs`).
    pub(crate) domain: Option<Box<Domain>>,
    pub(crate) rng: Rng,
    pub(crate) props: Vec<PropSlot>,
    /// Propagator ids in priority order.
    pub(crate) prop_order: Vec<u16>,
    /// Per literal: `(propagator, datum)` watches.
    pub(crate) prop_watches: Vec<Vec<(u16, u32)>>,
    pub(crate) props_reschedule: Vec<u16>,
    /// A conflict found outside unit propagation, handled before propagating further.
    pub(crate) pending_conflict: Option<Conflict>,
    pub(crate) conflict_lits: Vec<Lit>,
    pub(crate) conflict_buf: Vec<Lit>,
    /// Units learnt or added above the root, asserted at level 0 once back there.
    pub(crate) pending_units: Vec<Lit>,
    /// The formula is unsatisfiable (a conflict at level 0).
    pub(crate) unsat: bool,
    pub(crate) assumptions: Vec<Lit>,
    pub(crate) failed: Vec<Lit>,
    /// Root trail length at the last simplification.
    pub(crate) simplified_trail: usize,
    /// The propagation count from which root simplification passes again
    /// (`simplify.rs`).
    pub(crate) simplify_at_propagations: u64,
    /// Enumeration floor: levels up to here are never undone by backjumps or restarts.
    pub(crate) bt_level: u32,
    pub(crate) restart: RestartState,
    pub(crate) next_reduce: u64,
    pub(crate) reduce_count: u64,
    // Scratch space of conflict analysis.
    pub(crate) seen: Vec<u8>,
    pub(crate) learnt: Vec<Lit>,
    pub(crate) to_clear: Vec<Var>,
    pub(crate) reason_buf: Vec<Lit>,
    pub(crate) min_stack: Vec<Lit>,
    pub(crate) min_buf: Vec<Lit>,
    pub(crate) level_stamp: Vec<u64>,
    pub(crate) stamp: u64,
    // Limits.
    pub(crate) interrupt: Arc<AtomicBool>,
    pub(crate) conflict_limit: Option<u64>,
    pub(crate) deadline: Option<Instant>,
    pub(crate) time_limit: Option<Duration>,
    pub(crate) conflicts_at_start: u64,
    /// Memory of an earlier solver for the per-literal lists of new variables.
    pub(crate) spare: Spare,
    /// Where learnt clauses are shared with other solvers (`exchange.rs`), if anywhere.
    pub(crate) exchange: Option<Box<dyn crate::exchange::ClauseExchange>>,
    /// The literals of the clauses being imported.
    pub(crate) import_buf: Vec<Lit>,
}

/// The memory of a solver worth keeping for the next one ([`Solver::into_spare`],
/// [`Solver::with_spare`]): its per-literal lists, emptied, and its clause arena's
/// words, cleared. A caller that builds a solver for a slightly larger program at
/// every step thus grows each list once, not once per build; nothing of the old
/// solver's content survives.
#[derive(Debug, Default)]
pub struct Spare {
    watches: Vec<Vec<crate::watch::Watch>>,
    bins: Vec<Vec<Lit>>,
    prop_watches: Vec<Vec<(u16, u32)>>,
    words: Vec<Lit>,
}

/// Appends lists to `lists` until it has `n`, empty ones of `spare` first.
fn refill<T>(lists: &mut Vec<Vec<T>>, spare: &mut Vec<Vec<T>>, n: usize) {
    while lists.len() < n {
        lists.push(spare.pop().unwrap_or_default());
    }
}

/// Empties every list of `lists` into `spare` (their memory stays).
fn salvage<T>(lists: Vec<Vec<T>>, spare: &mut Vec<Vec<T>>) {
    spare.reserve(lists.len());
    for mut l in lists {
        if l.capacity() > 0 {
            l.clear();
            spare.push(l);
        }
    }
}

impl std::fmt::Debug for Solver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Solver")
            .field("vars", &self.num_vars())
            .field("level", &self.assign.decision_level())
            .field("stats", &self.stats)
            .finish_non_exhaustive()
    }
}

impl Default for Solver {
    fn default() -> Self {
        Solver::new(Config::default())
    }
}

impl Solver {
    /// An empty solver.
    pub fn new(config: Config) -> Solver {
        let rng = Rng::new(config.seed);
        let mut heur = Heuristic::new();
        heur.use_occ = config.occurrence_sign;
        let next_reduce = config.reduce_first;
        Solver {
            restart: RestartState::new(&config),
            config,
            stats: Stats::default(),
            assign: Assignment::default(),
            qhead: 0,
            arena: ClauseArena::default(),
            learnts: Vec::new(),
            num_long: 0,
            num_binary: 0,
            watches: Vec::new(),
            bins: Vec::new(),
            weights: WeightStore::default(),
            heur,
            domain: None,
            rng,
            props: Vec::new(),
            prop_order: Vec::new(),
            prop_watches: Vec::new(),
            props_reschedule: Vec::new(),
            pending_conflict: None,
            conflict_lits: Vec::new(),
            conflict_buf: Vec::new(),
            pending_units: Vec::new(),
            unsat: false,
            assumptions: Vec::new(),
            failed: Vec::new(),
            simplified_trail: 0,
            simplify_at_propagations: 0,
            bt_level: 0,
            next_reduce,
            reduce_count: 0,
            seen: Vec::new(),
            learnt: Vec::new(),
            to_clear: Vec::new(),
            reason_buf: Vec::new(),
            min_stack: Vec::new(),
            min_buf: Vec::new(),
            level_stamp: vec![0],
            stamp: 0,
            interrupt: Arc::new(AtomicBool::new(false)),
            conflict_limit: None,
            deadline: None,
            time_limit: None,
            conflicts_at_start: 0,
            spare: Spare::default(),
            exchange: None,
            import_buf: Vec::new(),
        }
    }

    /// An empty solver that takes its memory from `spare` (see [`Spare`]).
    pub fn with_spare(config: Config, mut spare: Spare) -> Solver {
        let mut s = Solver::new(config);
        s.arena.words = std::mem::take(&mut spare.words);
        s.spare = spare;
        s
    }

    /// The solver's memory for the next one, its content dropped.
    pub fn into_spare(self) -> Spare {
        let mut spare = self.spare;
        salvage(self.watches, &mut spare.watches);
        salvage(self.bins, &mut spare.bins);
        salvage(self.prop_watches, &mut spare.prop_watches);
        // The spare's own words went to this solver's arena (`with_spare`).
        spare.words = self.arena.words;
        spare.words.clear();
        spare
    }

    /// The options.
    pub fn config(&self) -> &Config {
        &self.config
    }
    /// The counters.
    pub fn stats(&self) -> &Stats {
        &self.stats
    }
    /// Number of variables.
    pub fn num_vars(&self) -> usize {
        self.assign.num_vars()
    }
    /// Number of problem clauses (binary and long, learnt ones excluded).
    pub fn num_clauses(&self) -> usize {
        self.num_binary + self.num_long
    }
    /// Number of binary clauses (problem and learnt).
    pub fn num_binary_clauses(&self) -> usize {
        self.num_binary
    }
    /// Number of learnt long clauses currently kept.
    pub fn num_learnts(&self) -> usize {
        self.learnts.len()
    }
    /// Number of stored weight constraints.
    pub fn num_weight_constraints(&self) -> usize {
        self.weights.live
    }
    /// The current assignment.
    pub fn assignment(&self) -> &Assignment {
        &self.assign
    }
    /// The value of `lit` (after `Sat`, the model's value).
    pub fn value(&self, lit: Lit) -> Value {
        self.assign.value(lit)
    }
    /// The value of `lit` at the root level (`Unassigned` unless fixed there).
    pub fn root_value(&self, lit: Lit) -> Value {
        let v = self.assign.value(lit);
        if v != Value::Unassigned && self.assign.level(lit.var()) == 0 {
            v
        } else {
            Value::Unassigned
        }
    }
    /// Whether the formula is known unsatisfiable without assumptions.
    pub fn is_unsat(&self) -> bool {
        self.unsat
    }
    /// After an `Unsat` answer under assumptions: a subset of the assumptions that is
    /// unsatisfiable with the formula (empty if the formula itself is unsatisfiable).
    pub fn failed_assumptions(&self) -> &[Lit] {
        &self.failed
    }
    /// A handle that interrupts the search when set to `true` (the search then returns
    /// `Unknown`; reset it before solving again).
    pub fn interrupt_handle(&self) -> Arc<AtomicBool> {
        self.interrupt.clone()
    }
    /// Limits the number of conflicts of each subsequent solve call.
    pub fn set_conflict_limit(&mut self, limit: Option<u64>) {
        self.conflict_limit = limit;
    }
    /// Whether the last solve call stopped at its conflict limit.
    pub fn conflict_limit_hit(&self) -> bool {
        self.conflict_limit
            .is_some_and(|l| self.stats.conflicts - self.conflicts_at_start >= l)
    }
    /// Limits the time of each subsequent solve call.
    pub fn set_time_limit(&mut self, limit: Option<Duration>) {
        self.time_limit = limit;
    }
    /// Sets an absolute deadline for subsequent solve calls (overrides the time limit).
    pub fn set_deadline(&mut self, deadline: Option<Instant>) {
        self.deadline = deadline;
    }

    /// Adds a fresh variable.
    pub fn new_var(&mut self) -> Var {
        let v = Var::new(self.num_vars() as u32);
        self.grow(self.num_vars() + 1);
        v
    }

    /// Ensures that at least `n` variables exist.
    pub fn reserve_vars(&mut self, n: usize) {
        if n > self.num_vars() {
            self.grow(n);
        }
    }

    fn grow(&mut self, n: usize) {
        let old = self.num_vars();
        self.assign.grow(n);
        refill(&mut self.watches, &mut self.spare.watches, 2 * n);
        refill(&mut self.bins, &mut self.spare.bins, 2 * n);
        refill(&mut self.prop_watches, &mut self.spare.prop_watches, 2 * n);
        self.weights.grow(n);
        self.heur.grow(n);
        self.seen.resize(n, 0);
        // A non-zero seed perturbs the initial order of decisions (MiniSat's
        // `rnd_init_act`): tiny random activities, overtaken by the first bump.
        if self.config.seed != 0 {
            for v in old..n {
                let a = self.rng.unit() * 1e-3;
                self.heur.raise(Var::new(v as u32), a);
            }
        }
    }

    /// Sets the initial phase of `var` (and forgets a saved value).
    pub fn set_phase(&mut self, var: Var, value: bool) {
        self.heur.phase[var.index()] = value;
        self.heur.saved[var.index()] = 0;
    }
    /// Sets the decision class of `var`: unassigned variables of a higher class are
    /// always decided first. [default: 0]
    pub fn set_decision_class(&mut self, var: Var, class: u8) {
        self.heur.set_class(var, class);
    }
    /// Raises the activity of `var` by `amount` increments (a hint for the heuristic).
    pub fn bump_activity(&mut self, var: Var, amount: f64) {
        let inc = self.heur.inc;
        self.heur.raise(var, amount.max(0.0) * inc);
    }

    /// Adds the clause `lits` (any level: a clause violated by the current assignment is
    /// handled as a conflict by the next `resume`). Returns `false` if the formula is now
    /// unsatisfiable at the root, or if the clause is violated.
    pub fn add_clause(&mut self, lits: &[Lit]) -> bool {
        self.add_clause_internal(lits, false)
    }

    /// Adds a nogood: the clause of the negated literals.
    pub fn add_nogood(&mut self, lits: &[Lit]) -> bool {
        let c: Vec<Lit> = lits.iter().map(|&l| !l).collect();
        self.add_clause(&c)
    }

    pub(crate) fn add_clause_internal(&mut self, lits: &[Lit], learnt: bool) -> bool {
        self.add_clause_glued(lits, learnt, None)
    }

    /// [`Solver::add_clause_internal`] with the glue of a learnt clause given (an
    /// imported clause keeps its sender's), else counted here.
    pub(crate) fn add_clause_glued(
        &mut self,
        lits: &[Lit],
        learnt: bool,
        glue: Option<u32>,
    ) -> bool {
        if self.unsat {
            return false;
        }
        let mut c: Vec<Lit> = Vec::with_capacity(lits.len());
        for &l in lits {
            debug_assert!(
                l.var().index() < self.num_vars(),
                "literal of an unknown variable"
            );
            if self.root_value(l) == Value::True {
                return true;
            }
            if self.root_value(l) == Value::False {
                continue;
            }
            c.push(l);
        }
        c.sort_unstable();
        c.dedup();
        if c.windows(2).any(|w| w[0] == !w[1]) {
            return true;
        }
        let dl = self.assign.decision_level();
        match c.len() {
            0 => {
                self.unsat = true;
                false
            }
            1 => {
                let l = c[0];
                if dl == 0 {
                    self.assign.assign(l, Reason::None);
                    true
                } else {
                    self.pending_units.push(l);
                    match self.assign.value(l) {
                        Value::True => true,
                        Value::Unassigned => {
                            self.assign.assign(l, Reason::Unit);
                            true
                        }
                        Value::False => {
                            self.set_conflict_lits(&[l]);
                            false
                        }
                    }
                }
            }
            _ => {
                // Order: true literals, then open ones, then false ones by decreasing level.
                let key = |s: &Solver, l: Lit| -> u64 {
                    match s.assign.value(l) {
                        Value::True => u64::MAX,
                        Value::Unassigned => u64::MAX - 1,
                        Value::False => s.assign.level(l.var()) as u64,
                    }
                };
                for i in 0..2 {
                    let mut best = i;
                    for j in i + 1..c.len() {
                        if key(self, c[j]) > key(self, c[best]) {
                            best = j;
                        }
                    }
                    c.swap(i, best);
                }
                let v0 = self.assign.value(c[0]);
                let v1 = self.assign.value(c[1]);
                // A learnt clause of a propagator (a loop nogood) gets its glue as
                // conflict analysis would count it, so that deletion treats it alike.
                let glue = if let Some(g) = glue.filter(|_| learnt) {
                    g
                } else if learnt {
                    self.added_clause_glue(&c)
                } else {
                    c.len() as u32
                };
                let reason = self.store_clause(&c, learnt, glue);
                if v0 == Value::False {
                    self.pending_conflict.get_or_insert(match reason {
                        Reason::Binary(_) => Conflict::Binary(c[0], c[1]),
                        Reason::Long(cr) => Conflict::Long(cr),
                        _ => unreachable!("stored clauses are binary or long"),
                    });
                    false
                } else {
                    if v0 == Value::Unassigned && v1 == Value::False {
                        self.assign.assign(c[0], reason);
                    }
                    true
                }
            }
        }
    }

    /// Stores a clause of two or more literals, watching `c[0]` and `c[1]`, and returns the
    /// reason it gives to `c[0]`.
    pub(crate) fn store_clause(&mut self, c: &[Lit], learnt: bool, glue: u32) -> Reason {
        if c.len() == 2 {
            self.bins[(!c[0]).code()].push(c[1]);
            self.bins[(!c[1]).code()].push(c[0]);
            self.num_binary += 1;
            Reason::Binary(c[1])
        } else {
            let cr = self.arena.alloc(c, learnt, glue);
            self.watches[(!c[0]).code()].push(Watch {
                blocker: c[1],
                cref: cr,
            });
            self.watches[(!c[1]).code()].push(Watch {
                blocker: c[0],
                cref: cr,
            });
            if learnt {
                self.learnts.push(cr);
            } else {
                self.num_long += 1;
            }
            Reason::Long(cr)
        }
    }

    pub(crate) fn set_conflict_lits(&mut self, lits: &[Lit]) {
        if self.pending_conflict.is_none() {
            self.conflict_lits.clear();
            self.conflict_lits.extend_from_slice(lits);
            self.pending_conflict = Some(Conflict::Lits);
        }
    }

    /// Adds a propagator and calls its `attach`. Backtracks to the root and propagates
    /// there first, so every true literal seen by `attach` is already processed.
    pub fn add_propagator(&mut self, p: Box<dyn Propagator>) -> PropId {
        self.backtrack(0);
        // Propagate the root first, so the new propagator sees a processed trail.
        if !self.unsat && self.propagate().is_some() {
            self.unsat = true;
        }
        assert!(self.props.len() < u16::MAX as usize, "too many propagators");
        let id = PropId(self.props.len() as u16);
        let priority = p.priority();
        self.props.push(PropSlot {
            p,
            scheduled: true,
            priority,
        });
        self.prop_order.push(id.0);
        let props = &self.props;
        self.prop_order
            .sort_by_key(|&i| (props[i as usize].priority, i));
        self.with_propagator(id, |p, ctx| p.attach(ctx));
        id
    }

    /// Makes the weight constraints added from now on temporary, until
    /// [`Solver::end_temporary`]: for definitions that a solve call introduces over
    /// fresh variables (an optimiser's cardinality constraints), which later calls do
    /// not need. Removing a definition of a fresh variable keeps the clauses learnt
    /// from it sound: every model of the rest extends to one with the definition.
    pub fn begin_temporary(&mut self) {
        self.weights.temporary = true;
    }

    /// Removes the temporary weight constraints (at the root) and ends the scope of
    /// [`Solver::begin_temporary`].
    pub fn end_temporary(&mut self) {
        self.backtrack(0);
        self.weights.temporary = false;
        self.weights.kill_temporary();
        // A dead constraint explains nothing, and root facts need no reason.
        self.clear_root_reasons();
    }

    /// Forgets the reasons of the literals on the trail (at the root: facts for good).
    pub(crate) fn clear_root_reasons(&mut self) {
        debug_assert_eq!(
            self.assign.decision_level(),
            0,
            "only root facts lose reasons"
        );
        for k in 0..self.assign.trail.len() {
            let v = self.assign.trail[k].var();
            self.assign.vars[v.index()].reason = Reason::None;
        }
    }

    /// Removes propagator `id` for good: its watches go, it is never called again (its
    /// id stays taken). Backtracks to the root first; the caller must know that no
    /// literal of the root level has the propagator as its reason (for instance, one
    /// that acts only under an assumption).
    pub fn remove_propagator(&mut self, id: PropId) {
        self.backtrack(0);
        let Some(slot) = self.props.get_mut(id.0 as usize) else {
            return;
        };
        slot.p = Box::new(Removed);
        slot.scheduled = false;
        self.prop_order.retain(|&i| i != id.0);
        for ws in &mut self.prop_watches {
            ws.retain(|&(i, _)| i != id.0);
        }
    }

    /// Runs `f` on propagator `id` with a context.
    pub(crate) fn with_propagator<R>(
        &mut self,
        id: PropId,
        f: impl FnOnce(&mut dyn Propagator, &mut Context<'_>) -> R,
    ) -> R {
        let mut props = std::mem::take(&mut self.props);
        let r = {
            let mut ctx = Context { solver: self, id };
            f(props[id.0 as usize].p.as_mut(), &mut ctx)
        };
        debug_assert!(self.props.is_empty(), "propagators are not re-entrant");
        self.props = props;
        r
    }

    /// The propagator `id`, if it has type `T`.
    pub fn propagator<T: Propagator>(&self, id: PropId) -> Option<&T> {
        let p: &dyn Any = self.props.get(id.0 as usize)?.p.as_ref();
        p.downcast_ref::<T>()
    }
    /// The propagator `id` mutably, if it has type `T`. Call
    /// [`Solver::schedule_propagator`] after changing it in a way that may propagate.
    pub fn propagator_mut<T: Propagator>(&mut self, id: PropId) -> Option<&mut T> {
        let p: &mut dyn Any = self.props.get_mut(id.0 as usize)?.p.as_mut();
        p.downcast_mut::<T>()
    }
    /// Adds a watch `(lit, data)` for propagator `id` from outside its callbacks.
    pub fn watch_for(&mut self, id: PropId, lit: Lit, data: u32) {
        self.prop_watches[lit.code()].push((id.0, data));
    }

    /// Makes the core call `propagate` of `id` at the next propagation.
    pub fn schedule_propagator(&mut self, id: PropId) {
        if let Some(s) = self.props.get_mut(id.0 as usize) {
            s.scheduled = true;
        }
    }
}

use std::any::Any;

/// What a removed propagator's slot holds.
struct Removed;

impl crate::propagator::Propagator for Removed {
    fn propagate(&mut self, _ctx: &mut Context<'_>) {}
    fn explain(
        &mut self,
        _lit: Lit,
        _data: u32,
        _a: &crate::assign::Assignment,
        _out: &mut Vec<Lit>,
    ) {
        unreachable!("a removed propagator is the reason of no literal")
    }
}
