//! Fact propagation: a pass over a ground program, before a solver is built from it.
//!
//! # The idea
//! A grounder instantiates a rule as soon as its positive body may be true, and drops
//! the body literals that are facts *when it emits the rule*. Facts found later (in a
//! later round of a recursive component, such as the time steps of a planning
//! encoding) and atoms that end up with no rule at all leave rules behind that cannot
//! fire, and literals that are true. A multi-shot caller that keeps every step's rules
//! has more of them: a step is grounded while later steps may still add rules for its
//! atoms (the externals), and every past step's rules stay. clasp's preprocessing
//! removes such rules; here [`propagate`] does it once, to a fixpoint:
//!
//! - an atom with no rules (and not external) is false;
//! - a rule with a false positive body literal, or a negative literal of a true atom,
//!   is dropped; so is a disjunctive rule with a true head atom (it is satisfied);
//! - true literals leave bodies; a normal rule with one head atom and a body left empty
//!   makes its head true, and becomes a fact;
//! - true atoms leave choice heads.
//!
//! External atoms are open: never false for want of rules (a later step may define
//! them, or give them a value), and the rules with one in the head stay as they are,
//! since whether an external has rules decides whether it is free.
//!
//! Each step keeps the answer sets: true atoms here are facts or derived from facts by
//! definite rules, so they are in every answer set (and in every model a minimality
//! check compares with); false atoms are in none. Weight bodies are kept as they are
//! (they still count as support for their heads). Minimize statements, assumptions,
//! heuristics and edges name atoms, which all keep their numbers.
//!
//! The cost is linear in the size of the program, and much less than the solver's
//! translation of the rules it removes; a program where nothing would change (no body
//! literal over a fact or over an atom without rules) is recognised by two plain
//! passes and used as it is.

//!
//! The passes:
//! - [`propagate`]: the program after propagation, from scratch (two passes build the
//!   occurrence lists in compressed rows);
//! - [`KeptLayer`] (`kept`): the same result for a program that grows step by step and
//!   whose external atoms change value between solver builds, keeping what holds
//!   whatever the values from one build to the next;
//! - `fixpoint`: the propagation both run, and what is left of a rule afterwards.

mod fixpoint;
mod kept;

pub use kept::{KeptLayer, LentProgram};

use crate::{Atom, Body, GroundProgram};
use fixpoint::{Marks, Occurrences, Prop, Simplified, Truth, lit_index, simplified};
use std::borrow::Cow;

/// A walk over `(key, rule)` pairs, calling its argument on each.
type Pairs<'a> = &'a dyn Fn(&mut dyn FnMut(usize, u32));

/// Lists of rule indices by key, in one array (compressed sparse rows).
struct Rows {
    start: Vec<u32>,
    items: Vec<u32>,
}

impl Rows {
    /// The rows of `pairs` (key, rule), keys below `n`; `pairs` is called twice.
    fn build(n: usize, pairs: Pairs<'_>) -> Rows {
        let mut start = vec![0u32; n + 1];
        pairs(&mut |k, _| start[k + 1] += 1);
        for i in 0..n {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut items = vec![0u32; start[n] as usize];
        pairs(&mut |k, r| {
            items[fill[k] as usize] = r;
            fill[k] += 1;
        });
        Rows { start, items }
    }

    fn row(&self, k: usize) -> &[u32] {
        &self.items[self.start[k] as usize..self.start[k + 1] as usize]
    }
}

/// The occurrence lists of one program.
struct Index {
    body: Rows,
    head: Rows,
}

impl Occurrences for Index {
    fn in_body(&self, lit: usize) -> &[u32] {
        self.body.row(lit)
    }
    fn in_head(&self, atom: usize) -> &[u32] {
        self.head.row(atom)
    }
}

/// Whether propagation would find nothing: no head atom of a rule other than a fact
/// and no body literal is over a fact, and no body literal over an atom without rules
/// (that is not external). A grounder's one-shot output is often like this; the check
/// is two plain passes over the rules, cheaper than building the occurrence lists.
/// (Otherwise propagation changes something, unless all it finds is in the rules it
/// keeps as they are; then the copy equals the input.)
fn nothing_to_do(p: &GroundProgram, open: &[bool]) -> bool {
    // 0: no rules, 1: rules, 2: a fact.
    let mut status = vec![0u8; open.len()];
    for rule in &p.rules {
        if rule.is_fact() {
            status[rule.head[0].get() as usize] = 2;
        } else {
            for &h in &rule.head {
                let s = &mut status[h.get() as usize];
                *s = (*s).max(1);
            }
        }
    }
    p.rules.iter().all(|rule| {
        let over = |a: Atom| {
            let i = a.get() as usize;
            status[i] == 2 || (status[i] == 0 && !open[i])
        };
        if rule.is_fact() {
            return true;
        }
        // A choice loses a true head atom; a disjunctive rule with one is satisfied.
        if rule.head.iter().any(|&h| status[h.get() as usize] == 2) {
            return false;
        }
        match &rule.body {
            Body::Normal(ls) => !ls.iter().any(|l| over(l.atom())),
            Body::Weight { .. } => true,
        }
    })
}

/// An empty program with everything of `p` but its rules and externals.
pub fn without_rules(p: &GroundProgram) -> GroundProgram {
    GroundProgram {
        atom_count: p.atom_count,
        minimizes: p.minimizes.clone(),
        projections: p.projections.clone(),
        assumptions: p.assumptions.clone(),
        heuristics: p.heuristics.clone(),
        edges: p.edges.clone(),
        cr_minimizes: p.cr_minimizes.clone(),
        ..GroundProgram::default()
    }
}

/// The program `p` after fact propagation (see the module doc); `p` itself when
/// propagation changes nothing. Its externals are kept and stay open (never false
/// here, whatever their value), and so do the rules with an external atom in the head.
pub fn propagate(p: &GroundProgram) -> Cow<'_, GroundProgram> {
    let n = p.atom_count as usize + 1;
    let mut open = vec![false; n];
    // An external atom is open whatever its value: a later step may give it rules or
    // another value, and the solver built from this program must follow.
    for e in &p.externals {
        open[e.atom.get() as usize] = true;
    }
    if nothing_to_do(p, &open) {
        return Cow::Borrowed(p);
    }
    let index = Index {
        body: Rows::build(2 * n, &|f| {
            for (r, rule) in p.rules.iter().enumerate() {
                if let Body::Normal(ls) = &rule.body {
                    for &l in ls {
                        f(lit_index(l), r as u32);
                    }
                }
            }
        }),
        head: Rows::build(n, &|f| {
            for (r, rule) in p.rules.iter().enumerate() {
                for &h in &rule.head {
                    f(h.get() as usize, r as u32);
                }
            }
        }),
    };
    let kept: Vec<bool> = p
        .rules
        .iter()
        .map(|rule| rule.is_fact() || rule.head.iter().any(|h| open[h.get() as usize]))
        .collect();
    let mut m = Marks::default();
    m.grow(n, p.rules.len());
    let mut st = Prop {
        rules: &p.rules,
        occ: &index,
        open: &open,
        kept: Some(&kept),
        m: &mut m,
    };
    for (r, rule) in p.rules.iter().enumerate() {
        for &h in &rule.head {
            st.m.supports[h.get() as usize] += 1;
        }
        if let Body::Normal(ls) = &rule.body {
            st.m.open_lits[r] = ls.len() as u32;
        }
        if rule.is_fact() {
            st.set(rule.head[0], Truth::True);
        }
    }
    st.unsupported_false(1..n);
    st.run();

    let mut out = without_rules(p);
    out.externals = p.externals.clone();
    out.rules = p
        .rules
        .iter()
        .enumerate()
        .filter_map(|(r, rule)| match simplified(rule, r, kept[r], &m) {
            Simplified::Same => Some(rule.clone()),
            Simplified::New(new) => Some(new),
            Simplified::Gone => None,
        })
        .collect();
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ExternalValue;

    #[test]
    fn chains_of_facts_and_atoms_without_rules() {
        // a.  b :- a.  c :- b, not d.  e :- f.  g :- not e.  {h} :- e.
        let mut p = GroundProgram::new();
        let [a, b, c, d, e, f, g, h] = [(); 8].map(|_| p.new_atom());
        p.add_fact(a);
        p.add_normal(b, vec![a.pos()]);
        p.add_normal(c, vec![b.pos(), d.neg()]);
        p.add_normal(e, vec![f.pos()]);
        p.add_normal(g, vec![e.neg()]);
        p.add_choice(vec![h], vec![e.pos()]);
        let q = propagate(&p);
        // Everything is decided: a, b, c and g are facts, the rest has no rules.
        let facts: Vec<Atom> = q
            .rules
            .iter()
            .filter(|r| r.is_fact())
            .map(|r| r.head[0])
            .collect();
        assert_eq!(facts, vec![a, b, c, g]);
        assert_eq!(q.rules.len(), 4);
    }

    #[test]
    fn externals_stay_open() {
        // #external x. [false]  y :- x.  z :- not x.
        let mut p = GroundProgram::new();
        let [x, y, z] = [(); 3].map(|_| p.new_atom());
        p.add_external(x, ExternalValue::False);
        p.add_normal(y, vec![x.pos()]);
        p.add_normal(z, vec![x.neg()]);
        let q = propagate(&p);
        assert_eq!(q.rules, p.rules);
        assert_eq!(q.externals, p.externals);
    }
}
