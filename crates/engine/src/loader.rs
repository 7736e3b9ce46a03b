//! Loading program text: files, standard input, strings, and `#include`.
//!
//! The loader is the only place (besides the CLI) that reads the file system. It parses
//! each text with `aspire-syntax` and follows `#include "path".` statements, resolving a
//! path relative to the directory of the including file (clingo's rule; the command
//! line's files are relative to the working directory). A file included twice is read
//! once, with clingo's `file-included` warning. `#include <incmode>.` is recorded as a
//! request for clingo's incremental mode, which the caller runs.
//!
//! Every problem is a [`Diagnostic`] with the span of the `#include` (or none for
//! command-line files), in clingo's words: `file could not be opened:` followed by the
//! path. Files and standard input are read as bytes and decoded by
//! [`SourceMap::add_bytes`], so text that is not UTF-8 is an error at the line and
//! column of its first invalid sequence.

use aspire_base::{Diagnostic, Diagnostics, FileId, HashSet, Severity, SourceMap, Span, Strings};
use aspire_syntax::ast::{IncludeTarget, Program, StatementKind};
use std::io::Read;
use std::path::{Path, PathBuf};

/// What kind of input a file holds, decided by its extension.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum InputKind {
    /// A logic program in clingo's language (any extension but `.al`).
    Lp,
    /// An action description in AL.
    Al,
}

impl InputKind {
    /// The kind of `path` (`.al` is AL, everything else a logic program).
    pub fn of(path: &str) -> InputKind {
        if path.ends_with(".al") {
            InputKind::Al
        } else {
            InputKind::Lp
        }
    }
}

/// One loaded text, parsed.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// The file in the source map.
    pub file: FileId,
    /// What kind of input it is.
    pub kind: InputKind,
    /// The parsed program (for AL input: empty; the AL front end reads `file`).
    pub program: Program,
}

/// Reads and parses input, following `#include`s.
#[derive(Debug, Default)]
pub struct Loader {
    seen: HashSet<PathBuf>,
    /// The texts loaded so far, in load order (an included file comes right after the
    /// file that includes it is parsed, before the next command-line file).
    pub loaded: Vec<Loaded>,
    /// Whether some file said `#include <incmode>.`
    pub incmode: bool,
}

impl Loader {
    /// An empty loader.
    pub fn new() -> Loader {
        Loader::default()
    }

    /// Loads a command-line file (`-` is standard input).
    pub fn load_path(
        &mut self,
        path: &str,
        sources: &mut SourceMap,
        strings: &mut Strings,
        diags: &mut Diagnostics,
    ) {
        if path == "-" {
            let mut bytes = Vec::new();
            if let Err(e) = std::io::stdin().read_to_end(&mut bytes) {
                diags.push(Diagnostic::global_error(format!(
                    "file could not be opened:\n  <stdin>: {e}"
                )));
                return;
            }
            self.load_bytes("<stdin>", bytes, InputKind::Lp, sources, strings, diags);
            return;
        }
        self.load_file(Path::new(path), None, sources, strings, diags);
    }

    /// Loads the text of a file named `name` (no file system access except includes).
    #[allow(clippy::too_many_arguments)]
    pub fn load_text(
        &mut self,
        name: &str,
        text: String,
        kind: InputKind,
        dir: Option<&Path>,
        sources: &mut SourceMap,
        strings: &mut Strings,
        diags: &mut Diagnostics,
    ) {
        let file = sources.add(name, text);
        self.load_added(file, kind, dir, sources, strings, diags);
    }

    /// Loads text given as bytes (standard input): text that is not UTF-8 is an error
    /// at its first invalid sequence (`aspire_base::decode`).
    pub fn load_bytes(
        &mut self,
        name: &str,
        bytes: Vec<u8>,
        kind: InputKind,
        sources: &mut SourceMap,
        strings: &mut Strings,
        diags: &mut Diagnostics,
    ) {
        match sources.add_bytes(name, bytes) {
            Ok(file) => self.load_added(file, kind, None, sources, strings, diags),
            Err(d) => diags.push(d),
        }
    }

    /// Parses file `file` of `sources` and follows its includes.
    fn load_added(
        &mut self,
        file: FileId,
        kind: InputKind,
        dir: Option<&Path>,
        sources: &mut SourceMap,
        strings: &mut Strings,
        diags: &mut Diagnostics,
    ) {
        if kind == InputKind::Al {
            self.loaded.push(Loaded {
                file,
                kind,
                program: Program::default(),
            });
            return;
        }
        let parse = aspire_syntax::parse(sources, file, strings);
        let mut d = parse.diagnostics;
        diags.append(&mut d);
        let includes: Vec<(Span, IncludeTarget)> = parse
            .program
            .statements
            .iter()
            .filter_map(|s| match &s.kind {
                StatementKind::Include(t) => Some((s.span, *t)),
                _ => None,
            })
            .collect();
        self.loaded.push(Loaded {
            file,
            kind,
            program: parse.program,
        });
        let base = dir.map(Path::to_path_buf).unwrap_or_default();
        for (span, target) in includes {
            match target {
                IncludeTarget::File(p) => {
                    let rel = strings.resolve(p).to_string();
                    let path = if Path::new(&rel).is_absolute() {
                        PathBuf::from(&rel)
                    } else {
                        base.join(&rel)
                    };
                    self.load_file(&path, Some(span), sources, strings, diags);
                }
                IncludeTarget::Library(l) => match strings.resolve(l) {
                    "incmode" => self.incmode = true,
                    other => diags.push(Diagnostic::error(
                        span,
                        format!("file could not be opened:\n  <{other}>"),
                    )),
                },
            }
        }
    }

    fn load_file(
        &mut self,
        path: &Path,
        from: Option<Span>,
        sources: &mut SourceMap,
        strings: &mut Strings,
        diags: &mut Diagnostics,
    ) {
        let shown = path.display().to_string();
        let key = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
        if self.seen.contains(&key) {
            if let Some(span) = from {
                diags.push(Diagnostic::new(
                    Severity::Warning,
                    Some(span),
                    format!("already included file:\n  {shown}"),
                ));
            }
            return;
        }
        let bytes = match std::fs::read(path) {
            Ok(bytes) => bytes,
            Err(_) => {
                diags.push(Diagnostic::new(
                    Severity::Error,
                    from,
                    format!("file could not be opened:\n  {shown}"),
                ));
                return;
            }
        };
        self.seen.insert(key);
        let dir = path.parent().map(Path::to_path_buf);
        let kind = InputKind::of(&shown);
        match sources.add_bytes(shown, bytes) {
            Ok(file) => self.load_added(file, kind, dir.as_deref(), sources, strings, diags),
            Err(d) => diags.push(d),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmpdir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("aspire-loader-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).expect("temp dir");
        d
    }

    #[test]
    fn includes_are_relative_to_the_including_file() {
        let d = tmpdir("rel");
        std::fs::create_dir_all(d.join("sub")).unwrap();
        std::fs::write(d.join("main.lp"), "#include \"sub/a.lp\".\nm.\n").unwrap();
        std::fs::write(d.join("sub/a.lp"), "#include \"b.lp\".\na.\n").unwrap();
        std::fs::write(d.join("sub/b.lp"), "b.\n#include \"a.lp\".\n").unwrap();
        let (mut sources, mut strings, mut diags) =
            (SourceMap::new(), Strings::new(), Diagnostics::new());
        let mut l = Loader::new();
        l.load_path(
            d.join("main.lp").to_str().unwrap(),
            &mut sources,
            &mut strings,
            &mut diags,
        );
        assert_eq!(l.loaded.len(), 3, "{}", diags.render(&sources));
        // b.lp includes a.lp again: one warning, no error.
        assert!(!diags.has_errors());
        assert_eq!(diags.len(), 1);
        assert!(diags.render(&sources).contains("already included file"));
    }

    #[test]
    fn missing_include_is_an_error_at_the_directive() {
        let d = tmpdir("missing");
        std::fs::write(d.join("m.lp"), "a.\n#include \"nope.lp\".\n").unwrap();
        let (mut sources, mut strings, mut diags) =
            (SourceMap::new(), Strings::new(), Diagnostics::new());
        let mut l = Loader::new();
        l.load_path(
            d.join("m.lp").to_str().unwrap(),
            &mut sources,
            &mut strings,
            &mut diags,
        );
        let text = diags
            .iter()
            .map(|x| x.render_plain(&sources))
            .collect::<String>();
        assert!(text.contains("m.lp:2:1-"), "{text}");
        assert!(
            text.contains("error: file could not be opened:\n  "),
            "{text}"
        );
    }

    #[test]
    fn incmode_is_recorded() {
        let (mut sources, mut strings, mut diags) =
            (SourceMap::new(), Strings::new(), Diagnostics::new());
        let mut l = Loader::new();
        l.load_text(
            "t.lp",
            "#include <incmode>.\n".into(),
            InputKind::Lp,
            None,
            &mut sources,
            &mut strings,
            &mut diags,
        );
        assert!(l.incmode);
        assert!(diags.is_empty());
    }
}
