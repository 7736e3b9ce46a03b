//! Literals, comparison chains, conditions, body aggregates and rule bodies.
//!
//! ```text
//! literal     ::= sign ( '#true' | '#false' | term (cmp term)* )   -- an atom if no cmp
//! sign        ::= [ 'not' [ 'not' ] ]
//! condition   ::= [ literal (',' literal)* ]
//! body        ::= [ element ((',' | ';') element)* ]     -- ',' never follows a conditional
//! element     ::= literal [ ':' condition ]
//!               | sign [ term [cmp] ] aggregate [ [cmp] term ]
//! aggregate   ::= ('#count'|'#sum'|'#sum+'|'#min'|'#max') '{' [agg_elem (';' agg_elem)*] '}'
//!               | '{' [cond_lit (';' cond_lit)*] '}'                 -- lparse style
//! agg_elem    ::= [ term (',' term)* ] [ ':' condition ]
//! ```
//! A term followed by an aggregate keyword or `{` is the aggregate's left guard, with
//! `<=` when no operator is written (`1 { a ; b } 2`). A conditional literal's condition
//! extends over `,`, so in a body it ends at `;` or `.` (clingo's rule: `a :- b : c, d.`
//! has one conjunct).

use super::{PResult, Parser};
use crate::ast::*;
use crate::token::TokenKind;
use aspire_base::Span;

/// What starts at a literal position: a literal, or an aggregate whose keyword or `{`
/// is the current token (with its sign and left guard already parsed).
pub(crate) enum LitOrAgg {
    /// A finished literal.
    Literal(Literal),
    /// An aggregate comes next.
    Aggregate {
        /// Where the element started (its sign or left guard).
        start: Span,
        /// Its sign.
        sign: Sign,
        /// Its left guard.
        left: Option<Guard>,
    },
}

/// Whether a condition ends with an atom (for clingo's `expecting` tails).
pub(crate) fn ends_with_atom(condition: &[Literal]) -> bool {
    matches!(
        condition.last(),
        Some(Literal {
            kind: LiteralKind::Atom(_),
            ..
        })
    )
}

fn cmp_op(kind: TokenKind) -> Option<CmpOp> {
    Some(match kind {
        TokenKind::Eq => CmpOp::Eq,
        TokenKind::Ne => CmpOp::Ne,
        TokenKind::Lt => CmpOp::Lt,
        TokenKind::Le => CmpOp::Le,
        TokenKind::Gt => CmpOp::Gt,
        TokenKind::Ge => CmpOp::Ge,
        _ => return None,
    })
}

fn aggregate_function(kind: TokenKind) -> Option<AggregateFunction> {
    Some(match kind {
        TokenKind::Count => AggregateFunction::Count,
        TokenKind::Sum => AggregateFunction::Sum,
        TokenKind::SumPlus => AggregateFunction::SumPlus,
        TokenKind::Min => AggregateFunction::Min,
        TokenKind::Max => AggregateFunction::Max,
        _ => return None,
    })
}

impl<'a> Parser<'a> {
    /// Parses `not`, `not not`, or nothing.
    pub fn sign(&mut self) -> Sign {
        if self.eat(TokenKind::Not).is_none() {
            return Sign::Pos;
        }
        if self.eat(TokenKind::Not).is_none() {
            Sign::Not
        } else {
            Sign::NotNot
        }
    }

    /// Whether the current token can start a literal.
    pub fn at_literal_start(&mut self) -> bool {
        self.at_term_start()
            || matches!(
                self.kind(),
                TokenKind::Not | TokenKind::True | TokenKind::False
            )
    }

    /// Whether an atom may start here: `p…` or `-p…` (clingo accepts neither `(a)` nor
    /// `-(a)` nor `--a` as an atom, although all three are terms).
    pub fn at_atom_start(&mut self) -> bool {
        match self.kind() {
            TokenKind::Ident => true,
            TokenKind::Minus => self.nth(1).kind == TokenKind::Ident,
            _ => false,
        }
    }

    /// Whether the current token starts an aggregate (`#count`… or `{`).
    pub fn at_aggregate_start(&mut self) -> bool {
        self.at(TokenKind::LBrace) || aggregate_function(self.kind()).is_some()
    }

    /// Parses a literal (no aggregates): `a`, `-p(X)`, `not q`, `X < Y`, `#true`.
    pub fn literal(&mut self) -> PResult<Literal> {
        match self.lit_or_agg()? {
            LitOrAgg::Literal(l) => Ok(l),
            LitOrAgg::Aggregate { .. } => Err(self.unexpected(None)),
        }
    }

    /// Reports a theory atom (`&name{…}`), which aspire does not support.
    pub(crate) fn theory_atom_error(&mut self) -> super::Reported {
        let span = self.peek().span;
        self.error_at(span, "theory atoms (&…) are not supported by aspire")
    }

    /// Parses a literal, or the sign and left guard of an aggregate.
    pub(crate) fn lit_or_agg(&mut self) -> PResult<LitOrAgg> {
        let start = self.peek().span;
        let sign = self.sign();
        match self.kind() {
            TokenKind::True | TokenKind::False => {
                let t = self.bump();
                let kind = LiteralKind::Boolean(t.kind == TokenKind::True);
                return Ok(LitOrAgg::Literal(Literal {
                    span: self.span_from(start),
                    sign,
                    kind,
                }));
            }
            TokenKind::Amp => return Err(self.theory_atom_error()),
            _ if self.at_aggregate_start() => {
                return Ok(LitOrAgg::Aggregate {
                    start,
                    sign,
                    left: None,
                });
            }
            _ => {}
        }
        let atom_shaped = self.at_atom_start();
        let left = self.term()?;
        self.lit_or_agg_after(start, sign, atom_shaped, left)
    }

    /// The rest of [`Parser::lit_or_agg`] after its first term `left`: a comparison, the
    /// left guard of an aggregate, or an atom (if `atom_shaped`: `left` began as one).
    pub(crate) fn lit_or_agg_after(
        &mut self,
        start: Span,
        sign: Sign,
        atom_shaped: bool,
        left: Term,
    ) -> PResult<LitOrAgg> {
        if let Some(op) = cmp_op(self.kind()) {
            self.bump();
            if self.at_aggregate_start() {
                let span = left.span.to(self.last_span());
                return Ok(LitOrAgg::Aggregate {
                    start,
                    sign,
                    left: Some(Guard {
                        span,
                        op,
                        term: left,
                    }),
                });
            }
            let mut guards = Vec::with_capacity(1);
            let op_span = self.last_span();
            let term = self.term()?;
            guards.push(Guard {
                span: op_span.to(term.span),
                op,
                term,
            });
            while let Some(op) = cmp_op(self.kind()) {
                let op_span = self.bump().span;
                let term = self.term()?;
                guards.push(Guard {
                    span: op_span.to(term.span),
                    op,
                    term,
                });
            }
            let span = self.span_from(start);
            let cmp = Comparison {
                span: left.span.to(span),
                left,
                guards,
            };
            return Ok(LitOrAgg::Literal(Literal {
                span,
                sign,
                kind: LiteralKind::Comparison(cmp),
            }));
        }
        if self.at_aggregate_start() {
            let span = left.span;
            return Ok(LitOrAgg::Aggregate {
                start,
                sign,
                left: Some(Guard {
                    span,
                    op: CmpOp::Le,
                    term: left,
                }),
            });
        }
        match Parser::term_to_atom(left) {
            Ok(atom) if atom_shaped => Ok(LitOrAgg::Literal(Literal {
                span: self.span_from(start),
                sign,
                kind: LiteralKind::Atom(atom),
            })),
            _ => Err(self.unexpected(None)),
        }
    }

    /// Parses a condition: literals separated by `,` (possibly none).
    pub fn condition(&mut self) -> PResult<Vec<Literal>> {
        let mut out = Vec::new();
        if !self.at_literal_start() {
            return Ok(out);
        }
        loop {
            out.push(self.literal()?);
            self.check_length(out.len())?;
            if self.eat(TokenKind::Comma).is_none() {
                return Ok(out);
            }
        }
    }

    /// Parses a conditional literal `l [: condition]` (as an element of a choice or set
    /// aggregate, or of a disjunction); the condition is empty without a `:`.
    pub fn conditional_literal(&mut self) -> PResult<ConditionalLiteral> {
        let literal = self.literal()?;
        self.conditional_rest(literal)
    }

    pub(crate) fn conditional_rest(&mut self, literal: Literal) -> PResult<ConditionalLiteral> {
        let start = literal.span;
        let condition = if self.eat(TokenKind::Colon).is_some() {
            self.condition()?
        } else {
            Vec::new()
        };
        Ok(ConditionalLiteral {
            span: self.span_from(start),
            literal,
            condition,
        })
    }

    /// Parses an optional right guard: `op term`, or a bare term meaning `<= term`.
    pub(crate) fn right_guard(&mut self) -> PResult<Option<Guard>> {
        if let Some(op) = cmp_op(self.kind()) {
            let start = self.bump().span;
            let term = self.term()?;
            return Ok(Some(Guard {
                span: start.to(term.span),
                op,
                term,
            }));
        }
        if self.at_term_start() {
            let term = self.term()?;
            return Ok(Some(Guard {
                span: term.span,
                op: CmpOp::Le,
                term,
            }));
        }
        Ok(None)
    }

    /// Parses `{ cond_lit ; … }` (the `{` is current).
    pub(crate) fn set_elements(&mut self) -> PResult<Vec<ConditionalLiteral>> {
        self.expect(TokenKind::LBrace)?;
        let mut elements = Vec::new();
        if self.eat(TokenKind::RBrace).is_some() {
            return Ok(elements);
        }
        loop {
            elements.push(self.conditional_literal()?);
            if self.eat(TokenKind::Semicolon).is_none() {
                if self.at(TokenKind::RBrace) {
                    self.bump();
                    return Ok(elements);
                }
                let tail = self.tail_after_atom("} or ;");
                return Err(self.unexpected(tail));
            }
        }
    }

    /// Parses a comma-separated term tuple, possibly empty (it ends before `:`, `;`, `}`
    /// or anything else that cannot start a term).
    pub fn term_tuple(&mut self) -> PResult<Vec<Term>> {
        let mut terms = Vec::new();
        if !self.at_term_start() {
            return Ok(terms);
        }
        loop {
            terms.push(self.term()?);
            if self.eat(TokenKind::Comma).is_none() {
                return Ok(terms);
            }
        }
    }

    /// Parses the aggregate whose keyword or `{` is current, in a body.
    pub(crate) fn body_aggregate(
        &mut self,
        start: Span,
        sign: Sign,
        left: Option<Guard>,
    ) -> PResult<BodyLiteral> {
        if self.at(TokenKind::LBrace) {
            let elements = self.set_elements()?;
            let right = self.right_guard()?;
            let span = self.span_from(start);
            return Ok(BodyLiteral::Set(Box::new(SetAggregate {
                span,
                sign,
                left,
                elements,
                right,
            })));
        }
        let function =
            aggregate_function(self.bump().kind).expect("called at an aggregate keyword");
        self.expect_with(TokenKind::LBrace, "{")?;
        let mut elements = Vec::new();
        if self.eat(TokenKind::RBrace).is_none() {
            loop {
                let el_start = self.peek().span;
                let terms = self.term_tuple()?;
                let condition = if self.eat(TokenKind::Colon).is_some() {
                    self.condition()?
                } else {
                    Vec::new()
                };
                let after_atom = ends_with_atom(&condition);
                elements.push(AggregateElement {
                    span: self.span_from(el_start),
                    terms,
                    condition,
                });
                if self.eat(TokenKind::Semicolon).is_none() {
                    self.expect_elements_close(after_atom)?;
                    break;
                }
            }
        }
        let right = self.right_guard()?;
        let span = self.span_from(start);
        Ok(BodyLiteral::Aggregate(Box::new(BodyAggregate {
            span,
            sign,
            left,
            function,
            elements,
            right,
        })))
    }

    /// Parses one body conjunct: a literal, a conditional literal or an aggregate.
    pub fn body_literal(&mut self) -> PResult<BodyLiteral> {
        match self.lit_or_agg()? {
            LitOrAgg::Literal(l) if self.at(TokenKind::Colon) => {
                self.bump();
                let start = l.span;
                let condition = self.condition()?;
                Ok(BodyLiteral::Conditional(ConditionalLiteral {
                    span: self.span_from(start),
                    literal: l,
                    condition,
                }))
            }
            LitOrAgg::Literal(l) => Ok(BodyLiteral::Literal(l)),
            LitOrAgg::Aggregate { start, sign, left } => self.body_aggregate(start, sign, left),
        }
    }

    /// Parses a body: conjuncts separated by `,` or `;` (possibly none). Stops before the
    /// token that ends it (normally `.`), which the caller checks with
    /// [`Parser::expect_body_end`].
    pub fn body(&mut self) -> PResult<Vec<BodyLiteral>> {
        let mut out = Vec::new();
        if !self.at_literal_start() && !self.at_aggregate_start() && !self.at(TokenKind::Amp) {
            return Ok(out);
        }
        loop {
            let element = self.body_literal()?;
            let conditional = matches!(element, BodyLiteral::Conditional(_));
            out.push(element);
            self.check_length(out.len())?;
            match self.kind() {
                TokenKind::Comma if !conditional => {
                    self.bump();
                }
                TokenKind::Semicolon => {
                    self.bump();
                }
                _ => return Ok(out),
            }
        }
    }

    /// Expects the `.` that ends a body, with clingo's `, expecting …` tail where
    /// clingo prints one: after a comparison, a boolean or an aggregate, and after an
    /// atom unless the unexpected token could continue a term (clingo's parser has not
    /// reduced the atom yet in that case; see `tail_after_atom`).
    #[inline]
    pub fn expect_body_end(&mut self, body: &[BodyLiteral]) -> PResult<crate::token::Token> {
        if self.at(TokenKind::Dot) {
            return Ok(self.bump());
        }
        Err(self.body_end_error(body))
    }

    /// Reports the token where [`Parser::expect_body_end`] wanted a `.`.
    #[inline(never)]
    fn body_end_error(&mut self, body: &[BodyLiteral]) -> super::Reported {
        let tail = match body.last() {
            None | Some(BodyLiteral::Conditional(_)) => None,
            Some(BodyLiteral::Literal(l)) if matches!(l.kind, LiteralKind::Atom(_)) => {
                self.tail_after_atom(": or \",\" or . or ;")
            }
            Some(BodyLiteral::Literal(_)) => self.tail_after_term(": or \",\" or . or ;"),
            Some(BodyLiteral::Aggregate(_) | BodyLiteral::Set(_)) => {
                self.tail_after_term("\",\" or . or ;")
            }
        };
        self.unexpected(tail)
    }

    /// Expects the `}` that closes aggregate elements; `after_atom` tells whether the
    /// last element ended with an atom (which changes clingo's `expecting` tail).
    pub(crate) fn expect_elements_close(&mut self, after_atom: bool) -> PResult<()> {
        if self.eat(TokenKind::RBrace).is_some() {
            return Ok(());
        }
        let tail = if after_atom {
            self.tail_after_atom("} or ;")
        } else {
            Some("} or ;")
        };
        Err(self.unexpected(tail))
    }

    /// `Some(tail)` unless the current token is one that clingo reports without a tail
    /// after a complete term or aggregate: `not`, `@`, `(` and the `#` keywords.
    pub(crate) fn tail_after_term(&mut self, tail: &'static str) -> Option<&'static str> {
        let t = self.peek();
        let hash = self.lexer_text_at(t.span.start) == Some(b'#');
        match t.kind {
            TokenKind::Not | TokenKind::At | TokenKind::LParen => None,
            _ if hash => None,
            _ => Some(tail),
        }
    }

    /// `Some(tail)` if the current token is one that clingo reports with a tail right
    /// after an atom: clingo's parser has reduced the atom only for these look-aheads
    /// (`:-`, `|`, `}`, `,`, `.`), and reports any other token without a tail.
    pub(crate) fn tail_after_atom(&mut self, tail: &'static str) -> Option<&'static str> {
        use TokenKind::*;
        match self.kind() {
            If | Bar | RBrace | Comma | Dot => Some(tail),
            _ => None,
        }
    }
}
