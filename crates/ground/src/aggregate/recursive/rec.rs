//! The constructs of a recursive component and their instances: the table that the
//! split rules register instances in, the accumulating rules fill, and the complete step
//! reads (see the parent module).
//!
//! A [`Rec`] is one construct (a body aggregate, a body conditional literal or a
//! disjunctive head over its own component); its instances are found by key, the
//! values of its global variables. Invariant: `index` maps each key to its position in
//! `insts`, and no key is registered twice.

use super::acc::{GroundElem, Key};
use crate::aggregate::collect::Collector;
use crate::ir::{Aggregate, CondLit, HeadElem, PredId, VarId};
use aspire_base::HashMap;
use aspire_program::{AtomLit, Symbol};

/// What a construct is.
#[derive(Clone, Debug)]
pub enum RecKind {
    /// A body aggregate; `assign` is the guard an assignment binds through.
    Agg {
        /// The aggregate.
        agg: Aggregate,
        /// The assignment guard.
        assign: Option<usize>,
    },
    /// A body conditional literal.
    Cond(CondLit),
    /// A disjunctive head.
    Disj(Vec<HeadElem>),
}

/// One instance of a construct: its key, its ground body, and what its elements
/// gave so far.
#[derive(Debug, Default)]
pub(super) struct Inst {
    pub(super) key: Key,
    pub(super) body: Vec<AtomLit>,
    pub(super) coll: Option<Collector>,
    pub(super) cond_elems: Vec<(Vec<AtomLit>, Vec<Symbol>)>,
    pub(super) disj_elems: Vec<GroundElem>,
    pub(super) values: Vec<Symbol>,
    pub(super) valued: bool,
    pub(super) changed: bool,
}

/// One construct of the component.
pub struct Rec {
    /// What it is.
    pub kind: RecKind,
    /// Its global variables (the key of an instance).
    pub key_vars: Vec<VarId>,
    /// The predicates that are still incomplete when the construct's unit reaches its
    /// fixpoint: those of later units of its negative component that its rule reads as
    /// recursive. The literal part of a conditional literal is decided at the fixpoint,
    /// and `not a` over such a predicate must keep its literal (and reserve `a`) rather
    /// than read the missing `a` as false.
    pub late_open: Vec<PredId>,
    pub(super) nvars: usize,
    pub(super) dom: PredId,
    pub(super) val: Option<PredId>,
    pub(super) index: HashMap<Key, u32>,
    pub(super) insts: Vec<Inst>,
}

impl std::fmt::Debug for Rec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Rec")
            .field("instances", &self.insts.len())
            .finish()
    }
}

impl Rec {
    pub(super) fn new(
        kind: RecKind,
        key_vars: Vec<VarId>,
        nvars: usize,
        dom: PredId,
        val: Option<PredId>,
    ) -> Rec {
        Rec {
            kind,
            key_vars,
            late_open: Vec::new(),
            nvars,
            dom,
            val,
            index: HashMap::default(),
            insts: Vec::new(),
        }
    }

    pub(super) fn inst(&mut self, key: &Key) -> &mut Inst {
        let i = *self
            .index
            .get(key)
            .expect("an element is accumulated only for a registered instance");
        &mut self.insts[i as usize]
    }
}
