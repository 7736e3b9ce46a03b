//! Options of answer set solving, each with its default.

use aspire_program::Atom;

/// What enumeration computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum EnumMode {
    /// Answer sets. [default]
    #[default]
    Models,
    /// Brave consequences: atoms true in some answer set (`--enum-mode=brave`).
    Brave,
    /// Cautious consequences: atoms true in every answer set (`--enum-mode=cautious`).
    Cautious,
}

/// Which atoms models are distinguished by.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub enum Projection {
    /// No projection: every answer set is reported. [default]
    #[default]
    None,
    /// Project onto the program's `#project` atoms (all atoms if it has none).
    Program,
    /// Project onto the given atoms (`--project` with the shown atoms, for instance).
    Atoms(Vec<Atom>),
}

/// What to do with minimize statements (`--opt-mode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum OptMode {
    /// Find an optimal model, reporting each improving one. [default]
    #[default]
    Opt,
    /// Find the optimum, then enumerate the optimal models.
    OptN,
    /// Enumerate models (within the bounds, if given) without optimising.
    Enum,
    /// Ignore minimize statements.
    Ignore,
}

/// How optimisation searches (`--opt-strategy`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum OptStrategy {
    /// Model-guided branch-and-bound: each model tightens the bound.
    Bb,
    /// Core-guided (unsatisfiable-core based, OLL) with stratification. [default]
    #[default]
    Usc,
}

/// The modifier that clasp's `--dom-mod=<mod>,<pick>` applies to a class of atoms
/// (`domain.rs`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DefaultModifier {
    /// `level`: a level.
    Level,
    /// `pos`: the sign true.
    Pos,
    /// `true`: a level and the sign true.
    True,
    /// `neg`: the sign false.
    Neg,
    /// `false`: a level and the sign false.
    False,
    /// `init`: an initial activity.
    Init,
    /// `factor`: a bump factor.
    Factor,
}

/// The atoms a [`DefaultModifier`] applies to (clasp's `<pick>`): every atom when no
/// class is chosen, else the atoms of the chosen classes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct AtomPick {
    /// `scc`: atoms on a positive cycle.
    pub scc: bool,
    /// `hcc`: atoms of a component that is not head-cycle-free.
    pub hcc: bool,
    /// `disj`: atoms of a disjunctive head on a positive cycle.
    pub disj: bool,
    /// `opt`: the literals of minimize statements.
    pub opt: bool,
    /// `show`: the shown atoms.
    pub show: bool,
}

/// Options of [`Solver`](crate::Solver).
#[derive(Clone, Debug)]
pub struct SolveConfig {
    /// Options of the CDCL core.
    pub cdcl: aspire_cdcl::Config,
    /// Number of models to compute; 0 for all. [default: 1]
    pub models: u64,
    /// Models, brave or cautious consequences. [default: Models]
    pub enum_mode: EnumMode,
    /// Projection of models. [default: None]
    pub projection: Projection,
    /// Optimisation mode. [default: Opt]
    pub opt_mode: OptMode,
    /// Initial (inclusive) bounds on the cost vector, most important level first
    /// (`--opt-mode=opt,12,80`). [default: none]
    pub opt_bounds: Vec<i64>,
    /// Optimisation strategy. [default: Usc]
    pub opt_strategy: OptStrategy,
    /// Conflicts that one solve call of core-guided optimisation may take before its
    /// level is finished by branch-and-bound (core-boosted linear search); 0 never
    /// switches. [default: 5000] [range: 0..] (measured on the opt and planning
    /// categories against 0, 2000 and 20000: without a switch assign-t32 takes more than
    /// 20 s, with 5000 about 3.6 s)
    pub core_budget: u64,
    /// Conflicts that the core phase of one level of core-guided optimisation may take
    /// over all its solve calls before the level is finished by branch-and-bound; 0
    /// never switches. Weak cores of many small weights can raise the lower bound by
    /// little per call, and then model-improving search closes the gap sooner.
    /// [default: 20000] [range: 0..] (measured against 0 and 5000 on the optimisation
    /// instances of both benchmark sets: without it Markov network learning takes more
    /// than 200,000 conflicts, with 20000 about 35,000; 5000 cuts short the cores that
    /// wsc-u55 and tsp-n12 need)
    pub core_level_budget: u64,
    /// Atoms over which brave and cautious consequences are computed (the shown atoms,
    /// typically); `None` for all atoms. [default: None]
    pub consequence_atoms: Option<Vec<Atom>>,
    /// Whether the program's `#heuristic` directives modify the decision heuristic
    /// (clasp's `--heuristic=Domain`; without it they are ignored, as clingo ignores
    /// them). Read when a program is added, like the core options. [default: false]
    pub domain: bool,
    /// With `domain`, a modifier for every atom of a class that no directive modifies
    /// (`--dom-mod`). [default: none]
    pub dom_mod: Option<(DefaultModifier, AtomPick)>,
    /// Solver threads of the compete portfolio (`-t N`, `portfolio.rs`); 1 solves with
    /// one thread, deterministically. Read when the solver is built. [default: 1]
    /// [range: 1..=64]
    pub threads: usize,
}

impl Default for SolveConfig {
    fn default() -> Self {
        SolveConfig {
            cdcl: aspire_cdcl::Config::default(),
            models: 1,
            enum_mode: EnumMode::Models,
            projection: Projection::None,
            opt_mode: OptMode::Opt,
            opt_bounds: Vec::new(),
            opt_strategy: OptStrategy::default(),
            core_budget: 5_000,
            core_level_budget: 20_000,
            consequence_atoms: None,
            domain: false,
            dom_mod: None,
            threads: 1,
        }
    }
}
