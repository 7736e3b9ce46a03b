//! Search statistics, counted as the search goes.

/// Counters of the search; read them with `Solver::stats`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Decisions (choices), assumptions excluded.
    pub decisions: u64,
    /// Decisions on variables with a domain heuristic modification (`domain.rs`).
    pub domain_decisions: u64,
    /// Conflicts met.
    pub conflicts: u64,
    /// Restarts done.
    pub restarts: u64,
    /// Literals propagated (trail literals processed by unit propagation).
    pub propagations: u64,
    /// Learnt clauses added by conflict analysis (units and binaries included).
    pub learnt_clauses: u64,
    /// Literals in learnt clauses after minimisation.
    pub learnt_literals: u64,
    /// Literals removed by minimisation.
    pub minimized_literals: u64,
    /// Learnt clauses deleted by reductions.
    pub deleted_clauses: u64,
    /// Reductions of the learnt clause database.
    pub reductions: u64,
    /// Garbage collections of the clause arena.
    pub collections: u64,
    /// Propagations by weight constraints.
    pub weight_propagations: u64,
    /// Clauses added by propagators.
    pub propagator_clauses: u64,
    /// Root simplifications done.
    pub simplifications: u64,
    /// Models found.
    pub models: u64,
    /// Calls of `solve`.
    pub solves: u64,
    /// Learnt clauses offered to a clause exchange (`exchange.rs`).
    pub exported_offers: u64,
    /// Clauses received from a clause exchange and added.
    pub imported_clauses: u64,
}
