//! Which rules define an external atom (clasp 5.8's semantics of `#external`).
//!
//! An external atom `e` is an input: `free` makes it an open choice, `true`/`false` an
//! assumption of every solve call, `release` a normal atom for good. But an external
//! atom that some rule of the program *can support* is not external: its declaration
//! and value have no effect, and it needs support like any atom. In multi-shot solving
//! an external that receives such a rule in a later step stops being external from that
//! step on. A release is final: a later declaration of a released atom (even in the same
//! step) has no effect.
//!
//! "Can support" follows what clasp's rule simplification leaves of a rule when it is
//! added (`LogicProgram::simplifyNormal`, `simplifySum`, `pushHead`; clasp 5.8, checked
//! with `clingo 0 FILE.aspif`), so that aspire and clasp agree on which atoms stay
//! external. The same rule is written independently in `aspire_verify::semantics`.
//! A rule `r` with `h ∈ H(r)`:
//! - normal body: `r` can support `h` unless the body mentions `h` (positively: no
//!   self-support; negatively: `h` is removed from the head), has a complementary pair
//!   `l, not l`, or (disjunctive head) contains another head atom positively (the rule
//!   is then satisfied and dropped). `e :- e.`, `e :- not e.`, `e ; b :- b.` leave `e`
//!   external; `e :- b.` defines it even if `b` is underivable;
//! - weight body `k ≤ [l1=w1, …]` of a choice rule or of a disjunction of two or more
//!   atoms: duplicates are merged and weights capped at `k`; with `W` their sum and
//!   slack `s = W − k`, the rule is dropped if even its best assignment (a complementary
//!   pair contributes its larger weight) misses `k`, or (disjunctive head) if some head
//!   atom's positive weight exceeds `s` (the body needs it, the rule is satisfied);
//!   otherwise it can support `h` unless a literal over `h` has weight above `s`. So
//!   `a ; b :- 1 <= [a=3, b=3].` defines both `a` and `b` (clasp turns the rule into
//!   `x :- 1 <= [a=3, b=3].  a ; b :- x.` before it looks at supports);
//! - weight body of a single-atom head: clasp first unfolds it into normal rules, one
//!   per minimal satisfying subset, so `r` can support `h` iff the body can reach `k`
//!   without any literal over `h` (each other atom contributing the larger weight of its
//!   two signs): `e :- 3 <= [e=2, b=2].` leaves `e` external, `e :- 1 <= [e=1, b=1].`
//!   defines it.
//!
//! Rules that cannot support an atom that stays external are translated as usual
//! (`body → ⋁H`) but are not among its supports, so that a later step that defines the
//! atom gets the right support clause.

use aspire_program::{Atom, AtomLit, Body, HeadKind, Rule};

/// Whether rule `r` can support its head atom `h` (module doc).
pub(crate) fn can_support(r: &Rule, h: Atom) -> bool {
    let disjunctive = r.kind == HeadKind::Disjunctive && r.head.len() >= 2;
    match &r.body {
        Body::Normal(lits) => {
            // h :- …, h, … / h :- …, not h, …: no support for h.
            if lits.iter().any(|l| l.atom() == h) {
                return false;
            }
            // A body with l and not l is false.
            if has_complementary_pair(lits) {
                return false;
            }
            // h ; g :- …, g, …: satisfied by g, dropped.
            !(disjunctive
                && lits
                    .iter()
                    .any(|l| l.is_positive() && r.head.contains(&l.atom())))
        }
        Body::Weight { bound, lits } if r.kind == HeadKind::Choice || disjunctive => {
            let bound = *bound;
            if bound <= 0 {
                return true;
            }
            // Merge duplicate literals, then cap weights at the bound.
            let mut merged: Vec<(AtomLit, i64)> = lits
                .iter()
                .filter(|w| w.weight > 0)
                .map(|w| (w.lit, w.weight))
                .collect();
            merge_by_key(&mut merged, |m| m.0, |m, o| m.1 += o.1);
            for m in &mut merged {
                m.1 = m.1.min(bound);
            }
            let weight_of = |l: AtomLit| {
                merged
                    .binary_search_by_key(&l, |m| m.0)
                    .map_or(0, |i| merged[i].1)
            };
            let sum: i64 = merged.iter().map(|m| m.1).sum();
            // The best assignment: a complementary pair gives only its larger weight.
            let best = sum
                - merged
                    .iter()
                    .filter(|m| !m.0.is_positive())
                    .map(|m| m.1.min(weight_of(m.0.negate())))
                    .sum::<i64>();
            if best < bound {
                return false;
            }
            let slack = sum - bound;
            if weight_of(h.pos()) > slack || weight_of(h.neg()) > slack {
                return false;
            }
            !(disjunctive && r.head.iter().any(|&g| weight_of(g.pos()) > slack))
        }
        Body::Weight { bound, lits } => {
            // The largest sum without literals over h: per atom, the larger of the
            // total weights of its two signs.
            let mut free: Vec<(Atom, i64, i64)> = lits
                .iter()
                .filter(|w| w.lit.atom() != h)
                .map(|w| {
                    if w.lit.is_positive() {
                        (w.lit.atom(), w.weight, 0)
                    } else {
                        (w.lit.atom(), 0, w.weight)
                    }
                })
                .collect();
            merge_by_key(
                &mut free,
                |f| f.0,
                |f, o| {
                    f.1 += o.1;
                    f.2 += o.2;
                },
            );
            free.iter().map(|f| f.1.max(f.2)).sum::<i64>() >= *bound
        }
    }
}

/// Sorts `v` by `key` (stably) and folds each run of equal keys into its first element
/// with `add`.
pub(crate) fn merge_by_key<T, K: Ord>(
    v: &mut Vec<T>,
    key: impl Fn(&T) -> K,
    add: impl Fn(&mut T, &T),
) {
    v.sort_by_key(&key);
    v.dedup_by(|later, first| {
        let same = key(later) == key(first);
        if same {
            add(first, later);
        }
        same
    });
}

/// Whether a conjunction contains a literal and its complement (linear scans for short
/// bodies, a sorted copy for long ones).
fn has_complementary_pair(lits: &[AtomLit]) -> bool {
    if lits.len() <= 16 {
        return lits.iter().any(|&l| lits.contains(&l.negate()));
    }
    let mut atoms: Vec<(Atom, bool)> = lits.iter().map(|l| (l.atom(), l.is_positive())).collect();
    atoms.sort_unstable();
    atoms.dedup();
    atoms.windows(2).any(|w| w[0].0 == w[1].0)
}
