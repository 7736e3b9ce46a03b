//! Adding to a control's program from the API: text to a named part (clingo's
//! `Control.add(name, params, text)`), and ground statements directly (clingo's
//! backend).
//!
//! `add` parses the text at once, as if it started with `#program name(params).`, so
//! that its statements belong to that part until the text opens another one; a text
//! with syntax errors is not added at all.
//!
//! The backend writes aspif-shaped statements over atom numbers: rules (normal,
//! disjunctive, choice), weight rules, minimize statements, externals, assumptions and
//! projection atoms. They reach the solver with the next increment, like a ground
//! call's. An atom the backend names by a symbol must be an atom the *grounder* knows,
//! because a program grounded later may use it (`q :- a.` after the backend added
//! `{a}.` derives `q` in clingo). So a symbol the grounder does not know yet is
//! declared to it by grounding `#external a.` in a part of its own (a name no program
//! can write), and the declaration's external entry is dropped: the atom is an
//! ordinary one, defined by the rules the backend gives it. An atom without a symbol
//! is numbered above every atom of the grounder, which numbers later atoms above it.
//!
//! Weight rules take negative weights as clingo's backend does: a term `w·l` with
//! `w < 0` is `|w|·not l` with the bound raised by `|w|` (the solver's weight bodies
//! have positive weights only).

use crate::control::{Control, Error};
use aspire_base::Span;
use aspire_ground::Part;
use aspire_program::{Atom, AtomLit, ExternalValue, GroundProgram, Symbol, SymbolRef, WeightedLit};
use aspire_syntax::ast::{Ident, ProgramDecl, Statement, StatementKind};

impl Control {
    /// Adds `text` to the part `name` with parameters `params` (clingo's
    /// `add(name, params, text)`): the text is parsed now, as if it started with
    /// `#program name(params).`, and grounded by later ground calls of that part. The
    /// file name in messages is `<string>`.
    ///
    /// A text with syntax errors is not added: the result is `Err(Error::Parse)` and
    /// the errors are in [`Control::diagnostics`]; take them
    /// ([`Control::take_diagnostics`]) before grounding.
    ///
    /// # Example
    /// ```
    /// use aspire_engine::{Control, Options, Part};
    /// let mut ctl = Control::new(Options::default());
    /// ctl.add("step", &["t"], "p(t).").expect("parses");
    /// let step = ctl.symbols_mut().strings_mut().intern("step");
    /// let args = vec![aspire_engine::Symbol::int(3)];
    /// ctl.ground_parts(&[Part { name: step, args }]).expect("grounds");
    /// let mut shown = Vec::new();
    /// ctl.solve(&[], &mut |ctl, m| {
    ///     shown = ctl.shown_strings(m);
    ///     true
    /// })
    /// .expect("solves");
    /// assert_eq!(shown, ["p(3)"]);
    /// ```
    pub fn add(&mut self, name: &str, params: &[&str], text: &str) -> Result<(), Error> {
        let before = self.loader.loaded.len();
        let errors = self.diagnostics.error_count();
        self.loader.load_text(
            "<string>",
            text.to_string(),
            crate::loader::InputKind::Lp,
            None,
            &mut self.sources,
            self.symbols.strings_mut(),
            &mut self.diagnostics,
        );
        if self.diagnostics.error_count() > errors {
            self.loader.loaded.truncate(before);
            return Err(Error::Parse);
        }
        self.open_part(before, name, params);
        Ok(())
    }

    /// Puts `#program name(params).` before the statements of the text loaded at
    /// `index` (an empty span at its start: nothing in the text moves).
    fn open_part(&mut self, index: usize, name: &str, params: &[&str]) {
        let Some(loaded) = self.loader.loaded.get_mut(index) else {
            return;
        };
        let span = Span::new(loaded.file, 0, 0);
        let strings = self.symbols.strings_mut();
        let ident = |strings: &mut aspire_base::Strings, s: &str| Ident {
            span,
            name: strings.intern(s),
        };
        let decl = ProgramDecl {
            span,
            name: ident(strings, name),
            params: params.iter().map(|p| ident(strings, p)).collect(),
        };
        loaded.program.statements.insert(
            0,
            Statement {
                span,
                kind: StatementKind::Program(decl),
            },
        );
    }

    /// The number of atoms in use: the grounder's and every program's taken in.
    fn atoms_in_use(&self) -> u32 {
        self.program
            .atom_count
            .max(self.increment.atom_count)
            .max(self.grounder.atom_count())
    }

    /// A new atom without a name (clingo's `Backend.add_atom()`), numbered above every
    /// atom in use; later ground calls number their atoms above it.
    pub fn fresh_atom(&mut self) -> Atom {
        let n = self.atoms_in_use() + 1;
        self.grounder.reserve_atoms(n);
        let mut marker = GroundProgram::new();
        marker.atom_count = n;
        self.take_in(marker);
        Atom::new(n)
    }

    /// The atom named `symbol` (clingo's `Backend.add_atom(symbol)`): the existing atom,
    /// or a new one declared to the grounder (see the module documentation). The symbol
    /// must be a constant or function (with a name).
    pub fn declare_atom(&mut self, symbol: Symbol) -> Result<Atom, Error> {
        if let Some(a) = self.atom_of(symbol) {
            return Ok(a);
        }
        match self.symbols.get(symbol) {
            SymbolRef::Fun { name, .. } if !self.symbols.str(name).is_empty() => {}
            _ => {
                return Err(Error::Solve(format!(
                    "an atom must be a constant or a function, not {}",
                    self.symbols.to_string(symbol)
                )));
            }
        }
        let text = format!("#external {}.", self.symbols.to_string(symbol));
        let part = format!("#backend{}", self.backend_parts);
        self.backend_parts += 1;
        let before = self.loader.loaded.len();
        self.loader.load_text(
            "<backend>",
            text,
            crate::loader::InputKind::Lp,
            None,
            &mut self.sources,
            self.symbols.strings_mut(),
            &mut self.diagnostics,
        );
        self.open_part(before, &part, &[]);
        let name = self.symbols.strings_mut().intern(&part);
        let mut delta = self.ground_step(&[Part {
            name,
            args: Vec::new(),
        }])?;
        self.take_in_declared(&mut delta, symbol);
        self.atom_of(symbol)
            .ok_or_else(|| Error::Solve("the declared atom got no number".to_string()))
    }

    /// Takes in the grounding of `#external symbol.` without its external entry.
    fn take_in_declared(&mut self, delta: &mut GroundProgram, symbol: Symbol) {
        let atom = delta
            .atom_names
            .iter()
            .find(|&&(_, s)| s == symbol)
            .map(|&(a, _)| a);
        delta.externals.retain(|e| Some(e.atom) != atom);
        self.take_in(std::mem::take(delta));
    }

    /// A backend writing statements into this control (see the module documentation);
    /// they are taken in when it is closed or dropped.
    ///
    /// # Example
    /// ```
    /// use aspire_engine::{Control, Options};
    /// let mut ctl = Control::new(Options { models: 0, ..Options::default() });
    /// let a = ctl.symbols_mut().constant_str("a", false);
    /// let mut backend = ctl.backend();
    /// let atom = backend.add_atom(Some(a)).expect("a is an atom");
    /// backend.add_rule(&[atom], &[], true); // { a }.
    /// backend.close().expect("valid statements");
    /// ctl.add("base", &[], "q :- a.").expect("parses");
    /// ctl.ground().expect("grounds");
    /// let mut answers = Vec::new();
    /// ctl.solve(&[], &mut |ctl, m| {
    ///     answers.push(ctl.shown_strings(m).join(" "));
    ///     true
    /// })
    /// .expect("solves");
    /// answers.sort();
    /// assert_eq!(answers, ["", "a q"]);
    /// ```
    pub fn backend(&mut self) -> Backend<'_> {
        Backend {
            ctl: self,
            program: GroundProgram::new(),
        }
    }
}

/// Writes ground statements into a [`Control`] ([`Control::backend`]).
pub struct Backend<'a> {
    ctl: &'a mut Control,
    program: GroundProgram,
}

impl std::fmt::Debug for Backend<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Backend")
            .field("rules", &self.program.rules.len())
            .finish_non_exhaustive()
    }
}

/// The positive-weight form of `bound ≤ Σ wᵢ·lᵢ` (see the module documentation):
/// zero weights dropped, `w·l` with `w < 0` as `|w|·not l` and the bound raised by
/// `|w|`.
pub fn positive_weights(bound: i64, lits: &[WeightedLit]) -> (i64, Vec<WeightedLit>) {
    let mut bound = bound;
    let mut out = Vec::with_capacity(lits.len());
    for w in lits {
        if w.weight > 0 {
            out.push(*w);
        } else if w.weight < 0 {
            bound = bound.saturating_sub(w.weight);
            out.push(WeightedLit::new(w.lit.negate(), w.weight.saturating_neg()));
        }
    }
    (bound, out)
}

impl Backend<'_> {
    /// The atom named `symbol`, or a new atom without a name for `None`.
    pub fn add_atom(&mut self, symbol: Option<Symbol>) -> Result<Atom, Error> {
        match symbol {
            Some(s) => self.ctl.declare_atom(s),
            None => Ok(self.ctl.fresh_atom()),
        }
    }

    /// `head :- body.`: a disjunction (an integrity constraint when `head` is empty) or,
    /// with `choice`, a choice `{head} :- body.`
    pub fn add_rule(&mut self, head: &[Atom], body: &[AtomLit], choice: bool) {
        let body = body.to_vec();
        if choice {
            self.program.add_choice(head.to_vec(), body);
        } else {
            self.program
                .add_rule(aspire_program::Rule::disjunctive(head.to_vec(), body));
        }
    }

    /// `head :- lower ≤ Σ wᵢ·lᵢ.` (a choice head with `choice`); weights may be negative.
    pub fn add_weight_rule(
        &mut self,
        head: &[Atom],
        lower: i64,
        body: &[WeightedLit],
        choice: bool,
    ) {
        let (bound, lits) = positive_weights(lower, body);
        let kind = if choice {
            aspire_program::HeadKind::Choice
        } else {
            aspire_program::HeadKind::Disjunctive
        };
        self.program.add_rule(aspire_program::Rule {
            kind,
            head: head.to_vec(),
            body: aspire_program::Body::Weight { bound, lits },
        });
    }

    /// Minimise `Σ wᵢ·lᵢ` at `priority`.
    pub fn add_minimize(&mut self, priority: i32, lits: &[WeightedLit]) {
        self.program.add_minimize(priority, lits.to_vec());
    }

    /// Makes `atom` external with `value` (or releases it).
    pub fn add_external(&mut self, atom: Atom, value: ExternalValue) {
        self.program.add_external(atom, value);
    }

    /// Assumes `lits` in every later solve call.
    pub fn add_assume(&mut self, lits: &[AtomLit]) {
        self.program.assumptions.extend_from_slice(lits);
    }

    /// Adds projection atoms.
    pub fn add_project(&mut self, atoms: &[Atom]) {
        self.program.add_projection(atoms.iter().copied());
    }

    /// Hands the statements to the control; an atom out of range is an error (and
    /// nothing is taken in).
    pub fn close(mut self) -> Result<(), Error> {
        self.flush()
    }

    fn flush(&mut self) -> Result<(), Error> {
        let mut program = std::mem::take(&mut self.program);
        if program.is_empty() {
            return Ok(());
        }
        program.atom_count = program.atom_count.max(self.ctl.atoms_in_use());
        program.validate().map_err(Error::Solve)?;
        self.ctl.add_ground(program);
        Ok(())
    }
}

impl Drop for Backend<'_> {
    fn drop(&mut self) {
        // A backend closed by `close` is empty here; one dropped without it hands over
        // what it has (an invalid program is refused then, as `close` would).
        let _ = self.flush();
    }
}
