//! Unsatisfiable cores, the statistics tree and options by name, judged from outside:
//! whether a call under assumptions is unsatisfiable is decided from the program's
//! answer sets enumerated without assumptions, and a core is checked by solving under
//! it alone in a fresh control.

use aspire_engine::{AtomLit, Control, Options, Satisfiability};

/// The programs: each over atoms `a`, `b`, `c`, `d`.
const PROGRAMS: &[&str] = &[
    "{ a; b; c; d }. :- a, b. :- c, not d.",
    "{ a; b; c; d } 2. :- not a, not b.",
    "a :- not b. b :- not a. c :- a. d :- b, c.",
    "{ a; b; c; d }. :- #count { X : a(X) } > 0. a(1) :- a, b. :- d.",
];
const NAMES: [&str; 4] = ["a", "b", "c", "d"];

fn control(text: &str, models: u64) -> Control {
    let mut options = Options {
        models,
        ..Options::default()
    };
    options.ground.emit_all_facts = true;
    let mut ctl = Control::new(options);
    ctl.add("base", &[], text).expect("parses");
    ctl.ground().expect("grounds");
    ctl
}

/// The literal of atom `name` (atoms that do not occur are false: `None`).
fn lit(ctl: &mut Control, name: &str, positive: bool) -> Option<AtomLit> {
    let s = ctl.symbols_mut().constant_str(name, false);
    ctl.atom_of(s)
        .map(|a| if positive { a.pos() } else { a.neg() })
}

/// Every answer set, as which of `NAMES` is true.
fn answer_sets(text: &str) -> Vec<[bool; 4]> {
    let mut ctl = control(text, 0);
    let mut out = Vec::new();
    ctl.solve(&[], &mut |ctl, m| {
        let shown = ctl.shown_strings(m);
        out.push(NAMES.map(|n| shown.iter().any(|s| s == n)));
        true
    })
    .expect("solves");
    out
}

#[test]
fn cores_are_unsatisfiable_subsets_of_the_assumptions() {
    for text in PROGRAMS {
        let sets = answer_sets(text);
        // Every assignment of a sign or nothing to each atom: 3^4 assumption lists.
        for code in 0..81u32 {
            let wanted: Vec<(usize, bool)> = (0..4)
                .filter_map(|i| match (code / 3u32.pow(i as u32)) % 3 {
                    0 => None,
                    1 => Some((i, true)),
                    _ => Some((i, false)),
                })
                .collect();
            let expect_sat = sets.iter().any(|s| wanted.iter().all(|&(i, v)| s[i] == v));
            let mut ctl = control(text, 1);
            let Some(assumptions) = wanted
                .iter()
                .map(|&(i, v)| lit(&mut ctl, NAMES[i], v))
                .collect::<Option<Vec<_>>>()
            else {
                // An assumption on an atom without rules: false anyway, skip.
                continue;
            };
            let summary = ctl.solve(&assumptions, &mut |_, _| true).expect("solves");
            let sat = summary.result == Satisfiability::Sat;
            assert_eq!(sat, expect_sat, "{text} under {wanted:?}");
            let core = ctl.unsat_core();
            if sat {
                assert_eq!(core, None, "{text} under {wanted:?}");
                continue;
            }
            let core = core.expect("an unsatisfiable call has a core");
            assert!(
                core.iter().all(|l| assumptions.contains(l)),
                "{text}: {core:?}"
            );
            let mut fresh = control(text, 1);
            let summary = fresh.solve(&core, &mut |_, _| true).expect("solves");
            assert_eq!(
                summary.result,
                Satisfiability::Unsat,
                "{text}: the core {core:?} of {wanted:?} alone has a model"
            );
        }
    }
}

#[test]
fn an_unsatisfiable_program_has_the_empty_core() {
    let mut ctl = control("{ a }. :- a. :- not a.", 1);
    let a = lit(&mut ctl, "a", true).expect("an atom");
    ctl.solve(&[a], &mut |_, _| true).expect("solves");
    assert_eq!(ctl.unsat_core(), Some(vec![]));
}

#[test]
fn the_statistics_follow_the_calls() {
    let mut ctl = control("{ a; b }. :- a, b.", 0);
    assert_eq!(ctl.statistics().value("summary.call"), Some(0.0));
    assert_eq!(ctl.statistics().value("summary.result"), None);
    ctl.solve(&[], &mut |_, _| true).expect("solves");
    let a = lit(&mut ctl, "a", true).expect("an atom");
    let b = lit(&mut ctl, "b", true).expect("an atom");
    ctl.solve(&[a, b], &mut |_, _| true).expect("solves");
    let stats = ctl.statistics();
    // The second call, numbered from 0 as clingo numbers it.
    assert_eq!(stats.value("summary.call"), Some(1.0));
    assert_eq!(stats.value("summary.result"), Some(2.0));
    assert_eq!(stats.value("summary.models.enumerated"), Some(0.0));
    assert!(stats.value("problem.lp.atoms").is_some_and(|n| n >= 2.0));
    assert!(stats.get("solving.solvers.extra").is_some());
}

#[test]
fn options_by_name_change_what_is_computed() {
    let text = "{ a; b; c }. :~ a. [1] :~ b. [1]";
    let mut ctl = Control::new(Options::from_arguments(&["--opt-mode=optN", "0"]).expect("ok"));
    ctl.add("base", &[], text).expect("parses");
    ctl.ground().expect("grounds");
    let mut optimal = 0;
    ctl.solve(&[], &mut |ctl, m| {
        optimal += u32::from(ctl.view(m).optimality_proven());
        true
    })
    .expect("solves");
    assert_eq!(optimal, 2); // {} and {c}
    ctl.configure("enum_mode", "cautious").expect("a mode");
    ctl.configure("opt_mode", "ignore").expect("a mode");
    let mut last = Vec::new();
    ctl.solve(&[], &mut |ctl, m| {
        last = ctl.shown_strings(m);
        true
    })
    .expect("solves");
    assert!(
        last.is_empty(),
        "nothing is true in every answer set: {last:?}"
    );
    assert!(ctl.configure("solve.models", "-1").is_err());
    assert!(ctl.configure("solve.parallel_mode", "2").is_err());
}
