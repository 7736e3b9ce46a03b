//! The text and competition formats of clasp's `TextOutput`: models, the summary block
//! and the statistics lines.

use super::{Interrupt, Shown, Status, Summary};
use std::fmt::Write as _;
use std::io::{self, Write};

/// A model: `Answer: n (Time: t)`, its atoms (if `values`) and its consequence count
/// and costs (if `meta`).
#[allow(clippy::too_many_arguments)]
pub(super) fn model(
    out: &mut impl Write,
    m: &Shown,
    values: bool,
    meta: bool,
    comp: bool,
    c: &str,
    ifs: char,
    verbose: u32,
) -> io::Result<()> {
    if !values && !meta {
        return Ok(());
    }
    let mut s = String::new();
    if verbose >= 1 {
        let _ = writeln!(s, "{c}Answer: {} (Time: {:.3}s)", m.number, m.time);
    }
    if values {
        if comp {
            s.push_str("ANSWER\n");
        }
        for (i, sym) in m.symbols.iter().enumerate() {
            if i > 0 {
                s.push(ifs);
            }
            s.push_str(sym);
            if comp {
                s.push('.');
            }
        }
        s.push('\n');
    }
    if meta {
        if let Some((k, n)) = m.consequences {
            let _ = writeln!(s, "{c}Consequences: [{k};{n}]");
        }
        if !m.costs.is_empty() {
            s.push_str(if comp { "COST " } else { "Optimization: " });
            for (i, v) in m.costs.iter().enumerate() {
                if i > 0 {
                    s.push(ifs);
                }
                let _ = write!(s, "{v}");
            }
            s.push('\n');
        }
    }
    out.write_all(s.as_bytes())
}

/// The result line and the summary block (clasp's `TextOutput::printSummary`).
pub(super) fn summary(
    out: &mut impl Write,
    s: &Summary,
    comp: bool,
    c: &str,
    verbose: u32,
    threads: u32,
) -> io::Result<()> {
    let status = s.status.unwrap_or(Status::Unknown);
    let result = match (comp, status) {
        (true, Status::Satisfiable) => "",
        (true, Status::Unsatisfiable) => "INCONSISTENT",
        (true, Status::OptimumFound) => "OPTIMUM",
        _ => status.as_str(),
    };
    let mut t = String::new();
    if !result.is_empty() {
        let _ = writeln!(t, "{result}");
    }
    if verbose > 0 || s.stats.is_some() {
        // The key column is 13 wide, 15 with the competition format's `% `.
        let w = 13 + c.len();
        let _ = writeln!(t, "{c}");
        if let Some(i) = s.interrupt {
            let key = match i {
                Interrupt::Signal => "INTERRUPTED",
                Interrupt::TimeLimit => "TIME LIMIT",
            };
            let _ = writeln!(t, "{c}{key:<w$}: 1");
        }
        let more = if s.complete { "" } else { "+" };
        let _ = writeln!(t, "{c}{:<w$}: {}{more}", "Models", s.models);
        let sat = s.models > 0;
        if sat {
            if let Some((name, _, _)) = s.consequences {
                let yes = if s.complete { "yes" } else { "unknown" };
                let _ = writeln!(t, "{c}  {name:<w2$}: {yes}", w2 = w - 2);
            }
            if s.costs.is_some() {
                let yes = if status == Status::OptimumFound {
                    "yes"
                } else {
                    "unknown"
                };
                let _ = writeln!(t, "{c}{:<w$}: {yes}", "  Optimum");
            }
            if s.optimize {
                if s.optimal > 1 {
                    let _ = writeln!(t, "{c}{:<w$}: {}", "  Optimal", s.optimal);
                }
                let costs = s.costs.as_deref().unwrap_or(&[]);
                let joined: Vec<String> = costs.iter().map(i64::to_string).collect();
                let _ = writeln!(t, "{c}{:<w$}: {}", "Optimization", joined.join(" "));
            }
            if let Some((_, n, _)) = s.consequences {
                let _ = writeln!(t, "{c}{:<w$}: {n}{more}", "Consequences");
            }
        }
        let _ = writeln!(t, "{c}{:<w$}: {}", "Calls", s.calls);
        let tm = &s.times;
        let _ = writeln!(
            t,
            "{c}{:<w$}: {:.3}s (Solving: {:.2}s 1st Model: {:.2}s Unsat: {:.2}s)",
            "Time", tm.total, tm.solve, tm.model, tm.unsat
        );
        let _ = writeln!(t, "{c}{:<w$}: {:.3}s", "CPU Time", tm.cpu);
        if threads > 1 {
            let _ = writeln!(
                t,
                "{c}{:<w$}: {threads:<8} (Winner: {})",
                "Threads", s.winner
            );
        }
    }
    out.write_all(t.as_bytes())
}

/// The statistics lines of `--stats`, after an empty line.
pub(super) fn stats(out: &mut impl Write, lines: &[(String, String)], c: &str) -> io::Result<()> {
    let mut t = String::new();
    let w = 13 + c.len();
    let _ = writeln!(t, "{c}");
    for (k, v) in lines {
        if k.is_empty() {
            let _ = writeln!(t, "{c}");
        } else {
            let _ = writeln!(t, "{c}{k:<w$}: {v}");
        }
    }
    out.write_all(t.as_bytes())
}
