//! Rewrite pass: heads to the forms the instantiator knows.
//!
//! After this pass a rule head is empty, one atom, a disjunction, or an *unbounded*
//! choice of plain atoms. Choices with conditions or bounds and head aggregates become
//! one choice rule per element plus an integrity constraint over a body aggregate
//! (the choice semantics of clingo's head aggregates); other literal heads become
//! integrity constraints.
//!
//! Before ⇒ after:
//! ```text
//! 1 { p(X) : q(X) ; r } 2 :- B.
//!     ⇒  { r } :- B.   { p(X) } :- B, q(X).
//!        :- B, not 1 <= #count { p(X) : p(X), q(X) ; r : r } <= 2.
//! #sum { W,X : p(X) : w(X,W) } >= 5 :- B.
//!     ⇒  { p(X) } :- B, w(X,W).   :- B, not #sum { W,X : p(X), w(X,W) } >= 5.
//! not a :- B.        ⇒  :- B, a.
//! not not a :- B.    ⇒  :- B, not a.
//! X < 3 :- p(X).     ⇒  :- p(X), X >= 3.
//! p(X) ; X < 3 :- q(X).  ⇒  p(X) ; #true : X < 3 :- q(X).
//! #false :- B.       ⇒  :- B.            #true :- B.  ⇒  (nothing)
//! ```

use aspire_base::{Diagnostic, Diagnostics, StrId, Strings};
use aspire_syntax::ast::*;

/// Calls `f` on every term (recursively) of a literal.
fn literal_terms_mut(l: &mut Literal, f: &mut dyn FnMut(&mut Term)) {
    fn walk(t: &mut Term, f: &mut dyn FnMut(&mut Term)) {
        f(t);
        match &mut t.kind {
            TermKind::Function { args, .. } | TermKind::Call { args, .. } => {
                args.iter_mut().for_each(|a| walk(a, f))
            }
            TermKind::Tuple(ts) | TermKind::Pool(ts) => ts.iter_mut().for_each(|a| walk(a, f)),
            TermKind::Unary(_, a) => walk(a, f),
            TermKind::Binary(_, a, b) | TermKind::Interval(a, b) => {
                walk(a, f);
                walk(b, f);
            }
            _ => {}
        }
    }
    match &mut l.kind {
        LiteralKind::Atom(a) => {
            a.args.iter_mut().for_each(|t| walk(t, f));
            a.pool.iter_mut().flatten().for_each(|t| walk(t, f));
        }
        LiteralKind::Comparison(c) => {
            walk(&mut c.left, f);
            c.guards.iter_mut().for_each(|g| walk(&mut g.term, f));
        }
        LiteralKind::Boolean(_) => {}
    }
}

fn term_literal(t: &Term) -> Literal {
    Literal {
        span: t.span,
        sign: Sign::Pos,
        kind: LiteralKind::Comparison(Comparison {
            span: t.span,
            left: t.clone(),
            guards: Vec::new(),
        }),
    }
}

/// The variable names occurring at the top level of a rule body (literals and
/// aggregate guards) and in `guards`: the variables that stay global when an element
/// condition is moved into the body.
fn global_names(body: &[BodyLiteral], guards: &[&Option<Guard>]) -> Vec<StrId> {
    let mut out = Vec::new();
    let mut add = |t: &mut Term| {
        if let TermKind::Var(v) = t.kind
            && !out.contains(&v)
        {
            out.push(v);
        }
    };
    for b in body {
        match b {
            BodyLiteral::Literal(l) => literal_terms_mut(&mut l.clone(), &mut add),
            BodyLiteral::Aggregate(a) => {
                for g in a.left.iter().chain(a.right.iter()) {
                    literal_terms_mut(&mut term_literal(&g.term), &mut add);
                }
            }
            BodyLiteral::Set(s) => {
                for g in s.left.iter().chain(s.right.iter()) {
                    literal_terms_mut(&mut term_literal(&g.term), &mut add);
                }
            }
            BodyLiteral::Conditional(_) => {}
        }
    }
    for g in guards.iter().copied().flatten() {
        literal_terms_mut(&mut term_literal(&g.term), &mut add);
    }
    out
}

/// Prepares a conditional element for being moved into a rule body: its local
/// variables get names no other variable has (`X` ⇒ `X#3`), and intervals in its literal
/// become variables bound in its condition (`p(1..3)` ⇒ `p(#I3_1) : #I3_1 = 1..3`).
fn localize(
    literal: &mut Literal,
    condition: &mut Vec<Literal>,
    terms: &mut [Term],
    globals: &[StrId],
    counter: &mut u32,
    strings: &mut Strings,
) {
    *counter += 1;
    let k = *counter;
    let mut renames: Vec<(StrId, StrId)> = Vec::new();
    let mut rename = |t: &mut Term| {
        if let TermKind::Var(v) = t.kind
            && !globals.contains(&v)
        {
            let new = match renames.iter().find(|(o, _)| *o == v) {
                Some(&(_, n)) => n,
                None => {
                    let text = format!("{}#{k}", strings.resolve(v));
                    let n = strings.intern(&text);
                    renames.push((v, n));
                    n
                }
            };
            t.kind = TermKind::Var(new);
        }
    };
    literal_terms_mut(literal, &mut rename);
    for c in condition.iter_mut() {
        literal_terms_mut(c, &mut rename);
    }
    for t in terms.iter_mut() {
        let mut l = term_literal(t);
        literal_terms_mut(&mut l, &mut rename);
        if let LiteralKind::Comparison(c) = l.kind {
            *t = c.left;
        }
    }
    let mut n = 0;
    let mut extracted = Vec::new();
    literal_terms_mut(literal, &mut |t| {
        if let TermKind::Interval(..) = t.kind {
            n += 1;
            let v = strings.intern(&format!("#I{k}_{n}"));
            let var = Term {
                span: t.span,
                kind: TermKind::Var(v),
            };
            let interval = std::mem::replace(t, var.clone());
            extracted.push(Literal {
                span: var.span,
                sign: Sign::Pos,
                kind: LiteralKind::Comparison(Comparison {
                    span: var.span,
                    left: var,
                    guards: vec![Guard {
                        span: interval.span,
                        op: CmpOp::Eq,
                        term: interval,
                    }],
                }),
            });
        }
    });
    condition.extend(extracted);
}

/// Whether a term contains an arithmetic operation (which may be undefined).
fn has_arith(t: &Term) -> bool {
    match &t.kind {
        TermKind::Binary(..) | TermKind::Unary(..) => true,
        TermKind::Function { args, .. } | TermKind::Call { args, .. } => args.iter().any(has_arith),
        TermKind::Tuple(ts) | TermKind::Pool(ts) => ts.iter().any(has_arith),
        TermKind::Interval(a, b) => has_arith(a) || has_arith(b),
        _ => false,
    }
}

/// The value of a boolean literal (`#true`, `not #false`, …), `None` for others.
fn bool_value(l: &Literal) -> Option<bool> {
    match l.kind {
        LiteralKind::Boolean(b) => Some(b != (l.sign == Sign::Not)),
        _ => None,
    }
}

fn has_interval(l: &Literal) -> bool {
    let mut found = false;
    literal_terms_mut(&mut l.clone(), &mut |t| {
        found |= matches!(t.kind, TermKind::Interval(..))
    });
    found
}

/// The atom `a` as a term (`-p(X)` is the negated function term).
pub fn atom_term(a: &Atom) -> Term {
    let f = Term {
        span: a.span,
        kind: TermKind::Function {
            name: a.name,
            args: a.args.clone(),
        },
    };
    if a.negated {
        Term {
            span: a.span,
            kind: TermKind::Unary(UnOp::Neg, Box::new(f)),
        }
    } else {
        f
    }
}

/// `#name = t`: holds once, for a defined `t` (an undefined guard or weight drops the
/// rule instance, as in clingo).
fn defined(t: &Term, name: &str, strings: &mut Strings) -> BodyLiteral {
    let v = Term {
        span: t.span,
        kind: TermKind::Var(strings.intern(name)),
    };
    BodyLiteral::Literal(Literal {
        span: t.span,
        sign: Sign::Pos,
        kind: LiteralKind::Comparison(Comparison {
            span: t.span,
            left: v,
            guards: vec![Guard {
                span: t.span,
                op: CmpOp::Eq,
                term: t.clone(),
            }],
        }),
    })
}

/// Whether the count of the choice `s` can never meet its bounds, judged without
/// grounding: every element is unconditional, so at most `n` = the number of distinct
/// elements atoms are chosen (`{ s; s }` counts `s` once, as gringo's element set), and
/// the integer bounds leave no count in `0..=n` (`2 { s } :- B.`, `2 { s; s } 4.`,
/// `{ a; b } -1.`, `3 { a; b } 1.`). Other bounds are left to the grounder.
fn never_holds(s: &SetAggregate, strings: &Strings) -> bool {
    if s.elements.iter().any(|e| !e.condition.is_empty()) {
        return false;
    }
    let mut distinct: Vec<String> = s
        .elements
        .iter()
        .map(|e| aspire_syntax::print::display(e, strings).to_string())
        .collect();
    distinct.sort_unstable();
    distinct.dedup();
    let int = |g: &Guard| match g.term.kind {
        TermKind::Int(v) => Some(v as i64),
        _ => None,
    };
    let n = distinct.len() as i64;
    let (mut lo, mut hi) = (0i64, n);
    if let Some(g) = &s.left {
        let Some(v) = int(g) else { return false };
        match g.op {
            CmpOp::Le => lo = lo.max(v),
            CmpOp::Lt => lo = lo.max(v + 1),
            CmpOp::Eq => {
                lo = lo.max(v);
                hi = hi.min(v);
            }
            CmpOp::Ge => hi = hi.min(v),
            CmpOp::Gt => hi = hi.min(v - 1),
            CmpOp::Ne => return false,
        }
    }
    if let Some(g) = &s.right {
        let Some(v) = int(g) else { return false };
        match g.op {
            CmpOp::Le => hi = hi.min(v),
            CmpOp::Lt => hi = hi.min(v - 1),
            CmpOp::Eq => {
                lo = lo.max(v);
                hi = hi.min(v);
            }
            CmpOp::Ge => lo = lo.max(v),
            CmpOp::Gt => lo = lo.max(v + 1),
            CmpOp::Ne => return false,
        }
    }
    lo > hi
}

/// Definedness literals for the arithmetic guards of a choice or head aggregate.
fn defined_guards(guards: [&Option<Guard>; 2], strings: &mut Strings) -> Vec<BodyLiteral> {
    let mut out = Vec::new();
    for (i, g) in guards.into_iter().enumerate() {
        if let Some(g) = g
            && matches!(g.term.kind, TermKind::Binary(..) | TermKind::Unary(..))
        {
            out.push(defined(&g.term, &format!("#G{i}"), strings));
        }
    }
    out
}

fn positive_atom(l: &Literal) -> Option<&Atom> {
    match (&l.kind, l.sign) {
        (LiteralKind::Atom(a), Sign::Pos) => Some(a),
        _ => None,
    }
}

fn lit(l: Literal) -> BodyLiteral {
    BodyLiteral::Literal(l)
}

/// The rules that `r` stands for.
pub fn rule(r: Rule, strings: &mut Strings, diags: &mut Diagnostics) -> Vec<Rule> {
    let span = r.span;
    let mut counter = 0u32;
    let with_body = |head: Head, extra: Vec<BodyLiteral>, body: &[BodyLiteral]| {
        let mut b = body.to_vec();
        b.extend(extra);
        Rule {
            span,
            head,
            body: b,
        }
    };
    match r.head {
        Head::Empty => vec![Rule {
            span,
            head: Head::Empty,
            body: r.body,
        }],
        Head::Literal(l) => match (&l.kind, l.sign) {
            (LiteralKind::Atom(_), Sign::Pos) => vec![Rule {
                span,
                head: Head::Literal(l),
                body: r.body,
            }],
            (LiteralKind::Atom(_), Sign::Not) => {
                let pos = Literal {
                    sign: Sign::Pos,
                    ..l
                };
                vec![with_body(Head::Empty, vec![lit(pos)], &r.body)]
            }
            (LiteralKind::Atom(_), Sign::NotNot) => {
                let neg = Literal {
                    sign: Sign::Not,
                    ..l
                };
                vec![with_body(Head::Empty, vec![lit(neg)], &r.body)]
            }
            (LiteralKind::Boolean(b), sign) => {
                let value = *b != (sign == Sign::Not);
                if value {
                    Vec::new()
                } else {
                    vec![with_body(Head::Empty, Vec::new(), &r.body)]
                }
            }
            (LiteralKind::Comparison(c), sign) => {
                if sign == Sign::Not {
                    // not (chain) must fail: the chain itself is the constraint body.
                    let pos = Literal {
                        sign: Sign::Pos,
                        ..l.clone()
                    };
                    return vec![with_body(Head::Empty, vec![lit(pos)], &r.body)];
                }
                // Each link must hold: one constraint per negated link.
                let mut out = Vec::new();
                let mut prev = c.left.clone();
                for g in &c.guards {
                    let neg = Literal {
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
                    };
                    out.push(with_body(Head::Empty, vec![lit(neg)], &r.body));
                    prev = g.term.clone();
                }
                out
            }
        },
        Head::Disjunction(es) => {
            // A comparison disjunct `X < Y : c` stands for its condition with the
            // comparison: `#true : c, X < Y`.
            let es = es.into_iter().map(|mut e| {
                if matches!(e.literal.kind, LiteralKind::Comparison(_)) {
                    let span = e.literal.span;
                    let cmp = std::mem::replace(
                        &mut e.literal,
                        Literal {
                            span,
                            sign: Sign::Pos,
                            kind: LiteralKind::Boolean(true),
                        },
                    );
                    e.condition.push(cmp);
                }
                e
            });
            // `#false : c` is no disjunct; `#true` (no condition) satisfies the head.
            let es: Vec<ConditionalLiteral> = es
                .filter(|e| bool_value(&e.literal) != Some(false))
                .collect();
            if es
                .iter()
                .any(|e| e.condition.is_empty() && bool_value(&e.literal) == Some(true))
            {
                return Vec::new();
            }
            if es.is_empty() {
                return vec![Rule {
                    span,
                    head: Head::Empty,
                    body: r.body,
                }];
            }
            if let Some(e) = es.iter().find(|e| {
                !matches!(
                    e.literal.kind,
                    LiteralKind::Atom(_) | LiteralKind::Boolean(_)
                )
            }) {
                diags.push(Diagnostic::error(
                    e.span,
                    "unsupported: only (negated) atoms may occur in a disjunctive head",
                ));
                return Vec::new();
            }
            // A single plain disjunct is a literal head (a pool or interval in it then
            // stands for a conjunction, i.e. one rule per alternative).
            if let [e] = es.as_slice()
                && e.condition.is_empty()
                && matches!(e.literal.kind, LiteralKind::Atom(_))
            {
                return crate::rewrite::unpool::literal(&e.literal)
                    .into_iter()
                    .flat_map(|l| {
                        rule(
                            Rule {
                                span,
                                head: Head::Literal(l),
                                body: r.body.clone(),
                            },
                            strings,
                            diags,
                        )
                    })
                    .collect();
            }
            vec![Rule {
                span,
                head: Head::Disjunction(es),
                body: r.body,
            }]
        }
        Head::Choice(mut s) => {
            let globals = global_names(&r.body, &[&s.left, &s.right]);
            for e in &mut s.elements {
                if !e.condition.is_empty() || has_interval(&e.literal) {
                    localize(
                        &mut e.literal,
                        &mut e.condition,
                        &mut [],
                        &globals,
                        &mut counter,
                        strings,
                    );
                }
            }
            if let Some(e) = s
                .elements
                .iter()
                .find(|e| positive_atom(&e.literal).is_none())
            {
                diags.push(Diagnostic::error(
                    e.span,
                    "unsupported: only atoms may occur in a choice",
                ));
                return Vec::new();
            }
            let mut out = Vec::new();
            let plain: Vec<ConditionalLiteral> = s
                .elements
                .iter()
                .filter(|e| e.condition.is_empty())
                .cloned()
                .collect();
            let guarded = defined_guards([&s.left, &s.right], strings);
            // A bounded choice that can never hold defines nothing (gringo leaves its
            // atoms underivable): its rule gets the body literal `#false` (so that its
            // atoms still count as occurring in a head, as in clingo), and the
            // constraint is `:- B.`
            let never = never_holds(&s, strings);
            if !plain.is_empty() {
                let mut body = r.body.clone();
                if never {
                    body.push(lit(Literal {
                        span: s.span,
                        sign: Sign::Pos,
                        kind: LiteralKind::Boolean(false),
                    }));
                }
                body.extend(guarded.iter().cloned());
                out.push(Rule {
                    span,
                    head: Head::Choice(Box::new(SetAggregate {
                        span: s.span,
                        sign: Sign::Pos,
                        left: None,
                        elements: plain,
                        right: None,
                    })),
                    body,
                });
            }
            for e in s.elements.iter().filter(|e| !e.condition.is_empty()) {
                let mut extra: Vec<BodyLiteral> = e.condition.iter().cloned().map(lit).collect();
                extra.extend(guarded.iter().cloned());
                let element = ConditionalLiteral {
                    span: e.span,
                    literal: e.literal.clone(),
                    condition: Vec::new(),
                };
                out.push(with_body(
                    Head::Choice(Box::new(SetAggregate {
                        span: s.span,
                        sign: Sign::Pos,
                        left: None,
                        elements: vec![element],
                        right: None,
                    })),
                    extra,
                    &r.body,
                ));
            }
            if never {
                out.push(with_body(Head::Empty, Vec::new(), &r.body));
            } else if s.left.is_some() || s.right.is_some() {
                let elements = s
                    .elements
                    .iter()
                    .map(|e| {
                        let a = positive_atom(&e.literal).expect("checked above");
                        let mut condition = vec![e.literal.clone()];
                        condition.extend(e.condition.iter().cloned());
                        AggregateElement {
                            span: e.span,
                            terms: vec![atom_term(a)],
                            condition,
                        }
                    })
                    .collect();
                let agg = BodyAggregate {
                    span: s.span,
                    sign: Sign::Not,
                    left: s.left.clone(),
                    function: AggregateFunction::Count,
                    elements,
                    right: s.right.clone(),
                };
                out.push(with_body(
                    Head::Empty,
                    vec![BodyLiteral::Aggregate(Box::new(agg))],
                    &r.body,
                ));
            }
            out
        }
        Head::Aggregate(mut a) => {
            let globals = global_names(&r.body, &[&a.left, &a.right]);
            for e in &mut a.elements {
                localize(
                    &mut e.literal.literal,
                    &mut e.literal.condition,
                    &mut e.terms,
                    &globals,
                    &mut counter,
                    strings,
                );
            }
            if let Some(e) = a
                .elements
                .iter()
                .find(|e| positive_atom(&e.literal.literal).is_none())
            {
                diags.push(Diagnostic::error(
                    e.span,
                    "unsupported: only atoms may occur in a head aggregate element",
                ));
                return Vec::new();
            }
            let mut out = Vec::new();
            let guarded = defined_guards([&a.left, &a.right], strings);
            for (k, e) in a.elements.iter().enumerate() {
                let mut extra: Vec<BodyLiteral> =
                    e.literal.condition.iter().cloned().map(lit).collect();
                extra.extend(guarded.iter().cloned());
                // A `#sum` element whose weight is not an integer is ignored.
                if matches!(
                    a.function,
                    AggregateFunction::Sum | AggregateFunction::SumPlus
                ) && let Some(w) = e.terms.first()
                {
                    let plus0 = Term {
                        span: w.span,
                        kind: TermKind::Binary(
                            BinOp::Add,
                            Box::new(w.clone()),
                            Box::new(Term {
                                span: w.span,
                                kind: TermKind::Int(0),
                            }),
                        ),
                    };
                    extra.push(defined(&plus0, &format!("#W{k}"), strings));
                }
                // An element whose tuple is undefined (`X+1` with `X = a`) does not
                // exist: the choice needs the tuple's terms to evaluate.
                for (i, t) in e.terms.iter().enumerate() {
                    if has_arith(t) {
                        let v = Term {
                            span: t.span,
                            kind: TermKind::Var(strings.intern(&format!("#T{k}_{i}"))),
                        };
                        extra.push(lit(Literal {
                            span: t.span,
                            sign: Sign::Pos,
                            kind: LiteralKind::Comparison(Comparison {
                                span: t.span,
                                left: v,
                                guards: vec![Guard {
                                    span: t.span,
                                    op: CmpOp::Eq,
                                    term: t.clone(),
                                }],
                            }),
                        }));
                    }
                }
                let element = ConditionalLiteral {
                    span: e.span,
                    literal: e.literal.literal.clone(),
                    condition: Vec::new(),
                };
                out.push(with_body(
                    Head::Choice(Box::new(SetAggregate {
                        span: a.span,
                        sign: Sign::Pos,
                        left: None,
                        elements: vec![element],
                        right: None,
                    })),
                    extra,
                    &r.body,
                ));
            }
            if a.left.is_some() || a.right.is_some() {
                let elements = a
                    .elements
                    .iter()
                    .map(|e| {
                        let mut condition = vec![e.literal.literal.clone()];
                        condition.extend(e.literal.condition.iter().cloned());
                        AggregateElement {
                            span: e.span,
                            terms: e.terms.clone(),
                            condition,
                        }
                    })
                    .collect();
                let agg = BodyAggregate {
                    span: a.span,
                    sign: Sign::Not,
                    left: a.left.clone(),
                    function: a.function,
                    elements,
                    right: a.right.clone(),
                };
                out.push(with_body(
                    Head::Empty,
                    vec![BodyLiteral::Aggregate(Box::new(agg))],
                    &r.body,
                ));
            }
            out
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::testutil::lower;

    #[test]
    fn bounded_choices_split_into_choices_and_a_constraint() {
        let l = lower("1 { p(X) : q(X) ; r } 2 :- s.");
        assert_eq!(
            l.text(),
            "{r}:-s.\n{p(X)}:-s,q(X).\n:-s,not #count{p(X),:p(X),q(X);r,:r}>=1<=2.\n"
                .replace(",:", ":")
        );
    }

    #[test]
    fn choices_that_can_never_hold_define_nothing() {
        // gringo leaves `s` underivable, so `:~ s.` grounds away.
        let l = lower("2 { s } :- not u. 3 { a; b } 1. { c } -1. 1 { d; e } 2. 2 { f; f } 4.");
        let text = l.text();
        assert!(text.contains("{s}:-not u,#false."), "{text}");
        assert!(text.contains("{a;b}:-#false."), "{text}");
        assert!(text.contains("{c}:-#false."), "{text}");
        assert!(text.contains("{f;f}:-#false."), "{text}");
        assert!(text.contains(":-not u.\n"), "{text}");
        assert!(
            text.contains("{d;e}.\n"),
            "a choice that can hold stays: {text}"
        );
        assert_eq!(text.matches("#count").count(), 1, "{text}");
    }

    #[test]
    fn literal_heads_become_constraints() {
        let l = lower("not a :- b. not not c :- d. X < 3 :- p(X). #false :- e. #true :- f.");
        assert_eq!(l.text(), ":-b,a.\n:-d,not c.\n:-p(X),X>=3.\n:-e.\n");
    }

    #[test]
    fn head_aggregates_choose_their_elements() {
        let l = lower("#sum { X,p : p(X) : q(X) } >= 4.");
        assert_eq!(
            l.text(),
            "{p(X)}:-q(X),#W0=(X+0).\n:-not #sum{X,p:p(X),q(X)}>=4.\n"
        );
    }
}
