//! Dead-rule elimination: rules whose head atoms nothing can observe are not grounded.
//!
//! With `#show` statements, an answer set is seen only through its shown atoms, its
//! costs and its consistency. A rule `h :- B.` (or a disjunction or an unbounded choice
//! over such heads) whose head predicates occur in no body, no condition, no other
//! statement and no `#show` cannot change any of these: for every answer set of the
//! program without the rule there is exactly one of the program with it (the head
//! atoms are then determined by `B`, or chosen freely, and nothing depends on them), and
//! the two agree on everything visible. Dropping such rules, and then the rules that
//! only they used, is the "useless rule" simplification of deductive databases (the
//! magic-set literature's dead code; DLV removes rules that cannot contribute to a
//! query the same way).
//!
//! The agent needs it: the AIA's rule 41 counts the unobserved exogenous actions with an
//! assignment aggregate, `number_unobserved(N,I) :- …, N = #count{EX,IX : …}.`, which
//! grounds to one weight rule per possible count, each over every candidate (quadratic
//! in the history), while no rule and no `#show` reads `number_unobserved/2`.
//!
//! gringo keeps such rules, and so does aspire by default
//! ([`Config::drop_unused`](crate::Config::drop_unused) is off), because it changes the
//! ground program a user sees with `--text` and the statistics. It is sound for one-shot
//! grounding only: a later grounding step could add a rule that reads a dropped atom.
//!
//! What counts as observed: the shown signatures (everything when there is no `#show`:
//! then nothing is dropped), every predicate of a statement without a head (integrity
//! constraints, `#minimize`, `#show t : B`, `#external`, `#project`, `#heuristic`,
//! `#edge`), every predicate of a rule that is not a plain rule (head aggregates,
//! conditional heads, the grounder's internal rules), both predicates of a classically
//! negated pair (their implicit constraint reads them), and, to a fixpoint, every
//! predicate in the body of a rule with an observed head predicate.

use crate::ir::{self, Head, Lit, PredId, Sig};
use aspire_base::IndexVec;

/// Which of `rules` can be dropped (see the module doc), given the predicates' signatures,
/// the shown signatures and whether `#show.` was given.
pub fn droppable(
    rules: &[ir::Rule],
    sigs: &IndexVec<PredId, Sig>,
    shown: &[Sig],
    show_nothing: bool,
) -> Vec<bool> {
    let mut drop = vec![false; rules.len()];
    if shown.is_empty() && !show_nothing {
        return drop;
    }
    let n = sigs.len();
    let mut observed = vec![false; n];
    let mut queue: Vec<PredId> = Vec::new();
    let mark = |p: PredId, observed: &mut Vec<bool>, queue: &mut Vec<PredId>| {
        let i = p.raw() as usize;
        if i < observed.len() && !observed[i] {
            observed[i] = true;
            queue.push(p);
        }
    };
    let all: aspire_base::HashSet<Sig> = sigs.iter().copied().collect();
    for (p, sig) in sigs.iter_enumerated() {
        let complement = Sig {
            negated: !sig.negated,
            ..*sig
        };
        if shown.contains(sig) || all.contains(&complement) {
            mark(p, &mut observed, &mut queue);
        }
    }
    // The plain rules by head predicate; every other rule is observed as a whole.
    let mut by_head: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (i, r) in rules.iter().enumerate() {
        match plain_heads(&r.head) {
            Some(heads) => {
                for p in heads {
                    by_head[p.raw() as usize].push(i);
                }
            }
            None => for_each_pred(r, &mut |p| mark(p, &mut observed, &mut queue)),
        }
    }
    while let Some(p) = queue.pop() {
        for &i in &by_head[p.raw() as usize] {
            for_each_pred(&rules[i], &mut |q| mark(q, &mut observed, &mut queue));
        }
    }
    for (i, r) in rules.iter().enumerate() {
        if let Some(heads) = plain_heads(&r.head) {
            drop[i] = heads.iter().all(|p| !observed[p.raw() as usize]);
        }
    }
    drop
}

/// The head predicates of a plain rule (an atom, a disjunction of plain atoms, or an
/// unbounded choice of atoms); `None` for every other kind of statement.
fn plain_heads(head: &Head) -> Option<Vec<PredId>> {
    match head {
        Head::Atom(a) => Some(vec![a.pred]),
        Head::Choice(atoms) => Some(atoms.iter().map(|a| a.pred).collect()),
        Head::Disjunction(elems) => elems
            .iter()
            .map(|e| e.plain().map(|a| a.pred))
            .collect::<Option<Vec<_>>>(),
        _ => None,
    }
}

/// Calls `f` on every predicate a rule mentions: head atoms, body literals, aggregate
/// elements, conditions.
fn for_each_pred(r: &ir::Rule, f: &mut impl FnMut(PredId)) {
    let mut preds = Vec::new();
    let mut lit = |l: &Lit| {
        if let Lit::Atom { atom, .. } = l {
            preds.push(atom.pred);
        }
    };
    ir::walk_lits(&r.body, &mut lit);
    if let Head::Disjunction(elems) = &r.head {
        for e in elems {
            ir::walk_lits(&e.cond, &mut lit);
            ir::walk_lits(&e.conj, &mut lit);
        }
        preds.extend(
            elems
                .iter()
                .flat_map(|e| e.lits.iter().map(|(_, a)| a.pred)),
        );
    }
    r.head.for_each_defined(&mut |a| preds.push(a.pred));
    match &r.head {
        Head::Project(a) | Head::Heuristic { atom: a, .. } => preds.push(a.pred),
        Head::Register { dom, .. } => preds.push(*dom),
        _ => {}
    }
    preds.into_iter().for_each(f);
}

#[cfg(test)]
mod tests {
    use crate::{Config, Grounder, Part};

    /// The text form of `src` grounded with `drop_unused`.
    fn ground(src: &str) -> String {
        let mut symbols = aspire_program::SymbolTable::new();
        let (_, parse) = aspire_syntax::parse_str("t.lp", src, symbols.strings_mut());
        let mut g = Grounder::new(Config {
            drop_unused: true,
            ..Config::default()
        });
        g.add(&parse.program, &mut symbols);
        let mut diags = aspire_base::Diagnostics::new();
        let base = Part::base(&mut symbols);
        let program = g
            .ground(&[base], &mut symbols, &mut diags)
            .expect("grounds");
        aspire_program::text::to_string_sorted(&program, &symbols)
    }

    #[test]
    fn an_unread_unshown_rule_is_not_grounded() {
        let g = ground(
            "d(1..3). {p(X)} :- d(X). n(N) :- N = #count{X : p(X)}. q(X) :- p(X). #show q/1.",
        );
        assert!(!g.contains("n("), "{g}");
        assert!(g.contains("q(1)"), "{g}");
    }

    #[test]
    fn what_a_kept_rule_reads_is_kept() {
        let g = ground("d(1..2). {p(X)} :- d(X). r(X) :- p(X). q :- r(1). #show q/0.");
        assert!(g.contains("r(1)"), "{g}");
        // r(2) is grounded too: the rule for r/1 is kept as a whole.
        assert!(g.contains("r(2)"), "{g}");
    }

    #[test]
    fn constraints_minimize_and_negation_keep_their_predicates() {
        let g = ground(
            "d(1..2). {p(X)} :- d(X). a :- p(1). :- a. b :- p(2). :~ b. [1] \
             c :- p(1). -c :- p(2). #show d/1.",
        );
        assert!(g.contains("a"), "{g}");
        assert!(g.contains("b"), "{g}");
        assert!(g.contains("-c"), "{g}");
    }

    #[test]
    fn without_show_nothing_is_dropped() {
        let g = ground("d(1..2). {p(X)} :- d(X). n(N) :- N = #count{X : p(X)}.");
        assert!(g.contains("n("), "{g}");
    }
}
