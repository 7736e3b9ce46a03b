//! Predicate domains: the atoms derived so far, in derivation order.
//!
//! A [`Domain`] stores the ground atoms of one predicate as tuples of argument symbols in
//! one flat vector (`arity` symbols per atom), found again through a hash table. An atom
//! is named by its *position* in the domain. Positions are handed out in derivation
//! order, so a semi-naive generation (gringo's generations, datafrog's `recent`) is
//! simply a range of positions: a rule evaluation that saw positions `0..seen` reads
//! the *delta* `seen..now` next time, and the atoms it derives itself (*pending*, at
//! positions `>= now`) stay invisible until its next evaluation.
//!
//! Per atom the domain keeps whether it is a *fact* (derived from facts only, hence true
//! in every answer set; facts are dropped from rule bodies) and the number of its
//! ground-program atom, assigned on demand. Numbers live in `Cell`s so that the
//! instantiator, which reads domains through shared references while it joins, can
//! number an atom the moment a ground rule mentions it.
//!
//! Atoms that a rule mentions under `not` before anything derives them (in a recursive
//! component) are *reserved*: they get a number but no position, so they are never
//! matched by positive literals; if they are derived later they keep that number.
//!
//! Invariants: `args.len() == arity * len`; the table holds exactly the positions
//! `0..len`; positions never move; a number, once assigned, never changes.

use crate::instantiate::index::{Index, Positions, hash_symbols};
use crate::ir::Sig;
use aspire_program::{Atom, Symbol};
use hashbrown::HashTable;
use std::cell::{Cell, RefCell};

/// Atoms referenced before they were derived, with their numbers.
#[derive(Default)]
struct Reserved {
    args: Vec<Symbol>,
    numbers: Vec<Atom>,
    table: HashTable<u32>,
}

/// The atoms of one predicate.
pub struct Domain {
    /// The predicate.
    pub sig: Sig,
    arity: usize,
    args: Vec<Symbol>,
    table: HashTable<u32>,
    fact: Vec<bool>,
    numbers: Vec<Cell<u32>>,
    reserved: RefCell<Reserved>,
    indexes: Vec<Index>,
}

impl std::fmt::Debug for Domain {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Domain")
            .field("sig", &self.sig)
            .field("len", &self.len())
            .field("indexes", &self.indexes)
            .finish()
    }
}

/// Identifies an index of a domain.
pub type IndexId = usize;

impl Domain {
    /// An empty domain for `sig`.
    pub fn new(sig: Sig) -> Domain {
        Domain {
            sig,
            arity: sig.arity as usize,
            args: Vec::new(),
            table: HashTable::new(),
            fact: Vec::new(),
            numbers: Vec::new(),
            reserved: RefCell::new(Reserved::default()),
            indexes: Vec::new(),
        }
    }

    /// The arity.
    #[inline]
    pub fn arity(&self) -> usize {
        self.arity
    }

    /// Number of atoms.
    #[inline]
    pub fn len(&self) -> u32 {
        self.fact.len() as u32
    }

    /// The arguments of the atom at `pos`.
    #[inline]
    pub fn args(&self, pos: u32) -> &[Symbol] {
        let b = pos as usize * self.arity;
        &self.args[b..b + self.arity]
    }

    /// The flat argument array (for indexes).
    #[inline]
    pub fn all_args(&self) -> &[Symbol] {
        &self.args
    }

    /// Whether the atom at `pos` is a fact.
    #[inline]
    pub fn is_fact(&self, pos: u32) -> bool {
        self.fact[pos as usize]
    }

    /// Marks the atom at `pos` as a fact; returns whether it was not one before.
    pub fn set_fact(&mut self, pos: u32) -> bool {
        !std::mem::replace(&mut self.fact[pos as usize], true)
    }

    /// The position of the atom with arguments `args`.
    #[inline]
    pub fn find(&self, args: &[Symbol]) -> Option<u32> {
        let hash = hash_symbols(args.iter().copied());
        let arity = self.arity;
        let all = &self.args;
        self.table
            .find(hash, |&p| {
                &all[p as usize * arity..(p as usize + 1) * arity] == args
            })
            .copied()
    }

    /// Inserts the atom with arguments `args` (a non-fact unless it exists as a fact);
    /// returns its position and whether it is new.
    pub fn insert(&mut self, args: &[Symbol]) -> (u32, bool) {
        debug_assert_eq!(args.len(), self.arity);
        let hash = hash_symbols(args.iter().copied());
        let arity = self.arity;
        let Domain {
            args: all,
            table,
            fact,
            numbers,
            reserved,
            ..
        } = self;
        if let Some(&p) = table.find(hash, |&p| {
            &all[p as usize * arity..(p as usize + 1) * arity] == args
        }) {
            return (p, false);
        }
        let pos = fact.len() as u32;
        all.extend_from_slice(args);
        fact.push(false);
        let number = Self::take_reserved(reserved.get_mut(), args, hash, arity);
        numbers.push(Cell::new(number.map_or(0, Atom::get)));
        table.insert_unique(hash, pos, |&p| {
            hash_symbols(
                all[p as usize * arity..(p as usize + 1) * arity]
                    .iter()
                    .copied(),
            )
        });
        (pos, true)
    }

    fn take_reserved(r: &mut Reserved, args: &[Symbol], hash: u64, arity: usize) -> Option<Atom> {
        if r.numbers.is_empty() {
            return None;
        }
        let Reserved {
            args: rargs,
            numbers,
            table,
        } = r;
        let entry = table
            .find_entry(hash, |&i| {
                &rargs[i as usize * arity..(i as usize + 1) * arity] == args
            })
            .ok()?;
        let (i, _) = entry.remove();
        Some(numbers[i as usize])
    }

    /// The ground-program atom of the atom at `pos`, if it has one.
    #[inline]
    pub fn number(&self, pos: u32) -> Option<Atom> {
        match self.numbers[pos as usize].get() {
            0 => None,
            n => Some(Atom::new(n)),
        }
    }

    /// The ground-program atom of the atom at `pos`, numbering it with `fresh` if needed.
    #[inline]
    pub fn number_or(&self, pos: u32, fresh: impl FnOnce() -> Atom) -> Atom {
        let cell = &self.numbers[pos as usize];
        match cell.get() {
            0 => {
                let a = fresh();
                cell.set(a.get());
                a
            }
            n => Atom::new(n),
        }
    }

    /// The number of an atom that has no position (not derived so far), reserving one
    /// with `fresh` if needed.
    pub fn reserve(&self, args: &[Symbol], fresh: impl FnOnce() -> Atom) -> Atom {
        let hash = hash_symbols(args.iter().copied());
        let arity = self.arity;
        let mut r = self.reserved.borrow_mut();
        let Reserved {
            args: rargs,
            numbers,
            table,
        } = &mut *r;
        if let Some(&i) = table.find(hash, |&i| {
            &rargs[i as usize * arity..(i as usize + 1) * arity] == args
        }) {
            return numbers[i as usize];
        }
        let i = numbers.len() as u32;
        let a = fresh();
        numbers.push(a);
        rargs.extend_from_slice(args);
        table.insert_unique(hash, i, |&i| {
            hash_symbols(
                rargs[i as usize * arity..(i as usize + 1) * arity]
                    .iter()
                    .copied(),
            )
        });
        a
    }

    /// The reserved number of an underived atom, if any.
    #[cfg(test)]
    pub fn reserved(&self, args: &[Symbol]) -> Option<Atom> {
        let r = self.reserved.borrow();
        if r.numbers.is_empty() {
            return None;
        }
        let hash = hash_symbols(args.iter().copied());
        let arity = self.arity;
        r.table
            .find(hash, |&i| {
                &r.args[i as usize * arity..(i as usize + 1) * arity] == args
            })
            .map(|&i| r.numbers[i as usize])
    }

    /// The atoms that were reserved and never derived so far, with their numbers (in
    /// reservation order).
    pub fn underived(&self) -> Vec<(Atom, Vec<Symbol>)> {
        let r = self.reserved.borrow();
        let mut live: Vec<u32> = r.table.iter().copied().collect();
        live.sort_unstable();
        let arity = self.arity;
        live.into_iter()
            .map(|i| {
                let i = i as usize;
                (r.numbers[i], r.args[i * arity..(i + 1) * arity].to_vec())
            })
            .collect()
    }

    /// The index on `positions`, created (empty) if it does not exist yet.
    pub fn index_for(&mut self, positions: &Positions) -> IndexId {
        if let Some(i) = self
            .indexes
            .iter()
            .position(|ix| ix.positions() == positions.as_slice())
        {
            return i;
        }
        self.indexes.push(Index::new(positions.clone()));
        self.indexes.len() - 1
    }

    /// Brings every index up to date with all atoms.
    pub fn update_indexes(&mut self) {
        let count = self.len();
        for ix in &mut self.indexes {
            ix.update(&self.args, self.arity, count);
        }
    }

    /// The index `id`.
    #[inline]
    pub fn get_index(&self, id: IndexId) -> &Index {
        &self.indexes[id]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aspire_base::Idx;
    use aspire_base::StrId;

    fn sig(arity: u32) -> Sig {
        Sig {
            name: StrId::from_index(0),
            arity,
            negated: false,
        }
    }

    #[test]
    fn insert_find_and_facts() {
        let mut d = Domain::new(sig(2));
        let (p0, new0) = d.insert(&[Symbol::int(1), Symbol::int(2)]);
        let (p1, new1) = d.insert(&[Symbol::int(2), Symbol::int(3)]);
        let (p2, new2) = d.insert(&[Symbol::int(1), Symbol::int(2)]);
        assert_eq!((p0, new0, p1, new1, p2, new2), (0, true, 1, true, 0, false));
        assert_eq!(d.find(&[Symbol::int(2), Symbol::int(3)]), Some(1));
        assert_eq!(d.find(&[Symbol::int(3), Symbol::int(3)]), None);
        assert!(!d.is_fact(1));
        assert!(d.set_fact(1));
        assert!(!d.set_fact(1));
        assert_eq!(d.args(1), &[Symbol::int(2), Symbol::int(3)]);
    }

    #[test]
    fn reserved_numbers_are_kept_when_derived() {
        let mut d = Domain::new(sig(1));
        let mut next = 0u32;
        let mut fresh = || {
            next += 1;
            Atom::new(next)
        };
        let a = d.reserve(&[Symbol::int(7)], &mut fresh);
        assert_eq!(d.reserve(&[Symbol::int(7)], &mut fresh), a);
        assert_eq!(d.reserved(&[Symbol::int(7)]), Some(a));
        let (p, _) = d.insert(&[Symbol::int(7)]);
        assert_eq!(d.number(p), Some(a));
        assert_eq!(d.reserved(&[Symbol::int(7)]), None);
        let (q, _) = d.insert(&[Symbol::int(8)]);
        assert_eq!(d.number(q), None);
        let b = d.number_or(q, &mut fresh);
        assert_eq!(b.get(), 2);
        assert_eq!(d.number(q), Some(b));
    }

    #[test]
    fn nullary_domain() {
        let mut d = Domain::new(sig(0));
        assert_eq!(d.insert(&[]), (0, true));
        assert_eq!(d.insert(&[]), (0, false));
        assert_eq!(d.find(&[]), Some(0));
    }

    #[test]
    fn indexes_follow_insertions() {
        let mut d = Domain::new(sig(2));
        d.insert(&[Symbol::int(1), Symbol::int(1)]);
        let ix = d.index_for(&Positions::from_slice(&[1]));
        d.insert(&[Symbol::int(2), Symbol::int(1)]);
        d.update_indexes();
        let got = d
            .get_index(ix)
            .get(&[Symbol::int(1)], d.all_args(), 2)
            .to_vec();
        assert_eq!(got, vec![0, 1]);
    }
}
