//! Solves an aspif file (as `clingo --mode=gringo` writes it) and prints clingo-like
//! output: `solve_aspif FILE [-n N] [--opt-mode=opt|optN|enum|ignore] [--opt-strategy=bb|usc]
//! [--enum-mode=brave|cautious] [--project] [-q] [--stats]`. A development tool for
//! measuring the solver before the CLI exists.

use std::time::Instant;

use aspire_program::{SymbolTable, aspif};
use aspire_solve::{EnumMode, OptMode, OptStrategy, Projection, SolveConfig, Solver};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut config = SolveConfig::default();
    let mut file = None;
    let mut quiet = false;
    let mut stats = false;
    let mut i = 0;
    while i < args.len() {
        let a = args[i].as_str();
        match a {
            "-n" => {
                i += 1;
                config.models = args[i].parse().expect("-n takes a number");
            }
            "-q" => quiet = true,
            "--stats" => stats = true,
            "--project" => config.projection = Projection::Program,
            _ if a.starts_with("--opt-mode=") => {
                config.opt_mode = match &a[11..] {
                    "optN" => OptMode::OptN,
                    "enum" => OptMode::Enum,
                    "ignore" => OptMode::Ignore,
                    _ => OptMode::Opt,
                }
            }
            _ if a.starts_with("--opt-strategy=") => {
                config.opt_strategy = if &a[15..] == "bb" {
                    OptStrategy::Bb
                } else {
                    OptStrategy::Usc
                }
            }
            _ if a.starts_with("--enum-mode=") => {
                config.enum_mode = if &a[12..] == "brave" {
                    EnumMode::Brave
                } else {
                    EnumMode::Cautious
                }
            }
            _ if a.starts_with("--seed=") => {
                config.cdcl.seed = a[7..].parse().expect("--seed takes a number")
            }
            _ => file = Some(a.to_string()),
        }
        i += 1;
    }
    if let Ok(r) = std::env::var("ASPIRE_CDCL") {
        config.cdcl.apply(&r).expect("valid ASPIRE_CDCL settings");
    }
    if let Ok(r) = std::env::var("ASPIRE_CORE_BUDGET") {
        config.core_budget = r.parse().expect("a number");
    }
    if let Ok(r) = std::env::var("ASPIRE_CORE_LEVEL_BUDGET") {
        config.core_level_budget = r.parse().expect("a number");
    }
    if let Ok(r) = std::env::var("ASPIRE_RESTARTS") {
        config.cdcl.restarts = match r.as_str() {
            "luby" => aspire_cdcl::RestartPolicy::Luby,
            "never" => aspire_cdcl::RestartPolicy::Never,
            _ => aspire_cdcl::RestartPolicy::Glucose,
        };
    }
    if let Ok(r) = std::env::var("ASPIRE_LUBY") {
        config.cdcl.luby_unit = r.parse().expect("a number");
    }
    if let Ok(r) = std::env::var("ASPIRE_DECAY") {
        config.cdcl.var_decay = r.parse().expect("a number");
    }
    let text = match &file {
        Some(f) => std::fs::read_to_string(f).expect("readable input"),
        None => std::io::read_to_string(std::io::stdin()).expect("readable stdin"),
    };
    let start = Instant::now();
    let mut symbols = SymbolTable::new();
    let prog = match aspif::read_str(&text, &mut symbols) {
        Ok(a) => a.steps.into_iter().next().unwrap_or_default(),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(65);
        }
    };
    let mut solver = Solver::new(&prog, &config).expect("a valid program");
    let t_solve = Instant::now();
    let summary = solver.solve(&[], &mut |m| {
        if !quiet {
            println!("Answer: {}", m.number);
            let mut shown: Vec<String> = prog
                .outputs
                .iter()
                .filter(|o| {
                    o.condition
                        .iter()
                        .all(|&l| m.contains(l.atom()) == l.is_positive())
                })
                .map(|o| symbols.to_string(o.symbol))
                .collect();
            shown.sort();
            println!("{}", shown.join(" "));
            if !m.costs.is_empty() {
                println!(
                    "Optimization: {}",
                    m.costs
                        .iter()
                        .map(|c| c.to_string())
                        .collect::<Vec<_>>()
                        .join(" ")
                );
            }
        }
        true
    });
    let status = match summary.result {
        aspire_solve::Satisfiability::Sat if summary.optimum_proven => "OPTIMUM FOUND",
        aspire_solve::Satisfiability::Sat => "SATISFIABLE",
        aspire_solve::Satisfiability::Unsat => "UNSATISFIABLE",
        aspire_solve::Satisfiability::Unknown => "UNKNOWN",
    };
    println!("{status}");
    println!(
        "Models       : {}{}",
        summary.models,
        if summary.exhausted { "" } else { "+" }
    );
    if summary.optimal_models > 0 {
        println!("  Optimal    : {}", summary.optimal_models);
    }
    if !summary.costs.is_empty() {
        println!(
            "Optimization : {}",
            summary
                .costs
                .iter()
                .map(|c| c.to_string())
                .collect::<Vec<_>>()
                .join(" ")
        );
    }
    println!(
        "Time         : {:.3}s (Solving: {:.3}s)",
        start.elapsed().as_secs_f64(),
        t_solve.elapsed().as_secs_f64()
    );
    if stats {
        println!("{:?}", solver.stats());
        println!("{:?}", solver.core_stats());
    }
}
