//! The agent in big worlds: one reasoning step (its latency as the agent reports it,
//! `StepStats::latency`) in logistics worlds of N cities and in robot corridors.
//!
//! Run: `cargo bench -p aspire-benches --bench agent_scale`; set `ASPIRE_BENCH_BIG=1`
//! for the largest worlds (logistics at 80 cities, corridors R=16/B=16/L=30 and
//! R=20/B=16/L=38), whose single runs take from seconds to minutes. Each world also
//! prints, once, the median and slowest step and the largest program of one run.
//!
//! **Logistics** (`../shared/agent-scale/`, or `$ASPIRE_SHARED/agent-scale`, read at bench time, skipped with a printed
//! reason when absent): the domain `logistics/logistics.al` with its 6-city map extended
//! by a chain of cities `d7 … dN`, as that directory's `gen.py` makes it: roads are
//! `blocked(city, city)`, so the fluents grow quadratically with N while the plans stay
//! the same; the scenario is `L5-blocked-road-diagnosis.toml` (a blocked road explained
//! by diagnosis, then a detour).
//!
//! **Corridors** (`aspire_agent::corridor`): the robot domain in R rooms with B books.

use aspire_agent::Config;
use aspire_agent::corridor::Corridor;
use aspire_benches::step_latency;
use criterion::{Criterion, criterion_group, criterion_main};
use std::path::{Path, PathBuf};
use std::time::Duration;

#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// Whether the largest worlds are asked for.
fn big() -> bool {
    std::env::var_os("ASPIRE_BENCH_BIG").is_some_and(|v| v != "0")
}

/// `$ASPIRE_SHARED/agent-scale` (default `../shared` beside the workspace), if it is
/// there.
fn agent_scale_dir() -> Option<PathBuf> {
    let shared = std::env::var_os("ASPIRE_SHARED")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared"));
    let dir = shared.join("agent-scale");
    dir.join("logistics/logistics.al").is_file().then_some(dir)
}

/// The files of the logistics world of `n` cities and its L5 scenario: (scenario
/// text, domain file name, domain text, sensors text).
fn logistics_world(dir: &Path, n: usize) -> std::io::Result<(String, String, String, String)> {
    let base = std::fs::read_to_string(dir.join("logistics/logistics.al"))?;
    let sensors = std::fs::read_to_string(dir.join("logistics/logistics.sensors.lp"))?;
    let scenario = std::fs::read_to_string(dir.join("logistics/L5-blocked-road-diagnosis.toml"))?;
    let mut cities: Vec<String> = (1..=6).map(|k| format!("c{k}")).collect();
    cities.extend((7..=n).map(|k| format!("d{k}")));
    let domain = base
        .replace(
            "sort city = {c1, c2, c3, c4, c5, c6}.",
            &format!("sort city = {{{}}}.", cities.join(", ")),
        )
        .replace(
            "road(X, Y) if road(Y, X).",
            &format!(
                "{}road(X, Y) if road(Y, X).",
                cities[5..]
                    .windows(2)
                    .map(|w| format!("road({}, {}).\n", w[0], w[1]))
                    .collect::<String>()
            ),
        );
    let name = format!("log{n}.al");
    let scenario = scenario.replace("domain = \"logistics.al\"", &format!("domain = \"{name}\""));
    Ok((scenario, name, domain, sensors))
}

/// Runs the logistics world of `n` cities once.
fn run_logistics(world: &(String, String, String, String)) -> aspire_agent::Trace {
    let (scenario, name, domain, sensors) = world;
    let sensors_name = name.replace(".al", ".sensors.lp");
    let read = |p: &Path| -> std::io::Result<Vec<u8>> {
        let file = p.file_name().and_then(|f| f.to_str()).unwrap_or("");
        if file == name {
            Ok(domain.clone().into_bytes())
        } else if file == sensors_name {
            Ok(sensors.clone().into_bytes())
        } else {
            Err(std::io::Error::new(
                std::io::ErrorKind::NotFound,
                "not in the bench's world",
            ))
        }
    };
    aspire_agent::run_text(
        "L5.toml",
        scenario,
        Path::new("."),
        &read,
        &Config::default(),
    )
    .expect("the logistics world runs")
}

/// Prints the median and slowest step and the largest program of one run.
fn report(name: &str, t: &aspire_agent::Trace) {
    let stats: Vec<_> = t.steps.iter().filter_map(|s| s.stats.as_ref()).collect();
    let mut lat: Vec<Duration> = stats.iter().map(|s| s.latency()).collect();
    lat.sort();
    let rules = stats.iter().map(|s| s.rules).max().unwrap_or(0);
    eprintln!(
        "{name}: {} steps, median {:.1} ms, slowest {:.1} ms, up to {rules} ground rules",
        lat.len(),
        lat.get(lat.len() / 2)
            .map_or(0.0, |d| d.as_secs_f64() * 1e3),
        lat.last().map_or(0.0, |d| d.as_secs_f64() * 1e3),
    );
}

fn logistics(c: &mut Criterion) {
    let Some(dir) = agent_scale_dir() else {
        eprintln!("agent_scale: ../shared/agent-scale is absent; the logistics worlds are skipped");
        return;
    };
    let mut g = c.benchmark_group("agent_scale_logistics_step");
    g.sample_size(10);
    let sizes: &[usize] = if big() {
        &[6, 20, 40, 80]
    } else {
        &[6, 20, 40]
    };
    for &n in sizes {
        let world = logistics_world(&dir, n).expect("the logistics files are readable");
        report(&format!("logistics N={n}"), &run_logistics(&world));
        g.bench_function(format!("cities{n}"), |b| {
            b.iter_custom(|iters| step_latency(|| run_logistics(&world), iters))
        });
    }
    g.finish();
}

fn corridors(c: &mut Criterion) {
    let mut g = c.benchmark_group("agent_scale_corridor_step");
    g.sample_size(10);
    let mut worlds = vec![(10, 4, 12)];
    if big() {
        worlds.extend([(16, 16, 30), (20, 16, 38)]);
    }
    for (rooms, books, max_len) in worlds {
        let cor = Corridor {
            rooms,
            books,
            max_len,
        };
        let text = cor.scenario();
        let run = || {
            aspire_agent::run_text_with_domain(
                "corridor.toml",
                &text,
                cor.domain(),
                &Config::default(),
            )
            .expect("the corridor runs")
        };
        report(&format!("corridor R={rooms} B={books} L={max_len}"), &run());
        g.bench_function(format!("r{rooms}_b{books}_len{max_len}"), |b| {
            b.iter_custom(|iters| step_latency(run, iters))
        });
    }
    g.finish();
}

criterion_group!(benches, logistics, corridors);
criterion_main!(benches);
