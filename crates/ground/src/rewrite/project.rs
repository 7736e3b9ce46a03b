//! Rewrite pass: projecting away anonymous variables (gringo's projection).
//!
//! A body literal with anonymous variables (`_`) stands for "some atom with these
//! arguments exists". Keeping the variables would make one rule instance per matching
//! atom; projecting them into an auxiliary predicate makes one per distinct value of
//! the other variables. Under `not`, projection is what makes the literal safe:
//! `not p(_)` means that no `p` atom exists.
//!
//! Before ⇒ after:
//! ```text
//! :- move(B,L,T), holds(on(_,B),T-1).
//!     ⇒  #p3_1(B,T) :- holds(on(_,B),T-1).       :- move(B,L,T), #p3_1(B,T).
//! a :- not p(_).
//!     ⇒  #p4_0 :- p(_).                           a :- not #p4_0.
//! ```
//!
//! As in gringo (clingo 5.8), only anonymous variables are projected: a named variable
//! that occurs once stays (under `not` it is unsafe; in a positive literal projecting
//! it would add one auxiliary rule per atom and save nothing on the other literals'
//! joins that the planner does not already save). A literal is projected only when
//! this pays (the body has another literal, or the literal is negative), and only when
//! the literal alone binds the variables it keeps (`not p(X*2,_)` keeps `X`, which
//! `p(X*2,_)` cannot bind, so it stays as it is).
//!
//! Identical projections share one auxiliary predicate within a ground call (gringo's
//! `#p_holds(on(#p,#b(B)),#b(T))` atoms are shared the same way): the pattern with
//! its variables numbered by first occurrence and its spans erased is the key, so
//! `holds(on(_,B),T-1)` in two constraints is projected by one rule. The auxiliary
//! predicates are named `#p<statement>_<k>` after their first statement; `#` keeps
//! them apart from user predicates and out of answer sets.

use crate::ir::for_each_lit_var;
use crate::ir::preds::Preds;
use crate::ir::{AtomPat, Head, Lit, PredId, Rule, Sig, Term, VarId};
use aspire_base::{HashMap, Span};
use aspire_program::SymbolTable;
use aspire_syntax::ast::Sign;

/// The projections made so far in one ground call: canonical pattern ⇒ auxiliary
/// predicate.
pub type Projections = HashMap<AtomPat, PredId>;

/// `atom` with its variables renumbered (kept variables by first occurrence, projected
/// ones as `u32::MAX`) and its spans erased: equal keys project to the same atoms.
fn canonical(atom: &AtomPat, kept: &[VarId], projected: &dyn Fn(VarId) -> bool) -> AtomPat {
    fn term(t: &Term, kept: &[VarId], projected: &dyn Fn(VarId) -> bool) -> Term {
        match t {
            Term::Sym(s) => Term::Sym(*s),
            Term::Var(v) => {
                let id = if projected(*v) {
                    u32::MAX
                } else {
                    let i = kept.iter().position(|k| k == v);
                    i.expect("every variable of the literal is kept or projected") as u32
                };
                Term::Var(VarId::from_raw(id))
            }
            Term::Fun(n, args, neg) => Term::Fun(
                *n,
                args.iter().map(|a| term(a, kept, projected)).collect(),
                *neg,
            ),
            Term::Unary(op, a, _) => {
                Term::Unary(*op, Box::new(term(a, kept, projected)), Span::default())
            }
            Term::Binary(op, a, b, _) => Term::Binary(
                *op,
                Box::new(term(a, kept, projected)),
                Box::new(term(b, kept, projected)),
                Span::default(),
            ),
        }
    }
    AtomPat {
        pred: atom.pred,
        args: atom.args.iter().map(|t| term(t, kept, projected)).collect(),
    }
}

/// What projecting one rule's literals needs.
struct Projector<'a> {
    preds: &'a mut Preds,
    symbols: &'a mut SymbolTable,
    counter: &'a mut u32,
    projections: &'a mut Projections,
    /// Occurrences of each variable in the whole rule.
    count: Vec<u32>,
    /// The rule's variables (names and spans), for the projection rules.
    vars: &'a [(aspire_base::StrId, Span)],
    span: Span,
    origin: crate::ir::OriginId,
    anonymous: aspire_base::StrId,
    /// The projection rules made so far.
    extra: Vec<Rule>,
}

impl Projector<'_> {
    /// Projects the anonymous variables out of the atom literal `lit`, if it has any and
    /// the literal alone binds what it keeps.
    fn literal(&mut self, lit: &mut Lit) {
        let Lit::Atom { atom, span, .. } = lit else {
            return;
        };
        if let Some(projected) = self.atom(atom, *span) {
            *atom = projected;
        }
    }

    /// The projected atom for `atom` (see [`Projector::literal`]).
    fn atom(&mut self, atom: &AtomPat, span: Span) -> Option<AtomPat> {
        let (count, vars, anonymous) = (&self.count, self.vars, self.anonymous);
        let projectable =
            |v: VarId| count[v.raw() as usize] == 1 && vars[v.raw() as usize].0 == anonymous;
        let mut single = false;
        let mut kept: Vec<VarId> = Vec::new();
        for t in &atom.args {
            t.for_each_var(&mut |v| {
                if projectable(v) {
                    single = true;
                } else if !kept.contains(&v) {
                    kept.push(v);
                }
            });
        }
        if !single {
            return None;
        }
        // The literal alone must bind what it keeps.
        let positive = Lit::Atom {
            sign: Sign::Pos,
            atom: atom.clone(),
            span,
        };
        let bound = crate::analyze::safety::bound_by(std::slice::from_ref(&positive));
        let mut all = true;
        for_each_lit_var(&positive, &mut |v| all &= bound.contains(v));
        if !all {
            return None;
        }
        let args: Vec<Term> = kept.iter().map(|&v| Term::Var(v)).collect();
        let key = canonical(atom, &kept, &projectable);
        if let Some(&pred) = self.projections.get(&key) {
            return Some(AtomPat { pred, args });
        }
        *self.counter += 1;
        let name = self.symbols.strings_mut().intern(&format!(
            "#p{}_{}",
            self.origin.raw(),
            *self.counter
        ));
        let pred = self.preds.intern(Sig {
            name,
            arity: kept.len() as u32,
            negated: false,
        });
        self.projections.insert(key, pred);
        self.extra.push(Rule {
            head: Head::Atom(AtomPat {
                pred,
                args: args.clone(),
            }),
            body: vec![positive],
            vars: self.vars.to_vec(),
            span: self.span,
            origin: self.origin,
        });
        Some(AtomPat { pred, args })
    }

    /// Projects the negated atoms of nested literals (conditions, aggregate elements,
    /// the literal of a conditional literal): there `not p(X,_)` would leave `_`
    /// unbound, while a positive literal binds its anonymous variables itself.
    fn nested(&mut self, lits: &mut [Lit]) {
        for lit in lits {
            match lit {
                Lit::Atom { sign, .. } if *sign != Sign::Pos => self.literal(lit),
                Lit::Agg(a) => {
                    for e in &mut a.elems {
                        self.nested(&mut e.cond);
                    }
                }
                Lit::Cond(c) => {
                    for (l, ext) in &mut c.alts {
                        self.nested(std::slice::from_mut(l));
                        self.nested(ext);
                    }
                    self.nested(&mut c.cond);
                }
                _ => {}
            }
        }
    }
}

/// Projects the literals of `rule` (see the module doc); the projection rules are
/// appended to `out` before the rewritten rule.
pub fn project(
    mut rule: Rule,
    preds: &mut Preds,
    symbols: &mut SymbolTable,
    counter: &mut u32,
    projections: &mut Projections,
    out: &mut Vec<Rule>,
) {
    let top_level = rule.body.len();
    // Occurrences of each variable in the whole rule.
    let mut count = vec![0u32; rule.vars.len()];
    rule.for_each_term(&mut |t| t.for_each_var(&mut |v| count[v.raw() as usize] += 1));
    let anonymous = symbols.strings_mut().intern("_");
    let mut body = std::mem::take(&mut rule.body);
    let mut head = std::mem::replace(&mut rule.head, Head::Constraint);
    let mut p = Projector {
        preds,
        symbols,
        counter,
        projections,
        count,
        vars: &rule.vars,
        span: rule.span,
        origin: rule.origin,
        anonymous,
        extra: Vec::new(),
    };
    for lit in &mut body {
        match lit {
            // A positive literal is projected only when this pays: the body has
            // another literal to join with.
            Lit::Atom { sign, .. } if *sign != Sign::Pos || top_level >= 2 => p.literal(lit),
            Lit::Agg(_) | Lit::Cond(_) => p.nested(std::slice::from_mut(lit)),
            _ => {}
        }
    }
    if let Head::Disjunction(elems) = &mut head {
        for e in elems {
            p.nested(&mut e.cond);
            for (sign, atom) in &mut e.lits {
                if *sign != Sign::Pos
                    && let Some(projected) = p.atom(atom, rule.span)
                {
                    *atom = projected;
                }
            }
        }
    }
    let extra = std::mem::take(&mut p.extra);
    rule.body = body;
    rule.head = head;
    out.extend(extra);
    out.push(rule);
}

#[cfg(test)]
mod tests {
    use crate::testutil::lower;

    #[test]
    fn anonymous_variables_are_projected() {
        let l = lower(":- move(B,L,T), holds(on(_,B),T-1). a :- not p(_).");
        let text = l.text();
        let lines: Vec<&str> = text.lines().collect();
        // `_` is projected; the named singleton `L` stays, as in clingo.
        assert_eq!(lines.len(), 4, "{text}");
        assert!(lines[0].ends_with("(B,T):-holds(on(_,B),(T-1))."), "{text}");
        assert!(lines[1].starts_with(":-move(B,L,T),#p"), "{text}");
        assert!(lines[2].ends_with(":-p(_)."), "{text}");
        assert!(lines[3].starts_with("a:-not #p"), "{text}");
    }

    #[test]
    fn identical_projections_are_shared() {
        let l = lower(
            ":- move(B,L,T), holds(on(_,B),T-1).\n\
             :- move(B,L,T), block(L), holds(on(_,L),T-1).\n\
             :- move(B,L,T), holds(on(B,_),T-1).",
        );
        let text = l.text();
        let lines: Vec<&str> = text.lines().collect();
        // One projection for `holds(on(_,X),T-1)` (used twice), one for `holds(on(X,_),T-1)`.
        assert_eq!(lines.len(), 5, "{text}");
        let aux = |line: &str| line[line.find("#p").expect("an auxiliary atom")..][..5].to_string();
        assert_eq!(aux(lines[1]), aux(lines[0]), "{text}");
        assert_eq!(aux(lines[2]), aux(lines[0]), "{text}");
        assert_ne!(aux(lines[3]), aux(lines[0]), "{text}");
        assert!(lines[1].contains("(B,T)"), "{text}");
        assert!(lines[2].contains("(L,T)"), "{text}");
    }

    #[test]
    fn negated_anonymous_variables_are_projected_inside_conditions() {
        // In a conditional literal, an aggregate element and a head condition alike:
        // `not p(X,_)` becomes `not #p(X)` with `#p(X) :- p(X,_).`, shared by all three.
        let l = lower(
            ":- not p(X,_) : q(X).\n\
             :- #count{ X : not p(X,_), q(X) } > 1.\n\
             a(X) : q(X), not p(X,_) :- r.",
        );
        let text = l.text();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 4, "{text}");
        assert!(
            lines[0].starts_with("#p") && lines[0].ends_with(":-p(X,_)."),
            "{text}"
        );
        assert!(!lines[1..].iter().any(|l| l.contains(",_")), "{text}");
    }

    #[test]
    fn positive_anonymous_variables_inside_conditions_stay() {
        // A positive literal binds its anonymous variables itself.
        let l = lower("z :- #count{ X : p(X,_) } > 1.");
        assert_eq!(l.text().lines().count(), 1, "{}", l.text());
    }

    #[test]
    fn named_singletons_under_not_stay_unsafe() {
        let l = lower("a :- not p(X), q.");
        assert_eq!(l.text(), "a:-not p(X),q.\n");
    }

    #[test]
    fn single_positive_literals_stay() {
        let l = lower("q(X) :- p(X,_).");
        assert_eq!(l.text(), "q(X):-p(X,_).\n");
    }
}
