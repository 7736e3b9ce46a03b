//! A branch-and-bound bound shared by the threads of a compete portfolio.
//!
//! In clasp's parallel optimisation (Gebser, Kaufmann, Schaub, "Multi-threaded ASP
//! solving with clasp", TPLP 2012, §3.3) the threads share one minimize constraint's
//! bound: a model found by any thread tightens the bound of all, each picking the new
//! bound up when it next integrates, so no thread spends time on models that another
//! has already beaten. Here the coordinator of a race publishes the cost of every model
//! it passes on ([`SharedBound::offer`]), and each thread's core carries one extra
//! minimize constraint, a [`SharedBoundProp`]: clasp's branch-and-bound propagation
//! (the crate's `MinimizeProp`, reused whole) under the bound "cost < best published",
//! which it re-reads whenever the published version moved (one atomic load per
//! propagation; every propagator runs again after each backtrack, so a new bound is
//! in force at the latest after the next backjump or restart).
//!
//! Soundness: the extra constraint holds only under its own activation literal, which
//! the thread assumes for this call alone and every explanation contains, so clauses
//! learnt from a borrowed bound never outlive the call (the literal is fixed false at
//! its end, as the optimiser retires its own bounds). A thread that exhausts its search
//! under a borrowed bound has proved that no model beats the best one passed on, which
//! is then optimal (the coordinator publishes only models it passed on, after passing
//! them on).
//!
//! On only for model-guided optimisation (`--opt-strategy=bb`) in `opt` mode: the
//! core-guided strategy keeps no upper bound in its core phases.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use aspire_cdcl::{Assignment, Context, Lit, PropId, Propagator};

use crate::minimize::MinimizeProp;
use crate::solver::Solver;

/// The best cost published in a race, and how often it changed.
#[derive(Debug, Default)]
pub(crate) struct SharedBound {
    version: AtomicU64,
    best: Mutex<Option<Vec<i64>>>,
}

impl SharedBound {
    /// Publishes `costs` if they beat the best so far (lexicographically).
    pub(crate) fn offer(&self, costs: &[i64]) {
        let Ok(mut best) = self.best.lock() else {
            return;
        };
        if best.as_deref().is_none_or(|b| costs < b) {
            *best = Some(costs.to_vec());
            self.version.fetch_add(1, Ordering::Release);
        }
    }
}

/// A minimize constraint under the bound a [`SharedBound`] publishes.
pub(crate) struct SharedBoundProp {
    inner: MinimizeProp,
    shared: Arc<SharedBound>,
    /// The version of the bound in `inner`.
    seen: u64,
    /// The objective's offsets per level, to turn costs into search weights.
    offsets: Vec<i64>,
}

impl SharedBoundProp {
    /// Picks up a newer published bound.
    fn refresh(&mut self) {
        let v = self.shared.version.load(Ordering::Acquire);
        if v == self.seen {
            return;
        }
        let Ok(best) = self.shared.best.lock() else {
            return;
        };
        self.seen = v;
        if let Some(c) = best.as_ref() {
            let mut b: Vec<i64> = c.iter().zip(&self.offsets).map(|(c, o)| c - o).collect();
            b.resize(self.offsets.len(), i64::MAX / 4);
            self.inner.bound = Some((b, true));
        }
    }
}

impl Propagator for SharedBoundProp {
    fn priority(&self) -> u32 {
        self.inner.priority()
    }
    fn attach(&mut self, ctx: &mut Context<'_>) {
        self.inner.attach(ctx);
    }
    fn notify(&mut self, lit: Lit, data: u32) -> bool {
        self.refresh();
        self.inner.notify(lit, data)
    }
    fn propagate(&mut self, ctx: &mut Context<'_>) {
        self.refresh();
        self.inner.propagate(ctx);
    }
    fn explain(&mut self, lit: Lit, data: u32, assignment: &Assignment, out: &mut Vec<Lit>) {
        self.inner.explain(lit, data, assignment, out);
    }
    fn undo(&mut self, assignment: &Assignment, level: u32) {
        self.inner.undo(assignment, level);
    }
}

/// What a thread added to take part in a shared bound, to be taken away after the call.
pub(crate) struct Attached {
    id: PropId,
    act: Lit,
}

impl Solver {
    /// Attaches the shared bound `shared` to this thread for one call: a minimize
    /// constraint over the objective under a fresh activation literal, which the call
    /// assumes.
    pub(crate) fn attach_shared_bound(&mut self, shared: &Arc<SharedBound>) -> Attached {
        let act = self.sat.new_var().pos();
        // A variable of this thread alone (see `exchange::shares_clauses`).
        self.opt_vars = true;
        let mut inner = MinimizeProp::new(&self.objective);
        inner.set_act(act);
        let offsets = self.objective.levels.iter().map(|l| l.offset).collect();
        let id = self.sat.add_propagator(Box::new(SharedBoundProp {
            inner,
            shared: shared.clone(),
            seen: 0,
            offsets,
        }));
        self.sat.watch_for(id, act, u32::MAX);
        self.program_assumptions.push(act);
        Attached { id, act }
    }

    /// Takes away what [`Solver::attach_shared_bound`] added; the activation literal
    /// is fixed false, which retires every clause learnt from the borrowed bounds.
    pub(crate) fn detach_shared_bound(&mut self, a: Attached) {
        if let Some(i) = self.program_assumptions.iter().rposition(|&l| l == a.act) {
            self.program_assumptions.remove(i);
        }
        self.sat.remove_propagator(a.id);
        self.sat.add_clause(&[!a.act]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{OptMode, OptStrategy, Satisfiability, SolveConfig};
    use aspire_program::{GroundProgram, WeightedLit};

    /// `{a; b; c}. :- not a, not b. #minimize { 2: a; 1: b; 1: c }.` (optimum: {b}, 1)
    fn program() -> GroundProgram {
        let mut p = GroundProgram::new();
        let (a, b, c) = (p.new_atom(), p.new_atom(), p.new_atom());
        p.add_choice(vec![a, b, c], vec![]);
        p.add_constraint(vec![a.neg(), b.neg()]);
        let w = |x: aspire_program::Atom, k| WeightedLit::new(x.pos(), k);
        p.add_minimize(0, vec![w(a, 2), w(b, 1), w(c, 1)]);
        p
    }

    fn solve(s: &mut Solver) -> (Vec<Vec<i64>>, crate::SolveSummary) {
        let mut costs = Vec::new();
        let summary = s.solve_alone(&[], &mut |m| {
            costs.push(m.costs.clone());
            true
        });
        (costs, summary)
    }

    #[test]
    fn a_published_bound_prunes_and_is_retired_after_the_call() {
        let config = SolveConfig {
            opt_mode: OptMode::Opt,
            opt_strategy: OptStrategy::Bb,
            ..SolveConfig::default()
        };
        let mut s = Solver::new(&program(), &config).expect("a valid program");
        // Another thread found the optimum: nothing beats it, the search is exhausted.
        let shared = Arc::new(SharedBound::default());
        shared.offer(&[3]);
        shared.offer(&[1]);
        shared.offer(&[2]);
        let a = s.attach_shared_bound(&shared);
        let (costs, summary) = solve(&mut s);
        s.detach_shared_bound(a);
        assert!(costs.is_empty(), "no model beats cost 1: {costs:?}");
        assert!(summary.exhausted && !summary.interrupted);
        assert_eq!(summary.result, Satisfiability::Unsat);
        // A weaker published bound lets the thread find the optimum itself.
        let shared = Arc::new(SharedBound::default());
        shared.offer(&[2]);
        let a = s.attach_shared_bound(&shared);
        let (costs, summary) = solve(&mut s);
        s.detach_shared_bound(a);
        assert_eq!(costs.last(), Some(&vec![1]));
        assert!(costs.iter().all(|c| c < &vec![2]), "{costs:?}");
        assert!(summary.optimum_proven);
        // Without a shared bound again: the optimum, as from the start.
        let (costs, summary) = solve(&mut s);
        assert_eq!(costs.last(), Some(&vec![1]));
        assert!(summary.optimum_proven && summary.costs == vec![1]);
    }
}
