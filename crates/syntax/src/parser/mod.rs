//! A recursive-descent parser over the token stream, with error recovery at `.`.
//!
//! [`Parser`] pulls tokens from the [`Lexer`] on demand into a small look-ahead buffer,
//! so a 50 MB fact file is never held as a token vector. The grammar is split by layer:
//! - `term.rs`: terms with clingo's operator precedence, pools, tuples, intervals;
//! - `literal.rs`: literals, comparison chains, conditional literals, aggregates, bodies;
//! - `head.rs`: rule heads (disjunctions, choices, head aggregates);
//! - `statement.rs`: rules, CR-rules, weak constraints and every `#directive`.
//!
//! The entry points for other front ends (the AL parser in `crates/al`) are public:
//! [`Parser::term`], [`Parser::literal`], [`Parser::body_literal`], [`Parser::body`],
//! and the token API [`Parser::peek`], [`Parser::at`], [`Parser::eat`],
//! [`Parser::expect`], [`Parser::bump`].
//!
//! # Errors
//! A grammar function returns `Err(Reported)` after it has pushed a diagnostic; the
//! statement loop then skips to the next `.` and goes on ("parsing never fails",
//! rust-analyzer), so a file with three bad statements reports three errors. The first
//! line of each message is clingo's: `syntax error, unexpected <IDENTIFIER>` (or
//! `<VARIABLE>`, `<NUMBER>`, `<STRING>`, `EOF`, or the token text), sometimes with
//! clingo's `, expecting …` tail. clingo's bison parser stays silent for three tokens
//! after an error; we report every bad statement instead.
//!
//! # Depth
//! Every later stage (rewriting, grounding, printing, dropping the tree) walks a term
//! recursively, so the parser bounds how deep a term may be: [`MAX_DEPTH`] levels of
//! brackets, unary operators and binary operators together (a chain `1+1+…+1` is a
//! left-deep tree, one level per `+`). A deeper term is the located error `term nested
//! more than 100000 levels deep`, not a stack overflow. clingo itself reads terms a few
//! ten thousand levels deep and crashes beyond; the limit is above that, and the
//! `aspire` binary runs on a thread whose stack holds every stage at this depth.
//!
//! For the same reason a body or a condition has at most [`MAX_LITERALS`] literals:
//! the grounder's join takes one level of recursion per body literal (and a condition
//! evaluated inside a body adds its own). clingo reads longer bodies, but grounds one of
//! 20,000 literals in a minute and its time grows with the square of the length.

mod head;
mod literal;
mod statement;
mod term;

use crate::lexer::{Lexer, LexerConfig};
use crate::token::{Token, TokenKind};
use aspire_base::{Diagnostic, Diagnostics, FileId, Span, Strings};
use std::collections::VecDeque;

/// Marker: a syntax error was reported (the diagnostic is in the parser).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Reported;

/// The result of a grammar function.
pub type PResult<T> = Result<T, Reported>;

/// How deeply terms may nest (see the module documentation).
pub const MAX_DEPTH: u32 = 100_000;

/// How many literals one body or condition may have (see the module documentation).
pub const MAX_LITERALS: usize = 100_000;

/// A parser over one source text.
pub struct Parser<'a> {
    lexer: Lexer<'a>,
    /// The current token (kept out of the buffer: it is read far more often than any
    /// other).
    cur: Token,
    /// Look-ahead beyond the current token: `ahead[0]` is the token after `cur`.
    ahead: VecDeque<Token>,
    /// Spare buffers for the terms of argument lists being parsed (see `term.rs`).
    pub(crate) buffers: Vec<Vec<crate::ast::Term>>,
    /// Byte offset of the next `:+` in the raw text at or after the current token, or
    /// `usize::MAX` when there is none: without one no CR-rule look-ahead is needed.
    pub(crate) next_cr: usize,
    /// The span of the last consumed token (for node spans).
    last: Span,
    /// The nesting depth of the term being parsed (at most [`MAX_DEPTH`]).
    pub(crate) depth: u32,
    diagnostics: Diagnostics,
}

impl std::fmt::Debug for Parser<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Parser")
            .field("lexer", &self.lexer)
            .finish()
    }
}

impl<'a> Parser<'a> {
    /// A parser over `text` (file `file` of the caller's source map), interning into
    /// `strings`.
    pub fn new(
        text: &'a str,
        file: FileId,
        strings: &'a mut Strings,
        config: LexerConfig,
    ) -> Parser<'a> {
        let mut lexer = Lexer::new(text, file, strings, config);
        let cur = lexer.next_token();
        Parser {
            lexer,
            cur,
            ahead: VecDeque::with_capacity(16),
            buffers: Vec::new(),
            next_cr: 0,
            last: Span::new(file, 0, 0),
            depth: 0,
            diagnostics: Diagnostics::new(),
        }
    }

    /// The string table.
    pub fn strings(&mut self) -> &mut Strings {
        self.lexer.strings()
    }

    /// The string table, read-only.
    pub fn strings_ref(&self) -> &Strings {
        self.lexer.strings_ref()
    }

    /// The file being parsed.
    pub fn file(&self) -> FileId {
        self.lexer.file()
    }

    /// Ends parsing: all diagnostics (lexer and parser), ordered by position.
    pub fn finish(mut self) -> Diagnostics {
        let mut all: Vec<Diagnostic> = self.lexer.take_diagnostics().into_iter().collect();
        all.extend(self.diagnostics.take());
        // Stable: diagnostics at the same place keep their report order.
        all.sort_by_key(|d| d.span.map(|s| (s.file, s.start)));
        let mut out = Diagnostics::new();
        out.extend(all);
        out
    }

    /// Reports a diagnostic (for front ends built on this parser).
    pub fn report(&mut self, diagnostic: Diagnostic) {
        self.diagnostics.push(diagnostic);
    }

    /// Whether an error was reported so far by the parser (not counting the lexer).
    pub fn has_errors(&self) -> bool {
        self.diagnostics.has_errors()
    }

    // -----------------------------------------------------------------------------------
    // Token access
    // -----------------------------------------------------------------------------------

    /// Makes sure `ahead` holds at least `n` tokens.
    fn fill(&mut self, n: usize) {
        while self.ahead.len() < n {
            let t = self.lexer.next_token();
            self.ahead.push_back(t);
        }
    }

    /// The current token.
    #[inline]
    pub fn peek(&mut self) -> Token {
        self.cur
    }

    /// The token `n` places ahead (`nth(0)` is the current one).
    pub fn nth(&mut self, n: usize) -> Token {
        if n == 0 {
            return self.cur;
        }
        self.fill(n);
        self.ahead[n - 1]
    }

    /// The kind of the current token.
    #[inline]
    pub fn kind(&mut self) -> TokenKind {
        self.cur.kind
    }

    /// Whether the current token is of kind `kind`.
    #[inline]
    pub fn at(&mut self, kind: TokenKind) -> bool {
        self.cur.kind == kind
    }

    /// Consumes and returns the current token (at `Eof`, returns `Eof` and stays).
    #[inline]
    pub fn bump(&mut self) -> Token {
        let t = self.cur;
        self.last = t.span;
        if t.kind != TokenKind::Eof {
            self.advance();
        }
        t
    }

    /// Makes the next token current. The one place that pulls a token from the lexer
    /// during parsing, so the lexer's fast path is inlined here only.
    #[inline(never)]
    fn advance(&mut self) {
        if !self.ahead.is_empty() {
            return self.advance_from_ahead();
        }
        self.lexer.lex_into(&mut self.cur);
    }

    /// Makes the first look-ahead token current.
    #[cold]
    fn advance_from_ahead(&mut self) {
        if let Some(next) = self.ahead.pop_front() {
            self.cur = next;
        }
    }

    /// Consumes the current token if it is of kind `kind`.
    pub fn eat(&mut self, kind: TokenKind) -> Option<Token> {
        if self.at(kind) {
            Some(self.bump())
        } else {
            None
        }
    }

    /// Consumes a token of kind `kind`, or reports `syntax error, unexpected …`.
    pub fn expect(&mut self, kind: TokenKind) -> PResult<Token> {
        if self.at(kind) {
            Ok(self.bump())
        } else {
            Err(self.unexpected(None))
        }
    }

    /// Like [`Parser::expect`], with clingo's `, expecting …` tail on error.
    pub fn expect_with(&mut self, kind: TokenKind, expecting: &str) -> PResult<Token> {
        if self.at(kind) {
            Ok(self.bump())
        } else {
            Err(self.unexpected(Some(expecting)))
        }
    }

    /// The span of the last consumed token.
    pub fn last_span(&self) -> Span {
        self.last
    }

    /// The span from `start` to the end of the last consumed token.
    pub fn span_from(&self, start: Span) -> Span {
        Span::new(start.file, start.start, self.last.end.max(start.start))
    }

    /// Reports `syntax error, unexpected <current token>[, expecting …]` at the current
    /// token.
    pub fn unexpected(&mut self, expecting: Option<&str>) -> Reported {
        let t = self.peek();
        let mut message = format!("syntax error, unexpected {}", t.kind.describe());
        if let Some(e) = expecting {
            message.push_str(", expecting ");
            message.push_str(e);
        }
        self.diagnostics.push(Diagnostic::error(t.span, message));
        Reported
    }

    /// Reports an error with a custom message at `span`.
    pub fn error_at(&mut self, span: Span, message: impl Into<String>) -> Reported {
        self.diagnostics.push(Diagnostic::error(span, message));
        Reported
    }

    /// Goes `levels` levels deeper into a term, or reports that the term nests more than
    /// [`MAX_DEPTH`] levels at the token just consumed, the bracket or operator that
    /// opens the level (and stays at the old depth).
    #[inline]
    pub(crate) fn deeper(&mut self, levels: u32) -> PResult<()> {
        match self.depth.checked_add(levels) {
            Some(d) if d <= MAX_DEPTH => {
                self.depth = d;
                Ok(())
            }
            _ => Err(self.too_deep()),
        }
    }

    #[cold]
    fn too_deep(&mut self) -> Reported {
        let span = self.last;
        self.error_at(
            span,
            format!("term nested more than {MAX_DEPTH} levels deep"),
        )
    }

    /// Reports a body or condition that has grown to `len` literals, more than
    /// [`MAX_LITERALS`], at the last token of the literal that went over.
    #[inline]
    pub fn check_length(&mut self, len: usize) -> PResult<()> {
        if len <= MAX_LITERALS {
            return Ok(());
        }
        let span = self.last;
        Err(self.error_at(
            span,
            format!("more than {MAX_LITERALS} literals in one body or condition"),
        ))
    }

    /// Error recovery: skips tokens up to and including the next `.` (or to the end).
    pub fn recover(&mut self) {
        loop {
            let t = self.bump();
            if matches!(t.kind, TokenKind::Dot | TokenKind::Eof) {
                return;
            }
        }
    }

    /// Whether the current token can start a term.
    pub fn at_term_start(&mut self) -> bool {
        use TokenKind::*;
        matches!(
            self.kind(),
            Ident
                | Variable
                | Anonymous
                | Number
                | String
                | Inf
                | Sup
                | LParen
                | Minus
                | Tilde
                | Bar
                | At
        )
    }

    /// Whether the current token is a comparison operator.
    pub fn at_cmp(&mut self) -> bool {
        use TokenKind::*;
        matches!(self.kind(), Eq | Ne | Lt | Le | Gt | Ge)
    }

    /// The source byte at `offset`, if any.
    pub(crate) fn lexer_text_at(&self, offset: u32) -> Option<u8> {
        self.lexer.text().as_bytes().get(offset as usize).copied()
    }

    /// Skips the raw text of a `#script` block whose `#script` token is current: the
    /// look-ahead is dropped and lexing restarts right after `#script`. Returns `false`
    /// when no `#end` follows.
    pub(crate) fn skip_script(&mut self) -> bool {
        self.last = self.cur.span;
        self.ahead.clear();
        self.lexer.reset_to(self.cur.span.end as usize);
        let found = self.lexer.skip_script_body();
        self.cur = self.lexer.next_token();
        found
    }
}
