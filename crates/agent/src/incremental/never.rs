//! Actions the statics rule out: the instances of an action that can occur at no step.
//!
//! An executability condition whose body reads only statics and sorts,
//! `impossible exo_block(X, Y) if -road(X, Y).`, translates to
//! `impossible(exo_block(X, Y), I) :- -road(X, Y), city(X), city(Y), step(I).`: for the
//! pairs that are not roads, `impossible(…, I)` and with it `-occurs(…, I)` is a fact at
//! every step. Such an occurrence is false in every answer set (the implicit
//! `:- occurs(A, I), -occurs(A, I).`), yet the step part declares `occurs(A, t)` and
//! `unobserved(A, t)` external for every action `A` (`super::split`, "Why the
//! externals"), so the grounder instantiates every law over it: its effects, their
//! inertia through every later step, the conditions that read them. In a logistics
//! world of N cities that is the N² `blocked(X, Y)` of pairs without a road at every
//! step (docs/PERFORMANCE.md, "Agent scaling", gives the program sizes).
//!
//! So each such rule also yields, in `base`, `aspire_never(exo_block(X, Y)) :- -road(X,
//! Y), city(X), city(Y).`, and the step part declares the externals only for actions
//! that are not `aspire_never`. Nothing is lost: a rule that a later step adds for
//! `occurs(A, t)` of such an action meets the fact `-occurs(A, t)`, and the grounder
//! turns it into a constraint without making the atom (`aspire_ground`'s head buffer,
//! "an atom whose classical complement is already a fact"), so no earlier rule needed
//! an instance over it; the one-shot program keeps every instance and has the same
//! answer sets.
//!
//! The CR-rules that propose occurrences get the same guard in the now part
//! ([`guard_candidates`]).
//!
//! The body may read a static that a step part derives (the TI's `minor_goal/1`, an
//! external in `base`): `aspire_never(T)` is then no fact, the externals are declared
//! anyway (a declaration takes no condition that is not a fact) and the candidates'
//! guard is a literal of their ground rules. Either way `aspire_never(T)` holds exactly
//! when `impossible(T, I)` does at every step, which is all the argument above needs.
//!
//! A rule qualifies when its head is `impossible(T, V)` for a variable `V`, its body has
//! the positive literal `step(V)`, and `V` occurs nowhere else in it and no other body
//! literal is an atom of a time predicate: then its body without `step(V)` is
//! independent of time, and `base` can hold it.

use super::time::Pred;
use aspire_base::{Span, StrId};
use aspire_syntax::ast::{
    Atom, BodyLiteral, Head, Literal, LiteralKind, Sign, Signature, Statement, StatementKind, Term,
    TermKind,
};
use aspire_syntax::visit;

/// The predicate the base rules define.
pub const NEVER: &str = "aspire_never";

/// The base rule `aspire_never(T) :- B.` for a step rule `impossible(T, V) :- B,
/// step(V).` of the kind the module doc describes, or `None`.
pub(super) fn never_rule(
    st: &Statement,
    impossible: StrId,
    step: StrId,
    never: StrId,
    time_preds: &[(Pred, usize)],
) -> Option<Statement> {
    let StatementKind::Rule(r) = &st.kind else {
        return None;
    };
    let Head::Literal(Literal {
        kind: LiteralKind::Atom(head),
        sign: Sign::Pos,
        ..
    }) = &r.head
    else {
        return None;
    };
    if head.name != impossible || head.negated || head.args.len() != 2 {
        return None;
    }
    let TermKind::Var(v) = head.args[1].kind else {
        return None;
    };
    if visit::term_mentions(&head.args[0], v) {
        return None;
    }
    let is_step = |b: &BodyLiteral| {
        matches!(b, BodyLiteral::Literal(Literal {
            sign: Sign::Pos,
            kind: LiteralKind::Atom(a),
            ..
        }) if a.name == step && !a.negated && a.args.len() == 1
            && matches!(a.args[0].kind, TermKind::Var(w) if w == v))
    };
    let mut steps = 0;
    let mut body = Vec::with_capacity(r.body.len());
    for b in &r.body {
        if is_step(b) {
            steps += 1;
            continue;
        }
        if visit::body_literal_mentions(b, v) {
            return None;
        }
        let mut timed = false;
        visit::body_literal_atoms(b, &mut |a, _| {
            timed |= time_preds
                .iter()
                .any(|&(p, _)| p == (a.name, a.args.len(), a.negated));
        });
        if timed {
            return None;
        }
        body.push(b.clone());
    }
    if steps != 1 {
        return None;
    }
    let span = st.span;
    let atom = never_atom(never, &head.args[0], span);
    let mut rule = r.clone();
    rule.head = Head::Literal(Literal {
        span,
        sign: Sign::Pos,
        kind: LiteralKind::Atom(atom),
    });
    rule.body = body;
    Some(Statement {
        span,
        kind: StatementKind::Rule(rule),
    })
}

/// Adds `not aspire_never(T)` to the body of a CR-rule `occurs(T, I) :+ B.` (the
/// diagnosis candidates of rule 39 and the plan candidates of rule 62). Applying such
/// a rule for an action that never occurs makes the program inconsistent, so no
/// abductive support contains it and leaving it out changes no answer set; without the
/// literal the now part would still ground one candidate, one application atom and
/// one cost per past step and such action at every step. (A normal rule for
/// `occurs(T, I)` keeps its instances: its body must be false, a constraint.)
pub(super) fn guard_candidates(st: &mut Statement, occurs: StrId, never: StrId) {
    let StatementKind::CrRule(cr) = &mut st.kind else {
        return;
    };
    let Head::Literal(Literal {
        kind: LiteralKind::Atom(head),
        sign: Sign::Pos,
        ..
    }) = &cr.head
    else {
        return;
    };
    if head.name != occurs || head.negated || head.args.len() != 2 {
        return;
    }
    let span = cr.span;
    let atom = never_atom(never, &head.args[0], span);
    cr.body.push(BodyLiteral::Literal(Literal {
        span,
        sign: Sign::Not,
        kind: LiteralKind::Atom(atom),
    }));
}

/// The atom `aspire_never(t)`.
fn never_atom(never: StrId, t: &Term, span: Span) -> Atom {
    Atom {
        span,
        name: never,
        negated: false,
        args: vec![t.clone()],
        pool: Vec::new(),
    }
}

/// `#defined aspire_never/1.`, so that a mind without such rules raises no message.
pub(super) fn defined(never: StrId, span: Span) -> Statement {
    Statement {
        span,
        kind: StatementKind::Defined(Signature {
            span,
            negated: false,
            name: never,
            arity: 1,
        }),
    }
}
