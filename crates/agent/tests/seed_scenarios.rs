//! The robot of the seed through the six scenarios of its section 1.2, run by the
//! minimal loop of `seed` over `domain/robot.al`, `domain/ti.al` and `domain/aia.lp`,
//! with NOTES.md's observation model and event steps; then the gaps NOTES.md lists
//! (abandon before any activity, a goal that already holds, re-adopting the plan of a
//! stopped activity), decided as a sensible agent would.
//!
//! These test the library files with a loop of their own; `scenarios.rs` tests the
//! agent on the same scenarios.

mod seed;

use seed::{Run, Scenario, run};

const BOOKS: [&str; 2] = ["book1", "book2"];

/// NOTES.md: the robot observes its own location, for every book whether it is in the
/// robot's room, and what it holds.
fn observe(state: &[String], k: usize) -> Vec<String> {
    let room = state
        .iter()
        .find_map(|f| f.strip_prefix("loc(rob1,")?.strip_suffix(')'))
        .expect("the robot is somewhere")
        .to_string();
    let mut obs = vec![format!("obs(loc(rob1,{room}),true,{k}).\n")];
    for b in BOOKS {
        let here = state.contains(&format!("loc({b},{room})"));
        obs.push(format!("obs(loc({b},{room}),{here},{k}).\n"));
        let held = state.contains(&format!("in_hand(rob1,{b})"));
        obs.push(format!("obs(in_hand(rob1,{b}),{held},{k}).\n"));
    }
    obs
}

fn physical(f: &str) -> bool {
    f.starts_with("loc(") || f.starts_with("in_hand(") || f.starts_with("locked(")
}

struct Case {
    initial: &'static [&'static str],
    goal: &'static str,
    events: &'static [(usize, &'static str)],
    reports: &'static [(usize, &'static str)],
    requests: &'static [(usize, &'static str)],
    max_len: usize,
}

const START: &[&str] = &[
    "loc(rob1,office)",
    "loc(book1,library)",
    "loc(book2,library)",
];
const KITCHEN: &str = "my_goal if loc(book1, kitchen).";
const TIDY: &str = "my_goal if loc(book1, library), loc(book2, library).";

fn play(case: &Case) -> Option<Run> {
    let domain = seed::robot_with_ti(&[("goal.al", case.goal)]);
    let aia = seed::cr_to_clingo(aspire_al::AIA_LP);
    let own = |l: &[(usize, &str)]| {
        l.iter()
            .map(|(k, a)| (*k, a.to_string()))
            .collect::<Vec<_>>()
    };
    let scenario = Scenario {
        domain: &domain,
        aia: &aia,
        initial: case.initial.iter().map(|s| s.to_string()).collect(),
        told: vec!["obs(locked(library),false,0)".into()],
        events: own(case.events),
        reports: own(case.reports),
        requests: own(case.requests),
        observe: &observe,
        physical: &physical,
        max_len: case.max_len,
    };
    run(&scenario)
}

fn sorted(v: &[&str]) -> Vec<String> {
    let mut v: Vec<String> = v.iter().map(|s| s.to_string()).collect();
    v.sort();
    v
}

#[test]
fn scenario_1_planning() {
    let case = Case {
        initial: START,
        goal: KITCHEN,
        events: &[],
        reports: &[],
        requests: &[],
        max_len: 8,
    };
    let Some(r) = play(&case) else { return };
    assert_eq!(
        r.trace,
        [
            "start(1)",
            "move(rob1,kitchen)",
            "move(rob1,library)",
            "pickup(rob1,book1)",
            "move(rob1,kitchen)",
            "finish"
        ]
    );
    assert_eq!(
        r.state,
        sorted(&[
            "loc(rob1,kitchen)",
            "loc(book1,kitchen)",
            "in_hand(rob1,book1)",
            "loc(book2,library)"
        ])
    );
}

#[test]
fn scenario_2_unexpected_achievement() {
    let events = &[(1, "exo_move(book1,kitchen)")];
    let case = Case {
        initial: START,
        goal: KITCHEN,
        events,
        reports: &[],
        requests: &[],
        max_len: 8,
    };
    let Some(r) = play(&case) else { return };
    assert_eq!(r.trace, ["start(1)", "move(rob1,kitchen)", "finish"]);
}

#[test]
fn scenario_3_replanning() {
    let events = &[(2, "exo_move(book1,office)")];
    let reports = &[(3, "obs(loc(book1,office),true,3)")];
    let case = Case {
        initial: START,
        goal: KITCHEN,
        events,
        reports,
        requests: &[],
        max_len: 8,
    };
    let Some(r) = play(&case) else { return };
    assert_eq!(
        r.trace,
        [
            "start(1)",
            "move(rob1,kitchen)",
            "stop(1)",
            "start(2)",
            "move(rob1,office)",
            "pickup(rob1,book1)",
            "move(rob1,kitchen)",
            "finish"
        ]
    );
}

#[test]
fn scenario_4_abandon() {
    let requests = &[(3, "abandon(my_goal)")];
    let case = Case {
        initial: START,
        goal: KITCHEN,
        events: &[],
        reports: &[],
        requests,
        max_len: 8,
    };
    let Some(r) = play(&case) else { return };
    assert_eq!(
        r.trace,
        [
            "start(1)",
            "move(rob1,kitchen)",
            "[abandon(my_goal)]",
            "finish"
        ]
    );
}

#[test]
fn scenario_5_failure_diagnosis() {
    let events = &[(2, "exo_lock(library)")];
    let case = Case {
        initial: START,
        goal: KITCHEN,
        events,
        reports: &[],
        requests: &[],
        max_len: 8,
    };
    let Some(r) = play(&case) else { return };
    assert_eq!(
        r.trace,
        [
            "start(1)",
            "move(rob1,kitchen)",
            "move(rob1,library) (fails)",
            "stop(1)",
            "start(2)",
            "unlock(rob1,library)",
            "move(rob1,library)",
            "pickup(rob1,book1)",
            "move(rob1,kitchen)",
            "finish"
        ]
    );
    // The failure at step 3 is explained by the library being locked.
    assert!(
        r.diagnoses[3]
            .iter()
            .all(|d| d.starts_with("unobserved(exo_lock(library),")),
        "{:?}",
        r.diagnoses
    );
    assert_eq!(r.diagnoses[3].len(), 1, "{:?}", r.diagnoses);
}

#[test]
fn scenario_6_goal_failure() {
    let initial = &[
        "loc(rob1,kitchen)",
        "loc(book1,kitchen)",
        "loc(book2,library)",
    ];
    let events = &[(2, "exo_move(book2,office)")];
    let case = Case {
        initial,
        goal: TIDY,
        events,
        reports: &[],
        requests: &[],
        max_len: 8,
    };
    let Some(r) = play(&case) else { return };
    assert_eq!(
        r.trace,
        [
            "start(1)",
            "pickup(rob1,book1)",
            "move(rob1,library)",
            "stop(1)",
            "start(2)",
            "put_down(rob1,book1)",
            "move(rob1,kitchen)",
            "move(rob1,office)",
            "pickup(rob1,book2)",
            "move(rob1,kitchen)",
            "move(rob1,library)",
            "finish"
        ]
    );
    // book2 is assumed to have gone to the office (the next default location).
    assert!(
        r.diagnoses[4]
            .iter()
            .all(|d| d.starts_with("unobserved(exo_move(book2,office),")),
        "{:?}",
        r.diagnoses
    );
    assert_eq!(r.diagnoses[4].len(), 1, "{:?}", r.diagnoses);
    assert_eq!(
        r.state,
        sorted(&[
            "loc(rob1,library)",
            "loc(book1,library)",
            "loc(book2,library)",
            "in_hand(rob1,book2)"
        ])
    );
}

/// NOTES.md gap: an abandon before any activity exists leaves nothing to do: finish.
#[test]
fn abandon_before_any_activity_finishes() {
    let requests = &[(1, "abandon(my_goal)")];
    let case = Case {
        initial: START,
        goal: KITCHEN,
        events: &[],
        reports: &[],
        requests,
        max_len: 8,
    };
    let Some(r) = play(&case) else { return };
    assert_eq!(r.trace, ["[abandon(my_goal)]", "finish"]);
}

/// NOTES.md gap: a goal that the robot sees holding when it is selected: finish at once.
#[test]
fn a_goal_that_already_holds_finishes_at_once() {
    let initial = &[
        "loc(rob1,kitchen)",
        "loc(book1,kitchen)",
        "loc(book2,library)",
    ];
    let case = Case {
        initial,
        goal: KITCHEN,
        events: &[],
        reports: &[],
        requests: &[],
        max_len: 8,
    };
    let Some(r) = play(&case) else { return };
    assert_eq!(r.trace, ["finish"]);
}

/// NOTES.md gap: the plan of a stopped activity may be adopted again. book1 leaves the
/// library and comes back; the robot stops its first activity, then starts the same
/// 3-action plan again, even with max_len 3 (the document's rule 42 would forbid it,
/// and the robot would give up a reachable goal).
#[test]
fn the_plan_of_a_stopped_activity_can_be_adopted_again() {
    let initial = &[
        "loc(rob1,kitchen)",
        "loc(book1,library)",
        "loc(book2,library)",
    ];
    let events = &[
        (1, "exo_move(book1,office)"),
        (2, "exo_move(book1,library)"),
    ];
    let reports = &[
        (2, "obs(loc(book1,office),true,2)"),
        (3, "obs(loc(book1,library),true,3)"),
    ];
    let case = Case {
        initial,
        goal: KITCHEN,
        events,
        reports,
        requests: &[],
        max_len: 3,
    };
    let Some(r) = play(&case) else { return };
    assert_eq!(
        r.trace,
        [
            "start(1)",
            "stop(1)",
            "start(2)",
            "move(rob1,library)",
            "pickup(rob1,book1)",
            "move(rob1,kitchen)",
            "finish"
        ]
    );
    assert_eq!(r.plans[0], r.plans[1]);
}
