//! Solving one model at a time: a solve call that yields its models on demand
//! (clingo's `solve(yield_=True)` handle), on a thread of its own.
//!
//! The solver reports models through a callback and keeps its search state on its own
//! stack, so a caller that wants to *pull* models (an iterator, a Python `for` loop)
//! runs the call on a second thread. The control lends its solver
//! ([`Control::lend_solver`]); the thread solves and, at each model, hands a copy over a
//! rendezvous channel and waits for the word to go on or to stop; the caller receives
//! the model, reads it through the control (which stays with the caller: only the
//! solver is away), and asks for the next. So the search runs exactly as far as the
//! caller asks, never ahead of it, and stopping early stops the search. When the call
//! ends the thread gives the solver back with the summary, and the caller returns it
//! to the control ([`Control::restore_solver`]).
//!
//! While the solver is lent, the control refuses what needs it (solving, setting
//! externals, a fresh solver) with [`Error::Lent`]; grounding is possible but what it
//! adds reaches the solver only after the solver is back.

use crate::control::{Control, Error};
use aspire_program::AtomLit;
use aspire_solve::{Model, SolveSummary, Solver};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;

impl Control {
    /// Lends the solver, made current with everything grounded so far (the caller
    /// solves with it elsewhere and gives it back with [`Control::restore_solver`]).
    pub fn lend_solver(&mut self) -> Result<Solver, Error> {
        self.sync_solver()?;
        let solver = self.solver.take().expect("sync_solver made the solver");
        self.lent = true;
        Ok(solver)
    }

    /// Takes back the solver of [`Control::lend_solver`].
    pub fn restore_solver(&mut self, solver: Solver) {
        self.solver = Some(solver);
        self.lent = false;
    }

    /// Takes back the solver of [`Control::lend_solver`] after the caller made a solve
    /// call with it, recording that call (its assumptions and summary) as this control's
    /// last one, so that [`Control::statistics`] and [`Control::unsat_core`] speak of it.
    pub fn restore_solver_after_call(
        &mut self,
        solver: Solver,
        assumptions: &[AtomLit],
        summary: &SolveSummary,
    ) {
        self.begin_call(assumptions);
        self.restore_solver(solver);
        self.last_call.1 = Some(summary.clone());
    }

    /// Whether the solver is lent out.
    pub fn solver_lent(&self) -> bool {
        self.lent
    }

    /// Starts a solve call under `assumptions` whose models are pulled one at a time
    /// from the handle; give the handle back with [`Control::finish_solve`]. The
    /// borrowing form is [`Control::models`].
    pub fn solve_handle(&mut self, assumptions: &[AtomLit]) -> Result<SolveHandle, Error> {
        let solver = self.lend_solver()?;
        self.begin_call(assumptions);
        Ok(SolveHandle::spawn(solver, assumptions.to_vec()))
    }

    /// Ends a solve call of [`Control::solve_handle`] (the search is stopped if it is
    /// still running), takes the solver back, and returns the summary.
    pub fn finish_solve(&mut self, mut handle: SolveHandle) -> SolveSummary {
        handle.cancel();
        let (solver, summary) = handle.join();
        self.restore_solver(solver);
        self.last_call.1 = Some(summary.clone());
        summary
    }

    /// The models of a solve call under `assumptions`, as an iterator (models are
    /// computed as it is advanced; dropping it stops the search).
    ///
    /// # Example
    /// ```
    /// use aspire_engine::{Control, Options, Select};
    /// let mut ctl = Control::new(Options { models: 0, ..Options::default() });
    /// ctl.add("base", &[], "{ a ; b }.").expect("parses");
    /// ctl.ground().expect("grounds");
    /// let mut models = ctl.models(&[]).expect("solves");
    /// let first = models.next().expect("a model");
    /// let shown = models.control().view(&first).symbols(Select::SHOWN);
    /// assert!(shown.len() <= 2);
    /// assert_eq!(models.count(), 3); // the other three models
    /// ```
    pub fn models(&mut self, assumptions: &[AtomLit]) -> Result<Models<'_>, Error> {
        let handle = self.solve_handle(assumptions)?;
        Ok(Models {
            ctl: self,
            handle: Some(handle),
            summary: None,
        })
    }
}

/// What the caller tells the solving thread after a model.
enum Resume {
    /// Search on.
    Next,
    /// Stop the search.
    Stop,
}

/// A running solve call whose models are pulled one at a time (see the module
/// documentation); from [`Control::solve_handle`].
pub struct SolveHandle {
    models: Receiver<Model>,
    resume: SyncSender<Resume>,
    thread: Option<JoinHandle<(Solver, SolveSummary)>>,
    interrupt: Arc<AtomicBool>,
    /// Whether the thread waits for a word after the model it handed over last.
    waiting: bool,
    /// The solver and summary once the thread is done.
    done: Option<(Solver, SolveSummary)>,
}

impl std::fmt::Debug for SolveHandle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SolveHandle")
            .field("done", &self.done.is_some())
            .finish_non_exhaustive()
    }
}

impl SolveHandle {
    /// Starts `solver` on a thread of its own, solving under `assumptions`.
    pub fn spawn(solver: Solver, assumptions: Vec<AtomLit>) -> SolveHandle {
        let (model_tx, models) = sync_channel::<Model>(0);
        let (resume, resume_rx) = sync_channel::<Resume>(0);
        let interrupt = solver.interrupt_handle();
        interrupt.store(false, Ordering::SeqCst);
        let thread = std::thread::Builder::new()
            .name("aspire-solve".to_string())
            .spawn(move || {
                let mut solver = solver;
                let summary = solver.solve(&assumptions, &mut |m| {
                    // A caller that went away (the handle dropped) stops the search.
                    model_tx.send(m.clone()).is_ok() && matches!(resume_rx.recv(), Ok(Resume::Next))
                });
                (solver, summary)
            })
            .expect("the solving thread starts");
        SolveHandle {
            models,
            resume,
            thread: Some(thread),
            interrupt,
            waiting: false,
            done: None,
        }
    }

    /// The next model, or `None` once the call has ended (all models found, the
    /// search stopped, or interrupted). Blocks while the solver searches.
    pub fn next_model(&mut self) -> Option<Model> {
        if self.done.is_some() {
            return None;
        }
        if self.waiting {
            self.waiting = false;
            if self.resume.send(Resume::Next).is_err() {
                self.finish_thread();
                return None;
            }
        }
        match self.models.recv() {
            Ok(m) => {
                self.waiting = true;
                Some(m)
            }
            Err(_) => {
                self.finish_thread();
                None
            }
        }
    }

    /// The flag that interrupts the search when set (thread-safe; the search then
    /// ends with the summary saying `interrupted`).
    pub fn interrupt_handle(&self) -> Arc<AtomicBool> {
        self.interrupt.clone()
    }

    /// Stops the search: at once if the solver waits after a model, else at the next
    /// model or when the interrupt flag is seen.
    pub fn cancel(&mut self) {
        if self.thread.is_none() {
            return;
        }
        if self.waiting {
            self.waiting = false;
            let _ = self.resume.send(Resume::Stop);
        } else {
            self.interrupt.store(true, Ordering::SeqCst);
        }
        // Models already on their way are dropped; the thread then ends.
        while self.models.recv().is_ok() {
            let _ = self.resume.send(Resume::Stop);
        }
        self.finish_thread();
    }

    /// Whether the call has ended.
    pub fn is_done(&self) -> bool {
        self.done.is_some()
    }

    /// The summary, once the call has ended.
    pub fn summary(&self) -> Option<&SolveSummary> {
        self.done.as_ref().map(|(_, s)| s)
    }

    fn finish_thread(&mut self) {
        if let Some(t) = self.thread.take() {
            // An interrupt belongs to the call it stopped: the solver comes back ready.
            let joined = t.join();
            self.interrupt.store(false, Ordering::SeqCst);
            match joined {
                Ok(done) => self.done = Some(done),
                // The solver panicked: the panic goes on in the caller's thread.
                Err(p) => std::panic::resume_unwind(p),
            }
        }
    }

    /// Runs the call to its end (remaining models are computed and dropped) and
    /// returns the solver and the summary.
    pub fn join(mut self) -> (Solver, SolveSummary) {
        while self.next_model().is_some() {}
        self.finish_thread();
        self.done.take().expect("the thread is done")
    }
}

impl Drop for SolveHandle {
    fn drop(&mut self) {
        // A handle dropped mid-search stops the thread rather than leaving it blocked.
        self.cancel();
    }
}

/// The models of a solve call, as an iterator borrowing the control
/// ([`Control::models`]).
pub struct Models<'a> {
    ctl: &'a mut Control,
    handle: Option<SolveHandle>,
    summary: Option<SolveSummary>,
}

impl std::fmt::Debug for Models<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Models").finish_non_exhaustive()
    }
}

impl Models<'_> {
    /// The control, to read models through ([`Control::view`]).
    pub fn control(&self) -> &Control {
        self.ctl
    }

    /// Ends the call (stopping the search if it runs) and returns its summary.
    pub fn finish(mut self) -> SolveSummary {
        self.end();
        self.summary.take().expect("the call has ended")
    }

    fn end(&mut self) {
        if let Some(h) = self.handle.take() {
            self.summary = Some(self.ctl.finish_solve(h));
        }
    }
}

impl Iterator for Models<'_> {
    type Item = Model;

    fn next(&mut self) -> Option<Model> {
        let m = self.handle.as_mut()?.next_model();
        if m.is_none() {
            self.end();
        }
        m
    }
}

impl Drop for Models<'_> {
    fn drop(&mut self) {
        self.end();
    }
}
