//! Emitting the ground program: atom numbers, auxiliary atoms and output tables.
//!
//! The [`Emitter`] owns the [`GroundProgram`] of the current ground call and the atom
//! counter of the whole session (numbers are never reused, so a multi-shot session's
//! programs are deltas over one numbering). Besides plain rules it builds the small
//! encodings gringo uses for clasp (Gebser et al., "Potassco", AI Comm 2011, section 3):
//!
//! - a *true literal*: `not f` for an atom `f` that no rule defines (gringo writes
//!   `:~ a. [1@1]` with a fact `a` as the minimize literal `-4` the same way);
//! - `not not a` as `not x` with `x :- not a.`;
//! - a conjunction as one atom `x :- l1, …, ln.` and a disjunction of conjunctions as
//!   `x :- c1.  …  x :- cm.`;
//! - weight atoms `x :- k <= { w1:l1, … }` with the positive weights aspif requires.
//!
//! The *tables* collect instances of directives whose output is a set over all
//! instances: `#minimize` tuples (one cost per distinct `(w, p, terms)` tuple, as
//! clingo) and `#show t : body` terms. They are turned into statements by
//! [`Emitter::finish_tables`] at the end of the ground call.
//!
//! Invariants: every atom in `program` is `<= next_atom`; a fact that has a number has
//! its fact rule in some emitted program.

pub(crate) mod output;

use crate::instantiate::domain::Domain;
use aspire_base::HashMap;
use aspire_program::{
    Atom, AtomLit, Body, Edge, GroundProgram, HeadKind, Heuristic, HeuristicModifier, Rule, Symbol,
    Weight, WeightedLit,
};
use smallvec::SmallVec;

/// A three-valued condition: true, false, or a conjunction of literals.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Tri {
    /// Always true.
    True,
    /// Always false.
    False,
    /// True iff all the literals are (non-empty).
    Lits(SmallVec<[AtomLit; 2]>),
}

impl Tri {
    /// The single literal `l`.
    pub fn lit(l: AtomLit) -> Tri {
        Tri::Lits(SmallVec::from_slice(&[l]))
    }
    /// A constant.
    pub fn from_bool(b: bool) -> Tri {
        if b { Tri::True } else { Tri::False }
    }
}

/// One distinct `#minimize` tuple.
#[derive(Clone, Debug)]
struct MinEntry {
    weight: Weight,
    priority: i32,
    cr: bool,
    certain: bool,
    conds: Vec<Vec<AtomLit>>,
}

/// One distinct `#show` term.
#[derive(Clone, Debug)]
struct ShowEntry {
    symbol: Symbol,
    certain: bool,
    conds: Vec<Vec<AtomLit>>,
}

/// The builder of ground programs (see the module doc).
#[derive(Default, Debug)]
pub struct Emitter {
    /// The program of the current ground call.
    pub program: GroundProgram,
    next_atom: u32,
    false_atom: Option<Atom>,
    notnot: HashMap<Atom, Atom>,
    minimize: Vec<MinEntry>,
    minimize_index: HashMap<(Symbol, Symbol, Vec<Symbol>, bool), usize>,
    shows: Vec<ShowEntry>,
    show_index: HashMap<Symbol, usize>,
    edge_nodes: HashMap<Symbol, i32>,
}

impl Emitter {
    /// An emitter whose first atom is 1.
    pub fn new() -> Emitter {
        Emitter::default()
    }

    /// Starts the program of a new ground call (the atom numbering continues).
    pub fn start_call(&mut self) {
        self.program = GroundProgram::new();
    }

    /// Ends the current call and returns its program.
    pub fn take_program(&mut self) -> GroundProgram {
        self.program.atom_count = self.next_atom;
        std::mem::take(&mut self.program)
    }

    /// A fresh atom.
    #[inline]
    pub fn fresh(&mut self) -> Atom {
        self.next_atom += 1;
        Atom::new(self.next_atom)
    }

    /// Continues the numbering above `count` (atoms numbered by someone else).
    pub fn reserve(&mut self, count: u32) {
        self.next_atom = self.next_atom.max(count);
    }

    /// The number of atoms handed out so far.
    pub fn atom_count(&self) -> u32 {
        self.next_atom
    }

    /// The ground-program atom of domain atom `pos`, numbering it if needed; a fact that
    /// gets its number now also gets its fact rule.
    pub fn atom_of(&mut self, domain: &Domain, pos: u32) -> Atom {
        if let Some(a) = domain.number(pos) {
            return a;
        }
        let a = domain.number_or(pos, || self.fresh());
        if domain.is_fact(pos) {
            self.program.add_fact(a);
        }
        a
    }

    /// A literal that is always true (`not f` for an undefined atom `f`).
    pub fn true_lit(&mut self) -> AtomLit {
        match self.false_atom {
            Some(f) => f.neg(),
            None => {
                let f = self.fresh();
                self.false_atom = Some(f);
                f.neg()
            }
        }
    }

    /// The literal `not not a`, as `not x` with `x :- not a.`
    pub fn not_not(&mut self, a: Atom) -> AtomLit {
        if let Some(&x) = self.notnot.get(&a) {
            return x.neg();
        }
        let x = self.fresh();
        self.program.add_normal(x, vec![a.neg()]);
        self.notnot.insert(a, x);
        x.neg()
    }

    /// Adds a rule.
    pub fn rule(&mut self, kind: HeadKind, head: Vec<Atom>, body: Vec<AtomLit>) {
        self.program.add_rule(Rule {
            kind,
            head,
            body: Body::Normal(body),
        });
    }

    /// One literal equivalent to the conjunction `lits` (non-empty): the literal itself
    /// or a new atom `x :- lits.`
    pub fn conj(&mut self, lits: &[AtomLit]) -> AtomLit {
        if let [l] = lits {
            return *l;
        }
        let x = self.fresh();
        self.program.add_normal(x, lits.to_vec());
        x.pos()
    }

    /// One literal equivalent to the disjunction of the conjunctions `conds` (each
    /// non-empty, at least one): the literal itself or a new atom with one rule each.
    pub fn disj(&mut self, conds: &[Vec<AtomLit>]) -> AtomLit {
        if let [c] = conds
            && let [l] = c.as_slice()
        {
            return *l;
        }
        let x = self.fresh();
        for c in conds {
            self.program.add_normal(x, c.clone());
        }
        x.pos()
    }

    /// The negation of a condition. The negation of `not a` is `not not a`, never `a`
    /// (they differ in stable-model semantics).
    pub fn not(&mut self, t: Tri) -> Tri {
        match t {
            Tri::True => Tri::False,
            Tri::False => Tri::True,
            Tri::Lits(ls) => {
                let l = self.conj(&ls);
                if l.is_positive() {
                    Tri::lit(l.negate())
                } else {
                    Tri::lit(self.not_not(l.atom()))
                }
            }
        }
    }

    /// The condition `bound <= Σ wᵢ·lᵢ` (weights of any sign).
    pub fn weight(&mut self, lits: &[(AtomLit, Weight)], bound: Weight) -> Tri {
        let mut bound = bound;
        let mut wl: Vec<WeightedLit> = Vec::with_capacity(lits.len());
        for &(l, w) in lits {
            if w > 0 {
                wl.push(WeightedLit::new(l, w));
            } else if w < 0 {
                // w·l = w + |w|·(not l)
                bound = bound.saturating_sub(w);
                wl.push(WeightedLit::new(l.negate(), -w));
            }
        }
        if bound <= 0 {
            return Tri::True;
        }
        let total: Weight = wl.iter().map(|w| w.weight).fold(0, Weight::saturating_add);
        if bound > total {
            return Tri::False;
        }
        if bound == total {
            let lits: SmallVec<[AtomLit; 2]> = wl.iter().map(|w| w.lit).collect();
            return Tri::Lits(lits);
        }
        if wl.iter().all(|w| w.weight >= bound) {
            // Any one literal suffices: a disjunction.
            let conds: Vec<Vec<AtomLit>> = wl.iter().map(|w| vec![w.lit]).collect();
            return Tri::lit(self.disj(&conds));
        }
        let x = self.fresh();
        self.program
            .add_weight_rule(HeadKind::Disjunctive, vec![x], bound, wl);
        Tri::lit(x.pos())
    }

    /// Records an instance of a `#minimize` tuple with condition `cond` (empty: true).
    pub fn minimize_instance(
        &mut self,
        key: (Symbol, Symbol, Vec<Symbol>, bool),
        weight: Weight,
        priority: i32,
        cond: &[AtomLit],
    ) {
        let cr = key.3;
        let i = match self.minimize_index.get(&key) {
            Some(&i) => i,
            None => {
                self.minimize.push(MinEntry {
                    weight,
                    priority,
                    cr,
                    certain: false,
                    conds: Vec::new(),
                });
                self.minimize_index.insert(key, self.minimize.len() - 1);
                self.minimize.len() - 1
            }
        };
        let e = &mut self.minimize[i];
        if e.certain {
            return;
        }
        if cond.is_empty() {
            e.certain = true;
            e.conds.clear();
        } else if e.conds.len() > 16 || !e.conds.iter().any(|c| c.as_slice() == cond) {
            e.conds.push(cond.to_vec());
        }
    }

    /// Records an instance of `#show symbol : cond.`
    pub fn show_instance(&mut self, symbol: Symbol, cond: &[AtomLit]) {
        let i = match self.show_index.get(&symbol) {
            Some(&i) => i,
            None => {
                self.shows.push(ShowEntry {
                    symbol,
                    certain: false,
                    conds: Vec::new(),
                });
                self.show_index.insert(symbol, self.shows.len() - 1);
                self.shows.len() - 1
            }
        };
        let e = &mut self.shows[i];
        if e.certain {
            return;
        }
        if cond.is_empty() {
            e.certain = true;
            e.conds.clear();
        } else if e.conds.len() > 16 || !e.conds.iter().any(|c| c.as_slice() == cond) {
            e.conds.push(cond.to_vec());
        }
    }

    /// The node number of an `#edge` endpoint (numbered in order of appearance).
    pub fn edge_node(&mut self, s: Symbol) -> i32 {
        let n = self.edge_nodes.len() as i32;
        *self.edge_nodes.entry(s).or_insert(n)
    }

    /// Adds an edge.
    pub fn edge(&mut self, u: Symbol, v: Symbol, condition: Vec<AtomLit>) {
        let u = self.edge_node(u);
        let v = self.edge_node(v);
        self.program.edges.push(Edge { u, v, condition });
    }

    /// Adds a heuristic modifier.
    pub fn heuristic(
        &mut self,
        modifier: HeuristicModifier,
        atom: Atom,
        bias: i32,
        priority: u32,
        condition: Vec<AtomLit>,
    ) {
        self.program.heuristics.push(Heuristic {
            modifier,
            atom,
            bias,
            priority,
            condition,
        });
    }

    /// Turns the minimize and show tables into statements (end of a ground call).
    pub fn finish_tables(&mut self) {
        let minimize = std::mem::take(&mut self.minimize);
        self.minimize_index.clear();
        // One statement per (priority, CR flag), in order of first appearance.
        let mut groups: Vec<(i32, bool, Vec<WeightedLit>)> = Vec::new();
        for e in minimize {
            let lit = if e.certain {
                self.true_lit()
            } else {
                self.disj(&e.conds)
            };
            let g = match groups
                .iter()
                .position(|(p, cr, _)| *p == e.priority && *cr == e.cr)
            {
                Some(g) => g,
                None => {
                    groups.push((e.priority, e.cr, Vec::new()));
                    groups.len() - 1
                }
            };
            groups[g].2.push(WeightedLit::new(lit, e.weight));
        }
        for (priority, cr, lits) in groups {
            if cr {
                let i = self.program.minimizes.len();
                self.program.cr_minimizes.push(i);
            }
            self.program.add_minimize(priority, lits);
        }
        let shows = std::mem::take(&mut self.shows);
        self.show_index.clear();
        for e in shows {
            let cond = if e.certain {
                Vec::new()
            } else {
                vec![self.disj(&e.conds)]
            };
            self.program.add_output(e.symbol, cond);
        }
    }
}

/// The conjunction of two conditions.
pub fn and(a: Tri, b: Tri) -> Tri {
    match (a, b) {
        (Tri::False, _) | (_, Tri::False) => Tri::False,
        (Tri::True, x) | (x, Tri::True) => x,
        (Tri::Lits(mut x), Tri::Lits(y)) => {
            x.extend(y);
            Tri::Lits(x)
        }
    }
}

/// The disjunction of two conditions.
pub fn or(a: Tri, b: Tri, em: &mut Emitter) -> Tri {
    match (a, b) {
        (Tri::True, _) | (_, Tri::True) => Tri::True,
        (Tri::False, x) | (x, Tri::False) => x,
        (Tri::Lits(x), Tri::Lits(y)) => Tri::lit(em.disj(&[x.to_vec(), y.to_vec()])),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weight_conditions_simplify() {
        let mut em = Emitter::new();
        let a = em.fresh().pos();
        let b = em.fresh().pos();
        // 0 <= ... is true, 3 <= a + b is false.
        assert_eq!(em.weight(&[(a, 1), (b, 1)], 0), Tri::True);
        assert_eq!(em.weight(&[(a, 1), (b, 1)], 3), Tri::False);
        // 2 <= a + b is the conjunction.
        assert_eq!(
            em.weight(&[(a, 1), (b, 1)], 2),
            Tri::Lits(SmallVec::from_slice(&[a, b]))
        );
        // 1 <= a + b: a disjunction atom.
        let Tri::Lits(l) = em.weight(&[(a, 1), (b, 1)], 1) else {
            panic!("expected a literal")
        };
        assert_eq!(l.len(), 1);
        // -1 * a >= 0 holds iff a is false: not a.
        assert_eq!(em.weight(&[(a, -1)], 0), Tri::lit(a.negate()));
        assert_eq!(em.program.rules.len(), 2);
    }

    #[test]
    fn minimize_tuples_are_deduplicated() {
        let mut em = Emitter::new();
        let a = em.fresh().pos();
        let b = em.fresh().pos();
        let key = (Symbol::int(1), Symbol::int(0), vec![], false);
        em.minimize_instance(key.clone(), 1, 0, &[a]);
        em.minimize_instance(key, 1, 0, &[b]);
        em.finish_tables();
        assert_eq!(em.program.minimizes.len(), 1);
        assert_eq!(em.program.minimizes[0].lits.len(), 1);
        // The shared literal is an atom with one rule per condition.
        assert_eq!(em.program.rules.len(), 2);
    }
}
