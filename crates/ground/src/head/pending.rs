//! The buffer of derived heads, and how it is flushed into domains and rules.
//!
//! While a plan runs, the domains must not change (the executor reads them through
//! shared references, and the semi-naive ranges must stay exact), so every derived head
//! is buffered in a [`Pending`]. [`Pending::flush`] then inserts the atoms and emits
//! the ground rules, simplifying as gringo does:
//!
//! - `a :- B.` with an empty ground body makes `a` a fact (no rule is emitted unless `a`
//!   already has a number, in which case its fact rule is);
//! - a rule whose head atom is already a fact is dropped (it is satisfied), and a fact
//!   derived again within one evaluation is buffered once;
//! - a disjunction with a fact disjunct is dropped; a disjunct `p : c` with a non-fact
//!   condition `c` becomes an auxiliary atom `e` with `e :- p, c.  p :- e, c.
//!   :- e, not c.` (gringo's translation), and a conjunctive disjunct `p(1;2)` an atom
//!   that derives both, so that the disjunction reads `… ; e ; …`;
//! - choice atoms that are facts are left out of the choice, and choices with the same
//!   ground body are merged into one rule;
//! - an atom whose classical complement is already a fact (`p` when `-p` is) is false
//!   in every answer set (the implicit `:- p, -p.`): it is left out of a choice, and a
//!   normal rule `p :- B.` becomes the constraint `:- B.`. The atom is not inserted,
//!   so no rule is instantiated from it. In an action description this is what keeps
//!   an action that the statics make impossible (`-occurs(a, I)` a fact) from
//!   spreading, through every diagnosis candidate, into effects at every step.
//!
//! Invariant: after a flush every non-fact atom of a domain has a number.

use crate::aggregate::recursive::acc::Acc;
use crate::emit::Emitter;
use crate::instantiate::domain::Domain;
use crate::ir::PredId;
use aspire_base::IndexVec;
use aspire_program::{Atom, AtomLit, ExternalValue, HeadKind, Symbol};
use aspire_syntax::ast::Sign;
use hashbrown::HashTable;

/// The kind of a buffered rule.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    Disjunctive,
    Choice,
    External(ExternalValue),
}

#[derive(Copy, Clone, Debug)]
pub(crate) struct PHead {
    pub(crate) pred: PredId,
    pub(crate) args: u32,
    pub(crate) cond: (u32, u32),
    pub(crate) sign: Sign,
    pub(crate) group: u32,
    /// An auxiliary disjunct (`#true : c`, defined by `e :- c.`) instead of an atom.
    pub(crate) aux: Option<Atom>,
    /// The number of arguments.
    pub(crate) n: u32,
}

#[derive(Copy, Clone, Debug)]
pub(crate) struct PRule {
    pub(crate) kind: Kind,
    pub(crate) heads: (u32, u32),
    pub(crate) body: (u32, u32),
}

/// Derived heads waiting to be inserted (see the module doc).
#[derive(Default, Debug)]
pub struct Pending {
    pub(crate) syms: Vec<Symbol>,
    pub(crate) heads: Vec<PHead>,
    pub(crate) lits: Vec<AtomLit>,
    pub(crate) rules: Vec<PRule>,
    pub(crate) acc: Vec<Acc>,
    /// The buffered facts (indices into `heads`), to drop repeated derivations of the
    /// same atom within one evaluation.
    pub(crate) facts: HashTable<u32>,
    pub(crate) scratch: Vec<Symbol>,
    /// The classical complement of each predicate (`p/n` for `-p/n` and back), for the
    /// first `complements.len()` domains: recomputed when predicates are added.
    complements: Vec<Option<PredId>>,
}

impl Pending {
    /// Whether nothing is buffered.
    pub fn is_empty(&self) -> bool {
        self.rules.is_empty() && self.acc.is_empty()
    }

    fn fact_hash(pred: PredId, args: &[Symbol]) -> u64 {
        crate::instantiate::index::hash_symbols(
            std::iter::once(Symbol::int(pred.raw() as i32)).chain(args.iter().copied()),
        )
    }

    /// Whether the fact `pred(args)` is buffered.
    pub(crate) fn has_fact(&self, pred: PredId, args: &[Symbol]) -> bool {
        let hash = Self::fact_hash(pred, args);
        self.facts
            .find(hash, |&h| {
                let h = &self.heads[h as usize];
                h.pred == pred && &self.syms[h.args as usize..h.args as usize + args.len()] == args
            })
            .is_some()
    }

    /// Remembers that head `h` is a buffered fact.
    pub(crate) fn record_fact(&mut self, h: u32) {
        let (heads, syms) = (&self.heads, &self.syms);
        let args_of = |i: u32| {
            let hd = &heads[i as usize];
            (hd.pred, &syms[hd.args as usize..(hd.args + hd.n) as usize])
        };
        let (pred, args) = args_of(h);
        let hash = Self::fact_hash(pred, args);
        self.facts.insert_unique(hash, h, |&i| {
            let (p, a) = args_of(i);
            Self::fact_hash(p, a)
        });
    }

    /// Takes the buffered element instances of recursive constructs.
    pub fn take_acc(&mut self) -> Vec<Acc> {
        std::mem::take(&mut self.acc)
    }

    /// Buffers the disjunction `elems :- body` (each element a condition and a
    /// conjunction of literals).
    pub fn push_disjunction(
        &mut self,
        body: &[AtomLit],
        elems: &[crate::aggregate::recursive::acc::GroundElem],
    ) {
        let b = self.push_lits(body);
        let h0 = self.heads.len() as u32;
        for (g, (cond, lits)) in elems.iter().enumerate() {
            let c = self.push_lits(cond);
            for (sign, p, args) in lits {
                self.push_signed(*sign, g as u32, *p, args, c);
            }
        }
        self.rules.push(PRule {
            kind: Kind::Disjunctive,
            heads: (h0, self.heads.len() as u32),
            body: b,
        });
    }

    pub(crate) fn push_lits(&mut self, lits: &[AtomLit]) -> (u32, u32) {
        let start = self.lits.len() as u32;
        self.lits.extend_from_slice(lits);
        (start, self.lits.len() as u32)
    }

    pub(crate) fn push_head(&mut self, pred: PredId, args: &[Symbol], cond: (u32, u32)) {
        self.push_signed(Sign::Pos, 0, pred, args, cond);
    }

    pub(crate) fn push_signed(
        &mut self,
        sign: Sign,
        group: u32,
        pred: PredId,
        args: &[Symbol],
        cond: (u32, u32),
    ) {
        let offset = self.syms.len() as u32;
        self.syms.extend_from_slice(args);
        self.heads.push(PHead {
            pred,
            args: offset,
            cond,
            sign,
            group,
            aux: None,
            n: args.len() as u32,
        });
    }

    /// Inserts the buffered heads into the domains and emits the ground rules; returns
    /// whether some domain got a new atom.
    pub fn flush(&mut self, domains: &mut IndexVec<PredId, Domain>, em: &mut Emitter) -> bool {
        let mut grew = false;
        let mut positions: Vec<(PredId, u32)> = Vec::new();
        let mut choices: aspire_base::HashMap<Vec<AtomLit>, usize> =
            aspire_base::HashMap::default();
        // The atoms of the choice rules emitted by this flush (rule index, atom), for
        // rules with more than one instance or element: a choice lists an atom once.
        let mut chosen: aspire_base::HashSet<(usize, Atom)> = aspire_base::HashSet::default();
        if self.complements.len() != domains.len() {
            self.complements = complements(domains);
        }
        let rules = std::mem::take(&mut self.rules);
        for &r in &rules {
            positions.clear();
            // A disjunction with a plain disjunct that is already a fact is satisfied:
            // its atoms are not derived.
            if r.kind == Kind::Disjunctive && r.heads.1 - r.heads.0 > 1 {
                let satisfied = self.heads[r.heads.0 as usize..r.heads.1 as usize]
                    .iter()
                    .any(|h| {
                        h.aux.is_none() && h.sign == Sign::Pos && h.cond.0 == h.cond.1 && {
                            let d = &domains[h.pred];
                            let args = &self.syms[h.args as usize..h.args as usize + d.arity()];
                            d.find(args).is_some_and(|p| d.is_fact(p))
                        }
                    });
                if satisfied {
                    continue;
                }
            }
            for h in &self.heads[r.heads.0 as usize..r.heads.1 as usize] {
                if h.aux.is_some() {
                    positions.push((h.pred, u32::MAX));
                    continue;
                }
                let n = domains[h.pred].arity();
                let args = &self.syms[h.args as usize..h.args as usize + n];
                // An atom whose complement is a fact is false in every answer set:
                // left out of a choice, and the head of a normal rule, which becomes a
                // constraint. It does not enter its domain, so nothing is grounded
                // from it (see the module doc).
                let plain = h.sign == Sign::Pos && h.cond.0 == h.cond.1;
                let single = r.kind == Kind::Disjunctive && r.heads.1 - r.heads.0 == 1;
                if plain
                    && (r.kind == Kind::Choice || single)
                    && self.complements[h.pred.raw() as usize].is_some_and(|c| {
                        let cd = &domains[c];
                        cd.find(args).is_some_and(|i| cd.is_fact(i))
                    })
                {
                    positions.push((h.pred, FALSE));
                    continue;
                }
                let d = &mut domains[h.pred];
                if h.sign == Sign::Pos {
                    let (pos, new) = d.insert(args);
                    grew |= new;
                    positions.push((h.pred, pos));
                    // Every derived non-fact atom has a number (a fact gets its number
                    // only when something refers to it).
                    let fact_rule = r.kind == Kind::Disjunctive
                        && r.body.0 == r.body.1
                        && r.heads.1 - r.heads.0 == 1
                        && h.cond.0 == h.cond.1;
                    if new && !fact_rule {
                        em.atom_of(&domains[h.pred], pos);
                    }
                } else {
                    positions.push((h.pred, d.find(args).unwrap_or(u32::MAX)));
                }
            }
            let body = &self.lits[r.body.0 as usize..r.body.1 as usize];
            let heads = &self.heads[r.heads.0 as usize..r.heads.1 as usize];
            match r.kind {
                Kind::External(value) => {
                    let (p, pos) = positions[0];
                    let d = &domains[p];
                    if !d.is_fact(pos) {
                        let a = em.atom_of(d, pos);
                        em.program.add_external(a, value);
                    }
                }
                Kind::Choice => {
                    let mut atoms = Vec::with_capacity(positions.len());
                    for &(p, pos) in &positions {
                        let d = &domains[p];
                        if pos != FALSE && !d.is_fact(pos) {
                            atoms.push(em.atom_of(d, pos));
                        }
                    }
                    if atoms.is_empty() {
                        continue;
                    }
                    // Choices with the same body become one rule `{a; b} :- body.`
                    match choices.get(body) {
                        Some(&i) => {
                            let head = &mut em.program.rules[i].head;
                            if head.len() == 1 {
                                chosen.insert((i, head[0]));
                            }
                            for a in atoms {
                                if chosen.insert((i, a)) {
                                    head.push(a);
                                }
                            }
                        }
                        None => {
                            let i = em.program.rules.len();
                            choices.insert(body.to_vec(), i);
                            if atoms.len() > 1 {
                                atoms.retain(|&a| chosen.insert((i, a)));
                            }
                            em.rule(HeadKind::Choice, atoms, body.to_vec());
                        }
                    }
                }
                Kind::Disjunctive => {
                    let single = heads.len() == 1
                        && heads[0].sign == Sign::Pos
                        && heads[0].aux.is_none()
                        && heads[0].cond.0 == heads[0].cond.1;
                    if single {
                        let (p, pos) = positions[0];
                        if pos == FALSE {
                            em.rule(HeadKind::Disjunctive, Vec::new(), body.to_vec());
                            continue;
                        }
                        let d = &mut domains[p];
                        if body.is_empty() {
                            if d.set_fact(pos)
                                && let Some(a) = d.number(pos)
                            {
                                em.program.add_fact(a);
                            }
                        } else if !d.is_fact(pos) {
                            let a = em.atom_of(d, pos);
                            em.rule(HeadKind::Disjunctive, vec![a], body.to_vec());
                        }
                        continue;
                    }
                    if let Some(disjuncts) =
                        disjunction(heads, &positions, &self.syms, &self.lits, domains, em)
                    {
                        em.rule(HeadKind::Disjunctive, disjuncts, body.to_vec());
                    }
                }
            }
        }
        // Keep the buffers' capacity for the next evaluation.
        self.rules = rules;
        self.rules.clear();
        self.syms.clear();
        self.heads.clear();
        self.lits.clear();
        self.facts.clear();
        grew
    }
}

/// The position recorded for a head atom that is false because its complement is a
/// fact (it has no position: it is not inserted).
const FALSE: u32 = u32::MAX - 1;

/// The classical complement of each domain's predicate, among `domains`.
fn complements(domains: &IndexVec<PredId, Domain>) -> Vec<Option<PredId>> {
    let index: aspire_base::HashMap<crate::ir::Sig, PredId> =
        domains.iter_enumerated().map(|(p, d)| (d.sig, p)).collect();
    domains
        .iter()
        .map(|d| {
            index
                .get(&crate::ir::Sig {
                    negated: !d.sig.negated,
                    ..d.sig
                })
                .copied()
        })
        .collect()
}

/// The disjuncts of a buffered disjunction, emitting the rules of its non-plain
/// elements; `None` if the disjunction is certainly satisfied.
fn disjunction(
    heads: &[PHead],
    positions: &[(PredId, u32)],
    syms: &[Symbol],
    lits: &[AtomLit],
    domains: &IndexVec<PredId, Domain>,
    em: &mut Emitter,
) -> Option<Vec<Atom>> {
    let mut disjuncts = Vec::new();
    let mut i = 0;
    while i < heads.len() {
        let g = heads[i].group;
        let mut j = i;
        while j < heads.len() && heads[j].group == g {
            j += 1;
        }
        let elem = &heads[i..j];
        let cond = &lits[elem[0].cond.0 as usize..elem[0].cond.1 as usize];
        if let Some(e) = elem[0].aux {
            disjuncts.push(e);
            i = j;
            continue;
        }
        if elem.len() == 1 && elem[0].sign == Sign::Pos && cond.is_empty() {
            let (p, pos) = positions[i];
            let d = &domains[p];
            if d.is_fact(pos) {
                return None;
            }
            disjuncts.push(em.atom_of(d, pos));
            i = j;
            continue;
        }
        // A conjunction l1 & … & ln : c becomes an atom e with
        //   e :- l1, …, ln, c.   p :- e, c. (positive li = p)   :- e, x. (li = not x)
        //   :- e, not c.
        let mut support: Vec<AtomLit> = Vec::new();
        let mut derived: Vec<Atom> = Vec::new();
        let mut checks: Vec<AtomLit> = Vec::new();
        let mut possible = true;
        for (k, h) in elem.iter().enumerate() {
            let (p, pos) = positions[i + k];
            let d = &domains[p];
            let atom = if pos == u32::MAX {
                if h.sign == Sign::Pos {
                    unreachable!("positive disjuncts are inserted");
                }
                let n = d.arity();
                let args = &syms[h.args as usize..h.args as usize + n];
                let a = d.reserve(args, || em.fresh());
                (a, false)
            } else {
                let fact = d.is_fact(pos);
                (em.atom_of(d, pos), fact)
            };
            let (a, fact) = atom;
            match h.sign {
                Sign::Pos => {
                    if !fact {
                        support.push(a.pos());
                        derived.push(a);
                    }
                }
                Sign::Not => {
                    if fact {
                        possible = false;
                    } else {
                        support.push(a.neg());
                        checks.push(a.pos());
                    }
                }
                Sign::NotNot => {
                    if !fact {
                        support.push(em.not_not(a));
                        checks.push(a.neg());
                    }
                }
            }
        }
        i = j;
        if !possible {
            continue;
        }
        if support.is_empty() && cond.is_empty() {
            return None;
        }
        let e = em.fresh();
        let mut eb = support.clone();
        eb.extend_from_slice(cond);
        em.rule(HeadKind::Disjunctive, vec![e], eb);
        for a in derived {
            let mut b = vec![e.pos()];
            b.extend_from_slice(cond);
            em.rule(HeadKind::Disjunctive, vec![a], b);
        }
        for c in checks {
            em.rule(HeadKind::Disjunctive, Vec::new(), vec![e.pos(), c]);
        }
        if !cond.is_empty() {
            let c = em.conj(cond);
            em.rule(HeadKind::Disjunctive, Vec::new(), vec![e.pos(), c.negate()]);
        }
        disjuncts.push(e);
    }
    Some(disjuncts)
}
