//! `aspire agent` as a user runs it: every command of docs/agent-tutorial.md with the
//! output the tutorial shows (so the tutorial cannot drift from the program), the
//! files it quotes against the files themselves, the help, an option that is not the
//! agent's, and a directory of scenarios.
//!
//! The tutorial's commands are the `$ aspire …` lines of its `console` blocks; the lines
//! after one, up to the next command or the end of the block, are its output: standard
//! error, then standard output, or standard error alone when the command ends with
//! `> /dev/null`. A command succeeds unless its output says `*** ERROR`, and then it
//! exits with 65. Commands run in the repository's root. A block whose info string is a
//! language and a path (```al domain/examples/delivery/delivery.al) quotes that file: its
//! text must be part of the file.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The repository's root.
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Runs `aspire` with `args` in the repository's root: (exit code, stdout, stderr).
fn aspire(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_aspire"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("the aspire binary runs");
    (
        out.status.code().expect("the binary exits normally"),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A fenced block of the tutorial: its info string, its first line's number, its lines.
struct Block {
    info: String,
    line: usize,
    lines: Vec<String>,
}

fn blocks(text: &str) -> Vec<Block> {
    let mut out = Vec::new();
    let mut open: Option<Block> = None;
    for (i, l) in text.lines().enumerate() {
        match (open.take(), l.strip_prefix("```")) {
            (None, Some(info)) => {
                open = Some(Block {
                    info: info.trim().to_string(),
                    line: i + 1,
                    lines: Vec::new(),
                })
            }
            (Some(b), Some(_)) => out.push(b),
            (Some(mut b), None) => {
                b.lines.push(l.to_string());
                open = Some(b);
            }
            (None, None) => {}
        }
    }
    out
}

fn tutorial() -> String {
    std::fs::read_to_string(root().join("docs/agent-tutorial.md")).expect("the tutorial")
}

#[test]
fn the_tutorial_commands_print_what_it_shows() {
    let mut commands = 0;
    for b in blocks(&tutorial()).iter().filter(|b| b.info == "console") {
        let mut i = 0;
        while i < b.lines.len() {
            let Some(command) = b.lines[i].strip_prefix("$ ") else {
                panic!("line {}: output without a command", b.line + 1 + i);
            };
            let at = b.line + 1 + i;
            i += 1;
            let mut expected = Vec::new();
            while i < b.lines.len() && !b.lines[i].starts_with("$ ") {
                expected.push(b.lines[i].as_str());
                i += 1;
            }
            let mut words: Vec<&str> = command.split_whitespace().collect();
            assert_eq!(words.first(), Some(&"aspire"), "line {at}: {command}");
            let quiet = words.ends_with(&[">", "/dev/null"]);
            if quiet {
                words.truncate(words.len() - 2);
            }
            let (code, out, err) = aspire(&words[1..]);
            let shown = if quiet { err } else { err + &out };
            let expected = expected.join("\n");
            assert_eq!(
                shown.trim_end(),
                expected.trim_end(),
                "line {at}: `{command}` printed something else"
            );
            let want = if expected.contains("*** ERROR") {
                65
            } else {
                0
            };
            assert_eq!(code, want, "line {at}: `{command}`");
            commands += 1;
        }
    }
    assert!(commands >= 14, "the tutorial runs {commands} commands");
}

#[test]
fn the_tutorial_quotes_the_files_as_they_are() {
    let mut quoted = 0;
    for b in blocks(&tutorial()) {
        let Some((_, path)) = b.info.split_once(' ') else {
            continue;
        };
        let file = std::fs::read_to_string(root().join(path))
            .unwrap_or_else(|e| panic!("line {}: {path}: {e}", b.line));
        let text = b.lines.join("\n");
        assert!(
            file.contains(&text),
            "line {}: the block is not part of {path}",
            b.line
        );
        quoted += 1;
    }
    assert!(quoted >= 8, "the tutorial quotes {quoted} blocks");
}

#[test]
fn the_agent_has_its_own_help() {
    for args in [&["agent", "--help"][..], &["agent", "run", "--help"]] {
        let (code, out, _) = aspire(args);
        assert_eq!(code, 0, "{args:?}");
        assert!(out.starts_with("usage: aspire agent run"), "{out}");
        // The legend of the trace.
        assert!(
            out.contains("observed    what the robot saw at step K, before the step's action"),
            "{out}"
        );
        assert!(!out.contains("clasp"), "not clingo's help: {out}");
    }
}

#[test]
fn a_clingo_option_is_not_the_agents() {
    let (code, _, err) = aspire(&["agent", "run", "-n", "3"]);
    assert_eq!(code, 1);
    assert!(err.contains("unknown option: '-n'"), "{err}");
}

#[test]
fn a_directory_runs_its_scenarios_in_name_order() {
    let (code, out, err) = aspire(&["agent", "run", "domain/examples/delivery"]);
    assert_eq!(code, 0, "{err}");
    let names: Vec<&str> = out.lines().filter(|l| l.starts_with("== ")).collect();
    assert_eq!(
        names,
        ["== Delivery", "== A blocked road", "== No way through"]
    );
    assert_eq!(err, "", "the example has no warnings");
}

#[test]
fn json_lines_start_with_the_format_and_name_the_scenario() {
    let (code, out, _) = aspire(&[
        "agent",
        "run",
        "--json",
        "domain/examples/delivery/1-delivery.toml",
    ]);
    assert_eq!(code, 0);
    let first: serde_json::Value =
        serde_json::from_str(out.lines().next().expect("a first record")).expect("json");
    assert_eq!(first["type"], "start");
    assert_eq!(first["format"], "aspire-agent-trace");
    assert_eq!(first["version"], 1);
    for l in out.lines() {
        let v: serde_json::Value = serde_json::from_str(l).expect("json");
        assert_eq!(v["scenario"], "Delivery", "{l}");
    }
}

/// docs/agent-json.md lists, for each record type, exactly the keys the records have.
#[test]
fn the_json_schema_lists_every_key() {
    let doc = std::fs::read_to_string(root().join("docs/agent-json.md")).expect("the schema");
    let mut documented: std::collections::BTreeMap<String, Vec<String>> = Default::default();
    let mut section = None;
    for l in doc.lines() {
        if let Some(name) = l.strip_prefix("## `").and_then(|r| r.strip_suffix('`')) {
            section = Some(name.to_string());
        } else if let (Some(s), Some(row)) = (&section, l.strip_prefix("| `")) {
            let key = row.split('`').next().expect("a key");
            documented
                .entry(s.clone())
                .or_default()
                .push(key.to_string());
        }
    }
    let (_, out, _) = aspire(&[
        "agent",
        "run",
        "--json",
        "domain/examples/delivery/2-blocked-road.toml",
    ]);
    let mut seen: std::collections::BTreeMap<String, Vec<String>> = Default::default();
    for l in out.lines() {
        let v: serde_json::Value = serde_json::from_str(l).expect("json");
        let t = v["type"].as_str().expect("a type").to_string();
        let mut keys: Vec<String> = v.as_object().expect("an object").keys().cloned().collect();
        keys.sort();
        seen.insert(t, keys);
    }
    for keys in documented.values_mut() {
        keys.sort();
    }
    assert_eq!(documented, seen);
}
