//! `--time-limit` and Ctrl-C while grounding: the `aspire` binary stops and ends as
//! clingo 5.8.3 does (recorded with `clingo --time-limit=1` and SIGINT on the same
//! program): `UNKNOWN`, the summary with a `TIME LIMIT   : 1` or `INTERRUPTED  : 1`
//! line and `Models       : 0+`, `*** Info : (clingo): INTERRUPTED by signal!` on
//! standard error, exit code 1.
//!
//! The runs have a timeout inside the harness (the child is killed after it); no
//! duration is asserted.

use std::io::Read;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

const HUGE: &str = "p(1..2000). q(X,Y,Z) :- p(X), p(Y), p(Z).\n";

fn huge_file() -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("aspire-ground-limits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("the directory can be created");
    let path = dir.join("huge.lp");
    std::fs::write(&path, HUGE).expect("the program can be written");
    path
}

/// Waits for `child` at most `patience`; kills it after that. The exit code (`None`
/// when it had to be killed), standard output and standard error.
fn finish(mut child: Child, patience: Duration) -> (Option<i32>, String, String) {
    let start = Instant::now();
    let code = loop {
        if let Some(status) = child.try_wait().expect("the child can be waited for") {
            break status.code();
        }
        if start.elapsed() > patience {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut out = String::new();
    let mut err = String::new();
    if let Some(mut s) = child.stdout.take() {
        let _ = s.read_to_string(&mut out);
    }
    if let Some(mut s) = child.stderr.take() {
        let _ = s.read_to_string(&mut err);
    }
    (code, out, err)
}

fn assert_stopped(code: Option<i32>, out: &str, err: &str, line: &str) {
    assert_eq!(code, Some(1), "exit code\nstdout:\n{out}\nstderr:\n{err}");
    assert!(out.contains("\nUNKNOWN\n"), "{out}");
    assert!(out.contains(line), "{out}");
    assert!(out.contains("Models       : 0+"), "{out}");
    assert!(
        err.contains("*** Info : (aspire): INTERRUPTED by signal!"),
        "{err}"
    );
}

#[test]
fn the_time_limit_stops_grounding() {
    let Some(bin) = aspire_tests::aspire_binary() else {
        eprintln!("skipped: no built aspire binary (cargo build -p aspire-cli)");
        return;
    };
    let child = Command::new(bin)
        .arg("--time-limit=1")
        .arg(huge_file())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("aspire starts");
    let (code, out, err) = finish(child, Duration::from_secs(120));
    assert_stopped(code, &out, &err, "TIME LIMIT   : 1");
}

#[test]
fn sigint_stops_grounding() {
    let Some(bin) = aspire_tests::aspire_binary() else {
        eprintln!("skipped: no built aspire binary (cargo build -p aspire-cli)");
        return;
    };
    let child = Command::new(bin)
        .arg(huge_file())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("aspire starts");
    // Give it time to start grounding, then Ctrl-C.
    std::thread::sleep(Duration::from_millis(500));
    let sent = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .is_ok_and(|s| s.success());
    if !sent {
        eprintln!("skipped: `kill -INT` is not available here");
        let _ = finish(child, Duration::ZERO);
        return;
    }
    let (code, out, err) = finish(child, Duration::from_secs(120));
    assert_stopped(code, &out, &err, "INTERRUPTED  : 1");
}
