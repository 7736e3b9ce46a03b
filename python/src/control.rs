//! `Control`: clingo's `clingo.Control` over the engine's `Control`.
//!
//! The engine's control sits in a mutex with the Python-side state (settings, the
//! symbol caches, the last solve call). Every method takes the lock for its own work
//! only and never calls Python while holding it, so a model callback may read the
//! control (symbols, symbolic atoms) while the search is suspended. A solve call lends
//! the engine's solver (`aspire_engine::Control::lend_solver`) and searches without
//! the lock and without the GIL; the control refuses grounding, solving and externals
//! until the solver is back, with a `RuntimeError`, as clingo refuses them while it
//! solves.
//!
//! Messages of the parser and the grounder go to the `logger` given to the control, or
//! else (as clingo's default logger does) to standard error; an error also becomes the
//! `RuntimeError` of the call that failed, with the messages in its text.

use crate::config::{Configuration, Project, Settings};
use crate::solving::{self, SolveResult};
use crate::symbol::{Symbol, Translate, table};
use aspire_engine::{
    AtomLit, Diagnostics, ExternalValue, Options, Part, Projection, SolveConfig, Symbol as Sym,
};
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyList, PyTuple};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};

/// What a control knows besides the engine's control.
pub(crate) struct State {
    pub ctl: aspire_engine::Control,
    pub tr: Translate,
    pub settings: Settings,
    /// Whether a solve call has the solver.
    pub solving: bool,
    /// The solver's interrupt flag, once there is a solver.
    pub interrupt: Option<Arc<AtomicBool>>,
    /// The duration in seconds of the last solve call (the engine's control records
    /// the rest of the call: its summary, assumptions and count).
    pub last_seconds: Option<f64>,
    pub logger: Option<Py<PyAny>>,
}

impl State {
    /// Refuses to work while a solve call runs.
    pub(crate) fn check_idle(&self) -> PyResult<()> {
        if self.solving {
            Err(PyRuntimeError::new_err(
                "the control is solving: finish the solve call (its handle) first",
            ))
        } else {
            Ok(())
        }
    }

    /// A control's symbol as a Python one.
    pub(crate) fn python_symbol(&mut self, s: Sym) -> Symbol {
        Symbol::new(self.tr.global(self.ctl.symbols(), &mut table(), s))
    }

    /// A Python symbol as one of the control's table.
    pub(crate) fn local_symbol(&mut self, s: &Symbol) -> Sym {
        self.tr.local(&table(), self.ctl.symbols_mut(), s.sym)
    }

    /// Hands the diagnostics reported so far to the logger (or standard error) and
    /// returns the text of the errors among them.
    fn report(&mut self, py: Python<'_>) -> String {
        let diagnostics: Diagnostics = self.ctl.take_diagnostics();
        let mut errors = String::new();
        for d in diagnostics.iter() {
            let text = d.render_plain(self.ctl.sources());
            let text = text.trim_end();
            if d.is_error() {
                errors.push_str(text);
                errors.push('\n');
            }
            match &self.logger {
                Some(logger) => {
                    let code = crate::message_code(py, text);
                    // A logger that raises is not allowed to stop the control.
                    let _ = logger.call1(py, (code, text));
                }
                None if !d.is_error() => eprintln!("{text}"),
                None => {}
            }
        }
        errors
    }

    /// The error of a stage that failed, with the messages.
    fn failure(&mut self, py: Python<'_>, what: &str) -> PyErr {
        let messages = self.report(py);
        if messages.is_empty() {
            PyRuntimeError::new_err(what.to_string())
        } else {
            PyRuntimeError::new_err(format!("{what}\n{}", messages.trim_end()))
        }
    }

    /// The solver options of the settings (projection and consequences need the
    /// output table, so they are made just before a solve call).
    fn configure(&mut self) {
        let s = &self.settings;
        let mut cdcl = self.ctl.options().solve.cdcl.clone();
        cdcl.seed = s.seed;
        let mut config = SolveConfig {
            cdcl,
            models: s.models(),
            enum_mode: s.enum_mode,
            opt_mode: s.opt_mode,
            opt_bounds: s.opt_bounds.clone(),
            opt_strategy: s.opt_strategy,
            ..SolveConfig::default()
        };
        let has_project = self.ctl.program().projections.is_some();
        config.projection = match s.project {
            Project::No => Projection::None,
            Project::Directives => Projection::Program,
            Project::Auto if has_project => Projection::Program,
            Project::Auto | Project::Show => Projection::Atoms(self.ctl.shown_atoms()),
        };
        if config.enum_mode != aspire_engine::EnumMode::Models {
            config.consequence_atoms = Some(self.ctl.shown_atoms());
        }
        let models = config.models;
        self.ctl.set_models(models);
        self.ctl.set_solve_config(config);
    }
}

/// clingo's `Control`.
#[pyclass(module = "aspire", frozen)]
pub struct Control {
    state: Mutex<State>,
}

impl Control {
    /// The state (a poisoned lock is taken over: a panic in the engine is a bug that
    /// the control reports, not one that makes every later call panic).
    pub(crate) fn lock(&self) -> MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }
}

/// Parses a term by grounding it as the argument of a fact in a control of its own (for
/// `parse_term` of text with arithmetic), as a symbol of the process-wide table.
pub(crate) fn evaluate_term(text: &str) -> Option<Sym> {
    let mut ctl = aspire_engine::Control::new(Options::default());
    ctl.add("base", &[], &format!("#show. #show ({text})."))
        .ok()?;
    ctl.ground().ok()?;
    if ctl.has_errors() {
        return None;
    }
    let out = ctl.program().outputs.first()?.symbol;
    // `(t)` is `t`, so a single argument comes back as itself.
    let mut tr = Translate::default();
    Some(tr.global(ctl.symbols(), &mut table(), out))
}

/// One literal of an assumption list: an `int`, or a `(Symbol, bool)` pair.
enum Assumption {
    Lit(i64),
    Sym(Symbol, bool),
}

fn assumption(item: &Bound<'_, PyAny>) -> PyResult<Assumption> {
    if let Ok(n) = item.extract::<i64>() {
        return Ok(Assumption::Lit(n));
    }
    if let Ok(t) = item.cast::<PyTuple>()
        && t.len() == 2
    {
        let s = t.get_item(0)?;
        let s = s.cast::<Symbol>()?.get();
        return Ok(Assumption::Sym(*s, t.get_item(1)?.is_truthy()?));
    }
    Err(PyTypeError::new_err(
        "an assumption is a literal (int) or a pair (Symbol, bool)",
    ))
}

/// An `int` literal as the engine's, checked against the atoms in use.
pub(crate) fn literal(n: i64, atoms: u32) -> PyResult<AtomLit> {
    if n == 0 || n.unsigned_abs() > u64::from(atoms) {
        return Err(PyValueError::new_err(format!(
            "invalid literal {n}: literals are ±1..={atoms}"
        )));
    }
    Ok(AtomLit::from_aspif(n as i32))
}

#[pymethods]
impl Control {
    #[new]
    #[pyo3(signature = (arguments = Vec::new(), logger = None, message_limit = 20))]
    fn new(
        arguments: Vec<String>,
        logger: Option<Py<PyAny>>,
        message_limit: u32,
    ) -> PyResult<Self> {
        let _ = message_limit;
        let settings = Settings::from_arguments(&arguments)
            .map_err(|e| PyRuntimeError::new_err(format!("In context '<aspire>': {e}")))?;
        let mut options = Options {
            consts: settings.consts.clone(),
            ..Options::default()
        };
        // Every fact gets an atom, so that symbolic atoms and `Model.symbols(atoms=True)`
        // list facts, as clingo's do.
        options.ground.emit_all_facts = true;
        options.ground.warn_atom_undefined = settings.warn_atom_undefined;
        options.ground.warn_operation_undefined = settings.warn_operation_undefined;
        Ok(Control {
            state: Mutex::new(State {
                ctl: aspire_engine::Control::new(options),
                tr: Translate::default(),
                settings,
                solving: false,
                interrupt: None,
                last_seconds: None,
                logger,
            }),
        })
    }

    /// `add(name, parameters, program)` or `add(program)` (to `base`).
    #[pyo3(signature = (name, parameters = None, program = None))]
    fn add(
        &self,
        py: Python<'_>,
        name: &str,
        parameters: Option<Vec<String>>,
        program: Option<&str>,
    ) -> PyResult<()> {
        let (name, params, text) = match (parameters, program) {
            (None, None) => ("base", Vec::new(), name),
            (Some(p), Some(t)) => (name, p, t),
            _ => {
                return Err(PyTypeError::new_err(
                    "add takes (program) or (name, parameters, program)",
                ));
            }
        };
        let mut state = self.lock();
        state.check_idle()?;
        let params: Vec<&str> = params.iter().map(String::as_str).collect();
        let result = state.ctl.add(name, &params, text);
        match result {
            Ok(()) => {
                state.report(py);
                Ok(())
            }
            Err(_) => Err(state.failure(py, "parsing failed")),
        }
    }

    /// Loads a file (`-` is standard input).
    fn load(&self, py: Python<'_>, path: &str) -> PyResult<()> {
        let mut state = self.lock();
        state.check_idle()?;
        state.ctl.load(path);
        if state.ctl.has_errors() {
            return Err(state.failure(py, "parsing failed"));
        }
        state.report(py);
        Ok(())
    }

    /// Grounds program parts: a list of `(name, [Symbol])` pairs, `base` by default.
    /// `context` (Python functions for `@`-terms) is not supported.
    #[pyo3(signature = (parts = None, context = None))]
    fn ground(
        &self,
        py: Python<'_>,
        parts: Option<Vec<(String, Vec<PyRef<'_, Symbol>>)>>,
        context: Option<Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        if context.is_some_and(|c| !c.is_none()) {
            return Err(PyRuntimeError::new_err(
                "ground(context=...): aspire does not call Python functions from a program (@-terms)",
            ));
        }
        let parts = parts.unwrap_or_else(|| vec![("base".to_string(), Vec::new())]);
        let mut state = self.lock();
        state.check_idle()?;
        let mut engine_parts = Vec::with_capacity(parts.len());
        for (name, args) in &parts {
            let name = state.ctl.symbols_mut().strings_mut().intern(name);
            let args = args.iter().map(|a| state.local_symbol(a)).collect();
            engine_parts.push(Part { name, args });
        }
        match state.ctl.ground_parts(&engine_parts) {
            Ok(_) => {
                state.report(py);
                Ok(())
            }
            Err(e) => Err(state.failure(py, &e.to_string())),
        }
    }

    /// Solves (see `aspire.SolveHandle` for `yield_=True`).
    #[pyo3(signature = (
        assumptions = None, on_model = None, on_unsat = None, on_statistics = None,
        on_finish = None, on_core = None, on_last = None, yield_ = false, async_ = false
    ))]
    #[allow(clippy::too_many_arguments)]
    fn solve(
        slf: &Bound<'_, Self>,
        assumptions: Option<Bound<'_, PyAny>>,
        on_model: Option<Py<PyAny>>,
        on_unsat: Option<Py<PyAny>>,
        on_statistics: Option<Py<PyAny>>,
        on_finish: Option<Py<PyAny>>,
        on_core: Option<Py<PyAny>>,
        on_last: Option<Py<PyAny>>,
        yield_: bool,
        async_: bool,
    ) -> PyResult<Py<PyAny>> {
        let py = slf.py();
        let unsupported = |what: &str| {
            Err(PyRuntimeError::new_err(format!(
                "solve({what}): not supported by aspire"
            )))
        };
        if async_ {
            return unsupported("async_=True, solving in the background");
        }
        if on_unsat.is_some() {
            return unsupported("on_unsat=..., lower bounds of optimisation");
        }
        if on_statistics.is_some() {
            return unsupported("on_statistics=..., user statistics");
        }
        let this = slf.get();
        let (solver, lits, optn) = {
            let mut state = this.lock();
            state.check_idle()?;
            let lits = state.assumptions(assumptions.as_ref())?;
            state.configure();
            let solver = state
                .ctl
                .lend_solver()
                .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
            let interrupt = solver.interrupt_handle();
            interrupt.store(false, Ordering::SeqCst);
            state.interrupt = Some(interrupt);
            state.solving = true;
            let optn = state.settings.opt_mode == aspire_engine::OptMode::OptN;
            (solver, lits, optn)
        };
        let numbering = solving::Numbering::new(optn);
        let ctl: Py<Control> = slf.clone().unbind();
        if yield_ {
            // As clingo, a yielding call leaves `on_core` and `on_last` to the handle
            // (`core()`, the models of the loop) and never calls them.
            let handle =
                solving::SolveHandle::start(ctl, solver, lits, on_model, on_finish, numbering);
            return Ok(Py::new(py, handle)?.into_any());
        }
        let (summary, last) = solving::solve_with_callback(
            py,
            &ctl,
            solver,
            &lits,
            on_model.as_ref(),
            on_last.is_some(),
            numbering,
        )?;
        // clingo's order: `on_finish` (an event of the search), then `on_core` for an
        // unsatisfiable call, then `on_last` with the last model.
        let r = SolveResult::of(&summary);
        if let Some(f) = on_finish {
            f.call1(py, (r.clone(),))?;
        }
        if let Some(f) = on_core {
            solving::report_core(py, this, &f)?;
        }
        if let (Some(f), Some(m)) = (on_last, last) {
            f.call1(
                py,
                (Py::new(py, solving::Model::new(ctl.clone_ref(py), m))?,),
            )?;
        }
        Ok(Py::new(py, r)?.into_any())
    }

    /// Sets an external atom (`Symbol` or literal) to `True`, `False` or free (`None`).
    /// Atoms that are not external are left alone, as clingo does.
    #[pyo3(signature = (external, truth))]
    fn assign_external(&self, external: Bound<'_, PyAny>, truth: Bound<'_, PyAny>) -> PyResult<()> {
        let value = crate::backend::truth_value(&truth)?;
        self.set_external(&external, value)
    }

    /// Releases an external atom for good: it is false unless a rule derives it.
    fn release_external(&self, external: Bound<'_, PyAny>) -> PyResult<()> {
        self.set_external(&external, ExternalValue::Release)
    }

    /// Stops a running solve call (thread-safe).
    fn interrupt(&self) {
        if let Some(flag) = &self.lock().interrupt {
            flag.store(true, Ordering::SeqCst);
        }
    }

    /// The value of a constant (after grounding), or `None`.
    fn get_const(&self, name: &str) -> Option<Symbol> {
        let mut state = self.lock();
        let s = state.ctl.constant(name)?;
        Some(state.python_symbol(s))
    }

    /// Simplifies the program in clingo; aspire keeps no more than it needs, so there
    /// is nothing to do.
    fn cleanup(&self) {}

    /// The symbolic atoms.
    #[getter]
    fn symbolic_atoms(slf: &Bound<'_, Self>) -> crate::atoms::SymbolicAtoms {
        crate::atoms::SymbolicAtoms {
            ctl: slf.clone().unbind(),
        }
    }

    /// A backend to add ground statements (use it in a `with` block).
    fn backend(slf: &Bound<'_, Self>) -> PyResult<crate::backend::Backend> {
        slf.get().lock().check_idle()?;
        Ok(crate::backend::Backend::new(slf.clone().unbind()))
    }

    /// The settings (`configuration.solve.models = 0`).
    #[getter]
    fn configuration(slf: &Bound<'_, Self>) -> Configuration {
        Configuration {
            ctl: slf.clone().unbind(),
            group: "",
        }
    }

    /// The statistics of the last solve call, as nested dictionaries.
    #[getter]
    fn statistics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        crate::stats::statistics(py, &self.lock())
    }

    /// Propagators are not supported.
    #[pyo3(signature = (*args))]
    fn register_propagator(&self, args: Bound<'_, PyTuple>) -> PyResult<()> {
        let _ = args;
        Err(PyRuntimeError::new_err(
            "register_propagator: custom propagators are not supported by aspire",
        ))
    }

    /// Observers are not supported.
    #[pyo3(signature = (*args))]
    fn register_observer(&self, args: Bound<'_, PyTuple>) -> PyResult<()> {
        let _ = args;
        Err(PyRuntimeError::new_err(
            "register_observer: ground program observers are not supported by aspire",
        ))
    }

    /// Theory atoms are not supported.
    #[getter]
    fn theory_atoms(&self) -> PyResult<()> {
        Err(PyRuntimeError::new_err(
            "theory_atoms: theory atoms are not supported by aspire",
        ))
    }
}

impl Control {
    fn set_external(&self, external: &Bound<'_, PyAny>, value: ExternalValue) -> PyResult<()> {
        let mut state = self.lock();
        state.check_idle()?;
        let (atom, value) = if let Ok(s) = external.cast::<Symbol>() {
            let local = state.local_symbol(s.get());
            match state.ctl.atom_of(local) {
                Some(a) => (a, value),
                None => return Ok(()),
            }
        } else {
            let n: i64 = external.extract()?;
            let atoms = state.ctl.program().atom_count;
            let lit = literal(n, atoms)?;
            // A negative literal sets its atom to the opposite value.
            let value = match (lit.is_positive(), value) {
                (false, ExternalValue::True) => ExternalValue::False,
                (false, ExternalValue::False) => ExternalValue::True,
                (_, v) => v,
            };
            (lit.atom(), value)
        };
        if !state.ctl.is_external(atom) {
            return Ok(());
        }
        let symbol = state.ctl.symbol_of(atom);
        let result = match symbol {
            Some(s) => state.ctl.assign_external(s, value).map(|_| ()),
            None => state.ctl.assign_external_atom(atom, value),
        };
        result.map_err(|e| PyRuntimeError::new_err(e.to_string()))
    }
}

impl State {
    /// The assumptions of a solve call as literals. A `(Symbol, True)` whose symbol is
    /// not an atom cannot hold, so the call is unsatisfiable: it is assumed as a fresh
    /// atom that nothing derives. A `(Symbol, False)` of no atom holds anyway.
    fn assumptions(&mut self, list: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<AtomLit>> {
        let mut lits = Vec::new();
        let Some(list) = list else {
            return Ok(lits);
        };
        if list.is_none() {
            return Ok(lits);
        }
        let items: Vec<Bound<'_, PyAny>> = list.try_iter()?.collect::<PyResult<_>>()?;
        for item in items {
            match assumption(&item)? {
                Assumption::Lit(n) => {
                    let atoms = self.ctl.program().atom_count;
                    lits.push(literal(n, atoms)?);
                }
                Assumption::Sym(s, value) => {
                    let local = self.local_symbol(&s);
                    match (self.ctl.atom_of(local), value) {
                        (Some(a), true) => lits.push(a.pos()),
                        (Some(a), false) => lits.push(a.neg()),
                        (None, true) => lits.push(self.ctl.fresh_atom().pos()),
                        (None, false) => {}
                    }
                }
            }
        }
        Ok(lits)
    }
}

/// A list of Python symbols.
pub(crate) fn symbol_list<'py>(py: Python<'py>, syms: Vec<Symbol>) -> PyResult<Bound<'py, PyList>> {
    PyList::new(py, syms)
}
