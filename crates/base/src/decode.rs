//! Decoding input bytes into source text.
//!
//! Every input aspire reads (program files, standard input, `#include`d files, AL
//! domains, agent scenarios) is UTF-8 text. Input is read as bytes and decoded here, so
//! that a file that is not UTF-8 is reported like any other bad input: at the line and
//! column of its first invalid sequence, in clingo's shape
//!
//! ```text
//! f.lp:2:3-4: error: lexer error, unexpected \xff (the input is not UTF-8)
//! ```
//!
//! clingo's lexer reads bytes and reports each stray byte as `lexer error, unexpected`
//! followed by the raw byte; here the byte is written as `\xff`, because a message is
//! text. (clingo also lets invalid bytes through inside strings and comments; aspire's
//! text is UTF-8 throughout, so it rejects them there too.)
//!
//! [`SourceMap::add_bytes`] is the one entry point most callers need: it adds the file
//! and, for text that is not UTF-8, returns the located error. A caller that keeps the
//! text itself calls [`decode_utf8`] and, on failure, [`InvalidUtf8::report`]. The file is added even then,
//! with invalid sequences replaced by U+FFFD, so that the message can show the line:
//! the text before the first invalid sequence is unchanged, so the error's line and
//! column are the input's.

use crate::diag::Diagnostic;
use crate::span::{FileId, SourceMap, Span};
use std::fmt::Write as _;

/// Input that is not UTF-8: its first invalid sequence.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InvalidUtf8 {
    /// The input with every invalid sequence replaced by U+FFFD.
    pub lossy: String,
    /// The byte offset of the first invalid sequence (the same in the input and in
    /// `lossy`).
    pub offset: usize,
    /// The bytes of that sequence (one to three bytes, or an incomplete character at the
    /// end of the input).
    pub bytes: Vec<u8>,
}

impl InvalidUtf8 {
    /// The message, in clingo's words, with the bytes written as `\xNN`.
    pub fn message(&self) -> String {
        let mut m = String::from("lexer error, unexpected ");
        for b in &self.bytes {
            let _ = write!(m, "\\x{b:02x}");
        }
        m.push_str(" (the input is not UTF-8)");
        m
    }

    /// Adds the text (invalid sequences replaced) to `sources` as file `name`, and
    /// returns the error at the first invalid sequence.
    pub fn report(self, sources: &mut SourceMap, name: impl Into<String>) -> Diagnostic {
        let message = self.message();
        let start = self.offset as u32;
        let end = start + self.bytes.len() as u32;
        let file = sources.add(name, self.lossy);
        Diagnostic::error(Span::new(file, start, end), message)
    }
}

/// Decodes `bytes` as UTF-8 without copying valid input.
pub fn decode_utf8(bytes: Vec<u8>) -> Result<String, InvalidUtf8> {
    match String::from_utf8(bytes) {
        Ok(text) => Ok(text),
        Err(e) => {
            let error = e.utf8_error();
            let offset = error.valid_up_to();
            let bytes = e.into_bytes();
            let len = error.error_len().unwrap_or(bytes.len() - offset);
            Err(InvalidUtf8 {
                lossy: String::from_utf8_lossy(&bytes).into_owned(),
                offset,
                bytes: bytes[offset..offset + len].to_vec(),
            })
        }
    }
}

/// The largest input a [`SourceMap`] holds: spans are `u32` byte offsets.
pub const MAX_SOURCE_BYTES: usize = u32::MAX as usize;

impl SourceMap {
    /// Adds a file read as bytes, named `name` in messages. Text that is not UTF-8 (or
    /// larger than [`MAX_SOURCE_BYTES`]) is an error: the file is still added (see the
    /// module documentation) and the error, located at the first invalid sequence, is
    /// returned.
    pub fn add_bytes(
        &mut self,
        name: impl Into<String>,
        bytes: Vec<u8>,
    ) -> Result<FileId, Diagnostic> {
        let name = name.into();
        if bytes.len() > MAX_SOURCE_BYTES {
            return Err(Diagnostic::global_error(format!(
                "file could not be opened:\n  {name}: larger than 4 GiB"
            )));
        }
        match decode_utf8(bytes) {
            Ok(text) => Ok(self.add(name, text)),
            Err(bad) => Err(bad.report(self, name)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn valid_text_is_added_as_it_is() {
        let mut map = SourceMap::new();
        let f = map.add_bytes("a.lp", "p(\"é\").\n".into()).expect("UTF-8");
        assert_eq!(map.file(f).text, "p(\"é\").\n");
    }

    #[test]
    fn the_first_invalid_sequence_is_located() {
        let mut map = SourceMap::new();
        let d = map
            .add_bytes("f.lp", b"a.\nb\xff\xfe.\n".to_vec())
            .expect_err("not UTF-8");
        assert_eq!(
            d.render_plain(&map),
            "f.lp:2:2-3: error: lexer error, unexpected \\xff (the input is not UTF-8)\n\n"
        );
        // The line is shown, the invalid bytes replaced.
        assert!(d.render(&map).contains("  2 | b\u{fffd}\u{fffd}."));
    }

    #[test]
    fn a_truncated_character_at_the_end() {
        let mut map = SourceMap::new();
        let d = map
            .add_bytes("t.lp", b"a.\n\xe2\x82".to_vec())
            .expect_err("not UTF-8");
        assert_eq!(
            d.render_plain(&map),
            "t.lp:2:1-3: error: lexer error, unexpected \\xe2\\x82 (the input is not UTF-8)\n\n"
        );
    }

    #[test]
    fn an_overlong_encoding_is_one_byte_at_a_time() {
        // `\xc0\xaf` is an overlong `/`: `\xc0` is never valid.
        let bad = decode_utf8(b"ok \xc0\xaf".to_vec()).expect_err("not UTF-8");
        assert_eq!((bad.offset, bad.bytes.as_slice()), (3, &b"\xc0"[..]));
    }
}
