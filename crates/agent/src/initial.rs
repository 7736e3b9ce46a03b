//! Checks of a scenario's step 0, before the loop starts: the world's initial state
//! against the domain's state constraints, and what the agent knows of it.
//!
//! - **A state that violates a state constraint** is an error at the constraint, with
//!   the instance that fails and the `[world] holds` entry it contradicts. The world's
//!   state is closed (a fluent not listed is false), so each state constraint `l if p`
//!   can be evaluated on it: the check program is the world's translation with every
//!   state constraint on an inertial fluent replaced by a rule that derives
//!   `violated(n, l)` when `p` holds and `l` does not (the complement of the
//!   translated head is in the state).
//! - **A functional fluent without a value**: a state constraint of the form
//!   `-f(X̄, Y2) if f(X̄, Y1), Y1 != Y2` says that `f(X̄, ·)` has at most one value;
//!   nothing in AL says it has at least one (a robot may hold nothing), so a state in
//!   which *no* key has a value is accepted. But a state in which some keys have a value
//!   and others none (a truck without a town while the parcels have one) is warned
//!   about: a law that needs the value, such as `impossible drive(T, Y) if at(T, X),
//!   -road(X, Y)`, never applies to those keys, and the truck drives anywhere.
//! - **A fluent the agent does not know at step 0** (it is not sensed, not told, and no
//!   default concludes it) is warned about, with the fluents named: in the AIA rules
//!   observations only set the fluents of step 0 (rule 31); later ones only check the
//!   agent's beliefs (rule 32), so an unknown fluent stays unknown until an action's
//!   effect sets it, and the agent plans as if it could be either.

use crate::domain::Knowledge;
use crate::error::{Error, WorldFailure};
use crate::scenario::Scenario;
use crate::terms::{fluent_literal, int};
use crate::world::{World, solve_world};
use aspire_base::{Diagnostic, Diagnostics, Span, StrId, Strings};
use aspire_program::{SymbolRef, SymbolTable};
use aspire_syntax::ast::{
    Atom, BodyLiteral, CmpOp, Head, Literal, LiteralKind, Program, Rule, Sign, Statement,
    StatementKind, Term, TermKind,
};
use aspire_syntax::spans::same_modulo_spans;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;

/// The name of the check rules' head.
const VIOLATED: &str = "aspire_violated";

/// At most this many violations are reported.
const MAX_VIOLATIONS: usize = 5;

/// At most this many fluents are named in a warning.
const MAX_NAMED: usize = 12;

/// Checks step 0 of `scenario`: errors and warnings go to `diags`; an engine failure
/// is an error of the run.
pub fn check(
    scenario: &Scenario,
    knowledge: &Knowledge,
    diags: &mut Diagnostics,
) -> Result<(), Error> {
    let mut table = SymbolTable::new();
    let mut holds = BTreeSet::new();
    for i in &scenario.holds {
        let (f, _) = fluent_literal(i, &mut table)?;
        holds.insert(table.to_string(f));
    }
    let world = match World::new(knowledge, holds.iter().cloned()) {
        Ok(w) => w,
        Err(Error::World(WorldFailure::InitialState)) => {
            return violations(scenario, knowledge, &holds, diags);
        }
        Err(e) => return Err(e),
    };
    functional(scenario, knowledge, &holds, diags);
    unknown(scenario, knowledge, &world, diags)
}

/// The facts of a closed state at step 0.
fn state_facts(holds: &BTreeSet<String>) -> String {
    let mut t = String::new();
    for f in holds {
        let _ = writeln!(t, "holds({f},0).");
    }
    t.push_str("-holds(F,0) :- physical_inertial_fluent(F), not holds(F,0).\nstep(0).\n");
    t
}

/// The head of a translated rule, if it is a plain atom `holds(f(…), I)` or
/// `-holds(f(…), I)` at a variable step with a function term of the given names.
fn holds_head<'a>(st: &'a Statement, strings: &Strings) -> Option<(&'a Rule, &'a Atom)> {
    let StatementKind::Rule(rule) = &st.kind else {
        return None;
    };
    let Head::Literal(Literal {
        sign: Sign::Pos,
        kind: LiteralKind::Atom(atom),
        ..
    }) = &rule.head
    else {
        return None;
    };
    let is_holds = strings.resolve(atom.name) == "holds" && atom.args.len() == 2;
    let at_var = matches!(atom.args.get(1).map(|t| &t.kind), Some(TermKind::Var(_)));
    let fluent = matches!(
        atom.args.first().map(|t| &t.kind),
        Some(TermKind::Function { .. })
    );
    (is_holds && at_var && fluent).then_some((rule, atom))
}

/// The name and arity of a function term.
fn name_arity(t: &Term) -> Option<(StrId, usize)> {
    match &t.kind {
        TermKind::Function { name, args } => Some((*name, args.len())),
        _ => None,
    }
}

/// The names and arities of the physical inertial fluents.
fn inertial_names(knowledge: &Knowledge) -> BTreeSet<(String, usize)> {
    let mut table = SymbolTable::new();
    let mut out = BTreeSet::new();
    for f in &knowledge.fluents {
        if let Ok(s) = table.parse(f)
            && let SymbolRef::Fun { name, args, .. } = table.get(s)
        {
            out.insert((table.str(name).to_string(), args.len()));
        }
    }
    out
}

/// Whether a rule's body reads an action (`occurs/2`): a causal law's rule.
fn reads_occurs(rule: &Rule, strings: &Strings) -> bool {
    rule.body.iter().any(|b| match b {
        BodyLiteral::Literal(Literal {
            kind: LiteralKind::Atom(a),
            ..
        }) => strings.resolve(a.name) == "occurs",
        _ => false,
    })
}

/// Reports the state constraints the initial state violates (the world has no model
/// for it).
fn violations(
    scenario: &Scenario,
    knowledge: &Knowledge,
    holds: &BTreeSet<String>,
    diags: &mut Diagnostics,
) -> Result<(), Error> {
    let facts = state_facts(holds);
    // The check program: each state constraint on an inertial fluent becomes
    // `violated(n, F) :- body, complement of the head`.
    let mut symbols = knowledge.world_symbols.clone();
    let strings = symbols.strings_mut();
    let violated = strings.intern(VIOLATED);
    let inertial = inertial_names(knowledge);
    let mut laws: Vec<(Span, bool)> = Vec::new();
    let mut program = Program {
        statements: Vec::new(),
    };
    for st in &knowledge.world.statements {
        let constraint = holds_head(st, strings).filter(|(rule, atom)| {
            let (name, arity) = name_arity(&atom.args[0]).expect("a function term");
            inertial.contains(&(strings.resolve(name).to_string(), arity))
                && !reads_occurs(rule, strings)
        });
        let Some((rule, atom)) = constraint else {
            program.statements.push(st.clone());
            continue;
        };
        let mut complement = atom.clone();
        complement.negated = !atom.negated;
        let mut body = rule.body.clone();
        body.push(BodyLiteral::Literal(Literal {
            span: atom.span,
            sign: Sign::Pos,
            kind: LiteralKind::Atom(complement),
        }));
        let head = Atom {
            span: atom.span,
            negated: false,
            name: violated,
            args: vec![int(laws.len() as i32), atom.args[0].clone()],
            pool: Vec::new(),
        };
        laws.push((st.span, atom.negated));
        program.statements.push(Statement {
            span: st.span,
            kind: StatementKind::Rule(Rule {
                span: rule.span,
                head: Head::Literal(Literal {
                    span: atom.span,
                    sign: Sign::Pos,
                    kind: LiteralKind::Atom(head),
                }),
                body,
            }),
        });
    }
    let mut check = knowledge.clone();
    check.world_symbols = symbols;
    let (ctl, model) = solve_world(&check, &program, &facts)?;
    let mut found: Vec<(usize, String)> = Vec::new();
    let t = ctl.symbols();
    for s in model.unwrap_or_default() {
        if let SymbolRef::Fun {
            name,
            args: &[n, f],
            negative: false,
        } = t.get(s)
            && t.str(name) == VIOLATED
            && let Some(n) = n.as_int()
        {
            found.push((n as usize, t.to_string(f)));
        }
    }
    found.sort();
    found.dedup();
    if found.is_empty() {
        diags.error(
            scenario.world_span,
            "the world's initial state violates the domain's state constraints",
        );
    }
    for (n, f) in found.into_iter().take(MAX_VIOLATIONS) {
        let (span, negated) = laws[n];
        let listed = scenario.holds.iter().find(|i| i.text.replace(' ', "") == f);
        let (made, but) = if negated {
            (format!("-{f}"), format!("[world] holds lists `{f}`"))
        } else {
            (
                f.clone(),
                format!("[world] holds does not list `{f}` (a fluent not listed is false)"),
            )
        };
        let mut d = Diagnostic::error(
            span,
            format!(
                "the world's initial state violates this state constraint: it makes `{made}` hold, but {but}"
            ),
        );
        if let Some(item) = listed {
            d = d.with_note(Some(item.span), format!("`{f}` is listed here"));
        }
        diags.push(d);
    }
    Ok(())
}

/// A functional fluent: name, arity, the position of its value, and the law that says
/// it has at most one.
struct Functional {
    name: String,
    arity: usize,
    value: usize,
    law: Span,
}

/// The functional fluents of the world's translation: the rules
/// `-holds(f(X̄, Y2), I) :- holds(f(X̄, Y1), I), …, Y1 != Y2` (either order).
fn functional_fluents(knowledge: &Knowledge) -> Vec<Functional> {
    let strings = knowledge.world_symbols.strings();
    let mut out: Vec<Functional> = Vec::new();
    for st in &knowledge.world.statements {
        let Some((rule, head)) = holds_head(st, strings) else {
            continue;
        };
        let TermKind::Function { name, args: h } = &head.args[0].kind else {
            continue;
        };
        if !head.negated {
            continue;
        }
        for b in &rule.body {
            let BodyLiteral::Literal(Literal {
                sign: Sign::Pos,
                kind: LiteralKind::Atom(a),
                ..
            }) = b
            else {
                continue;
            };
            let Some(TermKind::Function { name: n2, args: g }) = a.args.first().map(|t| &t.kind)
            else {
                continue;
            };
            if a.negated || strings.resolve(a.name) != "holds" || n2 != name || g.len() != h.len() {
                continue;
            }
            let differ: Vec<usize> = (0..h.len())
                .filter(|&i| !same_modulo_spans(&h[i], &g[i]))
                .collect();
            let [p] = differ[..] else { continue };
            let (TermKind::Var(x), TermKind::Var(y)) = (&h[p].kind, &g[p].kind) else {
                continue;
            };
            if compared(rule, *x, *y) {
                out.push(Functional {
                    name: strings.resolve(*name).to_string(),
                    arity: h.len(),
                    value: p,
                    law: st.span,
                });
            }
        }
    }
    out
}

/// Whether the rule's body has the comparison `x != y` or `y != x`.
fn compared(rule: &Rule, x: StrId, y: StrId) -> bool {
    let var = |t: &Term, v: StrId| matches!(t.kind, TermKind::Var(w) if w == v);
    rule.body.iter().any(|b| match b {
        BodyLiteral::Literal(Literal {
            sign: Sign::Pos,
            kind: LiteralKind::Comparison(c),
            ..
        }) => {
            c.guards.len() == 1 && c.guards[0].op == CmpOp::Ne && {
                let (l, r) = (&c.left, &c.guards[0].term);
                (var(l, x) && var(r, y)) || (var(l, y) && var(r, x))
            }
        }
        _ => false,
    })
}

/// Warns about the functional fluents that have a value for some keys in the state
/// and none for others.
fn functional(
    scenario: &Scenario,
    knowledge: &Knowledge,
    holds: &BTreeSet<String>,
    diags: &mut Diagnostics,
) {
    let mut table = SymbolTable::new();
    for f in functional_fluents(knowledge) {
        // Key (the other arguments, printed) → whether some value holds.
        let mut keys: BTreeMap<String, bool> = BTreeMap::new();
        for text in &knowledge.fluents {
            let Ok(s) = table.parse(text) else { continue };
            let SymbolRef::Fun { name, args, .. } = table.get(s) else {
                continue;
            };
            if table.str(name) != f.name || args.len() != f.arity {
                continue;
            }
            let key: Vec<String> = args
                .iter()
                .enumerate()
                .filter(|(i, _)| *i != f.value)
                .map(|(_, &a)| table.to_string(a))
                .collect();
            let has = keys.entry(key.join(",")).or_default();
            *has |= holds.contains(text);
        }
        let with: Vec<&String> = keys.iter().filter(|(_, v)| **v).map(|(k, _)| k).collect();
        let without: Vec<&String> = keys.iter().filter(|(_, v)| !**v).map(|(k, _)| k).collect();
        if with.is_empty() || without.is_empty() {
            continue;
        }
        let message = format!(
            "in the world's initial state `{}` has no value for {} (it has one for {}): a law whose condition needs the value never applies to {}; give it one in [world] holds",
            f.name,
            named(&without),
            named(&with),
            if without.len() == 1 { "it" } else { "them" }
        );
        diags.push(Diagnostic::warning(scenario.world_span, message).with_note(
            Some(f.law),
            format!(
                "`{}` has at most one value, by this state constraint",
                f.name
            ),
        ));
    }
}

/// Up to [`MAX_NAMED`] names, quoted, then how many more.
fn named(names: &[&String]) -> String {
    let mut out: Vec<String> = names
        .iter()
        .take(MAX_NAMED)
        .map(|n| format!("`{n}`"))
        .collect();
    if names.len() > MAX_NAMED {
        out.push(format!("and {} more", names.len() - MAX_NAMED));
    }
    out.join(", ")
}

/// Warns about the physical inertial fluents the agent does not know at step 0.
fn unknown(
    scenario: &Scenario,
    knowledge: &Knowledge,
    world: &World<'_>,
    diags: &mut Diagnostics,
) -> Result<(), Error> {
    let mut table = SymbolTable::new();
    let mut facts = String::from("step(0).\n");
    let add = |f: String, v: bool, facts: &mut String| {
        let _ = writeln!(facts, "{}holds({f},0).", if v { "" } else { "-" });
    };
    for (f, v) in world.sense(&mut table)? {
        add(table.to_string(f), v, &mut facts);
    }
    for i in &scenario.told {
        let (f, v) = fluent_literal(i, &mut table)?;
        add(table.to_string(f), v, &mut facts);
    }
    for r in scenario.reports.iter().filter(|r| r.step == 0) {
        let (f, _) = fluent_literal(&r.fluent, &mut table)?;
        add(table.to_string(f), r.value, &mut facts);
    }
    let (ctl, model) = solve_world(knowledge, &knowledge.world, &facts)?;
    // Observations that contradict each other or the domain are the agent's to find.
    let Some(model) = model else { return Ok(()) };
    let t = ctl.symbols();
    let mut known = BTreeSet::new();
    for s in model {
        if let SymbolRef::Fun {
            name,
            args: &[f, i],
            ..
        } = t.get(s)
            && t.str(name) == "holds"
            && i.as_int() == Some(0)
        {
            known.insert(t.to_string(f));
        }
    }
    let unknown: Vec<&String> = knowledge
        .fluents
        .iter()
        .filter(|f| !known.contains(*f))
        .collect();
    if let Some(first) = unknown.first() {
        let message = format!(
            "at step 0 the agent knows nothing of {}: the sensor model does not sense {it}, [agent] told does not give {it}, and no default of the domain concludes {it}; a fluent unknown at step 0 stays unknown (later observations only check what the agent believes; only an action's effect sets it), so the agent plans as if it could be either: tell the agent (`told = [\"-{first}\"]`), sense it, or write a default",
            named(&unknown),
            it = if unknown.len() == 1 { "it" } else { "them" },
        );
        diags.warning(scenario.agent_span, message);
    }
    Ok(())
}
