//! Whether an objective survives grounding, as a user sees it.
//!
//! clingo prints `Optimization:` lines and `OPTIMUM FOUND` for a program whose weak
//! constraints or `#minimize` keep some ground element, even when every element is false
//! (cost 0), and plain `SATISFIABLE` when grounding leaves no element. Which one happens
//! depends on what gringo can decide while it grounds: a recursive `not a` stays in the
//! rule (`s(a,a) :- not q(a,b).` keeps `s(a,a)` from being a fact), while a choice that
//! can never hold defines nothing. Each program below is a minimised fuzz_diff finding;
//! the expected result line, `Optimization:` line and exit code are clingo 5.8.3's
//! (`python3 -m clingo -n 0 --opt-mode=optN m.lp`, and the exit code of a default run
//! from `conformance/tools/clingo_default_main.py m.lp`).

mod common;

use common::run;

/// What clingo reports for a program under `-n 0 --opt-mode=optN`: the result line,
/// the cost vector of the `Optimization:` lines (`None` when there are none), and the
/// exit code of a default run (one model).
struct Expect {
    program: &'static str,
    result: &'static str,
    optimization: Option<&'static str>,
    default_exit: i32,
}

fn check(e: &Expect) {
    let (code, out, err) = run(&["-n", "0", "--opt-mode=optN"], e.program);
    assert_eq!(code, 30, "{}: all models enumerated\n{out}{err}", e.program);
    let result = out
        .lines()
        .find(|l| matches!(*l, "SATISFIABLE" | "OPTIMUM FOUND" | "UNSATISFIABLE"))
        .unwrap_or("(no result line)");
    assert_eq!(result, e.result, "{}\n{out}", e.program);
    let costs: Vec<&str> = out
        .lines()
        .filter_map(|l| l.strip_prefix("Optimization: "))
        .collect();
    match e.optimization {
        None => assert!(costs.is_empty(), "{}: no objective\n{out}", e.program),
        Some(c) => {
            assert!(!costs.is_empty(), "{}: an objective\n{out}", e.program);
            assert!(
                costs.iter().all(|x| *x == c),
                "{}: cost {c}\n{out}",
                e.program
            );
        }
    }
    let (code, out, _) = run(&[], e.program);
    assert_eq!(code, e.default_exit, "{}: default run\n{out}", e.program);
}

/// Direction A (aspire used to drop what clingo keeps): the literal that decides the
/// weak constraint is over an atom of a component with negative recursion, which
/// gringo does not decide.
#[test]
fn recursive_negation_keeps_the_objective() {
    for program in [
        // seed 5, program 271: `q(a,b)` is never derived, but `not q(a,b)` stays.
        "dom(a). s(Y,Y) :- not q(Y,b), dom(Y). q(b,X) :- s(X,a). :~ not s(a,a). [3@1]",
        // seed 5, program 6: `u(a) :- not s(a,b).` is no fact.
        "dom(a). dom(b). { s(V,a) : dom(V) } 2 :- u(X). \
         u(X) :- not s(X,Y), dom(X), dom(Y). :~ not u(a). [3@1]",
        // seed 5, program 1498: the choice is grounded before `t` becomes a fact.
        "dom(c). s(c). t :- s(X), not q(Y), dom(Y). \
         { r(V) : dom(V); s(X) } :- not t, s(Y), dom(X). :~ r(X), r(X). [2@1,X]",
        // seed 5, program 1843.
        "dom(a). dom(b). t(X,Y) :- not r(a,Y), dom(X), dom(Y). \
         2 { r(V,a) : dom(V); r(X,X) } :- t(a,X). :~ not t(b,b), r(X,a). [3,X]",
    ] {
        check(&Expect {
            program,
            result: "OPTIMUM FOUND",
            optimization: Some("0"),
            default_exit: 30,
        });
    }
}

/// Direction B (aspire used to keep what clingo drops): the atoms of the objective are
/// never derivable once gringo's grounding is done.
#[test]
fn underivable_elements_drop_the_objective() {
    for (program, default_exit) in [
        // `2 { s }` can never hold.
        ("{q}.  u :- q.  2 { s } :- not u.  :~ s. [1@1]", 30),
        // seed 5, program 1617.
        (
            "dom(c). 2 { r } 2 :- q(X,Y), q(b,X). q(b,X) :- not s(a), dom(X). \
             { q(V,c) : dom(V); q(V,V) : dom(V) } 2. :~ not -r, r. [3]",
            30,
        ),
        // seed 5, program 1591: `s(d)` is a fact of an earlier component, so the rule of
        // `q(d)` has no instance.
        (
            "dom(d). s(Y) :- p(Y), #count { V : s(V); V : q(V) } != 2, not q(Y). \
             q(d) :- not s(Y), not s(b), not q(d), dom(Y). s(Y) :- not t(b,d), dom(Y). \
             #minimize { -1,q,V : q(V); 1@1,q,V : q(V) }.",
            30,
        ),
        // `q(b)` in the aggregate is not defined by `q(d)`'s own rule, so the sum is
        // decided and `q(d)` is a fact: `not q(d)` falsifies the weak constraint.
        (
            "{q(b)}. q(d) :- #sum { -1,b : q(b) } < 2. :~ not q(d), q(d). [3]",
            10,
        ),
    ] {
        check(&Expect {
            program,
            result: "SATISFIABLE",
            optimization: None,
            default_exit,
        });
    }
}

/// A level whose only elements are underivable disappears: `{ s; s }` has one distinct
/// element, so `2 { s; s } 4` never holds and `s` is not derivable (seed 8, program
/// 523): clingo optimises one level, not two.
#[test]
fn repeated_choice_elements_count_once() {
    check(&Expect {
        program: "dom(a). dom(b). u :- not u, s, not u. u :- p(Y), u. p(b) :- not u. \
                  2 { s; s } 4 :- u, not p(a). u :- not u, p(a). p(X) :- not p(b), dom(X). \
                  #minimize { 1@1,u : u; 3@1,s : s; 3,s : s }.",
        result: "OPTIMUM FOUND",
        optimization: Some("0"),
        default_exit: 30,
    });
}
