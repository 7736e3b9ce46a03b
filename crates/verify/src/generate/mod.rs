//! Seeded generators of random programs for differential tests.
//!
//! - [`ground`]: small ground programs ([`aspire_program::GroundProgram`]) covering every
//!   statement kind, for the brute force, the reference engine and the solver;
//! - [`lp`]: small non-ground `.lp` program *texts* covering the language of DESIGN.md
//!   §3, for the grounder (and the whole pipeline) against clingo; `lp_classes` holds
//!   its optional classes (negated conditions, nested terms, show conditions).
//!
//! Both are pure functions of `(seed, config)`.

pub mod ground;
pub mod lp;
mod lp_classes;

pub use ground::{GroundConfig, ground_program};
pub use lp::{LpConfig, LpProgram, lp_program};
