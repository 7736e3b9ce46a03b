//! The mind program split into program parts, so that each reasoning step grounds only
//! what is new: one more time step, the new history, and the step's AIA rules.
//!
//! The mind (AL translation of domain + TI + goal, then `domain/aia.lp`) is one flat
//! program in which time is the last argument of `holds/2`, `occurs/2`,
//! `impossible/2`, `defeated_default/2` (and their classical negations), of the
//! history's `obs/3`, `hpd/3`, `attempt/2`, and the argument of `step/1`. Its
//! statements are placed in four parts:
//!
//! - `base`: the statements without time (sorts, statics, `#show`, …);
//! - `step(aspire_t)`: every statement whose time terms are `V + c` for one variable
//!   `V`: the literal `V = aspire_t - cmax` is added (`cmax` the largest offset, which
//!   must be the head's), so that grounding `step(t)` instantiates the rule for time
//!   `t` only; a statement with constant times only gets the test `aspire_t = max c`;
//! - `now(aspire_k)`: the AIA statements guarded by `current_step(V)` get
//!   `V = aspire_k`; AIA statements that use a predicate defined there (`has_intention`)
//!   follow them unchanged. `current_step(aspire_k)` is an *external* of the part, set
//!   true for the step and released afterwards, so the rules of earlier steps drop out
//!   (`aspire_engine::Cumulative`). The names of CR-rules get the step as an extra
//!   argument, so that an application at step k and one at step k+1 are different
//!   atoms with one cost each;
//! - `past(aspire_i)`: the AIA rules `h :- current_step(V), I < V, B.` in which `V`
//!   occurs nowhere else, unguarded with `I = aspire_i` (their instances at step k are
//!   those of step k-1 and the ones for `I = k-1`), grounded once for each past step.
//!
//! # Why the externals
//! The grounder follows clingo's multi-shot semantics: a rule of an earlier call is
//! never instantiated again, and `not a` is simplified to true when no rule for `a`
//! exists yet. The AIA rules of step k define atoms that rules of earlier steps use:
//! `occurs(A, I)` (a new plan, a new diagnosis), `impossible(A, I)` (rules 35, 56), and
//! the TI statics of a new activity (`activity_component/3`, `activity_length/2`,
//! `activity_goal/2`, rules 55-66, then the history's facts). These are declared
//! `#external` where their domain is first needed (`occurs` and `impossible` of every
//! action in `step(t)`, the statics over their sorts in `base`, positions up to
//! `max_len + 1` as rule 63 can derive), so the grounder instantiates every rule over
//! them and keeps `not occurs(A, I)`; in a cumulative control an external with rules
//! is defined by its rules, one without is false. A statement of a step part with a
//! static head (`immediate_child_activity`, derived from `current_action_index`) gets
//! the same treatment: its head is declared external in `base` over the statement's
//! body without time.
//!
//! # Atoms that every step defines anew
//! An atom that the AIA rules of every step define (`unobserved(A, I)` of a past step,
//! `some_action_occurred(I)`, `has_component(AN, K)`) gets new rules at each step while
//! the old ones drop out with their guard. The engine's kept fact propagation counts a
//! non-external atom without live rules false, and must start over when such an atom
//! gets a rule again; so `unobserved/2` (shown, read by the agent) is declared
//! external in `step(t)`, and the *now-local* predicates, defined and read only by
//! statements of the now part and not shown, get the step as a last argument there
//! ([`rename_now_local`]), so that each step has atoms of its own. So do the statics of every activity name, not only of
//! the names not yet recorded (rule 63 instantiates for any name the grounder cannot
//! rule out).
//!
//! # Rules nothing observes
//! Before the split, the rules whose atoms no statement reads and `#show` does not show
//! are dropped ([`super::unread`]; in the mind, rule 41's `#count`, which the now
//! part would otherwise ground anew at every step over the whole history). One-shot
//! grounding drops the same rules in the grounder (`GroundConfig::drop_unused`), which
//! cannot do it across the parts of a session: a part grounded later may read them.
//!
//! Where a statement goes by its time terms is `super::time`; the walks over atoms and
//! variables are `aspire_syntax::visit`.
//!
//! # Invariants
//! - Grounding `base`, then `step(0..H)`, then `now(k)` yields, after the release of
//!   the earlier guards, a ground program equivalent to one-shot grounding of the mind
//!   with `step(0..H)`, `current_step(k)`, `explaining(k)` (over-approximated only by
//!   atoms without rules, which are false).
//! - A time step's rules read the history only at their own times, so `step(t)` for a
//!   `t` past every recorded step grounds the same whichever later history is added
//!   after it (the agent grounds the next horizon's time step ahead,
//!   `reasoner::Config::ground_ahead`).
//! - [`split`] refuses ([`Error::Unsplittable`]) any statement it cannot place soundly: two time
//!   variables, time inside an aggregate, a head earlier than its body, a non-AIA
//!   statement that uses an atom the AIA rules define but that is not declared. The
//!   agent then reasons one-shot.

use super::time::{Place, Pred, Time, guard_var, past_pattern, pred, static_head};
use crate::error::Error;
use aspire_base::{HashSet, Span, StrId};
use aspire_program::SymbolTable;
use aspire_syntax::ast::{
    Atom, BinOp, BodyLiteral, CmpOp, Comparison, External, Guard, Head, Ident, Literal,
    LiteralKind, Program, ProgramDecl, Sign, Statement, StatementKind, Term, TermKind,
};
use aspire_syntax::visit;

/// The parameter of the step part (a constant no domain uses).
pub const STEP_PARAM: &str = "aspire_t";
/// The parameter of the current-step part.
pub const NOW_PARAM: &str = "aspire_k";
/// The parameter of the past-step part.
pub const PAST_PARAM: &str = "aspire_i";

/// The declarations the split adds, as ASP text (parsed with the split program).
const DECLARATIONS: &str = "\
#program step(aspire_t).
step(aspire_t).
#external occurs(A,aspire_t) : action(A), not aspire_never(A).
#external impossible(A,aspire_t) : action(A).
#external unobserved(PEA,aspire_t) : physical_exogenous_action(PEA), not aspire_never(PEA).
#program now(aspire_k).
#external current_step(aspire_k).
explaining(aspire_k).
#program base.
#external activity_component(AN,K,PAA) : activity_name(AN), K = 1..max_len+1, physical_agent_action(PAA).
#external activity_length(AN,K) : activity_name(AN), K = 1..max_len+1.
#external activity_goal(AN,G) : activity_name(AN), possible_goal(G).
";

/// The mind program in parts.
#[derive(Clone, Debug)]
pub struct Split {
    /// The statements with their `#program` declarations.
    pub program: Program,
    /// The declarations of [`DECLARATIONS`] (ASP text, same symbol table).
    pub declarations: &'static str,
    /// The symbol table the program's names are interned in.
    pub symbols: SymbolTable,
}

/// Splits `mind` (whose statements from `aia_start` on are the AIA rules) into parts.
pub fn split(mind: &Program, aia_start: usize, symbols: &SymbolTable) -> Result<Split, Error> {
    let dropped = super::unread::unread_statements(mind);
    let aia_start = aia_start
        - dropped[..aia_start.min(dropped.len())]
            .iter()
            .filter(|&&d| d)
            .count();
    let kept;
    let mind = if dropped.contains(&true) {
        kept = Program {
            statements: mind
                .statements
                .iter()
                .zip(&dropped)
                .filter(|(_, d)| !**d)
                .map(|(st, _)| st.clone())
                .collect(),
        };
        &kept
    } else {
        mind
    };
    let mut symbols = symbols.clone();
    let s = symbols.strings_mut();
    let id = |s: &mut aspire_base::Strings, n: &str| s.intern(n);
    let time_preds: Vec<(Pred, usize)> = [
        ("holds", 2, false),
        ("holds", 2, true),
        ("occurs", 2, false),
        ("occurs", 2, true),
        ("impossible", 2, false),
        ("defeated_default", 2, false),
        ("step", 1, false),
        // The history: a time step's rules may read it only at their own times (a
        // statement reading it at another time has two time variables, and the split
        // refuses it), so a time step beyond the last recorded one is grounded the same
        // before the history of later steps is added (`reasoner::Config::ground_ahead`).
        ("obs", 3, false),
        ("hpd", 3, false),
        ("attempt", 2, false),
    ]
    .iter()
    .map(|&(n, a, neg)| ((id(s, n), a, neg), a - 1))
    .collect();
    let current_step = id(s, "current_step");
    let declared: HashSet<Pred> = [
        ("occurs", 2),
        ("impossible", 2),
        ("unobserved", 2),
        ("activity_component", 3),
        ("activity_length", 2),
        ("activity_goal", 2),
    ]
    .iter()
    .map(|&(n, a)| (id(s, n), a, false))
    .collect();
    let step_param = id(s, STEP_PARAM);
    let now_param = id(s, NOW_PARAM);
    let step_name = id(s, "step");
    let now_name = id(s, "now");
    let past_param = id(s, PAST_PARAM);
    let past_name = id(s, "past");
    let impossible = id(s, "impossible");
    let occurs = id(s, "occurs");
    let never = id(s, super::never::NEVER);
    let time = Time { preds: time_preds };

    // The AIA statements guarded by current_step, then those using what they define.
    let n = mind.statements.len();
    let mut places: Vec<Option<Place>> = (0..n).map(|_| None).collect();
    let mut now_defined: HashSet<Pred> = HashSet::default();
    for (i, st) in mind.statements.iter().enumerate().skip(aia_start) {
        if let Some(v) = guard_var(st, current_step) {
            places[i] = Some(match past_pattern(st, v, current_step) {
                Some(p) => Place::Past(p),
                None => Place::Now(Some(v)),
            });
            visit::head_atoms(st, &mut |a| {
                now_defined.insert(pred(a));
            });
        }
    }
    loop {
        let mut grew = false;
        for (i, st) in mind.statements.iter().enumerate().skip(aia_start) {
            if places[i].is_some() {
                continue;
            }
            let mut uses = false;
            visit::body_atoms(st, &mut |a, _| {
                let p = pred(a);
                uses |= now_defined.contains(&p) && !declared.contains(&p);
            });
            if uses {
                places[i] = Some(Place::Now(None));
                visit::head_atoms(st, &mut |a| {
                    now_defined.insert(pred(a));
                });
                grew = true;
            }
        }
        if !grew {
            break;
        }
    }
    // Everything else by its time terms.
    let mut out = Program::default();
    let mut base = Vec::new();
    let mut step = Vec::new();
    let mut at: Vec<(i32, Statement)> = Vec::new();
    let mut now = Vec::new();
    let mut past = Vec::new();
    let mut declare = Vec::new();
    // Whether each statement goes (only) to the now part.
    let mut places_of: Vec<bool> = Vec::with_capacity(n);
    for (i, st) in mind.statements.iter().enumerate() {
        let text = || aspire_syntax::print::display(st, symbols.strings()).to_string();
        let place = match places[i].take() {
            Some(p) => p,
            None => {
                if matches!(
                    st.kind,
                    StatementKind::Program(_) | StatementKind::Include(_)
                ) {
                    return Err(Error::Unsplittable(format!(
                        "a part or include in the mind program: {}",
                        text()
                    )));
                }
                let mut bad = None;
                visit::body_atoms(st, &mut |a, _| {
                    let p = pred(a);
                    if now_defined.contains(&p) && !declared.contains(&p) {
                        bad = Some(p);
                    }
                });
                if bad.is_some() {
                    return Err(Error::Unsplittable(format!(
                        "uses an atom of the AIA rules: {}",
                        text()
                    )));
                }
                time.place(st)
                    .map_err(|e| Error::Unsplittable(format!("{e}: {}", text())))?
            }
        };
        places_of.push(matches!(place, Place::Now(_)));
        if matches!(place, Place::Step(_))
            && let Some(r) = super::never::never_rule(st, impossible, step_name, never, &time.preds)
        {
            base.push(r);
        }
        match place {
            Place::Base => base.push(st.clone()),
            Place::StepAt(c) => at.push((c, st.clone())),
            Place::Step(bind) => {
                let mut st = st.clone();
                if let Some((v, c)) = bind {
                    let head_static = static_head(&st, &time);
                    if head_static {
                        declare.push(declaration(&st, v, &time)?);
                    }
                    let sp = st.span;
                    add_binding(&mut st, v, minus(constant(step_param, sp), c, sp));
                }
                step.push(st);
            }
            Place::Now(bind) => {
                let mut st = st.clone();
                if let Some(v) = bind {
                    let sp = st.span;
                    add_binding(&mut st, v, constant(now_param, sp));
                    rename_cr(&mut st, v);
                }
                super::never::guard_candidates(&mut st, occurs, never);
                now.push(st);
            }
            Place::Past(p) => {
                let v = guard_var(st, current_step).expect("a past rule has a guard");
                if p.or_equal {
                    // The instance for `I = V`, the current step, is guarded.
                    let mut st = st.clone();
                    set_cmp_op(&mut st, p.cmp, CmpOp::Eq);
                    let sp = st.span;
                    add_binding(&mut st, v, constant(now_param, sp));
                    now.push(st);
                }
                let mut st = st.clone();
                if let Some(body) = visit::body_mut(&mut st) {
                    let (a, b) = (p.guard.max(p.cmp), p.guard.min(p.cmp));
                    body.remove(a);
                    body.remove(b);
                }
                let sp = st.span;
                add_binding(&mut st, p.var, constant(past_param, sp));
                past.push(st);
            }
        }
    }
    let decl = |name: StrId, params: Vec<StrId>, span: Span| Statement {
        span,
        kind: StatementKind::Program(ProgramDecl {
            span,
            name: Ident { span, name },
            params: params
                .into_iter()
                .map(|name| Ident { span, name })
                .collect(),
        }),
    };
    let span = mind.statements.first().map(|s| s.span).unwrap_or_default();
    rename_now_local(mind, &places_of, &mut now, &declared, now_param);
    out.statements.push(super::never::defined(never, span));
    out.statements.extend(base);
    out.statements.extend(declare);
    out.statements.push(decl(step_name, vec![step_param], span));
    out.statements.extend(step);
    out.statements.push(decl(now_name, vec![now_param], span));
    out.statements.extend(now);
    out.statements.push(decl(past_name, vec![past_param], span));
    out.statements.extend(past);
    // Constant-time statements go to the step part with the test `aspire_t = c`: they
    // are instantiated when step c is grounded (a false ground test costs nothing).
    at.sort_by_key(|(c, _)| *c);
    for (c, mut st) in at {
        let t = Term {
            span: st.span,
            kind: TermKind::Int(c),
        };
        let sp = st.span;
        add_test(&mut st, constant(step_param, sp), t);
        out.statements.push(decl(step_name, vec![step_param], span));
        out.statements.push(st);
    }
    Ok(Split {
        program: out,
        declarations: DECLARATIONS,
        symbols,
    })
}

/// Changes the operator of the comparison at body index `j`.
fn set_cmp_op(st: &mut Statement, j: usize, op: CmpOp) {
    if let Some(body) = visit::body_mut(st)
        && let Some(BodyLiteral::Literal(Literal {
            kind: LiteralKind::Comparison(c),
            ..
        })) = body.get_mut(j)
    {
        c.guards[0].op = op;
    }
}

/// `#external h : B'.` for a statement `h :- B.` of a step part with a static head,
/// `B'` the literals of `B` without time variable `v` (positive atoms and comparisons).
fn declaration(st: &Statement, v: StrId, time: &Time) -> Result<Statement, Error> {
    let StatementKind::Rule(r) = &st.kind else {
        return Err(Error::Unsplittable("a static head outside a rule".into()));
    };
    let Head::Literal(Literal {
        kind: LiteralKind::Atom(head),
        sign: Sign::Pos,
        ..
    }) = &r.head
    else {
        return Err(Error::Unsplittable(
            "a static head that is not one atom".into(),
        ));
    };
    let body: Vec<BodyLiteral> = r
        .body
        .iter()
        .filter(|b| match b {
            BodyLiteral::Literal(l) => match &l.kind {
                LiteralKind::Atom(a) => {
                    l.sign == Sign::Pos && time.term(a).is_none() && !visit::literal_mentions(l, v)
                }
                LiteralKind::Comparison(_) => !visit::literal_mentions(l, v),
                LiteralKind::Boolean(_) => false,
            },
            _ => false,
        })
        .cloned()
        .collect();
    Ok(Statement {
        span: st.span,
        kind: StatementKind::External(Box::new(External {
            span: st.span,
            atom: head.clone(),
            body,
            value: None,
        })),
    })
}

fn constant(name: StrId, span: Span) -> Term {
    Term {
        span,
        kind: TermKind::Function {
            name,
            args: Vec::new(),
        },
    }
}

/// `t - c` (or `t + |c|`, or `t` for `c = 0`).
fn minus(t: Term, c: i32, span: Span) -> Term {
    if c == 0 {
        return t;
    }
    let (op, c) = if c > 0 {
        (BinOp::Sub, c)
    } else {
        (BinOp::Add, -c)
    };
    Term {
        span,
        kind: TermKind::Binary(
            op,
            Box::new(t),
            Box::new(Term {
                span,
                kind: TermKind::Int(c),
            }),
        ),
    }
}

/// Adds the body literal `left = right` to `st`.
fn add_test(st: &mut Statement, left: Term, right: Term) {
    let span = st.span;
    if let Some(body) = visit::body_mut(st) {
        body.push(BodyLiteral::Literal(Literal {
            span,
            sign: Sign::Pos,
            kind: LiteralKind::Comparison(Comparison {
                span,
                left,
                guards: vec![Guard {
                    span,
                    op: CmpOp::Eq,
                    term: right,
                }],
            }),
        }));
    }
}

/// Adds the binding `V = value` to `st`.
fn add_binding(st: &mut Statement, v: StrId, value: Term) {
    let var = Term {
        span: st.span,
        kind: TermKind::Var(v),
    };
    add_test(st, var, value);
}

/// Gives the *now-local* predicates the current step as a last argument in the
/// statements of the now part: a predicate that only statements of the now part define
/// and read (not declared, not shown). Without it such an atom (`some_action_occurred`,
/// `has_component`, rules 61 and 65) would get rules at every step, after its rules of
/// the step before were pruned (and the engine's kept fact propagation had counted it
/// false); with it each step has atoms of its own, as the CR-rule names do
/// ([`rename_cr`]), and the atoms of a released step are false for good.
fn rename_now_local(
    mind: &Program,
    only_now: &[bool],
    now: &mut [Statement],
    declared: &HashSet<Pred>,
    now_param: StrId,
) {
    let mut defined: HashSet<Pred> = HashSet::default();
    let mut elsewhere: HashSet<Pred> = HashSet::default();
    for (st, &is_now) in mind.statements.iter().zip(only_now) {
        match &st.kind {
            StatementKind::Show(aspire_syntax::ast::Show::Signature(sig)) => {
                elsewhere.insert((sig.name, sig.arity as usize, sig.negated));
            }
            // A shown term may read any predicate.
            StatementKind::Show(aspire_syntax::ast::Show::Term { .. }) => return,
            _ => {}
        }
        let mut touch = |a: &Atom| {
            if !is_now {
                elsewhere.insert(pred(a));
            }
        };
        visit::head_atoms(st, &mut |a| {
            touch(a);
            if is_now {
                defined.insert(pred(a));
            }
        });
        visit::body_atoms(st, &mut |a, _| touch(a));
    }
    let local: HashSet<Pred> = defined
        .into_iter()
        .filter(|p| !elsewhere.contains(p) && !declared.contains(p))
        .collect();
    if local.is_empty() {
        return;
    }
    for st in now {
        visit::atoms_mut(st, &mut |a| {
            if local.contains(&pred(a)) {
                let sp = a.span;
                a.args.push(constant(now_param, sp));
            }
        });
    }
}

/// Gives a named CR-rule the step variable `v` as a last name argument.
fn rename_cr(st: &mut Statement, v: StrId) {
    if let StatementKind::CrRule(cr) = &mut st.kind
        && let Some(name) = &mut cr.name
    {
        let var = Term {
            span: name.span,
            kind: TermKind::Var(v),
        };
        match &mut name.kind {
            TermKind::Function { args, .. } => args.push(var),
            _ => {
                let old = name.clone();
                name.kind = TermKind::Tuple(vec![old, var]);
            }
        }
    }
}
