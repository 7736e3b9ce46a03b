//! Splitting a rule whose aggregates, conditional literals or conditional disjunctions
//! read predicates of its own component (see the parent module for the scheme).
//!
//! Before ⇒ after, for `H :- S, A.` with `A` an aggregate over the component:
//! ```text
//! #dom_A(G) :- S'.          S' = the literals of S that do not need A's value
//! «accumulate e» :- #dom_A(G), cond_e.        one rule per element e of A
//! H :- S, #val_A(G).        (#val_A(G, V) when A is an assignment V = #f{…})
//! ```
//! A conditional literal is split the same way; a disjunction with recursive conditions
//! keeps its instances (with their ground bodies) in `#disj…` and collects its
//! disjuncts, which are emitted at the fixpoint.

use super::rec::{Rec, RecKind};
use crate::instantiate::domain::Domain;
use crate::ir::preds::Preds;
use crate::ir::{AggElem, AtomPat, Head, Lit, PredId, Rule, Sig, Term, VarId};
use aspire_base::{IndexVec, Span};
use aspire_program::SymbolTable;
use aspire_syntax::ast::{CmpOp, Sign};

/// Whether some atom of `lits` (recursively) is over an open predicate.
pub fn mentions_open(lits: &[Lit], open: &[bool]) -> bool {
    let mut found = false;
    crate::ir::walk_lits(lits, &mut |l| {
        if let Lit::Atom { atom, .. } = l {
            found |= open[atom.pred.raw() as usize];
        }
    });
    found
}

fn is_recursive(l: &Lit, open: &[bool]) -> bool {
    match l {
        Lit::Agg(a) => a.elems.iter().any(|e| mentions_open(&e.cond, open)),
        Lit::Cond(c) => {
            mentions_open(&c.cond, open)
                || c.alts.iter().any(|(l, ext)| {
                    mentions_open(std::slice::from_ref(l), open) || mentions_open(ext, open)
                })
        }
        _ => false,
    }
}

fn recursive_head(h: &Head, open: &[bool]) -> bool {
    matches!(h, Head::Disjunction(es) if es.iter().any(|e| mentions_open(&e.cond, open) || mentions_open(&e.conj, open)))
}

/// Whether `rule` needs splitting in a component whose predicates are `open`.
pub fn needs_split(rule: &Rule, open: &[bool]) -> bool {
    rule.body.iter().any(|l| is_recursive(l, open)) || recursive_head(&rule.head, open)
}

/// What splitting needs to change in the grounder's tables.
pub struct Tables<'a> {
    /// Predicates (pseudo-predicates are added).
    pub preds: &'a mut Preds,
    /// Domains (one per new pseudo-predicate).
    pub domains: &'a mut IndexVec<PredId, Domain>,
    /// Which predicates are open (the new ones are).
    pub open: &'a mut Vec<bool>,
    /// Symbols (for pseudo-predicate names).
    pub symbols: &'a mut SymbolTable,
}

impl Tables<'_> {
    /// A new pseudo-predicate named `prefix` and a number no other predicate has.
    ///
    /// The number matters: the copies of one rule that pool expansion makes share
    /// their constructs' ids and origin, may be split in different components, and
    /// each copy must keep its own instances (a shared domain feeds one copy's
    /// instances to the other's accumulate rules, which have no table for them).
    fn pseudo(&mut self, prefix: String, arity: usize) -> PredId {
        let name = format!("{prefix}_{}", self.preds.len());
        let name = self.symbols.strings_mut().intern(&name);
        let p = self.preds.intern(Sig {
            name,
            arity: arity as u32,
            negated: false,
        });
        while self.domains.len() < self.preds.len() {
            let sig = self.preds.sigs[self.domains.next_index()];
            self.domains.push(Domain::new(sig));
        }
        if self.open.len() < self.preds.len() {
            self.open.resize(self.preds.len(), false);
        }
        self.open[p.raw() as usize] = true;
        p
    }
}

/// Splits `rule` (see the module doc), appending the resulting rules to `out` and the
/// constructs to `recs`.
///
/// # Errors
/// The span of a construct whose global variables the rest of the body does not bind.
pub fn split(
    rule: &Rule,
    open: &[bool],
    t: &mut Tables<'_>,
    recs: &mut Vec<Rec>,
    out: &mut Vec<Rule>,
) -> Result<(), Span> {
    let (plain, constructs): (Vec<&Lit>, Vec<&Lit>) =
        rule.body.iter().partition(|l| !is_recursive(l, open));
    let s: Vec<Lit> = plain.into_iter().cloned().collect();
    let bound = crate::analyze::safety::bound_by(&s);
    // The instances are registered by the literals that do not need the constructs'
    // values (`X >= 0` after `X = #sum{…}` waits for the value atom).
    let s_dom: Vec<Lit> = s
        .iter()
        .filter(|l| {
            let mut all = true;
            crate::ir::for_each_lit_var(l, &mut |v| all &= bound.contains(v));
            all
        })
        .cloned()
        .collect();
    let mut main_body = s.clone();
    for lit in constructs {
        let (id, globals, span) = match lit {
            Lit::Agg(a) => (a.id, &a.globals, a.span),
            Lit::Cond(c) => (c.id, &c.globals, c.span),
            _ => unreachable!("only aggregates and conditional literals are split"),
        };
        let key_vars: Vec<VarId> = globals
            .iter()
            .copied()
            .filter(|&v| bound.contains(v))
            .collect();
        let unbound: Vec<VarId> = globals
            .iter()
            .copied()
            .filter(|&v| !bound.contains(v))
            .collect();
        let key: Vec<Term> = key_vars.iter().map(|&v| Term::Var(v)).collect();
        let rec = recs.len() as u32;
        let dom = t.pseudo(format!("#dom{id}"), key.len());
        let dom_lit = Lit::Atom {
            sign: Sign::Pos,
            atom: AtomPat {
                pred: dom,
                args: key.clone(),
            },
            span,
        };
        out.push(Rule {
            head: Head::Register {
                rec,
                key: key.clone(),
                with_body: false,
                dom,
            },
            body: s_dom.clone(),
            vars: rule.vars.clone(),
            span: rule.span,
            origin: rule.origin,
        });
        let kind = match lit {
            Lit::Agg(a) => {
                let assign = if unbound.is_empty() {
                    None
                } else {
                    let g = a.guards.iter().position(|g| {
                        g.op == CmpOp::Eq
                            && unbound.iter().all(|&u| {
                                let mut found = false;
                                g.term.for_each_var(&mut |w| found |= w == u);
                                found
                            })
                    });
                    match g {
                        Some(g) if a.sign == Sign::Pos => Some(g),
                        _ => return Err(span),
                    }
                };
                for (i, AggElem { cond, .. }) in a.elems.iter().enumerate() {
                    let mut body = vec![dom_lit.clone()];
                    body.extend(cond.iter().cloned());
                    out.push(Rule {
                        head: Head::Accumulate {
                            rec,
                            elem: i as u32,
                            key: key.clone(),
                        },
                        body,
                        vars: rule.vars.clone(),
                        span: rule.span,
                        origin: rule.origin,
                    });
                }
                let mut args = key.clone();
                if let Some(g) = assign {
                    args.push(a.guards[g].term.clone());
                }
                let val = t.pseudo(format!("#val{id}"), args.len());
                main_body.push(Lit::Atom {
                    sign: if assign.is_some() { Sign::Pos } else { a.sign },
                    atom: AtomPat { pred: val, args },
                    span,
                });
                recs.push(Rec::new(
                    RecKind::Agg {
                        agg: (**a).clone(),
                        assign,
                    },
                    key_vars,
                    rule.vars.len(),
                    dom,
                    Some(val),
                ));
                continue;
            }
            Lit::Cond(c) => {
                if !unbound.is_empty() {
                    return Err(span);
                }
                let mut body = vec![dom_lit.clone()];
                body.extend(c.cond.iter().cloned());
                out.push(Rule {
                    head: Head::Accumulate {
                        rec,
                        elem: 0,
                        key: key.clone(),
                    },
                    body,
                    vars: rule.vars.clone(),
                    span: rule.span,
                    origin: rule.origin,
                });
                RecKind::Cond((**c).clone())
            }
            _ => unreachable!("checked above"),
        };
        let val = t.pseudo(format!("#val{id}"), key.len());
        main_body.push(Lit::Atom {
            sign: Sign::Pos,
            atom: AtomPat {
                pred: val,
                args: key.clone(),
            },
            span,
        });
        recs.push(Rec::new(kind, key_vars, rule.vars.len(), dom, Some(val)));
    }
    let main = Rule {
        head: rule.head.clone(),
        body: main_body,
        vars: rule.vars.clone(),
        span: rule.span,
        origin: rule.origin,
    };
    if !recursive_head(&main.head, open) {
        out.push(main);
        return Ok(());
    }
    // A disjunction with recursive conditions: collect its elements per instance.
    let Head::Disjunction(elems) = &main.head else {
        unreachable!("recursive_head holds only for disjunctions")
    };
    let bound = crate::analyze::safety::bound_by(&main.body);
    let key_vars: Vec<VarId> = bound.iter().collect();
    let key: Vec<Term> = key_vars.iter().map(|&v| Term::Var(v)).collect();
    let rec = recs.len() as u32;
    let dom = t.pseudo(format!("#disj{}", rule.origin.raw()), key.len());
    out.push(Rule {
        head: Head::Register {
            rec,
            key: key.clone(),
            with_body: true,
            dom,
        },
        body: main.body.clone(),
        vars: rule.vars.clone(),
        span: rule.span,
        origin: rule.origin,
    });
    for (i, e) in elems.iter().enumerate() {
        let mut body = vec![Lit::Atom {
            sign: Sign::Pos,
            atom: AtomPat {
                pred: dom,
                args: key.clone(),
            },
            span: rule.span,
        }];
        body.extend(e.cond.iter().cloned());
        out.push(Rule {
            head: Head::Accumulate {
                rec,
                elem: i as u32,
                key: key.clone(),
            },
            body,
            vars: rule.vars.clone(),
            span: rule.span,
            origin: rule.origin,
        });
    }
    recs.push(Rec::new(
        RecKind::Disj(elems.clone()),
        key_vars,
        rule.vars.len(),
        dom,
        None,
    ));
    Ok(())
}
