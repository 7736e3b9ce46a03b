//! Restarts: Luby's sequence and glucose-style moving averages of glue.
//!
//! A restart undoes every decision above the enumeration floor (`bt_level`) but keeps
//! learnt clauses, activities and saved phases, so the search resumes in a better order.
//! - *Luby* (Luby, Sinclair, Zuckerman 1993): the i-th restart happens after
//!   `luby(i) · luby_unit` conflicts, with `luby = 1 1 2 1 1 2 4 1 1 2 …`.
//! - *Glucose* (Audemard & Simon, "Refining restarts strategies for SAT and UNSAT", CP
//!   2012; the bias-corrected averages of Biere & Fröhlich, POS 2015): keep a fast and a
//!   slow exponential moving average of the glue of learnt clauses, and restart when the
//!   fast one exceeds `restart_margin` times the slow one, i.e. when recent conflicts are
//!   worse than usual.
//!
//! `restarting()` is the predicate, `restart()` the action (CaDiCaL's pairing).

use crate::config::{Config, RestartPolicy};
use crate::solver::Solver;

/// An exponential moving average with bias correction.
#[derive(Clone, Debug)]
pub(crate) struct Ema {
    value: f64,
    biased: f64,
    alpha: f64,
    beta: f64,
}

impl Ema {
    pub(crate) fn new(alpha: f64) -> Ema {
        Ema {
            value: 0.0,
            biased: 0.0,
            alpha,
            beta: 1.0,
        }
    }
    pub(crate) fn update(&mut self, x: f64) {
        self.biased += self.alpha * (x - self.biased);
        self.beta *= 1.0 - self.alpha;
        self.value = if self.beta < 1.0 {
            self.biased / (1.0 - self.beta)
        } else {
            x
        };
    }
    pub(crate) fn value(&self) -> f64 {
        self.value
    }
}

/// The restart schedule.
#[derive(Clone, Debug)]
pub(crate) struct RestartState {
    pub(crate) fast: Ema,
    pub(crate) slow: Ema,
    /// Conflicts since the last restart.
    pub(crate) since: u64,
    /// Index into Luby's sequence.
    pub(crate) luby_index: u64,
    pub(crate) luby_limit: u64,
}

impl RestartState {
    pub(crate) fn new(config: &Config) -> RestartState {
        RestartState {
            fast: Ema::new(config.ema_fast),
            slow: Ema::new(config.ema_slow),
            since: 0,
            luby_index: 1,
            luby_limit: luby(1) * config.luby_unit,
        }
    }
}

/// Luby's sequence: 1 1 2 1 1 2 4 1 1 2 1 1 2 4 8 … (1-based).
pub(crate) fn luby(i: u64) -> u64 {
    let mut i = i;
    loop {
        // Find k with 2^k − 1 ≥ i.
        let mut k = 1u32;
        while (1u64 << k) - 1 < i {
            k += 1;
        }
        if (1u64 << k) - 1 == i {
            return 1u64 << (k - 1);
        }
        i -= (1u64 << (k - 1)) - 1;
    }
}

impl Solver {
    /// Records the glue of a learnt clause for the restart averages.
    pub(crate) fn restart_update(&mut self, glue: u32) {
        self.restart.since += 1;
        if self.config.restarts == RestartPolicy::Glucose {
            self.restart.fast.update(glue as f64);
            self.restart.slow.update(glue as f64);
        }
    }

    /// Whether it is time to restart.
    pub(crate) fn restarting(&self) -> bool {
        if self.assign.decision_level() <= self.bt_level.max(self.assumptions.len() as u32) {
            return false;
        }
        match self.config.restarts {
            RestartPolicy::Never => false,
            RestartPolicy::Luby => self.restart.since >= self.restart.luby_limit,
            RestartPolicy::Glucose => {
                self.restart.since >= self.config.restart_min_conflicts
                    && self.restart.fast.value()
                        > self.config.restart_margin * self.restart.slow.value()
            }
        }
    }

    /// Undoes all decisions above the enumeration floor.
    pub(crate) fn restart(&mut self) {
        self.stats.restarts += 1;
        self.restart.since = 0;
        if self.config.restarts == RestartPolicy::Luby {
            self.restart.luby_index += 1;
            self.restart.luby_limit = luby(self.restart.luby_index) * self.config.luby_unit;
        }
        let floor = self.bt_level;
        self.backtrack(floor);
        self.import_shared();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn luby_sequence() {
        let s: Vec<u64> = (1..=15).map(luby).collect();
        assert_eq!(s, vec![1, 1, 2, 1, 1, 2, 4, 1, 1, 2, 1, 1, 2, 4, 8]);
    }

    #[test]
    fn ema_is_bias_corrected() {
        let mut e = Ema::new(0.1);
        e.update(5.0);
        assert!((e.value() - 5.0).abs() < 1e-9);
        e.update(5.0);
        assert!((e.value() - 5.0).abs() < 1e-9);
    }
}
