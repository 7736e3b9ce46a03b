//! The solve options by name: `Options::set("opt_mode", "optN")` and
//! `Options::from_arguments(&["-n", "0", "--opt-mode=optN"])`, the names and values of
//! clingo's command line (and of clingo's `Control.configuration`, where the same
//! setting is `solve.models`, `solve.opt_mode`, `solve.enum_mode`, `solver.seed`).
//!
//! The names are the ones whose meaning aspire has: the number of models, the
//! optimisation mode (with bounds), the enumeration mode, the optimisation strategy,
//! constants, the CR-rule mode, and every option of the CDCL core by its field name
//! (`solver.luby_unit=60`, [`aspire_solve::CdclConfig::set`]). Any other name is an
//! error that names it: a setting stored and ignored would change what a program
//! computes without a word.

use crate::control::{Control, Options};
use aspire_solve::{EnumMode, OptMode, OptStrategy};

impl Options {
    /// Sets one option by name from its textual value (see the module documentation).
    ///
    /// # Example
    /// ```
    /// use aspire_engine::{OptMode, Options};
    /// let mut options = Options::default();
    /// options.set("models", "0").expect("a number");
    /// options.set("solve.opt_mode", "optN").expect("a mode");
    /// options.set("solver.seed", "7").expect("a core option");
    /// assert_eq!((options.models, options.solve.opt_mode), (0, OptMode::OptN));
    /// assert_eq!(options.solve.cdcl.seed, 7);
    /// let e = options.set("parallel_mode", "4").expect_err("not an aspire option");
    /// assert!(e.contains("parallel_mode"), "{e}");
    /// ```
    pub fn set(&mut self, name: &str, value: &str) -> Result<(), String> {
        let key = name.strip_prefix("solve.").unwrap_or(name);
        let int = |v: &str| -> Result<i64, String> {
            v.trim()
                .parse()
                .map_err(|_| format!("option {name}: cannot read '{v}' as an integer"))
        };
        match key {
            "models" => {
                self.models = u64::try_from(int(value)?)
                    .map_err(|_| format!("option {name}: a number of models is 0 or more"))?
            }
            "opt_mode" | "opt-mode" => {
                let mut parts = value.split(',');
                self.solve.opt_mode = match parts.next().unwrap_or("").trim() {
                    "opt" => OptMode::Opt,
                    "optN" => OptMode::OptN,
                    "enum" => OptMode::Enum,
                    "ignore" => OptMode::Ignore,
                    other => {
                        return Err(format!(
                            "option {name}: '{other}' is not one of opt, optN, enum, ignore"
                        ));
                    }
                };
                self.solve.opt_bounds = parts.map(int).collect::<Result<_, _>>()?;
            }
            "enum_mode" | "enum-mode" => {
                self.solve.enum_mode = match value.trim() {
                    "auto" | "bt" | "record" => EnumMode::Models,
                    "brave" => EnumMode::Brave,
                    "cautious" => EnumMode::Cautious,
                    other => {
                        return Err(format!(
                            "option {name}: '{other}' is not one of auto, bt, record, brave, \
                             cautious"
                        ));
                    }
                }
            }
            "opt_strategy" | "opt-strategy" | "solver.opt_strategy" => {
                self.solve.opt_strategy = match value.split(',').next().unwrap_or("").trim() {
                    "bb" => OptStrategy::Bb,
                    "usc" => OptStrategy::Usc,
                    other => {
                        return Err(format!("option {name}: '{other}' is not one of bb, usc"));
                    }
                }
            }
            "const" => {
                let (k, t) = value
                    .split_once('=')
                    .filter(|(k, t)| !k.trim().is_empty() && !t.trim().is_empty())
                    .ok_or_else(|| format!("option {name}: '{value}' is not <id>=<term>"))?;
                self.consts
                    .push((k.trim().to_string(), t.trim().to_string()));
            }
            "cr_mode" | "cr-mode" => {
                self.cr_subset = match value.trim() {
                    "subset" => true,
                    "cost" => false,
                    other => {
                        return Err(format!(
                            "option {name}: '{other}' is not one of cost, subset"
                        ));
                    }
                }
            }
            "seed" => self.solve.cdcl.set("seed", value.trim())?,
            _ => match key.strip_prefix("solver.") {
                Some(core) => self.solve.cdcl.set(core, value.trim())?,
                None => return Err(format!("unknown option '{name}'")),
            },
        }
        Ok(())
    }

    /// Options from command-line arguments in clingo's spelling: `-n N` (or a bare
    /// number), `--models=N`, `-c id=term`, `--opt-mode=…`, `--enum-mode=…`,
    /// `--opt-strategy=…`, `--seed=N`, `--cr-mode=…`; anything else is an error.
    ///
    /// # Example
    /// ```
    /// use aspire_engine::{EnumMode, Options};
    /// let options = Options::from_arguments(&["0", "--enum-mode=brave", "-c", "n=3"])
    ///     .expect("clingo options");
    /// assert_eq!(options.models, 0);
    /// assert_eq!(options.solve.enum_mode, EnumMode::Brave);
    /// assert_eq!(options.consts, [("n".to_string(), "3".to_string())]);
    /// assert!(Options::from_arguments(&["--parallel-mode=4"]).is_err());
    /// ```
    pub fn from_arguments(arguments: &[&str]) -> Result<Options, String> {
        let mut options = Options::default();
        let mut rest = arguments.iter();
        while let Some(&arg) = rest.next() {
            if arg.parse::<u64>().is_ok() {
                options.set("models", arg)?;
                continue;
            }
            let (key, inline) = match arg.strip_prefix("--") {
                Some(long) => match long.split_once('=') {
                    Some((k, v)) => (k.to_string(), Some(v.to_string())),
                    None => (long.to_string(), None),
                },
                None => match arg.strip_prefix('-') {
                    Some(short) if short.len() > 1 => {
                        (short[..1].to_string(), Some(short[1..].to_string()))
                    }
                    Some(short) => (short.to_string(), None),
                    None => return Err(format!("unexpected argument '{arg}'")),
                },
            };
            let name = match key.as_str() {
                "n" | "models" => "models",
                "c" | "const" => "const",
                "e" | "enum-mode" => "enum_mode",
                "opt-mode" => "opt_mode",
                "opt-strategy" => "opt_strategy",
                "seed" => "seed",
                "cr-mode" => "cr_mode",
                _ => return Err(format!("unknown option '{arg}'")),
            };
            let value = match inline {
                Some(v) => v,
                None => rest
                    .next()
                    .map(|v| v.to_string())
                    .ok_or_else(|| format!("option '{arg}': a value is expected"))?,
            };
            options.set(name, &value)?;
        }
        Ok(options)
    }
}

impl Control {
    /// Sets one solve option by name for later solve calls ([`Options::set`]). The
    /// options of the CDCL core (`solver.…`) and `const` take effect only before the
    /// first solve call and the first ground call respectively; changing them later is
    /// an error rather than a setting that is silently ignored.
    ///
    /// # Example
    /// ```
    /// use aspire_engine::{Control, Options};
    /// let mut ctl = Control::new(Options::default());
    /// ctl.add("base", &[], "{ a ; b }.").expect("parses");
    /// ctl.ground().expect("grounds");
    /// ctl.configure("solve.models", "0").expect("a number");
    /// let summary = ctl.solve(&[], &mut |_, _| true).expect("solves");
    /// assert_eq!(summary.models, 4);
    /// assert!(ctl.configure("solver.luby_unit", "60").is_err()); // the solver exists
    /// ```
    pub fn configure(&mut self, name: &str, value: &str) -> Result<(), String> {
        let key = name.strip_prefix("solve.").unwrap_or(name);
        let late_core = self.solver.is_some() && (key.starts_with("solver.") || key == "seed");
        if late_core && key != "solver.opt_strategy" {
            return Err(format!(
                "option {name}: the solver exists already; set it before the first solve call"
            ));
        }
        if key == "const" && self.consts_defined {
            return Err(format!("option {name}: set constants before grounding"));
        }
        let mut options = self.options.clone();
        options.set(name, value)?;
        if key == "const" {
            self.options.consts = options.consts;
            return Ok(());
        }
        self.options.models = options.models;
        self.options.cr_subset = options.cr_subset;
        self.set_solve_config(options.solve);
        Ok(())
    }
}
