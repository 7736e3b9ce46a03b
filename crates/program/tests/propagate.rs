//! Fact propagation keeps the answer sets: random programs of every kind of rule and
//! external, solved before and after [`propagate`].

use aspire_program::propagate::propagate;
use aspire_program::{
    Atom, AtomLit, Body, ExternalValue, GroundProgram, HeadKind, Rule, WeightedLit,
};
use aspire_solve::{SolveConfig, Solver};

/// All answer sets (true atoms), sorted.
fn answer_sets(p: &GroundProgram) -> Vec<Vec<Atom>> {
    let config = SolveConfig {
        models: 0,
        ..SolveConfig::default()
    };
    let mut s = Solver::new(p, &config).expect("a valid program");
    let mut out = Vec::new();
    s.solve(&[], &mut |m| {
        out.push(m.atoms.clone());
        true
    });
    out.sort();
    out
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

/// A random program over `n` atoms: facts, normal, choice, disjunctive and weight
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

#[test]
fn propagation_keeps_the_answer_sets() {
    let mut rng = Rng(7);
    for round in 0..5000 {
        let n = 2 + (round % 9) as u32;
        let p = random_program(&mut rng, n);
        let q = propagate(&p);
        assert_eq!(
            answer_sets(&p),
            answer_sets(&q),
            "round {round}: {p:?}\nsimplified: {q:?}"
        );
    }
}
