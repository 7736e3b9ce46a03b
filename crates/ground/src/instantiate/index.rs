//! Hash indexes on the bound argument positions of a predicate.
//!
//! When a body literal `p(X, Y)` is joined with `X` already bound, the instantiator looks
//! up the atoms of `p` whose first argument equals the value of `X`: the index of `p`
//! with adornment `bf` (bound, free). An [`Index`] maps the values at its bound positions
//! to the list of atom positions (in the predicate's [`Domain`](crate::instantiate::domain::Domain))
//! that carry those values. Indexes are built on demand, the first time a plan needs an
//! adornment, and are brought up to date incrementally before each use
//! ([`Index::update`]), since domains only grow.
//!
//! Invariants:
//! - every bucket lists atom positions in increasing order; as positions are handed out
//!   in derivation order, the atoms of one semi-naive generation form a contiguous run
//!   in every bucket, found by binary search ([`Index::range`]);
//! - atoms `0..upto` of the domain are indexed, no others;
//! - a bucket's `repr` is one of its atoms, used to compare keys without storing them.

use aspire_program::Symbol;
use hashbrown::HashTable;
use smallvec::SmallVec;

/// Hashes a tuple of symbols (deterministically; symbols are plain 64-bit handles).
#[inline]
pub fn hash_symbols(values: impl IntoIterator<Item = Symbol>) -> u64 {
    let mut h: u64 = 0x243F_6A88_85A3_08D3;
    for v in values {
        h = folded_multiply(h ^ v.to_bits(), 0x9E37_79B9_7F4A_7C15);
    }
    h
}

#[inline]
fn folded_multiply(a: u64, b: u64) -> u64 {
    let full = (a as u128).wrapping_mul(b as u128);
    (full as u64) ^ ((full >> 64) as u64)
}

/// Bound argument positions, ascending (an adornment: `[0]` is `bf` for arity 2).
pub type Positions = SmallVec<[u8; 4]>;

struct Bucket {
    /// An atom of the bucket (its values at the bound positions are the key).
    repr: u32,
    /// The atoms with this key, ascending.
    atoms: SmallVec<[u32; 4]>,
}

/// An index of one domain on a set of bound positions.
pub struct Index {
    positions: Positions,
    table: HashTable<u32>,
    buckets: Vec<Bucket>,
    upto: u32,
}

impl std::fmt::Debug for Index {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Index")
            .field("positions", &self.positions)
            .field("buckets", &self.buckets.len())
            .field("upto", &self.upto)
            .finish()
    }
}

impl Index {
    /// An empty index on `positions`.
    pub fn new(positions: Positions) -> Index {
        Index {
            positions,
            table: HashTable::new(),
            buckets: Vec::new(),
            upto: 0,
        }
    }

    /// The bound positions.
    pub fn positions(&self) -> &[u8] {
        &self.positions
    }

    /// Indexes atoms `upto..count` of a domain whose flat argument array is `args`
    /// (`arity` values per atom).
    pub fn update(&mut self, args: &[Symbol], arity: usize, count: u32) {
        let Index {
            positions,
            table,
            buckets,
            upto,
        } = self;
        for atom in *upto..count {
            let base = atom as usize * arity;
            let hash = hash_symbols(positions.iter().map(|&p| args[base + p as usize]));
            let same = |&b: &u32| {
                let rb = buckets[b as usize].repr as usize * arity;
                positions
                    .iter()
                    .all(|&p| args[rb + p as usize] == args[base + p as usize])
            };
            match table.find(hash, same) {
                Some(&b) => buckets[b as usize].atoms.push(atom),
                None => {
                    let b = buckets.len() as u32;
                    let mut atoms = SmallVec::new();
                    atoms.push(atom);
                    buckets.push(Bucket { repr: atom, atoms });
                    table.insert_unique(hash, b, |&b| {
                        let rb = buckets[b as usize].repr as usize * arity;
                        hash_symbols(positions.iter().map(|&p| args[rb + p as usize]))
                    });
                }
            }
        }
        *upto = count;
    }

    /// The atoms whose values at the bound positions are `key` (in position order).
    pub fn get(&self, key: &[Symbol], args: &[Symbol], arity: usize) -> &[u32] {
        debug_assert_eq!(key.len(), self.positions.len());
        let hash = hash_symbols(key.iter().copied());
        let found = self.table.find(hash, |&b| {
            let rb = self.buckets[b as usize].repr as usize * arity;
            self.positions
                .iter()
                .zip(key)
                .all(|(&p, &k)| args[rb + p as usize] == k)
        });
        match found {
            Some(&b) => &self.buckets[b as usize].atoms,
            None => &[],
        }
    }

    /// The atoms `lo <= a < hi` of a bucket returned by [`Index::get`].
    #[inline]
    pub fn range(atoms: &[u32], lo: u32, hi: u32) -> &[u32] {
        let start = if lo == 0 {
            0
        } else {
            atoms.partition_point(|&a| a < lo)
        };
        let end = match atoms.last() {
            Some(&last) if last < hi => atoms.len(),
            _ => atoms.partition_point(|&a| a < hi),
        };
        &atoms[start..end.max(start)]
    }

    /// Number of distinct keys.
    #[cfg(test)]
    pub fn key_count(&self) -> usize {
        self.buckets.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_groups_by_key_and_ranges() {
        // p(1,a), p(2,b), p(1,c), p(1,d): arity 2, index on position 0.
        let a = Symbol::int(10);
        let args = vec![
            Symbol::int(1),
            a,
            Symbol::int(2),
            a,
            Symbol::int(1),
            a,
            Symbol::int(1),
            a,
        ];
        let mut idx = Index::new(SmallVec::from_slice(&[0]));
        idx.update(&args, 2, 3);
        assert_eq!(idx.get(&[Symbol::int(1)], &args, 2), &[0, 2]);
        idx.update(&args, 2, 4);
        let all = idx.get(&[Symbol::int(1)], &args, 2);
        assert_eq!(all, &[0, 2, 3]);
        assert_eq!(Index::range(all, 1, 3), &[2]);
        assert_eq!(Index::range(all, 0, 4), &[0, 2, 3]);
        assert_eq!(Index::range(all, 3, 3), &[] as &[u32]);
        assert_eq!(idx.get(&[Symbol::int(3)], &args, 2), &[] as &[u32]);
        assert_eq!(idx.key_count(), 2);
    }

    #[test]
    fn hashes_spread_integers() {
        // Integers differ only in their high bits; the hash must still differ in the low
        // bits that pick a bucket.
        let low: std::collections::BTreeSet<u64> = (0..64)
            .map(|i| hash_symbols([Symbol::int(i)]) & 63)
            .collect();
        assert!(low.len() > 30, "{}", low.len());
    }
}
