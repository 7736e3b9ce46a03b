//! The live program of a cumulative control: the union of every grounding step's rules
//! minus those a release pruned, the external values, and the kept fact propagation its
//! solvers are built after.
//!
//! A release makes an atom false for good: the rules whose positive body contains it can
//! never fire again and go, the atom leaves the heads it is in (`a ; b :- B.` becomes
//! `b :- B.`; a choice or disjunction left empty goes, or becomes a constraint), and a
//! rule for it added later is taken without it. When the kept fact propagation
//! ([`KeptLayer`]) follows the release (the atom is not true there), the atom's rules are
//! found through its occurrence lists and *retired* in place, not searched for; the
//! retired rules leave `live` when they are more than half of it (and more than 1,024).
//! Otherwise the rules are pruned by one pass over `live`, and the propagation is
//! rebuilt at the next build.
//!
//! Each solver is built from the live program with the rules the values ask for
//! (`True`: a fact, `Free`: a choice, or open without rules, `False`: nothing), after
//! fact propagation ([`KeptLayer::lend`]), in the memory of the one before
//! (`Solver::renew`); the rules propagation leaves unchanged are lent to the build and
//! moved back, not copied.
//!
//! # Invariants
//! - `live` holds exactly the rules, minimize statements and directives of every
//!   grounding step so far, minus the rules pruned by releases (no output table, no
//!   atom names: the control's program keeps those), plus the retired rules
//!   (`retired[r]`), which no solver sees.
//! - `rules_of[a]` is the number of live rules (not retired) whose head contains `a`.
//! - A released atom never appears in a live rule that is not retired (neither head
//!   nor positive body).
//! - When `facts` is not stale, it has taken in every rule of `live`, every external
//!   declaration and value, every release and closed definition (see its module).

use crate::control::Error;
use aspire_base::HashMap;
use aspire_program::propagate::{KeptLayer, LentProgram};
use aspire_program::{Atom, External, ExternalValue, GroundProgram, HeadKind, Rule};
use aspire_solve::Solver;
use std::borrow::Cow;

/// The live program of a cumulative control and what is kept about it (see the module
/// doc).
#[derive(Debug, Default)]
pub(crate) struct Live {
    /// Everything grounded so far minus the pruned rules (no outputs, no names).
    live: GroundProgram,
    /// The number of live rules with each atom in their head.
    rules_of: Vec<u32>,
    /// The current value of each external atom ever declared (never `Release`).
    values: HashMap<Atom, ExternalValue>,
    /// The released atoms (index by atom number).
    released: Vec<bool>,
    /// The solver's fact propagation, kept from one solve call to the next
    /// (`None` until the first plain solver is built).
    facts: Option<KeptLayer>,
    /// The rules of `live` retired by a release while `facts` follows the releases:
    /// they stay in place, out of every solver, until the next compaction.
    retired: Vec<bool>,
    retired_count: usize,
}

impl Live {
    /// An empty live program (with room for atom 0, which no atom has).
    pub(crate) fn new() -> Live {
        let mut l = Live::default();
        l.grow(0);
        l
    }

    fn is_released(&self, a: Atom) -> bool {
        self.released
            .get(a.get() as usize)
            .copied()
            .unwrap_or(false)
    }

    fn grow(&mut self, atom_count: u32) {
        let n = atom_count as usize + 1;
        if self.rules_of.len() < n {
            self.rules_of.resize(n, 0);
            self.released.resize(n, false);
        }
        self.live.atom_count = self.live.atom_count.max(atom_count);
    }

    /// Adds a grounding step (its rules for released atoms are dropped at once), taking
    /// its rules: the control's program keeps everything else of it.
    pub(crate) fn append(&mut self, delta: &mut GroundProgram) {
        self.grow(delta.atom_count);
        for e in &delta.externals {
            if e.value == ExternalValue::Release {
                self.release(e.atom);
            } else if self.is_released(e.atom) {
                continue;
            } else {
                self.values.insert(e.atom, e.value);
                if let Some(f) = &mut self.facts {
                    f.declare(e.atom);
                }
            }
        }
        for r in std::mem::take(&mut delta.rules) {
            if let Some(r) = self.without_released(Cow::Owned(r)) {
                for &h in &r.head {
                    self.rules_of[h.get() as usize] += 1;
                }
                self.live.rules.push(r);
            }
        }
        self.retired.resize(self.live.rules.len(), false);
        if let Some(f) = &mut self.facts {
            f.append(self.rules_of.len(), &self.live.rules);
        }
        let offset = self.live.minimizes.len();
        self.live
            .cr_minimizes
            .extend(delta.cr_minimizes.iter().map(|i| i + offset));
        self.live.minimizes.extend(delta.minimizes.iter().cloned());
        if let Some(p) = &delta.projections {
            self.live.add_projection(p.iter().copied());
        }
        self.live
            .assumptions
            .extend(delta.assumptions.iter().copied());
        self.live
            .heuristics
            .extend(delta.heuristics.iter().cloned());
        self.live.edges.extend(delta.edges.iter().cloned());
    }

    /// The rule with released atoms removed from its head, or `None` when it can never
    /// fire (a released atom in its positive body) or has nothing left to derive. A
    /// rule without released atoms comes back as it is (moved if owned, as a grounding
    /// step's rules are).
    fn without_released(&self, r: Cow<'_, Rule>) -> Option<Rule> {
        if r.body
            .lits()
            .any(|l| l.is_positive() && self.is_released(l.atom()))
        {
            return None;
        }
        if !r.head.iter().any(|&h| self.is_released(h)) {
            return Some(r.into_owned());
        }
        // `a ; b :- B.` with `a` false is `b :- B.`; `{a ; b} :- B.` is `{b} :- B.`;
        // a disjunction left empty is the constraint `:- B.`.
        let head: Vec<Atom> = r
            .head
            .iter()
            .copied()
            .filter(|&h| !self.is_released(h))
            .collect();
        if head.is_empty() && r.kind == HeadKind::Choice {
            return None;
        }
        Some(Rule {
            kind: r.kind,
            head,
            body: r.body.clone(),
        })
    }

    /// Makes `atom` false for good and prunes the live rules that mention it.
    pub(crate) fn release(&mut self, atom: Atom) {
        self.grow(atom.get());
        if self.is_released(atom) {
            return;
        }
        self.released[atom.get() as usize] = true;
        self.values.remove(&atom);
        if let Some(mut f) = self.facts.take_if(|f| f.can_release(atom)) {
            // The fact propagation follows: the atom's rules are found in its
            // occurrence lists, and retired in place.
            for r in f.release(&self.live.rules, atom) {
                let r = r as usize;
                if self.retired[r] {
                    continue;
                }
                for &h in &self.live.rules[r].head {
                    self.rules_of[h.get() as usize] -= 1;
                }
                match self.without_released(Cow::Borrowed(&self.live.rules[r])) {
                    Some(kept) => {
                        for &h in &kept.head {
                            self.rules_of[h.get() as usize] += 1;
                        }
                        self.live.rules[r] = kept;
                        f.changed(&self.live.rules, r, atom);
                    }
                    None => {
                        self.retired[r] = true;
                        self.retired_count += 1;
                        f.retire(&self.live.rules, r);
                    }
                }
            }
            self.facts = Some(f);
            return;
        }
        if let Some(f) = &mut self.facts {
            f.make_stale();
        }
        // In place: the rules before the first one that mentions the atom stay where
        // they are (a released guard's rules are usually the last ones added).
        let mut rules = std::mem::take(&mut self.live.rules);
        let mut r = 0;
        let retired = std::mem::take(&mut self.retired);
        rules.retain_mut(|rule| {
            r += 1;
            if retired[r - 1] {
                return false;
            }
            let touches = rule.head.contains(&atom)
                || rule
                    .body
                    .lits()
                    .any(|l| l.is_positive() && l.atom() == atom);
            if !touches {
                return true;
            }
            for &h in &rule.head {
                self.rules_of[h.get() as usize] -= 1;
            }
            match self.without_released(Cow::Borrowed(rule)) {
                Some(kept) => {
                    for &h in &kept.head {
                        self.rules_of[h.get() as usize] += 1;
                    }
                    *rule = kept;
                    true
                }
                None => false,
            }
        });
        self.live.rules = rules;
        self.retired = vec![false; self.live.rules.len()];
        self.retired_count = 0;
    }

    /// Removes the retired rules from `live` (the fact propagation is rebuilt at the
    /// next solve call).
    fn compact(&mut self) {
        if self.retired_count == 0 {
            return;
        }
        let mut r = 0;
        let retired = std::mem::take(&mut self.retired);
        self.live.rules.retain(|_| {
            r += 1;
            !retired[r - 1]
        });
        self.retired = vec![false; self.live.rules.len()];
        self.retired_count = 0;
        if let Some(f) = &mut self.facts {
            f.make_stale();
        }
    }

    /// Sets the value of an external atom; `false` if it was released.
    pub(crate) fn assign(&mut self, atom: Atom, value: ExternalValue) -> bool {
        if self.is_released(atom) {
            return false;
        }
        if value == ExternalValue::Release {
            self.release(atom);
        } else {
            self.grow(atom.get());
            self.values.insert(atom, value);
            if let Some(f) = &mut self.facts {
                f.declare(atom);
            }
        }
        true
    }

    /// Ends the definition of external `atom` of value `False`: it is a normal atom from
    /// now on (defined by its rules so far, and by any later ones). `false` if it is not
    /// such an external.
    pub(crate) fn close(&mut self, atom: Atom) -> bool {
        if self.values.get(&atom) != Some(&ExternalValue::False) {
            return false;
        }
        self.values.remove(&atom);
        if let Some(f) = &mut self.facts {
            f.close(&self.live.rules, atom);
        }
        true
    }

    /// A new solver for the live program (in the memory of the one before), with the
    /// time limit of each call.
    pub(crate) fn synced<'s>(
        &mut self,
        solver: &'s mut Option<Solver>,
        config: &aspire_solve::SolveConfig,
        time_limit: Option<std::time::Duration>,
    ) -> Result<&'s mut Solver, Error> {
        let old = solver.take();
        *solver = Some(self.solver(config, old)?);
        let s = solver.as_mut().expect("sync leaves a solver");
        s.set_time_limit(time_limit);
        Ok(s)
    }

    /// The current values of the externals, by atom.
    fn sorted_values(&self) -> Vec<External> {
        let mut externals: Vec<External> = self
            .values
            .iter()
            .map(|(&atom, &value)| External { atom, value })
            .collect();
        externals.sort_by_key(|e| e.atom);
        externals
    }

    /// A plain solver for the live program with the externals' current values: built
    /// from the live program with the rules of the values, after fact propagation (see
    /// `aspire_program::propagate`: rules over atoms that ended up without
    /// rules, literals of atoms that became facts). A solver made before (`old`)
    /// lends the new one its memory.
    pub(crate) fn solver(
        &mut self,
        config: &aspire_solve::SolveConfig,
        old: Option<Solver>,
    ) -> Result<Solver, Error> {
        let lent = self.lend();
        let result = match old {
            Some(old) => Solver::renew(&lent.program, config, old),
            None => Solver::new(&lent.program, config),
        };
        lent.give_back(&mut self.live);
        result.map_err(|e| Error::Solve(e.to_string()))
    }

    /// The program a plain solver is built from, its unchanged parts lent by `live`.
    fn lend(&mut self) -> LentProgram {
        self.prepare();
        let values = self.sorted_values();
        let facts = self.facts.as_ref().expect("prepared");
        facts.lend(&mut self.live, &self.retired, &values, &self.rules_of)
    }

    /// Brings the plain solver's fact propagation up to date (built, or rebuilt when
    /// stale), so that the next solve call only adds the values.
    pub(crate) fn prepare(&mut self) {
        // Retired rules are dropped once they are more than half of the rules (the
        // propagation is rebuilt then).
        if self.retired_count > 1024 && 2 * self.retired_count > self.live.rules.len() {
            self.compact();
        }
        let facts = self.facts.get_or_insert_with(KeptLayer::new);
        if facts.is_stale() {
            let mut external = vec![false; self.rules_of.len()];
            for &a in self.values.keys() {
                external[a.get() as usize] = true;
            }
            facts.rebuild(
                self.rules_of.len(),
                &self.live.rules,
                &self.retired,
                &external,
            );
        }
        facts.sift();
    }

    /// The number of live rules (for statistics).
    pub(crate) fn live_rules(&self) -> usize {
        self.live.rules.len() - self.retired_count
    }
}

#[cfg(test)]
mod tests;
