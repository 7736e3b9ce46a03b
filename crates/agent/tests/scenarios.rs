//! The six scenarios of the seed, run by the agent on aspire's engine: the agent's
//! actions must be exactly the seed's sequences, the diagnoses those the seed narrates,
//! and the final world state the goal's.

use aspire_agent::{Actor, Config, Outcome, Trace, run_builtin};

fn run(i: usize) -> Trace {
    run_builtin(i, &Config::default()).unwrap_or_else(|e| panic!("scenario {} failed: {e}", i + 1))
}

fn actions(t: &Trace) -> Vec<&str> {
    t.steps
        .iter()
        .filter(|s| s.actor == Actor::Agent)
        .map(|s| s.action.as_str())
        .collect()
}

/// The diagnosis of the step at which `action` is first intended.
fn diagnosis_when(t: &Trace, action: &str) -> Vec<String> {
    let s = t
        .steps
        .iter()
        .find(|s| s.action == action)
        .unwrap_or_else(|| panic!("no {action}"));
    s.diagnosis.iter().map(|(a, _)| a.clone()).collect()
}

fn has(t: &Trace, fluent: &str) -> bool {
    t.final_state.iter().any(|f| f == fluent)
}

#[test]
fn scenario_1_planning() {
    let t = run(0);
    assert_eq!(
        actions(&t),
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
        t.steps[1].plan,
        [
            "move(rob1,kitchen)",
            "move(rob1,library)",
            "pickup(rob1,book1)",
            "move(rob1,kitchen)"
        ]
    );
    assert!(t.steps.iter().all(|s| s.diagnosis.is_empty()));
    assert_eq!(t.outcome, Outcome::Finished);
    assert!(t.goal_reached && has(&t, "loc(book1,kitchen)") && has(&t, "loc(rob1,kitchen)"));
}

#[test]
fn scenario_2_unexpected_achievement() {
    let t = run(1);
    assert_eq!(actions(&t), ["start(1)", "move(rob1,kitchen)", "finish"]);
    // On arrival it sees book1 and explains it by somebody having moved it there.
    assert_eq!(diagnosis_when(&t, "finish"), ["exo_move(book1,kitchen)"]);
    assert!(t.goal_reached);
}

#[test]
fn scenario_3_replanning() {
    let t = run(2);
    assert_eq!(
        actions(&t),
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
    assert_eq!(diagnosis_when(&t, "stop(1)"), ["exo_move(book1,office)"]);
    let start2 = t
        .steps
        .iter()
        .find(|s| s.action == "start(2)")
        .expect("start(2)");
    assert_eq!(
        start2.plan,
        [
            "move(rob1,office)",
            "pickup(rob1,book1)",
            "move(rob1,kitchen)"
        ]
    );
    assert!(t.goal_reached && has(&t, "loc(book1,kitchen)"));
}

#[test]
fn scenario_4_abandon() {
    let t = run(3);
    assert_eq!(actions(&t), ["start(1)", "move(rob1,kitchen)", "finish"]);
    let controller: Vec<(u32, &str)> = t
        .steps
        .iter()
        .filter(|s| s.actor == Actor::Controller)
        .map(|s| (s.step, s.action.as_str()))
        .collect();
    assert_eq!(
        controller,
        [(0, "select(my_goal)"), (3, "abandon(my_goal)")]
    );
    // The goal was abandoned, not reached: book1 is still in the library.
    assert!(!t.goal_reached && has(&t, "loc(book1,library)") && has(&t, "loc(rob1,kitchen)"));
}

#[test]
fn scenario_5_failure_diagnosis() {
    let t = run(4);
    assert_eq!(
        actions(&t),
        [
            "start(1)",
            "move(rob1,kitchen)",
            "move(rob1,library)",
            "stop(1)",
            "start(2)",
            "unlock(rob1,library)",
            "move(rob1,library)",
            "pickup(rob1,book1)",
            "move(rob1,kitchen)",
            "finish"
        ]
    );
    let failed: Vec<&str> = t
        .steps
        .iter()
        .filter(|s| !s.happened)
        .map(|s| s.action.as_str())
        .collect();
    assert_eq!(
        failed,
        ["move(rob1,library)"],
        "only the move into the locked library fails"
    );
    assert_eq!(diagnosis_when(&t, "stop(1)"), ["exo_lock(library)"]);
    assert!(t.goal_reached && !has(&t, "locked(library)"));
}

#[test]
fn scenario_6_goal_failure() {
    let t = run(5);
    assert_eq!(
        actions(&t),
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
    assert_eq!(
        t.steps[1].plan,
        ["pickup(rob1,book1)", "move(rob1,library)"]
    );
    // book2 is missing from the library; the robot assumes the next default location.
    assert_eq!(diagnosis_when(&t, "stop(1)"), ["exo_move(book2,office)"]);
    let stop = t
        .steps
        .iter()
        .find(|s| s.action == "stop(1)")
        .expect("stop(1)");
    assert!(
        stop.beliefs.iter().any(|b| b == "loc(book2,office)"),
        "{:?}",
        stop.beliefs
    );
    assert!(t.goal_reached && has(&t, "loc(book1,library)") && has(&t, "loc(book2,library)"));
}

/// The keys of each record type of the JSON lines (docs/agent-json.md), sorted.
const START_KEYS: [&str; 5] = ["format", "scenario", "type", "version", "warnings"];
const STEP_KEYS: [&str; 14] = [
    "action",
    "actor",
    "beliefs",
    "diagnosis",
    "events",
    "happened",
    "impossible_events",
    "note",
    "observed",
    "plan",
    "scenario",
    "stats",
    "step",
    "type",
];
const SUMMARY_KEYS: [&str; 7] = [
    "actions",
    "final_state",
    "goal_reached",
    "outcome",
    "scenario",
    "steps",
    "type",
];

fn keys(v: &serde_json::Value) -> Vec<&str> {
    v.as_object()
        .expect("an object")
        .keys()
        .map(String::as_str)
        .collect()
}

#[test]
fn json_lines_follow_the_schema() {
    let t = run(4);
    let text = aspire_agent::trace::json_lines(&t, false);
    let lines: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).expect("json"))
        .collect();
    assert_eq!(lines.len(), t.steps.len() + 2);
    let name = "Unexpected failure to execute, diagnosis, and re-planning";
    let start = &lines[0];
    assert_eq!(keys(start), START_KEYS);
    assert_eq!(start["type"], "start");
    assert_eq!(start["format"], "aspire-agent-trace");
    assert_eq!(start["version"], aspire_agent::trace::JSON_VERSION);
    assert_eq!(start["warnings"], serde_json::json!([]));
    let steps = &lines[1..lines.len() - 1];
    for l in steps {
        // Every key is there, whoever acted: empty lists and nulls, never a gap.
        assert_eq!(keys(l), STEP_KEYS, "{l}");
        assert_eq!(l["type"], "step");
        assert_eq!(l["scenario"], name);
        for list in [
            "observed",
            "diagnosis",
            "beliefs",
            "plan",
            "events",
            "impossible_events",
        ] {
            assert!(l[list].is_array(), "{list} in {l}");
        }
        assert!(l["stats"].is_null());
    }
    assert_eq!(steps[0]["actor"], "controller");
    assert_eq!(steps[0]["action"], "select(my_goal)");
    assert_eq!(steps[0]["step"], 0);
    assert_eq!(steps[0]["beliefs"], serde_json::json!([]));
    assert!(steps[1]["plan"].as_array().is_some_and(|p| p.len() == 4));
    let failed = steps
        .iter()
        .find(|l| l["action"] == "move(rob1,library)")
        .expect("the failed move");
    assert_eq!(failed["happened"], false);
    let stop = steps
        .iter()
        .find(|l| l["action"] == "stop(1)")
        .expect("stop(1)");
    assert_eq!(
        stop["diagnosis"],
        serde_json::json!([{"action": "exo_lock(library)", "step": 1}])
    );
    let summary = lines.last().expect("a summary");
    assert_eq!(keys(summary), SUMMARY_KEYS);
    assert_eq!(summary["type"], "summary");
    assert_eq!(summary["scenario"], name);
    assert_eq!(summary["goal_reached"], true);
    assert_eq!(summary["steps"], 10);
    // With --stats, each reasoning step has its measurements.
    let text = aspire_agent::trace::json_lines(&t, true);
    let agent_step: serde_json::Value =
        serde_json::from_str(text.lines().nth(2).expect("step 1")).expect("json");
    assert!(agent_step["stats"]["atoms"].is_u64(), "{agent_step}");
}

/// The diagnosis does not flip between equally good explanations without new
/// information: once the robot of scenario 5 explains its failed move by the library
/// locked at step 1, it keeps that explanation (a lock at step 2 explains it as well).
#[test]
fn the_held_explanation_is_kept_while_it_stays_optimal() {
    for config in [Config::default(), Config::one_shot()] {
        let t = run_builtin(4, &config).expect("scenario 5 runs");
        let diagnoses: Vec<Vec<(String, u32)>> = t
            .steps
            .iter()
            .filter(|s| !s.diagnosis.is_empty())
            .map(|s| s.diagnosis.clone())
            .collect();
        assert!(!diagnoses.is_empty());
        assert!(
            diagnoses
                .iter()
                .all(|d| *d == [("exo_lock(library)".to_string(), 1)]),
            "{diagnoses:?}"
        );
    }
}
