//! `Control.statistics`: the engine's statistics tree (`aspire_engine::Statistic`, under
//! clingo's names: `summary.models.enumerated`, `solving.solvers.choices`,
//! `problem.lp.atoms`, …) as nested dictionaries and lists of floats, as clingo's.
//! The engine owns the figures; this layer adds only what it measures itself, the
//! duration of the last solve call (`summary.times.solve`) and the number of solver
//! threads (`summary.concurrency`). Figures aspire does not compute are absent, never
//! made up.

use crate::control::State;
use aspire_engine::Statistic;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

pub(crate) fn statistics<'py>(py: Python<'py>, state: &State) -> PyResult<Bound<'py, PyAny>> {
    let root = python_node(py, &state.ctl.statistics())?;
    if let Some(seconds) = state.last_seconds
        && let Ok(summary) = root.get_item("summary")
        && let Ok(summary) = summary.cast::<PyDict>()
    {
        summary.set_item("concurrency", 1.0)?;
        let times = PyDict::new(py);
        times.set_item("solve", seconds)?;
        summary.set_item("times", times)?;
    }
    Ok(root)
}

/// One node of the tree in Python's terms: a float, a list, or a dictionary.
fn python_node<'py>(py: Python<'py>, node: &Statistic) -> PyResult<Bound<'py, PyAny>> {
    Ok(match node {
        Statistic::Value(v) => v.into_pyobject(py)?.into_any(),
        Statistic::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(python_node(py, item)?)?;
            }
            list.into_any()
        }
        Statistic::Map(children) => {
            let dict = PyDict::new(py);
            for (key, child) in children {
                dict.set_item(*key, python_node(py, child)?)?;
            }
            dict.into_any()
        }
    })
}
