//! Constants: `#const n = t.` and the command line's `-c n=v`, read again from the
//! source.
//!
//! clingo's rule (docs/language.md): a `#const … [default]` definition (the default
//! kind) is overridden by `-c n=v`, which also defines a name the program does not; an
//! `[override]` definition wins over `-c`; of several `-c` for one name the last wins.
//! A constant stands for its value term wherever the constant term `n` occurs (never
//! as a predicate name); values may mention other constants. The table keeps the value
//! *terms*; [`super::compile`] substitutes them while compiling, so that a value with
//! an interval or a pool means what it means at the place of use.

use super::NgError;
use aspire_base::{FileId, HashMap, SourceMap, StrId, Strings};
use aspire_syntax::ast::{ConstKind, Program, StatementKind, Term};

/// The value of every constant.
#[derive(Clone, Debug, Default)]
pub struct Consts {
    values: HashMap<StrId, Term>,
}

impl Consts {
    /// The constants of `programs` (every `#const`, whatever its part) under the
    /// command-line definitions `cmdline` (`name`, value text), parsed into `strings`.
    pub fn new(
        programs: &[Program],
        cmdline: &[(String, String)],
        strings: &mut Strings,
    ) -> Result<Consts, NgError> {
        let mut values: HashMap<StrId, Term> = HashMap::default();
        let mut overriding: Vec<StrId> = Vec::new();
        for p in programs {
            for s in &p.statements {
                if let StatementKind::Const(c) = &s.kind {
                    // A second definition is an error the grounder reports; the first
                    // one is what a program that grounds means.
                    if values.contains_key(&c.name.name) {
                        continue;
                    }
                    values.insert(c.name.name, c.value.clone());
                    if c.kind == ConstKind::Override {
                        overriding.push(c.name.name);
                    }
                }
            }
        }
        for (name, text) in cmdline {
            let id = strings.intern(name);
            if overriding.contains(&id) {
                continue;
            }
            values.insert(id, parse_term(text, strings)?);
        }
        Ok(Consts { values })
    }

    /// The value term of the constant `name`, if it is one.
    pub fn get(&self, name: StrId) -> Option<&Term> {
        self.values.get(&name)
    }
}

/// Parses a command-line constant value.
fn parse_term(text: &str, strings: &mut Strings) -> Result<Term, NgError> {
    let mut sources = SourceMap::new();
    let file: FileId = sources.add("<cmd>", text.to_string());
    let src = sources.file(file).text.clone();
    let mut parser =
        aspire_syntax::Parser::new(&src, file, strings, aspire_syntax::LexerConfig::default());
    let term = parser.term();
    let trailing = !parser.at(aspire_syntax::token::TokenKind::Eof);
    let diags = parser.finish();
    match term {
        Ok(t) if !trailing && !diags.has_errors() => Ok(t),
        _ => Err(NgError::Unsupported(format!(
            "the command-line constant value `{text}` is not a term"
        ))),
    }
}
