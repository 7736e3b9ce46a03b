//! Solving with a [`Control`]: the solver kept current with everything grounded,
//! externals, solve calls (plain and ⊆-minimal), interrupts and time limits.
//!
//! The solver is built on the first solve call from the accumulated ground program and
//! then receives each later grounding step as an increment (`Solver::add_program`).
//! With `--cr-mode=subset` the CR-rules' minimize statements are left out of the
//! solver's objective, and the caller asks for ⊆-minimal application sets instead.

use crate::control::{Control, Error};
use aspire_program::{Atom, AtomLit, ExternalValue, Symbol};
use aspire_solve::{Model, SolveSummary, Solver};

impl Control {
    /// Makes the solver current with everything grounded so far.
    pub(crate) fn sync_solver(&mut self) -> Result<&mut Solver, Error> {
        if self.lent {
            return Err(Error::Lent);
        }
        let increment = std::mem::take(&mut self.increment);
        match &mut self.solver {
            Some(s) => {
                if !increment.is_empty() || increment.atom_count > s.num_atoms() {
                    s.add_program(&increment)
                        .map_err(|e| Error::Solve(e.to_string()))?;
                }
            }
            None => {
                let program = if self.options.cr_subset && !self.program.cr_minimizes.is_empty() {
                    let mut p = self.program.clone();
                    let cr = std::mem::take(&mut p.cr_minimizes);
                    p.minimizes = p
                        .minimizes
                        .into_iter()
                        .enumerate()
                        .filter(|(i, _)| cr.binary_search(i).is_err())
                        .map(|(_, m)| m)
                        .collect();
                    std::borrow::Cow::Owned(p)
                } else {
                    std::borrow::Cow::Borrowed(&self.program)
                };
                // The solver is built from the program after fact propagation (what
                // later steps add goes to it as it is).
                let simplified = aspire_program::propagate::propagate(&program);
                let mut s = Solver::new(&simplified, &self.options.solve)
                    .map_err(|e| Error::Solve(e.to_string()))?;
                s.set_time_limit(self.time_limit);
                self.solver = Some(s);
            }
        }
        Ok(self.solver.as_mut().expect("the solver was just created"))
    }

    /// Sets the truth value of an external atom (by symbol) for later solve calls.
    /// Returns `false` if the symbol is not a ground atom of the program.
    pub fn assign_external(&mut self, atom: Symbol, value: ExternalValue) -> Result<bool, Error> {
        let Some(a) = self.atom_of(atom) else {
            return Ok(false);
        };
        let s = self.sync_solver()?;
        s.assign_external(a, value);
        self.atom_kinds.assign(a, value);
        Ok(true)
    }

    /// Sets the truth value of an external atom given by number (an atom without a
    /// name, from the backend) for later solve calls.
    pub fn assign_external_atom(&mut self, atom: Atom, value: ExternalValue) -> Result<(), Error> {
        let s = self.sync_solver()?;
        s.assign_external(atom, value);
        self.atom_kinds.assign(atom, value);
        Ok(())
    }

    /// Releases an external atom for good (by symbol): it is a normal atom from now on,
    /// false unless a rule derives it. Returns `false` if the symbol is not a ground
    /// atom of the program.
    pub fn release_external(&mut self, atom: Symbol) -> Result<bool, Error> {
        self.assign_external(atom, ExternalValue::Release)
    }

    /// Solves under `assumptions`; `on_model` sees each model and returns `false` to stop.
    pub fn solve(
        &mut self,
        assumptions: &[AtomLit],
        on_model: &mut dyn FnMut(&Control, &Model) -> bool,
    ) -> Result<SolveSummary, Error> {
        self.sync_solver()?;
        // The solver is moved out for the call so that the callback can read the
        // control (symbols, output table) through `&Control`.
        let mut solver = self.solver.take().expect("sync_solver created the solver");
        self.begin_call(assumptions);
        let summary = {
            let this: &Control = self;
            solver.solve(assumptions, &mut |m| on_model(this, m))
        };
        self.solver = Some(solver);
        self.last_call.1 = Some(summary.clone());
        Ok(summary)
    }

    /// Solves for models whose true atoms among `atoms` are ⊆-minimal.
    pub fn solve_subset_minimal(
        &mut self,
        atoms: &[Atom],
        assumptions: &[AtomLit],
        on_model: &mut dyn FnMut(&Control, &Model) -> bool,
    ) -> Result<SolveSummary, Error> {
        self.sync_solver()?;
        let mut solver = self.solver.take().expect("sync_solver created the solver");
        self.begin_call(assumptions);
        let summary = {
            let this: &Control = self;
            solver.solve_subset_minimal(atoms, assumptions, &mut |m| on_model(this, m))
        };
        self.solver = Some(solver);
        self.last_call.1 = Some(summary.clone());
        Ok(summary)
    }

    /// Notes the start of a solve call under `assumptions`.
    pub(crate) fn begin_call(&mut self, assumptions: &[AtomLit]) {
        self.calls += 1;
        self.last_call = (assumptions.to_vec(), None);
    }

    /// The summary of the last solve call, once it has ended.
    pub fn last_summary(&self) -> Option<&SolveSummary> {
        self.last_call.1.as_ref()
    }

    /// After a solve call that ended unsatisfiable: the assumptions of that call that
    /// form an unsatisfiable core (clingo's `on_core`), in the order given; empty when
    /// the program is unsatisfiable without them. `None` while no call has ended, after
    /// a call with a model, or after an interrupted one.
    ///
    /// # Example
    /// ```
    /// use aspire_engine::{Control, Options, Satisfiability};
    /// let mut ctl = Control::new(Options::default());
    /// ctl.add("base", &[], "{ a; b; c }. :- a, b.").expect("parses");
    /// ctl.ground().expect("grounds");
    /// let lit = |ctl: &mut Control, name: &str| {
    ///     let s = ctl.symbols_mut().constant_str(name, false);
    ///     ctl.atom_of(s).expect("an atom").pos()
    /// };
    /// let (a, b, c) = (lit(&mut ctl, "a"), lit(&mut ctl, "b"), lit(&mut ctl, "c"));
    /// let summary = ctl.solve(&[c, a, b], &mut |_, _| true).expect("solves");
    /// assert_eq!(summary.result, Satisfiability::Unsat);
    /// assert_eq!(ctl.unsat_core(), Some(vec![a, b]));
    /// ctl.solve(&[c], &mut |_, _| true).expect("solves");
    /// assert_eq!(ctl.unsat_core(), None); // c alone has a model
    /// ```
    pub fn unsat_core(&self) -> Option<Vec<AtomLit>> {
        let (assumptions, summary) = &self.last_call;
        let summary = summary.as_ref()?;
        if summary.result != aspire_solve::Satisfiability::Unsat || summary.interrupted {
            return None;
        }
        Some(self.solver.as_ref()?.failed_assumptions(assumptions))
    }

    /// The solver's interrupt flag: setting it makes a running solve call stop with the
    /// models found so far (Ctrl-C). Creates the solver from what is grounded so far.
    pub fn interrupt_handle(
        &mut self,
    ) -> Result<std::sync::Arc<std::sync::atomic::AtomicBool>, Error> {
        Ok(self.sync_solver()?.interrupt_handle())
    }

    /// Limits the time of each later solve call (`--time-limit`).
    pub fn set_time_limit(&mut self, limit: Option<std::time::Duration>) {
        self.time_limit = limit;
        if let Some(s) = &mut self.solver {
            s.set_time_limit(limit);
        }
    }
}
