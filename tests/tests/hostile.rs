//! Hostile input: each crash, hang and loss an adversarial user found, as a test of the
//! `aspire` binary that asserts the clean error, the prompt stop and the complete
//! output. Sizes are small (but beyond where the old code broke), and every run has a
//! time limit inside the harness (`tests/hostile/harness.rs`), never a timed assertion.
//!
//! Covered here: deep nesting (terms 10,000 levels deep as clingo reads them, the
//! parser's limit of 100,000 levels as a located error, operator chains, AL terms, a
//! rule body of 20,000 literals and the limit of 100,000, symbols nested 10,000 deep at
//! grounding time), a 30-byte aspif naming atom 2147483647, running out of memory under
//! `ulimit -v` (clingo's `std::bad_alloc` and exit 33), text that is not UTF-8 in every
//! kind of input (`.lp`, standard input, `#include`, `.al`, a scenario, its AL domain),
//! and the error snippet of a very long line.
//!
//! The behaviours fixed on other branches (signals, JSON streaming, closed pipes, the
//! grounding time limit, the agent's world without a next state) are tested in
//! `hostile_pending.rs`.

#[path = "../hostile/harness.rs"]
mod harness;

use harness::{PROMPT, binary, data, run, run_sh, scratch, write};

fn nested(open: &str, inner: &str, close: &str, n: usize) -> String {
    format!("{}{inner}{}", open.repeat(n), close.repeat(n))
}

/// clingo reads and prints a term 10,000 levels deep; so does aspire.
#[test]
fn a_term_ten_thousand_levels_deep() {
    let Some(bin) = binary() else { return };
    let dir = scratch("deep-term");
    let term = nested("f(", "a", ")", 10_000);
    for (name, text, shown) in [
        ("f.lp", format!("p({term})."), format!("p({term})")),
        (
            "paren.lp",
            format!("p({}).", nested("(", "a", ")", 10_000)),
            "p(a)".to_string(),
        ),
        (
            "tuple.lp",
            format!("p({}).", nested("(a,", "a", ")", 10_000)),
            format!("p({})", nested("(a,", "a", ")", 10_000)),
        ),
    ] {
        let f = write(&dir, name, text);
        let r = run(&bin, &[f.to_str().unwrap()], None, PROMPT);
        r.assert_no_crash();
        assert_eq!(r.code, Some(30), "{name}: {}", r.stderr_head());
        assert!(
            r.stdout.lines().any(|l| l == shown),
            "{name}: the model is not printed whole"
        );
    }
}

/// Chains of 18,000 operators (clingo crashes on these) evaluate.
#[test]
fn operator_chains() {
    let Some(bin) = binary() else { return };
    let dir = scratch("chains");
    for (name, text, shown) in [
        (
            "sum.lp",
            format!("p(1{}).", "+1".repeat(17_999)),
            "p(18000)",
        ),
        ("power.lp", format!("p(1{}).", "**1".repeat(17_999)), "p(1)"),
        ("minus.lp", format!("p({}1).", "-".repeat(18_000)), "p(1)"),
        (
            "body.lp",
            format!("q(1). p(Y) :- q(X), Y = X{}.", "+1".repeat(17_999)),
            "q(1) p(18000)",
        ),
    ] {
        let f = write(&dir, name, text);
        let r = run(&bin, &[f.to_str().unwrap()], None, PROMPT);
        r.assert_no_crash();
        assert_eq!(r.code, Some(30), "{name}: {}", r.stderr_head());
        assert!(r.stdout.lines().any(|l| l == shown), "{name}: {}", r.stdout);
    }
}

/// One level over the parser's limit is an error at its place, exit 65, in every mode.
#[test]
fn nesting_over_the_limit_is_a_located_error() {
    let Some(bin) = binary() else { return };
    let dir = scratch("too-deep");
    let n = aspire_syntax::MAX_DEPTH as usize;
    let f = write(
        &dir,
        "deep.lp",
        format!("p({}).\n", nested("f(", "a", ")", n)),
    );
    let path = f.to_str().unwrap();
    for mode in ["--mode=clingo", "--mode=gringo", "--text", "--mode=parse"] {
        let r = run(&bin, &[mode, path], None, PROMPT);
        r.assert_input_error(&format!(
            "deep.lp:1:{}-{}: error: term nested more than 100000 levels deep",
            2 * n + 2,
            2 * n + 3
        ));
        // The snippet of the 300 KB line is a window around the place.
        assert!(r.stderr.len() < 2000, "{mode}: {} bytes", r.stderr.len());
    }
}

/// A body of 20,000 literals grounds; one of more than 100,000 is a located error.
#[test]
fn long_bodies() {
    let Some(bin) = binary() else { return };
    let dir = scratch("bodies");
    let body = |n: usize| {
        (0..n)
            .map(|i| format!("p({i})"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let f = write(
        &dir,
        "body.lp",
        format!("p(0..19999).\nq :- {}.\n#show q/0.\n", body(20_000)),
    );
    let r = run(&bin, &[f.to_str().unwrap()], None, PROMPT);
    r.assert_no_crash();
    assert_eq!(r.code, Some(30), "{}", r.stderr_head());
    assert!(r.stdout.lines().any(|l| l == "q"), "{}", r.stdout);
    let f = write(
        &dir,
        "over.lp",
        format!("p(0..9).\nq :- {}.\n", body(100_001)),
    );
    let r = run(&bin, &[f.to_str().unwrap()], None, PROMPT);
    r.assert_input_error("over.lp:2:");
    r.assert_input_error("error: more than 100000 literals in one body or condition");
}

/// AL terms nest as deep as clingo's: 20,000 levels are checked against their sorts
/// (a located sort error here), 100,001 are the parser's located error.
#[test]
fn al_nesting() {
    let Some(bin) = binary() else { return };
    let dir = scratch("al");
    let law = |n: usize| {
        format!(
            "sort s = {{a}}.\ninertial p(s).\naction go(s).\ngo(X) causes p({}).\n",
            nested("f(", "X", ")", n)
        )
    };
    let f = write(&dir, "deep.al", law(20_000));
    let r = run(&bin, &["al", f.to_str().unwrap()], None, PROMPT);
    r.assert_input_error("deep.al:4:16-");
    let f = write(&dir, "deeper.al", law(100_000));
    let r = run(&bin, &["al", f.to_str().unwrap()], None, PROMPT);
    r.assert_input_error("error: term nested more than 100000 levels deep");
}

/// A recursive rule builds a symbol 10,000 levels deep: compared, printed as text, as
/// aspif and as a model.
#[test]
fn symbols_built_deep_at_grounding_time() {
    let Some(bin) = binary() else { return };
    let dir = scratch("ground-deep");
    let f = write(
        &dir,
        "grow.lp",
        "n(0..10000).\nt(0,a). t(N+1,f(X)) :- t(N,X), n(N+1).\nu(0,b). u(N+1,f(X)) :- u(N,X), n(N+1).\n\
         last(X) :- t(10000,X).\nless :- t(10000,X), u(10000,Y), X < Y.\n#show last/1. #show less/0.\n",
    );
    let path = f.to_str().unwrap();
    let deep = format!("last({})", nested("f(", "a", ")", 10_000));
    let r = run(&bin, &[path], None, PROMPT);
    r.assert_no_crash();
    assert_eq!(r.code, Some(30), "{}", r.stderr_head());
    let model = r.stdout.lines().nth(4).unwrap_or_default().to_string();
    assert!(
        model.contains(&deep) && model.contains("less"),
        "{model:.200}"
    );
    for mode in ["--text", "--mode=gringo"] {
        let r = run(&bin, &[mode, path], None, PROMPT);
        r.assert_no_crash();
        assert_eq!(r.code, Some(0), "{mode}: {}", r.stderr_head());
        assert!(r.stdout.contains(&deep), "{mode}");
    }
}

/// 30 bytes of aspif naming atom 2147483647 solve at once (clingo allocates for every
/// atom up to 2^28 and then fails with `Id out of range`).
#[test]
fn aspif_with_atom_2147483647() {
    let Some(bin) = binary() else { return };
    let f = data("atom-2147483647.aspif");
    let r = run_sh(
        &bin,
        &format!("ulimit -v 2000000; exec \"$ASPIRE\" {}", f.display()),
        PROMPT,
    );
    r.assert_no_crash();
    assert_eq!(r.code, Some(30), "{}", r.stderr_head());
    assert!(r.stdout.lines().any(|l| l == "a"), "{}", r.stdout);
}

/// Out of memory (`ulimit -v`) while grounding: clingo's message and exit code 33, the
/// header kept, no abort.
#[test]
fn out_of_memory_is_clingos_error() {
    let Some(bin) = binary() else { return };
    let dir = scratch("oom");
    let f = write(&dir, "huge.lp", "p(1..200000000).\n");
    let r = run_sh(
        &bin,
        &format!("ulimit -v 400000; exec \"$ASPIRE\" {}", f.display()),
        PROMPT,
    );
    assert!(!r.timed_out);
    assert_eq!(r.code, Some(33), "{}", r.stderr_head());
    assert_eq!(r.stderr, "*** ERROR: (aspire): std::bad_alloc\n");
    assert!(r.stdout.contains("Reading from"), "{}", r.stdout);
}

/// Text that is not UTF-8 is an error at the line and column of its first invalid
/// byte, in clingo's shape, in every kind of input.
#[test]
fn invalid_utf8_is_located_in_every_input() {
    let Some(bin) = binary() else { return };
    let message = ": error: lexer error, unexpected \\xff (the input is not UTF-8)";
    let lp = data("not-utf8.lp");
    let lp = lp.to_str().unwrap();
    for args in [vec![lp], vec!["--mode=parse", lp], vec!["--text", lp]] {
        let r = run(&bin, &args, None, PROMPT);
        r.assert_input_error(&format!("not-utf8.lp:2:2-3{message}"));
    }
    // Standard input, in the clingo and the parse mode.
    let bytes = std::fs::read(lp).expect("the data file");
    for args in [vec![], vec!["--mode=parse"]] {
        let r = run(&bin, &args, Some(&bytes), PROMPT);
        r.assert_input_error(&format!("<stdin>:2:2-3{message}"));
    }
    // An included file.
    let inc = data("includes-not-utf8.lp");
    let r = run(&bin, &[inc.to_str().unwrap()], None, PROMPT);
    r.assert_input_error(&format!("not-utf8.lp:2:2-3{message}"));
    // AL: translated alone, and loaded as an input of the solver.
    let al = data("not-utf8.al");
    let al = al.to_str().unwrap();
    for args in [vec!["al", al], vec![al]] {
        let r = run(&bin, &args, None, PROMPT);
        r.assert_input_error(&format!("not-utf8.al:2:13-14{message}"));
    }
    // A scenario, and the AL domain a scenario names.
    let s = data("scenario-not-utf8.toml");
    let r = run(&bin, &["agent", "run", s.to_str().unwrap()], None, PROMPT);
    r.assert_input_error("scenario-not-utf8.toml:11:3-4: error: lexer error, unexpected \\xfe");
    let s = data("domain-not-utf8.toml");
    let r = run(&bin, &["agent", "run", s.to_str().unwrap()], None, PROMPT);
    r.assert_input_error("not-utf8-domain.al:73:3-4: error: lexer error, unexpected \\xc3");
}

/// 100,000 facts on one line (2 MB) ground and solve; an error at its end shows a short
/// snippet.
#[test]
fn a_long_line() {
    let Some(bin) = binary() else { return };
    let dir = scratch("line");
    let facts: String = (0..100_000).map(|i| format!("p({i}). ")).collect();
    let f = write(
        &dir,
        "line.lp",
        format!("{facts}\n#show q/0. q :- p(99999).\n"),
    );
    let r = run(&bin, &[f.to_str().unwrap()], None, PROMPT);
    r.assert_no_crash();
    assert_eq!(r.code, Some(30), "{}", r.stderr_head());
    assert!(r.stdout.lines().any(|l| l == "q"));
    let f = write(&dir, "bad.lp", format!("{facts} p(.\n"));
    let r = run(&bin, &[f.to_str().unwrap()], None, PROMPT);
    r.assert_input_error("bad.lp:1:");
    assert!(
        r.stderr.len() < 1000,
        "{} bytes of messages",
        r.stderr.len()
    );
}
