//! Trigger conditions: when an exogenous event of a scenario happens, stated on the
//! world's state and the agent's attempted action instead of a step.
//!
//! A controller-independent scenario cannot say "at step 3": an intentional agent and a
//! traditional planner reach the same situation at different steps (the one starts
//! activities, the other does not). So an `[[event]]` may say `when` instead of `step`:
//!
//! ```toml
//! [[event]]
//! when = "attempt(put_down(rob1,_)), -locked(library), #book(B), -loc(B,library)"
//! action = "exo_move(B,library)"
//! ```
//!
//! The condition is a conjunction of literals, ASP-like, over one situation: the true
//! state of the world at the step and the action the agent attempts at it.
//!
//! | literal | holds when | binds |
//! |---|---|---|
//! | `loc(B,L)` | a true fluent of the state matches | its variables |
//! | `-loc(B,L)` | a false fluent of the domain matches | its variables |
//! | `attempt(put_down(R,B))` | the agent's attempted action matches | its variables |
//! | `#book(B)` | an element of the domain's sort matches | its variables |
//! | `not a` | no match of `a` exists (`a` one of the four above) | nothing |
//! | `X = t`, `X != t` | the two sides are equal / differ | nothing |
//!
//! Literals are separated by `,` or `and`. `_` matches anything and binds nothing. A
//! named variable of a `not` literal, a comparison or the action must occur in a literal
//! that binds it (the safety of ASP rules). A `when` given as a list of strings is a
//! disjunction: the event's candidates are those of every alternative. The world's state
//! is complete, so `-f` and `not f` agree on ground fluents; `-f` binds, `not f` tests.
//!
//! Evaluation ([`eval`]) is a join over the literals that bind, in the order written,
//! then the tests; a pattern matches a ground [`Value`] structurally. The result is the
//! set of the event's actions under the bindings, printed and sorted: "the first" is the
//! smallest printed action. The domain check ([`eval::check`]) puts every fluent, sort
//! and action name against the physical domain, so that a typo is an error at its
//! `file:line:col`, not a trigger that silently never fires.

mod eval;
mod parse;

pub use eval::{Situation, Vocabulary, check, instances};
pub use parse::{parse_condition, parse_template};

use aspire_base::Span;
use std::fmt;

/// A pattern: a term with variables.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Pattern {
    /// A named variable (`B`).
    Var(String, Span),
    /// `_`.
    Anon(Span),
    /// An integer.
    Int(i64, Span),
    /// A string.
    Str(String, Span),
    /// A constant or a function term `f(p1, …, pn)`.
    Fun(String, Vec<Pattern>, Span),
}

impl Pattern {
    /// Where the pattern is written.
    pub fn span(&self) -> Span {
        match self {
            Pattern::Var(_, s)
            | Pattern::Anon(s)
            | Pattern::Int(_, s)
            | Pattern::Str(_, s)
            | Pattern::Fun(_, _, s) => *s,
        }
    }

    /// The named variables, in order, with their spans.
    fn vars(&self, out: &mut Vec<(String, Span)>) {
        match self {
            Pattern::Var(v, s) => out.push((v.clone(), *s)),
            Pattern::Fun(_, args, _) => args.iter().for_each(|a| a.vars(out)),
            _ => {}
        }
    }
}

impl fmt::Display for Pattern {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Pattern::Var(v, _) => f.write_str(v),
            Pattern::Anon(_) => f.write_str("_"),
            Pattern::Int(i, _) => write!(f, "{i}"),
            Pattern::Str(s, _) => write!(f, "{s:?}"),
            Pattern::Fun(name, args, _) => {
                f.write_str(name)?;
                if !args.is_empty() {
                    f.write_str("(")?;
                    for (i, a) in args.iter().enumerate() {
                        if i > 0 {
                            f.write_str(",")?;
                        }
                        write!(f, "{a}")?;
                    }
                    f.write_str(")")?;
                }
                Ok(())
            }
        }
    }
}

/// An atom of a condition: what a literal matches against.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Atom {
    /// A fluent that is true (`negative` false) or false (`negative` true) in the state.
    Fluent {
        /// Whether the literal is `-f`.
        negative: bool,
        /// The fluent pattern.
        pattern: Pattern,
    },
    /// `attempt(p)`: the agent's attempted action.
    Attempt(Pattern),
    /// `#sort(p)`: an element of a sort of the domain.
    Sort {
        /// The sort's name.
        name: String,
        /// The element pattern.
        pattern: Pattern,
        /// Where the name is written.
        span: Span,
    },
}

/// A literal of a condition.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Literal {
    /// An atom that must match; binds its variables.
    Pos(Atom),
    /// `not a`: the atom has no match.
    Not(Atom, Span),
    /// `l = r` (`equal`) or `l != r`.
    Cmp {
        /// Whether the comparison is `=`.
        equal: bool,
        /// The left side.
        left: Pattern,
        /// The right side.
        right: Pattern,
    },
}

/// One alternative of a condition: its literals must all hold.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Conjunction {
    /// The literals, in the order written.
    pub literals: Vec<Literal>,
    /// The whole string.
    pub span: Span,
}

/// A condition: one or several alternatives.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Condition {
    /// The alternatives (a `when` string each).
    pub alternatives: Vec<Conjunction>,
}

/// A ground term, as the world prints it.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Value {
    /// An integer.
    Int(i64),
    /// A string.
    Str(String),
    /// A constant (no arguments) or a function term.
    Fun(String, Vec<Value>),
}

impl Value {
    /// Reads a ground term printed as clingo prints it (`loc(book1,library)`); `None`
    /// when `text` is not one.
    pub fn parse(text: &str) -> Option<Value> {
        parse::ground(text)
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Int(i) => write!(f, "{i}"),
            Value::Str(s) => write!(f, "{s:?}"),
            Value::Fun(name, args) => {
                f.write_str(name)?;
                if !args.is_empty() {
                    f.write_str("(")?;
                    for (i, a) in args.iter().enumerate() {
                        if i > 0 {
                            f.write_str(",")?;
                        }
                        write!(f, "{a}")?;
                    }
                    f.write_str(")")?;
                }
                Ok(())
            }
        }
    }
}

#[cfg(test)]
mod tests;
