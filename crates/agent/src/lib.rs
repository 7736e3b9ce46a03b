//! The intentional agent: the AIA control loop of the Theory of Intentions, run step by
//! step, in-process, on the aspire engine.
//!
//! A run, in the order its values pass through the modules:
//!
//! - [`scenario`]: the scenario file (world, goal, scripted events, reports, requests);
//! - [`domain`]: the compiled knowledge — the mind (AL domain + TI + goal + AIA rules)
//!   and the world (the physical domain + the sensor model, [`sensors`]), the scenario
//!   checked against their signatures ([`signature`]);
//! - [`initial`]: the checks of step 0 (the initial state against the state
//!   constraints, functional fluents without a value, fluents the agent does not know);
//! - [`control_loop`]: observe, interpret, intend, attempt, record, until `finish`
//!   (or, for a run that serves a queue of goals, until the last goal ends, each goal an
//!   episode whose history is folded into the agent's beliefs when it ends, [`fold`]),
//!   with
//!   - [`world`]: the world simulator, its transitions computed by the engine;
//!   - [`triggers`]: exogenous events that happen when a [`condition`] on the
//!     world's state and the agent's attempted action holds, drawn from a seeded
//!     [`rng`];
//!   - [`history`]: `obs`, `hpd`, `attempt` and the recorded activities, as symbols,
//!     handed to the reasoner as ground facts;
//!   - [`reasoner`]: one reasoning step (diagnosis and intended action in one optimal
//!     call), by [`one_shot`] (the whole program grounded at every step) or
//!     [`incremental`] (one engine session per run, each step grounding what is new;
//!     the default);
//! - [`stepper`]: the same loop with the world taken out — an [`stepper::Agent`] that
//!   its caller (a robot's control node) feeds observations and asks for the next
//!   action;
//! - [`tp`]: the traditional planner, the baseline of the trials: plan, execute,
//!   replan only when an action fails (`controller = "tp"`);
//! - [`trace`]: the trace (each step's actions, observations, diagnosis, beliefs and
//!   measurements), readable and as JSON lines;
//! - [`terms`]: ground terms across the symbol tables of the run, the world and the
//!   reasoner.
//!
//! The agent does no IO: a scenario comes as text, and the files it names (a domain
//! file and its sensor model, relative to the scenario's directory) are read by the
//! caller's [`ReadFile`]. Errors are [`Error`]s; warnings about the scenario and its
//! domain come with the trace ([`Trace::warnings`]).
//!
//! # Example
//! ```
//! use aspire_agent::{Config, run_builtin};
//! let trace = run_builtin(0, &Config::default()).expect("scenario 1 runs");
//! assert_eq!(trace.agent_actions(), [
//!     "start(1)", "move(rob1,kitchen)", "move(rob1,library)",
//!     "pickup(rob1,book1)", "move(rob1,kitchen)", "finish",
//! ]);
//! ```

pub mod condition;
pub mod control_loop;
pub mod corridor;
pub mod domain;
mod error;
pub mod fold;
pub mod history;
pub mod incremental;
pub mod initial;
pub mod item;
pub mod one_shot;
pub mod reasoner;
pub mod rng;
pub mod scenario;
pub mod sensors;
pub mod signature;
pub mod stepper;
pub mod terms;
pub mod tp;
pub mod trace;
pub mod trials;
pub mod trigger;
pub mod triggers;
pub mod world;

pub use error::{Error, WorldFailure};
pub use reasoner::Config;
pub use scenario::{Controller, ReadFile, no_files};
pub use trace::{Actor, GoalRecord, Outcome, StepStats, Trace, TraceStep, Warning};

use aspire_base::{Diagnostics, SourceMap};
use std::path::Path;

/// The six scenarios of the seed, built into the binary: `(file name, text)`.
pub const BUILTIN_SCENARIOS: [(&str, &str); 6] = [
    (
        "domain/scenarios/1-planning.toml",
        include_str!("../../../domain/scenarios/1-planning.toml"),
    ),
    (
        "domain/scenarios/2-unexpected-achievement.toml",
        include_str!("../../../domain/scenarios/2-unexpected-achievement.toml"),
    ),
    (
        "domain/scenarios/3-replanning.toml",
        include_str!("../../../domain/scenarios/3-replanning.toml"),
    ),
    (
        "domain/scenarios/4-abandon.toml",
        include_str!("../../../domain/scenarios/4-abandon.toml"),
    ),
    (
        "domain/scenarios/5-failure-diagnosis.toml",
        include_str!("../../../domain/scenarios/5-failure-diagnosis.toml"),
    ),
    (
        "domain/scenarios/6-goal-failure.toml",
        include_str!("../../../domain/scenarios/6-goal-failure.toml"),
    ),
];

/// Runs the scenario in `text` (named `name`, for messages); a domain path in it is
/// relative to `dir`, and `read` reads the domain's files.
pub fn run_text(
    name: &str,
    text: &str,
    dir: &Path,
    read: ReadFile<'_>,
    config: &Config,
) -> Result<Trace, Error> {
    run(name, text, dir, None, read, config, &mut |_| {}, true)
}

/// [`run_bytes`] for a long run: `on_step` sees each step as it is played, and with
/// `keep` false the trace keeps no steps (its memory does not grow with the run).
pub fn run_bytes_streaming(
    name: &str,
    bytes: Vec<u8>,
    dir: &Path,
    read: ReadFile<'_>,
    config: &Config,
    on_step: &mut dyn FnMut(&TraceStep),
    keep: bool,
) -> Result<Trace, Error> {
    match aspire_base::decode_utf8(bytes) {
        Ok(text) => run(name, &text, dir, None, read, config, on_step, keep),
        Err(bad) => {
            let mut sources = SourceMap::new();
            let mut diags = Diagnostics::new();
            diags.push(bad.report(&mut sources, name));
            Err(Error::Input(Box::new((sources, diags))))
        }
    }
}

/// Runs the scenario file read as `bytes` (named `name`): [`run_text`] once the bytes
/// are decoded; text that is not UTF-8 is an error at its line and column.
pub fn run_bytes(
    name: &str,
    bytes: Vec<u8>,
    dir: &Path,
    read: ReadFile<'_>,
    config: &Config,
) -> Result<Trace, Error> {
    match aspire_base::decode_utf8(bytes) {
        Ok(text) => run_text(name, &text, dir, read, config),
        Err(bad) => {
            let mut sources = SourceMap::new();
            let mut diags = Diagnostics::new();
            diags.push(bad.report(&mut sources, name));
            Err(Error::Input(Box::new((sources, diags))))
        }
    }
}

/// Runs the scenario in `text` against a domain given in memory (it replaces the
/// scenario's `domain` field).
pub fn run_text_with_domain(
    name: &str,
    text: &str,
    domain: scenario::DomainRef,
    config: &Config,
) -> Result<Trace, Error> {
    run(
        name,
        text,
        Path::new("."),
        Some(domain),
        &no_files,
        config,
        &mut |_| {},
        true,
    )
}

/// Runs built-in scenario `i` (0-based) of [`BUILTIN_SCENARIOS`].
pub fn run_builtin(i: usize, config: &Config) -> Result<Trace, Error> {
    let (name, text) = BUILTIN_SCENARIOS[i];
    run_text(name, text, Path::new("domain/scenarios"), &no_files, config)
}

/// Reads the scenario, compiles its knowledge (with `domain` in place of the
/// scenario's, if given) and the minds of its goal requests, and runs it.
#[expect(
    clippy::too_many_arguments,
    reason = "the scenario, where its files are, and how the run reports"
)]
fn run(
    name: &str,
    text: &str,
    dir: &Path,
    domain: Option<scenario::DomainRef>,
    read: ReadFile<'_>,
    config: &Config,
    on_step: &mut dyn FnMut(&TraceStep),
    keep: bool,
) -> Result<Trace, Error> {
    let mut sources = SourceMap::new();
    let file = sources.add(name, text);
    let mut diags = Diagnostics::new();
    let scenario = scenario::parse_scenario(&sources, file, dir, &mut diags);
    let mut scenario = match scenario {
        Some(s) if !diags.has_errors() => s,
        _ => return Err(Error::Input(Box::new((sources, diags)))),
    };
    if let Some(d) = domain {
        scenario.domain = d;
    }
    let mut knowledge = match domain::compile(&scenario, &mut sources, read) {
        Ok(k) => k,
        Err(d) => return Err(Error::Input(Box::new((sources, d)))),
    };
    let mut diags = std::mem::take(&mut knowledge.warnings);
    // The mind of each requested goal, compiled once per goal: the scenario with that
    // goal (its errors point at the request's items; its warnings are the scenario's).
    let mut minds = control_loop::Minds::new();
    for g in &scenario.goals {
        let key = control_loop::goal_key(&g.goal);
        if minds.contains_key(&key) || g.goal.is_empty() {
            continue;
        }
        let mut with_goal = scenario.clone();
        with_goal.goal = g.goal.clone();
        match domain::compile(&with_goal, &mut sources, read) {
            Ok(k) => {
                minds.insert(key, k);
            }
            Err(d) => return Err(Error::Input(Box::new((sources, d)))),
        }
    }
    triggers::check(&scenario, &knowledge, &mut diags);
    if diags.has_errors() {
        return Err(Error::Input(Box::new((sources, diags))));
    }
    initial::check(&scenario, &knowledge, &mut diags)?;
    if diags.has_errors() {
        return Err(Error::Input(Box::new((sources, diags))));
    }
    let warnings: Vec<Warning> = diags
        .iter()
        .map(|d| Warning {
            text: d.render(&sources),
            line: d.render_plain(&sources).trim_end().to_string(),
        })
        .collect();
    let played = match config.controller.unwrap_or(scenario.controller) {
        scenario::Controller::Ati => {
            control_loop::run_streaming(&scenario, &knowledge, &minds, config, on_step, keep)
        }
        // The planner keeps its steps: they are handed on as the agent's are.
        scenario::Controller::Tp => {
            let mut hand_on = |t: &mut Trace| {
                t.steps.iter().for_each(&mut *on_step);
                if !keep {
                    t.steps.clear();
                }
            };
            with_trace(run_compiled(&scenario, &knowledge, config), &mut hand_on)
        }
    };
    with_trace(played, |t| t.warnings = warnings)
}

/// Applies `f` to the trace of a run, whether it ended or stopped with an error.
fn with_trace(played: Result<Trace, Error>, f: impl FnOnce(&mut Trace)) -> Result<Trace, Error> {
    match played {
        Ok(mut t) => {
            f(&mut t);
            Ok(t)
        }
        Err(Error::Stopped {
            step,
            mut trace,
            error,
        }) => {
            f(&mut trace);
            Err(Error::Stopped { step, trace, error })
        }
        Err(e) => Err(e),
    }
}

/// Runs a scenario whose knowledge is compiled, by the controller `config` names or
/// else the scenario's: the intentional agent ([`control_loop`]) or the traditional
/// planner ([`tp`]).
pub fn run_compiled(
    scenario: &scenario::Scenario,
    knowledge: &domain::Knowledge,
    config: &Config,
) -> Result<Trace, Error> {
    match config.controller.unwrap_or(scenario.controller) {
        scenario::Controller::Ati => control_loop::run_with(scenario, knowledge, config),
        scenario::Controller::Tp if !scenario.goals.is_empty() => Err(Error::Usage(
            "goal requests are served by the intentional agent (controller = \"ati\"); the traditional planner pursues one goal".to_string(),
        )),
        scenario::Controller::Tp => tp::run(scenario, knowledge),
    }
}
