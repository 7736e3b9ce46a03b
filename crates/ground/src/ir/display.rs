//! Printing the grounder's non-ground terms and rules (for messages and tests).
//!
//! Terms print as gringo prints them in its messages: binary operations in parentheses
//! (`(X+1)`), absolute values as `|X|`, variables by their source names. Rules print in
//! source syntax (for the rewrite passes' tests), so they can be read as a program.

use crate::ir::Term;
use crate::ir::preds::Preds;
#[cfg(test)]
use crate::ir::{Head, Lit, Rule};
use aspire_program::SymbolTable;
#[cfg(test)]
use aspire_syntax::ast::{AggregateFunction, Sign};
use aspire_syntax::ast::{BinOp, UnOp};
use std::fmt::Write;

/// Prints IR terms, atoms and rules.
pub struct Printer<'a> {
    /// Names of symbols.
    pub symbols: &'a SymbolTable,
    /// Predicate names.
    pub preds: &'a Preds,
    /// Variable names of the rule being printed.
    pub vars: &'a [(aspire_base::StrId, aspire_base::Span)],
}

impl Printer<'_> {
    /// A term.
    pub fn term(&self, t: &Term, out: &mut String) {
        match t {
            Term::Sym(s) => {
                let _ = write!(out, "{}", self.symbols.display(*s));
            }
            Term::Var(v) => match self.vars.get(v.raw() as usize) {
                Some((name, _)) => out.push_str(self.symbols.str(*name)),
                None => {
                    let _ = write!(out, "V{}", v.raw());
                }
            },
            Term::Fun(name, args, neg) => {
                if *neg {
                    out.push('-');
                }
                let n = self.symbols.str(*name);
                out.push_str(n);
                out.push('(');
                for (i, a) in args.iter().enumerate() {
                    if i > 0 {
                        out.push(',');
                    }
                    self.term(a, out);
                }
                if n.is_empty() && args.len() == 1 {
                    out.push(',');
                }
                out.push(')');
            }
            Term::Unary(op, a, _) => match op {
                UnOp::Abs => {
                    out.push('|');
                    self.term(a, out);
                    out.push('|');
                }
                UnOp::Neg => {
                    out.push_str("(-");
                    self.term(a, out);
                    out.push(')');
                }
                UnOp::BitNot => {
                    out.push_str("(~");
                    self.term(a, out);
                    out.push(')');
                }
            },
            Term::Binary(op, a, b, _) => {
                out.push('(');
                self.term(a, out);
                out.push_str(match op {
                    BinOp::Add => "+",
                    BinOp::Sub => "-",
                    BinOp::Mul => "*",
                    BinOp::Div => "/",
                    BinOp::Mod => "\\",
                    BinOp::Pow => "**",
                    BinOp::And => "&",
                    BinOp::Or => "?",
                    BinOp::Xor => "^",
                });
                self.term(b, out);
                out.push(')');
            }
        }
    }

    /// An atom `p(t1,…,tn)`.
    pub fn atom(&self, a: &crate::ir::AtomPat, out: &mut String) {
        let sig = self.preds.sigs[a.pred];
        if sig.negated {
            out.push('-');
        }
        out.push_str(self.symbols.str(sig.name));
        if !a.args.is_empty() {
            out.push('(');
            for (i, t) in a.args.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                self.term(t, out);
            }
            out.push(')');
        }
    }

    /// A body literal.
    #[cfg(test)]
    pub fn lit(&self, l: &Lit, out: &mut String) {
        match l {
            Lit::Atom { sign, atom, .. } => {
                out.push_str(sign_str(*sign));
                self.atom(atom, out);
            }
            Lit::Cmp { op, lhs, rhs, .. } => {
                self.term(lhs, out);
                out.push_str(op.as_str());
                self.term(rhs, out);
            }
            Lit::Range { lhs, lo, hi, .. } => {
                self.term(lhs, out);
                out.push('=');
                self.term(lo, out);
                out.push_str("..");
                self.term(hi, out);
            }
            Lit::Bool(b) => out.push_str(if *b { "#true" } else { "#false" }),
            Lit::Agg(a) => {
                out.push_str(sign_str(a.sign));
                out.push_str(match a.fun {
                    AggregateFunction::Count => "#count",
                    AggregateFunction::Sum => "#sum",
                    AggregateFunction::SumPlus => "#sum+",
                    AggregateFunction::Min => "#min",
                    AggregateFunction::Max => "#max",
                });
                out.push('{');
                for (i, e) in a.elems.iter().enumerate() {
                    if i > 0 {
                        out.push(';');
                    }
                    for (j, t) in e.terms.iter().enumerate() {
                        if j > 0 {
                            out.push(',');
                        }
                        self.term(t, out);
                    }
                    if !e.cond.is_empty() {
                        out.push(':');
                        self.lits(&e.cond, out);
                    }
                }
                out.push('}');
                for g in &a.guards {
                    out.push_str(g.op.as_str());
                    self.term(&g.term, out);
                }
            }
            Lit::Cond(c) => {
                for (i, (l, _)) in c.alts.iter().enumerate() {
                    if i > 0 {
                        out.push('|');
                    }
                    self.lit(l, out);
                }
                out.push(':');
                self.lits(&c.cond, out);
            }
        }
    }

    #[cfg(test)]
    fn lits(&self, ls: &[Lit], out: &mut String) {
        for (i, l) in ls.iter().enumerate() {
            if i > 0 {
                out.push(',');
            }
            self.lit(l, out);
        }
    }

    /// A whole rule.
    #[cfg(test)]
    pub fn rule(&self, r: &Rule, out: &mut String) {
        match &r.head {
            Head::Constraint => {}
            Head::Atom(a) => self.atom(a, out),
            Head::Disjunction(es) => {
                for (i, e) in es.iter().enumerate() {
                    if i > 0 {
                        out.push(';');
                    }
                    for (j, (sign, a)) in e.lits.iter().enumerate() {
                        if j > 0 {
                            out.push('&');
                        }
                        out.push_str(sign_str(*sign));
                        self.atom(a, out);
                    }
                    if !e.conj.is_empty() {
                        out.push_str(" for ");
                        self.lits(&e.conj, out);
                    }
                    if !e.cond.is_empty() {
                        out.push(':');
                        self.lits(&e.cond, out);
                    }
                }
            }
            Head::Choice(atoms) => {
                out.push('{');
                for (i, a) in atoms.iter().enumerate() {
                    if i > 0 {
                        out.push(';');
                    }
                    self.atom(a, out);
                }
                out.push('}');
            }
            Head::Minimize {
                weight,
                priority,
                terms,
                ..
            } => {
                out.push_str("#minimize{");
                self.term(weight, out);
                out.push('@');
                self.term(priority, out);
                for t in terms {
                    out.push(',');
                    self.term(t, out);
                }
                out.push('}');
            }
            Head::Show(t) => {
                out.push_str("#show ");
                self.term(t, out);
            }
            Head::External { atom, .. } => {
                out.push_str("#external ");
                self.atom(atom, out);
            }
            Head::Project(a) => {
                out.push_str("#project ");
                self.atom(a, out);
            }
            Head::Heuristic { atom, .. } => {
                out.push_str("#heuristic ");
                self.atom(atom, out);
            }
            Head::Register { .. } => out.push_str("#register"),
            Head::Accumulate { rec, elem, .. } => {
                out.push_str(&format!("#accumulate({rec},{elem})"));
            }
            Head::Edge { u, v } => {
                out.push_str("#edge(");
                self.term(u, out);
                out.push(',');
                self.term(v, out);
                out.push(')');
            }
        }
        if !r.body.is_empty() {
            out.push_str(":-");
            self.lits(&r.body, out);
        }
        out.push('.');
    }
}

#[cfg(test)]
fn sign_str(s: Sign) -> &'static str {
    match s {
        Sign::Pos => "",
        Sign::Not => "not ",
        Sign::NotNot => "not not ",
    }
}
