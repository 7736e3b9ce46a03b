//! The join executor: runs a [`Plan`](crate::instantiate::plan::Plan) and hands every instance to a continuation.
//!
//! [`Exec::run`] is a nested-loop join, one level per step (gringo's `Instantiator`
//! with one `Binder` per body literal). A scan binds variables from each matching atom
//! of the step's range, tests prune, and at the end the continuation receives the
//! binding together with the *ground body*: the literals of the instance that are not
//! decided yet. Simplification happens here, while grounding (DESIGN.md §4.5):
//!
//! - a matched atom that is a fact adds nothing to the ground body;
//! - `not a` is dropped when `a`'s predicate is complete and `a` was never derived, and
//!   prunes the instance when `a` is a fact; otherwise it adds `not a` (reserving a
//!   number for `a` if it was not derived yet);
//! - aggregates and conditional literals over complete predicates are evaluated in place
//!   ([`aggregate`](crate::aggregate::collect)): true adds nothing, false prunes, undecided adds
//!   the literals of their encoding;
//! - an undefined operation (`1/0`, `a+1`) prunes the instance and is remembered for
//!   clingo's `info: operation undefined` message.
//!
//! Domains are only read while a plan runs (the planner prepared the indexes); derived
//! head atoms go to a [`Pending`](crate::head::pending::Pending) buffer that the caller flushes afterwards. This is
//! what makes the semi-naive ranges exact: an evaluation never sees the atoms it derives.

use crate::aggregate::collect::Collector;
use crate::emit::{Emitter, Tri};
use crate::instantiate::domain::Domain;
use crate::instantiate::eval::{self, compare};
use crate::instantiate::index::Index;
use crate::instantiate::pattern::{Pat, matches};
use crate::instantiate::plan::{AggPlan, CondPlan, Step};
use crate::ir::{PredId, Term};
use crate::stop::Watch;
use aspire_base::{HashMap, HashSet, IndexVec, Span};
use aspire_program::{AtomLit, Symbol, SymbolTable};
use aspire_syntax::ast::Sign;
use smallvec::SmallVec;

/// Cached results of aggregates and conditional literals, keyed by the literal's id and
/// the values of its global variables.
#[derive(Default, Debug)]
pub struct Cache {
    aggs: HashMap<Key, Vec<(Symbol, Tri)>>,
    tests: HashMap<Key, Tri>,
}

/// A literal's id with the values of its global variables.
type Key = (u32, SmallVec<[Symbol; 4]>);

impl Cache {
    /// Forgets everything (at the end of a ground call).
    pub fn clear(&mut self) {
        self.aggs.clear();
        self.tests.clear();
    }
}

/// The state of one plan execution.
pub struct Exec<'a> {
    /// All domains (read only).
    pub domains: &'a IndexVec<PredId, Domain>,
    /// The symbol table (functions are interned while evaluating).
    pub symbols: &'a mut SymbolTable,
    /// The program being emitted (aux atoms, numbers).
    pub em: &'a mut Emitter,
    /// Results of aggregates and conditional literals.
    pub cache: &'a mut Cache,
    /// The range of domain positions each semi-naive slot reads.
    pub ranges: Vec<(u32, u32)>,
    /// The current binding (one value per variable of the rule).
    pub binding: Vec<Symbol>,
    /// The ground body of the current partial instance.
    pub body: Vec<AtomLit>,
    /// Spans of undefined operations met so far.
    pub undefined: &'a mut HashSet<Span>,
    /// Spans in first-met order (for deterministic messages).
    pub undefined_order: &'a mut Vec<Span>,
    /// The caller's deadline and interrupt flag, ticked once per candidate.
    pub watch: &'a Watch,
}

impl<'a> Exec<'a> {
    /// Remembers an undefined operation (reported once per span).
    pub fn report_undefined(&mut self, span: Span) {
        if self.undefined.insert(span) {
            self.undefined_order.push(span);
        }
    }

    #[inline]
    fn eval(&mut self, t: &Term) -> Option<Symbol> {
        match t {
            Term::Sym(s) => Some(*s),
            Term::Var(v) => Some(self.binding[v.raw() as usize]),
            _ => match eval::eval(t, &self.binding, self.symbols) {
                Ok(s) => Some(s),
                Err(span) => {
                    self.report_undefined(span);
                    None
                }
            },
        }
    }

    fn eval_all(&mut self, ts: &[Term]) -> Option<SmallVec<[Symbol; 8]>> {
        let mut out = SmallVec::with_capacity(ts.len());
        for t in ts {
            out.push(self.eval(t)?);
        }
        Some(out)
    }

    #[inline]
    fn range(&self, d: &Domain, slot: Option<u16>) -> (u32, u32) {
        match slot {
            Some(s) => self.ranges[s as usize],
            None => (0, d.len()),
        }
    }

    /// Runs `steps[i..]`, calling `k` for every instance.
    pub fn run(&mut self, steps: &[Step], i: usize, k: &mut dyn FnMut(&mut Exec<'a>)) {
        let Some(step) = steps.get(i) else {
            k(self);
            return;
        };
        let domains: &'a IndexVec<PredId, Domain> = self.domains;
        match step {
            Step::Scan {
                pred,
                slot,
                index,
                key,
                pats,
                ..
            } => {
                let d = &domains[*pred];
                let (lo, hi) = self.range(d, *slot);
                if lo >= hi {
                    return;
                }
                match index {
                    Some(ix) => {
                        let Some(keyv) = self.eval_all(key) else {
                            return;
                        };
                        let atoms = d.get_index(*ix).get(&keyv, d.all_args(), d.arity());
                        for &pos in Index::range(atoms, lo, hi) {
                            if self.watch.tick() {
                                return;
                            }
                            self.try_atom(d, pos, pats, steps, i, k);
                        }
                    }
                    None => {
                        for pos in lo..hi {
                            if self.watch.tick() {
                                return;
                            }
                            self.try_atom(d, pos, pats, steps, i, k);
                        }
                    }
                }
            }
            Step::Lookup { pred, slot, args } => {
                let d = &domains[*pred];
                let Some(vals) = self.eval_all(args) else {
                    return;
                };
                let Some(pos) = d.find(&vals) else {
                    return;
                };
                let (lo, hi) = self.range(d, *slot);
                if pos < lo || pos >= hi {
                    return;
                }
                self.with_atom(d, pos, steps, i, k);
            }
            Step::Neg {
                pred,
                args,
                double,
                open,
            } => {
                let d = &domains[*pred];
                let Some(vals) = self.eval_all(args) else {
                    return;
                };
                let lit = match d.find(&vals) {
                    Some(pos) if d.is_fact(pos) => {
                        if *double {
                            None
                        } else {
                            return;
                        }
                    }
                    Some(pos) => {
                        let a = self.em.atom_of(d, pos);
                        Some(if *double { self.em.not_not(a) } else { a.neg() })
                    }
                    None if *open => {
                        let em = &mut *self.em;
                        let a = d.reserve(&vals, || em.fresh());
                        Some(if *double { self.em.not_not(a) } else { a.neg() })
                    }
                    None => {
                        if *double {
                            return;
                        }
                        None
                    }
                };
                self.with_lit(lit, steps, i, k);
            }
            Step::Test { op, lhs, rhs } => {
                let (Some(a), Some(b)) = (self.eval(lhs), self.eval(rhs)) else {
                    return;
                };
                if compare(*op, a, b, self.symbols) {
                    self.run(steps, i + 1, k);
                }
            }
            Step::Assign { pat, term } => {
                let Some(v) = self.eval(term) else {
                    return;
                };
                if self.bind(pat, v) {
                    self.run(steps, i + 1, k);
                }
            }
            Step::Range { pat, lo, hi } => {
                let (Some(l), Some(h)) = (self.eval(lo), self.eval(hi)) else {
                    return;
                };
                let (Some(l), Some(h)) = (l.as_int(), h.as_int()) else {
                    return;
                };
                if let Pat::Eq(t) = pat {
                    let Some(v) = self.eval(t) else {
                        return;
                    };
                    if v.as_int().is_some_and(|v| l <= v && v <= h) {
                        self.run(steps, i + 1, k);
                    }
                    return;
                }
                for v in l..=h {
                    if self.watch.tick() {
                        return;
                    }
                    if self.bind(pat, Symbol::int(v)) {
                        self.run(steps, i + 1, k);
                    }
                }
            }
            Step::Agg(ap) => self.aggregate(ap, steps, i, k),
            Step::Cond(cp) => {
                let t = self.conditional(cp);
                self.with_tri(&t, steps, i, k);
            }
            Step::Fail => {}
        }
    }

    #[inline]
    fn bind(&mut self, pat: &Pat, v: Symbol) -> bool {
        match matches(pat, v, &mut self.binding, self.symbols) {
            Ok(b) => b,
            Err(span) => {
                self.report_undefined(span);
                false
            }
        }
    }

    #[inline]
    fn try_atom(
        &mut self,
        d: &'a Domain,
        pos: u32,
        pats: &[(u32, Pat)],
        steps: &[Step],
        i: usize,
        k: &mut dyn FnMut(&mut Exec<'a>),
    ) {
        let args = d.args(pos);
        for (p, pat) in pats {
            let v = args[*p as usize];
            let ok = match pat {
                Pat::Bind(var) => {
                    self.binding[var.raw() as usize] = v;
                    true
                }
                Pat::Eq(Term::Var(var)) => self.binding[var.raw() as usize] == v,
                _ => self.bind(pat, v),
            };
            if !ok {
                return;
            }
        }
        self.with_atom(d, pos, steps, i, k);
    }

    #[inline]
    fn with_atom(
        &mut self,
        d: &'a Domain,
        pos: u32,
        steps: &[Step],
        i: usize,
        k: &mut dyn FnMut(&mut Exec<'a>),
    ) {
        if d.is_fact(pos) {
            self.run(steps, i + 1, k);
        } else {
            let a = d
                .number(pos)
                .expect("every derived non-fact atom is numbered when it is inserted");
            self.body.push(a.pos());
            self.run(steps, i + 1, k);
            self.body.pop();
        }
    }

    fn with_lit(
        &mut self,
        lit: Option<AtomLit>,
        steps: &[Step],
        i: usize,
        k: &mut dyn FnMut(&mut Exec<'a>),
    ) {
        match lit {
            None => self.run(steps, i + 1, k),
            Some(l) => {
                self.body.push(l);
                self.run(steps, i + 1, k);
                self.body.pop();
            }
        }
    }

    fn with_tri(&mut self, t: &Tri, steps: &[Step], i: usize, k: &mut dyn FnMut(&mut Exec<'a>)) {
        match t {
            Tri::False => {}
            Tri::True => self.run(steps, i + 1, k),
            Tri::Lits(ls) => {
                let mark = self.body.len();
                self.body.extend_from_slice(ls);
                self.run(steps, i + 1, k);
                self.body.truncate(mark);
            }
        }
    }

    fn key(&self, id: u32, vars: &[crate::ir::VarId]) -> (u32, SmallVec<[Symbol; 4]>) {
        (
            id,
            vars.iter()
                .map(|v| self.binding[v.raw() as usize])
                .collect(),
        )
    }

    /// Instantiates the elements of an aggregate with the current binding.
    fn collect(&mut self, ap: &AggPlan) -> Collector {
        let mut coll = if ap.distinct {
            Collector::new_distinct(ap.agg.fun)
        } else {
            Collector::new(ap.agg.fun)
        };
        let mark = self.body.len();
        for (plan, terms) in &ap.elems {
            self.run(&plan.steps, 0, &mut |ex| {
                if let Some(tuple) = ex.eval_all(terms) {
                    coll.add(&tuple, &ex.body[mark..], ex.symbols);
                }
            });
        }
        coll
    }

    fn aggregate(
        &mut self,
        ap: &AggPlan,
        steps: &[Step],
        i: usize,
        k: &mut dyn FnMut(&mut Exec<'a>),
    ) {
        let key = self.key(ap.agg.id, &ap.key_vars);
        let values = match self.cache.aggs.get(&key) {
            Some(v) => v.clone(),
            None => {
                let v = self.evaluate(ap);
                self.cache.aggs.insert(key, v.clone());
                v
            }
        };
        match &ap.assign {
            None => {
                if let Some((_, t)) = values.first() {
                    self.with_tri(t, steps, i, k);
                }
            }
            Some((_, pat)) => {
                for (v, t) in &values {
                    if self.bind(pat, *v) {
                        self.with_tri(t, steps, i, k);
                    }
                }
            }
        }
    }

    /// The aggregate's outcome: for a test one entry `(_, condition)`, for an
    /// assignment every possible value with its condition.
    fn evaluate(&mut self, ap: &AggPlan) -> Vec<(Symbol, Tri)> {
        let mut coll = self.collect(ap);
        let mut guards = Vec::with_capacity(ap.agg.guards.len());
        for (gi, g) in ap.agg.guards.iter().enumerate() {
            if matches!(ap.assign, Some((a, _)) if a == gi) {
                continue;
            }
            let Some(b) = self.eval(&g.term) else {
                return Vec::new();
            };
            guards.push((g.op, b));
        }
        if ap.assign.is_some() {
            let mut out = Vec::new();
            for (v, t) in coll.values(self.em, self.symbols) {
                if guards
                    .iter()
                    .all(|&(op, b)| compare(op, v, b, self.symbols))
                {
                    out.push((v, t));
                }
            }
            return out;
        }
        let t = coll.holds(&guards, self.em, self.symbols);
        // Over complete predicates `not not A` is equivalent to `A`: no positive cycle
        // can pass through the aggregate's encoding.
        let t = match ap.agg.sign {
            Sign::Pos | Sign::NotNot => t,
            Sign::Not => self.em.not(t),
        };
        vec![(Symbol::int(0), t)]
    }

    /// A body conditional literal `l : c` with the current binding: the conjunction over
    /// all instances of `c` of `l ∨ ¬c`.
    fn conditional(&mut self, cp: &CondPlan) -> Tri {
        let key = self.key(cp.cond.id, &cp.globals);
        if let Some(t) = self.cache.tests.get(&key) {
            return t.clone();
        }
        let mark = self.body.len();
        let mut acc = Tri::True;
        self.run(&cp.plan.steps, 0, &mut |ex| {
            if acc == Tri::False {
                return;
            }
            let cond: SmallVec<[AtomLit; 4]> = SmallVec::from_slice(&ex.body[mark..]);
            let lit = ex.literal_part(&cp.lit_plan);
            let elem = if cond.is_empty() {
                lit
            } else {
                match lit {
                    Tri::True => Tri::True,
                    lit => {
                        // e :- l.  e :- not c1.  …  e :- not cn.
                        let mut alts: Vec<Vec<AtomLit>> =
                            cond.iter().map(|c| vec![c.negate()]).collect();
                        if let Tri::Lits(ls) = lit {
                            alts.push(ls.to_vec());
                        }
                        Tri::lit(ex.em.disj(&alts))
                    }
                }
            };
            acc = crate::emit::and(std::mem::replace(&mut acc, Tri::True), elem);
        });
        self.cache.tests.insert(key, acc.clone());
        acc
    }

    /// The truth of a conditional literal's literal part under the binding: the
    /// disjunction over the instances of its plan.
    pub fn literal_part(&mut self, plans: &[crate::instantiate::plan::Plan]) -> Tri {
        let mark = self.body.len();
        let mut conds: Vec<Vec<AtomLit>> = Vec::new();
        let mut certain = false;
        for plan in plans {
            self.run(&plan.steps, 0, &mut |ex| {
                if ex.body.len() == mark {
                    certain = true;
                } else if !certain {
                    conds.push(ex.body[mark..].to_vec());
                }
            });
        }
        if certain {
            Tri::True
        } else if conds.is_empty() {
            Tri::False
        } else if let [c] = conds.as_slice() {
            Tri::Lits(SmallVec::from_slice(c))
        } else {
            Tri::lit(self.em.disj(&conds))
        }
    }
}
