//! The example domain of docs/agent-tutorial.md, `domain/examples/delivery`: snapshots of
//! the traces of its three scenarios, and of the message each mistake of
//! `domain/examples/delivery/mistakes` gets (an error, or the warnings of a run that
//! goes on). The files are read as the command line reads them from the repository's
//! root, so the messages name the same paths.

use aspire_agent::{Config, Error, Trace};
use std::path::{Path, PathBuf};

/// The repository's root.
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Runs the scenario at `path` (relative to the root).
fn run(path: &str) -> Result<Trace, Error> {
    let root = root();
    let read = |p: &Path| std::fs::read(root.join(p));
    let bytes = read(Path::new(path)).expect("the scenario file exists");
    let dir = Path::new(path).parent().expect("a directory");
    aspire_agent::run_bytes(path, bytes, dir, &read, &Config::default())
}

/// The warnings of a run that goes on, or the error of one that does not.
fn message(path: &str) -> String {
    match run(path) {
        Ok(t) => {
            assert!(!t.warnings.is_empty(), "{path}: no warning");
            t.warnings.iter().map(|w| w.text.as_str()).collect()
        }
        Err(e) => e.to_string(),
    }
}

#[test]
fn the_delivery_scenarios() {
    for (name, path) in [
        ("delivery", "domain/examples/delivery/1-delivery.toml"),
        (
            "blocked_road",
            "domain/examples/delivery/2-blocked-road.toml",
        ),
        (
            "no_way_through",
            "domain/examples/delivery/3-no-way-through.toml",
        ),
    ] {
        let t = run(path).unwrap_or_else(|e| panic!("{path}: {e}"));
        assert!(t.warnings.is_empty(), "{path}: {:?}", t.warnings);
        insta::assert_snapshot!(name, aspire_agent::trace::text(&t, false));
    }
}

#[test]
fn the_goal_of_a_blocked_road_is_reached_the_long_way_round() {
    let t = run("domain/examples/delivery/2-blocked-road.toml").expect("it runs");
    assert!(t.goal_reached);
    let stop = t
        .steps
        .iter()
        .find(|s| s.action == "stop(1)")
        .expect("the first plan is given up");
    assert_eq!(stop.diagnosis, [("exo_block(depot,farm)".to_string(), 1)]);
    // The explanation is kept to the end, although exo_block(farm,depot)@1 explains the
    // blocked road as well.
    assert!(
        t.steps
            .iter()
            .skip_while(|s| s.action != "stop(1)")
            .all(|s| s.diagnosis == stop.diagnosis)
    );
}

/// Each mistake of the tutorial, by the file that makes it.
const MISTAKES: [&str; 11] = [
    "head-variable",
    "bare-condition",
    "no-default",
    "no-sensors",
    "reserved-name",
    "sense-non-fluent",
    "sensors-syntax",
    "two-towns",
    "no-town",
    "late-event",
    "event-at-request",
];

#[test]
fn each_mistake_gets_its_message() {
    for m in MISTAKES {
        let path = format!("domain/examples/delivery/mistakes/{m}.toml");
        insta::assert_snapshot!(format!("mistake_{}", m.replace('-', "_")), message(&path));
    }
}

/// A test per warning: each mistake that is a warning gets exactly its own.
#[test]
fn each_warning_names_its_mistake() {
    for (m, expect) in [
        ("head-variable", "variable `Z` is only in the head"),
        ("bare-condition", "the condition `F` is a bare variable"),
        (
            "no-default",
            "at step 0 the agent knows nothing of `blocked(",
        ),
        ("no-sensors", "no sensor model"),
        ("no-town", "`at` has no value for `truck1`"),
    ] {
        let t = run(&format!("domain/examples/delivery/mistakes/{m}.toml"))
            .unwrap_or_else(|e| panic!("{m}: {e}"));
        let first = &t.warnings[0].line;
        assert!(first.contains("warning: "), "{m}: {first}");
        assert!(first.contains(expect), "{m}: {first}");
    }
}

/// The errors stop the run before it starts, each at its place.
#[test]
fn each_error_points_at_its_place() {
    for (m, place) in [
        ("reserved-name", "mistakes/reserved-name.al:26:8-13: error"),
        (
            "sense-non-fluent",
            "mistakes/sense-non-fluent.lp:5:8-17: error",
        ),
        ("sensors-syntax", "mistakes/sensors-syntax.lp:7:1-7: error"),
        ("two-towns", "mistakes/../delivery.al:38:1-31: error"),
        ("late-event", "mistakes/late-event.toml:13:8-10: error"),
        (
            "event-at-request",
            "mistakes/event-at-request.toml:13:8-9: error",
        ),
    ] {
        let path = format!("domain/examples/delivery/mistakes/{m}.toml");
        match run(&path) {
            Ok(_) => panic!("{m} runs"),
            Err(e) => {
                assert!(matches!(e, Error::Input(_)), "{m}: {e}");
                let text = e.to_string();
                assert!(text.contains(place), "{m}: {text}");
            }
        }
    }
}
