//! Conditional literals and aggregate conditions with negation, systematically.
//!
//! A conditional literal `l : c` is non-monotone when `l` or `c` holds a `not`, and its
//! truth then depends on atoms that may still be derived when the grounder meets it: a
//! predicate of the rule's own component, or of a later unit of the same negative
//! component (`q :- not p : u.  p :- q.` grounds `q`'s rule before `p`'s). A grounder
//! that reads such an atom as absent decides the literal too early (it turned `not p : u`
//! into a fact, and answered `{p, q, u}` for a program without answer sets).
//!
//! The test enumerates every combination of
//! - a literal `p`, `not p` or `not not p` (`p` the atom that recursion reaches),
//! - a condition: positive, negative, doubly negated, a conjunction, over fixed or
//!   chosen atoms,
//! - a place: a body conditional literal (alone, with another literal, inside
//!   `not`), an integrity constraint, `#count` and `#sum` elements (monotone and not,
//!   negated), a disjunctive head condition, a choice element condition, a bounded
//!   choice, a `#show` condition and a weak constraint,
//! - a background that decides the condition's atoms (facts, choices, a rule),
//! - and a rule for `p`: recursive through the construct's head (`p :- q.`), through
//!   negation (`p :- not q.`), free (`{p}.`), or absent,
//!
//! and checks aspire's answer sets against two referees that share nothing with the
//! grounder: the stable models of the formula the program stands for (`oracle`), and
//! clingo 5 when its Python module is installed. A second test does the same for rules
//! with variables, where the conditional literal's global variables key the grounder's
//! cache of evaluated literals.

mod oracle;

use oracle::{F, Lit, Mode, Program, Sign, check_all, conj_text, text};

/// The places a literal `l` and a condition `c` can stand in; each defines `q` (or
/// constrains it) and names the atoms it uses.
const PLACES: &[&str] = &[
    "body",
    "body-then-literal",
    "body-negated",
    "constraint",
    "count-element",
    "count-two-elements",
    "count-negated",
    "count-exactly-one",
    "sum-nonmonotone",
    "head-disjunction",
    "choice-element",
    "bounded-choice",
    "show",
    "weak",
];

/// Writes the construct of `place` with literal `l` and condition `c`; returns whether
/// the program optimises.
fn place(p: &mut Program, place: &str, l: Lit, c: &[Lit]) -> bool {
    let (lt, ct) = (text(l), conj_text(c));
    let q = p.atom("q");
    match place {
        "body" => {
            let (lf, cf) = (p.lit(l), p.conj(c));
            p.rule(&format!("q :- {lt} : {ct}."), F::imp(F::imp(cf, lf), q));
        }
        "body-then-literal" => {
            let (lf, cf) = (p.lit(l), p.conj(c));
            let t = p.atom("t");
            p.rule("{t}.", F::choice(atom_index(&t)));
            // `;` ends the condition: `t` is a second body literal.
            p.rule(
                &format!("q :- {lt} : {ct}; t."),
                F::imp(F::And(vec![F::imp(cf, lf), t]), q),
            );
        }
        "body-negated" => {
            // `not l : c` with `l` already negated is `not not …`; a doubly negated `l`
            // cannot be negated again, so it stays.
            let nl = match l.0 {
                Sign::Pos => Lit(Sign::Not, l.1),
                Sign::Not => Lit(Sign::NotNot, l.1),
                Sign::NotNot => l,
            };
            let (lf, cf) = (p.lit(nl), p.conj(c));
            p.rule(
                &format!("q :- {} : {ct}.", text(nl)),
                F::imp(F::imp(cf, lf), q),
            );
        }
        "constraint" => {
            let (lf, cf) = (p.lit(l), p.conj(c));
            let qi = atom_index(&q);
            p.rule("{q}.", F::choice(qi));
            p.rule(
                &format!(":- {lt} : {ct}; q."),
                F::not(F::And(vec![F::imp(cf, lf), q])),
            );
        }
        "count-element" => {
            let mut cond = vec![l];
            cond.extend_from_slice(c);
            let cf = p.conj(&cond);
            let agg = oracle::aggregate(&[(1, cf)], |s| s >= 1);
            p.rule(
                &format!("q :- #count{{1 : {}}} >= 1.", conj_text(&cond)),
                F::imp(agg, q),
            );
        }
        "count-two-elements" | "count-negated" | "count-exactly-one" | "sum-nonmonotone" => {
            let (lf, cf) = (p.lit(l), p.conj(c));
            let (agg, t) = match place {
                "count-two-elements" => (
                    oracle::aggregate(&[(1, lf), (1, cf)], |s| s >= 2),
                    format!("q :- #count{{1,a : {lt}; 1,b : {ct}}} >= 2."),
                ),
                "count-negated" => (
                    F::not(oracle::aggregate(&[(1, lf), (1, cf)], |s| s >= 1)),
                    format!("q :- not #count{{1,a : {lt}; 1,b : {ct}}} >= 1."),
                ),
                "count-exactly-one" => (
                    oracle::aggregate(&[(1, lf), (1, cf)], |s| s == 1),
                    format!("q :- #count{{1,a : {lt}; 1,b : {ct}}} = 1."),
                ),
                _ => (
                    oracle::aggregate(&[(1, lf), (-1, cf)], |s| s != 0),
                    format!("q :- #sum{{1,a : {lt}; -1,b : {ct}}} != 0."),
                ),
            };
            p.rule(&t, F::imp(agg, q));
        }
        "head-disjunction" => {
            // `q ; t : c :- l.`: the element is `(c → t) ∧ ¬¬c` (its condition is
            // checked, not derived).
            let (lf, cf) = (p.lit(l), p.conj(c));
            let t = p.atom("t");
            let elem = F::And(vec![F::imp(cf.clone(), t), F::not(F::not(cf))]);
            p.rule(
                &format!("q ; t : {ct} :- {lt}."),
                F::imp(lf, F::Or(vec![q, elem])),
            );
        }
        "choice-element" => {
            let (lf, cf) = (p.lit(l), p.conj(c));
            let qi = atom_index(&q);
            p.rule(
                &format!("{{ q : {ct} }} :- {lt}."),
                F::imp(lf, F::imp(cf, F::choice(qi))),
            );
        }
        "bounded-choice" => {
            // `1 { q : c; t : l } 1.`: free choices under their conditions, and the
            // bounds as a constraint (a classical test: the aggregate stands under `not`).
            let (lf, cf) = (p.lit(l), p.conj(c));
            let t = p.atom("t");
            let (qi, ti) = (atom_index(&q), atom_index(&t));
            let bound = oracle::aggregate(
                &[
                    (1, F::And(vec![q.clone(), cf.clone()])),
                    (1, F::And(vec![t.clone(), lf.clone()])),
                ],
                |s| s == 1,
            );
            p.rule(
                &format!("1 {{ q : {ct}; t : {lt} }} 1."),
                F::And(vec![
                    F::imp(cf, F::choice(qi)),
                    F::imp(lf, F::choice(ti)),
                    F::not(F::not(bound)),
                ]),
            );
        }
        "show" => {
            let (lf, cf) = (p.lit(l), p.conj(c));
            let qi = atom_index(&q);
            p.rule("{q}.", F::choice(qi));
            p.say(&format!("#show x : {lt}, {ct}. #show q/0. #show p/0."));
            p.shows.push(("x".into(), F::And(vec![lf, cf])));
            p.shows.push(("q".into(), q.clone()));
            let pa = p.atom("p");
            p.shows.push(("p".into(), pa));
            p.hide_atoms = true;
        }
        "weak" => {
            let (lf, cf) = (p.lit(l), p.conj(c));
            let qi = atom_index(&q);
            p.rule("{q}.", F::choice(qi));
            p.say(&format!(":~ {lt} : {ct}; q. [1]"));
            p.weak.push((F::And(vec![F::imp(cf, lf), q]), 1));
            p.say(":~ not q. [1]");
            let nq = F::not(p.atom("q"));
            p.weak.push((nq, 1));
            return true;
        }
        other => unreachable!("unknown place {other}"),
    }
    false
}

fn atom_index(f: &F) -> u8 {
    match f {
        F::Atom(i) => *i,
        _ => unreachable!("an atom"),
    }
}

/// The backgrounds: what decides `u` and `r`.
fn background(p: &mut Program, k: usize) {
    let (u, r) = (p.atom("u"), p.atom("r"));
    let (ui, ri) = (atom_index(&u), atom_index(&r));
    match k {
        0 => p.rule("u.", u),
        1 => p.rule("{u}.", F::choice(ui)),
        2 => {
            p.rule("u.", u);
            p.rule("{r}.", F::choice(ri));
        }
        3 => {
            p.rule("{u}.", F::choice(ui));
            p.rule("{r}.", F::choice(ri));
        }
        _ => {
            p.rule("u.", u);
            let q = p.atom("q");
            p.rule("r :- q.", F::imp(q, r));
        }
    }
}

/// The rules for `p`.
fn recursion(p: &mut Program, k: usize) {
    let pa = p.atom("p");
    let q = p.atom("q");
    match k {
        0 => p.rule("p :- q.", F::imp(q, pa)),
        1 => p.rule("p :- not q.", F::imp(F::not(q), pa)),
        2 => p.rule("{p}.", F::choice(atom_index(&pa))),
        3 => {
            let u = p.atom("u");
            p.rule("p :- q, u.", F::imp(F::And(vec![q, u]), pa));
        }
        _ => {}
    }
}

fn conditions() -> Vec<Vec<Lit>> {
    use Sign::*;
    vec![
        vec![Lit(Pos, "u")],
        vec![Lit(Not, "u")],
        vec![Lit(NotNot, "u")],
        vec![Lit(Pos, "u"), Lit(Not, "r")],
        vec![Lit(Pos, "r")],
        vec![Lit(Not, "r")],
        vec![Lit(NotNot, "r"), Lit(Pos, "u")],
    ]
}

#[test]
fn negation_in_conditions_and_conditional_literals() {
    use Sign::*;
    let mut cases = Vec::new();
    for &pl in PLACES {
        for sign in [Pos, Not, NotNot] {
            for c in conditions() {
                for bg in 0..5 {
                    for rec in 0..5 {
                        let mut p = Program::default();
                        background(&mut p, bg);
                        let opt = place(&mut p, pl, Lit(sign, "p"), &c);
                        recursion(&mut p, rec);
                        cases.push((p, if opt { Mode::OptN } else { Mode::Models }));
                    }
                }
            }
        }
    }
    check_all("conditional-forms", cases);
}

/// A rule with variables over `d(1..2)`, instantiated by hand for the formula:
/// `shape` places the literal `l` (over `p`) and the condition `u`; `rec` defines `p`
/// from `z`; `bg` decides `u`.
fn var_case(shape: usize, sign: Sign, rec: usize, bg: usize) -> Program {
    let mut p = Program::default();
    let xs = [1, 2];
    let at = |p: &mut Program, name: &str, x: i32| p.atom(&format!("{name}({x})"));
    let lit = |p: &mut Program, x: i32| {
        let a = at(p, "p", x);
        match sign {
            Sign::Pos => a,
            Sign::Not => F::not(a),
            Sign::NotNot => F::not(F::not(a)),
        }
    };
    let lt = text(Lit(sign, "p"));
    p.say("d(1..2).");
    for x in xs {
        let d = at(&mut p, "d", x);
        p.rules.push(d);
    }
    match bg {
        0 => {
            p.say("{u(1..2)}.");
            for x in xs {
                let u = atom_index(&at(&mut p, "u", x));
                p.rules.push(F::choice(u));
            }
        }
        _ => {
            p.say("u(1).");
            let u = at(&mut p, "u", 1);
            p.rules.push(u);
        }
    }
    match shape {
        // The condition binds nothing new: one instance per `X`.
        0 => {
            p.say(&format!("z(X) :- d(X), {lt}(X) : u(X)."));
            for x in xs {
                let (u, l, z) = (at(&mut p, "u", x), lit(&mut p, x), at(&mut p, "z", x));
                p.rules.push(F::imp(F::imp(u, l), z));
            }
        }
        // A local variable: the literal is keyed by `X`, its instances range over `Y`.
        1 => {
            p.say(&format!("z(X) :- d(X), {lt}(Y) : u(Y), Y != X."));
            for x in xs {
                let mut parts = Vec::new();
                for y in xs.iter().filter(|&&y| y != x) {
                    let (u, l) = (at(&mut p, "u", *y), lit(&mut p, *y));
                    parts.push(F::imp(u, l));
                }
                let z = at(&mut p, "z", x);
                p.rules.push(F::imp(F::And(parts), z));
            }
        }
        // An aggregate element with the literal in its condition.
        2 => {
            p.say(&format!(
                "z(X) :- d(X), #count{{Y : {lt}(Y), u(Y), Y != X}} >= 1."
            ));
            for x in xs {
                let mut elems = Vec::new();
                for y in xs.iter().filter(|&&y| y != x) {
                    let (l, u) = (lit(&mut p, *y), at(&mut p, "u", *y));
                    elems.push((1, F::And(vec![l, u])));
                }
                let z = at(&mut p, "z", x);
                p.rules
                    .push(F::imp(oracle::aggregate(&elems, |s| s >= 1), z));
            }
        }
        // A head condition.
        _ => {
            p.say(&format!("z(X) ; t(X) : {lt}(X) :- d(X), u(X)."));
            for x in xs {
                let (l, t, z, u) = (
                    lit(&mut p, x),
                    at(&mut p, "t", x),
                    at(&mut p, "z", x),
                    at(&mut p, "u", x),
                );
                let elem = F::And(vec![F::imp(l.clone(), t), F::not(F::not(l))]);
                p.rules.push(F::imp(u, F::Or(vec![z, elem])));
            }
        }
    }
    match rec {
        0 => {
            p.say("p(X) :- z(X).");
            for x in xs {
                let (z, pa) = (at(&mut p, "z", x), at(&mut p, "p", x));
                p.rules.push(F::imp(z, pa));
            }
        }
        1 => {
            p.say("p(X) :- z(Y), d(X), X != Y.");
            for x in xs {
                for y in xs.iter().filter(|&&y| y != x) {
                    let (z, pa) = (at(&mut p, "z", *y), at(&mut p, "p", x));
                    p.rules.push(F::imp(z, pa));
                }
            }
        }
        2 => {
            p.say("p(X) :- not z(X), d(X).");
            for x in xs {
                let (z, pa) = (at(&mut p, "z", x), at(&mut p, "p", x));
                p.rules.push(F::imp(F::not(z), pa));
            }
        }
        _ => {
            p.say("{p(X) : d(X)}.");
            for x in xs {
                let pa = atom_index(&at(&mut p, "p", x));
                p.rules.push(F::choice(pa));
            }
        }
    }
    p
}

#[test]
fn negation_in_conditional_literals_with_variables() {
    let mut cases = Vec::new();
    for shape in 0..4 {
        for sign in [Sign::Pos, Sign::Not, Sign::NotNot] {
            for rec in 0..4 {
                for bg in 0..2 {
                    cases.push((var_case(shape, sign, rec, bg), Mode::Models));
                }
            }
        }
    }
    check_all("conditional-vars", cases);
}
