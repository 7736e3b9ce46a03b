//! Rewrite pass: unpooling.
//!
//! A pool `t1 ; t2` stands for alternatives; this pass expands every pool so that later
//! passes never see one (gringo's `unpool`). Where an alternative ends up depends on the
//! context, as in clingo:
//! - in a rule body or a comparison, alternatives are *disjunctive*: the rule is copied
//!   once per alternative;
//! - in a head atom they are *conjunctive*: `p(1;2) :- b.` derives both atoms, again by
//!   copying the rule;
//! - inside a choice, an aggregate or `#minimize`, alternatives become more elements;
//! - in the literal of a disjunct they stand for a conjunction (`p(1;2) ; q` is
//!   `(p(1) & p(2)) ; q`, as in clingo); the lowering pass expands those, and a pool in
//!   a disjunct's condition gives more disjuncts;
//! - in a body conditional literal, a pool in the literal is a disjunction inside the
//!   element (`p(1;2) : q` holds if `q` implies `p(1)` or `p(2)`; the lowering pass
//!   expands it), and a pool in the condition gives several conditional literals, all
//!   of which must hold (`a :- p : q(1;2).` is `a :- p : q(1), p : q(2).`).
//!
//! The pass also splits a negated comparison chain into its alternatives, since
//! `not (a < b < c)` is `a >= b` or `b >= c`.
//!
//! Before ⇒ after:
//! ```text
//! p(1;2) :- q(a;b).        ⇒  p(1) :- q(a).  p(1) :- q(b).  p(2) :- q(a).  p(2) :- q(b).
//! { r(X;Y) : s(X,Y) }.     ⇒  { r(X) : s(X,Y); r(Y) : s(X,Y) }.
//! a :- f(X,1;X,2) = Y.     ⇒  a :- f(X,1) = Y.  a :- f(X,2) = Y.
//! ```

use super::visit::{self, Visitor};
use aspire_syntax::ast::*;

/// Whether unpooling would change `kind`: some term has a pool, some atom an argument
/// pool, or some negated comparison is a chain. Most statements have none of these,
/// and for them the pass is skipped (it rebuilds every statement it expands).
pub fn needed(kind: &mut StatementKind) -> bool {
    struct Finder(bool);
    impl Visitor for Finder {
        fn term(&mut self, t: &mut Term) {
            self.0 |= has_pool(t);
        }
        fn atom(&mut self, a: &Atom) {
            self.0 |= !a.pool.is_empty();
        }
        fn literal(&mut self, l: &Literal) {
            self.0 |= l.sign == Sign::Not
                && matches!(&l.kind, LiteralKind::Comparison(c) if c.guards.len() > 1);
        }
    }
    let mut f = Finder(false);
    visit::walk(kind, &mut f);
    f.0
}

/// Whether `t` has a pool anywhere inside.
fn has_pool(t: &Term) -> bool {
    match &t.kind {
        TermKind::Pool(_) => true,
        TermKind::Function { args, .. } | TermKind::Call { args, .. } | TermKind::Tuple(args) => {
            args.iter().any(has_pool)
        }
        TermKind::Unary(_, a) => has_pool(a),
        TermKind::Binary(_, a, b) | TermKind::Interval(a, b) => has_pool(a) || has_pool(b),
        _ => false,
    }
}

/// The cartesian product of alternatives.
fn product<T: Clone>(lists: Vec<Vec<T>>) -> Vec<Vec<T>> {
    let mut out: Vec<Vec<T>> = vec![Vec::new()];
    for alts in lists {
        let mut next = Vec::with_capacity(out.len() * alts.len().max(1));
        for prefix in &out {
            for a in &alts {
                let mut p = prefix.clone();
                p.push(a.clone());
                next.push(p);
            }
        }
        out = next;
    }
    out
}

/// The alternatives of a term.
pub fn term(t: &Term) -> Vec<Term> {
    let span = t.span;
    let mk = |kind| Term { span, kind };
    match &t.kind {
        TermKind::Pool(ts) => ts.iter().flat_map(term).collect(),
        TermKind::Function { name, args } => product(args.iter().map(term).collect())
            .into_iter()
            .map(|args| mk(TermKind::Function { name: *name, args }))
            .collect(),
        TermKind::Call { name, args } => product(args.iter().map(term).collect())
            .into_iter()
            .map(|args| mk(TermKind::Call { name: *name, args }))
            .collect(),
        TermKind::Tuple(ts) => product(ts.iter().map(term).collect())
            .into_iter()
            .map(|ts| mk(TermKind::Tuple(ts)))
            .collect(),
        TermKind::Unary(op, a) => term(a)
            .into_iter()
            .map(|a| mk(TermKind::Unary(*op, Box::new(a))))
            .collect(),
        TermKind::Binary(op, a, b) => {
            let (la, lb) = (term(a), term(b));
            let mut out = Vec::with_capacity(la.len() * lb.len());
            for x in &la {
                for y in &lb {
                    out.push(mk(TermKind::Binary(
                        *op,
                        Box::new(x.clone()),
                        Box::new(y.clone()),
                    )));
                }
            }
            out
        }
        TermKind::Interval(a, b) => {
            let (la, lb) = (term(a), term(b));
            let mut out = Vec::with_capacity(la.len() * lb.len());
            for x in &la {
                for y in &lb {
                    out.push(mk(TermKind::Interval(
                        Box::new(x.clone()),
                        Box::new(y.clone()),
                    )));
                }
            }
            out
        }
        _ => vec![t.clone()],
    }
}

fn terms(ts: &[Term]) -> Vec<Vec<Term>> {
    product(ts.iter().map(term).collect())
}

/// The alternatives of an atom (its top-level argument pool and term pools).
pub fn atom(a: &Atom) -> Vec<Atom> {
    let mut out = Vec::new();
    for args in std::iter::once(&a.args).chain(a.pool.iter()) {
        for args in terms(args) {
            out.push(Atom {
                span: a.span,
                negated: a.negated,
                name: a.name,
                args,
                pool: Vec::new(),
            });
        }
    }
    out
}

/// The alternatives of a literal.
pub fn literal(l: &Literal) -> Vec<Literal> {
    match &l.kind {
        LiteralKind::Atom(a) => atom(a)
            .into_iter()
            .map(|a| Literal {
                span: l.span,
                sign: l.sign,
                kind: LiteralKind::Atom(a),
            })
            .collect(),
        LiteralKind::Boolean(_) => vec![l.clone()],
        LiteralKind::Comparison(c) => {
            let mut parts = vec![term(&c.left)];
            parts.extend(c.guards.iter().map(|g| term(&g.term)));
            let mut out = Vec::new();
            for ts in product(parts) {
                let chain = Comparison {
                    span: c.span,
                    left: ts[0].clone(),
                    guards: c
                        .guards
                        .iter()
                        .zip(&ts[1..])
                        .map(|(g, t)| Guard {
                            span: g.span,
                            op: g.op,
                            term: t.clone(),
                        })
                        .collect(),
                };
                if l.sign == Sign::Not && chain.guards.len() > 1 {
                    // not (t0 op1 t1 op2 t2 …)  ⇒  one alternative per negated link.
                    let mut prev = chain.left.clone();
                    for g in &chain.guards {
                        out.push(Literal {
                            span: l.span,
                            sign: Sign::Pos,
                            kind: LiteralKind::Comparison(Comparison {
                                span: c.span,
                                left: prev.clone(),
                                guards: vec![Guard {
                                    span: g.span,
                                    op: g.op.negate(),
                                    term: g.term.clone(),
                                }],
                            }),
                        });
                        prev = g.term.clone();
                    }
                } else {
                    out.push(Literal {
                        span: l.span,
                        sign: l.sign,
                        kind: LiteralKind::Comparison(chain),
                    });
                }
            }
            out
        }
    }
}

/// The alternatives of a conjunction of literals (a condition).
fn conjunction(ls: &[Literal]) -> Vec<Vec<Literal>> {
    product(ls.iter().map(literal).collect())
}

/// The expansions of a conditional literal.
pub fn conditional(c: &ConditionalLiteral) -> Vec<ConditionalLiteral> {
    let mut out = Vec::new();
    for l in literal(&c.literal) {
        for cond in conjunction(&c.condition) {
            out.push(ConditionalLiteral {
                span: c.span,
                literal: l.clone(),
                condition: cond,
            });
        }
    }
    out
}

fn guard(g: &Option<Guard>) -> Vec<Option<Guard>> {
    match g {
        None => vec![None],
        Some(g) => term(&g.term)
            .into_iter()
            .map(|t| {
                Some(Guard {
                    span: g.span,
                    op: g.op,
                    term: t,
                })
            })
            .collect(),
    }
}

fn agg_elements(es: &[AggregateElement]) -> Vec<AggregateElement> {
    let mut out = Vec::new();
    for e in es {
        for ts in terms(&e.terms) {
            for cond in conjunction(&e.condition) {
                out.push(AggregateElement {
                    span: e.span,
                    terms: ts.clone(),
                    condition: cond,
                });
            }
        }
    }
    out
}

fn set(s: &SetAggregate) -> Vec<SetAggregate> {
    let elements: Vec<ConditionalLiteral> = s.elements.iter().flat_map(conditional).collect();
    let mut out = Vec::new();
    for left in guard(&s.left) {
        for right in guard(&s.right) {
            out.push(SetAggregate {
                span: s.span,
                sign: s.sign,
                left: left.clone(),
                elements: elements.clone(),
                right,
            });
        }
    }
    out
}

/// The alternatives of a body, each a conjunction.
pub fn body(b: &[BodyLiteral]) -> Vec<Vec<BodyLiteral>> {
    let mut items: Vec<Vec<Vec<BodyLiteral>>> = Vec::with_capacity(b.len());
    for lit in b {
        let alts: Vec<Vec<BodyLiteral>> = match lit {
            BodyLiteral::Literal(l) => literal(l)
                .into_iter()
                .map(|l| vec![BodyLiteral::Literal(l)])
                .collect(),
            // A pool in the literal stays (it is a disjunction inside the element, see
            // the lowering pass); a pool in the condition gives a conjunction of
            // conditional literals.
            BodyLiteral::Conditional(c) => vec![
                conjunction(&c.condition)
                    .into_iter()
                    .map(|condition| {
                        BodyLiteral::Conditional(ConditionalLiteral {
                            span: c.span,
                            literal: c.literal.clone(),
                            condition,
                        })
                    })
                    .collect(),
            ],
            BodyLiteral::Aggregate(a) => {
                let elements = agg_elements(&a.elements);
                let mut alts = Vec::new();
                for left in guard(&a.left) {
                    for right in guard(&a.right) {
                        alts.push(vec![BodyLiteral::Aggregate(Box::new(BodyAggregate {
                            span: a.span,
                            sign: a.sign,
                            left: left.clone(),
                            function: a.function,
                            elements: elements.clone(),
                            right,
                        }))]);
                    }
                }
                alts
            }
            BodyLiteral::Set(s) => set(s)
                .into_iter()
                .map(|s| vec![BodyLiteral::Set(Box::new(s))])
                .collect(),
        };
        items.push(alts);
    }
    product(items)
        .into_iter()
        .map(|parts| parts.into_iter().flatten().collect())
        .collect()
}

/// The heads a head stands for, all of which hold (one rule each).
pub fn head(h: &Head) -> Vec<Head> {
    match h {
        Head::Empty => vec![Head::Empty],
        Head::Literal(l) => literal(l).into_iter().map(Head::Literal).collect(),
        // A pool in a disjunct's literal stands for a conjunction and stays (the
        // lowering pass expands it); a pool in its condition gives more disjuncts.
        Head::Disjunction(es) => vec![Head::Disjunction(
            es.iter()
                .flat_map(|c| {
                    conjunction(&c.condition)
                        .into_iter()
                        .map(|condition| ConditionalLiteral {
                            span: c.span,
                            literal: c.literal.clone(),
                            condition,
                        })
                })
                .collect(),
        )],
        Head::Choice(s) => set(s)
            .into_iter()
            .map(|s| Head::Choice(Box::new(s)))
            .collect(),
        Head::Aggregate(a) => {
            let mut elements = Vec::new();
            for e in &a.elements {
                for ts in terms(&e.terms) {
                    for l in conditional(&e.literal) {
                        elements.push(HeadAggregateElement {
                            span: e.span,
                            terms: ts.clone(),
                            literal: l,
                        });
                    }
                }
            }
            let mut out = Vec::new();
            for left in guard(&a.left) {
                for right in guard(&a.right) {
                    out.push(Head::Aggregate(Box::new(HeadAggregate {
                        span: a.span,
                        left: left.clone(),
                        function: a.function,
                        elements: elements.clone(),
                        right,
                    })));
                }
            }
            out
        }
    }
}

/// The statements a statement stands for after unpooling.
pub fn statement(kind: &StatementKind) -> Vec<StatementKind> {
    match kind {
        StatementKind::Rule(r) => {
            let mut out = Vec::new();
            for h in head(&r.head) {
                for b in body(&r.body) {
                    out.push(StatementKind::Rule(Rule {
                        span: r.span,
                        head: h.clone(),
                        body: b,
                    }));
                }
            }
            out
        }
        StatementKind::Weak(w) => {
            let mut out = Vec::new();
            let prios: Vec<Option<Term>> = match &w.priority {
                None => vec![None],
                Some(p) => term(p).into_iter().map(Some).collect(),
            };
            for b in body(&w.body) {
                for weight in term(&w.weight) {
                    for p in &prios {
                        for ts in terms(&w.terms) {
                            out.push(StatementKind::Weak(Box::new(WeakConstraint {
                                span: w.span,
                                body: b.clone(),
                                weight: weight.clone(),
                                priority: p.clone(),
                                terms: ts,
                            })));
                        }
                    }
                }
            }
            out
        }
        StatementKind::Optimize(o) => {
            let mut elements = Vec::new();
            for e in &o.elements {
                let prios: Vec<Option<Term>> = match &e.priority {
                    None => vec![None],
                    Some(p) => term(p).into_iter().map(Some).collect(),
                };
                for weight in term(&e.weight) {
                    for p in &prios {
                        for ts in terms(&e.terms) {
                            for cond in conjunction(&e.condition) {
                                elements.push(OptimizeElement {
                                    span: e.span,
                                    weight: weight.clone(),
                                    priority: p.clone(),
                                    terms: ts.clone(),
                                    condition: cond,
                                });
                            }
                        }
                    }
                }
            }
            vec![StatementKind::Optimize(Optimize {
                span: o.span,
                maximize: o.maximize,
                elements,
            })]
        }
        StatementKind::Show(Show::Term { term: t, body: b }) => {
            let mut out = Vec::new();
            for t in term(t) {
                for b in body(b) {
                    out.push(StatementKind::Show(Show::Term {
                        term: t.clone(),
                        body: b,
                    }));
                }
            }
            out
        }
        StatementKind::Project(Project::Atom { atom: a, body: b }) => {
            let mut out = Vec::new();
            for a in atom(a) {
                for b in body(b) {
                    out.push(StatementKind::Project(Project::Atom {
                        atom: a.clone(),
                        body: b,
                    }));
                }
            }
            out
        }
        StatementKind::External(e) => {
            let values: Vec<Option<Term>> = match &e.value {
                None => vec![None],
                Some(v) => term(v).into_iter().map(Some).collect(),
            };
            let mut out = Vec::new();
            for a in atom(&e.atom) {
                for b in body(&e.body) {
                    for v in &values {
                        out.push(StatementKind::External(Box::new(External {
                            span: e.span,
                            atom: a.clone(),
                            body: b.clone(),
                            value: v.clone(),
                        })));
                    }
                }
            }
            out
        }
        StatementKind::Heuristic(h) => {
            let prios: Vec<Option<Term>> = match &h.priority {
                None => vec![None],
                Some(p) => term(p).into_iter().map(Some).collect(),
            };
            let mut out = Vec::new();
            for a in atom(&h.atom) {
                for b in body(&h.body) {
                    for w in term(&h.weight) {
                        for p in &prios {
                            for m in term(&h.modifier) {
                                out.push(StatementKind::Heuristic(Box::new(Heuristic {
                                    span: h.span,
                                    atom: a.clone(),
                                    body: b.clone(),
                                    weight: w.clone(),
                                    priority: p.clone(),
                                    modifier: m,
                                })));
                            }
                        }
                    }
                }
            }
            out
        }
        StatementKind::Edge(e) => {
            let mut pairs = Vec::new();
            for (u, v) in &e.pairs {
                for u in term(u) {
                    for v in term(v) {
                        pairs.push((u.clone(), v));
                    }
                }
            }
            body(&e.body)
                .into_iter()
                .map(|b| {
                    StatementKind::Edge(Edge {
                        span: e.span,
                        pairs: pairs.clone(),
                        body: b,
                    })
                })
                .collect()
        }
        other => vec![other.clone()],
    }
}

#[cfg(test)]
mod tests {
    use crate::testutil::lower;

    #[test]
    fn pools_in_heads_and_bodies_copy_rules() {
        let l = lower("p(1;2) :- q(a;b).");
        assert_eq!(
            l.text(),
            "p(1):-q(a).\np(1):-q(b).\np(2):-q(a).\np(2):-q(b).\n"
        );
    }

    #[test]
    fn pools_in_functions_and_elements() {
        let l = lower("r(f(X,1;Y,2)) :- s(X,Y). a :- #count { X : t(X;X+1) } > 0.");
        assert_eq!(
            l.text(),
            "r(f(X,1)):-s(X,Y).\nr(f(Y,2)):-s(X,Y).\na:-#count{X:t(X);X:t((X+1))}>0.\n"
        );
    }

    #[test]
    fn negated_comparison_chains_split() {
        let l = lower("a :- not 1 < X < 3, p(X).");
        assert_eq!(l.text(), "a:-1>=X,p(X).\na:-X>=3,p(X).\n");
    }

    #[test]
    fn disjunct_pools_are_conjunctions() {
        let l = lower("p(1;2) ; q.");
        assert_eq!(l.text(), "p(1)&p(2);q.\n");
    }
}
