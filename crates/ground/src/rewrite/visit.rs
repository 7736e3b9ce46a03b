//! A mutable walk over every term position of an AST statement.
//!
//! The constants pass substitutes `#const` values and `#program` parameters wherever a
//! term may stand; [`statement_terms`] calls a function on each *outermost* term of a
//! statement (atom arguments, comparison sides, guards, tuples, weights, …), and the
//! function descends into subterms itself. [`walk`] is the same walk with a
//! [`Visitor`], which also sees every atom and literal (the unpooling pass asks whether
//! a statement has anything to expand).

use aspire_syntax::ast::*;

/// What a [`walk`] calls: each outermost term, and each atom and literal before its
/// terms.
pub trait Visitor {
    /// An outermost term.
    fn term(&mut self, t: &mut Term);
    /// An atom (before its argument terms).
    fn atom(&mut self, _a: &Atom) {}
    /// A literal (before its atom or comparison).
    fn literal(&mut self, _l: &Literal) {}
}

struct Terms<'f>(&'f mut dyn FnMut(&mut Term));

impl Visitor for Terms<'_> {
    fn term(&mut self, t: &mut Term) {
        (self.0)(t)
    }
}

/// Calls `f` on every outermost term of `stmt`.
pub fn statement_terms(stmt: &mut StatementKind, f: &mut dyn FnMut(&mut Term)) {
    walk(stmt, &mut Terms(f));
}

/// Walks `stmt` with `v`.
pub fn walk(stmt: &mut StatementKind, f: &mut dyn Visitor) {
    match stmt {
        StatementKind::Rule(r) => {
            head_terms(&mut r.head, f);
            body_terms(&mut r.body, f);
        }
        StatementKind::CrRule(r) => {
            if let Some(n) = &mut r.name {
                f.term(n);
            }
            head_terms(&mut r.head, f);
            body_terms(&mut r.body, f);
            if let Some(w) = &mut r.weight {
                f.term(w);
            }
            if let Some(p) = &mut r.priority {
                f.term(p);
            }
        }
        StatementKind::Weak(w) => {
            body_terms(&mut w.body, f);
            f.term(&mut w.weight);
            if let Some(p) = &mut w.priority {
                f.term(p);
            }
            w.terms.iter_mut().for_each(|t| f.term(t));
        }
        StatementKind::Optimize(o) => {
            for e in &mut o.elements {
                f.term(&mut e.weight);
                if let Some(p) = &mut e.priority {
                    f.term(p);
                }
                e.terms.iter_mut().for_each(|t| f.term(t));
                literals_terms(&mut e.condition, f);
            }
        }
        StatementKind::Show(Show::Term { term, body }) => {
            f.term(term);
            body_terms(body, f);
        }
        StatementKind::Show(_) => {}
        StatementKind::Project(Project::Atom { atom, body }) => {
            atom_terms(atom, f);
            body_terms(body, f);
        }
        StatementKind::Project(_) => {}
        StatementKind::Const(_) | StatementKind::Include(_) | StatementKind::Defined(_) => {}
        StatementKind::Program(_) => {}
        StatementKind::External(e) => {
            atom_terms(&mut e.atom, f);
            body_terms(&mut e.body, f);
            if let Some(v) = &mut e.value {
                f.term(v);
            }
        }
        StatementKind::Heuristic(h) => {
            atom_terms(&mut h.atom, f);
            body_terms(&mut h.body, f);
            f.term(&mut h.weight);
            if let Some(p) = &mut h.priority {
                f.term(p);
            }
            f.term(&mut h.modifier);
        }
        StatementKind::Edge(e) => {
            for (u, v) in &mut e.pairs {
                f.term(u);
                f.term(v);
            }
            body_terms(&mut e.body, f);
        }
    }
}

fn atom_terms(a: &mut Atom, f: &mut dyn Visitor) {
    f.atom(a);
    a.args.iter_mut().for_each(|t| f.term(t));
    for alt in &mut a.pool {
        alt.iter_mut().for_each(|t| f.term(t));
    }
}

fn literal_terms(l: &mut Literal, f: &mut dyn Visitor) {
    f.literal(l);
    match &mut l.kind {
        LiteralKind::Atom(a) => atom_terms(a, f),
        LiteralKind::Comparison(c) => {
            f.term(&mut c.left);
            for g in &mut c.guards {
                f.term(&mut g.term);
            }
        }
        LiteralKind::Boolean(_) => {}
    }
}

fn literals_terms(ls: &mut [Literal], f: &mut dyn Visitor) {
    for l in ls {
        literal_terms(l, f);
    }
}

fn cond_terms(c: &mut ConditionalLiteral, f: &mut dyn Visitor) {
    literal_terms(&mut c.literal, f);
    literals_terms(&mut c.condition, f);
}

fn guard_terms(g: &mut Option<Guard>, f: &mut dyn Visitor) {
    if let Some(g) = g {
        f.term(&mut g.term);
    }
}

fn body_terms(body: &mut [BodyLiteral], f: &mut dyn Visitor) {
    for b in body {
        match b {
            BodyLiteral::Literal(l) => literal_terms(l, f),
            BodyLiteral::Conditional(c) => cond_terms(c, f),
            BodyLiteral::Aggregate(a) => {
                guard_terms(&mut a.left, f);
                guard_terms(&mut a.right, f);
                for e in &mut a.elements {
                    e.terms.iter_mut().for_each(|t| f.term(t));
                    literals_terms(&mut e.condition, f);
                }
            }
            BodyLiteral::Set(s) => set_terms(s, f),
        }
    }
}

fn set_terms(s: &mut SetAggregate, f: &mut dyn Visitor) {
    guard_terms(&mut s.left, f);
    guard_terms(&mut s.right, f);
    for e in &mut s.elements {
        cond_terms(e, f);
    }
}

fn head_terms(h: &mut Head, f: &mut dyn Visitor) {
    match h {
        Head::Empty => {}
        Head::Literal(l) => literal_terms(l, f),
        Head::Disjunction(es) => es.iter_mut().for_each(|c| cond_terms(c, f)),
        Head::Choice(s) => set_terms(s, f),
        Head::Aggregate(a) => {
            guard_terms(&mut a.left, f);
            guard_terms(&mut a.right, f);
            for e in &mut a.elements {
                e.terms.iter_mut().for_each(|t| f.term(t));
                cond_terms(&mut e.literal, f);
            }
        }
    }
}
