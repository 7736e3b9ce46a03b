//! The AIA control loop (§2 of the seed): observe, interpret, intend, attempt, record.
//!
//! ```text
//! step 0:  the controller selects my_goal; the robot senses the initial state
//! step k:  observe (sensors, reports) ─▶ a controller request? record it, no agent action
//!          otherwise reason (diagnosis + intended action) ─▶ attempt it in the world
//!          ─▶ record attempt and whether it happened ─▶ k+1, until `finish`
//! ```
//!
//! Exogenous events of the scenario happen in the world concurrently with the agent's
//! step-k action and are never recorded in the history: the agent must explain them.
//! An event whose executability conditions fail in the world's state does not happen;
//! the trace lists it apart ([`TraceStep::impossible_events`]).
//! When their effects clash with the agent's action, they win and the agent's action
//! fails ([`World::step`]). An error after the loop started stops the run with the
//! trace of the steps before ([`Error::Stopped`]).
//!
//! Two situations the six scenarios never reach (NOTES.md, "Gaps") make the AIA program
//! inconsistent: abandoning a goal before any activity exists, and selecting a goal that
//! already holds. An intentional agent with nothing consistent to do should stop, not
//! fail: when a reasoning call has no answer set, the agent finishes, and the trace says
//! why.
//!
//! A run may serve many goals (`[[request]]` items with `goal`). The controller keeps
//! them in a queue in order of arrival (the scenario's `[agent] goal` first, at step 0;
//! requests of the same step in file order) and selects the next one when the current
//! one has ended, that is when the agent performed `finish` (the goal was reached,
//! abandoned or found futile, or the agent had no consistent intention). Each goal is
//! an episode of its own ([`crate::fold`]): the history of the goal that ended is
//! folded into the agent's beliefs, and the next episode's step 0 is the controller's
//! `select(my_goal)` at the step after the finish. A request that arrives while the
//! agent is idle (the queue empty, the last goal ended) is selected at its own step,
//! and the agent acts from the next step on: the way the scenario's goal is selected at
//! step 0 and the agent acts from step 1. A step at which the agent is idle is in the
//! trace as an `idle` step (`wait`), with the world's events. The controller does not
//! select at a step with a scripted event (rule 30 would rule the event out); it
//! selects at the next step without one. A controller action (`abandon(my_goal)`) at a
//! step at which the agent is idle has no goal to act on: it is dropped, and the idle
//! step's note says so. The run ends when a goal ends and no request is queued or still
//! to come (the trace's outcome is `finished`), or at `max_steps`.
//!
//! A run without goal requests is one episode, as the paper's scenarios are: it ends
//! at the agent's `finish`, the world does not move at that step, and nothing is folded.

use crate::domain::Knowledge;
use crate::error::Error;
use crate::fold::{self, Episode};
use crate::history::{Activity, History};
use crate::incremental::Incremental;
use crate::one_shot::OneShot;
use crate::reasoner::{Config, Reasoner};
use crate::scenario::{Item, Scenario};
use crate::terms;
use crate::trace::{Actor, GoalRecord, Outcome, Trace, TraceStep};
use crate::triggers::Triggers;
use crate::world::World;
use aspire_program::{Symbol, SymbolRef, SymbolTable};
use std::collections::{BTreeMap, VecDeque};

/// The minds compiled for the goals of a scenario's requests, by [`goal_key`]
/// (`crate::run` compiles them; the scenario's own goal's mind is the run's knowledge).
pub type Minds = BTreeMap<Vec<String>, Knowledge>;

/// The key of a goal in [`Minds`]: its items as written.
pub fn goal_key(goal: &[Item]) -> Vec<String> {
    goal.iter().map(|i| i.text.clone()).collect()
}

/// Runs a scenario whose knowledge is compiled, with the default reasoner.
pub fn run(scenario: &Scenario, knowledge: &Knowledge) -> Result<Trace, Error> {
    run_with(scenario, knowledge, &Config::default())
}

/// Runs a scenario whose knowledge is compiled, with the reasoner `config` asks for.
/// A scenario with goal requests needs their minds: see [`run_streaming`].
pub fn run_with(
    scenario: &Scenario,
    knowledge: &Knowledge,
    config: &Config,
) -> Result<Trace, Error> {
    run_streaming(
        scenario,
        knowledge,
        &Minds::new(),
        config,
        &mut |_| {},
        true,
    )
}

/// Runs a scenario whose knowledge is compiled (`minds` the minds of its goal
/// requests), with the reasoner `config` asks for. `on_step` sees each step as it is
/// played; with `keep` false the trace keeps no steps, so that a long run's memory does
/// not grow with its length.
pub fn run_streaming(
    scenario: &Scenario,
    knowledge: &Knowledge,
    minds: &Minds,
    config: &Config,
    on_step: &mut dyn FnMut(&TraceStep),
    keep: bool,
) -> Result<Trace, Error> {
    let mut table = SymbolTable::new();
    let literals = |items: &[Item], table: &mut SymbolTable| {
        items
            .iter()
            .map(|i| {
                let (f, v) = terms::fluent_literal(i, table)?;
                Ok((table.to_string(f), v))
            })
            .collect::<Result<Vec<(String, bool)>, Error>>()
    };
    let holds: Vec<String> = literals(&scenario.holds, &mut table)?
        .into_iter()
        .map(|(f, _)| f)
        .collect();
    // The goals in order of arrival: the scenario's at step 0, then the requests by
    // step (a stable sort: file order within a step).
    let mut requests: Vec<_> = scenario.goals.iter().collect();
    requests.sort_by_key(|r| r.step);
    let mut goals = vec![literals(&scenario.goal, &mut table)?];
    let mut mind_of = vec![knowledge];
    let mut records = vec![GoalRecord::new(&goals[0], 0)];
    for r in &requests {
        let goal = literals(&r.goal, &mut table)?;
        let key = goal_key(&r.goal);
        let mind = minds.get(&key).ok_or_else(|| {
            Error::Usage(format!(
                "the mind of the requested goal {} is not compiled (run the scenario with `aspire_agent::run_text`)",
                key.join(", ")
            ))
        })?;
        records.push(GoalRecord::new(&goal, r.step));
        goals.push(goal);
        mind_of.push(mind);
    }
    let mut run = Run {
        scenario,
        config,
        world: World::new(knowledge, holds)?,
        triggers: Triggers::new(scenario, knowledge),
        table,
        mind_of,
        goals,
        records,
        next_arrival: 1,
        queue: VecDeque::new(),
        episode: None,
        current: 0,
        folded: None,
        steps: Vec::new(),
        keep,
        on_step,
        at: 0,
    };
    let played = run.play();
    let final_state: Vec<String> = run.world.state().iter().cloned().collect();
    let (goal_reached, played) = match run.goal_holds(run.current) {
        Ok(reached) => (reached, played),
        Err(e) => (false, played.and(Err(e))),
    };
    let trace = |steps, outcome| Trace {
        name: scenario.name.clone(),
        steps,
        outcome,
        final_state,
        goal_reached,
        goals: std::mem::take(&mut run.records),
        warnings: Vec::new(),
    };
    match played {
        Ok(outcome) => Ok(trace(std::mem::take(&mut run.steps), outcome)),
        Err(error) => Err(Error::Stopped {
            step: run.at,
            trace: Box::new(trace(std::mem::take(&mut run.steps), Outcome::Stopped)),
            error: Box::new(error),
        }),
    }
}

/// The state of a run between its steps.
struct Run<'a> {
    scenario: &'a Scenario,
    config: &'a Config,
    world: World<'a>,
    triggers: Triggers<'a>,
    /// The run's table, for the scenario's terms printed.
    table: SymbolTable,
    /// The mind of each goal, in order of arrival (the scenario's goal first).
    mind_of: Vec<&'a Knowledge>,
    /// Each goal's fluent literals, printed.
    goals: Vec<Vec<(String, bool)>>,
    records: Vec<GoalRecord>,
    /// The first goal (by index) that has not arrived yet.
    next_arrival: usize,
    /// The goals that arrived and wait for the controller, in order of arrival.
    queue: VecDeque<usize>,
    /// The episode of the goal being pursued; `None` while the agent is idle.
    episode: Option<Episode<'a>>,
    /// The goal selected last.
    current: usize,
    /// The beliefs the next episode starts from; `None` before the first.
    folded: Option<Vec<String>>,
    steps: Vec<TraceStep>,
    keep: bool,
    on_step: &'a mut dyn FnMut(&TraceStep),
    /// The step being played.
    at: u32,
}

/// How an agent's step ended.
#[derive(PartialEq, Eq)]
enum Ended {
    /// The episode goes on.
    Step,
    /// The goal ended; the run goes on.
    Goal,
    /// The goal ended, and nothing is left to do.
    Run,
}

impl Run<'_> {
    /// Steps 0 to the end; returns how the run ended.
    fn play(&mut self) -> Result<Outcome, Error> {
        for k in 0..=self.scenario.max_steps {
            self.at = k;
            while self.next_arrival < self.records.len()
                && self.records[self.next_arrival].requested <= k
            {
                self.queue.push_back(self.next_arrival);
                self.next_arrival += 1;
            }
            if k == 0 {
                self.queue.push_front(0);
            }
            let events = self.events_at(k)?;
            if self.episode.is_some() {
                if self.agent_step(k, events)? == Ended::Run {
                    return Ok(Outcome::Finished);
                }
            } else if !self.queue.is_empty() && events.is_empty() {
                self.select(k)?;
            } else {
                self.idle(k, events)?;
            }
        }
        Ok(Outcome::OutOfSteps)
    }

    fn emit(&mut self, step: TraceStep) {
        (self.on_step)(&step);
        if self.keep {
            self.steps.push(step);
        }
    }

    /// The scenario's exogenous events of step `k`, printed for the world.
    fn events_at(&mut self, k: u32) -> Result<Vec<String>, Error> {
        let table = &mut self.table;
        self.scenario
            .events
            .iter()
            .filter(|e| e.step == k)
            .map(|e| {
                let a = terms::action(&e.action, table)?;
                Ok(table.to_string(a))
            })
            .collect()
    }

    /// Whether goal `g` holds in the world's state (a goal on a defined fluent is
    /// evaluated on the state's defined fluents).
    fn goal_holds(&self, g: usize) -> Result<bool, Error> {
        let goal = &self.goals[g];
        let knowledge = self.mind_of[g];
        let defined = if goal
            .iter()
            .any(|(f, _)| knowledge.defined_fluents.contains(f))
        {
            self.world.defined_now()?
        } else {
            Default::default()
        };
        let state = self.world.state();
        Ok(goal
            .iter()
            .all(|(f, v)| (state.contains(f) || defined.contains(f)) == *v))
    }

    /// Step `k` of the controller: it selects the next goal, which starts an episode
    /// (its step 0). The robot senses, is told (the scenario's `told` at step 0, the
    /// folded beliefs later), and the controller selects `my_goal`.
    fn select(&mut self, k: u32) -> Result<(), Error> {
        let g = self.queue.pop_front().expect("a goal is queued");
        let knowledge = self.mind_of[g];
        let mut ep = Episode::new(knowledge, reasoner(knowledge, self.config), k, g);
        let history = &mut ep.history;
        sense(&self.world, history, 0)?;
        if self.folded.is_none() {
            for t in &self.scenario.told {
                let (f, v) = terms::fluent_literal(t, history.symbols_mut())?;
                history.observe(f, v, 0);
            }
        }
        record_reports(self.scenario, k, 0, history)?;
        let observed = observed_at(history, 0);
        if let Some(beliefs) = &self.folded {
            fold::tell_beliefs(history, &knowledge.fluents, beliefs);
        }
        let select = history
            .symbols_mut()
            .parse("select(my_goal)")
            .expect("a term");
        history.happened(select, true, 0);
        let (t, fired) = self
            .triggers
            .step(&mut self.world, vec![history.text(select)], None)?;
        let (mut events, impossible_events) = t.split_events(Vec::new());
        events.extend(fired);
        let step = TraceStep {
            observed,
            events,
            impossible_events,
            ..TraceStep::bare(k, Actor::Controller, history.text(select))
        };
        self.records[g].selected = Some(k);
        self.current = g;
        self.episode = Some(ep);
        self.emit(step);
        Ok(())
    }

    /// Step `k` without a goal: the world goes on with the step's scripted events.
    fn idle(&mut self, k: u32, events: Vec<String>) -> Result<(), Error> {
        let note = if let Some(r) = self.scenario.requests.iter().find(|r| r.step == k) {
            Some(format!(
                "the controller's {} is dropped: the agent has no goal",
                r.action.text
            ))
        } else if !self.queue.is_empty() {
            Some(
                "a goal waits: the controller selects it at the next step without a scripted event"
                    .to_string(),
            )
        } else {
            None
        };
        // The step's first action is the agent's or the controller's; an idle step has
        // none, and the empty name is no action of any domain.
        let mut actions = vec![String::new()];
        actions.extend(events.iter().cloned());
        let (t, fired) = self.triggers.step(&mut self.world, actions, None)?;
        let (mut happened, impossible_events) = t.split_events(events);
        happened.extend(fired);
        self.emit(TraceStep {
            events: happened,
            impossible_events,
            note,
            ..TraceStep::bare(k, Actor::Idle, "wait".to_string())
        });
        Ok(())
    }

    /// Step `k` of an episode: a controller request, or the agent reasons and acts.
    fn agent_step(&mut self, k: u32, events: Vec<String>) -> Result<Ended, Error> {
        let scenario = self.scenario;
        let ep = self.episode.as_mut().expect("an episode");
        let r = ep.step_of(k);
        let offset = ep.offset;
        let history = &mut ep.history;
        sense(&self.world, history, r)?;
        record_reports(scenario, k, r, history)?;
        let observed = observed_at(history, r);
        if let Some(q) = scenario.requests.iter().find(|q| q.step == k) {
            let a = terms::action(&q.action, history.symbols_mut())?;
            history.happened(a, true, r);
            let mut actions = vec![history.text(a)];
            actions.extend(events.iter().cloned());
            let (t, fired) = self.triggers.step(&mut self.world, actions, None)?;
            let (mut events, impossible_events) = t.split_events(events);
            events.extend(fired);
            let step = TraceStep {
                observed,
                events,
                impossible_events,
                ..TraceStep::bare(k, Actor::Controller, history.text(a))
            };
            self.emit(step);
            return Ok(Ended::Step);
        }
        let d = ep
            .reasoner
            .decide(ep.knowledge, &mut ep.history, r, scenario.max_len)?;
        let history = &mut ep.history;
        history.explanation = d.diagnosis.clone();
        let (action, note) = match d.intended {
            Some(a) => (a, None),
            None => (
                ep.finish,
                Some("no consistent intention (no answer set): the agent stops".to_string()),
            ),
        };
        let texts = |v: &[Symbol]| v.iter().map(|&s| history.text(s)).collect::<Vec<_>>();
        let beliefs = texts(&d.beliefs);
        let mut step = TraceStep {
            step: k,
            actor: Actor::Agent,
            action: history.text(action),
            happened: true,
            observed,
            diagnosis: d
                .diagnosis
                .iter()
                .map(|&(a, i)| (history.text(a), i + offset))
                .collect(),
            beliefs: beliefs.clone(),
            plan: texts(&d.plan),
            events: Vec::new(),
            impossible_events: Vec::new(),
            note,
            stats: Some(d.stats.clone()),
        };
        if d.intended.is_some() {
            ep.beliefs = beliefs;
        }
        history.attempt(action, r);
        if action == ep.finish {
            history.happened(action, true, r);
            let g = ep.goal;
            let folded = std::mem::take(&mut ep.beliefs);
            self.records[g].ended = Some(k);
            self.records[g].reached = self.goal_holds(g)?;
            if self.queue.is_empty() && self.next_arrival == self.records.len() {
                self.emit(step);
                return Ok(Ended::Run);
            }
            // The run goes on: the world does not wait for the next goal, the step's
            // events happen with the agent's finish.
            let mut actions = vec![step.action.clone()];
            actions.extend(events.iter().cloned());
            let (t, fired) = self.triggers.step(&mut self.world, actions, None)?;
            (step.events, step.impossible_events) = t.split_events(events);
            step.events.extend(fired);
            self.folded = Some(folded);
            self.episode = None;
            self.emit(step);
            return Ok(Ended::Goal);
        }
        let mut actions = vec![step.action.clone()];
        actions.extend(events.iter().cloned());
        let (t, fired) = self
            .triggers
            .step(&mut self.world, actions, Some(&step.action))?;
        step.happened = t.happened[0];
        (step.events, step.impossible_events) = t.split_events(events);
        step.events.extend(fired);
        history.happened(action, step.happened, r);
        if let Some(name) = started_activity(history, action) {
            history.activities.push(Activity {
                name,
                plan: d.plan.clone(),
                goal: ep.my_goal,
            });
        }
        self.emit(step);
        Ok(Ended::Step)
    }
}

/// The reasoner `config` asks for: incremental when it says so and the mind splits into
/// parts, one-shot otherwise.
fn reasoner(knowledge: &Knowledge, config: &Config) -> Box<dyn Reasoner> {
    if config.incremental
        && let Ok(r) = Incremental::new(knowledge, config.clone())
    {
        return Box::new(r);
    }
    Box::new(OneShot)
}

/// Records what the robot senses at step `k`.
fn sense(world: &World<'_>, history: &mut History, k: u32) -> Result<(), Error> {
    for (f, v) in world.sense(history.symbols_mut())? {
        history.observe(f, v, k);
    }
    Ok(())
}

/// The observations of step `k`, printed.
fn observed_at(history: &History, k: u32) -> Vec<(String, bool)> {
    history
        .observed_at(k)
        .into_iter()
        .map(|(f, v)| (history.text(f), v))
        .collect()
}

/// The name `N` of `start(N)`.
pub(crate) fn started_activity(history: &History, action: Symbol) -> Option<u32> {
    let t = history.symbols();
    match t.get(action) {
        SymbolRef::Fun {
            name,
            args: &[n],
            negative: false,
        } if t.str(name) == "start" => n.as_int().and_then(|n| u32::try_from(n).ok()),
        _ => None,
    }
}

/// Records the scenario's reports of (absolute) step `k` at the episode's step `r`.
fn record_reports(scenario: &Scenario, k: u32, r: u32, history: &mut History) -> Result<(), Error> {
    for report in scenario.reports.iter().filter(|x| x.step == k) {
        let (f, _) = terms::fluent_literal(&report.fluent, history.symbols_mut())?;
        history.observe(f, report.value, r);
    }
    Ok(())
}
