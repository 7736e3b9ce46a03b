//! Regressions: inputs that once broke the round trip or the parser, each with the
//! behaviour it must keep. Found by the corpus round-trip test and while fuzzing.

use aspire_base::Strings;
use aspire_syntax::{parse_str, print::program_to_string, spans::without_spans};

/// Parses `text` (error-free), prints it, checks the round trip, returns the print.
fn round_trip(text: &str) -> String {
    let mut strings = Strings::new();
    let (sources, first) = parse_str("r.lp", text, &mut strings);
    assert!(
        !first.diagnostics.has_errors(),
        "{}",
        first.diagnostics.render(&sources)
    );
    let printed = program_to_string(&first.program, &strings);
    let (sources, second) = parse_str("p.lp", &printed, &mut strings);
    assert!(
        !second.diagnostics.has_errors(),
        "{}\n{printed}",
        second.diagnostics.render(&sources)
    );
    assert_eq!(
        without_spans(&first.program),
        without_spans(&second.program),
        "{printed}"
    );
    printed
}

/// `libgringo/lparse/IESolver-02.lp`: `-2147483648` printed as `--2147483648`.
#[test]
fn smallest_integer() {
    assert_eq!(
        round_trip("q :- p(X), -2147483648 <= X."),
        "q :- p(X), -2147483648 <= X.\n"
    );
}

/// `-(3)` is a unary minus of 3, which must not print as the integer `-3`.
#[test]
fn negated_parenthesised_number() {
    assert_eq!(round_trip("p(-(3), - -3, -(-3))."), "p(-(3),--3,--3).\n");
}

/// A term that looks like a signature keeps its parentheses.
#[test]
fn show_term_that_looks_like_a_signature() {
    assert_eq!(
        round_trip("#show (a/2). #show (-a/2). #show a/2."),
        "#show (a / 2).\n#show (-a / 2).\n#show a/2.\n"
    );
}

/// A single head disjunct with an empty condition keeps its colon.
#[test]
fn conditional_head_with_empty_condition() {
    assert_eq!(round_trip("a : ."), "a:.\n");
    assert_eq!(round_trip("a : ; b."), "a; b.\n");
}

/// An aggregate element with neither terms nor condition prints as `:`.
#[test]
fn empty_aggregate_element() {
    assert_eq!(round_trip("a :- #count{ ; b }."), "a :- #count{ :; b }.\n");
}

/// A `#script` body is skipped raw, even when it holds characters that are no tokens.
#[test]
fn script_body_with_foreign_characters() {
    let mut strings = Strings::new();
    let (_, parse) = parse_str("s.lp", "#script (python) x = '$' #end. a.", &mut strings);
    assert_eq!(parse.diagnostics.error_count(), 1);
    assert_eq!(parse.program.statements.len(), 1);
    let (_, parse) = parse_str("s.lp", "#script #end. b.", &mut strings);
    assert_eq!(parse.diagnostics.error_count(), 1);
    assert_eq!(parse.program.statements.len(), 1);
}

/// Forms that clingo 5.8.3 accepts (checked with `clingo.ast.parse_string`): each parses
/// without error here and round-trips.
#[test]
fn clingo_forms_parse_and_round_trip() {
    const FORMS: &[&str] = &[
        "#program p().",
        "#heuristic a. [1@2,level]",
        "p :- #sum{1:a} = #inf.",
        ":- not #true.",
        "a(X) :- X = #sup.",
        "a :- #count{X,Y : p(X,Y)} = 2.",
        "#count{X : p(X)} = 2 :- q.",
        "#min{X : p(X) : q(X)} = 1 :- r.",
        "a :- X = #count{Y : p(Y)}.",
        "#show -p/1.",
        "#show \"s\".",
        "#show f(X) : p(X).",
        "#external p(1..3).",
        "#project -p(1).",
        "#const c = \"s\".",
        "#const c = -1.",
        "#const c = (1,2).",
        "a :- p(X;Y), X < Y.",
        "p(X) :- X = (1;2).",
        "p(|1|).",
        "p((1,2;3,4)).",
        "a :- not not #count{} = 0.",
        "a : b :- c.",
        "a ; b : c ; d.",
        "{ a : b ; c : d, e } 2 :- f.",
        ":~ p(X). [X@1, X]",
        ":~ p(X). [-X]",
        "#minimize{ X@X, a : p(X) }.",
        "#maximize{ 1,2,3 }.",
        "a :- 1 <= #sum+{ X : p(X) } <= 2.",
        "a :- #sum{ X : p(X) } != 3.",
        "x(X) :- X = 2 ** -1.",
        "x(X) :- X = -(-1).",
        "x(X) :- X = ~ ~1.",
        "x(X) :- X = 1 ^ 2 ? 3 & 4.",
        "x(X) :- X = \"a\\\\b\\\"c\\n\".",
        "p(a'b).",
        "p(_a).",
        "p(__a).",
        "q(X) :- p(X), _Y = 1.",
        "a :- b, not c; d.",
        "a :- #true, #false.",
        "-a :- not a.",
        "a :- -b.",
        "a :- not -b.",
        "a :- X != -f(a).",
        "a :- f(X) = g(X).",
        "#defined p/0.",
        "a :- @f(X) = 1, X = 1.",
        "p(1..2, 3..4).",
        "p(X..Y) :- X = 1, Y = 2.",
        "a | b | c.",
        "a ; b | c :- d.",
        "1 { p(X) : q(X) } :- r.",
        "{ p(X) } = 1 :- q(X).",
        "n < { a } :- b.",
        "a :- X = 1, X < 2 < 3.",
        "#show.",
        "#include \"x.lp\".",
        "#edge (a, b) : c.",
        "a :- b : c, d; e : f.",
        "p(X) :- q(X) : r(X).",
    ];
    for form in FORMS {
        round_trip(form);
    }
}

/// Nested absolute values: a `|` where a term is due opens another one (clingo has no
/// empty `||` and no tuple between bars), so `||1||` is `|(|1|)|`; it once closed the
/// outer term.
#[test]
fn nested_absolute_values() {
    assert_eq!(round_trip("p(||1||)."), "p(||1||).\n");
    assert_eq!(round_trip("p(| |1| |)."), "p(||1||).\n");
    assert_eq!(round_trip("p(|||-3|||)."), "p(|||-3|||).\n");
    assert_eq!(round_trip("p(|-|2||)."), "p(|-|2||).\n");
    assert_eq!(round_trip("p(|1+|2||)."), "p(|1 + |2||).\n");
    assert_eq!(round_trip("p(|f(|1|)|)."), "p(|f(|1|)|).\n");
    assert_eq!(round_trip("p(|1;|2||)."), "p((|1|;||2||)).\n");
    assert_eq!(
        round_trip("p(X) :- X = ||-2|-|3||."),
        "p(X) :- X = ||-2| - |3||.\n"
    );
}
