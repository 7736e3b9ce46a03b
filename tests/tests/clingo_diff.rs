//! The large differential: aspire (in-process, under `--verify`'s checks) against
//! clingo on programs of `verify::generate::lp`, in every mode that prints something
//! different.
//!
//! For each seed the generator makes a program (CR-rules for every fifth seed: aspire
//! reads them, clingo their translation). Both systems run it in each mode of
//! `differential/aspire_side.rs` — all answer sets, brave and cautious consequences,
//! `--project`, and `--opt-mode=optN` when it has an objective — and must print the
//! same thing:
//!
//! - all answer sets: the same set of shown outputs (clingo under `--eq=0` may print
//!   one twice; aspire may not, which `aspire_side` checks);
//! - brave / cautious: the same last consequences (none when unsatisfiable; with a
//!   `#project` directive only the projected atoms, since clingo computes consequences
//!   over one answer set per projection then);
//! - `--project`: the same set of projected outputs, none printed twice (with a
//!   `#project` directive only the projected atoms are compared, since the printed
//!   representative of a projection is either system's choice);
//! - optN: the same optimum and the same set of optimal outputs (a cost vector that
//!   differs only in levels of cost 0 is counted apart: clingo leaves out a priority
//!   level without ground elements, aspire prints it).
//!
//! Every answer set aspire prints also passes the ground and the non-ground check; a
//! rejection is a failure of its own. clingo's own command line runs in a Python
//! coprocess per worker (`differential/clingo_batch.py`), many programs per request;
//! a program with more than 2000 models in a mode is not compared in that mode.
//!
//! Environment: `ASPIRE_DIFF_COUNT` programs (default 300) from seed
//! `ASPIRE_DIFF_SEED` (default 0); `ASPIRE_DIFF_CLASSES` = `default` (the generator's
//! default shape), `extended` (with negated conditions, nested terms and show
//! conditions) or `mixed` (every other seed extended) [default: default];
//! `ASPIRE_DIFF_JOBS` workers (default 1); `ASPIRE_DIFF_BATCH` programs per clingo
//! request (default 100); `ASPIRE_DIFF_OUT=DIR` writes each failing program there.
//! Skips, saying why, without clingo. A large run:
//!
//! ```text
//! ASPIRE_DIFF_COUNT=100000 ASPIRE_DIFF_CLASSES=mixed ASPIRE_DIFF_JOBS=2 \
//!   cargo test --release -p aspire-tests --test clingo_diff -- --nocapture
//! ```

#[path = "differential/aspire_side.rs"]
mod aspire_side;

use aspire_program::SymbolTable;
use aspire_side::{Mode, Printed};
use aspire_verify::generate::{LpConfig, lp_program};
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::time::Instant;

fn env(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// One generated program.
struct Case {
    seed: u64,
    text: String,
    clingo_text: String,
    features: Vec<&'static str>,
    modes: Vec<Mode>,
}

fn case(seed: u64, classes: &str) -> Case {
    let extended = match classes {
        "extended" => true,
        "mixed" => seed % 2 == 1,
        _ => false,
    };
    let base = if extended {
        LpConfig::extended()
    } else {
        LpConfig::default()
    };
    let config = LpConfig {
        domain: if seed % 4 == 3 { 3 } else { 2 },
        max_rules: 4 + (seed % 5) as usize,
        cr_rules: seed % 5 == 4,
        ..base
    };
    let p = lp_program(seed, &config);
    let mut modes = vec![Mode::Enum, Mode::Brave, Mode::Cautious, Mode::Project];
    if ["#minimize", "#maximize", ":~", ":+"]
        .iter()
        .any(|k| p.text.contains(k))
    {
        modes.push(Mode::OptN);
    }
    Case {
        seed,
        text: p.text,
        clingo_text: p.clingo_text,
        features: p.features,
        modes,
    }
}

struct Clingo {
    child: Child,
    stdin: ChildStdin,
    stdout: BufReader<ChildStdout>,
}

impl Clingo {
    fn start() -> Option<Clingo> {
        let ok = Command::new("python3")
            .args(["-c", "import clingo"])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        if !ok {
            return None;
        }
        let script =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/differential/clingo_batch.py");
        let mut child = Command::new("python3")
            .arg(script)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .ok()?;
        let stdin = child.stdin.take()?;
        let stdout = BufReader::new(child.stdout.take()?);
        Some(Clingo {
            child,
            stdin,
            stdout,
        })
    }

    /// clingo's results for a batch: per case, per mode.
    fn batch(&mut self, cases: &[Case]) -> Vec<Value> {
        let programs: Vec<Value> = cases
            .iter()
            .map(|c| json!({"text": c.clingo_text, "modes": c.modes.iter().map(|m| m.name()).collect::<Vec<_>>()}))
            .collect();
        writeln!(self.stdin, "{}", json!({ "programs": programs })).expect("clingo reads");
        self.stdin.flush().expect("clingo reads");
        let mut line = String::new();
        self.stdout.read_line(&mut line).expect("clingo answers");
        let v: Value = serde_json::from_str(&line).expect("clingo answers JSON");
        v["results"].as_array().cloned().unwrap_or_default()
    }
}

impl Drop for Clingo {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn printed(v: &Value) -> Result<Printed, String> {
    if let Some(e) = v["error"].as_str() {
        return Err(format!("clingo: {e}"));
    }
    let lists = |v: &Value| -> Vec<Value> { v.as_array().cloned().unwrap_or_default() };
    Ok(Printed {
        models: lists(&v["models"])
            .iter()
            .map(|m| {
                lists(m)
                    .iter()
                    .map(|s| s.as_str().unwrap_or_default().to_string())
                    .collect()
            })
            .collect(),
        costs: lists(&v["costs"])
            .iter()
            .map(|c| {
                lists(c)
                    .iter()
                    .map(|x| x.as_i64().unwrap_or_default())
                    .collect()
            })
            .collect(),
        truncated: v["truncated"].as_bool() == Some(true),
        undecided: None,
    })
}

/// The `#project p/n.` signatures of a program text.
fn project_sigs(text: &str) -> Vec<(String, usize)> {
    text.split("#project ")
        .skip(1)
        .filter_map(|rest| {
            let sig = rest.split('.').next()?.trim();
            let (name, arity) = sig.split_once('/')?;
            Some((name.trim().to_string(), arity.trim().parse().ok()?))
        })
        .collect()
}

/// Whether a printed symbol is an atom of one of `sigs`.
fn projected(sym: &str, sigs: &[(String, usize)], tab: &mut SymbolTable) -> bool {
    let Ok(s) = tab.parse(sym) else {
        return false;
    };
    tab.signature(s).is_some_and(|(name, arity, neg)| {
        let name = format!("{}{}", if neg { "-" } else { "" }, tab.str(name));
        sigs.iter().any(|(n, a)| *n == name && *a == arity)
    })
}

/// How the outputs agree.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
enum Same {
    /// Exactly.
    Yes,
    /// But for priority levels of cost 0 that one side prints and the other not.
    ZeroLevels,
}

/// The same output, or what differs.
fn compare(c: &Case, mode: Mode, ours: &Printed, theirs: &Printed) -> Result<Same, String> {
    let sorted = |v: &[Vec<String>]| {
        let mut v = v.to_vec();
        v.sort();
        v
    };
    let differ = |what: &str, a: &dyn std::fmt::Debug, b: &dyn std::fmt::Debug| {
        Err(format!("{what}: aspire {a:?}, clingo {b:?}"))
    };
    let sigs = project_sigs(&c.text);
    let mut tab = SymbolTable::new();
    let mut cut = |v: &[Vec<String>]| -> Vec<Vec<String>> {
        let v: Vec<Vec<String>> = v
            .iter()
            .map(|m| {
                m.iter()
                    .filter(|s| sigs.is_empty() || projected(s, &sigs, &mut tab))
                    .cloned()
                    .collect()
            })
            .collect();
        sorted(&v)
    };
    match mode {
        Mode::Enum => {
            // As sets: clingo under `--eq=0` may print an answer set twice (it
            // enumerates auxiliary atoms); aspire printing one twice is caught by
            // `aspire_side`.
            let (mut a, mut b) = (sorted(&ours.models), sorted(&theirs.models));
            a.dedup();
            b.dedup();
            if a != b {
                return differ("answer sets", &a, &b);
            }
        }
        Mode::Brave | Mode::Cautious => {
            // Under a `#project` directive clingo computes consequences over one
            // answer set per projection, so only the projected atoms are compared.
            let mut last = |p: &Printed| {
                p.models
                    .last()
                    .and_then(|m| cut(std::slice::from_ref(m)).pop())
            };
            let (a, b) = (last(ours), last(theirs));
            if a != b {
                return differ("consequences", &a, &b);
            }
        }
        Mode::Project => {
            let (a, mut b) = (cut(&ours.models), cut(&theirs.models));
            if let Some(w) = a.windows(2).find(|w| w[0] == w[1]) {
                return Err(format!("aspire prints the projection {:?} twice", w[0]));
            }
            b.dedup();
            if a != b {
                return differ("projections", &a, &b);
            }
        }
        Mode::OptN => {
            // The optimal models: the distinct printed ones of least cost (optN prints
            // the improving models first, then every optimal one).
            let best = |p: &Printed| -> (Option<Vec<i64>>, Vec<Vec<String>>) {
                let min = p.costs.iter().min().cloned();
                let keep: Vec<Vec<String>> = p
                    .models
                    .iter()
                    .zip(&p.costs)
                    .filter(|&(_, c)| Some(c) == min.as_ref())
                    .map(|(m, _)| m.clone())
                    .collect();
                let mut keep = sorted(&keep);
                keep.dedup();
                (min, keep)
            };
            let (a, b) = (best(ours), best(theirs));
            let nonzero = |c: &Option<Vec<i64>>| -> Vec<i64> {
                c.iter().flatten().copied().filter(|&x| x != 0).collect()
            };
            if a != b && a.1 == b.1 && nonzero(&a.0) == nonzero(&b.0) {
                // clingo leaves out a priority level without ground elements, aspire
                // prints its 0: counted apart, not a failure.
                return Ok(Same::ZeroLevels);
            }
            if a != b {
                return differ("optimum (cost, optimal outputs)", &a, &b);
            }
        }
    }
    Ok(Same::Yes)
}

/// A failure: seed, mode, what differs.
struct Failure {
    seed: u64,
    mode: Mode,
    why: String,
    features: Vec<&'static str>,
}

#[derive(Default)]
struct Tally {
    programs: u64,
    calls: u64,
    skipped: u64,
    undecided: u64,
    zero_levels: u64,
    failures: Vec<Failure>,
}

fn worker(cases: Vec<Case>, batch: usize, out: Option<&Path>) -> Tally {
    let mut t = Tally::default();
    let Some(mut clingo) = Clingo::start() else {
        return t;
    };
    for chunk in cases.chunks(batch.max(1)) {
        let results = clingo.batch(chunk);
        for (c, res) in chunk.iter().zip(results) {
            t.programs += 1;
            let mut failed = false;
            let mut undecided = false;
            for &mode in &c.modes {
                t.calls += 1;
                let theirs = match printed(&res[mode.name()]) {
                    Ok(p) if !p.truncated => p,
                    _ => {
                        // clingo rejects it or it has too many models: not compared.
                        t.skipped += 1;
                        continue;
                    }
                };
                let verdict = aspire_side::run(&c.text, mode).and_then(|ours| {
                    undecided |= ours.undecided.is_some();
                    if ours.truncated {
                        return Ok(Same::Yes);
                    }
                    compare(c, mode, &ours, &theirs)
                });
                t.zero_levels += u64::from(verdict == Ok(Same::ZeroLevels));
                if let Err(why) = verdict {
                    failed = true;
                    t.failures.push(Failure {
                        seed: c.seed,
                        mode,
                        why,
                        features: c.features.clone(),
                    });
                }
            }
            t.undecided += u64::from(undecided);
            if failed && let Some(dir) = out {
                let _ = std::fs::create_dir_all(dir);
                let mut s = format!("% clingo_diff seed {}\n", c.seed);
                for f in t.failures.iter().filter(|f| f.seed == c.seed) {
                    s.push_str(&format!(
                        "%   aspire {}: {}\n",
                        f.mode.flags(),
                        f.why.replace('\n', " ")
                    ));
                }
                s.push_str(&c.text);
                if c.clingo_text != c.text {
                    s.push_str("% clingo's translation:\n% ");
                    s.push_str(&c.clingo_text.replace('\n', "\n% "));
                }
                let _ = std::fs::write(dir.join(format!("seed{}.lp", c.seed)), s);
            }
        }
    }
    t
}

#[test]
fn aspire_prints_what_clingo_prints() {
    if Clingo::start().is_none() {
        eprintln!("skipping: `python3 -c 'import clingo'` fails (clingo is not installed)");
        return;
    }
    let start = Instant::now();
    let first = env("ASPIRE_DIFF_SEED", 0);
    let count = env("ASPIRE_DIFF_COUNT", 300);
    let jobs = env("ASPIRE_DIFF_JOBS", 1).max(1);
    let batch = env("ASPIRE_DIFF_BATCH", 100) as usize;
    let classes = std::env::var("ASPIRE_DIFF_CLASSES").unwrap_or_else(|_| "default".into());
    let out: Option<PathBuf> = std::env::var_os("ASPIRE_DIFF_OUT").map(PathBuf::from);
    let tallies: Vec<Tally> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..jobs)
            .map(|k| {
                let classes = classes.clone();
                let out = out.clone();
                scope.spawn(move || {
                    let cases: Vec<Case> = (first..first + count)
                        .filter(|s| s % jobs == k)
                        .map(|s| case(s, &classes))
                        .collect();
                    worker(cases, batch, out.as_deref())
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a worker panicked"))
            .collect()
    });
    let mut t = Tally::default();
    for x in tallies {
        t.programs += x.programs;
        t.calls += x.calls;
        t.skipped += x.skipped;
        t.undecided += x.undecided;
        t.zero_levels += x.zero_levels;
        t.failures.extend(x.failures);
    }
    t.failures.sort_by_key(|f| f.seed);
    let mut by_mode: BTreeMap<&str, Vec<u64>> = BTreeMap::new();
    let mut by_feature: BTreeMap<&str, usize> = BTreeMap::new();
    for f in &t.failures {
        by_mode.entry(f.mode.name()).or_default().push(f.seed);
        for &x in &f.features {
            *by_feature.entry(x).or_default() += 1;
        }
    }
    eprintln!(
        "clingo_diff ({classes}, seeds {first}..{}): {} programs, {} calls ({} not compared: \
         clingo rejects or too many models), {} not decided by the non-ground check, {} \
         optima that differ only in levels of cost 0 (clingo leaves out a level without \
         ground elements), {} failures in {} programs, in {:.1?}",
        first + count,
        t.programs,
        t.calls,
        t.skipped,
        t.undecided,
        t.zero_levels,
        t.failures.len(),
        {
            let mut s: Vec<u64> = t.failures.iter().map(|f| f.seed).collect();
            s.dedup();
            s.len()
        },
        start.elapsed()
    );
    for (mode, seeds) in &by_mode {
        let shown: Vec<String> = seeds.iter().take(12).map(u64::to_string).collect();
        eprintln!(
            "  {mode}: {} failures, seeds {}",
            seeds.len(),
            shown.join(" ")
        );
    }
    if !by_feature.is_empty() {
        let mut v: Vec<(&&str, &usize)> = by_feature.iter().collect();
        v.sort_by(|a, b| b.1.cmp(a.1));
        let v: Vec<String> = v.iter().map(|(f, n)| format!("{f} {n}")).collect();
        eprintln!("  features of the failing calls: {}", v.join(", "));
    }
    for f in t.failures.iter().take(20) {
        eprintln!("seed {} `aspire {}`: {}", f.seed, f.mode.flags(), f.why);
    }
    assert!(
        t.failures.is_empty(),
        "{} failures (details above)",
        t.failures.len()
    );
}
