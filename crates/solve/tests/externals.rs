//! Externals as clasp 5.8 reads them: an external atom that a rule can support is not
//! external, a release is final, and an external that gets such a rule in a later step
//! stops being external. Every expected set below was checked with
//! `clingo 0 FILE.aspif` (the files are in `tests/regressions/` where noted).

use aspire_program::{ExternalValue, GroundProgram, HeadKind, Rule, WeightedLit};
use aspire_solve::{SolveConfig, Solver};

mod common;
use common::{all_models, models_of};

fn w(a: aspire_program::AtomLit, weight: i64) -> WeightedLit {
    WeightedLit::new(a, weight)
}

/// `#external a.  a :- b.  {b}.` The rule defines `a`: {} and {a, b}
/// (`solve-external-defined-false.lp`).
#[test]
fn a_rule_defines_an_external() {
    let mut p = GroundProgram::new();
    let a = p.new_atom();
    let b = p.new_atom();
    p.add_external(a, ExternalValue::False);
    p.add_normal(a, vec![b.pos()]);
    p.add_choice(vec![b], vec![]);
    assert_eq!(all_models(&p), vec![vec![], vec![a, b]]);
}

/// `#external a. [true]  a :- b, c.  {b}.  c :- a.` `a` is defined and unfounded:
/// {} and {b} (`solve-external-defined-true.lp`).
#[test]
fn a_defined_external_needs_support() {
    let mut p = GroundProgram::new();
    let a = p.new_atom();
    let b = p.new_atom();
    let c = p.new_atom();
    p.add_external(a, ExternalValue::True);
    p.add_normal(a, vec![b.pos(), c.pos()]);
    p.add_choice(vec![b], vec![]);
    p.add_normal(c, vec![a.pos()]);
    assert_eq!(all_models(&p), vec![vec![], vec![b]]);
}

/// `#external a2. [true]  a1 ; a2.`: {a1} and {a2} (`solve-external-true-disjunction.lp`).
#[test]
fn a_disjunction_defines_an_external() {
    let mut p = GroundProgram::new();
    let a1 = p.new_atom();
    let a2 = p.new_atom();
    p.add_external(a2, ExternalValue::True);
    p.add_rule(Rule {
        kind: HeadKind::Disjunctive,
        head: vec![a1, a2],
        body: aspire_program::Body::Normal(vec![]),
    });
    assert_eq!(all_models(&p), vec![vec![a1], vec![a2]]);
}

/// `a1 ; a2 :- a1.  a1 :- 0 <= [a2=3].  #external a2. [free]`: the disjunction is
/// satisfied by its own body, so `a2` stays a free external: {a1} and {a1, a2}
/// (`solve-external-free-disjunctive-head.aspif`).
#[test]
fn a_satisfied_disjunction_leaves_the_external() {
    let mut p = GroundProgram::new();
    let a1 = p.new_atom();
    let a2 = p.new_atom();
    p.add_rule(Rule {
        kind: HeadKind::Disjunctive,
        head: vec![a1, a2],
        body: aspire_program::Body::Normal(vec![a1.pos()]),
    });
    p.add_weight_rule(HeadKind::Disjunctive, vec![a1], 0, vec![w(a2.pos(), 3)]);
    p.add_external(a2, ExternalValue::Free);
    assert_eq!(all_models(&p), vec![vec![a1], vec![a1, a2]]);
}

/// `#external a. [release]  #external a. [free]`: the release is final: {}
/// (`solve-external-release-final.aspif`).
#[test]
fn a_release_is_final() {
    let mut p = GroundProgram::new();
    let a = p.new_atom();
    p.add_external(a, ExternalValue::Release);
    p.add_external(a, ExternalValue::Free);
    assert_eq!(all_models(&p), vec![vec![]]);
}

/// `a2 ; a3 :- 1 <= [a3=3, a2=3].  #external a3. [free]`: clasp counts the rule as a
/// support of `a3` (each head atom is judged on its own), so `a3` is not external and
/// the only answer set is {} (`verify-external-weight-body.aspif`).
#[test]
fn a_disjunction_with_a_weight_body_defines_an_external() {
    let mut p = GroundProgram::new();
    let a2 = p.new_atom();
    let a3 = p.new_atom();
    p.add_weight_rule(
        HeadKind::Disjunctive,
        vec![a2, a3],
        1,
        vec![w(a3.pos(), 3), w(a2.pos(), 3)],
    );
    p.add_external(a3, ExternalValue::Free);
    assert_eq!(all_models(&p), vec![vec![]]);
}

/// `a ; b :- 3 <= [b=3, c=1, a=1].  {c}.  #external a. [free]`: the body needs `b`, the
/// rule is satisfied and dropped, `a` stays external: {}, {a}, {c}, {a, c} (clingo).
#[test]
fn a_weight_body_that_needs_a_head_atom_leaves_the_external() {
    let mut p = GroundProgram::new();
    let a = p.new_atom();
    let b = p.new_atom();
    let c = p.new_atom();
    p.add_weight_rule(
        HeadKind::Disjunctive,
        vec![a, b],
        3,
        vec![w(b.pos(), 3), w(c.pos(), 1), w(a.pos(), 1)],
    );
    p.add_choice(vec![c], vec![]);
    p.add_external(a, ExternalValue::Free);
    assert_eq!(all_models(&p), vec![vec![], vec![a], vec![a, c], vec![c]]);
}

/// `{h} :- 2 <= [h=1, not h=1, b=1].  {b}.  #external h. [free]`: clasp keeps `h` in
/// the choice head, so `h` is not external: {} and {b} (clingo).
#[test]
fn a_choice_with_a_weight_body_defines_an_external() {
    let mut p = GroundProgram::new();
    let h = p.new_atom();
    let b = p.new_atom();
    p.add_weight_rule(
        HeadKind::Choice,
        vec![h],
        2,
        vec![w(h.pos(), 1), w(h.neg(), 1), w(b.pos(), 1)],
    );
    p.add_choice(vec![b], vec![]);
    p.add_external(h, ExternalValue::Free);
    assert_eq!(all_models(&p), vec![vec![], vec![b]]);
}

/// `h :- 2 <= [h=1, not h=1, b=1].  {b}.  #external h. [free]`: without `h`'s own
/// literals the body cannot reach 2, so `h` stays external: {}, {h}, {b, h} (clingo).
#[test]
fn a_single_head_weight_rule_that_needs_its_head_leaves_the_external() {
    let mut p = GroundProgram::new();
    let h = p.new_atom();
    let b = p.new_atom();
    p.add_weight_rule(
        HeadKind::Disjunctive,
        vec![h],
        2,
        vec![w(h.pos(), 1), w(h.neg(), 1), w(b.pos(), 1)],
    );
    p.add_choice(vec![b], vec![]);
    p.add_external(h, ExternalValue::Free);
    assert_eq!(all_models(&p), vec![vec![], vec![h], vec![h, b]]);
}

/// Step 1: `#external a. [true]  a :- a.` (`a` stays external: the rule cannot support
/// it). Step 2: `{b}.  a :- b.` defines `a`, which is then no longer external:
/// {} and {a, b} (clingo's multi-shot semantics).
#[test]
fn a_later_rule_defines_an_external() {
    let mut p = GroundProgram::new();
    let a = p.new_atom();
    p.add_external(a, ExternalValue::True);
    p.add_normal(a, vec![a.pos()]);
    let config = SolveConfig {
        models: 0,
        ..SolveConfig::default()
    };
    let mut s = Solver::new(&p, &config).expect("a valid program");
    assert_eq!(models_of(&mut s), vec![vec![a]]);
    let mut q = GroundProgram::new();
    q.atom_count = 1;
    let b = q.new_atom();
    q.add_choice(vec![b], vec![]);
    q.add_normal(a, vec![b.pos()]);
    s.add_program(&q).expect("a defines an external");
    assert_eq!(models_of(&mut s), vec![vec![], vec![a, b]]);
}

/// Step 1: `#external a. [true]`. Step 2: `a :- b.  b :- a.  {c}.` defines `a` by a
/// positive loop, so `a` and `b` are unfounded: {} and {c}.
#[test]
fn a_later_loop_through_an_external_is_unfounded() {
    let mut p = GroundProgram::new();
    let a = p.new_atom();
    p.add_external(a, ExternalValue::True);
    let config = SolveConfig {
        models: 0,
        ..SolveConfig::default()
    };
    let mut s = Solver::new(&p, &config).expect("a valid program");
    assert_eq!(models_of(&mut s), vec![vec![a]]);
    let mut q = GroundProgram::new();
    q.atom_count = 1;
    let b = q.new_atom();
    let c = q.new_atom();
    q.add_normal(a, vec![b.pos()]);
    q.add_normal(b, vec![a.pos()]);
    q.add_choice(vec![c], vec![]);
    s.add_program(&q).expect("a defines an external");
    assert_eq!(models_of(&mut s), vec![vec![], vec![c]]);
}
