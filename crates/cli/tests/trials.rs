//! `aspire agent trials` and `aspire agent run --controller=tp` as a user runs them:
//! the table on standard output, the CSV and SVG files, no progress bar in a pipe, and
//! clingo's exit codes for a bad specification (65) or command line (1).

mod common;

use common::run;
use std::path::PathBuf;

const SPEC: &str = r#"name = "tiny"
domain = "robot"
goal = ["loc(book1,kitchen)"]
controllers = ["tp", "ati"]
[initial]
choose = [["loc(rob1,office)"], ["loc(book1,library)", "loc(book1,office)"]]
[[scenario]]
name = "quiet"
"#;

/// A fresh directory for one test's files.
fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aspire-trials-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("a temporary directory");
    d
}

#[test]
fn trials_print_the_table_and_write_csv_and_svg() {
    let d = dir("files");
    let spec = d.join("tiny.toml");
    std::fs::write(&spec, SPEC).unwrap();
    let csv = d.join("out.csv");
    let svg = d.join("out.svg");
    let args = [
        "agent",
        "trials",
        "--jobs=2",
        "--csv",
        csv.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
        spec.to_str().unwrap(),
    ];
    let (code, out, err) = run(&args, "");
    assert_eq!(code, 0, "{out}\n{err}");
    assert!(
        out.starts_with("== tiny; ratios tp/ati averaged over the pairs\n"),
        "{out}"
    );
    assert!(out.contains("\nquiet "), "{out}");
    assert!(!err.contains('\r'), "no progress bar in a pipe: {err:?}");
    assert!(err.contains("4 runs on 2 threads"), "{err}");
    let rows = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(rows.lines().count(), 5, "{rows}");
    // The planner's calls: a diagnosis, then the horizons 3 (too short for its four
    // actions) and 6.
    assert!(
        rows.lines()
            .nth(1)
            .unwrap()
            .starts_with("quiet,0,tp,true,1,3,"),
        "{rows}"
    );
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg "));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_bad_specification_exits_65_and_a_missing_one_1() {
    let d = dir("bad");
    let spec = d.join("bad.toml");
    std::fs::write(&spec, SPEC.replace("\"tp\", \"ati\"", "\"tp\", \"tp\"")).unwrap();
    let (code, _, err) = run(&["agent", "trials", spec.to_str().unwrap()], "");
    assert_eq!(code, 65, "{err}");
    assert!(
        err.contains("bad.toml:4:23-25: error: controller 'tp' is named twice"),
        "{err}"
    );
    let (code, _, err) = run(&["agent", "trials"], "");
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("usage: aspire agent trials"), "{err}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn agent_run_takes_the_planner() {
    let (code, out, err) = run(&["agent", "run", "--controller=tp"], "");
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("note       its plan is done: the planner stops"),
        "{out}"
    );
    assert!(
        !out.contains("start(1)"),
        "the planner starts no activity: {out}"
    );
}
