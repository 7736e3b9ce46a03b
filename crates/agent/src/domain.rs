//! The agent's knowledge, compiled once per scenario: the physical domain, the Theory of
//! Intentions, the goal, the AIA rules, and the sensor model.
//!
//! Two programs come out of the same AL source:
//! - the *mind*: physical domain + TI (`domain/ti.al`) + the scenario's goal
//!   (`my_goal if …`) translated together, plus the AIA rules (`domain/aia.lp`). The agent
//!   reasons with it at every step.
//! - the *world*: the physical domain alone, plus the sensor model. The simulator uses it
//!   to compute the true transitions and what the robot senses.
//!
//! Both are ASTs whose names live in their own [`SymbolTable`] templates; every reasoning
//! call starts from a clone of its template (cheap) so the ASTs stay valid.
//!
//! The sensor model (what the robot observes, [`crate::sensors`]) is part of the world.
//! The files are read by the caller's [`ReadFile`]: the agent does no IO of its own.
//!
//! Compiling checks, before anything runs: the scenario against the physical domain's
//! signature and the user's declarations against the names of the Theory of Intentions
//! ([`crate::signature`]), and the sensor model against the domain. The warnings of the
//! domain's translation (laws without ground instances, variables only in a head) and of
//! these checks come with the knowledge ([`Knowledge::warnings`]).

use crate::scenario::{DomainRef, Item, ReadFile, Scenario};
use crate::{sensors, signature};
use aspire_base::{Diagnostics, SourceMap};
use aspire_program::SymbolTable;
use aspire_syntax::ast::Program;
use std::collections::{BTreeMap, BTreeSet};

/// The compiled knowledge of one scenario.
#[derive(Clone, Debug)]
pub struct Knowledge {
    /// The mind program (domain + TI + goal translated, AIA rules), without steps.
    pub mind: Program,
    /// The symbol table the mind program's names are interned in.
    pub mind_symbols: SymbolTable,
    /// The index of the first AIA statement of `mind` (the AL translation comes first).
    pub aia_start: usize,
    /// The world program (physical domain translated, sensors), without steps.
    pub world: Program,
    /// The symbol table of the world program.
    pub world_symbols: SymbolTable,
    /// Every physical inertial fluent of the domain, printed (`loc(rob1,office)`).
    pub fluents: BTreeSet<String>,
    /// Every physical defined fluent of the domain, printed.
    pub defined_fluents: BTreeSet<String>,
    /// Every physical agent action.
    pub agent_actions: BTreeSet<String>,
    /// Every physical exogenous action.
    pub exogenous_actions: BTreeSet<String>,
    /// Every mental exogenous action (`select(my_goal)`, `abandon(my_goal)`).
    pub mental_exogenous_actions: BTreeSet<String>,
    /// The sorts of the physical domain, by name, with their elements printed (what
    /// trigger conditions range over, `#book(B)`).
    pub sorts: BTreeMap<String, Vec<String>>,
    /// The warnings of the compilation and its checks.
    pub warnings: Diagnostics,
}

/// Loads and compiles the knowledge of `scenario`; `sources` holds the scenario file and
/// receives the domain files, which `read` reads. Errors point at the scenario or the
/// domain files.
pub fn compile(
    scenario: &Scenario,
    sources: &mut SourceMap,
    read: ReadFile<'_>,
) -> Result<Knowledge, Diagnostics> {
    let mut diags = Diagnostics::new();
    let domain_file = match &scenario.domain {
        DomainRef::Robot => sources.add("domain/robot.al", aspire_al::ROBOT_AL),
        DomainRef::Inline { name, al, .. } => sources.add(name.clone(), al.clone()),
        DomainRef::File(path) => match read(path) {
            Ok(bytes) => match sources.add_bytes(path.display().to_string(), bytes) {
                Ok(f) => f,
                Err(d) => {
                    diags.push(d);
                    return Err(diags);
                }
            },
            Err(e) => {
                diags.error(
                    scenario.domain_span,
                    format!("the domain file {} could not be read: {e}", path.display()),
                );
                return Err(diags);
            }
        },
    };
    let Some(sensors_file) = sensors::load(scenario, sources, read, &mut diags) else {
        return Err(diags);
    };
    let options = aspire_al::Options { horizon: None };

    // The world: the physical domain and the sensor model. Its signature also checks
    // the scenario's fluents and actions before anything else is compiled.
    let mut world_symbols = SymbolTable::new();
    let (mut world, physical) = match aspire_al::compile_with(
        sources,
        &[domain_file],
        world_symbols.strings_mut(),
        &options,
    ) {
        Ok(mut t) => {
            diags.append(&mut t.warnings);
            (t.program, t.domain)
        }
        Err(mut d) => {
            diags.append(&mut d);
            return Err(diags);
        }
    };
    let mut s = aspire_syntax::parse(sources, sensors_file, world_symbols.strings_mut());
    diags.append(&mut s.diagnostics);
    if diags.has_errors() {
        return Err(diags);
    }
    sensors::check(
        &s.program,
        sensors_file,
        &physical,
        world_symbols.strings(),
        &mut diags,
    );
    world.statements.extend(s.program.statements);
    let texts = |domain: &aspire_al::Domain,
                 strings: &aspire_base::Strings,
                 name: &str|
     -> BTreeSet<String> {
        domain
            .sort(name, strings)
            .and_then(|s| domain.instances(s))
            .map(|v| v.iter().map(|x| x.to_text(strings)).collect())
            .unwrap_or_default()
    };
    let strings = world_symbols.strings();
    let fluents = texts(&physical, strings, "physical_inertial_fluent");
    let defined_fluents = texts(&physical, strings, "physical_defined_fluent");
    let agent_actions = texts(&physical, strings, "physical_agent_action");
    let exogenous_actions = texts(&physical, strings, "physical_exogenous_action");
    let sorts: BTreeMap<String, Vec<String>> = physical
        .sorts
        .iter()
        .map(|(id, sort)| {
            let elements = physical.instances(id).unwrap_or_default();
            let elements = elements.iter().map(|x| x.to_text(strings)).collect();
            (strings.resolve(sort.name).to_string(), elements)
        })
        .collect();
    let names = signature::Names {
        inertial: &fluents,
        defined: &defined_fluents,
        exogenous: &exogenous_actions,
        agent: &agent_actions,
    };
    signature::check_scenario(scenario, &names, &mut diags);
    let ti_file = aspire_al::add_ti(sources);
    let aia_file = sources.add("domain/aia.lp", aspire_al::AIA_LP);
    signature::reserved(sources, domain_file, ti_file, aia_file, &mut diags);
    if diags.has_errors() {
        return Err(diags);
    }

    // The mind: domain + TI + goal, then the AIA rules.
    let goal_file = sources.add(
        format!("{} (goal)", sources.file(scenario.file).name),
        goal_al(&scenario.goal),
    );
    let mut mind_symbols = SymbolTable::new();
    let (mut mind, domain) = match aspire_al::compile_with(
        sources,
        &[domain_file, ti_file, goal_file],
        mind_symbols.strings_mut(),
        &options,
    ) {
        Ok(t) => (t.program, t.domain),
        Err(mut d) => {
            diags.append(&mut d);
            return Err(diags);
        }
    };
    let aia = aspire_syntax::parse(sources, aia_file, mind_symbols.strings_mut());
    if aia.diagnostics.has_errors() {
        let mut d = aia.diagnostics;
        diags.append(&mut d);
        return Err(diags);
    }
    let aia_start = mind.statements.len();
    mind.statements.extend(aia.program.statements);
    let mental_exogenous_actions =
        texts(&domain, mind_symbols.strings(), "mental_exogenous_action");
    let mut symbols = SymbolTable::new();
    for r in &scenario.requests {
        signature::check_action(
            &r.action,
            &mental_exogenous_actions,
            "controller action",
            &mut symbols,
            &mut diags,
        );
    }
    if diags.has_errors() {
        return Err(diags);
    }
    Ok(Knowledge {
        mind,
        mind_symbols,
        aia_start,
        world,
        world_symbols,
        fluents,
        defined_fluents,
        agent_actions,
        exogenous_actions,
        mental_exogenous_actions,
        sorts,
        warnings: diags,
    })
}

/// `my_goal if f1, …, fn.` for the scenario's goal fluents.
fn goal_al(goal: &[Item]) -> String {
    let body: Vec<&str> = goal.iter().map(|i| i.text.as_str()).collect();
    format!("my_goal if {}.\n", body.join(", "))
}
