//! Non-monotone aggregates inside recursive components.
//!
//! clingo's semantics (Gebser et al., "Abstract Gringo", TPLP 2015, section 4) makes an
//! aggregate true in the reduct check of a candidate answer set `M` for a subset `H`
//! iff it holds both in `H` and in `M`. For monotone and convex aggregates with positive
//! weights, the weight-atom encodings of [`crate::aggregate::collect`] are exact: a weight atom
//! over the elements for the lower bound (true in `H`) and `not` of one for the upper
//! bound (decided by `M`). Non-convex ones (`!=`) and sums with negative weights need
//! to see an element that is *false in `H`*, which gringo expresses with one atom per
//! element literal `p` (its translation for non-monotone aggregates):
//!
//! ```text
//! e :- not p.   e :- x.   e ; p :- not not x.
//! ```
//!
//! With the aggregate's atom `x` true in `M`, `e` holds in `H` exactly when `p` does
//! not. Each allowed interval of the aggregate's value is then a conjunction of weight
//! atoms over `p`s and `e`s, and `x` is defined by their disjunction.
//!
//! Invariant: only recursive constructs use this encoding ([`crate::aggregate::recursive`]); in
//! place aggregates over complete domains do not need it.

use crate::aggregate::collect::{Collector, allowed_intervals};

use crate::emit::{Emitter, Tri, and, or};
use crate::instantiate::eval;
use aspire_program::{Atom, AtomLit, HeadKind, Symbol, SymbolTable, Weight};
use aspire_syntax::ast::{AggregateFunction, CmpOp};
use smallvec::SmallVec;

impl Collector {
    /// Whether the aggregate satisfies `guards` *inside a recursive component*, as a
    /// condition defining the aggregate's atom `x`.
    ///
    /// clingo's semantics (Gebser et al., "Abstract Gringo", TPLP 2015) makes an
    /// aggregate true in the reduct check of a candidate `M` for a subset `H` iff it
    /// holds both in `H` and in `M`. Monotone and convex aggregates with positive
    /// weights are encoded exactly by [`Collector::holds`] (a weight atom over the
    /// elements for the lower bound, `not` of one for the upper bound). For the others
    /// (`!=`, negative weights) an element that is *false in `H`* must be seen, which
    /// gringo does with an atom per element literal `p` (its translation for
    /// non-monotone aggregates):
    /// ```text
    /// e :- not p.   e :- x.   e ; p :- not not x.
    /// ```
    /// so that under `x` in `M`, `e` holds in `H` exactly when `p` does not; then each
    /// allowed interval of the value is a conjunction of weight atoms over `p`s and
    /// `e`s, and `x` is their disjunction.
    pub fn holds_recursive(
        &mut self,
        guards: &[(CmpOp, Symbol)],
        x: Atom,
        em: &mut Emitter,
        symbols: &SymbolTable,
    ) -> Tri {
        match self.fun {
            AggregateFunction::Min | AggregateFunction::Max => {
                if guards.iter().all(|&(op, _)| op != CmpOp::Ne) {
                    return self.holds(guards, em, symbols);
                }
                // Convex guards first, then each `!= b` as (strictly better) or (all
                // at least as good false).
                let is_min = self.fun == AggregateFunction::Min;
                let convex: Vec<(CmpOp, Symbol)> = guards
                    .iter()
                    .copied()
                    .filter(|&(op, _)| op != CmpOp::Ne)
                    .collect();
                let mut acc = self.holds(&convex, em, symbols);
                let (certain, poss) = self.extremum_parts(symbols);
                for &(op, b) in guards {
                    if op != CmpOp::Ne || acc == Tri::False {
                        continue;
                    }
                    let (strict, weak) = if is_min {
                        (CmpOp::Lt, CmpOp::Le)
                    } else {
                        (CmpOp::Gt, CmpOp::Ge)
                    };
                    // Better than b: the certain value, or some possible tuple.
                    let better = if eval::compare(strict, certain, b, symbols) {
                        Tri::True
                    } else {
                        let conds: Vec<Vec<AtomLit>> = poss
                            .iter()
                            .filter(|&&(_, w)| eval::compare(strict, w, b, symbols))
                            .map(|&(i, _)| vec![self.tuple_lit(i, em)])
                            .collect();
                        if conds.is_empty() {
                            Tri::False
                        } else {
                            Tri::lit(em.disj(&conds))
                        }
                    };
                    // Worse than b: the certain value is, and every possible tuple at
                    // least as good as b is false in H.
                    let worse = if eval::compare(weak, certain, b, symbols) {
                        Tri::False
                    } else {
                        let mut lits: SmallVec<[AtomLit; 2]> = SmallVec::new();
                        for &(i, w) in &poss {
                            if eval::compare(weak, w, b, symbols) {
                                let p = self.tuple_lit(i, em);
                                lits.push(false_in_h(p, self.tuple_conds(i), x, em).pos());
                            }
                        }
                        if lits.is_empty() {
                            Tri::True
                        } else {
                            Tri::Lits(lits)
                        }
                    };
                    acc = and(acc, or(better, worse, em));
                }
                acc
            }
            _ => {
                let (base, indexed) = self.sums_indexed(em);
                let poss: Vec<(AtomLit, Weight)> =
                    indexed.iter().map(|&(_, l, w)| (l, w)).collect();
                let intervals = allowed_intervals(guards);
                let convex_positive = intervals.len() <= 1 && poss.iter().all(|p| p.1 > 0);
                if convex_positive || poss.is_empty() {
                    return self.holds(guards, em, symbols);
                }
                let mut falses: Vec<Option<aspire_program::Atom>> = vec![None; poss.len()];
                let mut alts: Vec<Tri> = Vec::new();
                for (lo, hi) in intervals {
                    let mut conj = Tri::True;
                    // Σ ≥ lo over p (w > 0) and e (w < 0, weight |w|): bound lo - base + N.
                    if let Some(lo) = lo {
                        let neg: Weight = poss.iter().filter(|p| p.1 < 0).map(|p| -p.1).sum();
                        let mut lits = Vec::new();
                        for (k, &(p, w)) in poss.iter().enumerate() {
                            if w > 0 {
                                lits.push((p, w));
                            } else {
                                let e = *falses[k].get_or_insert_with(|| {
                                    false_in_h(p, self.tuple_conds(indexed[k].0), x, em)
                                });
                                lits.push((e.pos(), -w));
                            }
                        }
                        conj = and(conj, em.weight(&lits, lo - base + neg));
                    }
                    // Σ ≤ hi over e (w > 0) and p (w < 0, weight |w|): bound P - (hi - base).
                    if let Some(hi) = hi
                        && conj != Tri::False
                    {
                        let pos: Weight = poss.iter().filter(|p| p.1 > 0).map(|p| p.1).sum();
                        let mut lits = Vec::new();
                        for (k, &(p, w)) in poss.iter().enumerate() {
                            if w < 0 {
                                lits.push((p, -w));
                            } else {
                                let e = *falses[k].get_or_insert_with(|| {
                                    false_in_h(p, self.tuple_conds(indexed[k].0), x, em)
                                });
                                lits.push((e.pos(), w));
                            }
                        }
                        conj = and(conj, em.weight(&lits, pos - (hi - base)));
                    }
                    alts.push(conj);
                }
                let mut acc = Tri::False;
                for a in alts {
                    acc = or(acc, a, em);
                }
                acc
            }
        }
    }
}

/// The atom `e` that holds in `H` iff the tuple literal `p` does not (under the
/// aggregate atom `x` in `M`): `e :- not P.  e :- x.  e ; P1 ; … ; Pm :- not not x.`
/// with `P` the atom of `p` (a new atom `P :- p.` if `p` is not a positive literal) and
/// `Pk` an atom for the tuple's k-th condition `Ck`: the literal itself when `Ck` is one
/// positive literal, otherwise a new atom `Pk :- Ck.` from which every positive atom
/// `a` of `Ck` is derived back (`a :- Pk.`, as gringo does). Without the back rules the
/// disjunction could make a condition's atom true in `H` while the condition is false
/// there, and a real answer set would fail the minimality check (for
/// `q(b,Y) :- #sum{1,V,W : q(V,W), q(b,b)} != 1, dom(Y). dom(a;b). q(a,a).` it
/// reported UNSATISFIABLE; `tests/lp/aggregate_recursive_ne.lp`). The back rules add nothing to `M`: `Pk` holds there only with `Ck`.
fn false_in_h(p: AtomLit, conds: &[Vec<AtomLit>], x: Atom, em: &mut Emitter) -> Atom {
    let pa = if p.is_positive() {
        p.atom()
    } else {
        let a = em.fresh();
        em.rule(HeadKind::Disjunctive, vec![a], vec![p]);
        a
    };
    let e = em.fresh();
    let mut heads = vec![e];
    for c in conds {
        match c.as_slice() {
            [l] if l.is_positive() => heads.push(l.atom()),
            _ => {
                let pk = em.fresh();
                em.rule(HeadKind::Disjunctive, vec![pk], c.clone());
                for l in c.iter().filter(|l| l.is_positive()) {
                    em.rule(HeadKind::Disjunctive, vec![l.atom()], vec![pk.pos()]);
                }
                heads.push(pk);
            }
        }
    }
    heads.dedup();
    em.rule(HeadKind::Disjunctive, vec![e], vec![pa.neg()]);
    em.rule(HeadKind::Disjunctive, vec![e], vec![x.pos()]);
    let nn = em.not_not(x);
    em.rule(HeadKind::Disjunctive, heads, vec![nn]);
    e
}
