//! Lexer, parser, AST and printer for the clingo input language with CR-rules.
//!
//! The language is clingo 5.8's (terms, literals, rules, aggregates, optimisation and
//! every directive; see `docs/language.md`), plus CR-Prolog's consistency-restoring
//! rules `name: head :+ body. [w@p]`. `#script` and theory atoms are reported as
//! unsupported. The crate does no IO: it parses text held in a [`SourceMap`].
//!
//! - [`lexer`]: the byte-level lexer ([`lexer::Lexer`], [`token::Token`]);
//! - [`parser`]: the recursive-descent [`Parser`], whose term/literal/body functions are
//!   public so that the AL front end can reuse them;
//! - [`ast`]: the tree, with a span on every node;
//! - [`print`](mod@print): the canonical printer; [`spans`]: equality modulo spans;
//! - [`visit`]: walks over the atoms and variables of a statement.
//!
//! ```
//! let mut strings = aspire_base::Strings::new();
//! let (sources, parse) = aspire_syntax::parse_str("ex.lp", "p(1..3). q(X) :- p(X), X > 1.", &mut strings);
//! assert!(parse.diagnostics.is_empty());
//! assert_eq!(aspire_syntax::print::program_to_string(&parse.program, &strings),
//!            "p(1..3).\nq(X) :- p(X), X > 1.\n");
//! # let _ = sources;
//! ```
//!
//! Architecture invariant: the parser never panics on any input; every problem is a
//! [`Diagnostic`](aspire_base::Diagnostic) with a span.

pub mod ast;
pub mod lexer;
pub mod parser;
pub mod print;
pub mod spans;
pub mod token;
pub mod visit;

pub use lexer::{Lexer, LexerConfig};
pub use parser::{MAX_DEPTH, MAX_LITERALS, PResult, Parser, Reported};

use aspire_base::{Diagnostics, FileId, SourceMap, Strings};

/// The result of parsing one file: the statements that parsed, and every diagnostic.
#[derive(Clone, Debug)]
pub struct Parse {
    /// The program (statements with errors are left out).
    pub program: ast::Program,
    /// Lexer and parser errors and warnings, in source order.
    pub diagnostics: Diagnostics,
}

/// Parses file `file` of `sources`, interning names into `strings`.
pub fn parse(sources: &SourceMap, file: FileId, strings: &mut Strings) -> Parse {
    let text = &sources.file(file).text;
    let mut parser = Parser::new(text, file, strings, LexerConfig::default());
    let program = parser.program();
    Parse {
        program,
        diagnostics: parser.finish(),
    }
}

/// Convenience for tests and tools: adds `text` as a file named `name` to a fresh
/// source map and parses it. Returns the map (to render diagnostics) and the result.
pub fn parse_str(name: &str, text: &str, strings: &mut Strings) -> (SourceMap, Parse) {
    let mut sources = SourceMap::new();
    let file = sources.add(name, text);
    let parse = parse(&sources, file, strings);
    (sources, parse)
}
