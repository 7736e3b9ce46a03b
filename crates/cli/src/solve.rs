//! One solve call of the CLI: configure, solve, print each model as it comes, and the
//! summary with clasp's rules for its status, counts and times.
//!
//! The facts of clasp's summary, in aspire's terms:
//! - *complete* (no `+`, exit bit 20): the solver exhausted the search space;
//! - `OPTIMUM FOUND`: the models have costs and the optimum is proven (the search was
//!   exhausted, or `optN` enumerates proven-optimal models);
//! - under `optN` the optimal models are numbered from `Answer: 1` again once the
//!   optimum is proven, and they are clasp's models of the *best* kind (printed under
//!   `--quiet=1` as they come);
//! - brave and cautious consequences print `Consequences: [k;n]` after each estimate: k
//!   atoms are consequences for sure, n is k plus the atoms still open. aspire's solver
//!   does not report which atoms are settled at the root during the search, so an
//!   estimate counts as open every shown atom that may still change it (all atoms not
//!   yet brave; the cautious atoms that are not facts) until the search ends.

use crate::args::{self, Args};
use crate::output::{Interrupt, Printer, Shown, StatValue, Status, Summary, Times};
use crate::run::{EXIT_ERROR, EXIT_PIPE, input_error, report};
use aspire_engine::{Control, Model, ModelKind, SolveSummary};
use aspire_solve::{EnumMode, Projection};
use std::process::ExitCode;
use std::time::Instant;

/// Applies `--time-limit` and registers the solver with the signal handler.
pub(crate) fn arm(args: &Args, ctl: &mut Control) -> Result<(), aspire_engine::Error> {
    ctl.set_time_limit(args.time_limit.map(std::time::Duration::from_secs));
    let flag = ctl.interrupt_handle()?;
    crate::interrupt::watch(flag);
    Ok(())
}

/// What stops grounding early: `--time-limit` counted from the start of the run, and
/// a signal (a flag the signal handler sets).
pub(crate) fn ground_stop(args: &Args, start: Instant) -> aspire_engine::GroundStop {
    let flag = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    crate::interrupt::watch(flag.clone());
    aspire_engine::GroundStop {
        deadline: args
            .time_limit
            .map(|t| start + std::time::Duration::from_secs(t)),
        interrupt: Some(flag),
    }
}

/// A run whose grounding stopped early ends as clingo's does: `UNKNOWN`, the summary
/// with its `TIME LIMIT` or `INTERRUPTED` line, clingo's info line on standard error,
/// and exit code 1 (clasp's interrupt bit, no model, search not exhausted); `None`
/// for any other error.
pub(crate) fn ground_stopped(
    e: &aspire_engine::Error,
    printer: &mut Printer,
    start: Instant,
) -> Option<ExitCode> {
    let interrupt = match e {
        aspire_engine::Error::TimeLimit => Interrupt::TimeLimit,
        aspire_engine::Error::Interrupted => Interrupt::Signal,
        _ => return None,
    };
    eout!("*** Info : (aspire): INTERRUPTED by signal!");
    let total = start.elapsed().as_secs_f64();
    let s = Summary {
        status: Some(Status::Unknown),
        interrupt: Some(interrupt),
        calls: 1,
        times: Times {
            total,
            cpu: crate::cpu::process_seconds(total),
            ..Times::default()
        },
        ..Summary::default()
    };
    if printer
        .empty_call()
        .and_then(|()| printer.summary(&s))
        .is_err()
    {
        return Some(ExitCode::from(EXIT_PIPE));
    }
    Some(ExitCode::from(1))
}

/// Says why a solve call stopped early, on standard error (clingo's words, for a
/// signal and for the time limit alike), and which it was.
pub(crate) fn interrupt_of(summary: &SolveSummary) -> Option<Interrupt> {
    if !summary.interrupted {
        return None;
    }
    eout!("*** Info : (aspire): INTERRUPTED by signal!");
    Some(if crate::interrupt::interrupted() {
        Interrupt::Signal
    } else {
        Interrupt::TimeLimit
    })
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

/// clingo's warnings about option combinations, given before solving.
fn warnings(args: &Args, ctl: &Control) {
    let minimize = !ctl.program().minimizes.is_empty();
    if args.opt_mode == args::OptMode::Enum && args.opt_bounds.is_empty() && minimize {
        eout!("*** Warn : (aspire): opt-mode=enum: No bound given, optimize statement ignored.");
    }
    let search = args.search.effective();
    let domain = search.heuristic == Some(args::Heuristic::Domain);
    if args.dom_rec && !domain {
        eout!("*** Warn : (aspire): Reasoning mode requires domain heuristic and is ignored.");
    }
    if search.dom_mod.flatten().is_some() && !domain {
        eout!("*** Warn : (aspire): Domain options require heuristic 'Domain'!");
    }
    let consequences = args.enum_mode != args::EnumMode::Models;
    if consequences && minimize && args.opt_mode != args::OptMode::Ignore {
        eout!("*** Warn : (aspire): Optimization: Consequences may depend on enumeration order.");
    }
}

/// What a run knows while it solves.
struct Progress {
    /// The number of the next model.
    number: u64,
    /// Whether the optimal models of `optN` are being enumerated.
    optimal_phase: bool,
    first_model: Option<f64>,
    last_model: Option<f64>,
    /// The last consequence estimate: its atoms, and how many of them are still open.
    consequences: Option<(u64, u64)>,
    io_error: bool,
}

pub(crate) fn solve_and_print(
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
        eout!(
            "*** ERROR: (aspire): --cr-mode=subset cannot be combined with #minimize, #maximize or weak constraints"
        );
        return ExitCode::from(EXIT_ERROR);
    }
    let cr_atoms = if cr_subset {
        ctl.cr_atoms()
    } else {
        Vec::new()
    };
    warnings(args, ctl);
    let costs_shown =
        !cr_subset && !ctl.program().minimizes.is_empty() && args.opt_mode != args::OptMode::Ignore;
    let optimize = costs_shown && matches!(args.opt_mode, args::OptMode::Opt | args::OptMode::OptN);
    let optn = args.opt_mode == args::OptMode::OptN;
    let reading = start.elapsed().as_secs_f64();
    let _ = printer.phases(reading, 0.0);
    if printer.solving().is_err() {
        return ExitCode::from(EXIT_PIPE);
    }
    let solve_start = Instant::now();
    let facts = ctl
        .program()
        .outputs
        .iter()
        .filter(|o| o.condition.is_empty())
        .count() as u64;
    let candidates = ctl
        .options()
        .solve
        .consequence_atoms
        .as_ref()
        .map_or(0, Vec::len) as u64;
    let mut p = Progress {
        number: 0,
        optimal_phase: false,
        first_model: None,
        last_model: None,
        consequences: None,
        io_error: false,
    };
    let mut verifier = args
        .verify
        .then(|| crate::verify::Verifier::new(ctl, costs_shown));
    let mut verify_error: Option<String> = None;
    let mut on_model = |ctl: &Control, m: &Model| {
        let t = solve_start.elapsed().as_secs_f64();
        p.first_model.get_or_insert(t);
        p.last_model = Some(t);
        if let Some(v) = &mut verifier
            && let Err(e) = v.check(ctl, m)
        {
            verify_error = Some(e);
            return false;
        }
        let best = optn && m.optimal && m.kind == ModelKind::AnswerSet;
        if best && !p.optimal_phase {
            p.optimal_phase = true;
            p.number = 0;
        }
        p.number += 1;
        let needed = m.kind != ModelKind::AnswerSet || printer.wants_values();
        let mut symbols = if needed {
            ctl.shown_strings(m)
        } else {
            Vec::new()
        };
        if args.hide_aux {
            symbols.retain(|s| !s.starts_with('_'));
        }
        let consequences = match m.kind {
            ModelKind::AnswerSet => None,
            ModelKind::Brave => {
                let k = symbols.len() as u64;
                Some((k, (facts + candidates).max(k)))
            }
            ModelKind::Cautious => Some((facts.min(symbols.len() as u64), symbols.len() as u64)),
        };
        p.consequences = consequences.map(|(k, n)| (symbols.len() as u64, n - k));
        let shown = Shown {
            number: p.number,
            symbols,
            costs: if costs_shown {
                m.costs.clone()
            } else {
                Vec::new()
            },
            consequences,
            best,
            time: printer.elapsed(),
        };
        if printer.model(shown).is_err() {
            p.io_error = true;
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
    if p.io_error {
        return ExitCode::from(EXIT_PIPE);
    }
    if let Some(e) = verify_error {
        let _ = printer.flush();
        eout!("*** ERROR: (aspire): --verify: {e}");
        return ExitCode::from(EXIT_ERROR);
    }
    if let Some(v) = &verifier {
        eout!(
            "*** Info : (aspire): --verify: {} models checked{}",
            v.checked,
            if v.nonground_on() {
                " (ground and non-ground)"
            } else {
                ""
            }
        );
    }
    let interrupt = interrupt_of(&summary);
    if printer.end_call().is_err() {
        return ExitCode::from(EXIT_PIPE);
    }
    let solve_time = solve_start.elapsed().as_secs_f64();
    let mut s = summary_of(&summary, costs_shown, optimize, optn);
    s.interrupt = interrupt;
    s.winner = ctl.solver().map_or(0, |solver| solver.winner());
    s.consequences = p.consequences.map(|(k, open)| {
        let name = if args.enum_mode == args::EnumMode::Brave {
            "Brave"
        } else {
            "Cautious"
        };
        (name, k, if summary.exhausted { 0 } else { open })
    });
    let total = start.elapsed().as_secs_f64();
    s.times = Times {
        total,
        solve: solve_time,
        model: p.first_model.unwrap_or(0.0),
        unsat: if summary.exhausted {
            solve_time - p.last_model.unwrap_or(0.0)
        } else {
            0.0
        },
        cpu: crate::cpu::process_seconds(total),
    };
    if args.stats > 0 {
        s.stats = Some((stats_lines(ctl, args.stats), stats_tree(ctl)));
    }
    if printer.summary(&s).is_err() {
        return ExitCode::from(EXIT_PIPE);
    }
    ExitCode::from(exit_code(&summary))
}

/// The summary of a solve call, as far as the solver's summary decides it.
pub(crate) fn summary_of(
    summary: &SolveSummary,
    costs_shown: bool,
    optimize: bool,
    optn: bool,
) -> Summary {
    let sat = summary.models > 0;
    let optimum = costs_shown && sat && (summary.exhausted || summary.optimum_proven);
    let status = if !sat && summary.exhausted {
        Status::Unsatisfiable
    } else if !sat {
        Status::Unknown
    } else if optimum {
        Status::OptimumFound
    } else {
        Status::Satisfiable
    };
    Summary {
        status: Some(status),
        models: summary.models,
        complete: summary.exhausted,
        costs: (costs_shown && sat).then(|| summary.costs.clone()),
        optimize,
        optimal: if optn {
            summary.optimal_models
        } else {
            u64::from(optimize && summary.optimum_proven)
        },
        calls: 1,
        ..Summary::default()
    }
}

/// clasp's exit code: 10 for a model, 20 for an exhausted search, 1 for an interrupt.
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

/// The text lines of `--stats`.
fn stats_lines(ctl: &Control, level: u8) -> Vec<(String, String)> {
    let mut v = Vec::new();
    if let Some(solver) = ctl.solver() {
        let st = solver.stats();
        // clingo adds the domain heuristic's choices when there are any.
        let choices = match st.domain_choices {
            0 => st.choices.to_string(),
            d => format!("{:<8} (Domain: {d})", st.choices),
        };
        v.push(("Choices".into(), choices));
        v.push(("Conflicts".into(), st.conflicts.to_string()));
        v.push(("Restarts".into(), st.restarts.to_string()));
        v.push(("Lemmas".into(), st.learnt.to_string()));
        v.push(("Propagations".into(), st.propagations.to_string()));
        v.push((String::new(), String::new()));
        v.push(("Atoms".into(), st.atoms.to_string()));
        v.push(("Bodies".into(), st.bodies.to_string()));
        v.push(("Variables".into(), st.variables.to_string()));
        v.push(("Constraints".into(), st.clauses.to_string()));
        v.push(("Weight".into(), st.weight_constraints.to_string()));
        v.push(("UFS atoms".into(), st.ufs_atoms.to_string()));
        v.push(("UFS sets".into(), st.unfounded_sets.to_string()));
        v.push(("Loop nogoods".into(), st.loop_nogoods.to_string()));
        if st.minimality_tests > 0 {
            v.push(("Minimality tests".into(), st.minimality_tests.to_string()));
            v.push(("  Failed".into(), st.minimality_failures.to_string()));
        }
        if st.optimization_calls > 0 {
            v.push(("Cores".into(), st.cores.to_string()));
            v.push(("  Literals".into(), st.core_literals.to_string()));
            v.push(("Opt calls".into(), st.optimization_calls.to_string()));
            v.push(("BB finishes".into(), st.bb_finishes.to_string()));
        }
        v.push((String::new(), String::new()));
    }
    v.extend(ground_stats_lines(ctl, level));
    v
}

/// The statistics tree of `--stats --outf=2`: clingo's keys where aspire's counter
/// means the same, aspire's own under `aspire`.
fn stats_tree(ctl: &Control) -> StatValue {
    use StatValue::{Int, Map, Real};
    let m = |items: Vec<(&str, StatValue)>| {
        Map(items.into_iter().map(|(k, v)| (k.to_string(), v)).collect())
    };
    let g = ctl.ground_stats();
    let ground = m(vec![
        ("Atoms", Int(g.atoms as u64)),
        ("Rules", Int(g.rules as u64)),
        ("Facts", Int(g.facts as u64)),
        ("Normal", Int(g.normal as u64)),
        ("Choice", Int(g.choice as u64)),
        ("Disjunctive", Int(g.disjunctive as u64)),
        ("Constraints", Int(g.constraints as u64)),
        ("Weight", Int(g.weight as u64)),
        ("Minimize", Int(g.minimize as u64)),
        ("Time", Real(g.total_time.as_secs_f64())),
    ]);
    let Some(solver) = ctl.solver() else {
        return m(vec![("aspire", m(vec![("Ground", ground)]))]);
    };
    let st = solver.stats();
    m(vec![
        (
            "Core",
            m(vec![
                ("Choices", Int(st.choices)),
                ("Conflicts", Int(st.conflicts)),
                ("Restarts", Int(st.restarts)),
            ]),
        ),
        (
            "More",
            // clingo counts the domain heuristic's choices when it is in use.
            m(if ctl.options().solve.domain {
                vec![
                    ("DomChoices", Int(st.domain_choices)),
                    ("Lemma", m(vec![("Sum", Int(st.learnt))])),
                ]
            } else {
                vec![("Lemma", m(vec![("Sum", Int(st.learnt))]))]
            }),
        ),
        (
            "LP",
            m(vec![
                ("Atoms", Int(st.atoms)),
                ("Bodies", m(vec![("Final", Int(st.bodies))])),
            ]),
        ),
        (
            "Problem",
            m(vec![
                ("Variables", Int(st.variables)),
                ("Constraints", m(vec![("Sum", Int(st.clauses))])),
            ]),
        ),
        (
            "aspire",
            m(vec![
                ("Propagations", Int(st.propagations)),
                ("WeightConstraints", Int(st.weight_constraints)),
                ("UfsAtoms", Int(st.ufs_atoms)),
                ("UfsSets", Int(st.unfounded_sets)),
                ("LoopNogoods", Int(st.loop_nogoods)),
                ("MinimalityTests", Int(st.minimality_tests)),
                ("MinimalityFailures", Int(st.minimality_failures)),
                ("Cores", Int(st.cores)),
                ("CoreLiterals", Int(st.core_literals)),
                ("OptCalls", Int(st.optimization_calls)),
                ("BbFinishes", Int(st.bb_finishes)),
                ("Ground", ground),
            ]),
        ),
    ])
}

/// The grounder's statistics lines.
pub(crate) fn ground_stats_lines(ctl: &Control, level: u8) -> Vec<(String, String)> {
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
