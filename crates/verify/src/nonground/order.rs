//! clingo's total order on ground terms, written out again for the checker.
//!
//! Comparisons (`<`, `<=`, …), `#min`/`#max` and the guards of aggregates compare any
//! two ground terms with clingo 5.8's order, as measured on its Python API:
//!
//! ```text
//! #inf < integers < constants < -constants < strings < functions < -functions < #sup
//! ```
//!
//! where integers compare by value, constants and strings by their bytes, and
//! functions (tuples are functions with the empty name; one sign at a time) first by
//! arity, then by name, then argument by argument. `aspire_program::SymbolTable` has
//! its own `compare`; this one is separate on purpose, so that a mistake in the order
//! is not made twice, once in the grounder and once in its checker.

use aspire_program::{Symbol, SymbolRef, SymbolTable};
use std::cmp::Ordering;

/// The rank of a symbol's kind in the order.
fn rank(t: &SymbolTable, s: Symbol) -> u8 {
    match t.get(s) {
        SymbolRef::Inf => 0,
        SymbolRef::Int(_) => 1,
        SymbolRef::Fun {
            args: [], negative, ..
        } => 2 + u8::from(negative),
        SymbolRef::Str(_) => 4,
        SymbolRef::Fun { negative, .. } => 5 + u8::from(negative),
        SymbolRef::Sup => 7,
    }
}

/// Compares two ground terms in clingo's order.
pub fn compare(t: &SymbolTable, a: Symbol, b: Symbol) -> Ordering {
    if a == b {
        return Ordering::Equal;
    }
    let by_rank = rank(t, a).cmp(&rank(t, b));
    if by_rank != Ordering::Equal {
        return by_rank;
    }
    match (t.get(a), t.get(b)) {
        (SymbolRef::Int(x), SymbolRef::Int(y)) => x.cmp(&y),
        (SymbolRef::Str(x), SymbolRef::Str(y)) => t.str(x).as_bytes().cmp(t.str(y).as_bytes()),
        (
            SymbolRef::Fun {
                name: na, args: xa, ..
            },
            SymbolRef::Fun {
                name: nb, args: xb, ..
            },
        ) => xa
            .len()
            .cmp(&xb.len())
            .then_with(|| t.str(na).as_bytes().cmp(t.str(nb).as_bytes()))
            .then_with(|| {
                xa.iter()
                    .zip(xb.iter())
                    .map(|(&x, &y)| compare(t, x, y))
                    .find(|o| *o != Ordering::Equal)
                    .unwrap_or(Ordering::Equal)
            }),
        _ => Ordering::Equal,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_order_of_kinds_is_clingos() {
        let mut t = SymbolTable::new();
        let f1 = t.function_str("f", &[Symbol::int(1)], false);
        let g0 = t.function_str("g", &[Symbol::int(0)], false);
        let a12 = t.function_str("a", &[Symbol::int(1), Symbol::int(2)], false);
        let nf1 = t.function_str("f", &[Symbol::int(1)], true);
        let one_tuple = t.tuple(&[Symbol::int(1)]);
        let empty = t.tuple(&[]);
        // As clingo's Python API sorts them.
        let sorted = [
            Symbol::INF,
            Symbol::int(-3),
            Symbol::int(5),
            empty,
            t.constant_str("a", false),
            t.constant_str("aa", false),
            t.constant_str("b", false),
            t.constant_str("a", true),
            t.string("B"),
            t.string("a"),
            one_tuple,
            f1,
            g0,
            a12,
            nf1,
            Symbol::SUP,
        ];
        for (i, &x) in sorted.iter().enumerate() {
            for (j, &y) in sorted.iter().enumerate() {
                assert_eq!(compare(&t, x, y), i.cmp(&j), "{i} vs {j}");
            }
        }
    }
}
