//! Kept fact propagation: [`super::propagate`] for a program that grows step by step,
//! without starting from scratch at every solver build.
//!
//! # The idea
//! A multi-shot caller that builds a fresh solver for the union of its steps at every
//! solve call (the engine's cumulative control) would run propagation from scratch at
//! every build: a pass over every rule with occurrence lists built anew. But such a
//! program only grows, and most of what propagation finds at step k it found at step
//! k-1 already (in the AIA agent's steps, the history fixes the past, and the past
//! keeps its rules). [`KeptLayer`] keeps what is known *whatever the externals' values*
//! from one build to the next, and each build starts from a copy of it:
//!
//! - the kept layer: facts and what definite rules derive from them are true; an atom
//!   that is not external and has no live rule is false (a released atom too); the
//!   rules these truths defeat are dead. It follows each grounding step (new rules are
//!   matched against the truths known, new atoms without rules are false), each
//!   release (the atom is false, its rules are retired) and each closed definition
//!   (the atom is no longer external), all of which only add truths;
//! - per build ([`KeptLayer::lend`]): the external values on top of a copy of the kept
//!   layer (`True` a fact, `Free` without rules open, `Free` with rules a choice,
//!   `False` and no rules false), propagated to a fixpoint; the output is the program
//!   [`super::propagate`] makes of the live program with the values' rules, as a set of
//!   rules (the fixpoint does not depend on the order in which truths are found, but
//!   which rule of an atom made it true, and so where its fact stands, may; a test
//!   compares the two). The rules it leaves as they are are moved out of the live
//!   program for the solver's build and moved back after ([`LentProgram`]).
//!
//! What would take a truth back (a rule for an atom the kept layer made false, an
//! external declared over such an atom, the release of a true atom) makes the kept
//! layer *stale*; the next build rebuilds it from the live rules, as
//! [`KeptLayer::rebuild`] does at the first one.
//!
//! The occurrence lists grow with the rules (one short list per literal and per head
//! atom); released rules stay in place as *retired* rules (the caller compacts its rule
//! vector now and then and rebuilds the kept layer then).

use super::fixpoint::{Marks, Occurrences, Prop, Simplified, Truth, lit_index, simplified};
use crate::{Atom, Body, External, ExternalValue, GroundProgram, HeadKind, Rule};
use smallvec::SmallVec;

type List = SmallVec<[u32; 4]>;

/// Growable occurrence lists.
#[derive(Debug, Default)]
struct Lists {
    body: Vec<List>,
    head: Vec<List>,
}

impl Occurrences for Lists {
    fn in_body(&self, lit: usize) -> &[u32] {
        &self.body[lit]
    }
    fn in_head(&self, atom: usize) -> &[u32] {
        &self.head[atom]
    }
}

/// The kept layer of fact propagation over a growing program (see the module doc).
#[derive(Debug, Default)]
pub struct KeptLayer {
    lists: Lists,
    /// Atoms declared external and not released (never false for want of rules here).
    external: Vec<bool>,
    /// What is known; its rule marks cover the rules taken in so far (a prefix of the
    /// caller's rule vector).
    marks: Marks,
    /// The atoms taken in so far (below it, an atom that is not external and has no
    /// rule is false).
    atoms: usize,
    /// The rules that may reach a solver: those alive or derived in the kept layer at
    /// the last [`KeptLayer::sift`], and every rule taken in since, in increasing order. A
    /// rule dead in the kept layer stays dead in every call's copy (the values only
    /// add truths), so [`KeptLayer::lend`] looks at these alone.
    candidates: Vec<u32>,
    /// Whether something took a truth back since the last rebuild.
    stale: bool,
    /// How many times the kept layer was built from all live rules.
    rebuilds: u32,
}

impl KeptLayer {
    /// A kept layer to be built at the first solve call.
    pub fn new() -> KeptLayer {
        KeptLayer {
            stale: true,
            ..KeptLayer::default()
        }
    }

    /// Whether the next build rebuilds the kept layer (see the module doc).
    pub fn is_stale(&self) -> bool {
        self.stale
    }

    /// How many times the kept layer was built from all live rules.
    pub fn rebuilds(&self) -> u32 {
        self.rebuilds
    }

    /// Forget everything: the next solve call rebuilds.
    pub fn make_stale(&mut self) {
        self.stale = true;
    }

    fn grow(&mut self, atoms: usize, rules: usize) {
        if self.external.len() < atoms {
            self.external.resize(atoms, false);
            self.lists.head.resize_with(atoms, List::new);
            self.lists.body.resize_with(2 * atoms, List::new);
        }
        self.marks.grow(atoms, rules);
    }

    fn prop<'a>(&'a mut self, rules: &'a [Rule]) -> Prop<'a, Lists> {
        Prop {
            rules,
            occ: &self.lists,
            open: &self.external,
            kept: None,
            m: &mut self.marks,
        }
    }

    /// Builds the kept layer from `rules` (the retired ones skipped) and the externals
    /// `external` (by atom).
    pub fn rebuild(&mut self, atoms: usize, rules: &[Rule], retired: &[bool], external: &[bool]) {
        *self = KeptLayer {
            rebuilds: self.rebuilds + 1,
            ..KeptLayer::default()
        };
        self.grow(atoms, rules.len());
        self.external[..external.len()].copy_from_slice(external);
        for (r, retired) in retired.iter().enumerate() {
            if *retired {
                self.marks.alive[r] = false;
            }
        }
        self.take(0, atoms, rules, retired);
    }

    /// Takes in the rules from `from` on and the atoms below `atoms` (the marks are
    /// grown already).
    fn take(&mut self, from: usize, atoms: usize, rules: &[Rule], retired: &[bool]) {
        let is_new = |r: usize| !retired.get(r).copied().unwrap_or(false);
        // First the supports of all new rules, so that none of their head atoms is
        // found false on the way (an atom found false before is another matter).
        for (r, rule) in rules.iter().enumerate().skip(from) {
            if !is_new(r) {
                continue;
            }
            for &h in &rule.head {
                let i = h.get() as usize;
                if self.marks.truth[i] == Truth::False {
                    // A rule for an atom found false.
                    self.stale = true;
                    return;
                }
                self.marks.supports[i] += 1;
                self.lists.head[i].push(r as u32);
            }
        }
        // Then each rule's body: a truth propagated before it is in the lists is
        // applied by `add`, one propagated after reaches it through them.
        for (r, rule) in rules.iter().enumerate().skip(from) {
            if !is_new(r) {
                continue;
            }
            self.candidates.push(r as u32);
            if let Body::Normal(ls) = &rule.body {
                for &l in ls {
                    self.lists.body[lit_index(l)].push(r as u32);
                }
            }
            let mut p = self.prop(rules);
            p.add(r);
            p.run();
        }
        let old_atoms = self.atoms;
        self.atoms = atoms;
        let mut p = self.prop(rules);
        p.unsupported_false(old_atoms.max(1)..atoms);
        p.run();
    }

    /// Takes in a grounding step: `rules` is the caller's rule vector with the step's
    /// rules at its end (its external declarations went to [`KeptLayer::declare`]).
    pub fn append(&mut self, atoms: usize, rules: &[Rule]) {
        if self.stale {
            return;
        }
        let from = self.marks.alive.len();
        self.grow(atoms, rules.len());
        self.take(from, atoms, rules, &[]);
    }

    /// Drops from the candidates the rules the kept layer found dead.
    pub fn sift(&mut self) {
        let m = &self.marks;
        self.candidates
            .retain(|&r| m.alive[r as usize] || m.derived[r as usize]);
    }

    /// `atom` is external (declared, or given a value).
    pub fn declare(&mut self, atom: Atom) {
        let i = atom.get() as usize;
        if self.stale || self.external.get(i) == Some(&true) {
            return;
        }
        self.grow(i + 1, 0);
        if self.marks.truth[i] == Truth::False {
            self.stale = true;
        }
        self.external[i] = true;
    }

    /// `atom` is no longer external (its definition is closed): false if it has no
    /// rule.
    pub fn close(&mut self, rules: &[Rule], atom: Atom) {
        let i = atom.get() as usize;
        if self.stale || i >= self.external.len() {
            return;
        }
        self.external[i] = false;
        let mut p = self.prop(rules);
        if p.m.supports[i] == 0 {
            p.set(atom, Truth::False);
        }
        p.run();
    }

    /// Whether releasing `atom` keeps the kept layer (it is not true there); the
    /// release then goes through [`KeptLayer::release`], [`KeptLayer::retire`] and
    /// [`KeptLayer::changed`].
    pub fn can_release(&self, atom: Atom) -> bool {
        !self.stale && self.marks.truth.get(atom.get() as usize) != Some(&Truth::True)
    }

    /// `atom` is released: false for good, before anything else (so that no rule
    /// makes it true on the way). Returns the rules that mention it in their head or
    /// positive body, for the caller to retire or change.
    pub fn release(&mut self, rules: &[Rule], atom: Atom) -> Vec<u32> {
        let i = atom.get() as usize;
        if i >= self.external.len() {
            // An atom the kept layer has not seen: it has no rules, and is not
            // external, so it is false when it is taken in.
            return Vec::new();
        }
        let mut rs: Vec<u32> = self.lists.head[i]
            .iter()
            .chain(&self.lists.body[lit_index(atom.pos())])
            .copied()
            .collect();
        rs.sort_unstable();
        rs.dedup();
        self.external[i] = false;
        let mut p = self.prop(rules);
        p.set(atom, Truth::False);
        p.run();
        self.lists.head[i] = List::new();
        self.lists.body[lit_index(atom.pos())] = List::new();
        rs
    }

    /// Rule `r` of `rules` is gone (retired by a release).
    pub fn retire(&mut self, rules: &[Rule], r: usize) {
        let mut p = self.prop(rules);
        p.retire(r);
        p.run();
    }

    /// Rule `r` lost `atom` from its head (the release of `atom`).
    pub fn changed(&mut self, rules: &[Rule], r: usize, atom: Atom) {
        if self.marks.alive[r] {
            self.marks.supports[atom.get() as usize] -= 1;
        }
        let mut p = self.prop(rules);
        p.fire(r);
        p.run();
    }

    /// The solver's program for `live` (its rules those taken in, retired ones marked
    /// in `retired`) with the external values `values` (sorted by atom) and `rules_of`
    /// (the number of live rules of each atom): the live program with the values'
    /// rules after fact propagation, as [`super::propagate`] makes it. The
    /// rules it leaves as they are, the minimize statements and the directives are
    /// moved out of `live` (not copied) until [`LentProgram::give_back`].
    pub fn lend(
        &self,
        live: &mut GroundProgram,
        retired: &[bool],
        values: &[External],
        rules_of: &[u32],
    ) -> LentProgram {
        debug_assert!(!self.stale && self.marks.alive.len() == live.rules.len());
        let n = self.external.len();
        let mut m = self.marks.clone();
        let mut open = vec![false; n];
        let mut out = GroundProgram {
            atom_count: live.atom_count,
            minimizes: std::mem::take(&mut live.minimizes),
            projections: live.projections.take(),
            assumptions: std::mem::take(&mut live.assumptions),
            heuristics: std::mem::take(&mut live.heuristics),
            edges: std::mem::take(&mut live.edges),
            cr_minimizes: std::mem::take(&mut live.cr_minimizes),
            ..GroundProgram::default()
        };
        // An external is defined by its rules (if any) plus the rule of its value:
        // `True` a fact, `Free` a choice, `False` nothing.
        let mut extra = Vec::new();
        for &External { atom: a, value: v } in values {
            match v {
                ExternalValue::True => extra.push(Rule::fact(a)),
                ExternalValue::Free if rules_of[a.get() as usize] == 0 => {
                    open[a.get() as usize] = true;
                    out.externals.push(External { atom: a, value: v });
                }
                ExternalValue::Free => extra.push(Rule::choice(vec![a], Vec::new())),
                ExternalValue::False | ExternalValue::Release => {}
            }
        }
        let mut p = Prop {
            rules: &live.rules,
            occ: &self.lists,
            open: &open,
            kept: None,
            m: &mut m,
        };
        for rule in &extra {
            let h = rule.head[0];
            p.m.supports[h.get() as usize] += 1;
            if rule.is_fact() {
                p.set(h, Truth::True);
            }
        }
        p.unsupported_false(1..n);
        p.run();
        // At most every candidate goes to the solver's program (room made once: the
        // vectors would otherwise be copied as they grow, at every call).
        out.rules.reserve(self.candidates.len() + extra.len());
        let mut moved = Vec::with_capacity(self.candidates.len());
        for &r in &self.candidates {
            let r = r as usize;
            if retired.get(r).copied().unwrap_or(false) {
                continue;
            }
            let rule = &mut live.rules[r];
            match simplified(rule, r, rule.is_fact(), &m) {
                Simplified::Same => {
                    moved.push((r as u32, out.rules.len() as u32));
                    out.rules.push(std::mem::replace(rule, placeholder()));
                }
                Simplified::New(new) => out.rules.push(new),
                Simplified::Gone => {}
            }
        }
        // The values' rules: facts stay, a choice loses a true atom.
        for rule in extra {
            if rule.is_fact() || m.truth[rule.head[0].get() as usize] != Truth::True {
                out.rules.push(rule);
            }
        }
        LentProgram {
            program: out,
            moved,
        }
    }
}

/// A rule that takes no memory, in the place of a lent one.
fn placeholder() -> Rule {
    Rule {
        kind: HeadKind::Choice,
        head: Vec::new(),
        body: Body::Normal(Vec::new()),
    }
}

/// A solver's program with parts moved out of the live program ([`KeptLayer::lend`]).
pub struct LentProgram {
    /// The program to build the solver from.
    pub program: GroundProgram,
    /// `(live index, program index)` of each rule moved out of the live program.
    moved: Vec<(u32, u32)>,
}

impl LentProgram {
    /// Moves the lent parts back into `live`.
    pub fn give_back(mut self, live: &mut GroundProgram) {
        for (r, o) in self.moved {
            live.rules[r as usize] =
                std::mem::replace(&mut self.program.rules[o as usize], placeholder());
        }
        live.minimizes = self.program.minimizes;
        live.projections = self.program.projections;
        live.assumptions = self.program.assumptions;
        live.heuristics = self.program.heuristics;
        live.edges = self.program.edges;
        live.cr_minimizes = self.program.cr_minimizes;
    }
}
