//! An atom whose classical complement is a fact is false in every answer set (the
//! implicit `:- p, -p.`): the grounder leaves it out of choices, turns its normal rules
//! into constraints and instantiates nothing from it. The answer sets stay those clingo
//! gives; the expected programs (this harness prints facts in the `#show` table only) are
//! clingo 5.8.3's `--text` without the instances over the refuted atoms.

mod support;

use support::{ground_lines, ground_text, sorted};

/// `q(2)` cannot hold beside the fact `-q(2)`: its rule becomes the constraint on its
/// body, and `e(2)`, which only `q(2)` could derive, gets no rule at all.
#[test]
fn a_rule_for_a_refuted_atom_is_a_constraint() {
    let text = "-q(2). { app(X) : X = 1..2 }. q(X) :- app(X). e(X) :- q(X).";
    assert_eq!(
        ground_lines(text),
        sorted(&[
            "{app(1);app(2)}.",
            "q(1):-app(1).",
            ":-app(2).",
            "e(1):-q(1).",
        ])
    );
}

/// A choice leaves the refuted atom out; one whose every atom is refuted is dropped.
#[test]
fn a_choice_leaves_a_refuted_atom_out() {
    let text = "-r(1). -r(3). { r(X) } :- X = 1..2. { r(3) }. f(X) :- r(X).";
    assert_eq!(ground_lines(text), sorted(&["{r(2)}.", "f(2):-r(2)."]));
}

/// A fact for a refuted atom makes the program inconsistent, as the implicit
/// constraint would.
#[test]
fn a_refuted_fact_is_a_contradiction() {
    let text = "-p. p :- #true.";
    assert!(
        ground_lines(text).contains(&":-.".to_string()),
        "{}",
        ground_text(text)
    );
}

/// Only a fact refutes: an atom whose complement may or may not hold keeps its rules,
/// and the implicit constraint between them stays.
#[test]
fn a_possible_complement_refutes_nothing() {
    let text = "{ -q(1) }. q(1) :- not -q(1). e :- q(1).";
    let lines = ground_lines(text);
    assert!(lines.contains(&"e:-q(1).".to_string()), "{lines:?}");
    assert!(
        lines.contains(&":-q(1),-q(1).".to_string())
            || lines.contains(&":--q(1),q(1).".to_string()),
        "{lines:?}"
    );
}
