//! Bad scenario files get a clear message with the line, never a panic.

use std::path::Path;

fn error_of(text: &str) -> String {
    let read = |p: &Path| std::fs::read(p);
    match aspire_agent::run_text(
        "bad.toml",
        text,
        Path::new("."),
        &read,
        &aspire_agent::Config::default(),
    ) {
        Ok(_) => panic!("the scenario should be rejected"),
        Err(e) => e.to_string(),
    }
}

const BASE: &str = r#"name = "t"
domain = "robot"
[world]
holds = ["loc(rob1,office)", "loc(book1,library)", "loc(book2,library)"]
[agent]
goal = ["loc(book1,kitchen)"]
told = ["-locked(library)"]
"#;

#[test]
fn unknown_fluent_points_at_it() {
    let e = error_of(&BASE.replace("loc(book1,kitchen)", "loc(book3,kitchen)"));
    assert!(
        e.contains("bad.toml:6:10-28: error: unknown fluent 'loc(book3,kitchen)'"),
        "{e}"
    );
}

#[test]
fn unknown_action_and_step_out_of_range() {
    let e = error_of(&format!(
        "{BASE}[[event]]\nstep = 2\naction = \"exo_fly(book1)\"\n"
    ));
    assert!(
        e.contains("bad.toml:10:11-25: error: unknown exogenous action 'exo_fly(book1)'"),
        "{e}"
    );
    let e = error_of(&format!(
        "{BASE}[[event]]\nstep = 77\naction = \"exo_lock(library)\"\n"
    ));
    assert!(
        e.contains("bad.toml:9:8-10: error: step must be in 0..=40, not 77"),
        "{e}"
    );
}

#[test]
fn bad_toml_and_unknown_domain() {
    let e = error_of("name = \n");
    assert!(e.starts_with("bad.toml:1:"), "{e}");
    let e = error_of(&BASE.replace("\"robot\"", "\"mars\""));
    assert!(
        e.contains("bad.toml:2:11-15: error: unknown domain 'mars'"),
        "{e}"
    );
    let e = error_of(&BASE.replace("\"robot\"", "\"missing.al\""));
    assert!(
        e.contains("the domain file ./missing.al could not be read"),
        "{e}"
    );
}

#[test]
fn a_term_that_does_not_parse() {
    let e = error_of(&BASE.replace("loc(book1,kitchen)", "loc(book1,"));
    assert!(
        e.contains("bad.toml:6:10-20: error: 'loc(book1,' is not a ground term"),
        "{e}"
    );
}

/// A small domain given in memory, with a defined fluent.
fn lamp(sensors: &str) -> aspire_agent::scenario::DomainRef {
    aspire_agent::scenario::DomainRef::Inline {
        name: "lamp.al".to_string(),
        al: "sort lamp = {l1}.\ninertial on(lamp).\ndefined lit(lamp).\naction switch(lamp).\n\
             switch(L) causes on(L) if -on(L).\nswitch(L) causes -on(L) if on(L).\n\
             lit(L) if on(L).\n"
            .to_string(),
        sensors: sensors.to_string(),
    }
}

const LAMP: &str = r#"name = "lamp"
domain = "robot"
[world]
holds = []
[agent]
goal = ["lit(l1)"]
"#;

fn lamp_run(text: &str, sensors: &str) -> Result<aspire_agent::Trace, aspire_agent::Error> {
    aspire_agent::run_text_with_domain(
        "lamp.toml",
        text,
        lamp(sensors),
        &aspire_agent::Config::default(),
    )
}

const SEE_ALL: &str = "senses(on(L),I) :- lamp(L), step(I).\n";

#[test]
fn a_goal_on_a_defined_fluent_is_reached() {
    let t = lamp_run(LAMP, SEE_ALL).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(t.agent_actions(), ["start(1)", "switch(l1)", "finish"]);
    assert!(t.goal_reached);
    assert!(t.warnings.is_empty(), "{:?}", t.warnings);
}

#[test]
fn a_defined_fluent_is_not_a_world_fact_and_an_action_is_no_goal() {
    let e = lamp_run(
        &LAMP.replace("holds = []", "holds = [\"lit(l1)\"]"),
        SEE_ALL,
    )
    .expect_err("a defined fluent in holds");
    assert!(
        e.to_string().contains(
            "lamp.toml:4:11-18: error: 'lit(l1)' is a defined fluent: the world's state is its inertial fluents"
        ),
        "{e}"
    );
    let e = lamp_run(&LAMP.replace("lit(l1)", "switch(l1)"), SEE_ALL).expect_err("an action");
    assert!(
        e.to_string().contains(
            "unknown fluent 'switch(l1)': an action of the agent; it must be a physical inertial or defined fluent"
        ),
        "{e}"
    );
}

#[test]
fn a_sensor_model_without_senses_is_warned_about() {
    let t = lamp_run(LAMP, "seen(L) :- lamp(L).\n").unwrap_or_else(|e| panic!("{e}"));
    let lines: Vec<&str> = t.warnings.iter().map(|w| w.line.as_str()).collect();
    assert!(
        lines.iter().any(|l| l.starts_with(
            "lamp.sensors.lp:1:1-2: warning: the sensor model has no rule for `senses(F, I)`"
        )),
        "{lines:?}"
    );
}

#[test]
fn sensing_a_defined_fluent_is_an_error_at_the_term_or_when_sensed() {
    let e = lamp_run(LAMP, "senses(lit(L),I) :- lamp(L), step(I).\n").expect_err("a defined one");
    assert!(
        e.to_string().contains(
            "lamp.sensors.lp:1:8-14: error: `lit/1` is a defined fluent: the sensor model senses physical inertial fluents only"
        ),
        "{e}"
    );
    // A variable is checked when the model is evaluated: the lamp is lit.
    let lit = LAMP.replace("holds = []", "holds = [\"on(l1)\"]");
    let e = lamp_run(&lit, "senses(F,I) :- holds(F,I).\n").expect_err("sensed when lit");
    assert!(
        e.to_string()
            .contains("the sensor model senses `lit(l1)`, which is not a physical inertial fluent"),
        "{e}"
    );
}
