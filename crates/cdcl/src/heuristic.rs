//! EVSIDS decisions with phase saving, decision classes and domain levels.
//!
//! Exponential VSIDS (Moskewicz et al., "Chaff", DAC 2001; the exponential form of
//! MiniSat 2, Eén & Sörensson 2003): every variable met in conflict analysis has its
//! activity raised by `inc`, and after each conflict `inc` is divided by `var_decay`, so
//! older bumps weigh exponentially less. When an activity exceeds 1e100 every activity
//! and `inc` are scaled down together. The unassigned variable of highest activity is
//! found with a binary max-heap keyed by `(rank, activity)`. The rank orders variables in
//! two tiers: a variable of a higher decision *class* is always decided before one of a
//! lower class (`solve` puts projected atoms in a higher class for projected
//! enumeration, Gebser, Kaufmann, Schaub, CPAIOR 2009), and within a class a variable
//! of a higher domain *level* before one of a lower level (the domain heuristic's
//! `level` modifier, `domain.rs`). Both live in one `i32` per variable,
//! `class · 2¹⁶ + level` with the level an `i16`, so the heap compares one number.
//!
//! The activity added by a bump is multiplied by the variable's *factor* (the domain
//! heuristic's `factor` modifier; 1 unless one is set, and only then is it read).
//!
//! The sign of a decision, in this order (clasp's `DecisionHeuristic::selectLiteral`,
//! whose value hierarchy is "user > saved > preferred > sign score > default"):
//! - the *user* sign, if the domain heuristic's `sign` modifier set one;
//! - the *saved* value, if backtracking saved one (phase saving, Pipatsrisawat &
//!   Darwiche, SAT 2007); only backjumps over at least
//!   [`Config::save_min_jump`](crate::Config::save_min_jump) levels save, RSat's
//!   "progress saving" as clasp uses it;
//! - otherwise, with [`Config::occurrence_sign`](crate::Config::occurrence_sign), the sign
//!   that satisfies more learnt clauses: `occ[v]` counts the positive minus the negative
//!   occurrences of `v` in learnt clauses;
//! - otherwise the initial phase (`Solver::set_phase`; `solve` gives atoms false and
//!   bodies true, clasp's `--sign-def=asp`).
//!
//! Invariant: every unassigned variable is in the heap (assigned ones may be too; they are
//! skipped when popped), and `pos[v]` is `v`'s index in `heap` or `NONE`.

use crate::lit::{Lit, Var};

const NONE: u32 = u32::MAX;

/// Activities, the decision heap and saved phases.
#[derive(Clone, Debug, Default)]
pub(crate) struct Heuristic {
    pub(crate) activity: Vec<f64>,
    pub(crate) class: Vec<u8>,
    /// Domain level per variable (0 unless a `level` modifier is in force).
    pub(crate) level: Vec<i16>,
    /// `class · 2¹⁶ + level`, the first key of the heap.
    rank: Vec<i32>,
    /// User sign per variable: 0 none, 1 false, 2 true (the domain heuristic's `sign`).
    pub(crate) sign: Vec<u8>,
    /// Bump factor per variable (empty until a factor other than 1 is set).
    factor: Vec<f64>,
    /// Initial (default) phase per variable.
    pub(crate) phase: Vec<bool>,
    /// Saved value per variable: 0 none, 1 false, 2 true.
    pub(crate) saved: Vec<u8>,
    /// Positive minus negative occurrences in learnt clauses.
    pub(crate) occ: Vec<i32>,
    /// Whether `occ` decides the sign when no value is saved.
    pub(crate) use_occ: bool,
    heap: Vec<u32>,
    pos: Vec<u32>,
    pub(crate) inc: f64,
}

impl Heuristic {
    pub(crate) fn new() -> Heuristic {
        Heuristic {
            inc: 1.0,
            ..Default::default()
        }
    }

    pub(crate) fn grow(&mut self, n: usize) {
        let old = self.activity.len();
        self.activity.resize(n, 0.0);
        self.class.resize(n, 0);
        self.level.resize(n, 0);
        self.rank.resize(n, 0);
        self.sign.resize(n, 0);
        if !self.factor.is_empty() {
            self.factor.resize(n, 1.0);
        }
        self.phase.resize(n, false);
        self.saved.resize(n, 0);
        self.occ.resize(n, 0);
        self.pos.resize(n, NONE);
        for v in old..n {
            self.insert(Var::new(v as u32));
        }
    }

    #[inline]
    fn better(&self, a: u32, b: u32) -> bool {
        let (ra, rb) = (self.rank[a as usize], self.rank[b as usize]);
        ra > rb || (ra == rb && self.activity[a as usize] > self.activity[b as usize])
    }

    /// The rank of `v` (see the module documentation).
    #[inline]
    pub(crate) fn rank(&self, v: Var) -> i32 {
        self.rank[v.index()]
    }

    pub(crate) fn contains(&self, v: Var) -> bool {
        self.pos[v.index()] != NONE
    }

    pub(crate) fn insert(&mut self, v: Var) {
        if self.contains(v) {
            return;
        }
        let i = self.heap.len();
        self.heap.push(v.raw());
        self.pos[v.index()] = i as u32;
        self.sift_up(i);
    }

    /// Removes and returns the best variable.
    pub(crate) fn pop(&mut self) -> Option<Var> {
        if self.heap.is_empty() {
            return None;
        }
        let top = self.heap[0];
        let last = self.heap.pop().expect("heap is non-empty here");
        self.pos[top as usize] = NONE;
        if !self.heap.is_empty() {
            self.heap[0] = last;
            self.pos[last as usize] = 0;
            self.sift_down(0);
        }
        Some(Var::new(top))
    }

    /// A uniformly random variable of the heap (not removed).
    pub(crate) fn random(&self, r: u64) -> Option<Var> {
        if self.heap.is_empty() {
            None
        } else {
            Some(Var::new(self.heap[(r % self.heap.len() as u64) as usize]))
        }
    }

    /// Raises the activity of `v` by the increment (times its factor, if one is set).
    #[inline]
    pub(crate) fn bump(&mut self, v: Var) {
        if !self.factor.is_empty() && self.factor[v.index()] != 1.0 {
            self.raise(v, self.factor[v.index()] * self.inc);
            return;
        }
        let a = &mut self.activity[v.index()];
        *a += self.inc;
        if *a > 1e100 {
            self.scale_down();
        }
        let i = self.pos[v.index()];
        if i != NONE {
            self.sift_up(i as usize);
        }
    }

    /// Scales every activity and the increment down together (their order is kept).
    fn scale_down(&mut self) {
        for x in &mut self.activity {
            *x *= 1e-100;
        }
        self.inc *= 1e-100;
    }

    /// Adds `amount` to the activity of `v` (a hint, a domain `init` or a bump times a
    /// factor; it may be negative).
    pub(crate) fn raise(&mut self, v: Var, amount: f64) {
        self.activity[v.index()] += amount;
        if self.activity[v.index()] > 1e100 {
            self.scale_down();
        }
        let i = self.pos[v.index()];
        if i != NONE {
            if amount >= 0.0 {
                self.sift_up(i as usize);
            } else {
                self.sift_down(i as usize);
            }
        }
    }

    /// Ages all activities (by growing the increment).
    pub(crate) fn decay(&mut self, factor: f64) {
        self.inc /= factor;
    }

    /// Sets the decision class of `v` (higher classes are decided first).
    pub(crate) fn set_class(&mut self, v: Var, class: u8) {
        self.class[v.index()] = class;
        self.update_rank(v);
    }

    /// Sets the domain level of `v` (within a class, higher levels are decided first).
    pub(crate) fn set_level(&mut self, v: Var, level: i16) {
        self.level[v.index()] = level;
        self.update_rank(v);
    }

    /// Sets the bump factor of `v`.
    pub(crate) fn set_factor(&mut self, v: Var, factor: f64) {
        if self.factor.is_empty() {
            if factor == 1.0 {
                return;
            }
            self.factor = vec![1.0; self.activity.len()];
        }
        self.factor[v.index()] = factor;
    }

    /// Recomputes the rank of `v` from its class and level and restores the heap.
    fn update_rank(&mut self, v: Var) {
        let i = v.index();
        let rank = ((self.class[i] as i32) << 16) + self.level[i] as i32;
        if self.rank[i] == rank {
            return;
        }
        let up = rank > self.rank[i];
        self.rank[i] = rank;
        let p = self.pos[i];
        if p != NONE {
            if up {
                self.sift_up(p as usize);
            } else {
                self.sift_down(p as usize);
            }
        }
    }

    /// The literal to decide for `v` (see the module documentation).
    #[inline]
    pub(crate) fn decision_lit(&self, v: Var) -> Lit {
        let i = v.index();
        if self.sign[i] != 0 {
            return v.lit(self.sign[i] == 2);
        }
        match self.saved[i] {
            1 => v.neg(),
            2 => v.pos(),
            _ if self.use_occ && self.occ[i] != 0 => v.lit(self.occ[i] > 0),
            _ => v.lit(self.phase[i]),
        }
    }

    /// Counts the literals of a new learnt clause for the occurrence sign.
    pub(crate) fn count_occurrences(&mut self, clause: &[Lit]) {
        for &l in clause {
            let o = &mut self.occ[l.var().index()];
            *o = o.saturating_add(if l.is_positive() { 1 } else { -1 });
        }
    }

    fn sift_up(&mut self, mut i: usize) {
        let x = self.heap[i];
        while i > 0 {
            let p = (i - 1) / 2;
            if !self.better(x, self.heap[p]) {
                break;
            }
            self.heap[i] = self.heap[p];
            self.pos[self.heap[i] as usize] = i as u32;
            i = p;
        }
        self.heap[i] = x;
        self.pos[x as usize] = i as u32;
    }

    fn sift_down(&mut self, mut i: usize) {
        let x = self.heap[i];
        let n = self.heap.len();
        loop {
            let l = 2 * i + 1;
            if l >= n {
                break;
            }
            let r = l + 1;
            let c = if r < n && self.better(self.heap[r], self.heap[l]) {
                r
            } else {
                l
            };
            if !self.better(self.heap[c], x) {
                break;
            }
            self.heap[i] = self.heap[c];
            self.pos[self.heap[i] as usize] = i as u32;
            i = c;
        }
        self.heap[i] = x;
        self.pos[x as usize] = i as u32;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pops_by_class_then_activity() {
        let mut h = Heuristic::new();
        h.grow(4);
        h.bump(Var::new(2));
        h.bump(Var::new(2));
        h.bump(Var::new(1));
        h.set_class(Var::new(3), 1);
        let order: Vec<u32> = std::iter::from_fn(|| h.pop()).map(|v| v.raw()).collect();
        assert_eq!(order, vec![3, 2, 1, 0]);
    }
}
