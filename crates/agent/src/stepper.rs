//! The agent stepped by its caller: a program (a robot's control node, a test, a
//! Python script) feeds the observations of each step and asks for the next action,
//! acts in its own world, and says whether the action happened.
//!
//! [`crate::control_loop`] plays a scenario against the simulated world; an [`Agent`]
//! is the same loop with the world taken out, so that the world can be a real one.
//! It holds what the loop holds apart from the world: the compiled knowledge, the
//! history, and the reasoner (incremental or one-shot, [`Config`]), and it makes the
//! same records in the same order, so a caller that plays a scenario's world itself
//! gets the actions `control_loop::run` gets (the tests check it on the six scenarios):
//!
//! ```text
//! step k:  observe(fluent, value)*          the robot's sensors, reports
//!          then either  controller(action)  select(my_goal), abandon(my_goal): k+1
//!          or           next_action()       diagnosis + intended action, attempted
//!                       record(happened)    what the world did: k+1
//! ```
//!
//! Step 0 is the controller's: it selects `my_goal` after the robot has sensed the
//! initial state. The agent acts from step 1 on, until it intends `finish` (or its
//! program has no answer set, when it finishes too, with a note: see
//! [`crate::control_loop`]). Exogenous actions the robot did not see are never recorded:
//! the agent explains them from the observations, and the diagnosis says how.
//!
//! A call out of order (an action recorded before one is attempted, a step skipped)
//! or a name the domain does not have is an [`Error::Usage`], and the agent's state is
//! unchanged, so a control node can report it and go on.
//!
//! # Example
//! ```
//! use aspire_agent::stepper::Agent;
//! use aspire_agent::{BUILTIN_SCENARIOS, Config};
//! let (name, text) = BUILTIN_SCENARIOS[0]; // the robot brings book1 to the kitchen
//! let mut agent = Agent::from_scenario_text(name, text, &Config::default()).expect("loads");
//! // Step 0: what the robot sees in the office, then the controller's goal.
//! agent.observe("loc(rob1,office)", true).expect("a fluent");
//! agent.observe("loc(book1,office)", false).expect("a fluent");
//! agent.observe("loc(book2,office)", false).expect("a fluent");
//! agent.controller("select(my_goal)").expect("a mental action");
//! let next = agent.next_action().expect("reasons");
//! assert_eq!(next.action, "start(1)");
//! assert_eq!(next.plan[0], "move(rob1,kitchen)");
//! agent.record(true).expect("an attempt to record");
//! let next = agent.next_action().expect("reasons");
//! assert_eq!(next.action, "move(rob1,kitchen)");
//! ```

use crate::control_loop::started_activity;
use crate::domain::{self, Knowledge};
use crate::error::Error;
use crate::history::{Activity, History};
use crate::incremental::Incremental;
use crate::one_shot::OneShot;
use crate::reasoner::{Config, Reasoner};
use crate::scenario::{self, ReadFile, Scenario, no_files};
use crate::trace::StepStats;
use aspire_base::{Diagnostics, SourceMap};
use aspire_program::Symbol;
use std::path::Path;

/// What the agent intends at a step ([`Agent::next_action`]), printed as the trace
/// prints it.
#[derive(Clone, Debug, PartialEq)]
pub struct Intention {
    /// The step.
    pub step: u32,
    /// The intended action (`finish` when the agent is done).
    pub action: String,
    /// Whether the action is `finish`: the run is over, nothing is to be recorded.
    pub finished: bool,
    /// The unobserved exogenous actions the agent assumes, `(action, step)`.
    pub diagnosis: Vec<(String, u32)>,
    /// The physical fluents the agent believes to hold now.
    pub beliefs: Vec<String>,
    /// For `start(N)`: the plan of the new activity.
    pub plan: Vec<String>,
    /// Why the agent finishes without having intended to (no answer set).
    pub note: Option<String>,
    /// Measurements of the reasoning call.
    pub stats: StepStats,
}

/// An intentional agent stepped by its caller (see the module documentation).
pub struct Agent {
    knowledge: Knowledge,
    reasoner: Box<dyn Reasoner + Send>,
    history: History,
    /// The longest plan considered.
    max_len: u32,
    /// The step being played.
    step: u32,
    /// The action attempted at this step and not yet recorded, with its plan.
    attempted: Option<(Symbol, Vec<Symbol>)>,
    /// Whether the agent has finished.
    finished: bool,
    /// `finish` and `my_goal`, interned once.
    finish: Symbol,
    my_goal: Symbol,
}

impl std::fmt::Debug for Agent {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Agent")
            .field("step", &self.step)
            .field("finished", &self.finished)
            .finish_non_exhaustive()
    }
}

/// The reasoner `config` asks for, as the control loop picks it: incremental when it
/// says so and the mind splits into parts, one-shot otherwise. (The stepped agent's
/// reasoner must be `Send`, so that a caller can reason on another thread.)
fn reasoner(knowledge: &Knowledge, config: &Config) -> Box<dyn Reasoner + Send> {
    if config.incremental
        && let Ok(r) = Incremental::new(knowledge, config.clone())
    {
        return Box::new(r);
    }
    Box::new(OneShot)
}

fn usage(message: impl Into<String>) -> Error {
    Error::Usage(message.into())
}

impl Agent {
    /// An agent with compiled knowledge that plans at most `max_len` actions ahead.
    pub fn new(knowledge: Knowledge, max_len: u32, config: &Config) -> Agent {
        let mut history = History::default();
        let finish = history.symbols_mut().parse("finish").expect("a term");
        let my_goal = history.symbols_mut().parse("my_goal").expect("a term");
        Agent {
            reasoner: reasoner(&knowledge, config),
            knowledge,
            history,
            max_len,
            step: 0,
            attempted: None,
            finished: false,
            finish,
            my_goal,
        }
    }

    /// The agent of a scenario: its domain, sensor model and goal compiled, its plan
    /// length, and what it is told at step 0 (`[agent] told`) recorded. The scenario's
    /// world, events, reports and requests are the caller's to play.
    pub fn from_scenario(
        scenario: &Scenario,
        sources: &mut SourceMap,
        read: ReadFile<'_>,
        config: &Config,
    ) -> Result<Agent, Error> {
        let knowledge = match domain::compile(scenario, sources, read) {
            Ok(k) => k,
            Err(d) => return Err(Error::Input(Box::new((sources.clone(), d)))),
        };
        let mut agent = Agent::new(knowledge, scenario.max_len, config);
        for t in &scenario.told {
            let (f, v) = crate::terms::fluent_literal(t, agent.history.symbols_mut())?;
            agent.history.observe(f, v, 0);
        }
        Ok(agent)
    }

    /// [`Agent::from_scenario`] for a scenario given as text (named `name`), whose
    /// domain is the built-in robot domain or given inline (no files are read).
    pub fn from_scenario_text(name: &str, text: &str, config: &Config) -> Result<Agent, Error> {
        Agent::from_scenario_files(name, text, Path::new("."), &no_files, config)
    }

    /// [`Agent::from_scenario`] for a scenario given as text (named `name`), the files
    /// it names relative to `dir` and read by `read`.
    pub fn from_scenario_files(
        name: &str,
        text: &str,
        dir: &Path,
        read: ReadFile<'_>,
        config: &Config,
    ) -> Result<Agent, Error> {
        let mut sources = SourceMap::new();
        let file = sources.add(name, text);
        let mut diags = Diagnostics::new();
        match scenario::parse_scenario(&sources, file, dir, &mut diags) {
            Some(s) if !diags.has_errors() => Agent::from_scenario(&s, &mut sources, read, config),
            _ => Err(Error::Input(Box::new((sources, diags)))),
        }
    }

    /// The step being played.
    pub fn step(&self) -> u32 {
        self.step
    }

    /// Whether the agent has finished (it intended `finish`).
    pub fn finished(&self) -> bool {
        self.finished
    }

    /// The compiled knowledge.
    pub fn knowledge(&self) -> &Knowledge {
        &self.knowledge
    }

    /// The history recorded so far.
    pub fn history(&self) -> &History {
        &self.history
    }

    /// Checks that the agent may take in what happens at this step.
    fn open_step(&self, what: &str) -> Result<(), Error> {
        if self.finished {
            return Err(usage(format!("{what}: the agent has finished")));
        }
        if self.attempted.is_some() {
            return Err(usage(format!(
                "{what}: record whether the action of step {} happened first",
                self.step
            )));
        }
        Ok(())
    }

    /// Parses `text` as a ground term of the history's table.
    fn term(&mut self, text: &str) -> Result<Symbol, Error> {
        self.history
            .symbols_mut()
            .parse(text.trim())
            .map_err(|e| Error::NotGround {
                text: text.to_string(),
                message: e.to_string(),
            })
    }

    /// Records an observation of this step: physical fluent `fluent` (printed, as
    /// `loc(rob1,office)`) has `value`.
    pub fn observe(&mut self, fluent: &str, value: bool) -> Result<(), Error> {
        self.open_step("observe")?;
        let f = self.term(fluent)?;
        let printed = self.history.text(f);
        let k = &self.knowledge;
        if !k.fluents.contains(&printed) && !k.defined_fluents.contains(&printed) {
            return Err(usage(format!(
                "observe: `{printed}` is not a physical fluent of the domain"
            )));
        }
        self.history.observe(f, value, self.step);
        Ok(())
    }

    /// Records the controller's mental action of this step (`select(my_goal)`,
    /// `abandon(my_goal)`): it happens, the agent does not act at this step, and the
    /// next step begins.
    pub fn controller(&mut self, action: &str) -> Result<(), Error> {
        self.open_step("controller")?;
        let a = self.term(action)?;
        let printed = self.history.text(a);
        if !self.knowledge.mental_exogenous_actions.contains(&printed) {
            let known: Vec<&str> = self
                .knowledge
                .mental_exogenous_actions
                .iter()
                .map(String::as_str)
                .collect();
            return Err(usage(format!(
                "controller: `{printed}` is not one of the controller's actions ({})",
                known.join(", ")
            )));
        }
        self.history.happened(a, true, self.step);
        self.step += 1;
        Ok(())
    }

    /// Reasons at this step (diagnosis and intended action, over everything recorded)
    /// and attempts the intended action: the caller performs it and says with
    /// [`Agent::record`] whether it happened, except for `finish`, which ends the run.
    pub fn next_action(&mut self) -> Result<Intention, Error> {
        self.open_step("next_action")?;
        if self.step == 0 {
            return Err(usage(
                "next_action: step 0 is the controller's (it selects the goal)",
            ));
        }
        let k = self.step;
        let d = self
            .reasoner
            .decide(&self.knowledge, &mut self.history, k, self.max_len)?;
        self.history.explanation = d.diagnosis.clone();
        let (action, note) = match d.intended {
            Some(a) => (a, None),
            None => (
                self.finish,
                Some("no consistent intention (no answer set): the agent stops".to_string()),
            ),
        };
        let h = &self.history;
        let texts = |v: &[Symbol]| v.iter().map(|&s| h.text(s)).collect::<Vec<_>>();
        let intention = Intention {
            step: k,
            action: h.text(action),
            finished: action == self.finish,
            diagnosis: d.diagnosis.iter().map(|&(a, i)| (h.text(a), i)).collect(),
            beliefs: texts(&d.beliefs),
            plan: texts(&d.plan),
            note,
            stats: d.stats.clone(),
        };
        self.history.attempt(action, k);
        if intention.finished {
            self.history.happened(action, true, k);
            self.finished = true;
        } else {
            self.attempted = Some((action, d.plan));
        }
        Ok(intention)
    }

    /// Records whether the action of [`Agent::next_action`] happened; the next step
    /// begins.
    pub fn record(&mut self, happened: bool) -> Result<(), Error> {
        let Some((action, plan)) = self.attempted.take() else {
            return Err(usage(format!(
                "record: no action was attempted at step {}",
                self.step
            )));
        };
        self.history.happened(action, happened, self.step);
        if let Some(name) = started_activity(&self.history, action) {
            self.history.activities.push(Activity {
                name,
                plan,
                goal: self.my_goal,
            });
        }
        self.step += 1;
        Ok(())
    }
}
