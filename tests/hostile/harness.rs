//! The harness of the hostile-input suites (`tests/tests/hostile.rs` and
//! `tests/tests/hostile_pending.rs`): runs the built `aspire` binary on an input, with
//! a time limit kept inside the harness, and returns what it printed and how it ended.
//!
//! A run that exceeds its limit is killed and reported as `timed_out`; tests assert that
//! it did not (the prompt stop), never how long it took. The binary is the one
//! `aspire_tests::aspire_binary` finds (`$ASPIRE_BIN`, else `target/release/aspire`,
//! else `target/debug/aspire`); without one every test says so and passes, as the other
//! end-to-end suites do.

#![allow(dead_code)]

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// How a run ended.
#[derive(Debug)]
pub struct Run {
    /// The exit code (`None` when killed by a signal, by us on a timeout or otherwise).
    pub code: Option<i32>,
    /// Standard output, lossily decoded.
    pub stdout: String,
    /// Standard error, lossily decoded.
    pub stderr: String,
    /// Whether the harness killed the run at its time limit.
    pub timed_out: bool,
}

impl Run {
    /// Asserts a clean input error: exit 65, no timeout, and `needle` on standard error.
    pub fn assert_input_error(&self, needle: &str) {
        assert!(!self.timed_out, "timed out: {self:?}");
        assert_eq!(self.code, Some(65), "{}", self.stderr_head());
        assert!(
            self.stderr.contains(needle),
            "missing {needle:?} in:\n{}",
            self.stderr_head()
        );
        self.assert_no_crash();
    }

    /// Asserts that nothing crashed: no Rust panic, stack overflow or abort message.
    pub fn assert_no_crash(&self) {
        for bad in ["panicked", "overflowed its stack", "memory allocation of"] {
            assert!(!self.stderr.contains(bad), "{bad}: {}", self.stderr_head());
        }
    }

    /// The start of standard error (long messages are cut for the assertion text).
    pub fn stderr_head(&self) -> String {
        self.stderr.chars().take(2000).collect()
    }
}

/// The `aspire` binary, or `None` after saying why the test is skipped.
pub fn binary() -> Option<PathBuf> {
    let found = aspire_tests::aspire_binary();
    if found.is_none() {
        eprintln!("skipped: no aspire binary built (cargo build --release -p aspire-cli)");
    }
    found
}

/// The directory of this suite's data files.
pub fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("hostile")
        .join(name)
}

/// A fresh temporary directory for generated inputs.
pub fn scratch(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aspire-hostile-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("a temporary directory");
    d
}

/// Writes `text` to `dir/name` and returns the path.
pub fn write(dir: &Path, name: &str, text: impl AsRef<[u8]>) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("writing an input");
    p
}

/// Runs `binary args` with `stdin` as standard input, killed after `limit`.
pub fn run(binary: &Path, args: &[&str], stdin: Option<&[u8]>, limit: Duration) -> Run {
    let mut cmd = Command::new(binary);
    cmd.args(args);
    spawn_and_wait(cmd, stdin, limit, |_| {})
}

/// Runs `sh -c script` (for `ulimit` and closed descriptors); `$ASPIRE` is the binary.
pub fn run_sh(binary: &Path, script: &str, limit: Duration) -> Run {
    let mut cmd = Command::new("sh");
    cmd.arg("-c").arg(script).env("ASPIRE", binary);
    spawn_and_wait(cmd, None, limit, |_| {})
}

/// Runs `binary args`; `during` is called with the child once it started (to send it a
/// signal after some output, say).
pub fn run_with(
    binary: &Path,
    args: &[&str],
    limit: Duration,
    during: impl FnOnce(&mut Child),
) -> Run {
    let mut cmd = Command::new(binary);
    cmd.args(args);
    spawn_and_wait(cmd, None, limit, during)
}

/// Sends signal `name` (`TERM`, `INT`) to `child` with kill(1).
pub fn signal(child: &Child, name: &str) {
    let _ = Command::new("kill")
        .arg(format!("-{name}"))
        .arg(child.id().to_string())
        .status();
}

fn spawn_and_wait(
    mut cmd: Command,
    stdin: Option<&[u8]>,
    limit: Duration,
    during: impl FnOnce(&mut Child),
) -> Run {
    cmd.stdin(if stdin.is_some() {
        Stdio::piped()
    } else {
        Stdio::null()
    })
    .stdout(Stdio::piped())
    .stderr(Stdio::piped());
    let mut child = cmd.spawn().expect("spawning aspire");
    if let (Some(bytes), Some(mut pipe)) = (stdin, child.stdin.take()) {
        let bytes = bytes.to_vec();
        std::thread::spawn(move || {
            let _ = pipe.write_all(&bytes);
        });
    }
    let out = reader(child.stdout.take());
    let err = reader(child.stderr.take());
    during(&mut child);
    let start = Instant::now();
    let mut timed_out = false;
    let status = loop {
        if let Ok(Some(status)) = child.try_wait() {
            break Some(status);
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            timed_out = true;
            break child.wait().ok();
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Run {
        code: status.and_then(|s| s.code()),
        stdout: out.join().unwrap_or_default(),
        stderr: err.join().unwrap_or_default(),
        timed_out,
    }
}

fn reader(pipe: Option<impl Read + Send + 'static>) -> std::thread::JoinHandle<String> {
    std::thread::spawn(move || {
        let mut bytes = Vec::new();
        if let Some(mut p) = pipe {
            let _ = p.read_to_end(&mut bytes);
        }
        String::from_utf8_lossy(&bytes).into_owned()
    })
}

/// The generous limit of a run that must stop promptly (debug builds are slow, and the
/// machine may be shared): far above what any of these runs needs, far below a hang.
pub const PROMPT: Duration = Duration::from_secs(120);
