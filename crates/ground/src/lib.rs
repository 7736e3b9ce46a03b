//! The semi-naive grounder: from the AST to a ground program (gringo's job).
//!
//! The pipeline follows gringo (Kaminski & Schaub, "On the foundations of grounding in
//! ASP", TPLP 2023; Gebser et al., "Potassco", AI Comm 2011) and DESIGN.md §4:
//!
//! 1. [`rewrite`]: constants, CR-rules, pools, heads, lowering to [`ir`] rules
//!    (variables, intervals, anonymous variables, folding, weak constraints), and
//!    projection of anonymous variables (`_`; a named variable that occurs once is
//!    kept, as in gringo); plain facts bypass all this (`grounder::facts`);
//! 2. [`analyze`]: safety (every variable bound, or an error naming every unsafe
//!    one), unused rules (with [`Config::drop_unused`]), and gringo's dependency
//!    analysis over rules: Tarjan SCCs in topological order, split by positive edges;
//! 3. [`instantiate`]: semi-naive instantiation per component, over domains with
//!    indexes, planned and executed by nested-loop joins; terms evaluated and matched;
//! 4. [`head`]: what each instance derives, buffered and flushed into the domains;
//! 5. [`aggregate`]: elements collected and decided; inside recursive components
//!    split into accumulating rules and encoded with clingo's semantics for
//!    non-monotone ones;
//! 6. [`emit`]: the [`GroundProgram`](aspire_program::GroundProgram), with auxiliary
//!    atoms, minimize and output tables, classical negation constraints;
//! 7. [`grounder`]: the [`Grounder`] that keeps state across ground calls and runs
//!    one call through the steps above.
//!
//! The public entry point is [`Grounder`]:
//! ```
//! use aspire_ground::{Config, Grounder, Part};
//! let mut symbols = aspire_program::SymbolTable::new();
//! let (_, parse) = aspire_syntax::parse_str("ex.lp", "p(1..3). q(X) :- p(X), X > 1.",
//!                                            symbols.strings_mut());
//! let mut g = Grounder::new(Config::default());
//! g.add(&parse.program, &mut symbols);
//! let mut diags = aspire_base::Diagnostics::new();
//! let base = Part::base(&mut symbols);
//! let program = g.ground(&[base], &mut symbols, &mut diags).unwrap();
//! // A stratified program grounds to facts: five shown atoms, no rules.
//! assert_eq!(program.outputs.len(), 5);
//! assert!(program.rules.is_empty());
//! ```

mod aggregate;
mod analyze;
mod emit;
mod grounder;
mod head;
mod instantiate;
mod ir;
mod rewrite;
mod stats;
mod stop;

#[cfg(test)]
mod testutil;

pub use grounder::{Config, GroundError, Grounder, Part};
pub use stats::{GroundStats, RuleStat};
pub use stop::{Stop, Stopped};
