//! A generic conflict-driven clause-learning (CDCL) core with a propagator interface.
//!
//! The crate knows nothing about answer set programming: it solves a conjunction of
//! clauses and weight constraints over Boolean variables, extended by [`Propagator`]s
//! (the ASP reasoning of `aspire-solve` plugs in there). The design follows MiniSat (Eén
//! & Sörensson 2003), CaDiCaL (Biere et al.) and varisat, and the conflict-driven nogood
//! learning of clasp (Gebser, Kaufmann, Schaub, "Conflict-driven answer set solving: from
//! theory to practice", AIJ 2012).
//!
//! Code map, one technique per module:
//! - `lit`: [`Var`], [`Lit`] (`2v + s`), [`Value`]; the nogood/clause duality;
//! - `assign`: the [`Assignment`] (values, levels, reasons, trail);
//! - `clause`, `watch`: the clause arena, two watched literals with blockers, implicit
//!   binary watches;
//! - `weight`: native weight constraints; `pb`: their normalisation and clausification;
//! - `propagate`: unit propagation and the propagator fixpoint, backtracking;
//! - `analyze`: 1-UIP learning, recursive minimisation, glue;
//! - `heuristic`: EVSIDS with phase saving, decision classes and levels; `domain`: the
//!   domain heuristic's conditional modifications of levels, signs, factors and initial
//!   activities ([`Modification`]); `restart`: Luby and glucose restarts;
//! - `reduce`: tiered learnt-clause deletion and garbage collection; `simplify`: root
//!   simplification of clauses and weight constraints;
//! - `search`: the flat search loop, assumptions and failed-assumption cores,
//!   enumeration by flipping decisions;
//! - `propagator`: the [`Propagator`] trait and its contract;
//! - `exchange`: the [`ClauseExchange`] hooks through which solvers of one formula
//!   share learnt clauses (export after analysis, import at restarts);
//! - `check`: full invariant checkers for tests.
//!
//! # Example
//! ```
//! use aspire_cdcl::{Lit, SolveResult, Solver, Value};
//! let mut s = Solver::default();
//! let a = s.new_var();
//! let b = s.new_var();
//! s.add_clause(&[a.pos(), b.pos()]);
//! s.add_clause(&[a.neg()]);
//! assert_eq!(s.solve(&[]), SolveResult::Sat);
//! assert_eq!(s.value(b.pos()), Value::True);
//! // Under the assumption ¬b the formula is unsatisfiable; the core is {¬b}.
//! assert_eq!(s.solve(&[b.neg()]), SolveResult::Unsat);
//! assert_eq!(s.failed_assumptions(), &[b.neg()]);
//! ```

mod analyze;
mod assign;
pub mod check;
mod clause;
mod config;
mod domain;
mod exchange;
mod heuristic;
mod lit;
mod pb;
mod propagate;
mod propagator;
mod reduce;
mod restart;
mod rng;
mod search;
mod simplify;
mod solver;
mod stats;
mod watch;
mod weight;

pub use assign::Assignment;
pub use config::{Config, RestartPolicy};
pub use domain::{Modification, Modifier};
pub use exchange::ClauseExchange;
pub use lit::{Lit, Value, Var};
pub use propagator::{
    Context, PRIORITY_DEFAULT, PRIORITY_HIGH, PRIORITY_UNFOUNDED, PropId, Propagator,
};
pub use rng::Rng;
pub use solver::{Reification, SolveResult, Solver, Spare};
pub use stats::Stats;
