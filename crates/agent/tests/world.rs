//! What the world does with actions of one step whose effects clash: the exogenous
//! actions win and the agent's action fails; exogenous actions that clash among
//! themselves stop the run, with the trace so far and the step and actions named.

use aspire_agent::{Config, Error, Outcome, WorldFailure, no_files, run_text};
use std::path::Path;

/// Scenario 1 of the seed with extra `[[event]]`s.
fn scenario_1_with(events: &[(u32, &str)]) -> String {
    let mut text = aspire_agent::BUILTIN_SCENARIOS[0].1.to_string();
    for (step, action) in events {
        text.push_str(&format!(
            "\n[[event]]\nstep = {step}\naction = \"{action}\"\n"
        ));
    }
    text
}

fn run(text: &str) -> Result<aspire_agent::Trace, Error> {
    run_text(
        "s.toml",
        text,
        Path::new("."),
        &no_files,
        &Config::default(),
    )
}

#[test]
fn a_book_moved_while_the_robot_picks_it_up_is_gone_and_the_pickup_fails() {
    // At step 4 the robot, in the library, picks book1 up; somebody moves it to the
    // office at the same step. Both are executable, but together the book would be in
    // two rooms.
    let t = run(&scenario_1_with(&[(4, "exo_move(book1,office)")])).expect("the run ends");
    let s4 = &t.steps[4];
    assert_eq!(s4.action, "pickup(rob1,book1)");
    assert!(!s4.happened, "the agent's action fails");
    assert_eq!(s4.events, ["exo_move(book1,office)"]);
    assert!(t.final_state.contains(&"loc(book1,office)".to_string()));
    assert!(!t.final_state.contains(&"in_hand(rob1,book1)".to_string()));
    // The Theory of Intentions explains a failed attempt only by an impossibility; the
    // robot saw the book in the library at step 4, so nothing explains the failure,
    // and the agent stops (docs/al.md).
    assert_eq!(t.outcome, Outcome::Finished);
    assert_eq!(t.agent_actions().last().map(String::as_str), Some("finish"));
    assert!(t.steps.last().and_then(|s| s.note.as_ref()).is_some());
}

#[test]
fn exogenous_actions_that_clash_stop_the_run_with_the_trace_so_far() {
    let text = scenario_1_with(&[
        (3, "exo_move(book1,office)"),
        (3, "exo_move(book1,kitchen)"),
    ]);
    let e = run(&text).expect_err("the world has no next state at step 3");
    let Error::Stopped { step, trace, error } = &e else {
        panic!("{e}");
    };
    assert_eq!(*step, 3);
    assert_eq!(trace.outcome, Outcome::Stopped);
    assert_eq!(trace.agent_actions(), ["start(1)", "move(rob1,kitchen)"]);
    let Error::World(failure) = &**error else {
        panic!("{error}");
    };
    assert_eq!(
        *failure,
        WorldFailure::NoNextState {
            agent: vec!["move(rob1,library)".into()],
            exogenous: vec![
                "exo_move(book1,office)".into(),
                "exo_move(book1,kitchen)".into()
            ],
        }
    );
    assert_eq!(
        e.to_string(),
        "step 3: the world has no next state for the exogenous actions \
         exo_move(book1,office), exo_move(book1,kitchen), with the agent's \
         move(rob1,library) or without"
    );
}
