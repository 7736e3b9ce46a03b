//! The sorts of a law's variables, and the sort atoms each emitted rule needs.
//!
//! See the module docs of `crate::check` for the reading of a law (a variable ranges over
//! the intersection of the sorts of its positions) and for when a sort atom is needed.

use super::{Analyser, Atomic, Elem, Failed, VarSorts};
use crate::sorts::{EXTENSION_CAP, SortId, SortOrigin};
use aspire_base::{HashSet, Span, StrId};

impl Analyser<'_> {
    /// The variables of a law with their minimal sorts; reports variables whose sort
    /// cannot be determined (errors) and laws without ground instances (warnings).
    pub fn variables(&mut self, elems: &[&Elem], law_span: Span) -> Result<Vec<VarSorts>, Failed> {
        let mut order: Vec<(StrId, Span)> = Vec::new();
        for e in elems {
            for o in &e.occs {
                if !order.iter().any(|(v, _)| *v == o.var) {
                    order.push((o.var, o.span));
                }
            }
        }
        let mut out = Vec::new();
        let mut failed = false;
        for (var, first) in order {
            let mut all: Vec<SortId> = Vec::new();
            if let Some(s) = self.domain.var_sort(self.file, var, self.strings) {
                all.push(s);
            }
            for e in elems {
                for o in e.occs.iter().filter(|o| o.var == var) {
                    if let Some(s) = o.sort
                        && !all.contains(&s)
                    {
                        all.push(s);
                    }
                }
            }
            if all.is_empty() {
                let message = format!(
                    "the sort of variable `{}` cannot be determined: it is in no argument of a static, fluent or action, and no `var` declaration names it",
                    self.name(var)
                );
                self.diags.error(first, message);
                failed = true;
                continue;
            }
            let sorts = self.minimal(&all);
            self.warn_empty(var, &sorts, law_span);
            out.push(VarSorts { var, sorts });
        }
        if failed { Err(Failed) } else { Ok(out) }
    }

    /// The sorts of `all` that include no other sort of `all` (of equal ones, the first).
    fn minimal(&self, all: &[SortId]) -> Vec<SortId> {
        let sorts = &self.domain.sorts;
        let consts = &self.domain.consts;
        let mut keep = Vec::new();
        for (i, &s) in all.iter().enumerate() {
            let dominated = all.iter().enumerate().any(|(j, &t)| {
                j != i && sorts.subset(t, s, consts) && (!sorts.subset(s, t, consts) || j < i)
            });
            if !dominated {
                keep.push(s);
            }
        }
        keep
    }

    /// Warns when the sorts of a variable have no common element (under the defaults).
    fn warn_empty(&mut self, var: StrId, sorts: &[SortId], law_span: Span) {
        let consts = &self.domain.consts;
        let mut common: Option<Vec<crate::value::Value>> = None;
        for &s in sorts {
            let Some(ext) = self.domain.sorts.extension(s, consts, EXTENSION_CAP) else {
                return;
            };
            // An empty built-in sort means that the domain declares nothing of that
            // kind (a domain without exogenous actions): a library law about it is
            // vacuous there, not wrong.
            if ext.is_empty() && self.domain.sorts.get(s).origin == SortOrigin::Builtin {
                return;
            }
            common = Some(match common {
                None => ext,
                Some(prev) => {
                    let set: HashSet<_> = ext.into_iter().collect();
                    prev.into_iter().filter(|v| set.contains(v)).collect()
                }
            });
        }
        if common.is_some_and(|c| c.is_empty()) {
            let names: Vec<String> = sorts
                .iter()
                .map(|&s| format!("`{}`", self.sort_name(s)))
                .collect();
            let message = if names.len() == 1 {
                format!(
                    "this law has no ground instance: sort {} of variable `{}` is empty",
                    names[0],
                    self.name(var)
                )
            } else {
                format!(
                    "this law has no ground instance: variable `{}` would be in the sorts {} at once, which have no common element",
                    self.name(var),
                    names.join(", ")
                )
            };
            self.diags.warning(law_span, message);
        }
    }

    /// The sort atoms a rule needs: for each variable and minimal sort, unless a binding
    /// element of the rule covers it (see the module docs). In variable order.
    pub fn sort_atoms(&self, vars: &[VarSorts], binding: &[&Elem]) -> Vec<(StrId, SortId)> {
        let sorts = &self.domain.sorts;
        let consts = &self.domain.consts;
        let mut out = Vec::new();
        for v in vars {
            for &s in &v.sorts {
                let covered = binding.iter().filter(|e| e.binds()).any(|e| {
                    e.occs.iter().any(|o| {
                        o.var == v.var && o.sort.is_some_and(|p| sorts.subset(p, s, consts))
                    })
                });
                if !covered {
                    out.push((v.var, s));
                }
            }
        }
        out
    }
}

impl Analyser<'_> {
    /// Warns about each variable of a law's head that neither its action nor any of its
    /// conditions names: the law then holds for every value of the variable's sort,
    /// whatever the rest of the law says (`exo_block(X, Y) causes blocked(X, Z).` blocks
    /// every road out of `X`). The complement in a default's `not -l` names the head's
    /// variables on purpose and counts as a condition.
    pub fn warn_head_only(&mut self, head: &Elem, body: &[&Elem], vars: &[VarSorts]) {
        let mut warned: Vec<StrId> = Vec::new();
        for o in &head.occs {
            let named = body.iter().any(|e| e.occs.iter().any(|b| b.var == o.var));
            if named || warned.contains(&o.var) {
                continue;
            }
            warned.push(o.var);
            let var = self.name(o.var).to_string();
            let sorts = self.sorts_of(o.var, vars);
            let guard = match sorts.first() {
                Some(s) => {
                    format!(", or write `#{s}({var})` among the conditions if that is meant")
                }
                None => String::new(),
            };
            let message = format!(
                "variable `{var}` is only in the head: the law holds for every `{var}` in {} (name `{var}` in a condition{guard})",
                describe_sorts(&sorts)
            );
            self.diags.warning(o.span, message);
        }
    }

    /// Warns about a condition that is a bare variable (`… if X.`) ranging over every
    /// fluent: it holds as soon as any fluent holds, which is never what a law means. A
    /// variable with a narrower sort (`var G : possible_goal.`, as the Theory of
    /// Intentions writes `-active_goal(G) if G.`) is a condition on those fluents only
    /// and is not warned about.
    pub fn warn_bare_conditions(&mut self, conds: &[Elem], vars: &[VarSorts]) {
        let fluent = self.domain.builtins.fluent;
        for c in conds {
            let Atomic::Holds { term, .. } = &c.atomic else {
                continue;
            };
            let aspire_syntax::ast::TermKind::Var(v) = term.kind else {
                continue;
            };
            let every = vars
                .iter()
                .find(|s| s.var == v)
                .is_some_and(|s| s.sorts == [fluent]);
            if every {
                let var = self.name(v).to_string();
                let message = format!(
                    "the condition `{var}` is a bare variable: it ranges over every fluent, so the condition holds as soon as any fluent does (name the fluent, or give `{var}` a sort with `var {var} : …`)"
                );
                self.diags.warning(c.span, message);
            }
        }
    }

    /// The names of the minimal sorts of `var`.
    fn sorts_of(&self, var: StrId, vars: &[VarSorts]) -> Vec<String> {
        vars.iter()
            .find(|v| v.var == var)
            .map(|v| {
                v.sorts
                    .iter()
                    .map(|&s| self.sort_name(s).to_string())
                    .collect()
            })
            .unwrap_or_default()
    }
}

/// "sort `town`", or "the sorts `a`, `b` at once".
fn describe_sorts(sorts: &[String]) -> String {
    let quoted: Vec<String> = sorts.iter().map(|s| format!("`{s}`")).collect();
    match quoted.len() {
        0 => "its sort".to_string(),
        1 => format!("sort {}", quoted[0]),
        _ => format!("the sorts {} at once", quoted.join(", ")),
    }
}
