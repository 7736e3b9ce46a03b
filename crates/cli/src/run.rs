//! The solving modes: `--mode=clingo` (ground and solve), `--mode=gringo` (ground and
//! write aspif or text), `--mode=clasp` (solve aspif).
//!
//! Exit codes follow clasp (`clasp_app.h`): a bitwise or of 10 (a model was found),
//! 20 (the search space was exhausted) and 1 (interrupted); 65 for errors. So UNSAT is
//! 20, all models found or the optimum proven is 30, and a plain SAT is 10.

use crate::args::{self, Args, Mode};
use crate::output::{ModelOut, Printer, Status, Summary};
use aspire_base::{Diagnostics, Severity, SourceMap};
use aspire_engine::{Control, Model, ModelKind, Options, Satisfiability, SolveSummary};
use aspire_solve::{EnumMode, OptMode, OptStrategy, Projection, SolveConfig};
use std::io::Read;
use std::process::ExitCode;
use std::time::Instant;

/// clingo's exit code for errors.
pub const EXIT_ERROR: u8 = 65;

/// Prints diagnostics to standard error, filtered by the `-W` switches.
pub fn report(diags: &Diagnostics, sources: &SourceMap, w: &args::Warnings) {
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
        if shown {
            text.push_str(&d.render(sources));
        }
    }
    eprint!("{text}");
}

/// The engine options an invocation asks for.
pub fn options(args: &Args) -> Options {
    let mut cdcl = aspire_solve::CdclConfig::default();
    if let Some(seed) = args.seed {
        cdcl.seed = seed;
    }
    let solve = SolveConfig {
        cdcl,
        enum_mode: match args.enum_mode {
            args::EnumMode::Brave => EnumMode::Brave,
            args::EnumMode::Cautious => EnumMode::Cautious,
            _ => EnumMode::Models,
        },
        opt_mode: match args.opt_mode {
            args::OptMode::Opt => OptMode::Opt,
            args::OptMode::OptN => OptMode::OptN,
            args::OptMode::Enum => OptMode::Enum,
            args::OptMode::Ignore => OptMode::Ignore,
        },
        opt_bounds: args.opt_bounds.clone(),
        opt_strategy: match args.opt_strategy {
            Some(args::OptStrategy::Bb) => OptStrategy::Bb,
            Some(args::OptStrategy::Usc) => OptStrategy::Usc,
            None => OptStrategy::default(),
        },
        ..SolveConfig::default()
    };
    let ground = aspire_ground::Config {
        warn_atom_undefined: args.warnings.atom_undefined,
        warn_operation_undefined: args.warnings.operation_undefined,
        ..aspire_ground::Config::default()
    };
    // clingo's default: one model, but all models under brave/cautious (the last one is
    // the answer) and, with optimisation, as many as it takes to prove the optimum.
    let models = args.models.unwrap_or(match args.enum_mode {
        args::EnumMode::Brave | args::EnumMode::Cautious => 0,
        _ => 1,
    });
    Options {
        cr_subset: args.cr_mode == args::CrMode::Subset,
        consts: args.consts.clone(),
        ground,
        solve,
        models,
    }
}

pub(crate) fn exit_code(summary: &SolveSummary) -> u8 {
    let mut code = 0;
    if summary.models > 0 {
        code |= 10;
    }
    if summary.exhausted {
        code |= 20;
    }
    if summary.interrupted {
        code |= 1;
    }
    code
}

pub(crate) fn status(summary: &SolveSummary, optimizing: bool, enum_mode: bool) -> Status {
    match summary.result {
        Satisfiability::Unsat => Status::Unsatisfiable,
        Satisfiability::Unknown if summary.models == 0 => Status::Unknown,
        _ if optimizing && summary.optimum_proven => Status::OptimumFound,
        // clingo: an exhausted `--opt-mode=enum` search reports its models as optimal.
        _ if optimizing && enum_mode && summary.exhausted => Status::OptimumFound,
        Satisfiability::Unknown => Status::Satisfiable,
        Satisfiability::Sat => Status::Satisfiable,
    }
}

/// An input error in a solving mode: clingo prints `UNKNOWN` and the summary on
/// standard output, the errors on standard error, and exits with 65.
pub(crate) fn input_error(printer: &mut Printer, start: Instant, what: &str) -> ExitCode {
    let _ = printer.result(Status::Unknown);
    let summary = Summary {
        calls: 1,
        time: start.elapsed().as_secs_f64(),
        ..Summary::default()
    };
    let _ = printer.summary(Status::Unknown, &summary, false);
    eprintln!("*** ERROR: (aspire): {what}");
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
    /// Logic programs; the text of standard input when it was read.
    Programs(Option<String>),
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
    let text = stdin_bytes.map(|b| String::from_utf8_lossy(&b).into_owned());
    Ok(Inputs::Programs(text))
}

/// `--mode=clingo` (and `--text` without a mode: ground and print text). Aspif input is
/// solved as in `--mode=clasp`.
pub fn clingo(args: &Args) -> ExitCode {
    let start = Instant::now();
    let files = files_of(args);
    let stdin_text = match classify_inputs(&files) {
        Ok(Inputs::Aspif(input)) if !args.text => return clasp_input(args, &files, input, start),
        Ok(Inputs::Aspif(_)) => {
            eprintln!("*** ERROR: (aspire): --text needs a logic program, not aspif");
            return ExitCode::from(EXIT_ERROR);
        }
        Ok(Inputs::Programs(t)) => t,
        Err(e) => {
            let mut printer =
                Printer::new(args.outf, args.quiet, args.enum_mode).with_verbosity(args.verbose);
            let _ = printer.header(&args.files);
            return input_error(&mut printer, start, &e);
        }
    };
    let mut ctl = Control::new(options(args));
    for f in &files {
        match (f.as_str(), &stdin_text) {
            ("-", Some(text)) => ctl.add_text("<stdin>", text),
            _ => ctl.load(f),
        }
    }
    if args.text {
        return gringo_output(args, &mut ctl);
    }
    let mut printer =
        Printer::new(args.outf, args.quiet, args.enum_mode).with_verbosity(args.verbose);
    let _ = printer.header(&args.files);
    if ctl.incmode() {
        return crate::incmode::run(args, &mut ctl, &mut printer, start);
    }
    ctl.set_ground_stop(ground_stop(args, start));
    let grounded = ctl.ground().map(|_| ());
    let diags = ctl.take_diagnostics();
    report(&diags, ctl.sources(), &args.warnings);
    if let Err(e) = grounded {
        if let Some(code) = ground_stopped(&e, &mut printer, start) {
            return code;
        }
        return input_error(&mut printer, start, &e.to_string());
    }
    solve_and_print(args, &mut ctl, &mut printer, start)
}

/// What stops grounding early: `--time-limit` counted from the start of the run, and
/// Ctrl-C (a flag the signal handler sets).
pub(crate) fn ground_stop(args: &Args, start: Instant) -> aspire_engine::GroundStop {
    let flag = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    crate::interrupt::watch(flag.clone());
    aspire_engine::GroundStop {
        deadline: args
            .time_limit
            .map(|t| start + std::time::Duration::from_secs_f64(t)),
        interrupt: Some(flag),
    }
}

/// A run whose grounding stopped early ends as clingo's does: `UNKNOWN`, the summary
/// with its `TIME LIMIT` or `INTERRUPTED` line, clingo's info line on standard error,
/// and exit code 1 (clasp's interrupt bit, no model, search not exhausted).
pub(crate) fn ground_stopped(
    e: &aspire_engine::Error,
    printer: &mut Printer,
    start: Instant,
) -> Option<ExitCode> {
    let why = match e {
        aspire_engine::Error::TimeLimit => "TIME LIMIT",
        aspire_engine::Error::Interrupted => "INTERRUPTED",
        _ => return None,
    };
    eprintln!("*** Info : (aspire): INTERRUPTED by signal!");
    let _ = printer.result(Status::Unknown);
    let time = start.elapsed().as_secs_f64();
    let summary = Summary {
        calls: 1,
        time,
        cpu_time: crate::cpu::process_seconds(time),
        interrupted: Some(why),
        ..Summary::default()
    };
    let _ = printer.summary(Status::Unknown, &summary, false);
    Some(ExitCode::from(1))
}

/// Applies `--time-limit` and registers the solver with the Ctrl-C handler.
pub(crate) fn arm(args: &Args, ctl: &mut Control) -> Result<(), aspire_engine::Error> {
    ctl.set_time_limit(args.time_limit.map(std::time::Duration::from_secs_f64));
    let flag = ctl.interrupt_handle()?;
    crate::interrupt::watch(flag);
    Ok(())
}

/// Says why a solve call stopped early, on standard error (clingo's wording).
pub(crate) fn say_interrupted(summary: &SolveSummary) {
    if summary.interrupted {
        if crate::interrupt::interrupted() {
            eprintln!("*** Info : (aspire): INTERRUPTED by signal!");
        } else {
            eprintln!("*** Info : (aspire): TIME LIMIT reached");
        }
    }
}

/// Projection and consequence atoms, which need the ground program's output table.
pub(crate) fn configure_solver(args: &Args, ctl: &mut Control) {
    let mut config = ctl.options().solve.clone();
    if let Some(p) = args.project {
        let has_project = ctl.program().projections.is_some();
        config.projection = match p {
            args::ProjectMode::Project => Projection::Program,
            args::ProjectMode::Show => Projection::Atoms(ctl.shown_atoms()),
            args::ProjectMode::Auto if has_project => Projection::Program,
            args::ProjectMode::Auto => Projection::Atoms(ctl.shown_atoms()),
        };
    }
    if config.enum_mode != EnumMode::Models {
        config.consequence_atoms = Some(ctl.shown_atoms());
    }
    ctl.set_solve_config(config);
}

fn solve_and_print(
    args: &Args,
    ctl: &mut Control,
    printer: &mut Printer,
    start: Instant,
) -> ExitCode {
    configure_solver(args, ctl);
    if let Err(e) = arm(args, ctl) {
        return input_error(printer, start, &e.to_string());
    }
    // --cr-mode=subset: the CR-rules' applications are minimised by set inclusion; their
    // minimize statements are not part of the objective, and other objectives are not
    // combined with it.
    let cr_subset = args.cr_mode == args::CrMode::Subset && !ctl.cr_atoms().is_empty();
    if cr_subset && ctl.has_plain_objective() {
        eprintln!(
            "*** ERROR: (aspire): --cr-mode=subset cannot be combined with #minimize, #maximize or weak constraints"
        );
        return ExitCode::from(EXIT_ERROR);
    }
    let cr_atoms = if cr_subset {
        ctl.cr_atoms()
    } else {
        Vec::new()
    };
    let optimizing =
        !cr_subset && !ctl.program().minimizes.is_empty() && args.opt_mode != args::OptMode::Ignore;
    let _ = printer.solving();
    let solve_start = Instant::now();
    let mut first_model: Option<f64> = None;
    let mut last_costs: Vec<i64> = Vec::new();
    let quiet_models = args.quiet.models >= 2 && args.outf != 2;
    let mut consequences: Option<usize> = None;
    let mut io_error = false;
    let mut verifier = args
        .verify
        .then(|| crate::verify::Verifier::new(ctl, optimizing));
    let mut verify_error: Option<String> = None;
    let mut on_model = |ctl: &Control, m: &Model| {
        let t = start.elapsed().as_secs_f64();
        first_model.get_or_insert(t);
        last_costs = m.costs.clone();
        if m.kind != ModelKind::AnswerSet {
            consequences = Some(m.atoms.len());
        }
        if let Some(v) = &mut verifier
            && let Err(e) = v.check(ctl, m)
        {
            verify_error = Some(e);
            return false;
        }
        if quiet_models {
            return true;
        }
        let symbols = ctl.shown_strings(m);
        let out = ModelOut {
            symbols,
            costs: m.costs.clone(),
            time: t,
        };
        if printer.model(out).is_err() {
            io_error = true;
            return false;
        }
        true
    };
    let result = if cr_subset {
        ctl.solve_subset_minimal(&cr_atoms, &[], &mut on_model)
    } else {
        ctl.solve(&[], &mut on_model)
    };
    let summary = match result {
        Ok(s) => s,
        Err(e) => {
            let d = ctl.take_diagnostics();
            report(&d, ctl.sources(), &args.warnings);
            return input_error(printer, start, &e.to_string());
        }
    };
    if io_error {
        return ExitCode::from(EXIT_ERROR);
    }
    if let Some(e) = verify_error {
        let _ = printer.flush();
        eprintln!("*** ERROR: (aspire): --verify: {e}");
        return ExitCode::from(EXIT_ERROR);
    }
    if let Some(v) = &verifier {
        eprintln!(
            "*** Info : (aspire): --verify: {} models checked",
            v.checked
        );
    }
    say_interrupted(&summary);
    let enum_mode = args.opt_mode == args::OptMode::Enum;
    let st = status(&summary, optimizing, enum_mode);
    let _ = printer.result(st);
    let time = start.elapsed().as_secs_f64();
    let solve_time = solve_start.elapsed().as_secs_f64();
    let mut s = Summary {
        models: summary.models,
        exhausted: summary.exhausted,
        optimum: if optimizing && summary.models > 0 {
            Some(summary.optimum_proven)
        } else {
            None
        },
        optimal: if optimizing && args.opt_mode == args::OptMode::OptN {
            Some(summary.optimal_models)
        } else {
            None
        },
        costs: if optimizing {
            summary.costs.clone()
        } else {
            Vec::new()
        },
        consequences,
        calls: 1,
        time,
        solve_time,
        first_model_time: first_model
            .map_or(0.0, |f| f - (time - solve_time).max(0.0))
            .max(0.0),
        unsat_time: 0.0,
        cpu_time: crate::cpu::process_seconds(time),
        stats: Vec::new(),
        interrupted: None,
    };
    if args.stats > 0 {
        s.stats = stats_lines(ctl, args.stats);
    }
    let _ = printer.summary(st, &s, args.stats > 0);
    ExitCode::from(exit_code(&summary))
}

fn stats_lines(ctl: &Control, level: u8) -> Vec<(String, String)> {
    let mut v = Vec::new();
    if let Some(solver) = ctl.solver() {
        let st = solver.stats();
        v.push(("Choices".into(), st.choices.to_string()));
        v.push(("Conflicts".into(), st.conflicts.to_string()));
        v.push(("Restarts".into(), st.restarts.to_string()));
        v.push(("Lemmas".into(), st.learnt.to_string()));
        v.push(("Propagations".into(), st.propagations.to_string()));
        v.push(("Atoms".into(), st.atoms.to_string()));
        v.push(("Bodies".into(), st.bodies.to_string()));
        v.push(("Variables".into(), st.variables.to_string()));
        v.push(("Constraints".into(), st.clauses.to_string()));
        v.push(("Weight".into(), st.weight_constraints.to_string()));
        v.push(("UFS atoms".into(), st.ufs_atoms.to_string()));
    }
    v.extend(ground_stats_lines(ctl, level));
    v
}

fn ground_stats_lines(ctl: &Control, level: u8) -> Vec<(String, String)> {
    let g = ctl.ground_stats();
    let mut v = vec![
        ("Ground atoms".into(), g.atoms.to_string()),
        ("Ground rules".into(), g.rules.to_string()),
        ("  Facts".into(), g.facts.to_string()),
        ("  Normal".into(), g.normal.to_string()),
        ("  Choice".into(), g.choice.to_string()),
        ("  Disjunctive".into(), g.disjunctive.to_string()),
        ("  Constraints".into(), g.constraints.to_string()),
        ("  Weight".into(), g.weight.to_string()),
        ("  Minimize".into(), g.minimize.to_string()),
        (
            "Grounding".into(),
            format!("{:.3}s", g.total_time.as_secs_f64()),
        ),
    ];
    if level >= 2 {
        for r in &g.per_rule {
            v.push((
                format!("  {}", ctl.sources().location(r.span)),
                format!("{} instances", r.instances),
            ));
        }
    }
    v
}

/// `--mode=gringo`: write aspif (or text with `--text`).
pub fn gringo(args: &Args) -> ExitCode {
    let files = files_of(args);
    let mut ctl = Control::new(options(args));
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
        eprintln!("*** ERROR: (aspire): {e}");
        return ExitCode::from(EXIT_ERROR);
    }
    let mut printer = Printer::new(3, args.quiet, args.enum_mode);
    let text = if args.text {
        aspire_program::text::to_string(ctl.program(), ctl.symbols())
    } else {
        match aspire_program::aspif::to_string(std::slice::from_ref(ctl.program()), ctl.symbols()) {
            Ok(t) => t,
            Err(e) => {
                eprintln!("*** ERROR: (aspire): {e}");
                return ExitCode::from(EXIT_ERROR);
            }
        }
    };
    if printer.raw(&text).and_then(|_| printer.flush()).is_err() {
        return ExitCode::from(EXIT_ERROR);
    }
    if args.stats > 0 {
        for (k, v) in ground_stats_lines(ctl, args.stats) {
            eprintln!("{k:<13}: {v}");
        }
    }
    ExitCode::SUCCESS
}

/// `--mode=clasp`: solve aspif input.
pub fn clasp(args: &Args) -> ExitCode {
    let start = Instant::now();
    let mut input = Vec::new();
    let files = files_of(args);
    for f in &files {
        let r = if f == "-" {
            std::io::stdin().read_to_end(&mut input).map(|_| ())
        } else {
            std::fs::read(f).map(|b| input.extend_from_slice(&b))
        };
        if r.is_err() {
            let mut printer =
                Printer::new(args.outf, args.quiet, args.enum_mode).with_verbosity(args.verbose);
            let _ = printer.header(&args.files);
            eprintln!("<cmd>: error: file could not be opened:\n  {f}\n");
            return input_error(&mut printer, start, "reading input failed");
        }
    }
    clasp_input(args, &files, input, start)
}

/// Solves aspif `input` (read from `files`).
fn clasp_input(args: &Args, files: &[String], input: Vec<u8>, start: Instant) -> ExitCode {
    let mut printer =
        Printer::new(args.outf, args.quiet, args.enum_mode).with_verbosity(args.verbose);
    let _ = printer.header(&args.files);
    let mut ctl = Control::new(options(args));
    let aspif = match aspire_program::aspif::read(&input, ctl.symbols_mut()) {
        Ok(a) => a,
        Err(e) => {
            let name = files
                .first()
                .map_or("<stdin>", |s| if s == "-" { "<stdin>" } else { s });
            eprintln!("{name}:{}:{}: error: {}\n", e.line, e.column, e.message);
            return input_error(&mut printer, start, "parsing failed");
        }
    };
    for step in aspif.steps {
        ctl.add_ground(step);
    }
    solve_and_print(args, &mut ctl, &mut printer, start)
}

/// Runs the mode an invocation asks for.
pub fn run(args: &Args) -> ExitCode {
    if args.threads.is_some_and(|t| t > 1) {
        eprintln!("*** Warn : (aspire): parallel solving is not implemented; using one thread");
    }
    match args.mode {
        Mode::Clingo => clingo(args),
        Mode::Gringo => gringo(args),
        Mode::Clasp => clasp(args),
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
}
