//! Unit propagation to a fixpoint, then the propagators; and backtracking.
//!
//! For each literal `p` taken from the propagation queue (the trail suffix from
//! `qhead`), in this order: the binary implications of `p`, the long clauses watching
//! `¬p` (see `watch.rs`), the weight constraints containing `¬p` (see `weight.rs`), and
//! the notifications of propagators watching `p`. The first conflict stops the loop.
//! When the queue is empty, the scheduled propagators run in priority order; any new
//! assignment sends the loop back to unit propagation (see `propagator.rs`).
//!
//! # Postconditions (of `propagate`)
//! Either a conflict is returned, or the queue is empty and no propagator is scheduled.

use crate::assign::Reason;
use crate::clause::HEADER;
use crate::lit::Lit;
use crate::propagator::{Context, PropId};
use crate::solver::{Conflict, Solver};
use crate::watch::Watch;

impl Solver {
    /// Unit propagation over clauses and weight constraints.
    pub(crate) fn bcp(&mut self) -> Option<Conflict> {
        while self.qhead < self.assign.trail.len() {
            let p = self.assign.trail[self.qhead];
            let pos = self.qhead as u32;
            self.qhead += 1;
            self.stats.propagations += 1;

            // Binary clauses `¬p ∨ q`.
            for &q in &self.bins[p.code()] {
                let v = self.assign.vals[q.code()];
                if v > 0 {
                    continue;
                }
                if v < 0 {
                    return Some(Conflict::Binary(!p, q));
                }
                self.assign.assign(q, Reason::Binary(!p));
            }

            // Long clauses watching `¬p`.
            if let Some(c) = self.propagate_long(p) {
                return Some(c);
            }

            // Weight constraints containing `¬p`.
            if !self.weights.occ[p.code()].is_empty() {
                match self.weights.propagate(p, pos, &mut self.assign) {
                    Ok(n) => self.stats.weight_propagations += n,
                    Err(c) => return Some(Conflict::Weight(c)),
                }
            }

            // Propagator watches of `p`.
            if !self.prop_watches[p.code()].is_empty() {
                for &(id, data) in &self.prop_watches[p.code()] {
                    let slot = &mut self.props[id as usize];
                    if slot.p.notify(p, data) {
                        slot.scheduled = true;
                    }
                }
            }
        }
        None
    }

    /// Visits the long clauses watching `¬p` (`p` just became true).
    ///
    /// For each watch: a true blocker skips the clause without touching the arena;
    /// otherwise the false literal is moved to position 1, a true first literal becomes
    /// the new blocker, and else a non-false replacement is searched from the clause's
    /// saved position, wrapping around (see `clause.rs`). Without replacement the first
    /// literal is implied, or the clause is in conflict.
    fn propagate_long(&mut self, p: Lit) -> Option<Conflict> {
        let false_lit = !p;
        let mut ws = std::mem::take(&mut self.watches[p.code()]);
        let n = ws.len();
        let (mut i, mut j) = (0, 0);
        let mut conflict = None;
        let words = &mut self.arena.words;
        while i < n {
            let w = ws[i];
            i += 1;
            if self.assign.vals[w.blocker.code()] > 0 {
                ws[j] = w;
                j += 1;
                continue;
            }
            let c = w.cref.0 as usize;
            let len = words[c].raw() as usize;
            let lits = &mut words[c + HEADER..c + HEADER + len];
            if lits[0] == false_lit {
                lits.swap(0, 1);
            }
            debug_assert!(
                lits[1] == false_lit,
                "a watch points at a clause that does not watch the literal"
            );
            let first = lits[0];
            if first != w.blocker && self.assign.vals[first.code()] > 0 {
                ws[j] = Watch {
                    blocker: first,
                    cref: w.cref,
                };
                j += 1;
                continue;
            }
            // Look for a new literal to watch, from the saved position on.
            let saved = words[c + 2].raw() as usize;
            let lits = &mut words[c + HEADER..c + HEADER + len];
            let saved = if saved < len { saved } else { 2 };
            let vals = &self.assign.vals;
            let mut found = usize::MAX;
            for (k, l) in lits.iter().enumerate().skip(saved) {
                if vals[l.code()] >= 0 {
                    found = k;
                    break;
                }
            }
            if found == usize::MAX {
                for (k, l) in lits[..saved].iter().enumerate().skip(2) {
                    if vals[l.code()] >= 0 {
                        found = k;
                        break;
                    }
                }
            }
            if found != usize::MAX {
                let l = lits[found];
                lits[1] = l;
                lits[found] = false_lit;
                words[c + 2] = Lit::from_code(found as u32);
                self.watches[(!l).code()].push(Watch {
                    blocker: first,
                    cref: w.cref,
                });
                continue;
            }
            ws[j] = Watch {
                blocker: first,
                cref: w.cref,
            };
            j += 1;
            if self.assign.vals[first.code()] < 0 {
                conflict = Some(Conflict::Long(w.cref));
                while i < n {
                    ws[j] = ws[i];
                    i += 1;
                    j += 1;
                }
                break;
            }
            self.assign.assign(first, Reason::Long(w.cref));
        }
        ws.truncate(j);
        self.watches[p.code()] = ws;
        conflict
    }

    /// Unit propagation, then the propagators, to a common fixpoint.
    pub(crate) fn propagate(&mut self) -> Option<Conflict> {
        if let Some(c) = self.pending_conflict.take() {
            return Some(c);
        }
        if self.assign.decision_level() == 0 && !self.pending_units.is_empty() {
            let units = std::mem::take(&mut self.pending_units);
            for l in units {
                match self.assign.value(l) {
                    crate::lit::Value::True => {}
                    crate::lit::Value::False => return Some(self.unit_conflict(l)),
                    crate::lit::Value::Unassigned => self.assign.assign(l, Reason::None),
                }
            }
        }
        'outer: loop {
            if let Some(c) = self.bcp() {
                return Some(c);
            }
            for id in std::mem::take(&mut self.props_reschedule) {
                self.props[id as usize].scheduled = true;
            }
            for k in 0..self.prop_order.len() {
                let id = self.prop_order[k];
                if !self.props[id as usize].scheduled {
                    continue;
                }
                self.props[id as usize].scheduled = false;
                let before = self.assign.trail.len();
                self.with_propagator(PropId(id), |p, ctx: &mut Context<'_>| p.propagate(ctx));
                if let Some(c) = self.pending_conflict.take() {
                    return Some(c);
                }
                if self.assign.trail.len() != before || self.qhead < self.assign.trail.len() {
                    continue 'outer;
                }
                if !self.props_reschedule.is_empty() {
                    continue 'outer;
                }
            }
            return None;
        }
    }

    fn unit_conflict(&mut self, l: Lit) -> Conflict {
        self.conflict_lits.clear();
        self.conflict_lits.push(l);
        Conflict::Lits
    }

    /// Undoes every level above `level`.
    pub(crate) fn backtrack(&mut self, level: u32) {
        if self.assign.decision_level() <= level {
            return;
        }
        let start = self.assign.levels[level as usize].start as usize;
        let jump = self.assign.decision_level() - level;
        let phase_saving = self.config.phase_saving && jump >= self.config.save_min_jump;
        for i in (start..self.assign.trail.len()).rev() {
            let l = self.assign.trail[i];
            let v = l.var();
            self.assign.vals[l.code()] = 0;
            self.assign.vals[(!l).code()] = 0;
            if phase_saving {
                self.heur.saved[v.index()] = 1 + l.is_positive() as u8;
            }
            self.heur.insert(v);
        }
        self.assign.trail.truncate(start);
        self.assign.levels.truncate(level as usize);
        self.backtrack_domain(start);
        self.qhead = self.qhead.min(start);
        self.weights.backtrack(start as u32);
        self.pending_conflict = None;
        if self.bt_level > level {
            self.bt_level = level;
        }
        for k in 0..self.props.len() {
            self.props[k].p.undo(&self.assign, level);
            self.props[k].scheduled = true;
        }
    }

    /// Opens a new decision level with `lit` as its decision (`Lit::UNDEF` for an empty
    /// assumption level).
    pub(crate) fn new_level(&mut self, lit: Lit) {
        self.assign.levels.push(crate::assign::LevelInfo {
            start: self.assign.trail.len() as u32,
            decision: lit,
        });
        if lit != Lit::UNDEF {
            self.assign.assign(lit, Reason::None);
        }
    }
}
