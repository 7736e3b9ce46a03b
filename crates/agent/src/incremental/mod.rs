//! The incremental reasoner: one session per run, each step grounding only what
//! is new.
//!
//! The mind program is split into parts once per scenario ([`split`], after the rules
//! nothing observes are dropped, [`unread`]). A [`Session`] grounds them step by step in
//! an `aspire_engine::Cumulative` control: the history recorded since the last step,
//! the time steps the horizon adds, the past steps, the step's AIA rules.
//!
//! The activity names are the only sort that grows during a run (`max_name` is the
//! number of activities started so far plus one). A session is made for
//! `max_name + spare_names` names; a run that starts more activities than that gets a
//! new session (grounded from scratch once). Unused names change no decision: no rule
//! makes an activity of a name that is not the next available one.
//!
//! A session's first call grounds more than any later one: every time step up to the
//! horizon with the externals of all its actions (about three times the one-shot
//! program of that step). So by default (`Config::background_start`) the first step of
//! a session is decided by the one-shot reasoner while a second thread ([`worker`])
//! makes the session and grounds in it what the next step needs ([`Session::start`]:
//! the history, the time steps up to the next step's horizon, the past steps, not the
//! now part of the step decided one-shot; then the engine's kept fact propagation,
//! `Cumulative::prepare_solve`); the next call joins the thread and goes on with the
//! session. The decision of that step is the one-shot reasoner's (where several answer
//! sets are optimal, the two reasoners may break the tie differently; each is
//! deterministic).
//!
//! Once a step is grounded, the second thread grounds the time step the next one adds
//! while the session's solving half (`Cumulative::lend_solver`) solves this one, and
//! takes it into the session's program while the robot acts and observes
//! (`Config::ground_ahead`). A call that has to wait for the second thread counts the
//! wait in its latency ([`StepStats::latency`]).
//!
//! When the mind cannot be split, [`Incremental::new`] says why
//! ([`Error::Unsplittable`]) and the agent reasons one-shot.

mod never;
pub mod session;
pub mod split;
mod time;
pub mod unread;
mod worker;

pub use session::Session;
pub use split::Split;

use crate::domain::Knowledge;
use crate::error::Error;
use crate::history::History;
use crate::one_shot;
use crate::reasoner::{Config, Decision, Reasoner};
use crate::trace::StepStats;
use std::sync::Arc;
use std::time::Instant;
use worker::{Job, Worker};

/// The incremental reasoner of one run.
#[derive(Debug)]
pub struct Incremental {
    config: Config,
    split: Arc<Split>,
    /// The session (boxed: it moves between the threads at every step).
    session: Option<Box<Session>>,
    /// The second thread, made at the first background job and kept for the run.
    worker: Option<Worker<Result<Box<Session>, Error>>>,
    /// Whether the session is in the worker: grounding its first step (see
    /// `Config::background_start`) or the next time step (`Config::ground_ahead`).
    background: bool,
}

impl Incremental {
    /// The incremental reasoner for `knowledge`, or why its mind does not split.
    pub fn new(knowledge: &Knowledge, config: Config) -> Result<Incremental, Error> {
        let split = split::split(
            &knowledge.mind,
            knowledge.aia_start,
            &knowledge.mind_symbols,
        )?;
        Ok(Incremental {
            config,
            split: Arc::new(split),
            session: None,
            worker: None,
            background: false,
        })
    }

    /// Hands `job` to the worker thread (made at the first job).
    fn run_in_background(&mut self, job: Job<Result<Box<Session>, Error>>) {
        self.worker.get_or_insert_with(Worker::new).run(job);
        self.background = true;
    }

    /// The session back from the worker.
    fn joined(&mut self, k: u32) -> Result<Box<Session>, Error> {
        self.background = false;
        self.worker
            .as_ref()
            .and_then(Worker::result)
            .ok_or(Error::WorkerLost { step: k })?
    }
}

impl Reasoner for Incremental {
    fn decide(
        &mut self,
        knowledge: &Knowledge,
        history: &mut History,
        k: u32,
        max_len: u32,
    ) -> Result<Decision, Error> {
        let waited = Instant::now();
        if self.background {
            self.session = Some(self.joined(k)?);
        }
        let wait = waited.elapsed();
        let needed = history.activities.len() as u32 + 1;
        if self.session.as_ref().is_none_or(|s| s.max_name < needed) {
            self.session = None;
            let max_name = needed + self.config.spare_names;
            if self.config.background_start {
                let split = Arc::clone(&self.split);
                let past = history.clone();
                let exogenous = knowledge.exogenous_actions.clone();
                let reach = k + u32::from(self.config.ground_ahead);
                self.run_in_background(Box::new(move || {
                    let started = Instant::now();
                    let mut session = Box::new(Session::new(split, max_len, max_name));
                    session.start(&exogenous, &past, k, reach)?;
                    // The engine's kept fact propagation, which the next step's solve
                    // call would otherwise build first.
                    session.ctl.prepare_solve();
                    session.ahead = started.elapsed();
                    Ok(session)
                }));
                let mut decision = one_shot::decide(knowledge, history, k, max_len)?;
                decision.stats.wait = wait;
                return Ok(decision);
            }
            let session = Session::new(Arc::clone(&self.split), max_len, max_name);
            self.session = Some(Box::new(session));
        }
        let session = self.session.as_mut().expect("the session was just made");
        if !self.config.ground_ahead {
            let mut decision = session.decide(knowledge, history, k)?;
            decision.stats.wait = wait;
            return Ok(decision);
        }
        // The step is grounded here; then the session grounds the next time step in
        // the worker while its solving half solves this step here.
        let started = Instant::now();
        session.ground(&knowledge.exogenous_actions, history, k)?;
        let held = session.held(history);
        let ground = started.elapsed();
        let mut half = session
            .ctl
            .lend_solver()
            .map_err(|error| Error::Reasoning {
                step: k,
                error,
                diagnostics: None,
            })?;
        let mut session = self.session.take().expect("the session grounded");
        self.run_in_background(Box::new(move || {
            let started = Instant::now();
            session.ground_ahead(k + 1)?;
            // Added to the start's time at a session's first step.
            session.ahead += started.elapsed();
            Ok(session)
        }));
        let started = Instant::now();
        let best = crate::reasoner::solve_keeping(held.as_deref(), k, |assumptions, on_model| {
            half.solve(assumptions, on_model)
        });
        let solve = started.elapsed();
        let joined = Instant::now();
        let mut session = self.joined(k)?;
        let wait = wait + joined.elapsed();
        let build = half.build_time();
        session.ctl.restore_solver(half);
        let (best, times) = best?;
        let stats = StepStats {
            wait,
            ahead: std::mem::take(&mut session.ahead),
            ground,
            solve,
            ..StepStats::default()
        }
        .split(times, build);
        let decision = session.read(knowledge, best, stats, k, history);
        // The time step grounded ahead joins the session's program (its facts are not
        // among this step's shown atoms) in the worker, while the robot acts.
        self.run_in_background(Box::new(move || {
            session.ctl.absorb();
            Ok(session)
        }));
        Ok(decision)
    }
}
