//! Minimality of M for a reduct that is not definite, asked of varisat.
//!
//! M is an answer set iff no Y ⊊ M satisfies the reduct (Ferraris 2005). With a
//! disjunctive head, an implication whose antecedent depends on Y (a conditional
//! literal over a recursive condition) or an aggregate that is not monotone on
//! the subsets of M, no least model need exist, so the question goes to a SAT
//! solver: one variable `y_i` per atom of M, each reduct rule the clause
//! `¬[[body]] ∨ [[head]]`, and the clause `∨ ¬y_i` (Y ≠ M). A model is a smaller
//! model of the reduct; none means M is minimal.
//!
//! Formulas are encoded by Tseitin's gates (`crate::cnf`), each gate equivalent to
//! its formula, because a formula may sit on either side of an implication. An
//! aggregate becomes a layered automaton over its tuples: the states of layer `j` are
//! the values the aggregate can have after the first `j` tuples (a count, a sum, the
//! minimum or maximum so far), one literal each, `s'_v ↔ ∨ (s_u ∧ z_j)` over the
//! transitions that add tuple `j` and `(s_v ∧ ¬z_j)` for those that skip it; the
//! aggregate's literal is the disjunction of the last layer's states that satisfy the
//! guards. It is exact, and its size is the number of distinct partial values, which
//! [`MAX_STATES`] bounds; beyond it the check says it cannot decide.
//!
//! A disjunctive head `l1 : c1 ; … ; ln : cn` keeps clingo's auxiliary atoms
//! (`instances`): a fresh `e_i` per live element with `[[B]] → ∨ e_i`,
//! `e_i ∧ [[c_i]] → l_i` and `l_i ∧ [[c_i]] → e_i`; only the program's atoms are
//! required to shrink, since with Y = M every `e_i` is forced anyway.

use super::NgError;
use super::aggregate::{self, Value};
use super::formula::{AggF, F};
use super::instances::{GHead, GRule};
use crate::cnf::{Cnf, value};
use aspire_base::HashMap;
use aspire_program::SymbolTable;
use aspire_syntax::ast::AggregateFunction;
use varisat::Lit;

/// The most states of one layer of an aggregate's automaton.
pub const MAX_STATES: usize = 20_000;

/// A `Y ⊊ M` satisfying `rules` (as `y[i]`), or `None` if M (of `n` atoms) is minimal.
pub fn smaller_model(
    rules: &[GRule],
    n: usize,
    tab: &SymbolTable,
) -> Result<Option<Vec<bool>>, NgError> {
    if n == 0 {
        return Ok(None);
    }
    let mut enc = Encoder {
        cnf: Cnf::new(),
        y: Vec::new(),
        tab,
    };
    enc.y = (0..n).map(|_| enc.cnf.fresh()).collect();
    for r in rules {
        let b = enc.lit(&r.body)?;
        match &r.head {
            GHead::Atoms(hs) => {
                for &h in hs {
                    let yh = enc.y[h as usize];
                    enc.cnf.clause(&[!b, yh]);
                }
            }
            GHead::Disj(elems) => {
                let mut big = vec![!b];
                for (c, h) in elems {
                    let e = enc.cnf.fresh();
                    let c = enc.lit(c)?;
                    let yh = enc.y[*h as usize];
                    enc.cnf.clause(&[!e, !c, yh]);
                    enc.cnf.clause(&[!yh, !c, e]);
                    big.push(e);
                }
                enc.cnf.clause(&big);
            }
        }
    }
    let not_all: Vec<Lit> = enc.y.iter().map(|&l| !l).collect();
    enc.cnf.clause(&not_all);
    let y = enc.y.clone();
    Ok(enc
        .cnf
        .solve(&[])
        .map(|values| y.iter().map(|&l| value(&values, l)).collect()))
}

struct Encoder<'t> {
    cnf: Cnf,
    y: Vec<Lit>,
    tab: &'t SymbolTable,
}

impl Encoder<'_> {
    /// A literal equivalent to `f`.
    fn lit(&mut self, f: &F) -> Result<Lit, NgError> {
        Ok(match f {
            F::True => self.cnf.truth(),
            F::False => self.cnf.falsity(),
            F::Atom(i) => self.y[*i as usize],
            F::And(v) => {
                let ls = v
                    .iter()
                    .map(|g| self.lit(g))
                    .collect::<Result<Vec<_>, _>>()?;
                self.cnf.and(&ls)
            }
            F::Or(v) => {
                let ls = v
                    .iter()
                    .map(|g| self.lit(g))
                    .collect::<Result<Vec<_>, _>>()?;
                self.cnf.or(&ls)
            }
            F::Imp(a, b) => {
                let (a, b) = (self.lit(a)?, self.lit(b)?);
                self.cnf.or(&[!a, b])
            }
            F::Agg(a) => self.aggregate(a)?,
        })
    }

    /// The layered automaton of an aggregate (module doc).
    fn aggregate(&mut self, a: &AggF) -> Result<Lit, NgError> {
        let start = match a.func {
            AggregateFunction::Count | AggregateFunction::Sum | AggregateFunction::SumPlus => {
                Value::Int(0)
            }
            AggregateFunction::Min => Value::Sym(aspire_program::Symbol::SUP),
            AggregateFunction::Max => Value::Sym(aspire_program::Symbol::INF),
        };
        let mut layer: Vec<(Value, Lit)> = vec![(start, self.cnf.truth())];
        for (t, f) in &a.tuples {
            let z = self.lit(f)?;
            let added = step(self.tab, a.func, *t);
            let mut incoming: Vec<(Value, Vec<Lit>)> = Vec::new();
            let mut index: HashMap<Value, usize> = HashMap::default();
            for &(v, s) in &layer {
                let keep = self.cnf.and(&[s, !z]);
                let take = self.cnf.and(&[s, z]);
                for (w, l) in [(v, keep), (added(v), take)] {
                    let k = *index.entry(w).or_insert_with(|| {
                        incoming.push((w, Vec::new()));
                        incoming.len() - 1
                    });
                    incoming[k].1.push(l);
                }
            }
            if incoming.len() > MAX_STATES {
                return Err(NgError::unsupported(
                    "an aggregate with too many partial values for the exact minimality check",
                ));
            }
            layer = incoming
                .into_iter()
                .map(|(v, ls)| (v, self.cnf.or(&ls)))
                .collect();
        }
        let good: Vec<Lit> = layer
            .iter()
            .filter(|(v, _)| aggregate::guards_hold(*v, &a.guards, self.tab))
            .map(|&(_, l)| l)
            .collect();
        Ok(self.cnf.or(&good))
    }
}

/// How adding tuple `t` changes an aggregate's value.
fn step(
    tab: &SymbolTable,
    func: AggregateFunction,
    t: aspire_program::Symbol,
) -> impl Fn(Value) -> Value + use<'_> {
    let w = aggregate::weight(tab, t);
    move |v| match (func, v) {
        (AggregateFunction::Count, Value::Int(n)) => Value::Int(n + 1),
        (AggregateFunction::Sum, Value::Int(n)) => {
            Value::Int(n + w.and_then(|w| w.as_int()).map_or(0, i64::from))
        }
        (AggregateFunction::SumPlus, Value::Int(n)) => Value::Int(
            n + w
                .and_then(|w| w.as_int())
                .filter(|&w| w > 0)
                .map_or(0, i64::from),
        ),
        (AggregateFunction::Min, Value::Sym(m)) => match w {
            Some(w) if super::order::compare(tab, w, m).is_lt() => Value::Sym(w),
            _ => v,
        },
        (AggregateFunction::Max, Value::Sym(m)) => match w {
            Some(w) if super::order::compare(tab, w, m).is_gt() => Value::Sym(w),
            _ => v,
        },
        _ => v,
    }
}
