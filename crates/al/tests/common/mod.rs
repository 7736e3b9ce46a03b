//! Helpers shared by the AL tests: compile AL text, render diagnostics, and solve the
//! translated programs with an external engine.
//!
//! # Engines
//! The translated programs are solved by a command-line engine with clingo's text
//! output: aspire's own binary by default ([`Backend::Aspire`], the path in `$ASPIRE_BIN`,
//! else `$CARGO_TARGET_DIR/release/aspire` or `…/debug/aspire`; `cargo test --workspace`
//! builds it, because `crates/cli` has integration tests), or `python3 -m clingo`
//! ([`Backend::Clingo`]), which the agreement tests use beside it. The default is the one
//! line [`BACKEND`]; `AL_TEST_BACKEND=clingo` switches one run. When the chosen engine is not installed, a test prints why
//! and returns without checking (the standard rules: tests that need external tools
//! skip with a reason).
//!
//! CR-rules (`name: h :+ b. [w@p]`) are not clingo syntax; [`cr_to_clingo`] rewrites
//! them the way DESIGN.md §6 describes (`{appl(name)} :- b. h :- appl(name).` plus a
//! `#minimize` at the rule's priority), on the parsed tree of aspire's own parser.

#![allow(dead_code)]

use aspire_base::{SourceMap, Strings};
use aspire_syntax::ast::*;
use std::io::Write as _;
use std::process::{Command, Stdio};

/// The engines the tests can use.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Backend {
    /// `python3 -m clingo`.
    Clingo,
    /// aspire's `aspire` binary.
    Aspire,
}

/// The engine the solving tests use.
pub const BACKEND: Backend = Backend::Aspire;

/// [`BACKEND`], unless `AL_TEST_BACKEND=aspire` or `=clingo` says otherwise for one run.
pub fn backend() -> Backend {
    match std::env::var("AL_TEST_BACKEND").as_deref() {
        Ok("aspire") => Backend::Aspire,
        Ok("clingo") => Backend::Clingo,
        _ => BACKEND,
    }
}

/// Compiles AL texts (named files) with `options`; returns the printed program, or the
/// rendered diagnostics as the error.
pub fn compile(
    files: &[(&str, &str)],
    options: &aspire_al::Options,
) -> Result<(String, String), String> {
    let mut sources = SourceMap::new();
    let ids: Vec<_> = files.iter().map(|(n, t)| sources.add(*n, *t)).collect();
    let mut strings = Strings::new();
    match aspire_al::compile_with(&sources, &ids, &mut strings, options) {
        Ok(t) => Ok((
            aspire_syntax::print::program_to_string(&t.program, &strings),
            t.warnings.render(&sources),
        )),
        Err(d) => Err(d.render(&sources)),
    }
}

/// The robot domain and the TI library, translated without a horizon.
pub fn robot_with_ti(extra: &[(&str, &str)]) -> String {
    let mut files = vec![
        ("domain/robot.al", aspire_al::ROBOT_AL),
        (aspire_al::TI_NAME, aspire_al::TI_AL),
    ];
    files.extend_from_slice(extra);
    compile(&files, &aspire_al::Options { horizon: None })
        .expect("the robot and TI compile")
        .0
}

/// Rewrites every CR-rule of an ASP text into clingo's language (see the module docs).
pub fn cr_to_clingo(text: &str) -> String {
    let mut strings = Strings::new();
    let (sources, parse) = aspire_syntax::parse_str("aia.lp", text, &mut strings);
    assert!(
        !parse.diagnostics.has_errors(),
        "{}",
        parse.diagnostics.render(&sources)
    );
    let appl = strings.intern("appl");
    let mut out = Program::default();
    for st in parse.program.statements {
        let StatementKind::CrRule(cr) = &st.kind else {
            out.statements.push(st);
            continue;
        };
        let span = cr.span;
        let name = cr.name.clone().expect("the AIA CR-rules are named");
        let appl_atom = Atom {
            span,
            negated: false,
            name: appl,
            args: vec![name.clone()],
            pool: vec![],
        };
        let lit = |a: &Atom| Literal {
            span,
            sign: Sign::Pos,
            kind: LiteralKind::Atom(a.clone()),
        };
        // { appl(name) } :- body.
        let choice = SetAggregate {
            span,
            sign: Sign::Pos,
            left: None,
            elements: vec![ConditionalLiteral {
                span,
                literal: lit(&appl_atom),
                condition: vec![],
            }],
            right: None,
        };
        let rule = |head, body| Statement {
            span,
            kind: StatementKind::Rule(Rule { span, head, body }),
        };
        out.statements
            .push(rule(Head::Choice(Box::new(choice)), cr.body.clone()));
        // head :- appl(name).
        out.statements.push(rule(
            cr.head.clone(),
            vec![BodyLiteral::Literal(lit(&appl_atom))],
        ));
        // #minimize { w@p, name : appl(name) }.
        let one = Term {
            span,
            kind: TermKind::Int(1),
        };
        let element = OptimizeElement {
            span,
            weight: cr.weight.clone().unwrap_or(one),
            priority: cr.priority.clone(),
            terms: vec![name],
            condition: vec![lit(&appl_atom)],
        };
        let opt = Optimize {
            span,
            maximize: false,
            elements: vec![element],
        };
        out.statements.push(Statement {
            span,
            kind: StatementKind::Optimize(opt),
        });
    }
    aspire_syntax::print::program_to_string(&out, &strings)
}

/// The outcome of a solver run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Solved {
    /// The answer sets printed, in order (for optimisation, the last is the optimum).
    pub models: Vec<Vec<String>>,
    /// The cost vector of the last model, if there is optimisation.
    pub costs: Option<Vec<i64>>,
    /// The summary word: `SATISFIABLE`, `UNSATISFIABLE`, `OPTIMUM FOUND`.
    pub result: String,
}

impl Solved {
    /// The last (for optimisation: optimal) model, sorted.
    pub fn best(&self) -> Option<Vec<String>> {
        self.models.last().map(|m| {
            let mut m = m.clone();
            m.sort();
            m
        })
    }
}

/// The command line of an engine, or why it is not available.
fn engine_command(backend: Backend) -> Result<Command, String> {
    match backend {
        Backend::Clingo => {
            let ok = Command::new("python3")
                .args(["-c", "import clingo"])
                .stdout(Stdio::null())
                .stderr(Stdio::null())
                .status()
                .is_ok_and(|s| s.success());
            if !ok {
                return Err("python3 with the clingo module is not installed".into());
            }
            let mut c = Command::new("python3");
            c.args(["-m", "clingo"]);
            Ok(c)
        }
        Backend::Aspire => {
            let mut candidates = Vec::new();
            if let Ok(p) = std::env::var("ASPIRE_BIN") {
                candidates.push(std::path::PathBuf::from(p));
            }
            let target = std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| {
                concat!(env!("CARGO_MANIFEST_DIR"), "/../../target").to_string()
            });
            candidates.push(std::path::Path::new(&target).join("release/aspire"));
            candidates.push(std::path::Path::new(&target).join("debug/aspire"));
            match candidates.into_iter().find(|p| p.is_file()) {
                Some(p) => Ok(Command::new(p)),
                None => Err(
                    "the aspire binary is not built (set ASPIRE_BIN or build crates/cli)".into(),
                ),
            }
        }
    }
}

/// Solves `program` with the engine of [`BACKEND`] and extra arguments. `None` (after
/// printing the reason) when the engine is not available.
pub fn solve(program: &str, args: &[&str]) -> Option<Solved> {
    solve_with(backend(), program, args)
}

/// Solves `program` with the given engine; see [`solve`].
pub fn solve_with(backend: Backend, program: &str, args: &[&str]) -> Option<Solved> {
    let mut cmd = match engine_command(backend) {
        Ok(c) => c,
        Err(why) => {
            eprintln!("skipped: {why}");
            return None;
        }
    };
    let mut child = cmd
        .args(args)
        .arg("-")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the engine starts");
    child
        .stdin
        .take()
        .expect("stdin is piped")
        .write_all(program.as_bytes())
        .expect("the program is written");
    let out = child.wait_with_output().expect("the engine finishes");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !stderr.contains("error"),
        "the engine reported an error:\n{stderr}"
    );
    Some(parse_output(&stdout))
}

/// Parses clingo's text output.
fn parse_output(text: &str) -> Solved {
    let mut models = Vec::new();
    let mut costs = None;
    let mut result = String::new();
    let mut lines = text.lines();
    while let Some(line) = lines.next() {
        if line.starts_with("Answer:") {
            let atoms = lines.next().unwrap_or("");
            models.push(atoms.split_whitespace().map(str::to_string).collect());
        } else if let Some(rest) = line.strip_prefix("Optimization:") {
            costs = Some(
                rest.split_whitespace()
                    .filter_map(|c| c.parse().ok())
                    .collect(),
            );
        } else if matches!(
            line,
            "SATISFIABLE" | "UNSATISFIABLE" | "OPTIMUM FOUND" | "UNKNOWN"
        ) {
            result = line.to_string();
        }
    }
    Solved {
        models,
        costs,
        result,
    }
}
