//! Simplification at the root: satisfied clauses and constraints go, false literals
//! leave the clauses, weight constraints are normalised again.
//!
//! After new facts at the root (level 0), MiniSat's `simplify` (Eén & Sörensson 2003)
//! deletes the clauses they satisfy and CaDiCaL's `elim`-free "subsume/strengthen on
//! units" removes the literals they falsify. This module does both for binary and long
//! clauses, and rebuilds every weight constraint that a new root literal touches from its
//! unassigned literals through `pb.rs` (the others have none assigned), so that a
//! reified constraint whose reification literal became fixed (the usual fate of the
//! count bodies of `1 { … } 1` choices, fixed by their integrity constraints) turns
//! into its plain form, and small cardinality constraints become
//! clauses. A translated answer set program shrinks to about what clasp's
//! preprocessing hands to its search.
//!
//! The passes cost the size of the formula. After the first one, they wait until the
//! search has propagated as many literals as the formula holds since the last pass
//! (MiniSat's `simpDB_props`): an optimising call that solves a large program many
//! times, each call fixing a few more literals at the root, would otherwise pass over
//! every clause at every call, and those passes can outweigh the search.
//!
//! # Preconditions and postconditions
//! Called at decision level 0 (it backtracks there); afterwards the root is propagated,
//! and, if the passes ran, no stored clause or constraint contains a literal assigned at
//! the root and every root literal has no reason. Without them, root literals keep
//! their reasons (a clause that is one is never deleted, see `reduce.rs`) and clauses
//! their false literals; level-0 literals are never resolved in analysis either way.
//! Propagator state is untouched.

use crate::lit::Lit;
use crate::solver::Solver;

impl Solver {
    /// Simplifies the formula with the root assignment (see the module documentation).
    /// Cheap when nothing new is fixed at the root. Returns `false` if the formula is
    /// unsatisfiable.
    pub fn simplify(&mut self) -> bool {
        self.backtrack(0);
        for round in 0..4 {
            if self.unsat {
                return false;
            }
            if self.propagate().is_some() {
                self.unsat = true;
                return false;
            }
            if self.assign.trail.len() == self.simplified_trail {
                return true;
            }
            // Within a call the rounds go on to the fixpoint.
            if round == 0
                && self.stats.simplifications > 0
                && self.stats.propagations < self.simplify_at_propagations
            {
                return true;
            }
            self.stats.simplifications += 1;
            self.clear_root_reasons();
            self.simplify_binaries();
            self.simplify_long();
            let from = self.simplified_trail;
            self.simplified_trail = self.assign.trail.len();
            if !self.simplify_weights(from) {
                self.unsat = true;
                return false;
            }
            // The next passes wait for as many propagations as the formula's size.
            self.simplify_at_propagations =
                self.stats.propagations + self.arena.size() as u64 + 2 * self.num_binary as u64;
        }
        // Four rounds without a fixpoint: the rest waits for the next call.
        if self.propagate().is_some() {
            self.unsat = true;
            return false;
        }
        true
    }

    /// Drops binary clauses with a literal fixed at the root (they are satisfied: a
    /// false literal would have implied the other one).
    fn simplify_binaries(&mut self) {
        let mut count = 0;
        for code in 0..self.bins.len() {
            let p = Lit::from_code(code as u32);
            if !self.assign.is_unassigned(p) {
                self.bins[code] = Vec::new();
                continue;
            }
            let vals = &self.assign.vals;
            self.bins[code].retain(|q| vals[q.code()] == 0);
            count += self.bins[code].len();
        }
        self.num_binary = count / 2;
    }

    /// Deletes satisfied long clauses and re-stores those with false literals without
    /// them (as binary clauses when two literals remain).
    fn simplify_long(&mut self) {
        let refs: Vec<_> = self.arena.refs().collect();
        let mut buf: Vec<Lit> = Vec::new();
        let mut changed = false;
        for cr in refs {
            if self.arena.is_garbage(cr) {
                continue;
            }
            let lits = self.arena.lits(cr);
            if lits.iter().any(|&l| self.assign.is_true(l)) {
                self.delete_clause(cr);
                changed = true;
                continue;
            }
            if lits.iter().all(|&l| self.assign.is_unassigned(l)) {
                continue;
            }
            buf.clear();
            buf.extend(
                lits.iter()
                    .copied()
                    .filter(|&l| self.assign.is_unassigned(l)),
            );
            debug_assert!(buf.len() >= 2, "root propagation leaves no unit clause");
            let learnt = self.arena.is_learnt(cr);
            let glue = self.arena.glue(cr).min(buf.len() as u32);
            self.delete_clause(cr);
            self.store_clause(&buf, learnt, glue);
            changed = true;
        }
        if changed {
            self.flush_watches();
            let arena = &self.arena;
            self.learnts.retain(|&cr| !arena.is_garbage(cr));
            if self.arena.garbage_words as f64 > self.config.gc_fraction * self.arena.size() as f64
            {
                self.collect_garbage();
            }
        }
    }

    fn delete_clause(&mut self, cr: crate::clause::ClauseRef) {
        if !self.arena.is_learnt(cr) {
            self.num_long -= 1;
        }
        self.arena.set_garbage(cr);
    }

    /// Rebuilds every weight constraint with a literal fixed at the root at trail
    /// positions `from..` from its unassigned literals. Returns `false` on a conflict at
    /// the root.
    fn simplify_weights(&mut self, from: usize) -> bool {
        if self.weights.live == 0 {
            return true;
        }
        let fixed: Vec<Lit> = self.assign.trail[from..].to_vec();
        let old = self.weights.take_touched(&fixed);
        let mut ok = true;
        let temporary = self.weights.temporary;
        for (lits, bound, temp) in old {
            self.weights.temporary = temp;
            let mut k = bound as i128;
            let mut terms = Vec::with_capacity(lits.len());
            for (l, w) in lits {
                if self.assign.is_true(l) {
                    k -= w as i128;
                } else if self.assign.is_unassigned(l) {
                    terms.push((l, w as i128));
                }
            }
            if ok && !self.add_pb(terms, k) {
                ok = false;
            }
        }
        self.weights.temporary = temporary;
        ok
    }
}
