//! The initial states of the trials: combinations of the specification's choices that
//! the domain allows.
//!
//! A combination takes one alternative of every choice (each alternative a set of
//! fluents, possibly empty); combination `i` reads `i` in the mixed radix of the
//! choices' sizes, the first choice the most significant digit, so enumeration order is
//! the order of the lists in the file. A combination is a state when the world accepts
//! it: its fluents, closed under the domain's state constraints, contradict none of them
//! (`World::new`). "All" enumerates every combination and keeps the states; "sample"
//! draws combinations uniformly with the trial's stream and rejects those that are not
//! states, which draws uniformly among the states.

use crate::domain::Knowledge;
use crate::error::{Error, WorldFailure};
use crate::rng::Rng;
use crate::scenario::Item;
use crate::terms;
use crate::world::World;
use aspire_base::{Diagnostic, Diagnostics};
use aspire_program::SymbolTable;
use std::collections::BTreeSet;

/// More combinations than this are not enumerated (nor sampled: the index would not be
/// drawn uniformly without a wider type, and no trial needs so many).
pub const MAX_COMBINATIONS: u64 = 1 << 40;

/// Draws for one sampled state before giving up.
const SAMPLE_TRIES: u32 = 100_000;

/// The choices with their fluents printed as the world prints them.
#[derive(Clone, Debug)]
pub struct Choices {
    alternatives: Vec<Vec<Vec<String>>>,
    count: u64,
}

impl Choices {
    /// Reads the choices; unknown fluents, negated fluents and too many combinations are
    /// errors at their place.
    pub fn new(
        choices: &[Vec<Vec<Item>>],
        knowledge: &Knowledge,
        diags: &mut Diagnostics,
    ) -> Choices {
        let mut symbols = SymbolTable::new();
        let mut alternatives = Vec::new();
        let mut count: u64 = 1;
        for choice in choices {
            let mut alts = Vec::new();
            for alt in choice {
                let mut fluents = Vec::new();
                for i in alt {
                    match terms::fluent_literal(i, &mut symbols) {
                        Ok((f, true)) => {
                            let f = symbols.to_string(f);
                            if knowledge.fluents.contains(&f) {
                                fluents.push(f);
                            } else {
                                diags.push(Diagnostic::error(
                                    i.span,
                                    format!("unknown fluent '{f}': not a physical inertial fluent of the domain"),
                                ));
                            }
                        }
                        Ok((_, false)) => diags.push(Diagnostic::error(
                            i.span,
                            "an initial state lists the fluents that hold: not a negated one",
                        )),
                        Err(e) => diags.push(Diagnostic::error(i.span, e.to_string())),
                    }
                }
                alts.push(fluents);
            }
            count = count.saturating_mul(alts.len() as u64);
            alternatives.push(alts);
        }
        if count > MAX_COMBINATIONS {
            let span = choices
                .iter()
                .flatten()
                .flatten()
                .next()
                .map(|i| i.span)
                .unwrap_or_default();
            diags.error(
                span,
                format!("the choices make more than {MAX_COMBINATIONS} combinations"),
            );
        }
        Choices {
            alternatives,
            count,
        }
    }

    /// The number of combinations.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// Combination `index`: its fluents, sorted.
    pub fn combination(&self, mut index: u64) -> Vec<String> {
        let mut digits = vec![0; self.alternatives.len()];
        for (d, alts) in digits.iter_mut().zip(&self.alternatives).rev() {
            let n = alts.len() as u64;
            *d = (index % n) as usize;
            index /= n;
        }
        let set: BTreeSet<String> = digits
            .iter()
            .zip(&self.alternatives)
            .flat_map(|(&d, alts)| alts[d].iter().cloned())
            .collect();
        set.into_iter().collect()
    }
}

/// The state of a combination (the world's closed state, printed), or `None` when the
/// domain forbids it.
pub fn state_of(knowledge: &Knowledge, fluents: Vec<String>) -> Result<Option<Vec<String>>, Error> {
    match World::new(knowledge, fluents) {
        Ok(w) => Ok(Some(w.state().iter().cloned().collect())),
        Err(Error::World(WorldFailure::InitialState)) => Ok(None),
        Err(e) => Err(e),
    }
}

/// Every state of the choices, in enumeration order.
pub fn all(choices: &Choices, knowledge: &Knowledge) -> Result<Vec<Vec<String>>, Error> {
    let mut out = Vec::new();
    for i in 0..choices.count() {
        if let Some(s) = state_of(knowledge, choices.combination(i))? {
            out.push(s);
        }
    }
    Ok(out)
}

/// A state drawn with `rng`; `None` if no state was found in many draws.
pub fn sample(
    choices: &Choices,
    knowledge: &Knowledge,
    rng: &mut Rng,
) -> Result<Option<Vec<String>>, Error> {
    for _ in 0..SAMPLE_TRIES {
        let i = rng.below(choices.count());
        if let Some(s) = state_of(knowledge, choices.combination(i))? {
            return Ok(Some(s));
        }
    }
    Ok(None)
}
