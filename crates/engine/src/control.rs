//! `Control`: load, ground and solve, in one or many steps.
//!
//! A [`Control`] owns everything a run needs: the source files, the symbol table
//! (shared by parser, grounder and output), the grounder's state, the accumulated ground
//! program, and the solver. The life of a one-shot call is
//!
//! ```text
//! load files ──▶ ground (the `base` part) ──▶ solve ──▶ models as shown symbols
//! ```
//!
//! and a multi-shot user (clingo's `Control` API) repeats `add` / `ground` /
//! `assign_external` / `solve`: the grounder keeps its domains and atom numbers, each
//! `ground` call yields only new rules, and the solver receives them as an increment
//! (clingo's semantics: an atom gets rules in one step only, unless it is external
//! until then). A caller that needs every solve call to see the union of all steps,
//! with atoms of earlier steps getting rules later, uses [`crate::Cumulative`], which
//! grounds with a `Control` and solves in its own way.
//!
//! # Example
//! ```
//! use aspire_engine::{Control, Options};
//! let mut ctl = Control::new(Options { models: 0, ..Options::default() });
//! ctl.add_text("example.lp", "{ a ; b }. :- a, b. #show a/0. #show b/0.");
//! ctl.ground().expect("the program grounds");
//! let mut answers = Vec::new();
//! let summary = ctl.solve(&[], &mut |ctl, model| {
//!     answers.push(ctl.shown_strings(model).join(" "));
//!     true
//! }).expect("the program solves");
//! answers.sort();
//! assert_eq!(answers, ["", "a", "b"]);
//! assert!(summary.exhausted);
//! ```

use crate::loader::{InputKind, Loader};
use aspire_base::{Diagnostic, Diagnostics, HashMap, SourceMap};
use aspire_ground::{Grounder, Part};
use aspire_program::{Atom, GroundProgram, Symbol, SymbolTable};
use aspire_solve::{SolveConfig, Solver};
use std::fmt;

/// Options of a control.
#[derive(Clone, Debug)]
pub struct Options {
    /// `-c name=term`, in order (later ones win).
    pub consts: Vec<(String, String)>,
    /// Options of the grounder (warnings, names).
    pub ground: aspire_ground::Config,
    /// Options of the solver.
    pub solve: SolveConfig,
    /// Number of models (0 for all); copied into `solve.models`. [default 1]
    pub models: u64,
    /// `--cr-mode=subset`: CR-rule applications are minimised by set inclusion instead of
    /// by cost (their minimize statements leave the objective). [default false]
    pub cr_subset: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            consts: Vec::new(),
            ground: aspire_ground::Config::default(),
            solve: SolveConfig::default(),
            models: 1,
            cr_subset: false,
        }
    }
}

/// Why a stage stopped.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Error {
    /// The input has syntax errors (the diagnostics say which).
    Parse,
    /// Grounding reported errors (unsafe variables, undefined constants, …).
    Ground,
    /// The ground program is not acceptable to the solver.
    Solve(String),
    /// The solver is lent out ([`Control::lend_solver`], a running
    /// [`crate::SolveHandle`], or a cumulative control's solving half,
    /// [`crate::Cumulative::lend_solver`]): solving and changing externals wait until
    /// it is back.
    Lent,
    /// Grounding stopped at the deadline of [`Control::set_ground_stop`].
    TimeLimit,
    /// Grounding stopped because the interrupt flag of [`Control::set_ground_stop`]
    /// was set.
    Interrupted,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Parse => f.write_str("parsing failed"),
            Error::Ground => f.write_str("grounding stopped because of errors"),
            Error::Solve(m) => write!(f, "solving failed: {m}"),
            Error::Lent => f.write_str("the solver is lent out"),
            Error::TimeLimit => f.write_str("grounding stopped at the time limit"),
            Error::Interrupted => f.write_str("grounding interrupted"),
        }
    }
}

impl std::error::Error for Error {}

/// Grounding and solving, in one or many steps (see the module documentation).
pub struct Control {
    pub(crate) options: Options,
    pub(crate) sources: SourceMap,
    pub(crate) symbols: SymbolTable,
    pub(crate) diagnostics: Diagnostics,
    pub(crate) loader: Loader,
    /// Index into `loader.loaded` of the first text not yet handed to the grounder.
    added: usize,
    pub(crate) grounder: Grounder,
    pub(crate) consts_defined: bool,
    /// Every statement grounded so far (all steps); in a [`crate::Cumulative`], all but
    /// the rules, which its live program keeps.
    pub(crate) program: GroundProgram,
    /// The statements grounded since the solver last received any: the increment of
    /// the next solve call.
    pub(crate) increment: GroundProgram,
    pub(crate) solver: Option<Solver>,
    /// The atom of each named symbol.
    pub(crate) atom_index: HashMap<Symbol, Atom>,
    /// Programs added as ASTs, not yet handed to the grounder.
    fed_asts: Vec<aspire_syntax::ast::Program>,
    /// The time limit of each solve call.
    pub(crate) time_limit: Option<std::time::Duration>,
    /// The `#const` statements seen so far: name, printed value, `[override]`.
    const_decls: Vec<(String, String, bool)>,
    /// Copies of the programs handed to the grounder, when asked to keep them
    /// ([`Control::keep_programs`]).
    kept: Option<Vec<aspire_syntax::ast::Program>>,
    /// Whether the solver is lent out ([`Control::lend_solver`]).
    pub(crate) lent: bool,
    /// The atoms known to be facts and the external atoms not yet released, for the
    /// symbolic atoms.
    pub(crate) atom_kinds: crate::atom_kinds::AtomKinds,
    /// The number of parts made for atoms that the backend declared by symbol.
    pub(crate) backend_parts: u32,
    /// The assumptions of the last solve call, and its summary once it has ended (for
    /// the unsatisfiable core and the statistics).
    pub(crate) last_call: (
        Vec<aspire_program::AtomLit>,
        Option<aspire_solve::SolveSummary>,
    ),
    /// The number of solve calls so far.
    pub(crate) calls: u64,
}

impl fmt::Debug for Control {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Control")
            .field("files", &self.sources.len())
            .field("atoms", &self.program.atom_count)
            .field("rules", &self.program.rules.len())
            .finish()
    }
}

impl Control {
    /// A control whose symbol table starts as `symbols` (so that ASTs built against it,
    /// for instance by the AL front end, can be added with [`Control::add_ast`]).
    pub fn with_symbols(options: Options, symbols: SymbolTable) -> Control {
        let mut c = Control::new(options);
        c.symbols = symbols;
        c
    }

    /// A control with the given options.
    pub fn new(mut options: Options) -> Control {
        options.solve.models = options.models;
        Control {
            grounder: Grounder::new(options.ground.clone()),
            options,
            sources: SourceMap::new(),
            symbols: SymbolTable::new(),
            diagnostics: Diagnostics::new(),
            loader: Loader::new(),
            added: 0,
            consts_defined: false,
            program: GroundProgram::new(),
            increment: GroundProgram::new(),
            solver: None,
            atom_index: HashMap::new(),
            fed_asts: Vec::new(),
            const_decls: Vec::new(),
            time_limit: None,
            kept: None,
            lent: false,
            atom_kinds: crate::atom_kinds::AtomKinds::default(),
            backend_parts: 0,
            last_call: (Vec::new(), None),
            calls: 0,
        }
    }

    /// For a check against the non-ground program (`--verify`): from now on keep a
    /// copy of every program handed to the grounder (parsed files, included files,
    /// added ASTs, AL translations; see [`Control::kept_programs`]), and number and
    /// name every fact, so that [`Control::model_atoms`] names every true atom of a
    /// model. Call it before the first `ground`.
    pub fn keep_programs(&mut self) {
        self.kept.get_or_insert_with(Vec::new);
        let config = self.grounder.config_mut();
        config.emit_all_facts = true;
        config.atom_names = true;
    }

    /// The programs handed to the grounder so far, in order, when
    /// [`Control::keep_programs`] was called (empty otherwise).
    pub fn kept_programs(&self) -> &[aspire_syntax::ast::Program] {
        self.kept.as_deref().unwrap_or_default()
    }

    /// Every named true atom of a model, facts included when [`Control::keep_programs`]
    /// was called first, and the grounder's own atoms (names starting with `#`, such as
    /// the CR-rules' `#appl`) too; in atom order.
    pub fn model_atoms(&self, model: &aspire_solve::Model) -> Vec<Symbol> {
        model
            .atoms
            .iter()
            .filter_map(|&a| self.symbol_of(a))
            .collect()
    }

    /// Loads a file (`-` is standard input), following its `#include`s.
    pub fn load(&mut self, path: &str) {
        self.loader.load_path(
            path,
            &mut self.sources,
            self.symbols.strings_mut(),
            &mut self.diagnostics,
        );
    }

    /// Adds program text under a made-up file name (`.al` names are AL).
    pub fn add_text(&mut self, name: &str, text: &str) {
        self.loader.load_text(
            name,
            text.to_string(),
            InputKind::of(name),
            None,
            &mut self.sources,
            self.symbols.strings_mut(),
            &mut self.diagnostics,
        );
    }

    /// Adds program text given as bytes (standard input read by the caller) under a
    /// made-up file name: text that is not UTF-8 is an error at its first invalid
    /// sequence.
    pub fn add_bytes(&mut self, name: &str, bytes: Vec<u8>) {
        self.loader.load_bytes(
            name,
            bytes,
            InputKind::of(name),
            &mut self.sources,
            self.symbols.strings_mut(),
            &mut self.diagnostics,
        );
    }

    /// Adds a parsed program (its names must be interned in this control's symbol
    /// table, see [`Control::with_symbols`]).
    pub fn add_ast(&mut self, program: &aspire_syntax::ast::Program) {
        self.fed_asts.push(program.clone());
    }

    /// [`Control::add_ast`] for a program the caller hands over (not copied).
    pub fn add_program(&mut self, program: aspire_syntax::ast::Program) {
        self.fed_asts.push(program);
    }

    /// Whether some file asked for clingo's incremental mode (`#include <incmode>.`).
    pub fn incmode(&self) -> bool {
        self.loader.incmode
    }

    /// The source files (for rendering diagnostics).
    pub fn sources(&self) -> &SourceMap {
        &self.sources
    }

    /// The symbol table.
    pub fn symbols(&self) -> &SymbolTable {
        &self.symbols
    }

    /// The symbol table, mutably (to build symbols for externals and assumptions).
    pub fn symbols_mut(&mut self) -> &mut SymbolTable {
        &mut self.symbols
    }

    /// The diagnostics reported so far.
    pub fn diagnostics(&self) -> &Diagnostics {
        &self.diagnostics
    }

    /// Takes the diagnostics reported so far.
    pub fn take_diagnostics(&mut self) -> Diagnostics {
        std::mem::take(&mut self.diagnostics)
    }

    /// Whether an error was reported.
    pub fn has_errors(&self) -> bool {
        self.diagnostics.has_errors()
    }

    /// Everything grounded so far (in a [`crate::Cumulative`], without the rules: see
    /// [`crate::Cumulative::control`]).
    pub fn program(&self) -> &GroundProgram {
        &self.program
    }

    /// The grounder's statistics.
    pub fn ground_stats(&self) -> &aspire_ground::GroundStats {
        self.grounder.stats()
    }

    /// The solver, once `solve` has been called.
    pub fn solver(&self) -> Option<&Solver> {
        self.solver.as_ref()
    }

    /// The options.
    pub fn options(&self) -> &Options {
        &self.options
    }

    /// Changes the number of models of later solve calls (0 for all; clingo's `-n`).
    pub fn set_models(&mut self, models: u64) {
        self.options.models = models;
        let config = self.options.solve.clone();
        self.set_solve_config(config);
    }

    /// Changes the solver options for later solve calls.
    pub fn set_solve_config(&mut self, mut config: SolveConfig) {
        config.models = self.options.models;
        if let Some(s) = &mut self.solver {
            s.set_config(&config);
        }
        self.options.solve = config;
    }

    /// Hands texts loaded since the last call to the grounder (AL texts are translated
    /// first). Returns `Err(Error::Parse)` if any text had a syntax error.
    fn feed(&mut self) -> Result<(), Error> {
        if self.diagnostics.has_errors() {
            return Err(Error::Parse);
        }
        if !self.consts_defined {
            self.consts_defined = true;
            for (name, value) in self.options.consts.clone() {
                self.define_const(&name, &value)?;
            }
        }
        let new: Vec<usize> = (self.added..self.loader.loaded.len()).collect();
        self.added = self.loader.loaded.len();
        let al: Vec<_> = new
            .iter()
            .filter(|&&i| self.loader.loaded[i].kind == InputKind::Al)
            .map(|&i| self.loader.loaded[i].file)
            .collect();
        for &i in &new {
            if self.loader.loaded[i].kind == InputKind::Lp {
                let program = std::mem::take(&mut self.loader.loaded[i].program);
                self.record_consts(&program);
                self.grounder.add(&program, &mut self.symbols);
                self.keep(program);
            }
        }
        for program in std::mem::take(&mut self.fed_asts) {
            self.grounder.add(&program, &mut self.symbols);
            self.keep(program);
        }
        if !al.is_empty() {
            match aspire_al::compile(&self.sources, &al, self.symbols.strings_mut()) {
                Ok(t) => {
                    let mut w = t.warnings;
                    self.diagnostics.append(&mut w);
                    self.grounder.add(&t.program, &mut self.symbols);
                    self.keep(t.program);
                }
                Err(mut d) => {
                    self.diagnostics.append(&mut d);
                    return Err(Error::Parse);
                }
            }
        }
        Ok(())
    }

    fn keep(&mut self, program: aspire_syntax::ast::Program) {
        if let Some(k) = &mut self.kept {
            k.push(program);
        }
    }

    fn record_consts(&mut self, program: &aspire_syntax::ast::Program) {
        use aspire_syntax::ast::{ConstKind, StatementKind};
        for st in &program.statements {
            if let StatementKind::Const(c) = &st.kind {
                let strings = self.symbols.strings();
                let name = strings.resolve(c.name.name).to_string();
                let value = aspire_syntax::print::display(&c.value, strings).to_string();
                self.const_decls
                    .push((name, value, c.kind == ConstKind::Override));
            }
        }
    }

    /// The value of constant `name` as the grounder uses it (`-c` overrides a
    /// `#const … [default]`, a `#const … [override]` overrides `-c`), if it is a ground
    /// term; call it after `ground`.
    pub fn constant(&mut self, name: &str) -> Option<Symbol> {
        let decl = self.const_decls.iter().rev().find(|(n, _, _)| n == name);
        let cmd = self
            .options
            .consts
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.clone());
        let text = match (decl, cmd) {
            (Some((_, v, true)), _) => v.clone(),
            (_, Some(v)) => v,
            (Some((_, v, false)), None) => v.clone(),
            (None, None) => return None,
        };
        self.symbols.parse(&text).ok()
    }

    /// `-c name=value`: the value is parsed as a term (errors point into `<cmd>`).
    fn define_const(&mut self, name: &str, value: &str) -> Result<(), Error> {
        let file = self.sources.add("<cmd>", value.to_string());
        let text = self.sources.file(file).text.clone();
        let mut parser = aspire_syntax::Parser::new(
            &text,
            file,
            self.symbols.strings_mut(),
            aspire_syntax::LexerConfig::default(),
        );
        let term = parser.term();
        let trailing = !parser.at(aspire_syntax::token::TokenKind::Eof);
        let span = parser.last_span();
        let mut d = parser.finish();
        if d.has_errors() || trailing || term.is_err() {
            if !d.has_errors() {
                d.push(Diagnostic::error(
                    span,
                    format!("invalid constant value: {value}"),
                ));
            }
            self.diagnostics.append(&mut d);
            return Err(Error::Parse);
        }
        let Ok(term) = term else {
            return Err(Error::Parse);
        };
        let id = self.symbols.strings_mut().intern(name);
        self.grounder.define_const(id, term);
        Ok(())
    }

    /// Makes later ground calls stop early when `stop`'s deadline passes or its flag
    /// is set (`--time-limit`, Ctrl-C): they return [`Error::TimeLimit`] or
    /// [`Error::Interrupted`], and the session grounds nothing more.
    pub fn set_ground_stop(&mut self, stop: aspire_ground::Stop) {
        self.grounder.set_stop(stop);
    }

    /// Grounds the `base` part of everything loaded so far.
    pub fn ground(&mut self) -> Result<&GroundProgram, Error> {
        let base = Part::base(&mut self.symbols);
        self.ground_parts(&[base])
    }

    /// Grounds the given program parts (with their parameters) of everything loaded so
    /// far; the result is the increment the next solve call hands to the solver (this
    /// call's statements, and those of earlier calls since the last solve call).
    pub fn ground_parts(&mut self, parts: &[Part]) -> Result<&GroundProgram, Error> {
        let delta = self.ground_step(parts)?;
        Ok(self.take_in(delta))
    }

    /// Grounds `parts` of everything loaded so far: the new statements, not yet part of
    /// the program.
    pub(crate) fn ground_step(&mut self, parts: &[Part]) -> Result<GroundProgram, Error> {
        self.feed()?;
        self.grounder
            .ground(parts, &mut self.symbols, &mut self.diagnostics)
            .map_err(|e| match e {
                aspire_ground::GroundError::Errors(_) => Error::Ground,
                aspire_ground::GroundError::Stopped(aspire_ground::Stopped::TimeLimit) => {
                    Error::TimeLimit
                }
                aspire_ground::GroundError::Stopped(aspire_ground::Stopped::Interrupted) => {
                    Error::Interrupted
                }
            })
    }

    /// Makes a grounding step part of the program and of the next increment.
    pub(crate) fn take_in(&mut self, delta: GroundProgram) -> &GroundProgram {
        self.index_atoms(&delta);
        if self.solver.is_none()
            && self.increment.is_empty()
            && self.program.is_empty()
            && self.program.atom_count == 0
        {
            // The first call without a solver (every one-shot run): the solver will be
            // built from `program`, which is this delta, so it is moved there and not
            // copied into `increment` as well.
            append_owned(&mut self.program, delta);
            return &self.program;
        }
        append(&mut self.program, &delta);
        append_owned(&mut self.increment, delta);
        &self.increment
    }

    /// Makes a grounding step whose rules a [`crate::Cumulative`] keeps part of the
    /// program (its atoms by symbol, everything but the rules), bypassing the solver.
    pub(crate) fn record(&mut self, delta: GroundProgram) {
        self.index_atoms(&delta);
        append_owned(&mut self.program, delta);
    }

    fn index_atoms(&mut self, delta: &GroundProgram) {
        for &(a, s) in &delta.atom_names {
            self.atom_index.insert(s, a);
        }
        self.atom_kinds.note(delta);
    }

    /// Adds a ground program directly (aspif input): it bypasses the grounder and is
    /// handed to the solver at the next solve call.
    pub fn add_ground(&mut self, program: GroundProgram) {
        self.take_in(program);
    }
}

/// Appends the statements of `delta` to `acc` (atom numbers are global).
fn append(acc: &mut GroundProgram, delta: &GroundProgram) {
    append_owned(acc, delta.clone());
}

/// Appends the statements of `delta` to `acc`, moving them (a ground call's delta goes
/// to the solver's increment this way, so that it is copied once, not twice).
fn append_owned(acc: &mut GroundProgram, delta: GroundProgram) {
    let GroundProgram {
        atom_count,
        mut rules,
        mut minimizes,
        mut outputs,
        mut externals,
        projections,
        mut assumptions,
        mut heuristics,
        mut edges,
        atom_names,
        cr_minimizes,
    } = delta;
    acc.atom_count = acc.atom_count.max(atom_count);
    acc.rules.append(&mut rules);
    let offset = acc.minimizes.len();
    acc.cr_minimizes
        .extend(cr_minimizes.iter().map(|i| i + offset));
    acc.minimizes.append(&mut minimizes);
    acc.outputs.append(&mut outputs);
    acc.externals.append(&mut externals);
    if let Some(p) = projections {
        acc.add_projection(p);
    }
    acc.assumptions.append(&mut assumptions);
    acc.heuristics.append(&mut heuristics);
    acc.edges.append(&mut edges);
    if !atom_names.is_empty() {
        acc.atom_names.extend(atom_names);
        acc.atom_names.sort_by_key(|(a, _)| *a);
        acc.atom_names.dedup_by_key(|(a, _)| *a);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aspire_solve::SolveSummary;

    fn answers(text: &str, models: u64) -> (Vec<String>, SolveSummary) {
        let mut ctl = Control::new(Options {
            models,
            ..Options::default()
        });
        ctl.add_text("t.lp", text);
        ctl.ground().expect("grounds");
        let mut out = Vec::new();
        let s = ctl
            .solve(&[], &mut |ctl, m| {
                let mut v = ctl.shown_strings(m);
                v.sort();
                out.push(v.join(" "));
                true
            })
            .expect("solves");
        out.sort();
        (out, s)
    }

    #[test]
    fn one_shot() {
        let (a, s) = answers("p(1..3). { q(X) : p(X) } = 1.", 0);
        assert_eq!(a.len(), 3);
        assert!(a.iter().all(|m| m.starts_with("p(1) p(2) p(3) q(")));
        assert!(s.exhausted);
    }

    #[test]
    fn constants_from_the_command_line() {
        let mut ctl = Control::new(Options {
            consts: vec![("n".into(), "2".into())],
            ..Options::default()
        });
        ctl.add_text("t.lp", "#const n = 5. p(1..n).");
        ctl.ground().expect("grounds");
        let mut got = Vec::new();
        ctl.solve(&[], &mut |c, m| {
            got = c.shown_strings(m);
            true
        })
        .unwrap();
        got.sort();
        assert_eq!(got, ["p(1)", "p(2)"]);
    }

    #[test]
    fn bad_constant_value_is_a_diagnostic() {
        let mut ctl = Control::new(Options {
            consts: vec![("n".into(), "2 +".into())],
            ..Options::default()
        });
        ctl.add_text("t.lp", "p(n).");
        assert_eq!(ctl.ground().err(), Some(Error::Parse));
        assert!(ctl.has_errors());
    }

    #[test]
    fn syntax_errors_stop_grounding() {
        let mut ctl = Control::new(Options::default());
        ctl.add_text("t.lp", "p(X q.");
        assert_eq!(ctl.ground().err(), Some(Error::Parse));
    }

    #[test]
    fn a_control_can_move_to_another_thread() {
        // A caller may ground in a second thread (the agent does).
        fn send<T: Send>() {}
        send::<Control>();
    }
}
