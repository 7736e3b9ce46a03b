//! Matching non-ground terms against symbols.
//!
//! When a body literal `p(X, f(Y), Z+1)` is joined with the atoms of `p`, each argument
//! is either *bound* (all its variables have values: it is evaluated and compared, or
//! used as an index key) or a *pattern* that binds variables by matching. A [`Pat`] is
//! compiled once per plan from a term and the set of variables bound before it:
//! - a variable seen for the first time binds ([`Pat::Bind`]);
//! - a function term matches a function symbol of the same name, arity and sign
//!   argument by argument ([`Pat::Fun`]);
//! - a *linear* term `a*X + b` in one unbound variable (integer constants `a != 0`,
//!   `b`) is inverted: the symbol `v` gives `X = (v - b) / a` when the division is exact
//!   ([`Pat::Linear`]), as gringo does (`p(X) :- q(X+1).` is safe);
//! - `-p` (not over a binary operation) inverts the unary minus, for integers and for
//!   the classical sign of functions, and matches `p` ([`Pat::Neg`]; `---X` works);
//! - anything else with an unbound variable cannot be matched: the literal must wait
//!   until those variables are bound ([`compile`] returns `None`).
//!
//! Invariant: after a successful [`matches()`], every variable the pattern binds has its
//! value in the binding array; a failed match may leave garbage in those slots, which is
//! harmless because the plan never reads a variable before the step that binds it.

use crate::instantiate::eval;
use crate::ir::{Term, VarId};
use aspire_base::StrId;
use aspire_program::{Symbol, SymbolRef, SymbolTable};
use aspire_syntax::ast::{BinOp, UnOp};
use smallvec::SmallVec;

/// A set of variables of one rule.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct VarSet(SmallVec<[u64; 2]>);

impl VarSet {
    /// The empty set.
    pub fn new() -> VarSet {
        VarSet::default()
    }
    /// Whether `v` is in the set.
    #[inline]
    pub fn contains(&self, v: VarId) -> bool {
        let i = v.raw() as usize;
        self.0.get(i / 64).is_some_and(|w| w & (1 << (i % 64)) != 0)
    }
    /// Adds `v`; returns whether it was new.
    pub fn insert(&mut self, v: VarId) -> bool {
        let i = v.raw() as usize;
        if self.0.len() <= i / 64 {
            self.0.resize(i / 64 + 1, 0);
        }
        let was = self.0[i / 64] & (1 << (i % 64)) != 0;
        self.0[i / 64] |= 1 << (i % 64);
        !was
    }
    /// Whether every variable of `term` is in the set.
    pub fn covers(&self, term: &Term) -> bool {
        let mut all = true;
        term.for_each_var(&mut |v| all &= self.contains(v));
        all
    }
    /// The variables of the set, ascending.
    pub fn iter(&self) -> impl Iterator<Item = VarId> + '_ {
        self.0.iter().enumerate().flat_map(|(w, &bits)| {
            (0..64)
                .filter(move |b| bits & (1u64 << b) != 0)
                .map(move |b| VarId::from_raw((w * 64 + b) as u32))
        })
    }
}

/// A compiled pattern (see the module doc).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Pat {
    /// Compare with the value of a term whose variables are all bound.
    Eq(Term),
    /// Bind a variable.
    Bind(VarId),
    /// A function of this name, sign and arity.
    Fun(StrId, Box<[Pat]>, bool),
    /// `mul * var + add` with `var` unbound.
    Linear {
        /// The variable.
        var: VarId,
        /// The coefficient (non-zero).
        mul: i32,
        /// The constant.
        add: i32,
    },
    /// `-p` with `p` a pattern: the symbol is negated (integer or classical sign), then
    /// matched against `p`.
    Neg(Box<Pat>),
}

/// Compiles `term` into a pattern, given the variables `bound` before it; on success
/// adds the variables the pattern binds to `bound`. `None` if some variable cannot be
/// bound by matching (then `bound` is unchanged).
pub fn compile(term: &Term, bound: &mut VarSet) -> Option<Pat> {
    let mut trial = bound.clone();
    let pat = compile_in(term, &mut trial)?;
    *bound = trial;
    Some(pat)
}

fn compile_in(term: &Term, bound: &mut VarSet) -> Option<Pat> {
    Some(match compile_part(term, bound)? {
        Part::Covered => Pat::Eq(term.clone()),
        Part::Pat(p) => p,
    })
}

/// What [`compile_part`] made of a subterm. A subterm whose variables were all bound
/// before it is compared with its value; saying so bottom-up, and cloning the term
/// into [`Pat::Eq`] only at the top of a covered subterm, keeps compiling linear in the
/// size of the term (asking [`VarSet::covers`] at every level would be quadratic in
/// its depth, and terms nest up to `aspire_syntax::MAX_DEPTH` levels).
enum Part {
    Covered,
    Pat(Pat),
}

fn compile_part(term: &Term, bound: &mut VarSet) -> Option<Part> {
    Some(match term {
        Term::Var(v) if bound.contains(*v) => Part::Covered,
        Term::Var(v) => {
            bound.insert(*v);
            Part::Pat(Pat::Bind(*v))
        }
        Term::Fun(name, args, neg) => {
            let mut parts = Vec::with_capacity(args.len());
            for a in args.iter() {
                parts.push(compile_part(a, bound)?);
            }
            if parts.iter().all(|p| matches!(p, Part::Covered)) {
                return Some(Part::Covered);
            }
            let pats = parts
                .into_iter()
                .zip(args.iter())
                .map(|(p, a)| match p {
                    Part::Covered => Pat::Eq(a.clone()),
                    Part::Pat(p) => p,
                })
                .collect();
            Part::Pat(Pat::Fun(*name, pats, *neg))
        }
        Term::Unary(UnOp::Neg, inner, _) if !matches!(**inner, Term::Binary(..)) => {
            match compile_part(inner, bound)? {
                Part::Covered => Part::Covered,
                Part::Pat(p) => Part::Pat(Pat::Neg(Box::new(p))),
            }
        }
        _ if bound.covers(term) => Part::Covered,
        _ => {
            let (var, mul, add) = linear(term)?;
            if mul == 0 || bound.contains(var) {
                return None;
            }
            bound.insert(var);
            Part::Pat(Pat::Linear { var, mul, add })
        }
    })
}

/// `term` as `mul * var + add` over integer constants, if it has that form with exactly
/// one occurrence of one variable.
fn linear(term: &Term) -> Option<(VarId, i32, i32)> {
    fn go(t: &Term) -> Option<(Option<VarId>, i32, i32)> {
        match t {
            Term::Var(v) => Some((Some(*v), 1, 0)),
            Term::Sym(s) => Some((None, 0, s.as_int()?)),
            Term::Unary(UnOp::Neg, inner, _) => {
                let (v, m, a) = go(inner)?;
                Some((v, m.checked_neg()?, a.checked_neg()?))
            }
            Term::Binary(op @ (BinOp::Add | BinOp::Sub), l, r, _) => {
                let (vl, ml, al) = go(l)?;
                let (vr, mr, ar) = go(r)?;
                if vl.is_some() && vr.is_some() {
                    return None;
                }
                let (mr, ar) = if *op == BinOp::Sub {
                    (mr.checked_neg()?, ar.checked_neg()?)
                } else {
                    (mr, ar)
                };
                Some((vl.or(vr), ml.checked_add(mr)?, al.checked_add(ar)?))
            }
            Term::Binary(BinOp::Mul, l, r, _) => {
                let (vl, ml, al) = go(l)?;
                let (vr, mr, ar) = go(r)?;
                match (vl, vr) {
                    (Some(v), None) => Some((Some(v), ml.checked_mul(ar)?, al.checked_mul(ar)?)),
                    (None, Some(v)) => Some((Some(v), mr.checked_mul(al)?, ar.checked_mul(al)?)),
                    (None, None) => Some((None, 0, al.checked_mul(ar)?)),
                    (Some(_), Some(_)) => None,
                }
            }
            _ => None,
        }
    }
    let (v, m, a) = go(term)?;
    Some((v?, m, a))
}

/// Matches `value` against `pat`, binding variables in `binding`.
///
/// # Errors
/// `Err(span)` if evaluating a bound subterm was undefined (the caller reports it).
#[inline]
pub fn matches(
    pat: &Pat,
    value: Symbol,
    binding: &mut [Symbol],
    symbols: &mut SymbolTable,
) -> Result<bool, aspire_base::Span> {
    match pat {
        Pat::Bind(v) => {
            binding[v.raw() as usize] = value;
            Ok(true)
        }
        Pat::Eq(Term::Var(v)) => Ok(binding[v.raw() as usize] == value),
        Pat::Eq(Term::Sym(s)) => Ok(*s == value),
        Pat::Eq(t) => Ok(eval::eval(t, binding, symbols)? == value),
        Pat::Fun(name, pats, neg) => {
            let SymbolRef::Fun {
                name: n,
                args,
                negative,
            } = symbols.get(value)
            else {
                return Ok(false);
            };
            if n != *name || negative != *neg || args.len() != pats.len() {
                return Ok(false);
            }
            // The arguments are copied out so that nested evaluation may intern symbols.
            let args: SmallVec<[Symbol; 8]> = SmallVec::from_slice(args);
            for (p, a) in pats.iter().zip(args) {
                if !matches(p, a, binding, symbols)? {
                    return Ok(false);
                }
            }
            Ok(true)
        }
        Pat::Linear { var, mul, add } => {
            let Some(v) = value.as_int() else {
                return Ok(false);
            };
            let diff = v as i64 - *add as i64;
            if diff % *mul as i64 != 0 {
                return Ok(false);
            }
            let x = diff / *mul as i64;
            let Ok(x) = i32::try_from(x) else {
                return Ok(false);
            };
            binding[var.raw() as usize] = Symbol::int(x);
            Ok(true)
        }
        Pat::Neg(inner) => match eval::unary(UnOp::Neg, value, symbols) {
            Some(x) => matches(inner, x, binding, symbols),
            None => Ok(false),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aspire_base::Span;

    fn var(i: u32) -> Term {
        Term::Var(VarId::from_raw(i))
    }
    fn int(n: i32) -> Term {
        Term::Sym(Symbol::int(n))
    }
    fn bin(op: BinOp, l: Term, r: Term) -> Term {
        Term::Binary(op, Box::new(l), Box::new(r), Span::default())
    }

    #[test]
    fn linear_terms_are_inverted() {
        let mut t = SymbolTable::new();
        let mut bound = VarSet::new();
        // 2*X + 1
        let term = bin(BinOp::Add, bin(BinOp::Mul, int(2), var(0)), int(1));
        let pat = compile(&term, &mut bound).unwrap();
        assert_eq!(
            pat,
            Pat::Linear {
                var: VarId::from_raw(0),
                mul: 2,
                add: 1
            }
        );
        assert!(bound.contains(VarId::from_raw(0)));
        let mut b = vec![Symbol::int(0)];
        assert_eq!(matches(&pat, Symbol::int(7), &mut b, &mut t), Ok(true));
        assert_eq!(b[0], Symbol::int(3));
        assert_eq!(matches(&pat, Symbol::int(8), &mut b, &mut t), Ok(false));
        // 3 - X
        let mut bound = VarSet::new();
        let pat = compile(&bin(BinOp::Sub, int(3), var(0)), &mut bound).unwrap();
        assert_eq!(matches(&pat, Symbol::int(1), &mut b, &mut t), Ok(true));
        assert_eq!(b[0], Symbol::int(2));
    }

    #[test]
    fn non_linear_terms_wait() {
        let mut bound = VarSet::new();
        assert_eq!(compile(&bin(BinOp::Mul, var(0), var(0)), &mut bound), None);
        assert_eq!(compile(&bin(BinOp::Add, var(0), var(1)), &mut bound), None);
        assert_eq!(compile(&bin(BinOp::Div, var(0), int(2)), &mut bound), None);
        assert!(!bound.contains(VarId::from_raw(0)));
        bound.insert(VarId::from_raw(1));
        // X + Y with Y bound is not linear with constant coefficients (gringo agrees).
        assert_eq!(compile(&bin(BinOp::Add, var(0), var(1)), &mut bound), None);
    }

    #[test]
    fn functions_and_repeated_variables() {
        let mut t = SymbolTable::new();
        let f = t.strings_mut().intern("f");
        // f(X, X)
        let term = Term::Fun(f, vec![var(0), var(0)].into(), false);
        let mut bound = VarSet::new();
        let pat = compile(&term, &mut bound).unwrap();
        let mut b = vec![Symbol::int(0)];
        let f11 = t.function(f, &[Symbol::int(1), Symbol::int(1)], false);
        let f12 = t.function(f, &[Symbol::int(1), Symbol::int(2)], false);
        let nf11 = t.flip_sign(f11).unwrap();
        assert_eq!(matches(&pat, f11, &mut b, &mut t), Ok(true));
        assert_eq!(matches(&pat, f12, &mut b, &mut t), Ok(false));
        assert_eq!(matches(&pat, nf11, &mut b, &mut t), Ok(false));
        assert_eq!(matches(&pat, Symbol::int(3), &mut b, &mut t), Ok(false));
    }

    #[test]
    fn unary_minus_inverts_signs() {
        let mut t = SymbolTable::new();
        let mut bound = VarSet::new();
        let pat = compile(
            &Term::Unary(UnOp::Neg, Box::new(var(0)), Span::default()),
            &mut bound,
        )
        .unwrap();
        let mut b = vec![Symbol::int(0)];
        assert_eq!(matches(&pat, Symbol::int(-4), &mut b, &mut t), Ok(true));
        assert_eq!(b[0], Symbol::int(4));
        let nf = t.function_str("f", &[Symbol::int(1)], true);
        assert_eq!(matches(&pat, nf, &mut b, &mut t), Ok(true));
        assert_eq!(t.to_string(b[0]), "f(1)");
    }

    #[test]
    fn var_sets() {
        let mut s = VarSet::new();
        assert!(s.insert(VarId::from_raw(70)));
        assert!(!s.insert(VarId::from_raw(70)));
        s.insert(VarId::from_raw(3));
        let v: Vec<u32> = s.iter().map(|v| v.raw()).collect();
        assert_eq!(v, vec![3, 70]);
    }
}
