//! The minimality check of disjunctive programs that are not head-cycle-free.
//!
//! For such programs the completion with shifted supports is too weak: a model of it
//! may not be a *minimal* model of its reduct (Gelfond & Lifschitz 1991; Eiter &
//! Gottlob 1995 show the check is co-NP-complete). Following the unfounded-free check
//! of Gebser, Kaufmann, Schaub ("Advanced conflict-driven disjunctive answer set
//! solving", IJCAI 2013) and of clasp and WASP, every total assignment `M` is checked
//! for a non-empty *unfounded set* `U ⊆ M` of the atoms of the affected SCCs (Leone,
//! Rullo, Scarcello 1997: no rule supports `U` from outside, i.e. with a body true on
//! `M \ U` and no other head atom in `M \ U`); `M` is a minimal model of its reduct
//! there iff there is none. For each `a ∈ U` the clause `¬a ∨ ⋁ wᵣ` is added, where
//! `wᵣ`, for every rule `r` that could support `U` from outside (`H(r) ∩ U ≠ ∅`,
//! `B⁺(r) ∩ U = ∅`), is a literal false under `M` that blocks it: its false body, or
//! an atom of `H(r) \ U` that is true.
//!
//! **The tester** is a second CDCL solver built once (clasp's `NonHcfComponent`): its
//! formula (see [`encode`]) describes the unfounded sets of *any* assignment, which it
//! reads through input variables, one per variable of the main solver that the rules
//! mention, set by assumptions at each test. Everything the tester learns holds for
//! every later test, so the tests of one search share their work instead of starting
//! afresh from the rules.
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

/// A rule of the checked part, with solver literals; atoms of the part also carry their
/// index in [`MinimalityCheck::atoms`].
#[derive(Clone, Debug)]
struct CheckRule {
    choice: bool,
    head: Vec<(Lit, u32)>,
    /// Positive body atoms of the checked part, and the other body literals (negative
    /// ones, and positive ones of atoms outside the part), which the reduct evaluates
    /// under `M`. The split goes by atom, not by solver literal: an atom outside the
    /// part may share (or negate) the literal of an atom inside it (`substitute_atoms`
    /// in `translate.rs`).
    pos: Vec<(Lit, u32)>,
    neg: Vec<Lit>,
    /// Weight body: bound and (literal, weight, atom of the part or `NOT_IN`).
    weight: Option<(i64, Vec<(Lit, i64, u32)>)>,
}

/// Marks a literal that is not an atom of the checked part.
const NOT_IN: u32 = u32::MAX;

/// The minimality check as a propagator, with its tester solver (see the module
/// documentation).
pub(crate) struct MinimalityCheck {
    /// Atoms of the SCCs with non-head-cycle-free rules: their solver literal and their
    /// output variable `u(a)` in the tester.
    atoms: Vec<(Lit, Lit)>,
    rules: Vec<CheckRule>,
    tester: aspire_cdcl::Solver,
    /// The inputs: a variable of the main solver and its tester variable `x(v)`, true
    /// iff `v` is true in `M`.
    inputs: Vec<(aspire_cdcl::Var, Lit)>,
    /// Scratch: the assumptions of one test.
    assume: Vec<Lit>,
    /// Total assignments tested (statistics).
    pub(crate) tests: u64,
    /// Tests that found an unfounded set (statistics).
    pub(crate) failures: u64,
}

impl std::fmt::Debug for MinimalityCheck {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MinimalityCheck")
            .field("atoms", &self.atoms.len())
            .field("rules", &self.rules.len())
            .finish_non_exhaustive()
    }
}

/// The tester's formula under construction: inputs by main variable.
struct Tester {
    solver: aspire_cdcl::Solver,
    input_of: aspire_base::HashMap<aspire_cdcl::Var, Lit>,
    inputs: Vec<(aspire_cdcl::Var, Lit)>,
}

impl Tester {
    /// The tester literal that is true iff the main literal `l` is true in `M`.
    fn input(&mut self, l: Lit) -> Lit {
        let v = l.var();
        let x = match self.input_of.get(&v) {
            Some(&x) => x,
            None => {
                let x = self.solver.new_var().pos();
                self.input_of.insert(v, x);
                self.inputs.push((v, x));
                x
            }
        };
        if l.is_positive() { x } else { !x }
    }
}

impl MinimalityCheck {
    pub(crate) fn new(s: &Solver, scc: &[u32], p: &GroundProgram, non_hcf: &[Vec<Atom>]) -> Self {
        let mut comps: Vec<u32> = non_hcf
            .iter()
            .flat_map(|h| h.iter().map(|a| scc[a.get() as usize]))
            .collect();
        comps.retain(|&c| c != NONE);
        comps.sort_unstable();
        comps.dedup();
        let in_comp = |a: Atom| {
            scc.get(a.get() as usize)
                .is_some_and(|c| *c != NONE && comps.binary_search(c).is_ok())
        };
        let mut index = vec![NOT_IN; s.atom_lit.len()];
        let mut t = Tester {
            solver: aspire_cdcl::Solver::default(),
            input_of: aspire_base::HashMap::new(),
            inputs: Vec::new(),
        };
        let mut atoms: Vec<(Lit, Lit)> = Vec::new();
        for a in 1..s.atom_lit.len() {
            if in_comp(Atom::new(a as u32)) {
                index[a] = atoms.len() as u32;
                // Outputs are decided true first: the search starts from the largest
                // candidate set (all of `M`), from which the rules remove the atoms
                // with external support, as the greatest unfounded set is computed;
                // after that, saved phases start the next test from the last set.
                let u = t.solver.new_var();
                t.solver.set_phase(u, true);
                atoms.push((s.atom_lit[a], u.pos()));
            }
        }
        let mut rules = Vec::new();
        for r in &p.rules {
            if !r.head.iter().any(|&h| in_comp(h)) {
                continue;
            }
            let at = |a: Atom| index[a.get() as usize];
            let head: Vec<(Lit, u32)> = r
                .head
                .iter()
                .map(|&h| (s.atom_lit[h.get() as usize], at(h)))
                .collect();
            let var = |l: AtomLit| l.is_positive() && in_comp(l.atom());
            let (pos, neg, weight) = match &r.body {
                Body::Normal(ls) => (
                    ls.iter()
                        .filter(|&&l| var(l))
                        .map(|&l| (s.lit(l), at(l.atom())))
                        .collect(),
                    ls.iter().filter(|&&l| !var(l)).map(|&l| s.lit(l)).collect(),
                    None,
                ),
                Body::Weight { bound, lits } => (
                    Vec::new(),
                    Vec::new(),
                    Some((
                        *bound,
                        lits.iter()
                            .map(|w| {
                                let i = if var(w.lit) { at(w.lit.atom()) } else { NOT_IN };
                                (s.lit(w.lit), w.weight, i)
                            })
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
        encode(&mut t, &atoms, &rules);
        MinimalityCheck {
            atoms,
            rules,
            tester: t.solver,
            inputs: t.inputs,
            assume: Vec::new(),
            tests: 0,
            failures: 0,
        }
    }
}

/// The tester's formula (clasp's `NonHcfComponent`; Gebser, Kaufmann, Schaub, IJCAI
/// 2013): over outputs `u(a)` ("`a` is in the unfounded set `U`"), inputs `x(v)` and
/// auxiliaries `k(a) ↔ x(a) ∧ ¬u(a)` ("`a` is true in `M` and kept"),
/// - `U ⊆ M` and `U ≠ ∅`: `u(a) → x(a)`, `⋁ u(a)`;
/// - for each rule and each head atom `a` of the part: `u(a)` implies that the rule is
///   no external support of `U`: its reduct body fails on `M \ U` (a negative or outside
///   literal false in `M`, a positive atom of the part false in `M` or in `U`), or,
///   for a disjunction, another head atom is true in `M \ U`. A weight body fails when
///   the weight of its literals true in `M \ U` (negative ones as in `M`) is below its
///   bound: a fresh `s` with `(Σ ≥ bound) → s` stands for "it holds".
fn encode(t: &mut Tester, atoms: &[(Lit, Lit)], rules: &[CheckRule]) {
    let mut kept = vec![Lit::UNDEF; atoms.len()];
    let mut kept_of = |t: &mut Tester, i: u32| -> Lit {
        let i = i as usize;
        if kept[i] == Lit::UNDEF {
            let (a, u) = atoms[i];
            let x = t.input(a);
            let k = t.solver.new_var().pos();
            t.solver.add_clause(&[!k, x]);
            t.solver.add_clause(&[!k, !u]);
            t.solver.add_clause(&[k, !x, u]);
            kept[i] = k;
        }
        kept[i]
    };
    let mut some = Vec::with_capacity(atoms.len());
    for &(a, u) in atoms {
        let x = t.input(a);
        t.solver.add_clause(&[!u, x]);
        some.push(u);
    }
    t.solver.add_clause(&some);
    let mut fails = Vec::new();
    let mut clause = Vec::new();
    for r in rules {
        // The literals of which one is true iff the body fails on `M \ U`.
        fails.clear();
        match &r.weight {
            None => {
                for &l in &r.neg {
                    let x = t.input(l);
                    fails.push(!x);
                }
                for &(l, i) in &r.pos {
                    let x = t.input(l);
                    fails.push(!x);
                    fails.push(atoms[i as usize].1);
                }
            }
            Some((bound, lits)) => {
                let mut terms = Vec::with_capacity(lits.len());
                for &(l, w, i) in lits {
                    let x = if i == NOT_IN {
                        t.input(l)
                    } else {
                        kept_of(t, i)
                    };
                    terms.push((x, w));
                }
                let holds = t.solver.new_var().pos();
                t.solver
                    .add_weight_constraint(&terms, *bound, Reification::ImpliedBy(holds));
                fails.push(!holds);
            }
        }
        for (k, &(_, i)) in r.head.iter().enumerate() {
            if i == NOT_IN {
                continue;
            }
            clause.clear();
            clause.push(!atoms[i as usize].1);
            clause.extend_from_slice(&fails);
            if !r.choice {
                for (k2, &(o, j)) in r.head.iter().enumerate() {
                    if k2 == k {
                        continue;
                    }
                    let x = if j == NOT_IN {
                        t.input(o)
                    } else {
                        kept_of(t, j)
                    };
                    clause.push(x);
                }
            }
            t.solver.add_clause(&clause);
        }
    }
}

impl MinimalityCheck {
    /// The loop clauses of the unfounded set `in_u` (by atom index) found under the
    /// current assignment: `¬a ∨` witnesses of every external support of `U` (a false
    /// body literal, or a true head atom outside `U`).
    fn witnesses(&self, in_u: &[bool], val: &dyn Fn(Lit) -> bool, out: &mut Vec<Lit>) {
        let member = |i: u32| i != NOT_IN && in_u[i as usize];
        for r in &self.rules {
            if !r.head.iter().any(|&(_, i)| member(i)) || r.pos.iter().any(|&(_, i)| member(i)) {
                continue;
            }
            // The rule supports U externally unless its body is false or another head
            // atom (outside U) is true.
            if let Some(&(h, _)) = r
                .head
                .iter()
                .find(|&&(h, i)| !r.choice && val(h) && !member(i))
            {
                out.push(!h);
                continue;
            }
            match &r.weight {
                None => {
                    if let Some(l) = r
                        .pos
                        .iter()
                        .map(|&(l, _)| l)
                        .chain(r.neg.iter().copied())
                        .find(|&l| !val(l))
                    {
                        out.push(l);
                    } else {
                        debug_assert!(
                            false,
                            "an external support of an unfounded set must be blocked"
                        );
                    }
                }
                Some((_, lits)) => {
                    for &(l, _, i) in lits {
                        if !val(l) && !member(i) {
                            out.push(l);
                        }
                    }
                }
            }
        }
        out.sort_unstable();
        out.dedup();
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
        if !self.atoms.iter().any(|&(a, _)| val(a)) {
            return;
        }
        self.tests += 1;
        // Inputs fixed at the root of the main solver are fixed for good: they become
        // facts of the tester (clasp's `ComponentMap::simplify`), which simplifies its
        // formula once instead of assuming them at every test.
        let tester = &mut self.tester;
        self.inputs.retain(|&(v, x)| {
            if ctx.level(v) != 0 || ctx.value(v.pos()) == Value::Unassigned {
                return true;
            }
            tester.add_clause(&[if val(v.pos()) { x } else { !x }]);
            false
        });
        self.assume.clear();
        for &(v, x) in &self.inputs {
            self.assume.push(if val(v.pos()) { x } else { !x });
        }
        if self.tester.solve(&self.assume) != SolveResult::Sat {
            return;
        }
        self.failures += 1;
        let in_u: Vec<bool> = self
            .atoms
            .iter()
            .map(|&(_, u)| self.tester.value(u) == Value::True)
            .collect();
        let mut witnesses = Vec::new();
        self.witnesses(&in_u, &val, &mut witnesses);
        let mut c = Vec::with_capacity(witnesses.len() + 1);
        for (k, &(a, _)) in self.atoms.iter().enumerate() {
            if !in_u[k] {
                continue;
            }
            c.clear();
            c.push(!a);
            c.extend_from_slice(&witnesses);
            if !ctx.add_clause(&c, true) {
                return;
            }
        }
    }
}
