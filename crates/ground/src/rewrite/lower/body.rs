//! Lowering body literals: atoms, comparison chains, conditional literals, aggregates
//! and set aggregates (the part of the lowering pass that builds [`Lit`]s).
//!
//! - a comparison chain `l op1 m op2 r` becomes one comparison per link, and `X = l..u`
//!   one interval literal;
//! - a conditional literal keeps the alternatives of a pool in its literal (a
//!   disjunction) and its condition; variables that occur only inside it are local;
//! - an aggregate's left guard `l op AGG` is stored as `AGG op' l`;
//! - a set aggregate `2 { a; not b : c }` becomes `#count` with the literal (atom and
//!   sign) as the tuple of each element.

use super::{Lowerer, RuleCx, Scope, fold, literal_var_names};
use crate::ir::{self, AggElem, AggGuard, CondLit, Lit};
use aspire_base::{Diagnostic, StrId};
use aspire_program::Symbol;
use aspire_syntax::ast::{self, BodyLiteral, CmpOp, LiteralKind, Sign, TermKind};

impl Lowerer<'_> {
    pub(super) fn literal(
        &mut self,
        l: &ast::Literal,
        cx: &mut RuleCx,
        scope: &mut Scope,
        out: &mut Vec<Lit>,
    ) -> Option<()> {
        match &l.kind {
            LiteralKind::Atom(a) => {
                let atom = self.atom(a, cx, scope)?;
                out.push(Lit::Atom {
                    sign: l.sign,
                    atom,
                    span: a.span,
                });
            }
            LiteralKind::Boolean(b) => out.push(Lit::Bool(*b != (l.sign == Sign::Not))),
            LiteralKind::Comparison(c) => {
                let negate = l.sign == Sign::Not;
                let mut prev_ast = &c.left;
                let mut prev = None;
                for g in &c.guards {
                    let op = if negate { g.op.negate() } else { g.op };
                    // `X = l..u` is one interval literal.
                    if op == CmpOp::Eq
                        && let TermKind::Interval(lo, hi) = &g.term.kind
                    {
                        let lhs = match prev.take() {
                            Some(p) => p,
                            None => self.term(prev_ast, cx, scope)?,
                        };
                        let lo = self.term(lo, cx, scope)?;
                        let hi = self.term(hi, cx, scope)?;
                        out.push(Lit::Range {
                            lhs: lhs.clone(),
                            lo,
                            hi,
                            span: l.span,
                        });
                        // A following link compares against the interval's value.
                        prev = Some(lhs);
                        prev_ast = &g.term;
                        continue;
                    }
                    let lhs = match prev.take() {
                        Some(p) => p,
                        None => self.term(prev_ast, cx, scope)?,
                    };
                    let rhs = self.term(&g.term, cx, scope)?;
                    out.push(Lit::Cmp {
                        op,
                        lhs,
                        rhs: rhs.clone(),
                        span: l.span,
                    });
                    prev = Some(rhs);
                    prev_ast = &g.term;
                }
            }
        }
        Some(())
    }

    pub(super) fn body_literal(
        &mut self,
        b: &BodyLiteral,
        cx: &mut RuleCx,
        scope: &mut Scope,
        out: &mut Vec<Lit>,
    ) -> Option<()> {
        match b {
            BodyLiteral::Literal(l) => self.literal(l, cx, scope, out),
            BodyLiteral::Conditional(c) => {
                let mut local = Scope::local();
                // A pool in the literal is a disjunction of alternatives.
                let mut alts = Vec::new();
                for alt in crate::rewrite::unpool::literal(&c.literal) {
                    let mut inner = Vec::new();
                    self.literal(&alt, cx, &mut local, &mut inner)?;
                    let ext = std::mem::take(&mut local.extra);
                    let lit = match inner.len() {
                        1 => inner.pop().expect("one literal"),
                        _ => {
                            self.diags.push(Diagnostic::error(
                                c.span,
                                "unsupported: a comparison chain as a conditional literal",
                            ));
                            return None;
                        }
                    };
                    alts.push((lit, ext));
                }
                let mut cond = Vec::new();
                for l in &c.condition {
                    self.literal(l, cx, &mut local, &mut cond)?;
                }
                cond.append(&mut local.extra);
                let id = self.id();
                out.push(Lit::Cond(Box::new(CondLit {
                    id,
                    alts,
                    cond,
                    span: c.span,
                    globals: Vec::new(),
                })));
                Some(())
            }
            BodyLiteral::Aggregate(a) => {
                let mut guards = Vec::new();
                if let Some(g) = &a.left {
                    guards.push(AggGuard {
                        op: g.op.flip(),
                        term: self.term(&g.term, cx, scope)?,
                    });
                }
                if let Some(g) = &a.right {
                    guards.push(AggGuard {
                        op: g.op,
                        term: self.term(&g.term, cx, scope)?,
                    });
                }
                let mut elems = Vec::new();
                for e in &a.elements {
                    let mut local = Scope::local();
                    let mut terms = Vec::new();
                    for t in &e.terms {
                        terms.push(self.term(t, cx, &mut local)?);
                    }
                    let mut cond = Vec::new();
                    for l in &e.condition {
                        self.literal(l, cx, &mut local, &mut cond)?;
                    }
                    cond.append(&mut local.extra);
                    elems.push(AggElem { terms, cond });
                }
                let id = self.id();
                out.push(Lit::Agg(Box::new(ir::Aggregate {
                    id,
                    sign: a.sign,
                    fun: a.function,
                    guards,
                    elems,
                    span: a.span,
                    globals: Vec::new(),
                })));
                Some(())
            }
            BodyLiteral::Set(s) => {
                let mut guards = Vec::new();
                if let Some(g) = &s.left {
                    guards.push(AggGuard {
                        op: g.op.flip(),
                        term: self.term(&g.term, cx, scope)?,
                    });
                }
                if let Some(g) = &s.right {
                    guards.push(AggGuard {
                        op: g.op,
                        term: self.term(&g.term, cx, scope)?,
                    });
                }
                let mut elems = Vec::new();
                for (k, e) in s.elements.iter().enumerate() {
                    let mut local = Scope::local();
                    let mut cond = Vec::new();
                    self.literal(&e.literal, cx, &mut local, &mut cond)?;
                    // The tuple is the literal itself: its atom and its sign.
                    let mut terms = Vec::new();
                    match (&e.literal.kind, cond.first()) {
                        (LiteralKind::Atom(_), Some(Lit::Atom { sign, atom, .. })) => {
                            terms.push(self.tuple_atom(atom, *sign, cx));
                            terms.push(ir::Term::Sym(Symbol::int(e.literal.sign as i32)));
                        }
                        _ => {
                            terms.push(ir::Term::Sym(Symbol::int(-(k as i32) - 1)));
                            let mut names = Vec::new();
                            literal_var_names(&e.literal, &mut names);
                            for (n, sp) in names {
                                terms.push(ir::Term::Var(cx.var(n, sp, &mut local)));
                            }
                        }
                    }
                    for l in &e.condition {
                        self.literal(l, cx, &mut local, &mut cond)?;
                    }
                    cond.append(&mut local.extra);
                    elems.push(AggElem { terms, cond });
                }
                let id = self.id();
                out.push(Lit::Agg(Box::new(ir::Aggregate {
                    id,
                    sign: s.sign,
                    fun: ast::AggregateFunction::Count,
                    guards,
                    elems,
                    span: s.span,
                    globals: Vec::new(),
                })));
                Some(())
            }
        }
    }

    /// The term standing for the atom of a set aggregate's element literal. A positive
    /// literal shares its variables with the tuple, anonymous ones too (`2 { p(_,X) :
    /// q(X) }` counts every `p` atom, as clingo does); under `not` an anonymous variable
    /// is projected away (`not p(X,_)` holds once per `X`), so it is a constant here.
    fn tuple_atom(&mut self, atom: &ir::AtomPat, sign: Sign, cx: &RuleCx) -> ir::Term {
        let sig = self.preds.sigs[atom.pred];
        if atom.args.is_empty() {
            return ir::Term::Sym(self.symbols.constant(sig.name, sig.negated));
        }
        let anonymous = self.symbols.strings_mut().intern("_");
        let args: Vec<ir::Term> = atom
            .args
            .iter()
            .map(|t| anonymous_to_constant(t, sign, anonymous, cx))
            .collect();
        fold(
            ir::Term::Fun(sig.name, args.into(), sig.negated),
            self.symbols,
        )
    }

    fn id(&mut self) -> u32 {
        let id = *self.next_id;
        *self.next_id += 1;
        id
    }
}

/// `t` with its anonymous variables replaced by `0` when `sign` negates the literal.
fn anonymous_to_constant(t: &ir::Term, sign: Sign, anonymous: StrId, cx: &RuleCx) -> ir::Term {
    if sign == Sign::Pos {
        return t.clone();
    }
    match t {
        ir::Term::Var(v) if cx.name(*v) == anonymous => ir::Term::Sym(Symbol::int(0)),
        ir::Term::Fun(n, args, neg) => ir::Term::Fun(
            *n,
            args.iter()
                .map(|a| anonymous_to_constant(a, sign, anonymous, cx))
                .collect(),
            *neg,
        ),
        ir::Term::Unary(op, a, sp) => ir::Term::Unary(
            *op,
            Box::new(anonymous_to_constant(a, sign, anonymous, cx)),
            *sp,
        ),
        ir::Term::Binary(op, a, b, sp) => ir::Term::Binary(
            *op,
            Box::new(anonymous_to_constant(a, sign, anonymous, cx)),
            Box::new(anonymous_to_constant(b, sign, anonymous, cx)),
            *sp,
        ),
        _ => t.clone(),
    }
}
