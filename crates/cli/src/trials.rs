//! `aspire agent trials SPEC.toml`: batch trials of the agent's controllers.
//!
//! Runs the specification with `aspire_agent::trials` on every core (or `--jobs N`),
//! prints the summary table on standard output, and writes the per-run rows
//! (`--csv FILE`) and the chart (`--svg FILE`). While it runs, a progress bar is drawn
//! on standard error, only when that is a terminal (a log or a pipe gets no control
//! characters); the last line on standard error says how many runs took how long, a
//! figure that is not part of the deterministic output.

use crate::args::TrialsArgs;
use crate::{EXIT_ERROR, err_text, out_text};
use aspire_agent::trials;
use std::io::{IsTerminal as _, Write as _};
use std::process::ExitCode;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// The progress bar: redrawn when a run ends, at most every 100 ms and at the end.
struct Progress {
    started: Instant,
    last: Mutex<Option<Instant>>,
}

impl Progress {
    fn draw(&self, done: usize, total: usize) {
        let mut last = self.last.lock().unwrap_or_else(|p| p.into_inner());
        let now = Instant::now();
        if done < total && last.is_some_and(|t| now - t < Duration::from_millis(100)) {
            return;
        }
        *last = Some(now);
        let width = 40;
        let filled = (done * width).checked_div(total).unwrap_or(width);
        let secs = self.started.elapsed().as_secs();
        let line = format!(
            "\r[{}{}] {done}/{total} runs, {}:{:02}",
            "#".repeat(filled),
            ".".repeat(width - filled),
            secs / 60,
            secs % 60
        );
        let mut err = std::io::stderr().lock();
        let _ = err.write_all(line.as_bytes());
        if done == total {
            let _ = err.write_all(b"\n");
        }
        let _ = err.flush();
    }
}

/// Runs `aspire agent trials`.
pub(crate) fn run(args: &TrialsArgs) -> ExitCode {
    let path = std::path::Path::new(&args.spec[0]);
    let bytes = match std::fs::read(path) {
        Ok(b) => b,
        Err(e) => {
            eout!(
                "*** ERROR: (aspire): {}: the trial specification could not be read: {e}",
                path.display()
            );
            return ExitCode::from(EXIT_ERROR);
        }
    };
    let dir = path.parent().unwrap_or(std::path::Path::new("."));
    let read = |p: &std::path::Path| std::fs::read(p);
    let options = trials::Options {
        threads: args.jobs,
        ..trials::Options::default()
    };
    let started = Instant::now();
    let progress = Progress {
        started,
        last: Mutex::new(None),
    };
    let tty = std::io::stderr().is_terminal();
    let report = |done: usize, total: usize| {
        if tty {
            progress.draw(done, total);
        }
    };
    let results = match trials::run_bytes(
        &path.display().to_string(),
        bytes,
        dir,
        &read,
        &options,
        &report,
    ) {
        Ok(r) => r,
        Err(e) => {
            let e = e.to_string();
            err_text(&e);
            if !e.ends_with('\n') {
                err_text("\n");
            }
            eout!("*** ERROR: (aspire): the trials could not be run");
            return ExitCode::from(EXIT_ERROR);
        }
    };
    let runs: usize = results
        .scenarios
        .iter()
        .map(|s| s.trials.len() * results.controllers.len())
        .sum();
    let threads = match args.jobs {
        0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
        n => n,
    };
    eout!(
        "{runs} runs on {threads} thread{} in {:.1} s",
        if threads == 1 { "" } else { "s" },
        started.elapsed().as_secs_f64()
    );
    for (file, text) in [
        (&args.csv, trials::report::csv(&results)),
        (&args.svg, trials::svg::svg(&results)),
    ] {
        if let Some(f) = file
            && let Err(e) = std::fs::write(f, text)
        {
            eout!("*** ERROR: (aspire): {f}: could not be written: {e}");
            return ExitCode::from(EXIT_ERROR);
        }
    }
    if out_text(&trials::report::table(&results)) {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(crate::run::EXIT_PIPE)
    }
}
