//! The trace of a run, and its rendering: a readable text form, and JSON lines.
//!
//! A [`Trace`] is what a run did, step by step ([`TraceStep`]): who acted, what the
//! robot observed and believed, its diagnosis and plans, the world's events, and what
//! each reasoning call measured ([`StepStats`]). It is plain data, so that the loop,
//! the reasoners and the errors that carry a partial trace all read it without reading
//! each other.
//!
//! The text form gives, per step: the step and who acted, the action and whether it
//! happened, what the robot observed, its diagnosis, what it believes, the plan of a new
//! activity, and the exogenous events. The JSON form is one object per step with at
//! least `step`, `actor`, `action`, `happened`, `observed`, `diagnosis` (and `plan` for
//! `start`), then one summary object.

use serde_json::{Value, json};
use std::fmt::Write as _;
use std::time::Duration;

/// Who acted at a step.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Actor {
    /// The robot.
    Agent,
    /// The robot's controller (`select`, `abandon`).
    Controller,
}

/// One line of the trace.
#[derive(Clone, Debug, PartialEq)]
pub struct TraceStep {
    /// The step.
    pub step: u32,
    /// Who acted.
    pub actor: Actor,
    /// The action (`start(1)`, `move(rob1,kitchen)`, `select(my_goal)`, `finish`).
    pub action: String,
    /// Whether the action happened (a physical action fails when it is impossible).
    pub happened: bool,
    /// What the robot observed at this step (before acting), `(fluent, value)`.
    pub observed: Vec<(String, bool)>,
    /// The diagnosis of this step's reasoning: unobserved exogenous actions assumed.
    pub diagnosis: Vec<(String, u32)>,
    /// The physical fluents the robot believes to hold at this step.
    pub beliefs: Vec<String>,
    /// For `start`: the activity's plan.
    pub plan: Vec<String>,
    /// The exogenous events that happened in the world at this step.
    pub events: Vec<String>,
    /// A remark (why the agent finished without an answer set).
    pub note: Option<String>,
    /// Grounding/solving measurements of the reasoning call.
    pub stats: Option<StepStats>,
}

/// How a run ended.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The agent performed `finish`.
    Finished,
    /// The loop reached `max_steps` first.
    OutOfSteps,
    /// The run stopped on an error (the trace of an [`Error::Stopped`]: the steps played
    /// before it).
    Stopped,
}

/// The trace of a whole run.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace {
    /// The scenario's name.
    pub name: String,
    /// Every step, in order.
    pub steps: Vec<TraceStep>,
    /// How the run ended.
    pub outcome: Outcome,
    /// The true state at the end.
    pub final_state: Vec<String>,
    /// Whether the goal holds in the final true state.
    pub goal_reached: bool,
}

impl Trace {
    /// The agent's actions in order.
    pub fn agent_actions(&self) -> Vec<String> {
        self.steps
            .iter()
            .filter(|s| s.actor == Actor::Agent)
            .map(|s| s.action.clone())
            .collect()
    }
}

/// Per-step measurements (`--stats`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StepStats {
    /// Time the call waited for the second thread (see [`Config`](crate::reasoner::Config)): for work begun
    /// before it (the session's first grounding, taking in the time step grounded
    /// ahead), and for the time step it grounds while this call solves.
    pub wait: Duration,
    /// Time the second thread spent on work for this call (not part of the call's
    /// latency but for the wait: it ran while the robot acted and observed, or while
    /// this call solved).
    pub ahead: Duration,
    /// Grounding time.
    pub ground: Duration,
    /// Solving time.
    pub solve: Duration,
    /// Ground atoms.
    pub atoms: u32,
    /// Ground rules.
    pub rules: usize,
}

impl StepStats {
    /// The step's reasoning latency: waiting, grounding and solving.
    pub fn latency(&self) -> Duration {
        self.wait + self.ground + self.solve
    }
}

fn literal(f: &str, v: bool) -> String {
    if v { f.to_string() } else { format!("-{f}") }
}

fn observed(s: &TraceStep) -> Vec<String> {
    s.observed.iter().map(|(f, v)| literal(f, *v)).collect()
}

fn diagnosis(s: &TraceStep) -> Vec<String> {
    s.diagnosis
        .iter()
        .map(|(a, i)| format!("{a}@{i}"))
        .collect()
}

/// The readable trace; `stats` adds per-step grounding/solving times and sizes.
pub fn text(trace: &Trace, stats: bool) -> String {
    let mut t = String::new();
    let _ = writeln!(t, "== {}", trace.name);
    for s in &trace.steps {
        let who = match s.actor {
            Actor::Agent => "agent",
            Actor::Controller => "controller",
        };
        let result = if s.happened {
            ""
        } else {
            "  (failed: it did not happen)"
        };
        let _ = writeln!(t, "step {:<2} {who:<10} {}{result}", s.step, s.action);
        let _ = writeln!(t, "        observed   {}", observed(s).join(" "));
        if s.actor == Actor::Agent {
            let d = diagnosis(s);
            let _ = writeln!(
                t,
                "        diagnosis  {}",
                if d.is_empty() {
                    "none".to_string()
                } else {
                    d.join(" ")
                }
            );
            let _ = writeln!(t, "        believes   {}", s.beliefs.join(" "));
        }
        if !s.plan.is_empty() {
            let _ = writeln!(t, "        plan       {}", s.plan.join(", "));
        }
        if !s.events.is_empty() {
            let _ = writeln!(t, "        events     {} (unobserved)", s.events.join(" "));
        }
        if let Some(n) = &s.note {
            let _ = writeln!(t, "        note       {n}");
        }
        if let (true, Some(st)) = (stats, &s.stats) {
            let _ = writeln!(
                t,
                "        stats      wait {:.2} ms, ground {:.2} ms, solve {:.2} ms, {} atoms, {} rules",
                st.wait.as_secs_f64() * 1e3,
                st.ground.as_secs_f64() * 1e3,
                st.solve.as_secs_f64() * 1e3,
                st.atoms,
                st.rules
            );
        }
    }
    let how = match trace.outcome {
        Outcome::Finished => "finished",
        Outcome::OutOfSteps => "stopped at max_steps",
        Outcome::Stopped => "stopped by an error",
    };
    let _ = writeln!(
        t,
        "result: {how} after {} steps; goal {}; actions: {}",
        trace.steps.last().map_or(0, |s| s.step),
        if trace.goal_reached {
            "reached"
        } else {
            "not reached"
        },
        trace.agent_actions().join(", ")
    );
    let _ = writeln!(t, "final state: {}", trace.final_state.join(" "));
    t
}

/// One JSON object per step, then the summary, each on its own line.
pub fn json_lines(trace: &Trace, stats: bool) -> String {
    let mut t = String::new();
    for s in &trace.steps {
        let mut o = serde_json::Map::new();
        o.insert("step".into(), json!(s.step));
        o.insert(
            "actor".into(),
            json!(if s.actor == Actor::Agent {
                "agent"
            } else {
                "controller"
            }),
        );
        o.insert("action".into(), json!(s.action));
        o.insert("happened".into(), json!(s.happened));
        o.insert("observed".into(), json!(observed(s)));
        o.insert("diagnosis".into(), json!(diagnosis(s)));
        if s.actor == Actor::Agent {
            o.insert("beliefs".into(), json!(s.beliefs));
        }
        if s.action.starts_with("start(") {
            o.insert("plan".into(), json!(s.plan));
        }
        o.insert("events".into(), json!(s.events));
        if let Some(n) = &s.note {
            o.insert("note".into(), json!(n));
        }
        if let (true, Some(st)) = (stats, &s.stats) {
            o.insert(
                "stats".into(),
                json!({
                    "wait_ms": st.wait.as_secs_f64() * 1e3,
                    "ground_ms": st.ground.as_secs_f64() * 1e3,
                    "solve_ms": st.solve.as_secs_f64() * 1e3,
                    "atoms": st.atoms,
                    "rules": st.rules,
                }),
            );
        }
        let _ = writeln!(t, "{}", Value::Object(o));
    }
    let summary = json!({
        "summary": {
            "scenario": trace.name,
            "outcome": match trace.outcome {
                Outcome::Finished => "finished",
                Outcome::OutOfSteps => "out of steps",
                Outcome::Stopped => "stopped by an error",
            },
            "actions": trace.agent_actions(),
            "goal_reached": trace.goal_reached,
            "final_state": trace.final_state,
        }
    });
    let _ = writeln!(t, "{summary}");
    t
}
