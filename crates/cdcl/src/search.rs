//! The search loop: a flat priority list in the manner of CaDiCaL's
//! `cdcl_loop_with_inprocessing`.
//!
//! ```text
//! loop {
//!     if propagation finds a conflict      → resolve it (learn + backjump, or flip)
//!     else if a limit is hit               → Unknown
//!     else if restarting()                 → restart()
//!     else if reducing()                   → reduce()
//!     else if an assumption is open        → decide it, or fail with a core
//!     else if a variable is unassigned     → decide()
//!     else if the final checks pass        → Sat
//! }
//! ```
//!
//! **Enumeration floor.** For enumeration without blocking clauses (Gebser, Kaufmann,
//! Neumann, Schaub, "Conflict-driven answer set enumeration", LPNMR 2007; clasp's
//! backtracking enumerator) [`Solver::flip_decision`] undoes the levels from a decision
//! `d` on and asserts `¬d` without reason one level below, which becomes the floor
//! `bt_level`: the subtree under `d` is done, so no backjump and no restart may undo the
//! levels up to the floor. A conflict whose highest level is at or below the floor means
//! that the subtree of that level is exhausted as well: its decision is flipped in turn.
//! Learnt clauses asserting below the floor are asserted at the floor.
//!
//! **Assumptions** are decided first, one per level (MiniSat). A false assumption ends the
//! call with the subset of assumptions responsible (`analyze_final`). Without
//! assumptions the first level is empty: a flipped decision is asserted one level below
//! the flipped one, and it must never land on the root, which outlives the call.

use std::sync::atomic::Ordering;
use std::time::Instant;

use crate::assign::Reason;
use crate::lit::{Lit, Value};
use crate::propagator::{Context, PropId};
use crate::solver::{Conflict, SolveResult, Solver};

impl Solver {
    /// Searches for a model under `assumptions`, from the root.
    ///
    /// On `Sat` the model stays on the trail: read it with [`Solver::value`], then either
    /// call `solve` again, or [`Solver::resume`] after adding clauses or flipping a
    /// decision ([`Solver::flip_decision`]) to enumerate further models.
    pub fn solve(&mut self, assumptions: &[Lit]) -> SolveResult {
        self.stats.solves += 1;
        self.backtrack(0);
        self.bt_level = 0;
        self.assumptions.clear();
        self.assumptions.extend_from_slice(assumptions);
        if self.assumptions.is_empty() {
            // An empty first level, so that enumeration never asserts a flipped decision
            // at the root (where it would outlive this call).
            self.assumptions.push(Lit::UNDEF);
        }
        self.failed.clear();
        self.start_limits();
        for k in 0..self.props.len() {
            self.props[k].scheduled = true;
        }
        if self.unsat || !self.simplify() {
            return SolveResult::Unsat;
        }
        self.init_domain();
        self.search()
    }

    /// Continues the search from the current state (after `Sat` or `Unknown`).
    pub fn resume(&mut self) -> SolveResult {
        self.start_limits();
        if self.unsat {
            return SolveResult::Unsat;
        }
        self.search()
    }

    fn start_limits(&mut self) {
        self.conflicts_at_start = self.stats.conflicts;
        if let Some(t) = self.time_limit {
            self.deadline = Some(Instant::now() + t);
        }
    }

    /// The number of assumption levels (the part of the trail solving may not undo
    /// without re-deciding assumptions); without assumptions, one empty level, above
    /// which enumeration flips decisions.
    pub fn assumption_levels(&self) -> u32 {
        self.assumptions.len() as u32
    }

    /// The current enumeration floor.
    pub fn backtrack_level(&self) -> u32 {
        self.bt_level
    }

    fn search(&mut self) -> SolveResult {
        let mut ticks: u32 = 0;
        loop {
            if self.unsat {
                return SolveResult::Unsat;
            }
            if let Some(conflict) = self.propagate() {
                self.stats.conflicts += 1;
                if !self.resolve_conflict(conflict) {
                    return SolveResult::Unsat;
                }
                continue;
            }
            if cfg!(debug_assertions)
                && self.config.debug_checks
                && let Err(e) = self.check_invariants()
            {
                panic!("invariant violated: {e}");
            }
            ticks = ticks.wrapping_add(1);
            if ticks.is_multiple_of(64) && self.limit_reached() {
                return SolveResult::Unknown;
            }
            if self.restarting() {
                self.restart();
            } else if self.reducing() {
                self.reduce();
            } else if (self.assign.decision_level() as usize) < self.assumptions.len() {
                let a = self.assumptions[self.assign.decision_level() as usize];
                if a == Lit::UNDEF {
                    self.new_level(Lit::UNDEF);
                    continue;
                }
                match self.assign.value(a) {
                    Value::True => self.new_level(Lit::UNDEF),
                    Value::False => {
                        self.analyze_final(a);
                        return SolveResult::Unsat;
                    }
                    Value::Unassigned => self.new_level(a),
                }
            } else if let Some(lit) = self.decide() {
                self.stats.decisions += 1;
                if self.domain.is_some() && self.is_domain_var(lit.var()) {
                    self.stats.domain_decisions += 1;
                }
                self.new_level(lit);
            } else if self.final_check() {
                if self.limit_reached() {
                    return SolveResult::Unknown;
                }
                self.stats.models += 1;
                return SolveResult::Sat;
            }
        }
    }

    fn limit_reached(&self) -> bool {
        if self.interrupt.load(Ordering::Relaxed) {
            return true;
        }
        if let Some(l) = self.conflict_limit
            && self.stats.conflicts - self.conflicts_at_start >= l
        {
            return true;
        }
        if let Some(d) = self.deadline
            && Instant::now() >= d
        {
            return true;
        }
        false
    }

    /// Picks the next decision literal, or `None` if every variable is assigned.
    fn decide(&mut self) -> Option<Lit> {
        if self.domain.is_some() {
            self.sync_domain();
        }
        if self.config.random_decision_freq > 0.0
            && self.rng.unit() < self.config.random_decision_freq
        {
            let r = self.rng.next_u64();
            if let Some(v) = self.heur.random(r)
                && self.assign.is_unassigned(v.pos())
                && self.heur.rank(v) == self.best_open_rank()
            {
                return Some(self.heur.decision_lit(v));
            }
        }
        while let Some(v) = self.heur.pop() {
            if self.assign.is_unassigned(v.pos()) {
                return Some(self.heur.decision_lit(v));
            }
        }
        None
    }

    fn best_open_rank(&self) -> i32 {
        // Only used for random decisions; a linear scan is acceptable there.
        let mut best = i32::MIN;
        for i in 0..self.assign.num_vars() {
            let v = crate::lit::Var::new(i as u32);
            if self.assign.vals[2 * i] == 0 {
                best = best.max(self.heur.rank(v));
            }
        }
        best
    }

    /// Runs the final checks of the propagators on a total assignment. Returns `true`
    /// if it is a model.
    fn final_check(&mut self) -> bool {
        let before = self.assign.trail.len();
        for k in 0..self.prop_order.len() {
            if self.unsat {
                return false;
            }
            let id = self.prop_order[k];
            self.with_propagator(PropId(id), |p, ctx: &mut Context<'_>| p.check(ctx));
            if self.pending_conflict.is_some() || self.assign.trail.len() != before {
                return false;
            }
        }
        !self.unsat && self.props_reschedule.is_empty()
    }

    /// Handles a conflict. Returns `false` if the search is over (unsatisfiable, or the
    /// enumeration exhausted).
    fn resolve_conflict(&mut self, conflict: Conflict) -> bool {
        let mut lits = std::mem::take(&mut self.conflict_buf);
        lits.clear();
        self.conflict_literals(conflict, &mut lits);
        let max_level = lits
            .iter()
            .map(|l| self.assign.level(l.var()))
            .max()
            .unwrap_or(0);
        let result = self.resolve_conflict_lits(&lits, max_level);
        self.conflict_buf = lits;
        result
    }

    fn resolve_conflict_lits(&mut self, lits: &[Lit], max_level: u32) -> bool {
        if max_level == 0 {
            self.unsat = true;
            self.failed.clear();
            return false;
        }
        if max_level <= self.bt_level {
            // The subtree of level `max_level` is exhausted.
            if max_level <= self.assumptions.len() as u32 {
                self.failed.clear();
                return false;
            }
            self.flip_decision(max_level);
            return true;
        }
        if max_level < self.assign.decision_level() {
            self.backtrack(max_level);
        }
        let (bj, glue) = self.analyze(lits);
        self.heur.decay(self.config.var_decay);
        self.restart_update(glue);
        let target = bj.max(self.bt_level);
        self.backtrack(target);
        let learnt = std::mem::take(&mut self.learnt);
        self.stats.learnt_clauses += 1;
        if self.config.occurrence_sign {
            self.heur.count_occurrences(&learnt);
        }
        self.stats.learnt_literals += learnt.len() as u64;
        self.export_learnt(&learnt, glue);
        if learnt.len() == 1 {
            if target == 0 {
                self.assign.assign(learnt[0], Reason::None);
            } else {
                self.pending_units.push(learnt[0]);
                self.assign.assign(learnt[0], Reason::Unit);
            }
        } else {
            let reason = self.store_clause(&learnt, true, glue);
            self.assign.assign(learnt[0], reason);
        }
        self.learnt = learnt;
        true
    }

    /// Enumeration step: undoes the levels from `level` on and asserts the negation of
    /// that level's decision one level below, which becomes the enumeration floor.
    ///
    /// # Preconditions
    /// `assumption_levels() < level <= decision_level()`.
    pub fn flip_decision(&mut self, level: u32) {
        let d = self.assign.decision(level);
        debug_assert!(d != Lit::UNDEF, "flipping a level without a decision");
        self.backtrack(level - 1);
        self.assign.assign(!d, Reason::None);
        self.bt_level = level - 1;
    }

    /// Enumeration step for the last model: flips the deepest decision above the
    /// assumptions. Returns `false` if there is none (the enumeration is exhausted).
    pub fn flip_last_decision(&mut self) -> bool {
        let dl = self.assign.decision_level();
        if dl <= self.assumptions.len() as u32 {
            return false;
        }
        self.flip_decision(dl);
        true
    }

    /// Sets the failed assumptions from the false assumption `a` (MiniSat's
    /// `analyzeFinal`): walks the trail backwards from `¬a` through reasons and collects
    /// the assumptions reached.
    fn analyze_final(&mut self, a: Lit) {
        self.failed.clear();
        self.failed.push(a);
        if self.assign.level(a.var()) == 0 {
            return;
        }
        self.seen[a.var().index()] = 1;
        let start = self.assign.level_start(1);
        let mut buf = std::mem::take(&mut self.reason_buf);
        for i in (start..self.assign.trail.len()).rev() {
            let x = self.assign.trail[i];
            let v = x.var();
            if self.seen[v.index()] == 0 {
                continue;
            }
            self.seen[v.index()] = 0;
            buf.clear();
            if self.reason_literals(x, &mut buf) {
                for &q in &buf {
                    if self.assign.level(q.var()) > 0 {
                        self.seen[q.var().index()] = 1;
                    }
                }
            } else if self.assign.level(v) > 0 {
                // An assumption (the only literals without reason above level 0 here).
                self.failed.push(x);
            }
        }
        self.reason_buf = buf;
        self.failed.sort_unstable();
        self.failed.dedup();
    }
}
