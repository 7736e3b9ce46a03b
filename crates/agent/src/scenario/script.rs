//! The script of a scenario: the `[[event]]`, `[[report]]` and `[[request]]` items, read
//! from the file and checked against the steps a run plays.
//!
//! A script item happens at a step (`step = N`, in `0..=max_steps`), except a triggered
//! event, which has a condition instead (`when`, [`crate::trigger`]). Reading them is
//! apart from the rest of the scenario format ([`crate::scenario`]) because they are
//! the part that is about time: each step is checked against the bound of the run, and
//! an error says where the bound comes from and how to raise it; and the steps of the
//! items are checked against each other. The controller acts at step 0
//! (`select(my_goal)`) and at every controller request's step, and the Theory of
//! Intentions rules out a physical exogenous action concurrent with the controller's
//! (rule 30, `impossible PEA, MEA`): so a scripted event at such a step is an error
//! here, at the event's `file:line:col`, rather than an event the agent could never
//! explain.
//!
//! Items keep the span of every string, so that the later checks against the domain
//! (an unknown fluent or action) point at the exact place.

use crate::item::{Item, inner_span, item, span_of};
use crate::trigger::Trigger;
use aspire_base::{Diagnostics, FileId, SourceMap};
use serde::Deserialize;
use toml::Spanned;

/// The default plan-length bound.
pub const DEFAULT_MAX_LEN: u32 = 8;
/// The default bound on the loop.
pub const DEFAULT_MAX_STEPS: u32 = 40;
/// The largest `max_steps`.
pub const MAX_MAX_STEPS: u32 = 1_000_000;

/// An exogenous action at a step (`[[event]]`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Event {
    /// The step `k`; the action is concurrent with the agent's step-`k` action.
    pub step: u32,
    /// The action.
    pub action: Item,
}

/// An observation of a fluent the robot cannot see (`[[report]]`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Report {
    /// The step of the observation.
    pub step: u32,
    /// The fluent.
    pub fluent: Item,
    /// Its observed value.
    pub value: bool,
}

/// A new goal for the agent (`[[request]]` with `goal`): it joins the controller's
/// queue at its step, and the controller selects it when the goals before it have
/// ended (`crate::control_loop`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GoalRequest {
    /// The step at which the request arrives.
    pub step: u32,
    /// The goal: `my_goal` holds when all of these hold (the syntax of `[agent] goal`).
    pub goal: Vec<Item>,
    /// The span of the request's `step` (where an error about the request points).
    pub span: aspire_base::Span,
}

/// A mental exogenous action of the controller (`[[request]]` with `action`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Request {
    /// The step.
    pub step: u32,
    /// The action, e.g. `abandon(my_goal)`.
    pub action: Item,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawEvent {
    step: Option<Spanned<i64>>,
    repeat: Option<Spanned<bool>>,
    when: Option<Spanned<crate::trigger::RawWhen>>,
    action: Spanned<String>,
    chance: Option<Spanned<f64>>,
    pick: Option<Spanned<String>>,
    spares_agent: Option<bool>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawReport {
    step: Spanned<i64>,
    fluent: Spanned<String>,
    value: bool,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawRequest {
    step: Spanned<i64>,
    action: Option<Spanned<String>>,
    goal: Option<Vec<Spanned<String>>>,
}

/// The script items of a scenario, each list in file order.
#[derive(Clone, Debug, Default)]
pub(super) struct Script {
    pub(super) events: Vec<Event>,
    pub(super) triggers: Vec<Trigger>,
    pub(super) reports: Vec<Report>,
    pub(super) requests: Vec<Request>,
    pub(super) goals: Vec<GoalRequest>,
}

/// Reads the script items (`max_steps` the run's bound, `explicit` whether the
/// scenario sets it); errors go to `diags`.
#[expect(
    clippy::too_many_arguments,
    reason = "the three lists of items as read, and the bound they are checked against"
)]
pub(super) fn read(
    sources: &SourceMap,
    file: FileId,
    raw_events: &[RawEvent],
    raw_reports: &[RawReport],
    raw_requests: &[RawRequest],
    max_steps: u32,
    explicit: bool,
    diags: &mut Diagnostics,
) -> Script {
    let step =
        |v: &Spanned<i64>, diags: &mut Diagnostics| step_of(file, v, max_steps, explicit, diags);
    let mut events = Vec::new();
    let mut triggers = Vec::new();
    for e in raw_events {
        match (&e.step, &e.when) {
            (Some(s), None) => {
                crate::trigger::only_with_when(
                    file,
                    e.chance.as_ref(),
                    e.pick.as_ref(),
                    e.spares_agent,
                    e.repeat.as_ref(),
                    span_of(file, s),
                    diags,
                );
                events.push(Event {
                    step: step(s, diags),
                    action: item(file, &e.action),
                });
            }
            (None, Some(w)) => {
                let when = crate::trigger::when_items(file, w);
                let options = crate::trigger::Options {
                    chance: e.chance.as_ref().map(|c| (*c.get_ref(), span_of(file, c))),
                    pick: e
                        .pick
                        .as_ref()
                        .map(|p| (p.get_ref().clone(), inner_span(file, p))),
                    spares_agent: e.spares_agent.unwrap_or(false),
                    repeat: e.repeat.as_ref().is_some_and(|r| *r.get_ref()),
                };
                if let Some(t) =
                    Trigger::parse(when, item(file, &e.action), options, sources, diags)
                {
                    triggers.push(t);
                }
            }
            _ => diags.error(
                span_of(file, &e.action),
                "an [[event]] needs exactly one of `step` and `when`",
            ),
        }
    }
    let mut reports = Vec::new();
    for r in raw_reports {
        reports.push(Report {
            step: step(&r.step, diags),
            fluent: item(file, &r.fluent),
            value: r.value,
        });
    }
    let mut requests = Vec::new();
    let mut goals = Vec::new();
    for r in raw_requests {
        let s = step(&r.step, diags);
        match (&r.action, &r.goal) {
            (Some(action), None) => {
                if s == 0 {
                    diags.error(
                        span_of(file, &r.step),
                        "step 0 is the controller's select(my_goal); requests start at step 1",
                    );
                }
                requests.push(Request {
                    step: s,
                    action: item(file, action),
                });
            }
            (None, Some(goal)) => {
                if goal.is_empty() {
                    diags.error(
                        span_of(file, &r.step),
                        "a [[request]]'s goal must name at least one fluent",
                    );
                }
                goals.push(GoalRequest {
                    step: s,
                    goal: goal.iter().map(|g| item(file, g)).collect(),
                    span: span_of(file, &r.step),
                });
            }
            _ => diags.error(
                span_of(file, &r.step),
                "a [[request]] needs exactly one of `action` (a controller action, as `abandon(my_goal)`) and `goal` (a new goal, as `goal = [\"loc(book1,kitchen)\"]`)",
            ),
        }
    }
    // The events with a step, beside their steps as written (`events` keeps them in
    // file order, without the triggered ones).
    let scripted = raw_events
        .iter()
        .filter(|e| e.when.is_none())
        .filter_map(|e| e.step.as_ref());
    for (e, raw_step) in events.iter().zip(scripted) {
        let controller = if e.step == BAD_STEP {
            None
        } else if e.step == 0 {
            Some("select(my_goal)")
        } else {
            requests
                .iter()
                .find(|r| r.step == e.step)
                .map(|r| r.action.text.as_str())
        };
        if let Some(action) = controller {
            diags.error(
                span_of(file, raw_step),
                format!(
                    "an [[event]] cannot be at step {}: the controller's {action} is at that step, and the Theory of Intentions rules out a physical exogenous action concurrent with the controller's (rule 30, `impossible PEA, MEA`), so the agent could never explain it; move the event to another step",
                    e.step
                ),
            );
        }
    }
    Script {
        events,
        triggers,
        reports,
        requests,
        goals,
    }
}

/// The step of an event, report or request: in `0..=max_steps`, or an error that says
/// where the bound comes from and how to raise it.
fn step_of(
    file: FileId,
    v: &Spanned<i64>,
    max_steps: u32,
    explicit: bool,
    diags: &mut Diagnostics,
) -> u32 {
    let n = *v.get_ref();
    if (0..=i64::from(max_steps)).contains(&n) {
        return n as u32;
    }
    let bound = if explicit {
        format!("{max_steps} is the scenario's max_steps, the last step a run plays")
    } else {
        format!(
            "{max_steps} is max_steps, the last step a run plays, which is {} unless the scenario sets it",
            DEFAULT_MAX_STEPS
        )
    };
    let raise = if n < 0 {
        String::new()
    } else if n <= i64::from(MAX_MAX_STEPS) {
        format!("; write `max_steps = {n}` at the top of the scenario to play longer")
    } else {
        format!("; max_steps is at most {}", MAX_MAX_STEPS)
    };
    diags.error(
        span_of(file, v),
        format!("step must be in 0..={max_steps}, not {n}: {bound}{raise}"),
    );
    BAD_STEP
}

/// The step of an event, report or request out of range (the scenario is rejected): no
/// step of a run, so that no other check meets it.
const BAD_STEP: u32 = u32::MAX;
