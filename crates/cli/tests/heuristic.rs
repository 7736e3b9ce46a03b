//! The domain heuristic (`--heuristic=Domain`, `#heuristic`, `--dom-mod`) against
//! clingo 5.8.3: every case of `tests/heuristic/cases.txt` is run with the `aspire`
//! binary and compared with what clingo's own main did (recorded in
//! `tests/heuristic/clingo.json` by `tests/heuristic/record.py`; clingo is not needed
//! here).
//!
//! - `first`: the first model as a set of atoms, the exit code and the warnings. The
//!   examples are made so that the heuristic decides the first model; another solver's
//!   order of the variables the heuristic leaves alone cannot change it.
//! - `models`: the set of all models, the exit code and the warnings (`init` and
//!   `factor` change the search, never the answer sets).
//!
//! Every case runs once more with `--verify` and all models: each model is checked by
//! the independent checkers of `aspire-verify`, whatever the heuristic made the search
//! do. A case runs with a timeout inside the harness.

use serde_json::Value;
use std::io::Read as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Runs the binary from the repository's root; (exit code, stdout, stderr).
fn run(args: &[String]) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_aspire"))
        .args(args)
        .current_dir(root())
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the aspire binary starts");
    let mut out = child.stdout.take().expect("piped");
    let mut err = child.stderr.take().expect("piped");
    let t_out = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = out.read_to_string(&mut s);
        s
    });
    let t_err = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = err.read_to_string(&mut s);
        s
    });
    let start = Instant::now();
    let code = loop {
        if let Some(s) = child.try_wait().expect("the child can be waited for") {
            break s.code().unwrap_or(-1);
        }
        if start.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            let _ = child.wait();
            break -1;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    (
        code,
        t_out.join().unwrap_or_default(),
        t_err.join().unwrap_or_default(),
    )
}

/// The models of a text output, in order, each as its sorted atoms.
fn models(stdout: &str) -> Vec<Vec<String>> {
    let lines: Vec<&str> = stdout.lines().collect();
    let mut out = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        if l.starts_with("Answer:")
            && let Some(m) = lines.get(i + 1)
        {
            let mut atoms: Vec<String> = m.split_whitespace().map(str::to_string).collect();
            atoms.sort();
            out.push(atoms);
        }
    }
    out
}

/// The warnings of standard error, with the program name masked.
fn warnings(stderr: &str) -> Vec<String> {
    stderr
        .lines()
        .filter(|l| l.starts_with("*** Warn"))
        .map(|l| {
            l.replace("(clingo)", "(NAME)")
                .replace("(aspire)", "(NAME)")
        })
        .collect()
}

fn strings(v: &Value) -> Vec<String> {
    v.as_array()
        .map(|a| {
            a.iter()
                .filter_map(|x| x.as_str().map(str::to_string))
                .collect()
        })
        .unwrap_or_default()
}

fn recorded() -> Vec<Value> {
    let path = root().join("tests/heuristic/clingo.json");
    let text = std::fs::read_to_string(&path).expect("tests/heuristic/clingo.json is readable");
    let v: Value = serde_json::from_str(&text).expect("clingo.json is JSON");
    v.as_array().expect("a list of cases").clone()
}

#[test]
fn heuristic_cases_match_clingo() {
    let cases = recorded();
    assert!(cases.len() >= 30, "the recorded cases are there");
    let mut failures = Vec::new();
    for case in &cases {
        let name = case["name"].as_str().unwrap_or("?");
        let args = strings(&case["args"]);
        let (code, stdout, stderr) = run(&args);
        let found = models(&stdout);
        let want_code = case["code"].as_i64().unwrap_or(-2) as i32;
        if code != want_code {
            failures.push(format!(
                "{name}: exit code {code}, clingo {want_code}\n{stderr}"
            ));
        }
        let want_warn: Vec<String> = strings(&case["warnings"])
            .iter()
            .map(|l| l.replace("(clingo)", "(NAME)"))
            .collect();
        if warnings(&stderr) != want_warn {
            failures.push(format!(
                "{name}: warnings {:?}, clingo {want_warn:?}",
                warnings(&stderr)
            ));
        }
        match case["compare"].as_str() {
            Some("first") => {
                let want = case["first"].as_array().map(|_| strings(&case["first"]));
                if found.first().cloned() != want {
                    failures.push(format!(
                        "{name}: first model {:?}, clingo {want:?}",
                        found.first()
                    ));
                }
            }
            Some("models") => {
                let mut got = found.clone();
                got.sort();
                let want: Vec<Vec<String>> = case["models"]
                    .as_array()
                    .map(|ms| ms.iter().map(strings).collect())
                    .unwrap_or_default();
                if got != want {
                    failures.push(format!(
                        "{name}: {} models, clingo {}; first differences: {:?} / {:?}",
                        got.len(),
                        want.len(),
                        got.iter().find(|m| !want.contains(m)),
                        want.iter().find(|m| !got.contains(m)),
                    ));
                }
            }
            other => failures.push(format!("{name}: unknown compare mode {other:?}")),
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases differ from clingo:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

#[test]
fn every_model_under_the_domain_heuristic_verifies() {
    let mut failures = Vec::new();
    let mut checked = 0;
    for case in recorded() {
        let name = case["name"].as_str().unwrap_or("?").to_string();
        let mut args = strings(&case["args"]);
        args.retain(|a| a != "0");
        args.insert(0, "0".to_string());
        args.insert(0, "--verify".to_string());
        let (code, _, stderr) = run(&args);
        if ![10, 20, 30].contains(&code) || stderr.contains("ERROR") {
            failures.push(format!("{name}: exit code {code}\n{stderr}"));
        }
        if stderr.contains("models checked") {
            checked += 1;
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(checked >= 30, "only {checked} runs reported checked models");
}

#[test]
fn factor_changes_the_search_not_the_answer() {
    let stats = |domain: bool| {
        let mut args = vec!["--stats".to_string(), "tests/heuristic/factor.lp".into()];
        if domain {
            args.insert(0, "--heuristic=Domain".into());
        }
        let (code, stdout, _) = run(&args);
        let line = |key: &str| {
            stdout
                .lines()
                .find(|l| l.starts_with(key))
                .map(str::to_string)
                .unwrap_or_default()
        };
        // The first number of a statistics line (`Choices : 696 (Domain: 59)`).
        let number = |l: &str| {
            l.split(':')
                .nth(1)
                .and_then(|v| v.split_whitespace().next())
                .and_then(|n| n.parse::<u64>().ok())
        };
        let choices = line("Choices");
        (
            code,
            number(&choices),
            number(&line("Conflicts")),
            choices.contains("(Domain: "),
        )
    };
    let (plain, domain) = (stats(false), stats(true));
    assert_eq!((plain.0, domain.0), (20, 20), "unsatisfiable either way");
    assert!(
        plain.1.is_some() && domain.1.is_some(),
        "choices are printed"
    );
    assert!(
        domain.3 && !plain.3,
        "domain choices are counted with Domain only"
    );
    assert_ne!(
        (plain.1, plain.2),
        (domain.1, domain.2),
        "the factor changes the search"
    );
}
