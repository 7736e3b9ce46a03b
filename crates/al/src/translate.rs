//! The translation of AL laws to ASP rules (seed §2.2, with the corrections of NOTES.md).
//!
//! Each law becomes rules over `holds(F, I)`, `occurs(A, I)` and `impossible(A, I)`,
//! with `I` ranging over `step/1` (`h(l, I)` below is `holds(l, I)` for a fluent `l`,
//! `-holds(f, I)` for `l = -f`, and the atom itself for a static):
//!
//! ```text
//! a causes l if p.            ⇒  h(l, I+1) :- occurs(a, I), h(p, I), step(I+1).
//! l if p.                     ⇒  h(l, I) :- h(p, I) [, step(I)].             (l a fluent)
//! s if p.                     ⇒  s :- h(p, I).            (s a static; I: "at some step")
//! l if p, not -l.             ⇒  h(l, 0) :- h(p, 0), not h(-l, 0).   (a default: step 0)
//!                                defeated_default(default(k, X̄), I) :- h(p, I), h(-l, I).
//! impossible a if p.          ⇒  impossible(a, I) :- h(p, I) [, step(I)].
//! impossible a1, …, an if p.  ⇒  for each i: impossible(ai, I) :- occurs(aj, I) (j ≠ i), h(p, I).
//! ```
//!
//! plus the sort atoms that [`crate::check`] asks for. Then come the general axioms:
//!
//! ```text
//! -holds(F,I) :- defined_fluent(F), step(I), not holds(F,I).                  (CWA, defined)
//! holds(F,I+1) :- inertial_fluent(F), holds(F,I), not -holds(F,I+1), step(I+1).
//! -holds(F,I+1) :- inertial_fluent(F), -holds(F,I), not holds(F,I+1), step(I+1).
//! -occurs(A,I) :- impossible(A,I).
//! -occurs(A,I) :- action(A), step(I), not occurs(A,I).                        (CWA, actions)
//! -s(X̄) :- sorts(X̄), not s(X̄).          (CWA, for a static whose negation a body uses)
//! ```
//!
//! NOTES.md's corrections are built in: inertia is for inertial fluents only (the second
//! axiom blocks on `holds`, not on its own head), defaults apply at step 0 only (applied
//! at every step they would beat inertia), statics have no step, and an executability
//! condition on several actions is translated in every direction. Each default also
//! yields `defeated_default(default(k, X̄), I)`: the default's condition holds at `I`
//! but its conclusion is false. The AIA rules weigh these at the current step, which
//! gives the seed's scenario 6 its "office is the next default location" (library
//! first, then office) without naming any fluent of the robot.
//!
//! Sorts become facts and rules: `room(X) :- secure_room(X).`, `room(kitchen).`,
//! `index(-1..max_len).`, `physical_agent_action(move(X1,X2)) :- robot(X1), room(X2).`

use crate::asp::{Asp, term_to_atom};
use crate::ast::{AlFile, Condition, Law, LawKind, StatementKind};
use crate::check::{Analyser, Atomic, Elem, Failed, VarSorts};
use crate::domain::{Domain, PredId, PredKind};
use crate::sorts::SortId;
use aspire_base::{Diagnostics, FileId, Span, StrId, Strings};
use aspire_syntax::ast::{BodyLiteral, Program, Statement, Term};
use aspire_syntax::spans::same_modulo_spans;

mod axioms;

/// The step horizon the translation declares.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Horizon {
    /// The name of the `#const` (`horizon`).
    pub name: String,
    /// Its default value.
    pub default: u32,
}

/// Options of the translation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Options {
    /// When set, the program declares `#const name = default.` and `step(0..name).`;
    /// when `None`, the caller provides `step/1` (the agent does, step by step).
    /// `[default: Some(horizon = 10)]`
    pub horizon: Option<Horizon>,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            horizon: Some(Horizon {
                name: "horizon".to_string(),
                default: 10,
            }),
        }
    }
}

/// Translates checked files. Errors and warnings go to `diags`.
pub fn translate(
    files: &[AlFile],
    domain: &Domain,
    strings: &mut Strings,
    diags: &mut Diagnostics,
    options: &Options,
) -> Program {
    let span = files
        .first()
        .map_or_else(Span::default, |f| Span::new(f.file, 0, 0));
    let asp = Asp::new(strings, span);
    let mut t = Translator {
        generated: span,
        domain,
        strings,
        diags,
        asp,
        out: Vec::new(),
        negated_statics: Vec::new(),
        negated_static_heads: Vec::new(),
        defaults: 0,
    };
    t.header(options);
    t.sorts();
    for f in files {
        for st in &f.statements {
            if let StatementKind::Law(law) = &st.kind {
                // A law with an error is reported and left out; the others go on.
                let _ = t.law(f.file, law);
            }
        }
    }
    t.static_cwa();
    t.axioms();
    Program { statements: t.out }
}

struct Translator<'a> {
    /// The span of generated rules (the empty span at the start of the first file).
    generated: Span,
    domain: &'a Domain,
    strings: &'a mut Strings,
    diags: &'a mut Diagnostics,
    asp: Asp,
    out: Vec<Statement>,
    /// Statics whose negation a body uses.
    negated_statics: Vec<PredId>,
    /// Statics whose negation a head derives (they get no closed world).
    negated_static_heads: Vec<PredId>,
    /// Defaults translated so far (their number names them in `defeated_default`).
    defaults: i32,
}

/// The step term of an element: `I`, `I+1` or `0`.
type Step = Term;

impl Translator<'_> {
    fn id(&mut self, s: &str) -> StrId {
        self.strings.intern(s)
    }

    fn law(&mut self, file: FileId, law: &Law) -> Result<(), Failed> {
        self.asp.span = law.span;
        let domain = self.domain;
        let strings: &Strings = self.strings;
        let mut an = Analyser {
            domain,
            strings,
            file,
            diags: self.diags,
            negated_statics: &mut self.negated_statics,
        };
        let plan = match &law.kind {
            LawKind::Causal { action, head, body } => {
                let a = an.action(action, false);
                let h = an.literal(head, false, true);
                let conds = conditions(&mut an, body, None);
                let (a, mut h, conds) = (a?, h?, conds?);
                // A variable head `a causes F` ranges over the inertial fluents only.
                if h.pred.is_none() {
                    for o in &mut h.occs {
                        o.sort = Some(domain.builtins.inertial_fluent);
                    }
                }
                if let Some(id) = h.pred {
                    let p = &domain.preds[id];
                    if p.kind != PredKind::InertialFluent {
                        let message = format!(
                            "a causal law causes an inertial fluent, but `{}` is {}",
                            strings.resolve(p.name),
                            p.kind.describe()
                        );
                        an.diags.error(h.span, message);
                        return Err(Failed);
                    }
                }
                let mut all: Vec<&Elem> = vec![&a, &h];
                all.extend(conds.iter());
                let vars = an.variables(&all, law.span)?;
                let mut binding: Vec<&Elem> = vec![&a];
                binding.extend(conds.iter());
                an.warn_head_only(&h, &binding, &vars);
                an.warn_bare_conditions(&conds, &vars);
                let atoms = an.sort_atoms(&vars, &binding);
                Plan::Causal {
                    a,
                    h,
                    conds,
                    vars,
                    atoms,
                }
            }
            LawKind::State { head, body } => {
                let h = an.literal(head, false, true);
                let h = h?;
                let conds = conditions(&mut an, body, Some(&h))?;
                let is_default = conds.iter().any(|c| c.naf);
                let mut all: Vec<&Elem> = vec![&h];
                all.extend(conds.iter());
                let vars = an.variables(&all, law.span)?;
                an.warn_head_only(&h, &conds.iter().collect::<Vec<_>>(), &vars);
                an.warn_bare_conditions(&conds, &vars);
                let binding: Vec<&Elem> = conds.iter().filter(|c| !c.naf).collect();
                let atoms = an.sort_atoms(&vars, &binding);
                // The defeated-default rule binds the head's variables through `h(-l, I)`.
                let defeated_atoms = if is_default {
                    let mut complement = h.clone();
                    complement.naf = false;
                    let mut b = binding.clone();
                    b.push(&complement);
                    Some(an.sort_atoms(&vars, &b))
                } else {
                    None
                };
                Plan::State {
                    h,
                    conds,
                    vars,
                    atoms,
                    defeated_atoms,
                }
            }
            LawKind::Impossible { actions, body } => {
                let acts: Vec<Result<Elem, Failed>> =
                    actions.iter().map(|a| an.action(a, true)).collect();
                let conds = conditions(&mut an, body, None);
                let acts: Vec<Elem> = acts.into_iter().collect::<Result<_, _>>()?;
                let conds = conds?;
                let mut all: Vec<&Elem> = acts.iter().collect();
                all.extend(conds.iter());
                let vars = an.variables(&all, law.span)?;
                an.warn_bare_conditions(&conds, &vars);
                let atoms = (0..acts.len())
                    .map(|i| {
                        let mut binding: Vec<&Elem> = acts
                            .iter()
                            .enumerate()
                            .filter(|(j, _)| *j != i)
                            .map(|(_, e)| e)
                            .collect();
                        binding.extend(conds.iter());
                        an.sort_atoms(&vars, &binding)
                    })
                    .collect();
                Plan::Impossible {
                    acts,
                    conds,
                    vars,
                    atoms,
                }
            }
        };
        self.emit(plan);
        Ok(())
    }

    /// A fresh name for the step variable: `I`, or `I0`, `I1`, … if the law uses `I`.
    fn step_var(&mut self, vars: &[VarSorts]) -> StrId {
        let used = |s: &str, strings: &Strings| {
            strings
                .get(s)
                .is_some_and(|id| vars.iter().any(|v| v.var == id))
        };
        if !used("I", self.strings) {
            return self.id("I");
        }
        (0..)
            .map(|n| format!("I{n}"))
            .find(|s| !used(s, self.strings))
            .map(|s| self.id(&s))
            .expect("some name I<n> is free")
    }

    /// The ASP literal of an element at step `step`.
    fn element(&self, e: &Elem, step: &Step) -> BodyLiteral {
        match &e.atomic {
            Atomic::Holds { negated, term } => self.asp.lit(
                self.asp
                    .atom(*negated, self.asp.holds, vec![term.clone(), step.clone()]),
                e.naf,
            ),
            Atomic::Static { negated, term } => {
                let atom =
                    term_to_atom(term, *negated).expect("a static literal is a function term");
                self.asp.lit(atom, e.naf)
            }
            Atomic::Occurs { term } => self.asp.lit(
                self.asp
                    .atom(false, self.asp.occurs, vec![term.clone(), step.clone()]),
                false,
            ),
            Atomic::SortAtom { sort, term } => {
                let name = self.domain.sorts.get(*sort).name;
                self.asp
                    .lit(self.asp.atom(false, name, vec![term.clone()]), false)
            }
            Atomic::Cmp(c) => self.asp.comparison(c.clone()),
        }
    }

    /// The head atom of an element at step `step`.
    fn head(&self, e: &Elem, step: &Step) -> aspire_syntax::ast::Atom {
        match &e.atomic {
            Atomic::Holds { negated, term } => {
                self.asp
                    .atom(*negated, self.asp.holds, vec![term.clone(), step.clone()])
            }
            Atomic::Static { negated, term } => {
                term_to_atom(term, *negated).expect("a static literal is a function term")
            }
            Atomic::Occurs { term } => {
                self.asp
                    .atom(false, self.asp.impossible, vec![term.clone(), step.clone()])
            }
            _ => unreachable!("heads are literals or actions"),
        }
    }

    /// Sort atoms `s(V)` for variables and `s(t)` for a head's arithmetic arguments.
    fn sort_literals(&self, atoms: &[(StrId, SortId)], head: Option<&Elem>) -> Vec<BodyLiteral> {
        let mut out: Vec<BodyLiteral> = Vec::new();
        for (term, s) in head.map(|h| h.arith.as_slice()).unwrap_or(&[]) {
            let name = self.domain.sorts.get(*s).name;
            out.push(
                self.asp
                    .lit(self.asp.atom(false, name, vec![term.clone()]), false),
            );
        }
        for &(v, s) in atoms {
            let name = self.domain.sorts.get(s).name;
            out.push(
                self.asp
                    .lit(self.asp.atom(false, name, vec![self.asp.var(v)]), false),
            );
        }
        out
    }

    fn step_atom(&self, step: Step) -> BodyLiteral {
        self.asp
            .lit(self.asp.atom(false, self.asp.step, vec![step]), false)
    }

    fn emit(&mut self, plan: Plan) {
        match plan {
            Plan::Causal {
                a,
                h,
                conds,
                vars,
                atoms,
            } => {
                // h(l, I+1) :- occurs(a, I), h(p, I), sorts, step(I+1).
                let i = self.step_var(&vars);
                let now = self.asp.var(i);
                let next = self.asp.plus_one(now.clone());
                let head = self.head(&h, &next);
                let mut body = vec![self.element(&a, &now)];
                body.extend(conds.iter().map(|c| self.element(c, &now)));
                body.extend(self.sort_literals(&atoms, Some(&h)));
                body.push(self.step_atom(next));
                self.out.push(self.asp.rule(head, body));
            }
            Plan::State {
                h,
                conds,
                vars,
                atoms,
                defeated_atoms,
            } => {
                let is_static = matches!(h.atomic, Atomic::Static { .. });
                if is_static
                    && h_negated(&h)
                    && let Some(id) = h.pred
                    && !self.negated_static_heads.contains(&id)
                {
                    self.negated_static_heads.push(id);
                }
                let default = defeated_atoms.is_some();
                let i = self.step_var(&vars);
                // A default speaks of step 0; other laws of any step I.
                let step = if default && !is_static {
                    self.asp.int(0)
                } else {
                    self.asp.var(i)
                };
                let head = self.head(&h, &step);
                let mut body: Vec<BodyLiteral> =
                    conds.iter().map(|c| self.element(c, &step)).collect();
                body.extend(self.sort_literals(&atoms, Some(&h)));
                let bound = conds.iter().any(|c| c.binds() && c.is_fluent());
                if !is_static && !default && !bound {
                    body.push(self.step_atom(step.clone()));
                }
                self.out.push(self.asp.rule(head, body));
                if let (Some(datoms), false) = (defeated_atoms, is_static) {
                    // defeated_default(default(k, X̄), I) :- h(p, I), h(-l, I), sorts.
                    self.defaults += 1;
                    let now = self.asp.var(i);
                    let mut args = vec![self.asp.int(self.defaults)];
                    args.extend(vars.iter().map(|v| self.asp.var(v.var)));
                    let id = self.asp.func(self.asp.default, args);
                    let dhead = self
                        .asp
                        .atom(false, self.asp.defeated, vec![id, now.clone()]);
                    let mut complement = h.clone();
                    if let Atomic::Holds { negated, .. } = &mut complement.atomic {
                        *negated = !*negated;
                    }
                    let mut dbody: Vec<BodyLiteral> = conds
                        .iter()
                        .filter(|c| !c.naf)
                        .map(|c| self.element(c, &now))
                        .collect();
                    dbody.push(self.element(&complement, &now));
                    dbody.extend(self.sort_literals(&datoms, None));
                    self.out.push(self.asp.rule(dhead, dbody));
                }
            }
            Plan::Impossible {
                acts,
                conds,
                vars,
                atoms,
            } => {
                let i = self.step_var(&vars);
                let now = self.asp.var(i);
                for (k, a) in acts.iter().enumerate() {
                    // impossible(ak, I) :- occurs(aj, I) (j ≠ k), h(p, I), sorts [, step(I)].
                    let head = self.head(a, &now);
                    let mut body: Vec<BodyLiteral> = acts
                        .iter()
                        .enumerate()
                        .filter(|(j, _)| *j != k)
                        .map(|(_, e)| self.element(e, &now))
                        .collect();
                    body.extend(conds.iter().map(|c| self.element(c, &now)));
                    body.extend(self.sort_literals(&atoms[k], None));
                    let bound = acts.len() > 1 || conds.iter().any(|c| c.binds() && c.is_fluent());
                    if !bound {
                        body.push(self.step_atom(now.clone()));
                    }
                    self.out.push(self.asp.rule(head, body));
                }
            }
        }
    }
}

fn h_negated(h: &Elem) -> bool {
    matches!(
        h.atomic,
        Atomic::Static { negated: true, .. } | Atomic::Holds { negated: true, .. }
    )
}

/// A checked law, ready to emit.
enum Plan {
    Causal {
        a: Elem,
        h: Elem,
        conds: Vec<Elem>,
        vars: Vec<VarSorts>,
        atoms: Vec<(StrId, SortId)>,
    },
    State {
        h: Elem,
        conds: Vec<Elem>,
        vars: Vec<VarSorts>,
        atoms: Vec<(StrId, SortId)>,
        /// For a default: the sort atoms of its `defeated_default` rule.
        defeated_atoms: Option<Vec<(StrId, SortId)>>,
    },
    Impossible {
        acts: Vec<Elem>,
        conds: Vec<Elem>,
        vars: Vec<VarSorts>,
        atoms: Vec<Vec<(StrId, SortId)>>,
    },
}

/// Checks the conditions of a law. Default negation is allowed only as the complement
/// of `default_head` (the head of a state constraint), once.
fn conditions(
    an: &mut Analyser<'_>,
    body: &[Condition],
    default_head: Option<&Elem>,
) -> Result<Vec<Elem>, Failed> {
    let mut out = Vec::new();
    let mut failed = false;
    let mut seen_default = false;
    for c in body {
        match an.condition(c) {
            Ok(e) => {
                if e.naf {
                    let complement = default_head.is_some_and(|h| is_complement(h, &e));
                    if !complement || seen_default {
                        an.diags.error(
                            e.span,
                            "default negation is allowed only in a default `l if p, not -l` (`-l` being the complement of the head `l`)",
                        );
                        failed = true;
                        continue;
                    }
                    seen_default = true;
                }
                out.push(e);
            }
            Err(Failed) => failed = true,
        }
    }
    if failed { Err(Failed) } else { Ok(out) }
}

/// Whether `e` is the complement of head `h`: the same fluent or static, the other sign.
fn is_complement(h: &Elem, e: &Elem) -> bool {
    match (&h.atomic, &e.atomic) {
        (
            Atomic::Holds {
                negated: a,
                term: t,
            },
            Atomic::Holds {
                negated: b,
                term: u,
            },
        )
        | (
            Atomic::Static {
                negated: a,
                term: t,
            },
            Atomic::Static {
                negated: b,
                term: u,
            },
        ) => a != b && same_modulo_spans(t, u),
        _ => false,
    }
}
