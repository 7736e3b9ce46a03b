//! Batch trials: initial states enumerated and sampled, both controllers run on each,
//! the same results with any number of threads, and bad specifications rejected at
//! their place in the file.

use aspire_agent::no_files;
use aspire_agent::trials::{self, Options, Results, report};
use std::path::Path;

const SPEC: &str = r#"name = "small"
domain = "robot"
goal = ["loc(book1,kitchen)", "-in_hand(rob1,book1)"]
controllers = ["tp", "ati"]
seed = 7

[costs]
move = 3

[initial]
choose = [
  [["locked(library)"], []],
  ["loc(rob1,office)"],
  ["loc(book1,office)", "loc(book1,kitchen)", "loc(book1,library)"],
  [[], "in_hand(rob1,book1)"],
]

[[scenario]]
name = "quiet"

[[scenario]]
name = "arrives"
about = "book1 is brought to the kitchen as the robot enters it"
[[scenario.event]]
when = "attempt(move(rob1,kitchen)), #room(L), L != kitchen, loc(book1,L), not in_hand(rob1,book1)"
action = "exo_move(book1,kitchen)"

[[scenario]]
name = "sampled"
initial = "sample"
trials = 3
"#;

fn run(spec: &str, threads: usize) -> Result<Results, String> {
    let options = Options {
        threads,
        ..Options::default()
    };
    trials::run_bytes(
        "spec.toml",
        spec.as_bytes().to_vec(),
        Path::new("."),
        &no_files,
        &options,
        &|_, _| {},
    )
    .map_err(|e| e.to_string())
}

/// The CSV without the measured times (the one column that is not deterministic).
fn without_times(csv: &str) -> String {
    csv.lines()
        .map(|l| {
            let mut cells: Vec<&str> = l.splitn(8, ',').collect();
            cells[6] = "";
            cells.join(",")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn trials_are_the_same_with_any_number_of_threads() {
    let one = run(SPEC, 1).unwrap();
    let two = run(SPEC, 3).unwrap();
    let csv = report::csv(&one);
    assert_eq!(without_times(&csv), without_times(&report::csv(&two)));
    // 2 × 3 combinations without a book in hand, 2 with book1 in the robot's hand (in
    // the office): the 4 others put a held book elsewhere than the robot.
    assert_eq!(one.scenarios[0].trials.len(), 8);
    assert_eq!(one.scenarios[2].trials.len(), 3);
    assert_eq!(csv.lines().count(), 1 + 2 * (8 + 8 + 3));
    assert!(csv.starts_with(
        "scenario,trial,controller,goal_reached,plans,reasoning_calls,reasoning_ms,exec_units,exec_steps,"
    ));
    // Every initial state is a state of the domain: book1 in hand is in the office.
    for t in &one.scenarios[0].trials {
        if t.initial.iter().any(|f| f == "in_hand(rob1,book1)") {
            assert!(
                t.initial.iter().any(|f| f == "loc(book1,office)"),
                "{:?}",
                t.initial
            );
        }
    }
}

#[test]
fn the_planner_misses_what_the_agent_notices() {
    let r = run(SPEC, 0).unwrap();
    let rows = report::rows(&r);
    let quiet = &rows[0];
    assert_eq!(quiet.accuracy, [100.0, 100.0]);
    let ratios = quiet.ratios.expect("two controllers");
    // Without interference both execute the same shortest plans.
    assert_eq!(ratios[4].mean, 1.0, "exec units");
    assert_eq!(ratios[5].mean, 1.0, "exec steps");
    // When book1 is brought to the kitchen as the robot enters it, the agent sees it
    // there and finishes; the planner goes on, fails to pick it up where it was, and
    // searches: both reach the goal, the planner with more actions and plans.
    let arrives = &rows[1];
    assert_eq!(arrives.accuracy, [100.0, 100.0]);
    assert!(arrives.interfered[1] > 0, "{arrives:?}");
    let ratios = arrives.ratios.expect("two controllers");
    assert!(ratios[1].mean > 1.0 && ratios[4].mean > 1.0, "{ratios:?}");
    // A trial whose goal holds at step 0: no plan, no action, on both sides.
    let holds = r.scenarios[0]
        .trials
        .iter()
        .find(|t| t.initial.iter().any(|f| f == "loc(book1,kitchen)"))
        .unwrap();
    for m in &holds.runs {
        assert!(m.goal_reached && m.plans == 0 && m.exec_steps == 0, "{m:?}");
    }
    let table = report::table(&r);
    assert!(table.contains("ratios tp/ati"), "{table}");
    let svg = trials::svg::svg(&r);
    assert!(svg.starts_with("<svg ") && svg.ends_with("</svg>\n"));
    assert!(svg.contains(">arrives</text>") && svg.contains(">all</text>"));
}

#[test]
fn sampling_depends_on_the_seed() {
    let a = run(SPEC, 0).unwrap();
    let b = run(&SPEC.replace("seed = 7", "seed = 8"), 0).unwrap();
    let states = |r: &Results| -> Vec<Vec<String>> {
        r.scenarios[2]
            .trials
            .iter()
            .map(|t| t.initial.clone())
            .collect()
    };
    assert_eq!(states(&a), states(&run(SPEC, 2).unwrap()));
    assert_ne!(states(&a), states(&b));
}

#[test]
fn bad_specifications_are_errors_at_their_place() {
    let cases = [
        (
            SPEC.replace(
                "\"loc(book1,office)\", \"loc",
                "\"loc(book9,office)\", \"loc",
            ),
            "spec.toml:14:5-22: error: unknown fluent 'loc(book9,office)'",
        ),
        (
            SPEC.replace("[\"tp\", \"ati\"]", "[\"tp\", \"bdi\"]"),
            "spec.toml:4:23-26: error: unknown controller 'bdi'",
        ),
        (
            SPEC.replace("move = 3", "fly = 3"),
            "spec.toml:8:7-8: error: 'fly' names no action of the agent",
        ),
        (
            SPEC.replace("#room(L)", "#rooms(L)"),
            "error: unknown sort 'rooms'",
        ),
        (
            SPEC.replace("trials = 3\n", ""),
            "error: initial = \"sample\" needs trials = N",
        ),
        (
            SPEC.replace("name = \"quiet\"", "name = \"quiet\"\ntrials = 4"),
            "trials is for initial = \"sample\"",
        ),
        (
            SPEC.replace("seed = 7", "seed = -1"),
            "spec.toml:5:8-10: error: seed must be in 0..=4294967295, not -1",
        ),
        (
            SPEC.replace("goal =", "gaol ="),
            "spec.toml:3:1-5: error: invalid trial specification: unknown field `gaol`",
        ),
    ];
    let mut wrong = Vec::new();
    for (spec, expected) in &cases {
        match run(spec, 1) {
            Ok(_) => wrong.push(format!("accepted: {expected}")),
            Err(e) if !e.contains(expected) => wrong.push(format!("{expected}\n---\n{e}")),
            Err(_) => {}
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n=====\n"));
}
