//! The sensor model: which fluents the robot observes at each step.
//!
//! A sensor model is a small ASP program over the world's true state that defines
//! `senses(F, I)`: at step `I` the robot observes the true value of the physical inertial
//! fluent `F` (`domain/robot.sensors.lp` is the robot's). The world simulator evaluates
//! it; the agent's reasoning never sees it, only the observations it yields. Where it
//! comes from, in this order:
//!
//! 1. the scenario's `sensors` field: `"all"` (every physical inertial fluent, a fully
//!    observable world) or a path ending in `.lp`, relative to the scenario;
//! 2. the domain's own model: the robot's for `domain = "robot"`, an in-memory domain's,
//!    or `X.sensors.lp` beside a domain file `X.al`;
//! 3. none: the robot observes every physical inertial fluent, with a warning that says
//!    so (a domain meant to be fully observable says `sensors = "all"`).
//!
//! The file is registered under its real path, so a syntax error in it points there. Its
//! `senses/2` rules are checked against the domain's signature ([`check`]): a rule that
//! senses a term that is no inertial fluent of the domain (`loc` in a domain of `at`) is
//! an error at the term; a model with no `senses/2` rule at all is a warning (the robot
//! would observe nothing). A rule whose sensed fluent is a variable is checked when it
//! is evaluated ([`crate::world::World::sense`]).

use crate::scenario::{DomainRef, ReadFile, Scenario, SensorsRef};
use aspire_al::{Domain, PredKind};
use aspire_base::{Diagnostic, Diagnostics, FileId, SourceMap, Strings};
use aspire_syntax::ast::{Head, LiteralKind, Program, Sign, StatementKind, TermKind};

/// The built-in sensor model of the robot domain.
pub const ROBOT_SENSORS_LP: &str = include_str!("../../../domain/robot.sensors.lp");

/// The sensor model of a fully observable domain.
const FULL_SENSORS_LP: &str = "senses(F,I) :- physical_inertial_fluent(F), step(I).\n";

/// Adds the sensor model of `scenario` to `sources` under its name and returns its file;
/// `domain_file` is the domain's (for `X.sensors.lp` beside `X.al`). Errors (a file
/// that cannot be read, text that is not UTF-8) and the warning of a missing model go to
/// `diags`.
pub fn load(
    scenario: &Scenario,
    sources: &mut SourceMap,
    read: ReadFile<'_>,
    diags: &mut Diagnostics,
) -> Option<FileId> {
    let beside = match &scenario.sensors {
        SensorsRef::All => {
            let name = format!("{} (sensors = \"all\")", sources.file(scenario.file).name);
            return Some(sources.add(name, FULL_SENSORS_LP));
        }
        SensorsRef::File(path) => {
            return match read(path) {
                Ok(bytes) => add(sources, path.display().to_string(), bytes, diags),
                Err(e) => {
                    diags.error(
                        scenario.sensors_span,
                        format!("the sensor model {} could not be read: {e}", path.display()),
                    );
                    None
                }
            };
        }
        SensorsRef::Default => match &scenario.domain {
            DomainRef::Robot => {
                return Some(sources.add("domain/robot.sensors.lp", ROBOT_SENSORS_LP));
            }
            DomainRef::Inline { name, sensors, .. } => {
                let name = match name.strip_suffix(".al") {
                    Some(stem) => format!("{stem}.sensors.lp"),
                    None => format!("{name} (sensors)"),
                };
                return Some(sources.add(name, sensors.clone()));
            }
            DomainRef::File(path) => path.with_extension("sensors.lp"),
        },
    };
    match read(&beside) {
        Ok(bytes) => add(sources, beside.display().to_string(), bytes, diags),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            diags.push(Diagnostic::warning(
                scenario.domain_span,
                format!(
                    "no sensor model: the robot observes every physical inertial fluent at every step, as in a fully observable world (the scenario has no `sensors` field and there is no {} beside the domain); write `sensors = \"all\"` to say so, or `sensors = \"FILE.lp\"`",
                    beside.display()
                ),
            ));
            let name = format!("{} (every fluent sensed)", sources.file(scenario.file).name);
            Some(sources.add(name, FULL_SENSORS_LP))
        }
        Err(e) => {
            diags.error(
                scenario.domain_span,
                format!(
                    "the sensor model {} could not be read: {e}",
                    beside.display()
                ),
            );
            None
        }
    }
}

/// Adds a file read as bytes, or reports text that is not UTF-8.
fn add(
    sources: &mut SourceMap,
    name: String,
    bytes: Vec<u8>,
    diags: &mut Diagnostics,
) -> Option<FileId> {
    match sources.add_bytes(name, bytes) {
        Ok(f) => Some(f),
        Err(d) => {
            diags.push(d);
            None
        }
    }
}

/// Checks the `senses/2` rules of the sensor model `program` (of file `file`) against
/// the physical domain: each sensed term that is not a variable must be an inertial
/// fluent of it.
pub fn check(
    program: &Program,
    file: FileId,
    physical: &Domain,
    strings: &Strings,
    diags: &mut Diagnostics,
) {
    let mut defines = false;
    for st in &program.statements {
        let StatementKind::Rule(rule) = &st.kind else {
            continue;
        };
        let Head::Literal(lit) = &rule.head else {
            continue;
        };
        let LiteralKind::Atom(atom) = &lit.kind else {
            continue;
        };
        if lit.sign != Sign::Pos
            || atom.negated
            || strings.resolve(atom.name) != "senses"
            || atom.args.len() != 2
        {
            continue;
        }
        defines = true;
        let sensed = &atom.args[0];
        let TermKind::Function { name, args } = &sensed.kind else {
            continue;
        };
        let what = match physical.pred(*name, args.len()) {
            Ok(id) if physical.preds[id].kind == PredKind::InertialFluent => continue,
            Ok(id) => physical.preds[id].kind.describe().to_string(),
            Err(_) => "not declared in the domain".to_string(),
        };
        let message = format!(
            "`{}/{}` is {what}: the sensor model senses physical inertial fluents only, and the domain's are {}",
            strings.resolve(*name),
            args.len(),
            inertial_fluents(physical, strings)
        );
        diags.error(sensed.span, message);
    }
    if !defines {
        diags.push(Diagnostic::warning(
            aspire_base::Span::new(file, 0, 0),
            "the sensor model has no rule for `senses(F, I)`: the robot observes nothing but the results of its own actions",
        ));
    }
}

/// The inertial fluents of a domain as `name/arity`, in declaration order.
fn inertial_fluents(physical: &Domain, strings: &Strings) -> String {
    let names: Vec<String> = physical
        .preds
        .iter()
        .filter(|p| p.kind == PredKind::InertialFluent)
        .map(|p| format!("`{}/{}`", strings.resolve(p.name), p.args.len()))
        .collect();
    if names.is_empty() {
        "none".to_string()
    } else {
        names.join(", ")
    }
}
