//! Unfounded-set reasoning on hand-built non-tight programs, with the expected answer
//! sets derived independently (by hand or by brute force in the test).

use aspire_program::{Atom, GroundProgram, HeadKind, WeightedLit};

mod common;
use common::all_models;

/// `{b}. a :- 1 ≤ #sum{1: a; 1: b}.` The weight body sources `a` through `b`; once `a` is
/// sourced, `a` itself must not count towards the body (it depends on it), so with `b`
/// false, `a` is unfounded. Answer sets: `{}` and `{a, b}`.
#[test]
fn weight_body_does_not_source_itself_circularly() {
    let mut p = GroundProgram::new();
    let a = p.new_atom();
    let b = p.new_atom();
    p.add_choice(vec![b], vec![]);
    p.add_weight_rule(
        HeadKind::Disjunctive,
        vec![a],
        1,
        vec![WeightedLit::new(a.pos(), 1), WeightedLit::new(b.pos(), 1)],
    );
    assert_eq!(all_models(&p), vec![vec![], vec![a, b]]);
}

/// The fuzz-found program (seed 1, program 4 of `fuzz_diff.py`), reduced: `{p} :- r.
/// {q} :- r. r :- 2 ≤ #sum{1: p; 1: q; 2: r}.` Every support of `r` is circular
/// (through `p`, `q` or `r` itself), so the only answer set is `{}`.
#[test]
fn loop_through_weight_body_and_choices_is_unfounded() {
    let mut p = GroundProgram::new();
    let pa = p.new_atom();
    let qa = p.new_atom();
    let r = p.new_atom();
    p.add_choice(vec![pa], vec![r.pos()]);
    p.add_choice(vec![qa], vec![r.pos()]);
    p.add_weight_rule(
        HeadKind::Disjunctive,
        vec![r],
        2,
        vec![
            WeightedLit::new(pa.pos(), 1),
            WeightedLit::new(qa.pos(), 1),
            WeightedLit::new(r.pos(), 2),
        ],
    );
    assert_eq!(all_models(&p), vec![Vec::<Atom>::new()]);
}
