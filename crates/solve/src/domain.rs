//! `#heuristic` directives as the core's domain heuristic modifications
//! (`--heuristic=Domain`).
//!
//! The directive `#heuristic a : B. [v@p, m]` asks clasp's domain heuristic (Gebser,
//! Kaufmann, Romero, Otero, Schaub, Wanko, "Domain-Specific Heuristics in Answer Set
//! Programming", AAAI 2013) to modify the decisions on atom `a` while `B` holds: with the
//! modifier `m` = `level`, `sign`, `factor` or `init` and the value `v`, at priority `p`.
//! The core implements the modifications over variables (`aspire_cdcl::Modification`,
//! its `domain.rs` says how values in force are chosen); this module says which variable
//! and literal stand for an atom and its condition, as clasp's `LogicProgram::addDomRules`
//! does:
//! - the condition is a conjunction, translated like a rule body (shared with an equal
//!   one); a condition false at the root drops the directive, an empty or true one makes
//!   it unconditional;
//! - an atom whose value is fixed at the root is not modified;
//! - the first atom modified on a variable takes it; an atom that shares its variable
//!   with an atom modified before (atoms share the literal of their defining body,
//!   `translate.rs`) gets a fresh variable `x ↔ literal`, so that the modifications of
//!   two atoms never mix;
//! - if the atom's literal is negative, a sign is negated (`true` and `false` swap);
//! - `true` and `false` are a level and a sign (positive, negative) at one priority;
//! - values are clamped to 16 bits and priorities to `0..=65535`, clasp's ranges (the
//!   grounder drops directives with a negative priority, as gringo does).
//!
//! `--dom-mod=<mod>,<pick>` (clasp's default modification, `DomainHeuristic::
//! addDefAction`) gives every atom of the picked classes that no directive modifies a
//! modification: a level (and for `true`/`false` a sign), a sign, an initial activity or
//! a factor. The classes are `show` (level 16), `opt` (the minimize literals, levels 15
//! down to 4 by decreasing weight), `disj`, `hcc` and `scc` (atoms on a positive cycle:
//! in a disjunctive head 3, in a component that is not head-cycle-free 2, else 1), or
//! all atoms (level 1) when none is picked. An atom in several picked classes adds the
//! levels of each (an initial activity of 100 per level unit, a factor of 2, 3 or 4 per
//! class, as clasp computes them); a sign goes with the most specific class, and the
//! two literals of one variable asking opposite signs in one class cancel it.

use aspire_base::HashMap;
use aspire_cdcl::{Lit, Modification, Modifier, Value, Var};
use aspire_program::{Atom, GroundProgram, HeadKind, Heuristic, HeuristicModifier};

use crate::config::{AtomPick, DefaultModifier};
use crate::graph::NONE;
use crate::solver::Solver;

/// The domain heuristic's state in the ASP solver.
#[derive(Debug, Default)]
pub(crate) struct DomainAtoms {
    /// The literal that stands for each modified atom.
    lit: HashMap<Atom, Lit>,
    /// Variables taken by a directive's atom.
    claimed: Vec<bool>,
    /// Variables that received a default modification (in an earlier step).
    defaulted: Vec<bool>,
}

impl DomainAtoms {
    fn claimed(&self, v: Var) -> bool {
        self.claimed.get(v.index()).copied().unwrap_or(false)
    }

    fn claim(&mut self, v: Var) {
        if self.claimed.len() <= v.index() {
            self.claimed.resize(v.index() + 1, false);
        }
        self.claimed[v.index()] = true;
    }
}

/// What the default modification has given one variable so far.
#[derive(Clone, Copy, Debug)]
struct Default {
    /// The class key of the last application (lower is more specific); `u8::MAX` none.
    key: u8,
    level: i32,
    init: i32,
    factor: i32,
    /// 0 none, 1 false, 2 true.
    sign: u8,
}

impl Solver {
    /// Adds the modifications of `p`'s directives, and the default modification, when
    /// the domain heuristic is on. `scc` holds the positive SCC of each atom of the step.
    pub(crate) fn add_heuristics(&mut self, p: &GroundProgram, scc: &[u32]) {
        if !self.config.domain {
            return;
        }
        for h in &p.heuristics {
            self.add_heuristic(h);
        }
        if let Some((m, pick)) = self.config.dom_mod {
            self.add_default_modification(p, scc, m, pick);
        }
    }

    fn add_heuristic(&mut self, h: &Heuristic) {
        let condition = if h.condition.is_empty() {
            None
        } else {
            match self.normal_body(&h.condition, false, false) {
                None => return,
                Some((l, _, _)) if l == self.true_lit => None,
                Some((l, _, _)) => Some(l),
            }
        };
        let Some(x) = self.domain_literal(h.atom) else {
            return;
        };
        let value = h.bias.clamp(i16::MIN.into(), i16::MAX.into()) as i16;
        let priority = h.priority.min(u16::MAX.into()) as u16;
        let negative = !x.is_positive();
        let mut add = |modifier, value| {
            self.sat.add_modification(Modification {
                var: x.var(),
                modifier,
                value,
                priority,
                condition,
            })
        };
        match h.modifier {
            HeuristicModifier::Level => add(Modifier::Level, value),
            HeuristicModifier::Sign if negative => add(Modifier::Sign, value.saturating_neg()),
            HeuristicModifier::Sign => add(Modifier::Sign, value),
            HeuristicModifier::Factor => add(Modifier::Factor, value),
            HeuristicModifier::Init => add(Modifier::Init, value),
            HeuristicModifier::True | HeuristicModifier::False => {
                add(Modifier::Level, value);
                let positive = (h.modifier == HeuristicModifier::True) != negative;
                add(Modifier::Sign, if positive { 1 } else { -1 });
            }
        }
    }

    /// The literal whose variable a directive on `atom` modifies; `None` if the atom's
    /// value is fixed at the root.
    fn domain_literal(&mut self, atom: Atom) -> Option<Lit> {
        if let Some(&x) = self.domain_atoms.lit.get(&atom) {
            return Some(x);
        }
        let l = *self.atom_lit.get(atom.get() as usize)?;
        if l == Lit::UNDEF || self.sat.root_value(l) != Value::Unassigned {
            return None;
        }
        let x = if self.domain_atoms.claimed(l.var()) {
            // x ↔ l, a variable of the atom's own.
            let x = self.sat.new_var().pos();
            self.sat.add_clause(&[!x, l]);
            self.sat.add_clause(&[x, !l]);
            x
        } else {
            l
        };
        self.domain_atoms.claim(x.var());
        self.domain_atoms.lit.insert(atom, x);
        Some(x)
    }

    /// `--dom-mod`: see the module documentation.
    fn add_default_modification(
        &mut self,
        p: &GroundProgram,
        scc: &[u32],
        m: DefaultModifier,
        pick: AtomPick,
    ) {
        let mut state: Vec<Default> = Vec::new();
        let mut touched: Vec<Var> = Vec::new();
        let mut apply = |s: &Solver, x: Lit, key: u8, lev: i32| {
            let v = x.var();
            if s.sat.root_value(x) != Value::Unassigned
                || s.domain_atoms.claimed(v)
                || s.domain_atoms
                    .defaulted
                    .get(v.index())
                    .copied()
                    .unwrap_or(false)
            {
                return;
            }
            if state.len() <= v.index() {
                state.resize(
                    v.index() + 1,
                    Default {
                        key: u8::MAX,
                        level: 0,
                        init: 0,
                        factor: 1,
                        sign: 0,
                    },
                );
            }
            let d = &mut state[v.index()];
            if d.key == u8::MAX {
                touched.push(v);
            }
            if d.key < key {
                return;
            }
            if d.key > key {
                match m {
                    DefaultModifier::Level | DefaultModifier::True | DefaultModifier::False => {
                        d.level += lev
                    }
                    DefaultModifier::Init => d.init += lev * 100,
                    DefaultModifier::Factor => d.factor += 1 + (lev > 3) as i32 + (lev > 15) as i32,
                    DefaultModifier::Pos | DefaultModifier::Neg => {}
                }
            }
            let sign = match m {
                DefaultModifier::Pos | DefaultModifier::True => Some(x.is_positive()),
                DefaultModifier::Neg | DefaultModifier::False => Some(!x.is_positive()),
                _ => None,
            };
            if let Some(t) = sign {
                let want = 1 + t as u8;
                if d.sign == 0 || d.key != key {
                    d.sign = want;
                } else if d.sign != want {
                    d.sign = 0;
                }
            }
            d.key = key;
        };
        let all = pick == AtomPick::default();
        if pick.show {
            for o in &p.outputs {
                if o.condition.is_empty() {
                    continue;
                }
                if let Some((l, _, _)) = self.normal_body(&o.condition, false, false) {
                    apply(self, l, 4, 16);
                }
            }
        } else if all {
            for a in 1..self.atom_lit.len() {
                let l = self.atom_lit[a];
                if l != Lit::UNDEF {
                    apply(self, l, 0, 1);
                }
            }
        }
        if pick.opt {
            let mut strat = 16;
            let levels = self.objective.levels.clone();
            for lv in &levels {
                let mut lits = lv.lits.clone();
                lits.sort_by_key(|&(_, w)| std::cmp::Reverse(w));
                let mut last = None;
                for (l, w) in lits {
                    if last != Some((lv.priority, w)) && strat > 4 {
                        strat -= 1;
                        last = Some((lv.priority, w));
                    }
                    apply(self, l, 3, strat);
                }
            }
        }
        if pick.scc || pick.hcc || pick.disj {
            let (in_disj, non_hcf) = graph_classes(p, scc);
            for a in 1..scc.len().min(self.atom_lit.len()) {
                if scc[a] == NONE {
                    continue;
                }
                let l = self.atom_lit[a];
                if pick.disj && in_disj[a] {
                    apply(self, l, 2, 3);
                } else if pick.hcc && non_hcf.binary_search(&scc[a]).is_ok() {
                    apply(self, l, 1, 2);
                } else if pick.scc {
                    apply(self, l, 0, 1);
                }
            }
        }
        let clamp = |x: i32| x.clamp(i16::MIN.into(), i16::MAX.into()) as i16;
        for v in touched {
            let d = state[v.index()];
            let da = &mut self.domain_atoms;
            if da.defaulted.len() <= v.index() {
                da.defaulted.resize(v.index() + 1, false);
            }
            da.defaulted[v.index()] = true;
            let mods = [
                (Modifier::Level, d.level != 0, clamp(d.level)),
                (Modifier::Init, d.init != 0, clamp(d.init)),
                (Modifier::Factor, d.factor != 1, clamp(d.factor)),
                (Modifier::Sign, d.sign != 0, [0, -1, 1][d.sign as usize]),
            ];
            for (modifier, _, value) in mods.into_iter().filter(|m| m.1) {
                self.sat.add_modification(Modification {
                    var: v,
                    modifier,
                    value,
                    priority: 0,
                    condition: None,
                });
            }
        }
    }
}

/// Per atom whether it is in a disjunctive head, and the sorted SCCs that are not
/// head-cycle-free (two atoms of one head in them).
fn graph_classes(p: &GroundProgram, scc: &[u32]) -> (Vec<bool>, Vec<u32>) {
    let mut in_disj = vec![false; scc.len()];
    let mut non_hcf = Vec::new();
    for r in &p.rules {
        if r.kind != HeadKind::Disjunctive || r.head.len() < 2 {
            continue;
        }
        let mut cs: Vec<u32> = Vec::with_capacity(r.head.len());
        for &h in &r.head {
            let a = h.get() as usize;
            if a < scc.len() {
                in_disj[a] = true;
                if scc[a] != NONE {
                    cs.push(scc[a]);
                }
            }
        }
        cs.sort_unstable();
        non_hcf.extend(cs.windows(2).filter(|w| w[0] == w[1]).map(|w| w[0]));
    }
    non_hcf.sort_unstable();
    non_hcf.dedup();
    (in_disj, non_hcf)
}
