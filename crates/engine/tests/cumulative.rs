//! Differential test of cumulative multi-shot solving (`Cumulative`): after every step
//! of a random sequence of steps (each one adds facts and rules in a part of its own,
//! grounds it, switches guard externals on, off, free, or releases them), the answer
//! sets of the cumulative control equal those of a fresh one-shot `Control` over
//! the same accumulated statements, with each guard replaced by what its value means
//! (`True`: a fact, `Free`: a choice, `False` or released: nothing).
//!
//! Two generators, any rules (positive cycles within and across steps) and rules
//! without positive cycles, each with and without weak constraints (then the optimal
//! models and their costs must agree). The solver is built at every call from the live
//! program, its fact propagation kept from call to call. A third setting leaves one
//! predicate undeclared, so that normal atoms get rules in several steps, and closes
//! the definitions of external atoms now and then; it compares the controls that close
//! with one that does not (closing changes no answer set).
//!
//! One of the controls solves as the AIA agent does: from its second step on, it lends
//! its solving half (`Cumulative::lend_solver`), grounds the step while the half is out
//! (held back), checks that the half still solves the program of the step before and
//! that the control refuses to solve or set externals meanwhile, and takes the step
//! in when the half is back.

mod support;

use aspire_engine::{Control, Cumulative, Error, ExternalValue, Symbol, SymbolTable};
use support::{Rng, all_models, answers, answers_of, cumulative_answers, part};

const PREDS: [&str; 3] = ["p", "q", "r"];

/// The statements every program starts with: the domain and what is shown.
const BASE: &str = "d(1..3).\n#show p/1. #show q/1. #show r/1.\n";
/// The cumulative controls also declare the open predicates external, so that the rules of any
/// step see their atoms (and keep `not p(X)`) even when only a later step defines them.
const OPEN: &str = "#external p(X) : d(X). #external q(X) : d(X). #external r(X) : d(X).\n";

/// What a generated program may contain.
#[derive(Clone, Copy, Debug)]
struct Kind {
    /// Positive bodies only over predicates before the head's (p < q < r): no positive
    /// cycles.
    acyclic: bool,
    /// Weak constraints in some steps.
    optimize: bool,
    /// Only `p` and `q` are external (see [`run`]).
    closed: bool,
}

/// One random statement of step `i`, guarded by `g(i)` or not.
fn statement(rng: &mut Rng, i: usize, kind: Kind) -> String {
    if kind.acyclic {
        return acyclic_statement(rng, i, kind);
    }
    let h = rng.pick(&PREDS);
    let b1 = rng.pick(&PREDS);
    let b2 = rng.pick(&PREDS);
    let neg = if rng.below(2) == 0 { "not " } else { "" };
    let guard = if rng.below(3) > 0 {
        format!(", g({i})")
    } else {
        String::new()
    };
    match rng.below(if kind.optimize { 7 } else { 6 }) {
        6 => format!(
            ":~ {b1}(X){guard}. [{}@{},X,{i}]",
            1 + rng.below(3),
            rng.below(2)
        ),
        0 => format!("{h}({}).", 1 + rng.below(3)),
        1 => format!("{h}(X) :- {b1}(X), {neg}{b2}(X){guard}."),
        2 => format!("{h}(X) :- {b1}(Y), d(X), X != Y, {neg}{b2}(X){guard}."),
        3 => format!("{{ {h}(X) }} :- d(X), {neg}{b1}(X){guard}."),
        4 => format!(":- {b1}(X), {neg}{b2}(X){guard}."),
        _ => format!("{h}(X) :- d(X), not {b1}(X){guard}."),
    }
}

/// A statement of the acyclic generator: a positive body atom's predicate comes
/// before the head's; `not` may name any predicate.
fn acyclic_statement(rng: &mut Rng, i: usize, kind: Kind) -> String {
    let hi = 1 + rng.below(2) as usize;
    let h = PREDS[hi];
    let b1 = PREDS[rng.below(hi as u64) as usize];
    let b2 = rng.pick(&PREDS);
    let guard = if rng.below(3) > 0 {
        format!(", g({i})")
    } else {
        String::new()
    };
    match rng.below(if kind.optimize { 7 } else { 6 }) {
        0 => format!("{}({}).", rng.pick(&PREDS), 1 + rng.below(3)),
        1 => format!("{h}(X) :- {b1}(X), not {b2}(X){guard}."),
        2 => format!("{h}(X) :- {b1}(Y), d(X), X != Y{guard}."),
        3 => format!("{{ {}(X) }} :- d(X), not {b2}(X){guard}.", rng.pick(&PREDS)),
        4 => format!(":- {b1}(X), not {b2}(X){guard}."),
        5 => format!("{}(X) :- d(X), not {b2}(X){guard}.", rng.pick(&PREDS)),
        _ => format!(
            ":~ {b2}(X){guard}. [{}@{},X,{i}]",
            1 + rng.below(3),
            rng.below(2)
        ),
    }
}

/// All answer sets (sorted shown atoms), sorted; with weak constraints, the optimal
/// ones, each followed by its costs.
fn one_shot(statements: &[String], guards: &[ExternalValue]) -> Vec<String> {
    let mut text = String::from(BASE);
    for s in statements {
        text.push_str(s);
        text.push('\n');
    }
    for (i, v) in guards.iter().enumerate() {
        match v {
            ExternalValue::True => text.push_str(&format!("g({i}).\n")),
            ExternalValue::Free => text.push_str(&format!("{{ g({i}) }}.\n")),
            ExternalValue::False | ExternalValue::Release => {}
        }
    }
    let mut ctl = Control::new(all_models());
    ctl.add_text("one-shot.lp", &text);
    ctl.ground().expect("the one-shot program grounds");
    answers(&mut ctl)
}

fn guard(symbols: &mut SymbolTable, j: usize) -> Symbol {
    symbols.function_str("g", &[Symbol::int(j as i32)], false)
}

/// Runs one random sequence of steps; returns the number of solve calls. With `kind.closed` only
/// `p` and `q` are declared external, so that `r` gets rules in several steps as a
/// normal atom; the grounder then treats a `not r(X)` before any rule for `r` as true,
/// which one-shot grounding does not, and the reference is a control that closes no
/// definition instead.
fn run(seed: u64, kind: Kind) -> u32 {
    let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let open = if kind.closed {
        "#external p(X) : d(X). #external q(X) : d(X).\n"
    } else {
        OPEN
    };
    let mut ctls = [
        Cumulative::new(all_models()),
        Cumulative::new(all_models()),
        Cumulative::new(all_models()),
    ];
    for ctl in &mut ctls {
        ctl.add_text("base.lp", &format!("{BASE}{open}"));
        ctl.ground().expect("base grounds");
    }
    let mut statements: Vec<String> = Vec::new();
    // The value of guard g(i) of each step so far (a released guard stays released).
    let mut guards: Vec<ExternalValue> = Vec::new();
    let steps = 1 + rng.below(5) as usize;
    let mut solves = 0;
    // The answer sets at the step before.
    let mut before: Option<Vec<String>> = None;
    for i in 0..steps {
        let mut text = format!("#program s{i}.\n#external g({i}).\n");
        for _ in 0..1 + rng.below(3) {
            let s = statement(&mut rng, i, kind);
            text.push_str(&s);
            text.push('\n');
            statements.push(s);
        }
        let mut half = before
            .is_some()
            .then(|| ctls[2].lend_solver().expect("lends"));
        for ctl in &mut ctls {
            ctl.add_text(&format!("s{i}.lp"), &text);
            let p = part(ctl.symbols_mut(), &format!("s{i}"), Vec::new());
            ctl.ground_parts(&[p]).expect("the step grounds");
        }
        if let Some(mut h) = half.take() {
            let ctl = &mut ctls[2];
            assert_eq!(ctl.solve(&[], &mut |_, _| true).err(), Some(Error::Lent));
            let g = guard(ctl.symbols_mut(), i);
            assert_eq!(
                ctl.assign_external(g, ExternalValue::True).err(),
                Some(Error::Lent)
            );
            let mut models = Vec::new();
            h.solve(&[], &mut |m| {
                models.push(m.clone());
                true
            })
            .expect("the lent half solves");
            ctl.restore_solver(h);
            assert_eq!(
                Some(answers_of(ctl.control(), &models)),
                before,
                "lent: seed {seed}, step {i} ({kind:?}), the program before the step"
            );
            if rng.below(2) == 0 {
                ctl.absorb();
            }
        }
        guards.push(ExternalValue::False);
        // The new guard on, some old ones to another value.
        for (j, value) in guards.iter_mut().enumerate() {
            if *value == ExternalValue::Release {
                continue;
            }
            let v = if j == i {
                ExternalValue::True
            } else {
                match rng.below(6) {
                    0 => ExternalValue::Release,
                    1 => ExternalValue::Free,
                    2 => ExternalValue::False,
                    3 => ExternalValue::True,
                    _ => continue,
                }
            };
            for ctl in &mut ctls {
                let g = guard(ctl.symbols_mut(), j);
                assert!(
                    ctl.assign_external(g, v).expect("assigns"),
                    "g({j}) is an atom"
                );
            }
            *value = v;
        }
        // Closing an external's definition changes no answer set (a later rule for it
        // still counts): the first session does not.
        if kind.closed && rng.below(2) == 0 {
            let name = rng.pick(&["p", "q"]);
            let x = Symbol::int(1 + rng.below(3) as i32);
            for ctl in &mut ctls[1..] {
                let a = ctl.symbols_mut().function_str(name, &[x], false);
                ctl.close_external(a);
            }
        }
        let unclosed = cumulative_answers(&mut ctls[0]);
        let plain = cumulative_answers(&mut ctls[1]);
        let lent = cumulative_answers(&mut ctls[2]);
        let want = if kind.closed {
            unclosed.clone()
        } else {
            one_shot(&statements, &guards)
        };
        // Each control (its fact propagation kept from call to call) against the
        // reference.
        for (what, answer) in [("unclosed", &unclosed), ("plain", &plain), ("lent", &lent)] {
            assert_eq!(
                answer,
                &want,
                "{what}: seed {seed}, step {i} ({kind:?})\nstatements:\n{}\nguards: {guards:?}",
                statements.join("\n")
            );
        }
        // A second call without changes sees the same answer sets.
        if rng.below(4) == 0 {
            assert_eq!(
                cumulative_answers(&mut ctls[1]),
                plain,
                "seed {seed}, step {i}, again"
            );
            solves += 1;
        }
        before = Some(plain);
        solves += 1;
    }
    solves
}

/// Runs 300 random sequences of `kind` and prints the number of solve calls.
fn sequences(kind: Kind) {
    let solves: u32 = (0..300).map(|seed| run(seed, kind)).sum();
    println!("{kind:?}: {solves} solve calls");
}

#[test]
fn cumulative_controls_equal_one_shot_grounding() {
    for acyclic in [false, true] {
        for optimize in [false, true] {
            let kind = Kind {
                acyclic,
                optimize,
                closed: false,
            };
            sequences(kind);
        }
    }
}

#[test]
fn closed_definitions_and_normal_atoms_defined_in_several_steps() {
    for optimize in [false, true] {
        sequences(Kind {
            acyclic: false,
            optimize,
            closed: true,
        });
    }
}

#[test]
fn a_released_guard_retracts_its_rules() {
    let mut ctl = Cumulative::new(all_models());
    ctl.add_text(
        "t.lp",
        "#external a(X) : X = 1..2.\n#program now(k).\n#external g(k).\na(k) :- g(k).\n#show a/1.",
    );
    ctl.ground().expect("grounds");
    let p = part(ctl.symbols_mut(), "now", vec![Symbol::int(1)]);
    ctl.ground_parts(&[p]).expect("grounds");
    let g1 = guard(ctl.symbols_mut(), 1);
    ctl.assign_external(g1, ExternalValue::True)
        .expect("assigns");
    assert_eq!(cumulative_answers(&mut ctl), ["a(1)"]);
    // Step 2 redefines nothing of step 1, but a(2) gets its rule only now.
    let p = part(ctl.symbols_mut(), "now", vec![Symbol::int(2)]);
    ctl.ground_parts(&[p]).expect("grounds");
    let g2 = guard(ctl.symbols_mut(), 2);
    ctl.release_external(g1).expect("releases");
    ctl.assign_external(g2, ExternalValue::True)
        .expect("assigns");
    assert_eq!(cumulative_answers(&mut ctl), ["a(2)"]);
    assert_eq!(ctl.live_rules(), 1, "the rule of g(1) is pruned");
}

#[test]
fn the_live_program_has_the_rules_the_control_the_rest() {
    let mut ctl = Cumulative::new(all_models());
    ctl.add_text("t.lp", "{ a }. b :- a. #show a/0. #show b/0.");
    ctl.ground().expect("grounds");
    assert_eq!(ctl.control().program().rules.len(), 0);
    assert_eq!(ctl.control().program().outputs.len(), 2);
    assert_eq!(ctl.live_rules(), 2);
    assert_eq!(cumulative_answers(&mut ctl), ["", "a b"]);
    // The same program in a plain control.
    let mut plain = Control::new(all_models());
    plain.add_text("t.lp", "{ a }. b :- a. #show a/0. #show b/0.");
    plain.ground().expect("grounds");
    assert_eq!(answers(&mut plain), ["", "a b"]);
}
