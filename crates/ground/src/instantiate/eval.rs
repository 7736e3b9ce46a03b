//! Term evaluation and comparison with clingo's semantics.
//!
//! A non-ground [`Term`] is evaluated under a binding (one [`Symbol`] per variable) to a
//! symbol. Arithmetic is on 32-bit integers and wraps, as in clingo 5.8:
//! - `+ - *` wrap; `/` and `\` truncate towards zero like C (`-7/2 = -3`, `-7\2 = -1`);
//!   `i32::MIN / -1` wraps to `i32::MIN` (clingo crashes there) and `i32::MIN \ -1 = 0`;
//! - `a ** b` wraps for `b >= 0` (`0 ** 0 = 1`); for `b < 0` it is `0`, except that
//!   `0 ** b` is undefined (measured on clingo 5.8.3);
//! - `&`, `?` (or), `^` (xor), `~` (complement) are bitwise; `|x|` wraps (`|i32::MIN|` is
//!   `i32::MIN`);
//! - unary `-` negates an integer and flips the classical sign of a constant, function or
//!   tuple (`-f(1)`, `-(-f(1)) = f(1)`).
//!
//! Anything else (division by zero, arithmetic on a non-integer) is *undefined*: the
//! evaluation returns the span of the offending operation, and the caller drops the rule
//! instance and reports clingo's `info: operation undefined`.
//!
//! Comparisons follow clingo's total order on symbols
//! ([`SymbolTable::compare`]): `1 < a` holds, `"x" < f(1)` holds.

use crate::ir::Term;
use aspire_base::Span;
use aspire_program::{Symbol, SymbolTable};
use aspire_syntax::ast::{BinOp, CmpOp, UnOp};
use smallvec::SmallVec;
use std::cmp::Ordering;

/// `a op b` on integers, or `None` when undefined.
pub fn int_binary(op: BinOp, a: i32, b: i32) -> Option<i32> {
    Some(match op {
        BinOp::Add => a.wrapping_add(b),
        BinOp::Sub => a.wrapping_sub(b),
        BinOp::Mul => a.wrapping_mul(b),
        BinOp::Div => {
            if b == 0 {
                return None;
            }
            a.wrapping_div(b)
        }
        BinOp::Mod => {
            if b == 0 {
                return None;
            }
            a.wrapping_rem(b)
        }
        BinOp::Pow => {
            if b < 0 {
                if a == 0 {
                    return None;
                }
                0
            } else {
                a.wrapping_pow(b as u32)
            }
        }
        BinOp::And => a & b,
        BinOp::Or => a | b,
        BinOp::Xor => a ^ b,
    })
}

/// `op s`, or `None` when undefined.
pub fn unary(op: UnOp, s: Symbol, symbols: &SymbolTable) -> Option<Symbol> {
    match (op, s.as_int()) {
        (UnOp::Neg, Some(n)) => Some(Symbol::int(n.wrapping_neg())),
        (UnOp::Neg, None) => symbols.flip_sign(s),
        (UnOp::BitNot, Some(n)) => Some(Symbol::int(!n)),
        (UnOp::Abs, Some(n)) => Some(Symbol::int(n.wrapping_abs())),
        _ => None,
    }
}

/// Evaluates `term` under `binding`.
///
/// # Preconditions
/// Every variable of `term` is bound (has a meaningful entry in `binding`).
///
/// # Errors
/// The span of the first undefined operation.
pub fn eval(term: &Term, binding: &[Symbol], symbols: &mut SymbolTable) -> Result<Symbol, Span> {
    match term {
        Term::Sym(s) => Ok(*s),
        Term::Var(v) => Ok(binding[v.raw() as usize]),
        Term::Fun(name, args, neg) => {
            let mut vals: SmallVec<[Symbol; 8]> = SmallVec::with_capacity(args.len());
            for a in args.iter() {
                vals.push(eval(a, binding, symbols)?);
            }
            Ok(symbols.function(*name, &vals, *neg))
        }
        Term::Unary(op, t, span) => {
            let v = eval(t, binding, symbols)?;
            unary(*op, v, symbols).ok_or(*span)
        }
        Term::Binary(op, l, r, span) => {
            let a = eval(l, binding, symbols)?;
            let b = eval(r, binding, symbols)?;
            match (a.as_int(), b.as_int()) {
                (Some(a), Some(b)) => int_binary(*op, a, b).map(Symbol::int).ok_or(*span),
                _ => Err(*span),
            }
        }
    }
}

/// Evaluates a term that mentions no variables (constant folding at rewrite time).
pub fn eval_ground(term: &Term, symbols: &mut SymbolTable) -> Result<Symbol, Span> {
    eval(term, &[], symbols)
}

/// Whether `a op b` holds in clingo's total order.
#[inline]
pub fn compare(op: CmpOp, a: Symbol, b: Symbol, symbols: &SymbolTable) -> bool {
    match op {
        CmpOp::Eq => a == b,
        CmpOp::Ne => a != b,
        _ => {
            let ord = match (a.as_int(), b.as_int()) {
                (Some(x), Some(y)) => x.cmp(&y),
                _ => symbols.compare(a, b),
            };
            match op {
                CmpOp::Lt => ord == Ordering::Less,
                CmpOp::Le => ord != Ordering::Greater,
                CmpOp::Gt => ord == Ordering::Greater,
                CmpOp::Ge => ord != Ordering::Less,
                CmpOp::Eq | CmpOp::Ne => unreachable!("handled above"),
            }
        }
    }
}

/// clingo's order on two symbols (integers compared directly).
#[inline]
pub fn order(a: Symbol, b: Symbol, symbols: &SymbolTable) -> Ordering {
    match (a.as_int(), b.as_int()) {
        (Some(x), Some(y)) => x.cmp(&y),
        _ => symbols.compare(a, b),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ir::VarId;

    fn bin(op: BinOp, a: i32, b: i32) -> Option<i32> {
        int_binary(op, a, b)
    }

    /// The values clingo 5.8.3 prints for these operations (see the module doc).
    #[test]
    fn arithmetic_like_clingo() {
        assert_eq!(bin(BinOp::Pow, 2, -1), Some(0));
        assert_eq!(bin(BinOp::Pow, 0, -1), None);
        assert_eq!(bin(BinOp::Pow, 0, 0), Some(1));
        assert_eq!(bin(BinOp::Pow, -2, 3), Some(-8));
        assert_eq!(bin(BinOp::Pow, 3, 40), Some(689956897));
        assert_eq!(bin(BinOp::Pow, 2, 31), Some(i32::MIN));
        assert_eq!(bin(BinOp::Pow, -1, -3), Some(0));
        assert_eq!(bin(BinOp::Div, -7, 2), Some(-3));
        assert_eq!(bin(BinOp::Mod, -7, 2), Some(-1));
        assert_eq!(bin(BinOp::Mod, 7, -2), Some(1));
        assert_eq!(bin(BinOp::Mod, 7, 0), None);
        assert_eq!(bin(BinOp::Div, 5, 0), None);
        assert_eq!(bin(BinOp::Add, i32::MAX, 1), Some(i32::MIN));
        assert_eq!(bin(BinOp::Div, i32::MIN, -1), Some(i32::MIN));
        assert_eq!(bin(BinOp::Mod, i32::MIN, -1), Some(0));
        assert_eq!(bin(BinOp::Or, 5, 2), Some(7));
        assert_eq!(bin(BinOp::And, 6, 3), Some(2));
        assert_eq!(bin(BinOp::Xor, 6, 3), Some(5));
    }

    #[test]
    fn unary_operations() {
        let mut t = SymbolTable::new();
        let f1 = t.function_str("f", &[Symbol::int(1)], false);
        let nf1 = unary(UnOp::Neg, f1, &t).unwrap();
        assert_eq!(t.to_string(nf1), "-f(1)");
        assert_eq!(unary(UnOp::Neg, nf1, &t), Some(f1));
        assert_eq!(
            unary(UnOp::Abs, Symbol::int(i32::MIN), &t),
            Some(Symbol::int(i32::MIN))
        );
        assert_eq!(
            unary(UnOp::BitNot, Symbol::int(5), &t),
            Some(Symbol::int(-6))
        );
        let s = t.string("s");
        assert_eq!(unary(UnOp::Neg, s, &t), None);
        let a = t.constant_str("a", false);
        assert_eq!(unary(UnOp::Abs, a, &t), None);
        assert_eq!(t.to_string(unary(UnOp::Neg, a, &t).unwrap()), "-a");
    }

    #[test]
    fn evaluation_and_undefined() {
        let mut t = SymbolTable::new();
        let span = Span::default();
        let x = Term::Var(VarId::from_raw(0));
        let plus = Term::Binary(
            BinOp::Add,
            Box::new(x.clone()),
            Box::new(Term::Sym(Symbol::int(1))),
            span,
        );
        assert_eq!(eval(&plus, &[Symbol::int(41)], &mut t), Ok(Symbol::int(42)));
        let a = t.constant_str("a", false);
        assert_eq!(eval(&plus, &[a], &mut t), Err(span));
        let name = t.strings_mut().intern("f");
        let f = Term::Fun(name, vec![plus.clone(), x].into(), false);
        let v = eval(&f, &[Symbol::int(1)], &mut t).unwrap();
        assert_eq!(t.to_string(v), "f(2,1)");
    }

    #[test]
    fn comparisons_follow_the_total_order() {
        let mut t = SymbolTable::new();
        let a = t.constant_str("a", false);
        let s = t.string("x");
        let f = t.function_str("f", &[Symbol::int(1)], false);
        assert!(compare(CmpOp::Lt, Symbol::int(1), a, &t));
        assert!(compare(CmpOp::Lt, s, f, &t));
        assert!(compare(CmpOp::Ge, Symbol::SUP, f, &t));
        assert!(compare(CmpOp::Ne, a, s, &t));
        assert!(compare(CmpOp::Le, Symbol::int(-3), Symbol::int(-3), &t));
    }
}
