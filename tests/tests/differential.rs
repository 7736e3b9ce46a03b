//! Three-way differential test: aspire's native path, the varisat reference engine and
//! brute force must agree on thousands of seeded random programs.
//!
//! Three families of programs, each a pure function of its seed:
//!
//! - `lp`: non-ground programs of `verify::generate::lp_program` (every construct of
//!   DESIGN.md §3 that the grounder supports: choice rules with bounds, aggregates,
//!   classical negation, disjunction, conditional literals, arithmetic, `#external`,
//!   `#project`, `#edge`, `#show`, minimize statements and weak constraints in about a
//!   third of them), grounded by aspire's grounder and solved by aspire's solver
//!   through `aspire_engine::Control`, the path of the CLI;
//! - `lpx` (ignored until the grounder's fixes for these classes land): the same
//!   generator with its extended classes (`LpConfig::extended`), selectable with
//!   `ASPIRE_DIFF_CLASSES=negated,nested,show`;
//! - `cr`: the same generator with CR-rules (`r: h :+ b.`), half of them also with an
//!   objective; checked under the default, cardinality-minimal semantics (the CR
//!   minimize statements are part of the optimum) and, when there is no other
//!   objective, under `--cr-mode=subset` (`Control::solve_subset_minimal`);
//! - `ground`: ground programs of `verify::generate::ground_program` (normal,
//!   disjunctive, choice and weight rules, externals, assumptions, projections,
//!   minimize statements with priorities), solved by `aspire_solve::Solver`.
//!
//! For each program the native engine enumerates all answer sets (minimize statements
//! ignored), enumerates projected answer sets when there is a `#project`, and, with an
//! objective, finds the optimum with `optN` and `opt` under both strategies (`bb`,
//! `usc`); a non-ground program is also run for its brave and cautious consequences,
//! projected onto its shown output (`--project=show`), and enumerated once more
//! without `--verify`'s mode. Every answer set of a non-ground program passes the
//! non-ground check (`verify::nonground`), which shares nothing with the grounder;
//! a program it cannot decide is counted in the summary. The judge (`differential/judge.rs`) compares each run with the reference
//! engine and, for ground programs of at most 16 atoms, brute force (which must agree
//! with each other first).
//!
//! A failing program is printed with its seed, the task (as CLI flags), the
//! disagreement and the ground program, and is written to `tests/regressions/` (the
//! first five failures of a run, unless the file is there already;
//! `ASPIRE_DIFF_WRITE=0` writes nothing, `ASPIRE_DIFF_WRITE_DIR=D` writes to `D`);
//! [`regressions_replay`] replays every file of `tests/regressions/`. The `minimize`
//! tool (an ignored test) shrinks such a file to a few statements. The run ends with a summary of the failures grouped by kind.
//!
//! `ASPIRE_DIFF_SEEDS=N` sets the number of programs per family (defaults: lp 2000,
//! lpx 1000, cr 1000, ground 4000) and `ASPIRE_DIFF_FIRST_SEED=S` the first seed (default 0).
//! Run with `cargo test --release -p aspire-tests --test differential`.

#[path = "differential/judge.rs"]
mod judge;
#[path = "differential/minimize.rs"]
mod minimize;
#[path = "differential/native.rs"]
mod native;

use aspire_program::{GroundProgram, SymbolTable, aspif, text};
use aspire_solve::OptStrategy;
use aspire_verify::generate::{GroundConfig, LpConfig, ground_program, lp_program};
use aspire_verify::semantics::can_support;
use judge::Witnesses;
use native::{Task, ground_lp, solve_ground, solve_lp};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

fn env(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn regressions_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("regressions")
}

/// Where failing programs are written: `ASPIRE_DIFF_WRITE_DIR`, or `tests/regressions/`.
fn write_dir() -> PathBuf {
    std::env::var_os("ASPIRE_DIFF_WRITE_DIR").map_or_else(regressions_dir, PathBuf::from)
}

/// One program of a family.
enum Input {
    /// Non-ground text, through grounder and solver.
    Lp { text: String, features: Vec<String> },
    /// A ground program, straight to the solver.
    Ground {
        program: Box<GroundProgram>,
        symbols: SymbolTable,
    },
}

struct Case {
    /// `lp seed 17`, or a regression file's name.
    name: String,
    /// The file name of its regression file (`lp-seed17.lp`).
    file: String,
    input: Input,
}

/// What running a case found.
#[derive(Default)]
struct Outcome {
    /// `(task flags, disagreement)`.
    failures: Vec<(String, String)>,
    /// The ground program as text (for reports).
    ground_text: String,
    three_way: bool,
    tasks: Vec<Task>,
    /// Known trouble spots of the program ([`tags`]), for the summary.
    tags: Vec<&'static str>,
    /// Why the non-ground check could not decide the program, if it could not.
    undecided: Option<String>,
}

/// Shapes of `p` that the summary groups failures by: acyclicity edges; externals that
/// are also defined by a rule that can support them (clasp's semantics, which the
/// witnesses follow, then ignores the declaration; see `verify::semantics`), or that
/// occur in a rule head without such a rule; externals declared more than once.
fn tags(p: &GroundProgram) -> Vec<&'static str> {
    let mut t = Vec::new();
    if !p.edges.is_empty() {
        t.push("#edge");
    }
    let in_head = |e: &&aspire_program::External| p.rules.iter().any(|r| r.head.contains(&e.atom));
    let supported = |e: &&aspire_program::External| {
        p.rules
            .iter()
            .any(|r| r.head.contains(&e.atom) && can_support(r, e.atom))
    };
    if p.externals.iter().any(|e| supported(&e)) {
        t.push("external defined by a rule");
    } else if p.externals.iter().any(|e| in_head(&e)) {
        t.push("external in a rule head (no rule can support it)");
    }
    let mut ext: Vec<_> = p.externals.iter().map(|e| e.atom).collect();
    ext.sort_unstable();
    if ext.windows(2).any(|w| w[0] == w[1]) {
        t.push("external declared twice");
    }
    t
}

/// The tasks a ground program calls for (`lp`: it came from a non-ground program).
fn tasks_for(p: &GroundProgram, lp: bool) -> Vec<Task> {
    let mut tasks = vec![Task::Enumerate];
    if lp {
        tasks.extend([Task::Plain, Task::Brave, Task::Cautious, Task::ProjectShow]);
    }
    if p.projections.is_some() {
        tasks.push(Task::Project);
    }
    if !p.minimizes.is_empty() {
        for s in [OptStrategy::Bb, OptStrategy::Usc] {
            tasks.push(Task::OptN(s));
            tasks.push(Task::Opt(s));
        }
    }
    // `--cr-mode=subset` is defined for programs whose only objective is the CR-rules'.
    if !p.cr_minimizes.is_empty() && p.cr_minimizes.len() == p.minimizes.len() {
        tasks.push(Task::CrSubset);
    }
    tasks
}

fn run_case(case: &Case) -> Outcome {
    let mut out = Outcome::default();
    let grounded;
    let (p, symbols) = match &case.input {
        Input::Lp { text, .. } => match ground_lp(text) {
            Ok(g) => {
                grounded = g;
                (&grounded.0, &grounded.1)
            }
            Err(e) => {
                out.failures.push(("(grounding)".to_string(), e));
                return out;
            }
        },
        Input::Ground { program, symbols } => (&**program, symbols),
    };
    out.ground_text = text::to_string(p, symbols);
    out.tags = tags(p);
    let w = Witnesses::new(p, symbols);
    out.three_way = w.three_way();
    out.tasks = tasks_for(p, matches!(case.input, Input::Lp { .. }));
    for &task in &out.tasks {
        let run = match &case.input {
            Input::Lp { text, .. } => solve_lp(text, task),
            Input::Ground { program, .. } => solve_ground(program, task),
        };
        if let Ok(r) = &run
            && let Some(why) = &r.undecided
        {
            out.undecided.get_or_insert_with(|| why.clone());
        }
        let verdict = run.and_then(|r| w.judge(task, &r));
        if let Err(e) = verdict {
            out.failures.push((task.flags().to_string(), e));
        }
    }
    out
}

/// The kind of a disagreement, for the summary.
fn class(msg: &str, tags: &[&str]) -> String {
    let kind = if msg.starts_with("panicked") {
        "a panic"
    } else if msg.contains("WITNESSES DISAGREE") {
        "the witnesses disagree"
    } else if msg.contains("the non-ground check rejects") {
        "the non-ground check rejects a model"
    } else if msg.contains("is not an answer set") {
        "a reported model is not an answer set"
    } else if msg.contains("MISSING") && msg.contains("EXTRA") {
        "missing and extra answer sets"
    } else if msg.contains("MISSING") {
        "missing answer sets"
    } else if msg.contains("EXTRA") {
        "extra answer sets"
    } else if msg.starts_with("optimum") {
        "wrong optimum (optN)"
    } else if msg.starts_with("opt:") {
        "wrong optimal model (opt)"
    } else if msg.contains("cost") {
        "wrong cost"
    } else if msg.contains("twice") {
        "a model reported twice"
    } else if msg.starts_with("grounding failed") {
        "grounding error"
    } else if msg.contains("did not finish") {
        "timeout"
    } else if msg.starts_with("consequences") {
        "wrong brave or cautious consequences"
    } else if msg.starts_with("projected outputs") || msg.contains("projection") {
        "wrong projection onto the shown output"
    } else if msg.contains("non-ground check") {
        "the non-ground check rejects a model"
    } else {
        "other"
    };
    if tags.is_empty() {
        kind.to_string()
    } else {
        format!("{kind} (program has: {})", tags.join(", "))
    }
}

/// Statistics of a family run.
#[derive(Default)]
struct Tally {
    programs: u64,
    three_way: u64,
    runs: u64,
    optimised: u64,
    projected: u64,
    cr_subset: u64,
    /// Programs the non-ground check could not decide, with the reason.
    undecided: Vec<(String, String)>,
    failed: Vec<String>,
    /// Failure kind → case names.
    classes: BTreeMap<String, Vec<String>>,
}

/// Runs the cases, reports every failure (and writes its regression file), prints the
/// tally; fails if anything disagreed.
fn run_family(family: &str, cases: impl Iterator<Item = Case>, write_regressions: bool) {
    let start = Instant::now();
    let mut t = Tally::default();
    let (mut written, mut unwritten) = (0, 0);
    for case in cases {
        // A panic anywhere in the pipeline is a failure of this program (a crash is a
        // bug as much as a wrong answer), reported and written like the others.
        let o = std::panic::catch_unwind(|| run_case(&case)).unwrap_or_else(|e| {
            let msg = e
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            Outcome {
                failures: vec![("(any)".to_string(), format!("panicked: {msg}"))],
                ..Outcome::default()
            }
        });
        t.programs += 1;
        t.three_way += u64::from(o.three_way);
        t.runs += o.tasks.len() as u64;
        t.optimised += u64::from(o.tasks.iter().any(|k| matches!(k, Task::OptN(_))));
        t.projected += u64::from(o.tasks.contains(&Task::Project));
        t.cr_subset += u64::from(o.tasks.contains(&Task::CrSubset));
        if let Some(why) = &o.undecided {
            t.undecided.push((case.name.clone(), why.clone()));
        }
        if o.failures.is_empty() {
            continue;
        }
        report(&case, &o);
        if write_regressions {
            if written < MAX_WRITTEN {
                written += usize::from(write_regression(&case, &o));
            } else {
                unwritten += 1;
            }
        }
        t.failed.push(case.name.clone());
        for (_, msg) in &o.failures {
            let names = t.classes.entry(class(msg, &o.tags)).or_default();
            if names.last() != Some(&case.name) {
                names.push(case.name.clone());
            }
        }
    }
    eprintln!(
        "{family}: {} programs ({} three-way, the others against the reference only), \
         {} solve runs, {} with an objective, {} projected, {} under --cr-mode=subset, \
         {} not decided by the non-ground check, {} failed, in {:.1?}",
        t.programs,
        t.three_way,
        t.runs,
        t.optimised,
        t.projected,
        t.cr_subset,
        t.undecided.len(),
        t.failed.len(),
        start.elapsed()
    );
    if !t.undecided.is_empty() {
        eprintln!(
            "  the non-ground check could not decide {} programs (the ground check judged them):",
            t.undecided.len()
        );
        for (name, why) in t.undecided.iter().take(10) {
            eprintln!("    {name}: {why}");
        }
    }
    for (kind, names) in &t.classes {
        eprintln!("  {kind}: {} programs: {}", names.len(), names.join(", "));
    }
    if unwritten > 0 {
        eprintln!(
            "  {written} regression files written; {unwritten} more failing programs were \
             only printed (at most {MAX_WRITTEN} files per run)"
        );
    }
    assert!(
        t.failed.is_empty(),
        "{family}: {} of {} programs disagree (details above): {}",
        t.failed.len(),
        t.programs,
        t.failed.join(", ")
    );
}

fn report(case: &Case, o: &Outcome) {
    let (source, features) = match &case.input {
        Input::Lp { text, features } => (text.clone(), features.join(" ")),
        Input::Ground { program, symbols } => (text::to_string(program, symbols), String::new()),
    };
    let mut msg = format!("==== DISAGREEMENT: {} [{features}]\n", case.name);
    for (flags, why) in &o.failures {
        let how = match case.input {
            Input::Lp { .. } => format!("aspire {flags} tests/regressions/{}", case.file),
            Input::Ground { .. } => format!(
                "Solver on tests/regressions/{} as `{flags}` (or `aspire {flags} tests/regressions/{}`)",
                case.file, case.file
            ),
        };
        msg.push_str(&format!("  {how}\n    {why}\n"));
    }
    msg.push_str(&format!("-- program:\n{source}"));
    if matches!(case.input, Input::Lp { .. }) {
        msg.push_str(&format!("-- ground program:\n{}", o.ground_text));
    }
    eprintln!("{msg}");
}

/// The most regression files one family run writes (the first failures; the others
/// are only printed), so that a broken solver does not flood `tests/regressions/`.
const MAX_WRITTEN: usize = 5;

/// Writes the regression file of a failing case unless it exists; whether it did.
fn write_regression(case: &Case, o: &Outcome) -> bool {
    let path = write_dir().join(&case.file);
    if path.exists() {
        return false;
    }
    let content = match &case.input {
        Input::Lp { text, .. } => {
            let mut s = format!("% differential: {} disagreed:\n", case.name);
            for (flags, why) in &o.failures {
                s.push_str(&format!("%   aspire {flags}: {}\n", why.replace('\n', " ")));
            }
            s.push_str(text);
            Some(s)
        }
        Input::Ground { program, symbols } => {
            aspif::to_string(std::slice::from_ref(&**program), symbols).ok()
        }
    };
    // Written under another name first, so that the replay never reads half a file.
    let partial = path.with_extension("partial");
    let written = content.is_some_and(|c| {
        std::fs::create_dir_all(write_dir()).is_ok()
            && std::fs::write(&partial, c).is_ok()
            && std::fs::rename(&partial, &path).is_ok()
    });
    if written {
        eprintln!("written to {}", path.display());
    }
    written
}

fn lp_case(family: &str, seed: u64, config: &LpConfig) -> Case {
    let p = lp_program(seed, config);
    Case {
        name: format!("{family} seed {seed}"),
        file: format!("{family}-seed{seed}.lp"),
        input: Input::Lp {
            text: p.text,
            features: p.features.iter().map(|f| f.to_string()).collect(),
        },
    }
}

fn seeds(default: u64) -> std::ops::Range<u64> {
    let first = env("ASPIRE_DIFF_FIRST_SEED", 0);
    first..first + env("ASPIRE_DIFF_SEEDS", default)
}

fn write_regressions() -> bool {
    env("ASPIRE_DIFF_WRITE", 1) != 0
}

/// Non-ground programs (every construct), grounder + solver against the witnesses.
#[test]
fn lp_programs() {
    let cases = seeds(2000).map(|seed| {
        let config = LpConfig {
            domain: if seed % 4 == 3 { 3 } else { 2 },
            max_rules: 4 + (seed % 5) as usize,
            ..LpConfig::default()
        };
        lp_case("lp", seed, &config)
    });
    run_family("lp", cases, write_regressions());
}

/// Programs with the generator's extended classes (`LpConfig::extended`: conditional
/// literals with `not` inside, nested terms, show conditions), the shapes where a
/// grounder goes wrong most easily.
/// `ASPIRE_DIFF_CLASSES` picks some of them (a comma-separated list of `negated`,
/// `nested`, `show`; default all).
#[test]
fn lp_extended_programs() {
    let classes = std::env::var("ASPIRE_DIFF_CLASSES").unwrap_or_default();
    let on = |c: &str| classes.is_empty() || classes.split(',').any(|x| x.trim() == c);
    let (negated, nested, show) = (on("negated"), on("nested"), on("show"));
    let cases = seeds(1000).map(move |seed| {
        let config = LpConfig {
            domain: if seed % 4 == 3 { 3 } else { 2 },
            max_rules: 4 + (seed % 5) as usize,
            negated_conditions: negated,
            nested_terms: nested,
            show_conditions: show,
            ..LpConfig::default()
        };
        lp_case("lpx", seed, &config)
    });
    run_family("lpx", cases, write_regressions());
}

/// Programs with CR-rules under both semantics.
#[test]
fn cr_programs() {
    let cases = seeds(1000).map(|seed| {
        let config = LpConfig {
            max_rules: 3 + (seed % 4) as usize,
            optimization: if seed % 2 == 0 { 0 } else { 50 },
            cr_rules: true,
            cr_priority: (seed % 3) as i32,
            ..LpConfig::default()
        };
        lp_case("cr", seed, &config)
    });
    run_family("cr", cases, write_regressions());
}

/// Ground programs (4 to 16 atoms: always three-way) straight to the solver.
#[test]
fn ground_programs() {
    let cases = seeds(4000).map(|seed| {
        let config = GroundConfig {
            max_atoms: 4 + (seed % 13) as u32,
            ..GroundConfig::default()
        };
        let mut symbols = SymbolTable::new();
        let program = ground_program(seed, &config, &mut symbols);
        Case {
            name: format!("ground seed {seed}"),
            file: format!("ground-seed{seed}.aspif"),
            input: Input::Ground {
                program: Box::new(program),
                symbols,
            },
        }
    });
    run_family("ground", cases, write_regressions());
}

/// The case of a regression file (`None` for other files).
fn case_of_file(path: &Path) -> Option<Case> {
    let file = path.file_name()?.to_str()?.to_string();
    let input = match path.extension()?.to_str()? {
        "lp" => Input::Lp {
            text: std::fs::read_to_string(path).expect("regression files are readable"),
            features: Vec::new(),
        },
        "aspif" => {
            let bytes = std::fs::read(path).expect("regression files are readable");
            let mut symbols = SymbolTable::new();
            let a = aspif::read(&bytes, &mut symbols)
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            let program = a.steps.into_iter().next().expect("aspif has a step");
            Input::Ground {
                program: Box::new(program),
                symbols,
            }
        }
        _ => return None,
    };
    Some(Case {
        name: file.clone(),
        file,
        input,
    })
}

/// Every file of `tests/regressions/` (`.lp`: the lp path, `.aspif`: the solver alone)
/// passes every task it calls for.
#[test]
fn regressions_replay() {
    let dir = regressions_dir();
    let Ok(entries) = std::fs::read_dir(&dir) else {
        eprintln!("no {} directory: nothing to replay", dir.display());
        return;
    };
    let mut files: Vec<PathBuf> = entries.flatten().map(|e| e.path()).collect();
    files.sort();
    let cases = files.iter().filter_map(|path| case_of_file(path));
    run_family("regressions", cases, false);
}

/// The kinds of disagreement of an outcome, `(task flags, kind)`, tags left out.
fn signature(o: &Outcome) -> Vec<(String, String)> {
    o.failures
        .iter()
        .map(|(flags, msg)| (flags.clone(), class(msg, &[])))
        .collect()
}

/// A tool, not a test: shrinks the failing program in the file `ASPIRE_DIFF_MINIMIZE`
/// (`.lp` or `.aspif`, as written by the families above) while its first disagreement
/// (task and kind) persists, prints the result and writes it beside the input as
/// `NAME-min.EXT`. Run with
/// `ASPIRE_DIFF_MINIMIZE=FILE cargo test --release -p aspire-tests --test differential
/// minimize -- --ignored --nocapture`.
#[test]
#[ignore = "a tool: set ASPIRE_DIFF_MINIMIZE=FILE"]
fn minimize() {
    let Some(path) = std::env::var_os("ASPIRE_DIFF_MINIMIZE").map(PathBuf::from) else {
        eprintln!("set ASPIRE_DIFF_MINIMIZE to a failing .lp or .aspif file");
        return;
    };
    let case = case_of_file(&path).expect("ASPIRE_DIFF_MINIMIZE names an .lp or .aspif file");
    let first = signature(&run_case(&case));
    let Some(target) = first.first().cloned() else {
        eprintln!("{}: no disagreement, nothing to shrink", path.display());
        return;
    };
    eprintln!("shrinking while `aspire {}` shows: {}", target.0, target.1);
    let stem = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("program");
    let (ext, content) = match &case.input {
        Input::Lp { text, .. } => {
            let small = minimize::shrink_text(text, &|t| {
                let c = Case {
                    input: Input::Lp {
                        text: t.to_string(),
                        features: Vec::new(),
                    },
                    name: String::new(),
                    file: String::new(),
                };
                signature(&run_case(&c)).contains(&target)
            });
            ("lp", small)
        }
        Input::Ground { program, symbols } => {
            let small = minimize::shrink_ground(program, &|q| {
                let c = Case {
                    input: Input::Ground {
                        program: Box::new(q.clone()),
                        symbols: symbols.clone(),
                    },
                    name: String::new(),
                    file: String::new(),
                };
                signature(&run_case(&c)).contains(&target)
            });
            eprintln!("{}", text::to_string(&small, symbols));
            let aspif = aspif::to_string(std::slice::from_ref(&small), symbols)
                .expect("writing aspif to a string cannot fail");
            ("aspif", aspif)
        }
    };
    let out = path.with_file_name(format!("{stem}-min.{ext}"));
    std::fs::write(&out, &content).expect("the minimised program can be written");
    let o = run_case(&case_of_file(&out).expect("the file was just written"));
    for (flags, msg) in &o.failures {
        eprintln!("aspire {flags}: {msg}");
    }
    eprintln!("{content}written to {}", out.display());
}
