//! The solving modes: `--mode=clingo` (ground and solve), `--mode=gringo` (ground and
//! write aspif or text), `--mode=clasp` (solve aspif).
//!
//! Exit codes follow clasp (`clasp_app.h`): a bitwise or of 10 (a model was found),
//! 20 (the search space was exhausted) and 1 (interrupted); 65 for errors in the
//! input. So UNSAT is 20, all models found or the optimum proven is 30, and a plain SAT
//! is 10. A closed standard output stops the search; the exit code is then 141, what a
//! shell reports for clingo killed by SIGPIPE.

use crate::args::{self, Args, Mode};
use crate::output::{Printer, Status, Summary, Times};
use crate::solve;
use aspire_base::{Diagnostics, Severity, SourceMap};
use aspire_engine::{Control, Options};
use aspire_solve::{EnumMode, OptMode, OptStrategy, SolveConfig};
use std::io::Read;
use std::process::ExitCode;
use std::time::Instant;

/// clingo's exit code for errors.
pub const EXIT_ERROR: u8 = 65;

/// The exit code after standard output was closed.
pub const EXIT_PIPE: u8 = 141;

/// Prints diagnostics to standard error, filtered by the `-W` switches, in clingo's
/// words: `file:line:col: severity: message` (`<cmd>` for the command line's files),
/// and, when standard error is a terminal, the source line under it.
pub fn report(diags: &Diagnostics, sources: &SourceMap, w: &args::Warnings) {
    use std::io::IsTerminal as _;
    let snippets = std::io::stderr().is_terminal();
    let mut text = String::new();
    for d in diags.iter() {
        let shown = match d.severity {
            Severity::Error | Severity::Note => true,
            _ => {
                let m = &d.message;
                if m.starts_with("atom does not occur in any rule head") {
                    w.atom_undefined
                } else if m.starts_with("already included file") {
                    w.file_included
                } else if m.starts_with("operation undefined") {
                    w.operation_undefined
                } else if m.contains("global variable") {
                    w.global_variable
                } else {
                    w.other
                }
            }
        };
        if !shown {
            continue;
        }
        if d.span.is_none() {
            text.push_str(&format!(
                "<cmd>: {}: {}\n\n",
                d.severity.as_str(),
                d.message
            ));
        } else if snippets {
            text.push_str(&d.render(sources));
        } else {
            text.push_str(&d.render_plain(sources));
        }
    }
    crate::err_text(&text);
}

/// The engine options an invocation asks for.
pub fn options(args: &Args, consts: Vec<(String, String)>) -> Options {
    let search = args.search.effective();
    let solve = SolveConfig {
        cdcl: args.search.cdcl(),
        enum_mode: match args.enum_mode {
            args::EnumMode::Brave => EnumMode::Brave,
            args::EnumMode::Cautious => EnumMode::Cautious,
            args::EnumMode::Models => EnumMode::Models,
        },
        opt_mode: match args.opt_mode {
            args::OptMode::Opt => OptMode::Opt,
            args::OptMode::OptN => OptMode::OptN,
            args::OptMode::Enum => OptMode::Enum,
            args::OptMode::Ignore => OptMode::Ignore,
        },
        opt_bounds: args.opt_bounds.clone(),
        opt_strategy: match search.opt_strategy {
            Some(args::OptStrategy::Bb) => OptStrategy::Bb,
            Some(args::OptStrategy::Usc) => OptStrategy::Usc,
            None => OptStrategy::default(),
        },
        domain: search.heuristic == Some(args::Heuristic::Domain),
        dom_mod: search.dom_mod.flatten(),
        threads: args.threads as usize,
        ..SolveConfig::default()
    };
    let ground = aspire_ground::Config {
        warn_atom_undefined: args.warnings.atom_undefined,
        warn_operation_undefined: args.warnings.operation_undefined,
        ..aspire_ground::Config::default()
    };
    // clasp's default (`Enumerator::init`): one model, but all of them when the
    // enumeration is exhaustive by nature (brave and cautious consequences, optN).
    let exhaustive =
        args.enum_mode != args::EnumMode::Models || args.opt_mode == args::OptMode::OptN;
    let models = args.models.unwrap_or(if exhaustive { 0 } else { 1 });
    Options {
        cr_subset: args.cr_mode == args::CrMode::Subset,
        consts,
        ground,
        solve,
        models,
    }
}

/// The `-c` options as `(id, term)` pairs, or the first malformed one.
fn consts(args: &Args) -> Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    for raw in &args.consts {
        let ok = raw.split_once('=').filter(|(id, term)| {
            let id = id.trim();
            id.chars()
                .next()
                .is_some_and(|c| c.is_ascii_lowercase() || c == '_')
                && id
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '\'')
                && !term.trim().is_empty()
        });
        match ok {
            Some((id, term)) => out.push((id.trim().to_string(), term.trim().to_string())),
            None => {
                return Err(format!(
                    "<{raw}>:1:1: error: syntax error, expected <id>=<term>\n"
                ));
            }
        }
    }
    Ok(out)
}

/// An input error in a solving mode: clingo prints `UNKNOWN` and the summary on
/// standard output, the errors on standard error, and exits with 65.
pub(crate) fn input_error(printer: &mut Printer, start: Instant, what: &str) -> ExitCode {
    let _ = printer.empty_call();
    let summary = Summary {
        status: Some(Status::Unknown),
        calls: 1,
        times: Times {
            total: start.elapsed().as_secs_f64(),
            cpu: crate::cpu::process_seconds(start.elapsed().as_secs_f64()),
            ..Times::default()
        },
        ..Summary::default()
    };
    let _ = printer.summary(&summary);
    eout!("*** ERROR: (aspire): {what}");
    ExitCode::from(EXIT_ERROR)
}

fn files_of(args: &Args) -> Vec<String> {
    if args.files.is_empty() {
        vec!["-".to_string()]
    } else {
        args.files.clone()
    }
}

/// Whether an input is aspif (clasp's detection: the text starts with `asp `).
fn is_aspif(bytes: &[u8]) -> bool {
    bytes.starts_with(b"asp ")
}

/// The inputs of `--mode=clingo` when they are all aspif, as clingo reads them: solved
/// directly, not grounded. Standard input is read here (to look at it); when it is a
/// logic program its text is handed back for loading.
enum Inputs {
    /// Every input is aspif: their concatenated bytes.
    Aspif(Vec<u8>),
    /// Logic programs; the bytes of standard input when it was read.
    Programs(Option<Vec<u8>>),
}

fn classify_inputs(files: &[String]) -> Result<Inputs, String> {
    let mut stdin_bytes = None;
    let mut aspif = Vec::new();
    let mut kinds = Vec::new();
    for f in files {
        let bytes = if f == "-" {
            let mut b = Vec::new();
            std::io::stdin()
                .read_to_end(&mut b)
                .map_err(|e| format!("file could not be opened:\n  <stdin>: {e}"))?;
            stdin_bytes = Some(b.clone());
            b
        } else {
            // Only the first bytes decide; an unreadable file is reported by the loader.
            let mut head = [0u8; 4];
            let n = std::fs::File::open(f)
                .and_then(|mut file| file.read(&mut head))
                .unwrap_or(0);
            if is_aspif(&head[..n]) {
                std::fs::read(f).map_err(|e| format!("file could not be opened:\n  {f}: {e}"))?
            } else {
                head[..n].to_vec()
            }
        };
        let a = is_aspif(&bytes);
        if a {
            aspif.extend_from_slice(&bytes);
        }
        kinds.push(a);
    }
    if !kinds.is_empty() && kinds.iter().all(|&a| a) {
        return Ok(Inputs::Aspif(aspif));
    }
    if kinds.iter().any(|&a| a) {
        return Err("aspif input cannot be combined with logic programs".to_string());
    }
    Ok(Inputs::Programs(stdin_bytes))
}

/// `--mode=clingo` (and `--text` without a mode: ground and print text). Aspif input is
/// solved as in `--mode=clasp`.
pub fn clingo(args: &Args, start: Instant) -> ExitCode {
    let files = files_of(args);
    let mut printer = Printer::new(args);
    if !args.text && printer.header(&args.files).is_err() {
        return ExitCode::from(EXIT_PIPE);
    }
    let consts = match consts(args) {
        Ok(c) => c,
        Err(e) => {
            crate::err_text(&e);
            return input_error(&mut printer, start, "parsing failed");
        }
    };
    let stdin_text = match classify_inputs(&files) {
        Ok(Inputs::Aspif(input)) if !args.text => {
            return clasp_input(args, consts, &files, input, printer, start);
        }
        Ok(Inputs::Aspif(_)) => {
            eout!("*** ERROR: (aspire): --text needs a logic program, not aspif");
            return ExitCode::from(EXIT_ERROR);
        }
        Ok(Inputs::Programs(t)) => t,
        Err(e) => return input_error(&mut printer, start, &e),
    };
    let mut ctl = Control::new(options(args, consts));
    for f in &files {
        match (f.as_str(), &stdin_text) {
            ("-", Some(bytes)) => ctl.add_bytes("<stdin>", bytes.clone()),
            _ => ctl.load(f),
        }
    }
    if args.text {
        return gringo_output(args, &mut ctl);
    }
    if args.verify {
        ctl.keep_programs();
    }
    if ctl.incmode() {
        return crate::incmode::run(args, &mut ctl, &mut printer, start);
    }
    ctl.set_ground_stop(solve::ground_stop(args, start));
    let grounded = ctl.ground().map(|_| ());
    let diags = ctl.take_diagnostics();
    report(&diags, ctl.sources(), &args.warnings);
    if let Err(e) = grounded {
        if let Some(code) = solve::ground_stopped(&e, &mut printer, start) {
            return code;
        }
        return input_error(&mut printer, start, &e.to_string());
    }
    solve::solve_and_print(args, &mut ctl, &mut printer, start)
}

/// `--mode=gringo`: write aspif (or text with `--text`).
pub fn gringo(args: &Args) -> ExitCode {
    let consts = match consts(args) {
        Ok(c) => c,
        Err(e) => {
            crate::err_text(&e);
            eout!("*** ERROR: (aspire): parsing failed");
            return ExitCode::from(EXIT_ERROR);
        }
    };
    let files = files_of(args);
    let mut ctl = Control::new(options(args, consts));
    for f in &files {
        ctl.load(f);
    }
    gringo_output(args, &mut ctl)
}

/// Grounds `base` and prints it. With `#include <incmode>.` this is what clingo's
/// `--mode=gringo` does too: the incremental loop is a script, and gringo runs none, so
/// only `base` is grounded.
fn gringo_output(args: &Args, ctl: &mut Control) -> ExitCode {
    let grounded = ctl.ground().map(|_| ());
    let diags = ctl.take_diagnostics();
    report(&diags, ctl.sources(), &args.warnings);
    if let Err(e) = grounded {
        eout!("*** ERROR: (aspire): {e}");
        return ExitCode::from(EXIT_ERROR);
    }
    let text = if args.text {
        aspire_program::text::to_program(ctl.program(), ctl.symbols())
    } else {
        match aspire_program::aspif::to_string(std::slice::from_ref(ctl.program()), ctl.symbols()) {
            Ok(t) => t,
            Err(e) => {
                eout!("*** ERROR: (aspire): {e}");
                return ExitCode::from(EXIT_ERROR);
            }
        }
    };
    let mut printer = Printer::new(&Args {
        outf: args::Outf::None,
        ..Args::default()
    });
    if printer.raw(&text).and_then(|_| printer.flush()).is_err() {
        return ExitCode::from(EXIT_PIPE);
    }
    if args.stats > 0 {
        for (k, v) in solve::ground_stats_lines(ctl, args.stats) {
            eout!("{k:<13}: {v}");
        }
    }
    ExitCode::SUCCESS
}

/// `--mode=clasp`: solve aspif input.
pub fn clasp(args: &Args, start: Instant) -> ExitCode {
    let mut printer = Printer::new(args);
    if printer.header(&args.files).is_err() {
        return ExitCode::from(EXIT_PIPE);
    }
    let mut input = Vec::new();
    let files = files_of(args);
    for f in &files {
        let r = if f == "-" {
            std::io::stdin().read_to_end(&mut input).map(|_| ())
        } else {
            std::fs::read(f).map(|b| input.extend_from_slice(&b))
        };
        if r.is_err() {
            crate::err_text(&format!(
                "<cmd>: error: file could not be opened:\n  {f}\n\n"
            ));
            return input_error(&mut printer, start, "reading input failed");
        }
    }
    clasp_input(args, Vec::new(), &files, input, printer, start)
}

/// Solves aspif `input` (read from `files`).
fn clasp_input(
    args: &Args,
    consts: Vec<(String, String)>,
    files: &[String],
    input: Vec<u8>,
    mut printer: Printer,
    start: Instant,
) -> ExitCode {
    let mut ctl = Control::new(options(args, consts));
    let aspif = match aspire_program::aspif::read(&input, ctl.symbols_mut()) {
        Ok(a) => a,
        Err(e) => {
            let name = files
                .first()
                .map_or("<stdin>", |s| if s == "-" { "<stdin>" } else { s });
            crate::err_text(&format!(
                "{name}:{}:{}: error: {}\n\n",
                e.line, e.column, e.message
            ));
            return input_error(&mut printer, start, "parsing failed");
        }
    };
    for step in aspif.steps {
        ctl.add_ground(step);
    }
    solve::solve_and_print(args, &mut ctl, &mut printer, start)
}

/// Runs the mode an invocation asks for.
pub fn run(args: &Args, start: Instant) -> ExitCode {
    let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
    if args.threads as usize > cpus {
        eout!(
            "*** Warn : (aspire): Oversubscription: #Threads={} exceeds logical CPUs={cpus}.",
            args.threads
        );
    }
    match args.mode {
        Mode::Clingo => clingo(args, start),
        Mode::Gringo => gringo(args),
        Mode::Clasp => clasp(args, start),
        Mode::Parse => unreachable!("--mode=parse is dispatched in main"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(name: &str, text: &str) -> String {
        let dir = std::env::temp_dir().join(format!("aspire-cli-run-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("the temporary directory can be created");
        let p = dir.join(name);
        std::fs::write(&p, text).expect("the file can be written");
        p.to_string_lossy().into_owned()
    }

    #[test]
    fn aspif_files_are_recognised_by_their_first_line() {
        let a = file("a.aspif", "asp 1 0 0\n1 0 1 1 0 0\n0\n");
        let b = file("b.aspif", "asp 1 0 0\n0\n");
        let lp = file("c.lp", "a. % asp 1 0 0\n");
        let short = file("d.lp", "as");
        match classify_inputs(&[a.clone(), b]) {
            Ok(Inputs::Aspif(bytes)) => {
                assert_eq!(bytes, b"asp 1 0 0\n1 0 1 1 0 0\n0\nasp 1 0 0\n0\n")
            }
            _ => panic!("two aspif files are aspif input"),
        }
        assert!(matches!(
            classify_inputs(&[lp.clone(), short]),
            Ok(Inputs::Programs(None))
        ));
        assert!(classify_inputs(&[a, lp]).is_err(), "mixed input is refused");
    }

    #[test]
    fn malformed_consts_are_input_errors() {
        let mut a = Args {
            consts: vec!["n=3".into(), "m = f(x)".into()],
            ..Args::default()
        };
        assert_eq!(
            consts(&a).unwrap(),
            vec![("n".into(), "3".into()), ("m".into(), "f(x)".into())]
        );
        for bad in ["3=4", "n", "n=", "=n"] {
            a.consts = vec![bad.into()];
            assert!(consts(&a).is_err(), "{bad}");
        }
    }
}
