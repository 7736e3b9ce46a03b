#![allow(dead_code)]

//! Shared helpers for the grounder's integration tests: parse a program, ground parts,
//! and render the ground program (text form) together with the diagnostics.

use aspire_base::{Diagnostics, SourceMap};
use aspire_ground::{Config, Grounder, Part};
use aspire_program::{GroundProgram, Symbol, SymbolTable};

/// A parsed program ready to be grounded.
pub struct Session {
    pub symbols: SymbolTable,
    pub sources: SourceMap,
    pub grounder: Grounder,
    pub diags: Diagnostics,
}

impl Session {
    /// Parses `text` (as `t.lp`) into a new session with `config`.
    pub fn new(text: &str, config: Config) -> Session {
        let mut symbols = SymbolTable::new();
        let (sources, parse) = aspire_syntax::parse_str("t.lp", text, symbols.strings_mut());
        let mut grounder = Grounder::new(config);
        grounder.add(&parse.program, &mut symbols);
        Session {
            symbols,
            sources,
            grounder,
            diags: parse.diagnostics,
        }
    }

    /// Grounds the part `name(args)`.
    pub fn ground(&mut self, name: &str, args: &[i32]) -> Option<GroundProgram> {
        let part = Part {
            name: self.symbols.strings_mut().intern(name),
            args: args.iter().map(|&n| Symbol::int(n)).collect(),
        };
        self.grounder
            .ground(&[part], &mut self.symbols, &mut self.diags)
            .ok()
    }

    /// The diagnostics so far, in clingo's plain form.
    pub fn messages(&self) -> String {
        self.diags
            .iter()
            .map(|d| d.render_plain(&self.sources))
            .collect()
    }
}

/// Grounds `base` of `text` and renders the text form followed by the messages.
pub fn ground_text(text: &str) -> String {
    ground_text_with(text, Config::default())
}

/// [`ground_text`] with a configuration.
pub fn ground_text_with(text: &str, config: Config) -> String {
    let mut s = Session::new(text, config);
    let program = s.ground("base", &[]);
    let mut out = String::new();
    out.push_str("% program\n");
    out.push_str(text.trim_end());
    out.push_str("\n% ground\n");
    match &program {
        Some(p) => out.push_str(&aspire_program::text::to_string(p, &s.symbols)),
        None => out.push_str("(grounding stopped because of errors)\n"),
    }
    let msgs = s.messages();
    if !msgs.is_empty() {
        out.push_str("% messages\n");
        out.push_str(&msgs);
    }
    out
}

/// The sorted lines of the ground program of `text`, without the `#show` table, so
/// that rule order does not matter.
pub fn ground_lines(text: &str) -> Vec<String> {
    let out = ground_text(text);
    let ground = out
        .split("% ground\n")
        .nth(1)
        .expect("the ground section is there");
    let mut lines: Vec<String> = ground
        .lines()
        .take_while(|l| !l.starts_with("% messages"))
        .filter(|l| !l.starts_with("#show"))
        .map(str::to_string)
        .collect();
    lines.sort();
    lines
}

/// `lines` as owned strings, sorted, to compare with [`ground_lines`].
pub fn sorted(lines: &[&str]) -> Vec<String> {
    let mut v: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    v.sort();
    v
}
