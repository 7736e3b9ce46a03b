//! `Control.statistics`: the last solve call's figures as nested dictionaries, under
//! clingo's names where aspire has the same figure (`summary.models.enumerated`,
//! `solving.solvers.choices`, `problem.lp.atoms`, …). Values are floats, as clingo's.
//! Figures aspire does not compute are absent, never made up.

use crate::control::State;
use aspire_engine::Satisfiability;
use pyo3::prelude::*;
use pyo3::types::PyDict;

pub(crate) fn statistics<'py>(py: Python<'py>, state: &State) -> PyResult<Bound<'py, PyAny>> {
    let root = PyDict::new(py);
    let summary = PyDict::new(py);
    summary.set_item("call", state.calls as f64)?;
    if let Some((s, seconds)) = &state.last {
        let result = match s.result {
            Satisfiability::Sat => 1.0,
            Satisfiability::Unsat => 2.0,
            Satisfiability::Unknown => 0.0,
        };
        summary.set_item("result", result)?;
        summary.set_item("exhausted", if s.exhausted { 1.0 } else { 0.0 })?;
        summary.set_item("signal", if s.interrupted { 1.0 } else { 0.0 })?;
        let costs: Vec<f64> = s.costs.iter().map(|&c| c as f64).collect();
        summary.set_item("costs", costs)?;
        summary.set_item("concurrency", 1.0)?;
        let times = PyDict::new(py);
        times.set_item("solve", *seconds)?;
        summary.set_item("times", times)?;
        let models = PyDict::new(py);
        models.set_item("enumerated", s.models as f64)?;
        models.set_item("optimal", s.optimal_models as f64)?;
        summary.set_item("models", models)?;
    }
    root.set_item("summary", summary)?;
    if let Some(solver) = state.ctl.solver() {
        let st = solver.stats();
        let solvers = PyDict::new(py);
        solvers.set_item("choices", st.choices as f64)?;
        solvers.set_item("conflicts", st.conflicts as f64)?;
        solvers.set_item("restarts", st.restarts as f64)?;
        let extra = PyDict::new(py);
        extra.set_item("learnt_clauses", st.learnt as f64)?;
        extra.set_item("propagations", st.propagations as f64)?;
        solvers.set_item("extra", extra)?;
        let solving = PyDict::new(py);
        solving.set_item("solvers", solvers)?;
        root.set_item("solving", solving)?;
        let lp = PyDict::new(py);
        lp.set_item("atoms", st.atoms as f64)?;
        lp.set_item("bodies", st.bodies as f64)?;
        lp.set_item("rules", state.ctl.program().rules.len() as f64)?;
        let generator = PyDict::new(py);
        generator.set_item("vars", st.variables as f64)?;
        generator.set_item("constraints", st.clauses as f64)?;
        let problem = PyDict::new(py);
        problem.set_item("lp", lp)?;
        problem.set_item("generator", generator)?;
        root.set_item("problem", problem)?;
    }
    Ok(root.into_any())
}
