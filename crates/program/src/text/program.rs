//! The ground program as a program clingo (and aspire) can read back: what `--text`
//! prints.
//!
//! The invariant: solving the printed text gives the answer sets of the ground program,
//! as shown (the same shown symbols, the same costs). The printer keeps clingo's
//! syntax and shows only what the output table shows:
//!
//! - **Atoms** print as their names; an auxiliary atom (no name) as `_aux(N)`, with as
//!   many leading underscores as it takes not to clash with a name of the program.
//! - **Auxiliary atoms defined by one rule** are replaced by that rule's body where they
//!   occur (unfolding an atom by its only definition preserves answer sets): `s :- 2 <=
//!   #sum{…}` instead of `s :- _aux(7).` and `_aux(7) :- 2{…}.` An occurrence is
//!   replaced only where the body fits clingo's syntax there (a conjunction inside an
//!   aggregate element, only one literal or an aggregate under `not`).
//! - **Weight bodies** are `b<=#sum{w,i:l;…}`: the index `i` makes every element
//!   distinct, so equal weighted literals count as often as they occur, as in aspif.
//! - **Minimize statements** are weak constraints `:~ l.[w@p,i]`, one per weighted
//!   literal, with a distinct `i` for the same reason.
//! - **Facts** of the output table (shown symbols with an empty condition) print as
//!   facts when they are atoms of no other rule; the other shown symbols print as
//!   `#show t : c.`
//! - **`#show`**: when every named atom is shown as itself, nothing (clingo shows every
//!   atom by default); otherwise `#show p/n.` for each signature all of whose atoms are
//!   shown (or `#show.` if there is none) and `#show t : c.` for the rest.
//! - Externals keep their value (`#external a. [true]`; a released one is an ordinary
//!   atom), assumptions become integrity constraints, heuristics and edges keep their
//!   directives.

use crate::atom::{Atom, AtomLit, WeightedLit};
use crate::program::{ExternalValue, GroundProgram, HeuristicModifier};
use crate::rule::{Body, HeadKind};
use crate::symbol::{Symbol, SymbolRef, SymbolTable};
use std::fmt::Write;

/// Whether `s` prints as a term clingo reads back (no internal names like `#val0`).
fn printable(symbols: &SymbolTable, s: Symbol) -> bool {
    match symbols.get(s) {
        SymbolRef::Fun { name, args, .. } => {
            let n = symbols.str(name);
            let ident = n.is_empty()
                || (n
                    .trim_start_matches('_')
                    .starts_with(|c: char| c.is_ascii_lowercase())
                    && n.chars()
                        .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '\''));
            ident && args.iter().all(|&a| printable(symbols, a))
        }
        _ => true,
    }
}

/// The ground program as a readable program (see the module doc).
pub fn to_program(program: &GroundProgram, symbols: &SymbolTable) -> String {
    let p = Printer::new(program, symbols);
    p.print()
}

/// How an auxiliary atom is written where it occurs.
#[derive(Clone, Debug)]
enum Def {
    /// As itself.
    Atom,
    /// As the conjunction of its only rule's body.
    Conj(Vec<AtomLit>),
    /// As the aggregate of its only rule's weight body.
    Agg(i64, Vec<WeightedLit>),
}

struct Printer<'a> {
    p: &'a GroundProgram,
    symbols: &'a SymbolTable,
    /// The name of each atom (indexed by atom number).
    names: Vec<Option<Symbol>>,
    /// How each atom is written (indexed by atom number).
    defs: Vec<Def>,
    /// The defining rules that are replaced by their bodies.
    inlined: Vec<bool>,
    /// The prefix of auxiliary atoms.
    aux: String,
}

/// Where an atom occurs, for deciding whether it can be replaced.
#[derive(Default, Clone)]
struct Uses {
    defs: Vec<usize>,
    other_heads: bool,
    pos_body: bool,
    neg_body: bool,
    pos_elem: bool,
    neg_elem: bool,
    pos_min: bool,
    neg_min: bool,
    pinned: bool,
}

impl<'a> Printer<'a> {
    fn new(p: &'a GroundProgram, symbols: &'a SymbolTable) -> Printer<'a> {
        let n = p.atom_count as usize + 1;
        let mut names = vec![None; n];
        // Names that are not clingo terms (the grounder's `#val0(…)`) are left out: such
        // atoms print as auxiliary atoms.
        for &(a, s) in p.atom_names.iter().filter(|&&(_, s)| printable(symbols, s)) {
            let i = a.get() as usize;
            if i >= names.len() {
                names.resize(i + 1, None);
            }
            if names[i].is_none() {
                names[i] = Some(s);
            }
        }
        let n = names.len();
        // A prefix no name of the program starts with.
        let used: Vec<String> = p
            .atom_names
            .iter()
            .map(|&(_, s)| s)
            .chain(p.outputs.iter().map(|o| o.symbol))
            .filter_map(|s| match symbols.get(s) {
                SymbolRef::Fun { name, .. } => Some(symbols.str(name).to_string()),
                _ => None,
            })
            .collect();
        let mut aux = String::from("_aux");
        while used.iter().any(|u| u == &aux) {
            aux.insert(0, '_');
        }
        let mut printer = Printer {
            p,
            symbols,
            names,
            defs: vec![Def::Atom; n],
            inlined: vec![false; p.rules.len()],
            aux,
        };
        printer.unfold();
        printer
    }

    fn grow<T: Clone + Default>(v: &mut Vec<T>, a: Atom) -> &mut T {
        let i = a.get() as usize;
        if i >= v.len() {
            v.resize(i + 1, T::default());
        }
        &mut v[i]
    }

    /// Decides which auxiliary atoms are written as their only rule's body.
    fn unfold(&mut self) {
        let p = self.p;
        let mut uses: Vec<Uses> = vec![Uses::default(); self.names.len()];
        for (i, r) in p.rules.iter().enumerate() {
            let single = r.kind == HeadKind::Disjunctive && r.head.len() == 1;
            for &h in &r.head {
                let u = Self::grow(&mut uses, h);
                if single {
                    u.defs.push(i);
                } else {
                    u.other_heads = true;
                }
            }
            match &r.body {
                Body::Normal(lits) => {
                    for l in lits {
                        let u = Self::grow(&mut uses, l.atom());
                        if l.is_positive() {
                            u.pos_body = true;
                        } else {
                            u.neg_body = true;
                        }
                    }
                }
                Body::Weight { lits, .. } => {
                    for w in lits {
                        let u = Self::grow(&mut uses, w.lit.atom());
                        if w.lit.is_positive() {
                            u.pos_elem = true;
                        } else {
                            u.neg_elem = true;
                        }
                    }
                }
            }
        }
        for m in &p.minimizes {
            for w in &m.lits {
                let u = Self::grow(&mut uses, w.lit.atom());
                if w.lit.is_positive() {
                    u.pos_min = true;
                } else {
                    u.neg_min = true;
                }
            }
        }
        let mut pin = |a: Atom| Self::grow(&mut uses, a).pinned = true;
        p.outputs
            .iter()
            .flat_map(|o| o.condition.iter())
            .for_each(|l| pin(l.atom()));
        p.externals.iter().for_each(|e| pin(e.atom));
        p.projections.iter().flatten().for_each(|&a| pin(a));
        p.assumptions.iter().for_each(|l| pin(l.atom()));
        for h in &p.heuristics {
            pin(h.atom);
            h.condition.iter().for_each(|l| pin(l.atom()));
        }
        p.edges
            .iter()
            .flat_map(|e| e.condition.iter())
            .for_each(|l| pin(l.atom()));
        let is_aux = |names: &Vec<Option<Symbol>>, a: Atom| {
            names.get(a.get() as usize).copied().flatten().is_none()
        };
        for (i, u) in uses.iter().enumerate().skip(1) {
            if self.names.get(i).copied().flatten().is_some()
                || u.pinned
                || u.other_heads
                || u.defs.len() != 1
            {
                continue;
            }
            let rule = &p.rules[u.defs[0]];
            let def = match &rule.body {
                Body::Normal(lits) if !lits.is_empty() => Def::Conj(lits.clone()),
                Body::Weight { bound, lits } => Def::Agg(*bound, lits.clone()),
                _ => continue,
            };
            // The body must not mention auxiliary atoms (no nesting), nor the atom.
            if rule.body.lits().any(|l| is_aux(&self.names, l.atom())) {
                continue;
            }
            let fits = match &def {
                Def::Conj(lits) => {
                    let single = lits.len() == 1;
                    single || !(u.neg_body || u.neg_elem || u.neg_min)
                }
                Def::Agg(..) => !u.pos_elem && !u.neg_elem,
                Def::Atom => false,
            };
            if fits {
                self.defs[i] = def;
                self.inlined[u.defs[0]] = true;
            }
        }
    }

    /// Calls `f` on the atoms that `l` stands for where it is written.
    fn expand(&self, l: AtomLit, f: &mut impl FnMut(Atom)) {
        match self.def(l.atom()) {
            Def::Atom => f(l.atom()),
            Def::Conj(lits) => lits.iter().for_each(|l| f(l.atom())),
            Def::Agg(_, lits) => lits.iter().for_each(|w| f(w.lit.atom())),
        }
    }

    fn name(&self, a: Atom) -> Option<Symbol> {
        self.names.get(a.get() as usize).copied().flatten()
    }

    fn def(&self, a: Atom) -> &Def {
        self.defs.get(a.get() as usize).unwrap_or(&Def::Atom)
    }

    fn atom(&self, out: &mut String, a: Atom) {
        match self.name(a) {
            Some(s) => {
                let _ = write!(out, "{}", self.symbols.display(s));
            }
            None => {
                let _ = write!(out, "{}({})", self.aux, a.get());
            }
        }
    }

    /// A literal as written in a rule body, weak constraint or condition.
    fn lit(&self, out: &mut String, l: AtomLit, sep: &str) {
        match (self.def(l.atom()), l.is_positive()) {
            (Def::Atom, pos) => {
                if !pos {
                    out.push_str("not ");
                }
                self.atom(out, l.atom());
            }
            (Def::Conj(lits), true) => self.conj(out, lits, sep),
            (Def::Conj(lits), false) => {
                out.push_str("not ");
                self.lit(out, lits[0], sep);
            }
            (Def::Agg(bound, lits), pos) => {
                if !pos {
                    out.push_str("not ");
                }
                self.aggregate(out, *bound, lits);
            }
        }
    }

    fn conj(&self, out: &mut String, lits: &[AtomLit], sep: &str) {
        for (i, &l) in lits.iter().enumerate() {
            if i > 0 {
                out.push_str(sep);
            }
            self.lit(out, l, sep);
        }
    }

    /// `b<=#sum{w,i:l;…}` (the element index keeps equal elements apart).
    fn aggregate(&self, out: &mut String, bound: i64, lits: &[WeightedLit]) {
        let _ = write!(out, "{bound}<=#sum{{");
        for (i, w) in lits.iter().enumerate() {
            if i > 0 {
                out.push(';');
            }
            let _ = write!(out, "{},{i}:", w.weight);
            // Inside an element, a conjunction is separated by commas as well.
            self.lit(out, w.lit, ",");
        }
        out.push('}');
    }

    fn body(&self, out: &mut String, body: &Body) {
        match body {
            Body::Normal(lits) => self.conj(out, lits, ","),
            Body::Weight { bound, lits } => self.aggregate(out, *bound, lits),
        }
    }

    fn condition(&self, out: &mut String, cond: &[AtomLit]) {
        if !cond.is_empty() {
            out.push(':');
            self.conj(out, cond, ",");
        }
    }

    /// Whether `s` can be written as an atom (a constant or function, maybe negated).
    fn atom_like(&self, s: Symbol) -> bool {
        matches!(self.symbols.get(s), SymbolRef::Fun { name, .. } if !self.symbols.str(name).is_empty())
    }

    fn print(&self) -> String {
        let p = self.p;
        let mut lines: Vec<String> = Vec::new();
        // The atoms of the printed program that clingo could show: the named ones that
        // occur in a statement (inlined auxiliary atoms do not occur any more).
        let n = self.names.len();
        let mut occurs = vec![false; n];
        {
            let mut mark = |l: AtomLit| self.expand(l, &mut |a| occurs[a.get() as usize] = true);
            for (i, r) in p.rules.iter().enumerate() {
                if self.inlined[i] {
                    continue;
                }
                r.head.iter().for_each(|&a| mark(a.pos()));
                r.body.lits().for_each(&mut mark);
            }
            p.minimizes
                .iter()
                .flat_map(|m| &m.lits)
                .for_each(|w| mark(w.lit));
            p.externals.iter().for_each(|e| mark(e.atom.pos()));
            p.projections.iter().flatten().for_each(|&a| mark(a.pos()));
            p.assumptions.iter().for_each(|&l| mark(l));
            p.heuristics.iter().for_each(|h| mark(h.atom.pos()));
        }
        let visible: Vec<Atom> = (1..n as u32)
            .map(Atom::new)
            .filter(|&a| occurs[a.get() as usize] && matches!(self.def(a), Def::Atom))
            .collect();
        let aux_visible = visible.iter().any(|&a| self.name(a).is_none());
        let named: Vec<(Atom, Symbol)> = visible
            .iter()
            .filter_map(|&a| self.name(a).map(|s| (a, s)))
            .collect();
        let self_shown = |a: Atom, s: Symbol| {
            p.outputs
                .iter()
                .any(|o| o.symbol == s && o.condition.len() == 1 && o.condition[0] == a.pos())
        };
        let visible_names: Vec<Symbol> = named.iter().map(|&(_, s)| s).collect();
        let fact_ok = |s: Symbol| self.atom_like(s) && !visible_names.contains(&s);
        let default_show = !aux_visible
            && named.iter().all(|&(a, s)| self_shown(a, s))
            && p.outputs.iter().all(|o| match o.condition.as_slice() {
                [] => fact_ok(o.symbol),
                [l] if l.is_positive() => {
                    self.name(l.atom()) == Some(o.symbol) || !occurs[l.atom().get() as usize]
                }
                _ => false,
            });
        // The signatures all of whose visible atoms are shown as themselves.
        let sig = |s: Symbol| self.symbols.signature(s);
        let mut shown_sigs: Vec<(aspire_base::StrId, usize, bool)> = Vec::new();
        let mut hidden_sigs: Vec<(aspire_base::StrId, usize, bool)> = Vec::new();
        if !default_show {
            for &(a, s) in &named {
                let Some(g) = sig(s) else { continue };
                if !self_shown(a, s) {
                    if !hidden_sigs.contains(&g) {
                        hidden_sigs.push(g);
                    }
                } else if !shown_sigs.contains(&g) {
                    shown_sigs.push(g);
                }
            }
            shown_sigs.retain(|g| !hidden_sigs.contains(g));
            for o in &p.outputs {
                if o.condition.is_empty()
                    && fact_ok(o.symbol)
                    && let Some(g) = sig(o.symbol)
                    && !hidden_sigs.contains(&g)
                    && !shown_sigs.contains(&g)
                {
                    shown_sigs.push(g);
                }
            }
        }
        let sig_shown = |s: Symbol| sig(s).is_some_and(|g| shown_sigs.contains(&g));
        // Facts first, then the rules.
        let mut shows: Vec<String> = Vec::new();
        for o in &p.outputs {
            let text = self.symbols.display(o.symbol).to_string();
            match o.condition.as_slice() {
                [] if fact_ok(o.symbol) && (default_show || sig_shown(o.symbol)) => {
                    let line = format!("{text}.");
                    if !lines.contains(&line) {
                        lines.push(line);
                    }
                }
                [l] if l.is_positive()
                    && self.name(l.atom()) == Some(o.symbol)
                    && (default_show
                        || sig_shown(o.symbol)
                        || !occurs[l.atom().get() as usize]) => {}
                cond => {
                    let mut s = format!("#show {text}");
                    self.condition(&mut s, cond);
                    s.push('.');
                    shows.push(s);
                }
            }
        }
        for (i, r) in p.rules.iter().enumerate() {
            if self.inlined[i] {
                continue;
            }
            let mut s = String::new();
            match r.kind {
                HeadKind::Choice if r.head.is_empty() => continue,
                HeadKind::Choice => {
                    s.push('{');
                    for (j, &a) in r.head.iter().enumerate() {
                        if j > 0 {
                            s.push(';');
                        }
                        self.atom(&mut s, a);
                    }
                    s.push('}');
                }
                HeadKind::Disjunctive => {
                    for (j, &a) in r.head.iter().enumerate() {
                        if j > 0 {
                            s.push(';');
                        }
                        self.atom(&mut s, a);
                    }
                }
            }
            if !r.body.is_empty() {
                s.push_str(":-");
                self.body(&mut s, &r.body);
            } else if r.head.is_empty() {
                s.push_str(":-#true");
            }
            s.push('.');
            lines.push(s);
        }
        let mut k = 0;
        for m in &p.minimizes {
            for w in &m.lits {
                let mut s = String::from(":~");
                self.lit(&mut s, w.lit, ",");
                let _ = write!(s, ".[{}@{},{k}]", w.weight, m.priority);
                k += 1;
                lines.push(s);
            }
        }
        for e in &p.externals {
            let mut s = String::from("#external ");
            self.atom(&mut s, e.atom);
            match e.value {
                ExternalValue::Free => s.push_str(". [free]"),
                ExternalValue::True => s.push_str(". [true]"),
                ExternalValue::False => s.push('.'),
                ExternalValue::Release => continue,
            }
            lines.push(s);
        }
        for &a in p.projections.iter().flatten() {
            let mut s = String::from("#project ");
            self.atom(&mut s, a);
            s.push('.');
            lines.push(s);
        }
        for &l in &p.assumptions {
            let mut s = String::from(":-");
            self.lit(&mut s, l.negate(), ",");
            s.push('.');
            lines.push(s);
        }
        for h in &p.heuristics {
            let m = match h.modifier {
                HeuristicModifier::Level => "level",
                HeuristicModifier::Sign => "sign",
                HeuristicModifier::Factor => "factor",
                HeuristicModifier::Init => "init",
                HeuristicModifier::True => "true",
                HeuristicModifier::False => "false",
            };
            let mut s = String::from("#heuristic ");
            self.atom(&mut s, h.atom);
            self.condition(&mut s, &h.condition);
            let _ = write!(s, ". [{}@{},{m}]", h.bias, h.priority);
            lines.push(s);
        }
        for e in &p.edges {
            let mut s = format!("#edge ({},{})", e.u, e.v);
            self.condition(&mut s, &e.condition);
            s.push('.');
            lines.push(s);
        }
        if !default_show {
            if shown_sigs.is_empty() {
                lines.push("#show.".to_string());
            }
            for &(name, arity, neg) in &shown_sigs {
                let minus = if neg { "-" } else { "" };
                lines.push(format!("#show {minus}{}/{arity}.", self.symbols.str(name)));
            }
            lines.extend(shows);
        }
        let mut out = String::new();
        for l in lines {
            out.push_str(&l);
            out.push('\n');
        }
        out
    }
}
