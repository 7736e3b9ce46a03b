//! The command-line grammar of libpotassco's `ProgramOptions`, over any option table.
//!
//! Parsing has clingo's two phases, and so its order of errors:
//!
//! 1. *Reading*: each argument is classified and looked up. `--name[=value]` matches an
//!    option by its full name or by a unique prefix (an ambiguous prefix lists its
//!    candidates in name order); `--no-name` is the off value of a negatable option
//!    (only when the plain lookup finds nothing). An option with a required value takes
//!    `=value` or, when that is empty, the next argument, whatever it looks like; one
//!    with an implicit value takes only `=value`; a flag takes none. Short options
//!    (`-n 3`, `-n3`, `-q1`, `-vq`) match exactly: a required value is the rest of the
//!    argument or the next one, an implicit value the rest, and flags can be grouped.
//!    `--` ends the command line (what follows is not read, as in clingo); `-` and every
//!    argument not starting with `-` are positional, given to the table's positional
//!    rule. Unknown and ambiguous options and syntax errors are reported here, before
//!    any value is looked at.
//! 2. *Applying*: the values are applied in command-line order; the first invalid value
//!    or second occurrence of a non-composing option is the error.

use super::{ArgError, Bad};

/// How an option takes its value.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// No value (`--text`); negatable flags take `--no-name`.
    Flag,
    /// A required value (`--models=3`, `--models 3`, `-n3`, `-n 3`).
    Required,
    /// An optional value, attached only (`--stats`, `--stats=2`, `-s2`); the given text
    /// is used when it is absent.
    Implicit(&'static str),
}

/// One option of a table.
#[derive(Debug)]
pub(crate) struct Spec<T: 'static> {
    /// The long name (`models`).
    pub name: &'static str,
    /// The short alias (`n`).
    pub alias: Option<char>,
    /// How it takes its value.
    pub kind: Kind,
    /// Whether `--no-name` gives the off value.
    pub negatable: bool,
    /// Whether it may occur more than once (`--const`, `--warn`).
    pub composing: bool,
    /// The name under which a second occurrence is reported (`number` is `models`).
    pub key: &'static str,
    /// What the option does with a value; flags get `"1"` or, negated, `"no"`.
    pub apply: fn(&mut T, &str) -> Result<(), Bad>,
    /// How aspire supports it.
    pub support: Support,
    /// The help level that shows it (0: `--help`, 1: `--help=2`, 2: `--help=3`, 3: never).
    pub level: u8,
    /// The help group it is listed in.
    pub group: &'static str,
    /// The name of its value in the help (`<n>`).
    pub arg: &'static str,
    /// Its description in the help (lines after the first are indented by the caller).
    pub help: &'static str,
}

/// How aspire supports an option of clingo's.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Support {
    /// It means what it means in clingo.
    Same,
    /// It is mapped onto aspire's closest setting (its help says how).
    Mapped,
    /// Only its off value is accepted (aspire's behaviour anyway); others are refused.
    OffOnly,
    /// Refused: aspire has nothing that means the same.
    Refused,
    /// An option of aspire's own.
    Ours,
}

impl<T> Spec<T> {
    /// An option, the same as clingo's, not shown in the help until [`Spec::help`].
    pub(crate) const fn new(
        name: &'static str,
        alias: Option<char>,
        kind: Kind,
        apply: fn(&mut T, &str) -> Result<(), Bad>,
    ) -> Spec<T> {
        Spec {
            name,
            alias,
            kind,
            negatable: false,
            composing: false,
            key: name,
            apply,
            support: Support::Same,
            level: 3,
            group: "",
            arg: "",
            help: "",
        }
    }

    /// Takes `--no-name`.
    pub(crate) const fn neg(self) -> Spec<T> {
        Spec {
            negatable: true,
            ..self
        }
    }

    /// May be given several times.
    pub(crate) const fn many(self) -> Spec<T> {
        Spec {
            composing: true,
            ..self
        }
    }

    /// Shares its occurrences with option `key`.
    pub(crate) const fn key(self, key: &'static str) -> Spec<T> {
        Spec { key, ..self }
    }

    /// Supported as `support`.
    pub(crate) const fn support(self, support: Support) -> Spec<T> {
        Spec { support, ..self }
    }

    /// Listed in the help at `level` in `group`, with value `arg` and text `help`.
    pub(crate) const fn help(
        self,
        level: u8,
        group: &'static str,
        arg: &'static str,
        help: &'static str,
    ) -> Spec<T> {
        Spec {
            level,
            group,
            arg,
            help,
            ..self
        }
    }
}

/// An option table and its positional rule.
pub(crate) struct Table<T: 'static> {
    /// The context named in errors (`<aspire>`).
    pub context: &'static str,
    /// The options.
    pub options: &'static [Spec<T>],
    /// The option a positional argument is the value of (`number` or `file`).
    pub positional: fn(&str) -> &'static str,
}

/// What phase 1 read: an option and its value.
struct Occurrence<T: 'static> {
    spec: &'static Spec<T>,
    value: String,
}

impl<T> Table<T> {
    fn unknown(&self, key: &str) -> ArgError {
        ArgError::Context {
            context: self.context,
            message: format!("unknown option: '{key}'"),
        }
    }

    /// The options whose name is `key` or, failing that, starts with `key`.
    fn lookup(&self, key: &str) -> Result<&'static Spec<T>, ArgError> {
        if let Some(s) = self.options.iter().find(|s| s.name == key) {
            return Ok(s);
        }
        let mut found: Vec<&'static Spec<T>> = self
            .options
            .iter()
            .filter(|s| s.name.starts_with(key))
            .collect();
        match found.len() {
            0 => Err(self.unknown(key)),
            1 => Ok(found[0]),
            _ => {
                found.sort_by_key(|s| s.name);
                let mut message = format!("ambiguous option: '{key}' could be:\n");
                for s in found {
                    message.push_str("  ");
                    message.push_str(s.name);
                    message.push('\n');
                }
                Err(ArgError::Context {
                    context: self.context,
                    message,
                })
            }
        }
    }

    fn by_alias(&self, c: char) -> Result<&'static Spec<T>, ArgError> {
        self.options
            .iter()
            .find(|s| s.alias == Some(c))
            .ok_or_else(|| self.unknown(&format!("-{c}")))
    }

    /// Parses `argv` (without the program name) into `out`.
    pub(crate) fn parse(&self, argv: &[String], out: &mut T) -> Result<(), ArgError> {
        let occurrences = self.read(argv)?;
        let mut seen: Vec<&'static str> = Vec::new();
        for o in occurrences {
            if !o.spec.composing {
                if seen.contains(&o.spec.key) {
                    return Err(ArgError::Context {
                        context: self.context,
                        message: format!("multiple occurrences: '{}'", o.spec.key),
                    });
                }
                seen.push(o.spec.key);
            }
            (o.spec.apply)(out, &o.value).map_err(|bad| match bad {
                Bad::Invalid => ArgError::Context {
                    context: self.context,
                    message: format!("'{}' invalid value for: '{}'", o.value, o.spec.key),
                },
                Bad::Refused(why) => ArgError::Refused {
                    option: o.spec.name,
                    value: o.value.clone(),
                    why,
                },
                Bad::Message(m) => ArgError::Plain(m),
            })?;
        }
        Ok(())
    }

    /// Phase 1: looks every argument up.
    fn read(&self, argv: &[String]) -> Result<Vec<Occurrence<T>>, ArgError> {
        let mut out = Vec::new();
        let mut i = 0;
        while i < argv.len() {
            let arg = &argv[i];
            i += 1;
            if arg == "--" {
                break;
            }
            if let Some(long) = arg.strip_prefix("--") {
                let (name, value) = match long.split_once('=') {
                    Some((n, v)) => (n, v.to_string()),
                    None => (long, String::new()),
                };
                // `--no-name`: the off value of a negatable option, if the plain lookup
                // finds nothing (so `--no-lookback` is itself).
                let negated = match long.strip_prefix("no-") {
                    Some(rest) if value.is_empty() => {
                        self.lookup(rest).ok().filter(|s| s.negatable)
                    }
                    _ => None,
                };
                let spec = match self.lookup(name) {
                    Ok(s) => s,
                    Err(e) => match (negated, &e) {
                        (Some(s), ArgError::Context { message, .. })
                            if message.starts_with("unknown") =>
                        {
                            out.push(Occurrence {
                                spec: s,
                                value: "no".to_string(),
                            });
                            continue;
                        }
                        _ => return Err(e),
                    },
                };
                let value = match spec.kind {
                    Kind::Required if value.is_empty() => match argv.get(i) {
                        Some(v) => {
                            i += 1;
                            v.clone()
                        }
                        None => {
                            return Err(ArgError::Syntax(format!("'{name}' requires a value!")));
                        }
                    },
                    Kind::Flag if !value.is_empty() => {
                        return Err(ArgError::Syntax(format!("'{name}' does not take a value!")));
                    }
                    Kind::Flag => "1".to_string(),
                    Kind::Implicit(implicit) if value.is_empty() => implicit.to_string(),
                    _ => value,
                };
                out.push(Occurrence { spec, value });
            } else if arg.len() > 1 && arg.starts_with('-') {
                let mut rest = &arg[1..];
                while let Some(c) = rest.chars().next() {
                    let spec = self.by_alias(c)?;
                    let after = &rest[c.len_utf8()..];
                    match spec.kind {
                        Kind::Flag => {
                            out.push(Occurrence {
                                spec,
                                value: "1".to_string(),
                            });
                            rest = after;
                        }
                        Kind::Implicit(implicit) => {
                            let value = if after.is_empty() { implicit } else { after };
                            out.push(Occurrence {
                                spec,
                                value: value.to_string(),
                            });
                            break;
                        }
                        Kind::Required => {
                            let value = if !after.is_empty() {
                                after.to_string()
                            } else if let Some(v) = argv.get(i) {
                                i += 1;
                                v.clone()
                            } else {
                                return Err(ArgError::Syntax(format!("'{c}' requires a value!")));
                            };
                            out.push(Occurrence { spec, value });
                            break;
                        }
                    }
                }
            } else {
                let spec = self.lookup((self.positional)(arg))?;
                out.push(Occurrence {
                    spec,
                    value: arg.clone(),
                });
            }
        }
        Ok(out)
    }
}
