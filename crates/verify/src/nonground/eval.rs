//! Terms under a substitution: evaluation (with clingo's arithmetic) and matching.
//!
//! **Evaluation.** A term evaluates to a *set* of ground terms: one for most terms,
//! every integer of the range for an interval `l..r` (none when `l > r`), the product
//! of the arguments' values for a function or tuple. An undefined operation (arithmetic
//! on a non-integer, division or remainder by zero, `0 ** -1`, `-"s"`) gives no value,
//! and the caller drops the instance that needed it, as clingo does (with its
//! `operation undefined` info). Integers are 32 bits and arithmetic wraps, as clingo's
//! does; measured on clingo 5.8.3:
//!
//! - `/` rounds towards zero (`-7/2 = -3`), `\` has the dividend's sign (`-7\2 = -1`);
//! - `a ** b` with `b < 0` is `0` (also `1 ** -3`), undefined for `a = 0`; `0 ** 0 = 1`;
//!   a large power wraps (`2 ** 31 = -2147483648`, `2 ** 40 = 0`);
//! - `&`, `?`, `^`, `~` are two's-complement bitwise operations;
//! - `|x|` of the smallest integer is itself, and `-t` of a function, constant or tuple
//!   flips its classical sign (`-(-f(1)) = f(1)`, `-(1,2)` is a negated tuple).
//!
//! **Matching** a term against a ground value binds the term's unbound variables, as
//! clingo does for a positive body atom: structurally through functions and tuples,
//! and by inverting `X + c`, `c + X`, `X - c`, `c - X`, `c * X`, `X * c` and `-X`
//! (clingo accepts `q(X) :- p(X+1).`). A term whose unbound variables sit anywhere else
//! cannot bind them: that is an unsafe variable, reported to the caller.

use super::ir::{Term, Var};
use aspire_program::{Symbol, SymbolRef, SymbolTable};
use aspire_syntax::ast::{BinOp, UnOp};

/// A substitution: the value of each variable of a statement, if bound.
pub type Subst = Vec<Option<Symbol>>;

/// Evaluates `t` under `s` and appends its values to `out` (nothing if undefined);
/// `Err(v)` if the unbound variable `v` is needed.
pub fn eval(t: &Term, s: &Subst, tab: &mut SymbolTable, out: &mut Vec<Symbol>) -> Result<(), Var> {
    match t {
        Term::Sym(x) => out.push(*x),
        Term::Var(v) => match s[*v] {
            Some(x) => out.push(x),
            None => return Err(*v),
        },
        Term::Fun(name, args) => {
            for vals in eval_all(args, s, tab)? {
                out.push(tab.function(*name, &vals, false));
            }
        }
        Term::Tuple(args) => {
            for vals in eval_all(args, s, tab)? {
                out.push(tab.tuple(&vals));
            }
        }
        Term::Unary(op, a) => {
            let mut xs = Vec::new();
            eval(a, s, tab, &mut xs)?;
            out.extend(xs.into_iter().filter_map(|x| unary(*op, x, tab)));
        }
        Term::Binary(op, a, b) => {
            let (mut xs, mut ys) = (Vec::new(), Vec::new());
            eval(a, s, tab, &mut xs)?;
            eval(b, s, tab, &mut ys)?;
            for &x in &xs {
                for &y in &ys {
                    if let (Some(x), Some(y)) = (x.as_int(), y.as_int())
                        && let Some(z) = binary(*op, x, y)
                    {
                        out.push(Symbol::int(z));
                    }
                }
            }
        }
        Term::Interval(a, b) => {
            let (mut xs, mut ys) = (Vec::new(), Vec::new());
            eval(a, s, tab, &mut xs)?;
            eval(b, s, tab, &mut ys)?;
            for &x in &xs {
                for &y in &ys {
                    if let (Some(lo), Some(hi)) = (x.as_int(), y.as_int()) {
                        out.extend((lo..=hi).map(Symbol::int));
                    }
                }
            }
        }
    }
    Ok(())
}

/// Every combination of the values of `args` (empty if some argument has none).
pub fn eval_all(args: &[Term], s: &Subst, tab: &mut SymbolTable) -> Result<Vec<Vec<Symbol>>, Var> {
    let mut alts = Vec::with_capacity(args.len());
    for a in args {
        let mut vals = Vec::new();
        eval(a, s, tab, &mut vals)?;
        alts.push(vals);
    }
    Ok(super::unpool::combinations(&alts))
}

/// The single value of `t`, if it has exactly one.
pub fn eval_one(t: &Term, s: &Subst, tab: &mut SymbolTable) -> Result<Option<Symbol>, Var> {
    let mut out = Vec::new();
    eval(t, s, tab, &mut out)?;
    Ok(if out.len() == 1 { Some(out[0]) } else { None })
}

/// `op x`, or `None` where clingo's operation is undefined.
pub fn unary(op: UnOp, x: Symbol, tab: &SymbolTable) -> Option<Symbol> {
    match (op, x.as_int()) {
        (UnOp::Neg, Some(n)) => Some(Symbol::int(n.wrapping_neg())),
        (UnOp::Neg, None) if x.is_function() => tab.flip_sign(x),
        (UnOp::BitNot, Some(n)) => Some(Symbol::int(!n)),
        (UnOp::Abs, Some(n)) => Some(Symbol::int(n.wrapping_abs())),
        _ => None,
    }
}

/// `x op y` on integers, or `None` where clingo's operation is undefined.
pub fn binary(op: BinOp, x: i32, y: i32) -> Option<i32> {
    Some(match op {
        BinOp::Add => x.wrapping_add(y),
        BinOp::Sub => x.wrapping_sub(y),
        BinOp::Mul => x.wrapping_mul(y),
        BinOp::Div if y == 0 => return None,
        BinOp::Div => x.wrapping_div(y),
        BinOp::Mod if y == 0 => return None,
        BinOp::Mod => x.wrapping_rem(y),
        BinOp::Pow if y < 0 => return if x == 0 { None } else { Some(0) },
        BinOp::Pow => x.wrapping_pow(y as u32),
        BinOp::And => x & y,
        BinOp::Or => x | y,
        BinOp::Xor => x ^ y,
    })
}

/// Whether `t` has a variable unbound in `s`.
pub fn has_unbound(t: &Term, s: &Subst) -> bool {
    match t {
        Term::Sym(_) => false,
        Term::Var(v) => s[*v].is_none(),
        Term::Fun(_, args) | Term::Tuple(args) => args.iter().any(|a| has_unbound(a, s)),
        Term::Unary(_, a) => has_unbound(a, s),
        Term::Binary(_, a, b) | Term::Interval(a, b) => has_unbound(a, s) || has_unbound(b, s),
    }
}

/// Whether matching can bind the unbound variables of `t` (see the module doc).
pub fn bindable(t: &Term, s: &Subst) -> bool {
    if !has_unbound(t, s) {
        return true;
    }
    match t {
        Term::Var(_) => true,
        Term::Fun(_, args) | Term::Tuple(args) => args.iter().all(|a| bindable(a, s)),
        Term::Unary(UnOp::Neg, a) => bindable(a, s),
        Term::Binary(BinOp::Add | BinOp::Sub | BinOp::Mul, a, b) => {
            match (has_unbound(a, s), has_unbound(b, s)) {
                (true, false) => bindable(a, s),
                (false, true) => bindable(b, s),
                _ => false,
            }
        }
        _ => false,
    }
}

/// Matches `t` against the ground `v`, binding unbound variables of `t` (each pushed on
/// `trail`, for the caller to undo). `Ok(false)` when they do not match (bindings made
/// so far stay on the trail); `Err(x)` when the unbound variable `x` sits where
/// matching cannot bind it.
pub fn matches(
    t: &Term,
    v: Symbol,
    s: &mut Subst,
    trail: &mut Vec<Var>,
    tab: &mut SymbolTable,
) -> Result<bool, Var> {
    if !has_unbound(t, s) {
        let mut vals = Vec::new();
        eval(t, s, tab, &mut vals)?;
        return Ok(vals.contains(&v));
    }
    match t {
        Term::Var(x) => {
            s[*x] = Some(v);
            trail.push(*x);
            Ok(true)
        }
        Term::Fun(name, args) => match tab.get(v) {
            SymbolRef::Fun {
                name: n,
                args: vargs,
                negative: false,
            } if n == *name && vargs.len() == args.len() => {
                let vargs = vargs.to_vec();
                match_args(args, &vargs, s, trail, tab)
            }
            _ => Ok(false),
        },
        Term::Tuple(args) => {
            let empty = tab.empty_name();
            match tab.get(v) {
                SymbolRef::Fun {
                    name,
                    args: vargs,
                    negative: false,
                } if name == empty && vargs.len() == args.len() => {
                    let vargs = vargs.to_vec();
                    match_args(args, &vargs, s, trail, tab)
                }
                _ => Ok(false),
            }
        }
        Term::Unary(UnOp::Neg, a) => match v.as_int() {
            Some(n) => matches(a, Symbol::int(n.wrapping_neg()), s, trail, tab),
            None if v.is_function() => match tab.flip_sign(v) {
                Some(w) => matches(a, w, s, trail, tab),
                None => Ok(false),
            },
            None => Ok(false),
        },
        Term::Binary(op @ (BinOp::Add | BinOp::Sub | BinOp::Mul), a, b) => {
            let Some(n) = v.as_int() else {
                return Ok(false);
            };
            let (free, fixed, free_is_left) = if has_unbound(a, s) && !has_unbound(b, s) {
                (a, b, true)
            } else if has_unbound(b, s) && !has_unbound(a, s) {
                (b, a, false)
            } else {
                return Err(first_unbound(t, s));
            };
            let Some(c) = eval_one(fixed, s, tab)?.and_then(Symbol::as_int) else {
                return Ok(false);
            };
            let want = match op {
                BinOp::Add => n.wrapping_sub(c),
                // free - c = n  or  c - free = n
                BinOp::Sub if free_is_left => n.wrapping_add(c),
                BinOp::Sub => c.wrapping_sub(n),
                _ if c == 0 => return Err(first_unbound(t, s)),
                _ if n.wrapping_rem(c) != 0 => return Ok(false),
                _ => n.wrapping_div(c),
            };
            matches(free, Symbol::int(want), s, trail, tab)
        }
        _ => Err(first_unbound(t, s)),
    }
}

fn match_args(
    args: &[Term],
    vals: &[Symbol],
    s: &mut Subst,
    trail: &mut Vec<Var>,
    tab: &mut SymbolTable,
) -> Result<bool, Var> {
    for (a, &x) in args.iter().zip(vals) {
        if !matches(a, x, s, trail, tab)? {
            return Ok(false);
        }
    }
    Ok(true)
}

/// The first unbound variable of `t` (for an unsafe-variable report).
pub fn first_unbound(t: &Term, s: &Subst) -> Var {
    let mut vs = Vec::new();
    vars(t, &mut vs);
    vs.into_iter().find(|&v| s[v].is_none()).unwrap_or_default()
}

/// Appends the variables of `t` (with repetitions).
pub fn vars(t: &Term, out: &mut Vec<Var>) {
    match t {
        Term::Sym(_) => {}
        Term::Var(v) => out.push(*v),
        Term::Fun(_, args) | Term::Tuple(args) => args.iter().for_each(|a| vars(a, out)),
        Term::Unary(_, a) => vars(a, out),
        Term::Binary(_, a, b) | Term::Interval(a, b) => {
            vars(a, out);
            vars(b, out);
        }
    }
}

/// Undoes the bindings made since the trail had length `mark`.
pub fn undo(s: &mut Subst, trail: &mut Vec<Var>, mark: usize) {
    for v in trail.drain(mark..) {
        s[v] = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arithmetic_is_clingos() {
        use BinOp::*;
        assert_eq!(binary(Div, -7, 2), Some(-3));
        assert_eq!(binary(Div, 7, -2), Some(-3));
        assert_eq!(binary(Mod, -7, 2), Some(-1));
        assert_eq!(binary(Mod, 7, -2), Some(1));
        assert_eq!(binary(Mod, -7, -2), Some(-1));
        assert_eq!(binary(Pow, 2, -1), Some(0));
        assert_eq!(binary(Pow, 1, -3), Some(0));
        assert_eq!(binary(Pow, 0, -1), None);
        assert_eq!(binary(Pow, 0, 0), Some(1));
        assert_eq!(binary(Pow, -2, 3), Some(-8));
        assert_eq!(binary(Pow, 2, 31), Some(i32::MIN));
        assert_eq!(binary(Pow, 2, 40), Some(0));
        assert_eq!(binary(And, -5, 3), Some(3));
        assert_eq!(binary(Or, -5, 3), Some(-5));
        assert_eq!(binary(Xor, -5, 3), Some(-8));
        assert_eq!(binary(Add, i32::MAX, 1), Some(i32::MIN));
        assert_eq!(binary(Div, 1, 0), None);
        assert_eq!(binary(Mod, 1, 0), None);
        let t = SymbolTable::new();
        assert_eq!(
            unary(UnOp::BitNot, Symbol::int(5), &t),
            Some(Symbol::int(-6))
        );
        assert_eq!(
            unary(UnOp::Abs, Symbol::int(i32::MIN), &t),
            Some(Symbol::int(i32::MIN))
        );
    }

    #[test]
    fn matching_inverts_linear_terms() {
        let mut t = SymbolTable::new();
        let mut s: Subst = vec![None];
        let mut trail = Vec::new();
        // 2*X against 6 binds X = 3; against 5 fails.
        let two_x = Term::Binary(
            BinOp::Mul,
            Box::new(Term::Sym(Symbol::int(2))),
            Box::new(Term::Var(0)),
        );
        assert_eq!(
            matches(&two_x, Symbol::int(6), &mut s, &mut trail, &mut t),
            Ok(true)
        );
        assert_eq!(s[0], Some(Symbol::int(3)));
        undo(&mut s, &mut trail, 0);
        assert_eq!(
            matches(&two_x, Symbol::int(5), &mut s, &mut trail, &mut t),
            Ok(false)
        );
        // X/2 cannot bind X.
        let half = Term::Binary(
            BinOp::Div,
            Box::new(Term::Var(0)),
            Box::new(Term::Sym(Symbol::int(2))),
        );
        assert_eq!(
            matches(&half, Symbol::int(1), &mut s, &mut trail, &mut t),
            Err(0)
        );
    }
}
