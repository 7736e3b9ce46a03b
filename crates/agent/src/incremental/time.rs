//! Where a statement of the mind goes when it is split: the time analysis.
//!
//! Time is the last argument of the time predicates (`holds/2`, `occurs/2`, …, see
//! `super::split`). A statement whose time terms are all `V + c` for one variable `V`
//! goes to the step part, bound to the largest offset, which must be the head's; one
//! with constant times only goes to the step part of its largest time; one without time
//! to `base`. The AIA rules guarded by `current_step(V)` go to the now part, except the
//! *past rules* `h :- current_step(V), I < V, B.` in which `V` occurs nowhere else:
//! their instances at step k are those of step k-1 and the ones for `I = k-1`, so they
//! go unguarded to a part of their own per past step. Whatever cannot be placed soundly
//! (two time variables, time inside an aggregate or a condition, a head earlier than
//! its body) is refused, with the reason.

use aspire_base::StrId;
use aspire_syntax::ast::{
    Atom, BinOp, BodyLiteral, CmpOp, Literal, LiteralKind, Sign, Statement, StatementKind, Term,
    TermKind,
};
use aspire_syntax::visit;

/// A predicate: name, arity, classical negation.
pub(super) type Pred = (StrId, usize, bool);

/// Where a statement goes.
pub(super) enum Place {
    Base,
    /// `step(t)`, with `V = t - c` added when `Some((V, c))`.
    Step(Option<(StrId, i32)>),
    /// `step(c)` for a statement with constant times only.
    StepAt(i32),
    /// `now(k)`, with `V = k` added when `Some(V)`.
    Now(Option<StrId>),
    /// `past(i)`: a rule about the past, see [`past_pattern`].
    Past(PastRule),
}

/// An AIA rule `h :- current_step(V), I < V, B.` (or `I <= V`) in which `V` occurs
/// nowhere else: its instances at step k are those of step k-1 and the ones for
/// `I = k-1` (the history of a past step never changes), so it needs no guard.
pub(super) struct PastRule {
    /// The index of the body literal `current_step(V)`.
    pub(super) guard: usize,
    /// The index of the comparison `I < V`.
    pub(super) cmp: usize,
    /// The past time variable `I`.
    pub(super) var: StrId,
    /// `I <= V` rather than `I < V`.
    pub(super) or_equal: bool,
}

/// The time analysis of statements.
pub(super) struct Time {
    /// Each time predicate and the index of its time argument.
    pub(super) preds: Vec<(Pred, usize)>,
}

impl Time {
    /// The time term of `a`, if `a` is an atom of a time predicate.
    pub(super) fn term<'a>(&self, a: &'a Atom) -> Option<&'a Term> {
        let p = pred(a);
        self.preds
            .iter()
            .find(|(q, _)| *q == p)
            .map(|&(_, i)| &a.args[i])
    }

    /// Where `st` goes, from its time terms.
    pub(super) fn place(&self, st: &Statement) -> Result<Place, &'static str> {
        if !matches!(
            st.kind,
            StatementKind::Rule(_) | StatementKind::CrRule(_) | StatementKind::Weak(_)
        ) {
            return Ok(Place::Base);
        }
        let mut var: Option<StrId> = None;
        let mut offsets: Vec<i32> = Vec::new();
        let mut consts: Vec<i32> = Vec::new();
        let mut error = None;
        let mut head_offset: Option<Option<i32>> = None;
        let mut visit = |a: &Atom, nested: bool, is_head: bool| {
            let Some(t) = self.term(a) else { return };
            if nested {
                error = Some("a time atom inside an aggregate or condition");
                return;
            }
            match offset(t) {
                Some((Some(v), c)) => {
                    if var.is_some_and(|w| w != v) {
                        error = Some("two time variables");
                    }
                    var = Some(v);
                    offsets.push(c);
                    if is_head {
                        head_offset = Some(Some(c));
                    }
                }
                Some((None, c)) => {
                    consts.push(c);
                    if is_head {
                        head_offset = Some(None);
                    }
                }
                None => error = Some("a time term that is not V + c"),
            }
        };
        visit::head_atoms(st, &mut |a| visit(a, false, true));
        visit::body_atoms(st, &mut |a, nested| visit(a, nested, false));
        if let Some(e) = error {
            return Err(e);
        }
        match var {
            None if consts.is_empty() => Ok(Place::Base),
            None => Ok(Place::StepAt(*consts.iter().max().expect("not empty"))),
            Some(_) if !consts.is_empty() => Err("a time variable and a constant time"),
            Some(v) => {
                let cmax = *offsets.iter().max().expect("not empty");
                if let Some(Some(h)) = head_offset
                    && h != cmax
                {
                    return Err("a head earlier than its body");
                }
                Ok(Place::Step(Some((v, cmax))))
            }
        }
    }
}

/// `V + c`, `V - c`, `V` → `(Some(V), c)`; an integer `c` → `(None, c)`.
fn offset(t: &Term) -> Option<(Option<StrId>, i32)> {
    match &t.kind {
        TermKind::Var(v) => Some((Some(*v), 0)),
        TermKind::Int(c) => Some((None, *c)),
        TermKind::Binary(op @ (BinOp::Add | BinOp::Sub), l, r) => match (&l.kind, &r.kind) {
            (TermKind::Var(v), TermKind::Int(c)) => {
                Some((Some(*v), if *op == BinOp::Add { *c } else { -*c }))
            }
            _ => None,
        },
        _ => None,
    }
}

pub(super) fn pred(a: &Atom) -> Pred {
    (a.name, a.args.len(), a.negated)
}

/// The variable `V` of a positive body literal `current_step(V)`.
pub(super) fn guard_var(st: &Statement, current_step: StrId) -> Option<StrId> {
    let body = visit::body(st)?;
    body.iter().find_map(|l| match l {
        BodyLiteral::Literal(Literal {
            sign: Sign::Pos,
            kind: LiteralKind::Atom(a),
            ..
        }) if a.name == current_step && a.args.len() == 1 && !a.negated => match a.args[0].kind {
            TermKind::Var(v) => Some(v),
            _ => None,
        },
        _ => None,
    })
}

/// The [`PastRule`] form of `st`, whose guard is `current_step(v)`, if it has it.
pub(super) fn past_pattern(st: &Statement, v: StrId, current_step: StrId) -> Option<PastRule> {
    let StatementKind::Rule(r) = &st.kind else {
        return None;
    };
    let mut guard = None;
    let mut cmp = None;
    for (j, b) in r.body.iter().enumerate() {
        let BodyLiteral::Literal(l) = b else {
            if visit::body_literal_mentions(b, v) {
                return None;
            }
            continue;
        };
        match &l.kind {
            LiteralKind::Atom(a)
                if l.sign == Sign::Pos && a.name == current_step && guard.is_none() =>
            {
                guard = Some(j)
            }
            LiteralKind::Comparison(c)
                if l.sign == Sign::Pos
                    && cmp.is_none()
                    && c.guards.len() == 1
                    && matches!(c.guards[0].op, CmpOp::Lt | CmpOp::Le)
                    && matches!(c.guards[0].term.kind, TermKind::Var(w) if w == v) =>
            {
                let TermKind::Var(i) = c.left.kind else {
                    return None;
                };
                cmp = Some((j, i, c.guards[0].op == CmpOp::Le));
            }
            _ if visit::literal_mentions(l, v) => return None,
            _ => {}
        }
    }
    let mut in_head = false;
    visit::head_atoms(st, &mut |a| {
        in_head |= a.args.iter().any(|t| visit::term_mentions(t, v));
    });
    let (guard, (cmp, var, or_equal)) = (guard?, cmp?);
    (!in_head).then_some(PastRule {
        guard,
        cmp,
        var,
        or_equal,
    })
}

/// Whether `st` has a head atom and none of its head atoms has a time.
pub(super) fn static_head(st: &Statement, time: &Time) -> bool {
    let mut any = false;
    let mut timed = false;
    visit::head_atoms(st, &mut |a| {
        any = true;
        timed |= time.term(a).is_some();
    });
    any && !timed
}
