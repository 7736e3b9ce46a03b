//! Join planning: the order in which a rule body is instantiated.
//!
//! A body is a conjunction; instantiating it is a nested-loop join in which each step
//! either *generates* bindings (a positive literal scanned through an index, an interval
//! `X = 1..n`) or *tests* them (comparisons, negative literals, fully bound positive
//! literals, aggregates and conditional literals whose global variables are bound).
//! [`plan`] orders the steps greedily:
//!
//! 1. every test, and every deterministic assignment (`X = t` with `t` bound, including
//!    pattern matches such as `f(X, Y) = t` and assignment aggregates `N = #count{…}`),
//!    is scheduled as soon as its variables are bound, in body order;
//! 2. otherwise the generator with the *most bound argument positions* is taken, ties
//!    broken by the *smallest relation* (the size of the range the literal reads: the
//!    delta for the semi-naive delta literal). This is the order DESIGN.md §4 asks for;
//!    it is what avoids gringo's join-order cliffs (the bench README's jointrap and
//!    pythag families).
//!
//! A positive literal with bound positions reads through the [`Index`](crate::instantiate::index)
//! with that adornment, which the planner creates on demand. Each top-level positive
//! literal of the rule has a *slot*: the executor gives each slot the range of domain
//! positions it reads in the current semi-naive version (old, delta or all).
//!
//! Invariant: a step only reads variables bound by earlier steps (or by the caller's
//! initial binding); if some literal can never be scheduled, [`plan`] returns `None`,
//! which the safety check has already reported as unsafe variables.

use crate::instantiate::domain::{Domain, IndexId};
use crate::instantiate::index::Positions;
use crate::instantiate::pattern::{self, Pat, VarSet};
use crate::ir::{AggGuard, Aggregate, CondLit, Lit, PredId, Term, VarId, for_each_lit_var};
use aspire_base::IndexVec;
use aspire_syntax::ast::{CmpOp, Sign};

/// One step of a plan.
#[derive(Clone, Debug)]
pub enum Step {
    /// Iterate over the atoms of `pred` in the slot's range that match.
    Scan {
        /// The predicate.
        pred: PredId,
        /// The semi-naive slot (`None`: the whole domain).
        slot: Option<u16>,
        /// The index on the key positions (`None`: scan the range).
        index: Option<IndexId>,
        /// The bound arguments, in position order (the index key).
        key: Vec<Term>,
        /// The other arguments as patterns, with their positions.
        pats: Vec<(u32, Pat)>,
    },
    /// A positive literal whose arguments are all bound: look the atom up.
    Lookup {
        /// The predicate.
        pred: PredId,
        /// The semi-naive slot.
        slot: Option<u16>,
        /// The arguments.
        args: Vec<Term>,
    },
    /// `not p(t)` or `not not p(t)` with `t` bound.
    Neg {
        /// The predicate.
        pred: PredId,
        /// The arguments.
        args: Vec<Term>,
        /// `not not`.
        double: bool,
        /// The predicate is still being computed (its domain is incomplete).
        open: bool,
    },
    /// A comparison of bound terms.
    Test {
        /// The operator.
        op: CmpOp,
        /// Left side.
        lhs: Term,
        /// Right side.
        rhs: Term,
    },
    /// Match a pattern against the value of a bound term.
    Assign {
        /// The pattern.
        pat: Pat,
        /// The term.
        term: Term,
    },
    /// Match a pattern against each integer of `lo..hi` (a membership test if the
    /// pattern binds nothing).
    Range {
        /// The pattern.
        pat: Pat,
        /// Lower end.
        lo: Term,
        /// Upper end.
        hi: Term,
    },
    /// An aggregate evaluated in place (its elements are over complete predicates).
    Agg(Box<AggPlan>),
    /// A conditional literal evaluated in place.
    Cond(Box<CondPlan>),
    /// `#false`: no instance.
    Fail,
}

/// A planned body.
#[derive(Clone, Debug, Default)]
pub struct Plan {
    /// The steps in execution order.
    pub steps: Vec<Step>,
}

/// An aggregate evaluated in place: its elements are instantiated with the global
/// variables bound.
#[derive(Clone, Debug)]
pub struct AggPlan {
    /// The aggregate.
    pub agg: Aggregate,
    /// The global variables bound before the step, whose values identify an instance.
    pub key_vars: Vec<VarId>,
    /// For an assignment aggregate: the guard whose term is matched against each
    /// possible value.
    pub assign: Option<(usize, Pat)>,
    /// One plan per element (its condition), with the tuple terms.
    pub elems: Vec<(Plan, Vec<Term>)>,
    /// The element instances have distinct tuples (one element whose tuple holds all
    /// its local variables), so they need no deduplication.
    pub distinct: bool,
}

/// A conditional literal evaluated in place.
#[derive(Clone, Debug)]
pub struct CondPlan {
    /// The conditional literal.
    pub cond: CondLit,
    /// Its global variables.
    pub globals: Vec<VarId>,
    /// The plan of the condition.
    pub plan: Plan,
    /// The plans of the literal part's alternatives (all their instances form a
    /// disjunction).
    pub lit_plan: Vec<Plan>,
}

/// The plan of a conditional literal's literal part, with the condition's variables
/// `bound`.
pub fn literal_plan(c: &CondLit, bound: &VarSet, ctx: &mut PlanCtx<'_>) -> Option<Vec<Plan>> {
    let mut plans = Vec::with_capacity(c.alts.len());
    for (l, ext) in &c.alts {
        let mut lits = vec![l.clone()];
        lits.extend(ext.iter().cloned());
        let slots = vec![None; lits.len()];
        plans.push(plan(&lits, &slots, bound, ctx)?.0);
    }
    Some(plans)
}

/// What the planner needs to know about predicates.
pub struct PlanCtx<'a> {
    /// All domains (indexes are created here).
    pub domains: &'a mut IndexVec<PredId, Domain>,
    /// The number of atoms each slot reads (for the size heuristic).
    pub slot_sizes: &'a [u32],
    /// Whether each predicate is being computed in the current component (its domain
    /// is not complete yet).
    pub open: &'a [bool],
}

/// Plans `lits` with the variables `bound` already bound; `slots[i]` is the slot of
/// `lits[i]` (for positive atom literals of the rule's top level).
pub fn plan(
    lits: &[Lit],
    slots: &[Option<u16>],
    bound: &VarSet,
    ctx: &mut PlanCtx<'_>,
) -> Option<(Plan, VarSet)> {
    let mut bound = bound.clone();
    let mut done = vec![false; lits.len()];
    let mut steps = Vec::new();
    loop {
        let mut progress = true;
        while progress {
            progress = false;
            for i in 0..lits.len() {
                if done[i] {
                    continue;
                }
                if let Some(step) = deterministic(&lits[i], slots[i], &mut bound, ctx) {
                    steps.extend(step);
                    done[i] = true;
                    progress = true;
                }
            }
        }
        if done.iter().all(|&d| d) {
            return Some((Plan { steps }, bound));
        }
        let mut best: Option<(usize, (i64, u64))> = None;
        for i in 0..lits.len() {
            if done[i] {
                continue;
            }
            if let Some(score) = generator_score(&lits[i], slots[i], &bound, ctx)
                && best.is_none_or(|(_, s)| score < s)
            {
                best = Some((i, score));
            }
        }
        let (i, _) = best?;
        steps.push(generator(&lits[i], slots[i], &mut bound, ctx)?);
        done[i] = true;
    }
}

/// A test or deterministic assignment for `lit`, if its variables allow one now.
/// `Some(vec![])` means the literal needs no step (`#true`).
fn deterministic(
    lit: &Lit,
    slot: Option<u16>,
    bound: &mut VarSet,
    ctx: &mut PlanCtx<'_>,
) -> Option<Vec<Step>> {
    match lit {
        Lit::Bool(true) => Some(vec![]),
        Lit::Bool(false) => Some(vec![Step::Fail]),
        Lit::Atom { sign, atom, .. } => {
            if !atom.args.iter().all(|a| bound.covers(a)) {
                return None;
            }
            Some(vec![match sign {
                Sign::Pos => Step::Lookup {
                    pred: atom.pred,
                    slot,
                    args: atom.args.clone(),
                },
                Sign::Not | Sign::NotNot => Step::Neg {
                    pred: atom.pred,
                    args: atom.args.clone(),
                    double: *sign == Sign::NotNot,
                    open: ctx.open[atom.pred.raw() as usize],
                },
            }])
        }
        Lit::Cmp { op, lhs, rhs, .. } => {
            let (cl, cr) = (bound.covers(lhs), bound.covers(rhs));
            if cl && cr {
                return Some(vec![Step::Test {
                    op: *op,
                    lhs: lhs.clone(),
                    rhs: rhs.clone(),
                }]);
            }
            if *op != CmpOp::Eq {
                return None;
            }
            let (pat_side, term_side) = match (cl, cr) {
                (true, false) => (rhs, lhs),
                (false, true) => (lhs, rhs),
                _ => return None,
            };
            let pat = pattern::compile(pat_side, bound)?;
            Some(vec![Step::Assign {
                pat,
                term: term_side.clone(),
            }])
        }
        Lit::Range { lhs, lo, hi, .. } => {
            if bound.covers(lhs) && bound.covers(lo) && bound.covers(hi) {
                Some(vec![Step::Range {
                    pat: Pat::Eq(lhs.clone()),
                    lo: lo.clone(),
                    hi: hi.clone(),
                }])
            } else {
                None
            }
        }
        Lit::Agg(agg) => {
            let globals = agg.globals.clone();
            let assign = assignment(agg, &globals, bound)?;
            // The elements never mention the variables an assignment binds, so they are
            // planned with the variables bound now.
            let mut elems = Vec::new();
            for e in &agg.elems {
                let slots = vec![None; e.cond.len()];
                let (plan, _) = plan(&e.cond, &slots, bound, ctx)?;
                elems.push((plan, e.terms.clone()));
            }
            let key_vars: Vec<VarId> = globals
                .iter()
                .copied()
                .filter(|&g| bound.contains(g))
                .collect();
            let assign = match assign {
                Some(gi) => Some((gi, pattern::compile(&agg.guards[gi].term, bound)?)),
                None => None,
            };
            let distinct = match agg.elems.as_slice() {
                [e] => {
                    let mut ok = true;
                    let in_tuple = |v: VarId| e.terms.contains(&Term::Var(v));
                    let mut check = |v: VarId| {
                        if !agg.globals.contains(&v) && !in_tuple(v) {
                            ok = false;
                        }
                    };
                    e.terms.iter().for_each(|t| t.for_each_var(&mut check));
                    e.cond.iter().for_each(|l| for_each_lit_var(l, &mut check));
                    ok
                }
                _ => false,
            };
            Some(vec![Step::Agg(Box::new(AggPlan {
                agg: (**agg).clone(),
                key_vars,
                assign,
                elems,
                distinct,
            }))])
        }
        Lit::Cond(c) => {
            let globals = c.globals.clone();
            if !globals.iter().all(|&g| bound.contains(g)) {
                return None;
            }
            let slots = vec![None; c.cond.len()];
            let (plan, inner) = plan(&c.cond, &slots, bound, ctx)?;
            let lit_plan = literal_plan(c, &inner, ctx)?;
            Some(vec![Step::Cond(Box::new(CondPlan {
                cond: (**c).clone(),
                globals,
                plan,
                lit_plan,
            }))])
        }
    }
}

fn mentions(t: &Term, v: VarId) -> bool {
    let mut found = false;
    t.for_each_var(&mut |w| found |= w == v);
    found
}

/// Whether the aggregate can be evaluated now: `Some(None)` as a test, `Some(Some(g))`
/// as an assignment through guard `g`, `None` if some global is still unbound.
fn assignment(agg: &Aggregate, globals: &[VarId], bound: &VarSet) -> Option<Option<usize>> {
    let unbound: Vec<VarId> = globals
        .iter()
        .copied()
        .filter(|&g| !bound.contains(g))
        .collect();
    if unbound.is_empty() {
        return Some(None);
    }
    if agg.sign != Sign::Pos {
        return None;
    }
    // An assignment: an `=` guard whose term holds every unbound global and can be
    // matched, while every other guard and every element is free of them.
    for (gi, AggGuard { op, term }) in agg.guards.iter().enumerate() {
        if *op != CmpOp::Eq {
            continue;
        }
        if !unbound.iter().all(|&u| mentions(term, u)) {
            continue;
        }
        let others_ok = agg
            .guards
            .iter()
            .enumerate()
            .all(|(gj, g)| gj == gi || unbound.iter().all(|&u| !mentions(&g.term, u)));
        let elems_ok = agg.elems.iter().all(|e| {
            unbound.iter().all(|&u| {
                !e.terms.iter().any(|t| mentions(t, u))
                    && !e.cond.iter().any(|l| lit_mentions(l, u))
            })
        });
        let mut trial = bound.clone();
        if others_ok && elems_ok && pattern::compile(term, &mut trial).is_some() {
            return Some(Some(gi));
        }
    }
    None
}

fn lit_mentions(lit: &Lit, v: VarId) -> bool {
    let mut found = false;
    for_each_lit_var(lit, &mut |w| found |= w == v);
    found
}

/// The score of `lit` as the next generator (smaller is better), if it can generate.
fn generator_score(
    lit: &Lit,
    slot: Option<u16>,
    bound: &VarSet,
    ctx: &PlanCtx<'_>,
) -> Option<(i64, u64)> {
    match lit {
        Lit::Atom {
            sign: Sign::Pos,
            atom,
            ..
        } => {
            let mut trial = bound.clone();
            let mut keyed = 0i64;
            for a in &atom.args {
                if bound.covers(a) {
                    keyed += 1;
                } else {
                    pattern::compile(a, &mut trial)?;
                }
            }
            let size = match slot {
                Some(s) => ctx.slot_sizes[s as usize],
                None => ctx.domains[atom.pred].len(),
            };
            Some((-keyed, size as u64))
        }
        Lit::Range { lhs, lo, hi, .. } => {
            if !(bound.covers(lo) && bound.covers(hi)) {
                return None;
            }
            let mut trial = bound.clone();
            pattern::compile(lhs, &mut trial)?;
            let est = match (lo, hi) {
                (Term::Sym(l), Term::Sym(h)) => match (l.as_int(), h.as_int()) {
                    (Some(l), Some(h)) => (h as i64 - l as i64 + 1).max(0) as u64,
                    _ => 0,
                },
                _ => 100,
            };
            Some((0, est))
        }
        _ => None,
    }
}

/// The generator step for `lit` (which [`generator_score`] accepted).
fn generator(
    lit: &Lit,
    slot: Option<u16>,
    bound: &mut VarSet,
    ctx: &mut PlanCtx<'_>,
) -> Option<Step> {
    match lit {
        Lit::Atom { atom, .. } => {
            let before = bound.clone();
            let mut positions = Positions::new();
            let mut key = Vec::new();
            let mut pats = Vec::new();
            for (i, a) in atom.args.iter().enumerate() {
                if before.covers(a) {
                    positions.push(i as u8);
                    key.push(a.clone());
                } else {
                    pats.push((i as u32, pattern::compile(a, bound)?));
                }
            }
            let index = if positions.is_empty() {
                None
            } else {
                Some(ctx.domains[atom.pred].index_for(&positions))
            };
            Some(Step::Scan {
                pred: atom.pred,
                slot,
                index,
                key,
                pats,
            })
        }
        Lit::Range { lhs, lo, hi, .. } => Some(Step::Range {
            pat: pattern::compile(lhs, bound)?,
            lo: lo.clone(),
            hi: hi.clone(),
        }),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::instantiate::domain::Domain;
    use crate::testutil::lower;
    use aspire_program::Symbol;

    /// The order and key sizes the planner picks for the first rule of `text`, with
    /// `sizes[p]` atoms in predicate `p`'s domain.
    fn order(text: &str, sizes: &[(&str, u32)]) -> Vec<String> {
        let mut l = lower(text);
        let mut domains: IndexVec<PredId, Domain> =
            l.preds.sigs.iter().map(|&s| Domain::new(s)).collect();
        for (name, n) in sizes {
            let p = l
                .preds
                .sigs
                .iter_enumerated()
                .find(|(_, s)| l.symbols.str(s.name) == *name)
                .map(|(p, _)| p)
                .expect("the predicate exists");
            let arity = domains[p].arity();
            for i in 0..*n {
                let args: Vec<Symbol> = (0..arity)
                    .map(|k| Symbol::int((i * 7 + k as u32) as i32))
                    .collect();
                domains[p].insert(&args);
            }
        }
        let rule = l.rules.remove(0);
        let mut slots = Vec::new();
        let mut slot_sizes = Vec::new();
        for lit in &rule.body {
            match lit {
                Lit::Atom {
                    sign: Sign::Pos,
                    atom,
                    ..
                } => {
                    slots.push(Some(slot_sizes.len() as u16));
                    slot_sizes.push(domains[atom.pred].len());
                }
                _ => slots.push(None),
            }
        }
        let open = vec![false; domains.len()];
        let mut ctx = PlanCtx {
            domains: &mut domains,
            slot_sizes: &slot_sizes,
            open: &open,
        };
        let (plan, _) =
            super::plan(&rule.body, &slots, &VarSet::new(), &mut ctx).expect("plannable");
        plan.steps
            .iter()
            .map(|s| match s {
                Step::Scan { pred, key, .. } => {
                    format!(
                        "scan {} key {}",
                        l.symbols.str(l.preds.sigs[*pred].name),
                        key.len()
                    )
                }
                Step::Lookup { pred, .. } => {
                    format!("lookup {}", l.symbols.str(l.preds.sigs[*pred].name))
                }
                Step::Test { .. } => "test".to_string(),
                Step::Assign { .. } => "assign".to_string(),
                Step::Range { .. } => "range".to_string(),
                Step::Neg { .. } => "neg".to_string(),
                Step::Agg(_) => "agg".to_string(),
                Step::Cond(_) => "cond".to_string(),
                Step::Fail => "fail".to_string(),
            })
            .collect()
    }

    #[test]
    fn jointrap_joins_through_indexes() {
        // gringo's cliff: the small relation first, then look-ups on bound positions.
        let o = order(
            "sim(X,Z) :- path2(X,Z), attr(X,C,W1), attr(Z,C,W2), |W1-W2| <= 3.",
            &[("path2", 10), ("attr", 1000)],
        );
        assert_eq!(
            o,
            vec![
                "scan path2 key 0",
                "scan attr key 1",
                "scan attr key 2",
                "test"
            ]
        );
    }

    #[test]
    fn arithmetic_arguments_wait_for_their_variables() {
        // pythag: sq(C, AA+BB) is a look-up on its second argument.
        let o = order(
            "t(A,B,C) :- sq(A,AA), sq(B,BB), A < B, sq(C,AA+BB).",
            &[("sq", 100)],
        );
        assert_eq!(
            o,
            vec!["scan sq key 0", "scan sq key 0", "test", "scan sq key 1"]
        );
    }

    #[test]
    fn tests_and_assignments_come_as_soon_as_bound() {
        let o = order(
            "p(Y) :- q(X), not r(X), Y = X+1, X > 2, s(Y).",
            &[("q", 10), ("r", 5), ("s", 10)],
        );
        assert_eq!(o, vec!["scan q key 0", "neg", "assign", "test", "lookup s"]);
    }
}
