//! Reading models: shown symbols through the output table, atoms by symbol and back,
//! and the CR-rules' application atoms.
//!
//! Facts have no atom numbers (the grounder keeps them in the output table with empty
//! conditions), so everything a caller prints or decodes goes through the output table.

use crate::control::Control;
use aspire_base::{HashMap, HashSet};
use aspire_program::{Atom, GroundProgram, Output, Symbol};
use aspire_solve::Model;

impl Control {
    /// The ground atom of a symbol, if the grounder produced one with that name.
    pub fn atom_of(&self, symbol: Symbol) -> Option<Atom> {
        self.atom_index.get(&symbol).copied()
    }

    /// The application atoms of the CR-rules (the positive atoms of their minimize
    /// statements), sorted.
    pub fn cr_atoms(&self) -> Vec<Atom> {
        let mut v: Vec<Atom> = self
            .program
            .cr_minimizes
            .iter()
            .filter_map(|&i| self.program.minimizes.get(i))
            .flat_map(|m| {
                m.lits
                    .iter()
                    .filter(|w| w.lit.is_positive())
                    .map(|w| w.lit.atom())
            })
            .collect();
        v.sort();
        v.dedup();
        v
    }

    /// Whether the program has minimize statements other than those of CR-rules.
    pub fn has_plain_objective(&self) -> bool {
        self.program.minimizes.len() > self.program.cr_minimizes.len()
    }

    /// The shown symbols of a model, in output-table order, without duplicates.
    pub fn shown(&self, model: &Model) -> Vec<Symbol> {
        let mut seen = HashSet::new();
        let mut out = Vec::new();
        for o in &self.program.outputs {
            let holds = o
                .condition
                .iter()
                .all(|&l| model.contains(l.atom()) == l.is_positive());
            if holds && seen.insert(o.symbol) {
                out.push(o.symbol);
            }
        }
        out
    }

    /// The shown symbols of a model, printed as clingo prints them.
    pub fn shown_strings(&self, model: &Model) -> Vec<String> {
        self.shown(model)
            .into_iter()
            .map(|s| self.symbols.to_string(s))
            .collect()
    }

    /// One atom per shown symbol that is not always shown: true in a model exactly when
    /// the symbol is shown. Brave and cautious consequences and projection onto the
    /// shown symbols are computed over these atoms, so each must stand for its symbol's
    /// whole condition: where that is one positive atom (`#show p/1.`, an atom shown by
    /// default) it is that atom; where it is anything else (`#show x : not r.`, a
    /// conjunction, several `#show x : …` statements) the symbol gets an auxiliary atom
    /// `s :- c1.  …  s :- cn.` and its output entries become the one entry `x : s`
    /// (clingo's grounder does the same). Symbols with an empty condition (facts, `#show
    /// x.`) are always shown and need no atom.
    ///
    /// The auxiliary atoms are numbered after every atom of the program and of the
    /// grounder, which numbers later steps above them.
    pub fn shown_atoms(&mut self) -> Vec<Atom> {
        self.single_show_conditions();
        let mut v: Vec<Atom> = self
            .program
            .outputs
            .iter()
            .filter_map(|o| match o.condition.as_slice() {
                [l] if l.is_positive() => Some(l.atom()),
                _ => None,
            })
            .collect();
        v.sort();
        v.dedup();
        v
    }

    /// Rewrites the output table so that each symbol has one entry whose condition is
    /// empty or one positive atom (see [`Control::shown_atoms`]).
    fn single_show_conditions(&mut self) {
        let outputs = &self.program.outputs;
        // The entries of each symbol, symbols in first-occurrence order.
        let mut index: HashMap<Symbol, usize> = HashMap::default();
        let mut groups: Vec<(Symbol, Vec<usize>)> = Vec::new();
        for (i, o) in outputs.iter().enumerate() {
            let g = *index.entry(o.symbol).or_insert_with(|| {
                groups.push((o.symbol, Vec::new()));
                groups.len() - 1
            });
            groups[g].1.push(i);
        }
        let single = |i: usize| matches!(outputs[i].condition.as_slice(), [l] if l.is_positive());
        let needs_aux = |entries: &[usize]| {
            !entries.iter().any(|&i| outputs[i].condition.is_empty())
                && !matches!(entries, [i] if single(*i))
        };
        if !groups.iter().any(|(_, e)| needs_aux(e)) {
            return;
        }
        let mut extra = GroundProgram::new();
        extra.atom_count = self.program.atom_count.max(self.grounder.atom_count());
        let mut rewritten: Vec<Output> = Vec::with_capacity(groups.len());
        for (symbol, entries) in &groups {
            let always = entries.iter().any(|&i| outputs[i].condition.is_empty());
            if always {
                rewritten.push(Output {
                    symbol: *symbol,
                    condition: Vec::new(),
                });
            } else if needs_aux(entries) {
                let s = extra.new_atom();
                for &i in entries {
                    extra.add_normal(s, outputs[i].condition.clone());
                }
                rewritten.push(Output {
                    symbol: *symbol,
                    condition: vec![s.pos()],
                });
            } else {
                rewritten.push(outputs[entries[0]].clone());
            }
        }
        self.program.outputs = rewritten;
        self.grounder.reserve_atoms(extra.atom_count);
        // The rules go to the solver with the next increment (or with the program, when
        // the solver is built).
        self.add_ground(extra);
    }

    /// The symbol of an atom, if it has a name.
    pub fn symbol_of(&self, atom: Atom) -> Option<Symbol> {
        self.program
            .atom_names
            .binary_search_by_key(&atom, |(a, _)| *a)
            .ok()
            .map(|i| self.program.atom_names[i].1)
    }
}
