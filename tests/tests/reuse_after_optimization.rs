//! A solver reused after an optimisation call enumerates each answer set once.
//!
//! Multi-shot users (the Python module, `Control`) may optimise, then enumerate with
//! the same solver. What an optimisation adds to the solver (activation literals, the
//! outputs of core-guided cardinality constraints) must not make enumeration report an
//! answer set twice.

use aspire_program::SymbolTable;
use aspire_solve::{Model, OptMode, OptStrategy, SolveConfig, Solver};
use aspire_verify::generate::{GroundConfig, ground_program};
use aspire_verify::{diff, outcome};

fn all(solver: &mut Solver, config: &SolveConfig) -> Vec<Model> {
    solver.set_config(config);
    let mut models = Vec::new();
    solver.solve(&[], &mut |m| {
        models.push(m.clone());
        true
    });
    models
}

#[test]
fn enumeration_after_optimization_reports_each_answer_set_once() {
    let mut failures = Vec::new();
    for seed in 0..300 {
        let mut symbols = SymbolTable::new();
        let p = ground_program(seed, &GroundConfig::default(), &mut symbols);
        if p.minimizes.is_empty() {
            continue;
        }
        for strategy in [OptStrategy::Usc, OptStrategy::Bb] {
            let opt = SolveConfig {
                models: 0,
                opt_mode: OptMode::Opt,
                opt_strategy: strategy,
                ..SolveConfig::default()
            };
            let mut solver = Solver::new(&p, &opt).expect("a generated program is valid");
            all(&mut solver, &opt);
            let enumerate = SolveConfig {
                models: 0,
                opt_mode: OptMode::Ignore,
                ..SolveConfig::default()
            };
            let mut found: Vec<Vec<_>> = all(&mut solver, &enumerate)
                .into_iter()
                .map(|m| {
                    let mut a = m.atoms;
                    a.sort_unstable();
                    a
                })
                .collect();
            found.sort();
            let n = found.len();
            found.dedup();
            let expected = diff::witness(&p, &outcome::Config { project: false });
            if found.len() != n || found != expected {
                failures.push(format!(
                    "seed {seed} ({strategy:?}): {n} reported, {} distinct, {} answer sets",
                    found.len(),
                    expected.len()
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
