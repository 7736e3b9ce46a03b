//! Translation of a ground program into clauses, weight constraints and propagators.
//!
//! Completion (Clark 1978; in nogood form, Gebser, Kaufmann, Schaub, AIJ 2012, §3): every
//! atom and every distinct rule body gets a variable. For a body `B = {l1…ln}` with
//! variable `b`: `b → lᵢ` and `l1 ∧ … ∧ ln → b`. Identical bodies share one variable
//! (a map keyed by the sorted literals); a body of one literal is that literal, the
//! empty body is the constant `true`. A weight body is the reified weight constraint
//! `b ↔ (bound ≤ Σ wᵢ·lᵢ)` of the core. For each rule:
//! - `h1 ; … ; hk :- B.` gives `b → h1 ∨ … ∨ hk`;
//! - `{h1 ; … ; hk} :- B.` gives nothing from the body to the head;
//! - `:- B.` gives the nogood `B` directly, without a body variable (for a weight body,
//!   the weight constraint `Σ wᵢ·lᵢ < bound`).
//!
//! Each rule is a *support* of its head atoms, and an atom needs one:
//! `a → b1 ∨ … ∨ bm` over the bodies of its rules (false if it has none, unless it is
//! external). Disjunctive rules of head-cycle-free programs are *shifted*
//! (`a ; b :- B.` ⇒ `a :- B, not b.` and `b :- B, not a.`; Ben-Eliyahu & Dechter 1994),
//! which preserves the stable models exactly. Rules whose head has two atoms of one
//! positive SCC are not head-cycle-free: they keep `b → ⋁H`, support every head atom,
//! and a minimality check on total assignments (`minimal.rs`) completes them.
//!
//! Light preprocessing: facts are fixed true, atoms without rules are fixed false unless
//! external, bodies with a false literal are dropped, fact literals are removed from
//! bodies. A positive literal that is merely *propagated* true is kept, because the
//! unfounded-set check needs its dependency.
//!
//! Externals: a free external is an open choice (no support clause); `True`/`False` make
//! it an assumption of every solve call; releasing it adds its support clause (false if
//! it has no rules). An external that a rule can support is not external (`external.rs`).

use aspire_base::HashMap;
use aspire_cdcl::{Lit, Reification, Value};
use aspire_program::{Atom, AtomLit, Body, ExternalValue, GroundProgram, HeadKind};

use crate::external::can_support;
use crate::graph::{Csr, NONE};
use crate::minimal::MinimalityCheck;
use crate::solver::{AtomState, SolveError, Solver};
use crate::unfounded::{UfsAtom, UfsBody, Unfounded};

/// The literal structure of a body, as the unfounded-set check needs it.
#[derive(Clone, Debug)]
pub(crate) enum BodyDesc {
    /// Positive atoms of a conjunction.
    Normal(Vec<Atom>),
    /// Bound and `(literal, weight, positive atom)` of a weight body.
    Weight(i64, Vec<(Lit, i64, Option<Atom>)>),
}

/// The key under which a weight body is shared: its bound and `(literal, weight)`s (a
/// conjunction's key is its sorted solver literals).
pub(crate) type WeightKey = (i64, Vec<(Lit, i64)>);

/// A rule after body translation: its head, kind and body literal.
struct Translated {
    /// The index of the rule in its program.
    rule: usize,
    body: Lit,
    desc: BodyDesc,
    /// Solver literals of a normal body (for shifting).
    normal: Option<Vec<Lit>>,
}

impl Solver {
    /// The solver literal of an atom literal.
    pub(crate) fn lit(&self, l: AtomLit) -> Lit {
        let v = self.atom_lit[l.atom().get() as usize];
        if l.is_positive() { v } else { !v }
    }

    /// Whether a positive body literal that is true at the root may be dropped: the
    /// unfounded-set check needs it only if its atom is on a positive cycle of the step
    /// being translated.
    fn droppable_true(&self, l: AtomLit) -> bool {
        let a = l.atom().get() as usize;
        self.fact[a] || self.step_scc.get(a).is_none_or(|&c| c == NONE)
    }

    /// Builds the body literal of a conjunction; `None` if the body is false at the root.
    /// With `pos`, the body's structure lists its positive atoms (the unfounded-set and
    /// minimality checks read it; elsewhere it stays empty, as nothing reads it); with
    /// `keep`, the body's sorted solver literals come back too (for shifting).
    pub(crate) fn normal_body(
        &mut self,
        lits: &[AtomLit],
        pos: bool,
        keep: bool,
    ) -> Option<(Lit, Option<Vec<Lit>>, BodyDesc)> {
        // The literals are gathered in a buffer kept by the solver: most bodies are
        // looked up (or are a single literal) and need no vector of their own.
        let mut ls = std::mem::take(&mut self.body_buf);
        ls.clear();
        let mut atoms = Vec::new();
        for &l in lits {
            let sl = self.lit(l);
            match self.sat.root_value(sl) {
                Value::False => {
                    self.body_buf = ls;
                    return None;
                }
                Value::True if !l.is_positive() || self.droppable_true(l) => continue,
                _ => {}
            }
            ls.push(sl);
            if pos && l.is_positive() {
                atoms.push(l.atom());
            }
        }
        ls.sort_unstable();
        ls.dedup();
        if ls.windows(2).any(|w| w[0] == !w[1]) {
            self.body_buf = ls;
            return None;
        }
        atoms.sort_unstable();
        atoms.dedup();
        let desc = BodyDesc::Normal(atoms);
        let lit = self.conjunction(&ls);
        let kept = keep.then(|| ls.clone());
        self.body_buf = ls;
        Some((lit, kept, desc))
    }

    /// A fresh variable for a body; bodies are decided true first (clasp's default sign
    /// heuristic: atoms false, bodies true).
    fn new_body_var(&mut self) -> Lit {
        let b = self.sat.new_var();
        self.sat.set_phase(b, true);
        b.pos()
    }

    /// A fresh variable for atom `a` if it has no literal yet.
    fn ensure_atom_var(&mut self, a: usize) -> Lit {
        if self.atom_lit[a] == Lit::UNDEF {
            self.atom_lit[a] = self.sat.new_var().pos();
        }
        self.atom_lit[a]
    }

    /// The literal equivalent to the conjunction of sorted, distinct `ls`.
    pub(crate) fn conjunction(&mut self, ls: &[Lit]) -> Lit {
        match ls.len() {
            0 => self.true_lit,
            1 => ls[0],
            _ => {
                if let Some(&b) = self.bodies.get(ls) {
                    return b;
                }
                let b = self.new_body_var();
                // b → lᵢ, and l1 ∧ … ∧ ln → b.
                let mut back = Vec::with_capacity(ls.len() + 1);
                back.push(b);
                for &l in ls {
                    self.sat.add_clause(&[!b, l]);
                    back.push(!l);
                }
                self.sat.add_clause(&back);
                self.bodies.insert(ls.into(), b);
                self.num_bodies += 1;
                b
            }
        }
    }

    /// Builds the body literal of `bound ≤ Σ wᵢ·lᵢ`; `None` if false at the root.
    fn weight_body(
        &mut self,
        bound: i64,
        lits: &[aspire_program::WeightedLit],
    ) -> Option<(Lit, BodyDesc)> {
        let mut bound = bound;
        let mut terms: Vec<(Lit, i64, Option<Atom>)> = Vec::new();
        for wl in lits {
            let sl = self.lit(wl.lit);
            match self.sat.root_value(sl) {
                Value::False => continue,
                Value::True if !wl.lit.is_positive() || self.droppable_true(wl.lit) => {
                    bound -= wl.weight;
                    continue;
                }
                _ => {}
            }
            let atom = wl.lit.is_positive().then(|| wl.lit.atom());
            terms.push((sl, wl.weight, atom));
        }
        // Merge repeated literals (a stable sort keeps the first one's atom).
        crate::external::merge_by_key(&mut terms, |t| t.0, |t, o| t.1 += o.1);
        if bound <= 0 {
            return Some((self.true_lit, BodyDesc::Normal(Vec::new())));
        }
        let total: i64 = terms.iter().map(|t| t.1).sum();
        if total < bound {
            return None;
        }
        let key = (bound, terms.iter().map(|t| (t.0, t.1)).collect());
        let desc = BodyDesc::Weight(bound, terms.clone());
        if let Some(&b) = self.weight_bodies.get(&key) {
            return Some((b, desc));
        }
        let b = self.new_body_var();
        let wl: Vec<(Lit, i64)> = terms.iter().map(|t| (t.0, t.1)).collect();
        self.sat
            .add_weight_constraint(&wl, bound, Reification::Equivalent(b));
        self.weight_bodies.insert(key, b);
        self.num_bodies += 1;
        Some((b, desc))
    }

    /// Adds a program step: rules, minimize statements, externals, projection.
    pub(crate) fn translate(&mut self, p: &GroundProgram) -> Result<(), SolveError> {
        p.validate().map_err(SolveError::Invalid)?;
        let old = self.atom_lit.len().saturating_sub(1) as u32;
        let n = p.atom_count.max(old);
        // New atoms get their literal below: a fact is `true`, an atom without rules
        // `false`, an atom defined by a single rule its body (equivalence), and any
        // other atom a variable of its own.
        let len = n as usize + 1;
        if self.atom_lit.len() < len {
            self.atom_lit.resize(len, Lit::UNDEF);
            self.atom_state.resize(len, AtomState::Open);
            self.fact.resize(len, false);
            let spare = &mut self.spare_supports;
            self.supports
                .resize_with(len, || spare.pop().unwrap_or_default());
        }
        // Externals (`external.rs`): an atom that a rule of this step can support is
        // not external; a release is final.
        let mut supportable = vec![false; n as usize + 1];
        for r in &p.rules {
            for &h in &r.head {
                if !supportable[h.get() as usize] && can_support(r, h) {
                    supportable[h.get() as usize] = true;
                }
            }
        }
        let mut released = vec![false; n as usize + 1];
        for e in &p.externals {
            let a = e.atom.get() as usize;
            if supportable[a] || released[a] {
                continue;
            }
            match self.atom_state[a] {
                AtomState::Open | AtomState::External(_) => {
                    self.ensure_atom_var(a);
                    if e.value == ExternalValue::Release {
                        // An external of an earlier step becomes a normal atom now; a
                        // new atom stays `Open` (a normal atom of this step).
                        released[a] = true;
                        self.release(e.atom);
                    } else {
                        self.atom_state[a] = AtomState::External(e.value);
                    }
                }
                AtomState::Defined => {}
            }
        }
        // Heads of this step; a non-external atom of an earlier step cannot get rules.
        let mut has_rule = vec![false; n as usize + 1];
        for r in &p.rules {
            for &h in &r.head {
                let a = h.get() as usize;
                if h.get() <= old && self.atom_state[a] == AtomState::Defined {
                    return Err(SolveError::Redefinition(h));
                }
                has_rule[h.get() as usize] = true;
            }
        }
        // Facts.
        for r in &p.rules {
            if r.is_fact() {
                let a = r.head[0].get() as usize;
                self.fact[a] = true;
                if self.atom_lit[a] == Lit::UNDEF {
                    self.atom_lit[a] = self.true_lit;
                } else {
                    let l = self.atom_lit[a];
                    self.sat.add_clause(&[l]);
                }
            }
        }
        // Atoms without rules are false unless external.
        for a in 1..=n as usize {
            if matches!(self.atom_state[a], AtomState::Open) && !has_rule[a] {
                self.atom_state[a] = AtomState::Defined;
                if self.atom_lit[a] == Lit::UNDEF {
                    self.atom_lit[a] = !self.true_lit;
                } else {
                    let l = self.atom_lit[a];
                    self.sat.add_clause(&[!l]);
                }
            }
        }
        // Positive dependency graph among the atoms with rules in this step.
        let graph = Csr::build(n as usize + 1, |edge| {
            for r in &p.rules {
                for l in r.body.lits() {
                    if l.is_positive()
                        && has_rule[l.atom().get() as usize]
                        && !self.fact[l.atom().get() as usize]
                    {
                        // An atom that stays external needs no support: it is on no
                        // cycle.
                        for &h in &r.head {
                            let hi = h.get() as usize;
                            if supportable[hi]
                                || !matches!(self.atom_state[hi], AtomState::External(_))
                            {
                                edge(h.get(), l.atom().get());
                            }
                        }
                    }
                }
            }
        });
        let (scc, _) = graph.nontrivial_sccs();
        self.step_scc = scc.clone();
        // Equivalences, then a variable for every other atom.
        let defined_by = self.substitute_atoms(p, old, &scc);
        // The variables of the other atoms, made at once (in atom order, as one at a
        // time would: the core grows its per-variable tables once).
        let missing = (1..=n as usize)
            .filter(|&a| self.atom_lit[a] == Lit::UNDEF)
            .count();
        let mut next = self.sat.num_vars();
        self.sat.reserve_vars(next + missing);
        for a in 1..=n as usize {
            if self.atom_lit[a] == Lit::UNDEF {
                self.atom_lit[a] = aspire_cdcl::Var::new(next as u32).pos();
                next += 1;
            }
        }
        // Translate the rules.
        let mut translated: Vec<Translated> = Vec::with_capacity(p.rules.len());
        for (i, r) in p.rules.iter().enumerate() {
            if r.is_fact() || defined_by[i] {
                continue;
            }
            if r.is_constraint() {
                self.add_constraint(&r.body);
                continue;
            }
            // What the checks read of a body: the unfounded-set check the positive atoms
            // of the supports of atoms on a positive cycle of this step, the minimality
            // check those of disjunctions, which are also shifted (from the body's
            // literals).
            let multi = r.kind == HeadKind::Disjunctive && r.head.len() > 1;
            let pos = multi || r.head.iter().any(|h| scc[h.get() as usize] != NONE);
            let (body, desc, normal) = match &r.body {
                Body::Normal(ls) => match self.normal_body(ls, pos, multi) {
                    Some((b, n, d)) => (b, d, n),
                    None => continue,
                },
                Body::Weight { bound, lits } => match self.weight_body(*bound, lits) {
                    Some((b, d)) => (b, d, None),
                    None => continue,
                },
            };
            translated.push(Translated {
                rule: i,
                body,
                desc,
                normal,
            });
        }
        let mut non_hcf = Vec::new();
        for t in translated {
            let r = &p.rules[t.rule];
            match r.kind {
                HeadKind::Choice => {
                    for &h in &r.head {
                        if self.supports_head(p, t.rule, h) {
                            self.supports[h.get() as usize].push((t.body, t.desc.clone()));
                        }
                    }
                }
                HeadKind::Disjunctive if r.head.len() == 1 => {
                    let h = r.head[0];
                    let hl = self.atom_lit[h.get() as usize];
                    self.sat.add_clause(&[!t.body, hl]);
                    if self.supports_head(p, t.rule, h) {
                        self.supports[h.get() as usize].push((t.body, t.desc));
                    }
                }
                HeadKind::Disjunctive => {
                    let mut head = r.head.clone();
                    head.sort_unstable();
                    head.dedup();
                    let hcf = {
                        let mut s: Vec<u32> = head
                            .iter()
                            .map(|h| scc[h.get() as usize])
                            .filter(|&c| c != NONE)
                            .collect();
                        s.sort_unstable();
                        s.windows(2).all(|w| w[0] != w[1])
                    };
                    let mut clause = vec![!t.body];
                    clause.extend(head.iter().map(|h| self.atom_lit[h.get() as usize]));
                    self.sat.add_clause(&clause);
                    if hcf {
                        // Shift: h :- B, not h' for the other head atoms h'.
                        for &h in &head {
                            if !self.supports_head(p, t.rule, h) {
                                continue;
                            }
                            let mut ls = match &t.normal {
                                Some(n) => n.clone(),
                                None => vec![t.body],
                            };
                            for &o in &head {
                                if o != h {
                                    ls.push(!self.atom_lit[o.get() as usize]);
                                }
                            }
                            ls.sort_unstable();
                            ls.dedup();
                            if ls.windows(2).any(|w| w[0] == !w[1]) {
                                continue;
                            }
                            let b = self.conjunction(&ls);
                            self.supports[h.get() as usize].push((b, t.desc.clone()));
                        }
                    } else {
                        for &h in &head {
                            if self.supports_head(p, t.rule, h)
                                && let Some(b) = self.partly_shifted_body(
                                    t.normal.as_deref(),
                                    t.body,
                                    &head,
                                    h,
                                    &scc,
                                )
                            {
                                self.supports[h.get() as usize].push((b, t.desc.clone()));
                            }
                        }
                        non_hcf.push(head);
                    }
                }
            }
        }
        // Support clauses: a → b1 ∨ … ∨ bm.
        for a in 1..=n as usize {
            if !has_rule[a] || self.fact[a] {
                if has_rule[a] && self.atom_state[a] == AtomState::Open {
                    self.atom_state[a] = AtomState::Defined;
                }
                continue;
            }
            // An external stays external unless a rule of this step can support it
            // (then it is defined from now on, also if it is an external of an
            // earlier step).
            match self.atom_state[a] {
                AtomState::External(_) if !supportable[a] => continue,
                _ => self.atom_state[a] = AtomState::Defined,
            }
            if !self.substituted[a] {
                self.add_support_clause(a);
            }
        }
        // The unfounded-set check on the non-trivial SCCs.
        self.add_unfounded_check(&scc, n);
        self.step_scc.clear();
        if !non_hcf.is_empty() {
            let check = MinimalityCheck::new(self, &scc, p, &non_hcf);
            let id = self.sat.add_propagator(Box::new(check));
            self.minimality_props.push(id);
        }
        // Acyclicity of the `#edge` directives (`edge.rs`).
        self.add_edges(p);
        // Minimize statements, projection, assumptions.
        let mut soft = Vec::new();
        for m in &p.minimizes {
            for wl in &m.lits {
                soft.push((m.priority, self.lit(wl.lit), wl.weight));
            }
        }
        if !soft.is_empty() {
            self.objective.add_all(soft);
        }
        if let Some(pr) = &p.projections {
            self.program_projection
                .get_or_insert_with(Vec::new)
                .extend(pr.iter().copied());
        }
        for &l in &p.assumptions {
            self.program_assumptions.push(self.lit(l));
        }
        // `#heuristic` directives, with `--heuristic=Domain` (`domain.rs`).
        self.add_heuristics(p, &scc);
        Ok(())
    }

    /// Gives every new atom that is defined by exactly one rule `a :- B.` (normal or
    /// weight body, single head) and lies on no positive cycle the literal of `B`: in
    /// every stable model `a ↔ B` (the rule gives `B → a`, the support `a → B`), so the
    /// two need no separate variables, nor the two clauses (clasp's atom/body
    /// equivalences, `--eq`). Bodies are built bottom-up over the atoms they mention
    /// (an iterative depth-first search); an atom met again while its own body is being
    /// built (a cycle through negation) keeps a variable of its own. Returns, per rule,
    /// whether it is the defining rule of a substituted atom (it needs no translation).
    fn substitute_atoms(&mut self, p: &GroundProgram, old: u32, scc: &[u32]) -> Vec<bool> {
        let n = self.atom_lit.len();
        self.substituted.resize(n, false);
        let mut defined_by = vec![false; p.rules.len()];
        // The only rule of each atom, if it has exactly one.
        let mut only_rule = vec![u32::MAX; n];
        let mut count = vec![0u32; n];
        for (i, r) in p.rules.iter().enumerate() {
            for &h in &r.head {
                count[h.get() as usize] += 1;
                only_rule[h.get() as usize] = i as u32;
            }
        }
        let candidate = |s: &Solver, a: usize| -> bool {
            a as u32 > old
                && s.atom_lit[a] == Lit::UNDEF
                && count[a] == 1
                && scc[a] == NONE
                && matches!(s.atom_state[a], AtomState::Open)
                && {
                    let r = &p.rules[only_rule[a] as usize];
                    r.kind == HeadKind::Disjunctive && r.head.len() == 1
                }
        };
        // 0: not visited, 1: its body is being built, 2: done.
        let mut state = vec![0u8; n];
        let mut stack: Vec<(usize, bool)> = Vec::new();
        for root in 1..n {
            if state[root] != 0 || !candidate(self, root) {
                continue;
            }
            stack.push((root, false));
            while let Some((x, built)) = stack.pop() {
                let r = &p.rules[only_rule[x] as usize];
                if !built {
                    if state[x] != 0 {
                        continue;
                    }
                    state[x] = 1;
                    stack.push((x, true));
                    for l in r.body.lits() {
                        let y = l.atom().get() as usize;
                        if self.atom_lit[y] != Lit::UNDEF || !candidate(self, y) {
                            continue;
                        }
                        match state[y] {
                            0 => stack.push((y, false)),
                            1 => {
                                self.ensure_atom_var(y);
                            }
                            _ => {}
                        }
                    }
                    continue;
                }
                state[x] = 2;
                if self.atom_lit[x] != Lit::UNDEF {
                    continue;
                }
                // Every atom of the body has its literal now (non-candidates get theirs
                // here, candidates were built first).
                for l in r.body.lits() {
                    self.ensure_atom_var(l.atom().get() as usize);
                }
                let body = match &r.body {
                    Body::Normal(ls) => self.normal_body(ls, false, false).map(|(b, _, _)| b),
                    Body::Weight { bound, lits } => self.weight_body(*bound, lits).map(|(b, _)| b),
                };
                self.atom_lit[x] = body.unwrap_or(!self.true_lit);
                self.substituted[x] = true;
                defined_by[only_rule[x] as usize] = true;
            }
        }
        defined_by
    }

    /// Whether rule `rule` of `p` is a support of its head atom `h`: always, except that
    /// a rule that cannot support an external atom is not among its supports.
    fn supports_head(&self, p: &GroundProgram, rule: usize, h: Atom) -> bool {
        !matches!(self.atom_state[h.get() as usize], AtomState::External(_))
            || can_support(&p.rules[rule], h)
    }

    pub(crate) fn add_support_clause(&mut self, a: usize) {
        let mut c = std::mem::take(&mut self.body_buf);
        c.clear();
        c.push(!self.atom_lit[a]);
        c.extend(self.supports[a].iter().map(|(b, _)| *b));
        self.sat.add_clause(&c);
        self.body_buf = c;
    }

    /// Releases an external atom: from now on it needs support like any atom.
    pub(crate) fn release(&mut self, atom: Atom) {
        let a = atom.get() as usize;
        if let AtomState::External(_) = self.atom_state[a] {
            self.atom_state[a] = AtomState::Defined;
            self.add_support_clause(a);
        }
    }

    /// `:- B.` as a nogood (or a weight constraint), without a body variable.
    fn add_constraint(&mut self, body: &Body) {
        match body {
            Body::Normal(ls) => {
                let mut c = Vec::with_capacity(ls.len());
                for &l in ls {
                    let sl = self.lit(l);
                    match self.sat.root_value(sl) {
                        Value::False => return,
                        Value::True => continue,
                        Value::Unassigned => c.push(!sl),
                    }
                }
                self.sat.add_clause(&c);
            }
            Body::Weight { bound, lits } => {
                // Σ wᵢ·lᵢ ≤ bound − 1, i.e. Σ wᵢ·¬lᵢ ≥ W − bound + 1.
                let total: i64 = lits.iter().map(|w| w.weight).sum();
                let terms: Vec<(Lit, i64)> =
                    lits.iter().map(|w| (!self.lit(w.lit), w.weight)).collect();
                self.sat
                    .add_weight_constraint(&terms, total - bound + 1, Reification::None);
            }
        }
    }

    /// Adds the unfounded-set check of the non-trivial SCCs `scc`.
    fn add_unfounded_check(&mut self, scc: &[u32], n: u32) {
        let mut index = vec![u32::MAX; n as usize + 1];
        let mut atoms = Vec::new();
        for a in 1..=n as usize {
            if scc[a] != NONE
                && !self.fact[a]
                && !matches!(self.atom_state[a], AtomState::External(_))
            {
                index[a] = atoms.len() as u32;
                atoms.push(UfsAtom::new(self.atom_lit[a], scc[a]));
            }
        }
        if atoms.is_empty() {
            return;
        }
        let mut bodies: Vec<UfsBody> = Vec::new();
        // Body nodes are shared per SCC between rules with the same body literal *and*
        // the same structure: since atoms may share the literal of their body
        // (`substitute_atoms`), one literal can stand for bodies with different positive
        // dependencies (`a :- p.` and `b :- not q.` with `q ≡ ¬p`).
        let supports: usize = (1..=n as usize)
            .filter(|&a| index[a] != u32::MAX)
            .map(|a| self.supports[a].len())
            .sum();
        let mut body_index: HashMap<(Lit, u32, bool, Vec<u32>), u32> =
            HashMap::with_capacity(supports);
        bodies.reserve(supports);
        for a in 1..=n as usize {
            if index[a] == u32::MAX {
                continue;
            }
            let c = scc[a];
            let internal = |x: Atom| {
                let i = index[x.get() as usize];
                (i != u32::MAX && scc[x.get() as usize] == c).then_some(i)
            };
            for (b, desc) in &self.supports[a] {
                let node = match desc {
                    BodyDesc::Normal(pos) => {
                        let mut preds: Vec<u32> = pos.iter().filter_map(|&x| internal(x)).collect();
                        preds.sort_unstable();
                        preds.dedup();
                        UfsBody::new(*b, preds, None)
                    }
                    BodyDesc::Weight(bound, ts) => {
                        let lits: Vec<(Lit, i64, u32)> = ts
                            .iter()
                            .map(|&(l, w, at)| (l, w, at.and_then(internal).unwrap_or(u32::MAX)))
                            .collect();
                        let mut preds: Vec<u32> = lits
                            .iter()
                            .filter(|t| t.2 != u32::MAX)
                            .map(|t| t.2)
                            .collect();
                        preds.sort_unstable();
                        preds.dedup();
                        UfsBody::new(*b, preds, Some((*bound, lits)))
                    }
                };
                let key = (*b, c, node.weight.is_some(), node.preds.clone());
                let id = match body_index.get(&key) {
                    Some(&id) => id,
                    None => {
                        let id = bodies.len() as u32;
                        bodies.push(node);
                        body_index.insert(key, id);
                        id
                    }
                };
                bodies[id as usize].heads.push(index[a]);
            }
        }
        for b in &mut bodies {
            b.preds.sort_unstable();
            b.preds.dedup();
        }
        self.ufs_atoms += atoms.len();
        let check = Unfounded::new(atoms, bodies);
        let id = self.sat.add_propagator(Box::new(check));
        self.ufs_props.push(id);
    }
}
