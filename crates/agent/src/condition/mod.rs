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

mod ast;
mod eval;
mod parse;

pub use eval::{Situation, Vocabulary, check, instances};
pub use parse::{parse_condition, parse_template};

pub use ast::{Atom, Condition, Conjunction, Literal, Pattern, Value};

#[cfg(test)]
mod tests;
