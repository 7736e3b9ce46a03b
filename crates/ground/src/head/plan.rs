//! Rule heads: what an instance derives.
//!
//! For each instance of a rule body the executor calls [`HeadPlan::instance`], which
//! evaluates the head under the binding. Directive heads go straight to the emitter
//! (`#show`, `#minimize`, `#project`, `#heuristic`, `#edge`, integrity constraints);
//! heads that derive atoms go to the [`Pending`] buffer (see [`crate::head::pending`]), which
//! is flushed into the domains after the plan has run. An undefined term in a head drops
//! the instance (clingo's `operation undefined`); in a pool of a disjunct only that
//! alternative is dropped.

use crate::aggregate::recursive::acc::Acc;
use crate::head::pending::{Kind, PHead, PRule, Pending};
use crate::instantiate::exec::Exec;
use crate::instantiate::plan::Plan;
use crate::ir::{AtomPat, PredId, Term};
use aspire_program::{
    Atom, AtomLit, ExternalValue, HeadKind, HeuristicModifier, Symbol, SymbolRef, Weight,
};
use aspire_syntax::ast::Sign;

/// A head, ready to be evaluated for each instance.
#[derive(Clone, Debug)]
pub enum HeadPlan {
    /// An integrity constraint.
    Constraint,
    /// A single atom.
    Atom(AtomPat),
    /// A disjunction.
    Disjunction(Vec<ElemPlan>),
    /// An unbounded choice.
    Choice(Vec<AtomPat>),
    /// A `#minimize` element.
    Minimize {
        /// Weight.
        weight: Term,
        /// Priority.
        priority: Term,
        /// Tuple.
        terms: Vec<Term>,
        /// From a CR-rule.
        cr: bool,
    },
    /// `#show t`.
    Show(Term),
    /// `#external a. [v]`
    External {
        /// The atom.
        atom: AtomPat,
        /// The value.
        value: Term,
    },
    /// `#project a`.
    Project(AtomPat),
    /// `#heuristic a. [w@p, m]`
    Heuristic {
        /// The atom.
        atom: AtomPat,
        /// Bias.
        weight: Term,
        /// Priority.
        priority: Term,
        /// Modifier.
        modifier: Term,
    },
    /// `#edge (u,v)`.
    Edge {
        /// Source.
        u: Term,
        /// Target.
        v: Term,
    },
    /// Registers an instance of a recursive construct (see `crate::aggregate::recursive`).
    Register {
        /// The construct.
        rec: u32,
        /// The key terms.
        key: Vec<Term>,
        /// Keep the ground body.
        with_body: bool,
    },
    /// An aggregate element of a recursive construct.
    AccAgg {
        /// The construct.
        rec: u32,
        /// The key terms.
        key: Vec<Term>,
        /// The tuple.
        tuple: Vec<Term>,
    },
    /// A conditional-literal element of a recursive construct.
    AccCond {
        /// The construct.
        rec: u32,
        /// The key terms.
        key: Vec<Term>,
    },
    /// A disjunct of a recursive disjunction.
    AccDisj {
        /// The construct.
        rec: u32,
        /// The key terms.
        key: Vec<Term>,
        /// The disjunct's literals.
        lits: Vec<(Sign, AtomPat)>,
        /// Its conjunctive intervals.
        conj: Option<Plan>,
    },
}

/// A disjunct ready to be instantiated.
#[derive(Clone, Debug)]
pub struct ElemPlan {
    /// Its literals (a conjunction).
    pub lits: Vec<(Sign, AtomPat)>,
    /// The plan of its condition (one disjunct per instance).
    pub cond: Option<Plan>,
    /// The plan of its conjunctive intervals (one literal per instance).
    pub conj: Option<Plan>,
}

impl HeadPlan {
    /// Handles one instance: the binding and ground body are in `ex`. Returns `false`
    /// if the instance was dropped (an undefined head term).
    pub fn instance(&self, ex: &mut Exec<'_>, pending: &mut Pending) -> bool {
        match self {
            HeadPlan::Constraint => {
                ex.em
                    .rule(HeadKind::Disjunctive, Vec::new(), ex.body.clone());
                true
            }
            HeadPlan::Atom(a) => {
                let mut args = std::mem::take(&mut pending.scratch);
                args.clear();
                for t in &a.args {
                    match t {
                        Term::Sym(s) => args.push(*s),
                        Term::Var(v) => args.push(ex.binding[v.raw() as usize]),
                        _ => match crate::instantiate::eval::eval(t, &ex.binding, ex.symbols) {
                            Ok(s) => args.push(s),
                            Err(span) => {
                                ex.report_undefined(span);
                                pending.scratch = args;
                                return false;
                            }
                        },
                    }
                }
                // A head that is already a fact makes the instance redundant; a fact
                // derived again in the same evaluation is buffered once.
                let d = &ex.domains[a.pred];
                let known_fact = d.find(&args).is_some_and(|p| d.is_fact(p));
                let repeated = ex.body.is_empty() && pending.has_fact(a.pred, &args);
                if !known_fact && !repeated {
                    let body = pending.push_lits(&ex.body);
                    let h0 = pending.heads.len() as u32;
                    pending.push_head(a.pred, &args, (0, 0));
                    if ex.body.is_empty() {
                        pending.record_fact(h0);
                    }
                    pending.rules.push(PRule {
                        kind: Kind::Disjunctive,
                        heads: (h0, h0 + 1),
                        body,
                    });
                }
                pending.scratch = args;
                true
            }
            HeadPlan::Choice(atoms) => {
                let mut evaluated = Vec::with_capacity(atoms.len());
                for a in atoms {
                    let Some(args) = eval_args(ex, &a.args) else {
                        return false;
                    };
                    evaluated.push((a.pred, args));
                }
                let body = pending.push_lits(&ex.body);
                let h0 = pending.heads.len() as u32;
                for (p, args) in &evaluated {
                    pending.push_head(*p, args, (0, 0));
                }
                pending.rules.push(PRule {
                    kind: Kind::Choice,
                    heads: (h0, pending.heads.len() as u32),
                    body,
                });
                true
            }
            HeadPlan::Disjunction(elems) => {
                // (group, sign, pred, args, condition) of every disjunct literal.
                type Collected = Vec<(u32, Sign, PredId, Vec<Symbol>, Vec<AtomLit>)>;
                let mut collected: Collected = Vec::new();
                let mut auxes: Vec<(u32, Atom)> = Vec::new();
                let mut group = 0u32;
                for e in elems {
                    if let (None, None, [(Sign::Pos, a)]) = (&e.cond, &e.conj, e.lits.as_slice()) {
                        let Some(args) = eval_args(ex, &a.args) else {
                            return false;
                        };
                        collected.push((group, Sign::Pos, a.pred, args, Vec::new()));
                        group += 1;
                        continue;
                    }
                    let mark = ex.body.len();
                    if e.lits.is_empty() {
                        // `#true : c`: the rule is satisfied where `c` is a fact, and
                        // has a disjunct `e` with `e :- c.  :- e, not c.` elsewhere (the
                        // disjunct stands for `c`; without the constraint the
                        // disjunction could choose `e` where `c` is false).
                        let mut satisfied = false;
                        let mut run_one = |ex: &mut Exec<'_>| {
                            let cond = ex.body[mark..].to_vec();
                            if cond.is_empty() {
                                satisfied = true;
                            } else if !satisfied {
                                let a = ex.em.fresh();
                                let c = ex.em.conj(&cond);
                                ex.em.rule(HeadKind::Disjunctive, vec![a], cond);
                                ex.em.rule(
                                    HeadKind::Disjunctive,
                                    Vec::new(),
                                    vec![a.pos(), c.negate()],
                                );
                                auxes.push((group, a));
                                group += 1;
                            }
                        };
                        match &e.cond {
                            None => run_one(ex),
                            Some(plan) => ex.run(&plan.steps, 0, &mut run_one),
                        }
                        if satisfied {
                            return true;
                        }
                        continue;
                    }
                    let mut dropped = false;
                    let mut one =
                        |ex: &mut Exec<'_>, collected: &mut Collected, group: &mut u32| {
                            let cond = ex.body[mark..].to_vec();
                            let mut conj: Vec<(Sign, PredId, Vec<Symbol>)> = Vec::new();
                            let mut undefined = false;
                            let mut each = |ex: &mut Exec<'_>| {
                                for (sign, a) in &e.lits {
                                    match eval_args(ex, &a.args) {
                                        Some(args) => conj.push((*sign, a.pred, args)),
                                        None => undefined = true,
                                    }
                                }
                            };
                            match &e.conj {
                                None => each(ex),
                                Some(plan) => ex.run(&plan.steps, 0, &mut each),
                            }
                            // Undefined alternatives of a pool are dropped; a disjunct
                            // instance with none left drops the whole rule instance.
                            if conj.is_empty() && undefined {
                                dropped = true;
                            }
                            for (sign, p, args) in conj {
                                collected.push((*group, sign, p, args, cond.clone()));
                            }
                            *group += 1;
                        };
                    match &e.cond {
                        None => one(ex, &mut collected, &mut group),
                        Some(plan) => ex.run(&plan.steps, 0, &mut |ex| {
                            one(ex, &mut collected, &mut group)
                        }),
                    }
                    // An undefined term in the head drops the whole instance.
                    if dropped {
                        return false;
                    }
                }
                if collected.is_empty() && auxes.is_empty() {
                    ex.em
                        .rule(HeadKind::Disjunctive, Vec::new(), ex.body.clone());
                    return true;
                }
                let body = pending.push_lits(&ex.body);
                let h0 = pending.heads.len() as u32;
                for &(g, a) in &auxes {
                    pending.heads.push(PHead {
                        pred: PredId::from_raw(0),
                        args: 0,
                        cond: (0, 0),
                        sign: Sign::Pos,
                        group: g,
                        aux: Some(a),
                        n: 0,
                    });
                }
                let mut last: Option<(u32, (u32, u32))> = None;
                for (g, sign, p, args, cond) in &collected {
                    let c = match last {
                        Some((lg, c)) if lg == *g => c,
                        _ => pending.push_lits(cond),
                    };
                    last = Some((*g, c));
                    pending.push_signed(*sign, *g, *p, args, c);
                }
                pending.rules.push(PRule {
                    kind: Kind::Disjunctive,
                    heads: (h0, pending.heads.len() as u32),
                    body,
                });
                true
            }
            HeadPlan::External { atom, value } => {
                let Some(args) = eval_args(ex, &atom.args) else {
                    return false;
                };
                let Some(v) = ex_eval(ex, value) else {
                    return false;
                };
                let value = match ex.symbols.get(v) {
                    SymbolRef::Fun {
                        name,
                        args: [],
                        negative: false,
                    } => match ex.symbols.str(name) {
                        "true" => ExternalValue::True,
                        "free" => ExternalValue::Free,
                        "release" => ExternalValue::Release,
                        _ => ExternalValue::False,
                    },
                    _ => ExternalValue::False,
                };
                let h0 = pending.heads.len() as u32;
                pending.push_head(atom.pred, &args, (0, 0));
                let body = pending.push_lits(&[]);
                pending.rules.push(PRule {
                    kind: Kind::External(value),
                    heads: (h0, h0 + 1),
                    body,
                });
                true
            }
            HeadPlan::Minimize {
                weight,
                priority,
                terms,
                cr,
            } => {
                let (Some(w), Some(p)) = (ex_eval(ex, weight), ex_eval(ex, priority)) else {
                    return false;
                };
                let Some(ts) = eval_args(ex, terms) else {
                    return false;
                };
                let (Some(wi), Some(pi)) = (w.as_int(), p.as_int()) else {
                    return false;
                };
                let body = ex.body.clone();
                ex.em
                    .minimize_instance((w, p, ts, *cr), Weight::from(wi), pi, &body);
                true
            }
            HeadPlan::Show(t) => {
                let Some(s) = ex_eval(ex, t) else {
                    return false;
                };
                let body = ex.body.clone();
                ex.em.show_instance(s, &body);
                true
            }
            HeadPlan::Project(atom) => {
                let Some(args) = eval_args(ex, &atom.args) else {
                    return false;
                };
                let d = &ex.domains[atom.pred];
                if let Some(pos) = d.find(&args) {
                    let a = ex.em.atom_of(d, pos);
                    ex.em.program.add_projection([a]);
                } else {
                    ex.em.program.projections.get_or_insert_with(Vec::new);
                }
                true
            }
            HeadPlan::Heuristic {
                atom,
                weight,
                priority,
                modifier,
            } => {
                let Some(args) = eval_args(ex, &atom.args) else {
                    return false;
                };
                let (Some(w), Some(p), Some(m)) = (
                    ex_eval(ex, weight),
                    ex_eval(ex, priority),
                    ex_eval(ex, modifier),
                ) else {
                    return false;
                };
                let (Some(w), Some(p)) = (w.as_int(), p.as_int()) else {
                    return false;
                };
                // gringo ignores a directive with a negative priority (its info
                // "heuristic directive ignored"); aspif priorities are unsigned.
                let Ok(p) = u32::try_from(p) else {
                    return true;
                };
                let modifier = match ex.symbols.get(m) {
                    SymbolRef::Fun { name, args: [], .. } => match ex.symbols.str(name) {
                        "level" => HeuristicModifier::Level,
                        "sign" => HeuristicModifier::Sign,
                        "factor" => HeuristicModifier::Factor,
                        "init" => HeuristicModifier::Init,
                        "true" => HeuristicModifier::True,
                        "false" => HeuristicModifier::False,
                        _ => return false,
                    },
                    _ => return false,
                };
                let d = &ex.domains[atom.pred];
                let Some(pos) = d.find(&args) else {
                    return true;
                };
                let a = ex.em.atom_of(d, pos);
                // The atom itself was joined only to bind its variables.
                let mut body = ex.body.clone();
                if let Some(i) = body.iter().rposition(|&l| l == a.pos()) {
                    body.remove(i);
                }
                ex.em.heuristic(modifier, a, w, p, body);
                true
            }
            HeadPlan::Edge { u, v } => {
                let (Some(u), Some(v)) = (ex_eval(ex, u), ex_eval(ex, v)) else {
                    return false;
                };
                let body = ex.body.clone();
                ex.em.edge(u, v, body);
                true
            }
            HeadPlan::Register {
                rec,
                key,
                with_body,
            } => {
                let Some(key) = eval_args(ex, key) else {
                    return false;
                };
                pending.acc.push(Acc::Register {
                    rec: *rec,
                    key: key.into_iter().collect(),
                    body: if *with_body {
                        ex.body.clone()
                    } else {
                        Vec::new()
                    },
                });
                true
            }
            HeadPlan::AccAgg { rec, key, tuple } => {
                let (Some(key), Some(tuple)) = (eval_args(ex, key), eval_args(ex, tuple)) else {
                    return false;
                };
                // The first body literal is the (fact) instance atom: the rest is the
                // element's condition.
                pending.acc.push(Acc::Agg {
                    rec: *rec,
                    key: key.into_iter().collect(),
                    tuple,
                    cond: ex.body.clone(),
                });
                true
            }
            HeadPlan::AccCond { rec, key } => {
                let Some(key) = eval_args(ex, key) else {
                    return false;
                };
                pending.acc.push(Acc::Cond {
                    rec: *rec,
                    key: key.into_iter().collect(),
                    cond: ex.body.clone(),
                    binding: ex.binding.clone(),
                });
                true
            }
            HeadPlan::AccDisj {
                rec,
                key,
                lits,
                conj,
            } => {
                let Some(key) = eval_args(ex, key) else {
                    return false;
                };
                let cond = ex.body.clone();
                let mut out: Vec<(Sign, PredId, Vec<Symbol>)> = Vec::new();
                let mut undefined = false;
                let mut each = |ex: &mut Exec<'_>| {
                    for (sign, a) in lits {
                        match eval_args(ex, &a.args) {
                            Some(args) => out.push((*sign, a.pred, args)),
                            None => undefined = true,
                        }
                    }
                };
                match conj {
                    None => each(ex),
                    Some(plan) => ex.run(&plan.steps, 0, &mut each),
                }
                if undefined && out.is_empty() {
                    return false;
                }
                pending.acc.push(Acc::Disj {
                    rec: *rec,
                    key: key.into_iter().collect(),
                    cond,
                    lits: out,
                });
                true
            }
        }
    }
}

fn ex_eval(ex: &mut Exec<'_>, t: &Term) -> Option<Symbol> {
    eval_args(ex, std::slice::from_ref(t)).map(|v| v[0])
}

fn eval_args(ex: &mut Exec<'_>, ts: &[Term]) -> Option<Vec<Symbol>> {
    let mut out = Vec::with_capacity(ts.len());
    for t in ts {
        match t {
            Term::Sym(s) => out.push(*s),
            Term::Var(v) => out.push(ex.binding[v.raw() as usize]),
            _ => match crate::instantiate::eval::eval(t, &ex.binding, ex.symbols) {
                Ok(s) => out.push(s),
                Err(span) => {
                    ex.report_undefined(span);
                    return None;
                }
            },
        }
    }
    Some(out)
}
