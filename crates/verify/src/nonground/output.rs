//! What M implies besides being an answer set: acyclic edges, the shown symbols, the
//! cost vector.
//!
//! - **Edges.** The pairs `(u, v)` of the `#edge` instances whose conditions hold in M
//!   must form an acyclic graph (clingo's acyclicity constraint); a cycle is found by
//!   a depth-first search in the order the edges were found.
//! - **Shown symbols.** Without `#show p/n.` and `#show.`, every atom of M is shown;
//!   with them, the atoms of the named predicates only. The terms `t` of the
//!   `#show t : body.` instances whose bodies hold in M are shown in any case. The
//!   printed symbols must be exactly these, as sets (the order and repetitions of
//!   printing are not the question here).
//! - **Cost.** The tuples `(w, p, t1, …, tn)` of the weak constraint instances and
//!   minimize elements whose conditions hold in M form a *set* (clingo's semantics:
//!   equal tuples count once, across statements), a `#maximize` element's weight
//!   counted negated; the cost of priority `p` is the sum of the `w` of its tuples.
//!   A printed priority must have M's cost (zero if M has no tuple there), and every
//!   priority where M's cost is not zero must be printed. An instance whose weight or
//!   priority is not an integer is left out, as clingo leaves it out.

use super::eval::{self, Subst};
use super::ir::{Kind, Show, Stmt, Term};
use super::model::{Model, Pred};
use super::run::Claim;
use super::{NgError, Rejection};
use aspire_base::{HashMap, HashSet};
use aspire_program::{Symbol, SymbolRef, SymbolTable};
use std::collections::BTreeMap;

/// What the statements' instances say about the output.
#[derive(Debug, Default)]
pub struct Outputs {
    /// The shown terms.
    pub shown: Vec<Symbol>,
    /// The cost tuples: `(priority, weight, the whole tuple)`.
    pub costs: Vec<(i32, i64, Symbol)>,
    /// The chosen edges.
    pub edges: Vec<(Symbol, Symbol)>,
    show_all: bool,
    sigs: Vec<Pred>,
}

impl Outputs {
    /// Empty outputs for the `#show` statements of `stmts`.
    pub fn new(stmts: &[Stmt]) -> Outputs {
        let mut o = Outputs {
            show_all: true,
            ..Outputs::default()
        };
        for st in stmts {
            match &st.kind {
                Kind::Show(Show::Nothing) => o.show_all = false,
                Kind::Show(Show::Sig(n, a, neg)) => {
                    o.show_all = false;
                    o.sigs.push((*n, *a, *neg));
                }
                _ => {}
            }
        }
        o
    }

    /// Adds the cost tuples of an instance: `terms`, or the CR-rule's `name`.
    #[allow(clippy::too_many_arguments)]
    pub fn cost(
        &mut self,
        weight: &Term,
        priority: &Term,
        terms: &[Term],
        name: Option<Symbol>,
        negate: bool,
        s: &Subst,
        tab: &mut SymbolTable,
    ) -> Result<(), NgError> {
        let unsafe_var = |v| NgError::Unsafe(Some(v));
        let mut ws = Vec::new();
        let mut ps = Vec::new();
        eval::eval(weight, s, tab, &mut ws).map_err(unsafe_var)?;
        eval::eval(priority, s, tab, &mut ps).map_err(unsafe_var)?;
        let tuples = match name {
            Some(n) => vec![vec![n]],
            None => eval::eval_all(terms, s, tab).map_err(unsafe_var)?,
        };
        for &w in &ws {
            for &p in &ps {
                let (Some(w), Some(p)) = (w.as_int(), p.as_int()) else {
                    continue;
                };
                let w = if negate { w.wrapping_neg() } else { w };
                for t in &tuples {
                    let mut key = vec![Symbol::int(w), Symbol::int(p)];
                    key.extend(t.iter().copied());
                    let key = tab.tuple(&key);
                    self.costs.push((p, i64::from(w), key));
                }
            }
        }
        Ok(())
    }

    /// Checks the edges, the shown symbols and the cost against the claim.
    pub fn finish(&self, m: &Model, tab: &SymbolTable, claim: &Claim<'_>) -> Result<(), NgError> {
        if let Some(cycle) = find_cycle(&self.edges) {
            let names = cycle.iter().map(|&x| tab.to_string(x)).collect();
            return Err(NgError::Rejected(Rejection::Cycle(names)));
        }
        if let Some(printed) = claim.shown {
            let mut expected: HashSet<Symbol> = self.shown.iter().copied().collect();
            for &a in m.atoms() {
                if self.show_all || self.sigs.contains(&pred(tab, a)) {
                    expected.insert(a);
                }
            }
            let printed: HashSet<Symbol> = printed.iter().copied().collect();
            let sorted = |v: Vec<&Symbol>| {
                let mut v: Vec<String> = v.into_iter().map(|&x| tab.to_string(x)).collect();
                v.sort();
                v
            };
            let missing = sorted(expected.difference(&printed).collect());
            let extra = sorted(printed.difference(&expected).collect());
            if !missing.is_empty() || !extra.is_empty() {
                return Err(NgError::Rejected(Rejection::Shown { missing, extra }));
            }
        }
        if let Some(printed) = claim.costs {
            let mut seen = HashSet::default();
            let mut by_priority: BTreeMap<i32, i64> = BTreeMap::new();
            for &(p, w, key) in &self.costs {
                if seen.insert(key) {
                    *by_priority.entry(p).or_default() += w;
                }
            }
            let printed_at: HashMap<i32, i64> = printed.iter().copied().collect();
            let wrong = printed
                .iter()
                .any(|&(p, c)| by_priority.get(&p).copied().unwrap_or(0) != c)
                || by_priority
                    .iter()
                    .any(|(p, &c)| c != 0 && !printed_at.contains_key(p));
            if wrong {
                return Err(NgError::Rejected(Rejection::Cost {
                    expected: by_priority.into_iter().rev().collect(),
                    printed: printed.to_vec(),
                }));
            }
        }
        Ok(())
    }
}

/// The predicate of an atom.
fn pred(tab: &SymbolTable, a: Symbol) -> Pred {
    match tab.get(a) {
        SymbolRef::Fun {
            name,
            args,
            negative,
        } => (name, args.len(), negative),
        _ => unreachable!("atoms are functions"),
    }
}

/// A cycle of `edges` (its nodes, the first repeated at the end), if there is one.
pub fn find_cycle(edges: &[(Symbol, Symbol)]) -> Option<Vec<Symbol>> {
    let mut nodes: Vec<Symbol> = Vec::new();
    let mut id: HashMap<Symbol, usize> = HashMap::default();
    let mut node = |x: Symbol, nodes: &mut Vec<Symbol>| {
        *id.entry(x).or_insert_with(|| {
            nodes.push(x);
            nodes.len() - 1
        })
    };
    let mut succ: Vec<Vec<usize>> = Vec::new();
    for &(u, v) in edges {
        let (u, v) = (node(u, &mut nodes), node(v, &mut nodes));
        succ.resize(nodes.len(), Vec::new());
        succ[u].push(v);
    }
    // 0 = unvisited, 1 = on the stack, 2 = done.
    let mut state = vec![0u8; nodes.len()];
    for root in 0..nodes.len() {
        if state[root] != 0 {
            continue;
        }
        let mut stack: Vec<(usize, usize)> = vec![(root, 0)];
        state[root] = 1;
        while let Some(&mut (n, ref mut next)) = stack.last_mut() {
            if let Some(&w) = succ[n].get(*next) {
                *next += 1;
                match state[w] {
                    0 => {
                        state[w] = 1;
                        stack.push((w, 0));
                    }
                    1 => {
                        let from = stack.iter().position(|&(x, _)| x == w).unwrap_or(0);
                        let mut cycle: Vec<Symbol> =
                            stack[from..].iter().map(|&(x, _)| nodes[x]).collect();
                        cycle.push(nodes[w]);
                        return Some(cycle);
                    }
                    _ => {}
                }
            } else {
                state[n] = 2;
                stack.pop();
            }
        }
    }
    None
}
