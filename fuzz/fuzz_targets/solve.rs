//! Fuzz target: the solver on random ground programs, judged by the witnesses.
//!
//! The input's bytes decide a ground program of at most 12 atoms (`common::Bytes`):
//! facts, normal, choice and disjunctive rules, integrity constraints, weight bodies,
//! minimize statements (priorities, negative weights), externals with all four values
//! (also on atoms that rules define, and declared twice), acyclicity edges (`#edge`),
//! assumptions and a projection. The program is written as aspif and read back (the
//! solver gets random aspif, as from `gringo --output=intermediate`), and
//! `aspire_solve::Solver` then
//! - enumerates all answer sets (`--opt-mode=ignore`): every model passes the checker,
//!   none comes twice, and the set equals the brute force's;
//! - with a projection, enumerates projected answer sets: each representative passes
//!   the checker and the projections equal the brute force's;
//! - with minimize statements, finds the optimum and the optimal models (`optN`, `bb` or
//!   `usc` as the input says): equal to the brute force's.
//!
//! Disjunctive rules may have a head atom in their positive body, externals may be
//! atoms that rules define and may be declared twice (the witness reads them as clasp
//! does), and `#edge` edges are generated.
#![no_main]

#[path = "common.rs"]
mod common;

use aspire_program::aspif::{self, AspifWriter};
use aspire_program::{
    Atom, AtomLit, Body, Edge, ExternalValue, GroundProgram, HeadKind, Rule, SymbolTable,
    WeightedLit,
};
use aspire_solve::{OptMode, OptStrategy, Projection, SolveConfig, Solver};
use aspire_verify::outcome::Optimum;
use aspire_verify::{Config, brute};
use common::{Bytes, judge_models};
use libfuzzer_sys::fuzz_target;
use std::time::Duration;

fn lit(b: &mut Bytes<'_>, atoms: &[Atom]) -> AtomLit {
    let a = *b.pick(atoms);
    if b.one_in(3) { a.neg() } else { a.pos() }
}

fn program(b: &mut Bytes<'_>) -> GroundProgram {
    let mut p = GroundProgram::new();
    let n = 1 + b.below(12);
    let atoms: Vec<Atom> = (0..n).map(|_| p.new_atom()).collect();
    for _ in 0..b.below(16) {
        let kind = b.below(6);
        let mut head: Vec<Atom> = (0..1 + b.below(3)).map(|_| *b.pick(&atoms)).collect();
        let body_len = b.below(4);
        let lits: Vec<AtomLit> = (0..body_len).map(|_| lit(b, &atoms)).collect();
        let (kind, body) = match kind {
            // h :- B.  and the facts among them.
            0 => {
                head.truncate(1);
                (HeadKind::Disjunctive, Body::Normal(lits))
            }
            // {H} :- B.
            1 => (HeadKind::Choice, Body::Normal(lits)),
            // h1 ; ... ; hk :- B.  (a head atom may be in the positive body)
            2 => (HeadKind::Disjunctive, Body::Normal(lits)),
            // :- B.
            3 => {
                head.clear();
                (HeadKind::Disjunctive, Body::Normal(lits))
            }
            // H :- k <= [l1=w1, ...].  with any head kind.
            _ => {
                let kind = match b.below(3) {
                    0 => HeadKind::Choice,
                    1 => {
                        head.truncate(1);
                        HeadKind::Disjunctive
                    }
                    _ => HeadKind::Disjunctive,
                };
                let wl: Vec<WeightedLit> = (0..1 + b.below(4))
                    .map(|_| WeightedLit::new(lit(b, &atoms), b.range(1, 4)))
                    .collect();
                if b.one_in(8) {
                    head.clear();
                }
                let bound = b.range(0, 8);
                (kind, Body::Weight { bound, lits: wl })
            }
        };
        p.add_rule(Rule { kind, head, body });
    }
    if b.one_in(2) {
        for _ in 0..1 + b.below(2) {
            let priority = b.range(0, 2) as i32;
            let lits: Vec<WeightedLit> = (0..1 + b.below(4))
                .map(|_| WeightedLit::new(lit(b, &atoms), b.range(-3, 3)))
                .collect();
            p.add_minimize(priority, lits);
        }
    }
    // #external a. [v]  for any atoms, defined by rules or not, some twice (an external
    // that a rule can support is not external; a release is final).
    if b.one_in(3) {
        for _ in 0..1 + b.below(4) {
            let atom = *b.pick(&atoms);
            let value = *b.pick(&[
                ExternalValue::Free,
                ExternalValue::True,
                ExternalValue::False,
                ExternalValue::Release,
            ]);
            p.externals.push(aspire_program::External { atom, value });
        }
    }
    // #edge (u,v) : l1, ..., ln.  over nodes 0..4.
    if b.one_in(3) {
        for _ in 0..1 + b.below(5) {
            let (u, v) = (b.below(4) as i32, b.below(4) as i32);
            let condition: Vec<AtomLit> = (0..b.below(3)).map(|_| lit(b, &atoms)).collect();
            p.edges.push(Edge { u, v, condition });
        }
    }
    if b.one_in(6) {
        let l = lit(b, &atoms);
        p.assumptions.push(l);
    }
    if b.one_in(4) {
        let proj: Vec<Atom> = atoms.iter().copied().filter(|_| b.one_in(2)).collect();
        p.projections = Some(proj);
    }
    p
}

fn solve(p: &GroundProgram, config: SolveConfig) -> (Vec<aspire_solve::Model>, bool) {
    let mut s = Solver::new(p, &config).unwrap_or_else(|e| panic!("Solver::new: {e}"));
    s.set_time_limit(Some(Duration::from_secs(10)));
    let mut models = Vec::new();
    let summary = s.solve(&[], &mut |m| {
        models.push(m.clone());
        models.len() < 10_000
    });
    assert!(!summary.interrupted, "the solver took more than 10 s");
    (models, summary.exhausted)
}

/// `p` as aspif text and read back: the solver's input is what `aspire_program::aspif`
/// reads, so the target exercises the writer and the reader too.
fn through_aspif(p: &GroundProgram) -> GroundProgram {
    let symbols = SymbolTable::new();
    let mut w = AspifWriter::new(Vec::new(), false).expect("writing to a Vec");
    w.write_step(p, &symbols)
        .unwrap_or_else(|e| panic!("the aspif writer rejects a generated program: {e}"));
    let bytes = w.finish().expect("writing to a Vec");
    let mut symbols = SymbolTable::new();
    let mut read = aspif::read(&bytes, &mut symbols).unwrap_or_else(|e| {
        panic!(
            "the aspif reader rejects what the writer wrote: {e}\n{}",
            String::from_utf8_lossy(&bytes)
        )
    });
    assert_eq!(read.steps.len(), 1, "one step written, one read");
    read.steps.pop().expect("one step")
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    let p = through_aspif(&program(&mut b));
    let strategy = if b.one_in(2) {
        OptStrategy::Bb
    } else {
        OptStrategy::Usc
    };
    let base = SolveConfig {
        models: 0,
        opt_mode: OptMode::Ignore,
        ..SolveConfig::default()
    };
    let (models, exhausted) = solve(&p, base.clone());
    assert!(exhausted, "enumeration did not exhaust the search");
    let sets: Vec<Vec<Atom>> = models.iter().map(|m| m.atoms.clone()).collect();
    judge_models(&p, &sets, true, false, "enumeration");

    if let Some(proj) = &p.projections {
        let (models, _) = solve(
            &p,
            SolveConfig {
                projection: Projection::Program,
                ..base.clone()
            },
        );
        let reps: Vec<Vec<Atom>> = models.iter().map(|m| m.atoms.clone()).collect();
        judge_models(&p, &reps, false, false, "projection (representatives)");
        let mut projected: Vec<Vec<Atom>> = reps
            .iter()
            .map(|m| m.iter().copied().filter(|a| proj.contains(a)).collect())
            .collect();
        projected.sort();
        let expected = brute::enumerate(&p, &Config { project: true }).expect("≤ 12 atoms");
        assert_eq!(projected, expected, "projected answer sets");
    }

    if !p.minimizes.is_empty() {
        let (models, _) = solve(
            &p,
            SolveConfig {
                opt_mode: OptMode::OptN,
                opt_strategy: strategy,
                ..base
            },
        );
        let all: Vec<Vec<Atom>> = models.iter().map(|m| m.atoms.clone()).collect();
        judge_models(&p, &all, false, true, "optN (every model)");
        let optimal: Vec<_> = models.iter().filter(|m| m.optimal).collect();
        let flagged: Vec<Vec<Atom>> = optimal.iter().map(|m| m.atoms.clone()).collect();
        judge_models(&p, &flagged, false, false, "optN (optimal models)");
        assert!(
            optimal.windows(2).all(|w| w[0].costs == w[1].costs),
            "optimal models with different costs"
        );
        let found = optimal.first().map(|first| {
            let mut models: Vec<Vec<Atom>> = optimal.iter().map(|m| m.atoms.clone()).collect();
            models.sort();
            Optimum {
                priorities: first.priorities.clone(),
                cost: first.costs.clone(),
                models,
            }
        });
        let expected = brute::optimize(&p, &Config::default()).expect("≤ 12 atoms");
        assert_eq!(found, expected, "optimum ({strategy:?})");
    }
});
