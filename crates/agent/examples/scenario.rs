//! Runs one built-in scenario (0-5) and prints its trace with per-step statistics;
//! `--one-shot` grounds the whole program at every step.
fn main() {
    let i: usize = std::env::args()
        .skip(1)
        .find_map(|s| s.parse().ok())
        .unwrap_or(0);
    let config = aspire_agent::Config {
        incremental: !std::env::args().any(|a| a == "--one-shot"),
        ..Default::default()
    };
    match aspire_agent::run_builtin(i, &config) {
        Ok(t) => print!("{}", aspire_agent::trace::text(&t, true)),
        Err(e) => eprintln!("{e}"),
    }
}
