//! Pools: the alternatives a term, atom or literal with `;` inside stands for.
//!
//! A pool `t1 ; … ; tn` is a disjunction of alternatives for the enclosing element
//! (clingo's unpooling, `docs/language.md`): `p(1;2)` in a body makes two rules, in a
//! choice two elements. This module only lists the alternatives, outermost structure
//! kept: `f(1;2, a;b)` has the four alternatives `f(1,a) f(1,b) f(2,a) f(2,b)`, in that
//! order. Where the alternatives go (separate statements, separate elements) is
//! decided by [`super::compile`], element by element.
//!
//! Constants are substituted on the way ([`Consts`]): a constant whose value is a pool
//! or an interval then means what it means at the place of use.
//!
//! Invariant: no term returned contains a `TermKind::Pool`, and no atom a `pool`.

use super::consts::Consts;
use aspire_syntax::ast::{Atom, Comparison, Guard, Literal, LiteralKind, Term, TermKind};

/// How deep constant values may refer to other constants (a cycle is an error the
/// grounder reports; this only keeps the checker from looping on one).
const MAX_CONST_DEPTH: u32 = 64;

/// Lists alternatives, substituting constants.
#[derive(Copy, Clone, Debug)]
pub struct Unpool<'a> {
    /// The constants.
    pub consts: &'a Consts,
}

impl Unpool<'_> {
    /// The pool-free alternatives of `t`.
    pub fn term(&self, t: &Term) -> Vec<Term> {
        self.term_at(t, 0)
    }

    fn term_at(&self, t: &Term, depth: u32) -> Vec<Term> {
        let with = |kind: TermKind| Term { span: t.span, kind };
        match &t.kind {
            TermKind::Function { name, args } if args.is_empty() && depth < MAX_CONST_DEPTH => {
                match self.consts.get(*name) {
                    Some(value) => self.term_at(value, depth + 1),
                    None => vec![t.clone()],
                }
            }
            TermKind::Pool(ts) => ts.iter().flat_map(|t| self.term_at(t, depth)).collect(),
            TermKind::Function { name, args } => self
                .product_at(args, depth)
                .into_iter()
                .map(|args| with(TermKind::Function { name: *name, args }))
                .collect(),
            TermKind::Call { name, args } => self
                .product_at(args, depth)
                .into_iter()
                .map(|args| with(TermKind::Call { name: *name, args }))
                .collect(),
            TermKind::Tuple(args) => self
                .product_at(args, depth)
                .into_iter()
                .map(|args| with(TermKind::Tuple(args)))
                .collect(),
            TermKind::Unary(op, a) => self
                .term_at(a, depth)
                .into_iter()
                .map(|a| with(TermKind::Unary(*op, Box::new(a))))
                .collect(),
            TermKind::Binary(op, a, b) => self
                .product_at(&[(**a).clone(), (**b).clone()], depth)
                .into_iter()
                .map(|mut v| {
                    let b = v.pop().expect("two terms");
                    let a = v.pop().expect("two terms");
                    with(TermKind::Binary(*op, Box::new(a), Box::new(b)))
                })
                .collect(),
            TermKind::Interval(a, b) => self
                .product_at(&[(**a).clone(), (**b).clone()], depth)
                .into_iter()
                .map(|mut v| {
                    let b = v.pop().expect("two terms");
                    let a = v.pop().expect("two terms");
                    with(TermKind::Interval(Box::new(a), Box::new(b)))
                })
                .collect(),
            _ => vec![t.clone()],
        }
    }

    /// Every combination of the alternatives of `ts`, in order (one empty list for
    /// none).
    pub fn product(&self, ts: &[Term]) -> Vec<Vec<Term>> {
        self.product_at(ts, 0)
    }

    fn product_at(&self, ts: &[Term], depth: u32) -> Vec<Vec<Term>> {
        let alts: Vec<Vec<Term>> = ts.iter().map(|t| self.term_at(t, depth)).collect();
        combinations(&alts)
    }

    /// The pool-free alternatives of an atom: each argument list of a top-level pool
    /// `p(X,1;Y,2)`, each with its own argument pools expanded.
    pub fn atom(&self, a: &Atom) -> Vec<Atom> {
        std::iter::once(&a.args)
            .chain(a.pool.iter())
            .flat_map(|args| self.product(args))
            .map(|args| Atom {
                span: a.span,
                negated: a.negated,
                name: a.name,
                args,
                pool: Vec::new(),
            })
            .collect()
    }

    /// The pool-free alternatives of a literal.
    pub fn literal(&self, l: &Literal) -> Vec<Literal> {
        let with = |kind: LiteralKind| Literal {
            span: l.span,
            sign: l.sign,
            kind,
        };
        match &l.kind {
            LiteralKind::Atom(a) => self
                .atom(a)
                .into_iter()
                .map(|a| with(LiteralKind::Atom(a)))
                .collect(),
            LiteralKind::Comparison(c) => {
                let mut terms = vec![c.left.clone()];
                terms.extend(c.guards.iter().map(|g| g.term.clone()));
                self.product(&terms)
                    .into_iter()
                    .map(|ts| {
                        let mut ts = ts.into_iter();
                        let left = ts.next().expect("the left term is first");
                        let guards = c
                            .guards
                            .iter()
                            .zip(ts)
                            .map(|(g, term)| Guard {
                                span: g.span,
                                op: g.op,
                                term,
                            })
                            .collect();
                        with(LiteralKind::Comparison(Comparison {
                            span: c.span,
                            left,
                            guards,
                        }))
                    })
                    .collect()
            }
            LiteralKind::Boolean(_) => vec![l.clone()],
        }
    }

    /// Every combination of the alternatives of a conjunction of literals.
    pub fn conjunction(&self, ls: &[Literal]) -> Vec<Vec<Literal>> {
        let alts: Vec<Vec<Literal>> = ls.iter().map(|l| self.literal(l)).collect();
        combinations(&alts)
    }

    /// The alternatives of an optional guard (one `None` for none).
    pub fn guard(&self, g: &Option<Guard>) -> Vec<Option<Guard>> {
        match g {
            None => vec![None],
            Some(g) => self
                .term(&g.term)
                .into_iter()
                .map(|term| {
                    Some(Guard {
                        span: g.span,
                        op: g.op,
                        term,
                    })
                })
                .collect(),
        }
    }
}

/// Every way to pick one alternative of each position, in order.
pub fn combinations<T: Clone>(alts: &[Vec<T>]) -> Vec<Vec<T>> {
    let mut out: Vec<Vec<T>> = vec![Vec::new()];
    for a in alts {
        out = out
            .into_iter()
            .flat_map(|prefix| {
                a.iter().map(move |x| {
                    let mut v = prefix.clone();
                    v.push(x.clone());
                    v
                })
            })
            .collect();
    }
    out
}
