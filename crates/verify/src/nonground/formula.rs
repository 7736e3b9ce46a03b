//! The reduct of a rule instance, as a formula over the atoms of a smaller model Y ⊆ M.
//!
//! M is an answer set of a program P iff M is a model of P and no proper subset of M is
//! a model of the reduct P^M. For the reduct this checker uses Ferraris's (Ferraris,
//! "Answer sets for propositional theories", LPNMR 2005), which clingo follows for
//! conditional literals and aggregates (Gebser, Harrison, Kaminski, Lifschitz, Schaub,
//! "Abstract Gringo", TPLP 2015; clingo's translation of a recursive conditional
//! literal is exactly Ferraris's). Its key lemma (Ferraris 2005, Lemma 1): for Y ⊆ M,
//! Y satisfies F^M iff M satisfies F and Y satisfies the formula
//! [[F]] defined by
//!
//! - an atom `a`: `a ∈ Y`;
//! - a negative literal, `not not a`, a comparison: true (they hold in M);
//! - a conjunction / disjunction: of the parts;
//! - an implication `G → H` (a conditional literal `l : c` is the conjunction of
//!   `c → l` over the instances of `c`): `[[G]] → [[H]]` (instances whose condition is
//!   false in M are true in Y as well and are left out);
//! - an aggregate (Ferraris's formula: the conjunction, over every set I of elements
//!   that does not satisfy it, of `∧I → ∨(S∖I)`): true iff the aggregate holds on the
//!   set E_Y of elements whose condition holds in M and whose condition's positive
//!   atoms are in Y (the one implication that could fail is the one for I = E_Y).
//!
//! A rule instance whose body is false in M is satisfied by every Y ⊆ M and is not
//! kept. So the reduct the checker builds is, for every rule instance whose body holds
//! in M, `[[body]] → [[head]]`, a formula over the variables `y_i` (atom `i` of M in Y).
//!
//! [`F`] is that formula, simplified while it is built (`True` and `False` absorbed).
//! [`F::monotone`] says whether it can only become true as Y grows; when every body is
//! monotone and every head an atom, the minimal Y is the least fixpoint (`least`),
//! otherwise a SAT solver looks for a smaller model (`sat`).

use super::aggregate::{self, Direction, Value};
use aspire_program::{Symbol, SymbolTable};
use aspire_syntax::ast::{AggregateFunction, CmpOp};

/// A formula over the atoms of M (their indices in `Model`).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum F {
    /// Always true.
    True,
    /// Always false.
    False,
    /// `y_i`.
    Atom(u32),
    /// All of them (at least two, none `True`/`False`).
    And(Vec<F>),
    /// One of them (at least two, none `True`/`False`).
    Or(Vec<F>),
    /// `a → b` (`a` not constant, `b` not `True`).
    Imp(Box<F>, Box<F>),
    /// An aggregate over Y.
    Agg(Box<AggF>),
}

/// An aggregate over Y: holds iff the aggregate of the tuples whose formula holds
/// satisfies the guards.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct AggF {
    /// The function.
    pub func: AggregateFunction,
    /// The guards, as `AGG op bound`.
    pub guards: Vec<(CmpOp, Symbol)>,
    /// Each distinct tuple with the disjunction of its elements' conditions.
    pub tuples: Vec<(Symbol, F)>,
}

impl F {
    /// The conjunction of `parts`.
    pub fn and(parts: impl IntoIterator<Item = F>) -> F {
        let mut v = Vec::new();
        for p in parts {
            match p {
                F::True => {}
                F::False => return F::False,
                F::And(more) => v.extend(more),
                p => v.push(p),
            }
        }
        match v.len() {
            0 => F::True,
            1 => v.pop().expect("one part"),
            _ => F::And(v),
        }
    }

    /// The disjunction of `parts`.
    pub fn or(parts: impl IntoIterator<Item = F>) -> F {
        let mut v = Vec::new();
        for p in parts {
            match p {
                F::False => {}
                F::True => return F::True,
                F::Or(more) => v.extend(more),
                p => v.push(p),
            }
        }
        match v.len() {
            0 => F::False,
            1 => v.pop().expect("one part"),
            _ => F::Or(v),
        }
    }

    /// `a → b`.
    pub fn imp(a: F, b: F) -> F {
        match (a, b) {
            (F::True, b) => b,
            (F::False, _) | (_, F::True) => F::True,
            (a, b) => F::Imp(Box::new(a), Box::new(b)),
        }
    }

    /// An aggregate, decided at once when no tuple depends on Y.
    pub fn agg(a: AggF, tab: &SymbolTable) -> F {
        if a.tuples
            .iter()
            .all(|(_, f)| matches!(f, F::True | F::False))
        {
            let present = a
                .tuples
                .iter()
                .filter(|(_, f)| *f == F::True)
                .map(|(t, _)| *t);
            let v = aggregate::value(a.func, present, tab);
            return if aggregate::guards_hold(v, &a.guards, tab) {
                F::True
            } else {
                F::False
            };
        }
        F::Agg(Box::new(a))
    }

    /// Whether the formula holds when `y[i]` says whether atom `i` is in Y.
    pub fn holds(&self, y: &[bool], tab: &SymbolTable) -> bool {
        match self {
            F::True => true,
            F::False => false,
            F::Atom(i) => y[*i as usize],
            F::And(v) => v.iter().all(|f| f.holds(y, tab)),
            F::Or(v) => v.iter().any(|f| f.holds(y, tab)),
            F::Imp(a, b) => !a.holds(y, tab) || b.holds(y, tab),
            F::Agg(a) => a.holds(y, tab),
        }
    }

    /// Whether the formula can only go from false to true as Y grows within M.
    pub fn monotone(&self, tab: &SymbolTable) -> bool {
        match self {
            F::True | F::False | F::Atom(_) => true,
            F::And(v) | F::Or(v) => v.iter().all(|f| f.monotone(tab)),
            F::Imp(..) => false,
            F::Agg(a) => a.monotone(tab),
        }
    }

    /// Appends the atoms the formula mentions.
    pub fn atoms(&self, out: &mut Vec<u32>) {
        match self {
            F::True | F::False => {}
            F::Atom(i) => out.push(*i),
            F::And(v) | F::Or(v) => v.iter().for_each(|f| f.atoms(out)),
            F::Imp(a, b) => {
                a.atoms(out);
                b.atoms(out);
            }
            F::Agg(a) => a.tuples.iter().for_each(|(_, f)| f.atoms(out)),
        }
    }
}

impl AggF {
    /// The value over the tuples whose formula holds in `y`.
    pub fn value(&self, y: &[bool], tab: &SymbolTable) -> Value {
        let present = self
            .tuples
            .iter()
            .filter(|(_, f)| f.holds(y, tab))
            .map(|(t, _)| *t);
        aggregate::value(self.func, present, tab)
    }

    /// Whether the aggregate holds in `y`.
    pub fn holds(&self, y: &[bool], tab: &SymbolTable) -> bool {
        aggregate::guards_hold(self.value(y, tab), &self.guards, tab)
    }

    /// Whether it can only become true as Y grows, given that it holds for Y = M (it
    /// is built only for aggregates true in M). The value moves one way as tuples are
    /// added (`aggregate::direction`), so a guard `<`, `<=`, `>`, `>=` or `=` that
    /// holds at the end either holds all along or becomes true once and stays; only
    /// `!=`, or a `#sum` with weights of both signs, can switch back.
    pub fn monotone(&self, tab: &SymbolTable) -> bool {
        let tuples: Vec<Symbol> = self.tuples.iter().map(|(t, _)| *t).collect();
        let dir = aggregate::direction(self.func, &tuples, tab);
        self.tuples.iter().all(|(_, f)| f.monotone(tab))
            && (dir != Direction::Both || self.guards.is_empty())
            && self.guards.iter().all(|&(op, _)| op != CmpOp::Ne)
    }
}
