//! The aspire facade: load, ground, solve.
//!
//! `engine` strings the stages of aspire together for the CLI, the agent, and any Rust
//! program that embeds aspire: [`Control`] loads files (through [`loader`], the only
//! library code that touches the file system), grounds with `aspire-ground`, solves with
//! `aspire-solve`, and maps models back to symbols, in one step or many (clingo's
//! multi-shot semantics). [`Cumulative`] grounds with a `Control` but solves every call
//! over the union of all steps so far, with externals as switches and releases that
//! retract rules (the AIA agent's reasoning steps).

pub mod control;
mod cumulative;
pub mod loader;
mod models;
mod solving;

pub use aspire_ground::{Config as GroundConfig, Part, Stop as GroundStop};
pub use aspire_program::{
    Atom, AtomLit, ExternalValue, GroundProgram, Symbol, SymbolRef, SymbolTable,
};
pub use aspire_solve::{Model, ModelKind, Satisfiability, SolveConfig, SolveSummary};
pub use control::{Control, Error, Options};
pub use cumulative::{Cumulative, LentSolver};
pub use loader::{InputKind, Loaded, Loader};
