//! The `aspire` binary: clingo-compatible options, output and exit codes.
//!
//! `main` parses the arguments ([`args`]), dispatches to a mode, and turns every error
//! into a message on standard error and exit code 65, as clingo does. No library below
//! exits the process.

/// The allocator of the binary: mimalloc, exiting as clingo does when memory runs out
/// ([`memory`]).
#[global_allocator]
static GLOBAL: memory::Allocator = memory::Allocator;

mod args;
mod cpu;
mod help;
mod incmode;
mod interrupt;
mod memory;
mod output;
mod run;
mod verify;

use aspire_base::{Diagnostics, SourceMap, Strings};
use aspire_engine::Loader;
use std::process::ExitCode;

/// clingo's exit code for errors in the input or the command line.
const EXIT_ERROR: u8 = 65;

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
    let mut diags = Diagnostics::new();
    for f in &args.files {
        match std::fs::read(f) {
            Ok(bytes) => match sources.add_bytes(f.as_str(), bytes) {
                Ok(file) => files.push(file),
                Err(d) => diags.push(d),
            },
            Err(_) => {
                eprintln!("<cmd>: error: file could not be opened:\n  {f}\n");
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

/// `aspire agent run [--json] [--stats] [FILE|DIR]...`: run agent scenarios (the six
/// built-in robot scenarios when no path is given; a directory means its `*.toml`
/// files in name order).
fn run_agent(args: &args::Args) -> ExitCode {
    let stats = args.stats > 0;
    let mut runs: Vec<Result<aspire_agent::Trace, aspire_agent::Error>> = Vec::new();
    if args.files.is_empty() {
        for i in 0..aspire_agent::BUILTIN_SCENARIOS.len() {
            runs.push(aspire_agent::run_builtin(i));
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
                    runs.push(aspire_agent::run_file(&p));
                }
            } else {
                runs.push(aspire_agent::run_file(path));
            }
        }
    }
    let mut failed = false;
    let mut out = String::new();
    for r in runs {
        match r {
            Ok(t) => {
                if args.json {
                    out.push_str(&aspire_agent::trace::json_lines(&t, stats));
                } else {
                    out.push_str(&aspire_agent::trace::text(&t, stats));
                    out.push('\n');
                }
            }
            Err(e) => {
                print!("{out}");
                out.clear();
                eprint!("{e}");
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
