//! The grounder: state kept across ground calls, and one ground call.
//!
//! A [`Grounder`] collects parsed statements by `#program` part ([`Grounder::add`]) and
//! grounds the parts it is asked for ([`Grounder::ground`]). One call:
//!
//! 1. rewrites and lowers the parts' statements ([`crate::rewrite`]) and checks safety
//!    ([`crate::analyze::safety`]); errors stop the call;
//! 2. orders the rules by gringo's dependency analysis ([`crate::analyze::order`]) and
//!    instantiates its units one after the other ([`crate::instantiate::fixpoint`]), so that what a
//!    unit depends on is complete — a stratified program becomes facts;
//! 3. instantiates the statements without heads (integrity constraints, `#minimize`,
//!    `#show t`, `#project`, `#heuristic`, `#edge`) over the complete domains;
//! 4. adds the implicit constraints of classical negation and the output table, and
//!    returns the ground program of this call.
//!
//! Multi-shot: domains, atom numbers and the symbol table persist between calls, so a
//! later call (another part, e.g. `step(3)`) sees the atoms of earlier calls and emits
//! only its new rules, as a delta over the same atom numbering (clingo's semantics:
//! rules of earlier calls are not instantiated again).
//!
//! Determinism: everything that reaches the output is produced in input order,
//! component order or domain order; hash maps are only looked up.

pub(crate) mod facts;
mod infos;
pub(crate) mod instances;
mod lowering;
pub(crate) mod part;

pub use part::Part;

use crate::emit::Emitter;
use crate::instantiate::domain::Domain;
use crate::instantiate::exec::Cache;
use crate::instantiate::fixpoint::{self, Component};
use crate::ir::preds::Preds;
use crate::ir::{self, Head, OriginId, PredId, Sig};
use crate::rewrite::lower::Directives;
use crate::stats::{GroundStats, RuleStat};
use crate::stop::{Stop, Stopped, Watch};
use aspire_base::{Diagnostics, HashSet, IndexVec, Span, StrId};
use aspire_program::{GroundProgram, Symbol, SymbolTable};
use aspire_syntax::ast;
use std::time::Instant;

/// Options of the grounder.
#[derive(Clone, Debug)]
pub struct Config {
    /// Report `info: atom does not occur in any rule head` (clingo's
    /// `-W no-atom-undefined` turns it off). [default: true]
    pub warn_atom_undefined: bool,
    /// Report `info: operation undefined`. [default: true]
    pub warn_operation_undefined: bool,
    /// Emit every fact as a rule `a.`, as gringo does. When false, only facts that some
    /// statement refers to get an atom; shown facts are output without one.
    /// [default: false]
    pub emit_all_facts: bool,
    /// Fill [`GroundProgram::atom_names`] with the symbols of numbered atoms (needed by
    /// `--text`). [default: true]
    pub atom_names: bool,
    /// Semi-naive evaluation (each rule joins only new combinations). When false, every
    /// round re-joins everything (naive evaluation: slower, emits repeated rules; kept
    /// as a test oracle for the semi-naive machinery). [default: true]
    pub semi_naive: bool,
    /// Do not ground rules whose head atoms nothing observes (no body, no `#show`, no
    /// other statement reads them; see [`crate::analyze::unused`]). Sound for one-shot grounding
    /// only; gringo keeps such rules. [default: false]
    pub drop_unused: bool,
}

impl Default for Config {
    fn default() -> Config {
        Config {
            warn_atom_undefined: true,
            warn_operation_undefined: true,
            emit_all_facts: false,
            atom_names: true,
            semi_naive: true,
            drop_unused: false,
        }
    }
}

/// Why a ground call returned no program.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum GroundError {
    /// Errors were reported (they are in the diagnostics): how many.
    Errors(usize),
    /// The call stopped early, at the caller's deadline or interrupt flag (see
    /// [`Grounder::set_stop`]); the grounder's state is part-way.
    Stopped(Stopped),
}

impl std::fmt::Display for GroundError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            GroundError::Errors(_) => write!(f, "grounding stopped because of errors"),
            GroundError::Stopped(Stopped::TimeLimit) => {
                write!(f, "grounding stopped at the time limit")
            }
            GroundError::Stopped(Stopped::Interrupted) => write!(f, "grounding interrupted"),
        }
    }
}

impl std::error::Error for GroundError {}

/// A stored statement with the part it belongs to.
struct Stored {
    stmt: ast::Statement,
    part: StrId,
    params: Vec<ast::Ident>,
    origin: OriginId,
}

/// The grounder (see the module doc).
pub struct Grounder {
    pub(crate) config: Config,
    pub(crate) overrides: Vec<(StrId, ast::Term)>,
    stored: Vec<Stored>,
    pub(crate) origins: IndexVec<OriginId, Span>,
    pub(crate) preds: Preds,
    pub(crate) domains: IndexVec<PredId, Domain>,
    pub(crate) emitter: Emitter,
    pub(crate) cache: Cache,
    pub(crate) next_id: u32,
    pub(crate) cr_index: u32,
    pub(crate) show_nothing: bool,
    pub(crate) show_sigs: Vec<Sig>,
    pub(crate) project_sigs: Vec<Sig>,
    pub(crate) defined: HashSet<Sig>,
    pub(crate) heads: HashSet<PredId>,
    pub(crate) stats: GroundStats,
    pub(crate) facts: crate::grounder::facts::FactStore,
    /// Whether `#external query(t).` of part `check(t)` was added for `#include <incmode>.`
    incmode: bool,
    /// The calls that grounded several instances of a part as one (each has its own
    /// part predicate, see [`crate::grounder::instances`]).
    part_calls: u32,
    /// When ground calls stop early.
    stop: Stop,
}

impl std::fmt::Debug for Grounder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Grounder")
            .field("statements", &self.stored.len())
            .field("predicates", &self.preds.len())
            .field("atoms", &self.emitter.atom_count())
            .finish()
    }
}

impl Grounder {
    /// A grounder with no statements.
    pub fn new(config: Config) -> Grounder {
        Grounder {
            config,
            overrides: Vec::new(),
            stored: Vec::new(),
            origins: IndexVec::new(),
            preds: Preds::default(),
            domains: IndexVec::new(),
            emitter: Emitter::new(),
            cache: Cache::default(),
            next_id: 0,
            cr_index: 0,
            show_nothing: false,
            show_sigs: Vec::new(),
            project_sigs: Vec::new(),
            defined: HashSet::default(),
            heads: HashSet::default(),
            stats: GroundStats::default(),
            facts: crate::grounder::facts::FactStore::default(),
            incmode: false,
            part_calls: 0,
            stop: Stop::default(),
        }
    }

    /// The options.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// Changes the options (e.g. the warning switches) for the next calls.
    pub fn config_mut(&mut self) -> &mut Config {
        &mut self.config
    }

    /// Makes later ground calls stop early when `stop`'s deadline passes or its flag is
    /// set: [`Grounder::ground`] then returns [`GroundError::Stopped`] (checked every
    /// [`crate::stop::CHECK_EVERY`] candidate atoms of the joins, and between rules).
    pub fn set_stop(&mut self, stop: Stop) {
        self.stop = stop;
    }

    /// Defines a constant from the command line (`-c name=value`); it overrides a
    /// `#const name = … . [default]` of the program.
    pub fn define_const(&mut self, name: StrId, value: ast::Term) {
        self.overrides.retain(|(n, _)| *n != name);
        self.overrides.push((name, value));
    }

    /// Adds the statements of a parsed program. Statements before the first `#program`
    /// belong to `base` (parts continue across programs, as across files in clingo).
    pub fn add(&mut self, program: &ast::Program, symbols: &mut SymbolTable) {
        let base = symbols.strings_mut().intern("base");
        let mut part = base;
        let mut params = Vec::new();
        for s in &program.statements {
            if let ast::StatementKind::Program(p) = &s.kind {
                part = p.name.name;
                params = p.params.clone();
                continue;
            }
            if let ast::StatementKind::Include(ast::IncludeTarget::Library(l)) = &s.kind
                && symbols.strings().resolve(*l) == "incmode"
            {
                self.add_incmode(s.span, symbols);
                continue;
            }
            // `#show.` and `#show p/n.` hold for the whole program, whichever part they
            // are in (as in clingo): they take effect before their part is grounded.
            match &s.kind {
                ast::StatementKind::Show(ast::Show::Nothing) => self.show_nothing = true,
                ast::StatementKind::Show(ast::Show::Signature(sg)) => {
                    let sig = Sig {
                        name: sg.name,
                        arity: sg.arity,
                        negated: sg.negated,
                    };
                    if !self.show_sigs.contains(&sig) {
                        self.show_sigs.push(sig);
                    }
                }
                _ => {}
            }
            // Plain facts of parts without parameters are stored compactly.
            if params.is_empty() && self.facts.try_add(s, part, &mut self.preds, symbols) {
                continue;
            }
            let origin = self.origins.push(s.span);
            self.stats.per_rule.push(RuleStat {
                span: s.span,
                instances: 0,
            });
            self.stored.push(Stored {
                stmt: s.clone(),
                part,
                params: params.clone(),
                origin,
            });
        }
    }

    /// clingo's `<incmode>` library program, once: `#program check(t). #external query(t).`
    /// (the loop that grounds `check(t)` and sets `query(t)` is the caller's; the
    /// statement gets the span of the `#include`).
    fn add_incmode(&mut self, span: Span, symbols: &mut SymbolTable) {
        if std::mem::replace(&mut self.incmode, true) {
            return;
        }
        let t = symbols.strings_mut().intern("t");
        let check = symbols.strings_mut().intern("check");
        let query = symbols.strings_mut().intern("query");
        let param = ast::Term {
            span,
            kind: ast::TermKind::Function {
                name: t,
                args: Vec::new(),
            },
        };
        let external = ast::External {
            span,
            atom: ast::Atom {
                span,
                negated: false,
                name: query,
                args: vec![param],
                pool: Vec::new(),
            },
            body: Vec::new(),
            value: None,
        };
        let origin = self.origins.push(span);
        self.stored.push(Stored {
            stmt: ast::Statement {
                span,
                kind: ast::StatementKind::External(Box::new(external)),
            },
            part: check,
            params: vec![ast::Ident { span, name: t }],
            origin,
        });
        self.stats.per_rule.push(RuleStat { span, instances: 0 });
    }

    /// The number of atoms numbered so far (atoms are `1..=atom_count`).
    pub fn atom_count(&self) -> u32 {
        self.emitter.atom_count()
    }

    /// Marks the atoms `1..=count` as in use outside the grounder (a caller's auxiliary
    /// atoms): later calls number their atoms above them.
    pub fn reserve_atoms(&mut self, count: u32) {
        self.emitter.reserve(count);
    }

    /// The statistics of all calls so far (instances accumulate; the rest describes the
    /// last call).
    pub fn stats(&self) -> &GroundStats {
        &self.stats
    }

    /// The symbol of atom `pos` of predicate `pred` (for tests and tools).
    pub(crate) fn atom_symbol(&self, pred: PredId, pos: u32, symbols: &mut SymbolTable) -> Symbol {
        let d = &self.domains[pred];
        let sig = d.sig;
        let args: smallvec::SmallVec<[Symbol; 8]> = smallvec::SmallVec::from_slice(d.args(pos));
        symbols.function(sig.name, &args, sig.negated)
    }

    /// Grounds `parts` and returns the ground program of this call (a delta over the
    /// atoms of earlier calls). Diagnostics go to `diags`.
    ///
    /// # Errors
    /// When an error was reported (unsafe variables, a constant defined twice, an
    /// unsupported construct); nothing was grounded then.
    pub fn ground(
        &mut self,
        parts: &[Part],
        symbols: &mut SymbolTable,
        diags: &mut Diagnostics,
    ) -> Result<GroundProgram, GroundError> {
        let start = Instant::now();
        let errors_before = diags.error_count();
        self.emitter.start_call();
        let atoms_before = self.emitter.atom_count();

        // 1. Rewrite and lower; safety.
        let lowered = self.lower(parts, symbols, diags);
        let (mut rules, directives, instances) =
            (lowered.rules, lowered.directives, lowered.instances);
        self.report_unsafe(&rules, symbols, diags);
        if diags.error_count() > errors_before {
            return Err(GroundError::Errors(diags.error_count() - errors_before));
        }
        self.apply_directives(&directives);
        let starts = self.seed_domains(parts, &instances);
        // The predicates defined by some head (of this or an earlier call).
        for r in &rules {
            r.head.for_each_defined(&mut |a| {
                self.heads.insert(a.pred);
            });
        }
        if self.config.warn_atom_undefined {
            self.report_undefined_atoms(&rules, symbols, diags);
        }
        if self.config.drop_unused {
            let drop = crate::analyze::unused::droppable(
                &rules,
                &self.preds.sigs,
                &self.show_sigs,
                self.show_nothing,
            );
            let mut i = 0;
            rules.retain(|_| {
                i += 1;
                !drop[i - 1]
            });
        }

        // 2. and 3.
        let undefined = self.instantiate(&rules, symbols, diags)?;
        if self.config.warn_operation_undefined {
            self.report_undefined_operations(&rules, undefined, symbols, diags);
        }

        // 4. Classical negation, outputs, tables.
        self.finish(&starts, atoms_before, symbols);
        let program = self.emitter.take_program();
        self.stats.record(&program, start.elapsed());
        self.cache.clear();
        Ok(program)
    }

    /// Makes a domain for every new predicate and puts this call's facts in: the part
    /// predicates' argument tuples and the plain facts of the parts without parameters.
    /// Returns where each domain started (what is new in this call).
    fn seed_domains(
        &mut self,
        parts: &[Part],
        instances: &[(PredId, Vec<Vec<Symbol>>)],
    ) -> IndexVec<PredId, u32> {
        while self.domains.len() < self.preds.len() {
            let sig = self.preds.sigs[self.domains.next_index()];
            self.domains.push(Domain::new(sig));
        }
        let starts: IndexVec<PredId, u32> = self.domains.iter().map(Domain::len).collect();
        for (pred, tuples) in instances {
            for args in tuples {
                let d = &mut self.domains[*pred];
                let (pos, _) = d.insert(args);
                d.set_fact(pos);
            }
            self.heads.insert(*pred);
        }
        for part in parts {
            if !part.args.is_empty() {
                continue;
            }
            for (pred, args) in self.facts.of_part(part.name) {
                let d = &mut self.domains[pred];
                let (pos, _) = d.insert(args);
                if d.set_fact(pos)
                    && let Some(a) = d.number(pos)
                {
                    self.emitter.program.add_fact(a);
                }
                self.heads.insert(pred);
            }
        }
        starts
    }

    /// Steps 2 and 3: the components of `rules` in topological order, each to its
    /// fixpoint, then the statements without heads over the complete domains. Returns
    /// the spans of the undefined operations met, in the order met.
    ///
    /// # Errors
    /// When the call was stopped (the partial program is dropped) or an error was
    /// reported.
    fn instantiate(
        &mut self,
        rules: &[ir::Rule],
        symbols: &mut SymbolTable,
        diags: &mut Diagnostics,
    ) -> Result<Vec<Span>, GroundError> {
        let (components, mut headless) = crate::analyze::order::components(rules, symbols);
        // gringo emits the `#heuristic` statements in the reverse of their program order
        // (the instances of one statement in order), and clasp's domain heuristic breaks
        // a tie of equal priorities by that order: the same order gives the same ties.
        let slots: Vec<usize> = (0..headless.len())
            .filter(|&k| matches!(rules[headless[k]].head, Head::Heuristic { .. }))
            .collect();
        for k in 0..slots.len() / 2 {
            headless.swap(slots[k], slots[slots.len() - 1 - k]);
        }
        let watch = Watch::new(self.stop.clone());
        let mut ctx = fixpoint::Ctx {
            domains: &mut self.domains,
            emitter: &mut self.emitter,
            cache: &mut self.cache,
            symbols,
            undefined: HashSet::default(),
            undefined_order: Vec::new(),
            instances: vec![0; self.origins.len()],
            diags: Diagnostics::new(),
            preds: &mut self.preds,
            semi_naive: self.config.semi_naive,
            watch: &watch,
        };
        let mut open = vec![false; ctx.preds.len()];
        for comp in &components {
            for &p in &comp.preds {
                open[p.raw() as usize] = true;
            }
            let before = open.len();
            fixpoint::component(&mut ctx, comp, rules, &mut open);
            // Close the component's predicates and the pseudo-predicates it created.
            for &p in &comp.preds {
                open[p.raw() as usize] = false;
            }
            for o in &mut open[before..] {
                *o = false;
            }
            if watch.check() {
                break;
            }
        }
        let last = Component {
            preds: Vec::new(),
            later: Vec::new(),
            rules: headless,
            closed: Vec::new(),
        };
        if watch.stopped().is_none() {
            fixpoint::component(&mut ctx, &last, rules, &mut open);
        }
        let fixpoint::Ctx {
            undefined_order,
            instances,
            diags: mut inner,
            ..
        } = ctx;
        let errors = inner.error_count();
        diags.append(&mut inner);
        if let Some(why) = watch.stopped() {
            self.emitter.take_program();
            self.cache.clear();
            return Err(GroundError::Stopped(why));
        }
        if errors > 0 {
            return Err(GroundError::Errors(errors));
        }
        for (origin, n) in instances.into_iter().enumerate() {
            self.stats.per_rule[origin].instances += n;
        }
        Ok(undefined_order)
    }

    fn apply_directives(&mut self, d: &Directives) {
        self.show_nothing |= d.show_nothing;
        for (s, _) in &d.show {
            if !self.show_sigs.contains(s) {
                self.show_sigs.push(*s);
            }
        }
        for s in &d.project {
            if !self.project_sigs.contains(s) {
                self.project_sigs.push(*s);
            }
            self.preds.intern(*s);
        }
        for s in &d.defined {
            self.defined.insert(*s);
        }
    }
}
