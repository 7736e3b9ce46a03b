//! The AL parser: statements of `docs/al.md` over the clingo front end's token stream.
//!
//! The lexer and the term parser are the clingo front end's ([`aspire_syntax::Parser`],
//! with [`LexerConfig::hash_names`] on, so `#book(O)` lexes as a `#name` token). This
//! module adds only the statement layer:
//!
//! ```text
//! statement   ::= 'sort' IDENT '=' item ('+' item)* '.'
//!               | 'var' VARIABLE (',' VARIABLE)* ':' IDENT '.'
//!               | '#const' IDENT '=' term '.'
//!               | [IDENT] kind decl (',' decl)* '.'        -- the IDENT is a layer
//!               | 'impossible' term (',' term)* ['if' body] '.'
//!               | term 'causes' literal ['if' body] '.'
//!               | literal ['if' body] '.'
//! item        ::= IDENT | IDENT '(' IDENT (',' IDENT)* ')' | '{' [term (',' term)*] '}'
//! kind        ::= 'static' | 'inertial' | 'defined' | 'action' | 'exogenous'
//! decl        ::= IDENT ['(' IDENT (',' IDENT)* ')']
//! body        ::= cond (',' cond)*
//! cond        ::= ['not'] literal | term cmp term (cmp term)* | '#'IDENT '(' term ')'
//! literal     ::= term              -- f(t, …), -f(t, …), a constant, V or -V
//! ```
//!
//! Keywords are ordinary identifiers that are keywords only where the grammar expects
//! one: at the start of a statement when followed by a name (`sort room`, `var AN`,
//! `impossible move(…)`, `inertial loc(…)`, `mental inertial …`), and `causes`/`if`
//! after a term. So `static(x) if …` is a law about a static named `static`.
//!
//! Errors are clingo-shaped (`syntax error, unexpected …`); after an error the parser
//! skips to the next `.` and goes on, so one run reports every bad statement.

use crate::ast::*;
use aspire_base::{Diagnostics, FileId, SourceMap, Span, Strings};
use aspire_syntax::ast::{
    CmpOp, Comparison, Guard, Ident, StatementKind as AspKind, Term, TermKind, UnOp,
};
use aspire_syntax::token::TokenKind;
use aspire_syntax::{LexerConfig, PResult, Parser};

/// Parses file `file` of `sources`. Statements with syntax errors are left out of the
/// result and reported in the diagnostics.
pub fn parse_file(
    sources: &SourceMap,
    file: FileId,
    strings: &mut Strings,
) -> (AlFile, Diagnostics) {
    let text = &sources.file(file).text;
    let config = LexerConfig { hash_names: true };
    let mut p = AlParser {
        p: Parser::new(text, file, strings, config),
    };
    let mut statements = Vec::new();
    while !p.p.at(TokenKind::Eof) {
        match p.statement() {
            Ok(s) => statements.push(s),
            Err(_) => p.p.recover(),
        }
    }
    let diagnostics = p.p.finish();
    (AlFile { file, statements }, diagnostics)
}

struct AlParser<'a> {
    p: Parser<'a>,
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

impl AlParser<'_> {
    /// The text of the `n`-th token ahead if it is an identifier.
    fn word(&mut self, n: usize) -> Option<&str> {
        let t = self.p.nth(n);
        if t.kind == TokenKind::Ident {
            Some(self.p.strings_ref().resolve(t.str_id()))
        } else {
            None
        }
    }

    /// Consumes the identifier `word` if it is the current token.
    fn eat_word(&mut self, word: &str) -> bool {
        if self.word(0) == Some(word) {
            self.p.bump();
            true
        } else {
            false
        }
    }

    fn ident(&mut self) -> PResult<Ident> {
        let t = self.p.expect(TokenKind::Ident)?;
        Ok(Ident {
            span: t.span,
            name: t.str_id(),
        })
    }

    fn statement(&mut self) -> PResult<Statement> {
        let start = self.p.peek().span;
        let second = self.p.nth(1).kind;
        let kind = if self.p.at(TokenKind::Const) {
            // `#const` is clingo's statement; reuse its parser.
            match self.p.statement()? {
                Some(s) => match s.kind {
                    AspKind::Const(c) => StatementKind::Const(c),
                    _ => return Err(self.p.error_at(s.span, "expected a #const declaration")),
                },
                None => return Err(self.p.error_at(start, "expected a #const declaration")),
            }
        } else {
            let first = self.word(0).map(str::to_owned);
            let second_word = self.word(1).map(str::to_owned);
            // A keyword followed by a name starts its statement (a law never has two
            // names in a row, except before `causes` and `if`).
            let name_follows = match second {
                TokenKind::Variable => true,
                TokenKind::Ident => !matches!(second_word.as_deref(), Some("if" | "causes")),
                _ => false,
            };
            match (first.as_deref(), second) {
                (Some("sort"), TokenKind::Eq) => self.sort_decl()?,
                (Some("sort"), _) if name_follows => self.sort_decl()?,
                (Some("var"), _) if name_follows => self.var_decl()?,
                (Some("impossible"), TokenKind::Ident | TokenKind::Variable) => {
                    self.impossible(start)?
                }
                (Some(w), TokenKind::Ident) if DeclKind::from_keyword(w).is_some() => {
                    self.declaration(None)?
                }
                (Some(_), TokenKind::Ident)
                    if second_word
                        .as_deref()
                        .and_then(DeclKind::from_keyword)
                        .is_some()
                        && self.p.nth(2).kind == TokenKind::Ident =>
                {
                    let layer = self.ident()?;
                    self.declaration(Some(layer))?
                }
                _ => self.law(start)?,
            }
        };
        Ok(Statement {
            span: self.p.span_from(start),
            kind,
        })
    }

    /// `sort name = item + … .`
    fn sort_decl(&mut self) -> PResult<StatementKind> {
        self.p.bump();
        if !self.p.at(TokenKind::Ident) {
            return Err(self.p.unexpected(Some("the name of the sort")));
        }
        let name = self.ident()?;
        self.p.expect_with(TokenKind::Eq, "=")?;
        let mut items = vec![self.sort_item()?];
        while self.p.eat(TokenKind::Plus).is_some() {
            items.push(self.sort_item()?);
        }
        self.p.expect_with(TokenKind::Dot, ". or +")?;
        Ok(StatementKind::Sort(SortDecl { name, items }))
    }

    fn sort_item(&mut self) -> PResult<SortItem> {
        let start = self.p.peek().span;
        if self.p.eat(TokenKind::LBrace).is_some() {
            let mut elements = Vec::new();
            if self.p.eat(TokenKind::RBrace).is_none() {
                loop {
                    elements.push(self.p.term()?);
                    if self.p.eat(TokenKind::Comma).is_none() {
                        self.p.expect_with(TokenKind::RBrace, "} or \",\"")?;
                        break;
                    }
                }
            }
            let span = self.p.span_from(start);
            return Ok(SortItem {
                span,
                kind: SortItemKind::Set(elements),
            });
        }
        if !self.p.at(TokenKind::Ident) {
            return Err(self.p.unexpected(Some("a sort name, a function sort or {")));
        }
        let name = self.ident()?;
        let kind = if self.p.at(TokenKind::LParen) {
            SortItemKind::Function {
                name,
                args: self.sort_args()?,
            }
        } else {
            SortItemKind::Name(name)
        };
        Ok(SortItem {
            span: self.p.span_from(start),
            kind,
        })
    }

    /// `'(' IDENT (',' IDENT)* ')'` (the `(` is current).
    fn sort_args(&mut self) -> PResult<Vec<Ident>> {
        self.p.expect(TokenKind::LParen)?;
        let mut args = vec![self.ident()?];
        while self.p.eat(TokenKind::Comma).is_some() {
            args.push(self.ident()?);
        }
        self.p.expect_with(TokenKind::RParen, ") or \",\"")?;
        Ok(args)
    }

    /// `var V, … : sort.`
    fn var_decl(&mut self) -> PResult<StatementKind> {
        self.p.bump();
        let mut vars = Vec::new();
        loop {
            let t = self.p.expect_with(TokenKind::Variable, "a variable")?;
            vars.push(Ident {
                span: t.span,
                name: t.str_id(),
            });
            if self.p.eat(TokenKind::Comma).is_none() {
                break;
            }
        }
        self.p.expect_with(TokenKind::Colon, ": or \",\"")?;
        let sort = self.ident()?;
        self.p.expect(TokenKind::Dot)?;
        Ok(StatementKind::Var(VarDecl { vars, sort }))
    }

    /// `kind decl, … .` (the layer, if any, is consumed).
    fn declaration(&mut self, layer: Option<Ident>) -> PResult<StatementKind> {
        let kw = self.p.bump();
        let word = self.p.strings_ref().resolve(kw.str_id());
        let kind = DeclKind::from_keyword(word)
            .expect("the caller checked that this is a declaration keyword");
        let mut items = Vec::new();
        loop {
            let start = self.p.peek().span;
            let name = self.ident()?;
            let args = if self.p.at(TokenKind::LParen) {
                self.sort_args()?
            } else {
                Vec::new()
            };
            items.push(DeclItem {
                span: self.p.span_from(start),
                name,
                args,
            });
            if self.p.eat(TokenKind::Comma).is_none() {
                break;
            }
        }
        self.p.expect_with(TokenKind::Dot, ". or \",\"")?;
        Ok(StatementKind::Declaration(Declaration {
            layer,
            kind,
            kind_span: kw.span,
            items,
        }))
    }

    /// `impossible a, … [if body].`
    fn impossible(&mut self, start: Span) -> PResult<StatementKind> {
        self.p.bump();
        let mut actions = vec![self.p.term()?];
        while self.p.eat(TokenKind::Comma).is_some() {
            actions.push(self.p.term()?);
            self.p.check_length(actions.len())?;
        }
        let body = self.opt_body()?;
        self.p.expect_with(TokenKind::Dot, ". or if")?;
        let span = self.p.span_from(start);
        Ok(StatementKind::Law(Law {
            span,
            kind: LawKind::Impossible { actions, body },
        }))
    }

    /// A causal law or a state constraint.
    fn law(&mut self, start: Span) -> PResult<StatementKind> {
        let first = self.p.term()?;
        let kind = if self.eat_word("causes") {
            let head = self.literal()?;
            let body = self.opt_body()?;
            LawKind::Causal {
                action: first,
                head,
                body,
            }
        } else {
            if cmp_op(self.p.kind()).is_some() {
                let span = self.p.peek().span;
                return Err(self.p.error_at(
                    span,
                    "syntax error, a comparison cannot be the head of a law",
                ));
            }
            let head = self.literal_of(first)?;
            let body = self.opt_body()?;
            LawKind::State { head, body }
        };
        self.p.expect_with(TokenKind::Dot, ". or if")?;
        Ok(StatementKind::Law(Law {
            span: self.p.span_from(start),
            kind,
        }))
    }

    /// `['if' cond (',' cond)*]`
    fn opt_body(&mut self) -> PResult<Vec<Condition>> {
        let mut body = Vec::new();
        if self.eat_word("if") {
            loop {
                body.push(self.condition()?);
                self.p.check_length(body.len())?;
                if self.p.eat(TokenKind::Comma).is_none() {
                    break;
                }
            }
        }
        Ok(body)
    }

    fn condition(&mut self) -> PResult<Condition> {
        let start = self.p.peek().span;
        if self.p.eat(TokenKind::Not).is_some() {
            let literal = self.literal()?;
            return Ok(Condition::Literal {
                span: self.p.span_from(start),
                naf: true,
                literal,
            });
        }
        if self.p.at(TokenKind::HashName) {
            let t = self.p.bump();
            let sort = Ident {
                span: t.span,
                name: t.str_id(),
            };
            self.p.expect_with(TokenKind::LParen, "(")?;
            let term = self.p.term()?;
            self.p.expect_with(TokenKind::RParen, ")")?;
            return Ok(Condition::Sort {
                span: self.p.span_from(start),
                sort,
                term,
            });
        }
        let left = self.p.term()?;
        if cmp_op(self.p.kind()).is_none() {
            let literal = self.literal_of(left)?;
            return Ok(Condition::Literal {
                span: literal.span,
                naf: false,
                literal,
            });
        }
        let mut guards = Vec::new();
        while let Some(op) = cmp_op(self.p.kind()) {
            let op_span = self.p.bump().span;
            let term = self.p.term()?;
            guards.push(Guard {
                span: op_span.to(term.span),
                op,
                term,
            });
        }
        let span = self.p.span_from(start);
        Ok(Condition::Comparison(Comparison { span, left, guards }))
    }

    fn literal(&mut self) -> PResult<AlLiteral> {
        let term = self.p.term()?;
        self.literal_of(term)
    }

    /// `f(…)`, `-f(…)`, `c`, `V`, `-V` as a literal; anything else is an error.
    fn literal_of(&mut self, term: Term) -> PResult<AlLiteral> {
        let span = term.span;
        let (negated, inner) = match term.kind {
            TermKind::Unary(UnOp::Neg, inner) => (true, *inner),
            kind => (false, Term { span, kind }),
        };
        match inner.kind {
            TermKind::Function { .. } | TermKind::Var(_) => Ok(AlLiteral {
                span,
                negated,
                term: inner,
            }),
            _ => Err(self.p.error_at(
                span,
                "syntax error, expected a fluent or static literal (f(…), -f(…) or a variable)",
            )),
        }
    }
}
