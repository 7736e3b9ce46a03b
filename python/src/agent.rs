//! `aspire.agent`: the intentional agent's scenario runs, with the trace as Python data.
//!
//! A run reads a scenario (a file, text, or one of the six built-in scenarios of the
//! seed), runs the AIA control loop to its end (`aspire_agent`), and returns the trace
//! as a dictionary of plain values: the steps (actor, action, observations, diagnosis,
//! beliefs, plan, events), the outcome, the final state, whether the goal was reached.
//! The files a scenario names are read relative to its directory. A scenario that does
//! not load is a `RuntimeError` with the messages; a run that stopped on an error is a
//! `RuntimeError` whose `trace` attribute holds the steps played before it.

use aspire_agent::{Actor, Config, Outcome, Trace};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::Path;

/// The reasoner's options: incremental (the default) or one-shot.
fn config(incremental: bool) -> Config {
    if incremental {
        Config::default()
    } else {
        Config::one_shot()
    }
}

/// The trace as a dictionary.
fn trace<'py>(py: Python<'py>, t: &Trace) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("name", &t.name)?;
    d.set_item(
        "outcome",
        match t.outcome {
            Outcome::Finished => "finished",
            Outcome::OutOfSteps => "out_of_steps",
            Outcome::Stopped => "stopped",
        },
    )?;
    d.set_item("goal_reached", t.goal_reached)?;
    d.set_item("final_state", &t.final_state)?;
    d.set_item("agent_actions", t.agent_actions())?;
    let mut steps = Vec::with_capacity(t.steps.len());
    for s in &t.steps {
        let step = PyDict::new(py);
        step.set_item("step", s.step)?;
        step.set_item(
            "actor",
            match s.actor {
                Actor::Agent => "agent",
                Actor::Controller => "controller",
                Actor::Idle => "idle",
            },
        )?;
        step.set_item("action", &s.action)?;
        step.set_item("happened", s.happened)?;
        step.set_item("observed", &s.observed)?;
        step.set_item("diagnosis", &s.diagnosis)?;
        step.set_item("beliefs", &s.beliefs)?;
        step.set_item("plan", &s.plan)?;
        step.set_item("events", &s.events)?;
        step.set_item("note", &s.note)?;
        steps.push(step);
    }
    d.set_item("steps", steps)?;
    Ok(d)
}

/// The result of a run: the trace, or the error (with the trace so far, if the run
/// had started).
fn result<'py>(
    py: Python<'py>,
    run: Result<Trace, aspire_agent::Error>,
) -> PyResult<Bound<'py, PyDict>> {
    match run {
        Ok(t) => trace(py, &t),
        Err(e) => {
            let err = PyRuntimeError::new_err(e.to_string());
            if let Some(t) = e.trace() {
                err.value(py).setattr("trace", trace(py, t)?)?;
            }
            Err(err)
        }
    }
}

/// Runs the scenario file at `path` (its domain files relative to its directory).
#[pyfunction]
#[pyo3(signature = (path, incremental = true))]
fn agent_run<'py>(py: Python<'py>, path: &str, incremental: bool) -> PyResult<Bound<'py, PyDict>> {
    let bytes = std::fs::read(path)
        .map_err(|e| PyRuntimeError::new_err(format!("{path}: file could not be opened: {e}")))?;
    let dir = Path::new(path).parent().unwrap_or(Path::new("."));
    let read = |p: &Path| std::fs::read(p);
    let config = config(incremental);
    let run = py.detach(|| aspire_agent::run_bytes(path, bytes, dir, &read, &config));
    result(py, run)
}

/// Runs a scenario given as text (named `name`, its files relative to `directory`).
#[pyfunction]
#[pyo3(signature = (text, name = "<string>", directory = ".", incremental = true))]
fn agent_run_text<'py>(
    py: Python<'py>,
    text: &str,
    name: &str,
    directory: &str,
    incremental: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let read = |p: &Path| std::fs::read(p);
    let config = config(incremental);
    let run =
        py.detach(|| aspire_agent::run_text(name, text, Path::new(directory), &read, &config));
    result(py, run)
}

/// The names of the built-in scenarios, in order.
#[pyfunction]
fn agent_scenarios() -> Vec<&'static str> {
    aspire_agent::BUILTIN_SCENARIOS
        .iter()
        .map(|(name, _)| *name)
        .collect()
}

/// Runs built-in scenario `index` (0-based).
#[pyfunction]
#[pyo3(signature = (index, incremental = true))]
fn agent_run_builtin<'py>(
    py: Python<'py>,
    index: usize,
    incremental: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let count = aspire_agent::BUILTIN_SCENARIOS.len();
    if index >= count {
        return Err(pyo3::exceptions::PyIndexError::new_err(format!(
            "there are {count} built-in scenarios (0..{count})"
        )));
    }
    let config = config(incremental);
    let run = py.detach(|| aspire_agent::run_builtin(index, &config));
    result(py, run)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(agent_run, m)?)?;
    m.add_function(wrap_pyfunction!(agent_run_text, m)?)?;
    m.add_function(wrap_pyfunction!(agent_scenarios, m)?)?;
    m.add_function(wrap_pyfunction!(agent_run_builtin, m)?)?;
    Ok(())
}
