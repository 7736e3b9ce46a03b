//! Snapshot tests of the diagnostics of the AL front end: syntax errors, unknown names,
//! wrong arities, arguments outside their sorts, variables without a sort, misplaced
//! default negation, SPARC-style warnings for laws without ground instances. Each
//! input is compiled on its own; the snapshot shows the rendered diagnostics
//! (`file:line:col-col: error: …` with a caret) or the warnings of a successful compile.

mod common;

/// A signature for the inputs to use.
const DECLS: &str = "sort room = {kitchen, office}. sort robot = {rob1}. sort book = {book1}.
sort thing = book + robot. sort index = {-1..3}.
static next_to(room, room).
inertial loc(thing, room). defined busy(robot).
action move(robot, room). exogenous exo_move(book, room).
";

fn render(inputs: &[&str]) -> String {
    let mut out = String::new();
    for input in inputs {
        out.push_str("=== ");
        out.push_str(&input.replace('\n', "⏎"));
        out.push('\n');
        // The declarations come first, on lines of their own, so that columns are the
        // input's own and lines are offset by the five lines of DECLS.
        let text = format!("{DECLS}{input}\n");
        match common::compile(&[("e.al", &text)], &aspire_al::Options { horizon: None }) {
            Ok((_, warnings)) => {
                assert!(!warnings.is_empty(), "no diagnostic for {input:?}");
                out.push_str(&warnings);
            }
            Err(errors) => out.push_str(&errors),
        }
    }
    out
}

#[test]
fn syntax_errors() {
    insta::assert_snapshot!(render(&[
        "sort = {a}.",
        "sort s = {a} + .",
        "move(R, L) causes loc(R, L)",
        "loc(R, L) if L1 != L2 L3.",
        "X != Y if loc(X, Y).",
        "impossible move(R, L) if loc(R, L)) .",
        "var x : room.",
        "inertial loc2(thing room).",
        "3 if loc(R, L).",
        "loc(R, L) if #robot(R.",
    ]));
}

#[test]
fn unknown_names_and_arities() {
    insta::assert_snapshot!(render(&[
        "inertial at(rooom).",
        "sort s = room + chamber.",
        "var Z : nowhere.",
        "mov(R, L) causes loc(R, L).",
        "move(R, L) causes loc(R, L, L).",
        "move(R) causes loc(R, kitchen).",
        "loc(R, L) if robot(R).",
        "loc(R, L) if #rooms(L), loc(R, kitchen).",
        "loc(R, L) if move(R, L).",
        "impossible loc(R, L).",
        "loc(R, L) causes loc(R, L).",
    ]));
}

#[test]
fn arguments_outside_their_sorts() {
    insta::assert_snapshot!(render(&[
        "move(R, garden) causes loc(R, garden).",
        "loc(rob1, kitchen) if loc(book1, 7).",
        "impossible move(book1, kitchen).",
        "loc(R, f(X)) if loc(R, X).",
        "loc(R, L + 1) if loc(R, L).",
        "loc(R, 1/0) if busy(R).",
    ]));
}

#[test]
fn variables_without_a_sort() {
    insta::assert_snapshot!(render(&[
        "busy(rob1) if loc(rob1, kitchen), X > 1.",
        "busy(rob1) if loc(rob1, L), L != Y.",
        "loc(R, _) if busy(R).",
        "busy(R) if loc(R, L), L != _.",
        "impossible move(R, _) if busy(R).",
    ]));
}

#[test]
fn laws_that_are_not_al() {
    insta::assert_snapshot!(render(&[
        "busy(R) if loc(R, kitchen), not loc(R, office).",
        "move(R, L) causes loc(R, L) if not busy(R).",
        "busy(R) causes loc(R, kitchen).",
        "move(R, L) causes busy(R).",
        "move(R, L) causes next_to(L, L).",
        "loc(R, (kitchen;office)) if busy(R).",
        "loc(R, L) if busy(R), loc(R, 1..2).",
        "mental static s(room).",
    ]));
}

#[test]
fn declarations_twice_and_reserved_names() {
    insta::assert_snapshot!(render(&[
        "sort room = {hall}.",
        "inertial loc(thing, room).",
        "static holds(room, room).",
        "sort step = {1}.",
        "sort fluent = {x}.",
        "static robot(room).",
        "var A : room. var A : robot.",
        "#const n = 1. #const n = 2.",
        "sort a = b. sort b = a.",
        "inertial f(g). sort g = fluent.",
    ]));
}

#[test]
fn warnings_for_laws_without_ground_instances() {
    insta::assert_snapshot!(render(&[
        "impossible move(R, L) if loc(L, R).",
        "sort nothing = {}. inertial void(nothing). busy(R) if void(X), loc(R, kitchen).",
        "sort r = {1..k}.",
    ]));
}

/// Bad input never panics: a sample of truncated and scrambled statements.
#[test]
fn no_panic_on_garbage() {
    let pieces = [
        "sort",
        "sort s",
        "sort s =",
        "sort s = {",
        "sort s = {1..",
        "var",
        "var X",
        "var X :",
        "inertial",
        "inertial f(",
        "impossible",
        "impossible ,",
        "a causes",
        "a causes b if",
        "if",
        "not",
        "#const",
        "#const x =",
        "#s(",
        "f(X) if #",
        "-",
        "--f.",
        "f if -.",
        "%* unterminated",
        "\"str",
        "loc(R,L) if X.",
        "mental",
        "mental inertial",
        "impossible X.",
        "X causes Y.",
        "X if Y.",
        "-X.",
    ];
    for a in pieces {
        for b in pieces {
            let text = format!("{DECLS}{a} {b}.\n{b}. {a}\n");
            let _ = common::compile(&[("g.al", &text)], &aspire_al::Options::default());
        }
    }
}

/// Bad input never panics: seeded random token soups over AL's vocabulary.
#[test]
fn no_panic_on_random_token_soup() {
    let vocabulary = [
        "sort",
        "var",
        "static",
        "inertial",
        "defined",
        "action",
        "exogenous",
        "impossible",
        "causes",
        "if",
        "not",
        "mental",
        "#const",
        "#room",
        "#s",
        "room",
        "loc",
        "move",
        "next_to",
        "rob1",
        "kitchen",
        "R",
        "L",
        "X",
        "_",
        "(",
        ")",
        "{",
        "}",
        ",",
        ".",
        "..",
        "=",
        "!=",
        "<",
        "+",
        "-",
        "*",
        "/",
        ":",
        ";",
        "0",
        "1",
        "-1",
        "max",
        "%c\n",
        "\"s\"",
        "f(X)",
        "loc(R, L)",
        "-loc(R, L)",
    ];
    let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    for _ in 0..3000 {
        let n = 1 + (next() % 24) as usize;
        let mut text = String::from(DECLS);
        for _ in 0..n {
            text.push_str(vocabulary[(next() % vocabulary.len() as u64) as usize]);
            text.push(' ');
        }
        let _ = common::compile(&[("r.al", &text)], &aspire_al::Options::default());
    }
}

/// Bad input never panics, past the parser: seeded random laws that parse, over names,
/// arities and arguments that are often wrong.
#[test]
fn no_panic_on_random_laws() {
    // Mostly well-formed: the declared names with their arities and plausible arguments;
    // sometimes a wrong name, arity or argument.
    let names = [
        ("loc", 2),
        ("next_to", 2),
        ("busy", 1),
        ("move", 2),
        ("exo_move", 2),
        ("room", 1),
        ("nothing", 0),
    ];
    let args = [
        "R", "L", "L1", "L2", "B", "kitchen", "office", "rob1", "book1", "_", "7", "L + 1", "f(R)",
        "X",
    ];
    let mut seed: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = move |n: usize| {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed % n as u64) as usize
    };
    let atom = |next: &mut dyn FnMut(usize) -> usize| {
        let (name, mut arity) = names[next(names.len())];
        if next(10) == 0 {
            arity = next(4);
        }
        let list: Vec<&str> = (0..arity)
            .map(|_| {
                if next(6) == 0 {
                    args[next(args.len())]
                } else {
                    args[next(5)]
                }
            })
            .collect();
        let neg = if next(3) == 0 { "-" } else { "" };
        if list.is_empty() {
            format!("{neg}{name}")
        } else {
            format!("{neg}{name}({})", list.join(", "))
        }
    };
    let mut accepted = Vec::new();
    for _ in 0..2000 {
        let head = atom(&mut next);
        let mut body = Vec::new();
        for _ in 0..next(4) {
            body.push(match next(5) {
                0 => format!("not {}", atom(&mut next)),
                1 => format!("{} != {}", args[next(args.len())], args[next(args.len())]),
                2 => format!("#room({})", args[next(args.len())]),
                _ => atom(&mut next),
            });
        }
        let cond = if body.is_empty() {
            String::new()
        } else {
            format!(" if {}", body.join(", "))
        };
        let law = match next(3) {
            0 => format!("{} causes {head}{cond}.", atom(&mut next)),
            1 => format!("impossible {}, {}{cond}.", atom(&mut next), atom(&mut next)),
            _ => format!("{head}{cond}."),
        };
        let text = format!("{DECLS}{law}\n");
        if let Ok((program, _)) =
            common::compile(&[("l.al", &text)], &aspire_al::Options { horizon: None })
        {
            accepted.push(program);
        }
    }
    // Every translated rule is safe: clingo grounds all accepted laws together without
    // an error (rules are independent; the repeated sort rules and axioms are dropped).
    assert!(
        accepted.len() > 100,
        "the generator should produce many valid laws: {}",
        accepted.len()
    );
    let mut seen = std::collections::HashSet::new();
    let mut all = String::from("step(0..2).\n");
    for line in accepted.iter().flat_map(|p| p.lines()) {
        if seen.insert(line.to_string()) {
            all.push_str(line);
            all.push('\n');
        }
    }
    let _ = common::solve(&all, &["--mode=gringo", "-Wnone"]);
}

#[test]
fn a_variable_only_in_the_head_is_warned_about() {
    insta::assert_snapshot!(render(&[
        "exogenous exo_block(room, room). inertial blocked(room, room). exo_block(X, Y) causes blocked(X, Z).",
        "inertial blocked(room, room). blocked(X, Y) if loc(rob1, X).",
        "static free(room). free(X).",
    ]));
}

#[test]
fn a_bare_variable_condition_is_warned_about() {
    insta::assert_snapshot!(render(&[
        "impossible move(R, L) if X.",
        "move(R, L) causes loc(R, L) if -X.",
        "busy(R) if loc(R, kitchen), F.",
    ]));
}

/// The patterns the warnings leave alone: a default's complement names the head's
/// variables, a comparison names a variable, a bare variable with a sort of its own is
/// a condition on those fluents (the Theory of Intentions' `-active_goal(G) if G.`).
#[test]
fn the_robot_and_the_library_have_no_warnings() {
    let mut sources = aspire_base::SourceMap::new();
    let files = [
        sources.add("domain/robot.al", aspire_al::ROBOT_AL),
        aspire_al::add_ti(&mut sources),
        sources.add("goal.al", "my_goal if loc(book1, kitchen)."),
        sources.add(
            "more.al",
            "static free(room). free(X) if #room(X).\nloc(O, kitchen) if #book(O), not -loc(O, kitchen).\n",
        ),
    ];
    let mut strings = aspire_base::Strings::new();
    let t = aspire_al::compile_with(
        &sources,
        &files,
        &mut strings,
        &aspire_al::Options { horizon: None },
    )
    .unwrap_or_else(|d| panic!("{}", d.render(&sources)));
    assert!(t.warnings.is_empty(), "{}", t.warnings.render(&sources));
}
