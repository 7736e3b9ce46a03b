//! The stepped agent against the control loop: a test that plays each built-in
//! scenario's world itself (sensing, reports, requests, exogenous events) and steps an
//! `Agent` through it gets the actions, diagnoses, beliefs and plans of
//! `control_loop::run`. Calls out of order are refused without changing the agent.

use aspire_agent::scenario::{Scenario, parse_scenario};
use aspire_agent::stepper::{Agent, Intention};
use aspire_agent::world::World;
use aspire_agent::{BUILTIN_SCENARIOS, Config, Error, Trace, domain, no_files, run_builtin};
use aspire_base::{Diagnostics, SourceMap};
use aspire_program::SymbolTable;
use std::path::Path;

fn scenario(i: usize) -> (Scenario, SourceMap) {
    let (name, text) = BUILTIN_SCENARIOS[i];
    let mut sources = SourceMap::new();
    let file = sources.add(name, text);
    let mut diags = Diagnostics::new();
    let s = parse_scenario(&sources, file, Path::new("domain/scenarios"), &mut diags);
    (s.expect("a built-in scenario parses"), sources)
}

/// Plays scenario `i`'s world and steps an agent through it, as the control loop does;
/// returns the agent's intentions.
fn stepped(i: usize, config: &Config) -> Vec<Intention> {
    let (s, mut sources) = scenario(i);
    let mut agent = Agent::from_scenario(&s, &mut sources, &no_files, config).expect("loads");
    // The world has knowledge of its own (the agent's is the agent's).
    let knowledge = domain::compile(&s, &mut sources, &no_files).expect("compiles");
    let holds = s.holds.iter().map(|h| h.text.clone());
    let mut world = World::new(&knowledge, holds).expect("a consistent world");
    let mut table = SymbolTable::new();
    let mut sense = |world: &World<'_>, agent: &mut Agent| {
        for (f, v) in world.sense(&mut table).expect("senses") {
            agent
                .observe(&table.to_string(f), v)
                .expect("a sensed fluent");
        }
    };
    let report = |agent: &mut Agent, k: u32| {
        for r in s.reports.iter().filter(|r| r.step == k) {
            agent
                .observe(&r.fluent.text, r.value)
                .expect("a reported fluent");
        }
    };
    let events = |k: u32| -> Vec<String> {
        let at = s.events.iter().filter(|e| e.step == k);
        at.map(|e| e.action.text.clone()).collect()
    };
    sense(&world, &mut agent);
    report(&mut agent, 0);
    agent
        .controller("select(my_goal)")
        .expect("the controller's action");
    let mut actions = vec!["select(my_goal)".to_string()];
    actions.extend(events(0));
    world.step(&actions).expect("a step of the world");
    let mut out = Vec::new();
    for k in 1..=s.max_steps {
        assert_eq!(agent.step(), k);
        sense(&world, &mut agent);
        report(&mut agent, k);
        if let Some(r) = s.requests.iter().find(|r| r.step == k) {
            agent.controller(&r.action.text).expect("a request");
            let mut actions = vec![r.action.text.clone()];
            actions.extend(events(k));
            world.step(&actions).expect("a step of the world");
            continue;
        }
        let next = agent.next_action().expect("reasons");
        let finished = next.finished;
        let mut actions = vec![next.action.clone()];
        out.push(next);
        if finished {
            break;
        }
        actions.extend(events(k));
        let t = world.step(&actions).expect("a step of the world");
        agent.record(t.happened[0]).expect("an attempt to record");
    }
    out
}

/// An agent step: step, action, diagnosis, beliefs, plan.
type AgentStep = (u32, String, Vec<(String, u32)>, Vec<String>, Vec<String>);

/// The agent's steps of a trace.
fn looped(trace: &Trace) -> Vec<AgentStep> {
    trace
        .steps
        .iter()
        .filter(|s| s.actor == aspire_agent::Actor::Agent)
        .map(|s| {
            let t = (s.step, s.action.clone(), s.diagnosis.clone());
            (t.0, t.1, t.2, s.beliefs.clone(), s.plan.clone())
        })
        .collect()
}

fn same_as_the_loop(config: &Config, scenarios: &[usize]) {
    for &i in scenarios {
        let trace = run_builtin(i, config).expect("the scenario runs");
        let steps: Vec<_> = stepped(i, config)
            .into_iter()
            .map(|n| (n.step, n.action, n.diagnosis, n.beliefs, n.plan))
            .collect();
        assert_eq!(steps, looped(&trace), "{}", BUILTIN_SCENARIOS[i].0);
    }
}

#[test]
fn stepping_the_six_scenarios_gives_the_loops_actions() {
    same_as_the_loop(&Config::default(), &[0, 1, 2, 3, 4, 5]);
}

#[test]
fn stepping_one_shot_gives_the_loops_actions() {
    same_as_the_loop(&Config::one_shot(), &[2, 4]);
}

#[test]
fn calls_out_of_order_are_refused_and_change_nothing() {
    let (name, text) = BUILTIN_SCENARIOS[0];
    let mut agent = Agent::from_scenario_text(name, text, &Config::default()).expect("loads");
    fn usage<T: std::fmt::Debug>(r: Result<T, Error>) -> String {
        match r {
            Err(Error::Usage(m)) => m,
            other => panic!("a usage error expected: {other:?}"),
        }
    }
    assert!(usage(agent.next_action()).contains("step 0 is the controller's"));
    assert!(usage(agent.record(true)).contains("no action was attempted"));
    assert!(usage(agent.observe("colour(rob1)", true)).contains("not a physical fluent"));
    assert!(usage(agent.controller("move(rob1,kitchen)")).contains("controller's actions"));
    assert!(matches!(
        agent.observe("loc(", true),
        Err(Error::NotGround { .. })
    ));
    assert_eq!(agent.step(), 0);
    agent.observe("loc(rob1,office)", true).expect("a fluent");
    agent.controller("select(my_goal)").expect("the goal");
    let next = agent.next_action().expect("reasons");
    assert_eq!(next.action, "start(1)");
    assert!(usage(agent.observe("loc(rob1,office)", true)).contains("record whether"));
    assert!(usage(agent.next_action()).contains("record whether"));
    agent.record(true).expect("recorded");
    assert_eq!(agent.step(), 2);
}
