//! The domain heuristic changes how aspire searches, never what it finds: on seeded
//! random ground programs (`verify::generate::ground_program`) with random `#heuristic`
//! directives added (every modifier, values and priorities beyond clasp's 16-bit ranges,
//! conditions of up to three literals, atoms that are facts or have no rules, several
//! directives on one atom), `aspire_solve::Solver` with `SolveConfig::domain` (and
//! sometimes a `--dom-mod` default modification) must give
//!
//! - every answer set of the reference engine (`verify::reference`, varisat with loop
//!   formulas, sharing nothing with `aspire-solve`), and no other;
//! - with a `#project` directive, each projected answer set once;
//! - with minimize statements, the reference's optimum and its optimal models under
//!   `optN`, by branch-and-bound and by core-guided search.
//!
//! The projected case matters most: projected enumeration relies on the projected atoms
//! being decided first, which the heuristic's levels must not upset.
//!
//! `ASPIRE_DOMAIN_SEEDS=N` sets the number of programs (default 3000).

use aspire_program::{Atom, GroundProgram, Heuristic, HeuristicModifier, SymbolTable};
use aspire_solve::{
    AtomPick, DefaultModifier, OptMode, OptStrategy, Projection, SolveConfig, Solver,
};
use aspire_verify::generate::{GroundConfig, ground_program};
use aspire_verify::rng::Rng;
use aspire_verify::{Config, reference};
use std::time::Duration;

/// Adds random directives to `p`.
fn add_heuristics(p: &mut GroundProgram, rng: &mut Rng) {
    const MODIFIERS: [HeuristicModifier; 6] = [
        HeuristicModifier::Level,
        HeuristicModifier::Sign,
        HeuristicModifier::Factor,
        HeuristicModifier::Init,
        HeuristicModifier::True,
        HeuristicModifier::False,
    ];
    let atoms = p.atom_count.max(1) as i64;
    let atom = |rng: &mut Rng| Atom::new(rng.range(1, atoms) as u32);
    for _ in 0..rng.range(1, 8) {
        let a = atom(rng);
        let condition = (0..rng.range(0, 3))
            .map(|_| {
                let c = atom(rng);
                if rng.chance(60) { c.pos() } else { c.neg() }
            })
            .collect();
        let bias = if rng.chance(5) {
            rng.range(-70_000, 70_000) as i32
        } else {
            rng.range(-3, 3) as i32
        };
        let priority = if rng.chance(5) {
            rng.range(0, 100_000) as u32
        } else {
            rng.range(0, 3) as u32
        };
        p.heuristics.push(Heuristic {
            modifier: *rng.pick(&MODIFIERS),
            atom: a,
            bias,
            priority,
            condition,
        });
    }
}

fn dom_mod(rng: &mut Rng) -> Option<(DefaultModifier, AtomPick)> {
    const MODS: [DefaultModifier; 7] = [
        DefaultModifier::Level,
        DefaultModifier::Pos,
        DefaultModifier::True,
        DefaultModifier::Neg,
        DefaultModifier::False,
        DefaultModifier::Init,
        DefaultModifier::Factor,
    ];
    if !rng.chance(30) {
        return None;
    }
    let pick = AtomPick {
        scc: rng.chance(30),
        hcc: rng.chance(30),
        disj: rng.chance(30),
        opt: rng.chance(30),
        show: rng.chance(30),
    };
    Some((*rng.pick(&MODS), pick))
}

struct Run {
    models: Vec<aspire_solve::Model>,
}

fn solve(p: &GroundProgram, config: &SolveConfig) -> Result<Run, String> {
    let mut s = Solver::new(p, config).map_err(|e| e.to_string())?;
    s.set_time_limit(Some(Duration::from_secs(20)));
    let mut models = Vec::new();
    let summary = s.solve(&[], &mut |m| {
        models.push(m.clone());
        models.len() < 100_000
    });
    if summary.interrupted || !summary.exhausted {
        return Err(format!("the search did not finish: {summary:?}"));
    }
    Ok(Run { models })
}

fn sorted(mut v: Vec<Vec<Atom>>) -> Vec<Vec<Atom>> {
    for m in &mut v {
        m.sort_unstable();
    }
    v.sort();
    v
}

/// The disagreement of the domain-heuristic solver with the reference on `p`, if any.
fn check(p: &GroundProgram, dm: Option<(DefaultModifier, AtomPick)>) -> Result<(), String> {
    let base = SolveConfig {
        models: 0,
        domain: true,
        dom_mod: dm,
        ..SolveConfig::default()
    };
    let ignore = SolveConfig {
        opt_mode: OptMode::Ignore,
        ..base.clone()
    };
    let found = sorted(
        solve(p, &ignore)?
            .models
            .into_iter()
            .map(|m| m.atoms)
            .collect(),
    );
    let expected = reference::enumerate(p, &Config::default());
    if found != expected {
        return Err(format!("answer sets {found:?}, reference {expected:?}"));
    }
    if let Some(proj) = &p.projections {
        let config = SolveConfig {
            projection: Projection::Program,
            ..ignore.clone()
        };
        let found: Vec<Vec<Atom>> = solve(p, &config)?
            .models
            .into_iter()
            .map(|m| m.atoms.into_iter().filter(|a| proj.contains(a)).collect())
            .collect();
        let n = found.len();
        let found = sorted(found);
        let mut distinct = found.clone();
        distinct.dedup();
        let expected = reference::enumerate(p, &Config { project: true });
        if distinct != expected || n != distinct.len() {
            return Err(format!(
                "projected: {n} reported, {distinct:?}; reference {expected:?}"
            ));
        }
    }
    if !p.minimizes.is_empty() {
        let expected = reference::optimize(p, &Config::default());
        for strategy in [OptStrategy::Bb, OptStrategy::Usc] {
            let config = SolveConfig {
                opt_mode: OptMode::OptN,
                opt_strategy: strategy,
                ..base.clone()
            };
            let run = solve(p, &config)?;
            let optimal: Vec<_> = run.models.iter().filter(|m| m.optimal).collect();
            let found = optimal.first().map(|m| {
                (
                    m.costs.clone(),
                    sorted(optimal.iter().map(|m| m.atoms.clone()).collect()),
                )
            });
            let want = expected
                .as_ref()
                .map(|o| (o.cost.clone(), o.models.clone()));
            if found != want {
                return Err(format!(
                    "optN {strategy:?}: found {found:?}, reference {want:?}"
                ));
            }
        }
    }
    Ok(())
}

#[test]
fn the_domain_heuristic_keeps_the_answer_sets() {
    let seeds: u64 = std::env::var("ASPIRE_DOMAIN_SEEDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3000);
    let config = GroundConfig {
        heuristics: 0,
        ..GroundConfig::default()
    };
    let mut failures = Vec::new();
    let (mut with_models, mut projected, mut optimised) = (0, 0, 0);
    for seed in 0..seeds {
        let mut symbols = SymbolTable::new();
        let mut p = ground_program(seed, &config, &mut symbols);
        let mut rng = Rng::new(seed ^ 0x5eed_d0a1);
        add_heuristics(&mut p, &mut rng);
        let dm = dom_mod(&mut rng);
        with_models += usize::from(!reference::enumerate(&p, &Config::default()).is_empty());
        projected += usize::from(p.projections.is_some());
        optimised += usize::from(!p.minimizes.is_empty());
        if let Err(e) = check(&p, dm) {
            failures.push(format!(
                "seed {seed} (dom-mod {dm:?}): {e}\n{}",
                aspire_program::text::to_string(&p, &symbols)
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {seeds} programs differ:\n{}",
        failures.len(),
        failures
            .iter()
            .take(5)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
    eprintln!(
        "{seeds} programs: {with_models} with models, {projected} projected, {optimised} optimised"
    );
    // The programs exercise what they should.
    assert!(
        with_models * 3 > seeds as usize,
        "{with_models} of {seeds} have models"
    );
    assert!(projected * 10 > seeds as usize, "{projected} projected");
    assert!(optimised * 5 > seeds as usize, "{optimised} optimised");
}
