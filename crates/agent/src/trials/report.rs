//! The trials' report: the summary table per scenario in the shape of the authors'
//! (Gomez, Sridharan and Riley 2018, table 1), and one CSV row per run.
//!
//! With two controllers A and B, every measure of a pair is the ratio A/B, and a
//! scenario's figure is the mean of its pairs' ratios (the authors' averaging: the
//! trials differ too much for ratios of means). A pair where both values are 0 (a goal
//! that holds at step 0: no plan, no action) counts as 1; a pair where only B's is 0
//! has no ratio and is left out of that measure's mean (the table says how many). The
//! total time is the reasoning time plus `seconds_per_unit` seconds per execution unit
//! (the authors' 5: a move of 3 units takes 15 s). Accuracy is the share of runs that
//! end with the goal reached; "interfered" counts the runs in which an exogenous event
//! happened, and the accuracy among those is given too, since a rule may find nothing
//! to do in a trial (no book to move) and such a trial tests planning alone.

use super::metrics::Metrics;
use super::{Results, ScenarioResult};
use std::fmt::Write as _;

/// A mean of ratios.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct Ratio {
    /// The mean of the pairs' ratios (`NaN` without pairs).
    pub mean: f64,
    /// Pairs whose denominator was 0 and numerator not: left out.
    pub skipped: usize,
}

/// The figures of one row of the table.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// The scenario (or "all").
    pub name: String,
    /// Its trials.
    pub trials: usize,
    /// Total time, plans, reasoning calls, reasoning time, execution units, execution
    /// steps: first controller / second (with two controllers).
    pub ratios: Option<[Ratio; 6]>,
    /// Per controller: the share of runs that reached the goal, in percent.
    pub accuracy: Vec<f64>,
    /// Per controller: the runs in which an exogenous event happened.
    pub interfered: Vec<usize>,
    /// Per controller: the accuracy among those runs (`NaN` if none).
    pub accuracy_interfered: Vec<f64>,
    /// Per controller: the runs that stopped on an error.
    pub stopped: Vec<usize>,
}

/// The names of the ratio columns, in the order of [`Row::ratios`].
pub const RATIO_NAMES: [&str; 6] = [
    "total",
    "plans",
    "calls",
    "reasoning",
    "exec.units",
    "exec.steps",
];

fn measures(m: &Metrics, seconds_per_unit: f64) -> [f64; 6] {
    [
        m.reasoning_ms / 1e3 + seconds_per_unit * f64::from(m.exec_units),
        f64::from(m.plans),
        f64::from(m.reasoning_calls),
        m.reasoning_ms,
        f64::from(m.exec_units),
        f64::from(m.exec_steps),
    ]
}

/// The row of a set of trials.
pub fn row<'a>(
    name: &str,
    trials: impl IntoIterator<Item = &'a super::TrialResult>,
    controllers: usize,
    seconds_per_unit: f64,
) -> Row {
    let trials: Vec<&super::TrialResult> = trials.into_iter().collect();
    let n = trials.len();
    let percent = |k: usize, of: usize| {
        if of == 0 {
            f64::NAN
        } else {
            100.0 * k as f64 / of as f64
        }
    };
    let mut accuracy = Vec::new();
    let mut interfered = Vec::new();
    let mut accuracy_interfered = Vec::new();
    let mut stopped = Vec::new();
    for c in 0..controllers {
        let runs: Vec<&Metrics> = trials.iter().map(|t| &t.runs[c]).collect();
        accuracy.push(percent(runs.iter().filter(|m| m.goal_reached).count(), n));
        let hit: Vec<&&Metrics> = runs.iter().filter(|m| !m.events.is_empty()).collect();
        interfered.push(hit.len());
        accuracy_interfered.push(percent(
            hit.iter().filter(|m| m.goal_reached).count(),
            hit.len(),
        ));
        stopped.push(
            runs.iter()
                .filter(|m| m.outcome.starts_with("stopped"))
                .count(),
        );
    }
    let ratios = (controllers == 2).then(|| {
        let mut sums = [0.0; 6];
        let mut counts = [0usize; 6];
        let mut out = [Ratio::default(); 6];
        for t in &trials {
            let a = measures(&t.runs[0], seconds_per_unit);
            let b = measures(&t.runs[1], seconds_per_unit);
            for i in 0..6 {
                if b[i] != 0.0 {
                    sums[i] += a[i] / b[i];
                    counts[i] += 1;
                } else if a[i] == 0.0 {
                    sums[i] += 1.0;
                    counts[i] += 1;
                } else {
                    out[i].skipped += 1;
                }
            }
        }
        for i in 0..6 {
            out[i].mean = if counts[i] == 0 {
                f64::NAN
            } else {
                sums[i] / counts[i] as f64
            };
        }
        out
    });
    Row {
        name: name.to_string(),
        trials: n,
        ratios,
        accuracy,
        interfered,
        accuracy_interfered,
        stopped,
    }
}

/// The rows of the results: one per scenario, then "all" (every pair) when there are
/// several scenarios.
pub fn rows(results: &Results) -> Vec<Row> {
    let k = results.controllers.len();
    let spu = results.seconds_per_unit;
    let mut out: Vec<Row> = results
        .scenarios
        .iter()
        .map(|s: &ScenarioResult| row(&s.name, &s.trials, k, spu))
        .collect();
    if results.scenarios.len() > 1 {
        out.push(row(
            "all",
            results.scenarios.iter().flat_map(|s| &s.trials),
            k,
            spu,
        ));
    }
    out
}

fn fixed(x: f64, digits: usize) -> String {
    if x.is_nan() {
        "-".into()
    } else {
        format!("{x:.digits$}")
    }
}

/// The summary table, aligned text.
pub fn table(results: &Results) -> String {
    let names: Vec<&str> = results.controllers.iter().map(|c| c.name()).collect();
    let mut header: Vec<String> = vec!["scenario".into(), "trials".into()];
    let ratios = names.len() == 2;
    if ratios {
        header.extend(RATIO_NAMES.iter().map(|s| s.to_string()));
    }
    for n in &names {
        header.push(format!("{n} acc"));
    }
    let interfered = names.join("/");
    header.push(format!("interfered {interfered}"));
    for n in &names {
        header.push(format!("{n} acc (interfered)"));
    }
    header.push("stopped".into());
    let mut lines: Vec<Vec<String>> = vec![header];
    for r in rows(results) {
        let mut cells = vec![r.name.clone(), r.trials.to_string()];
        if let Some(rs) = &r.ratios {
            cells.extend(rs.iter().map(|x| {
                let mut c = fixed(x.mean, 2);
                if x.skipped > 0 {
                    let _ = write!(c, " ({} left out)", x.skipped);
                }
                c
            }));
        }
        cells.extend(r.accuracy.iter().map(|a| format!("{}%", fixed(*a, 1))));
        cells.push(
            r.interfered
                .iter()
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join("/"),
        );
        cells.extend(r.accuracy_interfered.iter().map(|a| {
            if a.is_nan() {
                "-".into()
            } else {
                format!("{}%", fixed(*a, 1))
            }
        }));
        cells.push(
            r.stopped
                .iter()
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join("/"),
        );
        lines.push(cells);
    }
    let widths: Vec<usize> = (0..lines[0].len())
        .map(|i| {
            lines
                .iter()
                .map(|l| l[i].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    let what = if ratios {
        format!("; ratios {}/{} averaged over the pairs", names[0], names[1])
    } else {
        String::new()
    };
    let _ = writeln!(out, "== {}{what}", results.name);
    for l in &lines {
        let cells: Vec<String> = l
            .iter()
            .enumerate()
            .map(|(i, c)| {
                if i == 0 {
                    format!("{c:<w$}", w = widths[i])
                } else {
                    format!("{c:>w$}", w = widths[i])
                }
            })
            .collect();
        let _ = writeln!(out, "{}", cells.join("  ").trim_end());
    }
    out
}

/// A CSV field, quoted when it needs to be.
fn field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// One row per trial and controller.
pub fn csv(results: &Results) -> String {
    let mut out = String::from(
        "scenario,trial,controller,goal_reached,plans,reasoning_calls,reasoning_ms,exec_units,exec_steps,steps,outcome,events,initial\n",
    );
    for s in &results.scenarios {
        for t in &s.trials {
            for (c, m) in results.controllers.iter().zip(&t.runs) {
                let cells = [
                    field(&s.name),
                    t.index.to_string(),
                    c.name().to_string(),
                    m.goal_reached.to_string(),
                    m.plans.to_string(),
                    m.reasoning_calls.to_string(),
                    format!("{:.3}", m.reasoning_ms),
                    m.exec_units.to_string(),
                    m.exec_steps.to_string(),
                    m.steps.to_string(),
                    field(&m.outcome),
                    field(&m.events.join(" ")),
                    field(&t.initial.join(" ")),
                ];
                let _ = writeln!(out, "{}", cells.join(","));
            }
        }
    }
    out
}
