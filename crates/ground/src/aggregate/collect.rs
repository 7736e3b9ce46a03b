//! Evaluating aggregates over their ground elements.
//!
//! Once the elements of an aggregate instance are known (each a tuple and a ground
//! condition), the aggregate is decided the way gringo decides it (Kaminski & Schaub
//! 2023, section 6; Gebser et al. 2015 "Abstract gringo" for the semantics):
//!
//! - a tuple counts once however many conditions produce it (`#count` counts distinct
//!   tuples); it is *certain* if some condition is empty (all facts), *possible*
//!   otherwise;
//! - the weight of a tuple is 1 (`#count`), its first term if that is an integer
//!   (`#sum`; `#sum+` only if positive; other tuples are ignored) or its first term as a
//!   symbol (`#min`/`#max`, ordered by clingo's total order; `#min {}` is `#sup`,
//!   `#max {}` is `#inf`);
//! - with no possible tuples the value is exact (sums of facts wrap at 32 bits as in
//!   clingo) and the aggregate is true or false;
//! - otherwise each guard becomes a condition over the tuples' literals: for sums
//!   `Σ ≥ k` is a weight atom (negative weights turned positive through `not`), `Σ ≤ k`
//!   is `not (Σ ≥ k+1)`; for `#min` `min ≤ b` is "some tuple with weight ≤ b is true"
//!   and `min > b` its negation, and symmetrically for `#max`.
//!
//! An assignment `N = #f{…}` with possible tuples yields every candidate value with its
//! condition: each integer of the possible range for sums (as gringo), each possible
//! weight below the certain minimum for `#min`.
//!
//! Invariant: [`Collector`] keeps tuples in first-seen order, so the emitted program is
//! deterministic.

use crate::emit::{Emitter, Tri};
use crate::instantiate::eval;
use aspire_base::HashMap;
use aspire_program::{AtomLit, Symbol, SymbolTable, Weight};
use aspire_syntax::ast::{AggregateFunction, CmpOp};
use smallvec::SmallVec;

/// A tuple of an aggregate element.
pub type Tuple = SmallVec<[Symbol; 4]>;

#[derive(Debug)]
struct Entry {
    tuple: Tuple,
    certain: bool,
    conds: Vec<Vec<AtomLit>>,
    lit: Option<AtomLit>,
}

/// The ground elements of one aggregate instance.
#[derive(Debug)]
pub struct Collector {
    pub(crate) fun: AggregateFunction,
    entries: Vec<Entry>,
    index: HashMap<Tuple, u32>,
    /// The tuples are known to be distinct (a single element whose tuple holds all its
    /// local variables): no deduplication, and certain tuples are folded into the
    /// running values below instead of being stored.
    distinct: bool,
    folded: Weight,
    folded_ext: Option<Symbol>,
    /// `Σ ≥ k` conditions made so far (the same bound is asked by several guards).
    pub(crate) ge_cache: HashMap<Weight, Tri>,
}

impl Collector {
    /// An empty collector for `fun`.
    pub fn new(fun: AggregateFunction) -> Collector {
        Collector {
            fun,
            entries: Vec::new(),
            index: HashMap::default(),
            distinct: false,
            folded: 0,
            folded_ext: None,
            ge_cache: HashMap::default(),
        }
    }

    /// An empty collector for tuples that are known to be distinct.
    pub fn new_distinct(fun: AggregateFunction) -> Collector {
        Collector {
            distinct: true,
            ..Collector::new(fun)
        }
    }

    /// Adds the element instance `tuple : cond` (`cond` empty: all facts).
    pub fn add(&mut self, tuple: &[Symbol], cond: &[AtomLit], symbols: &SymbolTable) {
        if self.distinct {
            if cond.is_empty() {
                self.fold(tuple, symbols);
            } else {
                self.entries.push(Entry {
                    tuple: SmallVec::from_slice(tuple),
                    certain: false,
                    conds: vec![cond.to_vec()],
                    lit: None,
                });
            }
            return;
        }
        let i = match self.index.get(tuple) {
            Some(&i) => i as usize,
            None => {
                let t: Tuple = SmallVec::from_slice(tuple);
                self.index.insert(t.clone(), self.entries.len() as u32);
                self.entries.push(Entry {
                    tuple: t,
                    certain: false,
                    conds: Vec::new(),
                    lit: None,
                });
                self.entries.len() - 1
            }
        };
        let e = &mut self.entries[i];
        if e.certain {
            return;
        }
        if cond.is_empty() {
            e.certain = true;
            e.conds = Vec::new();
        } else if e.conds.len() > 16 || !e.conds.iter().any(|c| c.as_slice() == cond) {
            e.conds.push(cond.to_vec());
        }
    }

    /// Folds a certain tuple into the running values.
    fn fold(&mut self, tuple: &[Symbol], symbols: &SymbolTable) {
        match self.fun {
            AggregateFunction::Count => self.folded += 1,
            AggregateFunction::Sum => {
                if let Some(w) = tuple.first().and_then(|w| w.as_int()) {
                    self.folded = self.folded.wrapping_add(Weight::from(w));
                }
            }
            AggregateFunction::SumPlus => {
                if let Some(w) = tuple.first().and_then(|w| w.as_int()).filter(|&w| w > 0) {
                    self.folded = self.folded.wrapping_add(Weight::from(w));
                }
            }
            AggregateFunction::Min | AggregateFunction::Max => {
                if let Some(&w) = tuple.first() {
                    let better = match self.folded_ext {
                        None => true,
                        Some(e) if self.fun == AggregateFunction::Min => {
                            eval::order(w, e, symbols).is_lt()
                        }
                        Some(e) => eval::order(w, e, symbols).is_gt(),
                    };
                    if better {
                        self.folded_ext = Some(w);
                    }
                }
            }
        }
    }

    /// The literal of possible tuple `i` (made once).
    pub(crate) fn tuple_lit(&mut self, i: usize, em: &mut Emitter) -> AtomLit {
        if let Some(l) = self.entries[i].lit {
            return l;
        }
        let l = em.disj(&self.entries[i].conds);
        self.entries[i].lit = Some(l);
        l
    }

    /// Whether every tuple is certain.
    pub(crate) fn exact(&self) -> bool {
        self.entries.iter().all(|e| e.certain)
    }

    /// The integer weight of an entry for sums and counts (`None`: ignored).
    fn int_weight(&self, e: &Entry) -> Option<Weight> {
        match self.fun {
            AggregateFunction::Count => Some(1),
            AggregateFunction::Sum => e.tuple.first()?.as_int().map(Weight::from),
            AggregateFunction::SumPlus => e
                .tuple
                .first()?
                .as_int()
                .filter(|&w| w > 0)
                .map(Weight::from),
            AggregateFunction::Min | AggregateFunction::Max => None,
        }
    }

    /// Certain sum and the possible tuples with their non-zero weights.
    pub(crate) fn sums(&mut self, em: &mut Emitter) -> (Weight, Vec<(AtomLit, Weight)>) {
        let (base, poss) = self.sums_indexed(em);
        (base, poss.into_iter().map(|(_, l, w)| (l, w)).collect())
    }

    /// [`Collector::sums`] with the index of each possible tuple's entry.
    pub(crate) fn sums_indexed(
        &mut self,
        em: &mut Emitter,
    ) -> (Weight, Vec<(usize, AtomLit, Weight)>) {
        let mut base: Weight = self.folded;
        let mut poss = Vec::new();
        for i in 0..self.entries.len() {
            let Some(w) = self.int_weight(&self.entries[i]) else {
                continue;
            };
            if self.entries[i].certain {
                base = base.wrapping_add(w);
            } else if w != 0 {
                let l = self.tuple_lit(i, em);
                poss.push((i, l, w));
            }
        }
        (base, poss)
    }

    /// The conditions (conjunctions) under which entry `i`'s tuple holds.
    pub(crate) fn tuple_conds(&self, i: usize) -> &[Vec<AtomLit>] {
        &self.entries[i].conds
    }

    /// Whether some value the aggregate may take (see [`Collector::candidates`], over
    /// the range of sums) satisfies all `guards`.
    pub fn possible(&self, guards: &[(CmpOp, Symbol)], symbols: &SymbolTable) -> bool {
        match self.fun {
            AggregateFunction::Min | AggregateFunction::Max => {
                self.candidates(symbols).into_iter().any(|v| {
                    guards
                        .iter()
                        .all(|&(op, b)| eval::compare(op, v, b, symbols))
                })
            }
            _ => {
                let (lo, hi) = self.range();
                allowed_intervals(guards)
                    .into_iter()
                    .any(|(a, b)| a.is_none_or(|a| a <= hi) && b.is_none_or(|b| lo <= b))
            }
        }
    }

    /// The range of sums (or counts) over the elements collected so far.
    pub(crate) fn range(&self) -> (Weight, Weight) {
        let mut base: Weight = self.folded;
        let (mut lo, mut hi) = (0, 0);
        for e in &self.entries {
            let Some(w) = self.int_weight(e) else {
                continue;
            };
            if e.certain {
                base = base.wrapping_add(w);
            } else if w < 0 {
                lo += w;
            } else {
                hi += w;
            }
        }
        (base + lo, base + hi)
    }

    /// The values the aggregate may take with the elements collected so far, without
    /// emitting anything (a superset of [`Collector::values`]).
    pub fn candidates(&self, symbols: &SymbolTable) -> Vec<Symbol> {
        match self.fun {
            AggregateFunction::Min | AggregateFunction::Max => {
                let (certain, poss) = self.extremum_parts(symbols);
                let mut out = vec![certain];
                for (_, w) in poss {
                    if !out.contains(&w) {
                        out.push(w);
                    }
                }
                out
            }
            _ => {
                let mut base: Weight = self.folded;
                let (mut lo, mut hi) = (0, 0);
                for e in &self.entries {
                    let Some(w) = self.int_weight(e) else {
                        continue;
                    };
                    if e.certain {
                        base = base.wrapping_add(w);
                    } else if w < 0 {
                        lo += w;
                    } else {
                        hi += w;
                    }
                }
                if self.exact() {
                    return vec![Symbol::int(base as i32)];
                }
                (base + lo..=base + hi)
                    .filter_map(|v| i32::try_from(v).ok().map(Symbol::int))
                    .collect()
            }
        }
    }

    /// For `#min`/`#max`: the value over the certain tuples (`#sup`/`#inf` if none) and
    /// the possible tuples that could change it, with their weights.
    pub(crate) fn extremum_parts(&self, symbols: &SymbolTable) -> (Symbol, Vec<(usize, Symbol)>) {
        let is_min = self.fun == AggregateFunction::Min;
        let mut certain = self
            .folded_ext
            .unwrap_or(if is_min { Symbol::SUP } else { Symbol::INF });
        for e in &self.entries {
            if let (true, Some(&w)) = (e.certain, e.tuple.first()) {
                let better = if is_min {
                    eval::order(w, certain, symbols).is_lt()
                } else {
                    eval::order(w, certain, symbols).is_gt()
                };
                if better {
                    certain = w;
                }
            }
        }
        let mut poss = Vec::new();
        for (i, e) in self.entries.iter().enumerate() {
            if let (false, Some(&w)) = (e.certain, e.tuple.first()) {
                let better = if is_min {
                    eval::order(w, certain, symbols).is_lt()
                } else {
                    eval::order(w, certain, symbols).is_gt()
                };
                if better {
                    poss.push((i, w));
                }
            }
        }
        (certain, poss)
    }
}
/// The values (as inclusive intervals, `None` for unbounded) allowed by `guards` for a
/// sum or count; empty if none.
pub(crate) fn allowed_intervals(
    guards: &[(CmpOp, Symbol)],
) -> Vec<(Option<Weight>, Option<Weight>)> {
    let mut set: Vec<(Option<Weight>, Option<Weight>)> = vec![(None, None)];
    for &(op, b) in guards {
        let pieces: Vec<(Option<Weight>, Option<Weight>)> = match b.as_int().map(Weight::from) {
            None => {
                // Integers are above #inf and below other non-integers.
                let above = b != Symbol::INF;
                let all = match op {
                    CmpOp::Lt | CmpOp::Le | CmpOp::Ne => above,
                    CmpOp::Gt | CmpOp::Ge => !above,
                    CmpOp::Eq => false,
                };
                if all { vec![(None, None)] } else { Vec::new() }
            }
            Some(k) => match op {
                CmpOp::Eq => vec![(Some(k), Some(k))],
                CmpOp::Ne => vec![(None, Some(k - 1)), (Some(k + 1), None)],
                CmpOp::Lt => vec![(None, Some(k - 1))],
                CmpOp::Le => vec![(None, Some(k))],
                CmpOp::Gt => vec![(Some(k + 1), None)],
                CmpOp::Ge => vec![(Some(k), None)],
            },
        };
        let mut next = Vec::new();
        for &(a, b) in &set {
            for &(c, d) in &pieces {
                let lo = match (a, c) {
                    (Some(x), Some(y)) => Some(x.max(y)),
                    (x, None) | (None, x) => x,
                };
                let hi = match (b, d) {
                    (Some(x), Some(y)) => Some(x.min(y)),
                    (x, None) | (None, x) => x,
                };
                if lo.zip(hi).is_none_or(|(l, h)| l <= h) {
                    next.push((lo, hi));
                }
            }
        }
        set = next;
    }
    set
}

#[cfg(test)]
mod tests {
    use super::*;
    use aspire_syntax::ast::CmpOp;

    #[test]
    fn exact_counts_and_sums() {
        let t = SymbolTable::new();
        let mut em = Emitter::new();
        let mut c = Collector::new(AggregateFunction::Count);
        c.add(&[Symbol::int(1)], &[], &t);
        c.add(&[Symbol::int(1)], &[], &t);
        c.add(&[Symbol::int(2)], &[], &t);
        assert_eq!(
            c.holds(&[(CmpOp::Eq, Symbol::int(2))], &mut em, &t),
            Tri::True
        );
        assert_eq!(c.values(&mut em, &t), vec![(Symbol::int(2), Tri::True)]);
        let mut s = Collector::new(AggregateFunction::Sum);
        s.add(&[Symbol::int(i32::MAX)], &[], &t);
        s.add(&[Symbol::int(5), Symbol::int(0)], &[], &t);
        assert_eq!(
            s.values(&mut em, &t),
            vec![(Symbol::int(i32::MAX.wrapping_add(5)), Tri::True)]
        );
    }

    #[test]
    fn min_max_of_nothing() {
        let t = SymbolTable::new();
        let mut em = Emitter::new();
        let mut c = Collector::new(AggregateFunction::Min);
        assert_eq!(c.values(&mut em, &t), vec![(Symbol::SUP, Tri::True)]);
        let mut c = Collector::new(AggregateFunction::Max);
        assert_eq!(c.values(&mut em, &t), vec![(Symbol::INF, Tri::True)]);
        assert_eq!(
            c.holds(&[(CmpOp::Gt, Symbol::int(1000))], &mut em, &t),
            Tri::False
        );
    }

    #[test]
    fn possible_elements_give_ranges() {
        let t = SymbolTable::new();
        let mut em = Emitter::new();
        let a = em.fresh().pos();
        let b = em.fresh().pos();
        let mut c = Collector::new(AggregateFunction::Sum);
        c.add(&[Symbol::int(2)], &[a], &t);
        c.add(&[Symbol::int(-1)], &[b], &t);
        let vals: Vec<i32> = c
            .values(&mut em, &t)
            .into_iter()
            .map(|(v, _)| v.as_int().unwrap())
            .collect();
        assert_eq!(vals, vec![-1, 0, 1, 2]);
        let mut m = Collector::new(AggregateFunction::Max);
        m.add(&[Symbol::int(1)], &[], &t);
        m.add(&[Symbol::int(3)], &[a], &t);
        m.add(&[Symbol::int(0)], &[b], &t);
        let vals: Vec<Symbol> = m.values(&mut em, &t).into_iter().map(|(v, _)| v).collect();
        assert_eq!(vals, vec![Symbol::int(1), Symbol::int(3)]);
        assert_eq!(
            m.holds(&[(CmpOp::Ge, Symbol::int(1))], &mut em, &t),
            Tri::True
        );
        assert_eq!(
            m.holds(&[(CmpOp::Ge, Symbol::int(2))], &mut em, &t),
            Tri::lit(a)
        );
    }
}
