//! Tidiness rules of STYLE.md that a test can hold the code base to.
//!
//! - Every Rust source file starts with a `//!` essay: what the module does (habit 1).
//! - No source file grows past 1000 lines (STYLE.md aims at 100–400 and asks to split
//!   above ~600; this is the hard ceiling).
//! - No `todo!()` or `unimplemented!()` in library or binary code.
//! - Files over ~600 lines are named (a warning, not a failure).
//! - Each crate depends on exactly the crates that docs/ARCHITECTURE.md's "Crate graph"
//!   draws an arrow to.
//! - In ground, engine and agent, the files of one folder do not use each other in a
//!   circle (see `tidy/modgraph.rs` for how the graph is read); circles among
//!   sub-folders only are printed as notes.

#[path = "tidy/modgraph.rs"]
mod modgraph;

use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<_> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    entries.sort();
    for p in entries {
        let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if p.is_dir() {
            if name != "target" && name != "snapshots" && !name.starts_with('.') {
                rust_files(&p, out);
            }
        } else if name.ends_with(".rs") {
            out.push(p);
        }
    }
}

fn workspace_files() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files = Vec::new();
    for dir in ["crates", "tests", "benches"] {
        rust_files(&root.join(dir), &mut files);
    }
    files
}

#[test]
fn every_source_file_starts_with_a_module_essay() {
    let missing: Vec<String> = workspace_files()
        .into_iter()
        .filter(|p| {
            let text = std::fs::read_to_string(p).unwrap_or_default();
            // Inner attributes (`#![allow(…)]`) may come before the essay.
            let first = text
                .lines()
                .map(str::trim)
                .find(|l| !l.is_empty() && !l.starts_with("#!["));
            !first.is_some_and(|l| l.starts_with("//!"))
        })
        .map(|p| p.display().to_string())
        .collect();
    assert!(
        missing.is_empty(),
        "files without a leading //! doc:\n{}",
        missing.join("\n")
    );
}

#[test]
fn no_source_file_is_huge() {
    let huge: Vec<String> = workspace_files()
        .into_iter()
        .filter_map(|p| {
            let n = std::fs::read_to_string(&p)
                .unwrap_or_default()
                .lines()
                .count();
            (n > 1000).then(|| format!("{} ({n} lines)", p.display()))
        })
        .collect();
    assert!(huge.is_empty(), "split these files:\n{}", huge.join("\n"));
}

#[test]
fn no_stubs_in_library_code() {
    let stubs: Vec<String> = workspace_files()
        .into_iter()
        .filter(|p| p.components().any(|c| c.as_os_str() == "src"))
        .filter(|p| {
            let text = std::fs::read_to_string(p).unwrap_or_default();
            text.contains("todo!(") || text.contains("unimplemented!(")
        })
        .map(|p| p.display().to_string())
        .collect();
    assert!(stubs.is_empty(), "stubs left in:\n{}", stubs.join("\n"));
}

/// A file over this many lines gets a warning (STYLE.md: split above ~600).
const LONG_FILE: usize = 600;

#[test]
fn long_files_are_named() {
    let mut long: Vec<(usize, String)> = workspace_files()
        .into_iter()
        .filter_map(|p| {
            let n = std::fs::read_to_string(&p)
                .unwrap_or_default()
                .lines()
                .count();
            (n > LONG_FILE).then(|| (n, p.display().to_string()))
        })
        .collect();
    long.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)));
    for (n, p) in &long {
        eprintln!("warning: {p} has {n} lines (STYLE.md: split above ~{LONG_FILE})");
    }
}

// ---------------------------------------------------------------------------------
// The crate graph against the arrows of docs/ARCHITECTURE.md.

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The aspire crates a `Cargo.toml` lists under `[dependencies]`, without the `aspire-`
/// prefix (dev- and build-dependencies are not part of the drawn graph).
fn manifest_dependencies(text: &str) -> Vec<String> {
    let mut deps = Vec::new();
    let mut in_deps = false;
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            in_deps = line == "[dependencies]";
            continue;
        }
        if !in_deps {
            continue;
        }
        let key = line
            .split(|c: char| c == '.' || c == '=' || c.is_whitespace())
            .next()
            .unwrap_or("");
        if let Some(name) = key.strip_prefix("aspire-") {
            deps.push(name.to_string());
        }
    }
    deps.sort();
    deps
}

/// The arrows of the "Crate graph" section: lines `- engine → ground, solve, …`.
fn drawn_arrows(architecture: &str) -> Vec<(String, Vec<String>)> {
    let mut arrows = Vec::new();
    let mut in_section = false;
    for line in architecture.lines() {
        if let Some(title) = line.strip_prefix("## ") {
            in_section = title.trim() == "Crate graph";
            continue;
        }
        if !in_section {
            continue;
        }
        let Some(arrow) = line.strip_prefix("- ") else {
            continue;
        };
        let Some((from, to)) = arrow.split_once('→') else {
            continue;
        };
        let mut to: Vec<String> = to
            .split(',')
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty())
            .collect();
        to.sort();
        arrows.push((from.trim().to_string(), to));
    }
    arrows
}

#[test]
fn crate_dependencies_are_the_drawn_arrows() {
    let root = root();
    let architecture = std::fs::read_to_string(root.join("docs/ARCHITECTURE.md"))
        .expect("docs/ARCHITECTURE.md is readable");
    let arrows = drawn_arrows(&architecture);
    assert!(
        !arrows.is_empty(),
        "docs/ARCHITECTURE.md has no arrows under \"## Crate graph\""
    );
    let mut crates: Vec<String> = std::fs::read_dir(root.join("crates"))
        .expect("crates/ is readable")
        .filter_map(|e| e.ok())
        .filter(|e| e.path().join("Cargo.toml").is_file())
        .filter_map(|e| e.file_name().to_str().map(str::to_string))
        .collect();
    crates.sort();
    let mut problems = Vec::new();
    for (from, _) in &arrows {
        if !crates.contains(from) {
            problems.push(format!("an arrow starts at `{from}`, which is not a crate"));
        }
    }
    for krate in &crates {
        let manifest = std::fs::read_to_string(root.join("crates").join(krate).join("Cargo.toml"))
            .expect("a crate's Cargo.toml is readable");
        let deps = manifest_dependencies(&manifest);
        let drawn: Vec<String> = arrows
            .iter()
            .filter(|(from, _)| from == krate)
            .flat_map(|(_, to)| to.iter().cloned())
            .collect();
        for d in &deps {
            if !drawn.contains(d) {
                problems.push(format!(
                    "{krate} depends on {d}, but no arrow {krate} → {d} is drawn"
                ));
            }
        }
        for d in &drawn {
            if !deps.contains(d) {
                problems.push(format!(
                    "the arrow {krate} → {d} is drawn, but {krate} does not depend on {d}"
                ));
            }
        }
        let to = if deps.is_empty() {
            "(no aspire crate)".to_string()
        } else {
            deps.join(", ")
        };
        eprintln!("crate graph: {krate} → {to}");
    }
    assert!(
        problems.is_empty(),
        "docs/ARCHITECTURE.md's crate graph and the manifests disagree:\n{}",
        problems.join("\n")
    );
}

// ---------------------------------------------------------------------------------
// No circles between the files of one folder.

#[test]
fn no_circles_between_the_files_of_a_folder() {
    let mut circles = Vec::new();
    for krate in ["ground", "engine", "agent"] {
        let src = root().join("crates").join(krate).join("src");
        let mut files = Vec::new();
        rust_files(&src, &mut files);
        for f in modgraph::folders(&src, &files) {
            eprintln!(
                "module graph of {krate}: {}: {} files, {} sub-folders, {} edges, {} file circles",
                f.name,
                f.files,
                f.folders,
                f.edges,
                f.file_circles.len()
            );
            for c in &f.folder_circles {
                eprintln!(
                    "note: {krate} {}: a circle between sub-folders: {c}",
                    f.name
                );
            }
            circles.extend(
                f.file_circles
                    .iter()
                    .map(|c| format!("{krate} {}: {c}", f.name)),
            );
        }
    }
    assert!(
        circles.is_empty(),
        "files of one folder use each other in a circle:\n{}",
        circles.join("\n")
    );
}

#[test]
fn the_module_graph_reader_reads_what_it_should() {
    use modgraph::{code_only, expand_use_tree, referenced_paths, resolve, without_test_modules};
    assert_eq!(
        expand_use_tree("crate::{a::{self, B}, c::d as e, f::*}"),
        vec![
            vec!["crate", "a"],
            vec!["crate", "a", "B"],
            vec!["crate", "c", "d"],
            vec!["crate", "f"],
        ]
    );
    let code = code_only("// use crate::x;\nlet s = \"crate::y\"; let c = '{'; crate::z::f();");
    assert_eq!(referenced_paths(&code), vec![vec!["crate", "z", "f"]]);
    let stripped = without_test_modules("a();\n#[cfg(test)]\nmod tests { fn t() { b(); } }\nc();");
    assert!(stripped.contains("a()") && stripped.contains("c()") && !stripped.contains("b()"));
    let kept = without_test_modules("#[cfg(test)]\nmod testutil;\npub use x::Y;");
    assert!(kept.contains("pub use x::Y"));
    let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    let modules = vec![s(&[]), s(&["x"]), s(&["x", "y"])];
    let from = s(&["x", "y"]);
    assert_eq!(
        resolve(&s(&["super", "Item"]), &from, &modules),
        Some(s(&["x"]))
    );
    assert_eq!(
        resolve(&s(&["crate", "x", "y", "f"]), &from, &modules),
        Some(s(&["x", "y"]))
    );
    assert_eq!(
        resolve(&s(&["y", "f"]), &s(&["x"]), &modules),
        Some(s(&["x", "y"]))
    );
    assert_eq!(resolve(&s(&["std", "mem"]), &from, &modules), None);
}
