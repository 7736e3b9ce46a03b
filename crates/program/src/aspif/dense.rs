//! Renumbering sparse aspif atoms densely.
//!
//! aspif names atoms by positive 32-bit integers and does not ask for them to be dense:
//! `asp 1 0 0` / `1 0 1 2147483647 0 0` / `0` is a valid program of 30 bytes with one
//! atom. Every table of the solver is indexed by atom, so taking that number as it is
//! would allocate for two billion atoms (clasp allocates for them as well, up to its
//! limit of 2^28 atoms, and beyond reports `Id out of range`).
//!
//! So when the largest atom of an input is above 2^20 and not every smaller atom
//! occurs, the reader renumbers the atoms of all its steps by rank: the i-th smallest
//! atom that occurs becomes atom i. Ranking keeps the order of atoms, so the program is
//! the same up to the names of its atoms (which aspif does not show: models are printed
//! through the output statements), and what the solver allocates is bounded by 2^20 or
//! the number of atoms the input names, whichever is larger. Across the steps of an
//! incremental input the ranking is one, so an atom keeps its meaning from step to
//! step, and each step's `atom_count` is the largest renamed atom of that step or an
//! earlier one, as the reader's invariant says.
//!
//! The decision depends on the program alone, not on how its text is laid out, and a
//! renumbered program is dense: so writing what was read and reading it again gives
//! the same program (the fuzz target checks it). A bound on the input's length would
//! not do: padding a file with blanks would change its atom numbers.

use crate::atom::{Atom, AtomLit, WeightedLit};
use crate::program::GroundProgram;
use crate::rule::Body;

/// Atoms up to this number are kept as they are, dense or not.
const KEPT: u32 = 1 << 20;

/// Renumbers the atoms of `steps` by rank if the largest is above [`KEPT`] and some
/// smaller atom does not occur.
pub(super) fn densify(steps: &mut [GroundProgram]) {
    let largest = steps.iter().map(|p| p.atom_count).max().unwrap_or(0);
    if largest <= KEPT {
        return;
    }
    let mut atoms = Vec::new();
    for p in steps.iter_mut() {
        for_each_atom(p, &mut |a| {
            atoms.push(*a);
        });
    }
    atoms.sort_unstable();
    atoms.dedup();
    if atoms.len() == largest as usize {
        return;
    }
    let rank = |a: Atom| -> Atom {
        let i = atoms.binary_search(&a).expect("every atom was collected");
        Atom::new(i as u32 + 1)
    };
    let mut seen = 0;
    for p in steps.iter_mut() {
        for_each_atom(p, &mut |a| {
            *a = rank(*a);
            seen = seen.max(a.get());
        });
        p.atom_count = seen;
    }
}

/// Calls `f` on every atom of `p`, in every statement and in the atom names.
fn for_each_atom(p: &mut GroundProgram, f: &mut dyn FnMut(&mut Atom)) {
    let lits = |ls: &mut [AtomLit], f: &mut dyn FnMut(&mut Atom)| {
        ls.iter_mut().for_each(|l| on_lit(l, f));
    };
    let weighted = |ws: &mut [WeightedLit], f: &mut dyn FnMut(&mut Atom)| {
        ws.iter_mut().for_each(|w| on_lit(&mut w.lit, f));
    };
    for r in &mut p.rules {
        r.head.iter_mut().for_each(&mut *f);
        match &mut r.body {
            Body::Normal(ls) => lits(ls, f),
            Body::Weight { lits: ws, .. } => weighted(ws, f),
        }
    }
    for m in &mut p.minimizes {
        weighted(&mut m.lits, f);
    }
    for o in &mut p.outputs {
        lits(&mut o.condition, f);
    }
    for e in &mut p.externals {
        f(&mut e.atom);
    }
    p.projections.iter_mut().flatten().for_each(&mut *f);
    lits(&mut p.assumptions, f);
    for h in &mut p.heuristics {
        f(&mut h.atom);
        lits(&mut h.condition, f);
    }
    for e in &mut p.edges {
        lits(&mut e.condition, f);
    }
    for (a, _) in &mut p.atom_names {
        f(a);
    }
}

/// Calls `f` on the atom of `l`, keeping its sign.
fn on_lit(l: &mut AtomLit, f: &mut dyn FnMut(&mut Atom)) {
    let mut a = l.atom();
    f(&mut a);
    *l = if l.is_positive() { a.pos() } else { a.neg() };
}
