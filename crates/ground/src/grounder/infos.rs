//! The grounder's information messages, as gringo gives them: an atom that occurs in
//! no rule head (`info: atom does not occur in any rule head`) and an operation that is
//! undefined for the values it met (`info: operation undefined`), each with the text of
//! the atom or operation as written.

use super::Grounder;
use crate::ir::{self, Head, Lit};
use aspire_base::{Diagnostic, Diagnostics, Span};
use aspire_program::SymbolTable;
use aspire_syntax::ast;

impl Grounder {
    /// `info: operation undefined` for each span, in source order.
    pub(super) fn report_undefined_operations(
        &self,
        rules: &[ir::Rule],
        mut spans: Vec<Span>,
        symbols: &SymbolTable,
        diags: &mut Diagnostics,
    ) {
        spans.sort();
        for span in spans {
            let text = self.undefined_text(rules, span, symbols);
            diags.push(Diagnostic::info(
                span,
                format!("operation undefined:\n  {text}"),
            ));
        }
    }

    /// The text of the operation at `span` (for `info: operation undefined`).
    fn undefined_text(&self, rules: &[ir::Rule], span: Span, symbols: &SymbolTable) -> String {
        for r in rules {
            let mut found = None;
            r.for_each_term(&mut |t| {
                t.for_each_subterm(&mut |s| {
                    if let ir::Term::Unary(_, _, sp) | ir::Term::Binary(_, _, _, sp) = s
                        && *sp == span
                        && found.is_none()
                    {
                        found = Some(s);
                    }
                })
            });
            if let Some(t) = found {
                let printer = crate::ir::display::Printer {
                    symbols,
                    preds: &self.preds,
                    vars: &r.vars,
                };
                let mut out = String::new();
                printer.term(t, &mut out);
                return out;
            }
        }
        String::new()
    }

    /// `info: atom does not occur in any rule head` for each body atom (and negative
    /// head literal) of `rules` whose predicate no head defines and no `#defined` names.
    pub(super) fn report_undefined_atoms(
        &self,
        rules: &[ir::Rule],
        symbols: &SymbolTable,
        diags: &mut Diagnostics,
    ) {
        for r in rules {
            let printer = crate::ir::display::Printer {
                symbols,
                preds: &self.preds,
                vars: &r.vars,
            };
            let mut report = |l: &Lit| {
                if let Lit::Atom { atom, span, .. } = l {
                    let sig = self.preds.sigs[atom.pred];
                    if !self.heads.contains(&atom.pred) && !self.defined.contains(&sig) {
                        let mut text = String::new();
                        printer.atom(atom, &mut text);
                        diags.push(Diagnostic::info(
                            *span,
                            format!("atom does not occur in any rule head:\n  {text}"),
                        ));
                    }
                }
            };
            ir::walk_lits(&r.body, &mut report);
            if let Head::Disjunction(es) = &r.head {
                for e in es {
                    ir::walk_lits(&e.cond, &mut report);
                    for (sign, a) in &e.lits {
                        if *sign != ast::Sign::Pos {
                            report(&Lit::Atom {
                                sign: *sign,
                                atom: a.clone(),
                                span: r.span,
                            });
                        }
                    }
                }
            }
        }
    }
}
