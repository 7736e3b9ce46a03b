//! Aggregates, conditional literals and conditional disjunctions inside recursive
//! components.
//!
//! Outside recursion an aggregate is decided in place, because its elements are over
//! complete domains. When an element mentions a predicate of the rule's own component
//! (`p(X) :- q(X), #count { Y : p(Y) } >= 2.`), the elements are only complete at the
//! component's fixpoint. Following gringo's accumulate/complete statements (Kaminski &
//! Schaub 2023, section 6), such a *construct* gets two pseudo-predicates of the
//! component, a domain of instances and a domain of values, and the rule is split:
//!
//! ```text
//! H :- S, A.         (A an aggregate with global variables G over the component)
//!     ⇒  #dom_A(G) :- S.                       register the instance G (a fact)
//!        «accumulate element e of A» :- #dom_A(G), cond_e.     one rule per element
//!        H :- S, #val_A(G).                    (#val_A(G, V) for V = #f{…})
//! ```
//!
//! After every pass over the component the *complete* step turns new instances into
//! value atoms: `#val_A(G)` at once (an over-approximation: the aggregate may hold), and
//! for an assignment one `#val_A(G, v)` per value the elements collected so far allow.
//! Value atoms are never facts while the fixpoint runs. When it is reached, each value
//! atom gets its definition from the final elements (the encodings of
//! [`crate::aggregate::collect`]); one that cannot hold gets none and is false. A conditional
//! literal is handled the same way (its value atom is the conjunction over its
//! elements), and so is a disjunction whose conditions are recursive: its elements are
//! collected per instance (deriving their atoms as they are found) and the ground
//! disjunction is emitted at the fixpoint.
//!
//! Invariant: every instance registered in `#dom_A` has an entry in its construct's
//! table before any element of it is accumulated.

use crate::aggregate::collect::Collector;
use crate::emit::{Emitter, Tri};
use crate::head::pending::Pending;
use crate::instantiate::domain::Domain;
use crate::instantiate::eval;
use crate::instantiate::exec::{Cache, Exec};
use crate::instantiate::pattern::VarSet;
use crate::instantiate::plan::PlanCtx;
use crate::ir::PredId;
use crate::stop::Watch;
use aspire_base::{HashSet, IndexVec, Span};
use aspire_program::{AtomLit, HeadKind, Symbol, SymbolTable};
use aspire_syntax::ast::{CmpOp, Sign};
use smallvec::SmallVec;

pub(crate) mod acc;
mod rec;
mod split;
use acc::{Acc, Key};
use rec::Inst;
pub use rec::{Rec, RecKind};
pub use split::{Tables, needs_split, split};

/// Adds the buffered element instances to their constructs; returns whether a domain
/// grew (disjunct atoms are derived as they are found).
pub fn apply(
    pending: &mut Pending,
    recs: &mut [Rec],
    domains: &mut IndexVec<PredId, Domain>,
    em: &mut Emitter,
    symbols: &SymbolTable,
) -> bool {
    let mut grew = false;
    for acc in pending.take_acc() {
        match acc {
            Acc::Register { rec, key, body } => {
                let r = &mut recs[rec as usize];
                let d = &mut domains[r.dom];
                let (pos, new) = d.insert(&key);
                d.set_fact(pos);
                grew |= new;
                if !r.index.contains_key(&key) {
                    r.index.insert(key.clone(), r.insts.len() as u32);
                    let coll = match &r.kind {
                        RecKind::Agg { agg, .. } => Some(Collector::new(agg.fun)),
                        _ => None,
                    };
                    r.insts.push(Inst {
                        key,
                        body,
                        coll,
                        changed: true,
                        ..Inst::default()
                    });
                }
            }
            Acc::Agg {
                rec,
                key,
                tuple,
                cond,
            } => {
                let inst = recs[rec as usize].inst(&key);
                inst.coll
                    .as_mut()
                    .expect("aggregate instances have a collector")
                    .add(&tuple, &cond, symbols);
                inst.changed = true;
            }
            Acc::Cond {
                rec,
                key,
                cond,
                binding,
            } => {
                recs[rec as usize]
                    .inst(&key)
                    .cond_elems
                    .push((cond, binding));
            }
            Acc::Disj {
                rec,
                key,
                cond,
                lits,
            } => {
                for (sign, p, args) in &lits {
                    if *sign == Sign::Pos {
                        let d = &mut domains[*p];
                        let (pos, new) = d.insert(args);
                        grew |= new;
                        em.atom_of(&domains[*p], pos);
                    }
                }
                recs[rec as usize].inst(&key).disj_elems.push((cond, lits));
            }
        }
    }
    grew
}

/// The complete step after a pass: value atoms for new instances and new values;
/// returns whether a domain grew.
pub fn complete(
    recs: &mut [Rec],
    domains: &mut IndexVec<PredId, Domain>,
    em: &mut Emitter,
    symbols: &mut SymbolTable,
) -> bool {
    let mut grew = false;
    for r in recs.iter_mut() {
        let Some(val) = r.val else {
            continue;
        };
        let assign = matches!(
            r.kind,
            RecKind::Agg {
                assign: Some(_),
                ..
            }
        );
        for inst in &mut r.insts {
            if !assign {
                if inst.valued {
                    continue;
                }
                // An aggregate becomes possible once its elements so far allow the
                // guards (as gringo: `1 <= #sum{…}` over no elements is not derived);
                // a conditional literal is possible at once.
                let possible = match &r.kind {
                    RecKind::Agg { agg, .. } => {
                        if !inst.changed {
                            continue;
                        }
                        inst.changed = false;
                        let mut binding = vec![Symbol::int(0); r.nvars];
                        for (v, s) in r.key_vars.iter().zip(&inst.key) {
                            binding[v.raw() as usize] = *s;
                        }
                        let mut guards = Vec::new();
                        for g in &agg.guards {
                            if let Ok(b) = eval::eval(&g.term, &binding, symbols) {
                                guards.push((g.op, b));
                            }
                        }
                        // A negated aggregate is referenced through `not`; its atom is
                        // derived as soon as the aggregate may hold.
                        inst.coll
                            .as_ref()
                            .expect("aggregate instances have a collector")
                            .possible(&guards, symbols)
                    }
                    _ => true,
                };
                if possible {
                    inst.valued = true;
                    grew |= insert_val(domains, em, val, &inst.key, None);
                }
                continue;
            }
            if !inst.changed {
                continue;
            }
            inst.changed = false;
            let cands = inst
                .coll
                .as_ref()
                .expect("aggregate instances have a collector")
                .candidates(symbols);
            for v in cands {
                if !inst.values.contains(&v) {
                    inst.values.push(v);
                    grew |= insert_val(domains, em, val, &inst.key, Some(v));
                }
            }
        }
    }
    grew
}

fn insert_val(
    domains: &mut IndexVec<PredId, Domain>,
    em: &mut Emitter,
    val: PredId,
    key: &Key,
    value: Option<Symbol>,
) -> bool {
    let mut args: SmallVec<[Symbol; 8]> = SmallVec::from_slice(key);
    args.extend(value);
    let d = &mut domains[val];
    let (pos, new) = d.insert(&args);
    em.atom_of(&domains[val], pos);
    new
}

/// One element `l : c` of a recursive conditional literal (Ferraris semantics, as
/// gringo): an atom `e` with `e :- l.  e :- not C.  e ; C :- not not l.` where `C` is
/// the condition as one atom (which, when chosen, derives the condition's atoms); the
/// disjunctive rule lets `e` hold when `l` does even though `C` depends on the
/// component.
fn element(em: &mut Emitter, cond: &[AtomLit], lit: Tri) -> Tri {
    if cond.is_empty() {
        return lit;
    }
    match lit {
        Tri::True => Tri::True,
        lit => {
            // C :- c1, …, cn.  ci :- C. (positive ci)  :- C, x. (ci = not x)
            let c_atom = match cond {
                [c] if c.is_positive() => c.atom(),
                _ => {
                    let x = em.fresh();
                    em.rule(HeadKind::Disjunctive, vec![x], cond.to_vec());
                    for &c in cond {
                        if c.is_positive() {
                            em.rule(HeadKind::Disjunctive, vec![c.atom()], vec![x.pos()]);
                        } else {
                            em.rule(HeadKind::Disjunctive, Vec::new(), vec![x.pos(), c.negate()]);
                        }
                    }
                    x
                }
            };
            let e = em.fresh();
            em.rule(HeadKind::Disjunctive, vec![e], vec![c_atom.neg()]);
            if let Tri::Lits(ls) = lit {
                let l = em.conj(&ls);
                em.rule(HeadKind::Disjunctive, vec![e], vec![l]);
                let nn = if l.is_positive() {
                    em.not_not(l.atom())
                } else {
                    l
                };
                em.rule(HeadKind::Disjunctive, vec![e, c_atom], vec![nn]);
            }
            Tri::lit(e.pos())
        }
    }
}

/// At the fixpoint: the definitions of all value atoms and the collected disjunctions.
#[allow(clippy::too_many_arguments)]
pub fn finish(
    recs: &mut [Rec],
    domains: &mut IndexVec<PredId, Domain>,
    em: &mut Emitter,
    symbols: &mut SymbolTable,
    cache: &mut Cache,
    undefined: &mut HashSet<Span>,
    undefined_order: &mut Vec<Span>,
    watch: &Watch,
) {
    for r in recs.iter_mut() {
        let Rec {
            kind,
            key_vars,
            late_open,
            nvars,
            val,
            insts,
            ..
        } = r;
        for inst in insts.iter_mut() {
            let mut binding = vec![Symbol::int(0); *nvars];
            for (v, s) in key_vars.iter().zip(&inst.key) {
                binding[v.raw() as usize] = *s;
            }
            match kind {
                RecKind::Agg { agg, assign } => {
                    let val = val.expect("aggregates have value atoms");
                    let coll = inst
                        .coll
                        .as_mut()
                        .expect("aggregate instances have a collector");
                    let mut guards = Vec::new();
                    let mut ok = true;
                    for (gi, g) in agg.guards.iter().enumerate() {
                        if Some(gi) == *assign {
                            continue;
                        }
                        match eval::eval(&g.term, &binding, symbols) {
                            Ok(b) => guards.push((g.op, b)),
                            Err(span) => {
                                if undefined.insert(span) {
                                    undefined_order.push(span);
                                }
                                ok = false;
                            }
                        }
                    }
                    if !ok {
                        continue;
                    }
                    if assign.is_some() {
                        for &v in &inst.values {
                            if !guards
                                .iter()
                                .all(|&(op, b)| eval::compare(op, v, b, symbols))
                            {
                                continue;
                            }
                            let Some(x) = val_atom(domains, val, &inst.key, Some(v)) else {
                                continue;
                            };
                            let t = coll.holds_recursive(&[(CmpOp::Eq, v)], x, em, symbols);
                            define(domains, em, val, &inst.key, Some(v), t);
                        }
                    } else {
                        let Some(x) = val_atom(domains, val, &inst.key, None) else {
                            continue;
                        };
                        let t = coll.holds_recursive(&guards, x, em, symbols);
                        define(domains, em, val, &inst.key, None, t);
                    }
                }
                RecKind::Cond(c) => {
                    let val = val.expect("conditional literals have value atoms");
                    // The literal part is planned now, over complete domains.
                    let mut start = VarSet::new();
                    for &v in key_vars.iter() {
                        start.insert(v);
                    }
                    let inner = crate::analyze::safety::bound_from(&c.cond, &start);
                    // The unit's own predicates are complete now; those of later units
                    // are not (`not p` over them stays a literal).
                    let mut open = vec![false; domains.len()];
                    for p in late_open.iter() {
                        open[p.raw() as usize] = true;
                    }
                    let mut pc = PlanCtx {
                        domains,
                        slot_sizes: &[],
                        open: &open,
                    };
                    let Some(lit_plan) = crate::instantiate::plan::literal_plan(c, &inner, &mut pc)
                    else {
                        continue;
                    };
                    for d in domains.iter_mut() {
                        d.update_indexes();
                    }
                    let mut acc = Tri::True;
                    for (cond, binding) in &inst.cond_elems {
                        let mut ex = Exec {
                            domains,
                            symbols,
                            em,
                            cache,
                            ranges: Vec::new(),
                            binding: binding.clone(),
                            body: Vec::new(),
                            undefined: &mut *undefined,
                            undefined_order: &mut *undefined_order,
                            watch,
                        };
                        let lit = ex.literal_part(&lit_plan);
                        let elem = element(em, cond, lit);
                        acc = crate::emit::and(acc, elem);
                        if acc == Tri::False {
                            break;
                        }
                    }
                    define(domains, em, val, &inst.key, None, acc);
                }
                RecKind::Disj(_) => {
                    let mut pending = Pending::default();
                    pending.push_disjunction(&inst.body, &inst.disj_elems);
                    pending.flush(domains, em);
                }
            }
        }
    }
}

/// The (numbered) value atom `val(key[, value])`.
fn val_atom(
    domains: &IndexVec<PredId, Domain>,
    val: PredId,
    key: &Key,
    value: Option<Symbol>,
) -> Option<aspire_program::Atom> {
    let mut args: SmallVec<[Symbol; 8]> = SmallVec::from_slice(key);
    args.extend(value);
    let d = &domains[val];
    d.find(&args).and_then(|pos| d.number(pos))
}

/// Defines the value atom `val(key[, value])` by `t`.
fn define(
    domains: &IndexVec<PredId, Domain>,
    em: &mut Emitter,
    val: PredId,
    key: &Key,
    value: Option<Symbol>,
    t: Tri,
) {
    let mut args: SmallVec<[Symbol; 8]> = SmallVec::from_slice(key);
    args.extend(value);
    let d = &domains[val];
    let Some(pos) = d.find(&args) else {
        return;
    };
    let a = em.atom_of(d, pos);
    match t {
        Tri::False => {}
        Tri::True => em.program.add_fact(a),
        Tri::Lits(ls) => em.rule(HeadKind::Disjunctive, vec![a], ls.to_vec()),
    }
}
