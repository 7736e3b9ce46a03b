//! A deterministic, readable text form of a [`GroundProgram`] (like `gringo --text`).
//!
//! Used by snapshot tests and by the CLI's `--text`. Every statement is one line, in the
//! order: rules, minimize, project, show, external, assume, heuristic, edge; within a
//! kind, in program order. [`TextConfig::sorted`] sorts all lines bytewise instead, for
//! snapshots that must not depend on the order in which a grounder emits statements.
//! The same program (and symbol table contents) always prints the same bytes: nothing
//! here iterates a hash map.
//!
//! Atoms print as their name from [`GroundProgram::atom_names`] (the first entry of an
//! atom wins) and as `#aux(N)` when they have none, `N` being the atom number.
//! `not a` is default negation. The lines are:
//!
//! ```text
//! a.                              fact
//! a;b:-c,not d.                   disjunctive rule (several head atoms)
//! {a;b}:-c.                       choice rule ({a;b}. with an empty body)
//! :-c,not d.                      integrity constraint (:-. with an empty body)
//! a:-2{c=1;not d=3}.              weight body: 2 <= 1*[c] + 3*[not d]
//! #minimize{2@1:a;-1@1:not b}.    one minimize statement: weight@priority:literal
//! #project{a;b}.                  projection atoms (#project{}. when empty)
//! #show p(1):a.                   output entry (#show p(1). with an empty condition)
//! #external a.[false]             external with its value: free, true, false, release
//! #assume{a;not b}.               assumptions
//! #heuristic a:c.[1@0,level]      heuristic: bias@priority, modifier
//! #edge(1,2):c.                   acyclicity edge u -> v with its condition
//! ```
//!
//! The form is close to clingo's syntax but is not meant to be parsed back (the weight
//! body and minimize notations are lparse-like, and `#aux(N)` is not a term): it is the
//! form of snapshots and diagnostics. [`to_program`] (in `text/program.rs`) prints a
//! program clingo reads back with the same answer sets, for `--text`.

mod program;

pub use program::to_program;

use crate::atom::{Atom, AtomLit, WeightedLit};
use crate::program::{ExternalValue, GroundProgram, HeuristicModifier};
use crate::rule::{Body, HeadKind};
use crate::symbol::{Symbol, SymbolTable};
use std::fmt::{self, Write};

/// How to print.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct TextConfig {
    /// Sort all lines bytewise instead of keeping program order. `[default: false]`
    pub sorted: bool,
}

/// The text form of `program` in program order.
pub fn to_string(program: &GroundProgram, symbols: &SymbolTable) -> String {
    to_string_with(program, symbols, &TextConfig::default())
}

/// The text form of `program` with sorted lines.
pub fn to_string_sorted(program: &GroundProgram, symbols: &SymbolTable) -> String {
    to_string_with(program, symbols, &TextConfig { sorted: true })
}

/// The text form of `program` under `config`.
pub fn to_string_with(
    program: &GroundProgram,
    symbols: &SymbolTable,
    config: &TextConfig,
) -> String {
    let mut out = String::new();
    write(&mut out, program, symbols, config).expect("writing to a String cannot fail");
    out
}

/// Writes the text form of `program` (each line ends with `\n`).
pub fn write(
    out: &mut impl Write,
    program: &GroundProgram,
    symbols: &SymbolTable,
    config: &TextConfig,
) -> fmt::Result {
    let names = Names::new(program, symbols);
    let mut lines = Vec::new();
    statements(program, &names, &mut lines)?;
    if config.sorted {
        lines.sort();
    }
    for l in &lines {
        out.write_str(l)?;
        out.write_char('\n')?;
    }
    Ok(())
}

/// Atom names of a program, for printing atoms and literals.
#[derive(Debug)]
pub struct Names<'a> {
    symbols: &'a SymbolTable,
    /// Indexed by atom number; `None` for auxiliary atoms.
    names: Vec<Option<Symbol>>,
}

impl<'a> Names<'a> {
    /// The names of `program`'s atoms (from [`GroundProgram::atom_names`]).
    pub fn new(program: &GroundProgram, symbols: &'a SymbolTable) -> Names<'a> {
        let mut names = vec![None; program.atom_count as usize + 1];
        for &(a, s) in &program.atom_names {
            let i = a.get() as usize;
            if i >= names.len() {
                names.resize(i + 1, None);
            }
            if names[i].is_none() {
                names[i] = Some(s);
            }
        }
        Names { symbols, names }
    }

    /// The name of `a`, if it has one.
    pub fn name(&self, a: Atom) -> Option<Symbol> {
        self.names.get(a.get() as usize).copied().flatten()
    }

    /// Writes `a` (its name, or `#aux(N)`).
    pub fn write_atom(&self, out: &mut impl Write, a: Atom) -> fmt::Result {
        match self.name(a) {
            Some(s) => write!(out, "{}", self.symbols.display(s)),
            None => write!(out, "#aux({})", a.get()),
        }
    }

    /// Writes `l` (`a` or `not a`).
    pub fn write_lit(&self, out: &mut impl Write, l: AtomLit) -> fmt::Result {
        if !l.is_positive() {
            out.write_str("not ")?;
        }
        self.write_atom(out, l.atom())
    }

    /// `a` as a string.
    pub fn atom(&self, a: Atom) -> String {
        let mut s = String::new();
        let _ = self.write_atom(&mut s, a);
        s
    }

    /// `l` as a string.
    pub fn lit(&self, l: AtomLit) -> String {
        let mut s = String::new();
        let _ = self.write_lit(&mut s, l);
        s
    }
}

/// Writes `items` separated by `sep`.
fn join<T: Copy>(
    out: &mut String,
    items: &[T],
    sep: &str,
    mut each: impl FnMut(&mut String, T) -> fmt::Result,
) -> fmt::Result {
    for (i, &x) in items.iter().enumerate() {
        if i > 0 {
            out.write_str(sep)?;
        }
        each(out, x)?;
    }
    Ok(())
}

/// Writes `:c1,…,cn` (nothing for an empty condition).
fn condition(out: &mut String, names: &Names<'_>, cond: &[AtomLit]) -> fmt::Result {
    if !cond.is_empty() {
        out.write_char(':')?;
        join(out, cond, ",", |o, l| names.write_lit(o, l))?;
    }
    Ok(())
}

fn weighted(out: &mut String, names: &Names<'_>, lits: &[WeightedLit]) -> fmt::Result {
    join(out, lits, ";", |o, w| {
        names.write_lit(o, w.lit)?;
        write!(o, "={}", w.weight)
    })
}

fn statements(p: &GroundProgram, names: &Names<'_>, lines: &mut Vec<String>) -> fmt::Result {
    for r in &p.rules {
        let mut s = String::new();
        match r.kind {
            HeadKind::Choice => {
                s.push('{');
                join(&mut s, &r.head, ";", |o, a| names.write_atom(o, a))?;
                s.push('}');
            }
            HeadKind::Disjunctive => join(&mut s, &r.head, ";", |o, a| names.write_atom(o, a))?,
        }
        let head_only = r.head.len() + usize::from(r.kind == HeadKind::Choice) > 0;
        match &r.body {
            Body::Normal(lits) if lits.is_empty() && head_only => {}
            Body::Normal(lits) => {
                s.push_str(":-");
                join(&mut s, lits, ",", |o, l| names.write_lit(o, l))?;
            }
            Body::Weight { bound, lits } => {
                write!(s, ":-{bound}{{")?;
                weighted(&mut s, names, lits)?;
                s.push('}');
            }
        }
        s.push('.');
        lines.push(s);
    }
    for m in &p.minimizes {
        let mut s = String::from("#minimize{");
        join(&mut s, &m.lits, ";", |o, w| {
            write!(o, "{}@{}:", w.weight, m.priority)?;
            names.write_lit(o, w.lit)
        })?;
        s.push_str("}.");
        lines.push(s);
    }
    if let Some(proj) = &p.projections {
        let mut s = String::from("#project{");
        join(&mut s, proj, ";", |o, a| names.write_atom(o, a))?;
        s.push_str("}.");
        lines.push(s);
    }
    for o in &p.outputs {
        let mut s = format!("#show {}", names.symbols.display(o.symbol));
        condition(&mut s, names, &o.condition)?;
        s.push('.');
        lines.push(s);
    }
    for e in &p.externals {
        let v = match e.value {
            ExternalValue::Free => "free",
            ExternalValue::True => "true",
            ExternalValue::False => "false",
            ExternalValue::Release => "release",
        };
        lines.push(format!("#external {}.[{v}]", names.atom(e.atom)));
    }
    if !p.assumptions.is_empty() {
        let mut s = String::from("#assume{");
        join(&mut s, &p.assumptions, ";", |o, l| names.write_lit(o, l))?;
        s.push_str("}.");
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
        let mut s = format!("#heuristic {}", names.atom(h.atom));
        condition(&mut s, names, &h.condition)?;
        write!(s, ".[{}@{},{m}]", h.bias, h.priority)?;
        lines.push(s);
    }
    for e in &p.edges {
        let mut s = format!("#edge({},{})", e.u, e.v);
        condition(&mut s, names, &e.condition)?;
        s.push('.');
        lines.push(s);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aspif;

    #[test]
    fn every_line_kind() {
        let mut t = SymbolTable::new();
        let text = "asp 1 0 0\n1 0 1 1 0 0\n1 0 2 2 3 0 2 1 -4\n1 1 2 2 3 0 0\n1 0 0 0 1 -1\n\
                    1 0 1 5 1 2 2 1 1 -4 3\n1 0 0 0 0\n2 1 2 1 2 -4 -1\n3 2 1 2\n3 0\n\
                    4 4 p(1) 1 1\n4 1 t 0\n5 4 0\n5 3 2\n6 2 1 -2\n7 0 2 1 0 1 1\n8 1 2 1 -3\n0\n";
        let f = aspif::read_str(text, &mut t).unwrap();
        let expected = "\
p(1).
#aux(2);#aux(3):-p(1),not #aux(4).
{#aux(2);#aux(3)}.
:-not p(1).
#aux(5):-2{p(1)=1;not #aux(4)=3}.
:-.
#minimize{2@1:p(1);-1@1:not #aux(4)}.
#project{p(1);#aux(2)}.
#show p(1):p(1).
#show t.
#external #aux(4).[free]
#external #aux(3).[false]
#assume{p(1);not #aux(2)}.
#heuristic #aux(2):p(1).[1@0,level]
#edge(1,2):not #aux(3).
";
        assert_eq!(to_string(&f.steps[0], &t), expected);
        let mut sorted: Vec<&str> = expected.lines().collect();
        sorted.sort();
        assert_eq!(to_string_sorted(&f.steps[0], &t), sorted.join("\n") + "\n");
    }
}
