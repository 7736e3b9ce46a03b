//! Cumulative multi-shot solving: every solve call sees the union of everything grounded
//! so far, with externals as switches and released externals as retracted guards.
//!
//! # The idea
//! clingo's multi-shot semantics (a [`Control`]) forbids a later step to add rules for
//! an atom that an earlier step defined (unless it is still external), and keeps one
//! solver whose learnt clauses stay valid because definitions never grow. A reasoning
//! loop such as the AIA agent's needs the opposite: each step adds rules for atoms of
//! earlier steps (`occurs(A, I)` of a new plan, `impossible(A, I)`), and retracts the
//! rules of the step before. A [`Cumulative`] gives this semantics:
//!
//! > the program of a solve call is the union of all ground rules produced so far,
//! > except the rules that need a released external, plus for each external atom the
//! > rule its value asks for (`True`: a fact, `Free`: a choice, `False`: nothing).
//!
//! An external is therefore two things at once: a declaration that makes the atom
//! known to the grounder early (so that rules over it are instantiated and `not a` is
//! not simplified away, even if `a` only gets rules in a later step: "open" atoms), and
//! a switch (`True` turns a guard on). Releasing an external makes it false for good:
//! the rules whose positive body contains it are dropped (they can never fire again),
//! and so are rules for it added later.
//!
//! # Solving
//! Since definitions grow between steps, the completion of a solver built for an
//! earlier step is not that of the current program: a fresh solver is built from the
//! live program (`live`: the union minus the pruned rules) at every solve call, in the
//! memory of the one before. Nothing learnt is kept, but what a release pruned is gone
//! from the solver, and the fact propagation the solver's program goes through is kept
//! from call to call (`aspire_program::propagate::KeptLayer`): what holds whatever the
//! externals' values follows each step and release, and each call propagates only its
//! values on a copy.
//!
//! Why not one solver that grows with the program (activation literals on the support
//! clauses and the unfounded-set check of every atom that may still get rules, retired
//! and renewed at each step, as incremental SAT withdraws clauses)? It would keep the
//! clauses and weight constraints of pruned rules (satisfied at the root, but not
//! deleted, and still propagating), fix nothing at the root about an atom that may get
//! rules, and rebuild its unfounded-set check at every step: on the AIA agent's steps,
//! where each release prunes the rules of the step before, it was slower than a
//! rebuild on every scenario.
//!
//! # Lending the solving half
//! [`Cumulative::lend_solver`] moves the live program and the solver out into a
//! [`LentSolver`], which solves the live program as it is; meanwhile the cumulative
//! control can ground (another thread can, holding it), and what it grounds is held
//! back, out of the program, the atoms by symbol and the live program, until
//! [`Cumulative::restore_solver`] and [`Cumulative::absorb`]. Solving and setting
//! externals need the half and are refused until it is back ([`Error::Lent`]). The AIA
//! agent grounds its next time step this way while a step solves.
//!
//! # Invariants
//! - The [`Control`] grounds every step; its program holds everything grounded but the
//!   rules and the held steps, and its own solver is never built.
//! - `half` is `None` exactly while the half is lent; steps grounded meanwhile are in
//!   `held`, in order, and nothing else is.

mod live;

use crate::control::{Control, Error, Options};
use aspire_ground::Part;
use aspire_program::{AtomLit, ExternalValue, GroundProgram, Symbol, SymbolTable};
use aspire_solve::{Model, SolveConfig, SolveSummary, Solver};
use live::Live;

/// A multi-shot control whose every solve call sees the union of all grounding steps
/// so far (see the module documentation).
///
/// # Example
/// ```
/// use aspire_engine::{Cumulative, ExternalValue, Options, Part};
/// let mut c = Cumulative::new(Options { models: 0, ..Options::default() });
/// c.add_text("t.lp", "#external g(1..2). #program now(k). a(k) :- g(k). #show a/1.");
/// c.ground().expect("base grounds");
/// let shown = |c: &mut Cumulative| {
///     let mut out = Vec::new();
///     c.solve(&[], &mut |ctl, m| {
///         out.push(ctl.shown_strings(m).join(" "));
///         true
///     })
///     .expect("solves");
///     out
/// };
/// for k in 1..=2 {
///     let now = c.symbols_mut().strings_mut().intern("now");
///     let arg = aspire_engine::Symbol::int(k);
///     c.ground_parts(&[Part { name: now, args: vec![arg] }]).expect("grounds");
///     let g = c.symbols_mut().function_str("g", &[arg], false);
///     c.assign_external(g, ExternalValue::True).expect("assigns");
///     if k == 2 {
///         // The guard of step 1 goes, and with it the rule of a(1).
///         let g1 = c.symbols_mut().function_str("g", &[aspire_engine::Symbol::int(1)], false);
///         c.release_external(g1).expect("releases");
///     }
/// }
/// assert_eq!(shown(&mut c), ["a(2)"]);
/// ```
#[derive(Debug)]
pub struct Cumulative {
    /// Loads and grounds; its program holds all but the rules.
    ctl: Control,
    /// The solving half; `None` while it is lent (boxed: it moves at every loan).
    half: Option<Box<Half>>,
    /// Grounding steps made while the solving half was lent, not yet part of the
    /// program ([`Cumulative::absorb`]).
    held: Vec<GroundProgram>,
}

/// The solving half of a cumulative control: the live program and its last solver.
#[derive(Debug)]
struct Half {
    live: Live,
    solver: Option<Solver>,
}

impl Cumulative {
    /// A cumulative control with the given options (`--cr-mode=subset` is refused at
    /// the first solve call).
    pub fn new(options: Options) -> Cumulative {
        Cumulative::with_symbols(options, SymbolTable::new())
    }

    /// A cumulative control whose symbol table starts as `symbols` (see
    /// [`Control::with_symbols`]).
    pub fn with_symbols(options: Options, symbols: SymbolTable) -> Cumulative {
        Cumulative {
            ctl: Control::with_symbols(options, symbols),
            half: Some(Box::new(Half {
                live: Live::new(),
                solver: None,
            })),
            held: Vec::new(),
        }
    }

    /// The control that grounds: symbols, diagnostics, sources, the shown symbols of a
    /// model, atoms by symbol. Its program has everything grounded so far but the rules
    /// (the live program has them, see [`Cumulative::live_rules`]) and the held steps.
    pub fn control(&self) -> &Control {
        &self.ctl
    }

    /// The symbol table, mutably (to build symbols for parts and externals).
    pub fn symbols_mut(&mut self) -> &mut SymbolTable {
        self.ctl.symbols_mut()
    }

    /// Adds program text under a made-up file name (see [`Control::add_text`]).
    pub fn add_text(&mut self, name: &str, text: &str) {
        self.ctl.add_text(name, text);
    }

    /// Adds a parsed program (see [`Control::add_ast`]).
    pub fn add_ast(&mut self, program: &aspire_syntax::ast::Program) {
        self.ctl.add_ast(program);
    }

    /// Adds a parsed program the caller hands over (see [`Control::add_program`]).
    pub fn add_program(&mut self, program: aspire_syntax::ast::Program) {
        self.ctl.add_program(program);
    }

    /// Grounds the `base` part of everything added so far.
    pub fn ground(&mut self) -> Result<(), Error> {
        let base = Part::base(self.ctl.symbols_mut());
        self.ground_parts(&[base])
    }

    /// Grounds the given parts of everything added so far. While the solving half is
    /// lent, the step is held back: the program, the atoms by symbol and the live
    /// program take it in at [`Cumulative::absorb`] (or the next call that grounds,
    /// solves or sets an external).
    pub fn ground_parts(&mut self, parts: &[Part]) -> Result<(), Error> {
        let delta = self.ctl.ground_step(parts)?;
        if self.half.is_none() {
            self.held.push(delta);
            return Ok(());
        }
        self.absorb();
        self.take_in(delta);
        Ok(())
    }

    /// Takes in the grounding steps made while the solving half was lent; nothing to
    /// do otherwise, or while it is still lent.
    pub fn absorb(&mut self) {
        if self.half.is_none() {
            return;
        }
        for delta in std::mem::take(&mut self.held) {
            self.take_in(delta);
        }
    }

    /// Makes a grounding step part of the live program (its rules) and of the
    /// control's program (the rest).
    fn take_in(&mut self, mut delta: GroundProgram) {
        let half = self.half.as_mut().expect("taken in with the half at home");
        half.live.append(&mut delta);
        self.ctl.record(delta);
    }

    /// The solving half, with the held steps taken in; `Error::Lent` while it is lent.
    fn half(&mut self) -> Result<&mut Half, Error> {
        if self.half.is_none() {
            return Err(Error::Lent);
        }
        self.absorb();
        Ok(self.half.as_mut().expect("checked above"))
    }

    /// Sets the truth value of an external atom (by symbol) for later solve calls;
    /// `Release` makes it false for good and prunes the rules that need it. Returns
    /// `false` if the symbol is not a ground atom of the program, or was released.
    pub fn assign_external(&mut self, atom: Symbol, value: ExternalValue) -> Result<bool, Error> {
        self.half()?;
        let Some(a) = self.ctl.atom_of(atom) else {
            return Ok(false);
        };
        Ok(self.half()?.live.assign(a, value))
    }

    /// Releases an external atom for good (by symbol): it is false from now on, and the
    /// rules that need it are dropped. Returns `false` if the symbol is not a ground
    /// atom of the program.
    pub fn release_external(&mut self, atom: Symbol) -> Result<bool, Error> {
        self.assign_external(atom, ExternalValue::Release)
    }

    /// Declares that the external atom `atom` (of value `False`) gets no more rules:
    /// from now on it is a normal atom defined by its rules. This changes no answer set
    /// (an external of value `False` is defined by its rules anyway), but the kept fact
    /// propagation can then count it false when it has no rule. A later rule for it is
    /// still taken. Returns `false` if the symbol is not such an external (or the
    /// solving half is lent).
    pub fn close_external(&mut self, atom: Symbol) -> bool {
        self.absorb();
        let Some(a) = self.ctl.atom_of(atom) else {
            return false;
        };
        self.half.as_mut().is_some_and(|h| h.live.close(a))
    }

    /// Does the part of the next solve call's work that later grounding steps and
    /// value changes do not undo: the fact propagation kept from call to call. A
    /// caller with time to spare (a thread preparing the control) calls it after
    /// grounding; while the half is lent it does nothing.
    pub fn prepare_solve(&mut self) {
        if let Some(h) = &mut self.half {
            h.live.prepare();
        }
    }

    /// The number of rules a solve call would see (the live rules, held steps not
    /// counted).
    pub fn live_rules(&self) -> usize {
        self.half.as_ref().map_or(0, |h| h.live.live_rules())
    }

    /// Solves under `assumptions`; `on_model` sees each model (and the control, to read
    /// it) and returns `false` to stop.
    pub fn solve(
        &mut self,
        assumptions: &[AtomLit],
        on_model: &mut dyn FnMut(&Control, &Model) -> bool,
    ) -> Result<SolveSummary, Error> {
        self.half()?;
        no_cr_subset(&self.ctl)?;
        let (config, time_limit) = (self.ctl.options.solve.clone(), self.ctl.time_limit);
        let half = self.half.as_mut().expect("checked above");
        let solver = half.live.synced(&mut half.solver, &config, time_limit)?;
        let ctl = &self.ctl;
        Ok(solver.solve(assumptions, &mut |m| on_model(ctl, m)))
    }

    /// Lends the solving half (the live program, the kept fact propagation, the
    /// solver), so that the control can ground further parts — in another thread, say
    /// — while the half solves the program as it is now. Until
    /// [`Cumulative::restore_solver`] the control solves nothing and changes no
    /// external ([`Error::Lent`]), and what it grounds is held back, out of the program
    /// and of the atoms by symbol; the models the half finds are read through the
    /// control once the half is back (the held steps are not part of them until
    /// [`Cumulative::absorb`]). The AIA agent grounds a time step ahead this way while
    /// it solves.
    pub fn lend_solver(&mut self) -> Result<LentSolver, Error> {
        self.half()?;
        no_cr_subset(&self.ctl)?;
        let half = self.half.take().expect("checked above");
        Ok(LentSolver {
            half,
            config: self.ctl.options.solve.clone(),
            time_limit: self.ctl.time_limit,
            build: std::time::Duration::ZERO,
        })
    }

    /// Puts back the solving half lent by [`Cumulative::lend_solver`] (with the solver
    /// it built); the steps grounded meanwhile stay held until [`Cumulative::absorb`].
    pub fn restore_solver(&mut self, lent: LentSolver) {
        self.half = Some(lent.half);
    }
}

/// A cumulative control's solve calls minimise CR-rule applications by cost only.
fn no_cr_subset(ctl: &Control) -> Result<(), Error> {
    if ctl.options.cr_subset {
        return Err(Error::Solve(
            "cumulative mode does not support --cr-mode=subset".into(),
        ));
    }
    Ok(())
}

/// The solving half of a cumulative control, lent by [`Cumulative::lend_solver`].
#[derive(Debug)]
pub struct LentSolver {
    half: Box<Half>,
    config: SolveConfig,
    time_limit: Option<std::time::Duration>,
    /// The time its solve calls spent building the solver (the live program after
    /// fact propagation) before searching.
    build: std::time::Duration,
}

impl LentSolver {
    /// The time the solve calls so far spent building the solver before they
    /// searched (what a caller's timing of a call splits off as "build").
    pub fn build_time(&self) -> std::time::Duration {
        self.build
    }

    /// Solves the program as it was when lent (as [`Cumulative::solve`] would then),
    /// under `assumptions`; `on_model` sees each model and returns `false` to stop.
    pub fn solve(
        &mut self,
        assumptions: &[AtomLit],
        on_model: &mut dyn FnMut(&Model) -> bool,
    ) -> Result<SolveSummary, Error> {
        let half = &mut self.half;
        let started = std::time::Instant::now();
        let s = half
            .live
            .synced(&mut half.solver, &self.config, self.time_limit)?;
        self.build += started.elapsed();
        Ok(s.solve(assumptions, on_model))
    }
}
