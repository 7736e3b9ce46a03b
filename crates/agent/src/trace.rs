//! Rendering a [`Trace`]: a readable text form, and JSON lines.
//!
//! The text form gives, per step: the step and who acted, the action and whether it
//! happened, what the robot observed, its diagnosis, what it believes, the plan of a new
//! activity, and the exogenous events. The JSON form is one object per step with at
//! least `step`, `actor`, `action`, `happened`, `observed`, `diagnosis` (and `plan` for
//! `start`), then one summary object.

use crate::control_loop::{Actor, Outcome, Trace, TraceStep};
use serde_json::{Value, json};
use std::fmt::Write as _;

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
