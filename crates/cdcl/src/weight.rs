//! Native weight (pseudo-Boolean) constraints with counter-based propagation.
//!
//! A stored constraint is `Σ aᵢ·yᵢ ≥ K` over literals `yᵢ` with `0 < aᵢ ≤ K`
//! (coefficients are saturated at `K`, which keeps the constraint equivalent). Its
//! *slack* is `Σ { aᵢ : yᵢ not yet seen false } − K`. When `yᵢ` becomes false the slack
//! drops by `aᵢ`; a negative slack is a conflict, and every unassigned `yⱼ` with
//! `aⱼ > slack` must be true (otherwise the rest cannot reach `K`). Literals are kept in
//! decreasing weight order, so the scan for implied literals stops at the first weight
//! not above the slack. This is the counter-based scheme of smodels-style weight
//! constraints in clasp (`weight_constraint.h`) and of PB solvers (Chai & Kuehlmann,
//! "A fast pseudo-Boolean constraint solver", DAC 2003).
//!
//! Reified constraints `r ↔ (Σ wᵢ·lᵢ ≥ L)` (the weight bodies of ASP) are stored as two
//! plain ones: `L·¬r + Σ wᵢ·lᵢ ≥ L` (`r` implies the sum) and
//! `(W−L+1)·r + Σ wᵢ·¬lᵢ ≥ W−L+1` with `W = Σ wᵢ` (`¬r` implies the sum stays below
//! `L`).
//!
//! Explanations are lazy: an implied `yⱼ` is explained by false literals of the
//! constraint that come before it on the trail, taken in weight order until they alone
//! rule out the bound. Slack updates are undone on backtracking through an undo log whose
//! entries carry the trail position of the literal that caused them.
//!
//! Invariant: for each constraint, `slack == Σ aᵢ − K − Σ { aᵢ : yᵢ false at a trail
//! position below the propagation head }`.

use crate::assign::{Assignment, Reason};
use crate::lit::Lit;

/// One stored constraint `Σ aᵢ·yᵢ ≥ bound`.
#[derive(Clone, Debug)]
pub(crate) struct WeightConstraint {
    /// `(yᵢ, aᵢ)` in decreasing weight order.
    pub(crate) lits: Vec<(Lit, u64)>,
    /// The bound `K > 0`.
    pub(crate) bound: u64,
    /// `Σ aᵢ − K`.
    pub(crate) total_slack: i64,
    /// The current slack (see the module invariant).
    pub(crate) slack: i64,
    /// The literals counted as false so far, in trail order, with their trail positions.
    pub(crate) falsified: Vec<(Lit, u32)>,
    /// Removed by root simplification (no literals; its occurrences are dropped the
    /// next time their lists are visited).
    pub(crate) dead: bool,
    /// Added while the store was temporary: removed by
    /// [`Solver::end_temporary`](crate::Solver::end_temporary).
    pub(crate) temporary: bool,
}

/// A constraint taken out by [`WeightStore::take_touched`]: literals, bound, temporary.
pub(crate) type Taken = (Vec<(Lit, u64)>, u64, bool);

/// All weight constraints, their occurrence lists and the undo log.
#[derive(Clone, Debug, Default)]
pub(crate) struct WeightStore {
    pub(crate) cons: Vec<WeightConstraint>,
    /// `occ[p]`: `(constraint, weight)` for every constraint containing `¬p`, visited
    /// when `p` becomes true.
    pub(crate) occ: Vec<Vec<(u32, u64)>>,
    /// `(constraint, weight, trail position)` of every slack decrement.
    undo: Vec<(u32, u64, u32)>,
    /// The number of constraints that are not dead.
    pub(crate) live: usize,
    /// Whether constraints added now are temporary.
    pub(crate) temporary: bool,
}

impl WeightStore {
    pub(crate) fn grow(&mut self, num_vars: usize) {
        self.occ.resize(2 * num_vars, Vec::new());
    }

    /// Stores `Σ aᵢ·yᵢ ≥ bound`; the caller has normalised it (positive, saturated, no
    /// variable twice, no literal assigned at the root, bound > 0, not trivially false).
    pub(crate) fn add(&mut self, mut lits: Vec<(Lit, u64)>, bound: u64) -> u32 {
        lits.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
        let total: u64 = lits.iter().map(|&(_, a)| a).sum();
        let id = self.cons.len() as u32;
        for &(y, a) in &lits {
            self.occ[(!y).code()].push((id, a));
        }
        let total_slack = total as i64 - bound as i64;
        self.cons.push(WeightConstraint {
            lits,
            bound,
            total_slack,
            slack: total_slack,
            falsified: Vec::new(),
            dead: false,
            temporary: self.temporary,
        });
        self.live += 1;
        id
    }

    /// Removes (at the root) the constraints with a literal over a variable of `fixed`,
    /// the literals assigned at the root since the last simplification, returning
    /// `(literals, bound, temporary)` of each, in constraint order. The other
    /// constraints have no literal assigned at the root (the postcondition of every
    /// simplification, and the precondition of [`WeightStore::add`]), so they stay as
    /// they are: a simplification
    /// after a few new root facts costs what the constraints they touch cost, not what
    /// all constraints cost.
    pub(crate) fn take_touched(&mut self, fixed: &[Lit]) -> Vec<Taken> {
        let mut touched: Vec<u32> = Vec::new();
        for &p in fixed {
            for code in [p.code(), (!p).code()] {
                touched.extend(self.occ[code].iter().map(|&(c, _)| c));
            }
        }
        touched.sort_unstable();
        touched.dedup();
        // Root-level slack decrements are never undone, and only touched constraints
        // have any.
        self.undo.clear();
        let mut out = Vec::with_capacity(touched.len());
        for c in touched {
            if self.cons[c as usize].dead {
                continue;
            }
            self.kill(c);
            let con = &mut self.cons[c as usize];
            out.push((std::mem::take(&mut con.lits), con.bound, con.temporary));
        }
        out
    }

    /// Marks constraint `c` dead (at the root; its occurrences are dropped the next time
    /// their lists are visited).
    fn kill(&mut self, c: u32) {
        let con = &mut self.cons[c as usize];
        con.dead = true;
        con.slack = 0;
        con.total_slack = 0;
        con.falsified = Vec::new();
        self.live -= 1;
    }

    /// Kills every temporary constraint (at the root).
    pub(crate) fn kill_temporary(&mut self) {
        for c in 0..self.cons.len() {
            if self.cons[c].temporary && !self.cons[c].dead {
                self.kill(c as u32);
            }
        }
    }

    /// Processes `p` (true, at trail position `pos`) for every constraint it falsifies a
    /// literal of. Returns the index of a conflicting constraint, if any.
    pub(crate) fn propagate(
        &mut self,
        p: Lit,
        pos: u32,
        assign: &mut Assignment,
    ) -> Result<u64, u32> {
        let mut implied = 0;
        let mut occ = std::mem::take(&mut self.occ[p.code()]);
        let mut result = Ok(());
        let mut saw_dead = false;
        for &(c, a) in &occ {
            let con = &mut self.cons[c as usize];
            if con.dead {
                saw_dead = true;
                continue;
            }
            con.slack -= a as i64;
            con.falsified.push((!p, pos));
            self.undo.push((c, a, pos));
            if con.slack < 0 {
                result = Err(c);
                break;
            }
            if con.lits[0].1 as i64 <= con.slack {
                continue;
            }
            for &(y, ay) in &con.lits {
                if ay as i64 <= con.slack {
                    break;
                }
                match assign.vals[y.code()] {
                    0 => {
                        assign.assign(y, Reason::Weight(c));
                        implied += 1;
                    }
                    v if v < 0 && assign.trail_pos(y.var()) > pos => {
                        // `y` is false but not yet counted: the constraint is violated.
                        result = Err(c);
                        break;
                    }
                    _ => {}
                }
            }
            if result.is_err() {
                break;
            }
        }
        if saw_dead {
            occ.retain(|&(c, _)| !self.cons[c as usize].dead);
        }
        self.occ[p.code()] = occ;
        result.map(|()| implied)
    }

    /// Undoes the slack decrements of trail positions `>= trail_len`.
    pub(crate) fn backtrack(&mut self, trail_len: u32) {
        while let Some(&(c, a, pos)) = self.undo.last() {
            if pos < trail_len {
                break;
            }
            let con = &mut self.cons[c as usize];
            con.slack += a as i64;
            con.falsified.pop();
            self.undo.pop();
        }
    }

    /// Pushes the false literals of the reason clause of `y`, implied by constraint `c`:
    /// the literals the constraint had counted false before `y` was assigned.
    pub(crate) fn explain(&self, c: u32, y: Lit, assign: &Assignment, out: &mut Vec<Lit>) {
        let con = &self.cons[c as usize];
        let py = assign.trail_pos(y.var());
        for &(l, pos) in &con.falsified {
            if pos >= py {
                break;
            }
            out.push(l);
        }
    }

    /// Pushes the false literals of a conflict of constraint `c` (all currently false).
    pub(crate) fn explain_conflict(&self, c: u32, assign: &Assignment, out: &mut Vec<Lit>) {
        let con = &self.cons[c as usize];
        let mut sum = 0i64;
        for &(l, a) in &con.lits {
            if sum > con.total_slack {
                break;
            }
            if assign.is_false(l) {
                out.push(l);
                sum += a as i64;
            }
        }
        debug_assert!(sum > con.total_slack, "weight conflict is not a conflict");
    }
}
