//! The `aspire` binary: clingo-compatible options, output and exit codes.
//!
//! `main` parses the arguments ([`args`]), dispatches to a mode, and turns every error
//! into a message on standard error and clingo's exit code: 1 for the command line, 65
//! for the input. No library below exits the process. Standard error may be closed:
//! its writes ([`eout!`]) ignore failures instead of panicking.

/// The allocator of the binary: mimalloc, exiting as clingo does when memory runs out
/// ([`memory`]).
#[global_allocator]
static GLOBAL: memory::Allocator = memory::Allocator;

/// Writes a line to standard error, ignoring a failure (a closed standard error must
/// not stop, let alone crash, a run).
#[macro_export]
macro_rules! eout {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr().lock(), $($arg)*);
    }};
}

mod agent;
mod args;
mod cpu;
mod help;
mod incmode;
mod interrupt;
mod memory;
mod output;
mod run;
mod solve;
mod trials;
mod verify;

use aspire_base::{Diagnostics, SourceMap, Strings};
use aspire_engine::Loader;
use std::io::Write as _;
use std::process::ExitCode;
use std::time::Instant;

/// clingo's exit code for errors in the input.
const EXIT_ERROR: u8 = 65;

/// clingo's exit code for errors in the command line.
const EXIT_USAGE: u8 = 1;

/// Writes text to standard error, ignoring a failure.
pub(crate) fn err_text(text: &str) {
    let _ = std::io::stderr().lock().write_all(text.as_bytes());
}

/// Writes text to standard output; `false` if it could not be written.
pub(crate) fn out_text(text: &str) -> bool {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|_| out.flush())
        .is_ok()
}

/// The stack of the thread that runs aspire. Parsing, rewriting, grounding and printing
/// walk terms recursively, up to [`aspire_syntax::MAX_DEPTH`] levels deep, and the
/// grounder's join recurses once per body literal; a term 100,000 levels deep needs
/// about a hundred megabytes of stack (measured in the release and the test build), a
/// body of 100,000 literals less. The memory is only address space until a deep input
/// touches it.
const STACK_BYTES: usize = 1 << 30;

/// Runs [`run_main`] on a thread with a [`STACK_BYTES`] stack. Where the address space
/// is too small for it (`ulimit -v`), a smaller stack is tried, and at last the main
/// thread's own, so a constrained system still runs every ordinary input.
fn main() -> ExitCode {
    for bytes in [STACK_BYTES, STACK_BYTES / 4] {
        let spawned = std::thread::Builder::new()
            .name("aspire".to_string())
            .stack_size(bytes)
            .spawn(run_main);
        if let Ok(handle) = spawned {
            // A panic was already reported by the panic hook; exit as Rust's main does.
            return handle.join().unwrap_or(ExitCode::from(101));
        }
    }
    run_main()
}

fn run_main() -> ExitCode {
    let start = Instant::now();
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let command = match args::parse(argv) {
        Ok(c) => c,
        Err(e) => {
            eout!("*** ERROR: (aspire): {e}");
            eout!("*** Info : (aspire): Try '--help' for usage information");
            return ExitCode::from(EXIT_USAGE);
        }
    };
    interrupt::install();
    match command {
        args::Command::Help(level) => {
            out_text(&help::text(level));
            ExitCode::SUCCESS
        }
        args::Command::Version => {
            out_text(&format!(
                "aspire version {}\nAddress model: {}-bit\n",
                env!("CARGO_PKG_VERSION"),
                usize::BITS
            ));
            ExitCode::SUCCESS
        }
        args::Command::Run(args) if args.mode == args::Mode::Parse => run_parse(&args),
        args::Command::Run(args) => run::run(&args, start),
        args::Command::Al(a) if a.help => {
            out_text(help::AL);
            ExitCode::SUCCESS
        }
        args::Command::Al(a) => run_al(&a),
        args::Command::AgentHelp => {
            out_text(help::AGENT);
            ExitCode::SUCCESS
        }
        args::Command::Agent(a) => run_agent(&a),
        args::Command::TrialsHelp => {
            out_text(help::TRIALS);
            ExitCode::SUCCESS
        }
        args::Command::Trials(a) => trials::run(&a),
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
        eout!("*** ERROR: (aspire): parsing failed");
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
    if out_text(&out) {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(run::EXIT_PIPE)
    }
}

/// `aspire al FILE.al...`: print the ASP translation of AL files (compiled together as
/// one domain).
fn run_al(args: &args::AlArgs) -> ExitCode {
    if args.files.is_empty() {
        eout!("*** ERROR: (aspire): usage: aspire al FILE.al...");
        return ExitCode::from(EXIT_USAGE);
    }
    let mut sources = SourceMap::new();
    let mut strings = Strings::new();
    let mut files = Vec::new();
    let mut diags = Diagnostics::new();
    for f in &args.files {
        match std::fs::read(f) {
            Ok(bytes) => match sources.add_bytes(f.as_str(), bytes) {
                Ok(file) => files.push(file),
                Err(d) => diags.push(d),
            },
            Err(_) => {
                eout!("<cmd>: error: file could not be opened:\n  {f}\n");
                return ExitCode::from(EXIT_ERROR);
            }
        }
    }
    if diags.has_errors() {
        run::report(&diags, &sources, &args.warnings);
        eprintln!("*** ERROR: (aspire): translation failed");
        return ExitCode::from(EXIT_ERROR);
    }
    match aspire_al::compile(&sources, &files, &mut strings) {
        Ok(t) => {
            run::report(&t.warnings, &sources, &args.warnings);
            let mut out = aspire_syntax::print::program_to_string(&t.program, &strings);
            if !out.ends_with('\n') {
                out.push('\n');
            }
            if out_text(&out) {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(run::EXIT_PIPE)
            }
        }
        Err(d) => {
            run::report(&d, &sources, &args.warnings);
            eout!("*** ERROR: (aspire): translation failed");
            ExitCode::from(EXIT_ERROR)
        }
    }
}

/// A scenario to run: built in (by index) or a file.
enum Job {
    Builtin(usize),
    File(std::path::PathBuf),
}

/// Reads a scenario file and runs it, its steps fed to `watch` as they are played; the
/// files its domain names are read relative to the scenario's directory.
fn run_scenario_file(
    path: &std::path::Path,
    config: &aspire_agent::Config,
    watch: &mut agent::Watch,
) -> AgentRun {
    let bytes = std::fs::read(path).map_err(|e| {
        let message = format!("{}: the scenario could not be read: {e}", path.display());
        (None, message)
    })?;
    let dir = path.parent().unwrap_or(std::path::Path::new("."));
    let read = |p: &std::path::Path| std::fs::read(p);
    let name = path.display().to_string();
    run_streaming(&name, bytes, dir, &read, config, watch)
}

/// Runs a scenario read as `bytes`, its steps fed to `watch` (which keeps them).
fn run_streaming(
    name: &str,
    bytes: Vec<u8>,
    dir: &std::path::Path,
    read: aspire_agent::ReadFile<'_>,
    config: &aspire_agent::Config,
    watch: &mut agent::Watch,
) -> AgentRun {
    // The scenario's name (for the progress line) is only known once it is read.
    let label = name.to_string();
    aspire_agent::run_bytes_streaming(
        name,
        bytes,
        dir,
        read,
        config,
        &mut |s| watch.step(s, &label),
        false,
    )
    .map_err(agent_error)
}

/// A run of the agent: its trace, or the trace so far (if it started) and the message.
type AgentRun = Result<aspire_agent::Trace, (Option<Box<aspire_agent::Trace>>, String)>;

fn agent_error(e: aspire_agent::Error) -> (Option<Box<aspire_agent::Trace>>, String) {
    (e.trace().cloned().map(Box::new), e.to_string())
}

/// `aspire agent run [--json] [--stats] [--trace] [FILE|DIR]...`: run agent scenarios
/// (the six built-in robot scenarios when no path is given; a directory means its
/// `*.toml` files in name order), each printed when it ends ([`agent`]).
fn run_agent(args: &args::AgentArgs) -> ExitCode {
    let config = aspire_agent::Config {
        controller: args.controller,
        ..aspire_agent::Config::default()
    };
    let mut jobs: Vec<Job> = Vec::new();
    if args.paths.is_empty() {
        jobs.extend((0..aspire_agent::BUILTIN_SCENARIOS.len()).map(Job::Builtin));
    } else {
        for f in &args.paths {
            let path = std::path::Path::new(f);
            if path.is_dir() {
                let mut entries: Vec<_> = match std::fs::read_dir(path) {
                    Ok(rd) => rd
                        .filter_map(|e| e.ok().map(|e| e.path()))
                        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
                        .collect(),
                    Err(e) => {
                        eout!("*** ERROR: (aspire): {f}: {e}");
                        return ExitCode::from(EXIT_ERROR);
                    }
                };
                entries.sort();
                jobs.extend(entries.into_iter().map(Job::File));
            } else {
                jobs.push(Job::File(path.to_path_buf()));
            }
        }
    }
    let mut failed = false;
    let mut out = String::new();
    let render = |t: aspire_agent::Trace, watch: agent::Watch, out: &mut String| {
        // The warnings about a scenario go to standard error, before its trace.
        if !t.warnings.is_empty() {
            out_text(out);
            out.clear();
            for w in &t.warnings {
                err_text(&w.text);
            }
        }
        out.push_str(&watch.finish(t));
    };
    for job in jobs {
        let mut watch = agent::Watch::new(args);
        let r = match &job {
            Job::Builtin(i) => {
                let (name, text) = aspire_agent::BUILTIN_SCENARIOS[*i];
                let dir = std::path::Path::new("domain/scenarios");
                let bytes = text.as_bytes().to_vec();
                run_streaming(
                    name,
                    bytes,
                    dir,
                    &aspire_agent::no_files,
                    &config,
                    &mut watch,
                )
            }
            Job::File(p) => run_scenario_file(p, &config, &mut watch),
        };
        match r {
            Ok(t) => render(t, watch, &mut out),
            Err((partial, e)) => {
                // A run that started stops with the trace of the steps before.
                if let Some(t) = partial {
                    render(*t, watch, &mut out);
                }
                out_text(&out);
                out.clear();
                err_text(&e);
                if !e.ends_with('\n') {
                    err_text("\n");
                }
                eout!("*** ERROR: (aspire): the scenario could not be run");
                failed = true;
            }
        }
        // A scenario's trace is out before the next one runs.
        out_text(&out);
        out.clear();
    }
    out_text(&out);
    if failed {
        ExitCode::from(EXIT_ERROR)
    } else {
        ExitCode::SUCCESS
    }
}
