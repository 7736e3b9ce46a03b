//! Per-step reasoning latency of the agent: the six scenarios, and corridor worlds.
//!
//! `cargo run --release -p aspire-agent --example latency [--one-shot] [--spare=N]
//! [--no-ahead] [--steps] [R B max_len]...` prints, per run, the number of reasoning
//! steps and the median / slowest step (the step's reasoning call: waiting for work
//! begun in the background, grounding, solving; `StepStats::latency`), and whether the
//! goal was reached. The reasoner is the default one
//! (`Config::default()`: incremental, two spare activity names);
//! `--one-shot` grounds the whole program at every step instead (`--incremental`
//! overrides it); `--spare=N` gives an incremental
//! session N activity names beyond those it needs (`Config::spare_names`);
//! `--no-ahead` grounds each step's new time step in its own call
//! (`Config::ground_ahead` off); `--steps` prints every step's times and
//! program size.
use aspire_agent::corridor::Corridor;

// The same allocator as the `aspire` binary.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;
use std::time::Duration;

fn report(name: &str, t: &aspire_agent::Trace) {
    let mut steps: Vec<Duration> = t
        .steps
        .iter()
        .filter_map(|s| s.stats.as_ref())
        .map(|s| s.latency())
        .collect();
    let grounds: Vec<Duration> = t
        .steps
        .iter()
        .filter_map(|s| s.stats.as_ref())
        .map(|s| s.ground)
        .collect();
    if std::env::args().any(|a| a == "--steps") {
        for s in t.steps.iter().filter_map(|s| s.stats.as_ref()) {
            println!(
                "  ahead {:7.2} ms  wait {:7.2} ms  ground {:7.2} ms  solve {:7.2} ms  atoms {:6}  rules {:7}",
                s.ahead.as_secs_f64() * 1e3,
                s.wait.as_secs_f64() * 1e3,
                s.ground.as_secs_f64() * 1e3,
                s.solve.as_secs_f64() * 1e3,
                s.atoms,
                s.rules
            );
        }
    }
    steps.sort();
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    let median = steps.get(steps.len() / 2).copied().unwrap_or_default();
    let max = steps.last().copied().unwrap_or_default();
    let gsum: f64 = grounds.iter().map(|&d| ms(d)).sum();
    let wsum: f64 = t
        .steps
        .iter()
        .filter_map(|s| s.stats.as_ref())
        .map(|s| ms(s.wait))
        .sum();
    let ssum: f64 = steps.iter().map(|&d| ms(d)).sum::<f64>() - gsum - wsum;
    println!(
        "{name:<40} steps {:>3}  median {:>8.2} ms  max {:>8.2} ms  (ground {:.0} ms, solve {:.0} ms, wait {:.0} ms in all)  goal {}",
        steps.len(),
        ms(median),
        ms(max),
        gsum,
        ssum,
        wsum,
        if t.goal_reached {
            "reached"
        } else {
            "NOT reached"
        }
    );
}

fn main() {
    let mut config = aspire_agent::Config::default();
    let flag = |f: &str| std::env::args().any(|a| a == f);
    if flag("--one-shot") {
        config.incremental = false;
    }
    if flag("--incremental") {
        config.incremental = true;
    }
    if flag("--no-ahead") {
        config.ground_ahead = false;
    }
    if let Some(n) =
        std::env::args().find_map(|a| a.strip_prefix("--spare=").and_then(|n| n.parse().ok()))
    {
        config.spare_names = n;
    }
    let args: Vec<u32> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    if args.is_empty() {
        for i in 0..aspire_agent::BUILTIN_SCENARIOS.len() {
            match aspire_agent::run_builtin(i, &config) {
                Ok(t) => report(&format!("scenario {}", i + 1), &t),
                Err(e) => eprintln!("scenario {}: {e}", i + 1),
            }
        }
        return;
    }
    for c in args.chunks(3) {
        let [rooms, books, max_len] = [
            c[0],
            c.get(1).copied().unwrap_or(2),
            c.get(2).copied().unwrap_or(8),
        ];
        let cor = Corridor {
            rooms,
            books,
            max_len,
        };
        match aspire_agent::run_text_with_domain(
            "corridor.toml",
            &cor.scenario(),
            cor.domain(),
            &config,
        ) {
            Ok(t) => report(
                &format!("corridor R={rooms} B={books} max_len={max_len}"),
                &t,
            ),
            Err(e) => eprintln!("corridor: {e}"),
        }
    }
}
