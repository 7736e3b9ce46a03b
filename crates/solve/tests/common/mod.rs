//! Helpers shared by the solver's technique tests: every answer set of a program (or of
//! a solver in its current state), sorted, with the enumeration required to finish.

// Each test file uses some of these helpers.
#![allow(dead_code)]

use aspire_program::{Atom, GroundProgram};
use aspire_solve::{SolveConfig, Solver};

/// Every model `s` enumerates now, sorted (the enumeration must be exhaustive).
pub fn models_of(s: &mut Solver) -> Vec<Vec<Atom>> {
    let mut out = Vec::new();
    let summary = s.solve(&[], &mut |m| {
        out.push(m.atoms.clone());
        true
    });
    assert!(summary.exhausted, "enumeration finishes");
    out.sort();
    out
}

/// Every answer set of `p`, sorted.
pub fn all_models(p: &GroundProgram) -> Vec<Vec<Atom>> {
    let config = SolveConfig {
        models: 0,
        ..SolveConfig::default()
    };
    models_of(&mut Solver::new(p, &config).expect("a valid program"))
}
