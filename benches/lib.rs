//! Helpers shared by the criterion benchmarks in `benches/benches/`.

use std::time::Duration;

/// The mean latency of one reasoning step of the runs `run` makes (the agent's
/// `StepStats::latency`: waiting for the second thread, grounding, solving), as a
/// criterion `iter_custom` routine: `iters` steps' worth of whole runs, so that every
/// step of a run counts once per run.
pub fn step_latency(run: impl Fn() -> aspire_agent::Trace, iters: u64) -> Duration {
    let (mut total, mut steps) = (Duration::ZERO, 0u64);
    while steps < iters.max(1) {
        let t = run();
        for s in t.steps.iter().filter_map(|s| s.stats.as_ref()) {
            total += s.latency();
            steps += 1;
        }
    }
    total.mul_f64(iters as f64 / steps as f64)
}
