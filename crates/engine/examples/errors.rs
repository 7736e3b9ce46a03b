//! Errors with spans: a syntax error, an unsafe rule and an undefined atom, each
//! reported as clingo reports it (`<file>:line:col-col: error: …`) from the
//! [`Diagnostic`](aspire_engine::Diagnostic)s a control keeps, and the stage that
//! failed as an [`Error`].
//!
//! ```text
//! cargo run -p aspire-engine --example errors
//! ```

use aspire_engine::{Control, Error, Options, Severity};
use std::fmt::Write;

/// Adds `text` to a fresh control, grounds it, and prints the stage's result and each
/// diagnostic with its span.
fn report(out: &mut String, name: &str, text: &str) {
    let mut ctl = Control::new(Options::default());
    ctl.add_text(name, text);
    let result: Result<(), Error> = ctl.ground().map(|_| ());
    let _ = writeln!(
        out,
        "{name}: {}",
        match result {
            Ok(()) => "grounded".to_string(),
            Err(e) => e.to_string(),
        }
    );
    for d in ctl.diagnostics().iter() {
        let kind = match d.severity {
            Severity::Error => "error",
            _ => "warning",
        };
        let span = match d.span {
            Some(span) => ctl.sources().location(span),
            None => "<no place>".to_string(),
        };
        let _ = writeln!(out, "  {kind} at {span}: {}", d.message);
    }
}

/// Runs the example and returns what it prints.
fn run() -> String {
    let mut out = String::new();
    report(&mut out, "syntax.lp", "p(1).\nq(X :- p(X).\n");
    report(&mut out, "unsafe.lp", "p(1).\nq(X, Y) :- p(X).\n");
    report(&mut out, "undefined.lp", "p(1).\nq :- r.\n");
    out
}

fn main() {
    print!("{}", run());
}

#[cfg(test)]
mod tests {
    #[test]
    fn reports_each_error_where_it_is() {
        let out = super::run();
        let lines: Vec<&str> = out.lines().collect();
        assert_eq!(lines[0], "syntax.lp: parsing failed", "{out}");
        assert!(lines[1].starts_with("  error at syntax.lp:2:"), "{out}");
        let unsafe_at = lines.iter().position(|l| l.starts_with("unsafe.lp"));
        let i = unsafe_at.expect("the unsafe rule's report");
        assert_eq!(lines[i], "unsafe.lp: grounding stopped because of errors");
        assert!(
            lines[i + 1].starts_with("  error at unsafe.lp:2:1-"),
            "{out}"
        );
        assert!(lines[i + 1].contains("unsafe"), "{out}");
        let j = lines.iter().position(|l| l.starts_with("undefined.lp"));
        let j = j.expect("the undefined atom's report");
        assert_eq!(lines[j], "undefined.lp: grounded", "{out}");
        assert!(
            lines[j + 1].starts_with("  warning at undefined.lp:2:6-7: "),
            "{out}"
        );
        assert!(lines[j + 1].contains("atom does not occur"), "{out}");
    }
}
