//! Reading models: shown symbols through the output table, atoms by symbol and back,
//! and the CR-rules' application atoms.
//!
//! Facts have no atom numbers (the grounder keeps them in the output table with empty
//! conditions), so everything a caller prints or decodes goes through the output table.

use crate::control::Control;
use aspire_base::{HashMap, HashSet};
use aspire_program::{Atom, AtomLit, GroundProgram, Output, Symbol};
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

/// Which symbols [`ModelView::symbols`] lists (clingo's `Model.symbols` flags; several
/// may be set).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Select {
    /// Every true atom, shown or not (facts too when they are numbered, see
    /// [`crate::SymbolicAtoms`]).
    pub atoms: bool,
    /// The terms of `#show t : body.` statements whose condition holds.
    pub terms: bool,
    /// What clingo prints: the shown atoms and the shown terms.
    pub shown: bool,
}

impl Select {
    /// The shown atoms and terms (`shown=True`).
    pub const SHOWN: Select = Select {
        atoms: false,
        terms: false,
        shown: true,
    };
    /// Every true atom (`atoms=True`).
    pub const ATOMS: Select = Select {
        atoms: true,
        terms: false,
        shown: false,
    };
    /// The shown terms (`terms=True`).
    pub const TERMS: Select = Select {
        atoms: false,
        terms: true,
        shown: false,
    };
}

/// A model read through its control: its symbols, membership and costs, with clingo's
/// names (`Model.symbols`, `contains`, `is_true`, `cost`, `number`,
/// `optimality_proven`). From [`Control::view`].
///
/// # Example
/// ```
/// use aspire_engine::{Control, Options, Select};
/// let mut ctl = Control::new(Options::default());
/// ctl.add("base", &[], "p(1..2). { q }. :~ q. [1@0] #show p/1.").expect("parses");
/// ctl.ground().expect("grounds");
/// let q = ctl.symbols_mut().constant_str("q", false);
/// let mut last = None;
/// ctl.solve(&[], &mut |ctl, model| {
///     // Each improving model is reported; the last one is optimal.
///     let m = ctl.view(model);
///     let shown: Vec<String> =
///         m.symbols(Select::SHOWN).iter().map(|&s| ctl.symbols().to_string(s)).collect();
///     last = Some((shown, m.contains(q), m.cost().to_vec()));
///     true
/// })
/// .expect("solves");
/// let (shown, has_q, cost) = last.expect("a model");
/// assert_eq!(shown, ["p(1)", "p(2)"]);
/// assert!(!has_q);
/// assert_eq!(cost, [0]);
/// ```
#[derive(Copy, Clone)]
pub struct ModelView<'a> {
    ctl: &'a Control,
    model: &'a Model,
}

impl std::fmt::Debug for ModelView<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ModelView")
            .field("number", &self.model.number)
            .field("atoms", &self.model.atoms.len())
            .finish()
    }
}

impl<'a> ModelView<'a> {
    /// The symbols `select` asks for: true atoms (in atom order), then shown terms,
    /// then shown symbols (in output-table order), each symbol once.
    pub fn symbols(&self, select: Select) -> Vec<Symbol> {
        let mut out = Vec::new();
        let mut seen = HashSet::new();
        if select.atoms {
            for &a in &self.model.atoms {
                if let Some(s) = self.ctl.symbol_of(a)
                    && self.ctl.symbolic_atoms().get(s).is_some()
                    && seen.insert(s)
                {
                    out.push(s);
                }
            }
        }
        if select.terms || select.shown {
            for o in &self.ctl.program.outputs {
                let holds = o
                    .condition
                    .iter()
                    .all(|&l| self.model.contains(l.atom()) == l.is_positive());
                if !holds || (!select.shown && self.is_atom_entry(o)) {
                    continue;
                }
                if seen.insert(o.symbol) {
                    out.push(o.symbol);
                }
            }
        }
        out
    }

    /// Whether an output entry shows an atom as itself (`#show p/1.`, or an atom shown
    /// by default), rather than a term of `#show t : body.`.
    fn is_atom_entry(&self, o: &Output) -> bool {
        match (self.ctl.atom_of(o.symbol), o.condition.as_slice()) {
            (Some(a), [l]) => *l == a.pos(),
            (Some(a), []) => self.ctl.is_fact(a),
            _ => false,
        }
    }

    /// Whether the atom named `symbol` is true (false if no atom has that name).
    pub fn contains(&self, symbol: Symbol) -> bool {
        self.ctl
            .atom_of(symbol)
            .is_some_and(|a| self.model.contains(a))
    }

    /// Whether a literal is true in the model.
    pub fn is_true(&self, literal: AtomLit) -> bool {
        self.model.contains(literal.atom()) == literal.is_positive()
    }

    /// The cost of each priority level, most important first (empty without an
    /// objective).
    pub fn cost(&self) -> &'a [i64] {
        &self.model.costs
    }

    /// The priority of each entry of [`ModelView::cost`].
    pub fn priorities(&self) -> &'a [i32] {
        &self.model.priorities
    }

    /// The number of the model in its solve call (1 for the first).
    pub fn number(&self) -> u64 {
        self.model.number
    }

    /// Whether the model is known to be optimal.
    pub fn optimality_proven(&self) -> bool {
        self.model.optimal
    }

    /// The model as the solver reported it.
    pub fn model(&self) -> &'a Model {
        self.model
    }
}

impl Control {
    /// A model read through this control ([`ModelView`]).
    pub fn view<'a>(&'a self, model: &'a Model) -> ModelView<'a> {
        ModelView { ctl: self, model }
    }
}
