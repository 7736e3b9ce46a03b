//! A string of a scenario file with its place: what every later check of a scenario (a
//! fluent, an action, a trigger's condition) points at when it reports an error.
//!
//! TOML gives each value's span with its quotes; an [`Item`] keeps the span of the
//! string's contents, so that `file:line:col-col` underlines the text itself. It depends
//! on nothing else of the agent, so that the scenario format, the trigger conditions and
//! the terms can all read items without reading each other.

use aspire_base::{Diagnostic, Diagnostics, FileId, Span};
use toml::Spanned;

/// A string of the scenario (a fluent or an action) with its place in the file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Item {
    /// The text as written, e.g. `loc(book1,kitchen)` or `-locked(library)`.
    pub text: String,
    /// Where it is (inside the quotes).
    pub span: Span,
}

/// The span of a string's contents: TOML spans include the quotes.
pub(crate) fn inner_span(file: FileId, s: &Spanned<String>) -> Span {
    let r = s.span();
    if r.end >= r.start + 2 {
        Span::new(file, r.start as u32 + 1, r.end as u32 - 1)
    } else {
        Span::new(file, r.start as u32, r.end as u32)
    }
}

/// The item of a TOML string of `file`, its text trimmed.
pub(crate) fn item(file: FileId, s: &Spanned<String>) -> Item {
    Item {
        text: s.get_ref().trim().to_string(),
        span: inner_span(file, s),
    }
}

/// The span of a TOML value as written.
pub(crate) fn span_of<T>(file: FileId, s: &Spanned<T>) -> Span {
    let r = s.span();
    Span::new(file, r.start as u32, r.end as u32)
}

/// The integer `v` if it is in `lo..=hi`; else an error at its place, and `lo`.
pub(crate) fn in_range(
    file: FileId,
    v: &Spanned<i64>,
    what: &str,
    lo: i64,
    hi: i64,
    diags: &mut Diagnostics,
) -> i64 {
    let n = *v.get_ref();
    if n < lo || n > hi {
        diags.error(
            span_of(file, v),
            format!("{what} must be in {lo}..={hi}, not {n}"),
        );
        return lo;
    }
    n
}

/// `text` (file `file`) read as a `T`, or an error at the place TOML names,
/// `invalid {what}: …`.
pub(crate) fn from_toml<T: serde::de::DeserializeOwned>(
    text: &str,
    file: FileId,
    what: &str,
    diags: &mut Diagnostics,
) -> Option<T> {
    match toml::from_str(text) {
        Ok(r) => Some(r),
        Err(e) => {
            let span = e
                .span()
                .map(|r| Span::new(file, r.start as u32, r.end.max(r.start + 1) as u32))
                .unwrap_or(Span::new(file, 0, 0));
            let msg = e.message().trim().to_string();
            diags.push(Diagnostic::error(span, format!("invalid {what}: {msg}")));
            None
        }
    }
}
