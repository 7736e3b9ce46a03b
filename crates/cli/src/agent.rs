//! `aspire agent run`: scenarios of the intentional agent, their traces printed.
//!
//! A scenario's steps come from the agent as they are played
//! (`aspire_agent::run_bytes_streaming`), and the trace keeps none of them: this module
//! keeps them while the run is short, and prints the trace when it ends, exactly as
//! `aspire_agent::trace::text` and `json_lines` print a whole trace. A run that goes
//! past [`LONG_RUN`] steps (a robot serving a queue of goals) is long: its text output
//! would be megabytes and its steps would fill memory, so the kept steps are dropped,
//! and it shows a progress line on standard error instead (only when standard error is
//! a terminal), then a summary (how it ended, its goals, with `--stats` the latency of
//! its first and last thousand reasoning steps and its peak memory). `--trace` prints a
//! long run's every step as it is played instead. JSON lines are always the whole
//! trace (their `start` record carries warnings only known at the end).
//!
//! `--stats` adds to each step its times (wait, ground, solve split into build, search
//! and optimise), ground atoms and rules, and the process's resident memory and its
//! peak (Linux's `/proc/self/status`; `n/a` elsewhere).

use crate::args;
use aspire_agent::{Trace, TraceStep, trace};
use std::io::{IsTerminal as _, Write as _};
use std::time::Duration;

/// The number of steps past which a run is long (see the module docs). No scenario
/// with the default `max_steps` (40) comes near it.
pub(crate) const LONG_RUN: u32 = 1000;

/// The process's resident set and its peak so far, in kB (`VmRSS`, `VmHWM`).
pub(crate) fn memory_kb() -> Option<(u64, u64)> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let field = |name: &str| {
        status
            .lines()
            .find_map(|l| l.strip_prefix(name))
            .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
    };
    Some((field("VmRSS:")?, field("VmHWM:")?))
}

/// The memory line of a step with `--stats`.
fn memory_line(memory: Option<(u64, u64)>) -> String {
    match memory {
        Some((rss, peak)) => format!(
            "        memory     rss {:.1} MB, peak {:.1} MB\n",
            rss as f64 / 1024.0,
            peak as f64 / 1024.0
        ),
        None => "        memory     n/a\n".to_string(),
    }
}

/// What a run's printer holds between its steps.
pub(crate) struct Watch {
    stats: bool,
    trace: bool,
    json: bool,
    tty: bool,
    /// The steps kept while the run is short, each with the memory after it.
    kept: Vec<(TraceStep, Option<(u64, u64)>)>,
    /// Whether the run went past [`LONG_RUN`] steps.
    long: bool,
    /// The last step played.
    last: u32,
    /// The agent's actions.
    actions: usize,
    /// The latency of every reasoning step, in order (a long run's `--stats` summary).
    latencies: Vec<Duration>,
}

impl Watch {
    pub(crate) fn new(a: &args::AgentArgs) -> Watch {
        Watch {
            stats: a.stats,
            trace: a.trace,
            json: a.json,
            tty: std::io::stderr().is_terminal(),
            kept: Vec::new(),
            long: false,
            last: 0,
            actions: 0,
            latencies: Vec::new(),
        }
    }

    /// Takes in one step as it is played.
    pub(crate) fn step(&mut self, s: &TraceStep, name: &str) {
        let memory = if self.stats { memory_kb() } else { None };
        self.last = s.step;
        if s.actor == aspire_agent::Actor::Agent {
            self.actions += 1;
        }
        if let Some(st) = &s.stats {
            self.latencies.push(st.latency());
        }
        if !self.long {
            self.kept.push((s.clone(), memory));
            if s.step > LONG_RUN && !self.json {
                self.long = true;
                let kept = std::mem::take(&mut self.kept);
                if self.trace {
                    let mut out = trace::text_header(name);
                    for (s, m) in &kept {
                        out.push_str(&self.step_text(s, *m));
                    }
                    crate::out_text(&out);
                }
            }
            return;
        }
        if self.trace {
            crate::out_text(&self.step_text(s, memory));
        } else if self.tty && s.step.is_multiple_of(10) {
            let latency = s
                .stats
                .as_ref()
                .map_or(0.0, |st| st.latency().as_secs_f64() * 1e3);
            let _ = write!(
                std::io::stderr().lock(),
                "\r{name}: step {}, {} agent actions, last step {latency:.1} ms   ",
                s.step,
                self.actions
            );
        }
    }

    fn step_text(&self, s: &TraceStep, memory: Option<(u64, u64)>) -> String {
        let mut t = trace::text_step(s, self.stats);
        if self.stats {
            t.push_str(&memory_line(memory));
        }
        t
    }

    /// The output of a run that ended with `trace` (its steps are the kept ones).
    pub(crate) fn finish(mut self, mut t: Trace) -> String {
        if self.long && self.tty && !self.trace {
            let _ = writeln!(std::io::stderr().lock());
        }
        if !self.long {
            let kept = std::mem::take(&mut self.kept);
            let memory: Vec<Option<(u64, u64)>> = kept.iter().map(|(_, m)| *m).collect();
            t.steps = kept.into_iter().map(|(s, _)| s).collect();
            if self.json {
                return trace::json_lines(&t, self.stats);
            }
            let mut out = trace::text_header(&t.name);
            for (s, m) in t.steps.iter().zip(memory) {
                out.push_str(&self.step_text(s, m));
            }
            out.push_str(&trace::text_summary(&t));
            out.push('\n');
            return out;
        }
        let mut out = String::new();
        if !self.trace {
            out.push_str(&trace::text_header(&t.name));
        }
        let how = match t.outcome {
            aspire_agent::Outcome::Finished => "finished",
            aspire_agent::Outcome::OutOfSteps => "stopped at max_steps",
            aspire_agent::Outcome::Stopped => "stopped by an error",
        };
        out.push_str(&format!(
            "result: {how} after {} steps; {} agent actions; last goal {}\n",
            self.last,
            self.actions,
            if t.goal_reached {
                "reached"
            } else {
                "not reached"
            }
        ));
        if t.goals.len() > 1 {
            out.push_str(&format!("goals: {}\n", trace::goals_text(&t.goals)));
        }
        if self.stats {
            out.push_str(&self.latency_summary());
        }
        out.push_str(&format!("final state: {}\n\n", t.final_state.join(" ")));
        out
    }

    /// The `--stats` summary of a long run: the median latency of its first and last
    /// thousand reasoning steps, the slowest, and the peak memory.
    fn latency_summary(&self) -> String {
        let ms = |d: Duration| d.as_secs_f64() * 1e3;
        let median = |v: &[Duration]| {
            let mut v = v.to_vec();
            v.sort();
            v.get(v.len() / 2).copied().unwrap_or_default()
        };
        let n = self.latencies.len();
        let w = n.min(1000);
        let slowest = self.latencies.iter().max().copied().unwrap_or_default();
        let peak = memory_kb().map_or("n/a".to_string(), |(_, p)| {
            format!("{:.1} MB", p as f64 / 1024.0)
        });
        format!(
            "stats: {n} reasoning steps; median latency {:.2} ms (first {w}), {:.2} ms (last {w}); slowest {:.2} ms; peak memory {peak}\n",
            ms(median(&self.latencies[..w])),
            ms(median(&self.latencies[n - w..])),
            ms(slowest)
        )
    }
}
