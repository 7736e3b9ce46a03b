//! One check, statement by statement: the model condition while instantiating, then
//! minimality, acyclicity, the shown symbols and the cost.
//!
//! Every statement is instantiated over M by `body::Ev::solve`; what an instance
//! does depends on the statement:
//!
//! - a rule checks its head and adds its reduct rules (`instances`);
//! - a CR-rule does the same for the instances whose name the model applies;
//! - a weak constraint or minimize element adds its tuple `(w, p, t…)` to the set
//!   of cost tuples; an applied CR-rule adds `(w, p, name)`, as the engine's weak
//!   constraint `:~ #appl(n). [w@p, n]` does;
//! - `#show t : body` adds `t` to the shown terms, `#edge` its edges;
//! - `#external a : body. [v]` with `v = true` requires `a`, and with `true` or
//!   `free` makes a true `a` a fact of the reduct (it is an input, not derived).
//!
//! The order of the reports is fixed: the first violated instance (in program
//! order), then complementary atoms, externals, applied CR-rules, minimality, edges,
//! shown symbols, costs.

use super::body::{Ev, lit_vars};
use super::eval::{self, Subst};
use super::formula::F;
use super::instances::{GHead, GRule};
use super::ir::{BodyElem, ExternalValue, Head, Kind, Lit, LitKind, Show, Stmt};
use super::model::{Model, Pred};
use super::output::Outputs;
use super::{NgError, Rejection, describe, least, sat};
use aspire_base::HashSet;
use aspire_program::{Symbol, SymbolTable};
use aspire_syntax::ast::Sign;

/// What a printed answer set says.
#[derive(Clone, Copy, Debug)]
pub struct Claim<'a> {
    /// Every true atom, by name (the grounder's own `#` atoms may be among them; the
    /// CR-rules' `#appl(n)` say which CR-rules are applied).
    pub atoms: &'a [Symbol],
    /// The shown symbols as printed (any order), or `None` not to check them.
    pub shown: Option<&'a [Symbol]>,
    /// The printed cost vector as `(priority, cost)`, or `None` not to check it.
    pub costs: Option<&'a [(i32, i64)]>,
}

/// The predicates in rule heads, and those defined only by facts.
fn head_preds(stmts: &[Stmt]) -> (Vec<Pred>, Vec<Pred>) {
    let mut heads: Vec<Pred> = Vec::new();
    let mut not_facts: Vec<Pred> = Vec::new();
    let pred = |l: &Lit| match &l.kind {
        LitKind::Atom(a) => Some((a.name, a.args.len(), a.negated)),
        _ => None,
    };
    for st in stmts {
        let (Kind::Rule(r) | Kind::Cr { rule: r, .. }) = &st.kind else {
            continue;
        };
        let fact = r.body.is_empty() && matches!(st.kind, Kind::Rule(_));
        let mut add = |p: Option<Pred>, plain: bool| {
            if let Some(p) = p {
                heads.push(p);
                if !(fact && plain) {
                    not_facts.push(p);
                }
            }
        };
        match &r.head {
            Head::None => {}
            Head::Lit(l) => add(pred(l), l.sign == Sign::Pos),
            Head::Disj(es) => es.iter().for_each(|e| add(pred(&e.lit), false)),
            Head::Choice { elems, .. } => elems.iter().for_each(|e| add(pred(&e.lit.lit), false)),
        }
    }
    let facts = heads
        .iter()
        .copied()
        .filter(|p| !not_facts.contains(p))
        .collect();
    (heads, facts)
}

/// Externals the check can read: no rule defines their atoms, and their conditions
/// are facts (so that "the condition holds in M" is "the external exists").
pub fn check_externals(stmts: &[Stmt], tab: &SymbolTable) -> Result<(), NgError> {
    let (heads, facts) = head_preds(stmts);
    for st in stmts {
        let Kind::External(a, body, _) = &st.kind else {
            continue;
        };
        if heads.contains(&(a.name, a.args.len(), a.negated)) {
            return Err(NgError::Unsupported(format!(
                "`{}`: an external atom that rules also define (whether the declaration \
                 counts depends on the ground program)",
                st.text
            )));
        }
        let factual = body.iter().all(|e| match e {
            BodyElem::Lit(Lit {
                sign: Sign::Pos,
                kind: LitKind::Atom(b),
            }) => facts.contains(&(b.name, b.args.len(), b.negated)),
            BodyElem::Lit(Lit {
                kind: LitKind::Cmp(..) | LitKind::Bool(_),
                ..
            }) => true,
            _ => false,
        });
        if !factual {
            return Err(NgError::Unsupported(format!(
                "`{}`: an external whose condition is not made of facts",
                st.text
            )));
        }
        let _ = tab;
    }
    Ok(())
}

/// The check of one claim (see the module doc).
pub fn check(
    stmts: &[Stmt],
    tab: &mut SymbolTable,
    cr_costs: bool,
    claim: &Claim<'_>,
) -> Result<(), NgError> {
    let m = Model::new(claim.atoms, tab);
    let mut rules: Vec<GRule> = Vec::new();
    let mut out = Outputs::new(stmts);
    let mut seen: HashSet<Symbol> = HashSet::default();
    let mut externals: Vec<(Symbol, ExternalValue)> = Vec::new();
    for st in stmts {
        let mut ev = Ev {
            m: &m,
            tab,
            anonymous: &st.scope.anonymous,
        };
        let mut s: Subst = vec![None; st.scope.names.len()];
        let r = statement(
            st,
            &mut ev,
            &mut s,
            cr_costs,
            &mut rules,
            &mut out,
            &mut seen,
            &mut externals,
        );
        r.map_err(|e| match e {
            NgError::Unsafe(v) => NgError::Unsupported(format!(
                "`{}`: the variable {} is unsafe",
                st.text,
                v.and_then(|v| st.scope.names.get(v).cloned())
                    .unwrap_or_else(|| "?".to_string())
            )),
            e => e,
        })?;
    }
    let name = |tab: &SymbolTable, a: Symbol| tab.to_string(a);
    for &a in m.atoms() {
        if a.is_negative()
            && let Some(p) = tab.flip_sign(a)
            && m.contains(p)
        {
            return Err(NgError::Rejected(Rejection::Complementary(name(tab, p))));
        }
    }
    for &(a, v) in &externals {
        match (v, m.index(a)) {
            (ExternalValue::True, None) => {
                return Err(NgError::Rejected(Rejection::External(name(tab, a))));
            }
            (ExternalValue::True | ExternalValue::Free, Some(i)) => rules.push(GRule {
                body: F::True,
                head: GHead::Atoms(vec![i]),
            }),
            _ => {}
        }
    }
    let mut applied: Vec<Symbol> = m.applied.iter().copied().collect();
    applied.sort_by(|&a, &b| super::order::compare(tab, a, b));
    if let Some(&n) = applied.iter().find(|n| !seen.contains(*n)) {
        return Err(NgError::Rejected(Rejection::Applied(name(tab, n))));
    }
    minimal(&m, &rules, tab)?;
    out.finish(&m, tab, claim)
}

/// Whether M is a minimal model of the reduct `rules`.
fn minimal(m: &Model, rules: &[GRule], tab: &SymbolTable) -> Result<(), NgError> {
    let names = |pick: &dyn Fn(usize) -> bool| {
        (0..m.len())
            .filter(|&i| pick(i))
            .map(|i| tab.to_string(m.atom(i as u32)))
            .collect::<Vec<_>>()
    };
    if least::definite(rules, tab) {
        let y = least::least_model(rules, m.len(), tab);
        let missing = names(&|i| !y[i]);
        if !missing.is_empty() {
            return Err(NgError::Rejected(Rejection::Unfounded(missing)));
        }
    } else if let Some(y) = sat::smaller_model(rules, m.len(), tab)? {
        return Err(NgError::Rejected(Rejection::NotMinimal(names(&|i| !y[i]))));
    }
    Ok(())
}

/// The instances of one statement.
#[allow(clippy::too_many_arguments)]
fn statement(
    st: &Stmt,
    ev: &mut Ev<'_>,
    s: &mut Subst,
    cr_costs: bool,
    rules: &mut Vec<GRule>,
    out: &mut Outputs,
    seen: &mut HashSet<Symbol>,
    externals: &mut Vec<(Symbol, ExternalValue)>,
) -> Result<(), NgError> {
    let violated = |ev: &Ev<'_>, s: &Subst| {
        NgError::Rejected(Rejection::Violated {
            statement: st.text.clone(),
            instance: describe(&st.scope, s, ev.tab),
        })
    };
    match &st.kind {
        Kind::Rule(r) => ev.solve(&r.body, s, &mut |ev, s, parts| {
            let body = F::and(parts.iter().cloned());
            if ev.head(&r.head, s, &body, rules)? {
                Ok(())
            } else {
                Err(violated(ev, s))
            }
        }),
        Kind::Cr {
            name,
            rule,
            weight,
            priority,
        } => ev.solve(&rule.body, s, &mut |ev, s, parts| {
            let Some(n) = eval::eval_one(name, s, ev.tab).map_err(|v| NgError::Unsafe(Some(v)))?
            else {
                return Ok(());
            };
            if !ev.m.applied.contains(&n) {
                return Ok(());
            }
            seen.insert(n);
            let body = F::and(parts.iter().cloned());
            if !ev.head(&rule.head, s, &body, rules)? {
                return Err(violated(ev, s));
            }
            if cr_costs {
                out.cost(weight, priority, &[], Some(n), false, s, ev.tab)?;
            }
            Ok(())
        }),
        Kind::Weak {
            body,
            weight,
            priority,
            terms,
            negate,
        } => ev.solve(body, s, &mut |ev, s, _| {
            out.cost(weight, priority, terms, None, *negate, s, ev.tab)
        }),
        Kind::Show(Show::Term(t, body)) => ev.solve(body, s, &mut |ev, s, _| {
            let mut vals = Vec::new();
            eval::eval(t, s, ev.tab, &mut vals).map_err(|v| NgError::Unsafe(Some(v)))?;
            out.shown.extend(vals);
            Ok(())
        }),
        Kind::Show(_) => Ok(()),
        Kind::External(a, body, value) => ev.solve(body, s, &mut |ev, s, _| {
            let mut vs = Vec::new();
            lit_vars(
                &Lit {
                    sign: Sign::Pos,
                    kind: LitKind::Atom(a.clone()),
                },
                &mut vs,
            );
            if let Some(&v) = vs.iter().find(|&&v| s[v].is_none()) {
                return Err(NgError::Unsafe(Some(v)));
            }
            let value = match eval::eval_one(value, s, ev.tab)
                .map_err(|v| NgError::Unsafe(Some(v)))?
                .and_then(|v| ev.tab.name(v).filter(|_| ev.tab.args(v).is_empty()))
                .map(|n| ev.tab.str(n))
            {
                Some("true") => ExternalValue::True,
                Some("free") => ExternalValue::Free,
                _ => ExternalValue::False,
            };
            for x in ev.ground_atoms(a, s)? {
                externals.push((x, value));
            }
            Ok(())
        }),
        Kind::Edge(pairs, body) => ev.solve(body, s, &mut |ev, s, _| {
            for (u, v) in pairs {
                let (mut us, mut vs) = (Vec::new(), Vec::new());
                eval::eval(u, s, ev.tab, &mut us).map_err(|v| NgError::Unsafe(Some(v)))?;
                eval::eval(v, s, ev.tab, &mut vs).map_err(|v| NgError::Unsafe(Some(v)))?;
                for &x in &us {
                    for &y in &vs {
                        out.edges.push((x, y));
                    }
                }
            }
            Ok(())
        }),
    }
}
