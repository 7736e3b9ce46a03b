//! The stable-model semantics of a [`GroundProgram`], as plain rules.
//!
//! Every witness in this crate reads a program through [`SemanticProgram`]: the
//! program's rules, plus one rule for each statement that is not a rule but constrains
//! the answer sets, so that the checker, the brute force and the reference engine cannot
//! disagree on what a program means:
//!
//! - an external atom `e` keeps its last declared value unless some rule *can support*
//!   it, in which case the declaration has no effect (clasp 5.8, measured): `free` ⇒
//!   `{e}.`, `true` ⇒ `e.`, `false` and `release` ⇒ nothing (`e` is false). A rule `r`
//!   can support `e ∈ H(r)` when its body can be true with `e` true, the positive
//!   literals over `e` counted false, and (for a disjunctive head) the other head atoms
//!   false. So `e :- e.`, `e :- not e.`, `e ; b :- b.`, `{e} :- c, not c.` and
//!   `e :- 3 <= [e=2, b=2].` leave `e` external, while `e :- b.` (even with `b`
//!   underivable) and `e :- 1 <= [e=1, b=1].` define it: this is what clasp's rule
//!   simplification does when a program is added. One exception, decided for clasp
//!   (aspire's peer; `tests/regressions/verify-external-weight-body.aspif`): a weight
//!   body in a choice rule or in a disjunction of two or more atoms is judged as clasp
//!   judges it, each head atom on
//!   its own against the body's slack ([`weight_rule_can_support`]), so
//!   `a ; e :- 1 <= [e=3, a=3].` defines `e` (clasp rewrites the rule to
//!   `x :- 1 <= [e=3, a=3].  a ; e :- x.` before it looks at supports), although the
//!   body needs `a` or `e` and no answer set uses the rule as a support of `e`. The
//!   documented semantics (an external atom that is defined by rules is not external)
//!   does not say what "defined" means beyond rule heads, so clasp is not wrong here,
//!   only coarser than the rule for other bodies; the solver (`aspire_solve`'s
//!   `external.rs`) follows the same rule;
//! - an assumption `l` ⇒ the constraint `:- not l.` (for `l = not a`: `:- a.`);
//! - acyclicity edges are kept aside: in an answer set, the edges whose condition holds
//!   must not form a cycle (clasp's `#edge` semantics).
//!
//! Heuristics, the output table and projection do not change which sets are answer sets.
//!
//! Answer sets (Gelfond & Lifschitz 1991; with choice rules and weight bodies as in
//! Simons, Niemelä, Soininen, "Extending and implementing the stable model semantics",
//! AIJ 2002; clasp's semantics for aspif): `X` is an answer set iff `X` satisfies every
//! rule and is a ⊆-minimal model of the reduct `P^X` (see `reduct`).

use aspire_program::{
    Atom, AtomLit, Body, Edge, ExternalValue, GroundProgram, HeadKind, Rule, WeightedLit,
};

/// Where a semantic rule comes from (for explanations).
#[derive(Copy, Clone, PartialEq, Eq, Debug)]
pub enum Origin {
    /// Rule `i` of the program.
    Rule(usize),
    /// The choice `{e}.` or fact `e.` of an external atom.
    External(Atom),
    /// The constraint of an assumption.
    Assumption(AtomLit),
}

/// A program's rules with externals and assumptions made into rules (module doc).
#[derive(Clone, Debug)]
pub struct SemanticProgram {
    /// Atoms are `1..=atom_count`.
    pub atom_count: u32,
    /// The rules, each with its origin.
    pub rules: Vec<(Rule, Origin)>,
    /// Acyclicity edges.
    pub edges: Vec<Edge>,
    /// Whether some rule has a disjunctive head with two or more atoms.
    pub disjunctive: bool,
}

impl SemanticProgram {
    /// The semantic rules of `p`.
    pub fn new(p: &GroundProgram) -> SemanticProgram {
        let n = p.atom_count as usize;
        let mut defined = vec![false; n + 1];
        let mut rules = Vec::with_capacity(p.rules.len());
        for (i, r) in p.rules.iter().enumerate() {
            for &a in &r.head {
                if can_support(r, a)
                    && let Some(d) = defined.get_mut(a.get() as usize)
                {
                    *d = true;
                }
            }
            rules.push((r.clone(), Origin::Rule(i)));
        }
        // The last declaration of each external atom wins, except that a release is
        // final (clasp 5.8, measured).
        let mut value: Vec<Option<ExternalValue>> = vec![None; n + 1];
        for e in &p.externals {
            if let Some(v) = value.get_mut(e.atom.get() as usize)
                && *v != Some(ExternalValue::Release)
            {
                *v = Some(e.value);
            }
        }
        for i in 1..=n {
            if defined[i] {
                continue;
            }
            let e = Atom::new(i as u32);
            match value[i] {
                // #external e. [free]  ⇒  {e}.
                Some(ExternalValue::Free) => {
                    rules.push((Rule::choice(vec![e], vec![]), Origin::External(e)))
                }
                // #external e. [true]  ⇒  e.
                Some(ExternalValue::True) => rules.push((Rule::fact(e), Origin::External(e))),
                _ => {}
            }
        }
        for &l in &p.assumptions {
            rules.push((Rule::constraint(vec![l.negate()]), Origin::Assumption(l)));
        }
        let disjunctive = rules
            .iter()
            .any(|(r, _)| r.kind == HeadKind::Disjunctive && r.head.len() >= 2);
        SemanticProgram {
            atom_count: p.atom_count,
            rules,
            edges: p.edges.clone(),
            disjunctive,
        }
    }
}

/// Whether rule `r` can support its head atom `h` (module doc): its body can hold with
/// `h` true, positive literals over `h` false and, for a disjunctive head, the other head
/// atoms false; except that a weight body of a choice rule or of a disjunction of two or
/// more atoms is judged the way clasp judges it, atom by atom against the slack (see
/// [`weight_rule_can_support`]).
pub fn can_support(r: &Rule, h: Atom) -> bool {
    if let Body::Weight { bound, lits } = &r.body
        && (r.kind == HeadKind::Choice || r.head.len() >= 2)
    {
        return weight_rule_can_support(r, *bound, lits, h);
    }
    // The value a literal is fixed to by the situation, or None if its atom is free.
    let fixed = |l: AtomLit| -> Option<bool> {
        let a = l.atom();
        if a == h {
            // `h` counts false (no self-support); `not h` is false since h is true.
            Some(false)
        } else if r.kind == HeadKind::Disjunctive && r.head.contains(&a) {
            Some(!l.is_positive())
        } else {
            None
        }
    };
    match &r.body {
        Body::Normal(lits) => lits.iter().all(|&l| {
            fixed(l).unwrap_or(true) && (fixed(l).is_some() || !lits.contains(&l.negate()))
        }),
        Body::Weight { bound, lits } => {
            // The largest sum: fixed-true literals, plus for each free atom the larger of
            // the weights of its positive and of its negative occurrences.
            let mut sum = 0i64;
            let mut free: Vec<(Atom, i64, i64)> = Vec::new();
            for w in lits {
                match fixed(w.lit) {
                    Some(true) => sum += w.weight,
                    Some(false) => {}
                    None => {
                        let a = w.lit.atom();
                        let i = match free.iter().position(|f| f.0 == a) {
                            Some(i) => i,
                            None => {
                                free.push((a, 0, 0));
                                free.len() - 1
                            }
                        };
                        if w.lit.is_positive() {
                            free[i].1 += w.weight;
                        } else {
                            free[i].2 += w.weight;
                        }
                    }
                }
            }
            sum += free.iter().map(|f| f.1.max(f.2)).sum::<i64>();
            sum >= *bound
        }
    }
}

/// Whether a choice rule or a disjunction of two or more atoms with the weight body
/// `bound <= lits` can support `h`, as clasp 5.8 decides it when the rule is added
/// (measured; module doc). Weights of equal literals are added up and capped at the
/// bound; with `W` their sum, the slack is `W - bound`. The rule is void if its best
/// assignment (a complementary pair giving the larger of its two weights) stays below
/// the bound, and, for a disjunction, if the body needs some head atom (a positive
/// weight above the slack: the rule is then satisfied by that atom). Otherwise it
/// supports `h` unless the body needs `h` or `not h`. Unlike the rule for other bodies,
/// the other head atoms are not assumed false *together*: `a ; b :- 1 <= [a=3, b=3].`
/// supports both `a` and `b` (clasp rewrites it to `x :- 1 <= [a=3, b=3]. a ; b :- x.`
/// before it looks at supports), although no answer set can use it as a support.
pub fn weight_rule_can_support(r: &Rule, bound: i64, lits: &[WeightedLit], h: Atom) -> bool {
    if bound <= 0 {
        return true;
    }
    let mut merged: Vec<(AtomLit, i64)> = Vec::new();
    for w in lits {
        if w.weight <= 0 {
            continue;
        }
        if let Some(m) = merged.iter_mut().find(|m| m.0 == w.lit) {
            m.1 += w.weight;
        } else {
            merged.push((w.lit, w.weight));
        }
    }
    let weight = |l: AtomLit| -> i64 {
        merged
            .iter()
            .find(|m| m.0 == l)
            .map_or(0, |m| m.1.min(bound))
    };
    let total: i64 = merged.iter().map(|m| m.1.min(bound)).sum();
    let pairs: i64 = merged
        .iter()
        .filter(|m| m.0.is_positive())
        .map(|m| m.1.min(bound).min(weight(m.0.negate())))
        .sum();
    if total - pairs < bound {
        return false;
    }
    let slack = total - bound;
    let needed = |l: AtomLit| weight(l) > slack;
    if needed(h.pos()) || needed(h.neg()) {
        return false;
    }
    r.kind == HeadKind::Choice || !r.head.iter().any(|&g| needed(g.pos()))
}

/// A set of atoms as a truth table indexed by atom number (slot 0 unused).
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct Interpretation {
    truth: Vec<bool>,
}

impl Interpretation {
    /// The empty set over atoms `1..=n`.
    pub fn empty(n: u32) -> Interpretation {
        Interpretation {
            truth: vec![false; n as usize + 1],
        }
    }

    /// The set `atoms` over `1..=n` (atoms out of range are ignored; check them first).
    pub fn from_atoms(n: u32, atoms: &[Atom]) -> Interpretation {
        let mut i = Interpretation::empty(n);
        for &a in atoms {
            i.set(a, true);
        }
        i
    }

    /// The number of atoms it ranges over.
    pub fn atom_count(&self) -> u32 {
        (self.truth.len() - 1) as u32
    }

    /// Whether `a` is in the set.
    #[inline]
    pub fn contains(&self, a: Atom) -> bool {
        self.truth.get(a.get() as usize).copied().unwrap_or(false)
    }

    /// Whether `l` holds.
    #[inline]
    pub fn holds(&self, l: AtomLit) -> bool {
        self.contains(l.atom()) == l.is_positive()
    }

    /// Adds or removes `a`.
    #[inline]
    pub fn set(&mut self, a: Atom, value: bool) {
        if let Some(t) = self.truth.get_mut(a.get() as usize) {
            *t = value;
        }
    }

    /// The atoms in the set, in increasing order.
    pub fn atoms(&self) -> Vec<Atom> {
        (1..self.truth.len())
            .filter(|&i| self.truth[i])
            .map(|i| Atom::new(i as u32))
            .collect()
    }

    /// Whether `body` holds.
    pub fn body_holds(&self, body: &Body) -> bool {
        match body {
            Body::Normal(lits) => lits.iter().all(|&l| self.holds(l)),
            Body::Weight { bound, lits } => {
                let sum: i64 = lits
                    .iter()
                    .filter(|w| self.holds(w.lit))
                    .map(|w| w.weight)
                    .sum();
                sum >= *bound
            }
        }
    }

    /// Whether the set satisfies `rule` read classically (body ⇒ some head atom; a
    /// choice rule always holds).
    pub fn satisfies(&self, rule: &Rule) -> bool {
        rule.kind == HeadKind::Choice
            || !self.body_holds(&rule.body)
            || rule.head.iter().any(|&a| self.contains(a))
    }
}

/// The edges (their indices) whose condition holds in `x`, if they contain a cycle.
pub fn find_cycle(edges: &[Edge], x: &Interpretation) -> Option<Vec<usize>> {
    let active: Vec<usize> = (0..edges.len())
        .filter(|&i| edges[i].condition.iter().all(|&l| x.holds(l)))
        .collect();
    // Depth-first search with colours over the active edges; nodes are sorted so that
    // the cycle found does not depend on anything but the input.
    let mut nodes: Vec<i32> = active
        .iter()
        .flat_map(|&i| [edges[i].u, edges[i].v])
        .collect();
    nodes.sort_unstable();
    nodes.dedup();
    let index = |n: i32| nodes.binary_search(&n).expect("every edge end is a node");
    let mut out: Vec<Vec<usize>> = vec![Vec::new(); nodes.len()];
    for &i in &active {
        out[index(edges[i].u)].push(i);
    }
    // 0 = unvisited, 1 = on the stack, 2 = done.
    let mut colour = vec![0u8; nodes.len()];
    for start in 0..nodes.len() {
        if colour[start] != 0 {
            continue;
        }
        // Stack of (node, next out-edge position); `path` holds the edges taken.
        let mut stack = vec![(start, 0usize)];
        let mut path: Vec<usize> = Vec::new();
        colour[start] = 1;
        while let Some(&mut (node, ref mut pos)) = stack.last_mut() {
            if *pos < out[node].len() {
                let e = out[node][*pos];
                *pos += 1;
                let next = index(edges[e].v);
                match colour[next] {
                    0 => {
                        colour[next] = 1;
                        stack.push((next, 0));
                        path.push(e);
                    }
                    1 => {
                        // Found a back edge: the cycle is the path from `next` on, plus `e`.
                        let from = stack
                            .iter()
                            .position(|&(n, _)| n == next)
                            .expect("on the stack");
                        let mut cycle: Vec<usize> = path[from..].to_vec();
                        cycle.push(e);
                        return Some(cycle);
                    }
                    _ => {}
                }
            } else {
                colour[node] = 2;
                stack.pop();
                path.pop();
            }
        }
    }
    None
}

/// The programs in force after each step of a multi-shot (incremental aspif) session.
///
/// Step `k`'s program is the union of the statements of steps `1..=k` (rules, minimize
/// statements, which clasp 5.8 accumulates, measured; output table, projection,
/// heuristics, edges, atom names; external declarations in order, so the last value
/// wins and a rule of any step defines the atom for good), except that the assumptions
/// are those of step `k` only. This assumes gringo's discipline: a later step defines
/// only atoms that are new or still external. One corner is not modelled: when a later
/// step defines an older external by a rule whose body clasp already knows to be false
/// (from earlier steps), clasp drops the rule and the external keeps its value
/// (measured, see `tests/clingo_incremental.rs`); here such a rule defines the atom.
pub fn cumulative(steps: &[GroundProgram]) -> Vec<GroundProgram> {
    let mut acc = GroundProgram::new();
    let mut out = Vec::with_capacity(steps.len());
    for s in steps {
        acc.atom_count = acc.atom_count.max(s.atom_count);
        acc.rules.extend(s.rules.iter().cloned());
        let base = acc.minimizes.len();
        acc.minimizes.extend(s.minimizes.iter().cloned());
        acc.cr_minimizes
            .extend(s.cr_minimizes.iter().map(|&i| i + base));
        acc.outputs.extend(s.outputs.iter().cloned());
        acc.externals.extend(s.externals.iter().copied());
        if let Some(p) = &s.projections {
            acc.add_projection(p.iter().copied());
        }
        acc.assumptions = s.assumptions.clone();
        acc.heuristics.extend(s.heuristics.iter().cloned());
        acc.edges.extend(s.edges.iter().cloned());
        for &(a, name) in &s.atom_names {
            if !acc.atom_names.iter().any(|&(b, _)| b == a) {
                acc.atom_names.push((a, name));
            }
        }
        acc.atom_names.sort_by_key(|&(a, _)| a);
        out.push(acc.clone());
    }
    out
}
