//! Solve calls: `SolveResult`, `Model`, and `SolveHandle` (clingo's `yield_=True`).
//!
//! A call with a model callback runs the lent solver on the calling thread without the
//! GIL, taking it back for each model to call `on_model`. A call with `yield_=True`
//! runs it on a thread of its own (`aspire_engine::SolveHandle`): the handle pulls one
//! model per step of a `for` loop, and the search waits in between. Either way the
//! engine's control stays in its lock, free, so `on_model` and the loop body can read
//! models and symbolic atoms.
//!
//! A `Model` owns a copy of the solver's model (its true atoms and costs) and reads its
//! symbols through the control when asked, building each Python symbol once per
//! control (the translation cache); nothing is built for a model nobody reads. It
//! stays readable after the callback returns, which clingo does not promise.

use crate::control::{Control, symbol_list};
use crate::symbol::Symbol;
use aspire_engine::{AtomLit, ModelKind, Satisfiability, Select, SolveSummary, Solver};
use pyo3::exceptions::{PyRuntimeError, PyStopIteration};
use pyo3::prelude::*;
use std::sync::Mutex;
use std::time::Instant;

/// clingo's `SolveResult`.
#[pyclass(module = "aspire", frozen, from_py_object)]
#[derive(Clone, Debug)]
pub struct SolveResult {
    result: Satisfiability,
    exhausted: bool,
    interrupted: bool,
}

impl SolveResult {
    pub(crate) fn of(s: &SolveSummary) -> SolveResult {
        SolveResult {
            result: s.result,
            exhausted: s.exhausted,
            interrupted: s.interrupted,
        }
    }
}

#[pymethods]
impl SolveResult {
    /// `True` if a model was found, `None` if unknown.
    #[getter]
    fn satisfiable(&self) -> Option<bool> {
        match self.result {
            Satisfiability::Sat => Some(true),
            Satisfiability::Unsat => Some(false),
            Satisfiability::Unknown => None,
        }
    }
    /// `True` if there is no model, `None` if unknown.
    #[getter]
    fn unsatisfiable(&self) -> Option<bool> {
        self.satisfiable().map(|s| !s)
    }
    /// Whether satisfiability is unknown (interrupted before it was settled).
    #[getter]
    fn unknown(&self) -> bool {
        self.result == Satisfiability::Unknown
    }
    /// Whether the search space was exhausted.
    #[getter]
    fn exhausted(&self) -> bool {
        self.exhausted
    }
    /// Whether the call was interrupted.
    #[getter]
    fn interrupted(&self) -> bool {
        self.interrupted
    }
    fn __str__(&self) -> &'static str {
        match self.result {
            Satisfiability::Sat => "SAT",
            Satisfiability::Unsat => "UNSAT",
            Satisfiability::Unknown => "UNKNOWN",
        }
    }
    fn __repr__(&self) -> String {
        // clingo's bit set: 1 sat, 2 unsat, 4 exhausted, 8 interrupted.
        let bits = match self.result {
            Satisfiability::Sat => 1,
            Satisfiability::Unsat => 2,
            Satisfiability::Unknown => 0,
        } + if self.exhausted { 4 } else { 0 }
            + if self.interrupted { 8 } else { 0 };
        format!("SolveResult({bits})")
    }
}

/// clingo's `Model`.
#[pyclass(module = "aspire", frozen)]
pub struct Model {
    ctl: Py<Control>,
    model: aspire_engine::Model,
}

impl Model {
    pub(crate) fn new(ctl: Py<Control>, model: aspire_engine::Model) -> Model {
        Model { ctl, model }
    }

    fn select(&self, py: Python<'_>, select: Select, complement: bool) -> PyResult<Py<PyAny>> {
        let mut state = self.ctl.get().lock();
        let syms = if complement {
            // The atoms known to the grounder that are false (clingo's `complement`
            // applies to atoms only), then the terms asked for.
            let mut out: Vec<_> = state
                .ctl
                .symbolic_atoms()
                .iter()
                .filter(|a| !self.model.contains(a.atom))
                .map(|a| a.symbol)
                .collect();
            out.extend(state.ctl.view(&self.model).symbols(Select {
                atoms: false,
                ..select
            }));
            out
        } else {
            state.ctl.view(&self.model).symbols(select)
        };
        let py_syms: Vec<Symbol> = syms.into_iter().map(|s| state.python_symbol(s)).collect();
        drop(state);
        let list = symbol_list(py, py_syms)?;
        crate::support(py, "SymbolSequence", list)
    }
}

#[pymethods]
impl Model {
    /// The symbols of the model: `atoms` (every true atom), `terms` (shown terms),
    /// `shown` (what clingo prints); `complement` for the false atoms. Theory atoms are
    /// not supported.
    #[pyo3(signature = (atoms = false, terms = false, shown = false, theory = false, complement = false))]
    fn symbols<'py>(
        &self,
        py: Python<'py>,
        atoms: bool,
        terms: bool,
        shown: bool,
        theory: bool,
        complement: bool,
    ) -> PyResult<Py<PyAny>> {
        if theory {
            return Err(PyRuntimeError::new_err(
                "Model.symbols(theory=True): theory atoms are not supported by aspire",
            ));
        }
        self.select(
            py,
            Select {
                atoms,
                terms,
                shown,
            },
            complement,
        )
    }

    /// Whether the atom `symbol` is true.
    fn contains(&self, symbol: PyRef<'_, Symbol>) -> bool {
        let mut state = self.ctl.get().lock();
        let local = state.local_symbol(&symbol);
        state.ctl.view(&self.model).contains(local)
    }

    /// Whether a literal is true.
    fn is_true(&self, literal: i64) -> PyResult<bool> {
        if literal == 0 || literal.unsigned_abs() > i32::MAX as u64 {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "invalid literal {literal}"
            )));
        }
        let lit = AtomLit::from_aspif(literal as i32);
        Ok(self.model.contains(lit.atom()) == lit.is_positive())
    }

    /// The cost of each priority level, most important first.
    #[getter]
    fn cost(&self) -> Vec<i64> {
        self.model.costs.clone()
    }

    /// The priorities of the cost levels.
    #[getter]
    fn priority(&self) -> Vec<i32> {
        self.model.priorities.clone()
    }

    /// The model's number in its solve call (1 for the first).
    #[getter]
    fn number(&self) -> u64 {
        self.model.number
    }

    /// Whether the model is known to be optimal.
    #[getter]
    fn optimality_proven(&self) -> bool {
        self.model.optimal
    }

    /// What the model stands for.
    #[getter]
    fn r#type(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        // clingo's values of `ModelType`.
        let value = match self.model.kind {
            ModelKind::AnswerSet => 0,
            ModelKind::Brave => 1,
            ModelKind::Cautious => 2,
        };
        crate::support(py, "ModelType", value)
    }

    /// The solver thread that found the model (aspire has one).
    #[getter]
    fn thread_id(&self) -> u32 {
        0
    }

    /// Adding clauses from a model callback is not supported.
    #[pyo3(signature = (*args))]
    fn extend(&self, args: Bound<'_, pyo3::types::PyTuple>) -> PyResult<()> {
        let _ = args;
        Err(PyRuntimeError::new_err(
            "Model.extend: adding symbols to a model is not supported by aspire",
        ))
    }

    /// Solve-control from a model callback is not supported.
    #[getter]
    fn context(&self) -> PyResult<()> {
        Err(PyRuntimeError::new_err(
            "Model.context: adding clauses during the search is not supported by aspire",
        ))
    }

    fn __str__(&self, py: Python<'_>) -> PyResult<String> {
        let list = self.select(py, Select::SHOWN, false)?;
        let parts: Vec<String> = list
            .bind(py)
            .try_iter()?
            .map(|s| s?.str().map(|s| s.to_string()))
            .collect::<PyResult<_>>()?;
        Ok(parts.join(" "))
    }

    fn __repr__(&self) -> String {
        format!("<aspire.Model number={}>", self.model.number)
    }
}

/// The numbers of a call's models, as clingo gives them: 1, 2, … and, under `optN`,
/// from 1 again for the optimal models once the optimum is proven.
pub(crate) struct Numbering {
    optn: bool,
    optimal_phase: bool,
    next: u64,
}

impl Numbering {
    pub(crate) fn new(optn: bool) -> Numbering {
        Numbering {
            optn,
            optimal_phase: false,
            next: 1,
        }
    }

    /// The model with its number.
    fn number(&mut self, m: &aspire_engine::Model) -> aspire_engine::Model {
        let mut m = m.clone();
        if self.optn && m.optimal && m.kind == ModelKind::AnswerSet && !self.optimal_phase {
            self.optimal_phase = true;
            self.next = 1;
        }
        m.number = self.next;
        self.next += 1;
        m
    }
}

/// Gives the solver back to the control, which records the call.
fn finish(ctl: &Control, solver: Solver, lits: &[AtomLit], summary: &SolveSummary, seconds: f64) {
    let mut state = ctl.lock();
    state.ctl.restore_solver_after_call(solver, lits, summary);
    state.solving = false;
    state.last_seconds = Some(seconds);
}

/// The failed assumptions of the control's last call, as program literals, if that
/// call ended unsatisfiable (clingo's core).
fn last_core(ctl: &Control) -> Option<Vec<i32>> {
    let state = ctl.lock();
    let core = state.ctl.unsat_core()?;
    Some(core.iter().map(|l| l.to_aspif()).collect())
}

/// Calls `on_core` with the core of the control's last call, if it ended
/// unsatisfiable, as clingo does.
pub(crate) fn report_core(py: Python<'_>, ctl: &Control, on_core: &Py<PyAny>) -> PyResult<()> {
    if let Some(core) = last_core(ctl) {
        on_core.call1(py, (core,))?;
    }
    Ok(())
}

/// A solve call with a model callback (or none), on this thread (see the module
/// documentation). An exception of `on_model` stops the search and is raised once the
/// solver is back.
pub(crate) fn solve_with_callback(
    py: Python<'_>,
    ctl: &Py<Control>,
    mut solver: Solver,
    lits: &[AtomLit],
    on_model: Option<&Py<PyAny>>,
    keep_last: bool,
    mut numbering: Numbering,
) -> PyResult<(SolveSummary, Option<aspire_engine::Model>)> {
    let start = Instant::now();
    let mut error: Option<PyErr> = None;
    let mut last = None;
    let summary = py.detach(|| {
        solver.solve(lits, &mut |m| {
            if keep_last {
                last = Some(numbering.number(m));
            }
            let Some(f) = on_model else {
                return true;
            };
            Python::attach(|py| {
                let numbered = match &last {
                    Some(m) => m.clone(),
                    None => numbering.number(m),
                };
                let model = Model::new(ctl.clone_ref(py), numbered);
                match f.call1(py, (model,)) {
                    // clingo stops the search when the callback returns `False`.
                    Ok(r) => !r.bind(py).is(pyo3::types::PyBool::new(py, false).as_any()),
                    Err(e) => {
                        error = Some(e);
                        false
                    }
                }
            })
        })
    });
    finish(
        ctl.get(),
        solver,
        lits,
        &summary,
        start.elapsed().as_secs_f64(),
    );
    match error {
        Some(e) => Err(e),
        None => Ok((summary, last)),
    }
}

/// The state of a handle: the running call, its assumptions, the model it is at, the
/// callbacks.
struct HandleState {
    handle: Option<aspire_engine::SolveHandle>,
    lits: Vec<AtomLit>,
    current: Option<Py<Model>>,
    on_model: Option<Py<PyAny>>,
    on_finish: Option<Py<PyAny>>,
    result: Option<SolveResult>,
    start: Instant,
    numbering: Numbering,
}

/// clingo's `SolveHandle`, of a call with `yield_=True`: iterate it for the models,
/// `get()` the result; use it in a `with` block (leaving the block stops the search and
/// returns the solver to the control).
#[pyclass(module = "aspire", frozen)]
pub struct SolveHandle {
    ctl: Py<Control>,
    inner: Mutex<HandleState>,
}

impl SolveHandle {
    pub(crate) fn start(
        ctl: Py<Control>,
        solver: Solver,
        lits: Vec<AtomLit>,
        on_model: Option<Py<PyAny>>,
        on_finish: Option<Py<PyAny>>,
        numbering: Numbering,
    ) -> SolveHandle {
        SolveHandle {
            ctl,
            inner: Mutex::new(HandleState {
                handle: Some(aspire_engine::SolveHandle::spawn(solver, lits.clone())),
                lits,
                current: None,
                on_model,
                on_finish,
                result: None,
                start: Instant::now(),
                numbering,
            }),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, HandleState> {
        self.inner.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Moves to the next model (`None` at the end, when the call is finished). The
    /// handle is taken out of the lock while the search runs without the GIL.
    fn advance(&self, py: Python<'_>) -> PyResult<Option<Py<Model>>> {
        let Some(mut handle) = self.lock().handle.take() else {
            return Ok(None);
        };
        let next = py.detach(|| handle.next_model());
        let mut st = self.lock();
        match next {
            Some(m) => {
                st.handle = Some(handle);
                let m = st.numbering.number(&m);
                let model = Py::new(py, Model::new(self.ctl.clone_ref(py), m))?;
                st.current = Some(model.clone_ref(py));
                let on_model = st.on_model.as_ref().map(|f| f.clone_ref(py));
                drop(st);
                if let Some(f) = on_model {
                    let r = f.call1(py, (model.clone_ref(py),))?;
                    if r.bind(py).is(pyo3::types::PyBool::new(py, false).as_any()) {
                        self.close(py)?;
                    }
                }
                Ok(Some(model))
            }
            None => {
                st.current = None;
                drop(st);
                self.end(py, handle)?;
                Ok(None)
            }
        }
    }

    /// Ends the call: the solver goes back, the result is kept, `on_finish` is called.
    fn end(&self, py: Python<'_>, handle: aspire_engine::SolveHandle) -> PyResult<()> {
        let (solver, summary) = py.detach(|| handle.join());
        let mut st = self.lock();
        let seconds = st.start.elapsed().as_secs_f64();
        finish(self.ctl.get(), solver, &st.lits, &summary, seconds);
        let result = SolveResult::of(&summary);
        st.result = Some(result.clone());
        let on_finish = st.on_finish.take();
        drop(st);
        if let Some(f) = on_finish {
            f.call1(py, (result,))?;
        }
        Ok(())
    }

    /// Stops the search and ends the call.
    fn close(&self, py: Python<'_>) -> PyResult<()> {
        let taken = self.lock().handle.take();
        if let Some(mut handle) = taken {
            py.detach(|| handle.cancel());
            self.end(py, handle)?;
        }
        Ok(())
    }
}

#[pymethods]
impl SolveHandle {
    fn __iter__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
        slf
    }

    fn __next__(&self, py: Python<'_>) -> PyResult<Py<Model>> {
        self.lock().current = None;
        self.advance(py)?
            .ok_or_else(|| PyStopIteration::new_err(()))
    }

    /// The current model, computing the next one if there is none (`None` at the end).
    fn model(&self, py: Python<'_>) -> PyResult<Option<Py<Model>>> {
        if let Some(m) = &self.lock().current {
            return Ok(Some(m.clone_ref(py)));
        }
        self.advance(py)
    }

    /// Moves past the current model (the next `model()` computes a new one).
    fn resume(&self) {
        self.lock().current = None;
    }

    /// Waits for the next result; aspire computes models when they are asked for, so
    /// the result is always ready.
    #[pyo3(signature = (timeout = None))]
    fn wait(&self, timeout: Option<f64>) -> bool {
        let _ = timeout;
        true
    }

    /// Runs the call to its end (models not yet seen are passed to `on_model`) and
    /// returns the result.
    fn get(&self, py: Python<'_>) -> PyResult<SolveResult> {
        self.lock().current = None;
        while self.advance(py)?.is_some() {
            self.lock().current = None;
        }
        self.lock()
            .result
            .clone()
            .ok_or_else(|| PyRuntimeError::new_err("the solve call has no result"))
    }

    /// Stops the search.
    fn cancel(&self, py: Python<'_>) -> PyResult<()> {
        self.close(py)
    }

    /// The assumptions (program literals) that made the call unsatisfiable; empty if it
    /// was not. Runs the call to its end first, as the core is known only then.
    fn core(&self, py: Python<'_>) -> PyResult<Vec<i32>> {
        self.get(py)?;
        Ok(last_core(self.ctl.get()).unwrap_or_default())
    }

    fn __enter__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
        slf
    }

    #[pyo3(signature = (*args))]
    fn __exit__(&self, py: Python<'_>, args: Bound<'_, pyo3::types::PyTuple>) -> PyResult<bool> {
        let _ = args;
        self.close(py)?;
        Ok(false)
    }
}

impl Drop for SolveHandle {
    fn drop(&mut self) {
        // A handle dropped while its call runs gives the solver back to the control.
        let taken = self.lock().handle.take();
        if let Some(handle) = taken {
            let (solver, summary) = {
                let mut h = handle;
                h.cancel();
                h.join()
            };
            let lits = std::mem::take(&mut self.lock().lits);
            finish(self.ctl.get(), solver, &lits, &summary, 0.0);
        }
    }
}
