//! The solver alone: ground programs built here, in memory, so that a
//! regression of the CDCL core or of the ASP translation shows without the grounder.
//!
//! Each family stresses one part of the solver:
//! - `php_9_8`: pigeonhole, 9 pigeons into 8 holes (unsatisfiable; pure conflict analysis
//!   over binary clauses);
//! - `sat3_v150_r426`: random 3-SAT with 150 variables at the threshold ratio 4.26
//!   written as ASP (a choice rule per variable, one integrity constraint per clause);
//! - `hamcycle_n40`: Hamiltonian cycle on a planted digraph (non-tight: reachability
//!   through the guessed edges, so the unfounded-set propagator works);
//! - `hamcount_n12`: all Hamiltonian cycles of a small digraph (enumeration);
//! - `vc_n40_bb` / `vc_n40_usc`: minimum vertex cover (`#minimize`) with
//!   branch-and-bound and with core-guided search.
//!
//! Every instance is deterministic (a fixed linear congruential generator); the expected
//! outcome is asserted once before measuring, so a wrong solver fails the bench instead of
//! measuring nonsense. A measured iteration is translation plus search
//! (`Solver::new` and `Solver::solve`), as in one call of the `aspire` binary after
//! grounding.
//!
//! Run: `cargo bench -p aspire-benches --bench solve`.

use aspire_program::{Atom, AtomLit, GroundProgram, WeightedLit};
use aspire_solve::{OptStrategy, Satisfiability, SolveConfig, SolveSummary, Solver};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// A small deterministic generator (Knuth's MMIX constants), so that the instances do not
/// depend on a crate's random number algorithm.
struct Lcg(u64);

impl Lcg {
    fn below(&mut self, n: u64) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 33) % n
    }
}

/// Pigeonhole with `holes + 1` pigeons:
/// `{ p(I,H) }.  :- not p(I,1), ..., not p(I,n).  :- p(I,H), p(J,H), I < J.`
fn pigeonhole(holes: usize) -> GroundProgram {
    let mut g = GroundProgram::new();
    let p: Vec<Vec<Atom>> = (0..=holes)
        .map(|_| (0..holes).map(|_| g.new_atom()).collect())
        .collect();
    g.add_choice(p.iter().flatten().copied().collect(), vec![]);
    for row in &p {
        g.add_constraint(row.iter().map(|a| a.neg()).collect());
    }
    for h in 0..holes {
        let column: Vec<Atom> = p.iter().map(|row| row[h]).collect();
        for (i, a) in column.iter().enumerate() {
            for b in &column[i + 1..] {
                g.add_constraint(vec![a.pos(), b.pos()]);
            }
        }
    }
    g
}

/// Random 3-SAT with `vars` variables and `clauses` clauses of three distinct variables:
/// `{ x(V) }.` and, for a clause `l1 ∨ l2 ∨ l3`, `:- ¬l1, ¬l2, ¬l3.`
fn random_3sat(vars: usize, clauses: usize, seed: u64) -> GroundProgram {
    let mut g = GroundProgram::new();
    let x: Vec<Atom> = (0..vars).map(|_| g.new_atom()).collect();
    g.add_choice(x.clone(), vec![]);
    let mut rng = Lcg(seed);
    for _ in 0..clauses {
        let mut vs: Vec<usize> = Vec::with_capacity(3);
        while vs.len() < 3 {
            let v = rng.below(vars as u64) as usize;
            if !vs.contains(&v) {
                vs.push(v);
            }
        }
        // The body is the clause's negation: `not x` for a positive literal.
        let body: Vec<AtomLit> = vs
            .iter()
            .map(|&v| {
                if rng.below(2) == 0 {
                    x[v].neg()
                } else {
                    x[v].pos()
                }
            })
            .collect();
        g.add_constraint(body);
    }
    g
}

/// A digraph on `n` nodes with the planted cycle `0 → 1 → … → n−1 → 0` and `extra`
/// further arcs per node, without loops or duplicates.
fn planted_digraph(n: usize, extra: usize, seed: u64) -> Vec<(usize, usize)> {
    let mut rng = Lcg(seed);
    let mut arcs: Vec<(usize, usize)> = (0..n).map(|u| (u, (u + 1) % n)).collect();
    for u in 0..n {
        let mut added = 0;
        while added < extra {
            let v = rng.below(n as u64) as usize;
            if v != u && !arcs.contains(&(u, v)) {
                arcs.push((u, v));
                added += 1;
            }
        }
    }
    arcs.sort_unstable();
    arcs
}

/// Hamiltonian cycles of a digraph (non-tight):
/// `{ in(U,V) } :- arc(U,V).`  exactly one outgoing and one incoming arc per node,
/// `reach(0).  reach(V) :- reach(U), in(U,V).  :- node(V), not reach(V).`
fn hamiltonian(n: usize, arcs: &[(usize, usize)]) -> GroundProgram {
    let mut g = GroundProgram::new();
    let inn: Vec<Atom> = arcs.iter().map(|_| g.new_atom()).collect();
    let reach: Vec<Atom> = (0..n).map(|_| g.new_atom()).collect();
    g.add_choice(inn.clone(), vec![]);
    for node in 0..n {
        for outgoing in [true, false] {
            let sel: Vec<Atom> = arcs
                .iter()
                .zip(&inn)
                .filter(|((u, v), _)| if outgoing { *u == node } else { *v == node })
                .map(|(_, &a)| a)
                .collect();
            g.add_constraint(sel.iter().map(|a| a.neg()).collect());
            for (i, a) in sel.iter().enumerate() {
                for b in &sel[i + 1..] {
                    g.add_constraint(vec![a.pos(), b.pos()]);
                }
            }
        }
    }
    g.add_fact(reach[0]);
    for (&(u, v), &a) in arcs.iter().zip(&inn) {
        if v != 0 {
            g.add_normal(reach[v], vec![reach[u].pos(), a.pos()]);
        }
    }
    for &r in &reach[1..] {
        g.add_constraint(vec![r.neg()]);
    }
    g
}

/// Minimum vertex cover of a random graph with `n` nodes and `m` edges:
/// `{ c(V) }.  :- edge(U,V), not c(U), not c(V).  #minimize { 1,V : c(V) }.`
fn vertex_cover(n: usize, m: usize, seed: u64) -> GroundProgram {
    let mut g = GroundProgram::new();
    let c: Vec<Atom> = (0..n).map(|_| g.new_atom()).collect();
    g.add_choice(c.clone(), vec![]);
    let mut rng = Lcg(seed);
    let mut edges: Vec<(usize, usize)> = Vec::new();
    while edges.len() < m {
        let (u, v) = (rng.below(n as u64) as usize, rng.below(n as u64) as usize);
        let e = (u.min(v), u.max(v));
        if u != v && !edges.contains(&e) {
            edges.push(e);
        }
    }
    for (u, v) in edges {
        g.add_constraint(vec![c[u].neg(), c[v].neg()]);
    }
    g.add_minimize(0, c.iter().map(|a| WeightedLit::new(a.pos(), 1)).collect());
    g
}

/// Translates and solves `program` once (`models` = 0 for all).
fn solve(program: &GroundProgram, config: &SolveConfig) -> SolveSummary {
    let mut solver = Solver::new(program, config).expect("the bench program is valid");
    solver.solve(&[], &mut |_| true)
}

fn config(models: u64, strategy: OptStrategy) -> SolveConfig {
    SolveConfig {
        models,
        opt_strategy: strategy,
        ..SolveConfig::default()
    }
}

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("solve");
    g.sample_size(10);

    let php = pigeonhole(8);
    let one = config(1, OptStrategy::default());
    assert_eq!(solve(&php, &one).result, Satisfiability::Unsat, "php 9→8");
    g.bench_function("php_9_8", |b| b.iter(|| black_box(solve(&php, &one))));

    // 150 variables, 639 clauses (ratio 4.26); the seed is fixed, the outcome is whatever
    // it is, but it must not change between runs.
    let sat = random_3sat(150, 639, 7);
    let expected = solve(&sat, &one).result;
    assert_ne!(expected, Satisfiability::Unknown, "3-SAT is decided");
    g.bench_function("sat3_v150_r426", |b| {
        b.iter(|| {
            let s = solve(&sat, &one);
            assert_eq!(s.result, expected, "3-SAT outcome is stable");
            black_box(s)
        })
    });

    let arcs = planted_digraph(40, 2, 11);
    let ham = hamiltonian(40, &arcs);
    assert_eq!(
        solve(&ham, &one).result,
        Satisfiability::Sat,
        "planted cycle"
    );
    g.bench_function("hamcycle_n40", |b| b.iter(|| black_box(solve(&ham, &one))));

    let arcs = planted_digraph(12, 3, 5);
    let count = hamiltonian(12, &arcs);
    let all = config(0, OptStrategy::default());
    let cycles = solve(&count, &all);
    assert!(cycles.exhausted && cycles.models >= 1, "cycles enumerated");
    g.bench_function("hamcount_n12", |b| {
        b.iter(|| {
            let s = solve(&count, &all);
            assert_eq!(s.models, cycles.models, "same number of cycles");
            black_box(s)
        })
    });

    let vc = vertex_cover(40, 100, 3);
    let bb = config(1, OptStrategy::Bb);
    let usc = config(1, OptStrategy::Usc);
    let optimum = solve(&vc, &bb);
    assert!(optimum.optimum_proven, "vertex cover optimum proven");
    assert_eq!(solve(&vc, &usc).costs, optimum.costs, "bb and usc agree");
    g.bench_function("vc_n40_bb", |b| b.iter(|| black_box(solve(&vc, &bb))));
    g.bench_function("vc_n40_usc", |b| b.iter(|| black_box(solve(&vc, &usc))));

    g.finish();
}

criterion_group!(solve_benches, benches);
criterion_main!(solve_benches);
