//! Instances that differ only in a singleton variable are one instance.
//!
//! A named variable that occurs once in a rule, in a positive body atom (`Y` in
//! `u :- a, s(X,Y), t(X).`), only asks that some matching atom exists; it is not
//! projected (gringo projects only anonymous variables, see
//! [`crate::rewrite::project`]). When the atoms it matches are facts they vanish from
//! the ground body, so every value of `Y` would emit the same ground rule again:
//! `u :- a.` once per `s(X,_)` fact. gringo emits such a rule once; so do we, by
//! remembering, per rule evaluation, the values of the other variables together with
//! the ground body. Two instances with equal keys have the same head (it mentions no
//! singleton) and the same body, so dropping the second changes nothing.
//!
//! Rules without such singletons pay nothing: [`key_vars`] is `None` for them.

use crate::ir::{Head, Lit, Rule, VarId};
use aspire_base::HashSet;
use aspire_program::{AtomLit, Symbol};
use aspire_syntax::ast::Sign;
use smallvec::SmallVec;

/// The variables that identify an instance of `rule`, when some positive body atom
/// has a variable that occurs nowhere else in the rule; `None` otherwise.
pub fn key_vars(rule: &Rule) -> Option<Vec<VarId>> {
    // The heads of recursive aggregates keep terms that `for_each_term` does not visit
    // (keys, element tuples); their instances are never merged.
    if matches!(rule.head, Head::Register { .. } | Head::Accumulate { .. }) {
        return None;
    }
    let mut count = vec![0u32; rule.vars.len()];
    rule.for_each_term(&mut |t| t.for_each_var(&mut |v| count[v.raw() as usize] += 1));
    let mut singleton = vec![false; rule.vars.len()];
    let mut any = false;
    for l in &rule.body {
        if let Lit::Atom {
            sign: Sign::Pos,
            atom,
            ..
        } = l
        {
            for t in &atom.args {
                t.for_each_var(&mut |v| {
                    if count[v.raw() as usize] == 1 {
                        singleton[v.raw() as usize] = true;
                        any = true;
                    }
                });
            }
        }
    }
    any.then(|| {
        (0..rule.vars.len())
            .filter(|&i| !singleton[i])
            .map(|i| VarId::from_raw(i as u32))
            .collect()
    })
}

/// The instances seen so far (see the module doc).
#[derive(Default)]
pub struct Seen {
    keys: HashSet<(SmallVec<[Symbol; 8]>, Vec<AtomLit>)>,
}

impl Seen {
    /// Whether the instance with `binding` and ground `body` is new (and remembers it).
    pub fn insert(&mut self, vars: &[VarId], binding: &[Symbol], body: &[AtomLit]) -> bool {
        let values = vars.iter().map(|v| binding[v.raw() as usize]).collect();
        self.keys.insert((values, body.to_vec()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::lower;

    #[test]
    fn singleton_variables_of_positive_atoms_are_found() {
        let l = lower("u :- a, s(X,Y), t(X). v(X) :- s(X,Y), t(Y). w :- not s(1,_), t(1).");
        let keys: Vec<_> = l.rules.iter().map(key_vars).collect();
        // `Y` is a singleton of the first rule: its key keeps `X` only.
        assert_eq!(keys[0].as_ref().map(Vec::len), Some(1));
        assert!(keys[1].is_none(), "no singleton in v's rule");
        assert_eq!(
            keys.len(),
            4,
            "the projection of `not s(1,_)` is a rule of its own"
        );
    }
}
