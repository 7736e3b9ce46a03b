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
//! exist, as in clingo; a disjunct's literal without a value drops the whole
//! instance too (`p(0/X) ; q :- X = 0.` has the answer set {}), while a pool makes
//! separate rules first (`p(0/X;1) ; q` keeps `p(1) ; q`).

use super::body::Ev;
use super::eval::{self, Subst, has_unbound};
use super::formula::F;
use super::ir::{CondLit, Guard, Head, HeadElem, Lit, LitKind};
use super::unpool::combinations;
use super::{NgError, aggregate};
use aspire_base::HashSet;
use aspire_program::Symbol;
use aspire_syntax::ast::{AggregateFunction, Sign};

/// The most separate rules one disjunctive head instance may stand for.
pub const MAX_DISJUNCTION_RULES: usize = 10_000;

/// One value of a disjunct: an atom (its index in M, if true), or another literal,
/// true or false in M.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Alt {
    Atom(Option<u32>),
    Holds(bool),
}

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
            Head::Disj(elems) => self.disjunction(elems, s, body, out),
            Head::Choice {
                func,
                left,
                right,
                elems,
            } => self.choice(*func, left, right, elems, s, body, out),
        }
    }

    /// A disjunctive head. A disjunct with several values (an interval) stands for
    /// separate rules, one per combination of values (as a pool does); a disjunct
    /// without a value drops the whole instance.
    fn disjunction(
        &mut self,
        elems: &[CondLit],
        s: &mut Subst,
        body: &F,
        out: &mut Vec<GRule>,
    ) -> Result<bool, NgError> {
        // Each element instance (its condition true in M): its condition's formula
        // and the alternatives of its literal.
        let mut insts: Vec<(F, Vec<Alt>)> = Vec::new();
        let mut undefined = false;
        for e in elems {
            let lit = &e.lit;
            self.solve(&e.cond, s, &mut |ev, s, parts| {
                let alts = match &lit.kind {
                    LitKind::Atom(a) if !a.args.iter().any(|t| has_unbound(t, s)) => {
                        let atoms = ev.ground_atoms(a, s)?;
                        atoms
                            .iter()
                            .map(|&x| match lit.sign {
                                Sign::Pos => Alt::Atom(ev.m.index(x)),
                                Sign::Not => Alt::Holds(!ev.m.contains(x)),
                                Sign::NotNot => Alt::Holds(ev.m.contains(x)),
                            })
                            .collect()
                    }
                    _ => vec![Alt::Holds(ev.lit_holds(lit, s)?)],
                };
                undefined |= alts.is_empty();
                insts.push((F::and(parts.iter().cloned()), alts));
                Ok(())
            })?;
        }
        if undefined {
            return Ok(true);
        }
        let width: usize = insts.iter().map(|(_, a)| a.len()).product();
        if width > MAX_DISJUNCTION_RULES {
            return Err(NgError::unsupported(
                "a disjunctive head with too many interval values",
            ));
        }
        let alts: Vec<Vec<(F, Alt)>> = insts
            .into_iter()
            .map(|(c, alts)| alts.into_iter().map(|a| (c.clone(), a)).collect())
            .collect();
        for combo in combinations(&alts) {
            if combo.iter().any(|(_, a)| *a == Alt::Holds(true)) {
                // A live disjunct that is not an atom: the reduct's head is true.
                continue;
            }
            let mut live: Vec<(F, u32)> = Vec::new();
            let mut seen: HashSet<(F, u32)> = HashSet::default();
            for (c, a) in combo {
                if let Alt::Atom(Some(i)) = a
                    && seen.insert((c.clone(), i))
                {
                    live.push((c, i));
                }
            }
            match live.len() {
                0 => return Ok(false),
                1 => {
                    let (c, i) = live.pop().expect("one live element");
                    out.push(GRule {
                        body: F::and([body.clone(), c]),
                        head: GHead::Atoms(vec![i]),
                    });
                }
                _ => out.push(GRule {
                    body: body.clone(),
                    head: GHead::Disj(live),
                }),
            }
        }
        Ok(true)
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
        // The bounds first: a bound without a value drops the whole instance.
        let mut bounds = Vec::new();
        for (g, is_left) in left
            .iter()
            .map(|g| (g, true))
            .chain(right.iter().map(|g| (g, false)))
        {
            let op = if is_left { g.op.flip() } else { g.op };
            let mut vals = Vec::new();
            eval::eval(&g.term, s, self.tab, &mut vals)
                .map_err(|v| NgError::unsafe_var(Some(v)))?;
            match vals[..] {
                [b] => bounds.push((op, b)),
                [] => return Ok(true),
                _ => {
                    return Err(NgError::unsupported(
                        "a bound of a choice with several values",
                    ));
                }
            }
        }
        let mut tuples: Vec<Symbol> = Vec::new();
        let mut seen: HashSet<Symbol> = HashSet::default();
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
                        if seen.insert(k) {
                            tuples.push(k);
                        }
                    }
                }
                Ok(())
            })?;
        }
        let value = aggregate::value(func, tuples.iter().copied(), self.tab);
        Ok(aggregate::guards_hold(value, &bounds, self.tab))
    }
}
