//! Cumulative multi-shot solving: every solve call sees the union of everything grounded
//! so far, with externals as switches and released externals as retracted guards.
//!
//! # The idea
//! clingo's multi-shot semantics forbids a later step to add rules for an atom that an
//! earlier step defined (unless it is still external), and keeps one solver whose
//! learnt clauses stay valid because definitions never grow. A reasoning loop such as
//! the AIA agent's needs the opposite: each step adds rules for atoms of earlier steps
//! (`occurs(A, I)` of a new plan, `impossible(A, I)`), and retracts the rules of the
//! step before. In *cumulative* mode ([`Control::set_cumulative`]) the engine gives
//! this semantics:
//!
//! > the program of a solve call is the union of all ground rules produced so far,
//! > except the rules that need a released external, plus for each external atom the
//! > rule its value asks for (`True`: a fact, `Free`: a choice, `False`: nothing).
//!
//! An external is therefore two things at once: a declaration that makes the atom
//! known to the grounder early (so that rules over it are instantiated and `not a` is
//! not simplified away, even if `a` only gets rules in a later step: "open" atoms), and
//! a switch (`True` turns a guard on). Releasing an external makes it false for good:
//! the rules whose positive body contains it are dropped (they can never fire again),
//! and so are rules for it added later.
//!
//! # Solving
//! Since definitions grow between steps, the completion of a solver built for an
//! earlier step is not that of the current program: a fresh solver is built from the
//! live program (the union minus the pruned rules) at every solve call. Nothing learnt
//! is kept, but what a release pruned is gone from the solver. The fact propagation the
//! solver's program goes through is kept from call to call (`aspire_program::propagate::KeptLayer`): what holds
//! whatever the externals' values follows each step and release, and each call
//! propagates only its values on a copy. A release then *retires* the released atom's
//! rules in place (found through the propagation's occurrence lists, not by a scan),
//! and the retired rules leave `live` when they are more than half of it (and more
//! than 1,024).
//!
//! Each solver is built in the memory of the one before (`Solver::renew`), and the
//! session's program keeps no copy of the rules: `live` has them.
//!
//! # Lending the solving half
//! [`Control::lend_solver`] moves `Cumulative` and the solver out of the session into a
//! [`LentSolver`], which solves the live program as it is; meanwhile the session can
//! ground (another thread can, holding the session), and what it grounds is held back,
//! out of the program, the atoms by symbol and `live`, until
//! [`Control::restore_solver`] and [`Control::absorb`]. Solving and setting externals
//! need the half and are refused until it is back (`Error::Lent`). The AIA agent
//! grounds its next time step this way while a step solves.
//!
//! Why not one solver that grows with the program (activation literals on the support
//! clauses and the unfounded-set check of every atom that may still get rules, retired
//! and renewed at each step, as incremental SAT withdraws clauses)? It would keep the
//! clauses and weight constraints of pruned rules (satisfied at the root, but not
//! deleted, and still propagating), fix nothing at the root about an atom that may get
//! rules, and rebuild its unfounded-set check at every step: on the AIA agent's steps,
//! where each release prunes the rules of the step before, it was slower than a
//! rebuild on every scenario.
//!
//! # Invariants
//! - `live` holds exactly the rules, minimize statements and directives of every
//!   grounding step so far, minus the rules pruned by releases (no output table, no
//!   atom names: the session's `program` keeps those), plus the retired rules
//!   (`retired[r]`), which no solver sees.
//! - `rules_of[a]` is the number of live rules (not retired) whose head contains `a`.
//! - A released atom never appears in a live rule that is not retired (neither head
//!   nor positive body).
//! - When `facts` is not stale, it has taken in every rule of `live`, every external
//!   declaration and value, every release and closed definition (see its module).

use crate::control::{Control, Error};
use aspire_base::HashMap;
use aspire_program::propagate::{KeptLayer, LentProgram};
use aspire_program::{Atom, External, ExternalValue, GroundProgram, HeadKind, Rule};
use aspire_solve::Solver;
use std::borrow::Cow;

/// The state of a cumulative session.
#[derive(Debug, Default)]
pub(crate) struct Cumulative {
    /// Everything grounded so far minus the pruned rules (no outputs, no names).
    live: GroundProgram,
    /// The number of live rules with each atom in their head.
    rules_of: Vec<u32>,
    /// The current value of each external atom ever declared (never `Release`).
    values: HashMap<Atom, ExternalValue>,
    /// The released atoms (index by atom number).
    released: Vec<bool>,
    /// The time the last solver construction took.
    pub(crate) build_time: std::time::Duration,
    /// The solver's fact propagation, kept from one solve call to the next
    /// (`None` until the first plain solver is built).
    facts: Option<KeptLayer>,
    /// The rules of `live` retired by a release while `facts` follows the session:
    /// they stay in place, out of every solver, until the next compaction.
    retired: Vec<bool>,
    retired_count: usize,
}

impl Cumulative {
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
    /// its rules: the session's program keeps everything else of it.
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
        let start = std::time::Instant::now();
        let lent = self.lend();
        let result = match old {
            Some(old) => Solver::renew(&lent.program, config, old),
            None => Solver::new(&lent.program, config),
        };
        lent.give_back(&mut self.live);
        self.build_time = start.elapsed();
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

    /// The live rules that are not retired.
    fn live_rules_owned(mut self) -> Vec<Rule> {
        self.compact();
        self.live.rules
    }

    /// The number of live rules (for statistics).
    pub(crate) fn live_rules(&self) -> usize {
        self.live.rules.len() - self.retired_count
    }
}

/// The solving half of a cumulative session, lent by [`Control::lend_solver`].
#[derive(Debug)]
pub struct LentSolver {
    cumulative: Cumulative,
    solver: Option<Solver>,
    config: aspire_solve::SolveConfig,
    time_limit: Option<std::time::Duration>,
}

impl LentSolver {
    /// Solves the session's program as it was when lent (as [`Control::solve`] would
    /// then), under `assumptions`; `on_model` sees each model and returns `false` to
    /// stop.
    pub fn solve(
        &mut self,
        assumptions: &[aspire_program::AtomLit],
        on_model: &mut dyn FnMut(&aspire_solve::Model) -> bool,
    ) -> Result<aspire_solve::SolveSummary, Error> {
        let s = self
            .cumulative
            .synced(&mut self.solver, &self.config, self.time_limit)?;
        Ok(s.solve(assumptions, on_model))
    }
}

impl Control {
    /// Switches cumulative multi-shot mode on (see the module documentation): each solve
    /// call builds a fresh solver from the union of all grounding steps so far, minus the
    /// rules of released externals, with external atoms as switches. Call it before the
    /// first `ground`. Ignored while the solving half is lent ([`Control::lend_solver`]).
    pub fn set_cumulative(&mut self, on: bool) {
        if self.lent {
            return;
        }
        if let Some(c) = self.cumulative.take() {
            // The program has its rules back (the pruned ones are gone for good).
            self.program.rules = c.live_rules_owned();
        }
        self.cumulative = on.then(|| {
            let mut c = Cumulative::default();
            c.append(&mut self.program);
            c
        });
        self.solver = None;
    }

    /// Declares, in cumulative mode, that the external atom `atom` (of value `False`)
    /// gets no more rules: from now on it is a normal atom defined by its rules. This
    /// changes no answer set (an external of value `False` is defined by its rules
    /// anyway), but the kept fact propagation can then count it false when it has no
    /// rule. A later rule for it is still taken. Returns `false` if the symbol is not
    /// such an external (outside cumulative mode: always).
    pub fn close_external(&mut self, atom: aspire_program::Symbol) -> bool {
        self.absorb();
        let Some(a) = self.atom_of(atom) else {
            return false;
        };
        self.cumulative.as_mut().is_some_and(|c| c.close(a))
    }

    /// Whether cumulative mode is on.
    pub fn is_cumulative(&self) -> bool {
        self.cumulative.is_some() || self.lent
    }

    /// Lends the solving half of a cumulative session (the live program, the kept fact
    /// propagation, the solver), so that the session can ground further parts — in
    /// another thread, say — while the half solves the program as it is now. Until
    /// [`Control::restore_solver`] the session solves nothing and changes no external
    /// (`Error::Lent`), and what it grounds is held back, out of the program and of the
    /// atoms by symbol; the models the half finds are read through the session once
    /// the half is back (the held steps are not part of them until
    /// [`Control::absorb`]). The AIA agent grounds a time step ahead this way while it
    /// solves.
    pub fn lend_solver(&mut self) -> Result<LentSolver, Error> {
        if self.lent {
            return Err(Error::Lent);
        }
        self.no_cr_subset()?;
        self.absorb();
        let Some(cumulative) = self.cumulative.take() else {
            return Err(Error::Solve(
                "only a cumulative session lends its solver".into(),
            ));
        };
        self.lent = true;
        Ok(LentSolver {
            cumulative,
            solver: self.solver.take(),
            config: self.options.solve.clone(),
            time_limit: self.time_limit,
        })
    }

    /// Cumulative mode's solve calls minimise CR-rule applications by cost only.
    pub(crate) fn no_cr_subset(&self) -> Result<(), Error> {
        if self.options.cr_subset {
            return Err(Error::Solve(
                "cumulative mode does not support --cr-mode=subset".into(),
            ));
        }
        Ok(())
    }

    /// Puts back the solving half lent by [`Control::lend_solver`] (with the solver it
    /// built); the steps grounded meanwhile stay held until [`Control::absorb`].
    pub fn restore_solver(&mut self, half: LentSolver) {
        self.cumulative = Some(half.cumulative);
        self.solver = half.solver;
        self.lent = false;
    }

    /// Releases an external atom for good (by symbol): it is false from now on. In
    /// cumulative mode the rules that need it are dropped. Returns `false` if the
    /// symbol is not a ground atom of the program.
    pub fn release_external(&mut self, atom: aspire_program::Symbol) -> Result<bool, Error> {
        self.assign_external(atom, ExternalValue::Release)
    }

    /// Does, in cumulative mode with plain solvers, the part of the next solve call's
    /// work that later grounding steps and value changes do not undo: the fact
    /// propagation kept from call to call (see the `cumulative` module). A caller
    /// with time to spare (a thread preparing a session) calls it after grounding;
    /// elsewhere it does nothing.
    pub fn prepare_solve(&mut self) {
        if let Some(c) = &mut self.cumulative {
            c.prepare();
        }
    }

    /// How long the solver construction of the last cumulative solve call took (zero
    /// outside cumulative mode).
    pub fn solver_build_time(&self) -> std::time::Duration {
        self.cumulative
            .as_ref()
            .map(|c| c.build_time)
            .unwrap_or_default()
    }

    /// The number of rules a cumulative solve call would see (all rules otherwise).
    pub fn live_rules(&self) -> usize {
        match &self.cumulative {
            Some(c) => c.live_rules(),
            None => self.program.rules.len(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aspire_program::propagate::{propagate, without_rules};
    use aspire_program::{AtomLit, Body, WeightedLit};

    /// Whether the body of `r` is a plain conjunction.
    fn normal(r: &Rule) -> bool {
        matches!(r.body, Body::Normal(_))
    }

    fn atom(i: u32) -> Atom {
        Atom::new(i)
    }

    /// `1 :- 2.  3 :- not 2.  2 ; 3 :- 1.` with `#external 2. [true]`.
    fn guarded() -> GroundProgram {
        let mut p = GroundProgram::new();
        p.atom_count = 3;
        p.rules.push(Rule::normal(atom(1), vec![atom(2).pos()]));
        p.rules.push(Rule::normal(atom(3), vec![atom(2).neg()]));
        p.rules.push(Rule::disjunctive(
            vec![atom(2), atom(3)],
            vec![atom(1).pos()],
        ));
        p.externals.push(External {
            atom: atom(2),
            value: ExternalValue::True,
        });
        p
    }

    #[test]
    fn release_prunes_rules_that_need_the_atom() {
        let mut c = Cumulative::default();
        c.append(&mut guarded());
        assert_eq!(c.live_rules(), 3);
        c.release(atom(2));
        // `1 :- 2.` is gone, `3 :- not 2.` stays, `2 ; 3 :- 1.` is `3 :- 1.`.
        assert_eq!(c.live_rules(), 2);
        assert!(c.live.rules.iter().all(normal));
        assert!(c.live.rules.iter().all(|r| !r.head.contains(&atom(2))));
        assert_eq!(c.rules_of[3], 2);
        assert_eq!(c.rules_of[1], 0);
        assert!(!c.assign(atom(2), ExternalValue::True));
    }

    /// A small deterministic generator (SplitMix64).
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }
        fn below(&mut self, n: u64) -> u64 {
            self.next() % n
        }
    }

    /// A random program over `n` atoms (the generator of `aspire_program`'s propagation
    /// test): facts, normal, choice, disjunctive and weight
    /// rules, constraints, and externals of every value.
    fn random_program(rng: &mut Rng, n: u32) -> GroundProgram {
        let mut p = GroundProgram::new();
        let atoms: Vec<Atom> = (0..n).map(|_| p.new_atom()).collect();
        let pick = |rng: &mut Rng| atoms[rng.below(n as u64) as usize];
        let body = |rng: &mut Rng| -> Vec<AtomLit> {
            (0..rng.below(3))
                .map(|_| {
                    let a = pick(rng);
                    if rng.below(3) == 0 { a.neg() } else { a.pos() }
                })
                .collect()
        };
        for _ in 0..rng.below(3 * n as u64) + 1 {
            match rng.below(12) {
                0..=1 => p.add_fact(pick(rng)),
                2..=5 => {
                    let (h, b) = (pick(rng), body(rng));
                    p.add_normal(h, b);
                }
                6 => {
                    let (h, b) = (vec![pick(rng), pick(rng)], body(rng));
                    p.add_choice(h, b);
                }
                7 => {
                    let (h, b) = (vec![pick(rng), pick(rng)], body(rng));
                    p.add_rule(Rule::disjunctive(h, b));
                }
                8 => {
                    let b = body(rng);
                    if !b.is_empty() {
                        p.add_constraint(b);
                    }
                }
                9 => {
                    let h = pick(rng);
                    let lits: Vec<WeightedLit> = body(rng)
                        .into_iter()
                        .map(|lit| WeightedLit {
                            lit,
                            weight: rng.below(3) as i64 + 1,
                        })
                        .collect();
                    let bound = rng.below(4) as i64;
                    p.add_rule(Rule {
                        kind: HeadKind::Disjunctive,
                        head: vec![h],
                        body: Body::Weight { bound, lits },
                    });
                }
                _ => {
                    let value = [
                        ExternalValue::True,
                        ExternalValue::False,
                        ExternalValue::Free,
                    ][rng.below(3) as usize];
                    p.add_external(pick(rng), value);
                }
            }
        }
        p
    }

    /// The program a plain solver is built from, computed from scratch: the live
    /// rules (the retired ones out) and the values' rules, after `simplify::propagate`.
    fn from_scratch(c: &Cumulative) -> GroundProgram {
        let mut p = without_rules(&c.live);
        p.rules = c
            .live
            .rules
            .iter()
            .zip(&c.retired)
            .filter(|(_, retired)| !**retired)
            .map(|(r, _)| r.clone())
            .collect();
        for External { atom: a, value: v } in c.sorted_values() {
            match v {
                ExternalValue::True => p.rules.push(Rule::fact(a)),
                ExternalValue::Free if c.rules_of[a.get() as usize] == 0 => {
                    p.externals.push(External { atom: a, value: v })
                }
                ExternalValue::Free => p.rules.push(Rule::choice(vec![a], Vec::new())),
                ExternalValue::False | ExternalValue::Release => {}
            }
        }
        propagate(&p).into_owned()
    }

    /// `p` with its rules as a set (sorted, without repeats): which rule of an atom
    /// made it true, and so where its fact is, depends on the order of propagation.
    fn normalised(mut p: GroundProgram) -> GroundProgram {
        p.rules.sort_by_cached_key(|r| format!("{r:?}"));
        p.rules.dedup();
        p
    }

    /// The program a plain solver would be built from, copied; the live program must
    /// be the same after the loan.
    fn solver_program(c: &mut Cumulative) -> GroundProgram {
        let before = c.live.clone();
        let lent = c.lend();
        let program = lent.program.clone();
        lent.give_back(&mut c.live);
        assert_eq!(c.live, before, "the loan changed the live program");
        program
    }

    /// A random grounding step over atoms `1..=n` (`simplify`'s random programs:
    /// rules of every kind, externals of every value) with some releases.
    fn random_step(rng: &mut Rng, n: u32) -> GroundProgram {
        let mut p = random_program(rng, n);
        for _ in 0..rng.below(2) {
            p.add_external(atom(1 + rng.below(n as u64) as u32), ExternalValue::Release);
        }
        p
    }

    #[test]
    fn the_kept_propagation_equals_one_from_scratch() {
        let mut rng = Rng(11);
        // Per kind of session (closed, open): solve calls after the first, rebuilds
        // after the first.
        let (mut later, mut extra) = ([0u32; 2], [0u32; 2]);
        for session in 0..3000 {
            let mut solves = 0;
            let mut c = Cumulative::default();
            let mut log: Vec<String> = Vec::new();
            let mut n = 2 + rng.below(4) as u32;
            let open = session % 2 == 0;
            for step in 0..1 + rng.below(8) {
                if rng.below(3) == 0 {
                    n += 1 + rng.below(3) as u32;
                }
                let mut st = random_step(&mut rng, n);
                if step == 0 && open {
                    // Every atom external from the start, as in the agent's sessions:
                    // the kept propagation follows without rebuilds but for releases.
                    st.atom_count = n + 24;
                    for a in 1..=n + 24 {
                        st.add_external(atom(a), ExternalValue::False);
                    }
                }
                log.push(format!("append {:?} ext {:?}", st.rules, st.externals));
                c.append(&mut st);
                for _ in 0..rng.below(3) {
                    let a = atom(1 + rng.below(n as u64) as u32);
                    let v = [
                        ExternalValue::Release,
                        ExternalValue::True,
                        ExternalValue::Free,
                        ExternalValue::False,
                    ][rng.below(4) as usize];
                    log.push(format!("assign {a:?} {v:?}"));
                    c.assign(a, v);
                }
                if rng.below(3) > 0 {
                    let got = normalised(solver_program(&mut c));
                    let want = normalised(from_scratch(&c));
                    assert_eq!(
                        got,
                        want,
                        "session {session}, step {step}: {:?}\n{}",
                        c.live,
                        log.join("\n")
                    );
                    log.push("solve".into());
                    solves += 1;
                }
            }
            if solves > 0 {
                let rebuilds = c.facts.as_ref().map_or(0, |f| f.rebuilds());
                later[usize::from(open)] += solves - 1;
                extra[usize::from(open)] += rebuilds - 1;
            }
        }
        println!("(closed, open) sessions: {extra:?} rebuilds in {later:?} later solve calls");
        // Where every atom is external, only a release of a true atom rebuilds.
        assert!(
            2 * extra[1] < later[1],
            "{extra:?} rebuilds in {later:?} later solve calls"
        );
    }

    #[test]
    fn a_release_retires_rules_in_place_when_propagation_follows() {
        let mut c = Cumulative::default();
        c.append(&mut guarded());
        // The first solver program builds the kept propagation.
        assert_eq!(
            normalised(solver_program(&mut c)),
            normalised(from_scratch(&c))
        );
        c.release(atom(2));
        assert_eq!(c.live_rules(), 2);
        assert_eq!(c.live.rules.len(), 3, "retired in place");
        assert_eq!(c.retired, [true, false, false]);
        // `3 :- not 2.` is the fact `3.`; `3 :- 1.` has a body without rules.
        let q = solver_program(&mut c);
        assert_eq!(normalised(q.clone()), normalised(from_scratch(&c)));
        assert_eq!(q.rules, vec![Rule::fact(atom(3))]);
        assert_eq!(c.facts.as_ref().map(|f| f.rebuilds()), Some(1));
    }
}
