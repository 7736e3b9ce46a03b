//! Fuzz target: the parser never panics, and an error-free parse round-trips through
//! the printer (parse → print → parse gives the same tree modulo spans).
//!
//! The input is also parsed after a nesting prefix that its first byte picks: `f(`,
//! `(`, `-`, `|`, `1+` or `(a,` up to 2,000 times before the rest, so that deep terms
//! (and the depth limit's error and recovery) are reached by every input.
#![no_main]

use aspire_base::Strings;
use aspire_syntax::{parse_str, print::program_to_string, spans::without_spans};
use libfuzzer_sys::fuzz_target;

/// Deep prefixes: the first byte picks one and how often it is repeated.
fn deep(data: &[u8]) -> Option<String> {
    let (&b, rest) = data.split_first()?;
    let rest = std::str::from_utf8(rest).ok()?;
    let open = ["f(", "(", "-", "|", "1+", "(a,"][usize::from(b) % 6];
    let n = 250 * (usize::from(b) / 6 % 8 + 1);
    Some(format!("p({}{rest}", open.repeat(n)))
}

fuzz_target!(|data: &[u8]| {
    if let Some(text) = deep(data) {
        check(&text);
    }
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    check(text);
});

fn check(text: &str) {
    let mut strings = Strings::new();
    let (sources, first) = parse_str("fuzz.lp", text, &mut strings);
    // Rendering must not panic either.
    let _ = first.diagnostics.render(&sources);
    if first.diagnostics.has_errors() {
        return;
    }
    let printed = program_to_string(&first.program, &strings);
    let (sources2, second) = parse_str("printed.lp", &printed, &mut strings);
    assert!(
        !second.diagnostics.has_errors(),
        "printed program does not parse:\n{printed}\n{}",
        second.diagnostics.render(&sources2)
    );
    assert!(
        without_spans(&first.program) == without_spans(&second.program),
        "round trip changed the tree:\ninput: {text:?}\nprinted: {printed:?}"
    );
}
