//! What can go wrong in a run, as one type: bad input (with its sources, for rendering),
//! a program the engine refused, a world that cannot go on, a lost worker thread.
//!
//! Input errors are caught before the loop starts (scenario and domain files are
//! checked against the domain's signature); an error after it started stops the run
//! ([`Error::Stopped`]), which says at which step and keeps the trace so far. An [`Error::Unsplittable`] mind is not a failure of the run: the
//! agent reasons one-shot then.

use crate::trace::Trace;
use aspire_base::{Diagnostics, SourceMap};
use std::fmt;

/// Why a run could not start or went wrong.
#[derive(Debug)]
pub enum Error {
    /// Problems in the scenario or domain files, with their sources for rendering.
    Input(Box<(SourceMap, Diagnostics)>),
    /// A reasoning call at `step` failed in the engine; a grounding error comes with
    /// the engine's diagnostics, rendered.
    Reasoning {
        /// The reasoning step.
        step: u32,
        /// What the engine said.
        error: aspire_engine::Error,
        /// The rendered diagnostics of a grounding error.
        diagnostics: Option<String>,
    },
    /// Grounding the time step that reasoning step `step` adds, ahead of it, failed.
    GroundAhead {
        /// The reasoning step the time step was for.
        step: u32,
        /// What the engine said.
        error: aspire_engine::Error,
        /// The rendered diagnostics.
        diagnostics: String,
    },
    /// The incremental reasoner's second thread ended without handing its session
    /// back.
    WorkerLost {
        /// The reasoning step that waited for it.
        step: u32,
    },
    /// The split mind has no atom `current_step(step)` to switch on.
    NoGuard {
        /// The reasoning step.
        step: u32,
    },
    /// The world's program failed in the engine; a grounding error comes with the
    /// engine's diagnostics, rendered.
    WorldProgram {
        /// What the engine said.
        error: aspire_engine::Error,
        /// The rendered diagnostics of a grounding error.
        diagnostics: Option<String>,
    },
    /// The world cannot be in the state or make the transition asked for.
    World(WorldFailure),
    /// A scenario string that is not a ground term.
    NotGround {
        /// The string as written.
        text: String,
        /// Why it does not parse.
        message: String,
    },
    /// The mind does not split into parts (the agent reasons one-shot then).
    Unsplittable(String),
    /// A stepped agent ([`crate::stepper::Agent`]) was asked for something out of
    /// order, or given a name its domain does not have; its state is unchanged.
    Usage(String),
    /// A run that started stopped at `step` on `error`; `trace` has the steps played
    /// before it.
    Stopped {
        /// The step being played.
        step: u32,
        /// The trace so far (outcome [`crate::Outcome::Stopped`]).
        trace: Box<Trace>,
        /// Why it stopped.
        error: Box<Error>,
    },
}

impl Error {
    /// The trace of the steps played before a run stopped, if it started.
    pub fn trace(&self) -> Option<&Trace> {
        match self {
            Error::Stopped { trace, .. } => Some(trace),
            _ => None,
        }
    }
}

/// How the simulated world failed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum WorldFailure {
    /// The initial state violates the domain's state constraints.
    InitialState,
    /// The current state has no answer set (sensing or checking executability).
    State,
    /// The sensor model senses a term that is not a physical inertial fluent.
    SensedNonFluent(String),
    /// The physical actions of a step lead to no next state, even without the agent's
    /// (the exogenous actions among themselves contradict the domain).
    NoNextState {
        /// The agent's physical actions of the step, which fail when the others clash
        /// with them.
        agent: Vec<String>,
        /// The step's exogenous actions that are executable.
        exogenous: Vec<String>,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Input(b) => f.write_str(&b.1.render(&b.0)),
            Error::Reasoning {
                step,
                error,
                diagnostics,
            } => {
                write!(f, "reasoning at step {step}: {error}")?;
                match diagnostics {
                    Some(d) => write!(f, "\n{d}"),
                    None => Ok(()),
                }
            }
            Error::GroundAhead {
                step,
                error,
                diagnostics,
            } => write!(f, "grounding ahead of step {step}: {error}\n{diagnostics}"),
            Error::WorkerLost { step } => {
                write!(f, "reasoning at step {step}: the session's thread failed")
            }
            Error::NoGuard { step } => write!(
                f,
                "reasoning at step {step}: current_step({step}) has no atom"
            ),
            Error::WorldProgram { error, diagnostics } => {
                write!(f, "the world program failed: {error}")?;
                match diagnostics {
                    Some(d) => write!(f, ": {d}"),
                    None => Ok(()),
                }
            }
            Error::World(w) => f.write_str(match w {
                WorldFailure::InitialState => {
                    "the world's initial state violates the domain's state constraints"
                }
                WorldFailure::State => "the world's state is inconsistent",
                WorldFailure::SensedNonFluent(t) => {
                    return write!(
                        f,
                        "the sensor model senses `{t}`, which is not a physical inertial fluent of the domain"
                    );
                }
                WorldFailure::NoNextState { agent, exogenous } => {
                    write!(
                        f,
                        "the world has no next state for the exogenous actions {}",
                        exogenous.join(", ")
                    )?;
                    if !agent.is_empty() {
                        write!(f, ", with the agent's {} or without", agent.join(", "))?;
                    }
                    return Ok(());
                }
            }),
            Error::NotGround { text, message } => {
                write!(f, "'{text}' is not a ground term: {message}")
            }
            Error::Unsplittable(why) => f.write_str(why),
            Error::Usage(why) => f.write_str(why),
            Error::Stopped { step, error, .. } => write!(f, "step {step}: {error}"),
        }
    }
}

impl std::error::Error for Error {}
