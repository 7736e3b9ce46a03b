//! A compact store for the plain facts of a program.
//!
//! Instance files are mostly facts like `edge(1,2).` Keeping their syntax trees until
//! grounding would cost a few hundred bytes per fact; the [`FactStore`] keeps each as
//! its predicate and argument symbols (8 bytes per argument), tagged with the
//! `#program` part it belongs to. When that part is grounded the facts go straight into
//! their domains, without rewriting or instantiation.
//!
//! Only facts whose arguments are *plain* are stored here: integers, strings, `#inf`,
//! `#sup`, and functions and tuples of plain terms. A constant like `a` may turn out to
//! be a `#const` defined in a later file, so facts mentioning one take the normal path.
//!
//! Invariant: `syms[f.start..f.start + arity(f.pred)]` are the arguments of fact `f`.

use crate::ir::preds::Preds;
use crate::ir::{PredId, Sig};
use aspire_base::StrId;
use aspire_program::{Symbol, SymbolTable};
use aspire_syntax::ast::{Head, LiteralKind, Sign, Statement, StatementKind, Term, TermKind};
use smallvec::SmallVec;

#[derive(Clone, Copy, Debug)]
struct Fact {
    part: StrId,
    pred: PredId,
    start: u32,
}

/// The plain facts of the added programs (see the module doc).
#[derive(Clone, Debug, Default)]
pub struct FactStore {
    facts: Vec<Fact>,
    syms: Vec<Symbol>,
}

impl FactStore {
    /// Stores `stmt` if it is a plain fact of part `part`; returns whether it did.
    pub fn try_add(
        &mut self,
        stmt: &Statement,
        part: StrId,
        preds: &mut Preds,
        symbols: &mut SymbolTable,
    ) -> bool {
        let StatementKind::Rule(r) = &stmt.kind else {
            return false;
        };
        if !r.body.is_empty() {
            return false;
        }
        let Head::Literal(l) = &r.head else {
            return false;
        };
        let (LiteralKind::Atom(a), Sign::Pos) = (&l.kind, l.sign) else {
            return false;
        };
        if !a.pool.is_empty() || !a.args.iter().all(plain) {
            return false;
        }
        let start = self.syms.len();
        for t in &a.args {
            let s = symbol(t, symbols);
            self.syms.push(s);
        }
        let pred = preds.intern(Sig {
            name: a.name,
            arity: a.args.len() as u32,
            negated: a.negated,
        });
        self.facts.push(Fact {
            part,
            pred,
            start: start as u32,
        });
        true
    }

    /// The facts of `part`, as predicate and arguments.
    pub fn of_part(&self, part: StrId) -> impl Iterator<Item = (PredId, &[Symbol])> + '_ {
        let n = self.facts.len();
        (0..n).filter_map(move |i| {
            let f = self.facts[i];
            if f.part != part {
                return None;
            }
            let end = self
                .facts
                .get(i + 1)
                .map_or(self.syms.len(), |g| g.start as usize);
            Some((f.pred, &self.syms[f.start as usize..end]))
        })
    }
}

/// Whether `t` is a plain ground term (see the module doc).
fn plain(t: &Term) -> bool {
    match &t.kind {
        TermKind::Int(_) | TermKind::Str(_) | TermKind::Inf | TermKind::Sup => true,
        TermKind::Function { args, .. } => !args.is_empty() && args.iter().all(plain),
        TermKind::Tuple(ts) => ts.iter().all(plain),
        _ => false,
    }
}

/// The symbol of a plain term.
fn symbol(t: &Term, symbols: &mut SymbolTable) -> Symbol {
    match &t.kind {
        TermKind::Int(n) => Symbol::int(*n),
        TermKind::Str(s) => symbols.string_id(*s),
        TermKind::Inf => Symbol::INF,
        TermKind::Sup => Symbol::SUP,
        TermKind::Function { name, args } => {
            let vals: SmallVec<[Symbol; 8]> = args.iter().map(|a| symbol(a, symbols)).collect();
            symbols.function(*name, &vals, false)
        }
        TermKind::Tuple(ts) => {
            let vals: SmallVec<[Symbol; 8]> = ts.iter().map(|a| symbol(a, symbols)).collect();
            symbols.tuple(&vals)
        }
        _ => unreachable!("only plain terms are converted"),
    }
}
