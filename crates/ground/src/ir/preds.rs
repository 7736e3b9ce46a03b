//! The grounder's table of predicates: each signature (name, arity, classical sign)
//! numbered once, as a [`PredId`], for every ground call of a grounder.
//!
//! The rewrite passes intern the predicates of the rules they lower, the recursive
//! constructs add their pseudo-predicates (`#dom…`, `#val…`), and every later stage
//! names predicates by number; the signature of a number never changes.

use crate::ir::{PredId, Sig};
use aspire_base::{HashMap, IndexVec};

/// The grounder's table of predicates.
#[derive(Clone, Debug, Default)]
pub struct Preds {
    index: HashMap<Sig, PredId>,
    /// The signature of each predicate.
    pub sigs: IndexVec<PredId, Sig>,
}

impl Preds {
    /// The predicate of `sig`, created if new.
    pub fn intern(&mut self, sig: Sig) -> PredId {
        if let Some(&p) = self.index.get(&sig) {
            return p;
        }
        let p = self.sigs.push(sig);
        self.index.insert(sig, p);
        p
    }
    /// The predicate of `sig`, if it exists.
    pub fn get(&self, sig: Sig) -> Option<PredId> {
        self.index.get(&sig).copied()
    }
    /// Number of predicates.
    pub fn len(&self) -> usize {
        self.sigs.len()
    }
}
