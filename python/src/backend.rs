//! `Control.backend()`: ground statements over literals (clingo's `Backend`), and
//! `TruthValue`.
//!
//! The backend collects rules, weight rules, minimize statements, externals,
//! assumptions and projection atoms in a ground program of its own and hands it to
//! the control when the `with` block ends (or the backend is closed or collected).
//! Atoms come from `add_atom`, which numbers them in the control at once (a named atom
//! is declared to the grounder, see `aspire_engine::backend`). Literals are checked
//! against the atoms in use; a bad one is a `ValueError`, never a panic. What aspire's
//! solver does not have (heuristic modifiers, acyclicity edges, theory atoms) is a
//! `RuntimeError` naming it.

use crate::control::{Control, literal};
use crate::symbol::Symbol;
use aspire_engine::{Atom, AtomLit, ExternalValue, GroundProgram, WeightedLit};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use std::sync::Mutex;

/// An external's value as clingo's `TruthValue` gives it (by its value), or a `bool`
/// (`True`, `False`) or `None` (free).
pub(crate) fn truth_value(value: &Bound<'_, PyAny>) -> PyResult<ExternalValue> {
    if value.is_none() {
        return Ok(ExternalValue::Free);
    }
    if let Ok(b) = value.cast::<pyo3::types::PyBool>() {
        return Ok(if b.is_true() {
            ExternalValue::True
        } else {
            ExternalValue::False
        });
    }
    let class = value.get_type().name()?.to_string();
    if class == "TruthValue" {
        // clingo's values of `TruthValue`.
        return match value.getattr("value")?.extract::<i64>()? {
            0 => Ok(ExternalValue::Free),
            1 => Ok(ExternalValue::True),
            2 => Ok(ExternalValue::False),
            3 => Ok(ExternalValue::Release),
            v => Err(PyValueError::new_err(format!("invalid truth value {v}"))),
        };
    }
    Err(pyo3::exceptions::PyTypeError::new_err(format!(
        "a truth value is a TruthValue, a bool or None, not {class}"
    )))
}

/// clingo's `Backend`.
#[pyclass(module = "aspire", frozen)]
pub struct Backend {
    ctl: Py<Control>,
    program: Mutex<GroundProgram>,
}

impl Backend {
    pub(crate) fn new(ctl: Py<Control>) -> Backend {
        Backend {
            ctl,
            program: Mutex::new(GroundProgram::new()),
        }
    }

    fn program(&self) -> std::sync::MutexGuard<'_, GroundProgram> {
        self.program.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The number of atoms in use in the control.
    fn atoms(&self) -> u32 {
        let state = self.ctl.get().lock();
        state.ctl.program().atom_count
    }

    fn atom(&self, n: i64, atoms: u32) -> PyResult<Atom> {
        let lit = literal(n, atoms)?;
        if !lit.is_positive() {
            return Err(PyValueError::new_err(format!(
                "invalid atom {n}: atoms are positive"
            )));
        }
        Ok(lit.atom())
    }

    fn lits(&self, lits: &[i64]) -> PyResult<Vec<AtomLit>> {
        let atoms = self.atoms();
        lits.iter().map(|&n| literal(n, atoms)).collect()
    }

    fn heads(&self, head: &[i64]) -> PyResult<Vec<Atom>> {
        let atoms = self.atoms();
        head.iter().map(|&n| self.atom(n, atoms)).collect()
    }

    fn weighted(&self, lits: &[(i64, i64)]) -> PyResult<Vec<WeightedLit>> {
        let atoms = self.atoms();
        lits.iter()
            .map(|&(n, w)| Ok(WeightedLit::new(literal(n, atoms)?, w)))
            .collect()
    }

    /// Hands the statements to the control.
    fn flush(&self) -> PyResult<()> {
        let mut program = std::mem::take(&mut *self.program());
        if program.is_empty() {
            return Ok(());
        }
        let mut state = self.ctl.get().lock();
        program.atom_count = program.atom_count.max(state.ctl.program().atom_count);
        program
            .validate()
            .map_err(|e| PyRuntimeError::new_err(format!("invalid backend statements: {e}")))?;
        state.ctl.add_ground(program);
        Ok(())
    }
}

#[pymethods]
impl Backend {
    /// A new atom, named `symbol` if given (the existing atom if it has that name).
    #[pyo3(signature = (symbol = None))]
    fn add_atom(&self, symbol: Option<PyRef<'_, Symbol>>) -> PyResult<i64> {
        let mut state = self.ctl.get().lock();
        state.check_idle()?;
        let atom = match symbol {
            Some(s) => {
                let local = state.local_symbol(&s);
                state
                    .ctl
                    .declare_atom(local)
                    .map_err(|e| PyRuntimeError::new_err(e.to_string()))?
            }
            None => state.ctl.fresh_atom(),
        };
        Ok(i64::from(atom.get()))
    }

    /// `head :- body.` (a choice with `choice=True`; an integrity constraint when the
    /// head is empty).
    #[pyo3(signature = (head, body = Vec::new(), choice = false))]
    fn add_rule(&self, head: Vec<i64>, body: Vec<i64>, choice: bool) -> PyResult<()> {
        let head = self.heads(&head)?;
        let body = self.lits(&body)?;
        let mut p = self.program();
        if choice {
            p.add_choice(head, body);
        } else {
            p.add_rule(aspire_engine::Rule::disjunctive(head, body));
        }
        Ok(())
    }

    /// `head :- lower { l1 = w1 ; … }.` (weights may be negative).
    #[pyo3(signature = (head, lower, body, choice = false))]
    fn add_weight_rule(
        &self,
        head: Vec<i64>,
        lower: i64,
        body: Vec<(i64, i64)>,
        choice: bool,
    ) -> PyResult<()> {
        let head = self.heads(&head)?;
        let body = self.weighted(&body)?;
        let (bound, lits) = aspire_engine::backend::positive_weights(lower, &body);
        let kind = if choice {
            aspire_engine::HeadKind::Choice
        } else {
            aspire_engine::HeadKind::Disjunctive
        };
        self.program().add_weight_rule(kind, head, bound, lits);
        Ok(())
    }

    /// Minimise the sum of the weights of the true literals, at `priority`.
    fn add_minimize(&self, priority: i32, literals: Vec<(i64, i64)>) -> PyResult<()> {
        let lits = self.weighted(&literals)?;
        self.program().add_minimize(priority, lits);
        Ok(())
    }

    /// Makes an atom external (false unless assigned otherwise).
    #[pyo3(signature = (atom, value = None))]
    fn add_external(&self, atom: i64, value: Option<Bound<'_, PyAny>>) -> PyResult<()> {
        let value = match value {
            Some(v) => truth_value(&v)?,
            None => ExternalValue::False,
        };
        let atom = self.atom(atom, self.atoms())?;
        self.program().add_external(atom, value);
        Ok(())
    }

    /// Assumes literals in every later solve call.
    fn add_assume(&self, literals: Vec<i64>) -> PyResult<()> {
        let lits = self.lits(&literals)?;
        self.program().assumptions.extend(lits);
        Ok(())
    }

    /// Adds projection atoms.
    fn add_project(&self, atoms: Vec<i64>) -> PyResult<()> {
        let atoms = self.heads(&atoms)?;
        self.program().add_projection(atoms);
        Ok(())
    }

    /// Heuristic modifiers are not supported.
    #[pyo3(signature = (*args))]
    fn add_heuristic(&self, args: Bound<'_, pyo3::types::PyTuple>) -> PyResult<()> {
        let _ = args;
        Err(PyRuntimeError::new_err(
            "Backend.add_heuristic: heuristic modifiers are not supported by aspire's backend",
        ))
    }

    /// Acyclicity edges are not supported by the backend.
    #[pyo3(signature = (*args))]
    fn add_acyc_edge(&self, args: Bound<'_, pyo3::types::PyTuple>) -> PyResult<()> {
        let _ = args;
        Err(PyRuntimeError::new_err(
            "Backend.add_acyc_edge: acyclicity edges are not supported by aspire's backend",
        ))
    }

    /// Theory atoms are not supported.
    #[pyo3(signature = (*args))]
    fn add_theory_atom(&self, args: Bound<'_, pyo3::types::PyTuple>) -> PyResult<()> {
        let _ = args;
        Err(PyRuntimeError::new_err(
            "Backend.add_theory_atom: theory atoms are not supported by aspire",
        ))
    }

    /// Hands the statements to the control now.
    fn close(&self) -> PyResult<()> {
        self.flush()
    }

    fn __enter__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
        slf
    }

    #[pyo3(signature = (*args))]
    fn __exit__(&self, args: Bound<'_, pyo3::types::PyTuple>) -> PyResult<bool> {
        let _ = args;
        self.flush()?;
        Ok(false)
    }
}

impl Drop for Backend {
    fn drop(&mut self) {
        // A backend that was never closed still hands over what it has (statements
        // that do not validate are dropped then; `close` and `with` report them).
        let _ = self.flush();
    }
}
