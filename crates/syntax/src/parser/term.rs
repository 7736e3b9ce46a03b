//! Terms: precedence climbing over clingo's operator table, with pools and tuples.
//!
//! Grammar (loosest first; all binary operators are left-associative except `**`):
//! ```text
//! term    ::= binary(0)                       binary(p) ::= unary (op binary(p'))*
//!   levels: ..  <  ^  <  ?  <  &  <  + -  <  * / \  <  **      (clingo's grammar.yy)
//! unary   ::= '-' unary | '~' unary | primary
//! primary ::= NUMBER | STRING | #inf | #sup | VARIABLE | '_'
//!           | IDENT [ '(' args ')' ] | '@' IDENT [ '(' args ')' ]
//!           | '(' args ')' | '|' term (';' term)* '|'
//! args    ::= alt (';' alt)*                  alt ::= [ term (',' term)* [','] ]
//! ```
//! Unary minus binds tighter than `**`, so `-2**2` is `(-2)**2 = 4`, as in clingo; a
//! minus directly before a number is folded into a negative integer.
//! `f(A;B)` with two argument lists becomes the pool `f(A);f(B)`; `(A;B)` the pool of
//! the alternatives, each a tuple unless it is one term without a trailing comma.

use super::{PResult, Parser};
use crate::ast::{Atom, BinOp, Term, TermKind, UnOp};
use crate::token::{TokenKind, TokenValue};
use aspire_base::Span;

/// Binding power of a binary operator token, and the operator (`None` for `..`).
fn binary_op(kind: TokenKind) -> Option<(u8, Option<BinOp>)> {
    use TokenKind::*;
    Some(match kind {
        DotDot => (0, None),
        Caret => (1, Some(BinOp::Xor)),
        Question => (2, Some(BinOp::Or)),
        Amp => (3, Some(BinOp::And)),
        Plus => (4, Some(BinOp::Add)),
        Minus => (4, Some(BinOp::Sub)),
        Star => (5, Some(BinOp::Mul)),
        Slash => (5, Some(BinOp::Div)),
        Backslash => (5, Some(BinOp::Mod)),
        Pow => (6, Some(BinOp::Pow)),
        _ => return None,
    })
}

/// One argument list alternative: its terms and whether it ended with a comma.
struct Alt {
    terms: Vec<Term>,
    trailing_comma: bool,
}

/// The argument lists between a pair of brackets, separated by `;`: the first one and
/// the others (none in the common case, which then allocates only the terms).
struct ArgLists {
    first: Alt,
    more: Vec<Alt>,
}

impl ArgLists {
    fn into_iter(self) -> impl Iterator<Item = Alt> {
        std::iter::once(self.first).chain(self.more)
    }
}

/// Moves the terms of `buf` into a new vector of exactly their number (one allocation,
/// none for no terms), leaving `buf` empty with its capacity.
fn take_exact(buf: &mut Vec<Term>) -> Vec<Term> {
    let mut terms = Vec::with_capacity(buf.len());
    terms.append(buf);
    terms
}

impl<'a> Parser<'a> {
    /// Parses a term.
    pub fn term(&mut self) -> PResult<Term> {
        self.binary(0)
    }

    /// Parses a term that does not use operators looser than `min` (0 allows all).
    fn binary(&mut self, min: u8) -> PResult<Term> {
        let left = self.unary()?;
        self.binary_rest(left, min)
    }

    /// The binary operators (not looser than `min`) after the operand `left`; most
    /// terms have none, which this checks without a call.
    #[inline(always)]
    pub(super) fn binary_rest(&mut self, left: Term, min: u8) -> PResult<Term> {
        if binary_op(self.kind()).is_none() {
            return Ok(left);
        }
        self.binary_loop(left, min)
    }

    /// Each operator makes the tree one level deeper (a left-associative chain is a
    /// left-deep tree), so the depth grows per operator and is restored at the end.
    #[inline(never)]
    fn binary_loop(&mut self, left: Term, min: u8) -> PResult<Term> {
        let depth = self.depth;
        let term = self.binary_chain(left, min);
        self.depth = depth;
        term
    }

    fn binary_chain(&mut self, mut left: Term, min: u8) -> PResult<Term> {
        while let Some((prec, op)) = binary_op(self.kind()) {
            if prec < min {
                break;
            }
            self.bump();
            self.deeper(1)?;
            // Right-associative `**` parses its right side at the same level.
            let next = if op == Some(BinOp::Pow) {
                prec
            } else {
                prec + 1
            };
            let right = self.binary(next)?;
            let span = left.span.to(right.span);
            let kind = match op {
                Some(op) => TermKind::Binary(op, Box::new(left), Box::new(right)),
                None => TermKind::Interval(Box::new(left), Box::new(right)),
            };
            left = Term { span, kind };
        }
        Ok(left)
    }

    /// Parses an argument (a term) onto `buf`. The common first tokens skip the layers
    /// of [`Parser::term`] (`binary`, `unary`, `primary`), with the same result: a
    /// number, string or variable is its own operand and is written straight into the
    /// buffer, a name starts a function term, and `-` a negative number or negation.
    #[inline(always)]
    fn argument_into(&mut self, buf: &mut Vec<Term>) -> PResult<()> {
        let t = self.cur;
        let operand = match (t.kind, t.value) {
            (TokenKind::Number, TokenValue::Int(n)) => {
                self.bump();
                Term {
                    span: t.span,
                    kind: TermKind::Int(n),
                }
            }
            (TokenKind::Variable, TokenValue::Str(id)) => {
                self.bump();
                Term {
                    span: t.span,
                    kind: TermKind::Var(id),
                }
            }
            (TokenKind::String, TokenValue::Str(id)) => {
                self.bump();
                Term {
                    span: t.span,
                    kind: TermKind::Str(id),
                }
            }
            (TokenKind::Ident, TokenValue::Str(name)) => {
                self.bump();
                self.function_rest(t.span, name, false)?
            }
            (TokenKind::Minus, _) => {
                self.bump();
                self.unary_after(UnOp::Neg, t.span)?
            }
            _ => {
                let term = self.term()?;
                buf.push(term);
                return Ok(());
            }
        };
        if binary_op(self.kind()).is_none() {
            buf.push(operand);
        } else {
            let term = self.binary_loop(operand, 0)?;
            buf.push(term);
        }
        Ok(())
    }

    fn unary(&mut self) -> PResult<Term> {
        let op = match self.kind() {
            TokenKind::Minus => UnOp::Neg,
            TokenKind::Tilde => UnOp::BitNot,
            _ => return self.primary(),
        };
        let start = self.bump().span;
        self.unary_after(op, start)
    }

    /// The operand of a unary `op` whose token (at `start`) was just consumed.
    fn unary_after(&mut self, op: UnOp, start: Span) -> PResult<Term> {
        // `-3` is the integer -3 (as in clingo's AST); `-2147483648` wraps to itself.
        if op == UnOp::Neg && self.at(TokenKind::Number) {
            let n = self.bump();
            return Ok(Term {
                span: start.to(n.span),
                kind: TermKind::Int(n.int().wrapping_neg()),
            });
        }
        self.deeper(1)?;
        let inner = self.unary();
        self.depth -= 1;
        let inner = inner?;
        Ok(Term {
            span: start.to(inner.span),
            kind: TermKind::Unary(op, Box::new(inner)),
        })
    }

    fn primary(&mut self) -> PResult<Term> {
        let t = self.peek();
        let kind = match t.kind {
            TokenKind::Number => TermKind::Int(t.int()),
            TokenKind::String => TermKind::Str(t.str_id()),
            TokenKind::Inf => TermKind::Inf,
            TokenKind::Sup => TermKind::Sup,
            TokenKind::Variable => TermKind::Var(t.str_id()),
            TokenKind::Anonymous => TermKind::Anonymous,
            TokenKind::Ident => {
                self.bump();
                return self.function_rest(t.span, t.str_id(), false);
            }
            TokenKind::At => {
                self.bump();
                let name =
                    self.expect_with(TokenKind::Ident, "<IDENTIFIER> or default or override")?;
                return self.function_rest(t.span, name.str_id(), true);
            }
            TokenKind::LParen => {
                self.bump();
                let alts = self.args(TokenKind::RParen, true)?;
                let span = self.span_from(t.span);
                return Ok(tuple_or_pool(span, alts));
            }
            TokenKind::Bar => {
                self.bump();
                return self.absolute_rest(t.span);
            }
            _ => return Err(self.unexpected(None)),
        };
        self.bump();
        Ok(Term { span: t.span, kind })
    }

    /// After an opening `|` (at `start`): `t1; …; tn |`, the absolute value of one term
    /// per alternative (`|a;b|` is the pool of `|a|` and `|b|`). There is no empty `||`
    /// and no tuple without parentheses, so a `|` where a term is due opens a nested
    /// absolute value: `||1||` is `|(|1|)|`, as in clingo.
    fn absolute_rest(&mut self, start: Span) -> PResult<Term> {
        // An absolute value is one level of nesting, as an argument list is.
        self.deeper(1)?;
        let inner = self.absolute_terms();
        self.depth -= 1;
        let inner = inner?;
        let span = self.span_from(start);
        let mut terms: Vec<Term> = inner
            .into_iter()
            .map(|t| Term {
                span,
                kind: TermKind::Unary(UnOp::Abs, Box::new(t)),
            })
            .collect();
        if terms.len() == 1 {
            return Ok(terms.pop().expect("one alternative"));
        }
        Ok(Term {
            span,
            kind: TermKind::Pool(terms),
        })
    }

    /// The alternatives `t1; …; tn` of an absolute value and its closing `|`.
    fn absolute_terms(&mut self) -> PResult<Vec<Term>> {
        let mut inner = Vec::new();
        loop {
            if !self.at_term_start() {
                return Err(self.unexpected(None));
            }
            inner.push(self.term()?);
            match self.kind() {
                TokenKind::Semicolon => {
                    self.bump();
                }
                TokenKind::Bar => {
                    self.bump();
                    break;
                }
                _ => return Err(self.unexpected(Some("; or |"))),
            }
        }
        Ok(inner)
    }

    /// After a function name: an optional argument list. `f(A;B)` becomes a pool.
    pub(super) fn function_rest(
        &mut self,
        start: Span,
        name: aspire_base::StrId,
        call: bool,
    ) -> PResult<Term> {
        let make = |args: Vec<Term>| {
            if call {
                TermKind::Call { name, args }
            } else {
                TermKind::Function { name, args }
            }
        };
        if !self.at(TokenKind::LParen) {
            return Ok(Term {
                span: start,
                kind: make(Vec::new()),
            });
        }
        self.bump();
        let alts = self.args(TokenKind::RParen, false)?;
        let span = self.span_from(start);
        if alts.more.is_empty() {
            // An empty `Vec` without capacity owns nothing: forgetting it skips the call
            // that drops its (no) elements.
            debug_assert_eq!(alts.more.capacity(), 0);
            std::mem::forget(alts.more);
            return Ok(Term {
                span,
                kind: make(alts.first.terms),
            });
        }
        let pool = alts
            .into_iter()
            .map(|alt| Term {
                span,
                kind: make(alt.terms),
            })
            .collect();
        Ok(Term {
            span,
            kind: TermKind::Pool(pool),
        })
    }

    /// Argument lists separated by `;`, up to and including `close`, one level deeper.
    fn args(&mut self, close: TokenKind, tuple: bool) -> PResult<ArgLists> {
        self.deeper(1)?;
        let lists = self.args_at_depth(close, tuple);
        self.depth -= 1;
        lists
    }

    /// [`Parser::args`] at the current depth.
    ///
    /// The terms of an alternative are collected in a buffer from the parser's pool
    /// (one per nesting level in use, reused across calls) and then moved into a vector
    /// of exactly their number, so no vector of the tree is ever regrown or oversized.
    fn args_at_depth(&mut self, close: TokenKind, tuple: bool) -> PResult<ArgLists> {
        // clingo's tails: `) or ;` in argument lists, `)` in parentheses.
        let expecting = match (close, tuple) {
            (TokenKind::RParen, false) => Some(") or ;"),
            (TokenKind::RParen, true) => Some(")"),
            _ => None,
        };
        // On an error return the buffer is dropped; the pool makes a new one later.
        let mut buf = self.buffers.pop().unwrap_or_default();
        let mut first = None;
        let mut more = Vec::new();
        let mut trailing_comma = false;
        loop {
            // At the start of an alternative or after a comma.
            let k = self.kind();
            if trailing_comma && !tuple && (k == close || k == TokenKind::Semicolon) {
                // `p(a,)`: a trailing comma is only allowed in tuples.
                return Err(self.unexpected(None));
            }
            if k == close || k == TokenKind::Semicolon {
                self.bump();
                let alt = Alt {
                    terms: take_exact(&mut buf),
                    trailing_comma,
                };
                match first {
                    None => first = Some(alt),
                    Some(_) => more.push(alt),
                }
                if k == close {
                    self.buffers.push(buf);
                    let first = first.expect("the first alternative was just stored");
                    return Ok(ArgLists { first, more });
                }
                trailing_comma = false;
                continue;
            }
            // `(,)` is clingo's other spelling of the empty tuple `()`.
            if tuple && k == TokenKind::Comma && buf.is_empty() && !trailing_comma {
                self.bump();
                trailing_comma = true;
                if !matches!(self.kind(), TokenKind::RParen | TokenKind::Semicolon) {
                    return Err(self.unexpected(Some(")")));
                }
                continue;
            }
            if !self.at_term_start() {
                // After a comma clingo expects `)` in a tuple, nothing in particular in
                // an argument list.
                let tail = match (trailing_comma, tuple) {
                    (false, _) => expecting,
                    (true, true) => Some(")"),
                    (true, false) => None,
                };
                return Err(self.unexpected(tail));
            }
            self.argument_into(&mut buf)?;
            trailing_comma = false;
            match self.kind() {
                TokenKind::Comma => {
                    self.bump();
                    trailing_comma = true;
                }
                k if k == close || k == TokenKind::Semicolon => {}
                _ => return Err(self.unexpected(expecting)),
            }
        }
    }

    /// Converts a parsed term to an atom, if it has the shape of one: `p`, `p(…)`,
    /// `-p(…)`, or a pool `p(A;B)` of functions with one name (see [`Atom`]).
    #[inline]
    pub fn term_to_atom(term: Term) -> Result<Atom, Term> {
        let span = term.span;
        match term.kind {
            TermKind::Function { name, args } => Ok(Atom {
                span,
                negated: false,
                name,
                args,
                pool: Vec::new(),
            }),
            TermKind::Pool(alts) if pool_name(&alts).is_some() => {
                let name = pool_name(&alts).expect("checked by the guard");
                let mut it = alts.into_iter().map(|t| match t.kind {
                    TermKind::Function { args, .. } => args,
                    _ => unreachable!("checked by pool_name: every alternative is a function"),
                });
                let args = it.next().expect("a pool has at least two alternatives");
                let pool = it.collect();
                Ok(Atom {
                    span,
                    negated: false,
                    name,
                    args,
                    pool,
                })
            }
            TermKind::Unary(UnOp::Neg, inner) => match Parser::term_to_atom(*inner) {
                Ok(mut atom) if !atom.negated => {
                    atom.negated = true;
                    atom.span = span;
                    Ok(atom)
                }
                Ok(atom) => Err(Term {
                    span,
                    kind: TermKind::Unary(UnOp::Neg, Box::new(atom_to_term(atom))),
                }),
                Err(inner) => Err(Term {
                    span,
                    kind: TermKind::Unary(UnOp::Neg, Box::new(inner)),
                }),
            },
            kind => Err(Term { span, kind }),
        }
    }
}

/// The common name of a pool whose alternatives are all (non-call) functions of one
/// name, the shape of `p(A;B)`.
fn pool_name(alts: &[Term]) -> Option<aspire_base::StrId> {
    let first = match alts.first().map(|t| &t.kind) {
        Some(TermKind::Function { name, .. }) => *name,
        _ => return None,
    };
    alts.iter()
        .all(|t| matches!(&t.kind, TermKind::Function { name, .. } if *name == first))
        .then_some(first)
}

/// Converts an atom back to the term it was parsed from.
pub fn atom_to_term(atom: Atom) -> Term {
    let span = atom.span;
    let inner = if atom.pool.is_empty() {
        Term {
            span,
            kind: TermKind::Function {
                name: atom.name,
                args: atom.args,
            },
        }
    } else {
        let mut alts = vec![Term {
            span,
            kind: TermKind::Function {
                name: atom.name,
                args: atom.args,
            },
        }];
        alts.extend(atom.pool.into_iter().map(|args| Term {
            span,
            kind: TermKind::Function {
                name: atom.name,
                args,
            },
        }));
        Term {
            span,
            kind: TermKind::Pool(alts),
        }
    };
    if atom.negated {
        Term {
            span,
            kind: TermKind::Unary(UnOp::Neg, Box::new(inner)),
        }
    } else {
        inner
    }
}

fn alt_to_term(span: Span, alt: Alt) -> Term {
    if alt.terms.len() == 1 && !alt.trailing_comma {
        alt.terms.into_iter().next().expect("one term")
    } else {
        Term {
            span,
            kind: TermKind::Tuple(alt.terms),
        }
    }
}

fn tuple_or_pool(span: Span, alts: ArgLists) -> Term {
    let mut terms: Vec<Term> = alts.into_iter().map(|alt| alt_to_term(span, alt)).collect();
    if terms.len() == 1 {
        let mut t = terms.pop().expect("one alternative");
        // A parenthesised term keeps its inner span; a tuple spans the parentheses.
        if matches!(t.kind, TermKind::Tuple(_)) {
            t.span = span;
        }
        t
    } else {
        Term {
            span,
            kind: TermKind::Pool(terms),
        }
    }
}
