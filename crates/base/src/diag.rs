//! Diagnostics in clingo's shape.
//!
//! Every error, warning and info message of aspire is a [`Diagnostic`]: a severity, an
//! optional primary span, a message (which may have further indented lines, as clingo's
//! `info: atom does not occur in any rule head:\n  q`), and notes with their own spans.
//! [`Diagnostic::render`] prints
//!
//! ```text
//! e.lp:1:6-7: error: syntax error, unexpected <IDENTIFIER>
//!   1 | p(X) q.
//!     |      ^
//! ```
//!
//! The first line is exactly clingo's; the snippet with a caret under the span is ours.
//! Libraries collect diagnostics in a [`Diagnostics`] sink and return it; only the CLI
//! decides exit codes.

use crate::span::{SourceMap, Span};
use std::fmt::Write as _;

/// How serious a diagnostic is. The names print as clingo prints them.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Severity {
    /// A note attached to another diagnostic.
    Note,
    /// Informational (clingo's `info:`), e.g. an atom that occurs in no rule head.
    Info,
    /// A warning.
    Warning,
    /// An error: the input is rejected.
    Error,
}

impl Severity {
    /// The word clingo prints for this severity.
    pub fn as_str(self) -> &'static str {
        match self {
            Severity::Note => "note",
            Severity::Info => "info",
            Severity::Warning => "warning",
            Severity::Error => "error",
        }
    }
}

/// One message about the input.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// How serious it is.
    pub severity: Severity,
    /// Where it is, if it is about a place in a file.
    pub span: Option<Span>,
    /// The message; lines after the first are printed as they are (clingo indents them).
    pub message: String,
    /// Further messages about other places (`note: 'X' is unsafe`).
    pub notes: Vec<(Option<Span>, String)>,
}

impl Diagnostic {
    /// A diagnostic of the given severity.
    pub fn new(severity: Severity, span: Option<Span>, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity,
            span,
            message: message.into(),
            notes: Vec::new(),
        }
    }
    /// An error at `span`.
    pub fn error(span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic::new(Severity::Error, Some(span), message)
    }
    /// A warning at `span`.
    pub fn warning(span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic::new(Severity::Warning, Some(span), message)
    }
    /// An info message at `span`.
    pub fn info(span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic::new(Severity::Info, Some(span), message)
    }
    /// An error about no place in particular.
    pub fn global_error(message: impl Into<String>) -> Diagnostic {
        Diagnostic::new(Severity::Error, None, message)
    }
    /// Adds a note.
    pub fn with_note(mut self, span: Option<Span>, message: impl Into<String>) -> Diagnostic {
        self.notes.push((span, message.into()));
        self
    }
    /// Whether this is an error.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }

    /// Renders the diagnostic with a source snippet, followed by a blank line (as clingo).
    pub fn render(&self, sources: &SourceMap) -> String {
        let mut out = String::new();
        render_one(
            &mut out,
            sources,
            self.span,
            self.severity,
            &self.message,
            true,
        );
        for (span, note) in &self.notes {
            render_one(&mut out, sources, *span, Severity::Note, note, false);
        }
        out.push('\n');
        out
    }

    /// Renders only clingo's lines (`file:line:col-col: error: message`, notes), no snippet.
    pub fn render_plain(&self, sources: &SourceMap) -> String {
        let mut out = String::new();
        render_one(
            &mut out,
            sources,
            self.span,
            self.severity,
            &self.message,
            false,
        );
        for (span, note) in &self.notes {
            render_one(&mut out, sources, *span, Severity::Note, note, false);
        }
        out.push('\n');
        out
    }
}

fn render_one(
    out: &mut String,
    sources: &SourceMap,
    span: Option<Span>,
    severity: Severity,
    message: &str,
    snippet: bool,
) {
    match span {
        Some(span) if sources.get(span.file).is_some() => {
            let _ = writeln!(
                out,
                "{}: {}: {}",
                sources.location(span),
                severity.as_str(),
                message
            );
            if snippet {
                write_snippet(out, sources, span);
            }
        }
        _ => {
            let _ = writeln!(out, "<input>: {}: {}", severity.as_str(), message);
        }
    }
}

/// The longest source line a snippet shows whole. Of a longer line (a fact file written
/// on one 100 MB line) the snippet shows this many bytes around the span, with `…`
/// where the line is cut.
const SNIPPET_WIDTH: usize = 160;

fn write_snippet(out: &mut String, sources: &SourceMap, span: Span) {
    let file = sources.file(span.file);
    let (line, col) = file.line_col(span.start);
    let (end_line, end_col) = file.line_col(span.end.max(span.start));
    let text = file.line_text(line);
    let at = (col.saturating_sub(1) as usize).min(text.len());
    let (from, to) = if text.len() <= SNIPPET_WIDTH {
        (0, text.len())
    } else {
        let mut from = at.saturating_sub(SNIPPET_WIDTH / 4);
        while !text.is_char_boundary(from) {
            from -= 1;
        }
        let mut to = (from + SNIPPET_WIDTH).min(text.len());
        while !text.is_char_boundary(to) {
            to -= 1;
        }
        (from, to)
    };
    let shown = &text[from..to];
    let lead = if from > 0 { "…" } else { "" };
    let trail = if to < text.len() { "…" } else { "" };
    // Tabs are kept so that the caret lines up under the same character.
    let width = line.to_string().len();
    let _ = writeln!(out, "  {line:>width$} | {lead}{shown}{trail}");
    // One pad character per character before the span (per byte if the span starts
    // inside a character).
    let before = &text.as_bytes()[from..at.max(from)];
    let pad: String = match std::str::from_utf8(before) {
        Ok(chars) => lead.chars().chain(chars.chars()).map(pad_char).collect(),
        Err(_) => lead
            .chars()
            .chain(before.iter().map(|&b| b as char))
            .map(pad_char)
            .collect(),
    };
    let len = if end_line == line {
        end_col.saturating_sub(col).max(1) as usize
    } else {
        1
    };
    let len = len.min((shown.len() + 1).saturating_sub(at - from).max(1));
    let _ = writeln!(out, "  {:>width$} | {}{}", "", pad, "^".repeat(len));
}

/// The character under which a snippet's caret line has `c`: a tab for a tab (so that
/// the caret lines up), a space for anything else.
fn pad_char(c: char) -> char {
    if c == '\t' { '\t' } else { ' ' }
}

/// A sink of diagnostics, kept in the order they were reported.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Diagnostics {
    items: Vec<Diagnostic>,
}

impl Diagnostics {
    /// An empty sink.
    pub fn new() -> Diagnostics {
        Diagnostics::default()
    }
    /// Adds a diagnostic.
    pub fn push(&mut self, diagnostic: Diagnostic) {
        self.items.push(diagnostic);
    }
    /// Reports an error at `span`.
    pub fn error(&mut self, span: Span, message: impl Into<String>) {
        self.push(Diagnostic::error(span, message));
    }
    /// Reports a warning at `span`.
    pub fn warning(&mut self, span: Span, message: impl Into<String>) {
        self.push(Diagnostic::warning(span, message));
    }
    /// Reports an info message at `span`.
    pub fn info(&mut self, span: Span, message: impl Into<String>) {
        self.push(Diagnostic::info(span, message));
    }
    /// Moves all diagnostics of `other` to the end of this sink.
    pub fn append(&mut self, other: &mut Diagnostics) {
        self.items.append(&mut other.items);
    }
    /// Whether any error was reported.
    pub fn has_errors(&self) -> bool {
        self.items.iter().any(Diagnostic::is_error)
    }
    /// Number of errors.
    pub fn error_count(&self) -> usize {
        self.items.iter().filter(|d| d.is_error()).count()
    }
    /// All diagnostics in report order.
    pub fn iter(&self) -> std::slice::Iter<'_, Diagnostic> {
        self.items.iter()
    }
    /// Number of diagnostics.
    pub fn len(&self) -> usize {
        self.items.len()
    }
    /// Whether nothing was reported.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }
    /// Takes the diagnostics out, leaving the sink empty.
    pub fn take(&mut self) -> Vec<Diagnostic> {
        std::mem::take(&mut self.items)
    }
    /// Renders all diagnostics with snippets.
    pub fn render(&self, sources: &SourceMap) -> String {
        self.items.iter().map(|d| d.render(sources)).collect()
    }
}

impl IntoIterator for Diagnostics {
    type Item = Diagnostic;
    type IntoIter = std::vec::IntoIter<Diagnostic>;
    fn into_iter(self) -> Self::IntoIter {
        self.items.into_iter()
    }
}

impl Extend<Diagnostic> for Diagnostics {
    fn extend<T: IntoIterator<Item = Diagnostic>>(&mut self, iter: T) {
        self.items.extend(iter);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_like_clingo_with_a_caret() {
        let mut map = SourceMap::new();
        let f = map.add("e.lp", "p(X) q.\n");
        let d = Diagnostic::error(Span::new(f, 5, 6), "syntax error, unexpected <IDENTIFIER>");
        assert_eq!(
            d.render(&map),
            "e.lp:1:6-7: error: syntax error, unexpected <IDENTIFIER>\n  1 | p(X) q.\n    |      ^\n\n"
        );
        assert_eq!(
            d.render_plain(&map),
            "e.lp:1:6-7: error: syntax error, unexpected <IDENTIFIER>\n\n"
        );
    }

    #[test]
    fn notes_follow_the_message() {
        let mut map = SourceMap::new();
        let f = map.add("u.lp", "p(X) :- q.\n");
        let d = Diagnostic::error(Span::new(f, 0, 10), "unsafe variables in:\n  p(X):-q.")
            .with_note(Some(Span::new(f, 2, 3)), "'X' is unsafe");
        assert_eq!(
            d.render_plain(&map),
            "u.lp:1:1-11: error: unsafe variables in:\n  p(X):-q.\nu.lp:1:3-4: note: 'X' is unsafe\n\n"
        );
    }

    #[test]
    fn a_long_line_is_shown_around_the_span() {
        let mut map = SourceMap::new();
        let text = format!("{}é x {}\n", "a. ".repeat(1000), "b. ".repeat(1000));
        let f = map.add("l.lp", text.as_str());
        let at = 3000 + "é ".len() as u32;
        let d = Diagnostic::error(Span::new(f, at, at + 1), "syntax error");
        let s = d.render(&map);
        let lines: Vec<&str> = s.lines().collect();
        assert_eq!(lines[0], "l.lp:1:3004-3005: error: syntax error");
        assert!(lines[1].len() < SNIPPET_WIDTH + 20, "{}", lines[1]);
        assert!(lines[1].starts_with("  1 | …") && lines[1].ends_with('…'));
        // The caret is under the `x`.
        let caret = lines[2].find('^').expect("a caret");
        let x = lines[1].find(" x ").expect("the x") + 1;
        assert_eq!(
            lines[1][..x].chars().count(),
            lines[2][..caret].chars().count()
        );
    }

    #[test]
    fn caret_at_end_of_file_does_not_panic() {
        let mut map = SourceMap::new();
        let f = map.add("t.lp", "a :- b");
        let d = Diagnostic::error(Span::new(f, 6, 6), "syntax error, unexpected <EOF>");
        let s = d.render(&map);
        assert!(s.starts_with("t.lp:1:7-8: error:"), "{s}");
    }
}
