//! The model M under check: its atoms, found by predicate, and numbered for the reduct.
//!
//! M is the set of *all* true atoms of a printed answer set, given by name (ground
//! terms), not by the grounder's atom numbers: the check must not depend on what the
//! grounder numbered. Atoms of the grounder's own predicates (names starting with `#`,
//! which no program can write) are not atoms of the program; the CR-rules' application
//! atoms `#appl(n)` among them are kept aside, as the applied names.
//!
//! Each atom of M gets an index, the variable `y_i` of the candidate smaller model Y in
//! the reduct (see `formula`). Atoms are kept in the order given, so that everything
//! derived from M is deterministic.
//!
//! The join looks up the true atoms of a predicate with a given value at one argument
//! position ([`Model::with_arg`]); each such index is built the first time it is
//! asked for, so a check pays only for the positions its rules bind.

use aspire_base::{HashMap, HashSet, StrId};
use aspire_program::{Symbol, SymbolRef, SymbolTable};
use std::cell::RefCell;

/// A predicate: name, arity, classical negation.
pub type Pred = (StrId, usize, bool);

/// The atoms of one predicate by the value at one argument position.
type ArgIndex = HashMap<(Pred, usize), HashMap<Symbol, Vec<Symbol>>>;

/// The atoms of M.
#[derive(Clone, Debug, Default)]
pub struct Model {
    atoms: Vec<Symbol>,
    index: HashMap<Symbol, u32>,
    by_pred: HashMap<Pred, Vec<Symbol>>,
    /// The atoms of a predicate by the value at one argument position, built on demand.
    by_arg: RefCell<ArgIndex>,
    /// The names `n` of the CR-rule application atoms `#appl(n)` that are true.
    pub applied: HashSet<Symbol>,
}

/// The name of the CR-rules' application predicate (as the engine names it).
pub const APPL: &str = "#appl";

impl Model {
    /// M from the true atoms `atoms` (duplicates ignored).
    pub fn new(atoms: &[Symbol], tab: &SymbolTable) -> Model {
        let mut m = Model::default();
        for &a in atoms {
            let SymbolRef::Fun {
                name,
                args,
                negative,
            } = tab.get(a)
            else {
                continue;
            };
            let text = tab.str(name);
            if text.starts_with('#') {
                if text == APPL && args.len() == 1 && !negative {
                    m.applied.insert(args[0]);
                }
                continue;
            }
            if m.index.contains_key(&a) {
                continue;
            }
            m.index.insert(a, m.atoms.len() as u32);
            m.atoms.push(a);
            m.by_pred
                .entry((name, args.len(), negative))
                .or_default()
                .push(a);
        }
        m
    }

    /// Whether `a` is true.
    pub fn contains(&self, a: Symbol) -> bool {
        self.index.contains_key(&a)
    }

    /// The index of a true atom.
    pub fn index(&self, a: Symbol) -> Option<u32> {
        self.index.get(&a).copied()
    }

    /// The atom of an index.
    pub fn atom(&self, i: u32) -> Symbol {
        self.atoms[i as usize]
    }

    /// The number of atoms.
    pub fn len(&self) -> usize {
        self.atoms.len()
    }

    /// Whether M is empty.
    pub fn is_empty(&self) -> bool {
        self.atoms.is_empty()
    }

    /// The atoms, in the order given.
    pub fn atoms(&self) -> &[Symbol] {
        &self.atoms
    }

    /// The true atoms of a predicate.
    pub fn of(&self, p: Pred) -> &[Symbol] {
        self.by_pred.get(&p).map_or(&[], Vec::as_slice)
    }

    /// The true atoms of predicate `p` whose argument at `pos` is `value`.
    pub fn with_arg(&self, p: Pred, pos: usize, value: Symbol, tab: &SymbolTable) -> Vec<Symbol> {
        let mut idx = self.by_arg.borrow_mut();
        let by_value = idx.entry((p, pos)).or_insert_with(|| {
            let mut m: HashMap<Symbol, Vec<Symbol>> = HashMap::default();
            for &a in self.of(p) {
                if let Some(&x) = tab.args(a).get(pos) {
                    m.entry(x).or_default().push(a);
                }
            }
            m
        });
        by_value.get(&value).cloned().unwrap_or_default()
    }
}
