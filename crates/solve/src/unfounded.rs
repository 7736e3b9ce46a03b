//! The unfounded-set propagator: source pointers and loop nogoods on non-tight parts.
//!
//! A set `U` of atoms is *unfounded* under an assignment if every rule that could
//! derive an atom of `U` either has a false body or depends positively on `U` itself
//! (Van Gelder, Ross, Schlipf 1991). Atoms of an unfounded set must be false in every
//! stable model extending the assignment, and the completion alone does not see that on
//! positive cycles. Following smodels' source pointers and clasp's
//! `DefaultUnfoundedCheck` (Gebser, Kaufmann, Schaub, AIJ 2012, §4-5; Gebser, Kaufmann,
//! Neumann, Schaub, "Conflict-driven answer set solving", IJCAI 2007):
//!
//! - every atom of a non-trivial SCC keeps a *source*: a body that is not false and whose
//!   positive literals inside the SCC are themselves sourced. Sources are only given in a
//!   bottom-up order (from bodies whose internal atoms are all sourced), so the source
//!   graph is acyclic and every sourced atom has a well-founded derivation in the
//!   current non-false part;
//! - when a source body becomes false (a watched event), the atoms it sources lose their
//!   source, and so, transitively, do atoms sourced by bodies that now contain an
//!   unsourced atom;
//! - the propagator then looks for new sources for the atoms that lost theirs; the
//!   non-false atoms left without source form an unfounded set `U`;
//! - each atom `a` of `U` is made false by its *loop nogood*
//!   `a → ⋁ { B : B external support of U }` (the external bodies, all false, are
//!   collected once for the set: clasp's `common` reasons). For an open atom the
//!   nogood is learnt as a clause: it propagates on its own in later parts of the
//!   search, without the check, and is deleted like any learnt clause once it stops
//!   being useful. A true `a ∈ U` is a conflict whose lazy reason is the nogood: no
//!   clause is stored for it (as in clasp), the conflict's learnt clause takes its place.
//!
//! **Weight bodies** (clasp's extended bodies) need care: an internal literal may
//! *circularly* depend on the body itself (`{b}. a :- 1 {a; b}.`: once `a` is sourced
//! by the body, both literals are "sourced", yet `a` is unfounded as soon as `b` is
//! false). Each weight body therefore keeps a *watch set* `WS` of literals whose weights
//! justify it, with the sum `W(WS)`; the body is a valid source iff it is not false and
//! `W(WS) ≥ bound`. Literals enter `WS` only while the body sources no atom (then no
//! sourced atom can depend on it): non-false external literals, and internal atoms when
//! they get a source. A literal leaves `WS` when it becomes false or (internal) loses
//! its source; if `W(WS)` drops below the bound, the body stops being a source.
//! All literals of weight bodies are watched for becoming false.
//!
//! Invariants: `unsourced[b]` of a normal body counts its internal atoms without
//! source; a weight body with `W(WS) < bound` sources no atom, and every literal of
//! `WS` is non-false (up to unprocessed events) and, if internal, sourced. After
//! `propagate` without conflict every non-false atom of the graph has a source. Atoms
//! that are false and unsourced are *parked*; after backtracking the propagator is
//! called again (the core reschedules it) and re-sources the parked atoms that are no
//! longer false. Events lost by `undo` concern literals that the backtrack unassigned
//! (every level reaches the propagators' fixpoint before the next decision).

use aspire_cdcl::{Assignment, Context, Lit, PRIORITY_UNFOUNDED, Propagator, Value};

const NONE: u32 = u32::MAX;
/// Marks the watch data of a weight-body literal.
const EXT: u32 = 1 << 31;

/// An atom of a non-trivial SCC.
#[derive(Clone, Debug)]
pub(crate) struct UfsAtom {
    pub(crate) lit: Lit,
    pub(crate) scc: u32,
    /// Body nodes of the rules deriving this atom.
    pub(crate) bodies: Vec<u32>,
    /// Body nodes in which this atom is an internal positive literal, with its position
    /// among the literals of a weight body (`NONE` for normal bodies).
    pub(crate) succs: Vec<(u32, u32)>,
    source: u32,
}

/// The body of rules of SCC atoms.
#[derive(Clone, Debug)]
pub(crate) struct UfsBody {
    pub(crate) lit: Lit,
    /// Atoms (of one SCC) derived by rules with this body.
    pub(crate) heads: Vec<u32>,
    /// Internal positive atoms (in the heads' SCC).
    pub(crate) preds: Vec<u32>,
    /// For weight bodies: the literals, bound and watch set.
    pub(crate) weight: Option<Box<WeightSource>>,
    unsourced: u32,
    source_of: u32,
}

/// The source condition of a weight body (see the module documentation).
#[derive(Clone, Debug)]
pub(crate) struct WeightSource {
    bound: i64,
    /// `(literal, weight, internal atom or NONE)`.
    lits: Vec<(Lit, i64, u32)>,
    in_ws: Vec<bool>,
    ws_sum: i64,
}

impl UfsAtom {
    pub(crate) fn new(lit: Lit, scc: u32) -> UfsAtom {
        UfsAtom {
            lit,
            scc,
            bodies: Vec::new(),
            succs: Vec::new(),
            source: NONE,
        }
    }
}

impl UfsBody {
    pub(crate) fn new(
        lit: Lit,
        preds: Vec<u32>,
        weight: Option<(i64, Vec<(Lit, i64, u32)>)>,
    ) -> UfsBody {
        let unsourced = preds.len() as u32;
        let weight = weight.map(|(bound, lits)| {
            Box::new(WeightSource {
                bound,
                in_ws: vec![false; lits.len()],
                lits,
                ws_sum: 0,
            })
        });
        UfsBody {
            lit,
            heads: Vec::new(),
            preds,
            weight,
            unsourced,
            source_of: 0,
        }
    }
}

/// The unfounded-set check as a propagator.
#[derive(Debug)]
pub(crate) struct Unfounded {
    atoms: Vec<UfsAtom>,
    bodies: Vec<UfsBody>,
    /// Source bodies that became false.
    queue: Vec<u32>,
    /// Weight-body literals that became false while in their body's watch set:
    /// `(body, position)`.
    ws_queue: Vec<(u32, u32)>,
    /// Watch data of weight-body literals (`EXT | index`): `(body, position)`.
    ext: Vec<(u32, u32)>,
    /// Atoms without source that the next pass must look at; membership flag shared
    /// with `parked`.
    unsourced: Vec<u32>,
    in_unsourced: Vec<bool>,
    /// Atoms without source that were false at the last pass: they need no source
    /// until backtracking unassigns them, so passes do not scan them.
    parked: Vec<u32>,
    /// Whether `parked` must be revisited (after backtracking).
    dirty: bool,
    /// Scratch: membership of the unfounded set being reported.
    in_set: Vec<bool>,
    /// Lazy reasons of the conflicts (a true atom of an unfounded set): (decision level,
    /// antecedents).
    reasons: Vec<(u32, Vec<Lit>)>,
    stack: Vec<u32>,
    /// Scratch: the literals of one loop nogood.
    clause: Vec<Lit>,
    /// Number of unfounded sets found, one per SCC and pass (statistics).
    pub(crate) found: u64,
    /// Atoms made false, or found true (a conflict), by a loop nogood (statistics).
    pub(crate) loop_nogoods: u64,
}

impl Unfounded {
    pub(crate) fn new(atoms: Vec<UfsAtom>, bodies: Vec<UfsBody>) -> Unfounded {
        let n = atoms.len();
        let mut u = Unfounded {
            atoms,
            bodies,
            queue: Vec::new(),
            ws_queue: Vec::new(),
            ext: Vec::new(),
            unsourced: (0..n as u32).collect(),
            in_unsourced: vec![true; n],
            parked: Vec::new(),
            dirty: false,
            in_set: vec![false; n],
            reasons: Vec::new(),
            stack: Vec::new(),
            clause: Vec::new(),
            found: 0,
            loop_nogoods: 0,
        };
        for b in 0..u.bodies.len() {
            for k in 0..u.bodies[b].heads.len() {
                let h = u.bodies[b].heads[k] as usize;
                u.atoms[h].bodies.push(b as u32);
            }
            match &u.bodies[b].weight {
                None => {
                    for k in 0..u.bodies[b].preds.len() {
                        let p = u.bodies[b].preds[k] as usize;
                        u.atoms[p].succs.push((b as u32, NONE));
                    }
                }
                Some(ws) => {
                    for (pos, &(_, _, int)) in ws.lits.iter().enumerate() {
                        if int != NONE {
                            u.atoms[int as usize].succs.push((b as u32, pos as u32));
                        }
                    }
                }
            }
        }
        for b in &mut u.bodies {
            b.unsourced = b.preds.len() as u32;
        }
        for a in &mut u.atoms {
            a.bodies.sort_unstable();
            a.bodies.dedup();
            a.succs.sort_unstable();
            a.succs.dedup();
        }
        u
    }

    /// Whether body `b` can source its heads. For a weight body below its bound, first
    /// adds every eligible literal to its watch set (safe: it sources nothing).
    fn valid(&mut self, b: u32, asg: &Assignment) -> bool {
        let atoms = &self.atoms;
        let body = &mut self.bodies[b as usize];
        if asg.is_false(body.lit) {
            return false;
        }
        match &mut body.weight {
            None => body.unsourced == 0,
            Some(ws) => {
                if ws.ws_sum < ws.bound {
                    debug_assert!(body.source_of == 0, "a weight source is below its bound");
                    for (pos, &(l, w, int)) in ws.lits.iter().enumerate() {
                        if !ws.in_ws[pos]
                            && !asg.is_false(l)
                            && (int == NONE || atoms[int as usize].source != NONE)
                        {
                            ws.in_ws[pos] = true;
                            ws.ws_sum += w;
                        }
                    }
                }
                ws.ws_sum >= ws.bound
            }
        }
    }

    /// Removes literal `pos` of weight body `b` from its watch set. Returns whether the
    /// body thereby stopped being a valid source of some atom.
    fn leave_ws(&mut self, b: u32, pos: u32) -> bool {
        let body = &mut self.bodies[b as usize];
        let ws = body
            .weight
            .as_mut()
            .expect("watch-set events concern weight bodies");
        if !ws.in_ws[pos as usize] {
            return false;
        }
        ws.in_ws[pos as usize] = false;
        let before = ws.ws_sum;
        ws.ws_sum -= ws.lits[pos as usize].1;
        before >= ws.bound && ws.ws_sum < ws.bound && body.source_of > 0
    }

    fn mark_unsourced(&mut self, a: u32) {
        if !self.in_unsourced[a as usize] {
            self.in_unsourced[a as usize] = true;
            self.unsourced.push(a);
        }
    }

    /// Removes the source of the heads of `b` that it sources, and transitively of atoms
    /// whose source depended on them.
    fn unsource_heads(&mut self, b: u32) {
        for k in 0..self.bodies[b as usize].heads.len() {
            let h = self.bodies[b as usize].heads[k];
            if self.atoms[h as usize].source == b {
                self.remove_source(h);
            }
        }
    }

    /// Removes the source of `a` and, transitively, of atoms whose source depended on it.
    fn remove_source(&mut self, a: u32) {
        self.stack.clear();
        self.stack.push(a);
        while let Some(x) = self.stack.pop() {
            let src = self.atoms[x as usize].source;
            if src == NONE {
                continue;
            }
            self.bodies[src as usize].source_of -= 1;
            self.atoms[x as usize].source = NONE;
            self.mark_unsourced(x);
            for k in 0..self.atoms[x as usize].succs.len() {
                let (s, pos) = self.atoms[x as usize].succs[k];
                let lost = if pos == NONE {
                    let body = &mut self.bodies[s as usize];
                    body.unsourced += 1;
                    body.unsourced == 1 && body.source_of > 0
                } else {
                    self.leave_ws(s, pos)
                };
                if lost {
                    for &h in &self.bodies[s as usize].heads {
                        if self.atoms[h as usize].source == s {
                            self.stack.push(h);
                        }
                    }
                }
            }
        }
    }

    /// Makes `b` the source of `a` and passes sources on to atoms whose bodies thereby
    /// become valid.
    fn set_source(&mut self, a: u32, b: u32, asg: &Assignment) {
        self.atoms[a as usize].source = b;
        self.bodies[b as usize].source_of += 1;
        self.stack.clear();
        self.stack.push(a);
        while let Some(x) = self.stack.pop() {
            for k in 0..self.atoms[x as usize].succs.len() {
                let (s, pos) = self.atoms[x as usize].succs[k];
                let body = &mut self.bodies[s as usize];
                let gained = match &mut body.weight {
                    None => {
                        body.unsourced -= 1;
                        body.unsourced == 0
                    }
                    Some(ws) => {
                        let p = pos as usize;
                        if !ws.in_ws[p]
                            && (ws.ws_sum < ws.bound || body.source_of == 0)
                            && !asg.is_false(ws.lits[p].0)
                        {
                            ws.in_ws[p] = true;
                            ws.ws_sum += ws.lits[p].1;
                        }
                        ws.ws_sum >= ws.bound
                    }
                };
                if gained && self.valid(s, asg) {
                    for k2 in 0..self.bodies[s as usize].heads.len() {
                        let h = self.bodies[s as usize].heads[k2];
                        let ha = &self.atoms[h as usize];
                        if ha.source == NONE && !asg.is_false(ha.lit) {
                            self.atoms[h as usize].source = s;
                            self.bodies[s as usize].source_of += 1;
                            self.stack.push(h);
                        }
                    }
                }
            }
        }
    }

    /// The antecedents of "the atoms of `set` are unfounded": the negations of the
    /// external bodies (false) and, for non-false weight bodies, of their false literals
    /// outside the set.
    fn loop_reason(&self, set: &[u32], in_set: &[bool], asg: &Assignment) -> Vec<Lit> {
        let mut out = Vec::new();
        for &a in set {
            for &b in &self.atoms[a as usize].bodies {
                let body = &self.bodies[b as usize];
                match &body.weight {
                    None => {
                        if body.preds.iter().any(|&p| in_set[p as usize]) {
                            continue;
                        }
                        debug_assert!(
                            asg.is_false(body.lit),
                            "an external body of an unfounded set is false"
                        );
                        out.push(!body.lit);
                    }
                    Some(ws) => {
                        if asg.is_false(body.lit) {
                            out.push(!body.lit);
                        } else {
                            for &(l, _, int) in &ws.lits {
                                if asg.is_false(l) && (int == NONE || !in_set[int as usize]) {
                                    out.push(!l);
                                }
                            }
                        }
                    }
                }
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }
}

impl Unfounded {
    /// Makes the atoms of the unfounded set `set`, whose loop nogoods have the
    /// antecedents `reason`, false: the open ones through their loop nogood, learnt as
    /// a clause; then a true one, if any, is the conflict, with the nogood as its lazy
    /// reason. Returns `false` on a conflict.
    fn falsify(&mut self, set: &[u32], reason: Vec<Lit>, ctx: &mut Context<'_>) -> bool {
        let mut clause = std::mem::take(&mut self.clause);
        let mut ok = true;
        for &a in set {
            let l = self.atoms[a as usize].lit;
            if ctx.value(l) != Value::Unassigned {
                continue;
            }
            clause.clear();
            clause.push(!l);
            clause.extend(reason.iter().map(|&r| !r));
            self.loop_nogoods += 1;
            if !ctx.add_clause(&clause, true) {
                ok = false;
                break;
            }
        }
        self.clause = clause;
        if !ok {
            return false;
        }
        for &a in set {
            let l = self.atoms[a as usize].lit;
            if ctx.value(l) == Value::True {
                self.loop_nogoods += 1;
                let id = self.reasons.len() as u32;
                self.reasons.push((ctx.decision_level(), reason));
                ctx.assign(!l, id);
                return false;
            }
        }
        true
    }
}

impl Propagator for Unfounded {
    fn priority(&self) -> u32 {
        PRIORITY_UNFOUNDED
    }

    fn attach(&mut self, ctx: &mut Context<'_>) {
        for b in 0..self.bodies.len() {
            ctx.watch(!self.bodies[b].lit, b as u32);
            if let Some(ws) = &self.bodies[b].weight {
                for (pos, &(l, _, _)) in ws.lits.iter().enumerate() {
                    let id = self.ext.len() as u32;
                    assert!(id < EXT - 1, "too many weight-body literals");
                    self.ext.push((b as u32, pos as u32));
                    ctx.watch(!l, EXT | id);
                }
            }
        }
    }

    fn notify(&mut self, _lit: Lit, data: u32) -> bool {
        if data & EXT != 0 {
            let (b, pos) = self.ext[(data & !EXT) as usize];
            let ws = self.bodies[b as usize]
                .weight
                .as_ref()
                .expect("EXT watches belong to weight bodies");
            if ws.in_ws[pos as usize] {
                self.ws_queue.push((b, pos));
                return true;
            }
            false
        } else if self.bodies[data as usize].source_of > 0 {
            self.queue.push(data);
            true
        } else {
            false
        }
    }

    fn propagate(&mut self, ctx: &mut Context<'_>) {
        // After backtracking, parked atoms that are no longer false need a source again.
        if self.dirty {
            self.dirty = false;
            let mut k = 0;
            while k < self.parked.len() {
                let a = self.parked[k];
                let atom = &self.atoms[a as usize];
                if atom.source != NONE {
                    self.in_unsourced[a as usize] = false;
                    self.parked.swap_remove(k);
                } else if !ctx.assignment().is_false(atom.lit) {
                    self.unsourced.push(a);
                    self.parked.swap_remove(k);
                } else {
                    k += 1;
                }
            }
        }
        // Invalidate sources: watch-set literals that became false, false bodies.
        let ws_queue = std::mem::take(&mut self.ws_queue);
        for &(b, pos) in &ws_queue {
            if self.leave_ws(b, pos) {
                self.unsource_heads(b);
            }
        }
        self.ws_queue = ws_queue;
        self.ws_queue.clear();
        let queue = std::mem::take(&mut self.queue);
        for &b in &queue {
            if self.bodies[b as usize].source_of > 0
                && ctx.assignment().is_false(self.bodies[b as usize].lit)
            {
                self.unsource_heads(b);
            }
        }
        self.queue = queue;
        self.queue.clear();
        if self.unsourced.is_empty() {
            return;
        }
        // Look for new sources (`set_source` passes them on to dependent atoms).
        let list = std::mem::take(&mut self.unsourced);
        for &a in &list {
            let atom = &self.atoms[a as usize];
            if atom.source != NONE || ctx.assignment().is_false(atom.lit) {
                continue;
            }
            // Prefer a true body: it cannot be lost before backtracking.
            let mut pick = NONE;
            for k in 0..self.atoms[a as usize].bodies.len() {
                let b = self.atoms[a as usize].bodies[k];
                if self.valid(b, ctx.assignment()) {
                    pick = b;
                    if ctx.assignment().is_true(self.bodies[b as usize].lit) {
                        break;
                    }
                }
            }
            if pick != NONE {
                self.set_source(a, pick, ctx.assignment());
            }
        }
        // Park the false atoms still without source; the non-false ones are unfounded
        // (and parked too: they are made false below, or a conflict backtracks).
        let mut unfounded = Vec::new();
        for &a in &list {
            if self.atoms[a as usize].source != NONE {
                self.in_unsourced[a as usize] = false;
                continue;
            }
            self.parked.push(a);
            if !ctx.assignment().is_false(self.atoms[a as usize].lit) {
                unfounded.push(a);
            }
        }
        self.unsourced = list;
        self.unsourced.clear();
        if unfounded.is_empty() {
            return;
        }
        unfounded.sort_unstable_by_key(|&a| (self.atoms[a as usize].scc, a));
        let mut in_set = std::mem::take(&mut self.in_set);
        let mut start = 0;
        while start < unfounded.len() {
            let scc = self.atoms[unfounded[start] as usize].scc;
            let mut end = start;
            while end < unfounded.len() && self.atoms[unfounded[end] as usize].scc == scc {
                in_set[unfounded[end] as usize] = true;
                end += 1;
            }
            let set = &unfounded[start..end];
            self.found += 1;
            let reason = self.loop_reason(set, &in_set, ctx.assignment());
            for &a in set {
                in_set[a as usize] = false;
            }
            if !self.falsify(set, reason, ctx) {
                break;
            }
            start = end;
        }
        self.in_set = in_set;
    }

    fn explain(&mut self, _lit: Lit, data: u32, _a: &Assignment, out: &mut Vec<Lit>) {
        out.extend_from_slice(&self.reasons[data as usize].1);
    }

    fn undo(&mut self, _a: &Assignment, level: u32) {
        while let Some(&(l, _)) = self.reasons.last() {
            if l <= level {
                break;
            }
            self.reasons.pop();
        }
        self.queue.clear();
        self.ws_queue.clear();
        self.dirty = true;
    }
}
