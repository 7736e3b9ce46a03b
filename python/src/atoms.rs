//! `Control.symbolic_atoms`: the ground atoms by name, with literals, facts and
//! externals (clingo's `SymbolicAtoms`), over the engine's `SymbolicAtoms`.
//!
//! Iterating or selecting by signature takes a snapshot of the atoms at that moment (a
//! list), so that a loop body may ground or solve without invalidating the loop.

use crate::control::Control;
use crate::symbol::Symbol;
use pyo3::prelude::*;
use pyo3::types::PyList;

/// clingo's `SymbolicAtom`.
#[pyclass(module = "aspire", frozen)]
pub struct SymbolicAtom {
    /// The atom's name.
    #[pyo3(get)]
    symbol: Symbol,
    /// The atom's literal.
    #[pyo3(get)]
    literal: i64,
    /// Whether the atom is a fact.
    #[pyo3(get)]
    is_fact: bool,
    /// Whether the atom is external.
    #[pyo3(get)]
    is_external: bool,
}

#[pymethods]
impl SymbolicAtom {
    /// Whether the atom's predicate is `name/arity` (with the given sign).
    #[pyo3(signature = (name, arity, positive = true))]
    fn r#match(&self, py: Python<'_>, name: &str, arity: usize, positive: bool) -> PyResult<bool> {
        let s = Py::new(py, self.symbol)?;
        s.call_method1(py, "match", (name, arity, positive))?
            .extract(py)
    }

    fn __repr__(&self) -> String {
        format!("<aspire.SymbolicAtom literal={}>", self.literal)
    }
}

/// clingo's `SymbolicAtoms`.
#[pyclass(module = "aspire", frozen)]
pub struct SymbolicAtoms {
    pub(crate) ctl: Py<Control>,
}

impl SymbolicAtoms {
    fn collect<'py>(
        &self,
        py: Python<'py>,
        signature: Option<(&str, usize, bool)>,
    ) -> PyResult<Bound<'py, PyList>> {
        let mut state = self.ctl.get().lock();
        let atoms: Vec<_> = match signature {
            Some((name, arity, positive)) => state
                .ctl
                .symbolic_atoms()
                .by_signature(name, arity, positive)
                .collect(),
            None => state.ctl.symbolic_atoms().iter().collect(),
        };
        let out: Vec<SymbolicAtom> = atoms
            .into_iter()
            .map(|a| SymbolicAtom {
                symbol: state.python_symbol(a.symbol),
                literal: i64::from(a.literal().to_aspif()),
                is_fact: a.is_fact,
                is_external: a.is_external,
            })
            .collect();
        drop(state);
        PyList::new(py, out)
    }

    fn lookup(&self, symbol: &Symbol) -> Option<SymbolicAtom> {
        let mut state = self.ctl.get().lock();
        let local = state.local_symbol(symbol);
        let a = state.ctl.symbolic_atoms().get(local)?;
        Some(SymbolicAtom {
            symbol: *symbol,
            literal: i64::from(a.literal().to_aspif()),
            is_fact: a.is_fact,
            is_external: a.is_external,
        })
    }
}

#[pymethods]
impl SymbolicAtoms {
    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.collect(py, None)?
            .as_any()
            .try_iter()
            .map(Bound::into_any)
    }

    fn __len__(&self) -> usize {
        self.ctl.get().lock().ctl.symbolic_atoms().len()
    }

    fn __contains__(&self, symbol: Bound<'_, PyAny>) -> bool {
        symbol
            .cast::<Symbol>()
            .is_ok_and(|s| self.lookup(s.get()).is_some())
    }

    /// The atom named `symbol`, or `None`.
    fn __getitem__(&self, symbol: PyRef<'_, Symbol>) -> Option<SymbolicAtom> {
        self.lookup(&symbol)
    }

    /// The atoms of the predicate `name/arity`.
    #[pyo3(signature = (name, arity, positive = true))]
    fn by_signature<'py>(
        &self,
        py: Python<'py>,
        name: &str,
        arity: usize,
        positive: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.collect(py, Some((name, arity, positive)))?
            .as_any()
            .try_iter()
            .map(Bound::into_any)
    }

    /// The predicates `(name, arity, positive)` of the atoms.
    #[getter]
    fn signatures(&self) -> Vec<(String, usize, bool)> {
        self.ctl.get().lock().ctl.symbolic_atoms().signatures()
    }
}
