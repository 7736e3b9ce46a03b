//! Lowering rules, literals and terms to the checker's `ir`: the part of [`super::compile`]
//! below the statement level.
//!
//! Each function returns the *alternatives* its node stands for (pools, listed by
//! `unpool`): a body is a list of bodies, a head a list of heads, whose combinations
//! the statement makes into separate statements; inside a choice, an aggregate or a
//! condition the alternatives are separate elements instead (see `compile`). Terms are
//! folded to their value where they are ground and have exactly one, so that the
//! evaluator does not recompute them for every instance.

use super::NgError;
use super::compile::{Compiler, Sc};
use super::eval;
use super::ir::*;
use super::unpool::combinations;
use aspire_program::Symbol;
use aspire_syntax::ast::{self, AggregateFunction, BodyLiteral, Sign, TermKind};

impl Compiler<'_> {
    /// Every `(head, body)` a rule stands for.
    pub(super) fn rule(
        &mut self,
        head: &ast::Head,
        body: &[BodyLiteral],
        sc: &mut Sc,
    ) -> Result<Vec<(Head, Vec<BodyElem>)>, NgError> {
        let heads = self.head(head, sc)?;
        let bodies = self.body(body, sc)?;
        let mut out = Vec::new();
        for h in &heads {
            for b in &bodies {
                out.push((h.clone(), b.clone()));
            }
        }
        Ok(out)
    }

    pub(super) fn head(&mut self, h: &ast::Head, sc: &mut Sc) -> Result<Vec<Head>, NgError> {
        Ok(match h {
            ast::Head::Empty => vec![Head::None],
            ast::Head::Literal(l) => self
                .up
                .literal(l)
                .iter()
                .map(|l| self.lit(l, sc).map(Head::Lit))
                .collect::<Result<_, _>>()?,
            ast::Head::Disjunction(es) => {
                // Per element: its literal's alternatives (separate rules), each with
                // the element's condition alternatives (separate elements).
                let mut per: Vec<Vec<Vec<CondLit>>> = Vec::new();
                for e in es {
                    let conds = self.up.conjunction(&e.condition);
                    let mut alts = Vec::new();
                    for l in self.up.literal(&e.literal) {
                        let mut elems = Vec::new();
                        for c in &conds {
                            elems.push(self.cond_lit(&l, c, sc)?);
                        }
                        alts.push(elems);
                    }
                    per.push(alts);
                }
                combinations(&per)
                    .into_iter()
                    .map(|v| Head::Disj(v.concat()))
                    .collect()
            }
            ast::Head::Choice(s) => {
                let mut elems = Vec::new();
                for e in &s.elements {
                    for l in self.up.literal(&e.literal) {
                        for c in self.up.conjunction(&e.condition) {
                            let lit = self.cond_lit(&l, &c, sc)?;
                            elems.push(HeadElem { tuple: None, lit });
                        }
                    }
                }
                self.with_guards(&s.left, &s.right, sc, |left, right| Head::Choice {
                    func: AggregateFunction::Count,
                    left,
                    right,
                    elems: elems.clone(),
                })?
            }
            ast::Head::Aggregate(a) => {
                let mut elems = Vec::new();
                for e in &a.elements {
                    for ts in self.up.product(&e.terms) {
                        let tuple: Vec<Term> = ts
                            .iter()
                            .map(|t| self.term(t, sc))
                            .collect::<Result<_, _>>()?;
                        for l in self.up.literal(&e.literal.literal) {
                            for c in self.up.conjunction(&e.literal.condition) {
                                let lit = self.cond_lit(&l, &c, sc)?;
                                elems.push(HeadElem {
                                    tuple: Some(tuple.clone()),
                                    lit,
                                });
                            }
                        }
                    }
                }
                self.with_guards(&a.left, &a.right, sc, |left, right| Head::Choice {
                    func: a.function,
                    left,
                    right,
                    elems: elems.clone(),
                })?
            }
        })
    }

    /// One value of `make` per combination of the guards' alternatives.
    pub(super) fn with_guards<T>(
        &mut self,
        left: &Option<ast::Guard>,
        right: &Option<ast::Guard>,
        sc: &mut Sc,
        make: impl Fn(Option<Guard>, Option<Guard>) -> T,
    ) -> Result<Vec<T>, NgError> {
        let mut out = Vec::new();
        for l in self.up.guard(left) {
            for r in self.up.guard(right) {
                let l = l.as_ref().map(|g| self.guard(g, sc)).transpose()?;
                let r = r.as_ref().map(|g| self.guard(g, sc)).transpose()?;
                out.push(make(l, r));
            }
        }
        Ok(out)
    }

    pub(super) fn guard(&mut self, g: &ast::Guard, sc: &mut Sc) -> Result<Guard, NgError> {
        Ok(Guard {
            op: g.op,
            term: self.term(&g.term, sc)?,
        })
    }

    pub(super) fn cond_lit(
        &mut self,
        l: &ast::Literal,
        cond: &[ast::Literal],
        sc: &mut Sc,
    ) -> Result<CondLit, NgError> {
        Ok(CondLit {
            lit: self.lit(l, sc)?,
            cond: self.lits(cond, sc)?,
            globals: Vec::new(),
        })
    }

    pub(super) fn lits(
        &mut self,
        ls: &[ast::Literal],
        sc: &mut Sc,
    ) -> Result<Vec<BodyElem>, NgError> {
        ls.iter()
            .map(|l| self.lit(l, sc).map(BodyElem::Lit))
            .collect()
    }

    /// Every body a rule body stands for.
    pub(super) fn body(
        &mut self,
        b: &[BodyLiteral],
        sc: &mut Sc,
    ) -> Result<Vec<Vec<BodyElem>>, NgError> {
        let mut per = Vec::new();
        for bl in b {
            per.push(self.body_lit(bl, sc)?);
        }
        Ok(combinations(&per)
            .into_iter()
            .map(|v: Vec<Vec<BodyElem>>| v.concat())
            .collect())
    }

    /// The alternatives of one conjunct, each a list of conjuncts.
    pub(super) fn body_lit(
        &mut self,
        bl: &BodyLiteral,
        sc: &mut Sc,
    ) -> Result<Vec<Vec<BodyElem>>, NgError> {
        match bl {
            BodyLiteral::Literal(l) => self
                .up
                .literal(l)
                .iter()
                .map(|l| Ok(vec![BodyElem::Lit(self.lit(l, sc)?)]))
                .collect(),
            BodyLiteral::Conditional(c) => {
                let conds = self.up.conjunction(&c.condition);
                let mut out = Vec::new();
                for l in self.up.literal(&c.literal) {
                    let mut v = Vec::new();
                    for cond in &conds {
                        v.push(BodyElem::Cond(self.cond_lit(&l, cond, sc)?));
                    }
                    out.push(v);
                }
                Ok(out)
            }
            BodyLiteral::Aggregate(a) => {
                let mut elems = Vec::new();
                for e in &a.elements {
                    for ts in self.up.product(&e.terms) {
                        let tuple: Vec<Term> = ts
                            .iter()
                            .map(|t| self.term(t, sc))
                            .collect::<Result<_, _>>()?;
                        for c in self.up.conjunction(&e.condition) {
                            elems.push(AggElem {
                                tuple: tuple.clone(),
                                lit: None,
                                cond: self.lits(&c, sc)?,
                            });
                        }
                    }
                }
                self.agg(a.sign, a.function, &a.left, &a.right, elems, sc)
            }
            BodyLiteral::Set(s) => {
                let mut elems = Vec::new();
                for e in &s.elements {
                    for l in self.up.literal(&e.literal) {
                        for c in self.up.conjunction(&e.condition) {
                            let lit = self.lit(&l, sc)?;
                            let mut cond = vec![BodyElem::Lit(lit.clone())];
                            cond.extend(self.lits(&c, sc)?);
                            elems.push(AggElem {
                                tuple: Vec::new(),
                                lit: Some(lit),
                                cond,
                            });
                        }
                    }
                }
                self.agg(
                    s.sign,
                    AggregateFunction::Count,
                    &s.left,
                    &s.right,
                    elems,
                    sc,
                )
            }
        }
    }

    pub(super) fn agg(
        &mut self,
        sign: Sign,
        func: AggregateFunction,
        left: &Option<ast::Guard>,
        right: &Option<ast::Guard>,
        elems: Vec<AggElem>,
        sc: &mut Sc,
    ) -> Result<Vec<Vec<BodyElem>>, NgError> {
        self.with_guards(left, right, sc, |left, right| {
            vec![BodyElem::Agg(Agg {
                sign,
                func,
                left,
                right,
                elems: elems.clone(),
                globals: Vec::new(),
            })]
        })
    }

    pub(super) fn lit(&mut self, l: &ast::Literal, sc: &mut Sc) -> Result<Lit, NgError> {
        let kind = match &l.kind {
            ast::LiteralKind::Atom(a) => LitKind::Atom(self.atom(a, sc)?),
            ast::LiteralKind::Comparison(c) => {
                let first = self.term(&c.left, sc)?;
                let links = c
                    .guards
                    .iter()
                    .map(|g| Ok((g.op, self.term(&g.term, sc)?)))
                    .collect::<Result<_, NgError>>()?;
                LitKind::Cmp(first, links)
            }
            ast::LiteralKind::Boolean(b) => LitKind::Bool(*b),
        };
        Ok(Lit { sign: l.sign, kind })
    }

    pub(super) fn atom(&mut self, a: &ast::Atom, sc: &mut Sc) -> Result<Atom, NgError> {
        Ok(Atom {
            name: a.name,
            negated: a.negated,
            args: a
                .args
                .iter()
                .map(|t| self.term(t, sc))
                .collect::<Result<_, _>>()?,
        })
    }

    /// A pool-free term, folded where it is ground and has one value.
    pub(super) fn term(&mut self, t: &ast::Term, sc: &mut Sc) -> Result<Term, NgError> {
        let compiled = match &t.kind {
            TermKind::Int(n) => Term::Sym(Symbol::int(*n)),
            TermKind::Str(s) => Term::Sym(self.tab.string_id(*s)),
            TermKind::Inf => Term::Sym(Symbol::INF),
            TermKind::Sup => Term::Sym(Symbol::SUP),
            TermKind::Var(v) => Term::Var(sc.var(*v, self.tab)),
            TermKind::Anonymous => Term::Var(sc.fresh("_".to_string(), true)),
            TermKind::Function { name, args } => {
                let args = args
                    .iter()
                    .map(|a| self.term(a, sc))
                    .collect::<Result<_, _>>()?;
                Term::Fun(*name, args)
            }
            TermKind::Tuple(args) => Term::Tuple(
                args.iter()
                    .map(|a| self.term(a, sc))
                    .collect::<Result<_, _>>()?,
            ),
            TermKind::Unary(op, a) => Term::Unary(*op, Box::new(self.term(a, sc)?)),
            TermKind::Binary(op, a, b) => Term::Binary(
                *op,
                Box::new(self.term(a, sc)?),
                Box::new(self.term(b, sc)?),
            ),
            TermKind::Interval(a, b) => {
                Term::Interval(Box::new(self.term(a, sc)?), Box::new(self.term(b, sc)?))
            }
            TermKind::Call { .. } => {
                return Err(NgError::unsupported("an external function call `@f(…)`"));
            }
            TermKind::Pool(_) => return Err(NgError::unsupported("a pool left after unpooling")),
        };
        Ok(self.fold(compiled))
    }

    /// A variable-free term with exactly one value becomes that value.
    pub(super) fn fold(&mut self, t: Term) -> Term {
        if matches!(t, Term::Sym(_) | Term::Var(_) | Term::Interval(..)) {
            return t;
        }
        let mut vs = Vec::new();
        eval::vars(&t, &mut vs);
        if !vs.is_empty() {
            return t;
        }
        match eval::eval_one(&t, &Vec::new(), self.tab) {
            Ok(Some(x)) => Term::Sym(x),
            _ => t,
        }
    }
}
