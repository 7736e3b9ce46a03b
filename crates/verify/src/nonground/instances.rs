//! Rule instances over M: the model condition, checked on the spot, and the reduct,
//! collected.
//!
//! For every substitution under which a rule's body holds in M (`body`), the head must
//! hold in M, and the instance adds `[[body]] → [[head]]` to the reduct (`formula`).
//! The heads, as clingo means them:
//!
//! - an atom (several for an interval: all of them) must be in M; `not a`, a
//!   comparison, `#true`, `#false` must hold, and add nothing to the reduct;
//! - a disjunction of conditional literals `l1 : c1 ; … ; ln : cn` (also a single
//!   `l : c`) holds when some element instance has its condition and its literal true
//!   in M (a *live* element). clingo's translation gives each element an auxiliary atom
//!   `e` with `B → ∨ e`, `:- e, not c`, `l :- e, c`, `e :- l, c` (as `clingo
//!   --text` shows), so the condition is a precondition of its literal, never derived
//!   by the head: `p : q. q :- p.` has no answer set. In the reduct a head with one
//!   live element is the rule `[[B]] ∧ [[c]] → l`; with several, the auxiliary atoms
//!   are kept (`sat`); a live element that is not an atom makes the reduct's head true;
//! - a choice `l { a1 : c1 ; … } u` (and a head aggregate, whose elements `t : a : c`
//!   count the tuple `t`): each element `a : c` is the choice `{a} :- B, c`, which in
//!   the reduct is `[[B]] ∧ [[c]] → a` when `a` is in M (nothing otherwise); the bounds
//!   are the constraint `:- B, not l { … } u` (clingo's reading), checked in M over the
//!   elements whose literal and condition hold.
//!
//! An instance whose head has a term without a value (undefined arithmetic) does not
//! exist, as in clingo.

use super::body::Ev;
use super::eval::{self, Subst, has_unbound};
use super::formula::F;
use super::ir::{Guard, Head, HeadElem, Lit, LitKind};
use super::{NgError, aggregate};
use aspire_program::Symbol;
use aspire_syntax::ast::{AggregateFunction, Sign};

/// The head of a reduct rule.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum GHead {
    /// All of these atoms (their indices in M).
    Atoms(Vec<u32>),
    /// At least one of these elements: `(condition, atom)`, each with its auxiliary
    /// atom (see the module doc).
    Disj(Vec<(F, u32)>),
}

/// A rule of the reduct: `body → head`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GRule {
    /// The body's formula.
    pub body: F,
    /// The head.
    pub head: GHead,
}

impl Ev<'_> {
    /// Checks the head `h` of an instance whose body holds in M (substitution `s`, body
    /// formula `body`) and adds its reduct rules to `out`. `false` if M violates it.
    pub fn head(
        &mut self,
        h: &Head,
        s: &mut Subst,
        body: &F,
        out: &mut Vec<GRule>,
    ) -> Result<bool, NgError> {
        match h {
            Head::None => Ok(false),
            Head::Lit(l) => self.head_lit(l, s, body, out),
            Head::Disj(elems) => {
                let mut live: Vec<(F, u32)> = Vec::new();
                let mut other_live = false;
                for e in elems {
                    let lit = &e.lit;
                    self.solve(&e.cond, s, &mut |ev, s, parts| {
                        match (&lit.kind, lit.sign) {
                            (LitKind::Atom(a), Sign::Pos) => {
                                let atoms = ev.ground_atoms(a, s)?;
                                if atoms.len() > 1 {
                                    return Err(NgError::unsupported(
                                        "an interval in a disjunctive head",
                                    ));
                                }
                                if let Some(i) = atoms.first().and_then(|&x| ev.m.index(x)) {
                                    let c = F::and(parts.iter().cloned());
                                    if !live.contains(&(c.clone(), i)) {
                                        live.push((c, i));
                                    }
                                }
                            }
                            _ => other_live |= ev.lit_holds(lit, s)?,
                        }
                        Ok(())
                    })?;
                }
                if other_live {
                    return Ok(true);
                }
                match live.len() {
                    0 => Ok(false),
                    1 => {
                        let (c, i) = live.pop().expect("one live element");
                        out.push(GRule {
                            body: F::and([body.clone(), c]),
                            head: GHead::Atoms(vec![i]),
                        });
                        Ok(true)
                    }
                    _ => {
                        out.push(GRule {
                            body: body.clone(),
                            head: GHead::Disj(live),
                        });
                        Ok(true)
                    }
                }
            }
            Head::Choice {
                func,
                left,
                right,
                elems,
            } => self.choice(*func, left, right, elems, s, body, out),
        }
    }

    fn head_lit(
        &mut self,
        l: &Lit,
        s: &mut Subst,
        body: &F,
        out: &mut Vec<GRule>,
    ) -> Result<bool, NgError> {
        let LitKind::Atom(a) = &l.kind else {
            return self.lit_holds(l, s);
        };
        if a.args.iter().any(|t| has_unbound(t, s)) {
            return Err(NgError::unsafe_var(
                a.args
                    .iter()
                    .find(|t| has_unbound(t, s))
                    .map(|t| eval::first_unbound(t, s)),
            ));
        }
        let atoms = self.ground_atoms(a, s)?;
        // A head `not a` is the constraint `:- B, a.`; `not not a` is `:- B, not a.`
        let want = l.sign != Sign::Not;
        if atoms.iter().any(|&x| self.m.contains(x) != want) {
            return Ok(false);
        }
        if l.sign == Sign::Pos && !atoms.is_empty() {
            let idx = atoms.iter().filter_map(|&x| self.m.index(x)).collect();
            out.push(GRule {
                body: body.clone(),
                head: GHead::Atoms(idx),
            });
        }
        Ok(true)
    }

    #[allow(clippy::too_many_arguments)]
    fn choice(
        &mut self,
        func: AggregateFunction,
        left: &Option<Guard>,
        right: &Option<Guard>,
        elems: &[HeadElem],
        s: &mut Subst,
        body: &F,
        out: &mut Vec<GRule>,
    ) -> Result<bool, NgError> {
        let mut tuples: Vec<Symbol> = Vec::new();
        for e in elems {
            let lit = &e.lit.lit;
            let (LitKind::Atom(a), Sign::Pos) = (&lit.kind, lit.sign) else {
                return Err(NgError::unsupported(
                    "a choice element that is not a positive atom",
                ));
            };
            self.solve(&e.lit.cond, s, &mut |ev, s, parts| {
                for x in ev.ground_atoms(a, s)? {
                    let Some(i) = ev.m.index(x) else {
                        continue;
                    };
                    out.push(GRule {
                        body: F::and([body.clone(), F::and(parts.iter().cloned())]),
                        head: GHead::Atoms(vec![i]),
                    });
                    let keys = match &e.tuple {
                        None => vec![ev.tab.tuple(&[x, Symbol::int(0)])],
                        Some(ts) => eval::eval_all(ts, s, ev.tab)
                            .map_err(|v| NgError::unsafe_var(Some(v)))?
                            .into_iter()
                            .map(|vals| ev.tab.tuple(&vals))
                            .collect(),
                    };
                    for k in keys {
                        if !tuples.contains(&k) {
                            tuples.push(k);
                        }
                    }
                }
                Ok(())
            })?;
        }
        if left.is_none() && right.is_none() {
            return Ok(true);
        }
        let value = aggregate::value(func, tuples.iter().copied(), self.tab);
        for (g, is_left) in left
            .iter()
            .map(|g| (g, true))
            .chain(right.iter().map(|g| (g, false)))
        {
            let op = if is_left { g.op.flip() } else { g.op };
            let mut vals = Vec::new();
            eval::eval(&g.term, s, self.tab, &mut vals)
                .map_err(|v| NgError::unsafe_var(Some(v)))?;
            let [b] = vals[..] else {
                return Err(NgError::unsupported(
                    "a bound of a choice without one value",
                ));
            };
            if !aggregate::satisfies(op, aggregate::compare(value, b, self.tab)) {
                return Ok(false);
            }
        }
        Ok(true)
    }
}
