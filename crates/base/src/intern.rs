//! Insertion-ordered interning.
//!
//! An [`Interner<I, T>`] maps values to dense ids and back. Values are stored once in a
//! `Vec` (so ids are dense and iteration follows insertion order, which makes every
//! printed result deterministic) and looked up through a hash map from the value's hash
//! to candidate ids (so a value is stored once, not twice).
//!
//! Invariant: `get(resolve(id)) == Some(id)` for every id handed out; ids are never
//! reused or invalidated.

use crate::idx::{Idx, IndexVec};
use hashbrown::HashTable;
use std::hash::{BuildHasher, Hash};

/// Maps values of type `T` to ids of type `I`, in insertion order.
#[derive(Clone)]
pub struct Interner<I: Idx, T> {
    values: IndexVec<I, T>,
    table: HashTable<I>,
    hasher: hashbrown::DefaultHashBuilder,
}

impl<I: Idx, T: Hash + Eq> Interner<I, T> {
    /// An empty interner.
    pub fn new() -> Self {
        Interner {
            values: IndexVec::new(),
            table: HashTable::new(),
            hasher: hashbrown::DefaultHashBuilder::default(),
        }
    }

    /// The id of `value`, inserting it if it is new.
    pub fn intern(&mut self, value: T) -> I {
        self.intern_full(value).0
    }

    /// The id of `value`, and whether it was inserted by this call.
    pub fn intern_full(&mut self, value: T) -> (I, bool) {
        let hash = self.hasher.hash_one(&value);
        let values = &self.values;
        if let Some(&id) = self.table.find(hash, |&id| values[id] == value) {
            return (id, false);
        }
        (self.insert(hash, value), true)
    }

    /// Adds `value`, which is not interned yet and hashes to `hash`.
    fn insert(&mut self, hash: u64, value: T) -> I {
        let id = self.values.push(value);
        let values = &self.values;
        let hasher = &self.hasher;
        self.table
            .insert_unique(hash, id, |&id| hasher.hash_one(&values[id]));
        id
    }

    /// The id of a value given by reference, inserting a clone if it is new.
    pub fn intern_ref<Q>(&mut self, value: &Q) -> I
    where
        Q: Hash + Eq + ?Sized,
        T: std::borrow::Borrow<Q> + for<'a> From<&'a Q>,
    {
        if let Some(id) = self.get(value) {
            return id;
        }
        self.intern(T::from(value))
    }

    /// The id of the value that `key` stands for, inserting `make()` if there is none:
    /// a lookup that builds no value when it hits (an owned value may allocate).
    ///
    /// `key` must hash as the value does (`hash_one(key) == hash_one(&make())`) and
    /// `is(v)` must hold exactly for the value `make()` would build.
    pub fn intern_with<K: Hash + ?Sized>(
        &mut self,
        key: &K,
        is: impl Fn(&T) -> bool,
        make: impl FnOnce() -> T,
    ) -> I {
        let hash = self.hasher.hash_one(key);
        let values = &self.values;
        if let Some(&id) = self.table.find(hash, |&id| is(&values[id])) {
            return id;
        }
        let value = make();
        debug_assert_eq!(
            self.hasher.hash_one(&value),
            hash,
            "key hashes as the value"
        );
        self.insert(hash, value)
    }

    /// The id of `value`, if it was interned.
    pub fn get<Q>(&self, value: &Q) -> Option<I>
    where
        Q: Hash + Eq + ?Sized,
        T: std::borrow::Borrow<Q>,
    {
        let hash = self.hasher.hash_one(value);
        self.table
            .find(hash, |&id| self.values[id].borrow() == value)
            .copied()
    }

    /// The value behind `id`.
    #[inline]
    pub fn resolve(&self, id: I) -> &T {
        &self.values[id]
    }

    /// Number of interned values.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// Whether nothing was interned.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Iterates over `(id, value)` in insertion order.
    pub fn iter(&self) -> impl DoubleEndedIterator<Item = (I, &T)> + ExactSizeIterator {
        self.values.iter_enumerated()
    }
}

impl<I: Idx, T: Hash + Eq> Default for Interner<I, T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<I: Idx, T: std::fmt::Debug> std::fmt::Debug for Interner<I, T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.values.fmt(f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    crate::newtype_index! {
        struct NameId;
    }

    #[test]
    fn interning_is_stable_and_ordered() {
        let mut names: Interner<NameId, Box<str>> = Interner::new();
        let a = names.intern("a".into());
        let b = names.intern("b".into());
        assert_eq!(names.intern("a".into()), a);
        assert_eq!(names.intern_ref("b"), b);
        assert_eq!(names.get("b"), Some(b));
        assert_eq!(names.get("c"), None);
        assert_eq!(&**names.resolve(a), "a");
        let order: Vec<&str> = names.iter().map(|(_, s)| &**s).collect();
        assert_eq!(order, ["a", "b"]);
    }

    #[test]
    fn many_values() {
        let mut ints: Interner<NameId, u64> = Interner::new();
        for i in 0..10_000u64 {
            assert_eq!(ints.intern(i * 7).index(), i as usize);
        }
        for i in 0..10_000u64 {
            assert_eq!(ints.get(&(i * 7)).map(|id| id.index()), Some(i as usize));
        }
    }
}

crate::newtype_index! {
    /// An interned string: an identifier, a variable name, or a string literal's contents.
    ///
    /// The parser and the ground symbol table share one [`Strings`] table, so a function
    /// symbol's name is the same `StrId` as the identifier in the AST.
    pub struct StrId;
}

/// The string interner shared by the parser, the grounder and the symbol table.
#[derive(Clone, Debug, Default)]
pub struct Strings {
    table: Interner<StrId, Box<str>>,
}

impl Strings {
    /// An empty table.
    pub fn new() -> Strings {
        Strings::default()
    }
    /// The id of `s`, inserting it if new.
    pub fn intern(&mut self, s: &str) -> StrId {
        self.table.intern_ref(s)
    }
    /// The id of `s` if it was interned.
    pub fn get(&self, s: &str) -> Option<StrId> {
        self.table.get(s)
    }
    /// The text behind `id`.
    #[inline]
    pub fn resolve(&self, id: StrId) -> &str {
        self.table.resolve(id)
    }
    /// Number of distinct strings.
    pub fn len(&self) -> usize {
        self.table.len()
    }
    /// Whether the table is empty.
    pub fn is_empty(&self) -> bool {
        self.table.is_empty()
    }
}

#[cfg(test)]
mod string_tests {
    use super::*;

    #[test]
    fn strings_round_trip() {
        let mut s = Strings::new();
        let a = s.intern("edge");
        assert_eq!(s.intern("edge"), a);
        assert_eq!(s.resolve(a), "edge");
        assert_eq!(s.get("node"), None);
    }
}
