//! clingo-shaped output: the text format (`--outf=0`), the competition format (`1`),
//! JSON (`2`), and none (`3`).
//!
//! The printer is fed events in order — header, solving, each model, the result, the
//! summary — and writes them as clingo 5 does, so that scripts written for clingo's
//! output work unchanged:
//!
//! ```text
//! aspire version 0.1.0
//! Reading from queens.lp
//! Solving...
//! Answer: 1
//! q(1,2) q(2,4) q(3,1) q(4,3)
//! SATISFIABLE
//!
//! Models       : 1+
//! Calls        : 1
//! Time         : 0.002s (Solving: 0.00s 1st Model: 0.00s Unsat: 0.00s)
//! CPU Time     : 0.002s
//! ```
//!
//! `--quiet` levels are applied here: models (and costs) are printed all, last only
//! (kept until the result), or not at all. JSON is accumulated and written at the end.

use crate::args::{EnumMode, Quiet};
use std::fmt::Write as _;
use std::io::{self, Write};

/// The final status of a solve call, as clingo prints it.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Status {
    /// A model was found.
    Satisfiable,
    /// No model exists.
    Unsatisfiable,
    /// An optimum was found and proven.
    OptimumFound,
    /// The search was interrupted or could not decide.
    Unknown,
}

impl Status {
    /// The word clingo prints.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Satisfiable => "SATISFIABLE",
            Status::Unsatisfiable => "UNSATISFIABLE",
            Status::OptimumFound => "OPTIMUM FOUND",
            Status::Unknown => "UNKNOWN",
        }
    }
}

/// One model as printed: its shown symbols (already rendered) and costs.
#[derive(Clone, Debug, Default)]
pub struct ModelOut {
    /// The shown symbols, rendered, in output order.
    pub symbols: Vec<String>,
    /// The cost vector, highest priority first; empty without optimisation.
    pub costs: Vec<i64>,
    /// Seconds since the start when the model was found.
    pub time: f64,
}

/// The statistics block printed at the end.
#[derive(Clone, Debug, Default)]
pub struct Summary {
    /// Number of models found (for optN: all printed models).
    pub models: u64,
    /// Whether the search space was exhausted (no `+` after the model count).
    pub exhausted: bool,
    /// `Some(proven)` when the program has optimisation statements.
    pub optimum: Option<bool>,
    /// Number of optimal models (optN).
    pub optimal: Option<u64>,
    /// The last (best) costs.
    pub costs: Vec<i64>,
    /// Brave or cautious consequences: how many atoms in the final set.
    pub consequences: Option<usize>,
    /// Number of solve calls.
    pub calls: u64,
    /// Wall time in seconds.
    pub time: f64,
    /// Solving time in seconds.
    pub solve_time: f64,
    /// Time to the first model.
    pub first_model_time: f64,
    /// Time spent proving unsatisfiability after the last model.
    pub unsat_time: f64,
    /// CPU time in seconds.
    pub cpu_time: f64,
    /// Extra `Name : value` lines for `--stats` (already formatted, in order).
    pub stats: Vec<(String, String)>,
    /// clingo's line for a run that stopped early: `TIME LIMIT` or `INTERRUPTED`.
    pub interrupted: Option<&'static str>,
}

/// Writes clingo-shaped output to standard output.
pub struct Printer {
    out: io::BufWriter<io::Stdout>,
    outf: u8,
    quiet: Quiet,
    enum_mode: EnumMode,
    /// The last model, kept for `--quiet=1`.
    last: Option<(u64, ModelOut)>,
    /// JSON output under construction.
    json: Json,
    model_count: u64,
    /// `--verbose` level: 0 prints only the models and the result line (clingo's `-V0`).
    verbose: u8,
}

#[derive(Default)]
struct Json {
    solver: String,
    input: Vec<String>,
    witnesses: Vec<ModelOut>,
}

impl Printer {
    /// A printer for the given format and quiet levels.
    pub fn new(outf: u8, quiet: Quiet, enum_mode: EnumMode) -> Printer {
        Printer {
            out: io::BufWriter::with_capacity(1 << 16, io::stdout()),
            outf,
            quiet,
            enum_mode,
            last: None,
            json: Json::default(),
            model_count: 0,
            verbose: 1,
        }
    }

    /// The same printer at `--verbose` level `v` (0: models and the result line only, no
    /// header, `Answer:` lines or summary, as clingo's `-V0`; 1 and above: everything).
    pub fn with_verbosity(mut self, v: u8) -> Printer {
        self.verbose = v;
        self
    }

    fn comment(&self) -> &'static str {
        if self.outf == 1 { "% " } else { "" }
    }

    /// `aspire version …` and `Reading from …`.
    pub fn header(&mut self, files: &[String]) -> io::Result<()> {
        let version = format!("aspire version {}", env!("CARGO_PKG_VERSION"));
        let input = match files {
            [] => "stdin".to_string(),
            [f] if f == "-" => "stdin".to_string(),
            [f] => f.clone(),
            [f, ..] => format!("{f} ..."),
        };
        match self.outf {
            0 | 1 if self.verbose == 0 => Ok(()),
            0 | 1 => {
                let c = self.comment();
                writeln!(self.out, "{c}{version}")?;
                writeln!(self.out, "{c}Reading from {input}")
            }
            2 => {
                self.json.solver = version;
                self.json.input = if files.is_empty() {
                    vec!["stdin".into()]
                } else {
                    files.to_vec()
                };
                Ok(())
            }
            _ => Ok(()),
        }
    }

    /// `Solving...`; model numbers restart at 1 for each solve call, as clingo's.
    pub fn solving(&mut self) -> io::Result<()> {
        self.model_count = 0;
        if self.outf <= 1 && self.verbose > 0 {
            let c = self.comment();
            writeln!(self.out, "{c}Solving...")?;
        }
        Ok(())
    }

    /// A model (for brave/cautious: the current consequences with their count so far).
    pub fn model(&mut self, model: ModelOut) -> io::Result<()> {
        self.model_count += 1;
        let n = self.model_count;
        match self.outf {
            0 | 1 => match self.quiet.models {
                0 => self.write_model(n, &model),
                1 => {
                    self.last = Some((n, model));
                    Ok(())
                }
                _ => Ok(()),
            },
            2 => {
                if self.quiet.models == 1 {
                    self.json.witnesses.clear();
                }
                if self.quiet.models <= 1 {
                    self.json.witnesses.push(model);
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }

    fn write_model(&mut self, n: u64, m: &ModelOut) -> io::Result<()> {
        let mut line = String::with_capacity(m.symbols.iter().map(|s| s.len() + 1).sum());
        if self.outf == 1 {
            if self.verbose > 0 {
                writeln!(self.out, "% Answer: {n}")?;
            }
            writeln!(self.out, "ANSWER")?;
            for (i, s) in m.symbols.iter().enumerate() {
                if i > 0 {
                    line.push(' ');
                }
                line.push_str(s);
                line.push('.');
            }
            writeln!(self.out, "{line}")?;
            if !m.costs.is_empty() && self.quiet.costs == 0 {
                writeln!(self.out, "COST {}", join(&m.costs))?;
            }
            return Ok(());
        }
        if self.verbose > 0 {
            writeln!(self.out, "Answer: {n}")?;
        }
        for (i, s) in m.symbols.iter().enumerate() {
            if i > 0 {
                line.push(' ');
            }
            line.push_str(s);
        }
        writeln!(self.out, "{line}")?;
        if !m.costs.is_empty() && self.quiet.costs == 0 {
            writeln!(self.out, "Optimization: {}", join(&m.costs))?;
        }
        Ok(())
    }

    /// The result line (and the last model first under `--quiet=1`).
    pub fn result(&mut self, status: Status) -> io::Result<()> {
        if let Some((n, m)) = self.last.take() {
            self.write_model(n, &m)?;
        }
        match self.outf {
            0 => writeln!(self.out, "{}", status.as_str()),
            1 => {
                let s = match status {
                    Status::Satisfiable => "SATISFIABLE",
                    Status::Unsatisfiable => "UNSATISFIABLE",
                    Status::OptimumFound => "OPTIMUM",
                    Status::Unknown => "UNKNOWN",
                };
                writeln!(self.out, "{s}")
            }
            _ => Ok(()),
        }
    }

    /// The summary block (text), or the whole JSON document.
    pub fn summary(&mut self, status: Status, s: &Summary, stats: bool) -> io::Result<()> {
        match self.outf {
            0 | 1 if self.verbose == 0 => {}
            0 | 1 => {
                let c = self.comment();
                let mut t = String::new();
                let _ = writeln!(t, "{c}");
                if let Some(why) = s.interrupted {
                    let _ = writeln!(t, "{c}{why:<13}: 1");
                }
                let plus = if s.exhausted { "" } else { "+" };
                let _ = writeln!(t, "{c}Models       : {}{plus}", s.models);
                // clingo: the consequence line comes before the optimum lines.
                match self.enum_mode {
                    EnumMode::Brave => {
                        let _ = writeln!(t, "{c}  Brave      : {}", yes_unknown(s.exhausted));
                    }
                    EnumMode::Cautious => {
                        let _ = writeln!(t, "{c}  Cautious   : {}", yes_unknown(s.exhausted));
                    }
                    _ => {}
                }
                // clasp: the optimum is "yes" once the search is complete (also under
                // `--opt-mode=enum`), and the number of optimal models is printed only
                // when there is more than one.
                if let Some(proven) = s.optimum {
                    let _ = writeln!(
                        t,
                        "{c}  Optimum    : {}",
                        if proven || s.exhausted {
                            "yes"
                        } else {
                            "unknown"
                        }
                    );
                }
                if let Some(n) = s.optimal.filter(|&n| n > 1) {
                    let _ = writeln!(t, "{c}  Optimal    : {n}");
                }
                if !s.costs.is_empty() {
                    let _ = writeln!(t, "{c}Optimization : {}", join(&s.costs));
                }
                if let Some(n) = s.consequences {
                    let _ = writeln!(t, "{c}Consequences : {n}");
                }
                let _ = writeln!(t, "{c}Calls        : {}", s.calls);
                let _ = writeln!(
                    t,
                    "{c}Time         : {:.3}s (Solving: {:.2}s 1st Model: {:.2}s Unsat: {:.2}s)",
                    s.time, s.solve_time, s.first_model_time, s.unsat_time
                );
                let _ = writeln!(t, "{c}CPU Time     : {:.3}s", s.cpu_time);
                if stats && !s.stats.is_empty() {
                    let _ = writeln!(t, "{c}");
                    for (k, v) in &s.stats {
                        let _ = writeln!(t, "{c}{k:<13}: {v}");
                    }
                }
                self.out.write_all(t.as_bytes())?;
            }
            2 => self.write_json(status, s, stats)?,
            _ => {}
        }
        self.out.flush()
    }

    fn write_json(&mut self, status: Status, s: &Summary, stats: bool) -> io::Result<()> {
        use serde_json::{Map, Value, json};
        let witnesses: Vec<Value> = self
            .json
            .witnesses
            .iter()
            .map(|m| {
                let mut w = Map::new();
                w.insert("Value".into(), json!(m.symbols));
                if !m.costs.is_empty() {
                    w.insert("Costs".into(), json!(m.costs));
                }
                w.insert("Time".into(), json!(round3(m.time)));
                Value::Object(w)
            })
            .collect();
        let mut models = Map::new();
        models.insert("Number".into(), json!(s.models));
        models.insert("More".into(), json!(if s.exhausted { "no" } else { "yes" }));
        if let Some(proven) = s.optimum {
            models.insert(
                "Optimum".into(),
                json!(if proven { "yes" } else { "unknown" }),
            );
        }
        if let Some(n) = s.optimal {
            models.insert("Optimal".into(), json!(n));
        }
        if !s.costs.is_empty() {
            models.insert("Costs".into(), json!(s.costs));
        }
        let mut doc = Map::new();
        doc.insert("Solver".into(), json!(self.json.solver));
        doc.insert("Input".into(), json!(self.json.input));
        doc.insert(
            "Call".into(),
            json!([{ "Start": 0.0, "Witnesses": witnesses, "Stop": round3(s.time) }]),
        );
        doc.insert("Result".into(), json!(status.as_str()));
        if let Some(why) = s.interrupted {
            doc.insert(why.into(), json!(1));
        }
        doc.insert("Models".into(), Value::Object(models));
        doc.insert("Calls".into(), json!(s.calls));
        doc.insert(
            "Time".into(),
            json!({
                "Total": round3(s.time),
                "Solve": round3(s.solve_time),
                "Model": round3(s.first_model_time),
                "Unsat": round3(s.unsat_time),
                "CPU": round3(s.cpu_time),
            }),
        );
        if stats && !s.stats.is_empty() {
            let mut st = Map::new();
            for (k, v) in &s.stats {
                st.insert(k.clone(), json!(v));
            }
            doc.insert("Stats".into(), Value::Object(st));
        }
        let text = serde_json::to_string_pretty(&Value::Object(doc)).map_err(io::Error::other)?;
        writeln!(self.out, "{text}")
    }

    /// Writes raw text (for `--mode=gringo`, `--mode=parse`).
    pub fn raw(&mut self, text: &str) -> io::Result<()> {
        self.out.write_all(text.as_bytes())
    }

    /// Flushes standard output.
    pub fn flush(&mut self) -> io::Result<()> {
        self.out.flush()
    }
}

fn yes_unknown(b: bool) -> &'static str {
    if b { "yes" } else { "unknown" }
}

fn join(costs: &[i64]) -> String {
    costs
        .iter()
        .map(|c| c.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

fn round3(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}
