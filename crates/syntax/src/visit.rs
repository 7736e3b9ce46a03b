//! Walks over the atoms and variables of a statement, for passes that analyse or
//! rewrite programs before grounding (the agent's split of its mind into parts, the
//! analysis of rules nothing reads).
//!
//! A statement has atoms in three kinds of places: its head (the atoms it derives), its
//! body, and *nested* positions (the conditions of conditional literals and of
//! aggregate elements, in the body or the head). The walks name them so:
//!
//! - [`head_atoms`]: the atoms a rule or CR-rule derives (positive head literals, the
//!   elements of a disjunction, a choice or a head aggregate);
//! - [`body_atoms`]: every other atom a rule, CR-rule or weak constraint reads, with
//!   whether it is nested; [`body_literal_atoms`] the same for one body conjunct;
//! - [`atoms_mut`]: every atom of a statement's head and body, mutably;
//! - [`term_mentions`], [`literal_mentions`], [`body_literal_mentions`]: whether a
//!   variable occurs.
//!
//! The walks look at rules, CR-rules and weak constraints (directives have no body in
//! this sense: [`body`] is `None` for them). Comparisons and `#true`/`#false` have no
//! atom; an aggregate's guards are terms.

use crate::ast::{
    Atom, BodyLiteral, ConditionalLiteral, Head, Literal, LiteralKind, Sign, Statement,
    StatementKind, Term, TermKind,
};
use aspire_base::StrId;

/// The body of a rule, CR-rule or weak constraint.
pub fn body(st: &Statement) -> Option<&Vec<BodyLiteral>> {
    match &st.kind {
        StatementKind::Rule(r) => Some(&r.body),
        StatementKind::CrRule(r) => Some(&r.body),
        StatementKind::Weak(w) => Some(&w.body),
        _ => None,
    }
}

/// [`body`], mutably.
pub fn body_mut(st: &mut Statement) -> Option<&mut Vec<BodyLiteral>> {
    match &mut st.kind {
        StatementKind::Rule(r) => Some(&mut r.body),
        StatementKind::CrRule(r) => Some(&mut r.body),
        StatementKind::Weak(w) => Some(&mut w.body),
        _ => None,
    }
}

/// The head of a rule or CR-rule.
fn head(st: &Statement) -> Option<&Head> {
    match &st.kind {
        StatementKind::Rule(r) => Some(&r.head),
        StatementKind::CrRule(r) => Some(&r.head),
        _ => None,
    }
}

/// Calls `f` on each atom `st` derives: the atoms of its positive head literals.
pub fn head_atoms(st: &Statement, f: &mut dyn FnMut(&Atom)) {
    let Some(head) = head(st) else {
        return;
    };
    let mut lit = |l: &Literal| {
        if let LiteralKind::Atom(a) = &l.kind
            && l.sign == Sign::Pos
        {
            f(a);
        }
    };
    match head {
        Head::Empty => {}
        Head::Literal(l) => lit(l),
        Head::Disjunction(cs) => cs.iter().for_each(|c| lit(&c.literal)),
        Head::Choice(s) => s.elements.iter().for_each(|c| lit(&c.literal)),
        Head::Aggregate(a) => a.elements.iter().for_each(|e| lit(&e.literal.literal)),
    }
}

/// Calls `f(atom, nested)` on each atom `st` reads: the atoms of its body and of the
/// conditions of its head (those nested).
pub fn body_atoms(st: &Statement, f: &mut dyn FnMut(&Atom, bool)) {
    if let Some(body) = body(st) {
        for b in body {
            body_literal_atoms(b, f);
        }
    }
    let conditions = |cs: &[Literal], f: &mut dyn FnMut(&Atom, bool)| {
        cs.iter().for_each(|l| literal_atom(l, true, f));
    };
    match head(st) {
        Some(Head::Disjunction(cs)) => cs.iter().for_each(|c| conditions(&c.condition, f)),
        Some(Head::Choice(s)) => s.elements.iter().for_each(|c| conditions(&c.condition, f)),
        Some(Head::Aggregate(a)) => a
            .elements
            .iter()
            .for_each(|e| conditions(&e.literal.condition, f)),
        _ => {}
    }
}

/// Calls `f(atom, nested)` on each atom of the body conjunct `b`.
pub fn body_literal_atoms(b: &BodyLiteral, f: &mut dyn FnMut(&Atom, bool)) {
    match b {
        BodyLiteral::Literal(l) => literal_atom(l, false, f),
        BodyLiteral::Conditional(c) => {
            literal_atom(&c.literal, true, f);
            c.condition.iter().for_each(|l| literal_atom(l, true, f));
        }
        BodyLiteral::Aggregate(a) => {
            for e in &a.elements {
                e.condition.iter().for_each(|l| literal_atom(l, true, f));
            }
        }
        BodyLiteral::Set(s) => {
            for c in &s.elements {
                literal_atom(&c.literal, true, f);
                c.condition.iter().for_each(|l| literal_atom(l, true, f));
            }
        }
    }
}

fn literal_atom(l: &Literal, nested: bool, f: &mut dyn FnMut(&Atom, bool)) {
    if let LiteralKind::Atom(a) = &l.kind {
        f(a, nested);
    }
}

/// Calls `f` on every atom of `st`: head, body, conditions, aggregate elements.
pub fn atoms_mut(st: &mut Statement, f: &mut dyn FnMut(&mut Atom)) {
    fn lit(l: &mut Literal, f: &mut dyn FnMut(&mut Atom)) {
        if let LiteralKind::Atom(a) = &mut l.kind {
            f(a);
        }
    }
    fn cond(c: &mut ConditionalLiteral, f: &mut dyn FnMut(&mut Atom)) {
        lit(&mut c.literal, f);
        c.condition.iter_mut().for_each(|l| lit(l, f));
    }
    if let Some(body) = body_mut(st) {
        for b in body {
            match b {
                BodyLiteral::Literal(l) => lit(l, f),
                BodyLiteral::Conditional(c) => cond(c, f),
                BodyLiteral::Aggregate(a) => {
                    for e in &mut a.elements {
                        e.condition.iter_mut().for_each(|l| lit(l, f));
                    }
                }
                BodyLiteral::Set(s) => s.elements.iter_mut().for_each(|c| cond(c, f)),
            }
        }
    }
    let head = match &mut st.kind {
        StatementKind::Rule(r) => &mut r.head,
        StatementKind::CrRule(r) => &mut r.head,
        _ => return,
    };
    match head {
        Head::Empty => {}
        Head::Literal(l) => lit(l, f),
        Head::Disjunction(cs) => cs.iter_mut().for_each(|c| cond(c, f)),
        Head::Choice(s) => s.elements.iter_mut().for_each(|c| cond(c, f)),
        Head::Aggregate(a) => a.elements.iter_mut().for_each(|e| cond(&mut e.literal, f)),
    }
}

/// Whether term `t` mentions variable `v`.
pub fn term_mentions(t: &Term, v: StrId) -> bool {
    match &t.kind {
        TermKind::Var(w) => *w == v,
        TermKind::Function { args, .. } | TermKind::Call { args, .. } => {
            args.iter().any(|a| term_mentions(a, v))
        }
        TermKind::Tuple(ts) | TermKind::Pool(ts) => ts.iter().any(|a| term_mentions(a, v)),
        TermKind::Unary(_, t) => term_mentions(t, v),
        TermKind::Binary(_, l, r) | TermKind::Interval(l, r) => {
            term_mentions(l, v) || term_mentions(r, v)
        }
        _ => false,
    }
}

/// Whether literal `l` mentions variable `v`.
pub fn literal_mentions(l: &Literal, v: StrId) -> bool {
    match &l.kind {
        LiteralKind::Atom(a) => a.args.iter().any(|t| term_mentions(t, v)),
        LiteralKind::Comparison(c) => {
            term_mentions(&c.left, v) || c.guards.iter().any(|g| term_mentions(&g.term, v))
        }
        LiteralKind::Boolean(_) => false,
    }
}

/// Whether the body conjunct `b` mentions variable `v` (in its literals, conditions,
/// aggregate elements and guards).
pub fn body_literal_mentions(b: &BodyLiteral, v: StrId) -> bool {
    match b {
        BodyLiteral::Literal(l) => literal_mentions(l, v),
        BodyLiteral::Conditional(c) => {
            literal_mentions(&c.literal, v) || c.condition.iter().any(|l| literal_mentions(l, v))
        }
        BodyLiteral::Aggregate(a) => {
            a.elements.iter().any(|e| {
                e.terms.iter().any(|t| term_mentions(t, v))
                    || e.condition.iter().any(|l| literal_mentions(l, v))
            }) || a
                .left
                .iter()
                .chain(&a.right)
                .any(|g| term_mentions(&g.term, v))
        }
        BodyLiteral::Set(s) => s.elements.iter().any(|c| {
            literal_mentions(&c.literal, v) || c.condition.iter().any(|l| literal_mentions(l, v))
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aspire_base::Strings;

    fn statements(text: &str, strings: &mut Strings) -> Vec<Statement> {
        let (_, parse) = crate::parse_str("t.lp", text, strings);
        assert!(parse.diagnostics.is_empty(), "{:?}", parse.diagnostics);
        parse.program.statements
    }

    #[test]
    fn heads_bodies_and_nested_atoms() {
        let mut strings = Strings::new();
        let sts = statements(
            "a ; b : c :- d, not e, #count { X : h(X) } > 1, f : g. :~ i. [1] x :+ j.",
            &mut strings,
        );
        let name = |a: &Atom, s: &Strings| s.resolve(a.name).to_string();
        let (mut heads, mut bodies) = (Vec::new(), Vec::new());
        for st in &sts {
            head_atoms(st, &mut |a| heads.push(name(a, &strings)));
            body_atoms(st, &mut |a, nested| {
                bodies.push((name(a, &strings), nested))
            });
        }
        assert_eq!(heads, ["a", "b", "x"]);
        let want = [
            ("d", false),
            ("e", false),
            ("h", true),
            ("f", true),
            ("g", true),
            ("c", true),
            ("i", false),
            ("j", false),
        ];
        assert_eq!(bodies, want.map(|(n, b)| (n.to_string(), b)));
        // Every atom, mutably: five in the body, three in the head.
        let mut all = 0;
        let mut st = sts[0].clone();
        atoms_mut(&mut st, &mut |_| all += 1);
        assert_eq!(all, 8);
    }

    #[test]
    fn variables_in_terms_literals_and_aggregates() {
        let mut strings = Strings::new();
        let sts = statements("p :- q(f(X)), Y < 2, #sum { Z : r } > W.", &mut strings);
        let body = body(&sts[0]).expect("a rule has a body");
        let [x, y, z, w, u] = ["X", "Y", "Z", "W", "U"].map(|v| strings.intern(v));
        assert!(body_literal_mentions(&body[0], x));
        assert!(body_literal_mentions(&body[1], y));
        assert!(body_literal_mentions(&body[2], z));
        assert!(body_literal_mentions(&body[2], w));
        assert!(!body.iter().any(|b| body_literal_mentions(b, u)));
    }
}
