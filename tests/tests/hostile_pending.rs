//! Hostile input whose fixes are on other branches: these tests assert the behaviour
//! the fix must have, and fail until it is merged. They are kept apart from
//! `hostile.rs` so that suite stays green meanwhile; after the merges they move there.
//!
//! | test | fixed on |
//! | --- | --- |
//! | `sigterm_keeps_the_summary_and_the_json` | cli-dropin |
//! | `json_stops_on_a_closed_stdout` | cli-dropin |
//! | `a_closed_stderr_does_not_panic` | cli-dropin |
//! | `grounding_stops_at_the_time_limit` | trust-ground |
//! | `grounding_stops_on_ctrl_c` | trust-ground |
//! | `the_world_without_a_next_state_keeps_the_trace` | redesign-ea |

#[path = "../hostile/harness.rs"]
mod harness;

use harness::{PROMPT, binary, data, run, run_sh, run_with, scratch, signal, write};
use std::io::Read;
use std::process::{Command, Stdio};
use std::time::Duration;

/// A program with 2^40 models: enumerating them never ends on its own.
const ENDLESS: &str = "{ p(1..40) }.\n";

/// Waits a moment for a run to get going (long enough to print, short in a test).
fn settle() {
    std::thread::sleep(Duration::from_millis(1500));
}

/// SIGTERM is handled like Ctrl-C: clingo prints its summary, and in JSON mode a
/// complete JSON document, and exits with the interrupted bit set.
#[test]
fn sigterm_keeps_the_summary_and_the_json() {
    let Some(bin) = binary() else { return };
    let dir = scratch("sigterm");
    let f = write(&dir, "endless.lp", ENDLESS);
    let path = f.to_str().unwrap();
    let r = run_with(&bin, &["-n", "0", path], PROMPT, |c| {
        settle();
        signal(c, "TERM");
    });
    assert!(!r.timed_out);
    assert_eq!(r.code.map(|c| c & 1), Some(1), "{}", r.stderr_head());
    assert!(r.stdout.contains("Models       :"), "{:.300}", r.stdout);
    let r = run_with(&bin, &["-n", "0", "--outf=2", path], PROMPT, |c| {
        settle();
        signal(c, "TERM");
    });
    assert!(!r.timed_out);
    let json: Result<serde_json::Value, _> = serde_json::from_str(&r.stdout);
    let json = json.expect("valid JSON after SIGTERM");
    assert!(json.get("Result").is_some(), "{json}");
}

/// With `--outf=2` the models are streamed, and a closed standard output stops the
/// search (clingo stops on the broken pipe).
#[test]
fn json_stops_on_a_closed_stdout() {
    let Some(bin) = binary() else { return };
    let dir = scratch("pipe");
    let f = write(&dir, "endless.lp", ENDLESS);
    let mut child = Command::new(&bin)
        .args(["-n", "0", "--outf=2", f.to_str().unwrap()])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawning aspire");
    // Read a little of the stream, then close it (on a thread: a run that streams
    // nothing would block the read until it is killed).
    let out = child.stdout.take();
    let reader = std::thread::spawn(move || {
        let mut first = [0u8; 1000];
        out.map(|mut out| out.read(&mut first).unwrap_or(0))
            .unwrap_or(0)
    });
    let stopped = wait_or_kill(&mut child, Duration::from_secs(60));
    let streamed = reader.join().unwrap_or(0) > 0;
    assert!(streamed, "no JSON was streamed while solving");
    assert!(stopped, "the search went on after its reader left");
}

/// A closed standard error (its reader gone) while a message is printed is not a
/// panic (exit 101): the message is lost, the run goes on.
#[test]
fn a_closed_stderr_does_not_panic() {
    let Some(bin) = binary() else { return };
    let dir = scratch("stderr");
    let f = write(&dir, "warn.lp", "p :- q.\n");
    let mut child = Command::new(&bin)
        .arg(f.to_str().unwrap())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawning aspire");
    drop(child.stderr.take());
    assert!(wait_or_kill(&mut child, PROMPT));
    let status = child.wait().expect("the exit status");
    assert_eq!(status.code(), Some(30));
}

/// Waits for `child` up to `limit`; kills it and returns `false` at the limit.
fn wait_or_kill(child: &mut std::process::Child, limit: Duration) -> bool {
    let start = std::time::Instant::now();
    while start.elapsed() < limit {
        if let Ok(Some(_)) = child.try_wait() {
            return true;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let _ = child.kill();
    let _ = child.wait();
    false
}

/// `--time-limit` holds while grounding: clingo stops at the limit and says so.
#[test]
fn grounding_stops_at_the_time_limit() {
    let Some(bin) = binary() else { return };
    let dir = scratch("ground-limit");
    let f = write(
        &dir,
        "cube.lp",
        "p(1..2000).\nq(X,Y,Z) :- p(X), p(Y), p(Z).\n",
    );
    let r = run_sh(
        &bin,
        &format!(
            "ulimit -v 4000000; exec \"$ASPIRE\" --time-limit=1 {}",
            f.display()
        ),
        Duration::from_secs(60),
    );
    assert!(!r.timed_out, "grounding went on past the time limit");
    assert!(
        r.stdout.contains("TIME LIMIT") || r.stderr.contains("TIME LIMIT"),
        "{}\n{}",
        r.stdout,
        r.stderr_head()
    );
    r.assert_no_crash();
}

/// Ctrl-C holds while grounding: clingo stops and prints `INTERRUPTED`.
#[test]
fn grounding_stops_on_ctrl_c() {
    let Some(bin) = binary() else { return };
    let dir = scratch("ground-int");
    let f = write(
        &dir,
        "cube.lp",
        "p(1..2000).\nq(X,Y,Z) :- p(X), p(Y), p(Z).\n",
    );
    let r = run_with(&bin, &[f.to_str().unwrap()], Duration::from_secs(60), |c| {
        settle();
        signal(c, "INT");
    });
    assert!(!r.timed_out, "grounding went on after SIGINT");
    assert!(
        r.stdout.contains("INTERRUPTED") || r.stderr.contains("INTERRUPTED"),
        "{}\n{}",
        r.stdout,
        r.stderr_head()
    );
}

/// An exogenous move of book1 at the step of the robot's pickup leaves the world
/// without a next state: the trace so far is printed, and the error names the step and
/// the actions.
#[test]
fn the_world_without_a_next_state_keeps_the_trace() {
    let Some(bin) = binary() else { return };
    let s = data("book-moved-during-pickup.toml");
    let r = run(&bin, &["agent", "run", s.to_str().unwrap()], None, PROMPT);
    assert!(!r.timed_out);
    r.assert_no_crash();
    assert!(
        r.stdout.contains("step 1  agent      start(1)"),
        "{}",
        r.stdout
    );
    for needle in ["step 4", "pickup(rob1,book1)", "exo_move(book1,office)"] {
        assert!(
            r.stdout.contains(needle) || r.stderr.contains(needle),
            "{needle} not named:\n{}\n{}",
            r.stdout,
            r.stderr_head()
        );
    }
}
