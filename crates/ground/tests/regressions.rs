//! Regressions of the grounder: inputs it once grounded wrongly or refused, each with
//! the ground program clingo 5.8.3 gives for it (`clingo --text`, recorded when the test
//! was written), compared as sets of lines so that rule order does not matter.

mod support;

use support::{ground_lines, ground_text, sorted};

/// Nested absolute values are read as clingo reads them (`||1||` once was a syntax
/// error: the inner `|` closed the outer term).
#[test]
fn nested_absolute_values_evaluate() {
    let text = "p(||-1||). p(| |2| |). p(|-|3||). p(|1+|-5||). \
                p(X) :- X = ||-2|-|3||. p(|||-7|||).";
    let out = ground_text(text);
    assert!(!out.contains("error"), "{out}");
    for atom in ["p(1)", "p(2)", "p(3)", "p(6)", "p(7)"] {
        assert!(
            out.contains(&format!("#show {atom}.")),
            "{atom} missing:\n{out}"
        );
    }
    assert_eq!(ground_lines(text), sorted(&[]));
}
