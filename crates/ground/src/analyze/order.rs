//! The order of instantiation: gringo's dependency analysis over statements.
//!
//! Which literals the grounder can decide depends on what is complete when a rule is
//! instantiated, so aspire orders its rules as gringo does (`Dependency::analyze` in
//! gringo's `ground/dependency.hh`; Kaminski & Schaub, "On the foundations of grounding
//! in ASP", TPLP 2023, section 5):
//!
//! 1. the nodes are the statements: one per rule, the element rules of one choice or
//!    head aggregate together, and the rules without heads (nothing depends on them,
//!    but they are roots of the search that orders the rest); a node depends on
//!    another when one of its body occurrences (positive or negative, inside
//!    aggregates, conditions and head conditions too) *unifies* with one of the other's
//!    head atoms — `q(Y,b)` depends on `q(b,X)`, `q(1)` does not depend on `q(2)`;
//! 2. the strongly connected components of that graph, dependencies first (the
//!    *negative* components), found by gringo's variant of Tarjan's algorithm
//!    ([`crate::analyze::depgraph`]), with the edges of a node in gringo's order: its body
//!    occurrences from the last to the first, each with its definers in input order;
//! 3. inside each, the components of its *positive* edges only, again dependencies
//!    first. These are the units the grounder instantiates to a fixpoint, one after the
//!    other ([`Component`]).
//!
//! A body occurrence is *recursive* (gringo's `UNSTRATIFIED`) when it unifies with a
//! head of its own unit or of a later unit of the same negative component. A recursive
//! `not a` cannot be decided yet: gringo reserves `a` and keeps `not a` unless `a` is a
//! fact already; it never revisits the literal once the component is done. A
//! non-recursive `not a` is looked up in a domain that is complete for it: a fact makes
//! the instance vanish, an atom that is not there makes the literal true. aspire gets
//! the same by opening, while a unit runs, the predicates with heads in that unit or a
//! later unit of its negative component ([`Component::preds`]), and by never
//! simplifying a component's rules once it is done (gringo does not either).
//!
//! Which of two independent units comes first decides what is known when the second
//! runs; matching gringo's order is what makes the objective of a program survive
//! exactly when clingo's does. Example: in `s(Y,Y) :- not q(Y,b), dom(Y).
//! q(b,X) :- s(X,a).` both rules form one negative component, `s(a,a) :- not q(a,b).`
//! keeps its literal though `q(a,b)` is never derived, `s(a,a)` is no fact, and
//! `:~ not s(a,a). [3]` keeps an instance (clingo prints `Optimization: 0`).
//!
//! Unification is syntactic, variables of the two atoms renamed apart; arithmetic terms
//! unify with anything (a safe over-approximation: an extra edge only makes a component
//! larger).
//!
//! Invariants: every rule with a head is in exactly one unit; a unit comes after every
//! unit it depends on, except for negative edges inside one negative component; the
//! order depends only on the rule order.

use crate::analyze::depgraph::Graph;
use crate::instantiate::fixpoint::Component;
use crate::ir::{self, Head, Lit, OriginId, PredId, Term, VarId};
use aspire_base::HashMap;
use aspire_program::{Symbol, SymbolRef, SymbolTable};
use aspire_syntax::ast::Sign;

/// The units of `rules` in instantiation order (see the module doc), and the rules
/// without heads (instantiated last, over complete domains).
pub fn components(rules: &[ir::Rule], symbols: &SymbolTable) -> (Vec<Component>, Vec<usize>) {
    // The statements, in input order: one node per rule, except that the element rules
    // of one choice or head aggregate form one node (one statement in gringo). Rules
    // without heads are nodes too: nothing depends on them, but they are roots of the
    // search that orders the rest.
    let mut nodes: Vec<Vec<usize>> = Vec::new();
    let mut choice_node: HashMap<OriginId, usize> = HashMap::default();
    let mut headless = Vec::new();
    for (i, r) in rules.iter().enumerate() {
        if !r.head.defines() {
            headless.push(i);
            nodes.push(vec![i]);
        } else if matches!(r.head, Head::Choice(_)) {
            let n = *choice_node.entry(r.origin).or_insert_with(|| {
                nodes.push(Vec::new());
                nodes.len() - 1
            });
            nodes[n].push(i);
        } else {
            nodes.push(vec![i]);
        }
    }
    // Head atoms, grouped by predicate and shape (variables numbered by first
    // occurrence), each shape with the nodes that have it.
    let mut heads: HashMap<PredId, Vec<Shape>> = HashMap::default();
    let mut head_index: HashMap<(PredId, Vec<Term>), usize> = HashMap::default();
    for (n, group) in nodes.iter().enumerate() {
        for &i in group {
            rules[i].head.for_each_defined(&mut |a| {
                let shape = canonical(&a.args);
                let list = heads.entry(a.pred).or_default();
                let k = *head_index
                    .entry((a.pred, shape.clone()))
                    .or_insert_with(|| {
                        list.push((shape, Vec::new()));
                        list.len() - 1
                    });
                if list[k].1.last() != Some(&(n as u32)) {
                    list[k].1.push(n as u32);
                }
            });
        }
    }
    // Each node's dependencies: per body occurrence in order, the nodes whose heads
    // unify with it in node order, with whether the occurrence is negative (gringo's
    // edge order). The definers are computed once per distinct occurrence shape.
    let mut memo: HashMap<(PredId, Vec<Term>), usize> = HashMap::default();
    let mut def_lists: Vec<Vec<u32>> = Vec::new();
    let mut deps: Vec<Vec<(u32, bool)>> = vec![Vec::new(); nodes.len()];
    // Each node's occurrences: the predicate and its definers (an index into
    // `def_lists`).
    let mut occ_of: Vec<Vec<(PredId, usize)>> = vec![Vec::new(); nodes.len()];
    for (n, group) in nodes.iter().enumerate() {
        let mut occs: Vec<(&ir::AtomPat, bool)> = Vec::new();
        for &i in group {
            occurrences(&rules[i], &mut occs);
        }
        // gringo records a statement's body occurrences last literal first.
        for (atom, negative) in occs.into_iter().rev() {
            let Some(list) = heads.get(&atom.pred) else {
                continue;
            };
            let shape = canonical(&atom.args);
            let k = *memo.entry((atom.pred, shape)).or_insert_with_key(|(_, s)| {
                let mut out = Vec::new();
                for (h, ns) in list {
                    if unify(h, s, symbols) {
                        out.extend_from_slice(ns);
                    }
                }
                out.sort_unstable();
                out.dedup();
                def_lists.push(out);
                def_lists.len() - 1
            });
            deps[n].extend(def_lists[k].iter().map(|&d| (d, negative)));
            occ_of[n].push((atom.pred, k));
        }
    }
    let mut g = Graph::new(nodes.len());
    for (n, ds) in deps.iter().enumerate() {
        for &(d, _) in ds {
            g.add_edge(n as u32, d);
        }
    }
    let mut out = Vec::new();
    // The unit of each node of the negative component being ordered (`u32::MAX`
    // elsewhere).
    let mut unit_of: Vec<u32> = vec![u32::MAX; nodes.len()];
    // The position of each node in the negative component being ordered.
    let mut local: Vec<u32> = vec![u32::MAX; nodes.len()];
    for scc in g.sccs() {
        if let [n] = scc[..]
            && !rules[nodes[n as usize][0]].head.defines()
        {
            continue;
        }
        // The units: components of the positive edges inside this negative component,
        // over its nodes numbered in component order (as gringo inserts them).
        for (k, &v) in scc.iter().enumerate() {
            local[v as usize] = k as u32;
        }
        let mut pg = Graph::new(scc.len());
        for (k, &v) in scc.iter().enumerate() {
            for &(d, negative) in &deps[v as usize] {
                let l = local[d as usize];
                if !negative && l != u32::MAX {
                    pg.add_edge(k as u32, l);
                }
            }
        }
        for &v in &scc {
            local[v as usize] = u32::MAX;
        }
        let units: Vec<Vec<u32>> = pg
            .sccs()
            .into_iter()
            .map(|u| u.into_iter().map(|k| scc[k as usize]).collect())
            .collect();
        for (k, u) in units.iter().enumerate() {
            for &n in u {
                unit_of[n as usize] = k as u32;
            }
        }
        // The last unit of this component that defines something an occurrence with
        // definers `d` may read (computed once per definer list).
        let mut last_definer: HashMap<usize, Option<u32>> = HashMap::default();
        let unit_preds: Vec<Vec<PredId>> = units
            .iter()
            .map(|u| {
                let mut ps = Vec::new();
                for &n in u {
                    for &i in &nodes[n as usize] {
                        rules[i].head.for_each_defined(&mut |a| {
                            if !ps.contains(&a.pred) {
                                ps.push(a.pred);
                            }
                        });
                    }
                }
                ps
            })
            .collect();
        // A unit opens its own predicates and those of the later units, in the order
        // of their first occurrence over `unit_preds[k..]`; built from the last unit
        // backwards (a negative component can have hundreds of units).
        let mut opened: Vec<(Vec<PredId>, Vec<PredId>)> = vec![Default::default(); units.len()];
        let mut later: Vec<PredId> = Vec::new();
        for k in (0..units.len()).rev() {
            let own = &unit_preds[k];
            let mut preds = own.clone();
            preds.extend(later.iter().copied().filter(|p| !own.contains(p)));
            opened[k] = (preds.clone(), std::mem::replace(&mut later, preds));
        }
        for ((k, u), (preds, later)) in units.iter().enumerate().zip(opened) {
            // A node reads an open predicate as complete when none of its occurrences
            // over it is recursive (defined in this unit or a later one).
            let mut unit_rules: Vec<(usize, Vec<PredId>)> = Vec::new();
            for &n in u {
                let recursive: Vec<PredId> = occ_of[n as usize]
                    .iter()
                    .filter(|&&(_, d)| {
                        let last = *last_definer.entry(d).or_insert_with(|| {
                            def_lists[d]
                                .iter()
                                .map(|&e| unit_of[e as usize])
                                .filter(|&ke| ke != u32::MAX)
                                .max()
                        });
                        last.is_some_and(|ke| ke as usize >= k)
                    })
                    .map(|&(p, _)| p)
                    .collect();
                let closed: Vec<PredId> = preds
                    .iter()
                    .copied()
                    .filter(|p| !recursive.contains(p))
                    .collect();
                for &i in &nodes[n as usize] {
                    unit_rules.push((i, closed.clone()));
                }
            }
            unit_rules.sort_unstable_by_key(|&(i, _)| i);
            let (rules, closed) = unit_rules.into_iter().unzip();
            out.push(Component {
                preds,
                later,
                rules,
                closed,
            });
        }
        for &n in &scc {
            unit_of[n as usize] = u32::MAX;
        }
    }
    (out, headless)
}

/// A head shape (see [`canonical`]) and the nodes whose heads have it.
type Shape = (Vec<Term>, Vec<u32>);

/// The body occurrences of `rule`: every atom of its body (descending into aggregates
/// and conditional literals), of its head conditions, and the atoms under `not` in its
/// head, each with whether it is negative.
fn occurrences<'a>(rule: &'a ir::Rule, out: &mut Vec<(&'a ir::AtomPat, bool)>) {
    let mut push = |l: &'a Lit| {
        if let Lit::Atom { sign, atom, .. } = l {
            out.push((atom, *sign != Sign::Pos));
        }
    };
    ir::walk_lits(&rule.body, &mut push);
    let mut negated: Vec<&'a ir::AtomPat> = Vec::new();
    if let Head::Disjunction(es) = &rule.head {
        for e in es {
            ir::walk_lits(&e.cond, &mut push);
            for (sign, a) in &e.lits {
                if *sign != Sign::Pos {
                    negated.push(a);
                }
            }
        }
    }
    out.extend(negated.into_iter().map(|a| (a, true)));
}

/// The shape of an argument list: variables renumbered by first occurrence, arithmetic
/// replaced by a fresh variable (it may take any value).
fn canonical(args: &[Term]) -> Vec<Term> {
    let mut names: Vec<VarId> = Vec::new();
    let mut fresh = 0u32;
    fn go(t: &Term, names: &mut Vec<VarId>, fresh: &mut u32) -> Term {
        match t {
            Term::Sym(s) => Term::Sym(*s),
            Term::Var(v) => {
                let k = match names.iter().position(|n| n == v) {
                    Some(k) => k,
                    None => {
                        names.push(*v);
                        names.len() - 1
                    }
                };
                Term::Var(VarId::from_raw(2 * k as u32))
            }
            Term::Fun(name, args, neg) => Term::Fun(
                *name,
                args.iter().map(|a| go(a, names, fresh)).collect(),
                *neg,
            ),
            Term::Unary(..) | Term::Binary(..) => {
                *fresh += 1;
                Term::Var(VarId::from_raw(2 * *fresh - 1))
            }
        }
    }
    args.iter().map(|a| go(a, &mut names, &mut fresh)).collect()
}

/// A term of one side of a unification problem, or a ground value inside one.
#[derive(Clone, Copy)]
enum Side<'a> {
    Term(usize, &'a Term),
    Value(Symbol),
}

/// Bindings of the variables of both sides.
struct Unifier<'a> {
    binds: [HashMap<VarId, Side<'a>>; 2],
    symbols: &'a SymbolTable,
}

/// Whether the argument lists `a` and `b` (variables renamed apart) have a common
/// instance. Deep or cyclic bindings give up with `true` (an over-approximation).
fn unify(a: &[Term], b: &[Term], symbols: &SymbolTable) -> bool {
    if a.len() != b.len() {
        return false;
    }
    let mut u = Unifier {
        binds: [HashMap::default(), HashMap::default()],
        symbols,
    };
    a.iter()
        .zip(b)
        .all(|(x, y)| u.unify(Side::Term(0, x), Side::Term(1, y), 0))
}

impl<'a> Unifier<'a> {
    fn resolve(&self, mut t: Side<'a>) -> Side<'a> {
        for _ in 0..64 {
            match t {
                Side::Term(s, Term::Var(v)) => match self.binds[s].get(v) {
                    Some(&b) => t = b,
                    None => return t,
                },
                Side::Term(_, Term::Sym(v)) => return Side::Value(*v),
                _ => return t,
            }
        }
        t
    }

    fn unify(&mut self, x: Side<'a>, y: Side<'a>, depth: u32) -> bool {
        if depth > 64 {
            return true;
        }
        let (x, y) = (self.resolve(x), self.resolve(y));
        match (x, y) {
            (Side::Term(s, Term::Var(v)), Side::Term(t, Term::Var(w))) if s == t && v == w => true,
            (Side::Term(s, Term::Var(v)), other) | (other, Side::Term(s, Term::Var(v))) => {
                self.binds[s].insert(*v, other);
                true
            }
            (Side::Value(p), Side::Value(q)) => p == q,
            (Side::Value(p), Side::Term(s, Term::Fun(name, args, neg)))
            | (Side::Term(s, Term::Fun(name, args, neg)), Side::Value(p)) => {
                match self.symbols.get(p) {
                    SymbolRef::Fun {
                        name: pn,
                        args: pargs,
                        negative,
                    } if pn == *name && negative == *neg && pargs.len() == args.len() => {
                        let pargs: Vec<Symbol> = pargs.to_vec();
                        pargs.iter().zip(args.iter()).all(|(&pa, a)| {
                            self.unify(Side::Value(pa), Side::Term(s, a), depth + 1)
                        })
                    }
                    _ => false,
                }
            }
            (Side::Term(s, Term::Fun(n1, a1, g1)), Side::Term(t, Term::Fun(n2, a2, g2))) => {
                n1 == n2
                    && g1 == g2
                    && a1.len() == a2.len()
                    && a1
                        .iter()
                        .zip(a2.iter())
                        .all(|(p, q)| self.unify(Side::Term(s, p), Side::Term(t, q), depth + 1))
            }
            // Arithmetic never reaches here (canonical shapes have none).
            _ => true,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn var(k: u32) -> Term {
        Term::Var(VarId::from_raw(k))
    }

    #[test]
    fn unification_renames_the_two_atoms_apart() {
        let mut symbols = SymbolTable::new();
        let a = Term::Sym(symbols.function_str("a", &[], false));
        let b = Term::Sym(symbols.function_str("b", &[], false));
        let one = Term::Sym(Symbol::int(1));
        let two = Term::Sym(Symbol::int(2));
        // q(Y,b) and q(b,X): Y = b, X = b (the example of the module doc).
        let head = canonical(&[b.clone(), var(0)]);
        let occ = canonical(&[var(0), b.clone()]);
        assert!(unify(&head, &occ, &symbols));
        // q(1) and q(2) do not unify; q(X) and q(2) do.
        assert!(!unify(
            std::slice::from_ref(&one),
            std::slice::from_ref(&two),
            &symbols
        ));
        assert!(unify(&canonical(&[var(3)]), &[two], &symbols));
        // s(Y,Y) and s(X,a) unify, s(Y,Y) and s(a,b) do not.
        let yy = canonical(&[var(1), var(1)]);
        assert!(unify(&yy, &canonical(&[var(0), a.clone()]), &symbols));
        assert!(!unify(&yy, &[a.clone(), b.clone()], &symbols));
        // A function pattern against a ground function value, and against another name.
        let fa = Term::Sym(symbols.function_str("f", &[Symbol::int(1)], false));
        let fx = Term::Fun(
            symbols.strings_mut().intern("f"),
            vec![var(0)].into_boxed_slice(),
            false,
        );
        let gx = Term::Fun(
            symbols.strings_mut().intern("g"),
            vec![var(0)].into_boxed_slice(),
            false,
        );
        assert!(unify(
            &canonical(&[fx]),
            std::slice::from_ref(&fa),
            &symbols
        ));
        assert!(!unify(&canonical(&[gx]), &[fa], &symbols));
        // Arithmetic unifies with anything.
        let sum = Term::Binary(
            aspire_syntax::ast::BinOp::Add,
            Box::new(var(0)),
            Box::new(one),
            aspire_base::Span::default(),
        );
        assert!(unify(&canonical(&[sum]), &[a], &symbols));
    }
}
