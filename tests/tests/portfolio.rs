//! The compete portfolio (`-t N`) against one thread and the witnesses, on seeded
//! random ground programs.
//!
//! For each program (`verify::generate::ground_program`, small ones judged by brute
//! force, larger ones by the varisat reference engine) one solver of 2 to 4 threads
//! answers, one after the other on the same solver (so that a thread stopped as a loser
//! of one race is used again by the next call):
//! - one answer set: satisfiable exactly when `-t 1` and the witnesses say so, and the
//!   model is an answer set (`verify::Checker`);
//! - every answer set (`models = 0`, solved by thread 0 alone): the set of the
//!   witnesses, and on fresh solvers the models of `-t 1` in the same order;
//! - the optimum (`opt`) under both strategies, when there is an objective: the costs
//!   passed on decrease strictly, each is the cost of its model (recomputed by
//!   `verify::outcome::cost`) and each model is an answer set, the last one is optimal,
//!   and the summary's optimum is the witnesses' and `-t 1`'s.
//!
//! Every other program is solved by a portfolio that restarts after every conflict, so
//! that its threads exchange learnt clauses in the one-answer-set races.
//!
//! `ASPIRE_PORTFOLIO_SEEDS=N` sets the number of programs per size (default 150).

use aspire_program::{GroundProgram, SymbolTable};
use aspire_solve::{Model, OptMode, OptStrategy, SolveConfig, SolveSummary, Solver};
use aspire_verify::generate::{GroundConfig, ground_program};
use aspire_verify::{Checker, Interpretation, diff, outcome};
use std::time::Duration;

/// A limit no call of these small programs comes near; a call that reaches it fails.
const TIME_LIMIT: Duration = Duration::from_secs(60);

fn seeds() -> u64 {
    std::env::var("ASPIRE_PORTFOLIO_SEEDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(150)
}

fn run(solver: &mut Solver, config: &SolveConfig) -> (Vec<Model>, SolveSummary) {
    solver.set_config(config);
    solver.set_time_limit(Some(TIME_LIMIT));
    let mut models = Vec::new();
    let summary = solver.solve(&[], &mut |m| {
        models.push(m.clone());
        true
    });
    assert!(!summary.interrupted, "the call ended early: {summary:?}");
    (models, summary)
}

fn solver(p: &GroundProgram, threads: usize) -> Solver {
    solver_with(p, threads, aspire_solve::CdclConfig::default())
}

fn solver_with(p: &GroundProgram, threads: usize, cdcl: aspire_solve::CdclConfig) -> Solver {
    let config = SolveConfig {
        threads,
        cdcl,
        ..SolveConfig::default()
    };
    Solver::new(p, &config).expect("a generated program is valid")
}

/// Checks one program; returns what went wrong. With `eager`, the portfolio restarts
/// after every conflict, so that its threads exchange learnt clauses (at restarts)
/// even on small programs.
fn check(p: &GroundProgram, threads: usize, eager: bool) -> Result<(), String> {
    let checker = Checker::new(p);
    let is_answer_set = |m: &Model| {
        checker
            .check(&m.atoms)
            .map_err(|why| format!("{:?} is not an answer set: {why:?}", m.atoms))
    };
    let mut one = solver(p, 1);
    let mut core = aspire_solve::CdclConfig::default();
    if eager {
        core.luby_unit = 1;
    }
    let mut many = solver_with(p, threads, core);
    if many.threads() != threads {
        return Err(format!("{} threads instead of {threads}", many.threads()));
    }
    let witnesses = diff::witness(p, &outcome::Config::default());

    // One answer set.
    let sat = SolveConfig {
        models: 1,
        opt_mode: OptMode::Ignore,
        ..SolveConfig::default()
    };
    let (m1, _) = run(&mut one, &sat);
    let (mn, sn) = run(&mut many, &sat);
    if mn.len() != m1.len() || mn.len() != usize::from(!witnesses.is_empty()) {
        return Err(format!(
            "one model: -t 1 found {}, -t {threads} {}, the witnesses {}",
            m1.len(),
            mn.len(),
            witnesses.len()
        ));
    }
    if sn.models != mn.len() as u64 || many.winner() >= threads {
        return Err(format!(
            "one model: summary {sn:?}, winner {}",
            many.winner()
        ));
    }
    mn.iter().try_for_each(is_answer_set)?;

    // Every answer set, by thread 0 alone: on the solver of the race above (whose thread
    // 0 may have been stopped as a loser) the set of the witnesses; on fresh solvers the
    // models of -t 1 in the order of -t 1.
    let all = SolveConfig {
        models: 0,
        opt_mode: OptMode::Ignore,
        ..SolveConfig::default()
    };
    let atoms = |ms: &[Model]| ms.iter().map(|m| m.atoms.clone()).collect::<Vec<_>>();
    let (mn, _) = run(&mut many, &all);
    if many.winner() != 0 {
        return Err(format!("all models: winner {}", many.winner()));
    }
    let mut found = atoms(&mn);
    found.sort();
    let mut expected = witnesses;
    expected.sort();
    if found != expected {
        return Err(format!("all models: {found:?}, the witnesses {expected:?}"));
    }
    let (m1, s1) = run(&mut solver(p, 1), &all);
    let (mn, sn) = run(&mut solver(p, threads), &all);
    if atoms(&mn) != atoms(&m1) || sn != s1 {
        return Err(format!(
            "all models, fresh: -t 1 {:?} {s1:?}; -t {threads} {:?} {sn:?}",
            atoms(&m1),
            atoms(&mn)
        ));
    }

    // The optimum, under both strategies.
    if !p.minimizes.is_empty() {
        let expected = diff::witness_optimum(p, &outcome::Config::default());
        for strategy in [OptStrategy::Bb, OptStrategy::Usc] {
            let opt = SolveConfig {
                opt_strategy: strategy,
                ..SolveConfig::default()
            };
            let (_, s1) = run(&mut one, &opt);
            let (mn, sn) = run(&mut many, &opt);
            let what = format!("opt {strategy:?}");
            for w in mn.windows(2) {
                if w[1].costs >= w[0].costs {
                    return Err(format!(
                        "{what}: costs {:?} after {:?}",
                        w[1].costs, w[0].costs
                    ));
                }
            }
            for m in &mn {
                is_answer_set(m)?;
                let x = Interpretation::from_atoms(p.atom_count, &m.atoms);
                let cost = outcome::cost(p, &x);
                if cost != m.costs {
                    return Err(format!(
                        "{what}: {:?} costs {cost:?}, not {:?}",
                        m.atoms, m.costs
                    ));
                }
            }
            match &expected {
                None if mn.is_empty() && sn.models == 0 && s1.models == 0 => {}
                Some(o) => {
                    let last = mn.last().ok_or(format!("{what}: no model"))?;
                    if !sn.optimum_proven
                        || sn.costs != o.cost
                        || s1.costs != o.cost
                        || last.costs != o.cost
                        || !o.models.contains(&last.atoms)
                        || sn.models != mn.len() as u64
                    {
                        return Err(format!(
                            "{what}: optimum {:?}; -t 1 {s1:?}; -t {threads} {sn:?}, last {last:?}",
                            o.cost
                        ));
                    }
                }
                None => return Err(format!("{what}: no optimum, but -t {threads} {sn:?}")),
            }
        }
    }

    Ok(())
}

fn family(name: &str, config: &GroundConfig) {
    let mut failures = Vec::new();
    for seed in 0..seeds() {
        let mut symbols = SymbolTable::new();
        let p = ground_program(seed, config, &mut symbols);
        let threads = 2 + (seed % 3) as usize;
        let eager = seed % 2 == 1;
        if let Err(e) = check(&p, threads, eager) {
            failures.push(format!(
                "{name} seed {seed} (-t {threads}, eager {eager}): {e}"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn small_programs_agree_with_one_thread_and_brute_force() {
    family("small", &GroundConfig::default());
}

#[test]
fn larger_programs_agree_with_one_thread_and_the_reference_engine() {
    family(
        "larger",
        &GroundConfig {
            max_atoms: 40,
            max_rules: 60,
            ..GroundConfig::default()
        },
    );
}
