//! Helpers for the unit tests of the rewrite passes, the safety check and the planner:
//! parse a program and lower it to the grounder's rules, printed one per line.

use crate::ir::display::Printer;
use crate::ir::preds::Preds;
use crate::ir::{OriginId, Rule};
use crate::rewrite::{self, consts::Consts, lower::Directives, lower::Lowerer};
use aspire_base::{Diagnostics, HashMap, Idx};
use aspire_program::SymbolTable;

/// A lowered program.
pub struct Lowered {
    pub symbols: SymbolTable,
    pub preds: Preds,
    pub rules: Vec<Rule>,
    #[allow(dead_code)]
    pub directives: Directives,
    pub diags: Diagnostics,
}

impl Lowered {
    /// Each rule printed on its own line.
    pub fn text(&self) -> String {
        let mut out = String::new();
        for r in &self.rules {
            let p = Printer {
                symbols: &self.symbols,
                preds: &self.preds,
                vars: &r.vars,
            };
            p.rule(r, &mut out);
            out.push('\n');
        }
        out
    }
}

/// Parses and lowers `text` (all statements, as part `base`).
pub fn lower(text: &str) -> Lowered {
    let mut symbols = SymbolTable::new();
    let (_, parse) = aspire_syntax::parse_str("t.lp", text, symbols.strings_mut());
    assert!(!parse.diagnostics.has_errors(), "{text} parses");
    let mut preds = Preds::default();
    let mut diags = Diagnostics::new();
    let mut next_id = 0;
    let mut cr = 0;
    let mut rules = Vec::new();
    let mut directives = Directives::default();
    let defs: Vec<_> = parse
        .program
        .statements
        .iter()
        .filter_map(|s| match &s.kind {
            aspire_syntax::ast::StatementKind::Const(c) => Some(c),
            _ => None,
        })
        .collect();
    let consts = Consts::resolve(&defs, &[], &symbols, &mut diags);
    let mut lw = Lowerer {
        symbols: &mut symbols,
        preds: &mut preds,
        next_id: &mut next_id,
        projections: &mut Default::default(),
        diags: &mut diags,
    };
    for (i, s) in parse.program.statements.iter().enumerate() {
        rewrite::statement(
            s,
            OriginId::from_index(i),
            &consts,
            &HashMap::default(),
            &mut cr,
            &mut lw,
            &mut rules,
            &mut directives,
        );
    }
    Lowered {
        symbols,
        preds,
        rules,
        directives,
        diags,
    }
}
