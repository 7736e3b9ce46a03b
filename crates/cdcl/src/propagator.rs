//! The propagator interface: how non-clausal reasoning plugs into the core.
//!
//! The core knows clauses and weight constraints. Everything else (unfounded sets,
//! minimize constraints, enumeration constraints of `solve`) is a [`Propagator`], in the
//! manner of clasp's `PostPropagator` (Gebser, Kaufmann, Schaub, AIJ 2012, §5).
//!
//! # Contract
//!
//! **Attaching.** [`Solver::add_propagator`](crate::Solver::add_propagator) takes a boxed
//! propagator and returns its [`PropId`]. The solver then calls
//! [`Propagator::attach`], where the propagator registers the literals it watches with
//! [`Context::watch`] (each watch carries a `u32` datum of the propagator's choosing).
//! Watches can also be added later from any callback that has a [`Context`]. The root
//! is propagated before `attach`; literals that are already true are never notified, so
//! `attach` must look at their values itself.
//!
//! **Notification.** Whenever unit propagation processes a watched literal (the literal
//! became true), the core calls [`Propagator::notify`] with the literal and the datum. It
//! must be cheap: record the event, return `true` if `propagate` should run. `notify`
//! cannot change the assignment.
//!
//! **Propagation.** When unit propagation has reached a fixpoint without conflict, the
//! core calls [`Propagator::propagate`] on every propagator that asked for it (by
//! `notify`, by [`Context::request_propagate`], or by
//! [`Solver::schedule_propagator`](crate::Solver::schedule_propagator)), in increasing
//! order of [`Propagator::priority`]. The propagator must never run the core's unit
//! propagation itself; it derives what it can from the current assignment and may:
//! - assert a literal with [`Context::assign`], giving a datum. The literal is explained
//!   later, on demand, by [`Propagator::explain`]. If `assign` returns `false` (the
//!   literal is false), the propagator must stop and return: the core treats that as a
//!   conflict and asks `explain` for the (false) literal;
//! - add a clause with [`Context::add_clause`]: it may be satisfied, open, asserting at
//!   the current level (the open literal is assigned with the clause as reason), or
//!   conflicting (every literal false, at any levels; `add_clause` then returns `false`
//!   and the propagator must return). Loop nogoods of the unfounded-set check are added
//!   this way;
//! - report a conflict directly with [`Context::conflict`] (the literals of a violated
//!   clause, not stored).
//!
//! After a propagator changed the assignment, the core runs unit propagation again and
//! then calls the scheduled propagators again from the highest priority on. So each call
//! may do part of the work, provided it keeps itself scheduled (`request_propagate`)
//! while work remains.
//!
//! **Explanations.** `explain(lit, data, assignment, out)` pushes onto `out` the
//! *antecedents* of `lit`: literals that are true and imply `lit` together with the
//! propagator's theory. For a literal the propagator assigned, all antecedents must have
//! been true before `lit` on the trail (positions below `assignment.trail_pos(lit)`). For
//! the false literal of a failed `assign`, they must be true in the current assignment.
//! The reason clause is `lit ∨ ¬a₁ ∨ … ∨ ¬aₖ`. Explanations may be requested several
//! times, and only while `lit` is assigned.
//!
//! **Undo.** After every backtrack the core calls [`Propagator::undo`] with the new
//! decision level; everything assigned above it is gone. Notifications of literals that
//! are now unassigned must be forgotten or rechecked. Every propagator is scheduled
//! again after a backtrack, so `propagate` runs at the next fixpoint and can restore
//! invariants that depend on unassigned literals.
//!
//! **Final check.** When all variables are assigned without conflict, the core calls
//! [`Propagator::check`] on every propagator. It may add clauses or assert literals as in
//! `propagate`; if any propagator changes the assignment or reports a conflict the search
//! continues, otherwise the assignment is a model. This is the place for checks only
//! decidable on total assignments, such as the unfounded-free check of disjunctive
//! programs.
//!
//! **Priorities.** Lower numbers run first. Cheap, strong propagators should run early
//! (the unfounded-set check uses [`PRIORITY_UNFOUNDED`] like clasp's reserved class);
//! expensive ones late.

use std::any::Any;

use crate::assign::{Assignment, Reason};
use crate::lit::{Lit, Value, Var};
use crate::solver::Solver;

/// The identifier of an attached propagator.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct PropId(pub(crate) u16);

/// Priority of cheap propagators that should run first.
pub const PRIORITY_HIGH: u32 = 10;
/// Priority of the unfounded-set check.
pub const PRIORITY_UNFOUNDED: u32 = 50;
/// Default priority.
pub const PRIORITY_DEFAULT: u32 = 100;

/// A non-clausal inference component; see the module documentation for the contract.
/// (`Send`, so that a solver, and whatever holds one, can move to another thread.)
pub trait Propagator: Any + Send {
    /// The order among propagators (lower first). [default: `PRIORITY_DEFAULT`]
    fn priority(&self) -> u32 {
        PRIORITY_DEFAULT
    }
    /// Registers watches; called once when the propagator is added.
    fn attach(&mut self, ctx: &mut Context<'_>) {
        let _ = ctx;
    }
    /// A watched literal became true. Returns whether `propagate` should run.
    fn notify(&mut self, lit: Lit, data: u32) -> bool {
        let _ = (lit, data);
        true
    }
    /// Propagates on the current assignment (unit propagation is at a fixpoint).
    fn propagate(&mut self, ctx: &mut Context<'_>);
    /// Pushes the antecedents of `lit`, which this propagator assigned with `data`.
    fn explain(&mut self, lit: Lit, data: u32, assignment: &Assignment, out: &mut Vec<Lit>);
    /// The solver backtracked to decision level `level`.
    fn undo(&mut self, assignment: &Assignment, level: u32) {
        let _ = (assignment, level);
    }
    /// Checks a total assignment; see the module documentation.
    fn check(&mut self, ctx: &mut Context<'_>) {
        let _ = ctx;
    }
}

/// What a propagator may see and do during a callback.
pub struct Context<'a> {
    pub(crate) solver: &'a mut Solver,
    pub(crate) id: PropId,
}

impl Context<'_> {
    /// The current assignment.
    pub fn assignment(&self) -> &Assignment {
        &self.solver.assign
    }
    /// The value of `lit`.
    pub fn value(&self, lit: Lit) -> Value {
        self.solver.assign.value(lit)
    }
    /// The current decision level.
    pub fn decision_level(&self) -> u32 {
        self.solver.assign.decision_level()
    }
    /// The level of an assigned variable.
    pub fn level(&self, var: Var) -> u32 {
        self.solver.assign.level(var)
    }
    /// Whether the solver already has a pending conflict.
    pub fn has_conflict(&self) -> bool {
        self.solver.pending_conflict.is_some()
    }
    /// Watches `lit`: `notify(lit, data)` is called whenever `lit` becomes true.
    pub fn watch(&mut self, lit: Lit, data: u32) {
        self.solver.prop_watches[lit.code()].push((self.id.0, data));
    }
    /// Removes one watch `(lit, data)` of this propagator, if present.
    pub fn unwatch(&mut self, lit: Lit, data: u32) {
        let id = self.id.0;
        let ws = &mut self.solver.prop_watches[lit.code()];
        if let Some(i) = ws.iter().position(|&(p, d)| p == id && d == data) {
            ws.swap_remove(i);
        }
    }
    /// Asks to be propagated again after the next unit propagation.
    pub fn request_propagate(&mut self) {
        self.solver.props_reschedule.push(self.id.0);
    }
    /// Asserts `lit` with a lazy explanation `data`. Returns `false` if `lit` is false:
    /// that is a conflict, explained by `explain(lit, data)` on the current assignment.
    pub fn assign(&mut self, lit: Lit, data: u32) -> bool {
        if self.solver.pending_conflict.is_some() {
            return false;
        }
        match self.solver.assign.value(lit) {
            Value::True => true,
            Value::Unassigned => {
                self.solver
                    .assign
                    .assign(lit, Reason::Prop(self.id.0, data));
                true
            }
            Value::False => {
                self.solver.pending_conflict =
                    Some(crate::solver::Conflict::Prop(lit, self.id.0, data));
                false
            }
        }
    }
    /// Adds a clause (`learnt` clauses may be deleted by reductions; they must be implied
    /// by the problem). Returns `false` if the clause is violated (a conflict).
    pub fn add_clause(&mut self, lits: &[Lit], learnt: bool) -> bool {
        self.solver.stats.propagator_clauses += 1;
        self.solver.add_clause_internal(lits, learnt)
    }
    /// Reports a conflict: `lits` is a clause whose literals are all false. Returns
    /// `false`, for `return ctx.conflict(..)` convenience.
    pub fn conflict(&mut self, lits: &[Lit]) -> bool {
        debug_assert!(
            lits.iter().all(|&l| self.solver.assign.is_false(l)),
            "a conflict clause must be false"
        );
        if self.solver.pending_conflict.is_none() {
            self.solver.conflict_lits.clear();
            self.solver.conflict_lits.extend_from_slice(lits);
            self.solver.pending_conflict = Some(crate::solver::Conflict::Lits);
        }
        false
    }
}
