//! What the engine's differential tests share: a deterministic generator, the
//! options that enumerate every optimal model, and the answer sets of a control in a
//! comparable form.
#![allow(dead_code)]

use aspire_engine::{Control, Cumulative, Model, Options, Part, Symbol};

/// A small deterministic generator (xorshift64*).
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    pub fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    pub fn pick<'a>(&mut self, v: &[&'a str]) -> &'a str {
        v[self.below(v.len() as u64) as usize]
    }
}

/// The optimal answer sets of `ctl`, each as its sorted shown atoms and its non-zero
/// `(priority, cost)` pairs, sorted.
pub fn answers(ctl: &mut Control) -> Vec<String> {
    let mut models = Vec::new();
    ctl.solve(&[], &mut |_, m| {
        models.push(m.clone());
        true
    })
    .expect("solves");
    answers_of(ctl, &models)
}

/// [`answers`] of a cumulative control.
pub fn cumulative_answers(c: &mut Cumulative) -> Vec<String> {
    let mut models = Vec::new();
    c.solve(&[], &mut |_, m| {
        models.push(m.clone());
        true
    })
    .expect("solves");
    answers_of(c.control(), &models)
}

/// [`answers`] of the models a solve call of `ctl` (or of a cumulative control, or its
/// lent solving half) reported.
pub fn answers_of(ctl: &Control, models: &[Model]) -> Vec<String> {
    let mut out: Vec<(Vec<i64>, String)> = Vec::new();
    for m in models {
        let mut v = ctl.shown_strings(m);
        v.sort();
        // A level whose weak constraints ground away in one mode but not in the other
        // shows up as a cost 0: compare the non-zero (priority, cost) pairs.
        let costs: Vec<i64> = m
            .priorities
            .iter()
            .zip(&m.costs)
            .filter(|(_, c)| **c != 0)
            .flat_map(|(&p, &c)| [i64::from(p), c])
            .collect();
        out.push((costs, v.join(" ")));
    }
    // optN reports improving models before the optimal ones.
    if let Some(best) = out.iter().map(|o| o.0.clone()).min() {
        out.retain(|o| o.0 == best);
    }
    let mut out: Vec<String> = out
        .into_iter()
        .map(|(c, m)| {
            if c.is_empty() {
                m
            } else {
                format!("{m} {c:?}")
            }
        })
        .collect();
    out.sort();
    out.dedup();
    out
}

/// Options that enumerate the optimal models (optN, no limit).
pub fn all_models() -> Options {
    let mut o = Options {
        models: 0,
        ..Options::default()
    };
    o.solve.opt_mode = aspire_solve::OptMode::OptN;
    o
}

/// The part `name(args)` of the programs whose names are interned in `symbols`.
pub fn part(symbols: &mut aspire_engine::SymbolTable, name: &str, args: Vec<Symbol>) -> Part {
    Part {
        name: symbols.strings_mut().intern(name),
        args,
    }
}
