//! Symbolic atoms: the ground atoms a control knows by name, each with its literal and
//! whether it is a fact or an external (clingo's `Control.symbolic_atoms`).
//!
//! The names come from the ground program's atom table (`GroundProgram::atom_names`,
//! sorted by atom), so the atoms are listed in atom order, and a lookup by symbol is the
//! control's index from symbols to atoms. The grounder's own atoms (names starting with
//! `#`, which no program can write) are not symbolic atoms. Whether an atom is a fact
//! and whether it is external is recorded as each grounding step (or backend program)
//! is taken in: a fact is an atom with a rule `a.`, an external one declared by
//! `#external` (or the backend) and not released since.
//!
//! The grounder numbers a fact only when something refers to it, unless
//! `Options::ground.emit_all_facts` is set: a control that lists *every* atom, facts
//! included (as clingo does), sets it before the first ground call. The Python module
//! does.

use crate::control::Control;
use aspire_program::{Atom, AtomLit, Symbol, SymbolRef};

/// One symbolic atom: an atom of the program with its name.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct SymbolicAtom {
    /// The atom's name.
    pub symbol: Symbol,
    /// The atom.
    pub atom: Atom,
    /// Whether the grounder made it a fact.
    pub is_fact: bool,
    /// Whether it is external (declared so and not released).
    pub is_external: bool,
}

impl SymbolicAtom {
    /// The atom's literal, as assumptions and the backend take it.
    pub fn literal(&self) -> AtomLit {
        self.atom.pos()
    }
}

/// The symbolic atoms of a control (see the module documentation), from
/// [`Control::symbolic_atoms`].
///
/// # Example
/// ```
/// use aspire_engine::{Control, Options};
/// let mut options = Options::default();
/// options.ground.emit_all_facts = true; // list facts too, as clingo does
/// let mut ctl = Control::new(options);
/// ctl.add("base", &[], "p(1). { p(2) }. #external q.").expect("parses");
/// ctl.ground().expect("grounds");
/// let atoms = ctl.symbolic_atoms();
/// let mut p: Vec<String> = atoms
///     .by_signature("p", 1, true)
///     .map(|a| format!("{} fact={}", ctl.symbols().to_string(a.symbol), a.is_fact))
///     .collect();
/// p.sort(); // atoms are listed in atom order
/// assert_eq!(p, ["p(1) fact=true", "p(2) fact=false"]);
/// let q = ctl.symbols_mut().constant_str("q", false);
/// assert!(ctl.symbolic_atoms().get(q).expect("q is an atom").is_external);
/// ```
#[derive(Copy, Clone)]
pub struct SymbolicAtoms<'a> {
    ctl: &'a Control,
}

impl std::fmt::Debug for SymbolicAtoms<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SymbolicAtoms").finish_non_exhaustive()
    }
}

impl<'a> SymbolicAtoms<'a> {
    fn atom(&self, atom: Atom, symbol: Symbol) -> SymbolicAtom {
        let kinds = &self.ctl.atom_kinds;
        SymbolicAtom {
            symbol,
            atom,
            is_fact: kinds.is_fact(atom),
            is_external: kinds.is_external(atom),
        }
    }

    /// Whether `symbol` is a name the program may write (not one of the grounder's own).
    fn public(&self, symbol: Symbol) -> bool {
        match self.ctl.symbols.get(symbol) {
            SymbolRef::Fun { name, .. } => !self.ctl.symbols.str(name).starts_with('#'),
            _ => true,
        }
    }

    /// Every symbolic atom, in atom order.
    pub fn iter(&self) -> impl Iterator<Item = SymbolicAtom> + 'a {
        let this = *self;
        self.ctl
            .program
            .atom_names
            .iter()
            .filter(move |&&(_, s)| this.public(s))
            .map(move |&(a, s)| this.atom(a, s))
    }

    /// The symbolic atoms of the predicate `name/arity` (classically negated ones when
    /// `positive` is false), in atom order.
    pub fn by_signature(
        &self,
        name: &str,
        arity: usize,
        positive: bool,
    ) -> impl Iterator<Item = SymbolicAtom> + 'a {
        let table = &self.ctl.symbols;
        let wanted = table.strings().get(name);
        self.iter().filter(move |a| {
            wanted.is_some() && table.signature(a.symbol) == wanted.map(|n| (n, arity, !positive))
        })
    }

    /// The signatures `(name, arity, positive)` of the symbolic atoms, each once, in
    /// the order of their first atom.
    pub fn signatures(&self) -> Vec<(String, usize, bool)> {
        let table = &self.ctl.symbols;
        let mut seen = aspire_base::HashSet::default();
        let mut out = Vec::new();
        for a in self.iter() {
            if let Some((name, arity, negative)) = table.signature(a.symbol)
                && seen.insert((name, arity, negative))
            {
                out.push((table.str(name).to_string(), arity, !negative));
            }
        }
        out
    }

    /// The symbolic atom named `symbol`, if there is one.
    pub fn get(&self, symbol: Symbol) -> Option<SymbolicAtom> {
        let atom = self.ctl.atom_of(symbol)?;
        self.public(symbol).then(|| self.atom(atom, symbol))
    }

    /// The number of symbolic atoms.
    pub fn len(&self) -> usize {
        self.iter().count()
    }

    /// Whether there are no symbolic atoms.
    pub fn is_empty(&self) -> bool {
        self.iter().next().is_none()
    }
}

impl Control {
    /// The symbolic atoms: every named atom grounded so far (see [`SymbolicAtoms`]).
    pub fn symbolic_atoms(&self) -> SymbolicAtoms<'_> {
        SymbolicAtoms { ctl: self }
    }

    /// Whether `atom` is a fact of the program (see [`SymbolicAtoms`]).
    pub fn is_fact(&self, atom: Atom) -> bool {
        self.atom_kinds.is_fact(atom)
    }

    /// Whether `atom` is external (declared so and not released).
    pub fn is_external(&self, atom: Atom) -> bool {
        self.atom_kinds.is_external(atom)
    }
}
