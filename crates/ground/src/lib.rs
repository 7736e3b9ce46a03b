//! The semi-naive grounder: from the AST to a ground program (gringo's job).
//!
//! The pipeline follows gringo (Kaminski & Schaub, "On the foundations of grounding in
//! ASP", TPLP 2023; Gebser et al., "Potassco", AI Comm 2011) and DESIGN.md §4:
//!
//! 1. [`rewrite`]: constants, CR-rules, pools, heads, lowering to [`ir`] rules
//!    (variables, intervals, anonymous variables, folding, weak constraints), and
//!    projection of singleton variables; plain facts bypass all this ([`facts`]);
//! 2. [`safety`]: every variable bound, or an error naming every unsafe one; with
//!    [`Config::drop_unused`], [`unused`] drops the rules nothing observes;
//! 3. [`order`]: gringo's dependency analysis over rules (heads unified with body
//!    atoms), Tarjan SCCs ([`depgraph`]) in topological order, split by positive edges;
//! 4. [`fixpoint`]: semi-naive instantiation per component, over [`domain`]s with
//!    [`index`]es, planned by [`plan`] and executed by [`instantiate`]; heads in
//!    [`head`], buffered in [`pending`]; terms evaluated by [`eval`], matched by
//!    [`pattern`];
//! 5. aggregates: elements collected in [`aggregate`], decided in [`decide`]; inside
//!    recursive components split into accumulating rules ([`recursive`]) and encoded
//!    with clingo's semantics for non-monotone ones ([`nonmonotone`]);
//! 6. [`emit`] and [`output`]: the [`GroundProgram`](aspire_program::GroundProgram),
//!    with auxiliary atoms, minimize and output tables, classical negation constraints.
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

pub mod aggregate;
pub mod decide;
pub mod dedupe;
pub mod depgraph;
pub mod display;
pub mod domain;
pub mod emit;
pub mod eval;
pub mod facts;
pub mod fixpoint;
pub mod grounder;
pub mod head;
pub mod index;
pub mod instances;
pub mod instantiate;
pub mod ir;
pub mod nonmonotone;
pub mod order;
pub mod output;
pub mod pattern;
pub mod pending;
pub mod plan;
pub mod recursive;
pub mod rewrite;
pub mod safety;
pub mod stats;
pub mod stop;
pub mod unused;

#[cfg(test)]
mod testutil;

pub use grounder::{Config, GroundError, Grounder, Part};
pub use stats::{GroundStats, RuleStat};
pub use stop::{Stop, Stopped};
