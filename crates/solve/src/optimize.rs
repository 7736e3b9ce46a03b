//! Optimisation drivers: branch-and-bound, core-guided (OLL), optimal-model
//! enumeration and bounded enumeration.
//!
//! **Branch-and-bound** (`bb`): each model tightens the bound of the minimize
//! propagator (`minimize.rs`) to "strictly better"; when no model is left, the last one
//! is optimal.
//!
//! **Core-guided** (`usc`, the OLL algorithm: Andres, Kaufmann, Matheis, Schaub,
//! "Unsatisfiability-based optimization in clasp", ICLP 2012; Morgado, Dodaro,
//! Marques-Silva, "Core-guided MaxSAT with soft cardinality constraints", CP 2014;
//! Alviano, Dodaro, Ricca, "A MaxSAT algorithm using cardinality constraints of bounded
//! size", IJCAI 2015): levels are optimised one after the other, most important first.
//! Within a level, every soft literal is assumed false. An unsatisfiable core `C` (with
//! smallest weight `w`) raises the lower bound by `w`, lowers the weight of each literal
//! of `C` by `w`, and adds the soft literal `o₂ ↔ (Σ_{l∈C} l ≥ 2)` of weight `w`; when
//! `oⱼ` appears in a core itself, `oⱼ₊₁` is added. *Stratification*: only literals of
//! weight at least a threshold are assumed; when the assumptions are satisfiable the
//! threshold drops to the next weight, and a model that satisfies all soft literals of
//! the level has the cost of the lower bound: the level is optimal, and its cost is
//! fixed by a weight constraint before the next level. Cores are shrunk by a quick
//! pass that re-solves on the core alone (a limited form of core minimisation). A model
//! whose cost meets the lower bound ends its level at once. A solve call that needs
//! more than [`SolveConfig::core_budget`](crate::SolveConfig::core_budget) conflicts,
//! or a core phase that has spent
//! [`SolveConfig::core_level_budget`](crate::SolveConfig::core_level_budget) conflicts
//! over all its calls, ends the core phase of its level, which is finished by
//! branch-and-bound instead, with the lower bound and the cardinality outputs found so
//! far (core-boosted linear search). The second budget is for objectives of many
//! distinct small weights: there every core raises the lower bound by little, the
//! calls stay cheap one by one, and thousands of them can be needed where
//! model-improving search closes the gap in a fraction of the conflicts.
//!
//! **OptN** finds an optimum, then enumerates the models of optimal cost with the bound
//! "not worse". **Enum** enumerates models within the given bounds. **Consequences**
//! (brave, cautious) of a program with an objective are those of its optimal models,
//! computed the same way.

use aspire_cdcl::{Lit, Reification, SolveResult, Value};

use crate::config::{OptMode, OptStrategy};
use crate::minimize::MinimizeProp;
use crate::model::{Model, ModelKind, Satisfiability, SolveSummary};
use crate::solver::Solver;

impl Solver {
    /// The minimize propagator for the current objective (rebuilt when it changed).
    fn minimize_prop(&mut self) -> aspire_cdcl::PropId {
        let version = self.objective.version;
        if let Some((id, v)) = self.minimize {
            if v == version {
                return id;
            }
            // A stale propagator keeps no bound.
            if let Some(p) = self.sat.propagator_mut::<MinimizeProp>(id) {
                p.bound = None;
            }
        }
        let id = self
            .sat
            .add_propagator(Box::new(MinimizeProp::new(&self.objective)));
        self.minimize = Some((id, version));
        id
    }

    /// Sets the bound (in costs, most important first) of the minimize propagator. A
    /// `fresh` bound may be weaker than the previous one: the previous activation literal
    /// is retired with everything learnt from it.
    pub(crate) fn set_bound(&mut self, costs: Option<&[i64]>, strict: bool, fresh: bool) {
        let id = self.minimize_prop();
        if fresh || self.bound_act.is_none() {
            if let Some(old) = self.bound_act.take() {
                self.sat.add_clause(&[!old]);
            }
            if costs.is_some() {
                let act = self.sat.new_var().pos();
                self.opt_vars = true;
                self.bound_act = Some(act);
                if let Some(p) = self.sat.propagator_mut::<MinimizeProp>(id) {
                    p.set_act(act);
                }
                self.sat.watch_for(id, act, u32::MAX);
            }
        }
        let offsets: Vec<i64> = self.objective.levels.iter().map(|l| l.offset).collect();
        let bound = costs.map(|c| {
            let mut b: Vec<i64> = c.iter().zip(&offsets).map(|(c, o)| c - o).collect();
            b.resize(offsets.len(), i64::MAX / 4);
            (b, strict)
        });
        if let Some(p) = self.sat.propagator_mut::<MinimizeProp>(id) {
            p.bound = bound;
        }
        self.sat.schedule_propagator(id);
    }

    fn opt_summary(&self, models: u64, r: SolveResult, best: &Option<Vec<i64>>) -> SolveSummary {
        SolveSummary {
            result: if models > 0 {
                Satisfiability::Sat
            } else if r == SolveResult::Unknown {
                Satisfiability::Unknown
            } else {
                Satisfiability::Unsat
            },
            models,
            exhausted: r == SolveResult::Unsat,
            optimum_proven: r == SolveResult::Unsat && models > 0,
            optimal_models: 0,
            costs: best.clone().unwrap_or_default(),
            interrupted: r == SolveResult::Unknown,
        }
    }

    pub(crate) fn optimize(
        &mut self,
        lits: &[Lit],
        on_model: &mut dyn FnMut(&Model) -> bool,
    ) -> SolveSummary {
        self.set_projection_classes(None);
        let bounds = self.config.opt_bounds.clone();
        match self.config.opt_mode {
            OptMode::Enum => {
                if bounds.is_empty() {
                    self.set_bound(None, false, true);
                } else {
                    self.set_bound(Some(&bounds), false, true);
                }
                let n = self.config.models;
                let s = self.enumerate(lits, n, None, on_model);
                self.set_bound(None, false, true);
                s
            }
            OptMode::Opt | OptMode::OptN | OptMode::Ignore => {
                let mut count = 0;
                let (mut s, stopped) = match self.config.opt_strategy {
                    OptStrategy::Bb => self.branch_and_bound(lits, &bounds, &mut count, on_model),
                    OptStrategy::Usc => self.core_guided(lits, &bounds, &mut count, on_model),
                };
                if self.config.opt_mode == OptMode::OptN && s.optimum_proven && !stopped {
                    // Enumerate the optimal models.
                    let best = s.costs.clone();
                    self.set_bound(Some(&best), false, true);
                    let mut opt = 0;
                    let limit = self.config.models;
                    let e = self.enumerate(lits, limit, Some(true), &mut |m| {
                        opt += 1;
                        count += 1;
                        let mut m = m.clone();
                        m.number = count;
                        on_model(&m)
                    });
                    s.models = count;
                    s.optimal_models = opt;
                    s.exhausted = e.exhausted;
                    s.interrupted = e.interrupted;
                }
                self.set_bound(None, false, true);
                s
            }
        }
    }

    /// Brave or cautious consequences of a program with an objective (`opt`, `optN`):
    /// the consequences of its *optimal* answer sets. The optimum is found first (the
    /// improving models are reported under `optN`, as clingo does, and silently under
    /// `opt`), then the consequences are computed under the bound "not worse than the
    /// optimum"; the summary carries the optimum (clingo prints `OPTIMUM FOUND`). clasp
    /// narrows its estimate while it still improves the bound (its warning: "Consequences
    /// may depend on enumeration order"); here the result is the same for every order.
    pub(crate) fn optimal_consequences(
        &mut self,
        lits: &[Lit],
        on_model: &mut dyn FnMut(&Model) -> bool,
    ) -> SolveSummary {
        self.set_projection_classes(None);
        let bounds = self.config.opt_bounds.clone();
        let report = self.config.opt_mode == OptMode::OptN;
        let mut count = 0;
        let mut reported = 0;
        let mut forward = |m: &Model| {
            if !report {
                return true;
            }
            reported += 1;
            let mut m = m.clone();
            m.number = reported;
            on_model(&m)
        };
        let (mut s, stopped) = match self.config.opt_strategy {
            OptStrategy::Bb => self.branch_and_bound(lits, &bounds, &mut count, &mut forward),
            OptStrategy::Usc => self.core_guided(lits, &bounds, &mut count, &mut forward),
        };
        if !s.optimum_proven || stopped {
            self.set_bound(None, false, true);
            s.models = reported;
            s.optimum_proven = false;
            return s;
        }
        let best = s.costs.clone();
        self.set_bound(Some(&best), false, true);
        let c = self.consequences(lits, &mut |m| {
            let mut m = m.clone();
            m.number += reported;
            on_model(&m)
        });
        self.set_bound(None, false, true);
        SolveSummary {
            result: c.result,
            models: reported + c.models,
            exhausted: c.exhausted,
            optimum_proven: c.models > 0,
            optimal_models: c.models,
            costs: best,
            interrupted: c.interrupted,
        }
    }

    /// Model-guided optimisation. Returns the summary and whether the handler stopped.
    fn branch_and_bound(
        &mut self,
        lits: &[Lit],
        bounds: &[i64],
        count: &mut u64,
        on_model: &mut dyn FnMut(&Model) -> bool,
    ) -> (SolveSummary, bool) {
        if bounds.is_empty() {
            // An unreachable bound, so that the activation literal exists from the start.
            let inf = vec![i64::MAX / 4; self.objective.levels.len()];
            self.set_bound(Some(&inf), true, true);
        } else {
            self.set_bound(Some(bounds), false, true);
        }
        let mut best: Option<Vec<i64>> = None;
        let mut r = self.sat_solve(lits);
        while r == SolveResult::Sat {
            *count += 1;
            let m = self.model(*count, ModelKind::AnswerSet);
            best = Some(m.costs.clone());
            if !on_model(&m) {
                return (self.opt_summary(*count, SolveResult::Sat, &best), true);
            }
            let b = m.costs.clone();
            self.set_bound(Some(&b), true, false);
            r = self.sat.resume();
        }
        let mut s = self.opt_summary(*count, r, &best);
        s.exhausted = r == SolveResult::Unsat;
        (s, false)
    }

    /// Core-guided optimisation (OLL with stratification), level by level.
    fn core_guided(
        &mut self,
        lits: &[Lit],
        bounds: &[i64],
        count: &mut u64,
        on_model: &mut dyn FnMut(&Model) -> bool,
    ) -> (SolveSummary, bool) {
        if !bounds.is_empty() {
            self.set_bound(Some(bounds), false, true);
        } else {
            self.set_bound(None, false, true);
        }
        let mut best: Option<Vec<i64>> = None;
        let mut fixed: Vec<Lit> = Vec::new();
        let nlevels = self.objective.levels.len();
        for k in 0..nlevels {
            let mut last_model: Option<Model> = None;
            // Soft literals: (literal that incurs the cost, weight, next output index).
            let mut soft: Vec<Soft> = self.objective.levels[k]
                .lits
                .iter()
                .map(|&(l, w)| Soft {
                    lit: l,
                    weight: w,
                    card: None,
                    extended: false,
                })
                .collect();
            let mut lower = 0i64;
            let mut threshold = soft.iter().map(|s| s.weight).max().unwrap_or(0);
            let level_start = self.sat.stats().conflicts;
            loop {
                let mut assume: Vec<Lit> = lits.to_vec();
                assume.extend(fixed.iter().copied());
                let active: Vec<usize> = (0..soft.len())
                    .filter(|&i| soft[i].weight >= threshold && soft[i].weight > 0)
                    .collect();
                assume.extend(active.iter().map(|&i| !soft[i].lit));
                let budget = self.call_budget(level_start);
                self.sat.set_conflict_limit(budget);
                self.opt_counters.calls += 1;
                let r = self.sat_solve(&assume);
                let over_budget = budget.is_some() && self.sat.conflict_limit_hit();
                self.sat.set_conflict_limit(None);
                match r {
                    SolveResult::Unknown if over_budget => {
                        // Core-boosted linear search: finish the level by
                        // branch-and-bound, from the best model and the lower bound.
                        let base = assume_base(lits, &fixed);
                        let lb = lower + self.objective.levels[k].offset;
                        self.opt_counters.bb_finishes += 1;
                        match self.finish_level_bb(
                            k,
                            &base,
                            bounds,
                            lb,
                            &mut last_model,
                            &mut best,
                            count,
                            on_model,
                        ) {
                            LevelEnd::Optimal => break,
                            LevelEnd::Stop(r, stopped) => {
                                let s = self.opt_summary(*count, r, &best);
                                return (s, stopped);
                            }
                        }
                    }
                    SolveResult::Unknown => {
                        let s = self.opt_summary(*count, r, &best);
                        return (s, false);
                    }
                    SolveResult::Sat => {
                        let m = self.model(*count + 1, ModelKind::AnswerSet);
                        let better = best.as_ref().is_none_or(|b| m.costs < *b);
                        if better {
                            *count += 1;
                            best = Some(m.costs.clone());
                            if !on_model(&m) {
                                return (self.opt_summary(*count, SolveResult::Sat, &best), true);
                            }
                        }
                        // A model whose cost meets the cores' lower bound is optimal
                        // for the level, whatever strata are left.
                        let reached = m.costs[k] <= lower + self.objective.levels[k].offset;
                        last_model = Some(m);
                        if reached {
                            break;
                        }
                        // Lower the threshold, or finish the level.
                        let next = soft
                            .iter()
                            .map(|s| s.weight)
                            .filter(|&w| w > 0 && w < threshold)
                            .max();
                        match next {
                            Some(t) => threshold = t,
                            None => break,
                        }
                    }
                    SolveResult::Unsat => {
                        let failed: Vec<Lit> = self.sat.failed_assumptions().to_vec();
                        // Map the core back to soft literals (assumed as their negation).
                        let mut core: Vec<usize> = active
                            .iter()
                            .copied()
                            .filter(|&i| failed.contains(&!soft[i].lit))
                            .collect();
                        if core.is_empty() {
                            // Hard part unsatisfiable (under the assumptions and bounds).
                            let s = self.opt_summary(*count, SolveResult::Unsat, &best);
                            return (s, false);
                        }
                        core = self.shrink_core(&assume_base(lits, &fixed), &soft, core);
                        self.opt_counters.cores += 1;
                        self.opt_counters.core_literals += core.len() as u64;
                        let w = core
                            .iter()
                            .map(|&i| soft[i].weight)
                            .min()
                            .expect("core is non-empty");
                        lower += w;
                        for &i in &core {
                            soft[i].weight -= w;
                        }
                        // Extend cardinality outputs that appear in a core for the first
                        // time: `o_{j+1}` carries the card's weight from the start (it
                        // was false while `o_j` was), so it is added once.
                        for &i in &core {
                            if soft[i].extended {
                                continue;
                            }
                            soft[i].extended = true;
                            if let Some((ref members, j, ow)) = soft[i].card.clone()
                                && j < members.len()
                            {
                                let o = self.card_output(members, j + 1);
                                soft.push(Soft {
                                    lit: o,
                                    weight: ow,
                                    card: Some((members.clone(), j + 1, ow)),
                                    extended: false,
                                });
                            }
                        }
                        if core.len() > 1 {
                            let members: Vec<Lit> = core.iter().map(|&i| soft[i].lit).collect();
                            let o = self.card_output(&members, 2);
                            soft.push(Soft {
                                lit: o,
                                weight: w,
                                card: Some((members, 2, w)),
                                extended: false,
                            });
                        }
                        let _ = lower;
                    }
                }
            }
            // Fix the optimum of level k: Σ w·l ≤ cost − offset.
            let Some(m) = &last_model else {
                return (self.opt_summary(*count, SolveResult::Unsat, &best), false);
            };
            let cost = m.costs[k] - self.objective.levels[k].offset;
            let act = self.sat.new_var().pos();
            self.opt_vars = true;
            let terms: Vec<(Lit, i64)> = self.objective.levels[k]
                .lits
                .iter()
                .map(|&(l, w)| (!l, w))
                .collect();
            let total: i64 = self.objective.levels[k].lits.iter().map(|&(_, w)| w).sum();
            // act → Σ w·¬l ≥ total − cost.
            self.sat
                .add_weight_constraint(&terms, total - cost, Reification::Implies(act));
            fixed.push(act);
            self.opt_acts.push(act);
        }
        // Every level is optimal; report the optimum if it was not the last report.
        let mut s = self.opt_summary(*count, SolveResult::Unsat, &best);
        s.optimum_proven = best.is_some();
        s.exhausted = true;
        // Release the level constraints: later calls start afresh.
        for act in std::mem::take(&mut self.opt_acts) {
            self.sat.add_clause(&[!act]);
        }
        if let Some(b) = &best {
            // Leave a model of optimal cost for OptN: the bound is set by the caller.
            let _ = b;
        }
        (s, false)
    }

    /// The conflict limit of the next solve call of a level's core phase, which began
    /// at `level_start` conflicts: the per-call budget, cut to what is left of the
    /// level's budget (at least one conflict, so that a spent budget ends the phase at
    /// the next conflict rather than never). `None`: no limit.
    fn call_budget(&self, level_start: u64) -> Option<u64> {
        let per_call = self.config.core_budget;
        let level = self.config.core_level_budget;
        let left = (level > 0).then(|| {
            let used = self.sat.stats().conflicts - level_start;
            level.saturating_sub(used).max(1)
        });
        match (per_call > 0, left) {
            (true, Some(l)) => Some(per_call.min(l)),
            (true, None) => Some(per_call),
            (false, l) => l,
        }
    }

    /// Finishes level `k` of core-guided optimisation by branch-and-bound (core-boosted
    /// linear search, Berg, Demirović, Stuckey, "Core-boosted linear search for
    /// incomplete MaxSAT", CPAIOR 2019): each model bounds the level's cost from above
    /// ("at most one less"), the cores found so far give the lower bound `lower` (in
    /// costs), and all learnt clauses and cardinality outputs stay. Levels before `k` are
    /// fixed by `base`; user bounds (`bounds`) keep applying.
    #[allow(clippy::too_many_arguments)]
    fn finish_level_bb(
        &mut self,
        k: usize,
        base: &[Lit],
        bounds: &[i64],
        lower: i64,
        last_model: &mut Option<Model>,
        best: &mut Option<Vec<i64>>,
        count: &mut u64,
        on_model: &mut dyn FnMut(&Model) -> bool,
    ) -> LevelEnd {
        let n = self.objective.levels.len();
        let mut fresh = true;
        loop {
            let ub = last_model.as_ref().map(|m| m.costs[k]);
            if ub.is_some_and(|u| u <= lower) {
                break;
            }
            // Levels before k: as the model has them (they are fixed); level k: one
            // less than the model; later levels: free (or as the user bounds them).
            let mut b: Vec<i64> = (0..n)
                .map(|j| bounds.get(j).copied().unwrap_or(i64::MAX / 4))
                .collect();
            if let Some(m) = last_model.as_ref() {
                b[..k].copy_from_slice(&m.costs[..k]);
                b[k] = b[k].min(m.costs[k] - 1);
            }
            self.set_bound(Some(&b), false, fresh);
            fresh = false;
            match self.sat_solve(base) {
                SolveResult::Sat => {
                    let m = self.model(*count + 1, ModelKind::AnswerSet);
                    if best.as_ref().is_none_or(|b| m.costs < *b) {
                        *count += 1;
                        *best = Some(m.costs.clone());
                        if !on_model(&m) {
                            self.restore_user_bound(bounds);
                            return LevelEnd::Stop(SolveResult::Sat, true);
                        }
                    }
                    *last_model = Some(m);
                }
                SolveResult::Unsat => break,
                SolveResult::Unknown => {
                    self.restore_user_bound(bounds);
                    return LevelEnd::Stop(SolveResult::Unknown, false);
                }
            }
        }
        self.restore_user_bound(bounds);
        if last_model.is_none() {
            return LevelEnd::Stop(SolveResult::Unsat, false);
        }
        LevelEnd::Optimal
    }

    /// Puts back the bound the user gave (or none), retiring the search bounds.
    fn restore_user_bound(&mut self, bounds: &[i64]) {
        if bounds.is_empty() {
            self.set_bound(None, false, true);
        } else {
            self.set_bound(Some(bounds), false, true);
        }
    }

    /// `o ↔ (Σ members ≥ j)` as a fresh literal.
    fn card_output(&mut self, members: &[Lit], j: usize) -> Lit {
        let o = self.sat.new_var().pos();
        self.opt_vars = true;
        let terms: Vec<(Lit, i64)> = members.iter().map(|&l| (l, 1)).collect();
        self.sat
            .add_weight_constraint(&terms, j as i64, Reification::Equivalent(o));
        o
    }

    /// Shrinks a core by solving again with the core's assumptions only, first dropping
    /// single literals while the rest stays unsatisfiable (bounded by a conflict limit).
    fn shrink_core(&mut self, base: &[Lit], soft: &[Soft], core: Vec<usize>) -> Vec<usize> {
        if core.len() <= 2 {
            return core;
        }
        let mut assume = base.to_vec();
        assume.extend(core.iter().map(|&i| !soft[i].lit));
        self.sat.set_conflict_limit(Some(1000));
        self.opt_counters.calls += 1;
        let r = self.sat_solve(&assume);
        self.sat.set_conflict_limit(None);
        if r != SolveResult::Unsat {
            return core;
        }
        let failed = self.sat.failed_assumptions().to_vec();
        let shrunk: Vec<usize> = core
            .iter()
            .copied()
            .filter(|&i| failed.contains(&!soft[i].lit))
            .collect();
        if shrunk.is_empty() { core } else { shrunk }
    }
}

fn assume_base(lits: &[Lit], fixed: &[Lit]) -> Vec<Lit> {
    let mut v = lits.to_vec();
    v.extend_from_slice(fixed);
    v
}

/// How a level finished by branch-and-bound ended.
enum LevelEnd {
    /// The level's optimum is the last model's cost.
    Optimal,
    /// The search stops: the result to report, and whether the handler stopped it.
    Stop(SolveResult, bool),
}

/// A soft literal of core-guided search: true costs `weight`.
#[derive(Clone, Debug)]
struct Soft {
    lit: Lit,
    weight: i64,
    /// For cardinality outputs: the core members, this output's `j`, and its weight.
    card: Option<(Vec<Lit>, usize, i64)>,
    /// Whether the next output of this card was added already.
    extended: bool,
}

#[allow(dead_code)]
fn value_true(s: &Solver, l: Lit) -> bool {
    s.sat.value(l) == Value::True
}
