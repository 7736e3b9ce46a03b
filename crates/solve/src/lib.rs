//! Conflict-driven answer set solving on the `aspire-cdcl` core.
//!
//! The solver reads a `program::GroundProgram` and nothing else (never syntax). Its
//! parts, one technique per module:
//! - `translate`: completion nogoods over atom and body variables, shared bodies, weight
//!   bodies, choice rules, integrity constraints, externals, shifting of head-cycle-free
//!   disjunctions, light preprocessing;
//! - `external`: which rules define an external atom (clasp's semantics);
//! - `graph`: positive dependency SCCs (tightness);
//! - `unfounded`: the unfounded-set propagator with source pointers and loop nogoods,
//!   attached only to non-trivial SCCs;
//! - `minimal`: the minimality check of non-head-cycle-free disjunctive programs;
//! - `edge`: the acyclicity propagator of `#edge` directives;
//! - `domain`: `#heuristic` directives (and `--dom-mod`) as the core's domain heuristic
//!   modifications, with `--heuristic=Domain`;
//! - `enumerate`: enumeration by decision flipping, projection, brave and cautious
//!   consequences;
//! - `objective`, `minimize`, `optimize`: priority levels, the branch-and-bound
//!   propagator, core-guided OLL, optimal-model enumeration;
//! - `subset`: ⊆-minimal models over an atom set;
//! - `portfolio`: `-t N` in compete mode, N differently configured solvers racing;
//!   `exchange`: the short learnt clauses they share while racing for one answer set;
//!   `bound`: the branch-and-bound bound they share while optimising;
//! - `solver`: the public [`Solver`].
//!
//! See [`Solver`] for an example.

#![allow(clippy::needless_range_loop, clippy::type_complexity)]

mod bound;
mod config;
mod domain;
mod edge;
mod enumerate;
mod exchange;
mod external;
mod graph;
mod minimal;
mod minimize;
mod model;
mod objective;
mod optimize;
mod portfolio;
mod solver;
mod subset;
mod translate;
mod unfounded;

pub use aspire_cdcl::Config as CdclConfig;
pub use aspire_cdcl::RestartPolicy;
pub use config::{
    AtomPick, DefaultModifier, EnumMode, OptMode, OptStrategy, Projection, SolveConfig,
};
pub use model::{Model, ModelKind, Satisfiability, SolveSummary};
pub use solver::{SolveError, SolveStats, Solver};
