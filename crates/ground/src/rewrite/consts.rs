//! Rewrite pass: constants and program parameters.
//!
//! `#const n = t.` makes every occurrence of the constant term `n` stand for `t`;
//! `-c n=v` on the command line overrides a `[default]` definition (and defines `n`
//! if the program does not), an `[override]` definition wins over `-c`. Values may
//! mention other constants; a cycle is an error, as is a second definition of the same
//! name (clingo: "redefinition of constant"). Inside a part `#program step(t).` grounded
//! with `step(3)`, the parameter `t` stands for `3` and shadows any constant `t`.
//!
//! Before ⇒ after:
//! ```text
//! #const n = 3.  #const m = n+1.  p(1..m).    ⇒    p(1..(3+1)).
//! #program step(t).  q(t).   (ground step(5))  ⇒    q(5).
//! ```

use aspire_base::{Diagnostic, Diagnostics, HashMap, Span, StrId};
use aspire_program::{Symbol, SymbolRef, SymbolTable};
use aspire_syntax::ast::{Const, ConstKind, Term, TermKind, UnOp};

/// The resolved constants of a program.
#[derive(Clone, Debug, Default)]
pub struct Consts {
    map: HashMap<StrId, Term>,
}

impl Consts {
    /// Resolves the `#const` definitions `defs` with the command-line `overrides`.
    pub fn resolve(
        defs: &[&Const],
        overrides: &[(StrId, Term)],
        symbols: &SymbolTable,
        diags: &mut Diagnostics,
    ) -> Consts {
        let mut first: HashMap<StrId, &Const> = HashMap::default();
        let mut raw: HashMap<StrId, Term> = HashMap::default();
        for d in defs {
            if let Some(prev) = first.get(&d.name.name) {
                diags.push(
                    Diagnostic::error(
                        d.span,
                        format!(
                            "redefinition of constant:\n  #const {}={}.",
                            symbols.str(d.name.name),
                            aspire_syntax::print::display(&d.value, symbols.strings())
                        ),
                    )
                    .with_note(Some(prev.span), "constant also defined here"),
                );
                continue;
            }
            first.insert(d.name.name, d);
            raw.insert(d.name.name, d.value.clone());
        }
        for (name, value) in overrides {
            let overridden = first
                .get(name)
                .is_some_and(|d| d.kind == ConstKind::Override);
            if !overridden {
                raw.insert(*name, value.clone());
            }
        }
        // Resolve references between constants (depth-first, detecting cycles).
        let mut map: HashMap<StrId, Term> = HashMap::default();
        let mut names: Vec<StrId> = raw.keys().copied().collect();
        names.sort_by(|a, b| symbols.str(*a).cmp(symbols.str(*b)));
        for name in names {
            let mut stack = Vec::new();
            resolve_one(name, &raw, &mut map, &mut stack, symbols, diags);
        }
        Consts { map }
    }

    /// Whether no constant is defined.
    pub fn is_empty(&self) -> bool {
        self.map.is_empty()
    }
}

fn resolve_one(
    name: StrId,
    raw: &HashMap<StrId, Term>,
    map: &mut HashMap<StrId, Term>,
    stack: &mut Vec<StrId>,
    symbols: &SymbolTable,
    diags: &mut Diagnostics,
) -> Option<Term> {
    if let Some(t) = map.get(&name) {
        return Some(t.clone());
    }
    let value = raw.get(&name)?;
    if stack.contains(&name) {
        diags.push(Diagnostic::error(
            value.span,
            format!("cyclic constant definition:\n  {}", symbols.str(name)),
        ));
        return None;
    }
    stack.push(name);
    let mut t = value.clone();
    let mut ok = true;
    substitute_with(&mut t, &mut |n| {
        // `#const a = a.` makes `a` the constant itself.
        if n != name && raw.contains_key(&n) {
            let r = resolve_one(n, raw, map, stack, symbols, diags);
            ok &= r.is_some();
            r
        } else {
            None
        }
    });
    stack.pop();
    if ok {
        map.insert(name, t.clone());
        Some(t)
    } else {
        None
    }
}

/// Replaces every constant term `n` of `t` for which `lookup(n)` gives a value.
/// Replaces each constant `c` of `t` (a name without arguments) by `lookup(c)`, where
/// that is `Some`.
pub(crate) fn substitute_with(t: &mut Term, lookup: &mut dyn FnMut(StrId) -> Option<Term>) {
    match &mut t.kind {
        TermKind::Function { name, args } if args.is_empty() => {
            if let Some(mut v) = lookup(*name) {
                v.span = t.span;
                *t = v;
            }
        }
        TermKind::Function { args, .. } | TermKind::Call { args, .. } => {
            args.iter_mut().for_each(|a| substitute_with(a, lookup))
        }
        TermKind::Tuple(ts) | TermKind::Pool(ts) => {
            ts.iter_mut().for_each(|a| substitute_with(a, lookup))
        }
        TermKind::Unary(_, a) => substitute_with(a, lookup),
        TermKind::Binary(_, a, b) | TermKind::Interval(a, b) => {
            substitute_with(a, lookup);
            substitute_with(b, lookup);
        }
        _ => {}
    }
}

/// Substitutes the part parameters `params` (first) and the constants in `t`.
pub fn substitute(t: &mut Term, consts: &Consts, params: &HashMap<StrId, Term>) {
    if consts.is_empty() && params.is_empty() {
        return;
    }
    substitute_with(t, &mut |n| {
        params.get(&n).or_else(|| consts.map.get(&n)).cloned()
    });
}

/// A symbol as an AST term (for part parameters).
pub fn symbol_term(s: Symbol, symbols: &SymbolTable, span: Span) -> Term {
    let kind = match symbols.get(s) {
        SymbolRef::Int(n) => TermKind::Int(n),
        SymbolRef::Str(id) => TermKind::Str(id),
        SymbolRef::Inf => TermKind::Inf,
        SymbolRef::Sup => TermKind::Sup,
        SymbolRef::Fun {
            name,
            args,
            negative,
        } => {
            let args: Vec<Term> = args
                .iter()
                .map(|&a| symbol_term(a, symbols, span))
                .collect();
            let inner = if symbols.str(name).is_empty() {
                TermKind::Tuple(args)
            } else {
                TermKind::Function { name, args }
            };
            if negative {
                TermKind::Unary(UnOp::Neg, Box::new(Term { span, kind: inner }))
            } else {
                inner
            }
        }
    };
    Term { span, kind }
}

#[cfg(test)]
mod tests {
    use crate::testutil::lower;

    #[test]
    fn constants_are_substituted_transitively() {
        let l = lower("#const n = 3. #const m = n+1. p(m, n).");
        assert_eq!(l.text(), "p(4,3).\n");
    }

    #[test]
    fn redefinition_and_cycles_are_errors() {
        let l = lower("#const a = 1. #const a = 2. p(a).");
        assert!(
            l.diags
                .iter()
                .any(|d| d.message.starts_with("redefinition of constant"))
        );
        let l = lower("#const a = b. #const b = a. p(a).");
        assert!(
            l.diags
                .iter()
                .any(|d| d.message.starts_with("cyclic constant definition"))
        );
        // A constant defined as itself is the constant.
        let l = lower("#const a = a. p(a).");
        assert!(!l.diags.has_errors());
        assert_eq!(l.text(), "p(a).\n");
    }
}
