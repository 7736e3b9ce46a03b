//! The traditional planner: the baseline the intentional agent is measured against
//! in the trials of Gomez, Sridharan and Riley ("What do you really want to do?
//! Representing and Reasoning with Intentional Actions on a Robot", ICAPS PlanRob 2018).
//!
//! ```text
//! step 0:  the controller gives the goal; the robot senses the initial state
//! step k:  no plan? diagnose the history, then plan a shortest plan from the beliefs
//!          (`planner`); the goal believed to hold, or no plan: stop
//!          ─▶ attempt the plan's next action ─▶ observe what it touches
//!          ─▶ as expected: the beliefs are the plan's expectation; otherwise the
//!             action failed and the plan is dropped ─▶ k+1, until the plan ends
//! ```
//!
//! It is built from the same AL domain as the agent and the world. It has no goals of
//! its own and no activities: it never notices that its goal was reached or became
//! unreachable by its plan, it only checks that each action did what the plan expected.
//! After an action it observes the fluents the plan expected that action to change
//! (what the action touches, its direct and indirect effects), with their true values;
//! any other change of the world goes unseen. When an observation contradicts the
//! expectation the action failed: the next step explains the whole history
//! (unobserved exogenous actions, as few as possible) and plans again from the
//! explained state. When the plan ends as expected, it stops: that is its `finish`.
//! A controller's `abandon` ends the run the same way at the next step.
//!
//! The run's trace has the agent's shape ([`Trace`]): the controller's step 0, then one
//! step per action, the reasoning calls' measurements at the steps that planned (with
//! the number of calls), and a last `finish` step whose note says why it stopped.

pub mod planner;

use crate::domain::Knowledge;
use crate::error::Error;
use crate::scenario::Scenario;
use crate::terms;
use crate::trace::{Actor, Outcome, StepStats, Trace, TraceStep};
use crate::triggers::Triggers;
use crate::world::World;
use aspire_program::SymbolTable;
use planner::PlanHistory;
use std::collections::{BTreeSet, VecDeque};

/// Runs a scenario whose knowledge is compiled with the traditional planner.
pub fn run(scenario: &Scenario, knowledge: &Knowledge) -> Result<Trace, Error> {
    let mut symbols = SymbolTable::new();
    let mut literal = |i| -> Result<(String, bool), Error> {
        let (f, v) = terms::fluent_literal(i, &mut symbols)?;
        Ok((symbols.to_string(f), v))
    };
    let holds: Vec<String> = scenario
        .holds
        .iter()
        .map(|i| literal(i).map(|(f, _)| f))
        .collect::<Result<_, Error>>()?;
    let goal: Vec<(String, bool)> = scenario
        .goal
        .iter()
        .map(&mut literal)
        .collect::<Result<_, Error>>()?;
    let mut tp = Tp {
        scenario,
        knowledge,
        goal_rule: planner::goal_rule(&goal),
        goal: goal.clone(),
        world: World::new(knowledge, holds)?,
        triggers: Triggers::new(scenario, knowledge),
        symbols,
        history: PlanHistory::default(),
        beliefs: BTreeSet::new(),
        plan: VecDeque::new(),
        planned: false,
        failed: false,
        abandoned: false,
        steps: Vec::new(),
    };
    let mut at = 0;
    let played = tp.play(&mut at);
    let final_state: Vec<String> = tp.world.state().iter().cloned().collect();
    let goal_reached = goal.iter().all(|(f, v)| tp.world.state().contains(f) == *v);
    let trace = |steps, outcome| Trace {
        name: scenario.name.clone(),
        steps,
        outcome,
        final_state,
        goal_reached,
        goals: Vec::new(),
        warnings: Vec::new(),
    };
    match played {
        Ok(outcome) => Ok(trace(tp.steps, outcome)),
        Err(error) => Err(Error::Stopped {
            step: at,
            trace: Box::new(trace(tp.steps, Outcome::Stopped)),
            error: Box::new(error),
        }),
    }
}

/// The planner's state during a run.
struct Tp<'a> {
    scenario: &'a Scenario,
    knowledge: &'a Knowledge,
    goal_rule: String,
    /// The goal's literals.
    goal: Vec<(String, bool)>,
    world: World<'a>,
    triggers: Triggers<'a>,
    /// Interns the scenario's terms to print them as the world does.
    symbols: SymbolTable,
    history: PlanHistory,
    /// The believed state now (its true physical fluents).
    beliefs: BTreeSet<String>,
    /// The rest of the plan: each action with the state it is expected to lead to.
    plan: VecDeque<(String, BTreeSet<String>)>,
    /// Whether a plan was made.
    planned: bool,
    /// Whether the last action failed (its observations contradicted the plan).
    failed: bool,
    /// Whether the controller abandoned the goal.
    abandoned: bool,
    steps: Vec<TraceStep>,
}

impl Tp<'_> {
    fn events_at(&mut self, k: u32) -> Result<Vec<String>, Error> {
        let mut out = Vec::new();
        for e in self.scenario.events.iter().filter(|e| e.step == k) {
            let a = terms::action(&e.action, &mut self.symbols)?;
            out.push(self.symbols.to_string(a));
        }
        Ok(out)
    }

    fn observe(&mut self, f: String, v: bool, k: u32) {
        self.history.obs.push((f, v, k));
    }

    fn observed_at(&self, k: u32) -> Vec<(String, bool)> {
        let mut v: Vec<(String, bool)> = self
            .history
            .obs
            .iter()
            .filter(|o| o.2 == k)
            .map(|o| (o.0.clone(), o.1))
            .collect();
        v.sort();
        v.dedup();
        v
    }

    fn record_reports(&mut self, k: u32) -> Result<(), Error> {
        for r in self.scenario.reports.iter().filter(|r| r.step == k) {
            let (f, _) = terms::fluent_literal(&r.fluent, &mut self.symbols)?;
            let f = self.symbols.to_string(f);
            self.observe(f, r.value, k);
        }
        Ok(())
    }

    /// Steps 0 to the end; sets `at` to the step being played.
    fn play(&mut self, at: &mut u32) -> Result<Outcome, Error> {
        // Step 0: the robot senses and is told the initial state; the controller gives
        // the goal.
        let mut sensed = self.world.sense(&mut self.symbols)?;
        for (f, v) in sensed.drain(..) {
            let f = self.symbols.to_string(f);
            self.observe(f, v, 0);
        }
        for t in &self.scenario.told {
            let (f, v) = terms::fluent_literal(t, &mut self.symbols)?;
            let f = self.symbols.to_string(f);
            self.history.obs.push((f, v, 0));
        }
        self.record_reports(0)?;
        let select = "select(my_goal)".to_string();
        let mut step = TraceStep::bare(0, Actor::Controller, select.clone());
        step.observed = self.observed_at(0);
        let events = self.events_at(0)?;
        let mut actions = vec![select];
        actions.extend(events.iter().cloned());
        let (t, fired) = self.triggers.step(&mut self.world, actions, None)?;
        (step.events, step.impossible_events) = t.split_events(events);
        step.events.extend(fired);
        self.steps.push(step);

        for k in 1..=self.scenario.max_steps {
            *at = k;
            self.record_reports(k)?;
            let observed = self.observed_at(k);
            let events = self.events_at(k)?;
            if let Some(r) = self.scenario.requests.iter().find(|r| r.step == k) {
                let a = terms::action(&r.action, &mut self.symbols)?;
                let a = self.symbols.to_string(a);
                if a.starts_with("abandon(") {
                    // Nothing left to plan for: the run ends at the next step.
                    self.abandoned = true;
                    self.plan.clear();
                }
                let mut step = TraceStep::bare(k, Actor::Controller, a.clone());
                step.observed = observed;
                let mut actions = vec![a];
                actions.extend(events.iter().cloned());
                let (t, fired) = self.triggers.step(&mut self.world, actions, None)?;
                (step.events, step.impossible_events) = t.split_events(events);
                step.events.extend(fired);
                self.steps.push(step);
                continue;
            }
            let mut step = TraceStep::bare(k, Actor::Agent, String::new());
            step.observed = observed;
            if self.plan.is_empty() {
                let stop = if self.abandoned {
                    Some("the goal was abandoned: the planner stops")
                } else if self.planned && !self.failed {
                    Some("its plan is done: the planner stops")
                } else {
                    None
                };
                if let Some(why) = stop {
                    return Ok(self.finish(step, why, None));
                }
                let d = planner::diagnose(self.knowledge, &self.history, k)?;
                self.planned = true;
                self.failed = false;
                step.diagnosis = d.diagnosis.clone();
                if !d.found {
                    let why = "no consistent diagnosis (no answer set): the planner stops";
                    return Ok(self.finish(step, why, Some(d.stats)));
                }
                self.beliefs = d.beliefs.clone();
                // A goal of inertial fluents is checked on the beliefs without a call; one
                // with a defined fluent by planning (it finds the empty plan).
                let believed = |(f, v): &(String, bool)| {
                    if *v {
                        d.beliefs.contains(f)
                    } else {
                        d.disbeliefs.contains(f)
                    }
                };
                if self.goal.iter().all(believed) {
                    let why = "the goal holds in its beliefs: the planner stops";
                    return Ok(self.finish(step, why, Some(d.stats)));
                }
                let p = planner::plan(
                    self.knowledge,
                    &d,
                    &self.goal_rule,
                    self.scenario.max_len,
                    k,
                )?;
                let stats = StepStats {
                    ground: d.stats.ground + p.stats.ground,
                    solve: d.stats.solve + p.stats.solve,
                    calls: d.stats.calls + p.stats.calls,
                    ..p.stats
                };
                if !p.found {
                    let why = "no plan within max_len: the planner stops";
                    return Ok(self.finish(step, why, Some(stats)));
                }
                if p.plan.is_empty() {
                    let why = "the goal holds in its beliefs: the planner stops";
                    return Ok(self.finish(step, why, Some(stats)));
                }
                step.plan = p.plan.clone();
                step.stats = Some(stats);
                self.plan = p.plan.into_iter().zip(p.states).collect();
            }
            let (action, expected) = self.plan.pop_front().expect("a plan to follow");
            step.action = action.clone();
            step.beliefs = self.beliefs.iter().cloned().collect();
            self.history.attempts.push((action.clone(), k));
            let mut actions = vec![action.clone()];
            actions.extend(events.iter().cloned());
            let (t, fired) = self
                .triggers
                .step(&mut self.world, actions, Some(&action))?;
            step.happened = t.happened[0];
            (step.events, step.impossible_events) = t.split_events(events);
            step.events.extend(fired);
            // What the action touches: the fluents the plan expected it to change.
            let touched: Vec<String> = self
                .beliefs
                .symmetric_difference(&expected)
                .cloned()
                .collect();
            for f in touched {
                let v = self.world.state().contains(&f);
                self.failed |= v != expected.contains(&f);
                self.observe(f, v, k + 1);
            }
            if self.failed {
                self.plan.clear();
            } else {
                self.beliefs = expected;
            }
            self.steps.push(step);
        }
        Ok(Outcome::OutOfSteps)
    }

    /// Ends the run with a `finish` step at `step`, noting why.
    fn finish(&mut self, mut step: TraceStep, why: &str, stats: Option<StepStats>) -> Outcome {
        step.action = "finish".to_string();
        step.beliefs = self.beliefs.iter().cloned().collect();
        step.note = Some(why.to_string());
        step.stats = stats;
        self.steps.push(step);
        Outcome::Finished
    }
}
