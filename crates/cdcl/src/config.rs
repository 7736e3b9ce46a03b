//! Solver options, each with its default and range in one place (CaDiCaL's
//! `options.hpp`, varisat's `config.rs`).
//!
//! Every tunable of the search lives here. The defaults were chosen by measurement on the
//! benchmark suite's search, unsat, enum, opt and planning categories: the CPU time of each
//! setting against the defaults, instance by instance, one setting right after the other
//! so that the machine's load hits all alike, as a geometric mean. The *tuning set* is
//! the hardest one to three instances of every family (27); a candidate default was then
//! confirmed on all 138 instances. The ranges are what the code supports;
//! `docs/PERFORMANCE.md` gives the current figures against clingo.

/// Which restart policy the search follows.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum RestartPolicy {
    /// Never restart.
    Never,
    /// Luby's sequence times [`Config::luby_unit`] conflicts (Luby, Sinclair, Zuckerman
    /// 1993).
    Luby,
    /// Glucose-style dynamic restarts: restart when the fast moving average of learnt
    /// clause glue exceeds the slow one by [`Config::restart_margin`] (Audemard & Simon
    /// 2012; Biere & Fröhlich, "Evaluating CDCL restart schemes", POS 2015).
    Glucose,
}

/// Options of the CDCL search.
#[derive(Clone, Debug)]
pub struct Config {
    /// Seed of the solver's random number generator; a non-zero seed also perturbs the
    /// initial decision order slightly. [default: 0] [range: any u64]
    pub seed: u64,
    /// Activity decay factor of EVSIDS. [default: 0.95] [range: 0.5..1.0]
    pub var_decay: f64,
    /// Probability of a random decision instead of the most active variable.
    /// [default: 0.0] [range: 0.0..=1.0]
    pub random_decision_freq: f64,
    /// Whether decisions reuse the last value of the variable (phase saving).
    /// [default: true]
    pub phase_saving: bool,
    /// Phases are saved only by backjumps over at least this many levels (clasp's
    /// `--save-progress`; 0 saves on every backtrack). [default: 160] [range: 0..]
    /// (with `occurrence_sign`, measured better than 0 and 40 on the tuning set: 0 made
    /// it 1.19 times slower, pigeonhole proofs most)
    pub save_min_jump: u32,
    /// Without a saved phase, decide the sign satisfying more learnt clauses (clasp's
    /// sign score). [default: true] (measured: the largest single gain of the tuning
    /// set, geometric mean 0.88 → 0.73 of clingo's time)
    pub occurrence_sign: bool,
    /// Bump every variable met in conflict analysis (MiniSat); `false` bumps only the
    /// variables of the learnt clause (clasp's `--score-res=min`). [default: true]
    pub bump_reasons: bool,
    /// The restart policy. [default: Luby] (measured better than Glucose on the
    /// tuning set, where Glucose restarts ran past 40 s on queens-200, which Luby's
    /// sequence solves in 0.5 s of CPU)
    pub restarts: RestartPolicy,
    /// Conflicts per unit of the Luby sequence. [default: 100] [range: 1..]
    pub luby_unit: u64,
    /// Smoothing factor of the fast glue average. [default: 0.03] [range: 0.0..1.0]
    pub ema_fast: f64,
    /// Smoothing factor of the slow glue average. [default: 1e-5] [range: 0.0..1.0]
    pub ema_slow: f64,
    /// Restart when `fast > margin * slow`. [default: 1.1] [range: 1.0..2.0]
    pub restart_margin: f64,
    /// Minimum number of conflicts between two glucose restarts. [default: 2]
    /// [range: 1..]
    pub restart_min_conflicts: u64,
    /// Learnt clauses with glue at most this are kept forever (core tier).
    /// [default: 2] [range: 1..]
    pub tier1_glue: u32,
    /// Learnt clauses with glue at most this are kept while used (tier 2).
    /// [default: 6] [range: tier1_glue..]
    pub tier2_glue: u32,
    /// Conflicts before the first reduction of learnt clauses. [default: 1000]
    /// [range: 1..] (measured against 500 and 2000 on all 138 instances, twice:
    /// geometric mean of the CPU time 0.95 and 0.94 of 500's, most of it on search;
    /// 2000 was as good overall but 10-12% slower on unsat)
    pub reduce_first: u64,
    /// Growth of the interval between reductions, in conflicts. [default: 50]
    /// [range: 0..]
    pub reduce_inc: u64,
    /// Fraction of the unused local-tier clauses deleted by a reduction.
    /// [default: 0.5] [range: 0.0..=1.0]
    pub reduce_fraction: f64,
    /// Whether learnt clauses are shrunk by recursive minimisation (MiniSat 2, Sörensson &
    /// Biere 2009). [default: true]
    pub minimize: bool,
    /// Cardinality constraints "at least n − 1 of n" with `n` up to this are stored as
    /// `n(n−1)/2` binary clauses instead of a weight constraint (`pb.rs`).
    /// [default: 6] [range: 0..]
    pub card_to_clauses: usize,
    /// Garbage-collect the arena when this fraction of its words is garbage.
    /// [default: 0.5] [range: 0.0..1.0]
    pub gc_fraction: f64,
    /// Run the full invariant checkers (`check.rs`) after every propagation fixpoint and
    /// panic on a violation; only honoured in debug builds, meant for tests.
    /// [default: false]
    pub debug_checks: bool,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            seed: 0,
            var_decay: 0.95,
            random_decision_freq: 0.0,
            phase_saving: true,
            save_min_jump: 160,
            occurrence_sign: true,
            bump_reasons: true,
            restarts: RestartPolicy::Luby,
            luby_unit: 100,
            ema_fast: 0.03,
            ema_slow: 1e-5,
            restart_margin: 1.1,
            restart_min_conflicts: 2,
            tier1_glue: 2,
            tier2_glue: 6,
            reduce_first: 1000,
            reduce_inc: 50,
            reduce_fraction: 0.5,
            minimize: true,
            card_to_clauses: 6,
            gc_fraction: 0.5,
            debug_checks: false,
        }
    }
}

impl Config {
    /// Sets the option `key` (the field name) from its textual `value`, for experiments
    /// and command-line switches: `config.set("luby_unit", "60")`. Restart policies are
    /// `never`, `luby` or `glucose`; flags take `true` or `false`.
    pub fn set(&mut self, key: &str, value: &str) -> Result<(), String> {
        fn num<T: std::str::FromStr>(key: &str, value: &str) -> Result<T, String> {
            value
                .parse()
                .map_err(|_| format!("option {key}: cannot read '{value}'"))
        }
        match key {
            "seed" => self.seed = num(key, value)?,
            "var_decay" => self.var_decay = num(key, value)?,
            "random_decision_freq" => self.random_decision_freq = num(key, value)?,
            "phase_saving" => self.phase_saving = num(key, value)?,
            "save_min_jump" => self.save_min_jump = num(key, value)?,
            "occurrence_sign" => self.occurrence_sign = num(key, value)?,
            "bump_reasons" => self.bump_reasons = num(key, value)?,
            "restarts" => {
                self.restarts = match value {
                    "never" => RestartPolicy::Never,
                    "luby" => RestartPolicy::Luby,
                    "glucose" => RestartPolicy::Glucose,
                    _ => return Err(format!("option restarts: unknown policy '{value}'")),
                }
            }
            "luby_unit" => self.luby_unit = num(key, value)?,
            "ema_fast" => self.ema_fast = num(key, value)?,
            "ema_slow" => self.ema_slow = num(key, value)?,
            "restart_margin" => self.restart_margin = num(key, value)?,
            "restart_min_conflicts" => self.restart_min_conflicts = num(key, value)?,
            "tier1_glue" => self.tier1_glue = num(key, value)?,
            "tier2_glue" => self.tier2_glue = num(key, value)?,
            "reduce_first" => self.reduce_first = num(key, value)?,
            "reduce_inc" => self.reduce_inc = num(key, value)?,
            "reduce_fraction" => self.reduce_fraction = num(key, value)?,
            "minimize" => self.minimize = num(key, value)?,
            "card_to_clauses" => self.card_to_clauses = num(key, value)?,
            "gc_fraction" => self.gc_fraction = num(key, value)?,
            "debug_checks" => self.debug_checks = num(key, value)?,
            _ => return Err(format!("unknown solver option '{key}'")),
        }
        Ok(())
    }

    /// Applies a comma-separated list of `key=value` settings (see [`Config::set`]).
    pub fn apply(&mut self, settings: &str) -> Result<(), String> {
        for item in settings.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            let (k, v) = item
                .split_once('=')
                .ok_or_else(|| format!("solver option '{item}' is not key=value"))?;
            self.set(k.trim(), v.trim())?;
        }
        Ok(())
    }
}
