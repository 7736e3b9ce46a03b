//! What the accumulating rules of recursive constructs hand over: element instances
//! waiting, in the [`Pending`](crate::head::pending::Pending) buffer, to be added to
//! their construct after the plan that found them has run (see the parent module).
//!
//! They are plain data so that the buffer (which every rule head writes to) need not
//! know the constructs' tables, and the tables need not know the buffer's layout.

use aspire_program::{AtomLit, Symbol};
use aspire_syntax::ast::Sign;
use smallvec::SmallVec;

use crate::ir::PredId;

/// A key: the values of a construct's global variables.
pub type Key = SmallVec<[Symbol; 4]>;

/// A ground disjunct literal: sign, predicate and arguments.
pub type GroundLit = (Sign, PredId, Vec<Symbol>);

/// A ground disjunct: its condition and its conjunction of literals.
pub type GroundElem = (Vec<AtomLit>, Vec<GroundLit>);

/// An element instance waiting to be added to its construct.
#[derive(Clone, Debug)]
pub enum Acc {
    /// A new instance (with its ground body for disjunctions).
    Register {
        /// Construct.
        rec: u32,
        /// Instance.
        key: Key,
        /// Ground body.
        body: Vec<AtomLit>,
    },
    /// An aggregate element.
    Agg {
        /// Construct.
        rec: u32,
        /// Instance.
        key: Key,
        /// Tuple.
        tuple: Vec<Symbol>,
        /// Condition.
        cond: Vec<AtomLit>,
    },
    /// A conditional literal element: its condition and the binding after it (the
    /// literal part is decided at the fixpoint).
    Cond {
        /// Construct.
        rec: u32,
        /// Instance.
        key: Key,
        /// Condition.
        cond: Vec<AtomLit>,
        /// The binding of the element instance.
        binding: Vec<Symbol>,
    },
    /// A disjunct.
    Disj {
        /// Construct.
        rec: u32,
        /// Instance.
        key: Key,
        /// Condition.
        cond: Vec<AtomLit>,
        /// Its literals.
        lits: Vec<GroundLit>,
    },
}
