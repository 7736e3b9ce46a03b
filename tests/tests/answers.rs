//! Snapshot tests of the answer sets of the corpus in `tests/lp/` (one program per file,
//! each with a header comment saying what it tests).
//!
//! Every case is a file and a clingo command line; [`check`] runs it through the engine
//! and renders the deterministic report (see `tests/lib.rs`). Each expected report was
//! checked against clingo 5.8.3 when it was written, and [`clingo_agrees`] re-checks the
//! whole corpus whenever `python3 -m clingo` is installed (it skips, saying so, when it is
//! not). [`binary_agrees`] runs the same cases through the built `aspire` binary's JSON
//! output, and [`solving_twice_is_identical`] asserts the determinism rule: the same
//! program solved twice reports the same models in the same order.

use aspire_tests::{
    Invocation, Report, Shape, aspire_binary, binary_report, check, clingo_available,
    clingo_report, corpus_dir, lp_files, report_of_run, run_engine,
};
use std::path::Path;

/// Declares the cases: one snapshot test each, and the table the other tests iterate.
macro_rules! corpus {
    ($($name:ident: $file:literal, $args:literal;)*) => {
        /// `(test name, file under tests/lp, arguments)`.
        const CASES: &[(&str, &str, &str)] = &[$((stringify!($name), $file, $args)),*];
        $(
            #[test]
            fn $name() {
                insta::with_settings!({ description => format!("aspire {} {}", $args, $file).replace("  ", " ") }, {
                    insta::assert_snapshot!(check($file, $args));
                });
            }
        )*
    };
}

corpus! {
    // Facts, normal rules, negation.
    facts_rules: "facts_rules.lp", "0";
    stratified_negation: "stratified_negation.lp", "0";
    even_loop: "even_loop.lp", "0";
    odd_loop_unsat: "odd_loop_unsat.lp", "0";
    not_not: "not_not.lp", "0";
    sat_unique: "sat_unique.lp", "";
    integrity_constraints: "integrity_constraints.lp", "0";
    true_false: "true_false.lp", "0";
    anonymous_vars: "anonymous_vars.lp", "0";
    // Classical negation.
    classical_negation: "classical_negation.lp", "0";
    classical_inconsistent: "classical_inconsistent.lp", "0";
    classical_choice: "classical_choice.lp", "0";
    // Disjunction.
    disjunction_hcf: "disjunction_hcf.lp", "0";
    disjunction_nonhcf: "disjunction_nonhcf.lp", "0";
    disjunction_minimality: "disjunction_minimality.lp", "0";
    disjunction_coloring: "disjunction_coloring.lp", "0";
    disjunction_conditional: "disjunction_conditional.lp", "0";
    disjunction_unsat: "disjunction_unsat.lp", "0";
    disjunction_strategic: "disjunction_strategic.lp", "0";
    // Choice rules.
    choice_free: "choice_free.lp", "0";
    choice_bounds: "choice_bounds.lp", "0";
    choice_condition: "choice_condition.lp", "0";
    choice_body: "choice_body.lp", "0";
    // Aggregates.
    count_guards: "count_guards.lp", "0";
    sum_weights: "sum_weights.lp", "0";
    sum_plus: "sum_plus.lp", "0";
    min_max: "min_max.lp", "0";
    aggregate_negated: "aggregate_negated.lp", "0";
    aggregate_head: "aggregate_head.lp", "0";
    aggregate_recursive: "aggregate_recursive.lp", "0";
    aggregate_recursive_ne: "aggregate_recursive_ne.lp", "0";
    aggregate_loop: "aggregate_loop.lp", "0";
    // Conditional literals, pools, intervals, arithmetic, comparisons, terms.
    conditional_body: "conditional_body.lp", "0";
    conditional_head: "conditional_head.lp", "0";
    pools: "pools.lp", "0";
    intervals: "intervals.lp", "0";
    arithmetic: "arithmetic.lp", "0";
    comparisons: "comparisons.lp", "0";
    terms_strings: "terms_strings.lp", "0";
    // Directives.
    show_signatures: "show_signatures.lp", "0";
    show_terms: "show_terms.lp", "0";
    show_hide_all: "show_hide_all.lp", "0";
    show_default: "show_default.lp", "0";
    project: "project.lp", "0 --project";
    project_unprojected: "project.lp", "0";
    project_show: "project_show.lp", "0 --project";
    external: "external.lp", "0";
    external_default: "external_default.lp", "0";
    const_default: "const.lp", "0";
    const_override: "const.lp", "0 -c n=5";
    include: "include.lp", "0";
    program_parts: "program_parts.lp", "0";
    // Optimisation.
    opt_minimize: "opt_minimize.lp", "0";
    opt_priorities: "opt_priorities.lp", "0";
    opt_maximize: "opt_maximize.lp", "0";
    opt_negative: "opt_negative.lp", "0";
    opt_weak: "opt_weak.lp", "0";
    opt_optn: "opt_optn.lp", "0 --opt-mode=optN";
    opt_ignore: "opt_optn.lp", "0 --opt-mode=ignore";
    opt_unsat: "opt_unsat.lp", "0";
    opt_nontight: "opt_nontight.lp", "0";
    planning: "planning.lp", "0";
    planning_optn: "planning.lp", "0 --opt-mode=optN";
    // Tight and non-tight search, SAT and UNSAT.
    hamiltonian: "hamiltonian.lp", "0";
    hamiltonian_unsat: "hamiltonian_unsat.lp", "0";
    reachability: "reachability.lp", "0";
    positive_loop: "positive_loop.lp", "0";
    loop_with_negation: "loop_with_negation.lp", "0";
    graph_coloring: "graph_coloring.lp", "0";
    coloring_unsat: "coloring_unsat.lp", "0";
    pigeonhole_unsat: "pigeonhole_unsat.lp", "0";
    latin_square: "latin_square.lp", "0";
    queens: "queens.lp", "0";
    queens_5: "queens.lp", "0 -c n=5";
    queens_3_unsat: "queens.lp", "0 -c n=3";
    // Enumeration and consequences.
    enumeration_many: "enumeration_many.lp", "0";
    brave: "brave_cautious.lp", "--enum-mode=brave";
    cautious: "brave_cautious.lp", "--enum-mode=cautious";
    brave_hamiltonian: "hamiltonian.lp", "--enum-mode=brave";
    cautious_hamiltonian: "hamiltonian.lp", "--enum-mode=cautious";
    brave_disjunctive: "disjunction_minimality.lp", "--enum-mode=brave";
}

#[test]
fn every_corpus_file_is_a_case() {
    let files = lp_files(&corpus_dir());
    let missing: Vec<String> = files
        .iter()
        .filter_map(|f| f.file_name().map(|n| n.to_string_lossy().into_owned()))
        .filter(|n| !CASES.iter().any(|(_, file, _)| file == n))
        .collect();
    assert!(
        missing.is_empty(),
        "corpus files without a case: {missing:?}"
    );
    assert!(
        files.len() >= 50,
        "the corpus has only {} programs",
        files.len()
    );
}

#[test]
fn solving_twice_is_identical() {
    for (name, file, args) in CASES {
        let inv = Invocation::parse(args);
        let path = corpus_dir().join(file);
        let first = run_engine(&path, &inv);
        let second = run_engine(&path, &inv);
        assert_eq!(first, second, "{name}: two runs of {file} {args} differ");
    }
}

/// Whether `ours` differs from clingo's report `theirs` only in which optimum it ends
/// with: in `--opt-mode=opt` the last model is whichever optimum the search reaches, and
/// with several optima each is right. True when the result and the optimum agree and
/// every reported model is one of clingo's optimal models (`--opt-mode=optN`).
fn another_optimum(path: &Path, args: &str, ours: &Report, theirs: &Report) -> bool {
    if ours.shape != Shape::Optimum
        || args.contains("--opt-mode")
        || ours.result != theirs.result
        || ours.costs != theirs.costs
    {
        return false;
    }
    match clingo_report(path, &format!("{args} --opt-mode=optN")) {
        Ok(all) => ours.models.iter().all(|m| all.models.contains(m)),
        Err(_) => false,
    }
}

#[test]
fn clingo_agrees() {
    if !clingo_available() {
        println!("skipped: python3 -m clingo is not available");
        return;
    }
    let mut failures = Vec::new();
    for (name, file, args) in CASES {
        let inv = Invocation::parse(args);
        let path = corpus_dir().join(file);
        let ours = match run_engine(&path, &inv) {
            Ok(run) => report_of_run(&run, &inv),
            Err(e) => {
                failures.push(format!("{name}: aspire failed: {e}"));
                continue;
            }
        };
        match clingo_report(&path, args) {
            Ok(theirs) if theirs == ours => {}
            Ok(theirs) if another_optimum(&path, args, &ours, &theirs) => {}
            Ok(theirs) => failures.push(format!(
                "{name} ({file} {args}):\n--- aspire\n{ours}--- clingo\n{theirs}"
            )),
            Err(e) => failures.push(format!("{name}: clingo failed: {e}")),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    println!("{} cases agree with clingo", CASES.len());
}

#[test]
fn binary_agrees() {
    let Some(binary) = aspire_binary() else {
        println!(
            "skipped: no aspire binary (build it with cargo build --release -p aspire-cli, or set ASPIRE_BIN)"
        );
        return;
    };
    let mut failures = Vec::new();
    for (name, file, args) in CASES {
        let expected = check(file, args);
        match binary_report(&binary, &corpus_dir().join(file), args) {
            Ok(r) if r.to_string() == expected => {}
            Ok(r) => failures.push(format!("{name}:\n--- engine\n{expected}--- binary\n{r}")),
            Err(e) => failures.push(format!("{name}: {e}")),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    println!("{} cases agree with {}", CASES.len(), binary.display());
}
