//! A program part to ground: a `#program` name with the values of its parameters.
//!
//! Statements before the first `#program` belong to `base`; `#program step(t).` starts
//! the part `step` with one parameter, which a ground call instantiates with values
//! (`step(3)`). See [`crate::grounder::instances`] for several values at once.

use aspire_base::StrId;
use aspire_program::{Symbol, SymbolTable};

/// A program part to ground: `base`, or `step(3)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Part {
    /// The part's name.
    pub name: StrId,
    /// The values of its parameters.
    pub args: Vec<Symbol>,
}

impl Part {
    /// The part `base` (the statements before any `#program`).
    pub fn base(symbols: &mut SymbolTable) -> Part {
        Part {
            name: symbols.strings_mut().intern("base"),
            args: Vec::new(),
        }
    }
}
