//! Shared by the `ground` and `solve` fuzz targets: reading choices from the fuzz input,
//! and the judge that compares a native run with the witnesses of `aspire-verify`.
//!
//! Structured fuzzing: instead of handing libFuzzer's bytes to a parser (which would
//! reject almost all of them), each target *builds* a valid program by reading its
//! decisions from the bytes ([`Bytes`]), so every input is a program and libFuzzer's
//! coverage feedback steers the mutation of decisions. After the input is used up every
//! decision reads 0, so a short input is a small program.
//!
//! The generators keep no known bug out: every program they can build is judged.
#![allow(dead_code)]

use aspire_program::{Atom, GroundProgram};
use aspire_verify::outcome::AnswerSet;
use aspire_verify::{Checker, brute};

/// The decisions of one fuzz input.
pub struct Bytes<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8]) -> Bytes<'a> {
        Bytes { data, pos: 0 }
    }

    /// The next byte (0 once the input is used up).
    pub fn byte(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        b
    }

    /// Whether the input still has bytes.
    pub fn more(&self) -> bool {
        self.pos < self.data.len()
    }

    /// A number in `0..n` (`n ≥ 1`).
    pub fn below(&mut self, n: u32) -> u32 {
        u32::from(self.byte()) % n.max(1)
    }

    /// A number in `lo..=hi`.
    pub fn range(&mut self, lo: i64, hi: i64) -> i64 {
        lo + i64::from(self.byte()) % (hi - lo + 1)
    }

    /// One of `items`.
    pub fn pick<'b, T>(&mut self, items: &'b [T]) -> &'b T {
        &items[self.below(items.len() as u32) as usize]
    }

    /// True with chance `1/n`.
    pub fn one_in(&mut self, n: u32) -> bool {
        self.below(n) == 0
    }
}

/// Checks the reported models of `p`: each is an answer set (the checker's reason in the
/// panic message otherwise), none is reported twice (unless `repeats`: `optN` reports
/// the first optimal model again), and, when `p` is small enough for the brute force,
/// they are exactly its answer sets (`complete` says whether the enumeration was meant
/// to be exhaustive).
pub fn judge_models(
    p: &GroundProgram,
    models: &[Vec<Atom>],
    complete: bool,
    repeats: bool,
    what: &str,
) {
    let checker = Checker::new(p);
    for m in models {
        if let Err(why) = checker.check(m) {
            panic!("{what}: reported {m:?} is not an answer set: {why}");
        }
    }
    let mut sorted: Vec<AnswerSet> = models.to_vec();
    sorted.iter_mut().for_each(|m| m.sort_unstable());
    sorted.sort();
    if !repeats && let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
        panic!("{what}: {:?} is reported twice", w[0]);
    }
    if complete && let Ok(expected) = brute::enumerate(p, &aspire_verify::Config::default()) {
        assert_eq!(
            sorted,
            expected,
            "{what}: {} answer sets reported, brute force has {}",
            sorted.len(),
            expected.len()
        );
    }
}
