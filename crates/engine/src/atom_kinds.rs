//! Which atoms of a control are facts and which are externals, kept as each grounding
//! step (or backend program) is taken in: a fact is an atom with a rule `a.`, an
//! external one declared by `#external` (or the backend) and not released since. Two
//! bit sets indexed by atom; [`crate::symbolic`] reads them for clingo's
//! `SymbolicAtom.is_fact` and `is_external`.

use aspire_program::{Atom, ExternalValue, GroundProgram};

/// Facts and externals by atom (see the module documentation).
#[derive(Clone, Debug, Default)]
pub(crate) struct AtomKinds {
    /// Bit `a` is set for each fact `a`.
    facts: Vec<u64>,
    /// Bit `a` is set for each external atom `a` not released.
    externals: Vec<u64>,
}

fn set(bits: &mut Vec<u64>, a: Atom, on: bool) {
    let i = a.get() as usize;
    if bits.len() <= i / 64 {
        if !on {
            return;
        }
        bits.resize(i / 64 + 1, 0);
    }
    if on {
        bits[i / 64] |= 1 << (i % 64);
    } else {
        bits[i / 64] &= !(1 << (i % 64));
    }
}

fn get(bits: &[u64], a: Atom) -> bool {
    let i = a.get() as usize;
    bits.get(i / 64).is_some_and(|w| w >> (i % 64) & 1 == 1)
}

impl AtomKinds {
    /// Records the facts and externals of a program taken in.
    pub(crate) fn note(&mut self, delta: &GroundProgram) {
        for r in delta.rules.iter().filter(|r| r.is_fact()) {
            set(&mut self.facts, r.head[0], true);
        }
        for e in &delta.externals {
            self.assign(e.atom, e.value);
        }
    }

    /// Whether `a` is a fact.
    pub(crate) fn is_fact(&self, a: Atom) -> bool {
        get(&self.facts, a)
    }

    /// Whether `a` is an external atom not released.
    pub(crate) fn is_external(&self, a: Atom) -> bool {
        get(&self.externals, a)
    }

    /// Records a value given to an external atom (a release ends it being external).
    pub(crate) fn assign(&mut self, a: Atom, value: ExternalValue) {
        set(&mut self.externals, a, value != ExternalValue::Release);
    }
}
