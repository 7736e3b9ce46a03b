//! Symbols for Python: clingo's `Symbol` API over one process-wide symbol table.
//!
//! clingo's symbols are global values: a script builds `Function("a", [Number(1)])`
//! without a control, compares it with symbols of any control, and keeps it in sets and
//! dictionaries. So a Python `Symbol` is a handle into one table shared by the whole
//! process, the way clingo keeps one global symbol store (and, like it, never frees a
//! symbol). Each control has its own table (the engine's), and symbols cross between
//! the two through [`Translate`], which keeps a cache per control in each direction, so
//! a model's symbols are translated once and then only looked up.
//!
//! Handles of one table are equal exactly when the symbols are, so `==` and `hash` are
//! those of the 64-bit handle; `<` is the table's total order, clingo's; `str` is
//! clingo's printing. Both walk nested symbols with an explicit stack (the engine's), so
//! no symbol is too deep to print or compare. Accessors that do not apply to a symbol's
//! type raise `RuntimeError("unexpected")`, as clingo's do.

use aspire_engine::{Symbol as Sym, SymbolRef, SymbolTable};
use pyo3::exceptions::{PyOverflowError, PyRuntimeError};
use pyo3::prelude::*;
use pyo3::pyclass::CompareOp;
use std::collections::HashMap;
use std::sync::{LazyLock, Mutex, MutexGuard};

static TABLE: LazyLock<Mutex<SymbolTable>> = LazyLock::new(|| Mutex::new(SymbolTable::new()));

/// The process-wide symbol table (a poisoned lock is taken over: the table is only ever
/// extended, so a panic half-way leaves it usable).
pub(crate) fn table() -> MutexGuard<'static, SymbolTable> {
    TABLE.lock().unwrap_or_else(|e| e.into_inner())
}

/// The error clingo raises for an accessor of the wrong symbol type.
fn unexpected() -> PyErr {
    PyRuntimeError::new_err("unexpected")
}

/// A ground term (clingo's `Symbol`).
#[pyclass(module = "aspire", frozen)]
#[derive(Clone, Copy)]
pub struct Symbol {
    pub(crate) sym: Sym,
}

impl Symbol {
    pub(crate) fn new(sym: Sym) -> Symbol {
        Symbol { sym }
    }
}

#[pymethods]
impl Symbol {
    /// The symbol's type.
    #[getter(r#type)]
    fn kind(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        // clingo's values of `SymbolType`.
        let value = match table().get(self.sym) {
            SymbolRef::Inf => 0,
            SymbolRef::Int(_) => 1,
            SymbolRef::Str(_) => 4,
            SymbolRef::Fun { .. } => 5,
            SymbolRef::Sup => 7,
        };
        crate::support(py, "SymbolType", value)
    }

    /// The name of a function (empty for a tuple).
    #[getter]
    fn name(&self) -> PyResult<String> {
        let t = table();
        match t.get(self.sym) {
            SymbolRef::Fun { name, .. } => Ok(t.str(name).to_string()),
            _ => Err(unexpected()),
        }
    }

    /// The arguments of a function.
    #[getter]
    fn arguments(&self) -> PyResult<Vec<Symbol>> {
        let t = table();
        match t.get(self.sym) {
            SymbolRef::Fun { args, .. } => Ok(args.iter().map(|&a| Symbol::new(a)).collect()),
            _ => Err(unexpected()),
        }
    }

    /// The value of a number.
    #[getter]
    fn number(&self) -> PyResult<i32> {
        self.sym.as_int().ok_or_else(unexpected)
    }

    /// The contents of a string.
    #[getter]
    fn string(&self) -> PyResult<String> {
        let t = table();
        match t.get(self.sym) {
            SymbolRef::Str(s) => Ok(t.str(s).to_string()),
            _ => Err(unexpected()),
        }
    }

    /// Whether a function has no classical-negation sign.
    #[getter]
    fn positive(&self) -> PyResult<bool> {
        if self.sym.is_function() {
            Ok(!self.sym.is_negative())
        } else {
            Err(unexpected())
        }
    }

    /// Whether a function has a classical-negation sign.
    #[getter]
    fn negative(&self) -> PyResult<bool> {
        self.positive().map(|p| !p)
    }

    /// Whether this is a function of the given name, arity and sign.
    #[pyo3(signature = (name, arity, positive = true))]
    fn r#match(&self, name: &str, arity: usize, positive: bool) -> bool {
        let t = table();
        match t.get(self.sym) {
            SymbolRef::Fun {
                name: n,
                args,
                negative,
            } => t.str(n) == name && args.len() == arity && negative != positive,
            _ => false,
        }
    }

    fn __str__(&self) -> String {
        table().to_string(self.sym)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let t = table();
        repr(py, &t, self.sym)
    }

    fn __hash__(&self) -> u64 {
        self.sym.to_bits()
    }

    fn __richcmp__(&self, other: PyRef<'_, Symbol>, op: CompareOp) -> bool {
        let ord = if self.sym == other.sym {
            std::cmp::Ordering::Equal
        } else {
            table().compare(self.sym, other.sym)
        };
        op.matches(ord)
    }
}

/// `repr` as clingo's: `Function('f', [Number(1)], True)`, `String('s')`, `Infimum`.
/// Python's `repr` quotes names and strings. Nested arguments are written from an
/// explicit stack of pieces, as the engine prints symbols.
fn repr(py: Python<'_>, t: &SymbolTable, s: Sym) -> PyResult<String> {
    enum Piece {
        Sym(Sym),
        Text(&'static str),
        Owned(String),
    }
    let quote = |text: &str| -> PyResult<String> {
        Ok(pyo3::types::PyString::new(py, text)
            .repr()?
            .to_str()?
            .to_string())
    };
    let mut out = String::new();
    let mut todo = vec![Piece::Sym(s)];
    while let Some(p) = todo.pop() {
        let s = match p {
            Piece::Text(x) => {
                out.push_str(x);
                continue;
            }
            Piece::Owned(x) => {
                out.push_str(&x);
                continue;
            }
            Piece::Sym(s) => s,
        };
        match t.get(s) {
            SymbolRef::Inf => out.push_str("Infimum"),
            SymbolRef::Sup => out.push_str("Supremum"),
            SymbolRef::Int(n) => out.push_str(&format!("Number({n})")),
            SymbolRef::Str(id) => out.push_str(&format!("String({})", quote(t.str(id))?)),
            SymbolRef::Fun {
                name,
                args,
                negative,
            } => {
                out.push_str(&format!("Function({}, [", quote(t.str(name))?));
                let sign = if negative { "False" } else { "True" };
                todo.push(Piece::Owned(format!("], {sign})")));
                for (i, &a) in args.iter().enumerate().rev() {
                    todo.push(Piece::Sym(a));
                    if i > 0 {
                        todo.push(Piece::Text(", "));
                    }
                }
            }
        }
    }
    Ok(out)
}

/// `Function(name, arguments=[], positive=True)`.
#[pyfunction(name = "Function")]
#[pyo3(signature = (name, arguments = Vec::new(), positive = true))]
pub fn function(name: &str, arguments: Vec<PyRef<'_, Symbol>>, positive: bool) -> Symbol {
    let args: Vec<Sym> = arguments.iter().map(|a| a.sym).collect();
    let mut t = table();
    let sym = if args.is_empty() {
        t.constant_str(name, !positive)
    } else {
        t.function_str(name, &args, !positive)
    };
    Symbol::new(sym)
}

/// `Tuple_(arguments)`.
#[pyfunction(name = "Tuple_")]
pub fn tuple(arguments: Vec<PyRef<'_, Symbol>>) -> Symbol {
    function("", arguments, true)
}

/// `Number(number)`: a 32-bit integer, as in clingo.
#[pyfunction(name = "Number")]
pub fn number(number: i64) -> PyResult<Symbol> {
    let n = i32::try_from(number).map_err(|_| {
        PyOverflowError::new_err(format!("integer {number} does not fit '32-bit int'"))
    })?;
    Ok(Symbol::new(Sym::int(n)))
}

/// `String(string)`.
#[pyfunction(name = "String")]
pub fn string(string: &str) -> Symbol {
    Symbol::new(table().string(string))
}

/// `parse_term(string)`: a ground term, arithmetic evaluated (`1+2` is `3`). Text
/// that is not a ground term is a `RuntimeError`, as in clingo.
#[pyfunction]
#[pyo3(signature = (string, logger = None, message_limit = 20))]
pub fn parse_term(
    string: &str,
    logger: Option<Bound<'_, PyAny>>,
    message_limit: u32,
) -> PyResult<Symbol> {
    let _ = (logger, message_limit);
    // The printed form parses directly; anything else (arithmetic, spaces in odd
    // places) is evaluated by grounding it as the argument of a fact.
    if let Ok(s) = table().parse(string.trim()) {
        return Ok(Symbol::new(s));
    }
    crate::control::evaluate_term(string)
        .map(Symbol::new)
        .ok_or_else(|| PyRuntimeError::new_err("parsing failed"))
}

/// Moves symbols between a control's table and the process-wide one, with a cache in
/// each direction (see the module documentation).
#[derive(Default)]
pub(crate) struct Translate {
    to_global: HashMap<Sym, Sym>,
    to_local: HashMap<Sym, Sym>,
}

impl Translate {
    /// A control's symbol as a process-wide one.
    pub(crate) fn global(&mut self, local: &SymbolTable, global: &mut SymbolTable, s: Sym) -> Sym {
        if s.as_int().is_some() || s == Sym::INF || s == Sym::SUP {
            return s;
        }
        if let Some(&g) = self.to_global.get(&s) {
            return g;
        }
        let g = copy(local, global, s);
        self.to_global.insert(s, g);
        self.to_local.insert(g, s);
        g
    }

    /// A process-wide symbol as one of a control's table (interned there if new).
    pub(crate) fn local(&mut self, global: &SymbolTable, local: &mut SymbolTable, s: Sym) -> Sym {
        if s.as_int().is_some() || s == Sym::INF || s == Sym::SUP {
            return s;
        }
        if let Some(&l) = self.to_local.get(&s) {
            return l;
        }
        let l = copy(global, local, s);
        self.to_local.insert(s, l);
        self.to_global.insert(l, s);
        l
    }
}

/// `s` of table `from` interned in table `to`. Nested arguments are copied bottom-up
/// from an explicit stack, so depth costs no call stack.
fn copy(from: &SymbolTable, to: &mut SymbolTable, s: Sym) -> Sym {
    // Each frame: a function still to build, and how many of its arguments are done;
    // `done` holds the copied arguments of all open frames.
    let mut frames: Vec<(Sym, usize)> = vec![(s, 0)];
    let mut done: Vec<Sym> = Vec::new();
    while let Some(&mut (f, ref mut next)) = frames.last_mut() {
        match from.get(f) {
            SymbolRef::Fun { args, .. } if *next < args.len() => {
                let a = args[*next];
                *next += 1;
                match from.get(a) {
                    SymbolRef::Fun { args: inner, .. } if !inner.is_empty() => {
                        frames.push((a, 0));
                    }
                    _ => done.push(copy_flat(from, to, a)),
                }
            }
            SymbolRef::Fun {
                name,
                args,
                negative,
            } => {
                let start = done.len() - args.len();
                let name = to.strings_mut().intern(from.str(name));
                let built = if args.is_empty() {
                    to.constant(name, negative)
                } else {
                    to.function(name, &done[start..], negative)
                };
                done.truncate(start);
                done.push(built);
                frames.pop();
            }
            _ => {
                done.push(copy_flat(from, to, f));
                frames.pop();
            }
        }
    }
    done.pop().unwrap_or(s)
}

/// A symbol without arguments, copied between tables.
fn copy_flat(from: &SymbolTable, to: &mut SymbolTable, s: Sym) -> Sym {
    match from.get(s) {
        SymbolRef::Str(id) => to.string(from.str(id)),
        SymbolRef::Fun { name, negative, .. } => {
            let name = to.strings_mut().intern(from.str(name));
            to.constant(name, negative)
        }
        _ => s,
    }
}
