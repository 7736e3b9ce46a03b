//! What one run of a trial measures, read off its trace.
//!
//! - `plans`: the plans made, the steps whose trace shows a new plan (the agent's
//!   `start`, the planner's planning calls that found a non-empty plan);
//! - `reasoning_calls` and `reasoning_ms`: the engine calls of the steps that reasoned
//!   (one a step for the agent; a diagnosis and the planning horizons for the planner)
//!   and their latency (waiting, grounding, solving;
//!   [`crate::trace::StepStats::latency`]);
//! - `exec_steps` and `exec_units`: the physical actions attempted (failed ones too, as
//!   a robot spends the time) and their cost in execution units by action name;
//! - `goal_reached`: whether the goal holds in the true final state.
//!
//! All but `reasoning_ms` are deterministic.

use crate::domain::Knowledge;
use crate::trace::{Actor, Outcome, Trace};
use std::collections::BTreeMap;

/// The measurements of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct Metrics {
    /// Whether the goal holds at the end.
    pub goal_reached: bool,
    /// Plans made.
    pub plans: u32,
    /// Reasoning calls.
    pub reasoning_calls: u32,
    /// Their total latency in milliseconds.
    pub reasoning_ms: f64,
    /// Execution units of the physical actions attempted.
    pub exec_units: u32,
    /// Physical actions attempted.
    pub exec_steps: u32,
    /// The steps of the run (the last step's number).
    pub steps: u32,
    /// How it ended: `finished`, `out of steps`, or `stopped: <why>`.
    pub outcome: String,
    /// The exogenous events that happened, `step:action`.
    pub events: Vec<String>,
}

/// The measurements of `trace`; `stopped` is the message of a run that stopped on an
/// error (its trace is the steps before).
pub fn measure(
    trace: &Trace,
    knowledge: &Knowledge,
    costs: &BTreeMap<String, u32>,
    stopped: Option<&str>,
) -> Metrics {
    let mut m = Metrics {
        goal_reached: trace.goal_reached,
        plans: 0,
        reasoning_calls: 0,
        reasoning_ms: 0.0,
        exec_units: 0,
        exec_steps: 0,
        steps: trace.steps.last().map_or(0, |s| s.step),
        outcome: match (&trace.outcome, stopped) {
            (_, Some(why)) => format!("stopped: {why}"),
            (Outcome::Finished, None) => "finished".into(),
            (Outcome::OutOfSteps, None) => "out of steps".into(),
            (Outcome::Stopped, None) => "stopped".into(),
        },
        events: Vec::new(),
    };
    for s in &trace.steps {
        m.events
            .extend(s.events.iter().map(|e| format!("{}:{e}", s.step)));
        if s.actor != Actor::Agent {
            continue;
        }
        if !s.plan.is_empty() {
            m.plans += 1;
        }
        if let Some(st) = &s.stats {
            m.reasoning_calls += st.calls;
            m.reasoning_ms += st.latency().as_secs_f64() * 1e3;
        }
        if knowledge.agent_actions.contains(&s.action) {
            m.exec_steps += 1;
            let name = s.action.split('(').next().unwrap_or("");
            m.exec_units += costs.get(name).copied().unwrap_or(1);
        }
    }
    m
}
