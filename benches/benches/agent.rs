//! The agent's control loop (issue 8): whole runs of the six scenarios and of a corridor
//! world, on the same allocator as the `aspire` binary.
//!
//! Run: `cargo bench -p aspire-benches --bench agent`. A run's time divided by its number
//! of reasoning steps is the mean step; the median and slowest step of each run are
//! printed by `cargo run --release -p aspire-agent --example latency` (docs/PERFORMANCE.md).
//! Group `agent_run` reasons with the default reasoner (one incremental session per
//! run, `aspire_agent::session`), `agent_run_one_shot` grounds the whole program at
//! every step.

use aspire_agent::corridor::Corridor;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn scenarios(c: &mut Criterion) {
    let mut g = c.benchmark_group("agent_run");
    g.sample_size(10);
    for i in 0..aspire_agent::BUILTIN_SCENARIOS.len() {
        let steps = aspire_agent::run_builtin(i)
            .expect("the scenario runs")
            .steps
            .len();
        g.bench_function(format!("scenario{}_{steps}steps", i + 1), |b| {
            b.iter(|| black_box(aspire_agent::run_builtin(i).expect("the scenario runs")))
        });
    }
    let cor = Corridor {
        rooms: 10,
        books: 4,
        max_len: 12,
    };
    let text = cor.scenario();
    g.bench_function("corridor_r10_b4_len12", |b| {
        b.iter(|| {
            black_box(
                aspire_agent::run_text_with_domain("corridor.toml", &text, cor.domain())
                    .expect("the corridor runs"),
            )
        })
    });
    g.finish();
}

fn one_shot(c: &mut Criterion) {
    let config = aspire_agent::session::Config::one_shot();
    let mut g = c.benchmark_group("agent_run_one_shot");
    g.sample_size(10);
    for i in 0..aspire_agent::BUILTIN_SCENARIOS.len() {
        g.bench_function(format!("scenario{}", i + 1), |b| {
            b.iter(|| {
                black_box(aspire_agent::run_builtin_with(i, &config).expect("the scenario runs"))
            })
        });
    }
    g.finish();
}

criterion_group!(benches, scenarios, one_shot);
criterion_main!(benches);
