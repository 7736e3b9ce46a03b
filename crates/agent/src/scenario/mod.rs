//! Scenario files: the world, the agent's goal, and the script of a run.
//!
//! A scenario is a TOML file in exactly this shape:
//!
//! ```toml
//! name = "Not expected to achieve goal and re-planning"
//! domain = "robot"            # the built-in robot domain, or a path ending in .al
//! sensors = "all"             # optional: "all", or a path ending in .lp
//! max_len = 8                 # optional, default 8
//! max_steps = 40              # optional, default 40
//!
//! [world]
//! holds = ["loc(rob1,office)", "loc(book1,library)", "loc(book2,library)"]
//!
//! [agent]
//! goal = ["loc(book1,kitchen)"]
//! told = ["-locked(library)"]
//!
//! [[event]]
//! step = 2
//! action = "exo_move(book1,office)"
//!
//! [[report]]
//! step = 3
//! fluent = "loc(book1,office)"
//! value = true
//!
//! [[request]]
//! step = 3
//! action = "abandon(my_goal)"
//!
//! [[request]]
//! step = 20
//! goal = ["loc(book2,office)"]
//! ```
//!
//! A `[[request]]` is either a controller action at its step (`action`) or a new goal
//! (`goal`, the syntax of `[agent] goal`) that joins the controller's queue at its step;
//! the controller selects the goals in order of arrival, each when the one before has
//! ended ([`crate::control_loop`]). A triggered event with `repeat = true` stays armed
//! after it happened: with `chance` and `pick = "random"`, it is seeded random
//! interference over a long run.
//!
//! An `[[event]]` may say `when = "<condition>"` (or a list of alternatives) instead of
//! `step`: it happens once, at the first step whose state and attempted action satisfy
//! the condition ([`crate::condition`], [`crate::triggers`]), with `chance` (default 1),
//! `pick = "first"|"random"` among its candidate actions and `spares_agent` (default
//! false). `seed` (default 0) seeds those draws; `controller = "ati"|"tp"` (default
//! `"ati"`) chooses who acts: the intentional agent or the traditional planner
//! ([`crate::tp`]).
//!
//! This module only reads the file: it checks the TOML, the field names and types, the
//! ranges of numbers and the steps of the script, and keeps the span of every string so
//! that the later check against the domain (unknown fluent, action or sort) can point at
//! the exact place. Every error is a [`Diagnostic`] in `file:line:col-col` form.
//!
//! The script items (`[[event]]`, `[[report]]`, `[[request]]`) are read by [`script`]:
//! their steps are checked against `max_steps` and against each other there (an event
//! cannot be concurrent with the controller's action).

mod script;

pub use crate::item::Item;
use crate::item::{from_toml, in_range, inner_span, item, span_of};
use crate::trigger::Trigger;
use aspire_base::{Diagnostics, FileId, SourceMap, Span};
pub use script::{
    DEFAULT_MAX_LEN, DEFAULT_MAX_STEPS, Event, GoalRequest, MAX_MAX_STEPS, Report, Request,
};
use script::{RawEvent, RawReport, RawRequest};
use serde::Deserialize;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// Where the domain of a scenario comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DomainRef {
    /// The built-in robot domain (`domain = "robot"`).
    Robot,
    /// An AL file, resolved relative to the scenario file.
    File(PathBuf),
    /// A domain given in memory (generated domains, tests): a name, the AL text, and
    /// the sensor model (ASP defining `senses(F,I)`).
    Inline {
        /// The name used in messages.
        name: String,
        /// The AL text of the physical domain.
        al: String,
        /// The sensor model.
        sensors: String,
    },
}

impl DomainRef {
    /// The domain a `domain` field names (`"robot"` or a path ending in `.al`, relative
    /// to `dir`), and the span of its text; an error for anything else.
    pub(crate) fn from_field(
        raw: &Spanned<String>,
        file: FileId,
        dir: &Path,
        diags: &mut Diagnostics,
    ) -> (DomainRef, Span) {
        let span = inner_span(file, raw);
        let domain = match raw.get_ref().as_str() {
            "robot" => DomainRef::Robot,
            p if p.ends_with(".al") => DomainRef::File(dir.join(p)),
            other => {
                diags.error(
                    span,
                    format!("unknown domain '{other}': use \"robot\" or a path ending in .al"),
                );
                DomainRef::Robot
            }
        };
        (domain, span)
    }
}

/// Where the sensor model of a scenario comes from (`sensors`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SensorsRef {
    /// No `sensors` field: the domain's own model (the robot's, an inline domain's, or
    /// `X.sensors.lp` beside a domain file `X.al`), else every physical inertial fluent,
    /// with a warning.
    Default,
    /// `sensors = "all"`: the robot observes every physical inertial fluent.
    All,
    /// An ASP file defining `senses(F, I)`, resolved relative to the scenario file.
    File(PathBuf),
}

/// A scenario as read from its file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Scenario {
    /// The file in the source map (for messages).
    pub file: FileId,
    /// `name`.
    pub name: String,
    /// `domain`.
    pub domain: DomainRef,
    /// The span of the `domain` value.
    pub domain_span: Span,
    /// `sensors`.
    pub sensors: SensorsRef,
    /// The span of the `sensors` value (the `domain` value's when there is none).
    pub sensors_span: Span,
    /// `max_len`: the longest plan considered [default 8] [range 1..=64].
    pub max_len: u32,
    /// `max_steps`: the bound on the loop [default 40] [range 1..=1000000].
    pub max_steps: u32,
    /// `[world] holds`: the physical fluents true at step 0 (all others are false).
    pub holds: Vec<Item>,
    /// The span of the `[world]` table.
    pub world_span: Span,
    /// The span of the `[agent]` table.
    pub agent_span: Span,
    /// `[agent] goal`: `my_goal` holds when all of these hold.
    pub goal: Vec<Item>,
    /// `[agent] told`: observations at step 0 besides what the robot sees.
    pub told: Vec<Item>,
    /// `[[event]]`s, in file order.
    pub events: Vec<Event>,
    /// `[[report]]`s, in file order.
    pub reports: Vec<Report>,
    /// `[[request]]`s with `action`, in file order.
    pub requests: Vec<Request>,
    /// `[[request]]`s with `goal`, in file order.
    pub goals: Vec<GoalRequest>,
    /// The `[[event]]`s with `when`, in file order.
    pub triggers: Vec<Trigger>,
    /// `seed`: seeds the triggers' draws [default 0].
    pub seed: u64,
    /// `controller`: who acts [default the intentional agent].
    pub controller: Controller,
}

/// Who acts in a run.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum Controller {
    /// The intentional agent (AIA with the Theory of Intentions): `"ati"`.
    #[default]
    Ati,
    /// The traditional planner: `"tp"`.
    Tp,
}

impl Controller {
    /// The controller named `name` (`ati`, `tp`).
    pub fn from_name(name: &str) -> Option<Controller> {
        match name {
            "ati" => Some(Controller::Ati),
            "tp" => Some(Controller::Tp),
            _ => None,
        }
    }

    /// The controller's name.
    pub fn name(self) -> &'static str {
        match self {
            Controller::Ati => "ati",
            Controller::Tp => "tp",
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScenario {
    name: Spanned<String>,
    domain: Spanned<String>,
    sensors: Option<Spanned<String>>,
    max_len: Option<Spanned<i64>>,
    max_steps: Option<Spanned<i64>>,
    world: Spanned<RawWorld>,
    agent: Spanned<RawAgent>,
    #[serde(default)]
    event: Vec<RawEvent>,
    #[serde(default)]
    report: Vec<RawReport>,
    #[serde(default)]
    request: Vec<RawRequest>,
    seed: Option<Spanned<i64>>,
    controller: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWorld {
    #[serde(default)]
    holds: Vec<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAgent {
    goal: Vec<Spanned<String>>,
    #[serde(default)]
    told: Vec<Spanned<String>>,
}

/// [`in_range`] for a bound that is never negative.
fn bounded(
    file: FileId,
    v: &Spanned<i64>,
    what: &str,
    lo: i64,
    hi: i64,
    diags: &mut Diagnostics,
) -> u32 {
    in_range(file, v, what, lo.max(0), hi, diags) as u32
}

/// Reads a scenario from its text (`dir` resolves a `domain` path).
pub fn parse_scenario(
    sources: &SourceMap,
    file: FileId,
    dir: &Path,
    diags: &mut Diagnostics,
) -> Option<Scenario> {
    let text = &sources.file(file).text;
    let raw: RawScenario = from_toml(text, file, "scenario", diags)?;
    let max_len = raw.max_len.as_ref().map_or(DEFAULT_MAX_LEN, |v| {
        bounded(file, v, "max_len", 1, 64, diags)
    });
    let max_steps = raw.max_steps.as_ref().map_or(DEFAULT_MAX_STEPS, |v| {
        bounded(file, v, "max_steps", 1, i64::from(MAX_MAX_STEPS), diags)
    });
    let explicit_max_steps = raw.max_steps.is_some();
    let (domain, domain_span) = DomainRef::from_field(&raw.domain, file, dir, diags);
    let (sensors, sensors_span) = match &raw.sensors {
        None => (SensorsRef::Default, domain_span),
        Some(v) => {
            let span = inner_span(file, v);
            let sensors = match v.get_ref().as_str() {
                "all" => SensorsRef::All,
                p if p.ends_with(".lp") => SensorsRef::File(dir.join(p)),
                other => {
                    diags.error(
                        span,
                        format!(
                            "unknown sensor model '{other}': use \"all\" or a path ending in .lp"
                        ),
                    );
                    SensorsRef::Default
                }
            };
            (sensors, span)
        }
    };
    let script::Script {
        events,
        triggers,
        reports,
        requests,
        goals,
    } = script::read(
        sources,
        file,
        &raw.event,
        &raw.report,
        &raw.request,
        max_steps,
        explicit_max_steps,
        diags,
    );
    let seed = raw.seed.as_ref().map_or(0, |v| {
        bounded(file, v, "seed", 0, i64::from(u32::MAX), diags) as u64
    });
    let controller = match &raw.controller {
        None => Controller::default(),
        Some(c) => Controller::from_name(c.get_ref()).unwrap_or_else(|| {
            diags.error(
                inner_span(file, c),
                format!(
                    "unknown controller '{}': use \"ati\" or \"tp\"",
                    c.get_ref()
                ),
            );
            Controller::default()
        }),
    };
    if raw.agent.get_ref().goal.is_empty() {
        diags.error(
            span_of(file, &raw.name),
            "[agent] goal must name at least one fluent",
        );
    }
    let world_span = span_of(file, &raw.world);
    let agent_span = span_of(file, &raw.agent);
    let (world, agent) = (raw.world.into_inner(), raw.agent.into_inner());
    Some(Scenario {
        file,
        name: raw.name.into_inner(),
        domain,
        domain_span,
        sensors,
        sensors_span,
        max_len,
        max_steps,
        holds: world.holds.iter().map(|s| item(file, s)).collect(),
        world_span,
        agent_span,
        goal: agent.goal.iter().map(|s| item(file, s)).collect(),
        told: agent.told.iter().map(|s| item(file, s)).collect(),
        events,
        reports,
        requests,
        goals,
        triggers,
        seed,
        controller,
    })
}

/// How the agent reads a file a scenario names (a domain `.al` file, its sensor model)
/// as bytes, decoded by the agent so that text that is not UTF-8 is an error at its line
/// and column: the caller's file system (the CLI passes `std::fs::read`), or [`no_files`].
pub type ReadFile<'a> = &'a dyn Fn(&Path) -> std::io::Result<Vec<u8>>;

/// A [`ReadFile`] for runs without a file system: every read fails.
pub fn no_files(path: &Path) -> std::io::Result<Vec<u8>> {
    Err(std::io::Error::new(
        std::io::ErrorKind::NotFound,
        format!("{}: no files to read from", path.display()),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> (SourceMap, Diagnostics, Option<Scenario>) {
        let mut sources = SourceMap::new();
        let f = sources.add("s.toml", text);
        let mut diags = Diagnostics::new();
        let s = parse_scenario(&sources, f, Path::new("dir"), &mut diags);
        (sources, diags, s)
    }

    const GOOD: &str = r#"name = "Abandon goal"
domain = "robot"

[world]
holds = ["loc(rob1,office)", "loc(book1,library)"]

[agent]
goal = ["loc(book1,kitchen)"]
told = ["-locked(library)"]

[[request]]
step = 3
action = "abandon(my_goal)"
"#;

    #[test]
    fn reads_a_scenario_with_defaults() {
        let (sources, diags, s) = parse(GOOD);
        assert!(diags.is_empty(), "{}", diags.render(&sources));
        let s = s.unwrap();
        assert_eq!(s.max_len, 8);
        assert_eq!(s.max_steps, 40);
        assert_eq!(s.domain, DomainRef::Robot);
        assert_eq!(s.holds[1].text, "loc(book1,library)");
        assert_eq!(
            sources.file(s.file).slice(s.holds[1].span),
            "loc(book1,library)"
        );
        assert_eq!(s.requests[0].step, 3);
    }

    #[test]
    fn bad_toml_has_a_line() {
        let (sources, diags, s) = parse("name = \"x\"\ndomain = robot\n");
        assert!(s.is_none());
        let text = diags
            .iter()
            .map(|d| d.render_plain(&sources))
            .collect::<String>();
        assert!(text.starts_with("s.toml:2:"), "{text}");
    }

    #[test]
    fn unknown_field_and_bad_step_are_errors() {
        let (sources, diags, _) = parse(&GOOD.replace("step = 3", "step = 99"));
        let text = diags
            .iter()
            .map(|d| d.render_plain(&sources))
            .collect::<String>();
        assert!(
            text.contains("s.toml:12:8-10: error: step must be in 0..=40, not 99: 40 is max_steps, the last step a run plays, which is 40 unless the scenario sets it; write `max_steps = 99` at the top of the scenario to play longer"),
            "{text}"
        );
        let (sources, diags, _) = parse(&GOOD.replace("[world]", "colour = 1\n[world]"));
        let text = diags
            .iter()
            .map(|d| d.render_plain(&sources))
            .collect::<String>();
        assert!(text.contains("unknown field `colour`"), "{text}");
    }

    #[test]
    fn an_event_at_a_controller_step_is_an_error() {
        let events = "[[event]]\nstep = 3\naction = \"exo_lock(library)\"\n\n[[event]]\nstep = 0\naction = \"exo_lock(library)\"\n";
        let (sources, diags, _) = parse(&format!("{GOOD}\n{events}"));
        let text = diags
            .iter()
            .map(|d| d.render_plain(&sources))
            .collect::<String>();
        assert!(
            text.contains("s.toml:16:8-9: error: an [[event]] cannot be at step 3: the controller's abandon(my_goal) is at that step"),
            "{text}"
        );
        assert!(
            text.contains("s.toml:20:8-9: error: an [[event]] cannot be at step 0: the controller's select(my_goal)"),
            "{text}"
        );
    }

    #[test]
    fn the_sensor_model_is_all_a_file_or_the_default() {
        let (_, diags, s) = parse(&GOOD.replace(
            "domain = \"robot\"",
            "domain = \"robot\"\nsensors = \"all\"",
        ));
        assert!(diags.is_empty());
        assert_eq!(s.unwrap().sensors, SensorsRef::All);
        let (_, _, s) = parse(&GOOD.replace(
            "domain = \"robot\"",
            "domain = \"robot\"\nsensors = \"eyes.lp\"",
        ));
        assert_eq!(
            s.unwrap().sensors,
            SensorsRef::File(PathBuf::from("dir/eyes.lp"))
        );
        let (_, _, s) = parse(GOOD);
        assert_eq!(s.unwrap().sensors, SensorsRef::Default);
        let (sources, diags, _) = parse(&GOOD.replace(
            "domain = \"robot\"",
            "domain = \"robot\"\nsensors = \"eyes\"",
        ));
        let text = diags
            .iter()
            .map(|d| d.render_plain(&sources))
            .collect::<String>();
        assert!(
            text.contains("s.toml:3:12-16: error: unknown sensor model 'eyes'"),
            "{text}"
        );
    }

    #[test]
    fn a_step_beyond_an_explicit_bound_names_it() {
        let (sources, diags, _) = parse(
            &GOOD
                .replace("step = 3", "step = 2000000")
                .replace("domain = \"robot\"", "domain = \"robot\"\nmax_steps = 50"),
        );
        let text = diags
            .iter()
            .map(|d| d.render_plain(&sources))
            .collect::<String>();
        assert!(
            text.contains("error: step must be in 0..=50, not 2000000: 50 is the scenario's max_steps, the last step a run plays; max_steps is at most 1000000"),
            "{text}"
        );
    }

    #[test]
    fn domain_path_is_relative_to_the_scenario() {
        let (_, diags, s) = parse(&GOOD.replace("\"robot\"", "\"rooms.al\""));
        assert!(diags.is_empty());
        assert_eq!(
            s.unwrap().domain,
            DomainRef::File(PathBuf::from("dir/rooms.al"))
        );
    }
}
