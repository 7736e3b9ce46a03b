//! The trace of a run, and its rendering: a readable text form, and JSON lines.
//!
//! A [`Trace`] is what a run did, step by step ([`TraceStep`]): who acted, what the
//! robot observed and believed, its diagnosis and plans, the world's events, and what
//! each reasoning call measured ([`StepStats`]). It is plain data, so that the loop,
//! the reasoners and the errors that carry a partial trace all read it without reading
//! each other.
//!
//! The text form gives, per step: the step and who acted, the action and whether it
//! happened, what the robot observed before it acted, its diagnosis, what it believes,
//! the plan of a new activity, the exogenous events that happened, and those that could
//! not (their executability conditions failed in the world's state). Its legend is in
//! `aspire agent run --help` and docs/al.md.
//!
//! The JSON form ([`json_lines`]) is one object per line: a `start` record (the format's
//! name and version, the scenario, its warnings), one `step` record per step, and a
//! `summary`. Every record has `type` and `scenario`; every key of a record type is
//! always there (empty lists, `null`), and a diagnosis is a list of
//! `{"action": …, "step": …}` objects. docs/agent-json.md is the schema; a change to it
//! changes [`JSON_VERSION`].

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
    /// Nobody: the agent has no goal (its last one ended, the next one has not arrived
    /// or waits for a step without a scripted event); the world goes on.
    Idle,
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
    /// The scenario's exogenous events of this step that did not happen: their
    /// executability conditions failed in the world's state.
    pub impossible_events: Vec<String>,
    /// A remark (why the agent finished without an answer set).
    pub note: Option<String>,
    /// Grounding/solving measurements of the reasoning call.
    pub stats: Option<StepStats>,
}

impl TraceStep {
    /// A step with nothing but its step, actor and action (it happened; nothing
    /// observed, believed or planned), for the callers to fill in.
    pub(crate) fn bare(step: u32, actor: Actor, action: String) -> TraceStep {
        TraceStep {
            step,
            actor,
            action,
            happened: true,
            observed: Vec::new(),
            diagnosis: Vec::new(),
            beliefs: Vec::new(),
            plan: Vec::new(),
            events: Vec::new(),
            impossible_events: Vec::new(),
            note: None,
            stats: None,
        }
    }
}

/// A warning about a scenario or its domain (a law that holds for every value of a
/// variable, a fluent the agent does not know at step 0, …), rendered.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning {
    /// As the command line prints it: `file:line:col-col: warning: …` with the source
    /// lines and notes, and a blank line after.
    pub text: String,
    /// Its first line only.
    pub line: String,
}

/// How a run ended.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The agent performed `finish`.
    Finished,
    /// The loop reached `max_steps` first.
    OutOfSteps,
    /// The run stopped on an error (the trace of an
    /// [`Error::Stopped`](crate::Error::Stopped): the steps played before it).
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
    /// Whether the goal selected last holds in the final true state.
    pub goal_reached: bool,
    /// Every goal of the run in order of arrival (the scenario's first, then its goal
    /// requests): when it arrived, was selected and ended.
    pub goals: Vec<GoalRecord>,
    /// The warnings about the scenario and its domain.
    pub warnings: Vec<Warning>,
}

/// A goal of a run, and what became of it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GoalRecord {
    /// Its fluent literals, printed (`loc(book1,kitchen)`, `-locked(library)`).
    pub goal: Vec<String>,
    /// The step at which it arrived.
    pub requested: u32,
    /// The step at which the controller selected it.
    pub selected: Option<u32>,
    /// The step at which the agent finished it.
    pub ended: Option<u32>,
    /// Whether it held in the world when the agent finished it.
    pub reached: bool,
}

impl GoalRecord {
    /// A goal of literals `(fluent, value)` that arrived at `requested`.
    pub fn new(goal: &[(String, bool)], requested: u32) -> GoalRecord {
        GoalRecord {
            goal: goal.iter().map(|(f, v)| literal(f, *v)).collect(),
            requested,
            selected: None,
            ended: None,
            reached: false,
        }
    }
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
#[derive(Clone, Debug, PartialEq)]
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
    /// Solving time: building the solver, searching, proving the optimum.
    pub solve: Duration,
    /// The part of `solve` that built the solver (the incremental reasoner's, with the
    /// time step grounded ahead; zero where it is not measured apart, inside `search`).
    pub build: Duration,
    /// The part of `solve` spent finding the best model (after the build).
    pub search: Duration,
    /// The part of `solve` spent proving it optimal (after the last model).
    pub optimise: Duration,
    /// Ground atoms.
    pub atoms: u32,
    /// Ground rules.
    pub rules: usize,
    /// The engine calls the step made: one for the agent, several for a traditional
    /// planner that replans (a diagnosis, then plans on growing horizons). [default 1]
    pub calls: u32,
}

impl Default for StepStats {
    fn default() -> StepStats {
        StepStats {
            wait: Duration::ZERO,
            ahead: Duration::ZERO,
            ground: Duration::ZERO,
            solve: Duration::ZERO,
            build: Duration::ZERO,
            search: Duration::ZERO,
            optimise: Duration::ZERO,
            atoms: 0,
            rules: 0,
            calls: 1,
        }
    }
}

impl StepStats {
    /// The step's stats with `solve` split by `times` and the solver's `build` time.
    pub fn split(mut self, times: SolveTimes, build: Duration) -> StepStats {
        let build = build.min(times.search);
        self.build = build;
        self.search = times.search - build;
        self.optimise = times.optimise;
        self
    }

    /// The step's reasoning latency: waiting, grounding and solving.
    pub fn latency(&self) -> Duration {
        self.wait + self.ground + self.solve
    }
}

/// Where the time of a reasoning call's solve calls went: finding the best model, and
/// proving it optimal (the rest of the call after its last model, and the whole of a
/// second call that keeps the held explanation).
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct SolveTimes {
    /// From the start of the first call to its last model.
    pub search: Duration,
    /// The rest.
    pub optimise: Duration,
}

fn literal(f: &str, v: bool) -> String {
    if v { f.to_string() } else { format!("-{f}") }
}

fn observed(s: &TraceStep) -> Vec<String> {
    s.observed.iter().map(|(f, v)| literal(f, *v)).collect()
}

fn diagnosis_text(s: &TraceStep) -> Vec<String> {
    s.diagnosis
        .iter()
        .map(|(a, i)| format!("{a}@{i}"))
        .collect()
}

/// The readable trace; `stats` adds per-step grounding/solving times and sizes.
pub fn text(trace: &Trace, stats: bool) -> String {
    let mut t = text_header(&trace.name);
    for s in &trace.steps {
        t.push_str(&text_step(s, stats));
    }
    t.push_str(&text_summary(trace));
    t
}

/// The first line of a readable trace.
pub fn text_header(name: &str) -> String {
    format!("== {name}\n")
}

/// The lines of one step of a readable trace (see [`text`]).
pub fn text_step(s: &TraceStep, stats: bool) -> String {
    let mut t = String::new();
    let who = match s.actor {
        Actor::Agent => "agent",
        Actor::Controller => "controller",
        Actor::Idle => "idle",
    };
    let result = if s.happened {
        ""
    } else {
        "  (failed: it did not happen)"
    };
    let _ = writeln!(t, "step {:<2} {who:<10} {}{result}", s.step, s.action);
    if s.actor != Actor::Idle {
        let _ = writeln!(t, "        observed   {}", observed(s).join(" "));
    }
    if s.actor == Actor::Agent {
        let d = diagnosis_text(s);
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
    if !s.impossible_events.is_empty() {
        let _ = writeln!(
            t,
            "        impossible {} (not executable in the world's state: it did not happen)",
            s.impossible_events.join(" ")
        );
    }
    if let Some(n) = &s.note {
        let _ = writeln!(t, "        note       {n}");
    }
    if let (true, Some(st)) = (stats, &s.stats) {
        let ms = |d: Duration| d.as_secs_f64() * 1e3;
        let _ = writeln!(
            t,
            "        stats      wait {:.2} ms, ground {:.2} ms, solve {:.2} ms (build {:.2}, search {:.2}, optimise {:.2}), {} atoms, {} rules",
            ms(st.wait),
            ms(st.ground),
            ms(st.solve),
            ms(st.build),
            ms(st.search),
            ms(st.optimise),
            st.atoms,
            st.rules
        );
    }
    t
}

/// The closing lines of a readable trace: how the run ended, the goals of a run with
/// goal requests, the final state.
pub fn text_summary(trace: &Trace) -> String {
    let mut t = String::new();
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
    if trace.goals.len() > 1 {
        let _ = writeln!(t, "goals: {}", goals_text(&trace.goals));
    }
    let _ = writeln!(t, "final state: {}", trace.final_state.join(" "));
    t
}

/// The goals of a run counted: how many arrived, were selected, ended, were reached.
pub fn goals_text(goals: &[GoalRecord]) -> String {
    let selected = goals.iter().filter(|g| g.selected.is_some()).count();
    let ended = goals.iter().filter(|g| g.ended.is_some()).count();
    let reached = goals.iter().filter(|g| g.reached).count();
    format!(
        "{} requested, {selected} selected, {ended} ended, {reached} reached",
        goals.len()
    )
}

/// The name of the JSON lines format, in its `start` record.
pub const JSON_FORMAT: &str = "aspire-agent-trace";

/// The version of the JSON lines format (docs/agent-json.md).
pub const JSON_VERSION: u32 = 1;

/// The name of an actor in the JSON lines.
fn actor(a: Actor) -> &'static str {
    match a {
        Actor::Agent => "agent",
        Actor::Controller => "controller",
        Actor::Idle => "idle",
    }
}

/// The JSON lines of a trace: the `start` record, one `step` record per step, the
/// `summary`; `stats` adds the measurements of each reasoning step (`null` otherwise).
pub fn json_lines(trace: &Trace, stats: bool) -> String {
    let mut t = String::new();
    let mut line = |v: Value| {
        let _ = writeln!(t, "{v}");
    };
    let warnings: Vec<&str> = trace.warnings.iter().map(|w| w.line.as_str()).collect();
    line(json!({
        "type": "start",
        "format": JSON_FORMAT,
        "version": JSON_VERSION,
        "scenario": trace.name,
        "warnings": warnings,
    }));
    for s in &trace.steps {
        let diagnosis: Vec<Value> = s
            .diagnosis
            .iter()
            .map(|(a, i)| json!({"action": a, "step": i}))
            .collect();
        let st = match (stats, &s.stats) {
            (true, Some(st)) => json!({
                "wait_ms": st.wait.as_secs_f64() * 1e3,
                "ground_ms": st.ground.as_secs_f64() * 1e3,
                "solve_ms": st.solve.as_secs_f64() * 1e3,
                "build_ms": st.build.as_secs_f64() * 1e3,
                "search_ms": st.search.as_secs_f64() * 1e3,
                "optimise_ms": st.optimise.as_secs_f64() * 1e3,
                "atoms": st.atoms,
                "rules": st.rules,
            }),
            _ => Value::Null,
        };
        line(json!({
            "type": "step",
            "scenario": trace.name,
            "step": s.step,
            "actor": actor(s.actor),
            "action": s.action,
            "happened": s.happened,
            "observed": observed(s),
            "diagnosis": diagnosis,
            "beliefs": s.beliefs,
            "plan": s.plan,
            "events": s.events,
            "impossible_events": s.impossible_events,
            "note": s.note,
            "stats": st,
        }));
    }
    // A run with goal requests: one record per goal, before the summary.
    if trace.goals.len() > 1 {
        for g in &trace.goals {
            line(json!({
                "type": "goal",
                "scenario": trace.name,
                "goal": g.goal,
                "requested": g.requested,
                "selected": g.selected,
                "ended": g.ended,
                "reached": g.reached,
            }));
        }
    }
    line(json!({
        "type": "summary",
        "scenario": trace.name,
        "outcome": match trace.outcome {
            Outcome::Finished => "finished",
            Outcome::OutOfSteps => "out of steps",
            Outcome::Stopped => "stopped by an error",
        },
        "steps": trace.steps.last().map_or(0, |s| s.step),
        "actions": trace.agent_actions(),
        "goal_reached": trace.goal_reached,
        "final_state": trace.final_state,
    }));
    t
}
