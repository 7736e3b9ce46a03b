//! The terms and literals of a trigger condition, as [`super::parse`] makes them and
//! [`super::eval`] evaluates them: patterns (terms with variables), ground values, atoms
//! over the state, the attempted action and the sorts, and conjunctions of literals.
//! Printing a value gives the world's spelling of a term, which candidates are sorted by.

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
    pub(super) fn vars(&self, out: &mut Vec<(String, Span)>) {
        match self {
            Pattern::Var(v, s) => out.push((v.clone(), *s)),
            Pattern::Fun(_, args, _) => args.iter().for_each(|a| a.vars(out)),
            _ => {}
        }
    }
}

/// `name` or `name(a1,...,an)`, as clingo prints a function term.
fn write_fun(f: &mut fmt::Formatter<'_>, name: &str, args: &[impl fmt::Display]) -> fmt::Result {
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

impl fmt::Display for Pattern {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Pattern::Var(v, _) => f.write_str(v),
            Pattern::Anon(_) => f.write_str("_"),
            Pattern::Int(i, _) => write!(f, "{i}"),
            Pattern::Str(s, _) => write!(f, "{s:?}"),
            Pattern::Fun(name, args, _) => write_fun(f, name, args),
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

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Int(i) => write!(f, "{i}"),
            Value::Str(s) => write!(f, "{s:?}"),
            Value::Fun(name, args) => write_fun(f, name, args),
        }
    }
}
