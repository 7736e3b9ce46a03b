//! Stopping a ground call early: a deadline and an interrupt flag, checked cheaply.
//!
//! Grounding can take longer than any limit a user sets (`q(X,Y,Z) :- p(X), p(Y),
//! p(Z).` over 2,000 atoms has 8·10⁹ instances), so the caller may hand the grounder a
//! [`Stop`]: a deadline (`--time-limit`) and a flag that another thread sets (Ctrl-C).
//! Reading the clock for every instance would cost more than some instances do, so the
//! join loops *tick* a [`Watch`] once per candidate atom or interval value, and only
//! every [`CHECK_EVERY`] ticks does it read the clock and the flag. Once it has seen
//! a reason to stop it answers `true` to every later tick, so each loop of the nested
//! join returns at once and the call unwinds to [`crate::Grounder::ground`], which
//! reports [`Stopped`].
//!
//! Invariant: a ground call that stops leaves the grounder's domains and atom numbers
//! part-way; the caller reports the interruption and grounds nothing more with it.

use std::cell::Cell;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// How many ticks pass between two looks at the clock and the flag (a few
/// microseconds of joining).
pub const CHECK_EVERY: u32 = 1024;

/// When a ground call must stop early.
#[derive(Clone, Debug, Default)]
pub struct Stop {
    /// Stop once this instant has passed (`--time-limit`).
    pub deadline: Option<Instant>,
    /// Stop once this flag is set (by a signal handler, for instance).
    pub interrupt: Option<Arc<AtomicBool>>,
}

/// Why a ground call stopped early.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Stopped {
    /// The deadline passed.
    TimeLimit,
    /// The interrupt flag was set.
    Interrupted,
}

impl Stop {
    /// The reason to stop now, if there is one.
    pub fn reason(&self) -> Option<Stopped> {
        if self
            .interrupt
            .as_ref()
            .is_some_and(|f| f.load(Ordering::Relaxed))
        {
            return Some(Stopped::Interrupted);
        }
        if self.deadline.is_some_and(|d| Instant::now() >= d) {
            return Some(Stopped::TimeLimit);
        }
        None
    }
}

/// A [`Stop`] watched during one ground call (see the module doc).
#[derive(Debug)]
pub struct Watch {
    stop: Stop,
    /// Ticks left before the next look.
    left: Cell<u32>,
    stopped: Cell<Option<Stopped>>,
}

impl Watch {
    /// A watch over `stop`.
    pub fn new(stop: Stop) -> Watch {
        Watch {
            stop,
            left: Cell::new(CHECK_EVERY),
            stopped: Cell::new(None),
        }
    }

    /// Counts one unit of work; `true` when the call must stop.
    #[inline]
    pub fn tick(&self) -> bool {
        let left = self.left.get();
        if left > 1 {
            self.left.set(left - 1);
            return false;
        }
        self.look()
    }

    #[cold]
    #[inline(never)]
    fn look(&self) -> bool {
        if self.stopped.get().is_some() {
            return true;
        }
        match self.stop.reason() {
            Some(r) => {
                // `left` stays at 1: every later tick comes here and answers `true`.
                self.stopped.set(Some(r));
                true
            }
            None => {
                self.left.set(CHECK_EVERY);
                false
            }
        }
    }

    /// Looks at the clock and the flag now (between rules); `true` when the call must
    /// stop.
    pub fn check(&self) -> bool {
        self.left.set(1);
        self.look()
    }

    /// Why the call stopped, if it did.
    pub fn stopped(&self) -> Option<Stopped> {
        self.stopped.get()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_set_flag_stops_within_one_round_of_ticks() {
        let flag = Arc::new(AtomicBool::new(false));
        let w = Watch::new(Stop {
            deadline: None,
            interrupt: Some(flag.clone()),
        });
        assert!((0..3 * CHECK_EVERY).all(|_| !w.tick()));
        flag.store(true, Ordering::Relaxed);
        let ticks = (0..2 * CHECK_EVERY).take_while(|_| !w.tick()).count();
        assert!(ticks < CHECK_EVERY as usize);
        assert_eq!(w.stopped(), Some(Stopped::Interrupted));
        // Once stopped, every tick says so.
        assert!(w.tick() && w.tick());
    }

    #[test]
    fn a_past_deadline_stops_at_the_next_look() {
        let w = Watch::new(Stop {
            deadline: Some(Instant::now()),
            interrupt: None,
        });
        assert!(w.check());
        assert_eq!(w.stopped(), Some(Stopped::TimeLimit));
        let idle = Watch::new(Stop::default());
        assert!(!idle.check());
        assert!((0..3 * CHECK_EVERY).all(|_| !idle.tick()));
    }
}
