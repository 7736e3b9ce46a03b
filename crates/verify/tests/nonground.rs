//! The non-ground check (`verify::nonground`) on hand-made programs and models: it
//! accepts the answer sets clingo gives and rejects what is not one, saying why.
//!
//! Each case is a program, a model (all true atoms, written as clingo prints them)
//! and the verdict. The programs are chosen where a grounder can go wrong: conditional
//! literals with `not` inside, aggregates by their definition, nested terms, show
//! conditions, costs as sets of tuples.

use aspire_program::{Symbol, SymbolTable};
use aspire_verify::nonground::{Claim, NgError, NonGround, Rejection};

/// The checker for `text` (one file, no `-c`), with the atoms of `models` (each a
/// space-separated list, as clingo prints atoms) parsed in its table first.
fn prepare(text: &str, models: &[&str]) -> (NonGround, Vec<Vec<Symbol>>) {
    let mut symbols = SymbolTable::new();
    let (_, parse) = aspire_syntax::parse_str("t.lp", text, symbols.strings_mut());
    assert!(parse.diagnostics.is_empty(), "{text} parses");
    let parsed = models
        .iter()
        .map(|m| {
            m.split_whitespace()
                .map(|a| symbols.parse(a).expect("an atom"))
                .collect()
        })
        .collect();
    let ng = NonGround::new(&[parse.program], &[], &symbols).expect("the check supports it");
    (ng, parsed)
}

/// The verdict on `model` (all atoms; shown and costs unchecked).
fn verdict(text: &str, model: &str) -> Result<(), NgError> {
    let (mut ng, m) = prepare(text, &[model]);
    ng.check(&Claim {
        atoms: &m[0],
        shown: None,
        costs: None,
    })
}

fn accepts(text: &str, model: &str) {
    if let Err(e) = verdict(text, model) {
        panic!("`{text}` with {{{model}}}: rejected: {e}");
    }
}

fn rejects(text: &str, model: &str) -> Rejection {
    match verdict(text, model) {
        Err(NgError::Rejected(r)) => r,
        Err(e) => panic!("`{text}` with {{{model}}}: {e}"),
        Ok(()) => panic!("`{text}` with {{{model}}}: accepted"),
    }
}

#[test]
fn the_grounder_bug_of_a_negative_conditional_literal_is_caught() {
    // aspire's grounder once read `not p : u` as a fact and printed `u p q`; clingo
    // says UNSATISFIABLE. {u, p, q} is not even a model: q's body is false.
    let r = rejects("u. q :- not p : u. p :- q.", "u p q");
    assert!(matches!(r, Rejection::Unfounded(_)), "{r}");
    // Nor is {u}: then `not p : u` holds and q must be true.
    let r = rejects("u. q :- not p : u. p :- q.", "u");
    assert!(matches!(r, Rejection::Violated { .. }), "{r}");
}

#[test]
fn conditional_literals_follow_clingo() {
    // A recursive condition: Ferraris's implication (clingo: {h, l}).
    accepts("h :- l : h. l :- h.", "h l");
    accepts("{c}. h :- l : c. l :- h.", "c");
    accepts("{c}. h :- l : c. l :- h.", "h l");
    rejects("{c}. h :- l : c. l :- h.", "c h l");
    // In a head the condition is a precondition, never derived.
    rejects("p : q. q :- p.", "p q");
    accepts("{q}. p : q ; r.", "p q");
    accepts("{q}. p : q ; r.", "r");
    accepts("{q}. p : q ; r.", "q r");
    rejects("{q}. p : q ; r.", "");
    rejects("{q}. p : q ; r.", "p q r");
    accepts("p ; q : p.", "p");
    rejects("p ; q : p.", "p q");
    // Negation inside the literal and the condition.
    accepts("d(1..2). {r(1)}. q :- not r(X) : d(X).", "d(1) d(2) q");
    accepts("d(1..2). {r(1)}. q :- not r(X) : d(X).", "d(1) d(2) r(1)");
    rejects("d(1..2). {r(1)}. q :- not r(X) : d(X).", "d(1) d(2) r(1) q");
    // An anonymous variable in a negated literal of a condition: "no r(_, X)".
    accepts(
        "d(1..2). r(1,1). q :- not r(_,X) : d(X).",
        "d(1) d(2) r(1,1)",
    );
    accepts(
        "d(1..2). r(1,3). q :- not r(_,X) : d(X).",
        "d(1) d(2) r(1,3) q",
    );
}

#[test]
fn aggregates_follow_ferraris() {
    // Non-monotone aggregates in a loop (answer sets as clingo's).
    rejects("p :- #count { 1 : p } != 1.", "");
    rejects("p :- #count { 1 : p } != 1.", "p");
    accepts("p :- #sum { 1 : p ; -1 : q } >= 0. {q}.", "p");
    accepts("p :- #sum { 1 : p ; -1 : q } >= 0. {q}.", "q");
    let r = rejects("p :- #sum { 1 : p ; -1 : q } >= 0. {q}.", "p q");
    assert!(matches!(r, Rejection::NotMinimal(_)), "{r}");
    accepts("p :- #count { 1 : p ; 2 : q } != 1. {q}.", "q");
    rejects("p :- #count { 1 : p ; 2 : q } != 1. {q}.", "p q");
    accepts(
        "p(1..3). q(X) :- X = #sum { Y : p(Y) }.",
        "p(1) p(2) p(3) q(6)",
    );
    rejects(
        "p(1..3). q(X) :- X = #sum { Y : p(Y) }.",
        "p(1) p(2) p(3) q(5)",
    );
    // Tuples are a set: 1,a counts once.
    accepts("a. b. s(X) :- X = #sum { 1,x : a ; 1,x : b }.", "a b s(1)");
    accepts("q(X) :- X = #min { 1 : #false }.", "q(#sup)");
    accepts(
        "p. q(X) :- X = #max { a : p ; 1 : p ; f(x) : p }.",
        "p q(f(x))",
    );
    // Choices with bounds are a choice plus a constraint.
    accepts("1 { a ; b } 1.", "a");
    rejects("1 { a ; b } 1.", "a b");
    rejects("1 { a ; b } 1.", "");
}

#[test]
fn terms_are_evaluated_as_clingo_does() {
    accepts(
        "p(-7/2, -7\\2, 2**-1, |-3|, ~5, -(1,2)).",
        "p(-3,-1,0,3,-6,-(1,2))",
    );
    accepts("q(|X-|Y||) :- X = -2, Y = -5.", "q(7)");
    accepts("p(f(1..2, a;b)).", "p(f(1,a)) p(f(2,a)) p(f(b))");
    accepts("p(3). q(X) :- p(X+1).", "p(3) q(2)");
    accepts("p(6). q(X) :- p(2*X).", "p(6) q(3)");
    // An undefined operation drops the instance.
    accepts("p(1). q :- p(X), X/0 = 1.", "p(1)");
    accepts(
        "q :- \"a\" < f(1), f(1) < (1,2,3), 3 < a, a < -a, #inf < 1.",
        "q",
    );
}

#[test]
fn shown_symbols_and_costs_are_checked() {
    let text = "{r}. #show x : not r. #show q/0. q.";
    let (mut ng, m) = prepare(text, &["q", "q x", "q r", "x"]);
    let claim = |atoms, shown| Claim {
        atoms,
        shown: Some(shown),
        costs: None,
    };
    assert_eq!(ng.check(&claim(&m[0], &m[1])), Ok(()));
    assert!(matches!(
        ng.check(&claim(&m[0], &m[0])),
        Err(NgError::Rejected(Rejection::Shown { .. }))
    ));
    assert!(matches!(
        ng.check(&claim(&m[2], &m[1])),
        Err(NgError::Rejected(Rejection::Shown { .. }))
    ));
    let text = "{a;b}. :~ a. [1@2] :~ b. [1@2] :~ a. [1@2, x] #maximize { 3@1 : b }.";
    let (ng, m) = prepare(text, &["a b"]);
    let costs = |c: &[(i32, i64)]| {
        ng.clone().check(&Claim {
            atoms: &m[0],
            shown: None,
            costs: Some(c),
        })
    };
    // (1,2) from a and b once, (1,2,x) from a: 2 at priority 2; -3 at priority 1.
    assert_eq!(costs(&[(2, 2), (1, -3)]), Ok(()));
    assert!(costs(&[(2, 3), (1, -3)]).is_err());
    assert!(costs(&[(2, 2)]).is_err());
}

#[test]
fn edges_externals_and_cr_rules() {
    let r = rejects("r(1,2). r(2,1). #edge (X,Y) : r(X,Y).", "r(1,2) r(2,1)");
    assert!(matches!(r, Rejection::Cycle(_)), "{r}");
    accepts("#external e(1..2). [true] s :- e(1).", "e(1) e(2) s");
    let r = rejects("#external e(1..2). [true] s :- e(1).", "e(1) s");
    assert!(matches!(r, Rejection::External(_)), "{r}");
    accepts("#external e. [free]", "e");
    accepts("#external e. [free]", "");
    rejects("#external e.", "e");
}

#[test]
fn cr_rules_are_checked_with_the_applied_names() {
    let text = "q(1..2). :- not p. r(X): p :+ q(X). [2@1]";
    let mut tab = SymbolTable::new();
    let (_, parse) = aspire_syntax::parse_str("t.lp", text, tab.strings_mut());
    let mut atoms = |s: &str| -> Vec<Symbol> {
        s.split_whitespace()
            .map(|a| match a.strip_prefix('@') {
                // `@r(1)` stands for the engine's application atom `#appl(r(1))`.
                Some(n) => {
                    let n = tab.parse(n).expect("a term");
                    tab.function_str("#appl", &[n], false)
                }
                None => tab.parse(a).expect("an atom"),
            })
            .collect()
    };
    let good = atoms("q(1) q(2) p @r(1)");
    let none = atoms("q(1) q(2)");
    let unfounded = atoms("q(1) q(2) p @r(1) @r(3)");
    let ng = NonGround::new(&[parse.program], &[], &tab).expect("supported");
    let with = |atoms: &[Symbol], costs: &[(i32, i64)]| {
        ng.clone().check(&Claim {
            atoms,
            shown: None,
            costs: Some(costs),
        })
    };
    assert_eq!(with(&good, &[(1, 2)]), Ok(()));
    assert!(matches!(
        with(&good, &[(1, 4)]),
        Err(NgError::Rejected(Rejection::Cost { .. }))
    ));
    // Nothing applied: `:- not p.` is violated (p has no other rule).
    assert!(matches!(
        with(&none, &[]),
        Err(NgError::Rejected(Rejection::Violated { .. }))
    ));
    // An applied name without an instance (r(3): q(3) is false).
    assert!(matches!(
        with(&unfounded, &[(1, 4)]),
        Err(NgError::Rejected(Rejection::Applied(_)))
    ));
}
