//! Solves a file and prints every model, as `aspire FILE 0` would.
//!
//! ```text
//! cargo run -p aspire-engine --example solve_file -- [FILE.lp]
//! ```
//!
//! Without an argument it solves `colouring.lp`, next to this file. Each model is
//! printed as its shown symbols, sorted, one model a line; the last line says whether
//! the search space was exhausted.

use aspire_engine::{Control, Options, Satisfiability, Select};
use std::fmt::Write;

/// Loads `path`, grounds and solves it, and returns what the example prints (or the
/// rendered diagnostics when the file does not load or ground).
fn run(path: &str) -> Result<String, String> {
    let mut ctl = Control::new(Options {
        models: 0,
        ..Options::default()
    });
    ctl.load(path);
    let render = |ctl: &Control| -> String {
        ctl.diagnostics()
            .iter()
            .map(|d| d.render_plain(ctl.sources()))
            .collect()
    };
    if ctl.ground().is_err() {
        return Err(render(&ctl));
    }
    let mut out = String::new();
    let summary = ctl
        .solve(&[], &mut |ctl, model| {
            let view = ctl.view(model);
            let mut shown: Vec<String> = view
                .symbols(Select::SHOWN)
                .iter()
                .map(|&s| ctl.symbols().to_string(s))
                .collect();
            shown.sort();
            let _ = writeln!(out, "Answer {}: {}", view.number(), shown.join(" "));
            true
        })
        .map_err(|e| e.to_string())?;
    let verdict = match summary.result {
        Satisfiability::Sat => "SATISFIABLE",
        Satisfiability::Unsat => "UNSATISFIABLE",
        Satisfiability::Unknown => "UNKNOWN",
    };
    let _ = writeln!(
        out,
        "{verdict} models={} exhausted={}",
        summary.models, summary.exhausted
    );
    Ok(out)
}

fn main() {
    let default = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/colouring.lp");
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| default.to_string());
    match run(&path) {
        Ok(out) => print!("{out}"),
        Err(diagnostics) => {
            eprint!("{diagnostics}");
            std::process::exit(1);
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn prints_the_two_colourings_of_the_cycle() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/colouring.lp");
        let out = super::run(path).expect("the file solves");
        let mut lines: Vec<&str> = out.lines().collect();
        let last = lines.pop();
        // Models come in the solver's order; the numbering is 1, 2, … in that order.
        let mut models: Vec<&str> = lines
            .iter()
            .map(|l| l.split_once(": ").expect("an answer line").1)
            .collect();
        models.sort();
        assert_eq!(
            models,
            [
                "assign(1,red) assign(2,green) assign(3,blue) assign(4,green)",
                "assign(1,red) assign(2,green) assign(3,red) assign(4,blue)",
                "assign(1,red) assign(2,green) assign(3,red) assign(4,green)",
            ]
        );
        assert!(lines[0].starts_with("Answer 1: "), "{out}");
        assert_eq!(last, Some("SATISFIABLE models=3 exhausted=true"));
    }

    #[test]
    fn a_missing_file_is_a_diagnostic() {
        let err = super::run("/no/such/file.lp").expect_err("no such file");
        assert!(err.contains("/no/such/file.lp"), "{err}");
    }
}
