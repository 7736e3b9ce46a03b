//! Tests of the solver's techniques through its public interface, each against an
//! independent computation: Hamiltonian cycles (non-tight, the unfounded-set check)
//! counted by brute force over permutations; weight bodies against a brute-force
//! stable-model checker; several program steps with externals; repeated enumeration;
//! minimality of disjunctive programs; acyclicity (`#edge`) against brute force over
//! edge sets.

use aspire_cdcl::Rng;
use aspire_program::{
    Atom, AtomLit, Edge, ExternalValue, GroundProgram, HeadKind, Rule, WeightedLit,
};
use aspire_solve::{SolveConfig, Solver};

mod common;
use common::{all_models, models_of};

fn ones(lits: &[AtomLit]) -> Vec<WeightedLit> {
    lits.iter().map(|&l| WeightedLit::new(l, 1)).collect()
}

/// A random digraph on `n` nodes (no self-loops), as a list of edges.
fn digraph(n: usize, rng: &mut Rng) -> Vec<(usize, usize)> {
    let mut edges = Vec::new();
    for x in 0..n {
        for y in 0..n {
            if x != y && rng.below(100) < 55 {
                edges.push((x, y));
            }
        }
    }
    edges
}

/// The number of Hamiltonian cycles of a digraph (cycles through node 0, each counted
/// once), by trying every order of the other nodes.
fn count_cycles(n: usize, edges: &[(usize, usize)]) -> usize {
    let has = |x: usize, y: usize| edges.contains(&(x, y));
    fn extend(
        path: &mut Vec<usize>,
        used: &mut [bool],
        n: usize,
        has: &dyn Fn(usize, usize) -> bool,
    ) -> usize {
        let last = *path.last().expect("the path starts at node 0");
        if path.len() == n {
            return has(last, 0) as usize;
        }
        let mut count = 0;
        for y in 1..n {
            if !used[y] && has(last, y) {
                used[y] = true;
                path.push(y);
                count += extend(path, used, n, has);
                path.pop();
                used[y] = false;
            }
        }
        count
    }
    let mut used = vec![false; n];
    used[0] = true;
    extend(&mut vec![0], &mut used, n, &has)
}

/// The ground program of the Hamiltonian-cycle encoding of the benchmark suite:
/// `{hc(X,Y)}`, exactly one chosen edge out of and into every node,
/// `r(Y) :- hc(0,Y). r(Y) :- r(X), hc(X,Y).` and `:- not r(Y)`. With `weight_reach`
/// the recursion goes through a weight body instead:
/// `r(Y) :- 1 ≤ #sum{1 : via(X,Y)}. via(X,Y) :- r(X), hc(X,Y).`
fn hamiltonian_program(n: usize, edges: &[(usize, usize)], weight_reach: bool) -> GroundProgram {
    let mut p = GroundProgram::new();
    let hc: Vec<Atom> = edges.iter().map(|_| p.new_atom()).collect();
    let r: Vec<Atom> = (0..n).map(|_| p.new_atom()).collect();
    p.add_choice(hc.clone(), vec![]);
    for v in 0..n {
        for side in 0..2 {
            let lits: Vec<AtomLit> = edges
                .iter()
                .zip(&hc)
                .filter(|((x, y), _)| if side == 0 { *x == v } else { *y == v })
                .map(|(_, a)| a.pos())
                .collect();
            // :- not 1 ≤ #count{lits}.  :- 2 ≤ #count{lits}.
            let some = p.new_atom();
            p.add_weight_rule(HeadKind::Disjunctive, vec![some], 1, ones(&lits));
            p.add_constraint(vec![some.neg()]);
            p.add_weight_rule(HeadKind::Disjunctive, vec![], 2, ones(&lits));
        }
    }
    let mut via: Vec<Vec<AtomLit>> = vec![Vec::new(); n];
    for (&(x, y), &e) in edges.iter().zip(&hc) {
        let body = if x == 0 {
            vec![e.pos()]
        } else {
            vec![r[x].pos(), e.pos()]
        };
        if weight_reach {
            let v = p.new_atom();
            p.add_normal(v, body);
            via[y].push(v.pos());
        } else {
            p.add_normal(r[y], body);
        }
    }
    for y in 0..n {
        if weight_reach {
            p.add_weight_rule(HeadKind::Disjunctive, vec![r[y]], 1, ones(&via[y]));
        }
        p.add_constraint(vec![r[y].neg()]);
    }
    p
}

#[test]
fn hamiltonian_cycles_are_counted_exactly() {
    let mut rng = Rng::new(7);
    let mut nonzero = 0;
    for round in 0..40 {
        let n = 3 + round % 5;
        let edges = digraph(n, &mut rng);
        let expected = count_cycles(n, &edges);
        nonzero += (expected > 0) as usize;
        for weight_reach in [false, true] {
            let p = hamiltonian_program(n, &edges, weight_reach);
            let got = all_models(&p).len();
            assert_eq!(
                got, expected,
                "round {round}: n = {n}, edges {edges:?}, weight bodies: {weight_reach}"
            );
        }
    }
    assert!(
        nonzero > 10,
        "the graphs have cycles often enough ({nonzero})"
    );
}

/// A random rule of a brute-force-checkable program over atoms `1..=n`.
#[derive(Clone, Debug)]
enum TestRule {
    Normal(Option<usize>, Vec<(usize, bool)>),
    Choice(Vec<usize>, Vec<(usize, bool)>),
    Weight(Option<usize>, i64, Vec<(usize, bool, i64)>),
}

fn random_rules(n: usize, rng: &mut Rng) -> Vec<TestRule> {
    let lit = |rng: &mut Rng| (1 + rng.below(n as u64) as usize, rng.below(3) != 0);
    let mut rules = Vec::new();
    for _ in 0..(3 + rng.below(6)) {
        let head = |rng: &mut Rng| (rng.below(5) != 0).then(|| 1 + rng.below(n as u64) as usize);
        match rng.below(3) {
            0 => {
                let h = head(rng);
                let body = (0..rng.below(4)).map(|_| lit(rng)).collect();
                rules.push(TestRule::Normal(h, body));
            }
            1 => {
                let hs = (0..1 + rng.below(2))
                    .map(|_| 1 + rng.below(n as u64) as usize)
                    .collect();
                let body = (0..rng.below(3)).map(|_| lit(rng)).collect();
                rules.push(TestRule::Choice(hs, body));
            }
            _ => {
                let h = head(rng);
                let lits: Vec<(usize, bool, i64)> = (0..2 + rng.below(3))
                    .map(|_| {
                        let (a, pos) = lit(rng);
                        (a, pos, 1 + rng.below(3) as i64)
                    })
                    .collect();
                let total: i64 = lits.iter().map(|t| t.2).sum();
                let bound = 1 + rng.below(total as u64) as i64;
                rules.push(TestRule::Weight(h, bound, lits));
            }
        }
    }
    rules
}

/// Whether `m` (a bit set over atoms `1..=n`) is a stable model: it satisfies every
/// rule, and it is the least model of the reduct (negative literals evaluated in `m`;
/// a choice rule derives its head atoms that are in `m`; weight bodies with positive
/// weights and a lower bound are monotone, so the least model is a fixpoint).
fn is_stable(rules: &[TestRule], m: u32) -> bool {
    let holds = |set: u32, (a, pos): (usize, bool)| ((set >> a) & 1 == 1) == pos;
    // In the reduct, a positive literal is read in `i`, a negative one in `m`.
    let reduct = |i: u32, (a, pos): (usize, bool)| {
        if pos {
            (i >> a) & 1 == 1
        } else {
            (m >> a) & 1 == 0
        }
    };
    let weight_holds =
        |eval: &dyn Fn((usize, bool)) -> bool, bound: i64, lits: &[(usize, bool, i64)]| {
            lits.iter()
                .filter(|&&(a, p, _)| eval((a, p)))
                .map(|t| t.2)
                .sum::<i64>()
                >= bound
        };
    // The rules hold in m.
    for r in rules {
        let ok = match r {
            TestRule::Normal(h, b) => {
                !b.iter().all(|&l| holds(m, l)) || h.is_some_and(|h| (m >> h) & 1 == 1)
            }
            TestRule::Choice(..) => true,
            TestRule::Weight(h, bound, lits) => {
                !weight_holds(&|l| holds(m, l), *bound, lits)
                    || h.is_some_and(|h| (m >> h) & 1 == 1)
            }
        };
        if !ok {
            return false;
        }
    }
    let mut i = 0u32;
    loop {
        let mut next = i;
        for r in rules {
            match r {
                TestRule::Normal(Some(h), b) if b.iter().all(|&l| reduct(i, l)) => next |= 1 << h,
                TestRule::Choice(hs, b) if b.iter().all(|&l| reduct(i, l)) => {
                    for &h in hs {
                        next |= m & (1 << h);
                    }
                }
                TestRule::Weight(Some(h), bound, lits)
                    if weight_holds(&|l| reduct(i, l), *bound, lits) =>
                {
                    next |= 1 << h
                }
                _ => {}
            }
        }
        if next == i {
            return i == m;
        }
        i = next;
    }
}

#[test]
fn weight_bodies_give_the_stable_models_of_brute_force() {
    let n = 6;
    let mut rng = Rng::new(42);
    let mut with_models = 0;
    for round in 0..400 {
        let rules = random_rules(n, &mut rng);
        let mut p = GroundProgram::new();
        let atoms: Vec<Atom> = (0..n).map(|_| p.new_atom()).collect();
        let al = |(a, pos): (usize, bool)| {
            if pos {
                atoms[a - 1].pos()
            } else {
                atoms[a - 1].neg()
            }
        };
        for r in &rules {
            match r {
                TestRule::Normal(h, b) => {
                    let body = b.iter().map(|&l| al(l)).collect();
                    match h {
                        Some(h) => p.add_normal(atoms[h - 1], body),
                        None => p.add_constraint(body),
                    }
                }
                TestRule::Choice(hs, b) => p.add_choice(
                    hs.iter().map(|&h| atoms[h - 1]).collect(),
                    b.iter().map(|&l| al(l)).collect(),
                ),
                TestRule::Weight(h, bound, lits) => {
                    let wl = lits
                        .iter()
                        .map(|&(a, pos, w)| WeightedLit::new(al((a, pos)), w))
                        .collect();
                    p.add_weight_rule(
                        HeadKind::Disjunctive,
                        h.iter().map(|&h| atoms[h - 1]).collect(),
                        *bound,
                        wl,
                    );
                }
            }
        }
        let mut expected: Vec<Vec<Atom>> = (0..1u32 << n)
            .map(|m| m << 1)
            .filter(|&m| is_stable(&rules, m))
            .map(|m| {
                (1..=n)
                    .filter(|&a| (m >> a) & 1 == 1)
                    .map(|a| atoms[a - 1])
                    .collect()
            })
            .collect();
        expected.sort();
        with_models += !expected.is_empty() as usize;
        assert_eq!(all_models(&p), expected, "round {round}: {rules:?}");
    }
    assert!(
        with_models > 100,
        "enough programs have models ({with_models})"
    );
}

#[test]
fn programs_grow_over_steps_with_externals() {
    let config = SolveConfig {
        models: 0,
        ..SolveConfig::default()
    };
    // Step 1: {a}. b :- a. c :- e. #external e.
    let mut p1 = GroundProgram::new();
    let a = p1.new_atom();
    let b = p1.new_atom();
    let c = p1.new_atom();
    let e = p1.new_atom();
    p1.add_choice(vec![a], vec![]);
    p1.add_normal(b, vec![a.pos()]);
    p1.add_normal(c, vec![e.pos()]);
    p1.add_external(e, ExternalValue::False);
    let mut s = Solver::new(&p1, &config).expect("a valid program");
    assert_eq!(models_of(&mut s), vec![vec![], vec![a, b]]);
    s.assign_external(e, ExternalValue::True);
    assert_eq!(models_of(&mut s), vec![vec![a, b, c, e], vec![c, e]]);

    // Step 2, over new atoms: d :- b, not c. {f}. :- f, not a.
    let mut p2 = GroundProgram::new();
    p2.atom_count = 4;
    let d = p2.new_atom();
    let f = p2.new_atom();
    p2.add_normal(d, vec![b.pos(), c.neg()]);
    p2.add_choice(vec![f], vec![]);
    p2.add_constraint(vec![f.pos(), a.neg()]);
    s.add_program(&p2).expect("new atoms may get rules");
    assert_eq!(
        models_of(&mut s),
        vec![vec![a, b, c, e], vec![a, b, c, e, f], vec![c, e]]
    );
    s.assign_external(e, ExternalValue::False);
    assert_eq!(
        models_of(&mut s),
        vec![vec![], vec![a, b, d], vec![a, b, d, f]]
    );
    // Assumptions combine with the externals.
    let mut under = Vec::new();
    s.solve(&[f.pos()], &mut |m| {
        under.push(m.atoms.clone());
        true
    });
    assert_eq!(under, vec![vec![a, b, d, f]]);

    // Step 3: a rule for the still external e (e :- f.) and `#external e. [free]`. A
    // rule can support e, so e is external no longer (clasp 5.8; the expected sets are
    // clingo's, through its multi-shot API): e holds exactly when f does, and c with it.
    let mut p3 = GroundProgram::new();
    p3.atom_count = 6;
    p3.add_normal(e, vec![f.pos()]);
    p3.add_external(e, ExternalValue::Free);
    s.add_program(&p3).expect("an external may get rules");
    let defined = vec![vec![], vec![a, b, c, e, f], vec![a, b, d]];
    assert_eq!(models_of(&mut s), defined);
    // Releasing or assigning it has no effect any more.
    s.assign_external(e, ExternalValue::Release);
    assert_eq!(models_of(&mut s), defined);
    s.assign_external(e, ExternalValue::True);
    assert_eq!(models_of(&mut s), defined);

    // A rule for an atom of an earlier step that is not external is an error.
    let mut p4 = GroundProgram::new();
    p4.atom_count = 6;
    p4.add_normal(b, vec![]);
    assert!(s.add_program(&p4).is_err());
}

#[test]
fn enumeration_repeats_in_every_call() {
    // `{a; b}.`, solved three times, then under assumptions, then again: a flipped
    // decision of one call must not restrict the next.
    let mut p = GroundProgram::new();
    let a = p.new_atom();
    let b = p.new_atom();
    p.add_choice(vec![a, b], vec![]);
    let config = SolveConfig {
        models: 0,
        ..SolveConfig::default()
    };
    let mut s = Solver::new(&p, &config).expect("a valid program");
    let all = vec![vec![], vec![a], vec![a, b], vec![b]];
    for call in 0..3 {
        assert_eq!(models_of(&mut s), all, "call {call}");
    }
    let mut under = Vec::new();
    s.solve(&[a.neg()], &mut |m| {
        under.push(m.atoms.clone());
        true
    });
    under.sort();
    assert_eq!(under, vec![vec![], vec![b]]);
    assert_eq!(models_of(&mut s), all);
}

/// Builds a program from rules over atoms `1..=n` written as (kind, head, body) with
/// signed atom numbers in the body.
fn program(n: usize, rules: &[(HeadKind, &[usize], &[i32])]) -> (GroundProgram, Vec<Atom>) {
    let mut p = GroundProgram::new();
    let atoms: Vec<Atom> = (0..n).map(|_| p.new_atom()).collect();
    for (kind, head, body) in rules {
        let head: Vec<Atom> = head.iter().map(|&h| atoms[h - 1]).collect();
        let body: Vec<AtomLit> = body
            .iter()
            .map(|&l| {
                let a = atoms[l.unsigned_abs() as usize - 1];
                if l > 0 { a.pos() } else { a.neg() }
            })
            .collect();
        match kind {
            HeadKind::Choice => p.add_choice(head, body),
            HeadKind::Disjunctive => p.add_rule(Rule::disjunctive(head, body)),
        }
    }
    (p, atoms)
}

#[test]
fn disjunctive_programs_give_minimal_models_only() {
    use HeadKind::{Choice, Disjunctive as Dis};
    let ids = |atoms: &[Atom], ms: &[&[usize]]| -> Vec<Vec<Atom>> {
        let mut v: Vec<Vec<Atom>> = ms
            .iter()
            .map(|m| m.iter().map(|&i| atoms[i - 1]).collect())
            .collect();
        v.sort();
        v
    };
    // {a4}. a3 ; a4 ; a6 :- a4. a4 :- a3.  {a4, a6} is not minimal: a4 satisfies the
    // disjunction (tests/regressions/solve-disjunctive-head-in-body.lp).
    let (p, at) = program(
        6,
        &[
            (Choice, &[4], &[]),
            (Dis, &[3, 4, 6], &[4]),
            (Dis, &[4], &[3]),
        ],
    );
    assert_eq!(all_models(&p), ids(&at, &[&[], &[4]]));
    // x4 :- not q2. {q2} :- not x4. q2 ; q2 :- q1. q1 ; q2 :- q2.  (x4 = 1, q1, q2 = 2, 3)
    let (p, at) = program(
        3,
        &[
            (Dis, &[1], &[-3]),
            (Choice, &[3], &[-1]),
            (Dis, &[3, 3], &[2]),
            (Dis, &[2, 3], &[3]),
        ],
    );
    assert_eq!(all_models(&p), ids(&at, &[&[1], &[3]]));
    // 5 :- 3. 7 :- 3. 8 :- not 3. 7 ; 5 :- not 8. 9 :- 5. 9 :- 7. 3 :- 9.
    let (p, at) = program(
        9,
        &[
            (Dis, &[5], &[3]),
            (Dis, &[7], &[3]),
            (Dis, &[8], &[-3]),
            (Dis, &[7, 5], &[-8]),
            (Dis, &[9], &[5]),
            (Dis, &[9], &[7]),
            (Dis, &[3], &[9]),
        ],
    );
    assert_eq!(all_models(&p), ids(&at, &[&[8], &[3, 5, 7, 9]]));
}

/// Whether the edges `(u, v)` contain a cycle (a self-loop is one).
fn has_cycle(nodes: usize, edges: &[(usize, usize)]) -> bool {
    // Kahn: repeatedly remove nodes without incoming edges.
    let mut indeg = vec![0; nodes];
    for &(_, v) in edges {
        indeg[v] += 1;
    }
    let mut queue: Vec<usize> = (0..nodes).filter(|&x| indeg[x] == 0).collect();
    let mut removed = 0;
    while let Some(x) = queue.pop() {
        removed += 1;
        for &(u, v) in edges {
            if u == x {
                indeg[v] -= 1;
                if indeg[v] == 0 {
                    queue.push(v);
                }
            }
        }
    }
    removed < nodes
}

#[test]
fn acyclicity_agrees_with_brute_force() {
    // `{e1; …; em}.` with `#edge (u, v) : e` per edge atom, some edges under two
    // conditions (`e, not f`), and a few fixed edges: the answer sets are the edge sets
    // without a cycle.
    let mut rng = Rng::new(11);
    let mut cyclic_graphs = 0;
    for round in 0..300 {
        let nodes = 2 + rng.below(4) as usize;
        let m = 1 + rng.below(9) as usize;
        let graph: Vec<(usize, usize)> = (0..m)
            .map(|_| {
                (
                    rng.below(nodes as u64) as usize,
                    rng.below(nodes as u64) as usize,
                )
            })
            .collect();
        let mut p = GroundProgram::new();
        let atoms: Vec<Atom> = (0..m).map(|_| p.new_atom()).collect();
        p.add_choice(atoms.clone(), vec![]);
        // Edge i is present when atom i is true and, for "guarded" edges, the next
        // atom is false; fact edges (empty condition) are always present.
        let mut kinds = Vec::new();
        for (i, &(u, v)) in graph.iter().enumerate() {
            let kind = rng.below(6);
            let condition = match kind {
                0 if i + 1 < m => vec![atoms[i].pos(), atoms[i + 1].neg()],
                1 if round % 3 == 0 => Vec::new(),
                _ => vec![atoms[i].pos()],
            };
            kinds.push(condition.len());
            p.edges.push(Edge {
                u: u as i32 * 7 - 3,
                v: v as i32 * 7 - 3,
                condition,
            });
        }
        let mut expected: Vec<Vec<Atom>> = Vec::new();
        for set in 0u32..1 << m {
            let is = |i: usize| (set >> i) & 1 == 1;
            let present: Vec<(usize, usize)> = (0..m)
                .filter(|&i| match kinds[i] {
                    0 => true,
                    2 => is(i) && !is(i + 1),
                    _ => is(i),
                })
                .map(|i| graph[i])
                .collect();
            if !has_cycle(nodes, &present) {
                expected.push((0..m).filter(|&i| is(i)).map(|i| atoms[i]).collect());
            }
        }
        expected.sort();
        cyclic_graphs += has_cycle(nodes, &graph) as usize;
        assert_eq!(
            all_models(&p),
            expected,
            "round {round}: {nodes} nodes, edges {graph:?}, conditions {kinds:?}"
        );
    }
    assert!(
        cyclic_graphs > 100,
        "enough graphs have cycles ({cyclic_graphs})"
    );
}

#[test]
fn acyclicity_spans_program_steps() {
    // Step 1: {x}. #edge (1, 2) : x.  Step 2: {y}. #edge (2, 1) : y.
    let config = SolveConfig {
        models: 0,
        ..SolveConfig::default()
    };
    let mut p1 = GroundProgram::new();
    let x = p1.new_atom();
    p1.add_choice(vec![x], vec![]);
    p1.edges.push(Edge {
        u: 1,
        v: 2,
        condition: vec![x.pos()],
    });
    let mut s = Solver::new(&p1, &config).expect("a valid program");
    assert_eq!(models_of(&mut s), vec![vec![], vec![x]]);
    let mut p2 = GroundProgram::new();
    p2.atom_count = 1;
    let y = p2.new_atom();
    p2.add_choice(vec![y], vec![]);
    p2.edges.push(Edge {
        u: 2,
        v: 1,
        condition: vec![y.pos()],
    });
    s.add_program(&p2).expect("new atoms may get rules");
    assert_eq!(models_of(&mut s), vec![vec![], vec![x], vec![y]]);
    // Step 3: a fact edge 1 -> 2 forbids y for good.
    let mut p3 = GroundProgram::new();
    p3.atom_count = 2;
    p3.edges.push(Edge {
        u: 1,
        v: 2,
        condition: Vec::new(),
    });
    s.add_program(&p3).expect("edges may come alone");
    assert_eq!(models_of(&mut s), vec![vec![], vec![x]]);
}
