//! Signals, closed pipes and long outputs: nothing is lost, nothing hangs, nothing
//! crashes.
//!
//! - SIGTERM stops the search as SIGINT does (clingo's handling of both): the summary
//!   is printed, a JSON document is complete, the exit code has the interrupt bit.
//! - `-n 0 --outf=2` writes each witness when it is found: the output of a program with
//!   2^30 models grows while the process's memory stays small.
//! - A closed standard output stops the search (JSON and text): the process exits
//!   promptly with 141, as a shell reports clingo killed by SIGPIPE.
//! - A closed standard error does not crash a run that prints a warning.
//!
//! Every wait has a timeout inside the harness; a hung process is a failure.

use std::io::{Read as _, Write as _};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// A program with 2^30 answer sets.
const MANY: &str = "{ p(1..30) }.";

/// An unsatisfiable program no CDCL solver refutes in seconds.
const HARD: &str =
    "p(1..13). h(1..12). 1 { in(P,H) : h(H) } 1 :- p(P). :- in(P1,H), in(P2,H), P1 < P2.";

fn spawn(args: &[&str], program: &str) -> Child {
    let mut child = Command::new(env!("CARGO_BIN_EXE_aspire"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the aspire binary starts");
    child
        .stdin
        .take()
        .expect("piped")
        .write_all(program.as_bytes())
        .expect("the program is written");
    child
}

/// Waits for `child` at most `limit`; `None` if it is still running (then killed).
fn wait(child: &mut Child, limit: Duration) -> Option<i32> {
    let start = Instant::now();
    loop {
        if let Some(s) = child.try_wait().expect("the child can be waited for") {
            return Some(s.code().unwrap_or(-1));
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

fn terminate(child: &Child) {
    let ok = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .is_ok_and(|s| s.success());
    assert!(ok, "kill -TERM works");
}

/// Standard output read on a thread as it comes: the bytes so far, and the count.
struct Reader {
    bytes: std::sync::Arc<std::sync::Mutex<Vec<u8>>>,
    /// The total read, without keeping the bytes (for long outputs).
    count: std::sync::Arc<std::sync::atomic::AtomicUsize>,
    thread: std::thread::JoinHandle<()>,
}

impl Reader {
    /// Reads `child`'s standard output, keeping the bytes if `keep`; when `stop_after`
    /// bytes came, closes the pipe.
    fn new(child: &mut Child, keep: bool, stop_after: Option<usize>) -> Reader {
        use std::sync::atomic::Ordering;
        let mut out = child.stdout.take().expect("piped");
        let bytes = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
        let count = std::sync::Arc::new(std::sync::atomic::AtomicUsize::new(0));
        let (b, c) = (bytes.clone(), count.clone());
        let thread = std::thread::spawn(move || {
            let mut buf = vec![0u8; 1 << 16];
            loop {
                let n = match out.read(&mut buf) {
                    Ok(0) | Err(_) => return,
                    Ok(n) => n,
                };
                if keep && let Ok(mut v) = b.lock() {
                    v.extend_from_slice(&buf[..n]);
                }
                let total = c.fetch_add(n, Ordering::SeqCst) + n;
                if stop_after.is_some_and(|s| total >= s) {
                    return;
                }
            }
        });
        Reader {
            bytes,
            count,
            thread,
        }
    }

    /// Waits until `n` bytes came; `false` after `limit`.
    fn wait_for(&self, n: usize, limit: Duration) -> bool {
        let start = Instant::now();
        while self.count.load(std::sync::atomic::Ordering::SeqCst) < n {
            if start.elapsed() > limit {
                return false;
            }
            std::thread::sleep(Duration::from_millis(2));
        }
        true
    }

    fn text(self) -> String {
        let _ = self.thread.join();
        let v = self.bytes.lock().map(|v| v.clone()).unwrap_or_default();
        String::from_utf8(v).expect("UTF-8")
    }
}

fn read_all(child: &mut Child) -> (String, String) {
    let mut out = String::new();
    let mut err = String::new();
    if let Some(mut o) = child.stdout.take() {
        let _ = o.read_to_string(&mut out);
    }
    if let Some(mut e) = child.stderr.take() {
        let _ = e.read_to_string(&mut err);
    }
    (out, err)
}

#[test]
fn sigterm_prints_the_summary_and_a_complete_json_document() {
    for json in [false, true] {
        let args: &[&str] = if json { &["--outf=2"] } else { &[] };
        let mut child = spawn(args, HARD);
        std::thread::sleep(Duration::from_millis(700));
        terminate(&child);
        let code = wait(&mut child, Duration::from_secs(20));
        let (out, err) = read_all(&mut child);
        assert_eq!(
            code,
            Some(1),
            "interrupted without a model: exit 1\n{out}{err}"
        );
        assert!(err.contains("INTERRUPTED by signal!"), "{err}");
        if json {
            let v: serde_json::Value =
                serde_json::from_str(&out).unwrap_or_else(|e| panic!("valid JSON ({e}): {out}"));
            assert_eq!(v["Result"], "UNKNOWN");
            assert_eq!(v["INTERRUPTED"], 1);
            assert_eq!(v["Models"]["More"], "yes");
        } else {
            assert!(
                out.contains("\nUNKNOWN\n\nINTERRUPTED  : 1\nModels       : 0+\n"),
                "{out}"
            );
        }
    }
}

#[test]
fn sigterm_after_models_keeps_them() {
    let mut child = spawn(&["0", "--outf=2"], MANY);
    let reader = Reader::new(&mut child, true, None);
    let streamed = reader.wait_for(100_000, Duration::from_secs(20));
    terminate(&child);
    let code = wait(&mut child, Duration::from_secs(20));
    assert!(streamed, "witnesses are written as they are found");
    assert_eq!(code, Some(11), "models found and interrupted: 10 | 1");
    let text = reader.text();
    let v: serde_json::Value = serde_json::from_str(&text).expect("a complete JSON document");
    let n = v["Call"][0]["Witnesses"].as_array().map_or(0, Vec::len) as u64;
    assert!(n > 1000, "the witnesses found so far are kept: {n}");
    assert_eq!(v["Models"]["Number"].as_u64(), Some(n));
}

/// The resident memory of a running process in kB (Linux).
fn rss_kb(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

#[test]
fn json_enumeration_streams_in_constant_memory() {
    let mut child = spawn(&["0", "--outf=2"], MANY);
    let pid = child.id();
    let reader = Reader::new(&mut child, false, None);
    let mut peak = 0;
    // 60 MB of JSON are about 200,000 witnesses; accumulating them (the old way) took
    // several hundred megabytes.
    let start = Instant::now();
    let mut read = 0;
    while read < 60_000_000 && start.elapsed() < Duration::from_secs(60) {
        if let Some(kb) = rss_kb(pid) {
            peak = peak.max(kb);
        }
        read = reader.count.load(std::sync::atomic::Ordering::SeqCst);
        std::thread::sleep(Duration::from_millis(10));
    }
    let _ = child.kill();
    let _ = child.wait();
    let _ = reader.thread.join();
    assert!(
        read >= 60_000_000,
        "the witnesses are written as they are found: {read} bytes"
    );
    if peak == 0 {
        eprintln!("skipping the memory check: /proc/{pid}/status is not readable here");
        return;
    }
    assert!(
        peak < 100_000,
        "resident memory stays small: {peak} kB after {read} bytes"
    );
}

#[test]
fn a_closed_stdout_stops_the_search() {
    for args in [&["0", "--outf=2"][..], &["0"][..]] {
        let mut child = spawn(args, MANY);
        // The reader closes the pipe after the first 4 kB.
        let reader = Reader::new(&mut child, false, Some(4096));
        let code = wait(&mut child, Duration::from_secs(20));
        let _ = reader.thread.join();
        assert_eq!(code, Some(141), "{args:?}: stops when nobody reads");
    }
}

#[test]
fn a_closed_stderr_is_ignored() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_aspire"))
        .args(["0", "-"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the aspire binary starts");
    // Close the reading end of standard error before anything is written to it.
    drop(child.stderr.take());
    child
        .stdin
        .take()
        .expect("piped")
        .write_all(b"a :- b. c. {d}.")
        .expect("the program is written");
    let code = wait(&mut child, Duration::from_secs(20));
    let (out, _) = read_all(&mut child);
    assert_eq!(
        code,
        Some(30),
        "the warning about b is lost, the run is not\n{out}"
    );
    assert!(out.contains("\nSATISFIABLE\n"), "{out}");
}
