//! The minimality check of disjunctive programs that are not head-cycle-free.
//!
//! For such programs the completion with shifted supports is too weak: a model of it
//! may not be a *minimal* model of its reduct (Gelfond & Lifschitz 1991; Eiter &
//! Gottlob 1995 show the check is co-NP-complete). Following the unfounded-free check
//! of Gebser, Kaufmann, Schaub ("Advanced conflict-driven disjunctive answer set
//! solving", IJCAI 2013) and of clasp and WASP, every total assignment `M` is checked
//! with a second CDCL solver: is there `M' ⊊ M` (on the atoms of the affected SCCs,
//! equal to `M` elsewhere) that satisfies the reduct `P^M`? If so, `U = M \ M'` is
//! unfounded and, for each `a ∈ U`, the clause `¬a ∨ ⋁ wᵣ` is added, where `wᵣ`, for
//! every rule `r` that could support `U` from outside (`H(r) ∩ U ≠ ∅`,
//! `B⁺(r) ∩ U = ∅`), is a literal false under `M` that blocks it: its false body, or
//! an atom of `H(r) \ U` that is true.
//!
//! **Partial shifting.** The check treats the atoms outside the affected SCCs as fixed,
//! so their unfoundedness must be caught by the completion and the unfounded-set check.
//! Hence a non-head-cycle-free rule `H :- B` supports a head atom `h` only with the
//! head atoms of *other* SCCs false ([`Solver::partly_shifted_body`]): `h :- B, not h'`
//! for every `h' ∈ H` outside the SCC of `h` (Ben-Eliyahu, Dechter 1994 shift the whole
//! head of a head-cycle-free rule; clasp shifts per component in the same way). An atom
//! of another SCC is never in an unfounded set of `h`'s SCC, so this is exact there.
//! For `{a4}. a3 ; a4 ; a6 :- a4. a4 :- a3.` the SCC is `{a3, a4}`; `a6` is on its own
//! and its support `a4, not a3, not a4` can never hold, so `{a4, a6}` is rejected.

use aspire_cdcl::{Context, Lit, Propagator, Reification, SolveResult, Value};
use aspire_program::{Atom, AtomLit, Body, GroundProgram, HeadKind};

use crate::graph::NONE;
use crate::solver::Solver;
use crate::translate::BodyDesc;

impl Solver {
    /// The support of head atom `h` of a non-head-cycle-free rule with body literal
    /// `body` (its literals `normal` for a normal body) and head `head`: the body with
    /// the head atoms of the other SCCs false (see the module documentation), or `None`
    /// if that can never hold.
    pub(crate) fn partly_shifted_body(
        &mut self,
        normal: Option<&[Lit]>,
        body: Lit,
        head: &[Atom],
        h: Atom,
        scc: &[u32],
    ) -> Option<Lit> {
        let c = scc[h.get() as usize];
        let mut ls = match normal {
            Some(n) => n.to_vec(),
            None => vec![body],
        };
        // h :- B, not h' for the head atoms h' of other SCCs (or of none).
        for &o in head {
            if o != h && (c == NONE || scc[o.get() as usize] != c) {
                ls.push(!self.atom_lit[o.get() as usize]);
            }
        }
        ls.sort_unstable();
        ls.dedup();
        if ls.windows(2).any(|w| w[0] == !w[1]) {
            return None;
        }
        Some(self.conjunction(&ls))
    }
}

/// A rule of the checked part, with solver literals.
#[derive(Clone, Debug)]
struct CheckRule {
    choice: bool,
    head: Vec<Lit>,
    /// Positive body atoms of the checked part (their solver literals), and the other
    /// body literals (negative ones, and positive ones of atoms outside the part), which
    /// the reduct evaluates under `M`. The split goes by atom, not by solver literal:
    /// an atom outside the part may share (or negate) the literal of an atom inside it
    /// (`substitute_atoms` in `translate.rs`).
    pos: Vec<Lit>,
    neg: Vec<Lit>,
    /// Weight body: bound and (literal, weight, whether it is a positive literal of an
    /// atom of the part).
    weight: Option<(i64, Vec<(Lit, i64, bool)>)>,
}

#[derive(Debug)]
pub(crate) struct MinimalityCheck {
    /// Atoms of the SCCs with non-head-cycle-free rules.
    atoms: Vec<Lit>,
    rules: Vec<CheckRule>,
    /// Total assignments tested (statistics).
    pub(crate) tests: u64,
    /// Tests that found an unfounded set (statistics).
    pub(crate) failures: u64,
}

impl MinimalityCheck {
    pub(crate) fn new(
        s: &Solver,
        scc: &[u32],
        p: &GroundProgram,
        non_hcf: Vec<(Vec<Atom>, Lit, BodyDesc)>,
    ) -> Self {
        let mut comps: Vec<u32> = non_hcf
            .iter()
            .flat_map(|(h, _, _)| h.iter().map(|a| scc[a.get() as usize]))
            .collect();
        comps.retain(|&c| c != NONE);
        comps.sort_unstable();
        comps.dedup();
        let in_comp = |a: Atom| {
            scc.get(a.get() as usize)
                .is_some_and(|c| *c != NONE && comps.binary_search(c).is_ok())
        };
        let atoms: Vec<Lit> = (1..s.atom_lit.len())
            .filter(|&a| in_comp(Atom::new(a as u32)))
            .map(|a| s.atom_lit[a])
            .collect();
        let mut rules = Vec::new();
        for r in &p.rules {
            if !r.head.iter().any(|&h| in_comp(h)) {
                continue;
            }
            let head: Vec<Lit> = r
                .head
                .iter()
                .map(|h| s.atom_lit[h.get() as usize])
                .collect();
            let var = |l: AtomLit| l.is_positive() && in_comp(l.atom());
            let (pos, neg, weight) = match &r.body {
                Body::Normal(ls) => (
                    ls.iter().filter(|&&l| var(l)).map(|&l| s.lit(l)).collect(),
                    ls.iter().filter(|&&l| !var(l)).map(|&l| s.lit(l)).collect(),
                    None,
                ),
                Body::Weight { bound, lits } => (
                    Vec::new(),
                    Vec::new(),
                    Some((
                        *bound,
                        lits.iter()
                            .map(|w| (s.lit(w.lit), w.weight, var(w.lit)))
                            .collect(),
                    )),
                ),
            };
            rules.push(CheckRule {
                choice: r.kind == HeadKind::Choice,
                head,
                pos,
                neg,
                weight,
            });
        }
        let _ = non_hcf;
        MinimalityCheck {
            atoms,
            rules,
            tests: 0,
            failures: 0,
        }
    }
}

impl Propagator for MinimalityCheck {
    fn propagate(&mut self, _ctx: &mut Context<'_>) {}

    fn explain(
        &mut self,
        _lit: Lit,
        _data: u32,
        _a: &aspire_cdcl::Assignment,
        _out: &mut Vec<Lit>,
    ) {
        unreachable!("the minimality check only adds clauses")
    }

    fn check(&mut self, ctx: &mut Context<'_>) {
        let val = |l: Lit| ctx.value(l) == Value::True;
        let m: Vec<Lit> = self.atoms.iter().copied().filter(|&a| val(a)).collect();
        if m.is_empty() {
            return;
        }
        self.tests += 1;
        // Variables of the check: one per atom of `m` (index in `m`).
        let mut sub = aspire_cdcl::Solver::default();
        sub.reserve_vars(m.len());
        let idx = |l: Lit| m.iter().position(|&x| x == l);
        let in_atoms = |l: Lit| self.atoms.contains(&l);
        // The value of a literal in M': atoms of the part are variables if true in M.
        let eval = |l: Lit| -> V {
            let a = if l.is_positive() { l } else { !l };
            if in_atoms(a) {
                match idx(a) {
                    Some(i) => {
                        let v = aspire_cdcl::Var::new(i as u32).pos();
                        V::Var(if l.is_positive() { v } else { !v })
                    }
                    None => V::Const(!l.is_positive()),
                }
            } else {
                V::Const(val(l))
            }
        };
        for r in &self.rules {
            // Reduct: negative literals are evaluated under M.
            if !r.neg.iter().all(|&l| val(l)) {
                continue;
            }
            let mut clause = Vec::new();
            let mut satisfied = false;
            for &h in &r.head {
                if r.choice && !val(h) {
                    continue;
                }
                match eval(h) {
                    V::Const(true) => satisfied = true,
                    V::Const(false) => {}
                    V::Var(v) => clause.push(v),
                }
            }
            if r.choice {
                // `{h} :- B` contributes `h :- B⁺` for the true head atoms, one by one.
                for &h in &r.head {
                    if !val(h) {
                        continue;
                    }
                    let mut c = Vec::new();
                    let mut sat = false;
                    match eval(h) {
                        V::Const(true) => sat = true,
                        V::Const(false) => {}
                        V::Var(v) => c.push(v),
                    }
                    if !sat && body_clause(r, &eval, &val, &mut c, &mut sub) {
                        sub.add_clause(&c);
                    }
                }
                continue;
            }
            if satisfied {
                continue;
            }
            if body_clause(r, &eval, &val, &mut clause, &mut sub) {
                sub.add_clause(&clause);
            }
        }
        // Strictly smaller: some atom of M is false in M'.
        let smaller: Vec<Lit> = (0..m.len())
            .map(|i| aspire_cdcl::Var::new(i as u32).neg())
            .collect();
        sub.add_clause(&smaller);
        if sub.solve(&[]) != SolveResult::Sat {
            return;
        }
        self.failures += 1;
        let unfounded: Vec<Lit> = (0..m.len())
            .filter(|&i| sub.value(aspire_cdcl::Var::new(i as u32).pos()) == Value::False)
            .map(|i| m[i])
            .collect();
        // Loop clauses: ¬a ∨ witnesses of every external support of U.
        let mut witnesses = Vec::new();
        for r in &self.rules {
            if !r.head.iter().any(|h| unfounded.contains(h))
                || r.pos.iter().any(|p| unfounded.contains(p))
            {
                continue;
            }
            // The rule supports U externally unless its body is false or another head
            // atom (outside U) is true.
            if let Some(&h) = r
                .head
                .iter()
                .find(|&&h| !r.choice && val(h) && !unfounded.contains(&h))
            {
                witnesses.push(!h);
                continue;
            }
            match &r.weight {
                None => {
                    if let Some(&l) = r.pos.iter().chain(&r.neg).find(|&&l| !val(l)) {
                        witnesses.push(l);
                    } else {
                        debug_assert!(
                            false,
                            "an external support of an unfounded set must be blocked"
                        );
                    }
                }
                Some((_, lits)) => {
                    for &(l, _, var) in lits {
                        let outside = !var || !unfounded.contains(&l);
                        if !val(l) && outside {
                            witnesses.push(l);
                        }
                    }
                }
            }
        }
        witnesses.sort_unstable();
        witnesses.dedup();
        for &a in &unfounded {
            let mut c = vec![!a];
            c.extend(witnesses.iter().copied());
            if !ctx.add_clause(&c, true) {
                return;
            }
        }
    }
}

/// A literal's value in the candidate `M'`.
enum V {
    Const(bool),
    Var(Lit),
}

/// Adds the negated reduct body (in `M'` terms) to `clause`; returns `false` if the
/// body is false anyway (the rule is satisfied).
fn body_clause(
    r: &CheckRule,
    eval: &dyn Fn(Lit) -> V,
    val: &dyn Fn(Lit) -> bool,
    clause: &mut Vec<Lit>,
    sub: &mut aspire_cdcl::Solver,
) -> bool {
    match &r.weight {
        None => {
            for &p in &r.pos {
                match eval(p) {
                    V::Const(false) => return false,
                    V::Const(true) => {}
                    V::Var(v) => clause.push(!v),
                }
            }
            true
        }
        Some((bound, lits)) => {
            let mut bound = *bound;
            let mut terms = Vec::new();
            for &(l, w, var) in lits {
                if var {
                    match eval(l) {
                        V::Const(true) => bound -= w,
                        V::Const(false) => {}
                        V::Var(v) => terms.push((v, w)),
                    }
                } else if val(l) {
                    bound -= w;
                }
            }
            if bound <= 0 {
                return true;
            }
            if terms.iter().map(|t| t.1).sum::<i64>() < bound {
                return false;
            }
            let t = sub.new_var().pos();
            sub.add_weight_constraint(&terms, bound, Reification::ImpliedBy(t));
            clause.push(!t);
            true
        }
    }
}
