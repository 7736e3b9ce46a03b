//! Forgetting: the history of a goal that has ended folded into the agent's beliefs,
//! so that a robot serving a stream of goals reasons over a bounded history.
//!
//! The AIA agent reasons at every step over its whole history: the grounding, the
//! solver and the diagnosis grow with the run. A run that serves many goals
//! ([`crate::control_loop`], `[[request]]` items with `goal`) is a sequence of
//! *episodes*, one per goal: an [`Episode`] has its own history, its own reasoner and
//! its own step counter (step 0 of an episode is the controller's `select(my_goal)`),
//! and the trace keeps absolute step numbers (`offset` + the episode's step).
//!
//! An episode ends with `finish`: the goal was reached, abandoned, or found futile (the
//! Theory of Intentions' rules 46 and 60), or the agent had no consistent intention.
//! At that step the past can no longer change the agent's decisions: no activity of
//! the goal is in progress, nothing the controller asked for is pending, and every
//! observation so far is explained (the finish step's decision is an answer set of the
//! whole history, its diagnosis included). The next episode starts from the beliefs of
//! that decision: the robot senses at the new step 0, and is told every other physical
//! inertial fluent with the value it believed (`obs(F, B, 0)`, true or false, the way
//! the batch trials tell a controller its initial state). docs/al.md, "Forgetting",
//! says exactly when this is sound and what it gives up: chiefly, a later diagnosis
//! can no longer blame an exogenous action before the fold, it blames one after it.
//!
//! A sensed value wins over a belief: an exogenous event concurrent with the finish
//! step changes the world before the fold, and what the robot sees of it is a fact of
//! the new step 0, not a contradiction. When the finish step had no answer set, the
//! beliefs folded are those of the episode's last decision that had one.

use crate::domain::Knowledge;
use crate::history::History;
use crate::reasoner::Reasoner;
use aspire_program::Symbol;
use std::collections::BTreeSet;

/// One goal's share of a run: its history, reasoner and step counter.
pub struct Episode<'k> {
    /// The mind compiled for the episode's goal.
    pub knowledge: &'k Knowledge,
    /// The episode's reasoner (a fresh one per episode: nothing of an earlier goal's
    /// grounding is kept).
    pub reasoner: Box<dyn Reasoner>,
    /// The episode's history, from its step 0.
    pub history: History,
    /// The absolute step of the episode's step 0.
    pub offset: u32,
    /// The goal's index among the run's goals (`Trace::goals`).
    pub goal: usize,
    /// The beliefs of the episode's last decision that had an answer set, printed.
    pub beliefs: Vec<String>,
    /// `finish` and `my_goal`, interned in the episode's history.
    pub finish: Symbol,
    /// See `finish`.
    pub my_goal: Symbol,
}

impl<'k> Episode<'k> {
    /// An episode with an empty history whose step 0 is the absolute step `offset`.
    pub fn new(
        knowledge: &'k Knowledge,
        reasoner: Box<dyn Reasoner>,
        offset: u32,
        goal: usize,
    ) -> Episode<'k> {
        let mut history = History::default();
        let finish = history.symbols_mut().parse("finish").expect("a term");
        let my_goal = history.symbols_mut().parse("my_goal").expect("a term");
        Episode {
            knowledge,
            reasoner,
            history,
            offset,
            goal,
            beliefs: Vec::new(),
            finish,
            my_goal,
        }
    }

    /// The episode's step of absolute step `k`.
    pub fn step_of(&self, k: u32) -> u32 {
        k - self.offset
    }
}

/// Tells the history of a new episode, at its step 0, the folded `beliefs` (the true
/// physical fluents; every other fluent of `fluents` false), except the fluents observed
/// at step 0 already (a sensed value wins).
pub fn tell_beliefs(history: &mut History, fluents: &BTreeSet<String>, beliefs: &[String]) {
    let seen: BTreeSet<String> = history
        .observed_at(0)
        .into_iter()
        .map(|(f, _)| history.text(f))
        .collect();
    let believed: BTreeSet<&str> = beliefs.iter().map(String::as_str).collect();
    for f in fluents {
        if seen.contains(f) {
            continue;
        }
        let s = history
            .symbols_mut()
            .parse(f)
            .expect("a fluent prints as a term");
        history.observe(s, believed.contains(f.as_str()), 0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sensed_value_wins_over_a_belief() {
        let mut h = History::default();
        let door = h.symbols_mut().parse("locked(library)").expect("a term");
        h.observe(door, false, 0);
        let fluents: BTreeSet<String> = ["locked(library)", "loc(rob1,office)"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        tell_beliefs(
            &mut h,
            &fluents,
            &[
                "locked(library)".to_string(),
                "loc(rob1,office)".to_string(),
            ],
        );
        let told: Vec<(String, bool)> = h
            .observed_at(0)
            .into_iter()
            .map(|(f, v)| (h.text(f), v))
            .collect();
        assert_eq!(
            told,
            [
                ("locked(library)".to_string(), false),
                ("loc(rob1,office)".to_string(), true)
            ]
        );
    }
}
