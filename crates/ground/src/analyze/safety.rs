//! The safety check: every variable must be bound by the body.
//!
//! A variable is *safe* if the body binds it (DESIGN.md §4.2, clingo's notion): a
//! positive literal binds the variables it can match ([`crate::instantiate::pattern`]: plain
//! occurrences, function arguments, linear terms `2*X+1`), an equality `X = t` binds a
//! side when the other side is bound, an interval `X = l..u` binds `X` once `l` and `u`
//! are bound, and an assignment aggregate `N = #count{…}` binds `N` once its other
//! global variables are. The check runs the same fixpoint the planner uses, so a rule
//! that passes can always be planned. Variables local to an aggregate element, a
//! conditional literal or a conditional disjunct must be bound by that element's
//! condition, with the rule's bound variables available.
//!
//! An unsafe rule gets one error naming every unsafe variable, in clingo's shape:
//! ```text
//! u.lp:1:1-11: error: unsafe variables in:
//!   p(X) :- q.
//! u.lp:1:3-4: note: 'X' is unsafe
//! ```

use crate::instantiate::pattern::{self, VarSet};
use crate::ir::for_each_lit_var;
use crate::ir::{Head, Lit, Rule, Term, VarId};
use aspire_syntax::ast::{CmpOp, Sign};

/// The unsafe variables of `rule`, in order of first occurrence.
pub fn unsafe_vars(rule: &Rule) -> Vec<VarId> {
    let mut bad = Vec::new();
    let bound = bind_all(&rule.body, &VarSet::new(), &mut bad);
    match &rule.head {
        Head::Disjunction(elems) => {
            for e in elems {
                let inner = bind_all(&e.cond, &bound, &mut bad);
                let inner = bind_all(&e.conj, &inner, &mut bad);
                for (_, a) in &e.lits {
                    check_terms(a.args.iter(), &inner, &mut bad);
                }
            }
        }
        h => {
            let mut terms: Vec<&Term> = Vec::new();
            match h {
                Head::Atom(a) | Head::Project(a) => terms.extend(a.args.iter()),
                Head::Choice(atoms) => atoms.iter().for_each(|a| terms.extend(a.args.iter())),
                Head::Minimize {
                    weight,
                    priority,
                    terms: ts,
                    ..
                } => {
                    terms.push(weight);
                    terms.push(priority);
                    terms.extend(ts.iter());
                }
                Head::Show(t) => terms.push(t),
                Head::External { atom, value } => {
                    terms.extend(atom.args.iter());
                    terms.push(value);
                }
                Head::Heuristic {
                    atom,
                    weight,
                    priority,
                    modifier,
                } => {
                    terms.extend(atom.args.iter());
                    terms.extend([weight, priority, modifier]);
                }
                Head::Edge { u, v } => terms.extend([u, v]),
                Head::Constraint
                | Head::Disjunction(_)
                | Head::Register { .. }
                | Head::Accumulate { .. } => {}
            }
            check_terms(terms.into_iter(), &bound, &mut bad);
        }
    }
    let mut order: Vec<VarId> = Vec::new();
    for v in bad {
        if !order.contains(&v) {
            order.push(v);
        }
    }
    order.sort_by_key(|v| v.raw());
    order
}

fn check_terms<'t>(terms: impl Iterator<Item = &'t Term>, bound: &VarSet, bad: &mut Vec<VarId>) {
    for t in terms {
        t.for_each_var(&mut |v| {
            if !bound.contains(v) {
                bad.push(v);
            }
        });
    }
}

/// The variables that `lits` bind (starting from nothing).
pub fn bound_by(lits: &[Lit]) -> VarSet {
    bind_all(lits, &VarSet::new(), &mut Vec::new())
}

/// The variables bound after `lits`, starting from `start`.
pub fn bound_from(lits: &[Lit], start: &VarSet) -> VarSet {
    bind_all(lits, start, &mut Vec::new())
}

/// Binds what `lits` can bind starting from `start`; records the variables of
/// literals that can never be evaluated, and checks nested elements.
fn bind_all(lits: &[Lit], start: &VarSet, bad: &mut Vec<VarId>) -> VarSet {
    let mut bound = start.clone();
    let mut done = vec![false; lits.len()];
    let mut progress = true;
    while progress {
        progress = false;
        for (i, lit) in lits.iter().enumerate() {
            if !done[i] && step(lit, &mut bound) {
                done[i] = true;
                progress = true;
            }
        }
    }
    for (i, lit) in lits.iter().enumerate() {
        if !done[i] {
            // An aggregate or conditional literal that cannot be evaluated blames its
            // global variables (its local ones are checked once it can).
            match lit {
                Lit::Agg(a) => bad.extend(a.globals.iter().filter(|&&v| !bound.contains(v))),
                Lit::Cond(c) => bad.extend(c.globals.iter().filter(|&&v| !bound.contains(v))),
                _ => for_each_lit_var(lit, &mut |v| {
                    if !bound.contains(v) {
                        bad.push(v);
                    }
                }),
            }
            continue;
        }
        // The literal was evaluable: check its elements' local variables.
        match lit {
            Lit::Agg(a) => {
                for e in &a.elems {
                    let inner = bind_all(&e.cond, &bound, bad);
                    check_terms(e.terms.iter(), &inner, bad);
                }
            }
            Lit::Cond(c) => {
                let inner = bind_all(&c.cond, &bound, bad);
                for (l, ext) in &c.alts {
                    let mut lits = vec![l.clone()];
                    lits.extend(ext.iter().cloned());
                    bind_all(&lits, &inner, bad);
                }
            }
            _ => {}
        }
    }
    bound
}

/// Whether `lit` can be evaluated with `bound`; if so, adds what it binds.
fn step(lit: &Lit, bound: &mut VarSet) -> bool {
    match lit {
        Lit::Bool(_) => true,
        Lit::Atom { sign, atom, .. } => {
            if *sign != Sign::Pos {
                return atom.args.iter().all(|a| bound.covers(a));
            }
            let mut trial = bound.clone();
            for a in &atom.args {
                if !trial.covers(a) && pattern::compile(a, &mut trial).is_none() {
                    return false;
                }
            }
            *bound = trial;
            true
        }
        Lit::Cmp { op, lhs, rhs, .. } => {
            let (cl, cr) = (bound.covers(lhs), bound.covers(rhs));
            if cl && cr {
                return true;
            }
            if *op != CmpOp::Eq || (!cl && !cr) {
                return false;
            }
            let side = if cl { rhs } else { lhs };
            pattern::compile(side, bound).is_some()
        }
        Lit::Range { lhs, lo, hi, .. } => {
            if !(bound.covers(lo) && bound.covers(hi)) {
                return false;
            }
            bound.covers(lhs) || pattern::compile(lhs, bound).is_some()
        }
        Lit::Agg(a) => {
            let unbound: Vec<VarId> = a
                .globals
                .iter()
                .copied()
                .filter(|&g| !bound.contains(g))
                .collect();
            if unbound.is_empty() {
                return true;
            }
            if a.sign != Sign::Pos {
                return false;
            }
            // An assignment through an `=` guard holding all unbound globals, none of
            // which occurs in an element or another guard.
            for (gi, g) in a.guards.iter().enumerate() {
                if g.op != CmpOp::Eq {
                    continue;
                }
                let mut in_guard = true;
                for &u in &unbound {
                    let mut found = false;
                    g.term.for_each_var(&mut |w| found |= w == u);
                    in_guard &= found;
                }
                if !in_guard {
                    continue;
                }
                let elsewhere = a.guards.iter().enumerate().any(|(gj, h)| {
                    let mut found = false;
                    if gj != gi {
                        h.term.for_each_var(&mut |w| found |= unbound.contains(&w));
                    }
                    found
                }) || a.elems.iter().any(|e| {
                    let mut found = false;
                    e.terms
                        .iter()
                        .for_each(|t| t.for_each_var(&mut |w| found |= unbound.contains(&w)));
                    e.cond
                        .iter()
                        .for_each(|l| for_each_lit_var(l, &mut |w| found |= unbound.contains(&w)));
                    found
                });
                if !elsewhere && pattern::compile(&g.term, bound).is_some() {
                    return true;
                }
            }
            false
        }
        Lit::Cond(c) => c.globals.iter().all(|&g| bound.contains(g)),
    }
}

#[cfg(test)]
mod tests {
    use super::unsafe_vars;
    use crate::testutil::lower;

    fn unsafe_names(text: &str) -> Vec<Vec<String>> {
        let l = lower(text);
        l.rules
            .iter()
            .map(|r| {
                unsafe_vars(r)
                    .into_iter()
                    .map(|v| l.symbols.str(r.vars[v.raw() as usize].0).to_string())
                    .collect()
            })
            .collect()
    }

    #[test]
    fn binders_and_non_binders() {
        assert_eq!(unsafe_names("p(X) :- q(X+1)."), vec![Vec::<String>::new()]);
        assert_eq!(unsafe_names("p(X) :- q(X*X)."), vec![vec!["X".to_string()]]);
        assert_eq!(
            unsafe_names("p(Y) :- q(X), Y = X+1."),
            vec![Vec::<String>::new()]
        );
        assert_eq!(unsafe_names("p(X) :- X < 3."), vec![vec!["X".to_string()]]);
        assert_eq!(
            unsafe_names("p(X) :- X = 1..3."),
            vec![Vec::<String>::new()]
        );
        assert_eq!(
            unsafe_names("r(Y,Z) :- not s(Y)."),
            vec![vec!["Y".to_string(), "Z".to_string()]]
        );
    }

    #[test]
    fn aggregates_bind_assignments_and_check_elements() {
        assert_eq!(
            unsafe_names("n(N) :- N = #count { X : p(X) }."),
            vec![Vec::<String>::new()]
        );
        assert_eq!(
            unsafe_names("a :- #count { X : p(Y) } > 1."),
            vec![vec!["X".to_string()]]
        );
        assert_eq!(
            unsafe_names("a(Z) :- #count { X : p(X) } > Z."),
            vec![vec!["Z".to_string()]]
        );
    }
}
