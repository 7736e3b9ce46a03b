//! Instantiation: from a unit of rules to their ground instances, to a fixpoint.
//!
//! - [`fixpoint`]: semi-naive evaluation of one unit, rule by rule and version by
//!   version, until no domain grows;
//! - [`plan`]: the join order of a body (bound positions first, then small relations);
//! - [`exec`]: the nested-loop join that runs a plan and simplifies the ground body;
//! - [`domain`] and [`index`]: the atoms derived so far per predicate and the hash
//!   indexes on their bound positions;
//! - [`pattern`] and [`eval`]: matching terms against symbols and evaluating them;
//! - [`dedupe`]: instances that differ only in a singleton variable are one.

pub(crate) mod dedupe;
pub(crate) mod domain;
pub(crate) mod eval;
pub(crate) mod exec;
pub(crate) mod fixpoint;
pub(crate) mod index;
pub(crate) mod pattern;
pub(crate) mod plan;
