//! The Theory of Intentions is a library: it works, unchanged, with a physical domain
//! other than the robot's. The courier of `tests/domains/courier.al` is compiled with
//! `domain/ti.al` and a goal, and driven by the minimal loop of `seed` over the AIA
//! rules: the agent starts an activity with the 3-action plan, executes it step by
//! step, and finishes when the parcel is delivered. The test takes the physical fluents
//! it observes from the compiled domain's signature (`Domain::instances`).

mod seed;

use aspire_base::{SourceMap, Strings};
use seed::{Scenario, run};

const COURIER: &str = include_str!("domains/courier.al");
const GOAL: &str = "my_goal if at(p1, shop), -loaded(van1, p1).";
const MAX_LEN: usize = 4;

/// The translated courier + TI + goal, and the ground physical inertial fluents.
fn courier() -> (String, Vec<String>) {
    let mut sources = SourceMap::new();
    let files = [
        sources.add("courier.al", COURIER),
        aspire_al::add_ti(&mut sources),
        sources.add("goal.al", GOAL),
    ];
    let mut strings = Strings::new();
    let t = match aspire_al::compile_with(
        &sources,
        &files,
        &mut strings,
        &aspire_al::Options { horizon: None },
    ) {
        Ok(t) => t,
        Err(d) => panic!("{}", d.render(&sources)),
    };
    assert!(t.warnings.is_empty(), "{}", t.warnings.render(&sources));
    let sort = t
        .domain
        .sort("physical_inertial_fluent", &strings)
        .expect("the built-in sort exists");
    let fluents = t
        .domain
        .instances(sort)
        .expect("a small sort")
        .iter()
        .map(|v| v.to_text(&strings))
        .collect();
    (
        aspire_syntax::print::program_to_string(&t.program, &strings),
        fluents,
    )
}

#[test]
fn the_courier_fills_the_physical_sorts() {
    let (program, fluents) = courier();
    assert_eq!(
        fluents,
        [
            "at(van1,depot)",
            "at(van1,shop)",
            "at(p1,depot)",
            "at(p1,shop)",
            "loaded(van1,p1)"
        ]
    );
    assert!(
        program.contains("physical_agent_action(drive(X1,X2)) :- van(X1), place(X2)."),
        "{program}"
    );
    assert!(
        program.contains("#defined physical_exogenous_action/1."),
        "{program}"
    );
}

#[test]
fn the_courier_agent_delivers_the_parcel() {
    let (domain, fluents) = courier();
    let aia = seed::cr_to_clingo(aspire_al::AIA_LP);
    // The courier sees everything.
    let observe = |state: &[String], k: usize| -> Vec<String> {
        fluents
            .iter()
            .map(|f| format!("obs({f},{},{k}).\n", state.contains(f)))
            .collect()
    };
    let physical = |f: &str| fluents.iter().any(|g| g == f);
    let scenario = Scenario {
        domain: &domain,
        aia: &aia,
        initial: vec!["at(p1,depot)".into(), "at(van1,depot)".into()],
        told: vec![],
        events: vec![],
        reports: vec![],
        requests: vec![],
        observe: &observe,
        physical: &physical,
        max_len: MAX_LEN,
    };
    let Some(r) = run(&scenario) else { return };
    assert_eq!(
        r.trace,
        [
            "start(1)",
            "load(van1,p1)",
            "drive(van1,shop)",
            "unload(van1,p1)",
            "finish"
        ]
    );
    assert_eq!(
        r.plans,
        [["load(van1,p1)", "drive(van1,shop)", "unload(van1,p1)"]]
    );
    assert_eq!(r.state, ["at(p1,shop)", "at(van1,shop)"]);
}
