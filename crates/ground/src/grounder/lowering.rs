//! Step 1 of a ground call: the requested parts' statements, rewritten and lowered.
//!
//! Each stored statement of a requested part is lowered with its parameters bound:
//! once per requested instance (the parameters replaced by their values), or, when a
//! call asks for several instances of a part, once with the parameters as variables
//! over a new part predicate ([`crate::grounder::instances`]). Constants are resolved
//! first, over every `#const` added so far (of any part) and the command line's
//! overrides.
//!
//! Then safety: a rule with an unsafe variable is an error naming the statement as
//! written and each unsafe variable at its occurrence, and nothing is grounded.

use super::{Grounder, Part, Stored};
use crate::ir::{self, PredId, Sig};
use crate::rewrite::{self, consts::Consts, lower::Directives, lower::Lowerer};
use aspire_base::{Diagnostic, Diagnostics, HashMap, StrId};
use aspire_program::{Symbol, SymbolTable};
use aspire_syntax::ast;
use std::borrow::Cow;

/// What lowering the parts of one call produced.
pub(super) struct Lowered {
    /// The rules, in input order.
    pub rules: Vec<ir::Rule>,
    /// `#show`, `#project`, `#defined` and the like.
    pub directives: Directives,
    /// The part predicates of this call with their facts (the argument tuples of the
    /// instances grounded as one).
    pub instances: Vec<(PredId, Vec<Vec<Symbol>>)>,
}

/// The parameters of one lowering: each parameter's name with its value or variable.
type Params = HashMap<StrId, ast::Term>;

impl Grounder {
    /// Rewrites and lowers the statements of `parts` (see the module doc).
    pub(super) fn lower(
        &mut self,
        parts: &[Part],
        symbols: &mut SymbolTable,
        diags: &mut Diagnostics,
    ) -> Lowered {
        let defs: Vec<&ast::Const> = self
            .stored
            .iter()
            .filter_map(|s| match &s.stmt.kind {
                ast::StatementKind::Const(c) => Some(c),
                _ => None,
            })
            .collect();
        let consts = Consts::resolve(&defs, &self.overrides, symbols, diags);
        let mut out = Lowered {
            rules: Vec::new(),
            directives: Directives::default(),
            instances: Vec::new(),
        };
        let mut projections = rewrite::project::Projections::default();
        let mut lw = Lowerer {
            symbols,
            preds: &mut self.preds,
            next_id: &mut self.next_id,
            projections: &mut projections,
            diags,
        };
        for group in crate::grounder::instances::group(parts) {
            let arity = group.args[0].len();
            // Several instances: one lowering, the parameters ranging over a new
            // internal predicate (`crate::grounder::instances`).
            let part_pred = (group.args.len() > 1).then(|| {
                self.part_calls += 1;
                let name = format!("#part_{}@{}", lw.symbols.str(group.name), self.part_calls);
                let sig = Sig {
                    name: lw.symbols.strings_mut().intern(&name),
                    arity: arity as u32,
                    negated: false,
                };
                out.instances
                    .push((lw.preds.intern(sig), group.args.clone()));
                sig.name
            });
            for s in &self.stored {
                if s.part != group.name || s.params.len() != arity {
                    continue;
                }
                for (stmt, params) in lowerings(s, part_pred, &group.args, lw.symbols) {
                    rewrite::statement(
                        &stmt,
                        s.origin,
                        &consts,
                        &params,
                        &mut self.cr_index,
                        &mut lw,
                        &mut out.rules,
                        &mut out.directives,
                    );
                }
            }
        }
        out
    }

    /// Reports every rule with an unsafe variable.
    pub(super) fn report_unsafe(
        &self,
        rules: &[ir::Rule],
        symbols: &SymbolTable,
        diags: &mut Diagnostics,
    ) {
        for rule in rules {
            let bad = crate::analyze::safety::unsafe_vars(rule);
            if bad.is_empty() {
                continue;
            }
            let stmt = self
                .stored
                .iter()
                .find(|s| s.origin == rule.origin)
                .map(|s| aspire_syntax::print::display(&s.stmt, symbols.strings()).to_string())
                .unwrap_or_default();
            let mut d = Diagnostic::error(rule.span, format!("unsafe variables in:\n  {stmt}"));
            for v in bad {
                let (name, span) = rule.vars[v.raw() as usize];
                d = d.with_note(Some(span), format!("'{}' is unsafe", symbols.str(name)));
            }
            diags.push(d);
        }
    }
}

/// What to lower for the stored statement `s` of a part requested with the argument
/// tuples `args`: the statement once with its parameters as variables over `part_pred`
/// (when several instances are grounded as one and the statement can carry the part
/// literal), else once per instance with the parameters' values.
fn lowerings<'s>(
    s: &'s Stored,
    part_pred: Option<StrId>,
    args: &[Vec<Symbol>],
    symbols: &mut SymbolTable,
) -> Vec<(Cow<'s, ast::Statement>, Params)> {
    if let Some(pred) = part_pred {
        let names: Vec<StrId> = s.params.iter().map(|p| p.name).collect();
        let one = if crate::grounder::instances::mentions(&s.stmt.kind, &names) {
            crate::grounder::instances::with_part_literal(&s.stmt, pred, &names)
        } else if matches!(s.stmt.kind, ast::StatementKind::CrRule(_)) {
            None
        } else {
            Some(s.stmt.clone())
        };
        if let Some(stmt) = one {
            let mut params = Params::default();
            for p in &s.params {
                let var = format!("#P{}", symbols.str(p.name));
                let var = symbols.strings_mut().intern(&var);
                let kind = ast::TermKind::Var(var);
                params.insert(p.name, ast::Term { span: p.span, kind });
            }
            return vec![(Cow::Owned(stmt), params)];
        }
    }
    args.iter()
        .map(|values| {
            let mut params = Params::default();
            for (p, &v) in s.params.iter().zip(values) {
                params.insert(p.name, rewrite::consts::symbol_term(v, symbols, p.span));
            }
            (Cow::Borrowed(&s.stmt), params)
        })
        .collect()
}
