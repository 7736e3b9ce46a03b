//! `aspire.agent.Agent`: the intentional agent stepped by a Python program (a robot's
//! control node), over `aspire_agent::stepper::Agent`.
//!
//! The agent is made from a domain and a goal (written, for the scenario reader, as
//! the scenario file they would be in: the agent's errors point into that text, named
//! `Agent(...)`) or from a scenario file, whose world, events and requests are then the
//! caller's to play. Each method is the Rust agent's; an intention comes back as a
//! dictionary of plain values. Reasoning releases the GIL. Every error, a call out of
//! order included, is a `RuntimeError` with the agent's message, and leaves the agent
//! as it was.

use aspire_agent::Config;
use aspire_agent::stepper::{Agent as Stepped, Intention};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::Path;
use std::sync::{Mutex, MutexGuard};

fn error(e: aspire_agent::Error) -> PyErr {
    PyRuntimeError::new_err(e.to_string())
}

/// A TOML basic string.
fn quoted(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn list(items: &[String]) -> String {
    let items: Vec<String> = items.iter().map(|s| quoted(s)).collect();
    format!("[{}]", items.join(", "))
}

/// The scenario text of an agent made from its parts (the world is the caller's).
fn scenario_text(
    domain: &str,
    goal: &[String],
    told: &[String],
    max_len: u32,
    sensors: Option<&str>,
) -> String {
    let mut t = format!("name = \"stepped agent\"\ndomain = {}\n", quoted(domain));
    if let Some(s) = sensors {
        t.push_str(&format!("sensors = {}\n", quoted(s)));
    }
    t.push_str(&format!("max_len = {max_len}\n[world]\nholds = []\n"));
    t.push_str(&format!(
        "[agent]\ngoal = {}\ntold = {}\n",
        list(goal),
        list(told)
    ));
    t
}

/// An intention as a dictionary.
fn intention<'py>(py: Python<'py>, n: &Intention) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("step", n.step)?;
    d.set_item("action", &n.action)?;
    d.set_item("finished", n.finished)?;
    d.set_item("diagnosis", &n.diagnosis)?;
    d.set_item("beliefs", &n.beliefs)?;
    d.set_item("plan", &n.plan)?;
    d.set_item("note", &n.note)?;
    d.set_item("seconds", n.stats.latency().as_secs_f64())?;
    Ok(d)
}

/// The stepped agent (see the module documentation and `aspire/agent.py`).
#[pyclass(module = "aspire.agent", name = "Agent", frozen)]
pub struct Agent {
    agent: Mutex<Stepped>,
}

impl Agent {
    fn lock(&self) -> MutexGuard<'_, Stepped> {
        self.agent.lock().unwrap_or_else(|e| e.into_inner())
    }
}

#[pymethods]
impl Agent {
    #[new]
    #[pyo3(signature = (
        domain = "robot", goal = Vec::new(), told = Vec::new(), max_len = 8, sensors = None,
        incremental = true, scenario = None
    ))]
    // The keyword arguments of the Python constructor, one parameter each.
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        domain: &str,
        goal: Vec<String>,
        told: Vec<String>,
        max_len: u32,
        sensors: Option<&str>,
        incremental: bool,
        scenario: Option<&str>,
    ) -> PyResult<Agent> {
        let config = if incremental {
            Config::default()
        } else {
            Config::one_shot()
        };
        let read = |p: &Path| std::fs::read(p);
        let agent = match scenario {
            Some(path) => {
                let text = std::fs::read_to_string(path).map_err(|e| {
                    PyRuntimeError::new_err(format!("{path}: file could not be opened: {e}"))
                })?;
                let dir = Path::new(path).parent().unwrap_or(Path::new("."));
                py.detach(|| Stepped::from_scenario_files(path, &text, dir, &read, &config))
            }
            None => {
                let text = scenario_text(domain, &goal, &told, max_len, sensors);
                py.detach(|| {
                    Stepped::from_scenario_files(
                        "Agent(...)",
                        &text,
                        Path::new("."),
                        &read,
                        &config,
                    )
                })
            }
        };
        Ok(Agent {
            agent: Mutex::new(agent.map_err(error)?),
        })
    }

    /// The step being played.
    #[getter]
    fn step(&self) -> u32 {
        self.lock().step()
    }

    /// Whether the agent has finished.
    #[getter]
    fn finished(&self) -> bool {
        self.lock().finished()
    }

    /// Records an observation of this step.
    #[pyo3(signature = (fluent, value = true))]
    fn observe(&self, fluent: &str, value: bool) -> PyResult<()> {
        self.lock().observe(fluent, value).map_err(error)
    }

    /// Records the controller's action of this step; the next step begins.
    #[pyo3(signature = (action = "select(my_goal)"))]
    fn controller(&self, action: &str) -> PyResult<()> {
        self.lock().controller(action).map_err(error)
    }

    /// Reasons and returns the intended action of this step, attempted.
    fn next_action<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let mut guard = self.lock();
        let agent: &mut Stepped = &mut guard;
        let next = py.detach(|| agent.next_action()).map_err(error)?;
        intention(py, &next)
    }

    /// Records whether the attempted action happened; the next step begins.
    #[pyo3(signature = (happened = true))]
    fn record(&self, happened: bool) -> PyResult<()> {
        self.lock().record(happened).map_err(error)
    }

    fn __repr__(&self) -> String {
        let a = self.lock();
        format!("Agent(step={}, finished={})", a.step(), a.finished())
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Agent>()
}
