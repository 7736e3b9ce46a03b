//! Several instances of a part in one ground call (`step(1)`, `step(2)`, … grounded as
//! one, `aspire_ground::instances`) must mean what the instances mean one by one: for
//! random programs of a part `step(tt)`, grounding `base` and `step(1..n)` in one call
//! gives the answer sets (and optimal costs) of the one-shot program in which every
//! statement of the part is written out once per value, `tt` replaced by it.

mod support;

use aspire_engine::{Control, Part, Symbol};
use support::{Rng, all_models, answers, part};

const BASE: &str = "d(1..3).\n";

/// Statements of the part, over its parameter `tt`: normal rules with a choice between
/// `p` and `q`, arithmetic on the parameter, rules reading other instances' atoms,
/// choices, constraints, weak constraints (with and without the parameter in the
/// tuple), externals, aggregates, pools, intervals, `#show` terms, and statements that
/// do not mention the parameter.
const TEMPLATES: &[&str] = &[
    "p(X,tt) :- d(X), not q(X,tt).",
    "q(X,tt) :- d(X), not p(X,tt).",
    "r(tt) :- p(X,tt), X < tt.",
    "r(tt) :- q(X,tt), X >= tt.",
    "s(X,tt) :- r(T), T = tt-1, d(X).",
    "s(X,tt) :- p(X,tt+1).",
    "{ c(X,tt) : d(X) } 1 :- tt > 1.",
    ":- c(X,tt), p(X,tt).",
    ":- r(tt), not s(1,tt), tt = 2.",
    ":~ p(X,tt). [1@1,X,tt]",
    ":~ q(X,tt). [1,X]",
    ":~ c(X,tt). [tt@2]",
    "#external e(tt).",
    "#external e2(X) : d(X), X = tt.",
    "y(X) :- e2(X), e(tt).",
    "n(tt,N) :- N = #count{ X : p(X,tt) }.",
    "m(tt) :- #sum{ X,Y : p(X,Y), Y <= tt } >= 3.",
    "f(tt).",
    "g(tt+1) :- f(tt).",
    "k(tt;tt+1) :- r(tt).",
    "i(1..tt).",
    "u(X) :- d(X), X = tt, not r(tt).",
    "w :- p(1,2), q(2,3).",
    "#show h(tt) : p(1,tt).",
    "v(tt*2,X) :- q(X,tt), X != tt.",
];

fn program(rng: &mut Rng) -> Vec<&'static str> {
    let n = 3 + rng.below(8) as usize;
    (0..n)
        .map(|_| TEMPLATES[rng.below(TEMPLATES.len() as u64) as usize])
        .collect()
}

/// `base` and `step(1..=n)` of the part program, in one ground call.
fn in_one_call(statements: &[&str], n: i32) -> Vec<String> {
    let mut text = format!("{BASE}#program step(tt).\n");
    for s in statements {
        text.push_str(s);
        text.push('\n');
    }
    let mut ctl = Control::new(all_models());
    ctl.add_text("parts.lp", &text);
    let mut parts = vec![part(ctl.symbols_mut(), "base", Vec::new())];
    for v in 1..=n {
        parts.push(part(ctl.symbols_mut(), "step", vec![Symbol::int(v)]));
    }
    ctl.ground_parts(&parts).expect("the parts ground");
    answers(&mut ctl)
}

/// The same program written out: each statement once per value.
fn written_out(statements: &[&str], n: i32) -> Vec<String> {
    let mut text = String::from(BASE);
    for v in 1..=n {
        for s in statements {
            text.push_str(&s.replace("tt", &format!("({v})")));
            text.push('\n');
        }
    }
    let mut ctl = Control::new(all_models());
    ctl.add_text("written-out.lp", &text);
    ctl.ground().expect("the written-out program grounds");
    answers(&mut ctl)
}

#[test]
fn instances_grounded_as_one_equal_the_instances_written_out() {
    for seed in 0..400u64 {
        let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
        let statements = program(&mut rng);
        let n = 1 + rng.below(4) as i32;
        let a = in_one_call(&statements, n);
        let b = written_out(&statements, n);
        assert_eq!(
            a,
            b,
            "seed {seed}, step(1..{n}) of\n{}",
            statements.join("\n")
        );
    }
}

/// The part predicate is internal: never shown, and no atom of the program.
#[test]
fn the_part_predicate_is_not_in_the_output() {
    let mut ctl = Control::new(all_models());
    ctl.add_text(
        "parts.lp",
        "#program step(tt). p(tt). q(tt) :- p(tt), not r(tt). { r(tt) }.",
    );
    let parts: Vec<Part> = (1..=3)
        .map(|v| part(ctl.symbols_mut(), "step", vec![Symbol::int(v)]))
        .collect();
    ctl.ground_parts(&parts).expect("the parts ground");
    let names: Vec<String> = ctl
        .program()
        .atom_names
        .iter()
        .map(|&(_, s)| ctl.symbols().to_string(s))
        .collect();
    assert!(names.iter().all(|n| !n.starts_with('#')), "{names:?}");
    let models = answers(&mut ctl);
    assert_eq!(models.len(), 8);
    assert!(models.iter().all(|m| !m.contains('#')), "{models:?}");
}
