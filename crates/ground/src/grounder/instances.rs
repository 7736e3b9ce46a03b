//! Several instances of a part with parameters, grounded as one.
//!
//! A ground call may ask for many instances of one part: an incremental session's
//! first call grounds `step(0)`, …, `step(10)` at once. Lowering every statement once
//! per instance (parameters substituted by their values) rewrites, orders and plans
//! the same rules again for each value. Instead, a statement that mentions its part's
//! parameters is lowered once with each parameter as a variable, ranging over a fresh
//! internal predicate whose facts are the requested argument tuples:
//!
//! ```text
//! #program step(t).   holds(F,t) :- holds(F,t-1), not -holds(F,t).
//! ground step(1), step(2)
//!   ⇒  holds(F,T) :- holds(F,T-1), not -holds(F,T), #part(T).    #part(1). #part(2).
//! ```
//!
//! The instances of the rule are those of the substituted rules: the part literal binds
//! the parameters to exactly the requested values, and what the substitution would
//! have folded (`t-1`) is evaluated at instantiation. The predicate is new at every call
//! (`#part_step@n`; a name with `#` is internal, never shown), so a later call's
//! instances do not see the values of earlier ones (a rule of an earlier call is never
//! instantiated again). Its facts are true and drop out of the ground rules.
//!
//! Statements that keep the per-instance path: those that do not mention a parameter
//! (lowered once: their instances would be the same rule), CR-rules (each instance
//! is a rule with a cost of its own), and the kinds without a body to carry the literal
//! (`#minimize`, `#heuristic`, `#edge`, `#project`, an `#external` whose value names a
//! parameter).

use aspire_base::{Span, StrId};
use aspire_program::Symbol;
use aspire_syntax::ast::{
    Atom, BodyLiteral, Literal, LiteralKind, Project, Show, Sign, Statement, StatementKind, Term,
    TermKind,
};

/// The requested instances of one part.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Group {
    /// The part's name.
    pub name: StrId,
    /// The argument tuples, distinct, in request order.
    pub args: Vec<Vec<Symbol>>,
}

/// Groups the requested parts by name and number of arguments, in the order of their
/// first request (a part without parameters, or asked for once, is a group of one).
pub fn group(parts: &[crate::grounder::part::Part]) -> Vec<Group> {
    let mut groups: Vec<Group> = Vec::new();
    for p in parts {
        let same = groups
            .iter_mut()
            .find(|g| g.name == p.name && g.args.first().is_some_and(|a| a.len() == p.args.len()));
        match same {
            Some(g) if !p.args.is_empty() => {
                if !g.args.contains(&p.args) {
                    g.args.push(p.args.clone());
                }
            }
            Some(_) => {}
            None => groups.push(Group {
                name: p.name,
                args: vec![p.args.clone()],
            }),
        }
    }
    groups
}

/// Whether `t` names one of the constants `params` (where their substitution would put
/// a value).
fn mentions_term(t: &mut Term, params: &[StrId]) -> bool {
    let mut found = false;
    crate::rewrite::consts::substitute_with(t, &mut |n| {
        found |= params.contains(&n);
        None
    });
    found
}

/// Whether a statement mentions one of `params`.
pub fn mentions(kind: &StatementKind, params: &[StrId]) -> bool {
    let mut kind = kind.clone();
    let mut found = false;
    crate::rewrite::visit::statement_terms(&mut kind, &mut |t| {
        found |= mentions_term(t, params);
    });
    found
}

/// The statement with the part literal `name(params…)` added to its body, or `None`
/// when it keeps the per-instance path (see the module doc).
pub fn with_part_literal(stmt: &Statement, name: StrId, params: &[StrId]) -> Option<Statement> {
    let span = stmt.span;
    let literal = part_literal(name, params, span);
    let mut kind = stmt.kind.clone();
    match &mut kind {
        StatementKind::Rule(r) => r.body.push(literal),
        StatementKind::Weak(w) => w.body.push(literal),
        StatementKind::Show(Show::Term { body, .. }) => body.push(literal),
        StatementKind::Project(Project::Atom { body, .. }) => body.push(literal),
        StatementKind::External(e) => {
            if e.value
                .clone()
                .is_some_and(|mut v| mentions_term(&mut v, params))
            {
                return None;
            }
            e.body.push(literal);
        }
        _ => return None,
    }
    Some(Statement { span, kind })
}

/// `name(p1, …, pn)`, the parameters written as the constants that the substitution of
/// the part's parameters replaces.
fn part_literal(name: StrId, params: &[StrId], span: Span) -> BodyLiteral {
    let args = params
        .iter()
        .map(|&p| Term {
            span,
            kind: TermKind::Function {
                name: p,
                args: Vec::new(),
            },
        })
        .collect();
    BodyLiteral::Literal(Literal {
        span,
        sign: Sign::Pos,
        kind: LiteralKind::Atom(Atom {
            span,
            negated: false,
            name,
            args,
            pool: Vec::new(),
        }),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grounder::part::Part;
    use aspire_program::SymbolTable;

    #[test]
    fn parts_group_by_name_and_arity_in_request_order() {
        let mut t = SymbolTable::new();
        let step = t.strings_mut().intern("step");
        let base = t.strings_mut().intern("base");
        let part = |name, args: &[i32]| Part {
            name,
            args: args.iter().map(|&a| Symbol::int(a)).collect(),
        };
        let parts = [
            part(base, &[]),
            part(step, &[1]),
            part(step, &[2]),
            part(step, &[1]),
            part(step, &[1, 2]),
            part(base, &[]),
        ];
        let groups = group(&parts);
        let shape: Vec<(StrId, usize)> = groups.iter().map(|g| (g.name, g.args.len())).collect();
        assert_eq!(shape, vec![(base, 1), (step, 2), (step, 1)]);
        assert_eq!(
            groups[1].args,
            vec![vec![Symbol::int(1)], vec![Symbol::int(2)]]
        );
    }
}
