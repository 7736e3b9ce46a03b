//! The propagation fixpoint shared by one-shot and kept propagation: truths of atoms,
//! live supports, rules alive or dead, and what is left of a rule once they are known.
//!
//! [`Prop`] runs over any [`Occurrences`] (the rules each literal and head atom occurs
//! in): `super::propagate` builds compressed lists once per program, the kept layer
//! (`super::kept`) growable ones. Both read the result the same way ([`simplified`]).
//!
//! # Invariants
//! - An atom is decided at most once (`Open` → `True` or `False`), and queued when it is;
//!   [`Prop::run`] empties the queue.
//! - `supports[a]` is the number of alive rules with `a` in the head; an atom that is not
//!   open and has none is false.
//! - `open_lits[r]` counts the body literals of normal rule `r` not known true; a rule
//!   whose count reaches zero makes its single head atom true ([`Prop::fire`]).

use crate::{Atom, AtomLit, Body, HeadKind, Rule};

/// The truth of an atom known so far.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Truth {
    /// Not known yet.
    Open,
    /// In every answer set.
    True,
    /// In none.
    False,
}

/// Where each literal and atom occurs: the rules with a literal (by [`lit_index`]) in
/// their normal body, and the rules with an atom in their head. `super::propagate` builds
/// them once per program; the kept layer (`super::kept`) keeps growable lists.
pub(crate) trait Occurrences {
    fn in_body(&self, lit: usize) -> &[u32];
    fn in_head(&self, atom: usize) -> &[u32];
}

/// What propagation knows: per atom its truth and live supports, per rule whether it
/// is alive, whether it made its head true, and its body literals not known true yet.
#[derive(Clone, Debug, Default)]
pub(crate) struct Marks {
    pub(crate) truth: Vec<Truth>,
    /// The number of live rules with each atom in the head.
    pub(crate) supports: Vec<u32>,
    pub(crate) alive: Vec<bool>,
    /// Rules whose body became true and made their single head atom true.
    pub(crate) derived: Vec<bool>,
    /// The body literals of each normal rule not known true yet.
    pub(crate) open_lits: Vec<u32>,
    pub(crate) queue: Vec<Atom>,
}

impl Marks {
    /// Room for atoms below `n` and `rules` rules (new atoms open, new rules alive).
    pub(crate) fn grow(&mut self, n: usize, rules: usize) {
        if self.truth.len() < n {
            self.truth.resize(n, Truth::Open);
            self.supports.resize(n, 0);
        }
        if self.alive.len() < rules {
            self.alive.resize(rules, true);
            self.derived.resize(rules, false);
            self.open_lits.resize(rules, 0);
        }
    }
}

pub(crate) fn lit_index(l: AtomLit) -> usize {
    2 * l.atom().get() as usize + usize::from(!l.is_positive())
}

/// One propagation run over `rules` with the occurrence lists `occ`.
pub(crate) struct Prop<'a, O: Occurrences> {
    pub(crate) rules: &'a [Rule],
    pub(crate) occ: &'a O,
    /// Atoms never false for want of rules.
    pub(crate) open: &'a [bool],
    /// Rules never dropped (`None`: the facts).
    pub(crate) kept: Option<&'a [bool]>,
    pub(crate) m: &'a mut Marks,
}

impl<O: Occurrences> Prop<'_, O> {
    pub(crate) fn set(&mut self, a: Atom, t: Truth) -> bool {
        let i = a.get() as usize;
        if self.m.truth[i] != Truth::Open {
            return false;
        }
        self.m.truth[i] = t;
        self.m.queue.push(a);
        true
    }

    fn is_kept(&self, r: usize) -> bool {
        match self.kept {
            Some(k) => k[r],
            None => self.rules[r].is_fact(),
        }
    }

    /// Rule `r` can never fire: it no longer supports its head atoms.
    pub(crate) fn kill(&mut self, r: usize) {
        if !self.m.alive[r] || self.is_kept(r) {
            return;
        }
        self.retire(r);
    }

    /// [`Prop::kill`] for a rule that is kept as well (the rules of a released atom,
    /// which the kept layer retires).
    pub(crate) fn retire(&mut self, r: usize) {
        if !self.m.alive[r] {
            return;
        }
        self.m.alive[r] = false;
        for &h in &self.rules[r].head {
            let i = h.get() as usize;
            self.m.supports[i] -= 1;
            if self.m.supports[i] == 0 && !self.open[i] {
                self.set(h, Truth::False);
            }
        }
    }

    /// Makes false the atoms of `atoms` that have no live rule and are not open.
    pub(crate) fn unsupported_false(&mut self, atoms: std::ops::Range<usize>) {
        for i in atoms {
            if self.m.supports[i] == 0 && !self.open[i] {
                self.set(Atom::new(i as u32), Truth::False);
            }
        }
    }

    /// Rule `r`, alive and with no body literal left open: a normal rule makes its
    /// head true (weight bodies are left to the solver).
    pub(crate) fn fire(&mut self, r: usize) {
        let rule = &self.rules[r];
        if self.m.alive[r]
            && self.m.open_lits[r] == 0
            && rule.kind == HeadKind::Disjunctive
            && rule.head.len() == 1
            && matches!(rule.body, Body::Normal(_))
        {
            let h = rule.head[0];
            if self.set(h, Truth::True) {
                self.m.derived[r] = true;
            }
        }
    }

    /// Takes rule `r` in (its supports counted, its head and body in the occurrence
    /// lists): applies what the truths known so far say of it, all of them propagated
    /// (the queue is empty).
    pub(crate) fn add(&mut self, r: usize) {
        debug_assert!(self.m.queue.is_empty(), "add after run");
        let rule = &self.rules[r];
        let lits = match &rule.body {
            Body::Normal(ls) => &ls[..],
            Body::Weight { .. } => &[],
        };
        self.m.open_lits[r] = lits.len() as u32;
        if rule.is_fact() {
            self.set(rule.head[0], Truth::True);
            return;
        }
        if !self.m.alive[r] {
            return;
        }
        for &l in lits {
            match self.m.truth[l.atom().get() as usize] {
                Truth::Open => {}
                t if (t == Truth::True) == l.is_positive() => self.m.open_lits[r] -= 1,
                _ => {
                    self.kill(r);
                    return;
                }
            }
        }
        if rule.kind == HeadKind::Disjunctive
            && rule
                .head
                .iter()
                .any(|h| self.m.truth[h.get() as usize] == Truth::True)
        {
            self.kill(r);
            return;
        }
        self.fire(r);
    }

    /// A literal of normal body `r` became true.
    fn body_lit_true(&mut self, r: usize) {
        if !self.m.alive[r] {
            return;
        }
        self.m.open_lits[r] -= 1;
        self.fire(r);
    }

    /// Propagates the queued atoms to a fixpoint.
    pub(crate) fn run(&mut self) {
        while let Some(a) = self.m.queue.pop() {
            let t = self.m.truth[a.get() as usize];
            let (holds, fails) = match t {
                Truth::True => (a.pos(), a.neg()),
                Truth::False => (a.neg(), a.pos()),
                Truth::Open => unreachable!("only decided atoms are queued"),
            };
            let occ = self.occ;
            for &r in occ.in_body(lit_index(fails)) {
                self.kill(r as usize);
            }
            for &r in occ.in_body(lit_index(holds)) {
                self.body_lit_true(r as usize);
            }
            if t == Truth::True {
                for &r in occ.in_head(a.get() as usize) {
                    if self.rules[r as usize].kind == HeadKind::Disjunctive {
                        self.kill(r as usize);
                    }
                }
            }
        }
    }
}

/// What propagation makes of a rule.
pub(crate) enum Simplified {
    /// The rule stays as it is.
    Same,
    /// The rule is replaced.
    New(Rule),
    /// The rule is dropped.
    Gone,
}

/// What propagation `m` makes of `rule` (number `r`): kept rules stay as they are,
/// derived ones become facts, dead ones go, the others lose their true literals and
/// their choice heads' true atoms.
pub(crate) fn simplified(rule: &Rule, r: usize, kept: bool, m: &Marks) -> Simplified {
    if kept {
        return Simplified::Same;
    }
    if m.derived[r] {
        // Its head became true through it: a fact in its place.
        return Simplified::New(Rule::fact(rule.head[0]));
    }
    if !m.alive[r] {
        return Simplified::Gone;
    }
    let decided = |a: Atom| m.truth[a.get() as usize] != Truth::Open;
    // A live disjunctive rule has no true head atom.
    let head_changes = rule.kind == HeadKind::Choice
        && rule
            .head
            .iter()
            .any(|&h| m.truth[h.get() as usize] == Truth::True);
    let body_changes = match &rule.body {
        Body::Normal(ls) => ls.iter().any(|l| decided(l.atom())),
        Body::Weight { .. } => false,
    };
    if !head_changes && !body_changes {
        return Simplified::Same;
    }
    let head: Vec<Atom> = if head_changes {
        rule.head
            .iter()
            .copied()
            .filter(|&h| m.truth[h.get() as usize] != Truth::True)
            .collect()
    } else {
        rule.head.clone()
    };
    if rule.kind == HeadKind::Choice && head.is_empty() {
        return Simplified::Gone;
    }
    let body = match &rule.body {
        Body::Normal(ls) if body_changes => {
            Body::Normal(ls.iter().copied().filter(|l| !decided(l.atom())).collect())
        }
        b => b.clone(),
    };
    Simplified::New(Rule {
        kind: rule.kind,
        head,
        body,
    })
}
