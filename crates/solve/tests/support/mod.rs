//! Helpers of the differential tests: clingo as grounder and reference, and our solver
//! on the aspif it produces. Every helper returns `None` (and the caller skips with a
//! printed reason) when clingo or the shared folder is missing.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use aspire_program::{GroundProgram, SymbolTable, aspif};
use aspire_solve::{Model, SolveConfig, SolveSummary, Solver};

/// The shared folder, if present.
pub fn shared_dir() -> Option<PathBuf> {
    // `ASPIRE_SHARED` names the place as for `.ci/run` and the other tests.
    let p = std::env::var_os("ASPIRE_SHARED")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared"));
    if p.is_dir() {
        Some(p)
    } else {
        eprintln!("skipped: {} is absent", p.display());
        None
    }
}

/// Whether `python3 -m clingo` works.
pub fn have_clingo() -> bool {
    let ok = Command::new("python3")
        .args(["-c", "import clingo"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !ok {
        eprintln!("skipped: the clingo Python module is not available");
    }
    ok
}

/// One reference answer.
#[derive(Debug, Clone)]
pub struct Reference {
    pub file: String,
    pub aspif: Option<String>,
    pub models: Vec<Vec<String>>,
    pub costs: Option<Vec<i64>>,
    pub exhausted: bool,
}

/// Asks clingo for the aspif and the answer of each `(file, mode, args)`.
pub fn references(jobs: &[(String, &str, Vec<String>)]) -> Vec<Reference> {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/support/clingo_ref.py");
    let mut child = Command::new("python3")
        .arg(script)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("python3 runs");
    {
        let mut stdin = child.stdin.take().expect("stdin is piped");
        for (f, m, a) in jobs {
            let mut line = format!("{f}\t{m}");
            for x in a {
                line.push('\t');
                line.push_str(x);
            }
            writeln!(stdin, "{line}").expect("writing to the reference script");
        }
    }
    let out = child.wait_with_output().expect("reference script finishes");
    let text = String::from_utf8_lossy(&out.stdout);
    text.lines()
        .map(|l| {
            let v: serde_json::Value = serde_json::from_str(l).expect("reference output is JSON");
            Reference {
                file: v["file"].as_str().unwrap_or("").to_string(),
                aspif: v["aspif"].as_str().map(str::to_string),
                models: v["models"]
                    .as_array()
                    .map(|ms| {
                        ms.iter()
                            .map(|m| {
                                m.as_array()
                                    .expect("a model is a list")
                                    .iter()
                                    .map(|s| s.as_str().unwrap_or("").to_string())
                                    .collect()
                            })
                            .collect()
                    })
                    .unwrap_or_default(),
                costs: v["costs"]
                    .as_array()
                    .map(|c| c.iter().map(|x| x.as_i64().unwrap_or(0)).collect()),
                exhausted: v["exhausted"].as_bool().unwrap_or(true),
            }
        })
        .collect()
}

/// Reads aspif text into one program (the steps are merged for single-shot tests).
pub fn read_aspif(text: &str) -> Option<(GroundProgram, SymbolTable)> {
    let mut symbols = SymbolTable::new();
    let a = aspif::read_str(text, &mut symbols).ok()?;
    if a.steps.len() != 1 {
        return None;
    }
    Some((a.steps.into_iter().next().expect("one step"), symbols))
}

/// The shown symbols of a model, sorted.
pub fn shown(p: &GroundProgram, symbols: &SymbolTable, m: &Model) -> Vec<String> {
    let mut out: Vec<String> = p
        .outputs
        .iter()
        .filter(|o| {
            o.condition
                .iter()
                .all(|&l| m.contains(l.atom()) == l.is_positive())
        })
        .map(|o| symbols.to_string(o.symbol))
        .collect();
    out.sort();
    out.dedup();
    out
}

/// Solves `p` with `config` and returns the shown-symbol sets of all reported models.
pub fn solve_all(
    p: &GroundProgram,
    symbols: &SymbolTable,
    config: &SolveConfig,
) -> (Vec<Vec<String>>, Vec<Model>, SolveSummary) {
    let mut s = Solver::new(p, config).expect("clingo's aspif is a valid program");
    let mut shown_sets = Vec::new();
    let mut models = Vec::new();
    let summary = s.solve(&[], &mut |m| {
        shown_sets.push(shown(p, symbols, m));
        models.push(m.clone());
        models.len() < 5000
    });
    (shown_sets, models, summary)
}
