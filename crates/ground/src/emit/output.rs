//! The end of a ground call: what is emitted once all rules are instantiated.
//!
//! - the implicit constraints of classical negation, `:- p(X), -p(X).`, for every pair
//!   of complementary atoms of which one is new in this call (both facts give `:-.`);
//! - the output table for atoms: every new atom of a shown predicate (all non-internal
//!   predicates unless `#show p/n.` or `#show.` was given), without condition when it
//!   is a fact; then the `#show t` and `#minimize` tables;
//! - `#project p/n.` atoms, every fact as a rule with `Config::emit_all_facts`, and the
//!   atom names for the text form.
//!
//! Invariant: only atoms derived in this call (positions from `starts` on) are output,
//! so each ground call's program is a delta.

use crate::grounder::Grounder;
use crate::ir::{PredId, Sig};
use aspire_base::IndexVec;
use aspire_program::SymbolTable;

impl Grounder {
    /// Classical negation constraints, the output table, minimize/show tables, facts and
    /// atom names (end of a call).
    pub(crate) fn finish(
        &mut self,
        starts: &IndexVec<PredId, u32>,
        atoms_before: u32,
        symbols: &mut SymbolTable,
    ) {
        // Pseudo-predicates created during this call start empty.
        let mut starts = starts.clone();
        starts.resize(self.domains.len(), 0);
        let em = &mut self.emitter;
        // :- p(X), -p(X).
        for (neg, nd) in self.domains.iter_enumerated() {
            if !nd.sig.negated {
                continue;
            }
            let Some(pos_pred) = self.preds.get(Sig {
                negated: false,
                ..nd.sig
            }) else {
                continue;
            };
            let pd = &self.domains[pos_pred];
            // Pairs with at least one new atom: new `-p` atoms, then new `p` atoms whose
            // complement is old.
            let mut pairs: Vec<(u32, u32)> = Vec::new();
            for i in starts[neg]..nd.len() {
                if let Some(j) = pd.find(nd.args(i)) {
                    pairs.push((i, j));
                }
            }
            for j in starts[pos_pred]..pd.len() {
                if let Some(i) = nd.find(pd.args(j))
                    && i < starts[neg]
                {
                    pairs.push((i, j));
                }
            }
            for (i, j) in pairs {
                let mut body = Vec::new();
                if !nd.is_fact(i) {
                    body.push(em.atom_of(nd, i).pos());
                }
                if !pd.is_fact(j) {
                    body.push(em.atom_of(pd, j).pos());
                }
                em.rule(aspire_program::HeadKind::Disjunctive, Vec::new(), body);
            }
        }
        // Shown atoms.
        let show_all = !self.show_nothing && self.show_sigs.is_empty();
        for p in self.domains.indices() {
            let sig = self.domains[p].sig;
            let shown = !internal(sig, symbols) && (show_all || self.show_sigs.contains(&sig));
            if !shown {
                continue;
            }
            for pos in starts[p]..self.domains[p].len() {
                let sym = self.atom_symbol(p, pos, symbols);
                let d = &self.domains[p];
                let cond = if d.is_fact(pos) {
                    Vec::new()
                } else {
                    vec![self.emitter.atom_of(d, pos).pos()]
                };
                self.emitter.program.add_output(sym, cond);
            }
        }
        self.emitter.finish_tables();
        // #project p/n.
        for s in self.project_sigs.clone() {
            let Some(p) = self.preds.get(s) else {
                continue;
            };
            let d = &self.domains[p];
            let atoms: Vec<_> = (starts[p]..d.len())
                .map(|pos| self.emitter.atom_of(d, pos))
                .collect();
            self.emitter.program.add_projection(atoms);
        }
        if self.config.emit_all_facts {
            for p in self.domains.indices() {
                let d = &self.domains[p];
                if internal(d.sig, symbols) {
                    continue;
                }
                for pos in starts[p]..d.len() {
                    if d.is_fact(pos) {
                        self.emitter.atom_of(d, pos);
                    }
                }
            }
        }
        if self.config.atom_names {
            let mut names = Vec::new();
            // The atoms of this call (an older atom numbered only now, e.g. a fact that a
            // later step refers to, keeps no name: the text form prints it as `#aux`).
            for p in self.domains.indices() {
                for pos in starts[p]..self.domains[p].len() {
                    if let Some(a) = self.domains[p].number(pos) {
                        names.push((a, self.atom_symbol(p, pos, symbols)));
                    }
                }
                // Atoms that a recursive `not` reserved in this call and nothing
                // derived (gringo prints them by name in `not q(a,b)`).
                let sig = self.domains[p].sig;
                for (a, args) in self.domains[p].underived() {
                    if a.get() > atoms_before {
                        names.push((a, symbols.function(sig.name, &args, sig.negated)));
                    }
                }
            }
            names.sort_by_key(|(a, _)| *a);
            self.emitter.program.atom_names = names;
        }
    }
}

/// Whether `sig` is one of the grounder's own predicates (a name with `#`, which no
/// program can write: aggregates' and conditions' helpers, the part predicates of
/// [`crate::grounder::instances`]). They are never shown, and their facts are not the program's.
fn internal(sig: Sig, symbols: &SymbolTable) -> bool {
    symbols.str(sig.name).starts_with('#')
}
