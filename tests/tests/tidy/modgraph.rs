//! The module graph of one crate, read from its sources: which module's code names
//! which module, and the circles this makes between the files of one folder.
//!
//! A file's module path follows from where it sits (`lib.rs` is the crate root, `a.rs`
//! and `a/mod.rs` are `a`, `a/b.rs` is `a::b`). Its code (comments, strings and
//! `#[cfg(test)]` modules left out: tests may use what they like) names a module by a
//! `use` tree or by a path written inline: `crate::a::b`, `super::x`, `self::x`, or a
//! child module by its name. A path names the longest prefix of it that is a module,
//! so `crate::a::b::Item` names `a::b`, and a re-export (`pub use b::Item;` in `a`) is a
//! use of `b` by `a`.
//!
//! A *folder* is a module with children. Its nodes are its own file and its children,
//! a child with children of its own standing for its whole subtree (a sub-folder). A
//! circle among nodes that contains a file (`a.rs` names `b.rs`, which names `a.rs`,
//! directly or through other nodes of the folder) is what the tidy test refuses;
//! circles among sub-folders only are reported apart, as notes.

use std::path::{Path, PathBuf};

/// `text` with comments, string and character literals blanked (newlines kept), so that
/// what remains is code.
pub fn code_only(text: &str) -> String {
    let b = text.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    let blank = |out: &mut Vec<u8>, c: u8| out.push(if c == b'\n' { b'\n' } else { b' ' });
    while i < b.len() {
        let c = b[i];
        if c == b'/' && b.get(i + 1) == Some(&b'/') {
            while i < b.len() && b[i] != b'\n' {
                out.push(b' ');
                i += 1;
            }
        } else if c == b'/' && b.get(i + 1) == Some(&b'*') {
            let mut depth = 0;
            while i < b.len() {
                if b[i] == b'/' && b.get(i + 1) == Some(&b'*') {
                    depth += 1;
                    out.extend_from_slice(b"  ");
                    i += 2;
                } else if b[i] == b'*' && b.get(i + 1) == Some(&b'/') {
                    depth -= 1;
                    out.extend_from_slice(b"  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    blank(&mut out, b[i]);
                    i += 1;
                }
            }
        } else if c == b'r'
            && (b.get(i + 1) == Some(&b'"') || b.get(i + 1) == Some(&b'#'))
            && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_'))
        {
            // A raw string r"…" or r#"…"#.
            let mut j = i + 1;
            let mut hashes = 0;
            while b.get(j) == Some(&b'#') {
                hashes += 1;
                j += 1;
            }
            if b.get(j) != Some(&b'"') {
                out.push(c);
                i += 1;
                continue;
            }
            j += 1;
            loop {
                if j >= b.len() {
                    break;
                }
                if b[j] == b'"' && (0..hashes).all(|h| b.get(j + 1 + h) == Some(&b'#')) {
                    j += 1 + hashes;
                    break;
                }
                j += 1;
            }
            for &x in &b[i..j.min(b.len())] {
                blank(&mut out, x);
            }
            i = j;
        } else if c == b'"' {
            out.push(b' ');
            i += 1;
            while i < b.len() && b[i] != b'"' {
                if b[i] == b'\\' {
                    blank(&mut out, b[i]);
                    i += 1;
                }
                if i < b.len() {
                    blank(&mut out, b[i]);
                    i += 1;
                }
            }
            out.push(b' ');
            i += 1;
        } else if c == b'\'' {
            // A character literal ('x', '\n', '\u{..}') or a lifetime ('a).
            let end = if b.get(i + 1) == Some(&b'\\') {
                b[i + 2..]
                    .iter()
                    .position(|&x| x == b'\'')
                    .map(|p| i + 2 + p)
            } else {
                let ch = text[i + 1..].chars().next().map_or(1, char::len_utf8);
                (b.get(i + 1 + ch) == Some(&b'\'')).then_some(i + 1 + ch)
            };
            match end {
                Some(e) => {
                    for &x in &b[i..=e] {
                        blank(&mut out, x);
                    }
                    i = e + 1;
                }
                None => {
                    out.push(c);
                    i += 1;
                }
            }
        } else {
            out.push(c);
            i += 1;
        }
    }
    String::from_utf8(out).unwrap_or_default()
}

/// `code` without its `#[cfg(test)] mod name { … }` blocks: test code may use what it
/// likes.
pub fn without_test_modules(code: &str) -> String {
    let mut out = String::with_capacity(code.len());
    let mut rest = code;
    while let Some(at) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..at]);
        let after = &rest[at + "#[cfg(test)]".len()..];
        let trimmed = after.trim_start();
        let is_block = trimmed.starts_with("mod ")
            && trimmed
                .find(['{', ';'])
                .is_some_and(|p| trimmed.as_bytes()[p] == b'{');
        if !is_block {
            out.push_str("#[cfg(test)]");
            rest = after;
            continue;
        }
        let open = after.find('{').expect("checked above");
        let mut depth = 0usize;
        let mut end = after.len();
        for (k, ch) in after[open..].char_indices() {
            match ch {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        end = open + k + 1;
                        break;
                    }
                }
                _ => {}
            }
        }
        rest = &after[end..];
    }
    out.push_str(rest);
    out
}

/// The paths a `use` tree names (`a::{b, c::d}` gives `a::b` and `a::c::d`; `self` in a
/// group names the group's prefix; `*` and aliases end a path).
pub fn expand_use_tree(tree: &str) -> Vec<Vec<String>> {
    fn tokens(s: &str) -> Vec<String> {
        let mut t = Vec::new();
        let mut cur = String::new();
        let mut chars = s.chars().peekable();
        while let Some(c) = chars.next() {
            if c.is_alphanumeric() || c == '_' {
                cur.push(c);
                continue;
            }
            if !cur.is_empty() {
                t.push(std::mem::take(&mut cur));
            }
            match c {
                ':' if chars.peek() == Some(&':') => {
                    chars.next();
                    t.push("::".into());
                }
                '{' | '}' | ',' | '*' => t.push(c.to_string()),
                _ => {}
            }
        }
        if !cur.is_empty() {
            t.push(cur);
        }
        t
    }
    fn walk(t: &[String], i: &mut usize, prefix: &[String], out: &mut Vec<Vec<String>>) {
        let mut path = prefix.to_vec();
        while *i < t.len() {
            match t[*i].as_str() {
                "::" => *i += 1,
                "{" => {
                    *i += 1;
                    loop {
                        walk(t, i, &path, out);
                        if t.get(*i).map(String::as_str) == Some(",") {
                            *i += 1;
                        }
                        match t.get(*i).map(String::as_str) {
                            Some("}") => {
                                *i += 1;
                                break;
                            }
                            None => break,
                            _ => {}
                        }
                    }
                    return;
                }
                "," | "}" => break,
                "*" => {
                    *i += 1;
                    break;
                }
                "as" => {
                    *i += 2;
                    break;
                }
                "self" if !path.is_empty() => *i += 1,
                seg => {
                    path.push(seg.to_string());
                    *i += 1;
                }
            }
        }
        if !path.is_empty() {
            out.push(path);
        }
    }
    let t = tokens(tree);
    let mut out = Vec::new();
    let mut i = 0;
    walk(&t, &mut i, &[], &mut out);
    out
}

/// The module paths one file's code refers to: `use` trees and paths written inline
/// (`crate::a::b`, `super::x`, `child::f()`), each as it is written.
pub fn referenced_paths(code: &str) -> Vec<Vec<String>> {
    let mut paths = Vec::new();
    // `use` declarations, with their visibility.
    let bytes = code.as_bytes();
    let mut k = 0;
    while let Some(p) = code[k..].find("use ") {
        let at = k + p;
        k = at + 4;
        let before_ok = at == 0 || {
            let c = bytes[at - 1];
            c.is_ascii_whitespace() || c == b')' || c == b';' || c == b'{' || c == b'}'
        };
        if !before_ok {
            continue;
        }
        let Some(end) = code[at..].find(';') else {
            break;
        };
        paths.extend(expand_use_tree(&code[at + 4..at + end]));
        k = at + end;
    }
    // Inline paths: an identifier followed by `::`.
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        let starts = (c.is_ascii_alphabetic() || c == b'_')
            && (i == 0
                || !(bytes[i - 1].is_ascii_alphanumeric()
                    || bytes[i - 1] == b'_'
                    || bytes[i - 1] == b':'));
        if !starts {
            i += 1;
            continue;
        }
        let mut path = Vec::new();
        let mut j = i;
        loop {
            let s = j;
            while j < bytes.len() && (bytes[j].is_ascii_alphanumeric() || bytes[j] == b'_') {
                j += 1;
            }
            if s == j {
                break;
            }
            path.push(code[s..j].to_string());
            if code[j..].starts_with("::") {
                j += 2;
            } else {
                break;
            }
        }
        if path.len() > 1 {
            paths.push(path);
        }
        i = j.max(i + 1);
    }
    paths
}

/// The module (one of `modules`) that `path`, written in `from`, names: its longest
/// prefix that is a module, after `crate`, `super` and `self` are resolved.
pub fn resolve(path: &[String], from: &[String], modules: &[Vec<String>]) -> Option<Vec<String>> {
    let mut abs: Vec<String>;
    let mut rest = path;
    match path.first().map(String::as_str) {
        Some("crate") => {
            abs = Vec::new();
            rest = &path[1..];
        }
        Some("self") => {
            abs = from.to_vec();
            rest = &path[1..];
        }
        Some("super") => {
            abs = from.to_vec();
            while rest.first().map(String::as_str) == Some("super") {
                abs.pop()?;
                rest = &rest[1..];
            }
        }
        Some(first) => {
            // A child module of the file's module, named without `self::`.
            let mut child = from.to_vec();
            child.push(first.to_string());
            if !modules.contains(&child) {
                return None;
            }
            abs = from.to_vec();
        }
        None => return None,
    }
    let mut best = modules.contains(&abs).then(|| abs.clone());
    for seg in rest {
        abs.push(seg.clone());
        if modules.contains(&abs) {
            best = Some(abs.clone());
        } else {
            break;
        }
    }
    best
}

/// One source file of a crate and its module path.
struct SourceFile {
    rel: String,
    module: Vec<String>,
    code: String,
}

/// The module path of the file at `rel` (relative to `src/`, with `/`).
fn module_path(rel: &str) -> Vec<String> {
    let mut module: Vec<String> = rel
        .trim_end_matches(".rs")
        .split('/')
        .map(str::to_string)
        .collect();
    if matches!(
        module.last().map(String::as_str),
        Some("mod" | "lib" | "main")
    ) {
        module.pop();
    }
    module
}

fn crate_sources(src: &Path, files: &[PathBuf]) -> Vec<SourceFile> {
    files
        .iter()
        .filter_map(|p| {
            let rel = p.strip_prefix(src).ok()?.to_str()?.replace('\\', "/");
            let module = module_path(&rel);
            // Test modules in files of their own may use what they like.
            if module.last().is_some_and(|m| m == "tests") {
                return None;
            }
            let text = std::fs::read_to_string(p).ok()?;
            Some(SourceFile {
                rel,
                module,
                code: without_test_modules(&code_only(&text)),
            })
        })
        .collect()
}

/// The module graph of one folder.
pub struct Folder {
    /// `src` or `src/a/b`.
    pub name: String,
    /// Its files (its own and its children that have no children).
    pub files: usize,
    /// Its sub-folders.
    pub folders: usize,
    /// Edges between its nodes.
    pub edges: usize,
    /// Circles with a file in them, each as its edges (`a → b (the file naming b)`).
    pub file_circles: Vec<String>,
    /// Circles among sub-folders only.
    pub folder_circles: Vec<String>,
}

/// The folders of the crate whose sources are the `files` under `src`, with their
/// circles.
pub fn folders(src: &Path, files: &[PathBuf]) -> Vec<Folder> {
    let files = crate_sources(src, files);
    let modules: Vec<Vec<String>> = files.iter().map(|f| f.module.clone()).collect();
    let has_children = |m: &[String]| {
        modules
            .iter()
            .any(|c| c.len() == m.len() + 1 && c.starts_with(m))
    };
    // Module-level edges: from the module a file is to each module its code names.
    let mut edges: Vec<(&[String], Vec<String>, &str)> = Vec::new();
    for f in &files {
        for path in referenced_paths(&f.code) {
            if let Some(to) = resolve(&path, &f.module, &modules)
                && to != f.module
            {
                edges.push((&f.module, to, &f.rel));
            }
        }
    }
    let mut folder_modules: Vec<&Vec<String>> =
        modules.iter().filter(|m| has_children(m)).collect();
    folder_modules.sort();
    folder_modules.dedup();
    let mut out = Vec::new();
    for folder in folder_modules {
        // The node of a module in this folder: `None` for the folder's own file, the
        // child's name for anything in that child's subtree.
        let node_of = |m: &[String]| -> Option<Option<String>> {
            m.starts_with(folder).then(|| m.get(folder.len()).cloned())
        };
        let mut nodes: Vec<Option<String>> = modules.iter().filter_map(|m| node_of(m)).collect();
        nodes.sort();
        nodes.dedup();
        let is_file = |n: &Option<String>| match n {
            None => true,
            Some(c) => {
                let mut m = folder.clone();
                m.push(c.clone());
                !has_children(&m)
            }
        };
        let label = |n: &Option<String>| match n {
            None => "(own file)".to_string(),
            Some(c) if is_file(n) => format!("{c}.rs"),
            Some(c) => format!("{c}/"),
        };
        let mut adj: Vec<(usize, usize, &str)> = Vec::new();
        for (from, to, file) in &edges {
            let (Some(a), Some(b)) = (node_of(from), node_of(to)) else {
                continue;
            };
            if a == b {
                continue;
            }
            let ia = nodes
                .iter()
                .position(|n| *n == a)
                .expect("a node of the folder");
            let ib = nodes
                .iter()
                .position(|n| *n == b)
                .expect("a node of the folder");
            if !adj.iter().any(|(x, y, _)| *x == ia && *y == ib) {
                adj.push((ia, ib, file));
            }
        }
        let reaches: Vec<Vec<bool>> = (0..nodes.len())
            .map(|s| {
                let mut seen = vec![false; nodes.len()];
                let mut stack = vec![s];
                while let Some(u) = stack.pop() {
                    for &(x, y, _) in &adj {
                        if x == u && !seen[y] {
                            seen[y] = true;
                            stack.push(y);
                        }
                    }
                }
                seen
            })
            .collect();
        let name = if folder.is_empty() {
            "src".to_string()
        } else {
            format!("src/{}", folder.join("/"))
        };
        let mut f = Folder {
            name,
            files: nodes.iter().filter(|n| is_file(n)).count(),
            folders: nodes.iter().filter(|n| !is_file(n)).count(),
            edges: adj.len(),
            file_circles: Vec::new(),
            folder_circles: Vec::new(),
        };
        let mut done = vec![false; nodes.len()];
        for a in 0..nodes.len() {
            if done[a] || !reaches[a][a] {
                continue;
            }
            let members: Vec<usize> = (0..nodes.len())
                .filter(|&b| reaches[a][b] && reaches[b][a])
                .collect();
            for &m in &members {
                done[m] = true;
            }
            let via: Vec<String> = adj
                .iter()
                .filter(|(x, y, _)| members.contains(x) && members.contains(y))
                .map(|(x, y, file)| {
                    format!("{} → {} ({file})", label(&nodes[*x]), label(&nodes[*y]))
                })
                .collect();
            if members.iter().any(|&m| is_file(&nodes[m])) {
                f.file_circles.push(via.join(", "));
            } else {
                f.folder_circles.push(via.join(", "));
            }
        }
        out.push(f);
    }
    out
}
