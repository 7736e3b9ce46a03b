//! The agent's control loop: whole runs of the six scenarios and of a corridor
//! world, on the same allocator as the `aspire` binary.
//!
//! Run: `cargo bench -p aspire-benches --bench agent`. A run's time divided by its number
//! of reasoning steps is the mean step; the median and slowest step of each run are
//! printed by `cargo run --release -p aspire-agent --example latency` (docs/PERFORMANCE.md).
//! Group `agent_run` reasons with the default reasoner (one incremental session per
//! run, `aspire_agent::incremental`), `agent_run_one_shot` grounds the whole program at
//! every step. Group `agent_step` measures one reasoning step of the default reasoner:
//! its latency as the agent reports it (waiting for the second thread, grounding and
//! solving, `StepStats::latency`), over whole runs of the scenario (so that every step
//! of it counts once per run), scaled to the number of steps criterion asks for.

use aspire_agent::Config;
use aspire_agent::corridor::Corridor;
use aspire_benches::step_latency;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn scenarios(c: &mut Criterion) {
    let mut g = c.benchmark_group("agent_run");
    g.sample_size(10);
    for i in 0..aspire_agent::BUILTIN_SCENARIOS.len() {
        let steps = aspire_agent::run_builtin(i, &Config::default())
            .expect("the scenario runs")
            .steps
            .len();
        g.bench_function(format!("scenario{}_{steps}steps", i + 1), |b| {
            b.iter(|| {
                black_box(
                    aspire_agent::run_builtin(i, &Config::default()).expect("the scenario runs"),
                )
            })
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
                aspire_agent::run_text_with_domain(
                    "corridor.toml",
                    &text,
                    cor.domain(),
                    &Config::default(),
                )
                .expect("the corridor runs"),
            )
        })
    });
    g.finish();
}

fn one_shot(c: &mut Criterion) {
    let config = Config::one_shot();
    let mut g = c.benchmark_group("agent_run_one_shot");
    g.sample_size(10);
    for i in 0..aspire_agent::BUILTIN_SCENARIOS.len() {
        g.bench_function(format!("scenario{}", i + 1), |b| {
            b.iter(|| black_box(aspire_agent::run_builtin(i, &config).expect("the scenario runs")))
        });
    }
    g.finish();
}

fn steps(c: &mut Criterion) {
    let mut g = c.benchmark_group("agent_step");
    g.sample_size(20);
    for i in 0..aspire_agent::BUILTIN_SCENARIOS.len() {
        g.bench_function(format!("scenario{}", i + 1), |b| {
            b.iter_custom(|iters| {
                step_latency(
                    || aspire_agent::run_builtin(i, &Config::default()).expect("the scenario runs"),
                    iters,
                )
            })
        });
    }
    let cor = Corridor {
        rooms: 10,
        books: 4,
        max_len: 12,
    };
    let text = cor.scenario();
    g.sample_size(10);
    g.bench_function("corridor_r10_b4_len12", |b| {
        b.iter_custom(|iters| {
            step_latency(
                || {
                    aspire_agent::run_text_with_domain(
                        "corridor.toml",
                        &text,
                        cor.domain(),
                        &Config::default(),
                    )
                    .expect("the corridor runs")
                },
                iters,
            )
        })
    });
    g.finish();
}

criterion_group!(benches, scenarios, one_shot, steps);
criterion_main!(benches);
