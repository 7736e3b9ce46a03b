//! Parser throughput on a large generated fact file (the goal: at least 50 MB/s).
//!
//! The input is generated in memory at start-up from a fixed-seed generator, so every
//! run parses the same ~64 MB: mostly `edge(123,456).` facts, `p("str",f(a,b),-3).`
//! facts with strings, nested functions and negative numbers, and a few rules.
//! Run: `cargo bench -p aspire-benches --bench parse`. Two measurements: `parse_64mb`
//! (the tree is dropped outside the timing) and `parse_and_drop_64mb` (freeing included).

use aspire_base::{SourceMap, Strings};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::fmt::Write as _;
use std::hint::black_box;

/// At least this many bytes of program text.
const SIZE: usize = 64 << 20;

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

/// The generated program text.
fn generate() -> String {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut out = String::with_capacity(SIZE + 1024);
    let mut line = 0u64;
    while out.len() < SIZE {
        line += 1;
        match rng.below(100) {
            0..=69 => {
                let _ = writeln!(out, "edge({},{}).", rng.below(100_000), rng.below(100_000));
            }
            70..=97 => {
                let _ = writeln!(
                    out,
                    "p(\"str{}\",f(a{},b),-{}).",
                    rng.below(1000),
                    rng.below(50),
                    rng.below(10_000)
                );
            }
            _ => {
                let _ = writeln!(
                    out,
                    "path{0}(X,Z) :- edge(X,Y), path{0}(Y,Z), not blocked(Y), X != Z, #count{{ W : w(W,Y) }} < {1}.",
                    line % 7,
                    rng.below(10)
                );
            }
        }
    }
    out
}

fn bench_parse(c: &mut Criterion) {
    let text = generate();
    let mut sources = SourceMap::new();
    let file = sources.add("big.lp", text);
    let len = sources.file(file).text.len();
    // Sanity check outside the measurement: the generated program is error-free.
    {
        let mut strings = Strings::new();
        let parse = aspire_syntax::parse(&sources, file, &mut strings);
        assert!(
            parse.diagnostics.is_empty(),
            "{}",
            parse.diagnostics.render(&sources)
        );
        eprintln!(
            "parse bench: {} bytes, {} statements",
            len,
            parse.program.statements.len()
        );
    }
    let mut group = c.benchmark_group("parse");
    group.throughput(Throughput::Bytes(len as u64));
    group.sample_size(10);
    group.measurement_time(std::time::Duration::from_secs(20));
    // Parsing alone: the tree is dropped outside the timed region (the grounder keeps
    // it; a process exit never frees it).
    group.bench_function("parse_64mb", |b| {
        b.iter_with_large_drop(|| {
            let mut strings = Strings::new();
            aspire_syntax::parse(&sources, file, &mut strings)
        })
    });
    // Parsing plus freeing the tree, the worst case a caller can see.
    group.bench_function("parse_and_drop_64mb", |b| {
        b.iter(|| {
            let mut strings = Strings::new();
            let parse = aspire_syntax::parse(&sources, file, &mut strings);
            black_box(parse.program.statements.len())
        })
    });
    group.finish();
}

criterion_group!(benches, bench_parse);
criterion_main!(benches);
