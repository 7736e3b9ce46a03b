//! Solver settings by name: `Control(arguments)` (clingo's command-line options) and
//! `Control.configuration` (the same settings as attributes, values as strings).
//!
//! Both read and write one [`Settings`], which a solve call turns into the engine's
//! options. The options are the ones whose meaning aspire has: the number of models,
//! `--opt-mode` (with bounds), `--enum-mode`, `--project`, `-c`, `-W`, `--seed` and
//! `--opt-strategy`. Any other clingo option is refused with a `RuntimeError` that names
//! it: a setting stored and ignored would change what a script computes without a word.

use crate::control::Control;
use aspire_engine::{EnumMode, OptMode, OptStrategy};
use pyo3::exceptions::{PyAttributeError, PyRuntimeError};
use pyo3::prelude::*;

/// `--project`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Project {
    /// No projection.
    No,
    /// Onto `#project` atoms if there are any, else onto the shown atoms.
    Auto,
    /// Onto the shown atoms.
    Show,
    /// Onto `#project` atoms.
    Directives,
}

/// The settings of a control.
#[derive(Clone, Debug)]
pub(crate) struct Settings {
    /// `-n`; `None` is clingo's `-1`: one model, all under `optN` and consequences.
    pub models: Option<u64>,
    pub opt_mode: OptMode,
    pub opt_bounds: Vec<i64>,
    pub enum_mode: EnumMode,
    pub project: Project,
    pub consts: Vec<(String, String)>,
    pub warn_atom_undefined: bool,
    pub warn_operation_undefined: bool,
    pub seed: u64,
    pub opt_strategy: OptStrategy,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            models: None,
            opt_mode: OptMode::Opt,
            opt_bounds: Vec::new(),
            enum_mode: EnumMode::Models,
            project: Project::No,
            consts: Vec::new(),
            warn_atom_undefined: true,
            warn_operation_undefined: true,
            seed: aspire_engine::CdclConfig::default().seed,
            opt_strategy: OptStrategy::default(),
        }
    }
}

impl Settings {
    /// The number of models a solve call computes (0 for all).
    pub(crate) fn models(&self) -> u64 {
        let exhaustive = self.enum_mode != EnumMode::Models || self.opt_mode == OptMode::OptN;
        self.models.unwrap_or(if exhaustive { 0 } else { 1 })
    }

    /// Parses clingo's command-line options (as `Control(arguments)` takes them).
    pub(crate) fn from_arguments(arguments: &[String]) -> Result<Settings, String> {
        let mut s = Settings::default();
        let mut i = 0;
        while i < arguments.len() {
            let arg = arguments[i].as_str();
            i += 1;
            // A value in the same argument (`--models=3`, `-n3`) or the next one.
            let (key, inline) = match arg.strip_prefix("--") {
                Some(long) => match long.split_once('=') {
                    Some((k, v)) => (format!("--{k}"), Some(v.to_string())),
                    None => (arg.to_string(), None),
                },
                None if arg.len() > 2 && arg.starts_with('-') && !arg.starts_with("--") => {
                    (arg[..2].to_string(), Some(arg[2..].to_string()))
                }
                None => (arg.to_string(), None),
            };
            let value = |i: &mut usize| -> Result<String, String> {
                if let Some(v) = &inline {
                    return Ok(v.clone());
                }
                let v = arguments
                    .get(*i)
                    .cloned()
                    .ok_or_else(|| format!("'{key}': value expected"))?;
                *i += 1;
                Ok(v)
            };
            match key.as_str() {
                n if !n.starts_with('-') && n.parse::<u64>().is_ok() => {
                    s.set("models", n)?;
                }
                "-n" | "--models" => s.set("models", &value(&mut i)?)?,
                "-c" | "--const" => {
                    let v = value(&mut i)?;
                    let (k, t) = v
                        .split_once('=')
                        .filter(|(k, t)| !k.trim().is_empty() && !t.trim().is_empty())
                        .ok_or_else(|| format!("'{v}': expected <id>=<term>"))?;
                    s.consts.push((k.trim().to_string(), t.trim().to_string()));
                }
                "--opt-mode" => s.set("opt_mode", &value(&mut i)?)?,
                "--enum-mode" | "-e" => s.set("enum_mode", &value(&mut i)?)?,
                "--project" => s.set("project", inline.as_deref().unwrap_or("auto"))?,
                "--seed" => s.set("seed", &value(&mut i)?)?,
                "--opt-strategy" => s.set("opt_strategy", &value(&mut i)?)?,
                "-W" | "--warn" => s.warn(&value(&mut i)?)?,
                _ => {
                    return Err(format!(
                        "unknown option: '{arg}' (aspire's Python module takes -n, -c, \
                         --opt-mode, --enum-mode, --project, --seed, --opt-strategy and -W)"
                    ));
                }
            }
        }
        Ok(s)
    }

    /// `-W`: the two warnings aspire's grounder gives can be turned off; the others
    /// clingo names are not given by aspire, so turning them off changes nothing.
    fn warn(&mut self, value: &str) -> Result<(), String> {
        let (on, name) = match value.strip_prefix("no-") {
            Some(n) => (false, n),
            None => (true, value),
        };
        match name {
            "none" | "all" => {
                let on = name == "all";
                self.warn_atom_undefined = on;
                self.warn_operation_undefined = on;
            }
            "atom-undefined" => self.warn_atom_undefined = on,
            "operation-undefined" => self.warn_operation_undefined = on,
            "file-included" | "variable-unbounded" | "global-variable" | "other" => {}
            _ => return Err(format!("'{value}': invalid value for option 'warn'")),
        }
        Ok(())
    }

    /// Reads a setting as clingo's configuration prints it (`None`: not a setting of
    /// aspire's).
    pub(crate) fn get(&self, key: &str) -> Option<String> {
        Some(match key {
            "models" => self
                .models
                .map_or_else(|| "-1".to_string(), |n| n.to_string()),
            "opt_mode" => {
                let mode = match self.opt_mode {
                    OptMode::Opt => "opt",
                    OptMode::OptN => "optN",
                    OptMode::Enum => "enum",
                    OptMode::Ignore => "ignore",
                };
                std::iter::once(mode.to_string())
                    .chain(self.opt_bounds.iter().map(i64::to_string))
                    .collect::<Vec<_>>()
                    .join(",")
            }
            "enum_mode" => match self.enum_mode {
                EnumMode::Models => "auto",
                EnumMode::Brave => "brave",
                EnumMode::Cautious => "cautious",
            }
            .to_string(),
            "project" => match self.project {
                Project::No => "no",
                Project::Auto => "auto",
                Project::Show => "show",
                Project::Directives => "project",
            }
            .to_string(),
            "seed" => self.seed.to_string(),
            "opt_strategy" => match self.opt_strategy {
                OptStrategy::Bb => "bb",
                OptStrategy::Usc => "usc",
            }
            .to_string(),
            _ => return None,
        })
    }

    /// Sets a setting from its text (clingo's value syntax).
    pub(crate) fn set(&mut self, key: &str, value: &str) -> Result<(), String> {
        let invalid = || format!("'{value}': invalid value for option '{key}'");
        let value = value.trim();
        match key {
            "models" => {
                let n: i64 = value.parse().map_err(|_| invalid())?;
                self.models = match n {
                    -1 => None,
                    n if n >= 0 => Some(n as u64),
                    _ => return Err(invalid()),
                };
            }
            "opt_mode" => {
                let mut parts = value.split(',');
                self.opt_mode = match parts.next().unwrap_or_default() {
                    "opt" => OptMode::Opt,
                    "optN" => OptMode::OptN,
                    "enum" => OptMode::Enum,
                    "ignore" => OptMode::Ignore,
                    _ => return Err(invalid()),
                };
                self.opt_bounds = parts
                    .map(|b| b.trim().parse::<i64>().map_err(|_| invalid()))
                    .collect::<Result<_, _>>()?;
            }
            "enum_mode" => {
                self.enum_mode = match value {
                    // aspire enumerates by backtracking either way (clasp's `bt`).
                    "auto" | "bt" | "record" => EnumMode::Models,
                    "brave" => EnumMode::Brave,
                    "cautious" => EnumMode::Cautious,
                    "domRec" => {
                        return Err(
                            "enum-mode=domRec needs domain heuristics, which aspire does not have"
                                .into(),
                        );
                    }
                    _ => return Err(invalid()),
                };
            }
            "project" => {
                // clingo's value may carry the enumeration mode after a comma.
                self.project = match value.split(',').next().unwrap_or_default() {
                    "no" | "0" => Project::No,
                    "auto" | "1" | "" => Project::Auto,
                    "show" => Project::Show,
                    "project" => Project::Directives,
                    _ => return Err(invalid()),
                };
            }
            "seed" => self.seed = value.parse().map_err(|_| invalid())?,
            "opt_strategy" => {
                // clingo's value may name a variant after a comma (`bb,lin`); aspire has
                // one of each kind.
                self.opt_strategy = match value.split(',').next().unwrap_or_default() {
                    "bb" => OptStrategy::Bb,
                    "usc" => OptStrategy::Usc,
                    _ => return Err(invalid()),
                };
            }
            _ => return Err(format!("unknown option: '{key}'")),
        }
        Ok(())
    }
}

/// The groups of `Control.configuration` and the keys aspire has in each.
const GROUPS: &[(&str, &[&str])] = &[
    ("solve", &["models", "opt_mode", "enum_mode", "project"]),
    ("solver", &["seed", "opt_strategy"]),
];

/// Keys that clingo has and aspire does not, by group (reading or writing one is a
/// `RuntimeError` naming it, not an `AttributeError`, so that a script learns why).
const CLINGO_ONLY: &[(&str, &[&str])] = &[
    (
        "",
        &[
            "tester",
            "asp",
            "configuration",
            "share",
            "learn_explicit",
            "sat_prepro",
            "stats",
            "parse_ext",
            "parse_maxsat",
        ],
    ),
    (
        "solve",
        &[
            "solve_limit",
            "parallel_mode",
            "global_restarts",
            "distribute",
            "integrate",
            "opt_stop",
        ],
    ),
    (
        "solver",
        &[
            "opt_usc_shrink",
            "opt_heuristic",
            "restart_on_model",
            "lookahead",
            "heuristic",
            "init_moms",
            "score_res",
            "score_other",
            "sign_def",
            "sign_fix",
            "berk_huang",
            "vsids_acids",
            "vsids_progress",
            "nant",
            "dom_mod",
            "save_progress",
            "init_watches",
            "update_mode",
            "acyc_prop",
            "no_lookback",
            "forget_on_step",
            "strengthen",
            "otfs",
            "update_lbd",
            "update_act",
            "reverse_arcs",
            "contraction",
            "loops",
            "partial_check",
            "sign_def_disj",
            "rand_freq",
            "rand_prob",
            "restarts",
            "reset_restarts",
            "local_restarts",
            "counter_restarts",
            "block_restarts",
            "shuffle",
            "deletion",
            "del_grow",
            "del_cfl",
            "del_init",
            "del_estimate",
            "del_max",
            "del_glue",
            "del_on_restart",
        ],
    ),
];

fn clingo_only(group: &str, key: &str) -> bool {
    CLINGO_ONLY
        .iter()
        .any(|(g, keys)| *g == group && keys.contains(&key))
}

/// `Control.configuration` and its groups (`configuration.solve`): settings as
/// attributes whose values are strings, as clingo's.
#[pyclass(module = "aspire", frozen)]
pub struct Configuration {
    pub(crate) ctl: Py<Control>,
    /// The group (`""` for the root).
    pub(crate) group: &'static str,
}

#[pymethods]
impl Configuration {
    /// The names of the settings and groups.
    #[getter]
    fn keys(&self) -> Vec<&'static str> {
        if self.group.is_empty() {
            GROUPS.iter().map(|(g, _)| *g).collect()
        } else {
            GROUPS
                .iter()
                .find(|(g, _)| *g == self.group)
                .map(|(_, k)| k.to_vec())
                .unwrap_or_default()
        }
    }

    fn __getattr__(&self, py: Python<'_>, name: &str) -> PyResult<Py<PyAny>> {
        if self.group.is_empty()
            && let Some((g, _)) = GROUPS.iter().find(|(g, _)| *g == name)
        {
            let sub = Configuration {
                ctl: self.ctl.clone_ref(py),
                group: g,
            };
            return Ok(Py::new(py, sub)?.into_any());
        }
        if !self.group.is_empty() && self.keys().contains(&name) {
            let state = self.ctl.get().lock();
            let value = state.settings.get(name).unwrap_or_default();
            return Ok(value.into_pyobject(py)?.into_any().unbind());
        }
        Err(self.missing(name, "get attribute"))
    }

    fn __setattr__(&self, name: &str, value: Bound<'_, PyAny>) -> PyResult<()> {
        if self.group.is_empty() || !self.keys().contains(&name) {
            return Err(self.missing(name, "set attribute"));
        }
        let text = value.str()?.to_string();
        let mut state = self.ctl.get().lock();
        state.check_idle()?;
        state
            .settings
            .set(name, &text)
            .map_err(|e| PyRuntimeError::new_err(format!("could not set option value: {e}")))
    }
}

impl Configuration {
    fn missing(&self, name: &str, what: &str) -> PyErr {
        if clingo_only(self.group, name) {
            let path = if self.group.is_empty() {
                name.to_string()
            } else {
                format!("{}.{name}", self.group)
            };
            PyRuntimeError::new_err(format!(
                "configuration.{path} is a clingo setting that aspire does not have"
            ))
        } else {
            PyAttributeError::new_err(format!("{what}: {name}"))
        }
    }
}
