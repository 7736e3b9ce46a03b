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

use crate::domain::Knowledge;
use crate::error::Error;
use crate::history::{Activity, History};
use crate::incremental::Incremental;
use crate::one_shot::OneShot;
use crate::reasoner::{Config, Reasoner};
use crate::scenario::Scenario;
use crate::terms;
use crate::trace::{Actor, Outcome, Trace, TraceStep};
use crate::triggers::Triggers;
use crate::world::World;
use aspire_program::{Symbol, SymbolRef};

/// Runs a scenario whose knowledge is compiled, with the default reasoner.
pub fn run(scenario: &Scenario, knowledge: &Knowledge) -> Result<Trace, Error> {
    run_with(scenario, knowledge, &Config::default())
}

/// Runs a scenario whose knowledge is compiled, with the reasoner `config` asks for.
pub fn run_with(
    scenario: &Scenario,
    knowledge: &Knowledge,
    config: &Config,
) -> Result<Trace, Error> {
    let mut reasoner = reasoner(knowledge, config);
    let mut history = History::default();
    let holds: Vec<String> = scenario
        .holds
        .iter()
        .map(|i| {
            let (f, _) = terms::fluent_literal(i, history.symbols_mut())?;
            Ok(history.text(f))
        })
        .collect::<Result<_, Error>>()?;
    let goal: Vec<(String, bool)> = scenario
        .goal
        .iter()
        .map(|i| {
            let (f, v) = terms::fluent_literal(i, history.symbols_mut())?;
            Ok((history.text(f), v))
        })
        .collect::<Result<_, Error>>()?;
    let mut world = World::new(knowledge, holds)?;
    let mut triggers = Triggers::new(scenario, knowledge);
    let mut steps = Vec::new();
    let mut at = 0;
    let played = play(
        scenario,
        knowledge,
        &mut *reasoner,
        &mut world,
        &mut triggers,
        &mut history,
        &mut steps,
        &mut at,
    );
    let final_state: Vec<String> = world.state().iter().cloned().collect();
    // A goal on a defined fluent is evaluated on the final state.
    let defined = if goal
        .iter()
        .any(|(f, _)| knowledge.defined_fluents.contains(f))
    {
        world.defined_now()
    } else {
        Ok(Default::default())
    };
    let (goal_reached, played) = match defined {
        Ok(defined) => (
            goal.iter()
                .all(|(f, v)| (world.state().contains(f) || defined.contains(f)) == *v),
            played,
        ),
        Err(e) => (false, played.and(Err(e))),
    };
    let trace = |steps, outcome| Trace {
        name: scenario.name.clone(),
        steps,
        outcome,
        final_state,
        goal_reached,
        warnings: Vec::new(),
    };
    match played {
        Ok(outcome) => Ok(trace(steps, outcome)),
        Err(error) => Err(Error::Stopped {
            step: at,
            trace: Box::new(trace(steps, Outcome::Stopped)),
            error: Box::new(error),
        }),
    }
}

/// Steps 0 to the end: sets `at` to the step being played, pushes each step played to
/// `steps`, and returns how the run ended.
#[expect(
    clippy::too_many_arguments,
    reason = "the loop's state, borrowed piece by piece so that run_with keeps the trace of a run that stops"
)]
fn play(
    scenario: &Scenario,
    knowledge: &Knowledge,
    reasoner: &mut dyn Reasoner,
    world: &mut World<'_>,
    triggers: &mut Triggers<'_>,
    history: &mut History,
    steps: &mut Vec<TraceStep>,
    at: &mut u32,
) -> Result<Outcome, Error> {
    // The scenario's exogenous events of step `k`, printed for the world.
    let events_at = |k: u32, history: &mut History| -> Result<Vec<String>, Error> {
        scenario
            .events
            .iter()
            .filter(|e| e.step == k)
            .map(|e| {
                let a = terms::action(&e.action, history.symbols_mut())?;
                Ok(history.text(a))
            })
            .collect()
    };

    // Step 0: the robot senses, is told, and the controller selects the goal.
    sense(world, history, 0)?;
    for t in &scenario.told {
        let (f, v) = terms::fluent_literal(t, history.symbols_mut())?;
        history.observe(f, v, 0);
    }
    record_reports(scenario, 0, history)?;
    let select = history
        .symbols_mut()
        .parse("select(my_goal)")
        .expect("a term");
    history.happened(select, true, 0);
    let events = events_at(0, history)?;
    let mut actions = vec![history.text(select)];
    actions.extend(events.iter().cloned());
    let (t, fired) = triggers.step(world, actions, None)?;
    let (mut events, impossible_events) = t.split_events(events);
    events.extend(fired);
    steps.push(TraceStep {
        step: 0,
        actor: Actor::Controller,
        action: history.text(select),
        happened: true,
        observed: observed_at(history, 0),
        diagnosis: Vec::new(),
        beliefs: Vec::new(),
        plan: Vec::new(),
        events,
        impossible_events,
        note: None,
        stats: None,
    });

    let mut outcome = Outcome::OutOfSteps;
    let finish = history.symbols_mut().parse("finish").expect("a term");
    let my_goal = history.symbols_mut().parse("my_goal").expect("a term");
    for k in 1..=scenario.max_steps {
        *at = k;
        sense(world, history, k)?;
        record_reports(scenario, k, history)?;
        let events = events_at(k, history)?;
        let observed = observed_at(history, k);
        if let Some(r) = scenario.requests.iter().find(|r| r.step == k) {
            let a = terms::action(&r.action, history.symbols_mut())?;
            history.happened(a, true, k);
            let mut actions = vec![history.text(a)];
            actions.extend(events.iter().cloned());
            let (t, fired) = triggers.step(world, actions, None)?;
            let (mut events, impossible_events) = t.split_events(events);
            events.extend(fired);
            steps.push(TraceStep {
                step: k,
                actor: Actor::Controller,
                action: history.text(a),
                happened: true,
                observed,
                diagnosis: Vec::new(),
                beliefs: Vec::new(),
                plan: Vec::new(),
                events,
                impossible_events,
                note: None,
                stats: None,
            });
            continue;
        }
        let d = reasoner.decide(knowledge, history, k, scenario.max_len)?;
        history.explanation = d.diagnosis.clone();
        let (action, note) = match d.intended {
            Some(a) => (a, None),
            None => (
                finish,
                Some("no consistent intention (no answer set): the agent stops".to_string()),
            ),
        };
        let texts = |v: &[Symbol]| v.iter().map(|&s| history.text(s)).collect::<Vec<_>>();
        let mut step = TraceStep {
            step: k,
            actor: Actor::Agent,
            action: history.text(action),
            happened: true,
            observed,
            diagnosis: d
                .diagnosis
                .iter()
                .map(|&(a, i)| (history.text(a), i))
                .collect(),
            beliefs: texts(&d.beliefs),
            plan: texts(&d.plan),
            events: Vec::new(),
            impossible_events: Vec::new(),
            note,
            stats: Some(d.stats.clone()),
        };
        history.attempt(action, k);
        if action == finish {
            history.happened(action, true, k);
            steps.push(step);
            outcome = Outcome::Finished;
            break;
        }
        let mut actions = vec![step.action.clone()];
        actions.extend(events.iter().cloned());
        let (t, fired) = triggers.step(world, actions, Some(&step.action))?;
        step.happened = t.happened[0];
        (step.events, step.impossible_events) = t.split_events(events);
        step.events.extend(fired);
        history.happened(action, step.happened, k);
        if let Some(name) = started_activity(history, action) {
            history.activities.push(Activity {
                name,
                plan: d.plan.clone(),
                goal: my_goal,
            });
        }
        steps.push(step);
    }
    Ok(outcome)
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

fn record_reports(scenario: &Scenario, k: u32, history: &mut History) -> Result<(), Error> {
    for r in scenario.reports.iter().filter(|r| r.step == k) {
        let (f, _) = terms::fluent_literal(&r.fluent, history.symbols_mut())?;
        history.observe(f, r.value, k);
    }
    Ok(())
}
