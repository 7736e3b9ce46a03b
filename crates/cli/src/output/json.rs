//! clingo's JSON output (`--outf=2`), written as the search goes.
//!
//! The writer is clasp's `JsonOutput` state machine: a stack of open objects and arrays
//! (`{` or `[`), and the separator owed before the next item (`""` right after an
//! opening, `",\n"` after an item). Keys are indented by two spaces per open level;
//! numbers of seconds print with three decimals, counts as integers, and the strings of
//! a model's `Value` go on one line separated by `", "`. Nothing is accumulated: each
//! witness is written when it is found, so `-n 0 --outf=2` runs in constant memory,
//! and an interrupted run still ends with a complete document (the caller closes it).

use std::io::{self, Write};

/// A JSON document under construction on `out`.
pub(crate) struct JsonWriter<W: Write> {
    out: W,
    /// The open objects (`{`) and arrays (`[`).
    stack: Vec<u8>,
    /// What goes before the next item.
    open: &'static str,
}

impl<W: Write> JsonWriter<W> {
    pub(crate) fn new(out: W) -> JsonWriter<W> {
        JsonWriter {
            out,
            stack: Vec::new(),
            open: "",
        }
    }

    pub(crate) fn inner(&mut self) -> &mut W {
        &mut self.out
    }

    /// The number of open objects and arrays.
    pub(crate) fn depth(&self) -> usize {
        self.stack.len()
    }

    /// Whether the innermost open item is an array below the call object (the
    /// witnesses of the current call).
    pub(crate) fn in_witnesses(&self) -> bool {
        self.stack.len() > 2 && self.stack.last() == Some(&b'[')
    }

    fn indent(&self) -> usize {
        self.stack.len() * 2
    }

    fn key(&mut self, k: Option<&str>) -> io::Result<()> {
        let pad = " ".repeat(self.indent());
        match k {
            Some(k) => write!(self.out, "{}{pad}\"{k}\": ", self.open),
            None => write!(self.out, "{}{pad}", self.open),
        }
    }

    /// Opens an object (`array == false`) or array under key `k`; `inline` starts the
    /// first item on the next line, indented (clasp's `startIndent`).
    pub(crate) fn push(&mut self, k: Option<&str>, array: bool, inline: bool) -> io::Result<()> {
        self.key(k)?;
        let c = if array { b'[' } else { b'{' };
        self.stack.push(c);
        writeln!(self.out, "{}", c as char)?;
        self.open = "";
        if inline {
            write!(self.out, "{}", " ".repeat(self.indent()))?;
        }
        Ok(())
    }

    /// Closes the innermost object or array.
    pub(crate) fn pop(&mut self) -> io::Result<()> {
        let c = self.stack.pop().unwrap_or(b'{');
        let close = if c == b'[' { ']' } else { '}' };
        write!(self.out, "\n{}{close}", " ".repeat(self.indent()))?;
        self.open = ",\n";
        Ok(())
    }

    /// Closes until `depth` items are open.
    pub(crate) fn pop_until(&mut self, depth: usize) -> io::Result<()> {
        while self.stack.len() > depth {
            self.pop()?;
        }
        Ok(())
    }

    pub(crate) fn string(&mut self, k: &str, v: &str) -> io::Result<()> {
        self.key(Some(k))?;
        write_string(&mut self.out, v, "")?;
        self.open = ",\n";
        Ok(())
    }

    pub(crate) fn uint(&mut self, k: &str, v: u64) -> io::Result<()> {
        self.key(Some(k))?;
        write!(self.out, "{v}")?;
        self.open = ",\n";
        Ok(())
    }

    /// A number of seconds (or any real), with three decimals.
    pub(crate) fn real(&mut self, k: &str, v: f64) -> io::Result<()> {
        self.key(Some(k))?;
        if v.is_nan() {
            write!(self.out, "null")?;
        } else {
            write!(self.out, "{v:.3}")?;
        }
        self.open = ",\n";
        Ok(())
    }

    /// An array of strings on one line (`"Input"`, a model's `"Value"`), separated by
    /// `sep`.
    pub(crate) fn strings<S: AsRef<str>>(
        &mut self,
        k: &str,
        items: impl IntoIterator<Item = S>,
        sep: &str,
    ) -> io::Result<()> {
        self.push(Some(k), true, true)?;
        let mut s = "";
        for item in items {
            write_string(&mut self.out, item.as_ref(), s)?;
            s = sep;
        }
        self.pop()
    }

    /// An array of integers on one line (`"Costs"`).
    pub(crate) fn ints(&mut self, k: &str, items: &[i64]) -> io::Result<()> {
        self.push(Some(k), true, true)?;
        let mut s = "";
        for v in items {
            write!(self.out, "{s}{v}")?;
            s = ", ";
        }
        self.pop()
    }
}

/// `"v"` with clasp's escapes (`\b \f \n \r \t \" \\`), after `sep`.
fn write_string(out: &mut impl Write, v: &str, sep: &str) -> io::Result<()> {
    let mut s = String::with_capacity(v.len() + 2);
    s.push_str(sep);
    s.push('"');
    for c in v.chars() {
        match c {
            '\u{8}' => s.push_str("\\b"),
            '\u{c}' => s.push_str("\\f"),
            '\n' => s.push_str("\\n"),
            '\r' => s.push_str("\\r"),
            '\t' => s.push_str("\\t"),
            '"' => s.push_str("\\\""),
            '\\' => s.push_str("\\\\"),
            c => s.push(c),
        }
    }
    s.push('"');
    out.write_all(s.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_is_clasps() {
        let mut w = JsonWriter::new(Vec::new());
        w.push(None, false, false).unwrap();
        w.string("Solver", "aspire").unwrap();
        w.strings("Input", ["a.lp", "b.lp"], ",").unwrap();
        w.push(Some("Call"), true, false).unwrap();
        w.push(None, false, false).unwrap();
        w.real("Start", 0.0).unwrap();
        w.push(Some("Witnesses"), true, false).unwrap();
        w.push(None, false, false).unwrap();
        w.real("Time", 0.5).unwrap();
        w.strings("Value", ["p(\"x\")", "q"], ", ").unwrap();
        w.ints("Costs", &[3, -1]).unwrap();
        w.pop_until(0).unwrap();
        let text = String::from_utf8(w.out).unwrap();
        let expected = r#"{
  "Solver": "aspire",
  "Input": [
    "a.lp","b.lp"
  ],
  "Call": [
    {
      "Start": 0.000,
      "Witnesses": [
        {
          "Time": 0.500,
          "Value": [
            "p(\"x\")", "q"
          ],
          "Costs": [
            3, -1
          ]
        }
      ]
    }
  ]
}"#;
        assert_eq!(text, expected);
        let parsed: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(parsed["Call"][0]["Witnesses"][0]["Costs"][1], -1);
    }
}
