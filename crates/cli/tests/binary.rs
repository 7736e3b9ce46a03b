//! The `aspire` binary as a user runs it: programs on stdin and in files, clingo's exit
//! codes (10 satisfiable, 20 unsatisfiable, 30 all models or optimum, 65 input error),
//! and errors in clingo's `file:line:col` shape.
//!
//! Having an integration test also makes `cargo test --workspace` build the binary
//! itself (`target/<profile>/aspire`), which the end-to-end tests of other packages
//! (`tests/`, `crates/al`) run.

mod common;

use common::run;

#[test]
fn two_answer_sets_all_found_exit_30() {
    let (code, out, _) = run(&["0"], "a :- not b. b :- not a.");
    assert_eq!(code, 30, "{out}");
    assert!(out.contains("Answer: 1 (Time: "), "{out}");
    assert!(out.contains("Answer: 2 (Time: "), "{out}");
    assert!(out.contains("\nSATISFIABLE\n"), "{out}");
    assert!(!out.contains("Answer: 3"), "{out}");
}

#[test]
fn one_of_several_models_exit_10() {
    let (code, out, _) = run(&[], "a :- not b. b :- not a.");
    assert_eq!(code, 10, "{out}");
    assert!(out.contains("Models       : 1+"), "{out}");
}

#[test]
fn unsatisfiable_exit_20() {
    let (code, out, _) = run(&[], "a. :- a.");
    assert_eq!(code, 20, "{out}");
    assert!(out.contains("\nUNSATISFIABLE\n"), "{out}");
}

#[test]
fn optimum_found_exit_30() {
    let (code, out, _) = run(&[], "{a;b}. :- not a, not b. #minimize{1,a:a; 2,b:b}.");
    assert_eq!(code, 30, "{out}");
    assert!(out.contains("s)\na\nOptimization: 1\n"), "{out}");
    assert!(out.contains("OPTIMUM FOUND"), "{out}");
}

#[test]
fn syntax_error_has_position_and_exit_65() {
    let (code, out, err) = run(&["-"], "p(1).\nq(X) :- p(X)\nr.\n");
    assert_eq!(code, 65, "{out}{err}");
    assert!(err.contains("<stdin>:3:1"), "{err}");
    assert!(err.contains("error: syntax error"), "{err}");
}

#[test]
fn unsafe_variable_is_named() {
    let (code, _, err) = run(&[], "p(X) :- q.");
    assert_eq!(code, 65, "{err}");
    assert!(
        err.contains("<stdin>:1:1-11: error: unsafe variables in:"),
        "{err}"
    );
    assert!(err.contains("<stdin>:1:3-4: note: 'X' is unsafe"), "{err}");
}

#[test]
fn missing_file_is_an_error_not_a_panic() {
    let (code, out, err) = run(&["/nonexistent/aspire-test.lp"], "");
    assert_eq!(code, 65, "{out}{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn json_output_has_the_witnesses() {
    let (code, out, _) = run(&["--outf=2", "0"], "{a}.");
    assert_eq!(code, 30, "{out}");
    assert!(out.contains("\"Witnesses\""), "{out}");
    assert!(out.contains("\"a\""), "{out}");
}

#[test]
fn verbosity_zero_prints_models_and_result_only() {
    // As clingo's `-V0`: no header, no `Answer:` lines, no summary.
    let (code, out, _) = run(&["-V0", "0"], "a. {b}. :- b.");
    assert_eq!(code, 30, "{out}");
    assert_eq!(out, "a\nSATISFIABLE\n");
    let (code, out, _) = run(&["-V0"], "a. :- a.");
    assert_eq!(code, 20, "{out}");
    assert_eq!(out, "UNSATISFIABLE\n");
}
