//! The aspire facade: load, ground, solve — clingo's `Control`, in Rust.
//!
//! `engine` strings the stages of aspire together for the CLI, the agent, and any Rust
//! program that embeds aspire: [`Control`] loads files (through [`loader`], the only
//! library code that touches the file system), grounds with `aspire-ground`, solves with
//! `aspire-solve`, and maps models back to symbols, in one step or many (clingo's
//! multi-shot semantics). [`Cumulative`] grounds with a `Control` but solves every call
//! over the union of all steps so far, with externals as switches and releases that
//! retract rules (the AIA agent's reasoning steps).
//!
//! Everything a user needs is re-exported here, so this crate is the one dependency.
//!
//! # Solving a program
//!
//! Add text (or [`Control::load`] a file), ground the `base` part, solve. The callback
//! sees each model and returns `false` to stop; [`Options::models`] is clingo's `-n`
//! (0 for all).
//!
//! ```
//! use aspire_engine::{Control, Options, Satisfiability};
//! let mut ctl = Control::new(Options { models: 0, ..Options::default() });
//! ctl.add("base", &[], "{ a ; b }. :- a, b.").expect("the text parses");
//! ctl.ground().expect("the program grounds");
//! let mut answers = Vec::new();
//! let summary = ctl
//!     .solve(&[], &mut |ctl, model| {
//!         answers.push(ctl.shown_strings(model).join(" "));
//!         true
//!     })
//!     .expect("the program solves");
//! answers.sort();
//! assert_eq!(answers, ["", "a", "b"]);
//! assert_eq!(summary.result, Satisfiability::Sat);
//! assert!(summary.exhausted);
//! ```
//!
//! # Iterating models and reading symbols
//!
//! [`Control::models`] pulls the models one at a time (the search runs only as far as
//! the iterator is advanced). [`Control::view`] reads a model as clingo's `Model` does:
//! [`ModelView::symbols`] with [`Select`] (shown symbols, all true atoms, shown terms),
//! [`ModelView::contains`], costs. Symbols are handles into the control's
//! [`SymbolTable`]; [`SymbolTable::get`] takes them apart and
//! [`SymbolTable::to_string`] prints them as clingo does.
//!
//! ```
//! use aspire_engine::{Control, Options, Select, SymbolRef};
//! let mut ctl = Control::new(Options { models: 0, ..Options::default() });
//! ctl.add("base", &[], "p(1..3). { q(X) : p(X) } = 1. #show q/1.").expect("parses");
//! ctl.ground().expect("grounds");
//! let mut picked = Vec::new();
//! let mut models = ctl.models(&[]).expect("solves");
//! while let Some(model) = models.next() {
//!     let ctl = models.control();
//!     for s in ctl.view(&model).symbols(Select::SHOWN) {
//!         if let SymbolRef::Fun { args, .. } = ctl.symbols().get(s) {
//!             picked.push(args[0].as_int().expect("an integer"));
//!         }
//!     }
//! }
//! picked.sort();
//! assert_eq!(picked, [1, 2, 3]);
//! ```
//!
//! # Multi-shot solving: parts, externals, assumptions
//!
//! As in clingo, a program is split into parts with `#program name(params).`; each
//! ground call grounds the parts it names, and only the new rules reach the solver. An
//! `#external` atom is an input that each solve call sets
//! ([`Control::assign_external`]); assumptions hold for one call only. Incremental
//! planning grounds `step(1)`, `step(2)`, … until a plan exists:
//!
//! ```
//! use aspire_engine::{Control, ExternalValue, Options, Part, Satisfiability, Symbol};
//! let mut ctl = Control::new(Options::default());
//! ctl.add("base", &[], "at(0, 0).").expect("parses");
//! ctl.add("step", &["t"], "
//!     { move(t) }.
//!     at(t, P + 1) :- at(t - 1, P), move(t).
//!     at(t, P) :- at(t - 1, P), not move(t).
//!     #external query(t).
//!     :- query(t), not at(t, 2).
//! ").expect("parses");
//! ctl.ground().expect("grounds");
//! let step = ctl.symbols_mut().strings_mut().intern("step");
//! let mut t = 0;
//! let plan_length = loop {
//!     t += 1;
//!     ctl.ground_parts(&[Part { name: step, args: vec![Symbol::int(t)] }]).expect("grounds");
//!     let query = ctl.symbols_mut().function_str("query", &[Symbol::int(t)], false);
//!     if t > 1 {
//!         let before = ctl.symbols_mut().function_str("query", &[Symbol::int(t - 1)], false);
//!         ctl.release_external(before).expect("a solver");
//!     }
//!     ctl.assign_external(query, ExternalValue::True).expect("a solver");
//!     let summary = ctl.solve(&[], &mut |_, _| true).expect("solves");
//!     if summary.result == Satisfiability::Sat {
//!         break t;
//!     }
//! };
//! assert_eq!(plan_length, 2);
//!
//! // Assumptions: literals of atoms, for one call (`move(1)` must be false here).
//! let move1 = ctl.symbols_mut().function_str("move", &[Symbol::int(1)], false);
//! let atom = ctl.atom_of(move1).expect("move(1) is an atom");
//! let summary = ctl.solve(&[atom.neg()], &mut |_, _| true).expect("solves");
//! assert_eq!(summary.result, Satisfiability::Unsat);
//! ```
//!
//! # Optimisation
//!
//! Weak constraints and `#minimize` make the solver report improving models, each with
//! its costs; the last is optimal when [`SolveSummary::optimum_proven`] says so.
//! [`SolveConfig::opt_mode`] is clingo's `--opt-mode` ([`OptMode::OptN`] enumerates all
//! optimal models).
//!
//! ```
//! use aspire_engine::{Control, Options, OptMode, SolveConfig};
//! let mut options = Options::default();
//! options.solve = SolveConfig { opt_mode: OptMode::Opt, ..SolveConfig::default() };
//! let mut ctl = Control::new(options);
//! ctl.add("base", &[], "
//!     item(1..4). { take(I) : item(I) }.
//!     :- #sum { I : take(I) } < 5.
//!     #minimize { I : take(I) }.
//! ").expect("parses");
//! ctl.ground().expect("grounds");
//! let mut costs = Vec::new();
//! let summary = ctl
//!     .solve(&[], &mut |ctl, m| {
//!         costs.push(ctl.view(m).cost().to_vec());
//!         true
//!     })
//!     .expect("solves");
//! assert!(summary.optimum_proven);
//! assert_eq!(costs.last(), Some(&vec![5]));
//! ```
//!
//! # Errors
//!
//! Syntax and grounding errors are [`Diagnostic`]s with spans; a stage that fails
//! returns an [`Error`] and leaves the messages in [`Control::diagnostics`], which
//! render as clingo prints them (`file:line:col-col: error: …`).
//!
//! ```
//! use aspire_engine::{Control, Error, Options};
//! let mut ctl = Control::new(Options::default());
//! assert_eq!(ctl.add("base", &[], "p(X."), Err(Error::Parse)); // not added
//! let plain = |ctl: &Control, d: &aspire_engine::Diagnostics| -> String {
//!     d.iter().map(|d| d.render_plain(ctl.sources())).collect()
//! };
//! let errors = ctl.take_diagnostics();
//! let text = plain(&ctl, &errors);
//! assert!(text.starts_with("<string>:1:"), "{text}");
//! ctl.add("base", &[], "p(X) :- q.").expect("parses");
//! assert_eq!(ctl.ground().err(), Some(Error::Ground));
//! let text = plain(&ctl, ctl.diagnostics());
//! assert!(text.starts_with("<string>:1:1-"), "{text}");
//! assert!(text.contains("unsafe variables"), "{text}");
//! ```
//!
//! # More
//!
//! [`Control::symbolic_atoms`] lists the ground atoms with their literals;
//! [`Control::backend`] writes ground rules directly; [`Control::unsat_core`] names
//! the assumptions that made a call unsatisfiable; [`Control::statistics`] is the
//! statistics tree; [`Options::set`], [`Options::from_arguments`] and
//! [`Control::configure`] set the solve options by clingo's names;
//! [`Control::interrupt_handle`] stops a running search from another thread;
//! [`Cumulative`] is the mode in which every solve call sees all steps so far. The
//! crate's `examples/` are runnable programs (`cargo run -p aspire-engine --example
//! solve_file`).

mod atom_kinds;
pub mod backend;
mod configure;
pub mod control;
mod cumulative;
mod handle;
pub mod loader;
mod models;
mod solving;
mod statistics;
mod symbolic;

pub use aspire_base::{Diagnostic, Diagnostics, Severity, SourceMap, Span};
pub use aspire_ground::{Config as GroundConfig, GroundStats, Part, Stop as GroundStop};
pub use aspire_program::{
    Atom, AtomLit, Body, ExternalValue, GroundProgram, HeadKind, Rule, Symbol, SymbolRef,
    SymbolTable, WeightedLit,
};
pub use aspire_solve::{
    CdclConfig, EnumMode, Model, ModelKind, OptMode, OptStrategy, Projection, Satisfiability,
    SolveConfig, SolveStats, SolveSummary, Solver,
};
pub use backend::Backend;
pub use control::{Control, Error, Options};
pub use cumulative::{Cumulative, LentSolver};
pub use handle::{Models, SolveHandle};
pub use loader::{InputKind, Loaded, Loader};
pub use models::{ModelView, Select};
pub use statistics::Statistic;
pub use symbolic::{SymbolicAtom, SymbolicAtoms};
