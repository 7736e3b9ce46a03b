//! The traditional planner on the seed's scenarios: it plans the same first plan as the
//! intentional agent, observes only what its actions touch, replans only when an action
//! fails, and stops at the end of its plan, so it misses what the agent notices.

use aspire_agent::{Actor, Config, Controller, Outcome, Trace, run_builtin, run_text};
use std::path::Path;

fn tp() -> Config {
    Config {
        controller: Some(Controller::Tp),
        ..Config::default()
    }
}

fn run(i: usize) -> Trace {
    run_builtin(i, &tp()).unwrap_or_else(|e| panic!("scenario {} failed: {e}", i + 1))
}

fn physical(t: &Trace) -> Vec<String> {
    t.agent_actions()
        .into_iter()
        .filter(|a| a != "finish" && !a.starts_with("start(") && !a.starts_with("stop("))
        .collect()
}

/// The steps that reasoned.
fn calls(t: &Trace) -> usize {
    t.steps.iter().filter(|s| s.stats.is_some()).count()
}

#[test]
fn planning_makes_the_agents_plan_once() {
    let t = run(0);
    let ati = run_builtin(0, &Config::default()).unwrap();
    assert_eq!(physical(&t), physical(&ati));
    assert_eq!(t.steps[1].plan, ati.steps[1].plan);
    assert_eq!(calls(&t), 1);
    // A diagnosis, then the horizons 3 (too short for the 4 actions) and 6.
    assert_eq!(t.steps[1].stats.as_ref().unwrap().calls, 3);
    assert_eq!(t.outcome, Outcome::Finished);
    assert!(t.goal_reached);
    // After the first move it observes where it is, nothing else.
    let obs: Vec<(String, bool)> = t.steps[2].observed.clone();
    assert_eq!(
        obs,
        [
            ("loc(rob1,kitchen)".to_string(), true),
            ("loc(rob1,office)".to_string(), false)
        ]
    );
    assert_eq!(t.steps.last().unwrap().action, "finish");
}

#[test]
fn a_failed_move_is_diagnosed_and_replanned() {
    // Scenario 5: the library is locked behind the robot; its move out fails.
    let t = run(4);
    let failed = t
        .steps
        .iter()
        .find(|s| !s.happened)
        .expect("a failed action");
    assert_eq!(failed.action, "move(rob1,kitchen)");
    let replanned = t.steps.iter().find(|s| s.step == failed.step + 1).unwrap();
    assert_eq!(replanned.diagnosis, [("exo_lock(library)".to_string(), 2)]);
    assert_eq!(
        replanned.plan,
        ["unlock(rob1,library)", "move(rob1,kitchen)"]
    );
    assert_eq!(calls(&t), 2);
    assert!(t.goal_reached);
}

#[test]
fn it_stops_at_the_end_of_its_plan_without_the_goal() {
    // Scenario 6: book2 leaves the library while the robot carries book1 there; the
    // planner never looks for book2 and stops, the agent fetches it.
    let t = run(5);
    assert_eq!(physical(&t), ["pickup(rob1,book1)", "move(rob1,library)"]);
    assert!(!t.goal_reached);
    assert!(run_builtin(5, &Config::default()).unwrap().goal_reached);
}

#[test]
fn an_abandon_ends_the_run() {
    let t = run(3);
    let abandon = t
        .steps
        .iter()
        .position(|s| s.actor == Actor::Controller && s.action == "abandon(my_goal)")
        .unwrap();
    assert_eq!(t.steps[abandon + 1].action, "finish");
    assert_eq!(t.steps.len(), abandon + 2);
}

#[test]
fn the_scenario_names_its_controller() {
    let (_, text) = aspire_agent::BUILTIN_SCENARIOS[0];
    let text = format!("controller = \"tp\"\n{text}");
    let read = |p: &Path| std::fs::read(p);
    let t = run_text("s.toml", &text, Path::new("."), &read, &Config::default()).unwrap();
    assert_eq!(
        t.steps,
        run(0)
            .steps
            .iter()
            .map(|s| {
                let mut s = s.clone();
                // Times differ from run to run.
                s.stats = t.steps[s.step as usize].stats.clone();
                s
            })
            .collect::<Vec<_>>()
    );
}

#[test]
fn what_it_was_not_told_stays_unknown() {
    // Nobody tells the planner whether the library is locked, and its sensors do not
    // see locks: it must not take the lock for open (the goal) but unlock it.
    let text = r#"name = "unknown lock"
domain = "robot"
controller = "tp"
[world]
holds = ["loc(rob1,kitchen)", "loc(book1,office)", "loc(book2,office)", "locked(library)"]
[agent]
goal = ["-locked(library)"]
"#;
    let read = |p: &Path| std::fs::read(p);
    let t = run_text("s.toml", text, Path::new("."), &read, &Config::default()).unwrap();
    assert_eq!(t.steps[1].plan, ["unlock(rob1,library)"]);
    assert!(t.steps[1].beliefs.iter().all(|f| f != "locked(library)"));
    assert!(t.goal_reached);
    assert!(
        t.warnings
            .iter()
            .any(|w| w.line.contains("locked(library)")),
        "the fluent unknown at step 0 is warned about: {:?}",
        t.warnings
    );
}
