//! The parser's limits: terms nest at most `MAX_DEPTH` levels and a body or condition
//! has at most `MAX_LITERALS` literals. At the limit every shape of nesting parses and
//! prints back to the same tree; one level (or literal) more is a located error, and
//! the statements after it still parse. The trees are walked recursively by the printer
//! and the round-trip comparison (as by the grounder), so the tests run on a thread with
//! a stack as large as the `aspire` binary's.

use aspire_base::Strings;
use aspire_syntax::{MAX_DEPTH, MAX_LITERALS, parse_str, print::program_to_string, spans};

/// Runs `f` on a thread with a 1 GiB stack (address space only until it is touched).
fn on_big_stack(f: impl FnOnce() + Send + 'static) {
    std::thread::Builder::new()
        .stack_size(1 << 30)
        .spawn(f)
        .expect("a thread")
        .join()
        .expect("the test passes");
}

/// Parses `text`; with no error, checks that the print parses back to the same tree.
/// Returns the rendered diagnostics (empty when none) and the number of statements.
fn parse(text: &str) -> (String, usize) {
    let mut strings = Strings::new();
    let (sources, first) = parse_str("d.lp", text, &mut strings);
    let errors = first.diagnostics.iter().map(|d| d.render_plain(&sources));
    let errors: String = errors.collect();
    if errors.is_empty() {
        let printed = program_to_string(&first.program, &strings);
        let (_, second) = parse_str("p.lp", &printed, &mut strings);
        assert!(second.diagnostics.is_empty());
        assert!(spans::same_modulo_spans(&first.program, &second.program));
    }
    (errors, first.program.statements.len())
}

/// `depth` levels of every shape the parser nests: the atom's brackets count as one.
fn shapes(depth: usize) -> Vec<(&'static str, String)> {
    let n = depth - 1;
    vec![
        (
            "function",
            format!("p({}a{}).", "f(".repeat(n), ")".repeat(n)),
        ),
        (
            "parentheses",
            format!("p({}a{}).", "(".repeat(n), ")".repeat(n)),
        ),
        (
            "tuples",
            format!("p({}a{}).", "(a,".repeat(n), ")".repeat(n)),
        ),
        ("minus", format!("p({}a).", "-".repeat(n))),
        ("bit not", format!("p({}1).", "~".repeat(n))),
        ("sum", format!("p(1{}).", "+1".repeat(n))),
        ("power", format!("p(2{}).", "**1".repeat(n))),
        (
            // Each `|f(` is two levels.
            "absolute value",
            format!(
                "p({}{}1{}{}).",
                "f(".repeat(n % 2),
                "|f(".repeat(n / 2),
                ")|".repeat(n / 2),
                ")".repeat(n % 2)
            ),
        ),
        (
            "comparison",
            format!(
                "q :- X = {}a{}, p(X).",
                "g(".repeat(n + 1),
                ")".repeat(n + 1)
            ),
        ),
    ]
}

#[test]
fn terms_nest_up_to_the_limit() {
    on_big_stack(|| {
        for (shape, text) in shapes(MAX_DEPTH as usize) {
            let (errors, statements) = parse(&text);
            assert_eq!((errors.as_str(), statements), ("", 1), "{shape}");
        }
    });
}

#[test]
fn one_level_more_is_a_located_error() {
    on_big_stack(|| {
        for (shape, text) in shapes(MAX_DEPTH as usize + 1) {
            let (errors, statements) = parse(&format!("{text}\nok.\n"));
            assert!(
                errors.starts_with("d.lp:1:")
                    && errors.contains(": error: term nested more than 100000 levels deep\n"),
                "{shape}: {errors}"
            );
            assert_eq!(errors.matches("error").count(), 1, "{shape}: {errors}");
            // Recovery goes on after the statement.
            assert_eq!(statements, 1, "{shape}");
        }
    });
}

#[test]
fn the_error_is_at_the_token_that_goes_too_deep() {
    on_big_stack(|| {
        let n = MAX_DEPTH as usize;
        let (errors, _) = parse(&format!("p({}a{}).", "f(".repeat(n), ")".repeat(n)));
        // `p(` and 99,999 `f(` are 100,000 levels; the last `f(`'s `(` is one more.
        let col = 2 + 2 * (n - 1) + 2;
        assert!(
            errors.starts_with(&format!("d.lp:1:{col}-{}: error:", col + 1)),
            "{errors}"
        );
    });
}

#[test]
fn bodies_and_conditions_have_at_most_the_limit_of_literals() {
    let body = |n: usize| (0..n).map(|i| format!("p({i})")).collect::<Vec<_>>();
    on_big_stack(move || {
        let at = body(MAX_LITERALS).join(", ");
        let over = body(MAX_LITERALS + 1).join(", ");
        for (text, ok) in [
            (format!("q :- {at}."), true),
            (format!("q :- {over}."), false),
            (format!("q :- r : {at}."), true),
            (format!("q :- r : {over}."), false),
            (format!("{{ q : {over} }}."), false),
            (format!("q :- #count{{ 1 : {over} }} > 0."), false),
            (format!("#show x : {over}."), false),
        ] {
            let (errors, _) = parse(&format!("{text}\nok.\n"));
            if ok {
                assert_eq!(errors, "", "{}", &text[..20]);
            } else {
                assert!(
                    errors.contains(": error: more than 100000 literals in one body or condition"),
                    "{}: {errors}",
                    &text[..20]
                );
            }
        }
    });
}
