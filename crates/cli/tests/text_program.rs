//! `--text` prints a program: for every program of `tests/lp` and of clingo's test
//! corpus (`$ASPIRE_SHARED/conformance/clingo-tests`, when it is there), solving
//! aspire's `--text` output gives the answer sets of the original program, with aspire
//! and, when the `clingo` Python module is installed, with clingo.
//!
//! "The answer sets" are those `--opt-mode=optN 0` prints: all answer sets of a program
//! without an objective, the optimal ones (with their costs) of one with. Programs that
//! are errors, that need clingo's scripts, or that aspire cannot solve within the
//! harness's timeout are skipped and counted.

use serde_json::Value;
use std::io::{Read as _, Write as _};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Runs the binary with `args` and `input` on standard input, with a timeout.
fn aspire(args: &[String], input: Option<&str>) -> Option<(i32, String)> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_aspire"))
        .args(args)
        .stdin(if input.is_some() {
            Stdio::piped()
        } else {
            Stdio::null()
        })
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("the aspire binary starts");
    if let Some(text) = input {
        let mut w = child.stdin.take().expect("piped");
        let text = text.to_string();
        std::thread::spawn(move || {
            let _ = w.write_all(text.as_bytes());
        });
    }
    let mut out = child.stdout.take().expect("piped");
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = out.read_to_string(&mut s);
        s
    });
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("the child can be waited for") {
            return Some((
                status.code().unwrap_or(-1),
                reader.join().unwrap_or_default(),
            ));
        }
        if start.elapsed() > Duration::from_secs(30) {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(Duration::from_millis(2));
    }
}

/// The answer sets (with costs) of an `--opt-mode=optN 0 --outf=2` run: the optimal
/// models when there are costs, else all.
fn answer_sets(json: &str) -> Option<Vec<String>> {
    let v: Value = serde_json::from_str(json).ok()?;
    let witnesses: Vec<Value> = v["Call"]
        .as_array()?
        .iter()
        .flat_map(|c| c["Witnesses"].as_array().cloned().unwrap_or_default())
        .collect();
    let keep = match v["Models"].get("Optimal").and_then(Value::as_u64) {
        Some(n) => witnesses.len().saturating_sub(n as usize),
        None => 0,
    };
    let mut out: Vec<String> = witnesses[keep..]
        .iter()
        .map(|w| {
            let mut vals: Vec<String> = w["Value"]
                .as_array()
                .into_iter()
                .flatten()
                .map(|s| s.as_str().unwrap_or("").to_string())
                .collect();
            vals.sort();
            format!("{{{}}} {}", vals.join(" "), w["Costs"])
        })
        .collect();
    out.sort();
    out.dedup();
    Some(out)
}

/// The programs: `tests/lp/*.lp` and the corpus's, with their `-c` options.
fn programs() -> Vec<(PathBuf, Vec<String>)> {
    let mut out = Vec::new();
    let mut dirs = vec![root().join("tests/lp")];
    let shared = std::env::var_os("ASPIRE_SHARED")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("../shared"));
    let corpus = shared.join("conformance/clingo-tests");
    if corpus.is_dir() {
        dirs.push(corpus);
    } else {
        eprintln!(
            "skipping clingo's corpus: {} is not there",
            corpus.display()
        );
    }
    while let Some(d) = dirs.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        let mut entries: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                // The incremental programs run clingo's incmode loop, which --text does not.
                if !p.ends_with("inc") {
                    dirs.push(p);
                }
            } else if p.extension().is_some_and(|x| x == "lp") {
                let cmd = std::fs::read_to_string(p.with_extension("cmd")).unwrap_or_default();
                let words: Vec<&str> = cmd.split_whitespace().collect();
                let mut consts = Vec::new();
                for (i, w) in words.iter().enumerate() {
                    if *w == "-c" {
                        if let Some(v) = words.get(i + 1) {
                            consts.push(format!("-c{v}"));
                        }
                    } else if w.starts_with("-c") || w.starts_with("--const=") {
                        consts.push(w.to_string());
                    }
                }
                out.push((p, consts));
            }
        }
    }
    out.sort();
    out
}

fn clingo_available() -> bool {
    Command::new("python3")
        .args(["-c", "import clingo"])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// clingo's answer sets of each file, as [`answer_sets`] reads aspire's. clasp's
/// equivalence preprocessing is off (`--eq=0`): on some disjunctive programs of the
/// corpus written as text (`aspcomp2013_17-01`) clingo 5.8.3 loses answer sets with it
/// on, and finds them with it off or when a constraint asks for them.
const CLINGO: &str = r#"
import json, sys, clingo
for path in sys.argv[1:]:
    ctl = clingo.Control(["0", "--opt-mode=optN", "-Wnone", "--eq=0"])
    ctl.load(path)
    ctl.ground([("base", [])])
    models = []
    ctl.solve(on_model=lambda m: models.append(
        (sorted(str(s) for s in m.symbols(shown=True)), list(m.cost), m.optimality_proven)))
    if any(c for _, c, _ in models):
        models = [m for m in models if m[2]]
    costs = lambda c: json.dumps(c, separators=(",", ":")) if c else "null"
    out = sorted(set("{%s} %s" % (" ".join(v), costs(c)) for v, c, _ in models))
    print(json.dumps(out))
"#;

#[test]
fn text_output_is_a_program_with_the_same_answer_sets() {
    let dir = std::env::temp_dir().join(format!("aspire-text-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("the temporary directory can be created");
    let mut checked = Vec::new();
    let mut skipped = 0;
    let mut failures = Vec::new();
    for (path, consts) in programs() {
        let file = path.to_string_lossy().into_owned();
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(_) => continue,
        };
        if text.contains("#script") || text.contains("#include") {
            skipped += 1;
            continue;
        }
        let solve = |input: Option<&str>, file: &str| {
            let mut args: Vec<String> = ["--outf=2", "0", "--opt-mode=optN", "-Wnone"]
                .iter()
                .map(|s| s.to_string())
                .collect();
            args.extend(consts.iter().cloned());
            args.push(file.to_string());
            aspire(&args, input)
        };
        let Some((code, original)) = solve(None, &file) else {
            skipped += 1;
            continue;
        };
        let Some(expected) = answer_sets(&original).filter(|_| code != 65) else {
            skipped += 1;
            continue;
        };
        let mut args: Vec<String> = vec!["--text".into(), "-Wnone".into()];
        args.extend(consts.iter().cloned());
        args.push(file.clone());
        let Some((0, program)) = aspire(&args, None) else {
            failures.push(format!("{file}: --text failed"));
            continue;
        };
        let got = solve(Some(&program), "-").and_then(|(_, out)| answer_sets(&out));
        if got.as_ref() != Some(&expected) {
            failures.push(format!(
                "{file}: the text's answer sets {got:?}, the program's {expected:?}\n{program}"
            ));
            continue;
        }
        let text_file = dir.join(format!("{}.lp", checked.len()));
        std::fs::write(&text_file, &program).expect("the text can be written");
        checked.push((file, text_file, expected));
    }
    eprintln!(
        "{} programs: the text's answer sets are the program's under aspire ({skipped} skipped)",
        checked.len()
    );
    if clingo_available() {
        let paths: Vec<&Path> = checked.iter().map(|(_, t, _)| t.as_path()).collect();
        let out = Command::new("python3")
            .arg("-c")
            .arg(CLINGO)
            .args(&paths)
            .output()
            .expect("python3 runs");
        let lines: Vec<&str> = std::str::from_utf8(&out.stdout)
            .unwrap_or("")
            .lines()
            .collect();
        assert_eq!(
            lines.len(),
            checked.len(),
            "clingo read every text: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        for ((file, text, expected), line) in checked.iter().zip(lines) {
            let got: Vec<String> = serde_json::from_str(line).unwrap_or_default();
            if &got != expected {
                failures.push(format!(
                    "{file}: clingo's answer sets of the text {got:?}, aspire's of the program {expected:?}\n{}",
                    std::fs::read_to_string(text).unwrap_or_default()
                ));
            }
        }
        eprintln!("{} texts solved by clingo", checked.len());
    } else {
        eprintln!("skipping clingo's side: the clingo Python module is not installed");
    }
    let _ = std::fs::remove_dir_all(&dir);
    for f in &failures {
        eprintln!("FAIL {f}");
    }
    assert!(
        checked.len() >= 50,
        "only {} programs checked",
        checked.len()
    );
    assert!(failures.is_empty(), "{} programs differ", failures.len());
}
