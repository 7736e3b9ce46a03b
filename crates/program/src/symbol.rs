//! Ground terms ("symbols"), interned, with clingo's total order and printing.
//!
//! A [`Symbol`] is a copyable 8-byte handle. Integers are stored inline; constants and
//! strings carry a [`StrId`] of the [`SymbolTable`]'s string table; functions and tuples
//! carry a [`FunId`] into the table's function interner. Equal symbols have equal handles,
//! so equality and hashing never touch the table (as clingo's tagged `Symbol`).
//!
//! Encoding (low 3 bits are the tag, the rest the payload):
//! - `#inf`: tag 0; integers: tag 1, `i32` in the high 32 bits;
//! - constants `a` / `-a` (functions of arity 0, including the empty tuple `()`): tag 2,
//!   payload `name << 1 | negative`;
//! - strings: tag 3, payload the `StrId` of the contents (unescaped);
//! - functions and tuples of arity ≥ 1 (`f(a)`, `(1,2)`, `-f(a)`): tag 4, payload
//!   `fun << 1 | negative`; a tuple is a function with the empty name;
//! - `#sup`: tag 5.
//!
//! The total order is clingo 5.8's, measured on its Python API:
//! `#inf < integers < constants < -constants < strings < functions < -functions < #sup`,
//! where constants and strings compare by bytes, and functions (of one sign) first by
//! arity, then by name, then argument by argument. Integers are 32-bit and arithmetic on
//! them wraps, as in clingo.

use aspire_base::{Idx, Interner, StrId, Strings, newtype_index};
use smallvec::SmallVec;
use std::cmp::Ordering;
use std::fmt;

newtype_index! {
    /// A function symbol (of arity ≥ 1) interned in a [`SymbolTable`].
    pub struct FunId;
}

/// A ground term: integer, constant, string, function, tuple, `#inf` or `#sup`.
#[derive(Copy, Clone, PartialEq, Eq, Hash)]
pub struct Symbol(u64);

const TAG_INF: u64 = 0;
const TAG_INT: u64 = 1;
const TAG_ID: u64 = 2;
const TAG_STR: u64 = 3;
const TAG_FUN: u64 = 4;
const TAG_SUP: u64 = 5;
const TAG_MASK: u64 = 7;

impl Symbol {
    /// `#inf`, smaller than every other symbol.
    pub const INF: Symbol = Symbol(TAG_INF);
    /// `#sup`, greater than every other symbol.
    pub const SUP: Symbol = Symbol(TAG_SUP);

    /// The integer `n`.
    #[inline]
    pub const fn int(n: i32) -> Symbol {
        Symbol(((n as u32 as u64) << 32) | TAG_INT)
    }

    /// The integer value, if this is an integer.
    #[inline]
    pub const fn as_int(self) -> Option<i32> {
        if self.0 & TAG_MASK == TAG_INT {
            Some((self.0 >> 32) as u32 as i32)
        } else {
            None
        }
    }

    /// The raw 64-bit handle (for hashing into external tables; not stable across tables).
    #[inline]
    pub const fn to_bits(self) -> u64 {
        self.0
    }

    #[inline]
    fn tag(self) -> u64 {
        self.0 & TAG_MASK
    }

    #[inline]
    fn payload(self) -> u64 {
        self.0 >> 3
    }

    /// Whether this is a function or constant with a classical-negation sign (`-f(a)`, `-a`).
    #[inline]
    pub fn is_negative(self) -> bool {
        matches!(self.tag(), TAG_ID | TAG_FUN) && self.payload() & 1 == 1
    }

    /// Whether this is a constant, function or tuple (the kinds an atom can be).
    #[inline]
    pub fn is_function(self) -> bool {
        matches!(self.tag(), TAG_ID | TAG_FUN)
    }

    /// The rank of the symbol's class in clingo's order (see the module doc).
    #[inline]
    fn class(self) -> u8 {
        match self.tag() {
            TAG_INF => 0,
            TAG_INT => 1,
            TAG_ID => 2 + (self.payload() & 1) as u8,
            TAG_STR => 4,
            TAG_FUN => 5 + (self.payload() & 1) as u8,
            _ => 7,
        }
    }
}

impl fmt::Debug for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.tag() {
            TAG_INF => write!(f, "#inf"),
            TAG_SUP => write!(f, "#sup"),
            TAG_INT => write!(f, "{}", self.as_int().unwrap_or_default()),
            TAG_ID => write!(
                f,
                "Id({}{})",
                if self.is_negative() { "-" } else { "" },
                self.payload() >> 1
            ),
            TAG_STR => write!(f, "Str({})", self.payload()),
            _ => write!(
                f,
                "Fun({}{})",
                if self.is_negative() { "-" } else { "" },
                self.payload() >> 1
            ),
        }
    }
}

/// A view of a symbol's structure, borrowed from its table.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum SymbolRef<'a> {
    /// `#inf`.
    Inf,
    /// An integer.
    Int(i32),
    /// A string (contents, unescaped).
    Str(StrId),
    /// A constant (`args` empty), function or tuple (empty name), possibly negated.
    Fun {
        /// The name (empty for tuples).
        name: StrId,
        /// The arguments.
        args: &'a [Symbol],
        /// Whether it carries a classical-negation sign.
        negative: bool,
    },
    /// `#sup`.
    Sup,
}

#[derive(Clone, PartialEq, Eq)]
struct FunData {
    name: StrId,
    args: Box<[Symbol]>,
}

// A function symbol hashes as the pair of its name and argument slice, so that a
// lookup can hash `(name, &args)` without building the boxed value.
impl std::hash::Hash for FunData {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        (self.name, &*self.args).hash(state);
    }
}

/// Owner of the strings and function symbols that [`Symbol`] handles refer to.
///
/// One table serves a whole session (parser, grounder, output); symbols of different
/// tables must not be mixed.
#[derive(Clone, Default)]
pub struct SymbolTable {
    strings: Strings,
    funs: Interner<FunId, FunData>,
    empty: Option<StrId>,
}

impl fmt::Debug for SymbolTable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("SymbolTable")
            .field("strings", &self.strings.len())
            .field("functions", &self.funs.len())
            .finish()
    }
}

impl SymbolTable {
    /// An empty table.
    pub fn new() -> SymbolTable {
        let mut t = SymbolTable::default();
        t.empty = Some(t.strings.intern(""));
        t
    }

    /// The string interner (shared with the parser).
    pub fn strings(&self) -> &Strings {
        &self.strings
    }

    /// The string interner, mutably (the parser interns identifiers here).
    pub fn strings_mut(&mut self) -> &mut Strings {
        &mut self.strings
    }

    /// The id of the empty name (used by tuples).
    pub fn empty_name(&mut self) -> StrId {
        match self.empty {
            Some(e) => e,
            None => {
                let e = self.strings.intern("");
                self.empty = Some(e);
                e
            }
        }
    }

    /// The constant `name` (or `-name`).
    pub fn constant(&self, name: StrId, negative: bool) -> Symbol {
        Symbol(((((name.index() as u64) << 1) | negative as u64) << 3) | TAG_ID)
    }

    /// The constant with the given text (interned if new).
    pub fn constant_str(&mut self, name: &str, negative: bool) -> Symbol {
        let id = self.strings.intern(name);
        self.constant(id, negative)
    }

    /// The string symbol with contents `s` (unescaped).
    pub fn string(&mut self, s: &str) -> Symbol {
        let id = self.strings.intern(s);
        self.string_id(id)
    }

    /// The string symbol whose contents are the interned `s`.
    pub fn string_id(&self, s: StrId) -> Symbol {
        Symbol(((s.index() as u64) << 3) | TAG_STR)
    }

    /// The function `name(args)` (a constant if `args` is empty), possibly negated.
    pub fn function(&mut self, name: StrId, args: &[Symbol], negative: bool) -> Symbol {
        if args.is_empty() {
            return self.constant(name, negative);
        }
        let id = self.funs.intern_with(
            &(name, args),
            |d| d.name == name && *d.args == *args,
            || FunData {
                name,
                args: args.into(),
            },
        );
        Symbol(((((id.index() as u64) << 1) | negative as u64) << 3) | TAG_FUN)
    }

    /// The function with the given name text.
    pub fn function_str(&mut self, name: &str, args: &[Symbol], negative: bool) -> Symbol {
        let id = self.strings.intern(name);
        self.function(id, args, negative)
    }

    /// The tuple `(args)`; `()` for no arguments.
    pub fn tuple(&mut self, args: &[Symbol]) -> Symbol {
        let e = self.empty_name();
        self.function(e, args, false)
    }

    /// The structure of `s`.
    pub fn get(&self, s: Symbol) -> SymbolRef<'_> {
        match s.tag() {
            TAG_INF => SymbolRef::Inf,
            TAG_INT => SymbolRef::Int(s.as_int().unwrap_or_default()),
            TAG_ID => SymbolRef::Fun {
                name: StrId::from_index((s.payload() >> 1) as usize),
                args: &[],
                negative: s.is_negative(),
            },
            TAG_STR => SymbolRef::Str(StrId::from_index(s.payload() as usize)),
            TAG_FUN => {
                let d = self
                    .funs
                    .resolve(FunId::from_index((s.payload() >> 1) as usize));
                SymbolRef::Fun {
                    name: d.name,
                    args: &d.args,
                    negative: s.is_negative(),
                }
            }
            _ => SymbolRef::Sup,
        }
    }

    /// The name of a constant/function/tuple (empty for tuples).
    pub fn name(&self, s: Symbol) -> Option<StrId> {
        match self.get(s) {
            SymbolRef::Fun { name, .. } => Some(name),
            _ => None,
        }
    }

    /// The arguments of a function (empty for constants and non-functions).
    pub fn args(&self, s: Symbol) -> &[Symbol] {
        match self.get(s) {
            SymbolRef::Fun { args, .. } => args,
            _ => &[],
        }
    }

    /// The text of an interned string.
    pub fn str(&self, id: StrId) -> &str {
        self.strings.resolve(id)
    }

    /// The symbol with the classical-negation sign flipped (`a` ⇄ `-a`), for functions
    /// and constants; `None` for other kinds.
    pub fn flip_sign(&self, s: Symbol) -> Option<Symbol> {
        if s.is_function() {
            Some(Symbol(s.0 ^ (1 << 3)))
        } else {
            None
        }
    }

    /// `(name, arity, negative)` of a constant/function; `None` for other kinds.
    pub fn signature(&self, s: Symbol) -> Option<(StrId, usize, bool)> {
        match self.get(s) {
            SymbolRef::Fun {
                name,
                args,
                negative,
            } => Some((name, args.len(), negative)),
            _ => None,
        }
    }

    /// clingo's total order on symbols (see the module doc).
    ///
    /// A recursive rule can build symbols nested as deep as it likes, so arguments are
    /// compared with an explicit stack (the argument pairs still to compare, one entry
    /// per level of nesting), never with the call stack.
    pub fn compare(&self, a: Symbol, b: Symbol) -> Ordering {
        let mut pending: SmallVec<[(&[Symbol], &[Symbol]); 8]> = SmallVec::new();
        let (mut a, mut b) = (a, b);
        loop {
            match self.compare_outer(a, b) {
                Outer::Decided(Ordering::Equal) => {}
                Outer::Decided(o) => return o,
                Outer::Args(xs, ys) => pending.push((xs, ys)),
            }
            // The next pair: the first argument pair left at the innermost level.
            loop {
                let Some((xs, ys)) = pending.last_mut() else {
                    return Ordering::Equal;
                };
                if let (Some((&x, xr)), Some((&y, yr))) = (xs.split_first(), ys.split_first()) {
                    (*xs, *ys) = (xr, yr);
                    (a, b) = (x, y);
                    break;
                }
                pending.pop();
            }
        }
    }

    /// The order of `a` and `b` as far as it is decided without their arguments, or the
    /// arguments to compare next (functions of one sign, arity and name).
    fn compare_outer(&self, a: Symbol, b: Symbol) -> Outer<'_> {
        if a == b {
            return Outer::Decided(Ordering::Equal);
        }
        let (ca, cb) = (a.class(), b.class());
        if ca != cb {
            return Outer::Decided(ca.cmp(&cb));
        }
        Outer::Decided(match (self.get(a), self.get(b)) {
            (SymbolRef::Int(x), SymbolRef::Int(y)) => x.cmp(&y),
            (SymbolRef::Str(x), SymbolRef::Str(y)) => self.str(x).cmp(self.str(y)),
            (
                SymbolRef::Fun {
                    name: na, args: aa, ..
                },
                SymbolRef::Fun {
                    name: nb, args: ab, ..
                },
            ) => match aa
                .len()
                .cmp(&ab.len())
                .then_with(|| self.str(na).cmp(self.str(nb)))
            {
                Ordering::Equal => return Outer::Args(aa, ab),
                o => o,
            },
            _ => Ordering::Equal,
        })
    }

    /// A `Display` adapter printing `s` as clingo does.
    pub fn display(&self, s: Symbol) -> DisplaySymbol<'_> {
        DisplaySymbol {
            table: self,
            symbol: s,
        }
    }

    /// `s` printed as clingo does.
    pub fn to_string(&self, s: Symbol) -> String {
        self.display(s).to_string()
    }

    /// Number of interned function symbols (for statistics).
    pub fn function_count(&self) -> usize {
        self.funs.len()
    }
}

/// Prints a symbol as clingo does (`f(a,"s",-3)`, `(1,)`, `-p(1)`, `#sup`).
pub struct DisplaySymbol<'a> {
    table: &'a SymbolTable,
    symbol: Symbol,
}

impl fmt::Display for DisplaySymbol<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_symbol(f, self.table, self.symbol)
    }
}

/// See [`SymbolTable::compare`].
enum Outer<'a> {
    Decided(Ordering),
    Args(&'a [Symbol], &'a [Symbol]),
}

/// What is left to print of a symbol: a symbol, or punctuation.
enum Piece {
    Symbol(Symbol),
    Text(&'static str),
}

/// Prints `s`. The pieces still to print are kept on an explicit stack (last piece
/// first), so a symbol nested arbitrarily deep needs no call stack.
fn write_symbol(f: &mut fmt::Formatter<'_>, t: &SymbolTable, s: Symbol) -> fmt::Result {
    let mut todo: SmallVec<[Piece; 16]> = SmallVec::new();
    todo.push(Piece::Symbol(s));
    while let Some(piece) = todo.pop() {
        let s = match piece {
            Piece::Text(text) => {
                f.write_str(text)?;
                continue;
            }
            Piece::Symbol(s) => s,
        };
        match t.get(s) {
            SymbolRef::Inf => f.write_str("#inf")?,
            SymbolRef::Sup => f.write_str("#sup")?,
            SymbolRef::Int(n) => write!(f, "{n}")?,
            SymbolRef::Str(id) => write_quoted(f, t.str(id))?,
            SymbolRef::Fun {
                name,
                args,
                negative,
            } => {
                if negative {
                    f.write_str("-")?;
                }
                let name = t.str(name);
                f.write_str(name)?;
                if args.is_empty() && !name.is_empty() {
                    continue;
                }
                f.write_str("(")?;
                // Pushed in reverse: `)`, the one-tuple's `,`, then the arguments from
                // the last to the first with a `,` before each but the first.
                todo.push(Piece::Text(")"));
                if name.is_empty() && args.len() == 1 {
                    todo.push(Piece::Text(","));
                }
                for (i, &a) in args.iter().enumerate().rev() {
                    todo.push(Piece::Symbol(a));
                    if i > 0 {
                        todo.push(Piece::Text(","));
                    }
                }
            }
        }
    }
    Ok(())
}

/// Writes `s` as a clingo string literal: quoted, with `\\`, `\"` and `\n` escaped.
pub fn write_quoted(f: &mut impl fmt::Write, s: &str) -> fmt::Result {
    f.write_char('"')?;
    for c in s.chars() {
        match c {
            '"' => f.write_str("\\\"")?,
            '\\' => f.write_str("\\\\")?,
            '\n' => f.write_str("\\n")?,
            c => f.write_char(c)?,
        }
    }
    f.write_char('"')
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ints_are_inline() {
        for n in [0, 1, -1, i32::MAX, i32::MIN, 42] {
            assert_eq!(Symbol::int(n).as_int(), Some(n));
        }
        assert_eq!(Symbol::INF.as_int(), None);
    }

    #[test]
    fn equal_structure_equal_handle() {
        let mut t = SymbolTable::new();
        let a = t.constant_str("a", false);
        let f1 = t.function_str("f", &[a, Symbol::int(1)], false);
        let f2 = t.function_str("f", &[a, Symbol::int(1)], false);
        assert_eq!(f1, f2);
        let nf = t.flip_sign(f1).unwrap();
        assert_ne!(nf, f1);
        assert_eq!(t.flip_sign(nf), Some(f1));
        assert_eq!(t.to_string(nf), "-f(a,1)");
    }

    #[test]
    fn printing_like_clingo() {
        let mut t = SymbolTable::new();
        let s = t.string("a\"b\\c\nd");
        assert_eq!(t.to_string(s), r#""a\"b\\c\nd""#);
        let one = Symbol::int(1);
        let t1 = t.tuple(&[one]);
        assert_eq!(t.to_string(t1), "(1,)");
        let t0 = t.tuple(&[]);
        assert_eq!(t.to_string(t0), "()");
        let nt0 = t.flip_sign(t0).unwrap();
        assert_eq!(t.to_string(nt0), "-()");
        let t2 = t.tuple(&[one, Symbol::int(2)]);
        let nt2 = t.flip_sign(t2).unwrap();
        assert_eq!(t.to_string(nt2), "-(1,2)");
        assert_eq!(t.to_string(Symbol::SUP), "#sup");
        assert_eq!(t.to_string(Symbol::int(-3)), "-3");
    }

    /// The order clingo 5.8.3's Python API gives for these symbols (sorted).
    #[test]
    fn order_matches_clingo() {
        let mut t = SymbolTable::new();
        let c = |t: &mut SymbolTable, n: &str| t.constant_str(n, false);
        let a = c(&mut t, "a");
        let b = c(&mut t, "b");
        let g = c(&mut t, "g");
        let one = Symbol::int(1);
        let two = Symbol::int(2);
        let m1 = Symbol::int(-1);
        let f1 = t.function_str("f", &[one], false);
        let expected = vec![
            Symbol::INF,
            Symbol::int(-3),
            one,
            t.tuple(&[]),
            a,
            c(&mut t, "aa"),
            b,
            c(&mut t, "ba"),
            t.constant_str("a", true),
            t.constant_str("b", true),
            t.string(""),
            t.string("a"),
            t.string("ab"),
            t.string("b"),
            t.tuple(&[one]),
            t.tuple(&[a]),
            t.function_str("b", &[one], false),
            t.function_str("f", &[Symbol::INF], false),
            t.function_str("f", &[m1], false),
            f1,
            t.function_str("f", &[a], false),
            t.function_str("f", &[g], false),
            {
                let sa = t.string("a");
                t.function_str("f", &[sa], false)
            },
            t.function_str("f", &[f1], false),
            t.function_str("f", &[Symbol::SUP], false),
            t.tuple(&[one, two]),
            t.tuple(&[two, one]),
            t.function_str("a", &[two, one], false),
            t.function_str("f", &[one, two], false),
            t.function_str("f", &[b, a], false),
            t.function_str("g", &[one, two, Symbol::int(3)], false),
            t.function_str("f", &[one], true),
            t.function_str("g", &[one], true),
            t.function_str("", &[one, two], true),
            t.function_str("f", &[one, two], true),
            t.function_str("g", &[one, two], true),
            Symbol::SUP,
        ];
        let mut sorted = expected.clone();
        sorted.reverse();
        sorted.sort_by(|&x, &y| t.compare(x, y));
        let show = |v: &[Symbol]| {
            v.iter()
                .map(|&s| t.to_string(s))
                .collect::<Vec<_>>()
                .join(" < ")
        };
        assert_eq!(show(&sorted), show(&expected));
    }

    /// A symbol 200,000 levels deep (a recursive rule can build one) is compared and
    /// printed on a test thread's small stack: neither walk uses the call stack.
    #[test]
    fn deep_symbols_need_no_call_stack() {
        let mut t = SymbolTable::new();
        let n = 200_000;
        let (mut x, mut y) = (t.constant_str("a", false), t.constant_str("b", false));
        for _ in 0..n {
            x = t.function_str("f", &[x, Symbol::int(1)], false);
            y = t.function_str("f", &[y, Symbol::int(1)], false);
        }
        assert_eq!(t.compare(x, y), Ordering::Less);
        assert_eq!(t.compare(y, x), Ordering::Greater);
        assert_eq!(t.compare(x, x), Ordering::Equal);
        let text = t.to_string(x);
        assert_eq!(text.len(), 2 * n + 1 + 3 * n);
        assert!(text.starts_with("f(f(f("));
        assert_eq!(&text[2 * n - 2..2 * n + 6], "f(a,1),1");
        assert!(text.ends_with(",1),1)"));
        let one = Symbol::int(1);
        let tuple = t.tuple(&[one]);
        assert_eq!(t.to_string(tuple), "(1,)");
    }
}
