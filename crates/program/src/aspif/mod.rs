//! aspif, version 1: the ground program format between gringo and clasp.
//!
//! aspif ("ASP intermediate format", Kaminski, Romero, Schaub, Wanko, "How to build your
//! own ASP-based system?!", TPLP 2023, appendix; potassco's `aspif.md`) is line based.
//! The first line is `asp 1 0 0` followed by optional tags (`incremental` is the only
//! one); then come statements, one per line, each a list of integers separated by
//! spaces (the output statement also carries a length-prefixed string); `0` ends a step.
//! Without the `incremental` tag there is exactly one step; with it, any number.
//!
//! | statement | form | here |
//! |---|---|---|
//! | rule | `1 H m a1..am B body` with `H` 0 = disjunction, 1 = choice; normal body `0 n l1..ln`, weight body `1 k n l1 w1..ln wn` | [`Rule`](crate::Rule) |
//! | minimize | `2 p n l1 w1..ln wn` | [`Minimize`](crate::Minimize) |
//! | project | `3 n a1..an` | [`GroundProgram::projections`](crate::GroundProgram::projections) |
//! | output | `4 m s n l1..ln` (`s` is `m` bytes) | [`Output`](crate::Output), parsed by [`SymbolTable::parse`](crate::SymbolTable::parse) |
//! | external | `5 a v` with `v` 0 free, 1 true, 2 false, 3 release | [`External`](crate::External) |
//! | assume | `6 n l1..ln` | [`GroundProgram::assumptions`](crate::GroundProgram::assumptions) |
//! | heuristic | `7 t a k p n l1..ln` with `t` 0 level, 1 sign, 2 factor, 3 init, 4 true, 5 false | [`Heuristic`](crate::Heuristic) |
//! | edge | `8 u v n l1..ln` | [`Edge`](crate::Edge) |
//! | theory | `9 …` | rejected with an error (theory atoms are out of scope) |
//! | comment | `10 …` | skipped by the reader, never written |
//!
//! The [`read`] side never panics on any input: every problem is an [`AspifError`] with
//! the line and column where it was found and what was expected there. It is a little
//! more liberal than the format in two harmless ways: any run of spaces or tabs separates
//! tokens, and a line may end in `\r\n`. Weight-0 literals of weight bodies (which clasp
//! accepts) are dropped, because [`GroundProgram`](crate::GroundProgram) keeps weights positive. Atom names:
//! an output statement `4 m s 1 a` whose condition is the single positive literal `a`
//! and whose symbol is a constant or function names atom `a` (this is how clasp prints
//! models); the first such name of an atom goes into [`GroundProgram::atom_names`](crate::GroundProgram::atom_names).
//!
//! Atoms need not be dense in aspif; an input whose largest atom is above 2^20 and
//! that leaves some smaller atom out has its atoms renumbered by rank (`dense.rs`), so
//! that a 30-byte file naming atom 2147483647 does not make the solver allocate for two
//! billion atoms.
//!
//! The [`write`] side writes exactly the statements of each [`GroundProgram`](crate::GroundProgram) (atom names
//! are not a statement: only the output table is written), in the order rules,
//! minimize, project, output, external, assume, heuristic, edge, then `0`.
//!
//! Both directions are cross-checked against clingo 5.8 (`--mode=gringo` output read
//! here, our output read by `--mode=clasp`) in `tests/aspif_clingo.rs`.

mod dense;
mod read;
mod write;

pub use read::{Aspif, AspifError, read, read_str};
pub use write::{AspifWriter, to_string, write};

#[cfg(test)]
mod tests;
