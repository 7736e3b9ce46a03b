//! The answer set solver: program translation plus the search drivers.
//!
//! [`Solver::new`] translates a [`GroundProgram`] into the CDCL core (`translate.rs`);
//! [`Solver::add_program`] adds later steps (atoms keep their numbers, new atoms may
//! appear, externals stay assignable); [`Solver::solve`] enumerates models, computes
//! consequences or optimises, according to the [`SolveConfig`], and calls a handler for
//! each model.

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use aspire_base::HashMap;
use aspire_cdcl::{Lit, PropId, Value};
use aspire_program::{Atom, AtomLit, ExternalValue, GroundProgram};

use crate::config::{EnumMode, OptMode, Projection, SolveConfig};
use crate::model::{Model, ModelKind, SolveSummary};
use crate::objective::Objective;
use crate::translate::{BodyDesc, WeightKey};

/// The state of an atom with respect to its definition.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum AtomState {
    /// Seen, no rules yet, not external.
    Open,
    /// Its support is fixed (rules translated, or false for lack of rules).
    Defined,
    /// External with this value.
    External(ExternalValue),
}

/// An error in a program handed to the solver.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SolveError {
    /// The program violates an invariant of the IR.
    Invalid(String),
    /// An atom of an earlier step received rules although it is not external.
    Redefinition(Atom),
}

impl std::fmt::Display for SolveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolveError::Invalid(m) => write!(f, "invalid ground program: {m}"),
            SolveError::Redefinition(a) => {
                write!(f, "atom {} of an earlier step is redefined", a.get())
            }
        }
    }
}

impl std::error::Error for SolveError {}

/// Sizes and counters of a solver.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SolveStats {
    /// Atoms of the program.
    pub atoms: u64,
    /// Distinct rule bodies with a variable of their own.
    pub bodies: u64,
    /// Solver variables.
    pub variables: u64,
    /// Problem clauses (binary and long).
    pub clauses: u64,
    /// Weight constraints.
    pub weight_constraints: u64,
    /// Atoms under the unfounded-set check.
    pub ufs_atoms: u64,
    /// Choices (decisions).
    pub choices: u64,
    /// Choices on variables the domain heuristic modifies (clasp's `DomChoices`).
    pub domain_choices: u64,
    /// Conflicts.
    pub conflicts: u64,
    /// Restarts.
    pub restarts: u64,
    /// Learnt clauses.
    pub learnt: u64,
    /// Propagated literals.
    pub propagations: u64,
    /// Unfounded sets found by the unfounded-set check (one per SCC and pass).
    pub unfounded_sets: u64,
    /// Atoms made false (or found true: a conflict) by a loop nogood of those sets.
    pub loop_nogoods: u64,
    /// Total assignments given to the minimality check of non-head-cycle-free parts.
    pub minimality_tests: u64,
    /// Minimality tests that found an unfounded set (the assignment was no answer set).
    pub minimality_failures: u64,
    /// Unsatisfiable cores found by core-guided optimisation.
    pub cores: u64,
    /// Soft literals in those cores, after shrinking.
    pub core_literals: u64,
    /// Calls of the CDCL core by the core-guided driver (each solve under assumptions,
    /// and each shrinking attempt).
    pub optimization_calls: u64,
    /// Levels of core-guided optimisation finished by branch-and-bound.
    pub bb_finishes: u64,
}

/// Counters of the optimisation drivers (`optimize.rs`).
#[derive(Clone, Debug, Default)]
pub(crate) struct OptCounters {
    pub(crate) cores: u64,
    pub(crate) core_literals: u64,
    pub(crate) calls: u64,
    pub(crate) bb_finishes: u64,
}

/// A conflict-driven answer set solver.
///
/// # Example
/// ```
/// use aspire_program::{Atom, GroundProgram};
/// use aspire_solve::{SolveConfig, Solver};
/// // {a}. b :- not a.
/// let mut p = GroundProgram::new();
/// let a = p.new_atom();
/// let b = p.new_atom();
/// p.add_choice(vec![a], vec![]);
/// p.add_normal(b, vec![a.neg()]);
/// let config = SolveConfig { models: 0, ..SolveConfig::default() };
/// let mut solver = Solver::new(&p, &config).expect("a valid program");
/// let mut models = Vec::new();
/// let summary = solver.solve(&[], &mut |m| {
///     models.push(m.atoms.clone());
///     true
/// });
/// models.sort();
/// assert_eq!(models, vec![vec![a], vec![b]]);
/// assert!(summary.exhausted);
/// ```
pub struct Solver {
    pub(crate) sat: aspire_cdcl::Solver,
    pub(crate) config: SolveConfig,
    pub(crate) true_lit: Lit,
    /// Solver literal of each atom (index 0 unused).
    pub(crate) atom_lit: Vec<Lit>,
    pub(crate) atom_state: Vec<AtomState>,
    pub(crate) fact: Vec<bool>,
    /// Atoms that share the literal of their only rule's body (`translate.rs`).
    pub(crate) substituted: Vec<bool>,
    /// Positive-dependency SCCs of the step being translated (empty otherwise).
    pub(crate) step_scc: Vec<u32>,
    /// Bodies of the rules of each atom.
    pub(crate) supports: Vec<Vec<(Lit, BodyDesc)>>,
    /// Empty lists for `supports` (from the solver this one renews).
    pub(crate) spare_supports: Vec<Vec<(Lit, BodyDesc)>>,
    /// The variable of each conjunction of two or more literals, by its sorted literals.
    pub(crate) bodies: HashMap<Box<[Lit]>, Lit>,
    /// The variable of each weight body.
    pub(crate) weight_bodies: HashMap<WeightKey, Lit>,
    /// A buffer for the literals of one body or clause at a time (`translate.rs`).
    pub(crate) body_buf: Vec<Lit>,
    pub(crate) num_bodies: usize,
    pub(crate) ufs_atoms: usize,
    /// The unfounded-set checks (`unfounded.rs`), read for statistics.
    pub(crate) ufs_props: Vec<PropId>,
    /// The minimality checks of non-head-cycle-free parts (`minimal.rs`).
    pub(crate) minimality_props: Vec<PropId>,
    /// Counters of the optimisation drivers.
    pub(crate) opt_counters: OptCounters,
    pub(crate) objective: Objective,
    /// The minimize propagator and the objective version it was built for.
    pub(crate) minimize: Option<(PropId, u64)>,
    pub(crate) program_projection: Option<Vec<Atom>>,
    pub(crate) program_assumptions: Vec<Lit>,
    /// Activation literals of consequence clauses of the running call.
    pub(crate) consequence_acts: Vec<Lit>,
    /// Activation literals of level optima of the running optimisation.
    pub(crate) opt_acts: Vec<Lit>,
    /// The activation literal of the current minimize bound.
    pub(crate) bound_act: Option<Lit>,
    /// Whether an optimisation call has added variables that no rule defines (bound
    /// activations, the outputs of core-guided cardinality constraints).
    pub(crate) opt_vars: bool,
    /// Whether this call's enumeration projects onto the atoms: when an earlier call
    /// added [`opt_vars`](Solver::opt_vars) (see `enumerate`).
    pub(crate) enumerate_atoms: bool,
    /// The time limit of each public solve call.
    pub(crate) time_limit: Option<std::time::Duration>,
    /// The acyclicity propagator of the `#edge` directives (`edge.rs`), once there are
    /// edges.
    pub(crate) acyclicity: Option<PropId>,
    /// The atoms the domain heuristic modifies (`domain.rs`).
    pub(crate) domain_atoms: crate::domain::DomainAtoms,
    /// The other threads of a compete portfolio (`portfolio.rs`); empty with one thread.
    pub(crate) workers: Vec<Solver>,
    /// The thread that settled the last solve call (0 for this solver).
    pub(crate) winner: usize,
}

impl std::fmt::Debug for Solver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Solver")
            .field("atoms", &(self.atom_lit.len() - 1))
            .finish_non_exhaustive()
    }
}

impl Solver {
    /// Translates `program` for solving with `config`.
    /// With `config.threads` above 1 the program is translated once for each thread of
    /// the portfolio (`portfolio.rs`), in parallel.
    pub fn new(program: &GroundProgram, config: &SolveConfig) -> Result<Solver, SolveError> {
        let first = || {
            let mut s = Solver::empty(config);
            s.translate(program)?;
            Ok(s)
        };
        if config.threads > 1 {
            crate::portfolio::build(program, config, first)
        } else {
            first()
        }
    }

    /// [`Solver::new`] in the memory of `old`, which is dropped (its per-literal and
    /// per-atom lists and its tables are emptied and filled anew; nothing of its
    /// content is kept). For a caller that builds a solver for a slightly larger
    /// program at every step: the lists grow once, not at every build.
    pub fn renew(
        program: &GroundProgram,
        config: &SolveConfig,
        old: Solver,
    ) -> Result<Solver, SolveError> {
        let first = move || {
            let mut s = Solver::empty_with(config, old.sat.into_spare());
            let mut supports = old.supports;
            for l in &mut supports {
                l.clear();
            }
            supports.extend(old.spare_supports);
            s.spare_supports = supports;
            let mut bodies = old.bodies;
            bodies.clear();
            s.bodies = bodies;
            s.translate(program)?;
            Ok(s)
        };
        if config.threads > 1 {
            crate::portfolio::build(program, config, first)
        } else {
            first()
        }
    }

    /// A solver without atoms.
    pub(crate) fn empty(config: &SolveConfig) -> Solver {
        Solver::empty_with(config, aspire_cdcl::Spare::default())
    }

    /// A solver without atoms, in memory of an earlier one.
    fn empty_with(config: &SolveConfig, spare: aspire_cdcl::Spare) -> Solver {
        let mut sat = aspire_cdcl::Solver::with_spare(config.cdcl.clone(), spare);
        let t = sat.new_var();
        sat.add_clause(&[t.pos()]);
        Solver {
            sat,
            config: config.clone(),
            true_lit: t.pos(),
            atom_lit: vec![Lit::UNDEF],
            atom_state: vec![AtomState::Defined],
            fact: vec![false],
            substituted: vec![false],
            step_scc: Vec::new(),
            supports: vec![Vec::new()],
            spare_supports: Vec::new(),
            bodies: HashMap::new(),
            weight_bodies: HashMap::new(),
            body_buf: Vec::new(),
            num_bodies: 0,
            ufs_atoms: 0,
            ufs_props: Vec::new(),
            minimality_props: Vec::new(),
            opt_counters: OptCounters::default(),
            objective: Objective::default(),
            minimize: None,
            program_projection: None,
            program_assumptions: Vec::new(),
            consequence_acts: Vec::new(),
            opt_acts: Vec::new(),
            bound_act: None,
            opt_vars: false,
            enumerate_atoms: false,
            time_limit: None,
            acyclicity: None,
            domain_atoms: Default::default(),
            workers: Vec::new(),
            winner: 0,
        }
    }

    /// Adds a further program step. Atoms keep their numbers; new atoms may appear;
    /// atoms of earlier steps may only receive rules while they are external.
    pub fn add_program(&mut self, delta: &GroundProgram) -> Result<(), SolveError> {
        for w in &mut self.workers {
            w.translate(delta)?;
        }
        self.translate(delta)
    }

    /// Sets the value of an external atom (`Release` makes it a normal atom for good:
    /// false unless a rule derives it). Non-external atoms are ignored.
    pub fn assign_external(&mut self, atom: Atom, value: ExternalValue) {
        for w in &mut self.workers {
            w.assign_external(atom, value);
        }
        let a = atom.get() as usize;
        if a >= self.atom_state.len() {
            return;
        }
        match self.atom_state[a] {
            AtomState::External(_) if value == ExternalValue::Release => self.release(atom),
            AtomState::External(_) => self.atom_state[a] = AtomState::External(value),
            _ => {}
        }
    }

    /// The options.
    pub fn config(&self) -> &SolveConfig {
        &self.config
    }
    /// Changes the options of later solve calls (the core options are kept).
    pub fn set_config(&mut self, config: &SolveConfig) {
        for w in &mut self.workers {
            w.set_config(config);
        }
        self.config = config.clone();
    }

    /// The number of threads of the portfolio (1 without one).
    pub fn threads(&self) -> usize {
        self.workers.len() + 1
    }
    /// The thread (from 0) that settled the last solve call: the first to answer when
    /// the portfolio raced, else 0; [`Solver::threads`] when a race was stopped (a limit,
    /// an interrupt) before any thread settled it, as clasp reports it.
    pub fn winner(&self) -> usize {
        self.winner
    }

    /// A handle that interrupts solving when set to `true` (reset it before the next
    /// call); the summary then says `interrupted`.
    pub fn interrupt_handle(&self) -> Arc<AtomicBool> {
        self.sat.interrupt_handle()
    }
    /// Limits the time of each later solve call (of this solver: one call of
    /// [`Solver::solve`] may make many calls of the core, which share the limit).
    pub fn set_time_limit(&mut self, limit: Option<std::time::Duration>) {
        for w in &mut self.workers {
            w.set_time_limit(limit);
        }
        self.time_limit = limit;
    }

    /// Starts the clock of a public solve call.
    fn start_deadline(&mut self) {
        self.sat
            .set_deadline(self.time_limit.map(|t| std::time::Instant::now() + t));
    }

    /// Sizes and search counters (the search counters summed over the threads of a
    /// portfolio, as clasp sums them).
    pub fn stats(&self) -> SolveStats {
        let mut total = self.own_stats();
        for w in &self.workers {
            let st = w.own_stats();
            total.choices += st.choices;
            total.domain_choices += st.domain_choices;
            total.conflicts += st.conflicts;
            total.restarts += st.restarts;
            total.learnt += st.learnt;
            total.propagations += st.propagations;
            total.unfounded_sets += st.unfounded_sets;
            total.loop_nogoods += st.loop_nogoods;
            total.minimality_tests += st.minimality_tests;
            total.minimality_failures += st.minimality_failures;
            total.cores += st.cores;
            total.core_literals += st.core_literals;
            total.optimization_calls += st.optimization_calls;
            total.bb_finishes += st.bb_finishes;
        }
        total
    }

    /// The sizes and counters of this thread.
    fn own_stats(&self) -> SolveStats {
        let st = self.sat.stats();
        let (mut unfounded_sets, mut loop_nogoods) = (0, 0);
        for &id in &self.ufs_props {
            if let Some(u) = self.sat.propagator::<crate::unfounded::Unfounded>(id) {
                unfounded_sets += u.found;
                loop_nogoods += u.loop_nogoods;
            }
        }
        let (mut minimality_tests, mut minimality_failures) = (0, 0);
        for &id in &self.minimality_props {
            if let Some(m) = self.sat.propagator::<crate::minimal::MinimalityCheck>(id) {
                minimality_tests += m.tests;
                minimality_failures += m.failures;
            }
        }
        SolveStats {
            atoms: (self.atom_lit.len() - 1) as u64,
            bodies: self.num_bodies as u64,
            variables: self.sat.num_vars() as u64,
            clauses: self.sat.num_clauses() as u64,
            weight_constraints: self.sat.num_weight_constraints() as u64,
            ufs_atoms: self.ufs_atoms as u64,
            choices: st.decisions,
            domain_choices: st.domain_decisions,
            conflicts: st.conflicts,
            restarts: st.restarts,
            learnt: st.learnt_clauses,
            propagations: st.propagations,
            unfounded_sets,
            loop_nogoods,
            minimality_tests,
            minimality_failures,
            cores: self.opt_counters.cores,
            core_literals: self.opt_counters.core_literals,
            optimization_calls: self.opt_counters.calls,
            bb_finishes: self.opt_counters.bb_finishes,
        }
    }

    /// The counters of the CDCL core (more detailed than [`Solver::stats`]; of thread 0
    /// of a portfolio).
    pub fn core_stats(&self) -> &aspire_cdcl::Stats {
        self.sat.stats()
    }

    /// The number of atoms (`1..=num_atoms`).
    pub fn num_atoms(&self) -> u32 {
        (self.atom_lit.len() - 1) as u32
    }

    /// Whether the program has minimize statements.
    pub fn has_objective(&self) -> bool {
        !self.objective.is_empty()
    }

    /// The assumptions of a solve call: program assumptions, external values, the given
    /// ones, and literals fixed by earlier optimisation phases.
    pub(crate) fn assumption_lits(&self, assumptions: &[AtomLit]) -> Vec<Lit> {
        let mut out = self.program_assumptions.clone();
        for (a, st) in self.atom_state.iter().enumerate() {
            if let AtomState::External(v) = st {
                match v {
                    ExternalValue::True => out.push(self.atom_lit[a]),
                    ExternalValue::False => out.push(!self.atom_lit[a]),
                    _ => {}
                }
            }
        }
        for &l in assumptions {
            if (l.atom().get() as usize) < self.atom_lit.len() {
                out.push(self.lit(l));
            }
        }
        out
    }

    /// Solves the core under `lits` and the activation literal of the current bound.
    pub(crate) fn sat_solve(&mut self, lits: &[Lit]) -> aspire_cdcl::SolveResult {
        match self.bound_act {
            Some(act) => {
                let mut all = lits.to_vec();
                all.push(act);
                self.sat.solve(&all)
            }
            None => self.sat.solve(lits),
        }
    }

    /// The true atoms of the current model.
    pub(crate) fn model_atoms(&self) -> Vec<Atom> {
        (1..self.atom_lit.len())
            .filter(|&a| self.sat.value(self.atom_lit[a]) == Value::True)
            .map(|a| Atom::new(a as u32))
            .collect()
    }

    pub(crate) fn model(&self, number: u64, kind: ModelKind) -> Model {
        let costs = self.objective.costs(|l| self.sat.value(l) == Value::True);
        Model {
            atoms: self.model_atoms(),
            costs,
            priorities: self.objective.priorities(),
            optimal: false,
            number,
            kind,
        }
    }

    /// The projection atoms in effect, if any.
    pub(crate) fn projection_atoms(&self) -> Option<Vec<Atom>> {
        match &self.config.projection {
            Projection::None => None,
            Projection::Program => match &self.program_projection {
                Some(p) => Some(p.clone()),
                None => Some((1..self.atom_lit.len() as u32).map(Atom::new).collect()),
            },
            Projection::Atoms(a) => Some(a.clone()),
        }
    }

    /// Solves under `assumptions` (atom literals); `on_model` is called for each model
    /// (answer sets, improving models, or consequence estimates) and returns `false` to
    /// stop.
    pub fn solve(
        &mut self,
        assumptions: &[AtomLit],
        on_model: &mut dyn FnMut(&Model) -> bool,
    ) -> SolveSummary {
        self.winner = 0;
        let optimize = !self.objective.is_empty() && self.config.opt_mode != OptMode::Ignore;
        if !self.workers.is_empty() && crate::portfolio::competes(&self.config, optimize) {
            return self.compete(assumptions, optimize, on_model);
        }
        self.solve_alone(assumptions, on_model)
    }

    /// [`Solver::solve`] with this thread only.
    pub(crate) fn solve_alone(
        &mut self,
        assumptions: &[AtomLit],
        on_model: &mut dyn FnMut(&Model) -> bool,
    ) -> SolveSummary {
        self.start_deadline();
        self.enumerate_atoms = self.opt_vars;
        let lits = self.assumption_lits(assumptions);
        let optimize = !self.objective.is_empty() && self.config.opt_mode != OptMode::Ignore;
        if optimize {
            // Root-fixed literals leave the objective (a pruned objective gets a new
            // minimize propagator, see `Objective::version`).
            let sat = &self.sat;
            self.objective.prune(|l| match sat.root_value(l) {
                Value::True => Some(true),
                Value::False => Some(false),
                Value::Unassigned => None,
            });
        }
        match self.config.enum_mode {
            EnumMode::Brave | EnumMode::Cautious
                if optimize && matches!(self.config.opt_mode, OptMode::Opt | OptMode::OptN) =>
            {
                let summary = self.optimal_consequences(&lits, on_model);
                self.release_level_acts();
                summary
            }
            EnumMode::Brave | EnumMode::Cautious => self.consequences(&lits, on_model),
            EnumMode::Models if optimize => {
                // The optimiser's cardinality constraints serve this call only.
                self.sat.begin_temporary();
                let summary = self.optimize(&lits, on_model);
                self.release_level_acts();
                self.sat.end_temporary();
                summary
            }
            EnumMode::Models => self.enumerate(&lits, self.config.models, None, on_model),
        }
    }

    /// Fixes the activation literals of level optima that a call left behind (one that
    /// ended early: a completed optimisation releases them itself), so that no later
    /// call decides on them. They occur in learnt clauses only negatively (each only
    /// activates its constraint), so fixing them false keeps those clauses sound.
    fn release_level_acts(&mut self) {
        for act in std::mem::take(&mut self.opt_acts) {
            self.sat.add_clause(&[!act]);
        }
    }

    /// Solves under `assumptions` for models whose true atoms among `atoms` are
    /// ⊆-minimal (`--cr-mode=subset`): reports up to `config.models` such models (0 for
    /// all), each minimal and none a superset of another.
    pub fn solve_subset_minimal(
        &mut self,
        atoms: &[Atom],
        assumptions: &[AtomLit],
        on_model: &mut dyn FnMut(&Model) -> bool,
    ) -> SolveSummary {
        self.winner = 0;
        self.start_deadline();
        self.enumerate_atoms = self.opt_vars;
        let lits = self.assumption_lits(assumptions);
        self.subset_minimal(atoms, &lits, on_model)
    }
}

impl Solver {
    /// After a solve call under `assumptions` that found no model: the assumptions of an
    /// unsatisfiable core, in the order given (clingo's `on_core`). The core is the
    /// search's failed assumptions (MiniSat's final conflict analysis) mapped back to
    /// atoms: solving under it alone is unsatisfiable too. It is empty when the program
    /// is unsatisfiable without assumptions, and meaningless after a call that found a
    /// model (the caller checks the summary first).
    ///
    /// # Example
    /// ```
    /// use aspire_program::GroundProgram;
    /// use aspire_solve::{Satisfiability, SolveConfig, Solver};
    /// // {a; b; c}. :- a, b.
    /// let mut p = GroundProgram::new();
    /// let (a, b, c) = (p.new_atom(), p.new_atom(), p.new_atom());
    /// p.add_choice(vec![a, b, c], vec![]);
    /// p.add_constraint(vec![a.pos(), b.pos()]);
    /// let mut solver = Solver::new(&p, &SolveConfig::default()).expect("valid");
    /// let assumptions = [c.pos(), a.pos(), b.pos()];
    /// let summary = solver.solve(&assumptions, &mut |_| true);
    /// assert_eq!(summary.result, Satisfiability::Unsat);
    /// assert_eq!(solver.failed_assumptions(&assumptions), [a.pos(), b.pos()]);
    /// ```
    pub fn failed_assumptions(&self, assumptions: &[AtomLit]) -> Vec<AtomLit> {
        let failed = self.sat.failed_assumptions();
        assumptions
            .iter()
            .copied()
            .filter(|&l| {
                (l.atom().get() as usize) < self.atom_lit.len() && failed.contains(&self.lit(l))
            })
            .collect()
    }
}
