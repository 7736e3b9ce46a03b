//! The two cases the seed leaves open, run by the agent itself (its control loop,
//! reasoner and world), and by the traditional planner: a goal that already holds when
//! it is selected, and an abandon before any activity. Both end with `finish` and a
//! consistent reasoning call, never with a step without an answer set (docs/al.md).

use aspire_agent::{Actor, Config, Controller, Outcome, Trace, run_text};
use std::path::Path;

const HOLDS: &str = r#"name = "goal already holds"
domain = "robot"
[world]
holds = ["loc(rob1,kitchen)", "loc(book1,kitchen)", "loc(book2,library)"]
[agent]
goal = ["loc(book1,kitchen)"]
told = ["-locked(library)"]
"#;

const ABANDON: &str = r#"name = "abandon before any activity"
domain = "robot"
[world]
holds = ["loc(rob1,office)", "loc(book1,library)", "loc(book2,library)"]
[agent]
goal = ["loc(book1,kitchen)"]
told = ["-locked(library)"]
[[request]]
step = 1
action = "abandon(my_goal)"
"#;

fn run(text: &str, controller: Controller) -> Trace {
    let config = Config {
        controller: Some(controller),
        ..Config::default()
    };
    let read = |p: &Path| std::fs::read(p);
    run_text("s.toml", text, Path::new("."), &read, &config).expect("the scenario runs")
}

fn summary(t: &Trace) -> Vec<String> {
    t.steps
        .iter()
        .map(|s| {
            let who = if s.actor == Actor::Agent {
                ""
            } else {
                "controller "
            };
            format!("{}:{who}{}", s.step, s.action)
        })
        .collect()
}

#[test]
fn a_goal_that_already_holds_ends_at_step_1() {
    let ati = run(HOLDS, Controller::Ati);
    assert_eq!(summary(&ati), ["0:controller select(my_goal)", "1:finish"]);
    // Decided by a consistent call (the goal is not adopted), not by a step without an
    // answer set.
    assert_eq!(ati.steps[1].note, None);
    assert!(ati.steps[1].plan.is_empty());
    let tp = run(HOLDS, Controller::Tp);
    assert_eq!(summary(&tp), ["0:controller select(my_goal)", "1:finish"]);
    assert!(
        tp.steps[1]
            .note
            .as_deref()
            .unwrap()
            .contains("the goal holds")
    );
    for t in [&ati, &tp] {
        assert!(t.goal_reached && t.outcome == Outcome::Finished);
    }
}

#[test]
fn an_abandon_before_any_activity_finishes() {
    let ati = run(ABANDON, Controller::Ati);
    assert_eq!(
        summary(&ati),
        [
            "0:controller select(my_goal)",
            "1:controller abandon(my_goal)",
            "2:finish"
        ]
    );
    assert_eq!(ati.steps[2].note, None);
    let tp = run(ABANDON, Controller::Tp);
    assert_eq!(summary(&tp), summary(&ati));
    for t in [&ati, &tp] {
        assert!(!t.goal_reached && t.outcome == Outcome::Finished);
    }
}
