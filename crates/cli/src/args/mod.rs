//! Command-line arguments: clingo 5.8's options, parsed as clingo parses them, and the
//! `al` and `agent` subcommands of ours.
//!
//! Every option of clingo is in one table ([`table::CLINGO`]): its name, alias, kind of
//! value, help level and text, and the function that checks and applies its value. The
//! same table drives the parser ([`parse`], libpotassco's grammar: prefixes, `--no-x`,
//! grouped short flags, two phases of errors), the `--help` text (`help.rs`) and the
//! option page `docs/cli.md`. Each option is one of:
//!
//! - *the same* as clingo's (`--models`, `--quiet`, `--outf`, …);
//! - *mapped* to aspire's closest setting, said in its help and in `docs/cli.md`
//!   (`--heuristic=Vsids,92` is EVSIDS with decay 0.92, `--restarts=L,60` Luby's sequence
//!   of unit 60, `--configuration=trendy` the parts of trendy aspire has);
//! - *refused* with an error naming why, when aspire has nothing that means the same
//!   (`--heuristic=Berkmin`, `--lookahead`); the off value of such an option is accepted
//!   when it is aspire's behaviour anyway (`--sat-prepro=no`, `--no-init-moms`).
//!
//! No value is stored and ignored: a value is checked when it is applied, an invalid one
//! gives clingo's "invalid value" error (exit 1). Parsing never exits the process; it
//! returns a [`Command`] or an [`ArgError`], and `main` decides.

mod basic;
mod clasp;
mod parse;
mod search;
mod table;
mod value;

pub(crate) use parse::{Kind, Spec, Support};
pub use search::{Heuristic, Search};
pub(crate) use table::{AGENT, AL, CLINGO, GROUPS, TRIALS};

use std::fmt;

/// What the invocation asks for.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Ground and/or solve (the clingo-compatible modes).
    Run(Box<Args>),
    /// `--help[=n]`: the help text of level `n` (1 basic, 2 more, 3 all).
    Help(u8),
    /// `--version`.
    Version,
    /// `aspire al FILE…`: print the ASP translation of AL files.
    Al(AlArgs),
    /// `aspire agent run …`: run agent scenarios.
    Agent(AgentArgs),
    /// `aspire agent --help` or `aspire agent run --help`.
    AgentHelp,
    /// `aspire agent trials SPEC.toml …`.
    Trials(TrialsArgs),
    /// `aspire agent trials --help`.
    TrialsHelp,
}

/// `--mode`.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Ground and solve (default).
    Clingo,
    /// Ground only, write aspif (or `--text`).
    Gringo,
    /// Solve aspif input.
    Clasp,
    /// Parse only and print the canonical program (ours).
    Parse,
}

/// `--opt-mode`.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum OptMode {
    /// Find one optimal model, printing improving models (default).
    Opt,
    /// Find the optimum, then enumerate the optimal models.
    OptN,
    /// Enumerate models with costs below the bounds.
    Enum,
    /// Ignore optimisation statements.
    Ignore,
}

/// `--opt-strategy`.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum OptStrategy {
    /// Model-guided branch-and-bound.
    Bb,
    /// Core-guided (unsatisfiable-core) optimisation.
    Usc,
}

/// `--enum-mode`, as far as it changes what is computed.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum EnumMode {
    /// Answer sets (`auto`, `bt`, `record`: aspire enumerates by backtracking, clasp's
    /// `bt`, either way).
    Models,
    /// Brave consequences (union of models).
    Brave,
    /// Cautious consequences (intersection of models).
    Cautious,
}

/// `--project`.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum ProjectMode {
    /// Project onto `#project` atoms if there are any, else onto shown atoms.
    Auto,
    /// Project onto shown atoms.
    Show,
    /// Project onto `#project` atoms.
    Project,
}

/// `--cr-mode` (ours): the semantics of CR-rules.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum CrMode {
    /// As few applications as possible (cardinality-minimal; the default).
    Card,
    /// Set-inclusion minimal applications (crmodels' semantics).
    Subset,
}

/// `--outf`.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Outf {
    /// clingo's text (0, and any number clingo does not know).
    Text,
    /// The ASP competition format (1).
    Competition,
    /// JSON (2).
    Json,
    /// Nothing (3).
    None,
}

/// Which warnings and infos are printed (`-W`).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Warnings {
    /// `atom-undefined`: an atom occurring in no rule head.
    pub atom_undefined: bool,
    /// `file-included`: a file included twice.
    pub file_included: bool,
    /// `operation-undefined`: an undefined arithmetic operation.
    pub operation_undefined: bool,
    /// `variable-unbounded`: a variable with an unbounded domain.
    pub variable_unbounded: bool,
    /// `global-variable`: a global variable in a tuple of an aggregate element.
    pub global_variable: bool,
    /// `other`: everything else.
    pub other: bool,
}

impl Warnings {
    /// Every warning on (clingo's default).
    pub const ALL: Warnings = Warnings {
        atom_undefined: true,
        file_included: true,
        operation_undefined: true,
        variable_unbounded: true,
        global_variable: true,
        other: true,
    };
    /// Every warning off (`-Wnone`).
    pub const NONE: Warnings = Warnings {
        atom_undefined: false,
        file_included: false,
        operation_undefined: false,
        variable_unbounded: false,
        global_variable: false,
        other: false,
    };
}

impl Default for Warnings {
    fn default() -> Self {
        Warnings::ALL
    }
}

/// Printing levels of `--quiet=<models>,<costs>,<calls>`: 0 all, 1 last, 2 none.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Quiet {
    /// Models.
    pub models: u8,
    /// Optimisation values and consequence counts.
    pub costs: u8,
    /// Call steps.
    pub calls: u8,
}

/// The parsed command line of the solving modes.
#[derive(Clone, Debug, PartialEq)]
pub struct Args {
    /// Input files (`-` is standard input).
    pub files: Vec<String>,
    /// `-n`: number of models, 0 for all; `None` for clingo's default (1, or all under
    /// `optN` and brave/cautious consequences).
    pub models: Option<u64>,
    /// `-c id=term`, as given (checked when the program is loaded, as clingo does).
    pub consts: Vec<String>,
    /// `--mode`.
    pub mode: Mode,
    /// `--text` or `--output=text`.
    pub text: bool,
    /// `-W`.
    pub warnings: Warnings,
    /// `--outf`.
    pub outf: Outf,
    /// `--stats[=N]`: 0 off, 1 basic, 2 full.
    pub stats: u8,
    /// `--time-limit` in seconds (`None`: no limit).
    pub time_limit: Option<u64>,
    /// `--verbose`/`-V` level (default 1).
    pub verbose: u32,
    /// `--quiet`/`-q` as given: models, costs and calls, each `None` when not given.
    pub quiet: [Option<u8>; 3],
    /// `--opt-mode`.
    pub opt_mode: OptMode,
    /// Initial bounds of `--opt-mode=…,b1,b2`.
    pub opt_bounds: Vec<i64>,
    /// `--enum-mode`.
    pub enum_mode: EnumMode,
    /// `--enum-mode=domRec` (enumeration over domain atoms).
    pub dom_rec: bool,
    /// `--project`.
    pub project: Option<ProjectMode>,
    /// The search options (`--configuration`, `--heuristic`, `--restarts`, …).
    pub search: Search,
    /// `--out-ifs`: the separator between the atoms of a model.
    pub ifs: char,
    /// `--out-hide-aux`: hide atoms whose name starts with `_`.
    pub hide_aux: bool,
    /// `--verify` (ours): check every printed model with the independent checker.
    pub verify: bool,
    /// `--cr-mode` (ours).
    pub cr_mode: CrMode,
    /// `-t`/`--parallel-mode` thread count: the threads of the compete portfolio.
    pub threads: u32,
    /// `--help[=n]`, when given.
    pub help: Option<u8>,
    /// `--version`, when given.
    pub version: bool,
}

impl Default for Args {
    fn default() -> Self {
        Args {
            files: Vec::new(),
            models: None,
            consts: Vec::new(),
            mode: Mode::Clingo,
            text: false,
            warnings: Warnings::ALL,
            outf: Outf::Text,
            stats: 0,
            time_limit: None,
            verbose: 1,
            quiet: [None; 3],
            opt_mode: OptMode::Opt,
            opt_bounds: Vec::new(),
            enum_mode: EnumMode::Models,
            dom_rec: false,
            project: None,
            search: Search::default(),
            ifs: ' ',
            hide_aux: false,
            verify: false,
            cr_mode: CrMode::Card,
            threads: 1,
            help: None,
            version: false,
        }
    }
}

impl Args {
    /// The quiet levels in effect (clasp's rules): costs follow models unless given;
    /// the competition format prints only the last model and costs by default; each
    /// level is at most 2.
    pub fn quiet(&self) -> Quiet {
        let default = if self.outf == Outf::Competition { 1 } else { 0 };
        let models = self.quiet[0].unwrap_or(default).min(2);
        let costs = self.quiet[1].or(self.quiet[0]).unwrap_or(default).min(2);
        let calls = self.quiet[2].unwrap_or(2).min(2);
        Quiet {
            models,
            costs,
            calls,
        }
    }
}

/// `aspire al FILE…`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct AlArgs {
    /// The AL files, compiled together as one domain.
    pub files: Vec<String>,
    /// `-W`.
    pub warnings: Warnings,
    /// `--help`.
    pub help: bool,
}

/// `aspire agent run [--json] [--stats] [--trace] [--controller=ati|tp] [FILE|DIR]…`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct AgentArgs {
    /// Scenario files or directories (none: the built-in scenarios).
    pub paths: Vec<String>,
    /// `--json`: one JSON object per step.
    pub json: bool,
    /// `--stats`: solver statistics per step.
    pub stats: bool,
    /// `--trace`: the whole trace of a long run, not a progress line and a summary.
    pub trace: bool,
    /// `--controller=ati|tp`: who acts, overriding the scenarios' `controller`.
    pub controller: Option<aspire_agent::Controller>,
    /// `--help`.
    pub help: bool,
}

/// `aspire agent trials [--csv FILE] [--svg FILE] [--jobs N] SPEC.toml`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct TrialsArgs {
    /// The trial specification.
    pub spec: Vec<String>,
    /// `--csv`: one row per trial and controller, written to this file.
    pub csv: Option<String>,
    /// `--svg`: the chart, written to this file.
    pub svg: Option<String>,
    /// `--jobs`: worker threads (0: one per core).
    pub jobs: usize,
    /// `--help`.
    pub help: bool,
}

/// A malformed command line (exit code 1, as clingo's).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ArgError {
    /// An error of an option context: unknown, ambiguous, invalid value, repeated.
    Context {
        /// `<aspire>` or a subcommand's.
        context: &'static str,
        /// The message after the context.
        message: String,
    },
    /// A value is missing or not allowed (libpotassco's `SyntaxError`).
    Syntax(String),
    /// An option (or value) clingo has and aspire does not.
    Refused {
        /// The option's name.
        option: &'static str,
        /// Its value as given.
        value: String,
        /// Why aspire cannot honour it.
        why: String,
    },
    /// Any other message (clingo's `Could not open config file 'x'`).
    Plain(String),
    /// The arguments of a subcommand do not fit it.
    Usage(String),
}

impl fmt::Display for ArgError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ArgError::Context { context, message } => {
                write!(f, "In context '{context}': {message}")
            }
            ArgError::Syntax(m) => write!(f, "SyntaxError: {m}"),
            ArgError::Refused { option, value, why } => {
                let shown = match value.as_str() {
                    "1" => format!("--{option}"),
                    v => format!("--{option}={v}"),
                };
                write!(
                    f,
                    "'{shown}' is not supported by aspire: {why} (see docs/cli.md)"
                )
            }
            ArgError::Plain(m) | ArgError::Usage(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for ArgError {}

/// Why an option's value was not applied.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Bad {
    /// clingo would not accept it either.
    Invalid,
    /// clingo accepts it; aspire has nothing that means the same.
    Refused(String),
    /// An error with its own message.
    Message(String),
}

/// The usage line of `aspire agent trials`.
pub const TRIALS_USAGE: &str =
    "usage: aspire agent trials [--csv FILE] [--svg FILE] [--jobs N] SPEC.toml";

/// Parses the arguments after the program name.
pub fn parse<I, S>(argv: I) -> Result<Command, ArgError>
where
    I: IntoIterator<Item = S>,
    S: Into<String>,
{
    let argv: Vec<String> = argv.into_iter().map(Into::into).collect();
    match argv.first().map(String::as_str) {
        Some("al") => {
            let mut a = AlArgs::default();
            AL.parse(&argv[1..], &mut a)?;
            Ok(Command::Al(a))
        }
        Some("agent") => match argv.get(1).map(String::as_str) {
            Some("run") => {
                let mut a = AgentArgs::default();
                AGENT.parse(&argv[2..], &mut a)?;
                Ok(if a.help {
                    Command::AgentHelp
                } else {
                    Command::Agent(a)
                })
            }
            Some("trials") => {
                let mut a = TrialsArgs::default();
                TRIALS.parse(&argv[2..], &mut a)?;
                if a.help {
                    return Ok(Command::TrialsHelp);
                }
                if a.spec.len() != 1 {
                    return Err(ArgError::Usage(TRIALS_USAGE.to_string()));
                }
                Ok(Command::Trials(a))
            }
            Some("--help" | "-h") if argv.len() == 2 => Ok(Command::AgentHelp),
            _ => Err(ArgError::Usage(format!(
                "usage: aspire agent run [--json] [--stats] [--trace] [--controller=ati|tp] [FILE.toml|DIR]...\n       {TRIALS_USAGE}"
            ))),
        },
        _ => {
            let mut a = Args::default();
            CLINGO.parse(&argv, &mut a)?;
            // With the domain heuristic, clingo's `domRec` enumerates the models that are
            // minimal with respect to the heuristic's signs: another output, not ignored.
            if a.dom_rec && a.search.effective().heuristic == Some(Heuristic::Domain) {
                return Err(ArgError::Refused {
                    option: "enum-mode",
                    value: "domRec".to_string(),
                    why: "domain-based enumeration (domRec) is not implemented".to_string(),
                });
            }
            Ok(if let Some(level) = a.help {
                Command::Help(level)
            } else if a.version {
                Command::Version
            } else {
                Command::Run(Box::new(a))
            })
        }
    }
}

#[cfg(test)]
mod tests;
