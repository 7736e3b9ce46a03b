//! Growing definitions: one solver for a program whose atoms receive rules in several
//! steps (the engine's cumulative mode), instead of a new solver per step.
//!
//! # The idea
//! clasp's multi-shot solving lets an atom get rules in one step only (while it is
//! external before), because its completion `a → b1 ∨ … ∨ bm` is a clause that a later
//! rule would have to weaken, and its unfounded-set check covers the positive cycles
//! of one step. Incremental SAT has a standard answer for clauses that must be
//! withdrawn later: add them with an *activation literal* that is assumed in every
//! solve call, and retire the literal (make it true for good) when the clause must go
//! (Eén & Sörensson, "Temporal induction by incremental SAT solving", BMC 2003; the same
//! device guards clasp's minimize bounds). A solver made with [`Solver::new_growing`]
//! uses one such *open literal* `o` for everything a later rule can invalidate:
//!
//! - a declared external is *growing*: it may receive rules in any later step, and its
//!   value stays assignable. Its supports accumulate over the steps. For value `False`
//!   its support clause is `a → b1 ∨ … ∨ bm ∨ o`; `True` makes `a` an assumption, `Free`
//!   a choice (no support clause), as for any external; a release makes it false for
//!   good;
//! - the unfounded-set check covers the non-trivial SCCs of the positive dependency
//!   graph of *all* steps (supports whose body is false at the root left out), and is
//!   *guarded* by `¬o`: it acts only while `¬o` holds, and every loop nogood it derives
//!   names `¬o` among its reasons.
//!
//! Before a solve call, if a step was added or a value changed since the last one, `o`
//! is retired (the unit clause `o`) and a fresh `o'` gets new support clauses for the
//! growing atoms and a new check over the SCCs of the grown graph; `¬o'` is assumed in
//! each call. A clause learnt from a retired clause or check contains `o` (a
//! MiniSat-style assumption is a decision, never resolved away), so it is satisfied
//! from the retirement on: what is kept is sound for the grown program.
//!
//! Since a later step may close a cycle through atoms of earlier steps, translation in a
//! growing solver keeps every positive body literal that is not a fact (the check may
//! need the dependency later), does not give atoms the literal of their body
//! (`substitute_atoms`: such an atom has no supports of its own), and refuses
//! disjunctive heads (their shifting needs head-cycle freedom, which a later step can
//! break). A non-external atom of an earlier step still may not get rules, except a
//! fact ([`SolveError::Redefinition`]); the caller then builds a new solver (the
//! engine does).
//!
//! A growing atom costs: nothing about it is fixed at the root, so each call derives
//! its consequences again under `¬o`. [`Solver::close`] ends a growing atom's
//! definition (the caller knows no rule for it will come): it becomes a normal atom
//! with its support clause for good.
//!
//! # Invariants
//! - `grows` lists every atom whose state is `Growing`, each once (and, until the next
//!   refresh, atoms closed since).
//! - Outside a solve call, after [`Solver::refresh_growing`]: every growing atom of value
//!   `False` has exactly one support clause with the live open literal, over all its
//!   supports; the only unfounded-set checks that act are those guarded by it, and they
//!   cover every non-trivial SCC of the live positive dependency graph.

use aspire_cdcl::{Lit, Value};
use aspire_program::{Atom, ExternalValue, GroundProgram};

use crate::graph::nontrivial_sccs;
use crate::solver::{AtomState, SolveError, Solver};
use crate::translate::BodyDesc;

/// The state of a growing solver.
#[derive(Debug, Default)]
pub(crate) struct Growing {
    /// The atoms in state `Growing`.
    grows: Vec<u32>,
    /// The open literal of the live support clauses and checks, if any.
    open: Option<Lit>,
    /// Whether a step was added or a value changed since the last refresh.
    dirty: bool,
    /// The unfounded-set check guarded by the live open literal, if any.
    check: Option<aspire_cdcl::PropId>,
}

impl Solver {
    /// A solver for `program` whose external atoms may receive rules in later steps
    /// (module documentation).
    pub fn new_growing(
        program: &GroundProgram,
        config: &crate::SolveConfig,
    ) -> Result<Solver, SolveError> {
        let mut s = Solver::empty(config);
        s.growing = Some(Growing::default());
        s.translate(program)?;
        Ok(s)
    }

    /// Whether this is a growing solver.
    pub(crate) fn is_growing_solver(&self) -> bool {
        self.growing.is_some()
    }

    /// Makes atom `a` growing with `value`.
    pub(crate) fn set_growing(&mut self, a: usize, value: ExternalValue) {
        let g = self
            .growing
            .as_mut()
            .expect("only a growing solver has growing atoms");
        if !matches!(self.atom_state[a], AtomState::Growing(_)) {
            g.grows.push(a as u32);
        }
        g.dirty = true;
        self.atom_state[a] = AtomState::Growing(value);
    }

    /// Closes the definition of growing atom `a` of value `False`: it receives no more
    /// rules and is a normal atom from now on, with the support clause over its rules
    /// so far for good. `false` (and nothing changes) if `a` is not such an atom.
    pub fn close(&mut self, atom: Atom) -> bool {
        let a = atom.get() as usize;
        if a >= self.atom_state.len()
            || self.atom_state[a] != AtomState::Growing(ExternalValue::False)
        {
            return false;
        }
        self.atom_state[a] = AtomState::Defined;
        if !self.fact[a] {
            self.add_support_clause(a);
        }
        // The next refresh drops it from `grows` and rebuilds the check.
        self.grown();
        true
    }

    /// The assumption of a growing solver: its open literal, false.
    pub(crate) fn growing_assumptions(&self, out: &mut Vec<Lit>) {
        if let Some(o) = self.growing.as_ref().and_then(|g| g.open) {
            out.push(!o);
        }
    }

    /// Notes that a step was added.
    pub(crate) fn grown(&mut self) {
        if let Some(g) = &mut self.growing {
            g.dirty = true;
        }
    }

    /// Retires the live open literal and adds, under a fresh one, the support clauses of
    /// the growing atoms and the unfounded-set check of the grown program, if anything
    /// changed since the last call.
    pub(crate) fn refresh_growing(&mut self) {
        let Some(g) = &mut self.growing else {
            return;
        };
        if !g.dirty {
            return;
        }
        g.dirty = false;
        let grows = std::mem::take(&mut g.grows);
        let check = g.check.take();
        if let Some(o) = g.open.take() {
            self.sat.add_clause(&[o]);
        }
        // The retired check derived nothing at the root (it acts under ¬o only).
        if let Some(id) = check {
            self.sat.remove_propagator(id);
            self.ufs_props.retain(|&p| p != id);
        }
        let o = self.sat.new_var().pos();
        let mut kept = Vec::with_capacity(grows.len());
        for &a in &grows {
            let a = a as usize;
            let AtomState::Growing(v) = self.atom_state[a] else {
                continue;
            };
            kept.push(a as u32);
            if v != ExternalValue::False || self.fact[a] {
                continue;
            }
            // a → b1 ∨ … ∨ bm ∨ o.
            let mut c = Vec::with_capacity(self.supports[a].len() + 2);
            c.push(!self.atom_lit[a]);
            c.extend(self.supports[a].iter().map(|(b, _)| *b));
            c.push(o);
            self.sat.add_clause(&c);
        }
        let g = self.growing.as_mut().expect("checked above");
        g.grows = kept;
        g.open = Some(o);
        // The unfounded-set check of the grown program, guarded by ¬o.
        let scc = self.live_sccs();
        let n = (self.atom_lit.len() - 1) as u32;
        let check = self.add_unfounded_check(&scc, n, Some(!o));
        if let Some(g) = &mut self.growing {
            g.check = check;
        }
    }

    /// The non-trivial SCCs of the positive dependency graph of all steps, over the
    /// atoms that need support (not facts, not false at the root, not growing with value
    /// `True` or `Free`) and the supports whose body is not false at the root.
    fn live_sccs(&self) -> Vec<u32> {
        let n = self.atom_lit.len();
        // A growing atom of value `True` or `Free` needs no support: it is on no cycle.
        let live = |a: usize| {
            !self.fact[a]
                && self.sat.root_value(self.atom_lit[a]) != Value::False
                && !matches!(
                    self.atom_state[a],
                    AtomState::Growing(ExternalValue::True | ExternalValue::Free)
                )
        };
        let mut succ: Vec<Vec<u32>> = vec![Vec::new(); n];
        for a in 1..n {
            if !live(a) {
                continue;
            }
            for (b, desc) in &self.supports[a] {
                if self.sat.root_value(*b) == Value::False {
                    continue;
                }
                match desc {
                    BodyDesc::Normal(pos) => {
                        succ[a].extend(pos.iter().map(|x| x.get()).filter(|&x| live(x as usize)));
                    }
                    BodyDesc::Weight(_, ts) => succ[a].extend(
                        ts.iter()
                            .filter_map(|t| t.2)
                            .map(|x| x.get())
                            .filter(|&x| live(x as usize)),
                    ),
                }
            }
        }
        nontrivial_sccs(&succ).0
    }
}
