//! The JSON summary (`Result` onwards) and the statistics tree of `--stats`.
//!
//! clingo's JSON statistics are a tree of objects whose leaves are numbers (`"Core":
//! {"Choices": 12, …}`); aspire writes its own counters in the same shape, under
//! clingo's keys where a counter means the same (`Core.Choices`, `LP.Atoms`,
//! `Problem.Variables`) and under keys of its own otherwise (`Ground`).

use super::json::JsonWriter;
use super::{Interrupt, Status, Summary};
use std::io::{self, Write};

/// A node of the statistics tree.
#[derive(Clone, Debug, PartialEq)]
pub enum StatValue {
    /// A count.
    Int(u64),
    /// A real number (seconds, averages).
    Real(f64),
    /// Named children, in order.
    Map(Vec<(String, StatValue)>),
}

/// `Models`, `Calls` and `Time` of the JSON document (after `Result`).
pub(super) fn json_summary<W: Write>(
    j: &mut JsonWriter<W>,
    s: &Summary,
    threads: u32,
) -> io::Result<()> {
    let status = s.status.unwrap_or(Status::Unknown);
    if let Some(i) = s.interrupt {
        let key = match i {
            Interrupt::Signal => "INTERRUPTED",
            Interrupt::TimeLimit => "TIME LIMIT",
        };
        j.uint(key, 1)?;
    }
    j.push(Some("Models"), false, false)?;
    j.uint("Number", s.models)?;
    j.string("More", if s.complete { "no" } else { "yes" })?;
    if s.models > 0 {
        if let Some((name, n, open)) = s.consequences {
            j.string(name, if s.complete { "yes" } else { "unknown" })?;
            j.push(Some("Consequences"), false, false)?;
            j.uint("True", n)?;
            j.uint("Open", open)?;
            j.pop()?;
        }
        if s.optimize {
            let proven = status == Status::OptimumFound;
            j.string("Optimum", if proven { "yes" } else { "unknown" })?;
            j.uint("Optimal", s.optimal)?;
            j.ints("Costs", s.costs.as_deref().unwrap_or(&[]))?;
        }
    }
    j.pop()?;
    j.uint("Calls", s.calls)?;
    j.push(Some("Time"), false, false)?;
    j.real("Total", s.times.total)?;
    j.real("Solve", s.times.solve)?;
    j.real("Model", s.times.model)?;
    j.real("Unsat", s.times.unsat)?;
    j.real("CPU", s.times.cpu)?;
    j.pop()?;
    if threads > 1 {
        j.uint("Threads", u64::from(threads))?;
        j.uint("Winner", s.winner as u64)?;
    }
    Ok(())
}

/// Writes `tree` under key `key`.
pub(super) fn json_tree<W: Write>(
    j: &mut JsonWriter<W>,
    key: &str,
    tree: &StatValue,
) -> io::Result<()> {
    match tree {
        StatValue::Int(v) => j.uint(key, *v),
        StatValue::Real(v) => j.real(key, *v),
        StatValue::Map(children) => {
            j.push(Some(key), false, false)?;
            for (k, v) in children {
                json_tree(j, k, v)?;
            }
            j.pop()
        }
    }
}
