//! Events triggered by the world's state and the agent's attempted action (`when`),
//! run by the agent: they reproduce the seed's step-scripted scenarios, are drawn
//! deterministically, spare the agent's action when asked, and bad conditions are
//! errors at their place in the file.

use aspire_agent::{Config, Trace, run_text};
use std::path::Path;

fn run(text: &str) -> Result<Trace, String> {
    let read = |p: &Path| std::fs::read(p);
    run_text("t.toml", text, Path::new("."), &read, &Config::default()).map_err(|e| e.to_string())
}

const BASE: &str = r#"name = "t"
domain = "robot"
[world]
holds = ["loc(rob1,office)", "loc(book1,library)", "loc(book2,library)"]
[agent]
goal = ["loc(book1,kitchen)"]
told = ["-locked(library)"]
"#;

fn with(events: &str) -> String {
    format!("{BASE}{events}")
}

/// The events of each step, `step:action`.
fn events(t: &Trace) -> Vec<String> {
    t.steps
        .iter()
        .flat_map(|s| s.events.iter().map(move |e| format!("{}:{e}", s.step)))
        .collect()
}

#[test]
fn a_trigger_reproduces_scenario_5() {
    // Scenario 5 locks the library at step 2, while the robot moves to the kitchen.
    let scripted = run(&with(
        "[[event]]\nstep = 2\naction = \"exo_lock(library)\"\n",
    ))
    .unwrap();
    let triggered = run(&with(
        "[[event]]\nwhen = \"attempt(move(rob1,kitchen)), -locked(library)\"\naction = \"exo_lock(library)\"\n",
    ))
    .unwrap();
    assert_eq!(triggered.agent_actions(), scripted.agent_actions());
    assert_eq!(events(&triggered), ["2:exo_lock(library)"]);
    assert!(triggered.goal_reached);
}

#[test]
fn a_trigger_fires_once_at_the_first_physical_action() {
    let t = run(&with(
        "[[event]]\nwhen = [\"attempt(A), #physical_agent_action(A), #book(B), -loc(B,kitchen), not in_hand(rob1,B)\"]\naction = \"exo_move(B,kitchen)\"\n",
    ))
    .unwrap();
    // At step 2 (the first move) book1 is moved to the kitchen: the goal holds on
    // arrival (scenario 2 with the event where a controller-independent rule puts it).
    assert_eq!(events(&t), ["2:exo_move(book1,kitchen)"]);
    assert_eq!(
        t.agent_actions(),
        ["start(1)", "move(rob1,kitchen)", "finish"]
    );
}

#[test]
fn random_picks_are_deterministic_for_a_seed() {
    let rule = "[[event]]\nwhen = \"attempt(move(rob1,kitchen)), #book(B), #room(L), -loc(B,L)\"\naction = \"exo_move(B,L)\"\npick = \"random\"\n";
    let picks: Vec<Vec<String>> = (0..6)
        .map(|seed| events(&run(&format!("seed = {seed}\n{}", with(rule))).unwrap()))
        .collect();
    for (seed, p) in picks.iter().enumerate() {
        assert_eq!(p.len(), 1, "{p:?}");
        assert_eq!(
            p,
            &events(&run(&format!("seed = {seed}\n{}", with(rule))).unwrap())
        );
    }
    // Four candidates: six seeds do not all draw the same one.
    assert!(picks.iter().any(|p| p != &picks[0]), "{picks:?}");
    // A chance of 0 never acts.
    let never = with(&format!("{rule}chance = 0.0\n"));
    assert!(events(&run(&never).unwrap()).is_empty());
}

#[test]
fn spares_agent_passes_over_the_book_being_picked_up() {
    // At the pickup of book1 in the library, move a book away from the library.
    let rule = "[[event]]\nwhen = \"attempt(pickup(rob1,book1)), #book(B), loc(B,library)\"\naction = \"exo_move(B,office)\"\n";
    let snatched = run(&with(rule));
    // Without sparing, book1 is taken from under the robot's hand: its pickup fails
    // and it cannot explain that (docs/al.md, the world of the agent's runs).
    let t = match snatched {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    };
    let pickup = t
        .steps
        .iter()
        .find(|s| s.action == "pickup(rob1,book1)")
        .unwrap();
    assert!(!pickup.happened);
    assert_eq!(pickup.events, ["exo_move(book1,office)"]);
    let spared = run(&with(&format!("{rule}spares_agent = true\n"))).unwrap();
    let pickup = spared
        .steps
        .iter()
        .find(|s| s.action == "pickup(rob1,book1)")
        .unwrap();
    assert!(pickup.happened);
    assert_eq!(pickup.events, ["exo_move(book2,office)"]);
    assert!(spared.goal_reached);
}

#[test]
fn bad_events_are_errors_at_their_place() {
    let cases = [
        (
            "[[event]]\nstep = 1\nwhen = \"loc(rob1,kitchen)\"\naction = \"exo_lock(library)\"\n",
            "t.toml:11:10-29: error: an [[event]] needs exactly one of `step` and `when`",
        ),
        (
            "[[event]]\nwhen = \"loc(rob1,kitchen), locked(kitchen)\"\naction = \"exo_lock(library)\"\n",
            "t.toml:9:28-43: error: no physical inertial fluent of the domain matches 'locked(kitchen)'",
        ),
        (
            "[[event]]\nwhen = \"loc(rob1,L), L != garden\"\naction = \"exo_lock(garden)\"\n",
            "t.toml:10:11-27: error: no exogenous action of the domain matches 'exo_lock(garden)'",
        ),
        (
            "[[event]]\nwhen = \"loc(rob1,kitchen)\"\naction = \"exo_lock(library)\"\npick = \"best\"\n",
            "t.toml:11:9-13: error: unknown pick 'best'",
        ),
        (
            "[[event]]\nwhen = \"loc(rob1,kitchen)\"\naction = \"exo_lock(library)\"\nchance = 1.5\n",
            "t.toml:11:10-13: error: chance must be in 0..=1, not 1.5",
        ),
        (
            "[[event]]\nstep = 2\naction = \"exo_lock(library)\"\npick = \"random\"\n",
            "t.toml:11:8-16: error: `pick` is for an event with `when`, not `step`",
        ),
        (
            "[[event]]\nwhen = [\"#book(B)\", \"loc(rob1,L)\"]\naction = \"exo_move(B,kitchen)\"\n",
            "t.toml:10:20-21: error: unsafe variable 'B'",
        ),
        (
            "controller = \"bdi\"\n",
            "t.toml:1:15-18: error: unknown controller 'bdi'",
        ),
    ];
    let mut wrong = Vec::new();
    for (events, expected) in cases {
        let text = if events.starts_with("controller") {
            format!("{events}{BASE}")
        } else {
            with(events)
        };
        let e = run(&text)
            .err()
            .unwrap_or_else(|| panic!("accepted: {events}"));
        if !e.contains(expected) {
            wrong.push(format!("{expected}\n---\n{e}"));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n=====\n"));
}
