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
