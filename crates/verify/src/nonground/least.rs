//! The least model of a definite reduct, by forward chaining over its atoms.
//!
//! When every reduct rule has a monotone body (`F::monotone`) and a conjunction of
//! atoms as head, the rules' consequence operator is monotone and its least fixpoint
//! is the unique minimal model of the reduct (van Emden and Kowalski 1976; the
//! Gelfond–Lifschitz test for normal programs, here with Ferraris's reduct of
//! aggregates and conditional literals). M is then an answer set iff that least
//! model is M itself; the atoms of M it misses are unfounded.
//!
//! The fixpoint is computed by a worklist: a rule is evaluated again only when an atom
//! its body mentions became true. Rules whose bodies have an aggregate are *heavy*
//! (evaluating one counts all its tuples) and wait in a second list until the light
//! ones are done: `n :- n = #count{ X : r(X) }` over a recursive `r` is then evaluated
//! once `r` is complete, not once per atom of `r`.

use super::formula::F;
use super::instances::{GHead, GRule};
use aspire_program::SymbolTable;

/// Whether the least-fixpoint computation applies to `rules`.
pub fn definite(rules: &[GRule], tab: &SymbolTable) -> bool {
    rules
        .iter()
        .all(|r| matches!(r.head, GHead::Atoms(_)) && r.body.monotone(tab))
}

/// The least model of definite `rules` over `n` atoms.
pub fn least_model(rules: &[GRule], n: usize, tab: &SymbolTable) -> Vec<bool> {
    let mut y = vec![false; n];
    let mut watch: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut queued = vec![true; rules.len()];
    let heavy: Vec<bool> = rules.iter().map(|r| has_aggregate(&r.body)).collect();
    let mut light_queue: Vec<usize> = (0..rules.len()).rev().filter(|&k| !heavy[k]).collect();
    let mut heavy_queue: Vec<usize> = (0..rules.len()).rev().filter(|&k| heavy[k]).collect();
    for (k, r) in rules.iter().enumerate() {
        let mut atoms = Vec::new();
        r.body.atoms(&mut atoms);
        atoms.sort_unstable();
        atoms.dedup();
        for a in atoms {
            watch[a as usize].push(k);
        }
    }
    while let Some(k) = light_queue.pop().or_else(|| heavy_queue.pop()) {
        queued[k] = false;
        let r = &rules[k];
        let GHead::Atoms(heads) = &r.head else {
            continue;
        };
        if heads.iter().all(|&h| y[h as usize]) || !r.body.holds(&y, tab) {
            continue;
        }
        for &h in heads {
            if !y[h as usize] {
                y[h as usize] = true;
                for &j in &watch[h as usize] {
                    if !queued[j] {
                        queued[j] = true;
                        if heavy[j] {
                            heavy_queue.push(j);
                        } else {
                            light_queue.push(j);
                        }
                    }
                }
            }
        }
    }
    y
}

/// Whether a formula has an aggregate.
fn has_aggregate(f: &F) -> bool {
    match f {
        F::Agg(_) => true,
        F::And(v) | F::Or(v) => v.iter().any(has_aggregate),
        F::Imp(a, b) => has_aggregate(a) || has_aggregate(b),
        F::True | F::False | F::Atom(_) => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chains_and_stops_at_the_least_model() {
        let t = SymbolTable::new();
        // 0.  1 :- 0.  2 :- 1, 3.  (3 is never derived)
        let rules = vec![
            GRule {
                body: F::True,
                head: GHead::Atoms(vec![0]),
            },
            GRule {
                body: F::Atom(0),
                head: GHead::Atoms(vec![1]),
            },
            GRule {
                body: F::and([F::Atom(1), F::Atom(3)]),
                head: GHead::Atoms(vec![2]),
            },
        ];
        assert!(definite(&rules, &t));
        assert_eq!(least_model(&rules, 4, &t), vec![true, true, false, false]);
    }
}
