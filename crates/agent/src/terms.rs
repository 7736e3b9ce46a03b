//! Ground terms across symbol tables: a run's history, the world's and the reasoner's
//! controls each have a table of their own.
//!
//! [`import`] copies a symbol of one table into another (the same term); [`term_of`]
//! makes a symbol a syntax tree in a control's names, and [`fact`] a ground fact of
//! such trees, so that what the agent records reaches a control without being printed
//! and parsed again; [`binary_at`] reads the atoms `name(X, I)` of a model;
//! [`fluent_literal`] and [`action`] read a scenario's ground terms into a table.

use crate::error::Error;
use crate::item::Item;
use aspire_base::{Span, StrId, Strings};
use aspire_program::{Symbol, SymbolRef, SymbolTable};
use aspire_syntax::ast::{
    Atom, Head, Literal, LiteralKind, Rule, Sign, Statement, StatementKind, Term, TermKind, UnOp,
};

/// The fact `name(args).`
pub fn fact(name: StrId, args: Vec<Term>) -> Statement {
    let span = Span::default();
    let atom = Atom {
        span,
        negated: false,
        name,
        args,
        pool: Vec::new(),
    };
    Statement {
        span,
        kind: StatementKind::Rule(Rule {
            span,
            head: Head::Literal(Literal {
                span,
                sign: Sign::Pos,
                kind: LiteralKind::Atom(atom),
            }),
            body: Vec::new(),
        }),
    }
}

/// The integer term `i`.
pub fn int(i: i32) -> Term {
    term(TermKind::Int(i))
}

/// The constant term `name`.
pub fn constant(name: &str, strings: &mut Strings) -> Term {
    term(TermKind::Function {
        name: strings.intern(name),
        args: Vec::new(),
    })
}

fn term(kind: TermKind) -> Term {
    Term {
        span: Span::default(),
        kind,
    }
}

/// The ground term of symbol `s` of `table`, its names interned in `strings` in the
/// order a parser meets them (each name before its arguments).
pub fn term_of(table: &SymbolTable, s: Symbol, strings: &mut Strings) -> Term {
    match table.get(s) {
        SymbolRef::Int(i) => int(i),
        SymbolRef::Str(id) => term(TermKind::Str(strings.intern(table.str(id)))),
        SymbolRef::Inf => term(TermKind::Inf),
        SymbolRef::Sup => term(TermKind::Sup),
        SymbolRef::Fun {
            name,
            args,
            negative,
        } => {
            let name = table.str(name);
            let kind = if name.is_empty() {
                TermKind::Tuple(args.iter().map(|&a| term_of(table, a, strings)).collect())
            } else {
                let name = strings.intern(name);
                TermKind::Function {
                    name,
                    args: args.iter().map(|&a| term_of(table, a, strings)).collect(),
                }
            };
            if negative {
                term(TermKind::Unary(UnOp::Neg, Box::new(term(kind))))
            } else {
                term(kind)
            }
        }
    }
}

/// The symbol `s` of table `from` as a symbol of table `to` (the same term).
pub fn import(from: &SymbolTable, s: Symbol, to: &mut SymbolTable) -> Symbol {
    match from.get(s) {
        SymbolRef::Int(i) => Symbol::int(i),
        SymbolRef::Str(id) => to.string(from.str(id)),
        SymbolRef::Inf => Symbol::INF,
        SymbolRef::Sup => Symbol::SUP,
        SymbolRef::Fun {
            name,
            args,
            negative,
        } => {
            let args: Vec<Symbol> = args.iter().map(|&a| import(from, a, to)).collect();
            let name = from.str(name);
            if name.is_empty() {
                to.tuple(&args)
            } else {
                to.function_str(name, &args, negative)
            }
        }
    }
}

/// `name(X, I)` with an integer `I` → `(X, I)`.
pub fn binary_at(t: &SymbolTable, s: Symbol, name: &str) -> Option<(Symbol, i32)> {
    match t.get(s) {
        SymbolRef::Fun {
            name: n,
            args: &[x, i],
            negative: false,
        } if t.str(n) == name => Some((x, i.as_int()?)),
        _ => None,
    }
}

/// A fluent literal of a scenario: the fluent (a symbol of `symbols`) and its sign.
pub fn fluent_literal(item: &Item, symbols: &mut SymbolTable) -> Result<(Symbol, bool), Error> {
    let (text, positive) = match item.text.strip_prefix('-') {
        Some(rest) => (rest.trim(), false),
        None => (item.text.as_str(), true),
    };
    let sym = symbols.parse(text).map_err(|e| Error::NotGround {
        text: item.text.clone(),
        message: e.to_string(),
    })?;
    Ok((sym, positive))
}

/// An action of a scenario, a symbol of `symbols`.
pub fn action(item: &Item, symbols: &mut SymbolTable) -> Result<Symbol, Error> {
    symbols.parse(&item.text).map_err(|e| Error::NotGround {
        text: item.text.clone(),
        message: e.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn import_keeps_the_term() {
        let mut a = SymbolTable::new();
        let s = a.parse("f(\"s\",(a,-b),-3,#inf,-g(1))").expect("a term");
        let mut b = SymbolTable::new();
        b.parse("zzz(1)").expect("a term");
        let t = import(&a, s, &mut b);
        assert_eq!(b.to_string(t), a.to_string(s));
    }
}
