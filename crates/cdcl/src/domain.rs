//! Domain-specific heuristic modifications: per-variable levels, signs, bump factors and
//! initial activities, each in force while a condition literal is true.
//!
//! This is the core's half of clasp's domain heuristic (Gebser, Kaufmann, Romero, Otero,
//! Schaub, Wanko, "Domain-Specific Heuristics in Answer Set Programming", AAAI 2013;
//! clasp's `DomainHeuristic`). The core knows no atoms: a caller adds
//! [`Modification`]s of variables, and the decision heuristic (`heuristic.rs`) reads the
//! values in force. A modification is *active* while its condition literal is true (one
//! without condition always is). For every variable and kind the value in force is that
//! of the active modification of highest priority; among equal priorities the one
//! activated last, and among those activated together (the same condition literal, or
//! none) the one added last. With none active the variable has its defaults: level 0, no
//! sign, factor 1. What each kind does:
//! - `Level`: within a decision class, unassigned variables of a higher level are decided
//!   first (the heap's rank, `heuristic.rs`);
//! - `Sign`: a positive value decides the variable true, a negative one false, 0 cancels
//!   a sign of lower priority; it comes before the saved phase;
//! - `Factor`: the activity a conflict adds to the variable is multiplied by the value;
//! - `Init`: the value is added to the variable's activity once, when the next search
//!   starts, if the modification is active at the root then (clasp ignores an `init`
//!   whose condition is not fixed true, and so does this module).
//!
//! **Why this way.** clasp watches each condition, applies a modification when its
//! condition becomes true (if its priority is at least the priority in force) and swaps
//! the old value back when the decision level is undone. Because backtracking removes a
//! suffix of the trail, the modifications in force always form a stack, and that
//! procedure computes exactly the rule above. This module follows the rule directly and
//! lazily: only decisions read the values, so the trail is scanned for condition literals
//! just before a decision ([`Solver::sync_domain`]), from where the last scan stopped.
//! Each activation is remembered with its trail position; a backtrack deactivates those
//! at or above the new trail length. A change re-evaluates its variable's few
//! modifications of that kind (the *group*). Nothing of this runs without modifications
//! (`Solver::domain` is `None`), and unit propagation never looks at it.
//!
//! **Invariants.** `head ≤ trail.len()`; every entry with a condition is active iff its
//! condition literal is on the trail below `head` (`act` is that position plus one);
//! `undo` lists the active conditional entries by increasing activation position; the
//! heuristic holds, for every group, the value of its best active entry.

use aspire_base::HashMap;

use crate::assign::Assignment;
use crate::heuristic::Heuristic;
use crate::lit::{Lit, Var};
use crate::solver::Solver;

const NONE: u32 = u32::MAX;

/// What a [`Modification`] changes.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum Modifier {
    /// The decision level (higher levels are decided first).
    Level,
    /// The decision sign: positive true, negative false, 0 none.
    Sign,
    /// The factor of activity bumps.
    Factor,
    /// An amount added once to the initial activity.
    Init,
}

/// A conditional change of one variable's heuristic value (see the module documentation).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Modification {
    /// The variable.
    pub var: Var,
    /// What changes.
    pub modifier: Modifier,
    /// The value (clasp's 16-bit bias).
    pub value: i16,
    /// Higher priorities win.
    pub priority: u16,
    /// The literal under which it is in force; `None` for always.
    pub condition: Option<Lit>,
}

#[derive(Clone, Debug)]
struct Entry {
    m: Modification,
    /// The group of `(var, modifier)` (`NONE` for `Init`).
    group: u32,
    /// 0 for an unconditional entry, the activation position plus one for an active
    /// conditional one, `NONE` for an inactive one.
    act: u32,
    /// The next entry watching the same condition literal.
    next: u32,
}

/// The modifications of a solver and their state.
#[derive(Clone, Debug, Default)]
pub(crate) struct Domain {
    entries: Vec<Entry>,
    /// The entries of each `(var, modifier)`, by group.
    groups: Vec<(Var, Modifier, Vec<u32>)>,
    group_of: HashMap<(Var, Modifier), u32>,
    /// Per literal code, the first entry with that condition (`NONE`).
    watch: Vec<u32>,
    /// Active conditional entries by activation position.
    undo: Vec<u32>,
    /// The trail position up to which conditions were seen.
    head: usize,
    /// `Init` entries not yet applied.
    pending_init: Vec<u32>,
    /// Entries were added: the next scan starts from the bottom of the trail.
    rescan: bool,
    /// Whether a variable has any modification (for the statistics).
    has_mod: Vec<bool>,
}

impl Domain {
    fn add(&mut self, m: Modification) {
        let id = self.entries.len() as u32;
        let v = m.var.index();
        if self.has_mod.len() <= v {
            self.has_mod.resize(v + 1, false);
        }
        self.has_mod[v] = true;
        let group = if m.modifier == Modifier::Init {
            self.pending_init.push(id);
            NONE
        } else {
            let next = self.groups.len() as u32;
            let g = *self.group_of.entry((m.var, m.modifier)).or_insert(next);
            if g == next {
                self.groups.push((m.var, m.modifier, Vec::new()));
            }
            self.groups[g as usize].2.push(id);
            g
        };
        self.entries.push(Entry {
            m,
            group,
            act: if m.condition.is_none() { 0 } else { NONE },
            next: NONE,
        });
        self.rescan = true;
    }

    /// Rebuilds the watches and forgets every activation; the next scan starts at the
    /// bottom of the trail.
    fn reset(&mut self, num_vars: usize, heur: &mut Heuristic) {
        self.rescan = false;
        self.watch.clear();
        self.watch.resize(2 * num_vars, NONE);
        for i in (0..self.entries.len()).rev() {
            let e = &mut self.entries[i];
            if e.m.modifier == Modifier::Init {
                continue;
            }
            if let Some(c) = e.m.condition {
                e.act = NONE;
                e.next = self.watch[c.code()];
                self.watch[c.code()] = i as u32;
            }
        }
        self.undo.clear();
        self.head = 0;
        for g in 0..self.groups.len() {
            self.apply(g, heur);
        }
    }

    /// Activates the entries whose condition became true since the last scan.
    fn scan(&mut self, assign: &Assignment, heur: &mut Heuristic) {
        if self.rescan {
            self.reset(assign.num_vars(), heur);
        }
        let trail = assign.trail();
        while self.head < trail.len() {
            // Literals of variables made after the last reset have no watches.
            let code = trail[self.head].code();
            let mut e = self.watch.get(code).copied().unwrap_or(NONE);
            while e != NONE {
                let entry = &mut self.entries[e as usize];
                entry.act = self.head as u32 + 1;
                let (g, next) = (entry.group, entry.next);
                self.undo.push(e);
                self.apply(g as usize, heur);
                e = next;
            }
            self.head += 1;
        }
    }

    /// Deactivates the entries whose condition is no longer on a trail of `len` literals.
    fn backtrack(&mut self, len: usize, heur: &mut Heuristic) {
        self.head = self.head.min(len);
        while let Some(&e) = self.undo.last() {
            let entry = &mut self.entries[e as usize];
            if (entry.act as usize) <= len {
                break;
            }
            entry.act = NONE;
            let g = entry.group as usize;
            self.undo.pop();
            self.apply(g, heur);
        }
    }

    /// Puts the value of group `g`'s best active entry into the heuristic.
    fn apply(&self, g: usize, heur: &mut Heuristic) {
        let (var, modifier, members) = &self.groups[g];
        let mut best: Option<&Entry> = None;
        for &i in members {
            let e = &self.entries[i as usize];
            if e.act == NONE {
                continue;
            }
            // Members are in insertion order, so `>=` lets the later of equals win.
            if best.is_none_or(|b| (e.m.priority, e.act) >= (b.m.priority, b.act)) {
                best = Some(e);
            }
        }
        let value = best.map(|e| e.m.value);
        match modifier {
            Modifier::Level => heur.set_level(*var, value.unwrap_or(0)),
            Modifier::Sign => {
                heur.sign[var.index()] = match value.unwrap_or(0) {
                    0 => 0,
                    x if x > 0 => 2,
                    _ => 1,
                }
            }
            Modifier::Factor => heur.set_factor(*var, value.map_or(1.0, f64::from)),
            Modifier::Init => unreachable!("init entries have no group"),
        }
    }

    /// Adds the pending `Init` values that are in force at the root to the activities
    /// (per variable the best of them, as for the other kinds); the others are dropped.
    fn apply_init(&mut self, assign: &Assignment, heur: &mut Heuristic) {
        let mut pending = std::mem::take(&mut self.pending_init);
        // By variable, then by (priority, order): the last of a run is the best.
        pending.sort_by_key(|&i| {
            let m = &self.entries[i as usize].m;
            (m.var, m.priority, i)
        });
        pending.retain(|&i| {
            let m = &self.entries[i as usize].m;
            m.condition
                .is_none_or(|c| assign.is_true(c) && assign.level(c.var()) == 0)
        });
        for (k, &i) in pending.iter().enumerate() {
            let m = self.entries[i as usize].m;
            let last = pending
                .get(k + 1)
                .is_none_or(|&j| self.entries[j as usize].m.var != m.var);
            if last {
                heur.raise(m.var, f64::from(m.value));
            }
        }
    }

    fn has_mod(&self, v: Var) -> bool {
        self.has_mod.get(v.index()).copied().unwrap_or(false)
    }
}

impl Solver {
    /// Adds a domain heuristic modification (see the module documentation of
    /// `domain.rs`). The variable and the condition's variable must exist.
    pub fn add_modification(&mut self, m: Modification) {
        debug_assert!(m.var.index() < self.num_vars(), "unknown variable");
        debug_assert!(
            m.condition
                .is_none_or(|c| c.var().index() < self.num_vars()),
            "unknown condition variable"
        );
        self.domain.get_or_insert_with(Box::default).add(m);
    }

    /// Brings the heuristic's domain values up to date with the trail.
    pub(crate) fn sync_domain(&mut self) {
        if let Some(d) = self.domain.as_mut() {
            d.scan(&self.assign, &mut self.heur);
        }
    }

    /// Deactivates the modifications whose condition was undone (the trail now has
    /// `len` literals).
    pub(crate) fn backtrack_domain(&mut self, len: usize) {
        if let Some(d) = self.domain.as_mut() {
            d.backtrack(len, &mut self.heur);
        }
    }

    /// Applies the pending `Init` modifications (at the start of a search).
    pub(crate) fn init_domain(&mut self) {
        if let Some(d) = self.domain.as_mut()
            && !d.pending_init.is_empty()
        {
            d.apply_init(&self.assign, &mut self.heur);
        }
    }

    /// Whether a decision on `v` counts as a domain decision (`v` has a modification).
    pub(crate) fn is_domain_var(&self, v: Var) -> bool {
        self.domain.as_ref().is_some_and(|d| d.has_mod(v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Lit, SolveResult, Value};

    fn m(
        var: Var,
        modifier: Modifier,
        value: i16,
        priority: u16,
        cond: Option<Lit>,
    ) -> Modification {
        Modification {
            var,
            modifier,
            value,
            priority,
            condition: cond,
        }
    }

    /// The model of the first solve call, as the true variables.
    fn first_model(s: &mut Solver) -> Vec<u32> {
        assert_eq!(s.solve(&[]), SolveResult::Sat);
        (0..s.num_vars() as u32)
            .filter(|&v| s.value(Var::new(v).pos()) == Value::True)
            .collect()
    }

    #[test]
    fn sign_decides_true() {
        let mut s = Solver::default();
        let v: Vec<Var> = (0..3).map(|_| s.new_var()).collect();
        s.add_modification(m(v[1], Modifier::Sign, 1, 0, None));
        assert_eq!(first_model(&mut s), vec![1]);
        assert_eq!(s.stats().domain_decisions, 1);
    }

    #[test]
    fn level_orders_decisions() {
        // a ∨ b, both decided false by default: the one decided first is false.
        for (high, expect) in [(0usize, vec![1]), (1, vec![0])] {
            let mut s = Solver::default();
            let v: Vec<Var> = (0..2).map(|_| s.new_var()).collect();
            s.add_clause(&[v[0].pos(), v[1].pos()]);
            s.add_modification(m(v[high], Modifier::Level, 1, 0, None));
            assert_eq!(first_model(&mut s), expect, "level on {high}");
        }
    }

    #[test]
    fn condition_switches_a_sign() {
        // sign(b) = true while a; a is decided first (level), true or false by its sign.
        for (a_sign, expect) in [(1, vec![0, 1]), (-1, vec![])] {
            let mut s = Solver::default();
            let a = s.new_var();
            let b = s.new_var();
            s.add_modification(m(a, Modifier::Level, 1, 0, None));
            s.add_modification(m(a, Modifier::Sign, a_sign, 0, None));
            s.add_modification(m(b, Modifier::Sign, 1, 0, Some(a.pos())));
            assert_eq!(first_model(&mut s), expect, "sign of a {a_sign}");
        }
    }

    #[test]
    fn highest_priority_wins_and_later_breaks_ties() {
        let mut s = Solver::default();
        let v = s.new_var();
        let w = s.new_var();
        s.add_modification(m(v, Modifier::Sign, 1, 2, None));
        s.add_modification(m(v, Modifier::Sign, -1, 1, None));
        s.add_modification(m(w, Modifier::Sign, -1, 1, None));
        s.add_modification(m(w, Modifier::Sign, 1, 1, None));
        assert_eq!(first_model(&mut s), vec![0, 1]);
    }

    #[test]
    fn backtracking_restores_values() {
        let mut s = Solver::default();
        let a = s.new_var();
        let b = s.new_var();
        s.add_modification(m(b, Modifier::Level, 3, 0, None));
        s.add_modification(m(b, Modifier::Level, 7, 1, Some(a.pos())));
        s.add_modification(m(b, Modifier::Sign, 1, 0, Some(a.neg())));
        s.sync_domain();
        assert_eq!((s.heur.level[1], s.heur.sign[1]), (3, 0));
        s.new_level(a.pos());
        s.sync_domain();
        assert_eq!((s.heur.level[1], s.heur.sign[1]), (7, 0));
        s.backtrack(0);
        assert_eq!((s.heur.level[1], s.heur.sign[1]), (3, 0));
        s.new_level(a.neg());
        s.sync_domain();
        assert_eq!((s.heur.level[1], s.heur.sign[1]), (3, 2));
        s.backtrack(0);
        s.sync_domain();
        assert_eq!((s.heur.level[1], s.heur.sign[1]), (3, 0));
    }

    #[test]
    fn init_raises_the_initial_activity() {
        for (with_init, expect) in [(false, vec![1]), (true, vec![0])] {
            let mut s = Solver::default();
            let v: Vec<Var> = (0..2).map(|_| s.new_var()).collect();
            s.add_clause(&[v[0].pos(), v[1].pos()]);
            if with_init {
                s.add_modification(m(v[1], Modifier::Init, 10, 0, None));
                // An init under an open condition is ignored, as clasp ignores it.
                s.add_modification(m(v[0], Modifier::Init, 20, 0, Some(v[1].pos())));
            }
            assert_eq!(first_model(&mut s), expect, "init {with_init}");
        }
    }

    #[test]
    fn factor_scales_bumps() {
        let mut h = Heuristic::new();
        h.grow(2);
        h.set_factor(Var::new(1), 0.0);
        h.bump(Var::new(0));
        h.bump(Var::new(1));
        assert_eq!(h.activity, vec![1.0, 0.0]);
        h.set_factor(Var::new(1), 3.0);
        h.bump(Var::new(1));
        assert_eq!(h.activity, vec![1.0, 3.0]);
    }
}
