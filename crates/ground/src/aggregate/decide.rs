//! Deciding aggregates: conditions over the element literals.
//!
//! Given an instance's elements ([`Collector`]), each guard becomes a condition
//! ([`Tri`]: true, false, or a conjunction of literals):
//! - for sums and counts `Σ ≥ k` is a weight atom (negative weights turned positive
//!   through `not`), `Σ ≤ k` is `not (Σ ≥ k+1)`, `Σ = k` both, and `Σ != k` is
//!   `(Σ ≥ k+1) or not (Σ ≥ k)` (the monotone side keeps its positive dependencies);
//!   guards that the range of possible sums already decides need no literal;
//! - for `#min` `min ≤ b` is "some tuple with weight ≤ b is true", `min > b` its
//!   negation, and symmetrically for `#max`; the empty set has `#sup`/`#inf`.
//!
//! An assignment `N = #f{…}` gets every candidate value with its condition: each integer
//! of the possible range for sums (as gringo), each possible weight better than the
//! certain extremum for `#min`/`#max`.

use crate::aggregate::collect::{Collector, allowed_intervals};
use crate::emit::{Emitter, Tri, and, or};
use crate::instantiate::eval;
use aspire_program::{AtomLit, Symbol, SymbolTable, Weight};
use aspire_syntax::ast::{AggregateFunction, CmpOp};

impl Collector {
    /// Whether the aggregate satisfies all `guards` (each `AGG op bound`), as a
    /// condition.
    pub fn holds(
        &mut self,
        guards: &[(CmpOp, Symbol)],
        em: &mut Emitter,
        symbols: &SymbolTable,
    ) -> Tri {
        match self.fun {
            AggregateFunction::Min | AggregateFunction::Max => {
                let mut acc = Tri::True;
                for &(op, b) in guards {
                    let t = self.extremum_cmp(op, b, em, symbols);
                    acc = and(acc, t);
                    if acc == Tri::False {
                        break;
                    }
                }
                acc
            }
            _ => {
                if self.exact() {
                    let (base, _) = self.sums(em);
                    let v = Symbol::int(base as i32);
                    return Tri::from_bool(
                        guards
                            .iter()
                            .all(|&(op, b)| eval::compare(op, v, b, symbols)),
                    );
                }
                // Guards decided by the range of possible sums need no literals.
                let (lo, hi) = self.range();
                let allowed = allowed_intervals(guards);
                if allowed
                    .iter()
                    .any(|&(a, b)| a.is_none_or(|a| a <= lo) && b.is_none_or(|b| hi <= b))
                {
                    return Tri::True;
                }
                if !allowed
                    .iter()
                    .any(|&(a, b)| a.is_none_or(|a| a <= hi) && b.is_none_or(|b| lo <= b))
                {
                    return Tri::False;
                }
                let (base, poss) = self.sums(em);
                let mut acc = Tri::True;
                for &(op, b) in guards {
                    let t = self.sum_cmp(op, b, base, &poss, em);
                    acc = and(acc, t);
                    if acc == Tri::False {
                        break;
                    }
                }
                acc
            }
        }
    }

    /// The possible values of the aggregate with their conditions (for `N = #f{…}`).
    pub fn values(&mut self, em: &mut Emitter, symbols: &SymbolTable) -> Vec<(Symbol, Tri)> {
        match self.fun {
            AggregateFunction::Min | AggregateFunction::Max => {
                let (certain, poss) = self.extremum_parts(symbols);
                if poss.is_empty() {
                    return vec![(certain, Tri::True)];
                }
                let mut cands: Vec<Symbol> = vec![certain];
                for &(_, w) in &poss {
                    if !cands.contains(&w) {
                        cands.push(w);
                    }
                }
                let mut out = Vec::new();
                for c in cands {
                    let le = self.extremum_cmp(CmpOp::Le, c, em, symbols);
                    let ge = self.extremum_cmp(CmpOp::Ge, c, em, symbols);
                    let t = and(le, ge);
                    if t != Tri::False {
                        out.push((c, t));
                    }
                }
                out
            }
            _ => {
                let (base, poss) = self.sums(em);
                if poss.is_empty() {
                    return vec![(Symbol::int(base as i32), Tri::True)];
                }
                let lo = base + poss.iter().map(|p| p.1.min(0)).sum::<Weight>();
                let hi = base + poss.iter().map(|p| p.1.max(0)).sum::<Weight>();
                let mut out = Vec::new();
                for v in lo..=hi {
                    let Ok(v32) = i32::try_from(v) else {
                        continue;
                    };
                    let ge = self.sum_ge(v, base, &poss, em);
                    let gt = self.sum_ge(v + 1, base, &poss, em);
                    let lt = em.not(gt);
                    let t = and(ge, lt);
                    if t != Tri::False {
                        out.push((Symbol::int(v32), t));
                    }
                }
                out
            }
        }
    }

    /// `AGG op b` for `#min`/`#max`.
    pub(crate) fn extremum_cmp(
        &mut self,
        op: CmpOp,
        b: Symbol,
        em: &mut Emitter,
        symbols: &SymbolTable,
    ) -> Tri {
        let is_min = self.fun == AggregateFunction::Min;
        let (certain, poss) = self.extremum_parts(symbols);
        // "Some possible tuple with weight w such that `w rel b` is true."
        let exists = |rel: CmpOp, this: &mut Collector, em: &mut Emitter| -> Tri {
            let mut conds = Vec::new();
            for &(i, w) in &poss {
                if eval::compare(rel, w, b, symbols) {
                    conds.push(vec![this.tuple_lit(i, em)]);
                }
            }
            if conds.is_empty() {
                Tri::False
            } else {
                Tri::lit(em.disj(&conds))
            }
        };
        // For #min: min ≤ b ⇔ certain ≤ b ∨ ∃w ≤ b; min < b ⇔ certain < b ∨ ∃w < b.
        // For #max: max ≥ b ⇔ certain ≥ b ∨ ∃w ≥ b; max > b ⇔ certain > b ∨ ∃w > b.
        let reach = |rel: CmpOp, this: &mut Collector, em: &mut Emitter| -> Tri {
            if eval::compare(rel, certain, b, symbols) {
                Tri::True
            } else {
                exists(rel, this, em)
            }
        };
        let (weak, strict, weak_neg, strict_neg) = if is_min {
            (CmpOp::Le, CmpOp::Lt, CmpOp::Gt, CmpOp::Ge)
        } else {
            (CmpOp::Ge, CmpOp::Gt, CmpOp::Lt, CmpOp::Le)
        };
        if op == weak {
            reach(weak, self, em)
        } else if op == strict {
            reach(strict, self, em)
        } else if op == weak_neg {
            let t = reach(weak, self, em);
            em.not(t)
        } else if op == strict_neg {
            let t = reach(strict, self, em);
            em.not(t)
        } else if op == CmpOp::Eq {
            let w = reach(weak, self, em);
            let s = reach(strict, self, em);
            let not_s = em.not(s);
            and(w, not_s)
        } else {
            // min != b is min < b or min > b (the monotone side first, see `sum_cmp`).
            let s = reach(strict, self, em);
            let w = reach(weak, self, em);
            let not_w = em.not(w);
            or(s, not_w, em)
        }
    }
}

impl Collector {
    /// `base + Σ poss ≥ k`.
    fn sum_ge(
        &mut self,
        k: Weight,
        base: Weight,
        poss: &[(AtomLit, Weight)],
        em: &mut Emitter,
    ) -> Tri {
        if let Some(t) = self.ge_cache.get(&k) {
            return t.clone();
        }
        let t = em.weight(poss, k.saturating_sub(base));
        self.ge_cache.insert(k, t.clone());
        t
    }

    /// `base + Σ poss op b` for a sum or count.
    fn sum_cmp(
        &mut self,
        op: CmpOp,
        b: Symbol,
        base: Weight,
        poss: &[(AtomLit, Weight)],
        em: &mut Emitter,
    ) -> Tri {
        let Some(k) = b.as_int().map(Weight::from) else {
            // Every integer is above #inf and below every other non-integer symbol.
            let above = b != Symbol::INF;
            return Tri::from_bool(match op {
                CmpOp::Lt | CmpOp::Le => above,
                CmpOp::Gt | CmpOp::Ge => !above,
                CmpOp::Eq => false,
                CmpOp::Ne => true,
            });
        };
        match op {
            CmpOp::Ge => self.sum_ge(k, base, poss, em),
            CmpOp::Gt => self.sum_ge(k + 1, base, poss, em),
            CmpOp::Le => {
                let t = self.sum_ge(k + 1, base, poss, em);
                em.not(t)
            }
            CmpOp::Lt => {
                let t = self.sum_ge(k, base, poss, em);
                em.not(t)
            }
            CmpOp::Eq => {
                let ge = self.sum_ge(k, base, poss, em);
                let gt = self.sum_ge(k + 1, base, poss, em);
                let not_gt = em.not(gt);
                and(ge, not_gt)
            }
            // Σ != k is (Σ >= k+1) or not (Σ >= k): the monotone side keeps its positive
            // dependencies, which matters inside recursive components (Ferraris
            // semantics; negating the equality would lose them).
            CmpOp::Ne => {
                let ge = self.sum_ge(k, base, poss, em);
                let gt = self.sum_ge(k + 1, base, poss, em);
                let lt = em.not(ge);
                or(gt, lt, em)
            }
        }
    }
}
