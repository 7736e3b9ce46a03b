//! Semi-naive instantiation of one component.
//!
//! The rules of a component are evaluated again and again until no domain of the
//! component grows (the least fixpoint; Kaminski & Schaub 2023, section 5, and
//! datafrog's `Iteration::changed`). Semi-naive evaluation avoids redoing work: every
//! rule remembers, per positive body literal ("slot"), how many atoms of that
//! literal's domain it has seen (`seen`). When some domains have grown to `now`, the
//! rule runs one *version* per grown slot `i`, in which
//!
//! - slot `i` reads the *delta* `seen[i]..now[i]`,
//! - the slots before `i` read the *old* atoms `0..seen[j]`,
//! - the slots after `i` read *all* atoms `0..now[j]`,
//!
//! so every combination of atoms that includes at least one new atom is joined exactly
//! once (ascent's `Delta`/`Total` versions, datafrog's `recent`/`stable`). Atoms a rule
//! derives while it runs are *pending* (buffered, see [`crate::head::plan`]) and become
//! visible after its flush; a rule's first evaluation simply sees every slot as delta.
//! Slots over lower components never grow again, so their rules run once.
//!
//! Invariant: after [`component`] returns, no rule of the component has an
//! instance that it has not produced.

use crate::aggregate::recursive::{self, Rec, RecKind, Tables};
use crate::emit::Emitter;
use crate::head::pending::Pending;
use crate::head::plan::{ElemPlan, HeadPlan};
use crate::instantiate::domain::Domain;
use crate::instantiate::exec::{Cache, Exec};
use crate::instantiate::pattern::VarSet;
use crate::instantiate::plan::{self, PlanCtx};
use crate::ir::preds::Preds;
use crate::ir::{self, Head, Lit, PredId};
use crate::stop::Watch;
use aspire_base::{Diagnostic, Diagnostics, HashSet, IndexVec, Span};
use aspire_program::{Symbol, SymbolTable};
use aspire_syntax::ast::Sign;

/// A unit of instantiation (see [`crate::analyze::order`]): the predicates that are open while
/// it runs and its rules (indices into the call's rules).
#[derive(Clone, Debug, Default)]
pub struct Component {
    /// The predicates whose domains are not complete while it runs: those with heads in
    /// this unit or a later unit of its negative component (`not a` over them reserves
    /// `a` and stays unless `a` is a fact).
    pub preds: Vec<PredId>,
    /// The predicates with heads in a later unit of its negative component: still
    /// incomplete when this unit reaches its fixpoint.
    pub later: Vec<PredId>,
    /// The rules, in input order.
    pub rules: Vec<usize>,
    /// Per rule (parallel to `rules`, or empty): the predicates of `preds` that it reads
    /// as complete, because none of its occurrences over them unifies with a head of
    /// this unit or a later one (gringo's stratified occurrences).
    pub closed: Vec<Vec<PredId>>,
}

/// Marks `preds` in `open` as `value`.
fn set_open(open: &mut [bool], preds: &[PredId], value: bool) {
    for p in preds {
        open[p.raw() as usize] = value;
    }
}

/// The grounder state a component evaluation works on.
pub struct Ctx<'a> {
    /// All domains.
    pub domains: &'a mut IndexVec<PredId, Domain>,
    /// The program being emitted.
    pub emitter: &'a mut Emitter,
    /// Aggregate and conditional-literal results.
    pub cache: &'a mut Cache,
    /// Symbols.
    pub symbols: &'a mut SymbolTable,
    /// Undefined operations met (deduplicated by span).
    pub undefined: HashSet<Span>,
    /// The same, in first-met order.
    pub undefined_order: Vec<Span>,
    /// Ground instances per input statement.
    pub instances: Vec<u64>,
    /// Errors found while grounding.
    pub diags: Diagnostics,
    /// Predicates (recursive constructs add pseudo-predicates).
    pub preds: &'a mut Preds,
    /// Semi-naive (true) or naive (false) evaluation.
    pub semi_naive: bool,
    /// The caller's deadline and interrupt flag.
    pub watch: &'a Watch,
}

struct RuleState {
    rule: usize,
    /// The predicate of each slot.
    slot_preds: Vec<PredId>,
    /// The slot of each body literal (positive atoms only).
    slot_of: Vec<Option<u16>>,
    seen: Vec<u32>,
    done: bool,
}

impl RuleState {
    fn new(index: usize, rule: &ir::Rule) -> RuleState {
        let mut slot_preds = Vec::new();
        let mut slot_of = Vec::with_capacity(rule.body.len());
        for l in &rule.body {
            match l {
                Lit::Atom {
                    sign: Sign::Pos,
                    atom,
                    ..
                } => {
                    slot_of.push(Some(slot_preds.len() as u16));
                    slot_preds.push(atom.pred);
                }
                _ => slot_of.push(None),
            }
        }
        RuleState {
            rule: index,
            seen: vec![0; slot_preds.len()],
            slot_preds,
            slot_of,
            done: false,
        }
    }
}

/// Instantiates the rules of `comp` to a fixpoint; `open` marks the predicates of the
/// component (their domains are not complete while it runs).
pub fn component(ctx: &mut Ctx<'_>, comp: &Component, rules: &[ir::Rule], open: &mut Vec<bool>) {
    // Aggregates, conditions and disjunctions over the component's own predicates are
    // split into accumulating rules (see `crate::aggregate::recursive`).
    let mut local: Vec<ir::Rule> = Vec::with_capacity(comp.rules.len());
    // The predicates each local rule reads as complete (those of its original rule).
    let mut local_closed: Vec<&[PredId]> = Vec::with_capacity(comp.rules.len());
    let mut recs: Vec<Rec> = Vec::new();
    for (k, &i) in comp.rules.iter().enumerate() {
        let rule = &rules[i];
        let closed: &[PredId] = comp.closed.get(k).map_or(&[], Vec::as_slice);
        set_open(open, closed, false);
        if !recursive::needs_split(rule, open) {
            local.push(rule.clone());
        } else {
            let snapshot = open.clone();
            let late_open: Vec<PredId> = comp
                .later
                .iter()
                .copied()
                .filter(|p| snapshot[p.raw() as usize])
                .collect();
            let first = recs.len();
            let mut tables = Tables {
                preds: ctx.preds,
                domains: ctx.domains,
                open,
                symbols: ctx.symbols,
            };
            if let Err(span) = recursive::split(rule, &snapshot, &mut tables, &mut recs, &mut local)
            {
                ctx.diags.push(Diagnostic::error(
                    span,
                    "unsupported: a recursive aggregate whose global variables are bound \
                     only by other aggregates",
                ));
            }
            for r in &mut recs[first..] {
                r.late_open.clone_from(&late_open);
            }
        }
        set_open(open, closed, true);
        local_closed.resize(local.len(), closed);
    }
    let mut states: Vec<RuleState> = local
        .iter()
        .enumerate()
        .map(|(i, r)| RuleState::new(i, r))
        .collect();
    let mut pending = Pending::default();
    loop {
        let mut grew = false;
        for st in &mut states {
            // A stop seen inside the last evaluation, or due now, ends the component.
            if ctx.watch.tick() {
                return;
            }
            let rule = &local[st.rule];
            let closed = local_closed[st.rule];
            set_open(open, closed, false);
            if st.slot_preds.is_empty() {
                if !st.done {
                    evaluate(ctx, rule, st, Vec::new(), open, &recs, &mut pending);
                    st.done = true;
                }
            } else {
                let now: Vec<u32> = st
                    .slot_preds
                    .iter()
                    .map(|&p| ctx.domains[p].len())
                    .collect();
                let n = now.len();
                if !ctx.semi_naive {
                    // Naive: re-join everything whenever some slot grew.
                    if now != st.seen {
                        let ranges = now.iter().map(|&k| (0, k)).collect();
                        evaluate(ctx, rule, st, ranges, open, &recs, &mut pending);
                        st.seen = now;
                    }
                    set_open(open, closed, true);
                    if !pending.is_empty() {
                        grew |= pending.flush(ctx.domains, ctx.emitter);
                        if !recs.is_empty() {
                            grew |= recursive::apply(
                                &mut pending,
                                &mut recs,
                                ctx.domains,
                                ctx.emitter,
                                ctx.symbols,
                            );
                        }
                    }
                    continue;
                }
                for i in 0..n {
                    if now[i] <= st.seen[i] {
                        continue;
                    }
                    let ranges: Vec<(u32, u32)> = (0..n)
                        .map(|j| match j.cmp(&i) {
                            std::cmp::Ordering::Less => (0, st.seen[j]),
                            std::cmp::Ordering::Equal => (st.seen[i], now[i]),
                            std::cmp::Ordering::Greater => (0, now[j]),
                        })
                        .collect();
                    if ranges.iter().any(|&(a, b)| a >= b) {
                        continue;
                    }
                    evaluate(ctx, rule, st, ranges, open, &recs, &mut pending);
                }
                st.seen = now;
            }
            set_open(open, closed, true);
            if !pending.is_empty() {
                grew |= pending.flush(ctx.domains, ctx.emitter);
                if !recs.is_empty() {
                    grew |= recursive::apply(
                        &mut pending,
                        &mut recs,
                        ctx.domains,
                        ctx.emitter,
                        ctx.symbols,
                    );
                }
            }
        }
        if !recs.is_empty() {
            grew |= recursive::complete(&mut recs, ctx.domains, ctx.emitter, ctx.symbols);
        }
        if !grew {
            break;
        }
    }
    if !recs.is_empty() {
        recursive::finish(
            &mut recs,
            ctx.domains,
            ctx.emitter,
            ctx.symbols,
            ctx.cache,
            &mut ctx.undefined,
            &mut ctx.undefined_order,
            ctx.watch,
        );
    }
}

/// Plans and runs one version of `rule` with the given slot ranges.
fn evaluate(
    ctx: &mut Ctx<'_>,
    rule: &ir::Rule,
    st: &RuleState,
    ranges: Vec<(u32, u32)>,
    open: &[bool],
    recs: &[Rec],
    pending: &mut Pending,
) {
    let sizes: Vec<u32> = ranges.iter().map(|&(a, b)| b - a).collect();
    let (plan, head) = {
        let mut pc = PlanCtx {
            domains: ctx.domains,
            slot_sizes: &sizes,
            open,
        };
        let Some((plan, bound)) = plan::plan(&rule.body, &st.slot_of, &VarSet::new(), &mut pc)
        else {
            // Unreachable after the safety check; nothing can be instantiated.
            return;
        };
        let Some(head) = compile_head(&rule.head, &bound, &mut pc, recs) else {
            return;
        };
        (plan, head)
    };
    // Bring the indexes the plans read up to date.
    let mut indexed = Vec::new();
    plan_index_preds(&plan, &mut indexed);
    head_index_preds(&head, &mut indexed);
    for p in indexed {
        ctx.domains[p].update_indexes();
    }
    let mut ex = Exec {
        domains: ctx.domains,
        symbols: ctx.symbols,
        em: ctx.emitter,
        cache: ctx.cache,
        ranges,
        binding: vec![Symbol::int(0); rule.vars.len()],
        body: Vec::new(),
        undefined: &mut ctx.undefined,
        undefined_order: &mut ctx.undefined_order,
        watch: ctx.watch,
    };
    let mut count = 0u64;
    // Instances that differ only in singleton variables are emitted once.
    let key_vars = crate::instantiate::dedupe::key_vars(rule);
    let mut seen = crate::instantiate::dedupe::Seen::default();
    ex.run(&plan.steps, 0, &mut |ex| {
        if let Some(vars) = &key_vars
            && !seen.insert(vars, &ex.binding, &ex.body)
        {
            return;
        }
        if head.instance(ex, pending) {
            count += 1;
        }
    });
    ctx.instances[rule.origin.raw() as usize] += count;
}

/// The predicates whose indexes `plan` (and its nested plans) reads.
fn plan_index_preds(plan: &plan::Plan, out: &mut Vec<PredId>) {
    for step in &plan.steps {
        match step {
            plan::Step::Scan {
                pred,
                index: Some(_),
                ..
            } if !out.contains(pred) => out.push(*pred),
            plan::Step::Agg(a) => a.elems.iter().for_each(|(p, _)| plan_index_preds(p, out)),
            plan::Step::Cond(c) => {
                plan_index_preds(&c.plan, out);
                c.lit_plan.iter().for_each(|p| plan_index_preds(p, out));
            }
            _ => {}
        }
    }
}

/// The predicates whose indexes the head's nested plans read.
fn head_index_preds(head: &HeadPlan, out: &mut Vec<PredId>) {
    match head {
        HeadPlan::Disjunction(elems) => {
            for e in elems {
                e.cond
                    .iter()
                    .chain(e.conj.iter())
                    .for_each(|p| plan_index_preds(p, out));
            }
        }
        HeadPlan::AccDisj { conj: Some(p), .. } => plan_index_preds(p, out),
        _ => {}
    }
}

/// The head of `rule` ready for its instances; conditional disjuncts get plans for
/// their conditions, with the body's variables bound.
fn compile_head(
    head: &Head,
    bound: &VarSet,
    pc: &mut PlanCtx<'_>,
    recs: &[Rec],
) -> Option<HeadPlan> {
    Some(match head {
        Head::Constraint => HeadPlan::Constraint,
        Head::Atom(a) => HeadPlan::Atom(a.clone()),
        Head::Choice(atoms) => HeadPlan::Choice(atoms.clone()),
        Head::Disjunction(es) => {
            let mut elems = Vec::with_capacity(es.len());
            for e in es {
                let (cond, inner) = if e.cond.is_empty() {
                    (None, bound.clone())
                } else {
                    let slots = vec![None; e.cond.len()];
                    let (plan, inner) = plan::plan(&e.cond, &slots, bound, pc)?;
                    (Some(plan), inner)
                };
                let conj = if e.conj.is_empty() {
                    None
                } else {
                    let slots = vec![None; e.conj.len()];
                    Some(plan::plan(&e.conj, &slots, &inner, pc)?.0)
                };
                elems.push(ElemPlan {
                    lits: e.lits.clone(),
                    cond,
                    conj,
                });
            }
            HeadPlan::Disjunction(elems)
        }
        Head::Minimize {
            weight,
            priority,
            terms,
            cr,
        } => HeadPlan::Minimize {
            weight: weight.clone(),
            priority: priority.clone(),
            terms: terms.clone(),
            cr: *cr,
        },
        Head::Show(t) => HeadPlan::Show(t.clone()),
        Head::External { atom, value } => HeadPlan::External {
            atom: atom.clone(),
            value: value.clone(),
        },
        Head::Project(a) => HeadPlan::Project(a.clone()),
        Head::Heuristic {
            atom,
            weight,
            priority,
            modifier,
        } => HeadPlan::Heuristic {
            atom: atom.clone(),
            weight: weight.clone(),
            priority: priority.clone(),
            modifier: modifier.clone(),
        },
        Head::Edge { u, v } => HeadPlan::Edge {
            u: u.clone(),
            v: v.clone(),
        },
        Head::Register {
            rec,
            key,
            with_body,
            ..
        } => HeadPlan::Register {
            rec: *rec,
            key: key.clone(),
            with_body: *with_body,
        },
        Head::Accumulate { rec, elem, key } => match &recs[*rec as usize].kind {
            RecKind::Agg { agg, .. } => HeadPlan::AccAgg {
                rec: *rec,
                key: key.clone(),
                tuple: agg.elems[*elem as usize].terms.clone(),
            },
            RecKind::Cond(_) => HeadPlan::AccCond {
                rec: *rec,
                key: key.clone(),
            },
            RecKind::Disj(elems) => {
                let e = &elems[*elem as usize];
                let conj = if e.conj.is_empty() {
                    None
                } else {
                    let slots = vec![None; e.conj.len()];
                    Some(plan::plan(&e.conj, &slots, bound, pc)?.0)
                };
                HeadPlan::AccDisj {
                    rec: *rec,
                    key: key.clone(),
                    lits: e.lits.clone(),
                    conj,
                }
            }
        },
    })
}
