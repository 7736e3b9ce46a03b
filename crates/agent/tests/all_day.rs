//! A robot that runs all day: goal requests served in order of arrival, one episode per
//! goal with the history folded into the beliefs when a goal ends, repeating seeded
//! interference, and requests' errors at their place in the file.

use aspire_agent::{Actor, Config, Trace, run_text};
use std::path::Path;

fn run(text: &str) -> Result<Trace, String> {
    let read = |p: &Path| std::fs::read(p);
    run_text("t.toml", text, Path::new("."), &read, &Config::default()).map_err(|e| e.to_string())
}

const BASE: &str = r#"name = "t"
domain = "robot"
max_steps = 80
[world]
holds = ["loc(rob1,office)", "loc(book1,library)", "loc(book2,library)"]
[agent]
goal = ["loc(book1,kitchen)"]
told = ["-locked(library)"]
"#;

fn request(step: u32, goal: &str) -> String {
    format!("\n[[request]]\nstep = {step}\ngoal = [\"{goal}\"]\n")
}

/// The step of the controller's selections, in order.
fn selections(t: &Trace) -> Vec<u32> {
    t.steps
        .iter()
        .filter(|s| s.actor == Actor::Controller && s.action == "select(my_goal)")
        .map(|s| s.step)
        .collect()
}

#[test]
fn goals_are_served_in_order_of_arrival_each_after_the_last_ended() {
    // Two requests at step 2 (file order decides between them) and one at step 3.
    let text = format!(
        "{BASE}{}{}{}",
        request(3, "loc(rob1,library)"),
        request(2, "loc(book2,office)"),
        request(2, "loc(book1,office)"),
    );
    let t = run(&text).expect("runs");
    let goals: Vec<&str> = t.goals.iter().map(|g| g.goal[0].as_str()).collect();
    assert_eq!(
        goals,
        [
            "loc(book1,kitchen)",
            "loc(book2,office)",
            "loc(book1,office)",
            "loc(rob1,library)"
        ]
    );
    // Each goal is selected at the step after the one before ended, in that order.
    let selected: Vec<u32> = t
        .goals
        .iter()
        .map(|g| g.selected.expect("selected"))
        .collect();
    assert_eq!(selected, selections(&t));
    for w in t.goals.windows(2) {
        assert_eq!(w[1].selected, w[0].ended.map(|e| e + 1), "{:?}", t.goals);
    }
    assert!(t.goals.iter().all(|g| g.reached), "{:?}", t.goals);
    // The trace keeps absolute steps, one per step played.
    for (i, s) in t.steps.iter().enumerate() {
        assert_eq!(s.step as usize, i);
    }
    assert_eq!(t.outcome, aspire_agent::Outcome::Finished);
}

#[test]
fn a_request_to_an_idle_agent_is_selected_at_its_step() {
    let text = format!("{BASE}{}", request(30, "loc(book2,kitchen)"));
    let t = run(&text).expect("runs");
    let first_end = t.goals[0].ended.expect("the first goal ends");
    assert!(first_end < 29, "{first_end}");
    // Idle from the end of the first goal to the request, selected at its own step,
    // and the agent acts from the next one.
    for s in &t.steps[first_end as usize + 1..30] {
        assert_eq!(s.actor, Actor::Idle, "{s:?}");
    }
    assert_eq!(t.goals[1].selected, Some(30));
    assert_eq!(t.steps[31].actor, Actor::Agent);
    assert!(t.goals[1].reached);
}

/// Every physical inertial fluent of the robot domain, printed.
fn fluents() -> Vec<String> {
    let mut v = Vec::new();
    for x in ["book1", "book2", "rob1"] {
        for r in ["kitchen", "library", "office"] {
            v.push(format!("loc({x},{r})"));
        }
    }
    v.push("in_hand(rob1,book1)".into());
    v.push("in_hand(rob1,book2)".into());
    v.push("locked(library)".into());
    v
}

#[test]
fn a_folded_episode_decides_as_a_fresh_run_from_the_same_beliefs() {
    let text = format!("{BASE}{}", request(1, "loc(book2,office)"));
    let t = run(&text).expect("runs");
    let end = t.goals[0].ended.expect("the first goal ends") as usize;
    let beliefs = &t.steps[end].beliefs;
    let second: Vec<&str> = t.steps[end + 1..]
        .iter()
        .filter(|s| s.actor == Actor::Agent)
        .map(|s| s.action.as_str())
        .collect();
    // The same goal from the state the agent believed, told every fluent.
    let holds: Vec<String> = beliefs.iter().map(|b| format!("\"{b}\"")).collect();
    let told: Vec<String> = fluents()
        .into_iter()
        .map(|f| {
            if beliefs.contains(&f) {
                format!("\"{f}\"")
            } else {
                format!("\"-{f}\"")
            }
        })
        .collect();
    let fresh = format!(
        "name = \"fresh\"\ndomain = \"robot\"\n[world]\nholds = [{}]\n[agent]\ngoal = [\"loc(book2,office)\"]\ntold = [{}]\n",
        holds.join(", "),
        told.join(", ")
    );
    let f = run(&fresh).expect("runs");
    assert_eq!(second, f.agent_actions(), "{t:?}");
}

const INTERFERENCE: &str = r#"
[[event]]
when = "-locked(library)"
action = "exo_lock(library)"
chance = 0.3
repeat = true

[[event]]
when = "loc(B, R), -in_hand(rob1, B), #room(R2), R2 != R"
action = "exo_move(B, R2)"
chance = 0.3
pick = "random"
repeat = true
"#;

/// The trace without its measured times (the rest is the same for a seed).
fn without_times(mut t: Trace) -> Trace {
    for s in &mut t.steps {
        s.stats = None;
    }
    t
}

fn events(t: &Trace) -> Vec<String> {
    t.steps
        .iter()
        .flat_map(|s| s.events.iter().map(move |e| format!("{}:{e}", s.step)))
        .collect()
}

#[test]
fn repeating_interference_strikes_again_and_is_the_same_for_a_seed() {
    let text = format!(
        "{}{INTERFERENCE}{}{}",
        BASE.replace("max_steps = 80", "max_steps = 80\nseed = 7"),
        request(10, "loc(book2,office)"),
        request(20, "loc(book1,library)"),
    );
    let a = without_times(run(&text).expect("runs"));
    let b = without_times(run(&text).expect("runs"));
    assert_eq!(a, b);
    let locks = events(&a)
        .iter()
        .filter(|e| e.ends_with("exo_lock(library)"))
        .count();
    assert!(locks >= 2, "{:?}", events(&a));
    let other = run(&text.replace("seed = 7", "seed = 8")).expect("runs");
    assert_ne!(events(&a), events(&other));
}

#[test]
fn a_repeat_on_a_scripted_event_is_an_error() {
    let e = run(&format!(
        "{BASE}[[event]]\nstep = 2\naction = \"exo_lock(library)\"\nrepeat = true\n"
    ))
    .expect_err("rejected");
    assert!(
        e.contains("t.toml:12:10-14: error: `repeat` is for an event with `when`, not `step`"),
        "{e}"
    );
}

#[test]
fn request_errors_point_at_the_request() {
    let e = run(&format!("{BASE}{}", request(4, "loc(book3,office)"))).expect_err("rejected");
    assert!(
        e.contains("t.toml:12:10-27: error: unknown fluent 'loc(book3,office)'"),
        "{e}"
    );
    let e = run(&format!(
        "{BASE}\n[[request]]\nstep = 4\naction = \"abandon(my_goal)\"\ngoal = [\"loc(book1,office)\"]\n"
    ))
    .expect_err("rejected");
    assert!(
        e.contains("t.toml:11:8-9: error: a [[request]] needs exactly one of `action`"),
        "{e}"
    );
    let e = run(&format!(
        "{BASE}\n[[request]]\nstep = 90\ngoal = [\"loc(book1,office)\"]\n"
    ))
    .expect_err("rejected");
    assert!(
        e.contains("t.toml:11:8-10: error: step must be in 0..=80, not 90"),
        "{e}"
    );
    let e = run(&format!("{BASE}\n[[request]]\nstep = 4\ngoal = []\n")).expect_err("rejected");
    assert!(
        e.contains("t.toml:11:8-9: error: a [[request]]'s goal must name at least one fluent"),
        "{e}"
    );
}

#[test]
fn an_abandon_while_idle_is_dropped_with_a_note() {
    let text = format!(
        "{BASE}{}\n[[request]]\nstep = 25\naction = \"abandon(my_goal)\"\n",
        request(30, "loc(book2,kitchen)")
    );
    let t = run(&text).expect("runs");
    let s = &t.steps[25];
    assert_eq!(s.actor, Actor::Idle);
    assert_eq!(
        s.note.as_deref(),
        Some("the controller's abandon(my_goal) is dropped: the agent has no goal")
    );
}

#[test]
fn the_traditional_planner_serves_one_goal() {
    let text = format!(
        "{}{}",
        BASE.replace("max_steps = 80", "max_steps = 80\ncontroller = \"tp\""),
        request(3, "loc(book2,office)")
    );
    let e = run(&text).expect_err("rejected");
    assert!(
        e.contains("goal requests are served by the intentional agent"),
        "{e}"
    );
}
