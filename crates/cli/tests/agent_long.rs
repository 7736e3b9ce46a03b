//! `aspire agent run` on a long run (past 1000 steps), as a user runs it: a summary
//! instead of the trace unless `--trace`, the goals counted, `--stats` with the
//! latency of the first and last reasoning steps and the memory; a short run's output
//! is the whole trace.

use std::path::PathBuf;
use std::process::Command;

/// A robot that gets a second goal late: most of its 1200 steps are idle.
const LONG: &str = r#"name = "Long"
domain = "robot"
max_steps = 1200
[world]
holds = ["loc(rob1,office)", "loc(book1,library)", "loc(book2,library)"]
[agent]
goal = ["loc(book1,kitchen)"]
told = ["-locked(library)"]
[[request]]
step = 1150
goal = ["loc(book2,kitchen)"]
"#;

fn scenario(name: &str, text: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aspire-long-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("a temporary directory");
    let f = d.join("s.toml");
    std::fs::write(&f, text).expect("written");
    f
}

fn aspire(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_aspire"))
        .args(args)
        .output()
        .expect("the aspire binary runs");
    (
        out.status.code().expect("the binary exits normally"),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_long_run_prints_a_summary_unless_trace() {
    let f = scenario("summary", LONG);
    let path = f.to_str().expect("a path");
    let (code, out, err) = aspire(&["agent", "run", "--stats", path]);
    assert_eq!(code, 0, "{err}");
    // Standard error is no terminal here: no progress line.
    assert!(err.is_empty(), "{err}");
    assert!(!out.contains("\nstep "), "{out}");
    assert!(out.starts_with("== Long\nresult: finished after "), "{out}");
    assert!(
        out.contains("goals: 2 requested, 2 selected, 2 ended, 2 reached"),
        "{out}"
    );
    assert!(out.contains("stats: "), "{out}");
    assert!(out.contains("peak memory"), "{out}");
    let (code, out, _) = aspire(&["agent", "run", "--trace", path]);
    assert_eq!(code, 0);
    assert!(
        out.contains("\nstep 1150 controller select(my_goal)\n"),
        "{out}"
    );
    assert!(out.contains("\nstep 1000 idle       wait\n"), "{out}");
    assert_eq!(out.matches("\nstep ").count() as u32, last_step(&out) + 1);
}

/// The `N` of `result: finished after N steps`.
fn last_step(out: &str) -> u32 {
    let rest = out.split("finished after ").nth(1).expect("a result line");
    rest.split(' ')
        .next()
        .and_then(|n| n.parse().ok())
        .expect("a number")
}

#[test]
fn a_short_run_with_goal_requests_prints_its_whole_trace() {
    let text = LONG
        .replace("max_steps = 1200", "max_steps = 60")
        .replace("step = 1150", "step = 30");
    let f = scenario("short", &text);
    let (code, out, _) = aspire(&["agent", "run", f.to_str().expect("a path")]);
    assert_eq!(code, 0);
    assert!(
        out.contains("\nstep 30 controller select(my_goal)\n"),
        "{out}"
    );
    assert!(
        out.contains("\ngoals: 2 requested, 2 selected, 2 ended, 2 reached\n"),
        "{out}"
    );
    let (_, json, _) = aspire(&["agent", "run", "--json", f.to_str().expect("a path")]);
    let goals = json
        .lines()
        .filter(|l| l.contains("\"type\":\"goal\""))
        .count();
    assert_eq!(goals, 2, "{json}");
    assert!(json.contains("\"actor\":\"idle\""), "{json}");
}
