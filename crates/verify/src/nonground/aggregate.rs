//! Aggregate functions and guards, by their definition over a set of tuples.
//!
//! An aggregate is evaluated over the *set* of its elements' tuples whose conditions
//! hold (two elements with the same tuple count once, as in clingo); the weight of a
//! tuple is its first term:
//!
//! - `#count`: the number of tuples;
//! - `#sum`: the sum of the integer weights (a tuple whose first term is not an
//!   integer, or that is empty, contributes nothing, as clingo measured);
//! - `#sum+`: the sum of the positive integer weights;
//! - `#min` / `#max`: the smallest / largest weight in clingo's total order, any term
//!   allowed; `#sup` / `#inf` for no tuple.
//!
//! A guard compares the value with a ground bound in clingo's order; sums are computed
//! in 64 bits, so that a sum beyond 32 bits still compares as the number it is.

use super::order;
use aspire_program::{Symbol, SymbolTable};
use aspire_syntax::ast::{AggregateFunction, CmpOp};
use std::cmp::Ordering;

/// The value of an aggregate.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum Value {
    /// A count or a sum.
    Int(i64),
    /// A minimum or maximum (any term, `#inf`/`#sup` included).
    Sym(Symbol),
}

impl Value {
    /// The value as a ground term (for `X = #count{…}`), if it fits one.
    pub fn symbol(self) -> Option<Symbol> {
        match self {
            Value::Int(n) => i32::try_from(n).ok().map(Symbol::int),
            Value::Sym(s) => Some(s),
        }
    }
}

/// The weight of a tuple: its first term.
pub fn weight(tab: &SymbolTable, tuple: Symbol) -> Option<Symbol> {
    tab.args(tuple).first().copied()
}

/// The value of `func` over `tuples` (distinct tuples, as ground tuple terms).
pub fn value(
    func: AggregateFunction,
    tuples: impl IntoIterator<Item = Symbol>,
    tab: &SymbolTable,
) -> Value {
    let tuples = tuples.into_iter();
    if func == AggregateFunction::Count {
        return Value::Int(tuples.count() as i64);
    }
    let weights = tuples.map(|t| weight(tab, t));
    match func {
        AggregateFunction::Count => Value::Int(weights.count() as i64),
        AggregateFunction::Sum => Value::Int(
            weights
                .filter_map(|w| w.and_then(Symbol::as_int))
                .map(i64::from)
                .sum(),
        ),
        AggregateFunction::SumPlus => Value::Int(
            weights
                .filter_map(|w| w.and_then(Symbol::as_int))
                .filter(|&n| n > 0)
                .map(i64::from)
                .sum(),
        ),
        AggregateFunction::Min => Value::Sym(
            weights
                .flatten()
                .min_by(|&a, &b| order::compare(tab, a, b))
                .unwrap_or(Symbol::SUP),
        ),
        AggregateFunction::Max => Value::Sym(
            weights
                .flatten()
                .max_by(|&a, &b| order::compare(tab, a, b))
                .unwrap_or(Symbol::INF),
        ),
    }
}

/// Compares a value with a ground bound in clingo's order.
pub fn compare(v: Value, bound: Symbol, tab: &SymbolTable) -> Ordering {
    match v {
        Value::Sym(s) => order::compare(tab, s, bound),
        Value::Int(n) => match bound.as_int() {
            Some(b) => n.cmp(&i64::from(b)),
            // Integers are above `#inf` and below every other non-integer term.
            None if bound == Symbol::INF => Ordering::Greater,
            None => Ordering::Less,
        },
    }
}

/// Whether `ord` (of `a` against `b`) satisfies `a op b`.
pub fn satisfies(op: CmpOp, ord: Ordering) -> bool {
    match op {
        CmpOp::Eq => ord == Ordering::Equal,
        CmpOp::Ne => ord != Ordering::Equal,
        CmpOp::Lt => ord == Ordering::Less,
        CmpOp::Le => ord != Ordering::Greater,
        CmpOp::Gt => ord == Ordering::Greater,
        CmpOp::Ge => ord != Ordering::Less,
    }
}

/// Whether `value op bound` holds for every guard (guards written as `AGG op bound`).
pub fn guards_hold(v: Value, guards: &[(CmpOp, Symbol)], tab: &SymbolTable) -> bool {
    guards
        .iter()
        .all(|&(op, b)| satisfies(op, compare(v, b, tab)))
}

/// How an aggregate's value moves as tuples are added to its set.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Direction {
    /// Never down (`#count`, `#sum+`, `#max`, `#sum` of non-negative weights).
    Up,
    /// Never up (`#min`, `#sum` of non-positive weights).
    Down,
    /// Either way (`#sum` with weights of both signs).
    Both,
}

/// The direction of `func` over tuples drawn from `tuples`.
pub fn direction(func: AggregateFunction, tuples: &[Symbol], tab: &SymbolTable) -> Direction {
    match func {
        AggregateFunction::Count | AggregateFunction::SumPlus | AggregateFunction::Max => {
            Direction::Up
        }
        AggregateFunction::Min => Direction::Down,
        AggregateFunction::Sum => {
            let ws: Vec<i32> = tuples
                .iter()
                .filter_map(|&t| weight(tab, t).and_then(Symbol::as_int))
                .collect();
            if ws.iter().all(|&w| w >= 0) {
                Direction::Up
            } else if ws.iter().all(|&w| w <= 0) {
                Direction::Down
            } else {
                Direction::Both
            }
        }
    }
}
