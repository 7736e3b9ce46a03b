//! The first line of our first diagnostic equals clingo 5.8.3's, location included, on
//! a table of malformed programs. The expected lines were recorded from
//! `clingo.ast.parse_string(program + "\n")` (clingo 5.8.3's Python module on the
//! development machine); each program is parsed here with the same trailing line break.

use aspire_base::Strings;
use aspire_syntax::parse_str;

/// `(program, clingo's first error line without the file name)`.
const CLINGO: &[(&str, &str)] = &[
    (
        "#const (.",
        "1:8-9: error: syntax error, unexpected (, expecting <IDENTIFIER> or default or override",
    ),
    (
        "#const a b.",
        "1:10-11: error: syntax error, unexpected <IDENTIFIER>, expecting =",
    ),
    ("#const a = .", "1:12-13: error: syntax error, unexpected ."),
    (
        "#const a = 1 b.",
        "1:14-15: error: syntax error, unexpected <IDENTIFIER>",
    ),
    (
        "#const a = 1. [foo]",
        "1:16-19: error: syntax error, unexpected <IDENTIFIER>, expecting default or override",
    ),
    (
        "#const a = 1. [default",
        "2:1-2: error: syntax error, unexpected EOF, expecting ]",
    ),
    (
        "#program (.",
        "1:10-11: error: syntax error, unexpected (, expecting <IDENTIFIER> or default or override",
    ),
    (
        "#program a b.",
        "1:12-13: error: syntax error, unexpected <IDENTIFIER>, expecting . or (",
    ),
    (
        "#program a(b c).",
        "1:14-15: error: syntax error, unexpected <IDENTIFIER>, expecting )",
    ),
    (
        "#program a(1).",
        "1:12-13: error: syntax error, unexpected <NUMBER>, expecting )",
    ),
    (
        "#include x.",
        "1:10-11: error: syntax error, unexpected <IDENTIFIER>, expecting < or <STRING>",
    ),
    (
        "#include \"x\" y.",
        "1:14-15: error: syntax error, unexpected <IDENTIFIER>, expecting .",
    ),
    (
        "#include <x.",
        "1:12-13: error: syntax error, unexpected ., expecting >",
    ),
    (
        "#external (a).",
        "1:11-12: error: syntax error, unexpected (, expecting - or <IDENTIFIER> or default or override",
    ),
    (
        "#external 1.",
        "1:11-12: error: syntax error, unexpected <NUMBER>, expecting - or <IDENTIFIER> or default or override",
    ),
    (
        "#external a b.",
        "1:13-14: error: syntax error, unexpected <IDENTIFIER>, expecting : or .",
    ),
    (
        "#external a. [1",
        "2:1-2: error: syntax error, unexpected EOF",
    ),
    (
        "#project (a).",
        "1:10-11: error: syntax error, unexpected (, expecting - or <IDENTIFIER> or default or override",
    ),
    (
        "#project a b.",
        "1:12-13: error: syntax error, unexpected <IDENTIFIER>, expecting : or .",
    ),
    (
        "#project p/1 b.",
        "1:14-15: error: syntax error, unexpected <IDENTIFIER>, expecting .",
    ),
    (
        "#defined (a).",
        "1:10-11: error: syntax error, unexpected (, expecting - or <IDENTIFIER> or default or override",
    ),
    (
        "#defined p.",
        "1:11-12: error: syntax error, unexpected ., expecting /",
    ),
    (
        "#defined p/a.",
        "1:12-13: error: syntax error, unexpected <IDENTIFIER>, expecting <NUMBER>",
    ),
    (
        "#heuristic (a).",
        "1:12-13: error: syntax error, unexpected (, expecting - or <IDENTIFIER> or default or override",
    ),
    (
        "#heuristic a.",
        "2:1-2: error: syntax error, unexpected EOF, expecting [",
    ),
    (
        "#heuristic a. [1]",
        "1:17-18: error: syntax error, unexpected ]",
    ),
    (
        "#heuristic a. [1 x]",
        "1:18-19: error: syntax error, unexpected <IDENTIFIER>",
    ),
    (
        "#heuristic a. [1@2]",
        "1:19-20: error: syntax error, unexpected ]",
    ),
    (
        "#edge a.",
        "1:7-8: error: syntax error, unexpected <IDENTIFIER>, expecting (",
    ),
    ("#edge (a).", "1:9-10: error: syntax error, unexpected )"),
    (
        "#edge (a,b.",
        "1:11-12: error: syntax error, unexpected ., expecting ) or ;",
    ),
    (
        "#edge (a,b) x.",
        "1:13-14: error: syntax error, unexpected <IDENTIFIER>, expecting : or .",
    ),
    (
        "#show (.",
        "1:8-9: error: syntax error, unexpected ., expecting )",
    ),
    (
        "#show a b.",
        "1:9-10: error: syntax error, unexpected <IDENTIFIER>",
    ),
    (
        "#show a : b c.",
        "1:13-14: error: syntax error, unexpected <IDENTIFIER>",
    ),
    (
        "#minimize a.",
        "1:11-12: error: syntax error, unexpected <IDENTIFIER>, expecting {",
    ),
    (
        "#minimize { a b }.",
        "1:15-16: error: syntax error, unexpected <IDENTIFIER>, expecting } or ;",
    ),
    (
        "#minimize { 1 : a b }.",
        "1:19-20: error: syntax error, unexpected <IDENTIFIER>",
    ),
    (
        "#minimize { 1 }",
        "2:1-2: error: syntax error, unexpected EOF, expecting .",
    ),
    (
        ":~ a.",
        "2:1-2: error: syntax error, unexpected EOF, expecting [",
    ),
    (
        ":~ a. 1.",
        "1:7-8: error: syntax error, unexpected <NUMBER>, expecting [",
    ),
    (
        ":~ a. [1 x].",
        "1:10-11: error: syntax error, unexpected <IDENTIFIER>, expecting ]",
    ),
    (
        ":~ a. [1@2 x].",
        "1:12-13: error: syntax error, unexpected <IDENTIFIER>, expecting ]",
    ),
    (
        ":~ a b.",
        "1:6-7: error: syntax error, unexpected <IDENTIFIER>",
    ),
    (
        "p(X) q.",
        "1:6-7: error: syntax error, unexpected <IDENTIFIER>",
    ),
    (
        "p(X) :- q(X), 3 X.",
        "1:17-18: error: syntax error, unexpected <VARIABLE>",
    ),
    (
        "p(X) :- q(X) \"s\".",
        "1:14-17: error: syntax error, unexpected <STRING>",
    ),
    (
        "a :- b :- c.",
        "1:8-10: error: syntax error, unexpected :-, expecting : or \",\" or . or ;",
    ),
    (
        "a :- b | c.",
        "1:8-9: error: syntax error, unexpected |, expecting : or \",\" or . or ;",
    ),
    (
        "p(.",
        "1:3-4: error: syntax error, unexpected ., expecting ) or ;",
    ),
    (
        "p(1.",
        "1:4-5: error: syntax error, unexpected ., expecting ) or ;",
    ),
    ("p(a,).", "1:5-6: error: syntax error, unexpected )"),
    (
        "p(X) :- q(X,,).",
        "1:13-14: error: syntax error, unexpected \",\"",
    ),
    (
        "a :- not not not b.",
        "1:14-17: error: syntax error, unexpected not",
    ),
    (
        "#show #count.",
        "1:7-13: error: syntax error, unexpected #count",
    ),
    (
        "p(#true).",
        "1:3-8: error: syntax error, unexpected #true, expecting ) or ;",
    ),
    ("1.", "1:2-3: error: syntax error, unexpected ."),
    (
        "a :- 1 = 2 = .",
        "1:14-15: error: syntax error, unexpected .",
    ),
    (
        "p(0X1f).",
        "1:4-7: error: syntax error, unexpected <VARIABLE>, expecting ) or ;",
    ),
    (
        "p(007).",
        "1:4-5: error: syntax error, unexpected <NUMBER>, expecting ) or ;",
    ),
    ("a :- b", "2:1-2: error: syntax error, unexpected EOF"),
    (
        "{ a, b }.",
        "1:4-5: error: syntax error, unexpected \",\", expecting } or ;",
    ),
    (
        "#count { a }.",
        "1:12-13: error: syntax error, unexpected }, expecting :",
    ),
    (":- :- .", "1:4-6: error: syntax error, unexpected :-"),
    ("a :- b,.", "1:8-9: error: syntax error, unexpected ."),
    (
        "p((1 .",
        "1:6-7: error: syntax error, unexpected ., expecting )",
    ),
    (
        "p((1,2 .",
        "1:8-9: error: syntax error, unexpected ., expecting )",
    ),
    (
        "a :- b 1.",
        "1:8-9: error: syntax error, unexpected <NUMBER>",
    ),
    (
        "a :- X = 1 2.",
        "1:12-13: error: syntax error, unexpected <NUMBER>, expecting : or \",\" or . or ;",
    ),
    ("a :- b ).", "1:8-9: error: syntax error, unexpected )"),
    (
        "a :- X=1 ).",
        "1:10-11: error: syntax error, unexpected ), expecting : or \",\" or . or ;",
    ),
    (
        "a :- b(1) :- c.",
        "1:11-13: error: syntax error, unexpected :-, expecting : or \",\" or . or ;",
    ),
    (
        "a :- #true 1.",
        "1:12-13: error: syntax error, unexpected <NUMBER>, expecting : or \",\" or . or ;",
    ),
    (
        "a :- #count{} 1 2.",
        "1:17-18: error: syntax error, unexpected <NUMBER>, expecting \",\" or . or ;",
    ),
    (
        "a b.",
        "1:3-4: error: syntax error, unexpected <IDENTIFIER>",
    ),
    (
        "X = 1 b.",
        "1:7-8: error: syntax error, unexpected <IDENTIFIER>, expecting . or :-",
    ),
    (
        "#true b.",
        "1:7-8: error: syntax error, unexpected <IDENTIFIER>, expecting . or :-",
    ),
    (
        "#count a.",
        "1:8-9: error: syntax error, unexpected <IDENTIFIER>, expecting {",
    ),
    (
        "#count { a : b.",
        "1:15-16: error: syntax error, unexpected ., expecting } or ;",
    ),
    (
        "{ a 1 }.",
        "1:5-6: error: syntax error, unexpected <NUMBER>",
    ),
    (
        "#sum { 1 : a  1 }.",
        "1:15-16: error: syntax error, unexpected <NUMBER>",
    ),
    (
        "a :- b } c.",
        "1:8-9: error: syntax error, unexpected }, expecting : or \",\" or . or ;",
    ),
    (
        "a } c.",
        "1:3-4: error: syntax error, unexpected }, expecting . or :-",
    ),
    (
        "{ a } c }.",
        "1:9-10: error: syntax error, unexpected }, expecting . or :-",
    ),
    (
        "a :- b not c.",
        "1:8-11: error: syntax error, unexpected not",
    ),
    ("a :- b @ c.", "1:8-9: error: syntax error, unexpected @"),
    ("a :- b .. c.", "1:12-13: error: syntax error, unexpected ."),
    ("a :- b + c.", "1:11-12: error: syntax error, unexpected ."),
    (
        "p((,1)).",
        "1:5-6: error: syntax error, unexpected <NUMBER>, expecting )",
    ),
    (
        "p((a,,)).",
        "1:6-7: error: syntax error, unexpected \",\", expecting )",
    ),
    (
        "p(f(,)).",
        "1:5-6: error: syntax error, unexpected \",\", expecting ) or ;",
    ),
    ("(a).", "1:4-5: error: syntax error, unexpected ."),
    ("-(a).", "1:5-6: error: syntax error, unexpected ."),
    ("--a.", "1:4-5: error: syntax error, unexpected ."),
    ("#show a : .", "1:11-12: error: syntax error, unexpected ."),
    (
        "a :- (",
        "2:1-2: error: syntax error, unexpected EOF, expecting )",
    ),
    // Between bars stands one term per alternative; a `|` where a term is due opens a
    // nested absolute value.
    (
        "p(|1,2|).",
        "1:5-6: error: syntax error, unexpected \",\", expecting ; or |",
    ),
    ("p(||).", "1:5-6: error: syntax error, unexpected )"),
    (
        "p(|1||).",
        "1:6-7: error: syntax error, unexpected |, expecting ) or ;",
    ),
    (
        "a :- X = 3 $ 4.",
        "1:12-13: error: lexer error, unexpected $",
    ),
];

/// Our first error line for `program`, without the file name.
fn first_line(program: &str) -> String {
    let mut strings = Strings::new();
    let (sources, parse) = parse_str("t.lp", &format!("{program}\n"), &mut strings);
    let Some(d) = parse.diagnostics.iter().find(|d| d.is_error()) else {
        return "no error".to_string();
    };
    let plain = d.render_plain(&sources);
    let line = plain.lines().next().unwrap_or("");
    line.strip_prefix("t.lp:").unwrap_or(line).to_string()
}

#[test]
fn first_error_lines_match_clingo() {
    let mut mismatches = Vec::new();
    for (program, expected) in CLINGO {
        let ours = first_line(program);
        if ours != *expected {
            mismatches.push(format!(
                "{program:?}\n  clingo: {expected}\n  ours:   {ours}"
            ));
        }
    }
    assert!(
        mismatches.is_empty(),
        "{} of {} differ:\n{}",
        mismatches.len(),
        CLINGO.len(),
        mismatches.join("\n")
    );
}
