//! Fuzz target: the whole native path (grounder, then solver) on random non-ground
//! programs, judged by the witnesses.
//!
//! The input's bytes decide a safe program over `dom(1..D)` (`common::Bytes`): facts
//! with intervals and pools, normal rules, disjunctions, choice rules with bounds and
//! conditions, conditional heads, integrity constraints, `not` and `not not`,
//! classical negation, comparisons over arithmetic (`+ - * / \ ** |x|`, division by
//! zero included), body aggregates `#count`, `#sum`, `#sum+`, `#min`, `#max`,
//! conditional body literals, `#true`/`#false`, function terms, `#const`, `#external`,
//! `#show`, `#minimize`/`#maximize`, weak constraints with priorities, CR-rules,
//! `#edge` directives. Every
//! variable is bound by `dom/1`, so grounding is finite. The text is grounded and solved
//! through `aspire_engine::Control` (the CLI's path):
//! - nothing panics, the solver finishes (10 s limit per call), errors are diagnostics;
//! - every model of the enumeration (`--opt-mode=ignore`) passes the checker, none
//!   comes twice, and for ground programs of at most 12 atoms the models are exactly
//!   the brute force's;
//! - for programs whose only objective comes from CR-rules, `--cr-mode=subset` reports
//!   exactly the brute force's answer sets whose CR atoms are ⊆-minimal
//!   (`aspire_verify::outcome::subset_minimal` over `outcome::cr_atoms`);
//! - with an objective, `optN`'s optimum equals the brute force's.
//!
//! `#edge` is generated, programs with a disjunctive rule that has a head atom in its
//! positive body are judged like all others, and `--cr-mode=subset` is checked for
//! completeness, not only soundness.
#![no_main]

#[path = "common.rs"]
mod common;

use aspire_engine::{Control, Options};
use aspire_program::GroundProgram;
use aspire_solve::{Model, OptMode, OptStrategy, SolveConfig};
use aspire_verify::outcome::{self, Optimum};
use aspire_verify::{Config, brute};
use common::{Bytes, judge_models};
use libfuzzer_sys::fuzz_target;
use std::fmt::Write;
use std::time::Duration;

/// The program text generator.
struct Gen<'a, 'b> {
    b: &'b mut Bytes<'a>,
    d: i64,
    out: String,
    cr: usize,
}

impl Gen<'_, '_> {
    fn constant(&mut self) -> String {
        self.b.range(1, self.d).to_string()
    }

    /// A simple term over `vars`.
    fn term(&mut self, vars: &[&str]) -> String {
        match self.b.below(8) {
            0..=3 if !vars.is_empty() => self.b.pick(vars).to_string(),
            4 if !vars.is_empty() => format!("{}+1", self.b.pick(vars)),
            5 => "n".to_string(),
            _ => self.constant(),
        }
    }

    /// An arithmetic expression for comparisons.
    fn expr(&mut self, vars: &[&str]) -> String {
        let a = self.term(vars);
        let c = self.term(vars);
        match self.b.below(9) {
            0 => format!("{a}+{c}"),
            1 => format!("{a}-{c}"),
            2 => format!("{a}*{c}"),
            3 => format!("{a}/({a}-{c})"),
            4 => format!("{a}\\{c}"),
            5 => format!("{a}**2"),
            6 => format!("|{a}-{c}|"),
            _ => a,
        }
    }

    fn atom(&mut self, vars: &[&str]) -> String {
        match self.b.below(8) {
            0 | 1 => format!("p({})", self.term(vars)),
            2 | 3 => format!("q({})", self.term(vars)),
            4 => format!("r({},{})", self.term(vars), self.term(vars)),
            5 => "s".to_string(),
            6 => format!("-p({})", self.term(vars)),
            _ => format!("v(f({}))", self.term(vars)),
        }
    }

    fn cmp(&mut self) -> &'static str {
        *self.b.pick(&["<", "<=", ">", ">=", "=", "!="])
    }

    /// A body literal over `vars` (local variable `Z` in aggregates and conditions).
    fn literal(&mut self, vars: &[&str]) -> String {
        match self.b.below(10) {
            0..=2 => self.atom(vars),
            3 => format!("not {}", self.atom(vars)),
            4 => format!("not not {}", self.atom(vars)),
            5 => {
                let (l, op, r) = (self.expr(vars), self.cmp(), self.expr(vars));
                format!("{l} {op} {r}")
            }
            6 | 7 => {
                let f = *self.b.pick(&["#count", "#sum", "#sum+", "#min", "#max"]);
                let w = if self.b.one_in(2) { "Z" } else { "-Z" };
                let elem = if f == "#count" {
                    "Z".to_string()
                } else {
                    format!("{w},Z")
                };
                let cond = format!("{}(Z)", self.b.pick(&["p", "q"]));
                let extra = if self.b.one_in(3) {
                    format!(", not {}", self.atom(vars))
                } else {
                    String::new()
                };
                let (op, k) = (self.cmp(), self.b.range(-1, 3));
                if self.b.one_in(3) {
                    let (op2, k2) = (self.cmp(), self.b.range(0, 4));
                    format!("{k} {op} {f} {{ {elem} : {cond}{extra} }} {op2} {k2}")
                } else {
                    format!("{f} {{ {elem} : {cond}{extra} }} {op} {k}")
                }
            }
            8 => format!("{} : dom(Z), {}", self.atom(&["Z"]), self.atom(&["Z"])),
            _ => self.b.pick(&["#true", "#false"]).to_string(),
        }
    }

    /// The variables of a rule.
    fn vars(&mut self) -> Vec<&'static str> {
        match self.b.below(4) {
            0 => vec![],
            1 | 2 => vec!["X"],
            _ => vec!["X", "Y"],
        }
    }

    /// `dom(V)` for each variable, then extra literals.
    fn body(&mut self, vars: &[&str]) -> String {
        let mut lits: Vec<String> = vars.iter().map(|v| format!("dom({v})")).collect();
        for _ in 0..self.b.below(4) {
            lits.push(self.literal(vars));
        }
        lits.join(", ")
    }

    fn rule(&mut self) {
        let vars = self.vars();
        let body = self.body(&vars);
        let head = match self.b.below(7) {
            0 | 1 => self.atom(&vars),
            2 => format!("{} ; {}", self.atom(&vars), self.atom(&vars)),
            3 => {
                let lo = if self.b.one_in(2) {
                    self.b.range(0, 2).to_string()
                } else {
                    String::new()
                };
                let hi = if self.b.one_in(2) {
                    self.b.range(1, 3).to_string()
                } else {
                    String::new()
                };
                let cond = if self.b.one_in(2) {
                    format!(" : {}", self.literal(&vars))
                } else {
                    String::new()
                };
                format!(
                    "{lo} {{ {} ; {}{cond} }} {hi}",
                    self.atom(&vars),
                    self.atom(&vars)
                )
            }
            4 => format!("{} : dom(Z)", self.atom(&["Z"])),
            5 => {
                let cr = self.cr;
                self.cr += 1;
                let head = self.atom(&vars);
                let _ = writeln!(self.out, "cr{cr}: {head} :+ {body}.");
                return;
            }
            _ => String::new(),
        };
        if body.is_empty() {
            let _ = writeln!(self.out, "{head}.");
        } else {
            let _ = writeln!(self.out, "{head} :- {body}.");
        }
    }

    fn program(&mut self) {
        let _ = writeln!(self.out, "dom(1..{}).", self.d);
        let _ = writeln!(self.out, "#const n = {}.", self.b.range(1, 3));
        let (c1, c2, k) = (self.constant(), self.constant(), self.b.range(0, 2));
        let _ = writeln!(self.out, "p({c1};{c2}). q(1..{k}).");
        for _ in 0..1 + self.b.below(7) {
            self.rule();
        }
        if self.b.one_in(3) {
            let vars = ["X"];
            let a = self.atom(&vars);
            match self.b.below(3) {
                0 => {
                    let w = self.b.range(-2, 3);
                    let _ = writeln!(
                        self.out,
                        "#minimize {{ {w}@{},X : {a}, dom(X) }}.",
                        self.b.range(0, 2)
                    );
                }
                1 => {
                    let _ = writeln!(self.out, "#maximize {{ X,{a} : {a}, dom(X) }}.");
                }
                _ => {
                    let lit = self.literal(&vars);
                    let _ = writeln!(
                        self.out,
                        ":~ {a}, dom(X), {lit}. [1@{},X]",
                        self.b.range(0, 1)
                    );
                }
            }
        }
        if self.b.one_in(5) {
            let _ = writeln!(self.out, "#external e(1..{}). t :- e(X), dom(X).", self.d);
        }
        if self.b.one_in(4) {
            let _ = writeln!(self.out, "#show p/1. #show w(X) : p(X), q(X).");
        }
        // #edge (u,v) : body.
        for _ in 0..self.b.below(3) {
            let vars = self.vars();
            let u = self.term(&vars);
            let v = self.term(&vars);
            let body = self.body(&vars);
            if body.is_empty() {
                let _ = writeln!(self.out, "#edge ({u},{v}).");
            } else {
                let _ = writeln!(self.out, "#edge ({u},{v}) : {body}.");
            }
        }
    }
}

/// Grounds and solves `text`; the ground program and the models, or `None` if the
/// text does not ground.
fn run(text: &str, solve: SolveConfig, cr_subset: bool) -> Option<(GroundProgram, Vec<Model>)> {
    let mut ctl = Control::new(Options {
        models: 0,
        solve,
        cr_subset,
        ..Options::default()
    });
    ctl.set_time_limit(Some(Duration::from_secs(10)));
    ctl.add_text("fuzz.lp", text);
    // Rendering diagnostics must not panic either.
    let grounded = ctl.ground().is_ok();
    let _ = ctl.diagnostics().render(ctl.sources());
    if !grounded {
        return None;
    }
    let mut models = Vec::new();
    let mut on_model = |_: &Control, m: &Model| {
        models.push(m.clone());
        models.len() < 10_000
    };
    let summary = if cr_subset {
        let atoms = ctl.cr_atoms();
        ctl.solve_subset_minimal(&atoms, &[], &mut on_model)
    } else {
        ctl.solve(&[], &mut on_model)
    };
    let Ok(summary) = summary else {
        return None;
    };
    assert!(
        !summary.interrupted,
        "the solver took more than 10 s:\n{text}"
    );
    Some((ctl.program().clone(), models))
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    let d = b.range(1, 3);
    let mut g = Gen {
        b: &mut b,
        d,
        out: String::new(),
        cr: 0,
    };
    g.program();
    let text = g.out;
    // `ASPIRE_FUZZ_PRINT=1 <binary> <input>` shows the program an input stands for.
    if std::env::var_os("ASPIRE_FUZZ_PRINT").is_some() {
        eprintln!("{text}");
    }
    let base = SolveConfig {
        models: 0,
        opt_mode: OptMode::Ignore,
        ..SolveConfig::default()
    };
    let Some((p, models)) = run(&text, base.clone(), false) else {
        return;
    };
    if p.atom_count > 12 {
        // Too big for the brute force: the checker alone.
        let sets: Vec<_> = models.into_iter().map(|m| m.atoms).collect();
        judge_models(&p, &sets, false, false, &format!("enumeration of\n{text}"));
        return;
    }
    let sets: Vec<_> = models.into_iter().map(|m| m.atoms).collect();
    judge_models(&p, &sets, true, false, &format!("enumeration of\n{text}"));
    if !p.cr_minimizes.is_empty() && p.cr_minimizes.len() == p.minimizes.len() {
        if let Some((_, models)) = run(&text, base.clone(), true) {
            let mut subset: Vec<_> = models.into_iter().map(|m| m.atoms).collect();
            judge_models(
                &p,
                &subset,
                false,
                false,
                &format!("--cr-mode=subset of\n{text}"),
            );
            // The answer sets whose CR atoms are ⊆-minimal among all answer sets.
            subset.iter_mut().for_each(|m| m.sort_unstable());
            subset.sort();
            let all = brute::enumerate(&p, &Config::default()).expect("≤ 12 atoms");
            let expected = outcome::subset_minimal(&all, &outcome::cr_atoms(&p));
            assert_eq!(subset, expected, "--cr-mode=subset of\n{text}");
        }
    }
    if !p.minimizes.is_empty() {
        let strategy = if text.len() % 2 == 0 {
            OptStrategy::Bb
        } else {
            OptStrategy::Usc
        };
        let config = SolveConfig {
            opt_mode: OptMode::OptN,
            opt_strategy: strategy,
            ..base
        };
        if let Some((_, models)) = run(&text, config, false) {
            let optimal: Vec<&Model> = models.iter().filter(|m| m.optimal).collect();
            let every: Vec<_> = models.iter().map(|m| m.atoms.clone()).collect();
            judge_models(&p, &every, false, true, &format!("optN of\n{text}"));
            let flagged: Vec<_> = optimal.iter().map(|m| m.atoms.clone()).collect();
            judge_models(
                &p,
                &flagged,
                false,
                false,
                &format!("optN (optimal) of\n{text}"),
            );
            let found = optimal.first().map(|first| {
                let mut models: Vec<_> = optimal.iter().map(|m| m.atoms.clone()).collect();
                models.sort();
                Optimum {
                    priorities: first.priorities.clone(),
                    cost: first.costs.clone(),
                    models,
                }
            });
            let expected = brute::optimize(&p, &Config::default()).expect("≤ 12 atoms");
            assert_eq!(found, expected, "optimum ({strategy:?}) of\n{text}");
        }
    }
});
