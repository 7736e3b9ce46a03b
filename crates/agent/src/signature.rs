//! Checks of a scenario and its domain against the signatures they meet: the physical
//! domain's (every fluent and action a scenario names), and the names the Theory of
//! Intentions and the AIA rules reserve (which the user's domain must leave alone).
//!
//! # The scenario against the domain
//! A world fact, an observation (`told`) and a report name a physical *inertial* fluent:
//! the world's state is the set of those that hold, and the agent observes inertial
//! fluents only. A goal may also name a physical *defined* fluent (`sandwich_ready`,
//! defined by the domain's state constraints): `my_goal if sandwich_ready.` is a law
//! like any other, and the world evaluates the definition on its state. Each message
//! says what the term is when it is not what the place asks for (a defined fluent in
//! `holds`, an action, an argument outside its sort).
//!
//! # Reserved names
//! The agent's mind is the user's domain translated together with `domain/ti.al`, then
//! the AIA rules (`domain/aia.lp`). A sort, static, fluent, action or `#const` of the
//! user named like one of the library's would clash there, in a file the user did not
//! write. [`reserved`] checks the user's declarations before the mind is compiled and
//! points at the user's own line, listing the names. The lists are read from the two
//! files (they are built into the binary), so they cannot drift from them: every name
//! `ti.al` declares, and the predicates the AIA rules use (a clash only for the user's
//! sorts and statics, which the translation makes predicates; fluents and actions are
//! terms inside `holds/2` and `occurs/2`).

use crate::scenario::{Item, Scenario};
use crate::terms::{action, fluent_literal};
use aspire_al::ast::StatementKind as Al;
use aspire_base::{Diagnostic, Diagnostics, FileId, SourceMap, Strings};
use aspire_program::SymbolTable;
use std::collections::BTreeSet;

/// The fluents and actions a scenario may name, printed.
pub struct Names<'a> {
    /// The physical inertial fluents.
    pub inertial: &'a BTreeSet<String>,
    /// The physical defined fluents.
    pub defined: &'a BTreeSet<String>,
    /// The physical exogenous actions.
    pub exogenous: &'a BTreeSet<String>,
    /// The physical agent actions.
    pub agent: &'a BTreeSet<String>,
}

impl Names<'_> {
    /// What `text` is, when it is not an inertial fluent: a phrase for a message.
    fn what(&self, text: &str) -> String {
        if self.defined.contains(text) {
            "a defined fluent".to_string()
        } else if self.agent.contains(text) {
            "an action of the agent".to_string()
        } else if self.exogenous.contains(text) {
            "an exogenous action".to_string()
        } else {
            "not a physical fluent of the domain".to_string()
        }
    }
}

/// Checks the world facts, goal, observations, reports and events of a scenario
/// against the physical domain.
pub fn check_scenario(s: &Scenario, names: &Names<'_>, diags: &mut Diagnostics) {
    let mut symbols = SymbolTable::new();
    let mut fluent = |item: &Item, place: Place, diags: &mut Diagnostics| {
        let (f, positive) = match fluent_literal(item, &mut symbols) {
            Ok((f, positive)) => (symbols.to_string(f), positive),
            Err(e) => {
                diags.push(Diagnostic::error(item.span, e.to_string()));
                return;
            }
        };
        if !positive && place == Place::World {
            diags.push(Diagnostic::error(
                item.span,
                "a world fact must be a fluent, not a negated one (a fluent not listed is false)",
            ));
        } else if !positive && place == Place::Report {
            diags.push(Diagnostic::error(
                item.span,
                "a reported fluent must be a fluent, not a negated one (`value` gives its value)",
            ));
        } else if names.inertial.contains(&f)
            || (place == Place::Goal && names.defined.contains(&f))
        {
        } else if names.defined.contains(&f) {
            let why = match place {
                Place::World => {
                    "the world's state is its inertial fluents, and a defined fluent follows from them by the domain's state constraints"
                }
                _ => "the agent observes inertial fluents only",
            };
            diags.push(Diagnostic::error(
                item.span,
                format!("'{f}' is a defined fluent: {why}"),
            ));
        } else {
            let allowed = if place == Place::Goal {
                "a physical inertial or defined fluent"
            } else {
                "a physical inertial fluent"
            };
            diags.push(Diagnostic::error(
                item.span,
                format!(
                    "unknown fluent '{f}': {}; it must be {allowed}",
                    names.what(&f)
                ),
            ));
        }
    };
    for i in &s.holds {
        fluent(i, Place::World, diags);
    }
    for i in &s.goal {
        fluent(i, Place::Goal, diags);
    }
    for i in &s.told {
        fluent(i, Place::Told, diags);
    }
    for r in &s.reports {
        fluent(&r.fluent, Place::Report, diags);
    }
    let mut symbols = SymbolTable::new();
    for e in &s.events {
        check_action(
            &e.action,
            names.exogenous,
            "exogenous action",
            &mut symbols,
            diags,
        );
    }
}

/// Where a fluent of a scenario is.
#[derive(Copy, Clone, PartialEq, Eq)]
enum Place {
    World,
    Goal,
    Told,
    Report,
}

/// Checks that `item` is an action of `set` (`what` names the set in the message).
pub fn check_action(
    item: &Item,
    set: &BTreeSet<String>,
    what: &str,
    symbols: &mut SymbolTable,
    diags: &mut Diagnostics,
) {
    match action(item, symbols).map(|a| symbols.to_string(a)) {
        Ok(a) if set.contains(&a) => {}
        Ok(a) => diags.push(Diagnostic::error(
            item.span,
            format!("unknown {what} '{a}'"),
        )),
        Err(e) => diags.push(Diagnostic::error(item.span, e.to_string())),
    }
}

/// Checks the declarations of the user's domain file `file` against the names of the
/// Theory of Intentions (`ti_file`) and of the AIA rules (`aia_file`).
pub fn reserved(
    sources: &SourceMap,
    file: FileId,
    ti_file: FileId,
    aia_file: FileId,
    diags: &mut Diagnostics,
) {
    let mut strings = Strings::new();
    let (ti, _) = aspire_al::parse::parse_file(sources, ti_file, &mut strings);
    let mut library: BTreeSet<String> = BTreeSet::new();
    for st in &ti.statements {
        for (name, _) in declared(&st.kind) {
            library.insert(strings.resolve(name.name).to_string());
        }
    }
    let aia = aspire_syntax::parse(sources, aia_file, &mut strings);
    let mut rules: BTreeSet<String> = BTreeSet::new();
    for st in &aia.program.statements {
        let mut add = |a: &aspire_syntax::ast::Atom| {
            rules.insert(strings.resolve(a.name).to_string());
        };
        aspire_syntax::visit::head_atoms(st, &mut add);
        aspire_syntax::visit::body_atoms(st, &mut |a, _| add(a));
    }
    let (user, _) = aspire_al::parse::parse_file(sources, file, &mut strings);
    let mut listed = false;
    for st in &user.statements {
        for (name, predicate) in declared(&st.kind) {
            let text = strings.resolve(name.name);
            let by = if library.contains(text) {
                "the Theory of Intentions (domain/ti.al)"
            } else if predicate && rules.contains(text) {
                "the AIA rules (domain/aia.lp), where it is a predicate"
            } else {
                continue;
            };
            let message = format!(
                "`{text}` is a name of {by}, which the agent's mind includes with the domain: rename it"
            );
            let list = |set: &BTreeSet<String>| set.iter().cloned().collect::<Vec<_>>().join(", ");
            let note = format!(
                "the Theory of Intentions reserves {}; the AIA rules reserve {} for sorts and statics",
                list(&library),
                list(&rules.difference(&library).cloned().collect())
            );
            let mut d = Diagnostic::error(name.span, message);
            // The list once, with the first clash.
            if !listed {
                d = d.with_note(Some(name.span), note);
                listed = true;
            }
            diags.push(d);
        }
    }
}

/// The names a statement declares, each with whether the translation makes it a
/// predicate (sorts and statics).
fn declared(kind: &Al) -> Vec<(aspire_syntax::ast::Ident, bool)> {
    match kind {
        Al::Sort(s) => vec![(s.name, true)],
        Al::Const(c) => vec![(c.name, false)],
        Al::Declaration(d) => {
            let predicate = d.kind == aspire_al::ast::DeclKind::Static;
            d.items.iter().map(|i| (i.name, predicate)).collect()
        }
        Al::Var(_) | Al::Law(_) => Vec::new(),
    }
}
