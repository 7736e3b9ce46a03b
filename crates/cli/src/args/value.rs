//! Option values read as clasp reads them (libpotassco's `string_convert` and clasp's
//! `ArgString`).
//!
//! A value is a comma-separated list of tokens read left to right: [`Tokens::uint`],
//! [`Tokens::int`], [`Tokens::float`], [`Tokens::word`] take one token each and fail on a
//! malformed one, and the `opt_…` forms take a token only if one is left. After the last
//! read, [`Tokens::done`] fails if anything is left over, so `--heuristic=Vsids,92,5` is
//! an invalid value as in clingo. The conversions follow libpotassco exactly, because a
//! script's value must mean the same here and there:
//!
//! - unsigned numbers are decimal, `0x` hexadecimal or `0` octal, and `-1`, `umax` and
//!   `imax` stand for the largest value (`--eq=-1`);
//! - booleans are `1`, `0`, `yes`, `no`, `on`, `off`, `true`, `false`; an *off* value is
//!   a whole value that reads as false (`--restarts=no`, `--sat-prepro=0`);
//! - keywords match case-insensitively (`--heuristic=vsids`, `--configuration=TWEETY`).
//!
//! A failed read is `None`; the caller turns it into clingo's "invalid value" error,
//! which names the whole value and the option.

/// The tokens of one option value.
#[derive(Clone, Debug)]
pub(crate) struct Tokens<'a> {
    rest: &'a str,
    first: bool,
}

impl<'a> Tokens<'a> {
    pub(crate) fn new(value: &'a str) -> Tokens<'a> {
        Tokens {
            rest: value,
            first: true,
        }
    }

    /// Whether every token was read.
    pub(crate) fn is_empty(&self) -> bool {
        self.rest.is_empty()
    }

    /// The text of the next token, without consuming it.
    fn next_text(&self) -> &'a str {
        let s = if self.first {
            self.rest
        } else {
            self.rest.strip_prefix(',').unwrap_or(self.rest)
        };
        s.split(',').next().unwrap_or("")
    }

    /// The first character of the next token (clasp's `peek`).
    pub(crate) fn peek(&self) -> Option<char> {
        self.next_text().chars().next()
    }

    fn advance(&mut self, len: usize) {
        let skip = usize::from(!self.first && self.rest.starts_with(','));
        self.rest = &self.rest[skip + len..];
        self.first = false;
    }

    /// Reads a token with `f`, which returns the value and the number of bytes used; a
    /// token must be used up to the next comma.
    fn read<T>(&mut self, f: impl FnOnce(&'a str) -> Option<(T, usize)>) -> Option<T> {
        if !self.first && !self.rest.starts_with(',') {
            return None;
        }
        let skip = usize::from(!self.first);
        let text = &self.rest[skip..];
        let (v, used) = f(text)?;
        let after = &text[used..];
        if !(after.is_empty() || after.starts_with(',')) {
            return None;
        }
        self.advance(used);
        Some(v)
    }

    /// An unsigned number (see the module doc).
    pub(crate) fn uint(&mut self) -> Option<u64> {
        self.read(|t| uint_prefix(t, u32::MAX as u64))
    }

    /// An unsigned number if a token is left.
    pub(crate) fn opt_uint(&mut self) -> Option<Option<u64>> {
        if self.is_empty() {
            Some(None)
        } else {
            self.uint().map(Some)
        }
    }

    /// A signed 64-bit number (decimal, `0x`, octal; `imax`, `imin`).
    pub(crate) fn int(&mut self) -> Option<i64> {
        self.read(int_prefix)
    }

    /// A floating-point number (C's `strtod`: `0.5`, `1e-1`, `.5`).
    pub(crate) fn float(&mut self) -> Option<f64> {
        self.read(float_prefix)
    }

    /// One of `keys` (case-insensitive), as its index.
    pub(crate) fn word(&mut self, keys: &[&str]) -> Option<usize> {
        self.read(|t| {
            let len = t.find(',').unwrap_or(t.len());
            let w = &t[..len];
            keys.iter()
                .position(|k| k.eq_ignore_ascii_case(w))
                .map(|i| (i, len))
        })
    }

    /// One of `keys` if a token is left.
    pub(crate) fn opt_word(&mut self, keys: &[&str]) -> Option<Option<usize>> {
        if self.is_empty() {
            Some(None)
        } else {
            self.word(keys).map(Some)
        }
    }

    /// A boolean (see the module doc).
    pub(crate) fn boolean(&mut self) -> Option<bool> {
        self.read(bool_prefix)
    }

    /// Succeeds if every token was read.
    pub(crate) fn done(&self) -> Option<()> {
        self.is_empty().then_some(())
    }
}

/// Whether the whole `value` reads as false (`0`, `no`, `off`, `false`).
pub(crate) fn is_off(value: &str) -> bool {
    matches!(bool_prefix(value), Some((false, n)) if n == value.len())
}

/// A boolean at the start of `t` and its length (libpotassco's prefix rule: `1`, `0`,
/// `no`, `on`, `yes`, `off`, `true`, `false`).
fn bool_prefix(t: &str) -> Option<(bool, usize)> {
    for (word, v) in [
        ("1", true),
        ("0", false),
        ("no", false),
        ("on", true),
        ("yes", true),
        ("off", false),
        ("true", true),
        ("false", false),
    ] {
        if t.starts_with(word) {
            return Some((v, word.len()));
        }
    }
    None
}

/// The length of the digits of `t` in `radix`.
fn digits(t: &str, radix: u32) -> usize {
    t.bytes()
        .take_while(|b| (*b as char).is_digit(radix))
        .count()
}

/// An unsigned number at the start of `t` (at most `max`) and its length.
pub(crate) fn uint_prefix(t: &str, max: u64) -> Option<(u64, usize)> {
    for (word, v) in [("umax", max), ("imax", max >> 1), ("-1", max)] {
        if t.starts_with(word) {
            return Some((v, word.len()));
        }
    }
    let (radix, skip) = radix_of(t);
    let n = digits(&t[skip..], radix);
    if n == 0 {
        // "0" alone (or "0x" without digits) reads as zero, as strtoull does.
        return t.starts_with('0').then_some((0, 1));
    }
    let v = u64::from_str_radix(&t[skip..skip + n], radix).ok()?;
    (v <= max).then_some((v, skip + n))
}

fn radix_of(t: &str) -> (u32, usize) {
    let b = t.as_bytes();
    if b.len() > 2
        && b[0] == b'0'
        && (b[1] == b'x' || b[1] == b'X')
        && (b[2] as char).is_ascii_hexdigit()
    {
        (16, 2)
    } else if b.len() > 1 && b[0] == b'0' && (b'0'..=b'7').contains(&b[1]) {
        (8, 1)
    } else {
        (10, 0)
    }
}

/// A signed number at the start of `t` and its length.
pub(crate) fn int_prefix(t: &str) -> Option<(i64, usize)> {
    if let Some(r) = t.strip_prefix("imax") {
        return Some((i64::MAX, t.len() - r.len()));
    }
    if let Some(r) = t.strip_prefix("imin") {
        return Some((i64::MIN, t.len() - r.len()));
    }
    let (neg, sign) = match t.as_bytes().first() {
        Some(b'-') => (true, 1),
        Some(b'+') => (false, 1),
        _ => (false, 0),
    };
    let body = &t[sign..];
    let (radix, skip) = radix_of(body);
    let n = digits(&body[skip..], radix);
    if n == 0 {
        return body.starts_with('0').then_some((0, sign + 1));
    }
    let text = &body[skip..skip + n];
    let v = i128::from_str_radix(text, radix).ok()?;
    let v = if neg { -v } else { v };
    i64::try_from(v).ok().map(|v| (v, sign + skip + n))
}

/// A floating-point number at the start of `t` and its length (`strtod`'s decimal form).
pub(crate) fn float_prefix(t: &str) -> Option<(f64, usize)> {
    let b = t.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let int_digits = digits(&t[i..], 10);
    i += int_digits;
    let mut frac_digits = 0;
    if i < b.len() && b[i] == b'.' {
        frac_digits = digits(&t[i + 1..], 10);
        i += 1 + frac_digits;
    }
    if int_digits + frac_digits == 0 {
        return None;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        let e = digits(&t[j..], 10);
        if e > 0 {
            i = j + e;
        }
    }
    t[..i].parse().ok().map(|v| (v, i))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_as_libpotassco_reads_them() {
        assert_eq!(uint_prefix("92", 1000), Some((92, 2)));
        assert_eq!(uint_prefix("0x10", 1000), Some((16, 4)));
        assert_eq!(uint_prefix("010", 1000), Some((8, 3)));
        assert_eq!(uint_prefix("-1", 1000), Some((1000, 2)));
        assert_eq!(uint_prefix("umax", 7), Some((7, 4)));
        assert_eq!(uint_prefix("-2", 1000), None);
        assert_eq!(uint_prefix("x", 1000), None);
        assert_eq!(int_prefix("-12,"), Some((-12, 3)));
        assert_eq!(float_prefix("1e-1"), Some((0.1, 4)));
        assert_eq!(float_prefix(".5x"), Some((0.5, 2)));
        assert_eq!(float_prefix("x"), None);
    }

    #[test]
    fn tokens_are_read_in_order_and_must_all_be_used() {
        let mut t = Tokens::new("Vsids,92");
        assert_eq!(t.word(&["berkmin", "vsids"]), Some(1));
        assert_eq!(t.opt_uint(), Some(Some(92)));
        assert_eq!(t.done(), Some(()));
        let mut t = Tokens::new("Vsids,92,5");
        t.word(&["vsids"]);
        t.opt_uint();
        assert_eq!(t.done(), None);
        assert_eq!(Tokens::new("0.5x").float(), None);
        assert_eq!(Tokens::new("L,100").peek(), Some('L'));
        assert!(is_off("no") && is_off("0") && !is_off("nox") && !is_off("yes"));
    }
}
