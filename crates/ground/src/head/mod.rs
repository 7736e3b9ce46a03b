//! Rule heads: what each instance derives, and how derived heads become rules.
//!
//! - [`plan`]: a head ready for its instances (atoms, disjunctions with conditions,
//!   choices, the directive heads) and what one instance emits or buffers;
//! - [`pending`]: the buffer of derived heads, flushed into the domains and the ground
//!   program after a plan has run, with gringo's simplifications.

pub(crate) mod pending;
pub(crate) mod plan;
