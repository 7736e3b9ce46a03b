//! Rules nothing observes: the statements a program can lose without a change to its
//! shown answer sets.
//!
//! A rule whose head atoms occur in no body, no condition and no `#show` only adds its
//! head to the answer sets of the rest (splitting: the rest does not depend on it),
//! so when those atoms are not shown either the rule changes nothing a user sees. Once
//! it is gone, the atoms of its body may be read by nothing else: the analysis runs to a
//! fixpoint. gringo does not do this; aspire's grounder does it for the rules of one
//! ground call (`GroundConfig::drop_unused`, `aspire_ground::unused`). The incremental
//! reasoner needs it for the whole mind before it is split into parts
//! ([`super::split`]), since a part grounded in a later call may read what an earlier
//! call defines and the grounder sees one call at a time. In the robot's mind this is
//! rule 41's `number_unobserved/2`: a `#count` over every past step and exogenous
//! action, which the now part would otherwise ground anew at every step (one weight rule
//! per possible count).
//!
//! Only plain heads and choices without bounds are dropped (a bounded choice, a head
//! aggregate, a constraint, a weak constraint and a CR-rule can remove answer sets or
//! change their costs); a predicate and its classical negation count as one (together
//! they are a constraint).

use aspire_base::{HashSet, StrId};
use aspire_syntax::ast::{Atom, Head, Literal, LiteralKind, Program, Show, Sign, StatementKind};
use aspire_syntax::visit::{body_atoms, body_literal_atoms};

/// Which statements of `mind` (by index) derive only atoms that no statement reads (in
/// a body, a condition, an `#external`'s body) and `#show` does not show, to a
/// fixpoint (see the module doc). Nothing is dropped from a program without `#show`
/// (everything is shown) or with a statement this analysis does not look into
/// (`#minimize`, `#show t : b`, `#project`, `#heuristic`, `#edge`, `#program`,
/// `#include`).
pub fn unread_statements(mind: &Program) -> Vec<bool> {
    let n = mind.statements.len();
    let mut dropped = vec![false; n];
    let key = |a: &Atom| (a.name, a.args.len());
    let mut shown: HashSet<(StrId, usize)> = HashSet::default();
    let mut shows = false;
    for st in &mind.statements {
        match &st.kind {
            StatementKind::Show(Show::Nothing) => shows = true,
            StatementKind::Show(Show::Signature(sg)) => {
                shows = true;
                shown.insert((sg.name, sg.arity as usize));
            }
            StatementKind::Rule(_)
            | StatementKind::CrRule(_)
            | StatementKind::Weak(_)
            | StatementKind::Const(_)
            | StatementKind::External(_)
            | StatementKind::Defined(_) => {}
            _ => return dropped,
        }
    }
    if !shows {
        return dropped;
    }
    loop {
        let mut read = shown.clone();
        for (st, _) in mind.statements.iter().zip(&dropped).filter(|(_, d)| !**d) {
            body_atoms(st, &mut |a, _| {
                read.insert(key(a));
            });
            if let StatementKind::External(e) = &st.kind {
                for b in &e.body {
                    body_literal_atoms(b, &mut |a, _| {
                        read.insert(key(a));
                    });
                }
            }
        }
        let unread = |l: &Literal| match &l.kind {
            LiteralKind::Atom(a) => l.sign == Sign::Pos && !read.contains(&key(a)),
            _ => false,
        };
        let mut grew = false;
        for (st, d) in mind.statements.iter().zip(dropped.iter_mut()) {
            let StatementKind::Rule(r) = &st.kind else {
                continue;
            };
            let drop = match &r.head {
                Head::Literal(l) => unread(l),
                Head::Disjunction(cs) => cs.iter().all(|c| unread(&c.literal)),
                Head::Choice(c) => {
                    c.left.is_none()
                        && c.right.is_none()
                        && c.elements.iter().all(|e| unread(&e.literal))
                }
                Head::Empty | Head::Aggregate(_) => false,
            };
            if drop && !*d {
                *d = true;
                grew = true;
            }
        }
        if !grew {
            return dropped;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aspire_program::SymbolTable;

    fn dropped(text: &str) -> Vec<bool> {
        let mut symbols = SymbolTable::new();
        let (_, parse) = aspire_syntax::parse_str("t.lp", text, symbols.strings_mut());
        unread_statements(&parse.program)
    }

    #[test]
    fn rules_nothing_reads_are_dropped_to_a_fixpoint() {
        // `c` is read by nothing and not shown; then `b` is read only by `c`'s rule.
        let d =
            dropped("a(1..3). b(X) :- a(X). c(N) :- N = #count{ X : b(X) }. d :- a(1). #show d/0.");
        assert_eq!(d, [false, true, true, false, false]);
    }

    #[test]
    fn what_is_read_shown_or_constrains_stays() {
        // `-p` is unread, but with `p` it is a constraint; the bounded choice, the
        // constraint and the CR-rule stay; `e` is read by an external's body.
        let d = dropped(
            "p :- not q. -p :- q. {q}. 1 {r ; s} 1. :- r, s. x :+ q. e. #external f : e. \
             #show p/0.",
        );
        assert!(d.iter().all(|&x| !x), "{d:?}");
    }

    #[test]
    fn without_show_everything_is_observed() {
        assert!(dropped("a. b :- a.").iter().all(|&x| !x));
        // A directive the analysis does not look into keeps everything.
        assert!(
            dropped("a. b :- a. #show a/0. #minimize{ 1 : b }.")
                .iter()
                .all(|&x| !x)
        );
    }
}
