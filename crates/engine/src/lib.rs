//! The aspire facade: load, ground, solve.
//!
//! `engine` strings the stages of aspire together for the CLI, the agent, and any Rust
//! program that embeds aspire: [`Control`] loads files (through [`loader`], the only
//! library code that touches the file system), grounds with `aspire-ground`, solves with
//! `aspire-solve`, and maps models back to symbols.

pub mod control;
mod cumulative;
mod facts;
pub mod loader;
mod models;
mod simplify;
mod solving;

pub use aspire_ground::{Config as GroundConfig, Part, Stop as GroundStop};
pub use aspire_program::{
    Atom, AtomLit, ExternalValue, GroundProgram, Symbol, SymbolRef, SymbolTable,
};
pub use aspire_solve::{Model, ModelKind, Satisfiability, SolveConfig, SolveSummary};
pub use control::{Control, Error, Options};
pub use cumulative::LentSolver;
pub use loader::{InputKind, Loaded, Loader};
