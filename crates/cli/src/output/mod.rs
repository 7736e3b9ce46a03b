//! clingo-shaped output: text (`--outf=0`), the ASP competition format (`1`), JSON
//! (`2`) and none (`3`), event by event as clasp's `Output` classes write them.
//!
//! The run feeds the printer in order: [`Printer::header`], then per solve call
//! [`Printer::solving`], each [`Printer::model`] and [`Printer::end_call`], and finally
//! [`Printer::summary`]. Which model is printed follows clasp's `Output::onModel`: a
//! model is of the *best* kind when it is known optimal (the second phase of `optN`) or
//! its consequences are definite, else of the *all* kind; `--quiet` levels (0 all,
//! 1 best, 2 none) for models and for their costs and consequences decide what of it is
//! printed now, and a model held back under level 1 is printed when the call ends. The
//! competition format prints only the best models by default, writes `ANSWER`, `COST`
//! and `OPTIMUM`/`INCONSISTENT`, and comments everything else with `% `.
//!
//! ```text
//! aspire version 0.1.0
//! Reading from queens.lp
//! Solving...
//! Answer: 1 (Time: 0.002s)
//! q(1,2) q(2,4) q(3,1) q(4,3)
//! SATISFIABLE
//!
//! Models       : 1+
//! Calls        : 1
//! Time         : 0.002s (Solving: 0.00s 1st Model: 0.00s Unsat: 0.00s)
//! CPU Time     : 0.002s
//! ```
//!
//! Output is written through a buffer that is flushed at least every 100 ms of models
//! and at the end; a failed write (a closed pipe) is returned to the caller, which stops
//! the search.

mod json;
mod stats;
mod text;

pub use stats::StatValue;

use crate::args::{Args, Outf, Quiet};
use json::JsonWriter;
use std::io::{self, Write};
use std::time::Instant;

/// The final status of a run, as clingo prints it.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Status {
    /// A model was found.
    Satisfiable,
    /// No model exists.
    Unsatisfiable,
    /// An optimum was found and proven (or an optimal model of `optN` was printed).
    OptimumFound,
    /// Interrupted, or stopped by an error, before anything was decided.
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

/// Why a run stopped early.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Interrupt {
    /// A signal (SIGINT, SIGTERM, SIGHUP).
    Signal,
    /// `--time-limit`.
    TimeLimit,
}

/// One reported model, as printed.
#[derive(Clone, Debug, Default)]
pub struct Shown {
    /// Its number (`Answer: n`).
    pub number: u64,
    /// The shown symbols, rendered, in output order.
    pub symbols: Vec<String>,
    /// Its costs, highest priority first (empty without optimisation).
    pub costs: Vec<i64>,
    /// Brave or cautious consequences: the definite ones and the current estimate.
    pub consequences: Option<(u64, u64)>,
    /// Whether it is of clasp's *best* kind (known optimal, or definite consequences).
    pub best: bool,
    /// Seconds since the first solve call began.
    pub time: f64,
}

/// The times of the summary, in seconds.
#[derive(Copy, Clone, Debug, Default)]
pub struct Times {
    /// From the start of the process.
    pub total: f64,
    /// In solve calls.
    pub solve: f64,
    /// From the start of solving to the first model.
    pub model: f64,
    /// From the last model to the end of solving.
    pub unsat: f64,
    /// CPU time of the process.
    pub cpu: f64,
}

/// The summary block printed at the end.
#[derive(Clone, Debug, Default)]
pub struct Summary {
    /// The final status.
    pub status: Option<Status>,
    /// Why the run stopped early, if it did.
    pub interrupt: Option<Interrupt>,
    /// Number of models reported.
    pub models: u64,
    /// Whether the search space was exhausted (no `+` after the count).
    pub complete: bool,
    /// Brave or cautious: the name (`Brave`, `Cautious`), the number of consequences
    /// and of atoms still open.
    pub consequences: Option<(&'static str, u64, u64)>,
    /// The costs of the last model (the `Optimum` line), when it has any.
    pub costs: Option<Vec<i64>>,
    /// Whether the run optimised (`opt`, `optN`): the `Optimal` and `Optimization` lines.
    pub optimize: bool,
    /// Number of optimal models.
    pub optimal: u64,
    /// Number of solve calls.
    pub calls: u64,
    /// The thread of the portfolio that settled the last solve call (`Winner`, with
    /// `-t N`).
    pub winner: usize,
    /// The times.
    pub times: Times,
    /// Statistics for `--stats`: text lines and the JSON tree.
    pub stats: Option<(Vec<(String, String)>, StatValue)>,
}

/// The output format in use.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
enum Format {
    Text,
    Competition,
    Json,
    None,
}

/// Writes clingo-shaped output to standard output.
pub struct Printer {
    format: Format,
    quiet: Quiet,
    verbose: u32,
    /// Solver threads (`-t N`): above 1 the summary has clasp's `Threads` line.
    threads: u32,
    ifs: char,
    json: JsonWriter<io::BufWriter<io::Stdout>>,
    /// The base of model times (the start of the first solve call).
    start: Option<Instant>,
    /// The model held back for `--quiet=1`, printed when the call ends.
    last: Option<Shown>,
    /// Whether the last reported model must be printed when the call ends.
    print_last: bool,
    last_flush: Instant,
}

impl Printer {
    /// A printer for the options of `args`.
    pub fn new(args: &Args) -> Printer {
        let format = match args.outf {
            Outf::Text => Format::Text,
            Outf::Competition => Format::Competition,
            Outf::Json => Format::Json,
            Outf::None => Format::None,
        };
        Printer {
            format,
            quiet: args.quiet(),
            // clasp caps the verbosity of JSON output at 1.
            verbose: if format == Format::Json {
                args.verbose.min(1)
            } else {
                args.verbose
            },
            threads: args.threads,
            ifs: args.ifs,
            json: JsonWriter::new(io::BufWriter::with_capacity(1 << 16, io::stdout())),
            start: None,
            last: None,
            print_last: false,
            last_flush: Instant::now(),
        }
    }

    fn out(&mut self) -> &mut io::BufWriter<io::Stdout> {
        self.json.inner()
    }

    /// `% ` in the competition format, else nothing.
    fn comment(&self) -> &'static str {
        if self.format == Format::Competition {
            "% "
        } else {
            ""
        }
    }

    fn text(&self) -> bool {
        matches!(self.format, Format::Text | Format::Competition)
    }

    /// A comment line of verbosity `v` (clasp's `comment`).
    fn note(&mut self, v: u32, line: &str) -> io::Result<()> {
        if self.text() && self.verbose >= v {
            let c = self.comment();
            writeln!(self.out(), "{c}{line}")?;
        }
        Ok(())
    }

    /// Seconds since the first solve call began.
    pub fn elapsed(&self) -> f64 {
        self.start.map_or(0.0, |s| s.elapsed().as_secs_f64())
    }

    /// `aspire version …` and `Reading from …` (text), or the document's head (JSON).
    pub fn header(&mut self, files: &[String]) -> io::Result<()> {
        let version = format!("aspire version {}", env!("CARGO_PKG_VERSION"));
        let inputs: Vec<String> = if files.is_empty() {
            vec!["stdin".to_string()]
        } else {
            files.to_vec()
        };
        match self.format {
            Format::Text | Format::Competition => {
                self.note(1, &version)?;
                let more = if inputs.len() > 1 { " ..." } else { "" };
                self.note(1, &format!("Reading from {}{more}", prettify(&inputs[0])))?;
                // Shown before grounding starts, and kept if grounding runs out of
                // memory (the exit of `memory.rs` cannot reach this buffer).
                self.out().flush()?;
            }
            Format::Json => {
                self.json.push(None, false, false)?;
                self.json.string("Solver", &version)?;
                self.json.strings("Input", &inputs, ",")?;
                self.json.push(Some("Call"), true, false)?;
            }
            Format::None => {}
        }
        Ok(())
    }

    /// `-V2`'s timing lines of reading (parsing and grounding) and preprocessing.
    pub fn phases(&mut self, reading: f64, preprocessing: f64) -> io::Result<()> {
        self.note(2, &format!("{:<13}: {reading:.3}s", "Reading"))?;
        self.note(2, &format!("{:<13}: {preprocessing:.3}s", "Preprocessing"))
    }

    /// The start of a solve call: `Solving...`, or the call's JSON object.
    pub fn solving(&mut self) -> io::Result<()> {
        let start = *self.start.get_or_insert_with(Instant::now);
        self.last = None;
        self.print_last = false;
        match self.format {
            Format::Text | Format::Competition => self.note(1, "Solving..."),
            Format::Json => {
                self.json.pop_until(2)?;
                self.json.push(None, false, false)?;
                self.json.real("Start", start.elapsed().as_secs_f64())?;
                self.out().flush()
            }
            Format::None => Ok(()),
        }
    }

    /// A call that did not get to solve (an input error): nothing in text, an object
    /// with `Start` and `Stop` in JSON, as clingo writes it.
    pub fn empty_call(&mut self) -> io::Result<()> {
        if self.format == Format::Json && self.json.depth() == 2 {
            self.solving()?;
            self.end_call()?;
        }
        Ok(())
    }

    /// Whether the atoms of models are printed at all (not under `--quiet=2` or
    /// `--outf=3`), so that the caller can skip rendering them.
    pub fn wants_values(&self) -> bool {
        self.format != Format::None && self.quiet.models < 2
    }

    /// A model (clasp's `onModel`).
    pub fn model(&mut self, m: Shown) -> io::Result<()> {
        if self.format == Format::None {
            return Ok(());
        }
        let kind = if m.best { 1 } else { 0 };
        let meta = m.consequences.is_some() || !m.costs.is_empty();
        if self.quiet.models <= kind || (meta && self.quiet.costs <= kind) {
            self.print_model(&m, kind)?;
        }
        self.print_last = kind == 0 && (self.quiet.models == 1 || (self.quiet.costs == 1 && meta));
        self.last = Some(m);
        if self.last_flush.elapsed().as_millis() >= 100 {
            self.last_flush = Instant::now();
            self.out().flush()?;
        }
        Ok(())
    }

    /// Prints `m` as of kind `kind` (0 all, 1 best).
    fn print_model(&mut self, m: &Shown, kind: u8) -> io::Result<()> {
        let values = self.quiet.models <= kind;
        let meta = self.quiet.costs <= kind;
        match self.format {
            Format::Text | Format::Competition => {
                let comp = self.format == Format::Competition;
                let (c, ifs, verbose) = (self.comment(), self.ifs, self.verbose);
                text::model(self.out(), m, values, meta, comp, c, ifs, verbose)
            }
            Format::Json => {
                if !values && !(meta && (m.consequences.is_some() || !m.costs.is_empty())) {
                    return Ok(());
                }
                if !self.json.in_witnesses() {
                    self.json.push(Some("Witnesses"), true, false)?;
                }
                self.json.push(None, false, false)?;
                self.json.real("Time", m.time)?;
                if values {
                    self.json.strings("Value", &m.symbols, ", ")?;
                }
                if meta {
                    if let Some((k, n)) = m.consequences {
                        self.json.push(Some("Consequences"), false, false)?;
                        self.json.uint("True", k)?;
                        self.json.uint("Open", n - k)?;
                        self.json.pop()?;
                    }
                    if !m.costs.is_empty() {
                        self.json.ints("Costs", &m.costs)?;
                    }
                }
                self.json.pop()
            }
            Format::None => Ok(()),
        }
    }

    /// The end of a solve call: `-V2`'s separator, the model held back by `--quiet=1`,
    /// and the call's `Stop` time in JSON.
    pub fn end_call(&mut self) -> io::Result<()> {
        self.note(2, ROW_SEP)?;
        if self.print_last
            && let Some(m) = self.last.take()
        {
            self.print_model(&m, 1)?;
        }
        self.print_last = false;
        if self.format == Format::Json {
            self.json.pop_until(3)?;
            let t = self.elapsed();
            self.json.real("Stop", t)?;
            self.json.pop()?;
        }
        Ok(())
    }

    /// The result line, the summary and the statistics; in JSON the rest of the
    /// document. Flushes standard output.
    pub fn summary(&mut self, s: &Summary) -> io::Result<()> {
        match self.format {
            Format::Text | Format::Competition => {
                let comp = self.format == Format::Competition;
                let (c, verbose) = (self.comment(), self.verbose);
                let threads = self.threads;
                text::summary(self.out(), s, comp, c, verbose, threads)?;
                if let Some((lines, _)) = &s.stats {
                    text::stats(self.out(), lines, c)?;
                }
            }
            Format::Json => {
                self.json.pop_until(1)?;
                let status = s.status.unwrap_or(Status::Unknown);
                self.json.string("Result", status.as_str())?;
                if self.verbose > 0 {
                    stats::json_summary(&mut self.json, s, self.threads)?;
                }
                if let Some((_, tree)) = &s.stats {
                    stats::json_tree(&mut self.json, "Stats", tree)?;
                }
                self.json.pop_until(0)?;
                writeln!(self.out())?;
            }
            Format::None => {}
        }
        self.out().flush()
    }

    /// Raw text (the ground program of `--mode=gringo`).
    pub fn raw(&mut self, text: &str) -> io::Result<()> {
        self.out().write_all(text.as_bytes())
    }

    /// Flushes standard output.
    pub fn flush(&mut self) -> io::Result<()> {
        self.out().flush()
    }
}

/// clasp's separator line of `-V2`.
const ROW_SEP: &str =
    "------------------------------------------------------------------------------------------|";

/// clasp's `prettify`: a long input name is cut to its last 38 characters after `...`.
fn prettify(name: &str) -> String {
    let chars: Vec<char> = name.chars().collect();
    if chars.len() < 40 {
        return name.to_string();
    }
    let tail: String = chars[chars.len() - 38..].iter().collect();
    format!("...{tail}")
}

#[cfg(test)]
mod tests {
    #[test]
    fn long_input_names_are_cut_as_clasp_cuts_them() {
        assert_eq!(super::prettify("t.lp"), "t.lp");
        let long = "/work/wt/cli-dropin/tests/lp/opt_optn.lp";
        assert_eq!(
            super::prettify(long),
            "...ork/wt/cli-dropin/tests/lp/opt_optn.lp"
        );
    }
}
