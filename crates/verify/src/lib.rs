//! Independent witnesses: answer-set checker, varisat reference engine, brute force.
//!
//! A wrong answer set is the worst bug an ASP system can have, and the cheapest to
//! prevent with a second opinion. This crate gives three, sharing no code with
//! `aspire-solve` (only the IR of `aspire-program`):
//!
//! - [`check_answer_set`]: is a set of atoms an answer set? (the reduct's least model,
//!   minimality for disjunctive programs, externals, assumptions, edges; see [`check`]);
//! - [`reference`]: Clark completion plus lazily added loop formulas on varisat (ASSAT),
//!   with enumeration, projection and lexicographic optimisation;
//! - [`brute`]: every interpretation of a program of at most 16 atoms, checked;
//! - [`nonground`]: is a printed model an answer set of the *non-ground* program? A
//!   naive instantiation over the model itself, sharing nothing with the grounder, so
//!   that a grounder bug cannot hide behind the ground program it made;
//! - [`diff`]: judging another engine's answers (enumeration or optimum) with these;
//! - [`generate`]: seeded random programs, ground and non-ground, for differential tests.
//!
//! What a program means is fixed once, in [`semantics`]; results are in the shapes of
//! [`outcome`], sorted, so engines compare with `==`.

pub mod brute;
pub mod check;
pub mod cnf;
pub mod completion;
pub mod diff;
pub mod generate;
pub mod minimal;
pub mod nonground;
pub mod outcome;
pub mod reduct;
pub mod reference;
pub mod rng;
pub mod semantics;
pub mod show;

pub use check::{Checker, Minimality, Why, check_answer_set};
pub use outcome::{AnswerSet, Config, Optimum};
pub use semantics::Interpretation;
