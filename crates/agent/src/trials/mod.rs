//! Batch trials: controllers compared pair by pair on many initial states, under the
//! same interference, as in the experiments of Gomez, Sridharan and Riley ("What do you
//! really want to do? Representing and Reasoning with Intentional Actions on a Robot",
//! ICAPS PlanRob 2018).
//!
//! A trial specification ([`spec`]) names a domain, a goal, the controllers, a
//! generator of initial states ([`states`]) and scenarios, each an interference rule
//! (triggered events, [`crate::triggers`]). A *trial* is one initial state of one
//! scenario; it is run once by each controller, with the same state, the same
//! interference rule and the same seed, and each run is measured ([`metrics`]).
//! [`report`] averages the ratios of the pairs and the accuracies per scenario, writes
//! one CSV row per run and draws the chart.
//!
//! Every run is a job, and the jobs are spread over threads (`std::thread::scope`, a
//! shared counter of the next job): the knowledge is compiled once and shared, each job
//! makes its own world, reasoner and streams. A job's result depends only on its inputs
//! (its trial's state and seed come from the trial's index and the specification's
//! seed, [`crate::rng::Rng::derive`]), and the results are put back in job order, so
//! the report is the same with any number of threads, except for the measured times.
//! Both controllers of a trial see the agent tell them the whole initial state at
//! step 0 (every physical fluent, true or false), as in the authors' trials.

pub mod metrics;
pub mod report;
pub mod spec;
pub mod states;
pub mod svg;

use crate::domain::{self, Knowledge};
use crate::error::Error;
use crate::reasoner::Config;
use crate::rng::Rng;
use crate::scenario::{Controller, Item, ReadFile, Scenario, SensorsRef};
use crate::triggers;
use aspire_base::{Diagnostic, Diagnostics, SourceMap, Span};
use metrics::Metrics;
use spec::{Initial, Spec};
use states::Choices;
use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// How trials are run.
#[derive(Clone, Debug)]
pub struct Options {
    /// Worker threads; 0 means one per core. [default 0]
    pub threads: usize,
    /// The agent's reasoner. [default: incremental, without the second thread
    /// (`Config::background_start` and `Config::ground_ahead` off): in a batch every
    /// core already runs a trial, so the second thread only competes with them, and a
    /// background start grounds a session's first step twice]
    pub config: Config,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            threads: 0,
            config: Config {
                background_start: false,
                ground_ahead: false,
                ..Config::default()
            },
        }
    }
}

/// One trial: its initial state and each controller's run.
#[derive(Clone, Debug, PartialEq)]
pub struct TrialResult {
    /// The trial's index in its scenario (from 0).
    pub index: u32,
    /// The initial state (its true fluents).
    pub initial: Vec<String>,
    /// The runs, in the order of the specification's controllers.
    pub runs: Vec<Metrics>,
}

/// The trials of one scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioResult {
    /// The scenario's name.
    pub name: String,
    /// What it tests.
    pub about: String,
    /// Its trials, in order.
    pub trials: Vec<TrialResult>,
}

/// The results of a trial specification.
#[derive(Clone, Debug, PartialEq)]
pub struct Results {
    /// The specification's name.
    pub name: String,
    /// The controllers, in the specification's order.
    pub controllers: Vec<Controller>,
    /// Seconds per execution unit, for the total time.
    pub seconds_per_unit: f64,
    /// The scenarios, in order.
    pub scenarios: Vec<ScenarioResult>,
}

/// Runs the trial specification read as `bytes` (named `name`); a domain path in it is
/// relative to `dir`, read by `read`. `progress(done, total)` is called after each run,
/// from the worker threads.
pub fn run_bytes(
    name: &str,
    bytes: Vec<u8>,
    dir: &Path,
    read: ReadFile<'_>,
    options: &Options,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Results, Error> {
    let mut sources = SourceMap::new();
    let mut diags = Diagnostics::new();
    let text = match aspire_base::decode_utf8(bytes) {
        Ok(t) => t,
        Err(bad) => {
            diags.push(bad.report(&mut sources, name));
            return Err(Error::Input(Box::new((sources, diags))));
        }
    };
    let file = sources.add(name, text);
    let spec = match spec::parse_spec(&sources, file, dir, &mut diags) {
        Some(s) if !diags.has_errors() => s,
        _ => return Err(Error::Input(Box::new((sources, diags)))),
    };
    let base = template(&spec);
    let knowledge = match domain::compile(&base, &mut sources, read) {
        Ok(k) => k,
        Err(d) => return Err(Error::Input(Box::new((sources, d)))),
    };
    let choices = Choices::new(&spec.choices, &knowledge, &mut diags);
    for s in &spec.scenarios {
        let scenario = Scenario {
            triggers: s.triggers.clone(),
            ..base.clone()
        };
        triggers::check(&scenario, &knowledge, &mut diags);
    }
    let names: std::collections::BTreeSet<&str> = knowledge
        .agent_actions
        .iter()
        .map(|a| a.split('(').next().unwrap_or(""))
        .collect();
    for (action, (_, span)) in &spec.costs {
        if !names.contains(action.as_str()) {
            diags.push(Diagnostic::error(
                *span,
                format!("'{action}' names no action of the agent"),
            ));
        }
    }
    if diags.has_errors() {
        return Err(Error::Input(Box::new((sources, diags))));
    }
    let trials = Trials::new(&spec, &knowledge, choices, base)?;
    Ok(trials.run(options, progress))
}

/// The scenario every run starts from: the specification's domain, goal and bounds.
fn template(spec: &Spec) -> Scenario {
    Scenario {
        file: spec.file,
        name: spec.name.clone(),
        domain: spec.domain.clone(),
        domain_span: spec.domain_span,
        // A specification names no sensor model: the domain's own (X.sensors.lp beside
        // X.al), or every fluent with a warning.
        sensors: SensorsRef::Default,
        sensors_span: spec.domain_span,
        world_span: spec.domain_span,
        agent_span: spec.domain_span,
        max_len: spec.max_len,
        max_steps: spec.max_steps,
        holds: Vec::new(),
        goal: spec.goal.clone(),
        told: Vec::new(),
        events: Vec::new(),
        reports: Vec::new(),
        requests: Vec::new(),
        goals: Vec::new(),
        triggers: Vec::new(),
        seed: 0,
        controller: Controller::Ati,
    }
}

/// What a job gives back: its trial's initial state and the run's measurements.
type JobResult = (Vec<String>, Metrics);

/// The trials of a specification, ready to run.
struct Trials<'a> {
    spec: &'a Spec,
    knowledge: &'a Knowledge,
    choices: Choices,
    base: Scenario,
    /// The states of the choices, if a scenario enumerates them.
    all: Vec<Vec<String>>,
    /// The number of trials of each scenario.
    counts: Vec<u32>,
}

impl<'a> Trials<'a> {
    fn new(
        spec: &'a Spec,
        knowledge: &'a Knowledge,
        choices: Choices,
        base: Scenario,
    ) -> Result<Trials<'a>, Error> {
        let all = if spec.scenarios.iter().any(|s| s.initial == Initial::All) {
            states::all(&choices, knowledge)?
        } else {
            Vec::new()
        };
        let counts = spec
            .scenarios
            .iter()
            .map(|s| match s.initial {
                Initial::All => all.len() as u32,
                Initial::Sample(n) => n,
            })
            .collect();
        Ok(Trials {
            spec,
            knowledge,
            choices,
            base,
            all,
            counts,
        })
    }

    /// The key of trial `t` of scenario `s`: what its streams derive from.
    fn key(s: usize, t: u32) -> u64 {
        ((s as u64) << 32) | u64::from(t)
    }

    /// The initial state of trial `t` of scenario `s`.
    fn initial(&self, s: usize, t: u32) -> Result<Option<Vec<String>>, Error> {
        match self.spec.scenarios[s].initial {
            Initial::All => Ok(Some(self.all[t as usize].clone())),
            Initial::Sample(_) => {
                if self.choices.count() == 0 {
                    return Ok(None);
                }
                let mut rng = Rng::derive(self.spec.seed, Self::key(s, t));
                states::sample(&self.choices, self.knowledge, &mut rng)
            }
        }
    }

    /// Runs trial `t` of scenario `s` with controller `c`.
    fn run_one(&self, s: usize, t: u32, c: Controller, config: &Config) -> JobResult {
        let stopped = |why: String| Metrics {
            goal_reached: false,
            plans: 0,
            reasoning_calls: 0,
            reasoning_ms: 0.0,
            exec_units: 0,
            exec_steps: 0,
            steps: 0,
            outcome: format!("stopped: {why}"),
            events: Vec::new(),
        };
        let initial = match self.initial(s, t) {
            Ok(Some(i)) => i,
            Ok(None) => return (Vec::new(), stopped("no initial state found".into())),
            Err(e) => return (Vec::new(), stopped(e.to_string())),
        };
        let item = |text: String| Item {
            text,
            span: Span::new(self.spec.file, 0, 0),
        };
        let told = self
            .knowledge
            .fluents
            .iter()
            .map(|f| {
                let sign = if initial.contains(f) { "" } else { "-" };
                item(format!("{sign}{f}"))
            })
            .collect();
        // The interference's draws: a stream of its own, the same for both controllers.
        let seed = Rng::derive(self.spec.seed ^ 0x7472_6967_6765_7273, Self::key(s, t)).next_u64();
        let scenario = Scenario {
            name: format!("{} #{t}", self.spec.scenarios[s].name),
            holds: initial.iter().cloned().map(item).collect(),
            told,
            triggers: self.spec.scenarios[s].triggers.clone(),
            seed,
            controller: c,
            ..self.base.clone()
        };
        let config = Config {
            controller: Some(c),
            ..config.clone()
        };
        let costs = self
            .spec
            .costs
            .iter()
            .map(|(k, (v, _))| (k.clone(), *v))
            .collect();
        let m = match crate::run_compiled(&scenario, self.knowledge, &config) {
            Ok(trace) => metrics::measure(&trace, self.knowledge, &costs, None),
            Err(Error::Stopped { trace, error, .. }) => {
                metrics::measure(&trace, self.knowledge, &costs, Some(&error.to_string()))
            }
            Err(e) => stopped(e.to_string()),
        };
        (initial, m)
    }

    /// Runs every trial with every controller on `options.threads` threads.
    fn run(&self, options: &Options, progress: &(dyn Fn(usize, usize) + Sync)) -> Results {
        let controllers = &self.spec.controllers;
        let mut jobs = Vec::new();
        for (s, &n) in self.counts.iter().enumerate() {
            for t in 0..n {
                for &c in controllers {
                    jobs.push((s, t, c));
                }
            }
        }
        let threads = match options.threads {
            0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
            n => n,
        }
        .min(jobs.len().max(1));
        let next = AtomicUsize::new(0);
        let done = AtomicUsize::new(0);
        let results: Vec<Mutex<Option<JobResult>>> =
            jobs.iter().map(|_| Mutex::new(None)).collect();
        std::thread::scope(|scope| {
            for _ in 0..threads {
                scope.spawn(|| {
                    loop {
                        let j = next.fetch_add(1, Ordering::Relaxed);
                        let Some(&(s, t, c)) = jobs.get(j) else { break };
                        let r = self.run_one(s, t, c, &options.config);
                        *results[j].lock().unwrap_or_else(|p| p.into_inner()) = Some(r);
                        let d = done.fetch_add(1, Ordering::Relaxed) + 1;
                        progress(d, jobs.len());
                    }
                });
            }
        });
        let mut results = results
            .into_iter()
            .map(|m| m.into_inner().unwrap_or_else(|p| p.into_inner()));
        let mut scenarios = Vec::new();
        for (s, &n) in self.counts.iter().enumerate() {
            let sc = &self.spec.scenarios[s];
            let mut trials = Vec::new();
            for t in 0..n {
                let mut initial = Vec::new();
                let mut runs = Vec::new();
                for _ in controllers {
                    let (i, m) = results.next().flatten().expect("every job ran");
                    initial = i;
                    runs.push(m);
                }
                trials.push(TrialResult {
                    index: t,
                    initial,
                    runs,
                });
            }
            scenarios.push(ScenarioResult {
                name: sc.name.clone(),
                about: sc.about.clone(),
                trials,
            });
        }
        Results {
            name: self.spec.name.clone(),
            controllers: controllers.clone(),
            seconds_per_unit: self.spec.seconds_per_unit,
            scenarios,
        }
    }
}
