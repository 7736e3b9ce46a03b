//! The ground program IR: the only interface between the grounder and the solver.
//!
//! - [`symbol`]: ground terms ([`Symbol`]) interned in a [`SymbolTable`], with clingo's
//!   total order and printing;
//! - [`atom`]: atoms numbered from 1 and signed literals, exactly as in aspif;
//! - [`rule`]: rules with disjunctive or choice heads and normal or weight bodies, and
//!   minimize statements;
//! - [`program`]: [`GroundProgram`], one grounding step (rules, minimize statements,
//!   output table, externals, projection, assumptions, heuristics, edges);
//! - [`aspif`]: the aspif (version 1) reader and writer, cross-checked against clingo;
//! - [`text`]: a deterministic readable form (like `gringo --text`) for snapshots and
//!   the CLI's `--text`;
//! - `symbol_parse`: [`SymbolTable::parse`], ground terms from text;
//! - [`propagate`]: fact propagation, a pass over a ground program before a solver is
//!   built from it (from scratch, or kept from one build to the next of a growing
//!   program).
//!
//! The grounder (`aspire-ground`) builds it, the solver (`aspire-solve`) reads it, and
//! aspif read/write lets clingo's gringo feed our solver and our grounder feed clasp.

pub mod aspif;
pub mod atom;
pub mod program;
pub mod propagate;
pub mod rule;
pub mod symbol;
mod symbol_parse;
pub mod text;

pub use atom::{Atom, AtomLit, Weight, WeightedLit};
pub use program::{
    Edge, External, ExternalValue, GroundProgram, Heuristic, HeuristicModifier, Output,
};
pub use rule::{Body, HeadKind, Minimize, Rule};
pub use symbol::{FunId, Symbol, SymbolRef, SymbolTable};
pub use symbol_parse::ParseSymbolError;
