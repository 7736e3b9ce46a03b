//! The intentional agent: the AIA control loop of the Theory of Intentions, run step by
//! step, in-process, on the aspire engine.
//!
//! - [`scenario`]: scenario files (world, goal, scripted events, reports, requests);
//! - [`domain`]: the compiled knowledge — the mind (AL domain + TI + goal + AIA rules)
//!   and the world (the physical domain + the sensor model);
//! - [`world`]: the world simulator, its transitions computed by the engine;
//! - [`history`]: `obs`, `hpd`, `attempt` and the recorded activities;
//! - [`reason`]: one reasoning step (diagnosis and intended action in one optimal call);
//! - [`control_loop`]: observe, interpret, intend, attempt, record, until `finish`;
//! - [`trace`]: readable and JSON traces.
//!
//! # Example
//! ```
//! let trace = aspire_agent::run_builtin(0).expect("scenario 1 runs");
//! assert_eq!(trace.agent_actions(), [
//!     "start(1)", "move(rob1,kitchen)", "move(rob1,library)",
//!     "pickup(rob1,book1)", "move(rob1,kitchen)", "finish",
//! ]);
//! ```

pub mod control_loop;
pub mod corridor;
pub mod domain;
pub mod history;
pub mod parts;
pub mod reason;
pub mod scenario;
pub mod session;
pub mod trace;
pub mod unread;
pub mod world;

pub use control_loop::{Actor, Outcome, Trace, TraceStep};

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

/// Why a run could not start or went wrong.
#[derive(Debug)]
pub enum Error {
    /// Problems in the scenario or domain files, with their sources for rendering.
    Input(Box<(SourceMap, Diagnostics)>),
    /// The scenario file could not be read.
    Io(String),
    /// A failure while running (a program the engine rejected, an inconsistent world).
    Run(String),
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Input(b) => f.write_str(&b.1.render(&b.0)),
            Error::Io(m) | Error::Run(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for Error {}

/// Runs the scenario in `text` (named `name`; a domain path is relative to `dir`).
pub fn run_text(name: &str, text: &str, dir: &Path) -> Result<Trace, Error> {
    run_text_with(name, text, dir, &session::Config::default())
}

/// [`run_text`] with the reasoner's options (for instance one-shot reasoning).
pub fn run_text_with(
    name: &str,
    text: &str,
    dir: &Path,
    config: &session::Config,
) -> Result<Trace, Error> {
    let mut sources = SourceMap::new();
    let file = sources.add(name, text);
    let mut diags = Diagnostics::new();
    let scenario = scenario::parse_scenario(&sources, file, dir, &mut diags);
    let scenario = match scenario {
        Some(s) if !diags.has_errors() => s,
        _ => return Err(Error::Input(Box::new((sources, diags)))),
    };
    let knowledge = match domain::compile(&scenario, &mut sources) {
        Ok(k) => k,
        Err(d) => return Err(Error::Input(Box::new((sources, d)))),
    };
    control_loop::run_with(&scenario, &knowledge, config).map_err(Error::Run)
}

/// Runs the scenario in `text` against a domain given in memory (it replaces the
/// scenario's `domain` field).
pub fn run_text_with_domain(
    name: &str,
    text: &str,
    domain: scenario::DomainRef,
) -> Result<Trace, Error> {
    run_text_with_domain_and(name, text, domain, &session::Config::default())
}

/// [`run_text_with_domain`] with the reasoner's options.
pub fn run_text_with_domain_and(
    name: &str,
    text: &str,
    domain: scenario::DomainRef,
    config: &session::Config,
) -> Result<Trace, Error> {
    let mut sources = SourceMap::new();
    let file = sources.add(name, text);
    let mut diags = Diagnostics::new();
    let scenario = scenario::parse_scenario(&sources, file, Path::new("."), &mut diags);
    let mut scenario = match scenario {
        Some(s) if !diags.has_errors() => s,
        _ => return Err(Error::Input(Box::new((sources, diags)))),
    };
    scenario.domain = domain;
    let knowledge = match domain::compile(&scenario, &mut sources) {
        Ok(k) => k,
        Err(d) => return Err(Error::Input(Box::new((sources, d)))),
    };
    control_loop::run_with(&scenario, &knowledge, config).map_err(Error::Run)
}

/// Runs a scenario file.
pub fn run_file(path: &Path) -> Result<Trace, Error> {
    let bytes = std::fs::read(path).map_err(|e| {
        Error::Io(format!(
            "{}: the scenario could not be read: {e}",
            path.display()
        ))
    })?;
    let name = path.display().to_string();
    let text = match aspire_base::decode_utf8(bytes) {
        Ok(text) => text,
        Err(bad) => {
            let mut sources = SourceMap::new();
            let mut diags = Diagnostics::new();
            diags.push(bad.report(&mut sources, name));
            return Err(Error::Input(Box::new((sources, diags))));
        }
    };
    let dir = path.parent().unwrap_or(Path::new("."));
    run_text(&name, &text, dir)
}

/// Runs built-in scenario `i` (0-based) of [`BUILTIN_SCENARIOS`].
pub fn run_builtin(i: usize) -> Result<Trace, Error> {
    run_builtin_with(i, &session::Config::default())
}

/// [`run_builtin`] with the reasoner's options.
pub fn run_builtin_with(i: usize, config: &session::Config) -> Result<Trace, Error> {
    let (name, text) = BUILTIN_SCENARIOS[i];
    run_text_with(name, text, Path::new("domain/scenarios"), config)
}
