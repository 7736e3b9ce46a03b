//! The CLI against clingo 5.8.3: every invocation of `tests/cli/cases.txt` is run with
//! the `aspire` binary and compared with what clingo's own main printed for it
//! (recorded in `tests/cli/clingo.json` by `tests/cli/record.py`; clingo is not needed
//! here).
//!
//! Both sides are masked first: the program name and version (`clingo version 5.8.3`,
//! `(clingo)`, `'<clingo>'`), every time (`Answer: 1 (Time: …)`, the `Time` and `CPU
//! Time` lines, `-V2`'s phase times, the JSON time keys), the winning thread of `-t N`
//! (`Winner`), and the order of atoms within
//! a model (clingo's follows its output table, aspire's its own). Then each case's mode
//! decides what must be equal:
//!
//! - `exact`: standard output, standard error and exit code;
//! - `stdout`: standard output and exit code, and standard error empty on both sides
//!   or on neither (parse errors are worded differently);
//! - `models`: as `exact`, with the models compared as a set and renumbered (another
//!   solver finds them in another order);
//! - `optimum`: the improving models of an optimisation depend on the search: only the
//!   last model (`opt`) or the optimal models after the optimum was proven (`optN`) are
//!   compared, as a set, and the model count is masked;
//! - `consequences`: the estimates of brave and cautious reasoning depend on the search:
//!   the last estimate and the summary are compared, with the model count masked;
//! - `json-stats`: JSON as `exact` without `Stats`, and every key of aspire's `Stats`
//!   (but its own `aspire` group) is one of clingo's, every leaf a number or a string;
//! - `stats-text`: the text up to the summary as `exact`, then statistics lines;
//! - `text-program`: aspire's `--text` output, solved by aspire with `0
//!   --opt-mode=enum`, has the answer sets and costs clingo found for the program;
//! - `refused`: clingo accepts the option, aspire refuses it: exit 1 and its reason;
//! - `help`, `version`: exit 0 and the usage text or the version line.
//!
//! A case runs with a timeout inside the harness (a hung binary is a failure, not a
//! hung test). The failures are listed at the end with a diff of the first lines that
//! differ, grouped by class.

use serde_json::Value;
use std::io::Read as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

struct Run {
    code: i32,
    stdout: String,
    stderr: String,
}

/// Runs the binary on `args` (with `<FILE` for standard input and `@term=S` for a
/// SIGTERM after S seconds), with a timeout.
fn run(args: &[String]) -> Run {
    let mut argv = Vec::new();
    let mut stdin = None;
    let mut term = None;
    for a in args {
        if let Some(f) = a.strip_prefix('<') {
            stdin = Some(root().join(f));
        } else if let Some(s) = a.strip_prefix("@term=") {
            term = s.parse::<f64>().ok();
        } else {
            argv.push(a.clone());
        }
    }
    run_with(
        &argv,
        stdin.map(std::fs::File::open).transpose().ok().flatten(),
        term,
        None,
    )
}

fn run_with(
    argv: &[String],
    stdin: Option<std::fs::File>,
    term: Option<f64>,
    input: Option<&str>,
) -> Run {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_aspire"));
    cmd.args(argv)
        .current_dir(root())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    match (stdin, input) {
        (Some(f), _) => cmd.stdin(f),
        (None, Some(_)) => cmd.stdin(Stdio::piped()),
        (None, None) => cmd.stdin(Stdio::null()),
    };
    let mut child = cmd.spawn().expect("the aspire binary starts");
    if let Some(text) = input {
        use std::io::Write as _;
        let mut w = child.stdin.take().expect("piped");
        w.write_all(text.as_bytes()).expect("the input is written");
    }
    // Read the pipes on threads, so that a full pipe cannot block the child.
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
    let mut termed = false;
    let status = loop {
        if let Some(s) = child.try_wait().expect("the child can be waited for") {
            break Some(s);
        }
        if let Some(t) = term
            && !termed
            && start.elapsed().as_secs_f64() >= t
        {
            let _ = Command::new("kill")
                .args(["-TERM", &child.id().to_string()])
                .status();
            termed = true;
        }
        if start.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    Run {
        code: status.and_then(|s| s.code()).unwrap_or(-1),
        stdout: t_out.join().unwrap_or_default(),
        stderr: t_err.join().unwrap_or_default(),
    }
}

/// Splits a model line into atoms at blanks outside strings and parentheses.
fn atoms(line: &str) -> Vec<String> {
    let (mut out, mut cur, mut depth, mut in_str, mut esc) =
        (Vec::new(), String::new(), 0, false, false);
    for c in line.chars() {
        if in_str {
            cur.push(c);
            if esc {
                esc = false;
            } else if c == '\\' {
                esc = true;
            } else if c == '"' {
                in_str = false;
            }
            continue;
        }
        match c {
            '"' => {
                in_str = true;
                cur.push(c);
            }
            '(' => {
                depth += 1;
                cur.push(c);
            }
            ')' => {
                depth -= 1;
                cur.push(c);
            }
            ' ' if depth == 0 => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
            }
            _ => cur.push(c),
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

fn sorted_atoms(line: &str) -> String {
    let mut a = atoms(line);
    a.sort();
    a.join(" ")
}

/// Masks names, versions and times, and sorts the atoms of each model line.
fn mask(text: &str) -> String {
    let mut out = Vec::new();
    let mut model_next = false;
    let mut json_value_next = false;
    for line in text.lines() {
        let mut l = line
            .replace("clingo version 5.8.3", "NAME version V")
            .replace(
                &format!("aspire version {}", env!("CARGO_PKG_VERSION")),
                "NAME version V",
            )
            .replace("(clingo)", "(NAME)")
            .replace("(aspire)", "(NAME)")
            .replace("'<clingo>'", "'<NAME>'")
            .replace("'<aspire>'", "'<NAME>'");
        if let Some(i) = l.find("(Time: ") {
            l = format!("{}(Time: T)", &l[..i]);
        }
        // The thread that wins a race of `-t N` depends on the machine's timing.
        if let Some(i) = l.find("(Winner: ") {
            l = format!("{}(Winner: K)", &l[..i]);
        }
        let body = l.strip_prefix("% ").unwrap_or(&l).to_string();
        for key in ["Time ", "CPU Time", "Reading ", "Preprocessing"] {
            if body.starts_with(key)
                && let Some(i) = l.find(": ")
            {
                l = format!("{}: T", &l[..i]);
            }
        }
        let trimmed = l.trim_start().to_string();
        for key in [
            "\"Time\":",
            "\"Start\":",
            "\"Stop\":",
            "\"Total\":",
            "\"Solve\":",
            "\"Model\":",
            "\"Unsat\":",
            "\"CPU\":",
            "\"Winner\":",
        ] {
            let number = trimmed[key.len().min(trimmed.len())..]
                .trim_start()
                .starts_with(|c: char| c.is_ascii_digit());
            if trimmed.starts_with(key) && number {
                let indent = " ".repeat(l.len() - trimmed.len());
                let comma = if trimmed.ends_with(',') { "," } else { "" };
                l = format!("{indent}{key} 0{comma}");
            }
        }
        if model_next {
            let comp = l.ends_with('.');
            l = if comp {
                let mut a: Vec<&str> = l.split(' ').collect();
                a.sort();
                a.join(" ")
            } else {
                sorted_atoms(&l)
            };
            model_next = false;
        } else if json_value_next {
            let indent = &l[..l.len() - l.trim_start().len()];
            let mut items: Vec<&str> = l.trim().split(", ").collect();
            items.sort();
            l = format!("{indent}{}", items.join(", "));
            json_value_next = false;
        }
        // The line after `Answer: n` (text) or `ANSWER` (competition) is a model.
        if l.starts_with("Answer:") || l == "ANSWER" {
            model_next = true;
        }
        if l.trim_start().starts_with("\"Value\": [") {
            json_value_next = true;
        }
        out.push(l);
    }
    out.join("\n")
}

/// A text output cut into its parts: lines before the first model, the model blocks,
/// and the lines from the result on.
struct Blocks {
    head: Vec<String>,
    models: Vec<Vec<String>>,
    tail: Vec<String>,
}

fn is_result(l: &str) -> bool {
    matches!(
        l,
        "SATISFIABLE" | "UNSATISFIABLE" | "UNKNOWN" | "OPTIMUM FOUND" | "OPTIMUM" | "INCONSISTENT"
    ) || l.starts_with("---")
        || l == "% "
        || l.is_empty()
}

fn blocks(text: &str) -> Blocks {
    let mut b = Blocks {
        head: Vec::new(),
        models: Vec::new(),
        tail: Vec::new(),
    };
    let mut in_tail = false;
    for l in text.lines() {
        let l = l.to_string();
        let answer = l.starts_with("Answer:") || l.starts_with("% Answer:");
        if in_tail {
            b.tail.push(l);
        } else if answer {
            b.models.push(vec![l]);
        } else if is_result(&l) && !(l.is_empty() && b.models.last().is_some_and(|m| m.len() == 1))
        {
            in_tail = true;
            b.tail.push(l);
        } else if let Some(m) = b.models.last_mut() {
            m.push(l);
        } else {
            b.head.push(l);
        }
    }
    b
}

/// The model blocks without their numbers, sorted.
fn model_set(models: &[Vec<String>]) -> Vec<Vec<String>> {
    let mut v: Vec<Vec<String>> = models
        .iter()
        .map(|m| {
            let mut m = m.clone();
            m[0] = "Answer: #".to_string();
            m
        })
        .collect();
    v.sort();
    v
}

fn mask_models_line(tail: &[String]) -> Vec<String> {
    tail.iter()
        .map(|l| {
            let body = l.strip_prefix("% ").unwrap_or(l);
            if body.starts_with("Models ") {
                let i = l.find(": ").unwrap_or(l.len());
                format!("{}: N", &l[..i])
            } else {
                l.clone()
            }
        })
        .collect()
}

/// The JSON document with witnesses reduced as the mode says.
fn json_reduce(v: &mut Value, mode: &str) {
    let optn = v["Models"].get("Optimal").and_then(Value::as_u64);
    let incomplete = v["Models"]["More"] == "yes";
    if let Some(calls) = v.get_mut("Call").and_then(Value::as_array_mut) {
        for call in calls {
            if let Some(w) = call.get_mut("Witnesses").and_then(Value::as_array_mut) {
                for x in w.iter_mut() {
                    if let Some(vals) = x.get_mut("Value").and_then(Value::as_array_mut) {
                        vals.sort_by_key(|s| s.to_string());
                    }
                }
                match mode {
                    "models" => w.sort_by_key(|x| x.to_string()),
                    "optimum" | "consequences" => {
                        let keep = match (mode, optn) {
                            ("optimum", Some(n)) if n > 1 => n as usize,
                            _ => 1,
                        };
                        let start = w.len().saturating_sub(keep);
                        w.drain(..start);
                        if incomplete {
                            for x in w.iter_mut() {
                                x.as_object_mut().map(|o| o.remove("Value"));
                            }
                        }
                        w.sort_by_key(|x| x.to_string());
                        if mode == "consequences" {
                            for x in w.iter_mut() {
                                x.as_object_mut().map(|o| o.remove("Consequences"));
                            }
                        }
                    }
                    _ => {}
                }
            }
        }
    }
    if matches!(mode, "optimum" | "consequences")
        && let Some(m) = v.get_mut("Models").and_then(|m| m.get_mut("Number"))
    {
        *m = Value::from(0);
    }
}

/// Every key path of `ours` (but the `aspire` group) is one of `theirs`.
fn stats_keys(ours: &Value, theirs: &Value, path: &str, errors: &mut Vec<String>) {
    match ours {
        Value::Object(m) => {
            for (k, v) in m {
                if path.is_empty() && k == "aspire" {
                    continue;
                }
                match theirs.get(k) {
                    Some(t) => stats_keys(v, t, &format!("{path}.{k}"), errors),
                    None => errors.push(format!("Stats{path}.{k} is not clingo's")),
                }
            }
        }
        Value::Number(_) | Value::String(_) => {}
        other => errors.push(format!("Stats{path} is {other}")),
    }
}

/// The answer sets and costs of a JSON enumeration, as a sorted list.
fn answer_sets(json: &str) -> Result<Vec<String>, String> {
    let v: Value = serde_json::from_str(json).map_err(|e| format!("not JSON ({e}): {json}"))?;
    let mut out: Vec<String> = v["Call"]
        .as_array()
        .into_iter()
        .flatten()
        .flat_map(|c| c["Witnesses"].as_array().cloned().unwrap_or_default())
        .map(|w| {
            let mut vals: Vec<String> = w["Value"]
                .as_array()
                .into_iter()
                .flatten()
                .map(|s| s.as_str().unwrap_or("").to_string())
                .collect();
            vals.sort();
            format!("{} {}", vals.join(" "), w["Costs"])
        })
        .collect();
    out.sort();
    Ok(out)
}

fn diff(a: &str, b: &str) -> String {
    let (al, bl): (Vec<&str>, Vec<&str>) = (a.lines().collect(), b.lines().collect());
    for i in 0..al.len().max(bl.len()) {
        let (x, y) = (al.get(i).copied(), bl.get(i).copied());
        if x != y {
            return format!("line {}: clingo {:?}, aspire {:?}", i + 1, x, y);
        }
    }
    String::from("(equal)")
}

/// Compares one case; `Err` says how it differs.
fn compare(case: &Value, ours: &Run) -> Result<(), String> {
    let mode = case["compare"].as_str().unwrap_or("exact");
    let code = case["code"].as_i64().unwrap_or(-1) as i32;
    let (mut c_out, c_err) = (
        mask(case["stdout"].as_str().unwrap_or("")),
        mask(case["stderr"].as_str().unwrap_or("")),
    );
    let mode = if mode == "optimum-usc" {
        c_out = c_out
            .lines()
            .filter(|l| !l.starts_with("Progression"))
            .collect::<Vec<_>>()
            .join("\n");
        "optimum"
    } else {
        mode
    };
    let (a_out, a_err) = (mask(&ours.stdout), mask(&ours.stderr));
    let same_code = || {
        if code == ours.code {
            Ok(())
        } else {
            Err(format!("exit code: clingo {code}, aspire {}", ours.code))
        }
    };
    let same = |what: &str, x: &str, y: &str| {
        if x == y {
            Ok(())
        } else {
            Err(format!("{what}: {}", diff(x, y)))
        }
    };
    let json = c_out.trim_start().starts_with('{');
    match mode {
        "code" => same_code(),
        "exact" => {
            same_code()?;
            same("stdout", &c_out, &a_out)?;
            same("stderr", &c_err, &a_err)
        }
        "stdout" => {
            same_code()?;
            same("stdout", &c_out, &a_out)?;
            if c_err.is_empty() != a_err.is_empty() {
                return Err(format!("stderr: clingo {c_err:?}, aspire {a_err:?}"));
            }
            Ok(())
        }
        "models" | "optimum" | "consequences" | "json-stats" if json => {
            same_code()?;
            let mut c: Value =
                serde_json::from_str(&c_out).map_err(|e| format!("clingo JSON: {e}"))?;
            let mut a: Value =
                serde_json::from_str(&a_out).map_err(|e| format!("aspire JSON ({e}): {a_out}"))?;
            if mode == "json-stats" {
                let mut errors = Vec::new();
                stats_keys(&a["Stats"], &c["Stats"], "", &mut errors);
                if a.get("Stats").is_none() {
                    errors.push("no Stats".into());
                }
                if let Some(e) = errors.first() {
                    return Err(e.clone());
                }
                c.as_object_mut().map(|o| o.remove("Stats"));
                a.as_object_mut().map(|o| o.remove("Stats"));
            }
            json_reduce(&mut c, mode);
            json_reduce(&mut a, mode);
            let (cs, as_) = (
                serde_json::to_string_pretty(&c).unwrap_or_default(),
                serde_json::to_string_pretty(&a).unwrap_or_default(),
            );
            same("stdout", &cs, &as_)?;
            same("stderr", &c_err, &a_err)
        }
        "models" | "optimum" | "consequences" => {
            same_code()?;
            let (cb, ab) = (blocks(&c_out), blocks(&a_out));
            same("head", &cb.head.join("\n"), &ab.head.join("\n"))?;
            let reduce = |b: &Blocks| -> Vec<Vec<String>> {
                match mode {
                    "models" => model_set(&b.models),
                    "optimum" => {
                        // optN: the blocks from the last `Answer: 1` on; opt: the last.
                        let optimal = b.tail.iter().any(|l| l.contains("Optimal "));
                        let start = if optimal {
                            b.models
                                .iter()
                                .rposition(|m| m[0].ends_with("Answer: 1 (Time: T)"))
                                .unwrap_or(0)
                        } else {
                            b.models.len().saturating_sub(1)
                        };
                        model_set(&b.models[start..])
                    }
                    _ => b
                        .models
                        .last()
                        .map(|m| {
                            vec![
                                m.iter()
                                    .filter(|l| !l.contains("Consequences:"))
                                    .cloned()
                                    .collect(),
                            ]
                        })
                        .unwrap_or_default(),
                }
            };
            // An incomplete enumeration may stop at other models: only their costs count.
            let incomplete = cb
                .tail
                .iter()
                .any(|l| l.starts_with("Models") && l.ends_with('+'));
            let strip = |v: Vec<Vec<String>>| -> Vec<Vec<String>> {
                if mode == "optimum" && incomplete {
                    v.into_iter()
                        .map(|m| {
                            m.into_iter()
                                .filter(|l| {
                                    l.starts_with("Answer") || l.starts_with("Optimization")
                                })
                                .collect()
                        })
                        .collect()
                } else {
                    v
                }
            };
            let (cm, am) = (strip(reduce(&cb)), strip(reduce(&ab)));
            if cm != am {
                return Err(format!("models: clingo {cm:?}, aspire {am:?}"));
            }
            let (ct, at) = if mode == "models" {
                (cb.tail.clone(), ab.tail.clone())
            } else {
                (mask_models_line(&cb.tail), mask_models_line(&ab.tail))
            };
            same("summary", &ct.join("\n"), &at.join("\n"))?;
            same("stderr", &c_err, &a_err)
        }
        "stats-text" => {
            same_code()?;
            let cut = |s: &str| -> (String, bool) {
                let lines: Vec<&str> = s.lines().collect();
                let i = lines
                    .iter()
                    .position(|l| l.starts_with("CPU Time"))
                    .map_or(lines.len(), |i| i + 1);
                (lines[..i].join("\n"), lines.len() > i + 1)
            };
            let ((c, _), (a, more)) = (cut(&c_out), cut(&a_out));
            same("stdout", &c, &a)?;
            if !more {
                return Err("no statistics after the summary".into());
            }
            same("stderr", &c_err, &a_err)
        }
        "text-program" => {
            if ours.code != 0 {
                return Err(format!("--text exit code {}: {}", ours.code, ours.stderr));
            }
            if ours.stdout.starts_with("asp ") && !ours.stdout.contains('\n') {
                return Err("aspif without lines".into());
            }
            let args: Vec<String> = ["--outf=2", "0", "--opt-mode=enum", "-"]
                .iter()
                .map(|s| s.to_string())
                .collect();
            let solved = run_with(&args, None, None, Some(&ours.stdout));
            let mine = answer_sets(&solved.stdout)?;
            let theirs = answer_sets(case["stdout"].as_str().unwrap_or(""))?;
            if mine != theirs {
                return Err(format!(
                    "answer sets of the text: {mine:?}, clingo: {theirs:?}\n{}",
                    ours.stdout
                ));
            }
            Ok(())
        }
        "refused" => {
            if ours.code != 1 || !ours.stderr.contains("not supported by aspire") {
                return Err(format!("not refused: exit {}, {}", ours.code, ours.stderr));
            }
            Ok(())
        }
        "help" => {
            same_code()?;
            if !a_out.starts_with("NAME version V\nusage: aspire") {
                return Err(format!("help text: {a_out}"));
            }
            Ok(())
        }
        "version" => {
            same_code()?;
            same(
                "version",
                c_out.lines().next().unwrap_or(""),
                a_out.lines().next().unwrap_or(""),
            )
        }
        other => Err(format!("unknown compare mode {other}")),
    }
}

#[test]
fn the_cli_behaves_as_clingo() {
    let path = root().join("tests/cli/clingo.json");
    let text = std::fs::read_to_string(&path).expect("tests/cli/clingo.json is readable");
    let cases: Vec<Value> = serde_json::from_str(&text).expect("clingo.json is JSON");
    let filter = std::env::var("ASPIRE_CLI_CASE").ok();
    let mut failures: Vec<(String, String)> = Vec::new();
    let mut count = 0;
    for case in &cases {
        let name = case["name"].as_str().unwrap_or("?").to_string();
        if filter.as_ref().is_some_and(|f| !name.contains(f.as_str())) {
            continue;
        }
        count += 1;
        let args: Vec<String> = case["args"]
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(|a| a.as_str().map(str::to_string))
            .collect();
        let ours = run(&args);
        if let Err(e) = compare(case, &ours) {
            failures.push((name, e));
        }
    }
    for (name, e) in &failures {
        eprintln!("FAIL {name}: {e}");
    }
    eprintln!(
        "{} of {count} invocations as clingo",
        count - failures.len()
    );
    assert!(count >= 150 || filter.is_some(), "at least 150 invocations");
    assert!(
        failures.is_empty(),
        "{} invocations differ from clingo",
        failures.len()
    );
}
