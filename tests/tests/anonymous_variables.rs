//! Anonymous variables wherever they can stand, against clingo.
//!
//! `not p(X,_)` means that no `p(X,·)` atom holds: the anonymous variable is projected
//! away (gringo's projection), which is what makes it safe. Once only plain body
//! literals were projected, so the same literal inside a conditional literal, an
//! aggregate element, a head or choice condition or a set aggregate was called unsafe
//! (clingo's 15-puzzle example and asprilo's strategies were refused). Each place is a
//! case here, with the answer clingo 5.8.3 gave when the case was written (shown atoms
//! of every answer set, or of the optimal ones); the cases are re-checked against
//! clingo itself whenever its Python module is installed.

mod oracle;

use oracle::{Mode, Outcome, aspire_outcome, clingo_batch, scratch};

/// The facts every case adds, and what it shows.
const FACTS: &str = "q(1..3). p(1,a). p(3,b). r. \
                     #show a/1. #show b/0. #show z/0. #show z/1. #show e/1. ";

/// `(place, rule, mode, clingo's models)`.
const CASES: &[(&str, &str, Mode, &[&str])] = &[
    (
        "constraint-conditional",
        ":- not p(X,_) : q(X).",
        Mode::Models,
        &[""],
    ),
    (
        "z-conditional",
        "z :- not p(X,_) : q(X).",
        Mode::Models,
        &[""],
    ),
    (
        "z-conditional-not-not",
        "z :- not not p(X,_) : q(X).",
        Mode::Models,
        &[""],
    ),
    (
        "conditional-projected-both",
        "z :- not p(X,_) : q(X), not p(_,X).",
        Mode::Models,
        &[""],
    ),
    (
        "conditional-ground-literal",
        "z :- not p(_,a) : r.",
        Mode::Models,
        &[""],
    ),
    (
        "conditional-then-literal",
        "z :- not p(X,_) : q(X); not p(_,c).",
        Mode::Models,
        &[""],
    ),
    (
        "conditional-in-condition",
        "z :- r : q(X), not p(X,_).",
        Mode::Models,
        &["z"],
    ),
    (
        "set-aggregate-negated",
        "z :- not 1 { not p(X,_) : q(X) } 1.",
        Mode::Models,
        &[""],
    ),
    (
        "set-aggregate-exactly",
        "z :- 1 { not p(X,_) : q(X) } 1.",
        Mode::Models,
        &["z"],
    ),
    (
        "set-aggregate-positive",
        "z :- 2 { p(_,X) : q(X) }. p(1,1). p(2,1).",
        Mode::Models,
        &["z"],
    ),
    (
        "count-element",
        "z :- #count{ X : not p(X,_), q(X) } > 1.",
        Mode::Models,
        &[""],
    ),
    (
        "count-local-global",
        "a(X) :- q(X), #count{ Y : not p(X,_), q(Y) } = 3.",
        Mode::Models,
        &["a(2)"],
    ),
    (
        "sum-assignment",
        "z(S) :- S = #sum{ X : q(X), not p(X,_) }.",
        Mode::Models,
        &["z(2)"],
    ),
    (
        "bounded-choice",
        "1 { a(X) : q(X), not p(X,_) } 1.",
        Mode::Models,
        &["a(2)"],
    ),
    (
        "choice-condition",
        "{ a(X) : q(X), not p(X,_) }.",
        Mode::Models,
        &["", "a(2)"],
    ),
    (
        "head-condition",
        "a(X) : q(X), not p(X,_) :- r.",
        Mode::Models,
        &["a(2)"],
    ),
    (
        "disjunction-condition",
        "b ; a(X) : q(X), not p(X,_).",
        Mode::Models,
        &["a(2)", "b"],
    ),
    (
        "disjunction-literal-condition",
        "a(X) ; b : not p(X,_) :- q(X).",
        Mode::Models,
        &["a(1) a(2) a(3)", "a(1) a(3) b"],
    ),
    (
        "head-aggregate",
        "#count{ X : a(X) : q(X), not p(X,_) } = 1.",
        Mode::Models,
        &["a(2)"],
    ),
    (
        "show-condition",
        "#show e(X) : q(X), not p(X,_).",
        Mode::Models,
        &["e(2)"],
    ),
    (
        "weak-body",
        "{a(X) : q(X)}. :~ a(X), not p(X,_). [1,X]",
        Mode::OptN,
        &["", "a(1)", "a(1) a(3)", "a(3)"],
    ),
    (
        "weak-conditional",
        "{a(X) : q(X)}. :~ not p(X,_) : a(X). [1]",
        Mode::OptN,
        &[
            "a(1)",
            "a(1) a(2)",
            "a(1) a(2) a(3)",
            "a(1) a(3)",
            "a(2) a(3)",
            "a(3)",
        ],
    ),
    (
        "minimize-condition",
        "{a(X) : q(X)}. #minimize{ 1,X : a(X), not p(X,_) }. :- not a(_).",
        Mode::OptN,
        &["a(1)", "a(1) a(3)", "a(3)"],
    ),
    (
        "external-condition",
        "#external e(X) : q(X), not p(X,_).",
        Mode::Models,
        &[""],
    ),
    (
        "heuristic-condition",
        "{a(X) : q(X)}. #heuristic a(X) : q(X), not p(X,_). [1,true]",
        Mode::Models,
        &[
            "",
            "a(1)",
            "a(1) a(2)",
            "a(1) a(2) a(3)",
            "a(1) a(3)",
            "a(2)",
            "a(2) a(3)",
            "a(3)",
        ],
    ),
    (
        "edge-condition",
        "{a(X) : q(X)}. #edge (X,Y) : q(X), q(Y), X < Y, not p(X,_).",
        Mode::Models,
        &[
            "",
            "a(1)",
            "a(1) a(2)",
            "a(1) a(2) a(3)",
            "a(1) a(3)",
            "a(2)",
            "a(2) a(3)",
            "a(3)",
        ],
    ),
    (
        "project-condition",
        "{a(X) : q(X)}. #project a(X) : q(X), not p(X,_).",
        Mode::Project,
        &["", "a(2)"],
    ),
    (
        "plain-body",
        "a(X) :- q(X), not p(X,_), not p(_,X).",
        Mode::Models,
        &["a(2)"],
    ),
];

fn models(o: &Outcome) -> Option<Vec<String>> {
    let ms = match o {
        Outcome::Models(ms) | Outcome::Optimal(_, ms) => ms,
        _ => return None,
    };
    let mut v: Vec<String> = ms.iter().map(|m| m.join(" ")).collect();
    v.sort();
    v.dedup();
    Some(v)
}

#[test]
fn anonymous_variables_in_every_place() {
    let dir = scratch("anonymous");
    let mut failures = Vec::new();
    let mut got_all = Vec::new();
    for (name, rule, mode, expected) in CASES {
        let got = aspire_outcome(&dir, name, &format!("{FACTS}{rule}"), mode.args());
        let want: Vec<String> = expected.iter().map(|s| s.to_string()).collect();
        if models(&got).as_ref() != Some(&want) {
            failures.push(format!(
                "{name}: {rule}\n  clingo: {want:?}\n  aspire: {got:?}"
            ));
        }
        got_all.push(got);
    }
    let batch: Vec<(String, Vec<String>)> = CASES
        .iter()
        .map(|(_, rule, mode, _)| {
            let args = mode.args().split_whitespace().skip(1).map(str::to_string);
            (format!("{FACTS}{rule}"), args.collect())
        })
        .collect();
    match clingo_batch(&batch) {
        None => eprintln!("skipped the live clingo comparison: python3 has no clingo module"),
        Some(clingo) => {
            for ((name, rule, ..), (want, got)) in CASES.iter().zip(clingo.iter().zip(&got_all)) {
                if want != got {
                    failures.push(format!(
                        "{name}: {rule}\n  clingo: {want:?}\n  aspire: {got:?}"
                    ));
                }
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
