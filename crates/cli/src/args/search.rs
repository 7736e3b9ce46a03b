//! clasp's search options in aspire's terms: the settings a command line gives, and
//! how they map onto `aspire_cdcl::Config` and `aspire_solve::SolveConfig` (the values
//! are read and checked in `clasp.rs`).
//!
//! | clasp                         | aspire                                             |
//! |-------------------------------|----------------------------------------------------|
//! | `--heuristic=Vsids[,n]`       | EVSIDS, `var_decay` = clasp's decay (`92` → 0.92)  |
//! | `--heuristic=Domain`          | EVSIDS with `#heuristic` (`SolveConfig::domain`)   |
//! | `--dom-mod=<mod>,<pick>`      | `SolveConfig::dom_mod` (with Domain)               |
//! | `--restarts=L,n`              | Luby's sequence, `luby_unit` = n                   |
//! | `--restarts=D,n,K`            | glucose restarts, fast EMA 2/(n+1), margin 1/K     |
//! | `--restarts=no`               | no restarts                                        |
//! | `--sign-fix`                  | no phase saving, no occurrence sign                |
//! | `--save-progress=n`           | phase saving on backjumps of at least n levels     |
//! | `--rand-freq=p`               | `random_decision_freq` = p                         |
//! | `--deletion=algo,n[,lbd]`     | delete n% of the unused local-tier lemmas          |
//! | `--deletion=no`               | delete no lemma                                    |
//! | `--del-glue=n`                | lemmas of glue ≤ n are kept forever (`tier1_glue`) |
//! | `--del-cfl=+,n,m`             | reductions after n + m·i conflicts                 |
//! | `--strengthen=recursive` / no | recursive lemma minimisation on / off              |
//! | `--score-res=set` / `min`     | bump every variable met in analysis / the lemma's  |
//! | `--opt-strategy=bb` / `usc`   | branch-and-bound / OLL with stratification         |
//!
//! A `--configuration` preset is the set of these settings that its clasp definition
//! contains (the rest of a preset has no counterpart and is left at aspire's default);
//! options given explicitly override the preset, whatever their position, as in clasp.

use super::OptStrategy;
use aspire_solve::CdclConfig;

/// The decision heuristic.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Heuristic {
    /// EVSIDS with the given decay (`None`: aspire's default).
    Vsids(Option<f64>),
    /// clasp's domain heuristic: EVSIDS modified by the program's `#heuristic`
    /// directives (and `--dom-mod`).
    Domain,
}

/// The restart policy.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Restarts {
    /// No restarts.
    Never,
    /// Luby's sequence with this unit.
    Luby(u64),
    /// Dynamic restarts: fast average window and clasp's margin K.
    Dynamic(u64, f64),
}

/// Which lemmas reductions delete.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Deletion {
    /// None.
    Off,
    /// This fraction of the unused local-tier lemmas.
    Fraction(f64),
}

/// A `--configuration` preset.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum Preset {
    /// aspire's own defaults (clingo's `auto` picks tweety for ASP; aspire's defaults
    /// were tuned on its own benchmark set).
    #[default]
    Auto,
    /// clasp's frumpy.
    Frumpy,
    /// clasp's jumpy.
    Jumpy,
    /// clasp's tweety.
    Tweety,
    /// clasp's handy.
    Handy,
    /// clasp's crafty.
    Crafty,
    /// clasp's trendy.
    Trendy,
    /// clasp's portfolio: with one thread, aspire's defaults.
    Many,
}

/// The search settings of a command line (each `None` when not given).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Search {
    /// `--configuration`.
    pub preset: Preset,
    /// `--heuristic`.
    pub heuristic: Option<Heuristic>,
    /// `--restarts`.
    pub restarts: Option<Restarts>,
    /// `--sign-fix`.
    pub sign_fix: Option<bool>,
    /// `--rand-freq`.
    pub rand_freq: Option<f64>,
    /// `--save-progress`.
    pub save_progress: Option<u32>,
    /// `--deletion`.
    pub deletion: Option<Deletion>,
    /// `--del-glue`.
    pub del_glue: Option<u32>,
    /// `--del-cfl=+,n,m`: first reduction and growth.
    pub del_cfl: Option<(u64, u64)>,
    /// `--strengthen`: recursive minimisation on or off.
    pub strengthen: Option<bool>,
    /// `--score-res`: bump every variable met (`set`) or only the lemma's (`min`).
    pub score_res: Option<bool>,
    /// `--seed`.
    pub seed: Option<u64>,
    /// `--opt-strategy`.
    pub opt_strategy: Option<OptStrategy>,
    /// `--dom-mod` (`Some(None)` for `no`).
    pub dom_mod: Option<Option<(aspire_solve::DefaultModifier, aspire_solve::AtomPick)>>,
}

impl Search {
    /// The settings of the preset, overridden by the options given explicitly.
    pub fn effective(&self) -> Search {
        let p = preset(self.preset);
        Search {
            preset: self.preset,
            heuristic: self.heuristic.or(p.heuristic),
            restarts: self.restarts.or(p.restarts),
            sign_fix: self.sign_fix.or(p.sign_fix),
            rand_freq: self.rand_freq.or(p.rand_freq),
            save_progress: self.save_progress.or(p.save_progress),
            deletion: self.deletion.or(p.deletion),
            del_glue: self.del_glue.or(p.del_glue),
            del_cfl: self.del_cfl.or(p.del_cfl),
            strengthen: self.strengthen.or(p.strengthen),
            score_res: self.score_res.or(p.score_res),
            seed: self.seed,
            opt_strategy: self.opt_strategy,
            dom_mod: self.dom_mod,
        }
    }

    /// The CDCL options these settings ask for.
    pub fn cdcl(&self) -> CdclConfig {
        let s = self.effective();
        let mut c = CdclConfig::default();
        if let Some(Heuristic::Vsids(Some(d))) = s.heuristic {
            c.var_decay = d;
        }
        match s.restarts {
            Some(Restarts::Never) => c.restarts = aspire_solve::RestartPolicy::Never,
            Some(Restarts::Luby(n)) => {
                c.restarts = aspire_solve::RestartPolicy::Luby;
                c.luby_unit = n;
            }
            Some(Restarts::Dynamic(n, k)) => {
                c.restarts = aspire_solve::RestartPolicy::Glucose;
                c.ema_fast = 2.0 / (n as f64 + 1.0);
                c.restart_margin = 1.0 / k;
            }
            None => {}
        }
        if let Some(n) = s.save_progress {
            c.phase_saving = n > 0;
            c.save_min_jump = n;
        }
        if s.sign_fix == Some(true) {
            c.phase_saving = false;
            c.occurrence_sign = false;
        }
        if let Some(p) = s.rand_freq {
            c.random_decision_freq = p;
        }
        match s.deletion {
            Some(Deletion::Off) => c.reduce_fraction = 0.0,
            Some(Deletion::Fraction(f)) => c.reduce_fraction = f,
            None => {}
        }
        if let Some(g) = s.del_glue {
            c.tier1_glue = g;
            c.tier2_glue = c.tier2_glue.max(g);
        }
        if let Some((first, inc)) = s.del_cfl {
            c.reduce_first = first;
            c.reduce_inc = inc;
        }
        if let Some(m) = s.strengthen {
            c.minimize = m;
        }
        if let Some(b) = s.score_res {
            c.bump_reasons = b;
        }
        if let Some(seed) = s.seed {
            c.seed = seed;
        }
        c
    }
}

/// The parts of a clasp preset that aspire has (clingo's `--help=3` lists the presets).
fn preset(p: Preset) -> Search {
    let luby = |n| Some(Restarts::Luby(n));
    let dynamic = Some(Restarts::Dynamic(100, 0.7));
    let frac = |f| Some(Deletion::Fraction(f));
    let vsids = |d| Some(Heuristic::Vsids(d));
    let s = Search::default();
    match p {
        Preset::Auto | Preset::Many => s,
        // --heuristic=Vsids,92 --restarts=L,60 --deletion=basic,50 --del-glue=2,0
        // --del-cfl=+,2000,100,20 --strengthen=recursive,all --save-progress=160
        Preset::Tweety => Search {
            heuristic: vsids(Some(0.92)),
            restarts: luby(60),
            deletion: frac(0.5),
            del_glue: Some(2),
            del_cfl: Some((2000, 100)),
            strengthen: Some(true),
            save_progress: Some(160),
            ..s
        },
        // --heuristic=Vsids --restarts=D,100,0.7 --deletion=basic,50 --del-glue=2
        // --del-cfl=+,10000,2000 --strengthen=recursive --save-p=75
        Preset::Trendy => Search {
            heuristic: vsids(None),
            restarts: dynamic,
            deletion: frac(0.5),
            del_glue: Some(2),
            del_cfl: Some((10000, 2000)),
            strengthen: Some(true),
            save_progress: Some(75),
            ..s
        },
        // --heuristic=Berkmin --restarts=x,100,1.5 (neither in aspire) --deletion=basic,75
        // --save-p=180
        Preset::Frumpy => Search {
            deletion: frac(0.75),
            save_progress: Some(180),
            ..s
        },
        // --heuristic=Vsids --save-p=180 --restarts=x,128,1.5 (not in aspire)
        // --deletion=basic,75 --del-cfl=+,10000,1000 --del-glue=2
        Preset::Crafty => Search {
            heuristic: vsids(None),
            save_progress: Some(180),
            deletion: frac(0.75),
            del_cfl: Some((10000, 1000)),
            del_glue: Some(2),
            ..s
        },
        // --heuristic=Vsids --restarts=L,100 --deletion=basic,75,mixed --del-glue=2
        // --strengthen=recursive --save-p=70
        Preset::Jumpy => Search {
            heuristic: vsids(None),
            restarts: luby(100),
            deletion: frac(0.75),
            del_glue: Some(2),
            strengthen: Some(true),
            save_progress: Some(70),
            ..s
        },
        // --heuristic=Vsids --restarts=D,100,0.7 --deletion=sort,50,mixed --del-glue=2
        // --del-cfl=+,4000,600 --strengthen=recursive --save-p=20
        Preset::Handy => Search {
            heuristic: vsids(None),
            restarts: dynamic,
            deletion: frac(0.5),
            del_glue: Some(2),
            del_cfl: Some((4000, 600)),
            strengthen: Some(true),
            save_progress: Some(20),
            ..s
        },
    }
}
