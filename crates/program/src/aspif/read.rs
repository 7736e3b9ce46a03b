//! The aspif reader: bytes to one [`GroundProgram`] per step.
//!
//! A hand-written cursor over the input bytes (no line splitting, no allocation per
//! token). Each statement is read by one method that names what it expects, so an
//! error says e.g. `3:7: expected a literal (a non-zero integer), found "x"`. Counts
//! are never trusted for allocation: a vector grows as elements are actually read, so a
//! hostile `1 0 4000000000 …` fails at the end of the line instead of reserving memory.
//!
//! Invariants of the result: every program satisfies [`GroundProgram::validate`];
//! `atom_count` is the largest atom of the statements of this step or any earlier one
//! (after renumbering, see `dense.rs`).

use crate::atom::{Atom, AtomLit, Weight, WeightedLit};
use crate::program::{
    Edge, External, ExternalValue, GroundProgram, Heuristic, HeuristicModifier, Output,
};
use crate::rule::{Body, HeadKind, Minimize, Rule};
use crate::symbol::SymbolTable;
use std::fmt;

/// A problem in aspif input, with its place.
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct AspifError {
    /// Line, from 1.
    pub line: u32,
    /// Column (byte in the line), from 1.
    pub column: u32,
    /// Byte offset in the input.
    pub offset: usize,
    /// What was expected or what is wrong.
    pub message: String,
}

impl fmt::Display for AspifError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}: {}", self.line, self.column, self.message)
    }
}

impl std::error::Error for AspifError {}

/// The content of an aspif file.
#[derive(Clone, PartialEq, Eq, Debug, Default)]
pub struct Aspif {
    /// Whether the header carries the `incremental` tag.
    pub incremental: bool,
    /// One program per step (exactly one without `incremental`).
    pub steps: Vec<GroundProgram>,
}

/// Reads aspif from text (see [`read`]).
pub fn read_str(input: &str, symbols: &mut SymbolTable) -> Result<Aspif, AspifError> {
    read(input.as_bytes(), symbols)
}

/// Reads aspif; output symbols are interned in `symbols`.
pub fn read(input: &[u8], symbols: &mut SymbolTable) -> Result<Aspif, AspifError> {
    let mut r = Reader {
        input,
        pos: 0,
        line: 1,
        line_start: 0,
        symbols,
        atom_count: 0,
    };
    let mut aspif = r.read_all()?;
    super::dense::densify(&mut aspif.steps);
    Ok(aspif)
}

struct Reader<'a, 't> {
    input: &'a [u8],
    pos: usize,
    line: u32,
    line_start: usize,
    symbols: &'t mut SymbolTable,
    /// The largest atom seen so far (in all steps).
    atom_count: u32,
}

/// A token: the bytes between separators.
type Token<'a> = &'a [u8];

impl<'a> Reader<'a, '_> {
    fn error_at(&self, offset: usize, message: impl Into<String>) -> AspifError {
        AspifError {
            line: self.line,
            column: (offset - self.line_start + 1) as u32,
            offset,
            message: message.into(),
        }
    }

    fn at_eof(&self) -> bool {
        self.pos >= self.input.len()
    }

    fn skip_blanks(&mut self) {
        while let Some(&c) = self.input.get(self.pos) {
            if c == b' ' || c == b'\t' || c == b'\r' {
                self.pos += 1;
            } else {
                break;
            }
        }
    }

    /// The next token on this line, or `None` at the end of the line/input.
    fn token(&mut self) -> Option<(usize, Token<'a>)> {
        self.skip_blanks();
        let start = self.pos;
        while let Some(&c) = self.input.get(self.pos) {
            if c == b' ' || c == b'\t' || c == b'\r' || c == b'\n' {
                break;
            }
            self.pos += 1;
        }
        (self.pos > start).then(|| (start, &self.input[start..self.pos]))
    }

    /// Consumes the end of the current line (or of the input).
    fn end_of_line(&mut self) -> Result<(), AspifError> {
        self.skip_blanks();
        match self.input.get(self.pos) {
            None => Ok(()),
            Some(b'\n') => {
                self.pos += 1;
                self.line += 1;
                self.line_start = self.pos;
                Ok(())
            }
            Some(_) => {
                let (at, tok) = self.token().expect("a non-blank byte starts a token");
                Err(self.error_at(
                    at,
                    format!("expected the end of the line, found {}", show(tok)),
                ))
            }
        }
    }

    /// Skips the rest of the line (comments).
    fn skip_line(&mut self) {
        while let Some(&c) = self.input.get(self.pos) {
            self.pos += 1;
            if c == b'\n' {
                self.line += 1;
                self.line_start = self.pos;
                return;
            }
        }
    }

    /// An integer in `lo..=hi`; `what` names it in errors.
    fn int(&mut self, lo: i64, hi: i64, what: &str) -> Result<i64, AspifError> {
        let Some((at, tok)) = self.token() else {
            return Err(self.error_at(
                self.pos,
                format!("expected {what}, found the end of the line"),
            ));
        };
        let value = parse_i64(tok)
            .ok_or_else(|| self.error_at(at, format!("expected {what}, found {}", show(tok))))?;
        if value < lo || value > hi {
            return Err(self.error_at(at, format!("expected {what}, found {value}")));
        }
        Ok(value)
    }

    fn count(&mut self, what: &str) -> Result<usize, AspifError> {
        Ok(self.int(0, i32::MAX as i64, what)? as usize)
    }

    fn atom(&mut self) -> Result<Atom, AspifError> {
        let n = self.int(1, i32::MAX as i64, "an atom (a positive integer)")?;
        let a = Atom::new(n as u32);
        self.atom_count = self.atom_count.max(a.get());
        Ok(a)
    }

    fn lit(&mut self) -> Result<AtomLit, AspifError> {
        let max = i32::MAX as i64;
        let n = self.int(-max, max, "a literal (a non-zero integer)")?;
        if n == 0 {
            let at = self.pos - 1;
            return Err(self.error_at(at, "expected a literal (a non-zero integer), found 0"));
        }
        let l = AtomLit::from_aspif(n as i32);
        self.atom_count = self.atom_count.max(l.atom().get());
        Ok(l)
    }

    fn weight(&mut self, what: &str) -> Result<Weight, AspifError> {
        self.int(i32::MIN as i64, i32::MAX as i64, what)
    }

    fn lits(&mut self) -> Result<Vec<AtomLit>, AspifError> {
        let n = self.count("the number of literals")?;
        let mut v = Vec::new();
        for _ in 0..n {
            v.push(self.lit()?);
        }
        Ok(v)
    }

    /// `n l1 w1 … ln wn`; with `positive`, weights must be ≥ 0 and 0-weights are dropped.
    fn weighted_lits(&mut self, positive: bool) -> Result<Vec<WeightedLit>, AspifError> {
        let n = self.count("the number of weighted literals")?;
        let mut v = Vec::new();
        for _ in 0..n {
            let atom_count = self.atom_count;
            let lit = self.lit()?;
            let weight = if positive {
                self.int(0, i32::MAX as i64, "a non-negative weight")?
            } else {
                self.weight("a weight")?
            };
            if positive && weight == 0 {
                // A dropped literal names no atom: `atom_count` is the largest atom of
                // the program's statements, so a written program reads back the same.
                self.atom_count = atom_count;
            } else {
                v.push(WeightedLit::new(lit, weight));
            }
        }
        Ok(v)
    }

    fn read_all(&mut self) -> Result<Aspif, AspifError> {
        let incremental = self.header()?;
        let mut steps = Vec::new();
        self.skip_empty_lines();
        if incremental && self.at_eof() {
            // An incremental file may have no step at all.
            return Ok(Aspif { incremental, steps });
        }
        loop {
            let step = self.step()?;
            steps.push(step);
            self.skip_empty_lines();
            if self.at_eof() {
                break;
            }
            if !incremental {
                return Err(self.error_at(
                    self.pos,
                    "expected the end of the input after '0' (only incremental aspif has several steps)",
                ));
            }
        }
        Ok(Aspif { incremental, steps })
    }

    fn skip_empty_lines(&mut self) {
        loop {
            self.skip_blanks();
            if self.input.get(self.pos) == Some(&b'\n') {
                self.pos += 1;
                self.line += 1;
                self.line_start = self.pos;
            } else {
                return;
            }
        }
    }

    // asp 1 0 0 [incremental]
    fn header(&mut self) -> Result<bool, AspifError> {
        match self.token() {
            Some((_, b"asp")) => {}
            Some((at, tok)) => {
                return Err(self.error_at(
                    at,
                    format!("expected 'asp' (an aspif header), found {}", show(tok)),
                ));
            }
            None => return Err(self.error_at(self.pos, "expected 'asp' (an aspif header)")),
        }
        let at = self.pos;
        let major = self.int(0, i32::MAX as i64, "the major version 1")?;
        if major != 1 {
            return Err(self.error_at(
                at + 1,
                format!("unsupported aspif version {major} (expected 1)"),
            ));
        }
        self.int(0, i32::MAX as i64, "the minor version")?;
        self.int(0, i32::MAX as i64, "the revision")?;
        let mut incremental = false;
        while let Some((at, tok)) = self.token() {
            if tok == b"incremental" {
                incremental = true;
            } else {
                return Err(self.error_at(at, format!("unknown aspif tag {}", show(tok))));
            }
        }
        self.end_of_line()?;
        Ok(incremental)
    }

    /// Statements up to and including the `0` that ends the step.
    fn step(&mut self) -> Result<GroundProgram, AspifError> {
        let mut p = GroundProgram::new();
        let mut named = Vec::new();
        loop {
            self.skip_empty_lines();
            let Some((at, tok)) = self.token() else {
                return Err(self.error_at(
                    self.pos,
                    "expected a statement or '0' (end of step), found the end of the input",
                ));
            };
            let kind = parse_i64(tok).ok_or_else(|| {
                self.error_at(
                    at,
                    format!("expected a statement type (0 to 10), found {}", show(tok)),
                )
            })?;
            match kind {
                0 => {
                    self.end_of_line()?;
                    break;
                }
                1 => {
                    let r = self.rule()?;
                    p.rules.push(r);
                }
                2 => {
                    let priority = self.weight("a priority")? as i32;
                    let lits = self.weighted_lits(false)?;
                    p.minimizes.push(Minimize { priority, lits });
                }
                3 => {
                    let n = self.count("the number of atoms")?;
                    let proj = p.projections.get_or_insert_with(Vec::new);
                    for _ in 0..n {
                        let a = self.atom()?;
                        proj.push(a);
                    }
                }
                4 => {
                    let symbol = self.output_symbol()?;
                    let condition = self.lits()?;
                    if let [l] = condition.as_slice()
                        && l.is_positive()
                        && symbol.is_function()
                    {
                        named.push((l.atom(), symbol));
                    }
                    p.outputs.push(Output { symbol, condition });
                }
                5 => {
                    let atom = self.atom()?;
                    let value = match self.int(
                        0,
                        3,
                        "an external value (0 free, 1 true, 2 false, 3 release)",
                    )? {
                        0 => ExternalValue::Free,
                        1 => ExternalValue::True,
                        2 => ExternalValue::False,
                        _ => ExternalValue::Release,
                    };
                    p.externals.push(External { atom, value });
                }
                6 => {
                    let lits = self.lits()?;
                    p.assumptions.extend(lits);
                }
                7 => {
                    let modifier = match self.int(
                        0,
                        5,
                        "a heuristic type (0 level, 1 sign, 2 factor, 3 init, 4 true, 5 false)",
                    )? {
                        0 => HeuristicModifier::Level,
                        1 => HeuristicModifier::Sign,
                        2 => HeuristicModifier::Factor,
                        3 => HeuristicModifier::Init,
                        4 => HeuristicModifier::True,
                        _ => HeuristicModifier::False,
                    };
                    let atom = self.atom()?;
                    let bias = self.weight("a heuristic bias")? as i32;
                    let priority =
                        self.int(0, i32::MAX as i64, "a heuristic priority (non-negative)")? as u32;
                    let condition = self.lits()?;
                    p.heuristics.push(Heuristic {
                        modifier,
                        atom,
                        bias,
                        priority,
                        condition,
                    });
                }
                8 => {
                    let u =
                        self.int(0, i32::MAX as i64, "an edge source node (non-negative)")? as i32;
                    let v =
                        self.int(0, i32::MAX as i64, "an edge target node (non-negative)")? as i32;
                    let condition = self.lits()?;
                    p.edges.push(Edge { u, v, condition });
                }
                9 => {
                    return Err(self.error_at(at, "theory statements (type 9) are not supported"));
                }
                10 => {
                    self.skip_line();
                    continue;
                }
                _ => {
                    return Err(self.error_at(
                        at,
                        format!("expected a statement type (0 to 10), found {kind}"),
                    ));
                }
            }
            self.end_of_line()?;
        }
        p.atom_count = self.atom_count;
        // The first name of each atom wins; the table is sorted by atom.
        named.sort_by_key(|&(a, _)| a);
        named.dedup_by_key(|&mut (a, _)| a);
        p.atom_names = named;
        debug_assert_eq!(
            p.validate(),
            Ok(()),
            "the reader checks every atom it reads"
        );
        Ok(p)
    }

    // 1 H m a1..am B body
    fn rule(&mut self) -> Result<Rule, AspifError> {
        let kind = match self.int(0, 1, "a head type (0 disjunction, 1 choice)")? {
            0 => HeadKind::Disjunctive,
            _ => HeadKind::Choice,
        };
        let m = self.count("the number of head atoms")?;
        let mut head = Vec::new();
        for _ in 0..m {
            head.push(self.atom()?);
        }
        let body = match self.int(0, 1, "a body type (0 normal, 1 weight)")? {
            0 => Body::Normal(self.lits()?),
            _ => {
                let bound = self.weight("a lower bound")?;
                let lits = self.weighted_lits(true)?;
                Body::Weight { bound, lits }
            }
        };
        Ok(Rule { kind, head, body })
    }

    // m s (s is exactly m bytes after one space)
    fn output_symbol(&mut self) -> Result<crate::Symbol, AspifError> {
        let len = self.count("the length of the output string")?;
        if self.input.get(self.pos) != Some(&b' ') {
            return Err(self.error_at(self.pos, "expected a space before the output string"));
        }
        let start = self.pos + 1;
        let end = start
            .checked_add(len)
            .filter(|&e| e <= self.input.len())
            .ok_or_else(|| {
                self.error_at(
                    start,
                    format!("expected {len} bytes of output string, found the end of the input"),
                )
            })?;
        let bytes = &self.input[start..end];
        if let Some(i) = bytes.iter().position(|&c| c == b'\n') {
            return Err(self.error_at(
                start + i,
                format!(
                    "expected {len} bytes of output string on this line, found the end of the line"
                ),
            ));
        }
        let text = std::str::from_utf8(bytes)
            .map_err(|e| self.error_at(start + e.valid_up_to(), "output string is not UTF-8"))?;
        let symbol = self.symbols.parse(text).map_err(|e| {
            self.error_at(
                start + e.offset.min(len),
                format!("output string {text:?} is not a symbol: {}", e.message),
            )
        })?;
        self.pos = end;
        Ok(symbol)
    }
}

/// A decimal integer with an optional `-` (no `+`, no spaces), if it fits `i64`.
fn parse_i64(tok: &[u8]) -> Option<i64> {
    let (neg, digits) = match tok {
        [b'-', rest @ ..] => (true, rest),
        _ => (false, tok),
    };
    if digits.is_empty() || digits.len() > 18 || !digits.iter().all(u8::is_ascii_digit) {
        return None;
    }
    let mut v: i64 = 0;
    for &d in digits {
        v = v * 10 + i64::from(d - b'0');
    }
    Some(if neg { -v } else { v })
}

/// A token for an error message (quoted, shortened).
fn show(tok: &[u8]) -> String {
    let s = String::from_utf8_lossy(&tok[..tok.len().min(40)]);
    if tok.len() > 40 {
        format!("\"{s}…\"")
    } else {
        format!("\"{s}\"")
    }
}
