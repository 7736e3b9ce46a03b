//! The live program's kept fact propagation against propagation from scratch, and its
//! releases.

use super::*;
use aspire_program::propagate::{propagate, without_rules};
use aspire_program::{AtomLit, Body, WeightedLit};

/// Whether the body of `r` is a plain conjunction.
fn normal(r: &Rule) -> bool {
    matches!(r.body, Body::Normal(_))
}

fn atom(i: u32) -> Atom {
    Atom::new(i)
}

/// `1 :- 2.  3 :- not 2.  2 ; 3 :- 1.` with `#external 2. [true]`.
fn guarded() -> GroundProgram {
    let mut p = GroundProgram::new();
    p.atom_count = 3;
    p.rules.push(Rule::normal(atom(1), vec![atom(2).pos()]));
    p.rules.push(Rule::normal(atom(3), vec![atom(2).neg()]));
    p.rules.push(Rule::disjunctive(
        vec![atom(2), atom(3)],
        vec![atom(1).pos()],
    ));
    p.externals.push(External {
        atom: atom(2),
        value: ExternalValue::True,
    });
    p
}

#[test]
fn release_prunes_rules_that_need_the_atom() {
    let mut c = Live::default();
    c.append(&mut guarded());
    assert_eq!(c.live_rules(), 3);
    c.release(atom(2));
    // `1 :- 2.` is gone, `3 :- not 2.` stays, `2 ; 3 :- 1.` is `3 :- 1.`.
    assert_eq!(c.live_rules(), 2);
    assert!(c.live.rules.iter().all(normal));
    assert!(c.live.rules.iter().all(|r| !r.head.contains(&atom(2))));
    assert_eq!(c.rules_of[3], 2);
    assert_eq!(c.rules_of[1], 0);
    assert!(!c.assign(atom(2), ExternalValue::True));
}

/// A small deterministic generator (SplitMix64).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}

/// A random program over `n` atoms (the generator of `aspire_program`'s propagation
/// test): facts, normal, choice, disjunctive and weight
/// rules, constraints, and externals of every value.
fn random_program(rng: &mut Rng, n: u32) -> GroundProgram {
    let mut p = GroundProgram::new();
    let atoms: Vec<Atom> = (0..n).map(|_| p.new_atom()).collect();
    let pick = |rng: &mut Rng| atoms[rng.below(n as u64) as usize];
    let body = |rng: &mut Rng| -> Vec<AtomLit> {
        (0..rng.below(3))
            .map(|_| {
                let a = pick(rng);
                if rng.below(3) == 0 { a.neg() } else { a.pos() }
            })
            .collect()
    };
    for _ in 0..rng.below(3 * n as u64) + 1 {
        match rng.below(12) {
            0..=1 => p.add_fact(pick(rng)),
            2..=5 => {
                let (h, b) = (pick(rng), body(rng));
                p.add_normal(h, b);
            }
            6 => {
                let (h, b) = (vec![pick(rng), pick(rng)], body(rng));
                p.add_choice(h, b);
            }
            7 => {
                let (h, b) = (vec![pick(rng), pick(rng)], body(rng));
                p.add_rule(Rule::disjunctive(h, b));
            }
            8 => {
                let b = body(rng);
                if !b.is_empty() {
                    p.add_constraint(b);
                }
            }
            9 => {
                let h = pick(rng);
                let lits: Vec<WeightedLit> = body(rng)
                    .into_iter()
                    .map(|lit| WeightedLit {
                        lit,
                        weight: rng.below(3) as i64 + 1,
                    })
                    .collect();
                let bound = rng.below(4) as i64;
                p.add_rule(Rule {
                    kind: HeadKind::Disjunctive,
                    head: vec![h],
                    body: Body::Weight { bound, lits },
                });
            }
            _ => {
                let value = [
                    ExternalValue::True,
                    ExternalValue::False,
                    ExternalValue::Free,
                ][rng.below(3) as usize];
                p.add_external(pick(rng), value);
            }
        }
    }
    p
}

/// The program a plain solver is built from, computed from scratch: the live
/// rules (the retired ones out) and the values' rules, after `simplify::propagate`.
fn from_scratch(c: &Live) -> GroundProgram {
    let mut p = without_rules(&c.live);
    p.rules = c
        .live
        .rules
        .iter()
        .zip(&c.retired)
        .filter(|(_, retired)| !**retired)
        .map(|(r, _)| r.clone())
        .collect();
    for External { atom: a, value: v } in c.sorted_values() {
        match v {
            ExternalValue::True => p.rules.push(Rule::fact(a)),
            ExternalValue::Free if c.rules_of[a.get() as usize] == 0 => {
                p.externals.push(External { atom: a, value: v })
            }
            ExternalValue::Free => p.rules.push(Rule::choice(vec![a], Vec::new())),
            ExternalValue::False | ExternalValue::Release => {}
        }
    }
    propagate(&p).into_owned()
}

/// `p` with its rules as a set (sorted, without repeats): which rule of an atom
/// made it true, and so where its fact is, depends on the order of propagation.
fn normalised(mut p: GroundProgram) -> GroundProgram {
    p.rules.sort_by_cached_key(|r| format!("{r:?}"));
    p.rules.dedup();
    p
}

/// The program a plain solver would be built from, copied; the live program must
/// be the same after the loan.
fn solver_program(c: &mut Live) -> GroundProgram {
    let before = c.live.clone();
    let lent = c.lend();
    let program = lent.program.clone();
    lent.give_back(&mut c.live);
    assert_eq!(c.live, before, "the loan changed the live program");
    program
}

/// A random grounding step over atoms `1..=n` (`simplify`'s random programs:
/// rules of every kind, externals of every value) with some releases.
fn random_step(rng: &mut Rng, n: u32) -> GroundProgram {
    let mut p = random_program(rng, n);
    for _ in 0..rng.below(2) {
        p.add_external(atom(1 + rng.below(n as u64) as u32), ExternalValue::Release);
    }
    p
}

#[test]
fn the_kept_propagation_equals_one_from_scratch() {
    let mut rng = Rng(11);
    // Per kind of run (closed, open): solve calls after the first, rebuilds
    // after the first.
    let (mut later, mut extra) = ([0u32; 2], [0u32; 2]);
    for run in 0..3000 {
        let mut solves = 0;
        let mut c = Live::default();
        let mut log: Vec<String> = Vec::new();
        let mut n = 2 + rng.below(4) as u32;
        let open = run % 2 == 0;
        for step in 0..1 + rng.below(8) {
            if rng.below(3) == 0 {
                n += 1 + rng.below(3) as u32;
            }
            let mut st = random_step(&mut rng, n);
            if step == 0 && open {
                // Every atom external from the start, as in the AIA agent's steps:
                // the kept propagation follows without rebuilds but for releases.
                st.atom_count = n + 24;
                for a in 1..=n + 24 {
                    st.add_external(atom(a), ExternalValue::False);
                }
            }
            log.push(format!("append {:?} ext {:?}", st.rules, st.externals));
            c.append(&mut st);
            for _ in 0..rng.below(3) {
                let a = atom(1 + rng.below(n as u64) as u32);
                let v = [
                    ExternalValue::Release,
                    ExternalValue::True,
                    ExternalValue::Free,
                    ExternalValue::False,
                ][rng.below(4) as usize];
                log.push(format!("assign {a:?} {v:?}"));
                c.assign(a, v);
            }
            if rng.below(3) > 0 {
                let got = normalised(solver_program(&mut c));
                let want = normalised(from_scratch(&c));
                assert_eq!(
                    got,
                    want,
                    "run {run}, step {step}: {:?}\n{}",
                    c.live,
                    log.join("\n")
                );
                log.push("solve".into());
                solves += 1;
            }
        }
        if solves > 0 {
            let rebuilds = c.facts.as_ref().map_or(0, |f| f.rebuilds());
            later[usize::from(open)] += solves - 1;
            extra[usize::from(open)] += rebuilds - 1;
        }
    }
    println!("(closed, open) runs: {extra:?} rebuilds in {later:?} later solve calls");
    // Where every atom is external, only a release of a true atom rebuilds.
    assert!(
        2 * extra[1] < later[1],
        "{extra:?} rebuilds in {later:?} later solve calls"
    );
}

#[test]
fn a_release_retires_rules_in_place_when_propagation_follows() {
    let mut c = Live::default();
    c.append(&mut guarded());
    // The first solver program builds the kept propagation.
    assert_eq!(
        normalised(solver_program(&mut c)),
        normalised(from_scratch(&c))
    );
    c.release(atom(2));
    assert_eq!(c.live_rules(), 2);
    assert_eq!(c.live.rules.len(), 3, "retired in place");
    assert_eq!(c.retired, [true, false, false]);
    // `3 :- not 2.` is the fact `3.`; `3 :- 1.` has a body without rules.
    let q = solver_program(&mut c);
    assert_eq!(normalised(q.clone()), normalised(from_scratch(&c)));
    assert_eq!(q.rules, vec![Rule::fact(atom(3))]);
    assert_eq!(c.facts.as_ref().map(|f| f.rebuilds()), Some(1));
}
