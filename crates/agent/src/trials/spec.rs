//! Trial specifications: the TOML file `aspire agent trials` reads.
//!
//! ```toml
//! name = "E1"
//! domain = "rooms.al"           # "robot" or a path ending in .al, beside this file
//! goal = ["loc(book1,library)", "-in_hand(rob1,book1)"]
//! controllers = ["tp", "ati"]   # one or two; with two, ratios are first / second
//! max_len = 17                  # optional [default 8]
//! max_steps = 80                # optional [default 40]
//! seed = 2018                   # optional [default 0]
//! seconds_per_unit = 5          # optional: total time = reasoning + this × units [default 5]
//!
//! [costs]                       # execution units per agent action name [default 1]
//! move = 3
//!
//! [initial]                     # the initial states: one alternative of each choice
//! choose = [
//!   [["locked(library)"], []],  # an alternative: a fluent, or a list of fluents
//!   ["loc(rob1,kitchen)", "loc(rob1,library)"],
//! ]
//!
//! [[scenario]]
//! name = "S2"
//! about = "a put_down brings the other book to the library"
//! initial = "all"               # every state the domain allows, or "sample" [default "all"]
//! trials = 1000                 # with "sample": how many, drawn with the seed
//! [[scenario.event]]            # the interference: triggered events, as in scenarios
//! when = "attempt(put_down(rob1,_)), #book(B), -loc(B,library)"
//! action = "exo_move(B,library)"
//! ```
//!
//! Like the scenario reader ([`crate::scenario`]) it checks the TOML, the names and
//! types and the ranges of numbers, and keeps the span of every string for the checks
//! against the domain.

use crate::item::{Item, from_toml, in_range, inner_span, item, span_of};
use crate::scenario::{Controller, DomainRef};
use crate::trigger::{self, RawWhen, Trigger};
use aspire_base::{Diagnostics, FileId, SourceMap, Span};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;
use toml::Spanned;

/// How a scenario's initial states are made.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Initial {
    /// Every combination of the choices that the domain allows, in order.
    All,
    /// This many combinations drawn uniformly among those the domain allows.
    Sample(u32),
}

/// A scenario of a trial specification: the interference and the initial states.
#[derive(Clone, Debug)]
pub struct SpecScenario {
    /// `name`.
    pub name: String,
    /// `about`: one line on what it tests.
    pub about: String,
    /// How the initial states are made.
    pub initial: Initial,
    /// The interference.
    pub triggers: Vec<Trigger>,
}

/// A trial specification as read.
#[derive(Clone, Debug)]
pub struct Spec {
    /// The file in the source map.
    pub file: FileId,
    /// `name`.
    pub name: String,
    /// `domain`.
    pub domain: DomainRef,
    /// The span of the `domain` value.
    pub domain_span: Span,
    /// `goal`.
    pub goal: Vec<Item>,
    /// `controllers`.
    pub controllers: Vec<Controller>,
    /// `max_len`.
    pub max_len: u32,
    /// `max_steps`.
    pub max_steps: u32,
    /// `seed`.
    pub seed: u64,
    /// `seconds_per_unit`.
    pub seconds_per_unit: f64,
    /// `[costs]`: execution units by action name, with the span of each value.
    pub costs: BTreeMap<String, (u32, Span)>,
    /// `[initial] choose`: each choice's alternatives, each a list of fluents.
    pub choices: Vec<Vec<Vec<Item>>>,
    /// `[[scenario]]`s, in file order.
    pub scenarios: Vec<SpecScenario>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSpec {
    name: Spanned<String>,
    domain: Spanned<String>,
    goal: Vec<Spanned<String>>,
    controllers: Spanned<Vec<Spanned<String>>>,
    max_len: Option<Spanned<i64>>,
    max_steps: Option<Spanned<i64>>,
    seed: Option<Spanned<i64>>,
    seconds_per_unit: Option<Spanned<f64>>,
    #[serde(default)]
    costs: BTreeMap<String, Spanned<i64>>,
    initial: RawInitial,
    scenario: Vec<RawScenario>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawInitial {
    choose: Vec<Spanned<Vec<Spanned<RawWhen>>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScenario {
    name: Spanned<String>,
    #[serde(default)]
    about: String,
    initial: Option<Spanned<String>>,
    trials: Option<Spanned<i64>>,
    #[serde(default)]
    event: Vec<RawEvent>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawEvent {
    when: Spanned<RawWhen>,
    action: Spanned<String>,
    chance: Option<Spanned<f64>>,
    pick: Option<Spanned<String>>,
    spares_agent: Option<bool>,
}

/// Reads a trial specification (`dir` resolves a `domain` path).
pub fn parse_spec(
    sources: &SourceMap,
    file: FileId,
    dir: &Path,
    diags: &mut Diagnostics,
) -> Option<Spec> {
    let text = &sources.file(file).text;
    let raw: RawSpec = from_toml(text, file, "trial specification", diags)?;
    let (domain, domain_span) = DomainRef::from_field(&raw.domain, file, dir, diags);
    if raw.goal.is_empty() {
        diags.error(
            span_of(file, &raw.name),
            "goal must name at least one fluent",
        );
    }
    let mut controllers = Vec::new();
    for c in raw.controllers.get_ref() {
        match Controller::from_name(c.get_ref()) {
            Some(x) if controllers.contains(&x) => diags.error(
                inner_span(file, c),
                format!("controller '{}' is named twice", c.get_ref()),
            ),
            Some(x) => controllers.push(x),
            None => diags.error(
                inner_span(file, c),
                format!(
                    "unknown controller '{}': use \"ati\" or \"tp\"",
                    c.get_ref()
                ),
            ),
        }
    }
    if !(1..=2).contains(&raw.controllers.get_ref().len()) {
        diags.error(
            span_of(file, &raw.controllers),
            "controllers must name one or two controllers",
        );
    }
    let opt = |v: &Option<Spanned<i64>>, what, lo, hi, default: i64, diags: &mut Diagnostics| {
        v.as_ref()
            .map_or(default, |v| in_range(file, v, what, lo, hi, diags))
    };
    let max_len = opt(
        &raw.max_len,
        "max_len",
        1,
        64,
        i64::from(crate::scenario::DEFAULT_MAX_LEN),
        diags,
    ) as u32;
    let max_steps = opt(
        &raw.max_steps,
        "max_steps",
        1,
        1000,
        i64::from(crate::scenario::DEFAULT_MAX_STEPS),
        diags,
    ) as u32;
    let seed = opt(&raw.seed, "seed", 0, i64::from(u32::MAX), 0, diags) as u64;
    let seconds_per_unit = match &raw.seconds_per_unit {
        None => 5.0,
        Some(s) if s.get_ref().is_finite() && *s.get_ref() >= 0.0 => *s.get_ref(),
        Some(s) => {
            diags.error(
                span_of(file, s),
                "seconds_per_unit must be a number of seconds, 0 or more",
            );
            5.0
        }
    };
    let costs = raw
        .costs
        .iter()
        .map(|(name, v)| {
            let n = in_range(file, v, "a cost", 0, 1_000_000, diags) as u32;
            (name.clone(), (n, span_of(file, v)))
        })
        .collect();
    let choices: Vec<Vec<Vec<Item>>> = raw
        .initial
        .choose
        .iter()
        .map(|choice| {
            if choice.get_ref().is_empty() {
                diags.error(
                    span_of(file, choice),
                    "a choice needs at least one alternative",
                );
            }
            choice
                .get_ref()
                .iter()
                .map(|alt| trigger::when_items(file, alt))
                .collect()
        })
        .collect();
    let mut scenarios = Vec::new();
    for s in &raw.scenario {
        let initial = match s.initial.as_ref().map(|i| i.get_ref().as_str()) {
            None | Some("all") => {
                if let Some(t) = &s.trials {
                    diags.error(
                        span_of(file, t),
                        "trials is for initial = \"sample\" (\"all\" runs every state once)",
                    );
                }
                Initial::All
            }
            Some("sample") => match &s.trials {
                Some(t) => Initial::Sample(in_range(file, t, "trials", 1, 1_000_000, diags) as u32),
                None => {
                    diags.error(
                        span_of(file, &s.name),
                        "initial = \"sample\" needs trials = N",
                    );
                    Initial::Sample(1)
                }
            },
            Some(other) => {
                let span = s
                    .initial
                    .as_ref()
                    .map_or(span_of(file, &s.name), |i| inner_span(file, i));
                diags.error(
                    span,
                    format!("unknown initial '{other}': use \"all\" or \"sample\""),
                );
                Initial::All
            }
        };
        let mut events = Vec::new();
        for e in &s.event {
            let options = trigger::Options {
                chance: e.chance.as_ref().map(|c| (*c.get_ref(), span_of(file, c))),
                pick: e
                    .pick
                    .as_ref()
                    .map(|p| (p.get_ref().clone(), inner_span(file, p))),
                spares_agent: e.spares_agent.unwrap_or(false),
                // A trial is one short run: its interference happens once.
                repeat: false,
            };
            let when = trigger::when_items(file, &e.when);
            if let Some(t) = Trigger::parse(when, item(file, &e.action), options, sources, diags) {
                events.push(t);
            }
        }
        scenarios.push(SpecScenario {
            name: s.name.get_ref().clone(),
            about: s.about.clone(),
            initial,
            triggers: events,
        });
    }
    if scenarios.is_empty() {
        diags.error(
            span_of(file, &raw.name),
            "a trial specification needs at least one [[scenario]]",
        );
    }
    Some(Spec {
        file,
        name: raw.name.into_inner(),
        domain,
        domain_span,
        goal: raw.goal.iter().map(|g| item(file, g)).collect(),
        controllers,
        max_len,
        max_steps,
        seed,
        seconds_per_unit,
        costs,
        choices,
        scenarios,
    })
}
