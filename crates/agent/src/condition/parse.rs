//! Reading conditions, action templates and printed ground terms.
//!
//! A small hand-written lexer and recursive-descent parser over one string of the
//! scenario. Every token keeps its byte range in the string, mapped to the scenario
//! file's span of the string's contents, so errors point at `file:line:col` exactly;
//! when the TOML value differs from its source text (an escape sequence), errors point
//! at the whole string instead.

use super::ast::{Atom, Condition, Conjunction, Literal, Pattern, Value};
use crate::item::Item;
use aspire_base::{Diagnostic, Diagnostics, FileId, SourceMap, Span};

#[derive(Clone, Debug, PartialEq, Eq)]
enum Tok {
    Ident(String),
    Var(String),
    Anon,
    Int(i64),
    Str(String),
    LParen,
    RParen,
    Comma,
    Minus,
    Hash,
    Eq,
    Neq,
}

/// Maps byte ranges of an item's text to spans of the scenario file.
#[derive(Copy, Clone)]
struct Base {
    file: FileId,
    /// The file offset of the text's first byte, when the text is the source's.
    offset: Option<u32>,
    whole: Span,
}

impl Base {
    fn of(item: &Item, sources: &SourceMap) -> Base {
        let whole = item.span;
        let offset = sources.get(whole.file).and_then(|f| {
            let raw = f.slice(whole);
            let lead = raw.len() - raw.trim_start().len();
            (raw.trim() == item.text).then_some(whole.start + lead as u32)
        });
        Base {
            file: whole.file,
            offset,
            whole,
        }
    }

    fn span(&self, start: usize, end: usize) -> Span {
        match self.offset {
            Some(o) => Span::new(self.file, o + start as u32, o + end.max(start + 1) as u32),
            None => self.whole,
        }
    }
}

/// A token and its byte range in the text.
type Token = (Tok, usize, usize);

/// A message and the byte range it is about.
type LexError = (String, usize, usize);

/// Splits `text` into tokens with their byte ranges; `Err` at the first bad character.
fn lex(text: &str) -> Result<Vec<Token>, LexError> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        let start = i;
        let tok = match c {
            b' ' | b'\t' | b'\n' | b'\r' => {
                i += 1;
                continue;
            }
            b'(' => Tok::LParen,
            b')' => Tok::RParen,
            b',' => Tok::Comma,
            b'-' => Tok::Minus,
            b'#' => Tok::Hash,
            b'=' => Tok::Eq,
            b'!' if bytes.get(i + 1) == Some(&b'=') => {
                i += 1;
                Tok::Neq
            }
            b'"' => {
                let mut s = String::new();
                i += 1;
                loop {
                    match bytes.get(i) {
                        None => return Err(("unterminated string".into(), start, i)),
                        Some(b'"') => break,
                        Some(b'\\') if i + 1 < bytes.len() => {
                            s.push(bytes[i + 1] as char);
                            i += 2;
                        }
                        Some(_) => {
                            // Whole characters, not bytes.
                            let ch = text[i..].chars().next().unwrap_or('?');
                            s.push(ch);
                            i += ch.len_utf8();
                        }
                    }
                }
                Tok::Str(s)
            }
            b'0'..=b'9' => {
                while i + 1 < bytes.len() && bytes[i + 1].is_ascii_digit() {
                    i += 1;
                }
                match text[start..=i].parse() {
                    Ok(n) => Tok::Int(n),
                    Err(_) => return Err(("integer out of range".into(), start, i + 1)),
                }
            }
            c if c == b'_' || c.is_ascii_alphabetic() => {
                while i + 1 < bytes.len()
                    && (bytes[i + 1].is_ascii_alphanumeric()
                        || matches!(bytes[i + 1], b'_' | b'\''))
                {
                    i += 1;
                }
                let word = &text[start..=i];
                let first = word.trim_start_matches('_').chars().next();
                match first {
                    None if word == "_" => Tok::Anon,
                    Some(f) if f.is_ascii_uppercase() => Tok::Var(word.to_string()),
                    Some(_) => Tok::Ident(word.to_string()),
                    None => Tok::Var(word.to_string()),
                }
            }
            _ => {
                let ch = text[i..].chars().next().unwrap_or('?');
                return Err((
                    format!("unexpected character '{ch}'"),
                    start,
                    start + ch.len_utf8(),
                ));
            }
        };
        i += 1;
        out.push((tok, start, i));
    }
    Ok(out)
}

struct Parser<'a> {
    toks: Vec<Token>,
    pos: usize,
    base: Base,
    len: usize,
    what: &'a str,
}

type Parsed<T> = Result<T, Diagnostic>;

impl Parser<'_> {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos).map(|t| &t.0)
    }

    fn peek2(&self) -> Option<&Tok> {
        self.toks.get(self.pos + 1).map(|t| &t.0)
    }

    /// The span of the current token (or of the end of the text).
    fn here(&self) -> Span {
        match self.toks.get(self.pos) {
            Some(&(_, s, e)) => self.base.span(s, e),
            None => self.base.span(self.len, self.len),
        }
    }

    fn error(&self, expected: &str) -> Diagnostic {
        let found = match self.toks.get(self.pos) {
            None => "the end of the text".to_string(),
            Some(_) => format!("'{}'", self.text_of(self.pos)),
        };
        Diagnostic::error(
            self.here(),
            format!(
                "invalid {}: unexpected {found}, expecting {expected}",
                self.what
            ),
        )
    }

    fn text_of(&self, pos: usize) -> String {
        match &self.toks[pos].0 {
            Tok::Ident(s) | Tok::Var(s) => s.clone(),
            Tok::Anon => "_".into(),
            Tok::Int(n) => n.to_string(),
            Tok::Str(s) => format!("{s:?}"),
            Tok::LParen => "(".into(),
            Tok::RParen => ")".into(),
            Tok::Comma => ",".into(),
            Tok::Minus => "-".into(),
            Tok::Hash => "#".into(),
            Tok::Eq => "=".into(),
            Tok::Neq => "!=".into(),
        }
    }

    fn bump(&mut self) -> (usize, usize) {
        let (_, s, e) = self.toks[self.pos];
        self.pos += 1;
        (s, e)
    }

    fn expect(&mut self, tok: Tok, expected: &str) -> Parsed<usize> {
        if self.peek() == Some(&tok) {
            Ok(self.bump().1)
        } else {
            Err(self.error(expected))
        }
    }

    fn term(&mut self) -> Parsed<Pattern> {
        let start = self.toks.get(self.pos).map_or(self.len, |t| t.1);
        match self.peek().cloned() {
            Some(Tok::Var(v)) => {
                let (s, e) = self.bump();
                Ok(Pattern::Var(v, self.base.span(s, e)))
            }
            Some(Tok::Anon) => {
                let (s, e) = self.bump();
                Ok(Pattern::Anon(self.base.span(s, e)))
            }
            Some(Tok::Int(n)) => {
                let (s, e) = self.bump();
                Ok(Pattern::Int(n, self.base.span(s, e)))
            }
            Some(Tok::Minus) if matches!(self.peek2(), Some(Tok::Int(_))) => {
                self.bump();
                let Some(Tok::Int(n)) = self.peek().cloned() else {
                    return Err(self.error("an integer"));
                };
                let (_, e) = self.bump();
                Ok(Pattern::Int(-n, self.base.span(start, e)))
            }
            Some(Tok::Str(s)) => {
                let (a, e) = self.bump();
                Ok(Pattern::Str(s, self.base.span(a, e)))
            }
            Some(Tok::Ident(name)) => {
                let (_, mut end) = self.bump();
                let mut args = Vec::new();
                if self.peek() == Some(&Tok::LParen) {
                    self.bump();
                    loop {
                        args.push(self.term()?);
                        match self.peek() {
                            Some(Tok::Comma) => {
                                self.bump();
                            }
                            _ => break,
                        }
                    }
                    end = self.expect(Tok::RParen, "',' or ')'")?;
                }
                Ok(Pattern::Fun(name, args, self.base.span(start, end)))
            }
            _ => Err(self.error("a term")),
        }
    }

    /// An atom after `not` or at the start of a literal.
    fn atom(&mut self) -> Parsed<Atom> {
        match self.peek().cloned() {
            Some(Tok::Minus) => {
                self.bump();
                let pattern = self.term()?;
                match pattern {
                    Pattern::Fun(..) => Ok(Atom::Fluent {
                        negative: true,
                        pattern,
                    }),
                    _ => Err(Diagnostic::error(
                        pattern.span(),
                        format!("invalid {}: '-' must be followed by a fluent", self.what),
                    )),
                }
            }
            Some(Tok::Hash) => {
                self.bump();
                let Some(Tok::Ident(name)) = self.peek().cloned() else {
                    return Err(self.error("a sort name after '#'"));
                };
                let (s, e) = self.bump();
                let span = self.base.span(s, e);
                self.expect(Tok::LParen, "'('")?;
                let pattern = self.term()?;
                self.expect(Tok::RParen, "')'")?;
                Ok(Atom::Sort {
                    name,
                    pattern,
                    span,
                })
            }
            Some(Tok::Ident(name)) if name == "attempt" && self.peek2() == Some(&Tok::LParen) => {
                self.bump();
                self.bump();
                let pattern = self.term()?;
                self.expect(Tok::RParen, "')': attempt has one argument")?;
                Ok(Atom::Attempt(pattern))
            }
            Some(Tok::Ident(_)) => Ok(Atom::Fluent {
                negative: false,
                pattern: self.term()?,
            }),
            _ => Err(self.error("a fluent, '-', '#sort(…)' or 'attempt(…)'")),
        }
    }

    fn literal(&mut self) -> Parsed<Literal> {
        let start = self.here();
        if let Some(Tok::Ident(w)) = self.peek()
            && w == "not"
            && self.peek2() != Some(&Tok::LParen)
        {
            self.bump();
            let atom = self.atom()?;
            return Ok(Literal::Not(atom, start.to(self.last_span())));
        }
        // A comparison starts with a term that is not an atom's: a variable, `_`, a
        // number or a string; or an atom followed by `=` / `!=`.
        let comparison_first = matches!(
            self.peek(),
            Some(Tok::Var(_) | Tok::Anon | Tok::Int(_) | Tok::Str(_))
        ) || (self.peek() == Some(&Tok::Minus)
            && matches!(self.peek2(), Some(Tok::Int(_))));
        if comparison_first {
            let left = self.term()?;
            return self.comparison(left);
        }
        let atom = self.atom()?;
        if matches!(self.peek(), Some(Tok::Eq | Tok::Neq))
            && let Atom::Fluent {
                negative: false,
                pattern,
            } = atom
        {
            return self.comparison(pattern);
        }
        Ok(Literal::Pos(atom))
    }

    fn comparison(&mut self, left: Pattern) -> Parsed<Literal> {
        let equal = match self.peek() {
            Some(Tok::Eq) => true,
            Some(Tok::Neq) => false,
            _ => return Err(self.error("'=' or '!=' after a term")),
        };
        self.bump();
        let right = self.term()?;
        Ok(Literal::Cmp { equal, left, right })
    }

    fn last_span(&self) -> Span {
        match self.pos.checked_sub(1).and_then(|p| self.toks.get(p)) {
            Some(&(_, s, e)) => self.base.span(s, e),
            None => self.here(),
        }
    }

    fn conjunction(&mut self) -> Parsed<Vec<Literal>> {
        let mut lits = vec![self.literal()?];
        loop {
            match self.peek() {
                None => return Ok(lits),
                Some(Tok::Comma) => {
                    self.bump();
                }
                Some(Tok::Ident(w)) if w == "and" => {
                    self.bump();
                }
                Some(_) => return Err(self.error("',' or 'and' between literals")),
            }
            lits.push(self.literal()?);
        }
    }
}

fn parser<'a>(item: &Item, sources: &SourceMap, what: &'a str) -> Parsed<Parser<'a>> {
    let base = Base::of(item, sources);
    match lex(&item.text) {
        Ok(toks) => Ok(Parser {
            toks,
            pos: 0,
            base,
            len: item.text.len(),
            what,
        }),
        Err((msg, s, e)) => Err(Diagnostic::error(
            base.span(s, e),
            format!("invalid {what}: {msg}"),
        )),
    }
}

/// Reads the alternatives of a `when` (one string each); reports errors to `diags`.
pub fn parse_condition(
    items: &[Item],
    sources: &SourceMap,
    diags: &mut Diagnostics,
) -> Option<Condition> {
    let mut alternatives = Vec::new();
    for item in items {
        let parsed = parser(item, sources, "condition").and_then(|mut p| {
            if p.toks.is_empty() {
                return Err(p.error("a literal"));
            }
            p.conjunction()
        });
        match parsed {
            Ok(literals) => alternatives.push(Conjunction {
                literals,
                span: item.span,
            }),
            Err(d) => diags.push(d),
        }
    }
    (alternatives.len() == items.len() && !items.is_empty()).then_some(Condition { alternatives })
}

/// Reads an event's action: a term whose variables the condition binds.
pub fn parse_template(
    item: &Item,
    sources: &SourceMap,
    diags: &mut Diagnostics,
) -> Option<Pattern> {
    let parsed = parser(item, sources, "action").and_then(|mut p| {
        let t = p.term()?;
        match p.peek() {
            None => Ok(t),
            Some(_) => Err(p.error("the end of the action")),
        }
    });
    match parsed {
        Ok(t) => Some(t),
        Err(d) => {
            diags.push(d);
            None
        }
    }
}

/// A ground term printed as clingo prints it.
pub(super) fn ground(text: &str) -> Option<Value> {
    let toks = lex(text).ok()?;
    let mut p = Parser {
        toks,
        pos: 0,
        base: Base {
            file: FileId::default(),
            offset: Some(0),
            whole: Span::default(),
        },
        len: text.len(),
        what: "term",
    };
    let t = p.term().ok()?;
    if p.peek().is_some() {
        return None;
    }
    to_value(&t)
}

fn to_value(p: &Pattern) -> Option<Value> {
    Some(match p {
        Pattern::Int(n, _) => Value::Int(*n),
        Pattern::Str(s, _) => Value::Str(s.clone()),
        Pattern::Fun(name, args, _) => Value::Fun(
            name.clone(),
            args.iter().map(to_value).collect::<Option<_>>()?,
        ),
        Pattern::Var(..) | Pattern::Anon(_) => return None,
    })
}

impl Value {
    /// Reads a ground term printed as clingo prints it (`loc(book1,library)`); `None`
    /// when `text` is not one.
    pub fn parse(text: &str) -> Option<Value> {
        ground(text)
    }
}
