//! `aspire._aspire`: clingo's Python API (5.x, the common part) over aspire's engine.
//!
//! A script written for clingo runs with `import aspire as clingo`: the classes and
//! functions keep clingo's names, arguments and semantics (`Control`, `Symbol` and its
//! constructors, `Model`, `SolveHandle`, `SolveResult`, `SymbolicAtoms`, `Backend`,
//! the enums). What aspire does not have (propagators, theory atoms, `@`-functions
//! calling Python, background solving) is a `RuntimeError` that names it, never a
//! silently different result. The Python package `aspire` (beside this crate) re-exports
//! this module and adds clingo's submodule names.
//!
//! - `symbol`: symbols over one process-wide table, translated to and from each
//!   control's;
//! - `control`: `Control`, the engine's control in a lock;
//! - `solving`: solve calls, models and handles;
//! - `atoms`, `backend`, `config`, `stats`: the rest of `Control`'s surface;
//! - `agent`: the intentional agent's scenario runs; `stepped`: the agent stepped by
//!   a Python program.

mod agent;
mod atoms;
mod backend;
mod config;
mod control;
mod solving;
mod stats;
mod stepped;
mod symbol;

use pyo3::prelude::*;

/// clingo's `MessageCode` of a diagnostic text (for a `logger`).
pub(crate) fn message_code(py: Python<'_>, text: &str) -> Py<PyAny> {
    // The values of clingo's `MessageCode`.
    let code = if text.contains("atom does not occur") {
        2
    } else if text.contains("operation undefined") {
        0
    } else if text.contains("already included") {
        3
    } else if text.contains("error") {
        1
    } else {
        6
    };
    support(py, "MessageCode", code).unwrap_or_else(|_| py.None())
}

static SUPPORT: pyo3::sync::PyOnceLock<Py<PyModule>> = pyo3::sync::PyOnceLock::new();

/// `aspire._support.<class>(value)`: a member of one of clingo's enumerations (defined
/// in Python, as clingo's are), or a `SymbolSequence` of a list.
pub(crate) fn support<'py, A>(py: Python<'py>, class: &str, value: A) -> PyResult<Py<PyAny>>
where
    A: pyo3::IntoPyObject<'py>,
{
    let module = match SUPPORT.get(py) {
        Some(m) => m.bind(py).clone(),
        None => {
            let m = py.import("aspire._support")?;
            let _ = SUPPORT.set(py, m.clone().unbind());
            m
        }
    };
    Ok(module.getattr(class)?.call1((value,))?.unbind())
}

/// The clingo API version whose names and semantics the module follows.
#[pyfunction]
fn version() -> (u32, u32, u32) {
    (5, 8, 3)
}

#[pymodule]
fn _aspire(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<symbol::Symbol>()?;
    m.add_function(wrap_pyfunction!(symbol::function, m)?)?;
    m.add_function(wrap_pyfunction!(symbol::tuple, m)?)?;
    m.add_function(wrap_pyfunction!(symbol::number, m)?)?;
    m.add_function(wrap_pyfunction!(symbol::string, m)?)?;
    m.add_function(wrap_pyfunction!(symbol::parse_term, m)?)?;
    m.add("Infimum", symbol::Symbol::new(aspire_engine::Symbol::INF))?;
    m.add("Supremum", symbol::Symbol::new(aspire_engine::Symbol::SUP))?;
    m.add_class::<control::Control>()?;
    m.add_class::<config::Configuration>()?;
    m.add_class::<solving::Model>()?;
    m.add_class::<solving::SolveHandle>()?;
    m.add_class::<solving::SolveResult>()?;
    m.add_class::<atoms::SymbolicAtoms>()?;
    m.add_class::<atoms::SymbolicAtom>()?;
    m.add_class::<backend::Backend>()?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    agent::register(m)?;
    stepped::register(m)?;
    Ok(())
}
