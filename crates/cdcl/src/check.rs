//! Full invariant checkers, for tests and debugging.
//!
//! [`Solver::check_invariants`] verifies, in time linear in the size of the solver:
//! - values: `value(l)` and `value(¬l)` are opposite, a variable is assigned iff it is on
//!   the trail, exactly once, at its recorded position;
//! - levels: the trail's levels never decrease, each level starts where its `LevelInfo`
//!   says, and decisions open their level;
//! - reasons: a clause reason has the implied literal first and all other literals false
//!   and earlier on the trail; a binary reason's other literal is false and earlier;
//! - watches: every live long clause is watched by exactly its first two literals, and
//!   every watch points to a live clause that watches that literal; when the propagation
//!   queue is empty, no clause has a false watched literal unless it is satisfied or the
//!   other watched literal is true... (the two-watched-literal invariant);
//! - weight constraints: each slack equals its definition from the processed prefix of
//!   the trail.
//!
//! The checks are cheap enough to run after every step of a small test, and they are only
//! compiled into calls when tests ask for them; the search itself never runs them.

use crate::assign::Reason;
use crate::lit::{Lit, Value};
use crate::solver::Solver;

impl Solver {
    /// Checks every internal invariant; returns a description of the first violation.
    pub fn check_invariants(&self) -> Result<(), String> {
        let a = &self.assign;
        let n = a.num_vars();
        let mut on_trail = vec![false; n];
        for (i, &l) in a.trail.iter().enumerate() {
            let v = l.var().index();
            if on_trail[v] {
                return Err(format!("{l:?} is on the trail twice"));
            }
            on_trail[v] = true;
            if a.value(l) != Value::True || a.value(!l) != Value::False {
                return Err(format!("trail literal {l:?} is not true"));
            }
            if a.trail_pos(l.var()) as usize != i {
                return Err(format!(
                    "{l:?} has position {} but sits at {i}",
                    a.trail_pos(l.var())
                ));
            }
        }
        for (v, &on) in on_trail.iter().enumerate() {
            let p = crate::lit::Var::new(v as u32).pos();
            if (a.vals[p.code()] != 0) != on {
                return Err(format!(
                    "variable {v} is assigned iff on the trail: violated"
                ));
            }
            if a.vals[p.code()] != -a.vals[(!p).code()] {
                return Err(format!("variable {v} has inconsistent literal values"));
            }
        }
        // Levels.
        let mut prev = 0;
        for (i, &l) in a.trail.iter().enumerate() {
            let lv = a.level(l.var());
            if lv < prev {
                return Err(format!("trail levels decrease at {i}"));
            }
            if lv > a.decision_level() {
                return Err(format!("{l:?} has level {lv} above the decision level"));
            }
            prev = lv;
        }
        for (k, info) in a.levels.iter().enumerate() {
            let lv = k as u32 + 1;
            let start = info.start as usize;
            if start > a.trail.len() {
                return Err(format!("level {lv} starts beyond the trail"));
            }
            if info.decision != Lit::UNDEF && a.trail.get(start) != Some(&info.decision) {
                return Err(format!("level {lv} does not start with its decision"));
            }
            if let Some(&l) = a.trail.get(start)
                && a.level(l.var()) < lv
                && info.decision != Lit::UNDEF
            {
                return Err(format!("level {lv} starts with a literal of a lower level"));
            }
        }
        // Reasons.
        for &l in &a.trail {
            let pos = a.trail_pos(l.var());
            let earlier_false = |q: Lit| a.is_false(q) && a.trail_pos(q.var()) < pos;
            match a.reason(l.var()) {
                Reason::Binary(q) if !earlier_false(q) => {
                    return Err(format!(
                        "binary reason of {l:?} is not an earlier false literal"
                    ));
                }
                Reason::Long(cr) => {
                    if self.arena.is_garbage(cr) {
                        return Err(format!("reason of {l:?} is a deleted clause"));
                    }
                    let lits = self.arena.lits(cr);
                    if lits[0] != l {
                        return Err(format!("reason of {l:?} does not have it first"));
                    }
                    if !lits[1..].iter().all(|&q| earlier_false(q)) {
                        return Err(format!(
                            "reason of {l:?} has a literal that is not earlier false"
                        ));
                    }
                }
                _ => {}
            }
        }
        // Watches.
        let mut watched = std::collections::BTreeMap::new();
        for (code, ws) in self.watches.iter().enumerate() {
            for w in ws {
                if self.arena.is_garbage(w.cref) {
                    return Err(format!("watch of a deleted clause in list {code}"));
                }
                let lits = self.arena.lits(w.cref);
                let wl = !Lit::from_code(code as u32);
                if lits[0] != wl && lits[1] != wl {
                    return Err(format!(
                        "clause {:?} is in the list of {wl:?} but does not watch it",
                        w.cref
                    ));
                }
                *watched.entry(w.cref).or_insert(0) += 1;
            }
        }
        for cr in self.arena.refs() {
            if self.arena.is_garbage(cr) {
                continue;
            }
            if watched.get(&cr).copied().unwrap_or(0) != 2 {
                return Err(format!("clause {cr:?} is not watched exactly twice"));
            }
            if self.qhead == a.trail.len() && self.pending_conflict.is_none() {
                let lits = self.arena.lits(cr);
                let sat = lits.iter().any(|&q| a.is_true(q));
                if !sat && (a.is_false(lits[0]) || a.is_false(lits[1])) {
                    let open = lits.iter().filter(|&&q| a.is_unassigned(q)).count();
                    if open >= 1 && (a.is_false(lits[0]) && a.is_false(lits[1]) || open >= 2) {
                        return Err(format!(
                            "clause {cr:?} violates the watch invariant: {lits:?}"
                        ));
                    }
                }
            }
        }
        // Weight constraints.
        if self.qhead == a.trail.len() {
            for (i, c) in self.weights.cons.iter().enumerate() {
                if c.dead {
                    continue;
                }
                let fals: i64 = c
                    .lits
                    .iter()
                    .filter(|&&(l, _)| a.is_false(l))
                    .map(|&(_, w)| w as i64)
                    .sum();
                if c.slack != c.total_slack - fals {
                    return Err(format!(
                        "weight constraint {i} has slack {} instead of {}",
                        c.slack,
                        c.total_slack - fals
                    ));
                }
            }
        }
        Ok(())
    }
}
