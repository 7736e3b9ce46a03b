//! Aggregates and conditional literals: their elements, their truth, their encodings.
//!
//! - [`collect`]: the ground elements of one aggregate instance, deduplicated;
//! - [`decide`]: whether it holds over complete domains (true, false, or the literals
//!   of its encoding), and the values of an assignment aggregate;
//! - [`nonmonotone`]: clingo's encoding for non-monotone aggregates in recursion;
//! - [`recursive`]: aggregates, conditional literals and conditional disjunctions over
//!   their own component, split into accumulating rules and decided at the fixpoint.

pub(crate) mod collect;
pub(crate) mod decide;
pub(crate) mod nonmonotone;
pub(crate) mod recursive;
