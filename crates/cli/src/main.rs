//! The `aspire` binary: clingo-compatible options, output and exit codes.
//!
//! `main` parses the arguments ([`args`]), dispatches to a mode, and turns every error
//! into a message on standard error and exit code 65, as clingo does. No library below
//! exits the process.

/// The allocator of the binary: aspire's grounder and solver allocate many small
/// objects, and mimalloc measured more than twice as fast as the system allocator on an
/// agent step (docs/PERFORMANCE.md). Libraries leave the choice to their embedder.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

mod args;
mod cpu;
mod help;
mod incmode;
mod interrupt;
mod output;
mod run;
mod verify;

use aspire_base::{Diagnostics, SourceMap, Strings};
use aspire_engine::Loader;
use std::process::ExitCode;

/// clingo's exit code for errors in the input or the command line.
const EXIT_ERROR: u8 = 65;

fn main() -> ExitCode {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let args = match args::parse(argv) {
        Ok(a) => a,
        Err(e) => {
            eprintln!("*** ERROR: (aspire): {e}");
            eprintln!("*** Info : (aspire): Try '--help' for usage information");
            return ExitCode::from(EXIT_ERROR);
        }
    };
    interrupt::install();
    match args.command {
        args::Command::Help => {
            print!("{}", help::HELP);
            ExitCode::SUCCESS
        }
        args::Command::Version => {
            println!("aspire version {}", env!("CARGO_PKG_VERSION"));
            ExitCode::SUCCESS
        }
        args::Command::Run if args.mode == args::Mode::Parse => run_parse(&args),
        args::Command::Run => run::run(&args),
        args::Command::Al => run_al(&args),
        args::Command::AgentRun => run_agent(&args),
    }
}

/// `--mode=parse`: print the canonical program of every input, or the errors.
fn run_parse(args: &args::Args) -> ExitCode {
    let (mut sources, mut strings, mut diags) =
        (SourceMap::new(), Strings::new(), Diagnostics::new());
    let mut loader = Loader::new();
    let files = if args.files.is_empty() {
        vec!["-".to_string()]
    } else {
        args.files.clone()
    };
    for f in &files {
        loader.load_path(f, &mut sources, &mut strings, &mut diags);
    }
    run::report(&diags, &sources, &args.warnings);
    if diags.has_errors() {
        eprintln!("*** ERROR: (aspire): parsing failed");
        return ExitCode::from(EXIT_ERROR);
    }
    let mut out = String::new();
    for l in &loader.loaded {
        out.push_str(&aspire_syntax::print::program_to_string(
            &l.program, &strings,
        ));
    }
    if !out.is_empty() && !out.ends_with('\n') {
        out.push('\n');
    }
    print!("{out}");
    ExitCode::SUCCESS
}

/// `aspire al FILE.al...`: print the ASP translation of AL files (compiled together as
/// one domain).
fn run_al(args: &args::Args) -> ExitCode {
    if args.files.is_empty() {
        eprintln!("*** ERROR: (aspire): usage: aspire al FILE.al...");
        return ExitCode::from(EXIT_ERROR);
    }
    let mut sources = SourceMap::new();
    let mut strings = Strings::new();
    let mut files = Vec::new();
    for f in &args.files {
        match std::fs::read_to_string(f) {
            Ok(text) => files.push(sources.add(f.as_str(), text)),
            Err(_) => {
                eprintln!("<cmd>: error: file could not be opened:\n  {f}\n");
                return ExitCode::from(EXIT_ERROR);
            }
        }
    }
    match aspire_al::compile(&sources, &files, &mut strings) {
        Ok(t) => {
            run::report(&t.warnings, &sources, &args.warnings);
            let mut out = aspire_syntax::print::program_to_string(&t.program, &strings);
            if !out.ends_with('\n') {
                out.push('\n');
            }
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(d) => {
            run::report(&d, &sources, &args.warnings);
            eprintln!("*** ERROR: (aspire): translation failed");
            ExitCode::from(EXIT_ERROR)
        }
    }
}

/// Reads a scenario file and runs it; the files its domain names are read relative to
/// the scenario's directory.
fn run_scenario_file(path: &std::path::Path, config: &aspire_agent::Config) -> AgentRun {
    let text = std::fs::read_to_string(path).map_err(|e| {
        let message = format!("{}: the scenario could not be read: {e}", path.display());
        (None, message)
    })?;
    let dir = path.parent().unwrap_or(std::path::Path::new("."));
    let read = |p: &std::path::Path| std::fs::read_to_string(p);
    aspire_agent::run_text(&path.display().to_string(), &text, dir, &read, config)
        .map_err(agent_error)
}

/// A run of the agent: its trace, or the trace so far (if it started) and the message.
type AgentRun = Result<aspire_agent::Trace, (Option<aspire_agent::Trace>, String)>;

fn agent_error(e: aspire_agent::Error) -> (Option<aspire_agent::Trace>, String) {
    (e.trace().cloned(), e.to_string())
}

/// `aspire agent run [--json] [--stats] [FILE|DIR]...`: run agent scenarios (the six
/// built-in robot scenarios when no path is given; a directory means its `*.toml`
/// files in name order).
fn run_agent(args: &args::Args) -> ExitCode {
    let stats = args.stats > 0;
    let config = aspire_agent::Config::default();
    let mut runs: Vec<AgentRun> = Vec::new();
    if args.files.is_empty() {
        for i in 0..aspire_agent::BUILTIN_SCENARIOS.len() {
            runs.push(aspire_agent::run_builtin(i, &config).map_err(agent_error));
        }
    } else {
        for f in &args.files {
            let path = std::path::Path::new(f);
            if path.is_dir() {
                let mut entries: Vec<_> = match std::fs::read_dir(path) {
                    Ok(rd) => rd
                        .filter_map(|e| e.ok().map(|e| e.path()))
                        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
                        .collect(),
                    Err(e) => {
                        eprintln!("*** ERROR: (aspire): {f}: {e}");
                        return ExitCode::from(EXIT_ERROR);
                    }
                };
                entries.sort();
                for p in entries {
                    runs.push(run_scenario_file(&p, &config));
                }
            } else {
                runs.push(run_scenario_file(path, &config));
            }
        }
    }
    let mut failed = false;
    let mut out = String::new();
    let render = |t: &aspire_agent::Trace, out: &mut String| {
        if args.json {
            out.push_str(&aspire_agent::trace::json_lines(t, stats));
        } else {
            out.push_str(&aspire_agent::trace::text(t, stats));
            out.push('\n');
        }
    };
    for r in runs {
        match r {
            Ok(t) => render(&t, &mut out),
            Err((partial, e)) => {
                // A run that started stops with the trace of the steps before.
                if let Some(t) = &partial {
                    render(t, &mut out);
                }
                print!("{out}");
                out.clear();
                eprint!("{e}");
                if !e.ends_with('\n') {
                    eprintln!();
                }
                eprintln!("*** ERROR: (aspire): the scenario could not be run");
                failed = true;
            }
        }
    }
    print!("{out}");
    if failed {
        ExitCode::from(EXIT_ERROR)
    } else {
        ExitCode::SUCCESS
    }
}
