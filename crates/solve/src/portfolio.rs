//! A parallel portfolio in compete mode: N solvers with different search settings race
//! on the same question, and the first to settle it wins.
//!
//! clasp's `--parallel-mode=N,compete` (Gebser, Kaufmann, Schaub, "Multi-threaded ASP
//! solving with clasp", TPLP 2012) runs N solver threads over one shared problem; each
//! thread has its own configuration (clasp's default portfolio varies the heuristic,
//! the restart schedule, the sign selection, the deletion policy and the random seed),
//! the first thread to find an answer (a model, unsatisfiability, a proven optimum)
//! ends the search for all. Because no single configuration is best on every problem,
//! the race is won by whichever is best on *this* one.
//!
//! Here the portfolio lives in the [`Solver`] facade: a solver built with
//! `SolveConfig::threads = N` translates the program N times, once for itself (thread
//! 0, with the configuration it was given, so that thread 0 of `-t N` searches as `-t 1`
//! does) and once for each of N − 1 *workers* whose core settings differ from it
//! ([`worker_core`]: seed, restart policy and unit, sign selection, activity decay).
//! Every later program step, external value, configuration change and time limit goes to
//! all of them, so they stay translations of the same program with the same atoms.
//!
//! A solve call races only where the first answer *is* the answer:
//! - one answer set (`models = 1`, no optimisation): the first model reported wins;
//!   the first thread to prove unsatisfiability wins. While they race, the threads
//!   exchange their short learnt clauses of low glue (`exchange.rs`, clasp's
//!   `--distribute=conflict,4`), each importing the others' at its restarts;
//! - optimisation (`opt`): each thread reports its improving models; the coordinator
//!   passes on a model only if it is strictly better than every model passed on before,
//!   so the caller sees strictly decreasing costs, as from one thread; the first thread
//!   to end its search uninterrupted (it proved its last model optimal, or proved that
//!   there is none) wins. Under branch-and-bound (`--opt-strategy=bb`) the threads
//!   share the bound as clasp's do (`bound.rs`): the cost of every model passed on
//!   bounds every thread's search from then on, and a thread that exhausts its search
//!   under it has proved the best model passed on optimal. The core-guided strategy
//!   keeps no upper bound to share: its threads race on their own.
//!
//! Everything else (enumeration of several or all models, projection with more than
//! one model, brave and cautious consequences, `optN`, bounded `enum`, ⊆-minimal models)
//! is solved by thread 0 alone. clasp enumerates in parallel with a shared store of
//! found models; thread 0 alone reports the same models, each once, and the order is
//! that of `-t 1`. The winner of such a call is thread 0.
//!
//! Invariants: workers are never exposed (callers see one [`Solver`]); a reported model
//! is a model of the one program, with atoms numbered as the caller's; models reach the
//! caller's handler on the caller's thread, numbered 1, 2, ... in the order passed on;
//! when the call returns, every thread has stopped and the flags the coordinator raised
//! to stop the losers are lowered again (an interrupt the caller raised on thread 0's
//! handle is passed on to all threads and stays raised, as with one thread).

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Duration;

use aspire_program::{AtomLit, GroundProgram};

use crate::bound::{Attached, SharedBound};
use crate::config::{EnumMode, OptMode, OptStrategy, SolveConfig};
use crate::model::{Model, Satisfiability, SolveSummary};
use crate::solver::{SolveError, Solver};

/// How often the coordinator looks at thread 0's interrupt flag while it waits.
const POLL: Duration = Duration::from_millis(5);

/// The core settings of worker `k` (1, 2, ...) of a portfolio over `base`. The first
/// workers change one or two aspects each (after clasp's portfolio: restarts, sign,
/// decay); every worker has a seed of its own, which also perturbs the initial order.
pub(crate) fn worker_core(base: &aspire_cdcl::Config, k: usize) -> aspire_cdcl::Config {
    use aspire_cdcl::RestartPolicy;
    let mut c = base.clone();
    c.seed = base.seed.wrapping_add(k as u64);
    match k % 4 {
        1 => {
            c.restarts = RestartPolicy::Glucose;
            c.occurrence_sign = !base.occurrence_sign;
        }
        2 => {
            c.luby_unit = 256;
            c.var_decay = 0.92;
            c.save_min_jump = 0;
        }
        3 => {
            c.luby_unit = 32;
            c.random_decision_freq = 0.01;
            c.bump_reasons = !base.bump_reasons;
        }
        _ => {
            c.restarts = RestartPolicy::Glucose;
            c.var_decay = 0.98;
            c.random_decision_freq = 0.02;
        }
    }
    c
}

/// Builds the N − 1 workers of a portfolio over `program` in parallel with `first`
/// (the translation of thread 0), and returns thread 0 with its workers.
pub(crate) fn build(
    program: &GroundProgram,
    config: &SolveConfig,
    first: impl FnOnce() -> Result<Solver, SolveError>,
) -> Result<Solver, SolveError> {
    let n = config.threads.max(1);
    let (first, workers) = std::thread::scope(|scope| {
        let handles: Vec<_> = (1..n)
            .map(|k| {
                let mut c = config.clone();
                c.cdcl = worker_core(&config.cdcl, k);
                c.threads = 1;
                scope.spawn(move || Solver::new(program, &c))
            })
            .collect();
        let first = first();
        let workers: Vec<Result<Solver, SolveError>> = handles
            .into_iter()
            .map(|h| match h.join() {
                Ok(r) => r,
                Err(p) => std::panic::resume_unwind(p),
            })
            .collect();
        (first, workers)
    });
    let mut first = first?;
    first.workers = workers.into_iter().collect::<Result<_, _>>()?;
    Ok(first)
}

/// Whether the threads of an optimising race share their bound (`bound.rs`).
fn shares_bound(config: &SolveConfig, optimize: bool) -> bool {
    optimize && config.opt_mode == OptMode::Opt && config.opt_strategy == OptStrategy::Bb
}

/// Whether a solve call with `config` races (see the module comment).
pub(crate) fn competes(config: &SolveConfig, optimize: bool) -> bool {
    config.enum_mode == EnumMode::Models
        && if optimize {
            config.opt_mode == OptMode::Opt
        } else {
            config.models == 1
        }
}

/// What a thread tells the coordinator.
enum Report {
    Model(usize, Model),
    Done(usize, SolveSummary),
}

/// The coordinator's view of a race.
struct Race {
    flags: Vec<Arc<AtomicBool>>,
    /// Which flags the coordinator raised to stop a loser.
    raised: Vec<bool>,
    /// Whether the caller interrupted the call (thread 0's flag, raised by the caller).
    user_stop: bool,
    winner: Option<usize>,
    /// Models passed on to the caller.
    reported: u64,
    /// The costs of the last model passed on, and its thread.
    best: Option<(Vec<i64>, usize)>,
    /// Whether the caller's handler asked to stop.
    handler_stopped: bool,
    finals: Vec<Option<SolveSummary>>,
    /// The bound the threads share (`bound.rs`), when they share one.
    bound: Option<Arc<SharedBound>>,
}

impl Race {
    fn stop_all_but(&mut self, keep: Option<usize>) {
        for (k, f) in self.flags.iter().enumerate() {
            if Some(k) != keep && !self.raised[k] {
                self.raised[k] = true;
                f.store(true, Ordering::Relaxed);
            }
        }
    }
}

impl Solver {
    /// Solves with thread 0 and every worker racing (the caller checked [`competes`]).
    pub(crate) fn compete(
        &mut self,
        assumptions: &[AtomLit],
        optimize: bool,
        on_model: &mut dyn FnMut(&Model) -> bool,
    ) -> SolveSummary {
        let mut workers = std::mem::take(&mut self.workers);
        let n = workers.len() + 1;
        let mut race = Race {
            flags: std::iter::once(self.interrupt_handle())
                .chain(workers.iter().map(Solver::interrupt_handle))
                .collect(),
            raised: vec![false; n],
            user_stop: false,
            winner: None,
            reported: 0,
            best: None,
            handler_stopped: false,
            finals: vec![None; n],
            bound: None,
        };
        let shared = crate::exchange::shares_clauses(self, &workers, optimize);
        if let Some(vars) = shared {
            let ends = crate::exchange::endpoints(n, vars);
            let solvers = std::iter::once(&mut *self).chain(workers.iter_mut());
            for (s, e) in solvers.zip(ends) {
                s.sat.set_exchange(Some(Box::new(e)));
            }
        }
        let bound = shares_bound(&self.config, optimize).then(|| Arc::new(SharedBound::default()));
        let attached: Vec<Attached> = match &bound {
            Some(b) => std::iter::once(&mut *self)
                .chain(workers.iter_mut())
                .map(|s| s.attach_shared_bound(b))
                .collect(),
            None => Vec::new(),
        };
        race.bound = bound;
        let (tx, rx) = mpsc::channel::<Report>();
        std::thread::scope(|scope| {
            let solvers = std::iter::once(&mut *self).chain(workers.iter_mut());
            for (k, s) in solvers.enumerate() {
                let tx = tx.clone();
                scope.spawn(move || {
                    let summary = s.solve_alone(assumptions, &mut |m| {
                        tx.send(Report::Model(k, m.clone())).is_ok()
                    });
                    let _ = tx.send(Report::Done(k, summary));
                });
            }
            drop(tx);
            race.run(&rx, optimize, on_model);
        });
        for (k, f) in race.flags.iter().enumerate() {
            // Workers' flags are the portfolio's own; thread 0's is the caller's and is
            // lowered only if the coordinator raised it.
            if k > 0 || (race.raised[k] && !race.user_stop) {
                f.store(false, Ordering::Relaxed);
            }
        }
        if shared.is_some() {
            for s in std::iter::once(&mut *self).chain(workers.iter_mut()) {
                s.sat.set_exchange(None);
            }
        }
        let solvers = std::iter::once(&mut *self).chain(workers.iter_mut());
        for (s, a) in solvers.zip(attached) {
            s.detach_shared_bound(a);
        }
        self.workers = workers;
        let (winner, summary) = race.summary(optimize);
        self.winner = winner;
        summary
    }
}

impl Race {
    /// Receives the threads' reports until all have ended.
    fn run(
        &mut self,
        rx: &mpsc::Receiver<Report>,
        optimize: bool,
        on_model: &mut dyn FnMut(&Model) -> bool,
    ) {
        loop {
            match rx.recv_timeout(POLL) {
                Ok(Report::Model(k, mut m)) => {
                    if self.winner.is_some() || self.handler_stopped {
                        continue;
                    }
                    if optimize && self.best.as_ref().is_some_and(|(b, _)| m.costs >= *b) {
                        continue;
                    }
                    self.reported += 1;
                    m.number = self.reported;
                    self.best = Some((m.costs.clone(), k));
                    if let Some(b) = &self.bound {
                        // Published only once passed on (see `bound.rs`).
                        b.offer(&m.costs);
                    }
                    if !optimize {
                        // The first answer set is the answer.
                        self.winner = Some(k);
                        self.stop_all_but(Some(k));
                    }
                    if !on_model(&m) {
                        self.handler_stopped = true;
                        self.winner = Some(k);
                        self.stop_all_but(None);
                    }
                }
                Ok(Report::Done(k, s)) => {
                    if self.winner.is_none() && !s.interrupted {
                        self.winner = Some(k);
                        self.stop_all_but(Some(k));
                    }
                    self.finals[k] = Some(s);
                }
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    if !self.user_stop && !self.raised[0] && self.flags[0].load(Ordering::Relaxed) {
                        self.user_stop = true;
                        for f in &self.flags[1..] {
                            f.store(true, Ordering::Relaxed);
                        }
                        for r in &mut self.raised[1..] {
                            *r = true;
                        }
                    }
                }
                Err(mpsc::RecvTimeoutError::Disconnected) => return,
            }
        }
    }

    /// The winner and the summary of the race, in the terms of one thread's summary.
    fn summary(&self, optimize: bool) -> (usize, SolveSummary) {
        let best_costs = self.best.as_ref().map(|(c, _)| c.clone());
        if self.handler_stopped || self.winner.is_none() {
            // Stopped before an answer: what was passed on is what there is. No thread
            // settled the call; clasp then names the thread count as the winner.
            let winner = self.winner.unwrap_or(self.flags.len());
            let result = if self.reported > 0 {
                Satisfiability::Sat
            } else {
                Satisfiability::Unknown
            };
            let summary = SolveSummary {
                result,
                models: self.reported,
                exhausted: false,
                optimum_proven: false,
                optimal_models: 0,
                costs: best_costs.unwrap_or_default(),
                interrupted: !self.handler_stopped,
            };
            return (winner, summary);
        }
        let k = self.winner.unwrap_or(0);
        let mut s = self.finals[k]
            .clone()
            .expect("every thread reports its end before the race ends");
        debug_assert!(
            s.models == 0 || self.reported > 0,
            "a winner with models passed on at least one"
        );
        debug_assert!(
            !optimize
                || s.models == 0
                || Some(&s.costs) == best_costs.as_ref()
                || (self.bound.is_some() && best_costs.as_ref().is_some_and(|b| *b < s.costs)),
            "the winner's optimum is the best cost passed on (or, under a shared bound, \
             its own models were beaten by another's)"
        );
        if self.bound.is_some() && s.exhausted && self.reported > 0 {
            // Exhausted under the shared bound: nothing beats the best passed on.
            s.optimum_proven = true;
        }
        s.models = self.reported;
        if s.models > 0 {
            s.result = Satisfiability::Sat;
        }
        if let Some(c) = best_costs {
            s.costs = c;
        }
        (k, s)
    }
}
