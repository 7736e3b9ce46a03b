//! Incremental reasoning (one session per run, `incremental/`) must behave like
//! one-shot reasoning (the whole program grounded at every step): the same actions,
//! results, plans, outcome and final state at every step of the six scenarios, and an
//! equally good run in a small corridor world; with each step grounded in its own call,
//! with the next time step grounded ahead in a second thread, and with the default
//! reasoner (whose sessions' first steps are reasoned one-shot while the session
//! grounds them in a second thread, and which grounds ahead).
//!
//! Ties: the two modes ground different (equivalent) programs, so where several answer
//! sets are optimal they may pick different ones. Diagnoses differ so at a few steps
//! (scenario 2 step 3: `exo_move(book1,kitchen)` at step 1 or at step 2, both cost 1,
//! both consistent with what the robot saw; checked by enumerating the optimal answer
//! sets of the one-shot program of that step with `--opt-mode=optN`, by aspire and by
//! clingo on aspire's aspif), and in the corridor the two books can be carried in
//! either order by plans of the same length. So diagnoses are compared by size, and
//! the corridor run by its outcome, its length and the length of each plan.

use aspire_agent::corridor::Corridor;
use aspire_agent::{Config, Trace, run_builtin, run_text_with_domain};

/// Every step of a session reasoned by the session (no background start), each step
/// grounding all it needs in its own call (no time step ahead).
fn config(incremental: bool, spare_names: u32) -> Config {
    Config {
        incremental,
        spare_names,
        background_start: false,
        ground_ahead: false,
        ..Config::default()
    }
}

/// Compares two traces step by step (everything but the timings).
fn same(a: &Trace, b: &Trace, what: &str) {
    assert_eq!(a.steps.len(), b.steps.len(), "{what}: number of steps");
    for (x, y) in a.steps.iter().zip(&b.steps) {
        let k = x.step;
        assert_eq!(x.actor, y.actor, "{what}, step {k}: actor");
        assert_eq!(x.action, y.action, "{what}, step {k}: action");
        assert_eq!(x.happened, y.happened, "{what}, step {k}: happened");
        assert_eq!(
            x.diagnosis.len(),
            y.diagnosis.len(),
            "{what}, step {k}: size of the diagnosis"
        );
        if x.diagnosis != y.diagnosis || x.beliefs != y.beliefs {
            eprintln!(
                "{what}, step {k} (a tie): one-shot diagnosis {:?} beliefs {:?}; \
                 incremental diagnosis {:?} beliefs {:?}",
                x.diagnosis, x.beliefs, y.diagnosis, y.beliefs
            );
        }
        assert_eq!(x.plan, y.plan, "{what}, step {k}: plan");
        assert_eq!(x.note, y.note, "{what}, step {k}: note");
    }
    assert_eq!(a.outcome, b.outcome, "{what}: outcome");
    assert_eq!(a.final_state, b.final_state, "{what}: final state");
}

#[test]
fn the_six_scenarios_incrementally() {
    for i in 0..aspire_agent::BUILTIN_SCENARIOS.len() {
        let one_shot = run_builtin(i, &config(false, 0)).expect("one-shot run");
        // The default: the first step of each session is reasoned one-shot while the
        // session grounds it in the background.
        let default = run_builtin(i, &Config::default()).expect("default run");
        same(
            &one_shot,
            &default,
            &format!("scenario {} (default)", i + 1),
        );
        // The time steps grounded ahead, without the background start.
        let ahead = Config {
            ground_ahead: true,
            ..config(true, 2)
        };
        let inc = run_builtin(i, &ahead).expect("incremental run grounding ahead");
        same(
            &one_shot,
            &inc,
            &format!("scenario {} (ground ahead)", i + 1),
        );
        for spare in [0, 2] {
            let inc = run_builtin(i, &config(true, spare)).expect("incremental run");
            same(
                &one_shot,
                &inc,
                &format!("scenario {} (spare names {spare})", i + 1),
            );
        }
    }
}

#[test]
fn a_corridor_incrementally() {
    let c = Corridor {
        rooms: 4,
        books: 2,
        max_len: 10,
    };
    let text = c.scenario();
    let a =
        run_text_with_domain("c.toml", &text, c.domain(), &config(false, 0)).expect("one-shot run");
    let b = run_text_with_domain("c.toml", &text, c.domain(), &config(true, 0))
        .expect("incremental run");
    equally_good(&a, &b, "corridor R=4 B=2 max_len=10");
    let b =
        run_text_with_domain("c.toml", &text, c.domain(), &Config::default()).expect("default run");
    equally_good(&a, &b, "corridor R=4 B=2 max_len=10, default reasoner");
}

/// Compares two runs that may break ties differently: the same outcome, number of
/// steps, actors, and plan length at each step.
fn equally_good(a: &Trace, b: &Trace, what: &str) {
    assert_eq!(a.steps.len(), b.steps.len(), "{what}: number of steps");
    for (x, y) in a.steps.iter().zip(&b.steps) {
        let k = x.step;
        assert_eq!(x.actor, y.actor, "{what}, step {k}: actor");
        assert_eq!(x.plan.len(), y.plan.len(), "{what}, step {k}: plan length");
        assert_eq!(
            x.diagnosis.len(),
            y.diagnosis.len(),
            "{what}, step {k}: size of the diagnosis"
        );
    }
    assert_eq!(a.outcome, b.outcome, "{what}: outcome");
    assert!(a.goal_reached && b.goal_reached, "{what}: goal reached");
}

/// The robot's mind splits into parts (otherwise "incremental" runs would silently be
/// one-shot and the tests above would compare one-shot with itself).
#[test]
fn the_robot_mind_splits_into_parts() {
    let mut sources = aspire_base::SourceMap::new();
    let file = sources.add("s.toml", aspire_agent::BUILTIN_SCENARIOS[0].1.to_string());
    let mut diags = aspire_base::Diagnostics::new();
    let scenario = aspire_agent::scenario::parse_scenario(
        &sources,
        file,
        std::path::Path::new("."),
        &mut diags,
    )
    .expect("the built-in scenario parses");
    let knowledge = aspire_agent::domain::compile(&scenario, &mut sources, &aspire_agent::no_files)
        .expect("the robot compiles");
    let split = aspire_agent::incremental::split::split(
        &knowledge.mind,
        knowledge.aia_start,
        &knowledge.mind_symbols,
    );
    assert!(split.is_ok(), "{:?}", split.err());
}

/// Runs `domain/examples/delivery/<file>` (its `domain` path read from the repository).
fn run_delivery(file: &str, config: &Config) -> Trace {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let read = |p: &std::path::Path| std::fs::read(root.join(p));
    let path = format!("domain/examples/delivery/{file}");
    let bytes = read(std::path::Path::new(&path)).expect("the scenario file exists");
    aspire_agent::run_bytes(
        &path,
        bytes,
        std::path::Path::new("domain/examples/delivery"),
        &read,
        config,
    )
    .unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The delivery domain has an action that the statics rule out for most arguments
/// (`impossible exo_block(X, Y) if -road(X, Y).`), which the incremental reasoner keeps
/// out of its step and now parts (`incremental::never`): the runs must still be the
/// one-shot runs, whose program has every instance.
#[test]
fn the_delivery_scenarios_incrementally() {
    for file in [
        "1-delivery.toml",
        "2-blocked-road.toml",
        "3-no-way-through.toml",
    ] {
        let one_shot = run_delivery(file, &config(false, 0));
        same(&one_shot, &run_delivery(file, &Config::default()), file);
        same(&one_shot, &run_delivery(file, &config(true, 0)), file);
    }
}

/// The split of the delivery mind: the executability condition on statics alone
/// yields its `aspire_never` rule in `base`, and the externals and the diagnosis
/// candidates are guarded by it.
#[test]
fn the_statics_rule_out_actions_in_the_split() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let read = |p: &std::path::Path| std::fs::read(root.join(p));
    let path = "domain/examples/delivery/2-blocked-road.toml";
    let mut sources = aspire_base::SourceMap::new();
    let text = String::from_utf8(read(std::path::Path::new(path)).expect("exists")).expect("utf-8");
    let file = sources.add(path, text);
    let mut diags = aspire_base::Diagnostics::new();
    let scenario = aspire_agent::scenario::parse_scenario(
        &sources,
        file,
        std::path::Path::new("domain/examples/delivery"),
        &mut diags,
    )
    .expect("the scenario parses");
    let knowledge = aspire_agent::domain::compile(&scenario, &mut sources, &read)
        .expect("the delivery domain compiles");
    let split = aspire_agent::incremental::split::split(
        &knowledge.mind,
        knowledge.aia_start,
        &knowledge.mind_symbols,
    )
    .expect("the mind splits");
    let text: Vec<String> = split
        .program
        .statements
        .iter()
        .map(|st| aspire_syntax::print::display(st, split.symbols.strings()).to_string())
        .collect();
    let mut never: Vec<&str> = text
        .iter()
        .filter(|s| s.starts_with("aspire_never("))
        .map(String::as_str)
        .collect();
    never.sort_unstable();
    // The domain's condition, and the Theory of Intentions' own: a minor goal is never
    // abandoned (ti.al, `impossible abandon(G) if minor_goal(G).`).
    assert_eq!(
        never,
        [
            "aspire_never(abandon(G)) :- minor_goal(G).",
            "aspire_never(exo_block(X,Y)) :- -road(X,Y).",
        ]
    );
    assert!(
        text.iter()
            .any(|s| s.starts_with("r39(") && s.contains("not aspire_never(PEA)")),
        "the diagnosis candidates are guarded"
    );
    assert!(
        split
            .declarations
            .contains("#external occurs(A,aspire_t) : action(A), not aspire_never(A).")
    );
}
