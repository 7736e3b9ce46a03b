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
//! # Where each construct is handled
//!
//! Every rule passes through `rewrite/mod.rs` (the order of the passes),
//! `analyze/safety.rs`, `analyze/order.rs` and `instantiate/fixpoint.rs` (which turns
//! an `ir` head into a `head::plan::HeadPlan`); the table names the files that know
//! the construct itself (paths under `src/`).
//!
//! | construct | files |
//! |---|---|
//! | choice `{ a; b } :- …`, with bounds or conditions; head aggregates | `rewrite/heads.rs` (plain choices plus a constraint over a body `#count`), `rewrite/lower/mod.rs`, `head/plan.rs` (`HeadPlan::Choice`), `head/pending.rs` (fact atoms left out, choices with the same ground body merged) |
//! | `#count`/`#sum`/`#min`/`#max` body aggregate | `rewrite/lower/body.rs` (elements, local variables), `instantiate/plan.rs` + `instantiate/exec.rs` (a test once its global variables are bound), `aggregate/collect.rs` (ground elements) + `aggregate/decide.rs` (truth, weight atoms through `emit/mod.rs`); over its own component `aggregate/recursive/` + `aggregate/nonmonotone.rs` |
//! | conditional literal `l : c` | `rewrite/lower/body.rs`, `rewrite/project.rs` (`not p(X,_)` inside), `instantiate/plan.rs` + `instantiate/exec.rs` (`Step::Cond`); over its own component `aggregate/recursive/`; in a head, `head/pending.rs` (disjunct `p : c`) |
//! | pool `p(1;2)`, `a :- b; c.` | `rewrite/unpool.rs` (a pool in a conditional literal's literal: `rewrite/lower/body.rs`) |
//! | interval `1..n` | `rewrite/lower/mod.rs` (an interval term becomes a literal `X = l..u`), `instantiate/plan.rs` + `instantiate/exec.rs` (`Step::Range` generates) |
//! | disjunction `a ; b :- …` | `rewrite/heads.rs`, `rewrite/lower/mod.rs`, `head/plan.rs` (`ElemPlan`), `head/pending.rs` (gringo's simplifications, conditional disjuncts); conditions over its own component `aggregate/recursive/` |
//! | weak constraint `:~ b. [w@p, t]` | `rewrite/mod.rs` → `rewrite/lower/mod.rs` (a rule with a minimize head), `head/plan.rs` (`HeadPlan::Minimize`), `emit/mod.rs` (the minimize table: one cost per distinct tuple) |
//! | `#minimize` / `#maximize` | as a weak constraint, one rule per element (`rewrite/mod.rs`; `#maximize` negates the weight) |
//! | `#show t : b.`, `#show p/n.` | `rewrite/mod.rs` → `rewrite/lower/mod.rs` (`Head::Show`), `head/plan.rs`, `emit/mod.rs` (the show table); `emit/output.rs` (the atoms' output table, `#show p/n.`, `#show.`) |
//! | CR-rule `r: h :+ b. [w@p]` | `rewrite/cr.rs` (a choice of the application atom, the rule under it, a marked weak constraint), `emit/mod.rs` (`GroundProgram::cr_minimizes`) |
//! | classical negation `-p(X)` | `ir/preds.rs` (`-p/1` is a signature of its own), `emit/output.rs` (`:- p(X), -p(X).` for complementary atoms) |
//! | `#external a : b. [v]` | `rewrite/mod.rs` → `rewrite/lower/mod.rs`, `head/plan.rs` + `head/pending.rs` (`Kind::External`), `grounder/mod.rs` (`<incmode>`'s `#external query(t).`) |
//! | `#heuristic`, `#project`, `#edge` | `rewrite/mod.rs` → `rewrite/lower/mod.rs`, `head/plan.rs` → `emit/mod.rs` (`Emitter::heuristic`, `Emitter::edge`; `#project a` to the program's projection), `emit/output.rs` (`#project p/n.`), `analyze/unused.rs` (`#project` and `#heuristic` atoms count as read) |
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
