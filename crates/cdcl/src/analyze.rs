//! Conflict analysis: first unique implication point, recursive minimisation, glue.
//!
//! Starting from the violated clause, literals of the conflict level are resolved away in
//! reverse trail order until one remains: the first UIP (Marques-Silva & Sakallah,
//! GRASP 1999; Zhang et al., ICCAD 2001). The learnt clause is that literal, negated,
//! plus the literals of lower levels met on the way. Recursive minimisation (Sörensson &
//! Biere, "Minimizing learned clauses", SAT 2009) then drops every literal implied by
//! the others through reasons; an "abstract level" bit set prunes the search early. The
//! glue (LBD, Audemard & Simon, IJCAI 2009) is the number of distinct levels in the
//! clause.
//!
//! Reasons come in several forms: binary and long clauses are read directly; weight
//! constraints and propagators are asked for an explanation on demand (lazy reasons).
//! Literals assigned without reason above the root (decisions, enumeration flips) are
//! never resolved.
//!
//! # Preconditions (of `analyze`)
//! The conflict literals are all false, at least one is at the current decision level,
//! and the current level is above the enumeration floor.
//!
//! # Postconditions
//! `learnt[0]` is the negated UIP, `learnt[1]` (if any) has the highest level among the
//! rest, which is the returned backjump level; `seen` is all zero again.

use crate::assign::{Assignment, Reason};
use crate::lit::Lit;
use crate::solver::{Conflict, Solver};

impl Solver {
    /// Pushes the false literals of the conflict onto `out`.
    pub(crate) fn conflict_literals(&mut self, c: Conflict, out: &mut Vec<Lit>) {
        match c {
            Conflict::Binary(a, b) => {
                out.push(a);
                out.push(b);
            }
            Conflict::Long(cr) => out.extend_from_slice(self.arena.lits(cr)),
            Conflict::Weight(w) => self.weights.explain_conflict(w, &self.assign, out),
            Conflict::Prop(l, id, data) => {
                out.push(l);
                let start = out.len();
                self.props[id as usize]
                    .p
                    .explain(l, data, &self.assign, out);
                for x in &mut out[start..] {
                    *x = !*x;
                }
            }
            Conflict::Lits => out.extend_from_slice(&self.conflict_lits),
        }
    }

    /// Pushes the false literals of the reason clause of the true literal `p` (all but
    /// `p` itself). Returns `false` if `p` has no reason.
    pub(crate) fn reason_literals(&mut self, p: Lit, out: &mut Vec<Lit>) -> bool {
        match self.assign.reason(p.var()) {
            Reason::None => false,
            Reason::Unit => true,
            Reason::Binary(q) => {
                out.push(q);
                true
            }
            Reason::Long(cr) => {
                let lits = self.arena.lits(cr);
                debug_assert!(
                    lits[0] == p,
                    "a clause reason has its implied literal first"
                );
                out.extend_from_slice(&lits[1..]);
                true
            }
            Reason::Weight(w) => {
                self.weights.explain(w, p, &self.assign, out);
                true
            }
            Reason::Prop(id, data) => {
                let start = out.len();
                self.props[id as usize]
                    .p
                    .explain(p, data, &self.assign, out);
                for x in &mut out[start..] {
                    *x = !*x;
                }
                true
            }
        }
    }

    /// Marks a long learnt clause as used by analysis and refreshes its glue.
    fn touch_clause(&mut self, p: Lit) {
        if let Reason::Long(cr) = self.assign.reason(p.var())
            && self.arena.is_learnt(cr)
        {
            let glue = self.arena.glue(cr);
            if glue > self.config.tier1_glue {
                let g = glue_of(
                    &self.assign,
                    &mut self.level_stamp,
                    &mut self.stamp,
                    self.arena.lits(cr),
                );
                if g < glue {
                    self.arena.set_glue(cr, g);
                }
            }
            self.arena
                .set_used(cr, if glue <= self.config.tier2_glue { 2 } else { 1 });
        }
    }

    /// The number of distinct decision levels of `lits`.
    pub(crate) fn compute_glue(&mut self, lits: &[Lit]) -> u32 {
        glue_of(&self.assign, &mut self.level_stamp, &mut self.stamp, lits)
    }

    /// The glue of a clause added during the search: the distinct levels of its false
    /// literals, and the current level for an open or true one (it is asserted or
    /// satisfied there).
    pub(crate) fn added_clause_glue(&mut self, lits: &[Lit]) -> u32 {
        self.stamp += 1;
        let dl = self.assign.decision_level() as usize;
        if self.level_stamp.len() < dl + 1 {
            self.level_stamp.resize(dl + 1, 0);
        }
        let mut n = 0;
        for &l in lits {
            let lv = if self.assign.is_false(l) {
                self.assign.level(l.var()) as usize
            } else {
                dl
            };
            if self.level_stamp[lv] != self.stamp {
                self.level_stamp[lv] = self.stamp;
                n += 1;
            }
        }
        n.max(1)
    }

    /// 1-UIP analysis of `conflict` (literals in `self.reason_buf`). Leaves the learnt
    /// clause in `self.learnt` and returns `(backjump level, glue)`.
    pub(crate) fn analyze(&mut self, conflict_lits: &[Lit]) -> (u32, u32) {
        let dl = self.assign.decision_level();
        let bump_all = self.config.bump_reasons;
        let mut learnt = std::mem::take(&mut self.learnt);
        learnt.clear();
        learnt.push(Lit::UNDEF);
        let mut buf = std::mem::take(&mut self.reason_buf);
        buf.clear();
        buf.extend_from_slice(conflict_lits);
        let mut path = 0usize;
        let mut idx = self.assign.trail.len();
        loop {
            for &q in &buf {
                let v = q.var();
                if self.seen[v.index()] == 0 {
                    let lv = self.assign.level(v);
                    if lv == 0 {
                        continue;
                    }
                    self.seen[v.index()] = 1;
                    if bump_all {
                        self.heur.bump(v);
                    }
                    if lv >= dl {
                        path += 1;
                    } else {
                        learnt.push(q);
                    }
                }
            }
            // The next literal of the conflict level to resolve.
            let p = loop {
                idx -= 1;
                let l = self.assign.trail[idx];
                if self.seen[l.var().index()] != 0 {
                    break l;
                }
            };
            self.seen[p.var().index()] = 0;
            path -= 1;
            if path == 0 {
                learnt[0] = !p;
                break;
            }
            buf.clear();
            self.touch_clause(p);
            let has = self.reason_literals(p, &mut buf);
            debug_assert!(has, "a non-UIP literal of the conflict level has a reason");
        }
        self.reason_buf = buf;

        // Minimise.
        let before = learnt.len();
        self.to_clear.clear();
        for &l in &learnt[1..] {
            self.to_clear.push(l.var());
        }
        if self.config.minimize && learnt.len() > 1 {
            let mut abstract_levels = 0u32;
            for &l in &learnt[1..] {
                abstract_levels |= 1 << (self.assign.level(l.var()) & 31);
            }
            let mut j = 1;
            for i in 1..learnt.len() {
                let l = learnt[i];
                let keep = matches!(self.assign.reason(l.var()), Reason::None)
                    || !self.redundant(l, abstract_levels);
                if keep {
                    learnt[j] = l;
                    j += 1;
                }
            }
            learnt.truncate(j);
        }
        for k in 0..self.to_clear.len() {
            let v = self.to_clear[k];
            self.seen[v.index()] = 0;
        }
        self.stats.minimized_literals += (before - learnt.len()) as u64;

        // Backjump level: the highest level among the rest, moved to position 1.
        let mut bj = 0;
        if learnt.len() > 1 {
            let mut best = 1;
            for i in 2..learnt.len() {
                if self.assign.level(learnt[i].var()) > self.assign.level(learnt[best].var()) {
                    best = i;
                }
            }
            learnt.swap(1, best);
            bj = self.assign.level(learnt[1].var());
        }
        if !bump_all {
            for &l in &learnt {
                self.heur.bump(l.var());
            }
        }
        let glue = self.compute_glue(&learnt);
        self.learnt = learnt;
        (bj, glue)
    }

    /// Whether `l` (false, in the learnt clause) is implied by other literals of the
    /// clause through reasons. Marks proven literals as seen (and remembers them in
    /// `to_clear`).
    fn redundant(&mut self, l: Lit, abstract_levels: u32) -> bool {
        let mut stack = std::mem::take(&mut self.min_stack);
        stack.clear();
        stack.push(!l);
        let top = self.to_clear.len();
        let mut buf = std::mem::take(&mut self.min_buf);
        let mut ok = true;
        'dfs: while let Some(p) = stack.pop() {
            buf.clear();
            // `p` is true; its reason's other literals are false.
            self.reason_literals(p, &mut buf);
            for &q in &buf {
                let v = q.var();
                if self.seen[v.index()] != 0 || self.assign.level(v) == 0 {
                    continue;
                }
                let has_reason = !matches!(self.assign.reason(v), Reason::None);
                if has_reason && (abstract_levels & (1 << (self.assign.level(v) & 31))) != 0 {
                    self.seen[v.index()] = 1;
                    stack.push(!q);
                    self.to_clear.push(v);
                } else {
                    for k in top..self.to_clear.len() {
                        let x = self.to_clear[k];
                        self.seen[x.index()] = 0;
                    }
                    self.to_clear.truncate(top);
                    ok = false;
                    break 'dfs;
                }
            }
        }
        self.min_stack = stack;
        self.min_buf = buf;
        ok
    }
}

/// The number of distinct decision levels of `lits`, using `stamps` as scratch.
fn glue_of(assign: &Assignment, stamps: &mut Vec<u64>, stamp: &mut u64, lits: &[Lit]) -> u32 {
    *stamp += 1;
    let need = assign.decision_level() as usize + 1;
    if stamps.len() < need {
        stamps.resize(need, 0);
    }
    let mut n = 0;
    for &l in lits {
        let lv = assign.level(l.var()) as usize;
        if stamps[lv] != *stamp {
            stamps[lv] = *stamp;
            n += 1;
        }
    }
    n
}
