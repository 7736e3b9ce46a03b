//! Incremental reasoning: one engine session per run, each step grounding only what is
//! new (issue 8, "Fast, because each step reuses the last").
//!
//! The mind program is split into parts once per scenario ([`crate::parts`]). A
//! [`Session`] owns an [`aspire_engine::Cumulative`]. At reasoning step k it
//!
//! 1. adds the history recorded since its last call as the facts of a fresh part,
//! 2. grounds that part, `step(t)` for every time step not grounded yet up to the
//!    horizon `k + max_len + 1`, and `now(k)` (the AIA rules for `current_step(k)`),
//! 3. releases `current_step` of its previous call (the engine drops those rules) and
//!    sets `current_step(k)` true,
//! 4. solves for the optimal answer set and reads the decision as the one-shot
//!    reasoner does ([`crate::reason::read`]).
//!
//! The activity names are the only sort that grows during a run (`max_name` is the
//! number of activities started so far plus one). A session is made for
//! `max_name + spare_names` names; a run that starts more activities than that gets a
//! new session (grounded from scratch once). Unused names change no decision: no rule
//! makes an activity of a name that is not the next available one.
//!
//! A session's first call grounds more than any later one: every time step up to the
//! horizon with the externals of all its actions (about three times the one-shot
//! program of that step). So by default ([`Config::background_start`]) the first step
//! of a session is decided by the one-shot reasoner while a second thread makes the
//! session and grounds in it what the next step needs ([`Session::start`]: the
//! history, the time steps up to the next step's horizon, the past steps, not the now
//! part of the step decided one-shot; then the engine's fact propagation,
//! `Cumulative::prepare_solve`); the next call joins the thread and goes on with the
//! session. The decision of that step is the one-shot reasoner's (where several answer
//! sets are optimal, the two reasoners may break the tie differently; each is
//! deterministic).
//!
//! Once a step is grounded, the second thread grounds the time step the next one adds
//! while the session's solving half (`Cumulative::lend_solver`) solves this one, and takes
//! it into the session's program while the robot acts and observes
//! ([`Config::ground_ahead`]). A call that has to wait for the second thread counts the
//! wait in its latency ([`StepStats::latency`]).
//!
//! When the mind cannot be split (a domain whose laws the split does not handle), the
//! agent reasons one-shot at every step ([`crate::reason::decide`]).

use crate::domain::Knowledge;
use crate::history::History;
use crate::parts::{self, Split};
use crate::reason::{self, Decision, StepStats};
use aspire_engine::{Cumulative, ExternalValue, Options, Part, Symbol, SymbolRef};
use std::collections::BTreeSet;
use std::fmt::Write as _;
use std::sync::Arc;
use std::sync::mpsc;
use std::thread::JoinHandle;
use std::time::Instant;

/// Options of the reasoner.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Config {
    /// Reason incrementally (one session per run) instead of grounding the whole
    /// program at every step. [default true: with the other defaults, on the six
    /// scenarios median steps of 4.4-5.4 ms against 6.9-12.9 ms one-shot and slowest
    /// steps of 7.3-12.2 ms against 8.6-15.2 ms (session 8, waits counted); corridor
    /// R=10 median 32-42 ms against 70-73 (sessions 6-7; 31.7 ms in session 8); see
    /// docs/PERFORMANCE.md, "Agent"]
    pub incremental: bool,
    /// Activity names a session has beyond the ones needed when it is made (each one
    /// makes every step's program bigger; a session without spare names is made anew
    /// when an activity starts, and its first step grounds everything). [default 2:
    /// the six scenarios start at most two activities] [range 0..]
    pub spare_names: u32,
    /// In incremental mode, decide the first step of a session one-shot while a second
    /// thread grounds in the new session what the next step needs
    /// ([`Session::start`]); the session takes over at the next step.
    /// [default true: a session's first step grounds everything it will extend
    /// (the externals make it about three times the one-shot program: 13,890 rules
    /// against 4,114 at step 1 of scenario 5): the scenarios' slowest steps were
    /// 13.5-18 ms when the session reasoned it, 7.6-9.0 ms with the background start
    /// (A/B of 6 runs, session 6, not counting the next step's wait for the thread,
    /// which was 0.8-6.5 ms; with the start's grounding a third cheaper in session 8,
    /// 0-4.5 ms at scenario 1's second step in six runs); see docs/PERFORMANCE.md,
    /// "Agent"]
    pub background_start: bool,
    /// In incremental mode, ground the next step's new time step (`step(t)` for the
    /// horizon of step k+1) in a second thread while step k solves (its solving half
    /// lent, `aspire_engine::Cumulative::lend_solver`); the call waits for the thread
    /// after its search if the grounding is not done
    /// ([`StepStats::wait`](crate::reason::StepStats)), and the thread takes the step
    /// into the session's program while the robot acts (the next call waits for that
    /// too). The time step's rules read the history only at their own times, past
    /// every recorded step, and no atom of the now part that is not external (the
    /// split's invariants, `crate::parts`), so grounded before the next step's history
    /// and now part they have the same instances; the atoms are numbered in another
    /// order (which changes the search), and a few atoms without rules (false)
    /// differ. [default true: with the time step grounded while the robot acted
    /// (session 8), medians 0.4-1.1 ms lower on scenarios 3, 5 and 6 and mixed on 1,
    /// 2 and 4, the wait 0-0.8 ms per step in quiet runs and 1-2 ms in busy ones;
    /// grounded while the step solves, the wait is 0.01 ms and the medians are
    /// 0.6-2.0 ms lower than without grounding ahead on every scenario (15
    /// interleaved runs, session 9); see docs/PERFORMANCE.md, "Agent"]
    pub ground_ahead: bool,
}

impl Default for Config {
    fn default() -> Config {
        Config {
            incremental: true,
            spare_names: 2,
            background_start: true,
            ground_ahead: true,
        }
    }
}

impl Config {
    /// The one-shot reasoner: the whole program grounded and solved at every step.
    pub fn one_shot() -> Config {
        Config {
            incremental: false,
            ..Config::default()
        }
    }
}

/// The reasoner of one run: incremental when the mind splits, one-shot otherwise.
#[derive(Debug)]
pub struct Reasoner {
    config: Config,
    split: Option<Arc<Split>>,
    session: Option<Session>,
    /// The second thread, made at the first background job and kept for the run.
    worker: Option<Worker>,
    /// Whether the session is in the worker: grounding its first step (see
    /// [`Config::background_start`]) or the next time step ([`Config::ground_ahead`]).
    background: bool,
}

impl Reasoner {
    /// A reasoner for `knowledge`.
    pub fn new(knowledge: &Knowledge, config: Config) -> Reasoner {
        let split = if config.incremental {
            parts::split(
                &knowledge.mind,
                knowledge.aia_start,
                &knowledge.mind_symbols,
            )
            .ok()
            .map(Arc::new)
        } else {
            None
        };
        Reasoner {
            config,
            split,
            session: None,
            worker: None,
            background: false,
        }
    }

    /// Whether the reasoner grounds incrementally.
    pub fn is_incremental(&self) -> bool {
        self.split.is_some()
    }

    /// Reasons at step `k` over `history`.
    pub fn decide(
        &mut self,
        knowledge: &Knowledge,
        history: &History,
        k: u32,
        max_len: u32,
    ) -> Result<Decision, String> {
        let Some(split) = self.split.clone() else {
            return reason::decide(knowledge, history, k, max_len);
        };
        let waited = Instant::now();
        if self.background {
            self.session = Some(self.joined(k)?);
        }
        let wait = waited.elapsed();
        let needed = history.activities.len() as u32 + 1;
        if self.session.as_ref().is_none_or(|s| s.max_name < needed) {
            self.session = None;
            let (max_name, ahead) = (needed + self.config.spare_names, self.config.ground_ahead);
            if self.config.background_start {
                let split = Arc::clone(&split);
                let past = history.clone();
                let exogenous = knowledge.exogenous_actions.clone();
                self.run_in_background(Box::new(move || {
                    let started = Instant::now();
                    let mut session = Session::new(&split, max_len, max_name);
                    session.start(&exogenous, &past, k, k + u32::from(ahead))?;
                    // The engine's kept fact propagation, which the next step's solve
                    // call would otherwise build first.
                    session.ctl.prepare_solve();
                    session.ahead = started.elapsed();
                    Ok(session)
                }));
                let mut decision = reason::decide(knowledge, history, k, max_len)?;
                decision.stats.wait = wait;
                return Ok(decision);
            }
            self.session = Some(Session::new(&split, max_len, max_name));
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
        let ground = started.elapsed();
        let mut half = session
            .ctl
            .lend_solver()
            .map_err(|e| format!("reasoning at step {k}: {e}"))?;
        let mut session = self.session.take().expect("the session grounded");
        self.run_in_background(Box::new(move || {
            let started = Instant::now();
            session.ground_ahead(k + 1)?;
            // Added to the start's time at a session's first step.
            session.ahead += started.elapsed();
            Ok(session)
        }));
        let started = Instant::now();
        let best = best_model(|on_model| half.solve(&[], on_model), k);
        let solve = started.elapsed();
        let joined = Instant::now();
        let mut session = self.joined(k)?;
        let wait = wait + joined.elapsed();
        session.ctl.restore_solver(half);
        let best = best?;
        let stats = StepStats {
            wait,
            ahead: std::mem::take(&mut session.ahead),
            ground,
            solve,
            ..StepStats::default()
        };
        let decision = session.read(knowledge, best, stats, k);
        // The time step grounded ahead joins the session's program (its facts are not
        // among this step's shown atoms) in the worker, while the robot acts.
        self.run_in_background(Box::new(move || {
            session.ctl.absorb();
            Ok(session)
        }));
        Ok(decision)
    }

    /// The session back from the worker.
    fn joined(&mut self, k: u32) -> Result<Session, String> {
        self.background = false;
        self.worker
            .as_ref()
            .and_then(Worker::result)
            .ok_or_else(|| format!("reasoning at step {k}: the session's thread failed"))?
    }
}

/// The last (best) model a solve call reports, through `solve`.
fn best_model(
    solve: impl FnOnce(
        &mut dyn FnMut(&aspire_engine::Model) -> bool,
    ) -> Result<aspire_engine::SolveSummary, aspire_engine::Error>,
    k: u32,
) -> Result<Option<aspire_engine::Model>, String> {
    let mut best = None;
    solve(&mut |m| {
        best = Some(m.clone());
        true
    })
    .map_err(|e| format!("reasoning at step {k}: {e}"))?;
    Ok(best)
}

impl Reasoner {
    /// Hands `job` to the worker thread (made at the first job).
    fn run_in_background(&mut self, job: Job) {
        let worker = self.worker.get_or_insert_with(Worker::new);
        if let Some(jobs) = &worker.jobs {
            // A send fails only if the thread is gone; the next call reports it.
            let _ = jobs.send(job);
        }
        self.background = true;
    }
}

impl Drop for Reasoner {
    /// Waits for a session still working in the background (its work is not left
    /// running into whatever the caller does next).
    fn drop(&mut self) {
        if let Some(worker) = &mut self.worker {
            if std::mem::take(&mut self.background) {
                let _ = worker.result();
            }
            worker.jobs = None;
            if let Some(t) = worker.thread.take() {
                let _ = t.join();
            }
        }
    }
}

/// A job for the worker: the session's work in the background.
type Job = Box<dyn FnOnce() -> Result<Session, String> + Send>;

/// One thread for a run's background jobs, one at a time. A thread kept for the run
/// starts each job at once and with its allocator's memory at hand; with a thread made
/// per job, some of scenario 1's steps waited longer than the job itself took (by up
/// to 0.15 ms), and its median step was 0.6-1.1 ms longer (two series of 15 runs).
struct Worker {
    /// `None` once the reasoner is dropped (the thread's loop ends).
    jobs: Option<mpsc::Sender<Job>>,
    done: mpsc::Receiver<Result<Session, String>>,
    thread: Option<JoinHandle<()>>,
}

impl Worker {
    fn new() -> Worker {
        let (jobs, inbox) = mpsc::channel::<Job>();
        let (outbox, done) = mpsc::channel();
        let thread = std::thread::spawn(move || {
            for job in inbox {
                if outbox.send(job()).is_err() {
                    break;
                }
            }
        });
        Worker {
            jobs: Some(jobs),
            done,
            thread: Some(thread),
        }
    }

    /// The result of the job handed over last (`None`: the thread failed).
    fn result(&self) -> Option<Result<Session, String>> {
        self.done.recv().ok()
    }
}

impl std::fmt::Debug for Worker {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Worker").finish_non_exhaustive()
    }
}

/// One incremental grounding and solving session.
#[derive(Debug)]
pub struct Session {
    ctl: Cumulative,
    max_len: u32,
    /// The activity names are `1..=max_name`.
    max_name: u32,
    /// The first time step whose part is not grounded yet.
    next_step: u32,
    /// The first past step whose part is not grounded yet.
    next_past: u32,
    /// How many history entries (obs, hpd, attempts, activities) are grounded.
    recorded: [usize; 4],
    /// `current_step(k)` of the last call.
    guard: Option<Symbol>,
    /// Whether `base` is grounded.
    started: bool,
    calls: u32,
    /// The atoms of the session already sorted into `closable`.
    scanned: usize,
    /// The externals over time (`occurs/2`, `impossible/2`), by time, not closed yet.
    closable: std::collections::BTreeMap<i32, Vec<Symbol>>,
    /// The time a second thread spent on work for the next call (its first grounding,
    /// a time step ahead), reported in that call's [`StepStats::ahead`].
    ahead: std::time::Duration,
}

impl Session {
    /// A session over `split` with activity names `1..=max_name`.
    pub fn new(split: &Split, max_len: u32, max_name: u32) -> Session {
        let options = Options {
            consts: vec![
                ("max_len".into(), max_len.to_string()),
                ("max_name".into(), max_name.to_string()),
            ],
            ..Options::default()
        };
        let mut ctl = Cumulative::with_symbols(options, split.symbols.clone());
        ctl.add_ast(&split.program);
        ctl.add_text("<mind parts>", split.declarations);
        Session {
            ctl,
            max_len,
            max_name,
            next_step: 0,
            next_past: 0,
            recorded: [0; 4],
            guard: None,
            started: false,
            calls: 0,
            scanned: 0,
            closable: std::collections::BTreeMap::new(),
            ahead: std::time::Duration::ZERO,
        }
    }

    /// Closes the definitions of the externals over the steps before `k`: no later
    /// reasoning step gives them rules (the AIA rules define the agent's occurrences and
    /// the impossibilities from the current step on, the history of a past step is
    /// grounded once), so the engine's solver can fix their consequences for good
    /// (`Cumulative::close_external`; the kept fact propagation keeps what follows from
    /// them from step to step, `aspire_program::propagate::KeptLayer`).
    /// Occurrences of exogenous actions stay open: each step's diagnosis (rule 39) may
    /// assume them at any past step.
    fn close_past(&mut self, exogenous_actions: &BTreeSet<String>, k: u32) {
        let names = &self.ctl.control().program().atom_names;
        let t = self.ctl.control().symbols();
        for &(_, s) in &names[self.scanned..] {
            if let SymbolRef::Fun {
                name,
                args,
                negative: false,
            } = t.get(s)
                && match (t.str(name), args.len()) {
                    // Rule 39 may explain any past step by an exogenous action, anew at
                    // every step: those occurrences stay open.
                    ("occurs", 2) => !exogenous_actions.contains(&t.to_string(args[0])),
                    ("impossible", 2) => true,
                    _ => false,
                }
                && let Some(i) = args.last().and_then(|a| a.as_int())
            {
                self.closable.entry(i).or_default().push(s);
            }
        }
        self.scanned = names.len();
        let keep = self.closable.split_off(&(k as i32));
        for (_, atoms) in std::mem::replace(&mut self.closable, keep) {
            for a in atoms {
                self.ctl.close_external(a);
            }
        }
    }

    /// The facts of the history recorded since the last call.
    fn history_delta(&mut self, history: &History) -> String {
        let mut t = String::new();
        let [o, h, a, act] = self.recorded;
        for (f, b, i) in &history.obs[o..] {
            let _ = writeln!(t, "obs({f},{b},{i}).");
        }
        for (x, b, i) in &history.hpd[h..] {
            let _ = writeln!(t, "hpd({x},{b},{i}).");
        }
        for (x, i) in &history.attempts[a..] {
            let _ = writeln!(t, "attempt({x},{i}).");
        }
        for activity in &history.activities[act..] {
            History::activity_facts(activity, &mut t);
        }
        self.recorded = [
            history.obs.len(),
            history.hpd.len(),
            history.attempts.len(),
            history.activities.len(),
        ];
        t
    }

    /// Adds to `parts` the time steps up to the horizon of step `k` that are not grounded
    /// yet (counting them grounded).
    fn step_parts(&mut self, k: u32, parts: &mut Vec<Part>) {
        let step = self.ctl.symbols_mut().strings_mut().intern("step");
        let horizon = k + self.max_len + 1;
        for t in self.next_step..=horizon {
            parts.push(Part {
                name: step,
                args: vec![Symbol::int(t as i32)],
            });
        }
        self.next_step = self.next_step.max(horizon + 1);
    }

    /// Grounds the time steps that reasoning at step `k` needs beyond the ones grounded
    /// (one, `step(k + max_len + 1)`, after a call at step k-1), ahead of that call's
    /// history and now part ([`Config::ground_ahead`]).
    pub fn ground_ahead(&mut self, k: u32) -> Result<(), String> {
        if !self.started {
            return Ok(());
        }
        let mut parts = Vec::new();
        self.step_parts(k, &mut parts);
        if parts.is_empty() {
            return Ok(());
        }
        self.ctl.ground_parts(&parts).map_err(|e| {
            let ctl = self.ctl.control();
            format!(
                "grounding ahead of step {k}: {e}\n{}",
                ctl.diagnostics().render(ctl.sources())
            )
        })
    }

    /// The grounding half of [`Session::decide`]: grounds step `k` (the new history,
    /// time steps and past steps, the now part) and switches the guards, so that the
    /// next solve call reasons at step `k`. `exogenous_actions` are the domain's
    /// (their occurrences stay open, see `close_past`).
    pub fn ground(
        &mut self,
        exogenous_actions: &BTreeSet<String>,
        history: &History,
        k: u32,
    ) -> Result<(), String> {
        self.ground_for(exogenous_actions, history, k, true, k)
    }

    /// What a session made for step `k` grounds while that step is decided one-shot
    /// ([`Config::background_start`]): everything [`Session::ground`] would but the now
    /// part (released at the next step before any solve call: its rules would only be
    /// pruned), and the time steps up to the horizon of step `reach` (`k + 1` when the
    /// session grounds ahead).
    pub fn start(
        &mut self,
        exogenous_actions: &BTreeSet<String>,
        history: &History,
        k: u32,
        reach: u32,
    ) -> Result<(), String> {
        self.ground_for(exogenous_actions, history, k, false, reach)
    }

    /// Grounds the history, the time steps up to the horizon of step `reach`, the past
    /// steps before `k`, and with `now` the now part of `k`, whose guard it sets.
    fn ground_for(
        &mut self,
        exogenous_actions: &BTreeSet<String>,
        history: &History,
        k: u32,
        now: bool,
        reach: u32,
    ) -> Result<(), String> {
        self.calls += 1;
        let facts = self.history_delta(history);
        let part_name = format!("aspire_history_{}", self.calls);
        self.ctl
            .add_text("<history>", &format!("#program {part_name}.\n{facts}"));
        let symbols = self.ctl.symbols_mut();
        let mut parts = Vec::new();
        if !self.started {
            parts.push(Part::base(symbols));
            self.started = true;
        }
        parts.push(Part {
            name: symbols.strings_mut().intern(&part_name),
            args: Vec::new(),
        });
        self.step_parts(reach, &mut parts);
        let symbols = self.ctl.symbols_mut();
        let past = symbols.strings_mut().intern("past");
        for i in self.next_past..k {
            parts.push(Part {
                name: past,
                args: vec![Symbol::int(i as i32)],
            });
        }
        self.next_past = self.next_past.max(k);
        if now {
            parts.push(Part {
                name: symbols.strings_mut().intern("now"),
                args: vec![Symbol::int(k as i32)],
            });
        }
        if let Err(e) = self.ctl.ground_parts(&parts) {
            let ctl = self.ctl.control();
            return Err(format!(
                "reasoning at step {k}: {e}\n{}",
                ctl.diagnostics().render(ctl.sources())
            ));
        }
        self.close_past(exogenous_actions, k);
        if !now {
            return Ok(());
        }
        let guard =
            self.ctl
                .symbols_mut()
                .function_str("current_step", &[Symbol::int(k as i32)], false);
        let err = |e: aspire_engine::Error| format!("reasoning at step {k}: {e}");
        if let Some(old) = self.guard.take()
            && old != guard
        {
            self.ctl.release_external(old).map_err(err)?;
        }
        if !self
            .ctl
            .assign_external(guard, ExternalValue::True)
            .map_err(err)?
        {
            return Err(format!(
                "reasoning at step {k}: current_step({k}) has no atom"
            ));
        }
        self.guard = Some(guard);
        Ok(())
    }

    /// Reasons at step `k` over `history` (which extends the history of earlier calls).
    pub fn decide(
        &mut self,
        knowledge: &Knowledge,
        history: &History,
        k: u32,
    ) -> Result<Decision, String> {
        let t0 = Instant::now();
        self.ground(&knowledge.exogenous_actions, history, k)?;
        let ground = t0.elapsed();
        let t1 = Instant::now();
        let ctl = &mut self.ctl;
        let best = best_model(|on_model| ctl.solve(&[], &mut |_, m| on_model(m)), k)?;
        let stats = StepStats {
            ahead: std::mem::take(&mut self.ahead),
            ground,
            solve: t1.elapsed(),
            ..StepStats::default()
        };
        Ok(self.read(knowledge, best, stats, k))
    }

    /// The decision of step `k` read from the best model of its solve call, with the
    /// session's sizes in `stats`.
    fn read(
        &self,
        knowledge: &Knowledge,
        best: Option<aspire_engine::Model>,
        mut stats: StepStats,
        k: u32,
    ) -> Decision {
        let ctl = self.ctl.control();
        stats.atoms = ctl.program().atom_count;
        stats.rules = self.ctl.live_rules();
        let best = best.map(|m| (ctl.shown(&m), m.costs));
        reason::read(ctl, knowledge, best, stats, k)
    }
}
