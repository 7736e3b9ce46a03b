//! Fact propagation on a ground program, before a solver is built from it.
//!
//! # The idea
//! A grounder instantiates a rule as soon as its positive body may be true, and drops
//! the body literals that are facts *when it emits the rule*. Facts found later (in a
//! later round of a recursive component, such as the time steps of a planning
//! encoding) and atoms that end up with no rule at all leave rules behind that cannot
//! fire, and literals that are true. A cumulative session has more of them: a step is
//! grounded while later steps may still add rules for its atoms (the externals), and
//! every past step's rules stay. clasp's preprocessing removes such rules; here
//! [`propagate`] does it once, to a fixpoint, on the program every solver is built
//! from (one-shot, the first step of a multi-shot session; a cumulative session's
//! plain solvers get the same from `crate::facts`, which keeps the propagation from
//! one solve call to the next):
//!
//! - an atom with no rules (and not external) is false;
//! - a rule with a false positive body literal, or a negative literal of a true atom,
//!   is dropped; so is a disjunctive rule with a true head atom (it is satisfied);
//! - true literals leave bodies; a normal rule with one head atom and a body left empty
//!   makes its head true, and becomes a fact;
//! - true atoms leave choice heads.
//!
//! External atoms are open: never false for want of rules (a later step may define
//! them, or give them a value), and the rules with one in the head stay as they are,
//! since whether an external has rules decides whether it is free.
//!
//! Each step keeps the answer sets: true atoms here are facts or derived from facts by
//! definite rules, so they are in every answer set (and in every model a minimality
//! check compares with); false atoms are in none. Weight bodies are kept as they are
//! (they still count as support for their heads). Minimize statements, assumptions,
//! heuristics and edges name atoms, which all keep their numbers.
//!
//! The cost is linear in the size of the program, and much less than the solver's
//! translation of the rules it removes; a program where nothing would change (no body
//! literal over a fact or over an atom without rules) is recognised by two plain
//! passes and used as it is.

use aspire_program::{Atom, AtomLit, Body, GroundProgram, HeadKind, Rule};
use std::borrow::Cow;

/// The truth of an atom known so far.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Truth {
    Open,
    True,
    False,
}

/// Where each literal and atom occurs: the rules with a literal (by [`lit_index`]) in
/// their normal body, and the rules with an atom in their head. [`propagate`] builds
/// them once per program ([`Rows`]); the cumulative session's incremental propagation
/// (`crate::facts`) keeps growable lists.
pub(crate) trait Occurrences {
    fn in_body(&self, lit: usize) -> &[u32];
    fn in_head(&self, atom: usize) -> &[u32];
}

/// A walk over `(key, rule)` pairs, calling its argument on each.
type Pairs<'a> = &'a dyn Fn(&mut dyn FnMut(usize, u32));

/// Lists of rule indices by key, in one array (compressed sparse rows).
struct Rows {
    start: Vec<u32>,
    items: Vec<u32>,
}

impl Rows {
    /// The rows of `pairs` (key, rule), keys below `n`; `pairs` is called twice.
    fn build(n: usize, pairs: Pairs<'_>) -> Rows {
        let mut start = vec![0u32; n + 1];
        pairs(&mut |k, _| start[k + 1] += 1);
        for i in 0..n {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut items = vec![0u32; start[n] as usize];
        pairs(&mut |k, r| {
            items[fill[k] as usize] = r;
            fill[k] += 1;
        });
        Rows { start, items }
    }

    fn row(&self, k: usize) -> &[u32] {
        &self.items[self.start[k] as usize..self.start[k + 1] as usize]
    }
}

/// The occurrence lists of one program.
struct Index {
    body: Rows,
    head: Rows,
}

impl Occurrences for Index {
    fn in_body(&self, lit: usize) -> &[u32] {
        self.body.row(lit)
    }
    fn in_head(&self, atom: usize) -> &[u32] {
        self.head.row(atom)
    }
}

/// What propagation knows: per atom its truth and live supports, per rule whether it
/// is alive, whether it made its head true, and its body literals not known true yet.
#[derive(Clone, Debug, Default)]
pub(crate) struct Marks {
    pub(crate) truth: Vec<Truth>,
    /// The number of live rules with each atom in the head.
    pub(crate) supports: Vec<u32>,
    pub(crate) alive: Vec<bool>,
    /// Rules whose body became true and made their single head atom true.
    pub(crate) derived: Vec<bool>,
    /// The body literals of each normal rule not known true yet.
    pub(crate) open_lits: Vec<u32>,
    pub(crate) queue: Vec<Atom>,
}

impl Marks {
    /// Room for atoms below `n` and `rules` rules (new atoms open, new rules alive).
    pub(crate) fn grow(&mut self, n: usize, rules: usize) {
        if self.truth.len() < n {
            self.truth.resize(n, Truth::Open);
            self.supports.resize(n, 0);
        }
        if self.alive.len() < rules {
            self.alive.resize(rules, true);
            self.derived.resize(rules, false);
            self.open_lits.resize(rules, 0);
        }
    }
}

pub(crate) fn lit_index(l: AtomLit) -> usize {
    2 * l.atom().get() as usize + usize::from(!l.is_positive())
}

/// One propagation run over `rules` with the occurrence lists `occ`.
pub(crate) struct Prop<'a, O: Occurrences> {
    pub(crate) rules: &'a [Rule],
    pub(crate) occ: &'a O,
    /// Atoms never false for want of rules.
    pub(crate) open: &'a [bool],
    /// Rules never dropped (`None`: the facts).
    pub(crate) kept: Option<&'a [bool]>,
    pub(crate) m: &'a mut Marks,
}

impl<O: Occurrences> Prop<'_, O> {
    pub(crate) fn set(&mut self, a: Atom, t: Truth) -> bool {
        let i = a.get() as usize;
        if self.m.truth[i] != Truth::Open {
            return false;
        }
        self.m.truth[i] = t;
        self.m.queue.push(a);
        true
    }

    fn is_kept(&self, r: usize) -> bool {
        match self.kept {
            Some(k) => k[r],
            None => self.rules[r].is_fact(),
        }
    }

    /// Rule `r` can never fire: it no longer supports its head atoms.
    pub(crate) fn kill(&mut self, r: usize) {
        if !self.m.alive[r] || self.is_kept(r) {
            return;
        }
        self.retire(r);
    }

    /// [`Prop::kill`] for a rule that is kept as well (the cumulative session's rules
    /// of a released atom).
    pub(crate) fn retire(&mut self, r: usize) {
        if !self.m.alive[r] {
            return;
        }
        self.m.alive[r] = false;
        for &h in &self.rules[r].head {
            let i = h.get() as usize;
            self.m.supports[i] -= 1;
            if self.m.supports[i] == 0 && !self.open[i] {
                self.set(h, Truth::False);
            }
        }
    }

    /// Makes false the atoms of `atoms` that have no live rule and are not open.
    pub(crate) fn unsupported_false(&mut self, atoms: std::ops::Range<usize>) {
        for i in atoms {
            if self.m.supports[i] == 0 && !self.open[i] {
                self.set(Atom::new(i as u32), Truth::False);
            }
        }
    }

    /// Rule `r`, alive and with no body literal left open: a normal rule makes its
    /// head true (weight bodies are left to the solver).
    pub(crate) fn fire(&mut self, r: usize) {
        let rule = &self.rules[r];
        if self.m.alive[r]
            && self.m.open_lits[r] == 0
            && rule.kind == HeadKind::Disjunctive
            && rule.head.len() == 1
            && matches!(rule.body, Body::Normal(_))
        {
            let h = rule.head[0];
            if self.set(h, Truth::True) {
                self.m.derived[r] = true;
            }
        }
    }

    /// Takes rule `r` in (its supports counted, its head and body in the occurrence
    /// lists): applies what the truths known so far say of it, all of them propagated
    /// (the queue is empty).
    pub(crate) fn add(&mut self, r: usize) {
        debug_assert!(self.m.queue.is_empty(), "add after run");
        let rule = &self.rules[r];
        let lits = match &rule.body {
            Body::Normal(ls) => &ls[..],
            Body::Weight { .. } => &[],
        };
        self.m.open_lits[r] = lits.len() as u32;
        if rule.is_fact() {
            self.set(rule.head[0], Truth::True);
            return;
        }
        if !self.m.alive[r] {
            return;
        }
        for &l in lits {
            match self.m.truth[l.atom().get() as usize] {
                Truth::Open => {}
                t if (t == Truth::True) == l.is_positive() => self.m.open_lits[r] -= 1,
                _ => {
                    self.kill(r);
                    return;
                }
            }
        }
        if rule.kind == HeadKind::Disjunctive
            && rule
                .head
                .iter()
                .any(|h| self.m.truth[h.get() as usize] == Truth::True)
        {
            self.kill(r);
            return;
        }
        self.fire(r);
    }

    /// A literal of normal body `r` became true.
    fn body_lit_true(&mut self, r: usize) {
        if !self.m.alive[r] {
            return;
        }
        self.m.open_lits[r] -= 1;
        self.fire(r);
    }

    /// Propagates the queued atoms to a fixpoint.
    pub(crate) fn run(&mut self) {
        while let Some(a) = self.m.queue.pop() {
            let t = self.m.truth[a.get() as usize];
            let (holds, fails) = match t {
                Truth::True => (a.pos(), a.neg()),
                Truth::False => (a.neg(), a.pos()),
                Truth::Open => unreachable!("only decided atoms are queued"),
            };
            let occ = self.occ;
            for &r in occ.in_body(lit_index(fails)) {
                self.kill(r as usize);
            }
            for &r in occ.in_body(lit_index(holds)) {
                self.body_lit_true(r as usize);
            }
            if t == Truth::True {
                for &r in occ.in_head(a.get() as usize) {
                    if self.rules[r as usize].kind == HeadKind::Disjunctive {
                        self.kill(r as usize);
                    }
                }
            }
        }
    }
}

/// Whether propagation would find nothing: no head atom of a rule other than a fact
/// and no body literal is over a fact, and no body literal over an atom without rules
/// (that is not external). A grounder's one-shot output is often like this; the check
/// is two plain passes over the rules, cheaper than building the occurrence lists.
/// (Otherwise propagation changes something, unless all it finds is in the rules it
/// keeps as they are; then the copy equals the input.)
fn nothing_to_do(p: &GroundProgram, open: &[bool]) -> bool {
    // 0: no rules, 1: rules, 2: a fact.
    let mut status = vec![0u8; open.len()];
    for rule in &p.rules {
        if rule.is_fact() {
            status[rule.head[0].get() as usize] = 2;
        } else {
            for &h in &rule.head {
                let s = &mut status[h.get() as usize];
                *s = (*s).max(1);
            }
        }
    }
    p.rules.iter().all(|rule| {
        let over = |a: Atom| {
            let i = a.get() as usize;
            status[i] == 2 || (status[i] == 0 && !open[i])
        };
        if rule.is_fact() {
            return true;
        }
        // A choice loses a true head atom; a disjunctive rule with one is satisfied.
        if rule.head.iter().any(|&h| status[h.get() as usize] == 2) {
            return false;
        }
        match &rule.body {
            Body::Normal(ls) => !ls.iter().any(|l| over(l.atom())),
            Body::Weight { .. } => true,
        }
    })
}

/// An empty program with everything of `p` but its rules and externals.
pub(crate) fn without_rules(p: &GroundProgram) -> GroundProgram {
    GroundProgram {
        atom_count: p.atom_count,
        minimizes: p.minimizes.clone(),
        projections: p.projections.clone(),
        assumptions: p.assumptions.clone(),
        heuristics: p.heuristics.clone(),
        edges: p.edges.clone(),
        cr_minimizes: p.cr_minimizes.clone(),
        ..GroundProgram::default()
    }
}

/// What propagation makes of a rule.
pub(crate) enum Simplified {
    /// The rule stays as it is.
    Same,
    /// The rule is replaced.
    New(Rule),
    /// The rule is dropped.
    Gone,
}

/// What propagation `m` makes of `rule` (number `r`): kept rules stay as they are,
/// derived ones become facts, dead ones go, the others lose their true literals and
/// their choice heads' true atoms.
pub(crate) fn simplified(rule: &Rule, r: usize, kept: bool, m: &Marks) -> Simplified {
    if kept {
        return Simplified::Same;
    }
    if m.derived[r] {
        // Its head became true through it: a fact in its place.
        return Simplified::New(Rule::fact(rule.head[0]));
    }
    if !m.alive[r] {
        return Simplified::Gone;
    }
    let decided = |a: Atom| m.truth[a.get() as usize] != Truth::Open;
    // A live disjunctive rule has no true head atom.
    let head_changes = rule.kind == HeadKind::Choice
        && rule
            .head
            .iter()
            .any(|&h| m.truth[h.get() as usize] == Truth::True);
    let body_changes = match &rule.body {
        Body::Normal(ls) => ls.iter().any(|l| decided(l.atom())),
        Body::Weight { .. } => false,
    };
    if !head_changes && !body_changes {
        return Simplified::Same;
    }
    let head: Vec<Atom> = if head_changes {
        rule.head
            .iter()
            .copied()
            .filter(|&h| m.truth[h.get() as usize] != Truth::True)
            .collect()
    } else {
        rule.head.clone()
    };
    if rule.kind == HeadKind::Choice && head.is_empty() {
        return Simplified::Gone;
    }
    let body = match &rule.body {
        Body::Normal(ls) if body_changes => {
            Body::Normal(ls.iter().copied().filter(|l| !decided(l.atom())).collect())
        }
        b => b.clone(),
    };
    Simplified::New(Rule {
        kind: rule.kind,
        head,
        body,
    })
}

/// The program `p` after fact propagation (see the module doc); `p` itself when
/// propagation changes nothing. Its externals are kept and stay open (never false
/// here, whatever their value), and so do the rules with an external atom in the head.
pub(crate) fn propagate(p: &GroundProgram) -> Cow<'_, GroundProgram> {
    let n = p.atom_count as usize + 1;
    let mut open = vec![false; n];
    // An external atom is open whatever its value: a later step may give it rules or
    // another value, and the solver built from this program must follow.
    for e in &p.externals {
        open[e.atom.get() as usize] = true;
    }
    if nothing_to_do(p, &open) {
        return Cow::Borrowed(p);
    }
    let index = Index {
        body: Rows::build(2 * n, &|f| {
            for (r, rule) in p.rules.iter().enumerate() {
                if let Body::Normal(ls) = &rule.body {
                    for &l in ls {
                        f(lit_index(l), r as u32);
                    }
                }
            }
        }),
        head: Rows::build(n, &|f| {
            for (r, rule) in p.rules.iter().enumerate() {
                for &h in &rule.head {
                    f(h.get() as usize, r as u32);
                }
            }
        }),
    };
    let kept: Vec<bool> = p
        .rules
        .iter()
        .map(|rule| rule.is_fact() || rule.head.iter().any(|h| open[h.get() as usize]))
        .collect();
    let mut m = Marks::default();
    m.grow(n, p.rules.len());
    let mut st = Prop {
        rules: &p.rules,
        occ: &index,
        open: &open,
        kept: Some(&kept),
        m: &mut m,
    };
    for (r, rule) in p.rules.iter().enumerate() {
        for &h in &rule.head {
            st.m.supports[h.get() as usize] += 1;
        }
        if let Body::Normal(ls) = &rule.body {
            st.m.open_lits[r] = ls.len() as u32;
        }
        if rule.is_fact() {
            st.set(rule.head[0], Truth::True);
        }
    }
    st.unsupported_false(1..n);
    st.run();

    let mut out = without_rules(p);
    out.externals = p.externals.clone();
    out.rules = p
        .rules
        .iter()
        .enumerate()
        .filter_map(|(r, rule)| match simplified(rule, r, kept[r], &m) {
            Simplified::Same => Some(rule.clone()),
            Simplified::New(new) => Some(new),
            Simplified::Gone => None,
        })
        .collect();
    Cow::Owned(out)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use aspire_program::{ExternalValue, WeightedLit};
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
    pub(crate) struct Rng(pub(crate) u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }
        pub(crate) fn below(&mut self, n: u64) -> u64 {
            self.next() % n
        }
    }

    /// A random program over `n` atoms: facts, normal, choice, disjunctive and weight
    /// rules, constraints, and externals of every value.
    pub(crate) fn random_program(rng: &mut Rng, n: u32) -> GroundProgram {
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

    #[test]
    fn chains_of_facts_and_atoms_without_rules() {
        // a.  b :- a.  c :- b, not d.  e :- f.  g :- not e.  {h} :- e.
        let mut p = GroundProgram::new();
        let [a, b, c, d, e, f, g, h] = [(); 8].map(|_| p.new_atom());
        p.add_fact(a);
        p.add_normal(b, vec![a.pos()]);
        p.add_normal(c, vec![b.pos(), d.neg()]);
        p.add_normal(e, vec![f.pos()]);
        p.add_normal(g, vec![e.neg()]);
        p.add_choice(vec![h], vec![e.pos()]);
        let q = propagate(&p);
        // Everything is decided: a, b, c and g are facts, the rest has no rules.
        let facts: Vec<Atom> = q
            .rules
            .iter()
            .filter(|r| r.is_fact())
            .map(|r| r.head[0])
            .collect();
        assert_eq!(facts, vec![a, b, c, g]);
        assert_eq!(q.rules.len(), 4);
    }

    #[test]
    fn externals_stay_open() {
        // #external x. [false]  y :- x.  z :- not x.
        let mut p = GroundProgram::new();
        let [x, y, z] = [(); 3].map(|_| p.new_atom());
        p.add_external(x, ExternalValue::False);
        p.add_normal(y, vec![x.pos()]);
        p.add_normal(z, vec![x.neg()]);
        let q = propagate(&p);
        assert_eq!(q.rules, p.rules);
        assert_eq!(q.externals, p.externals);
    }
}
