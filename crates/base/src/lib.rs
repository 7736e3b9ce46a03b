//! Foundations shared by every aspire crate.
//!
//! Nothing here knows about answer set programming. The crate offers five small tools:
//! - [`idx`]: `u32` newtype indices made by one macro, and [`IndexVec`], a vector indexed
//!   by them, so that no bare `usize` crosses a module boundary;
//! - [`intern`]: an insertion-ordered interner (a `Vec` plus a hash map), so that ids are
//!   dense and iteration is deterministic;
//! - [`span`]: source files, byte spans and line/column lookup;
//! - [`decode`]: input bytes to source text, with a located error for invalid UTF-8;
//! - [`diag`]: diagnostics rendered in clingo's `file:line:col-col: error: message` shape.
//!
//! It also fixes the hash map type used across the workspace ([`HashMap`], [`HashSet`]),
//! so the hasher choice lives in one place. Hash maps are never iterated to produce
//! output: their order is unspecified.

pub mod decode;
pub mod diag;
pub mod idx;
pub mod intern;
pub mod span;

pub use decode::{InvalidUtf8, MAX_SOURCE_BYTES, decode_utf8};
pub use diag::{Diagnostic, Diagnostics, Severity};
pub use idx::{Idx, IndexVec};
pub use intern::{Interner, StrId, Strings};
pub use span::{FileId, SourceFile, SourceMap, Span};

/// The hash map used across aspire (hashbrown with its default hasher).
///
/// Its iteration order is unspecified: never iterate it to produce output.
pub type HashMap<K, V> = hashbrown::HashMap<K, V>;
/// The hash set used across aspire; see [`HashMap`].
pub type HashSet<K> = hashbrown::HashSet<K>;
/// The hash map entry API, re-exported so callers need not name hashbrown.
pub use hashbrown::hash_map;
