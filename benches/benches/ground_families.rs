//! Grounding throughput on generated stratified programs.
//!
//! Each benchmark parses its program once, outside the timing, and measures a fresh
//! `Grounder` adding and grounding the `base` part. The programs are small versions of
//! the grounding families of `../shared/bench` (which `compare.py` runs against clingo):
//! linear and non-linear transitive closure, triangles, the jointrap join, Pythagorean
//! triples and a sieve with intervals. Run: `cargo bench -p aspire-benches --bench ground_families`.

use aspire_ground::{Config, Grounder, Part};
use aspire_program::SymbolTable;
use criterion::{Criterion, criterion_group, criterion_main};
use std::fmt::Write as _;
use std::hint::black_box;

/// A deterministic xorshift generator.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}

fn edges(out: &mut String, n: u64, m: u64, seed: u64) {
    let mut r = Rng(seed);
    for _ in 0..m {
        let _ = write!(out, "edge({},{}). ", 1 + r.below(n), 1 + r.below(n));
    }
    out.push('\n');
}

fn tc(n: u64) -> String {
    let mut s = String::new();
    edges(&mut s, n, n * 3 / 2, 7);
    s.push_str("reach(X,Y) :- edge(X,Y). reach(X,Y) :- reach(X,Z), edge(Z,Y).\n");
    s.push_str("nreach(N) :- N = #count { X,Y : reach(X,Y) }. #show nreach/1.\n");
    s
}

fn tc_nonlinear(n: u64) -> String {
    let mut s = String::new();
    edges(&mut s, n, n * 3 / 2, 11);
    s.push_str("path(X,Y) :- edge(X,Y). path(X,Y) :- path(X,Z), path(Z,Y).\n");
    s.push_str("npath(N) :- N = #count { X,Y : path(X,Y) }. #show npath/1.\n");
    s
}

fn triangles(n: u64, m: u64) -> String {
    let mut s = String::new();
    edges(&mut s, n, m, 13);
    s.push_str(
        "e(X,Y) :- edge(X,Y), X < Y. e(Y,X) :- edge(X,Y), Y < X.\n\
         tri(X,Y,Z) :- e(X,Y), e(Y,Z), e(X,Z).\n\
         ntri(N) :- N = #count { X,Y,Z : tri(X,Y,Z) }. #show ntri/1.\n",
    );
    s
}

fn jointrap(n: u64) -> String {
    let mut s = String::new();
    edges(&mut s, n, n * 2, 17);
    let mut r = Rng(19);
    for x in 1..=n {
        let _ = write!(s, "attr({x},{},{}). ", r.below(8), r.below(100));
    }
    s.push_str(
        "\npath2(X,Z) :- edge(X,Y), edge(Y,Z), X != Z, X < 200.\n\
         sim(X,Z) :- path2(X,Z), attr(X,C,W1), attr(Z,C,W2), |W1-W2| <= 3.\n\
         nsim(N) :- N = #count { X,Z : sim(X,Z) }. #show nsim/1.\n",
    );
    s
}

fn pythag(n: u64) -> String {
    format!(
        "max({n}). num(1..N) :- max(N). sq(X,X*X) :- num(X).\n\
         triple(A,B,C) :- sq(A,AA), sq(B,BB), A < B, sq(C,AA+BB).\n\
         ntriple(K) :- K = #count {{ A,B,C : triple(A,B,C) }}. #show ntriple/1.\n"
    )
}

fn sieve(n: u64) -> String {
    format!(
        "max({n}). num(1..N) :- max(N).\n\
         composite(D*K) :- num(D), D > 1, max(N), D*D <= N, K = D..N/D.\n\
         prime(X) :- num(X), X > 1, not composite(X).\n\
         nprime(K) :- K = #count {{ X : prime(X) }}. #show nprime/1.\n"
    )
}

fn bench_program(c: &mut Criterion, name: &str, text: &str) {
    let mut symbols = SymbolTable::new();
    let (_, parse) = aspire_syntax::parse_str(name, text, symbols.strings_mut());
    assert!(!parse.diagnostics.has_errors(), "{name} parses");
    c.bench_function(name, |b| {
        b.iter(|| {
            let mut syms = symbols.clone();
            let mut g = Grounder::new(Config::default());
            g.add(&parse.program, &mut syms);
            let mut diags = aspire_base::Diagnostics::new();
            let base = Part::base(&mut syms);
            let p = g.ground(&[base], &mut syms, &mut diags).expect("grounds");
            black_box(p.outputs.len())
        })
    });
}

/// A planning-style multi-shot session: a base part with a graph, then steps `t`
/// that each add one layer (as clingo's incremental mode does).
fn multishot(c: &mut Criterion, steps: i32) {
    let mut text = String::from("#program base.\n");
    edges(&mut text, 300, 600, 23);
    text.push_str(
        "at(1,0).\n#program step(t).\n{ go(X,Y,t) : edge(X,Y) } 1.\n\
         at(Y,t) :- at(X,t-1), go(X,Y,t).\nat(X,t) :- at(X,t-1), not moved(t).\n\
         moved(t) :- go(_,_,t).\n:- go(X,_,t), not at(X,t-1).\n",
    );
    let mut symbols = SymbolTable::new();
    let (_, parse) = aspire_syntax::parse_str("multishot", &text, symbols.strings_mut());
    assert!(
        !parse.diagnostics.has_errors(),
        "the multi-shot program parses"
    );
    c.bench_function(&format!("ground_multishot_{steps}_steps"), |b| {
        b.iter(|| {
            let mut syms = symbols.clone();
            let mut g = Grounder::new(Config::default());
            g.add(&parse.program, &mut syms);
            let mut diags = aspire_base::Diagnostics::new();
            let base = Part::base(&mut syms);
            let mut rules = g
                .ground(&[base], &mut syms, &mut diags)
                .expect("grounds")
                .rules
                .len();
            let step = syms.strings_mut().intern("step");
            for t in 1..=steps {
                let part = Part {
                    name: step,
                    args: vec![aspire_program::Symbol::int(t)],
                };
                rules += g
                    .ground(&[part], &mut syms, &mut diags)
                    .expect("grounds")
                    .rules
                    .len();
            }
            black_box(rules)
        })
    });
}

fn benches(c: &mut Criterion) {
    multishot(c, 10);
    multishot(c, 40);
    bench_program(c, "ground_tc_n400", &tc(400));
    bench_program(c, "ground_tc_nonlinear_n120", &tc_nonlinear(120));
    bench_program(c, "ground_triangles_n2000_m20000", &triangles(2000, 20000));
    bench_program(c, "ground_jointrap_n4000", &jointrap(4000));
    bench_program(c, "ground_pythag_n200", &pythag(200));
    bench_program(c, "ground_sieve_n50000", &sieve(50000));
}

criterion_group! {
    name = ground;
    config = Criterion::default().sample_size(10);
    targets = benches
}
criterion_main!(ground);
