//! The judge of the differential test: the native run against two independent witnesses.
//!
//! For a ground program `P` (for non-ground input: the program aspire's grounder made),
//! the witnesses of `aspire-verify` compute what the native solver must report:
//!
//! - brute force (`verify::brute`, every interpretation checked by the reduct) when `P`
//!   has at most 16 atoms,
//! - the varisat reference engine (`verify::reference`: completion plus lazy loop
//!   formulas) always.
//!
//! When both run they must agree with each other first (a disagreement there is a bug
//! in a witness and is reported as such). Then the native run must match:
//!
//! - every model it reports passes `verify::Checker` (explained with atom names if
//!   not), is reported once, and carries the cost vector `verify::outcome::cost` gives;
//! - enumeration: the set of answer sets (projected ones under `--project`) is equal;
//! - `optN`: the optimum (priority levels, cost vector, set of optimal models) is equal;
//! - `opt`: the last model is one of the optimal models, with the optimal cost;
//! - `--cr-mode=subset`: the models are exactly the answer sets whose true CR-rule
//!   application atoms are ⊆-minimal (`verify::outcome::subset_minimal`);
//! - brave / cautious: the last reported consequences, as shown symbols, are the union
//!   / intersection of the answer sets' shown symbols (`verify::show`, which evaluates
//!   every output condition, negative ones included);
//! - `--project=show`: one model per distinct shown output, each once;
//! - the plain enumeration (without `--verify`'s mode, so with other atom numbers):
//!   the multiset of shown outputs is the answer sets'.
//!
//! Before any of that, every answer set a run reported has passed the non-ground
//! check (`verify::nonground`, run by `native::solve_lp`); its rejections come first.
//!
//! Witness results are computed once per program and shared by the tasks.

use super::native::{Run, Task};
use aspire_program::text::Names;
use aspire_program::{Atom, GroundProgram, SymbolTable};
use aspire_verify::outcome::{self, AnswerSet, Config, Optimum};
use aspire_verify::semantics::Interpretation;
use aspire_verify::{Checker, brute, reference};
use std::cell::OnceCell;

/// The witnesses' answers for one program, computed on demand.
pub struct Witnesses<'p> {
    p: &'p GroundProgram,
    symbols: &'p SymbolTable,
    checker: OnceCell<Checker>,
    sets: OnceCell<Result<Vec<AnswerSet>, String>>,
    projected: OnceCell<Result<Vec<AnswerSet>, String>>,
    optimum: OnceCell<Result<Option<Optimum>, String>>,
}

impl<'p> Witnesses<'p> {
    /// The witnesses of `p` (atom names from `symbols`).
    pub fn new(p: &'p GroundProgram, symbols: &'p SymbolTable) -> Witnesses<'p> {
        Witnesses {
            p,
            symbols,
            checker: OnceCell::new(),
            sets: OnceCell::new(),
            projected: OnceCell::new(),
            optimum: OnceCell::new(),
        }
    }

    /// Whether the brute force takes part (the program is small enough).
    pub fn three_way(&self) -> bool {
        self.p.atom_count <= brute::MAX_ATOMS
    }

    fn answer_sets(&self, project: bool) -> Result<&Vec<AnswerSet>, String> {
        let cell = if project { &self.projected } else { &self.sets };
        cell.get_or_init(|| {
            let config = Config { project };
            let r = reference::enumerate(self.p, &config);
            if let Ok(b) = brute::enumerate(self.p, &config)
                && b != r
            {
                return Err(format!(
                    "WITNESSES DISAGREE (project: {project}): brute force {}, reference {}",
                    self.sets_text(&b),
                    self.sets_text(&r)
                ));
            }
            Ok(r)
        })
        .as_ref()
        .map_err(Clone::clone)
    }

    fn optimum(&self) -> Result<&Option<Optimum>, String> {
        self.optimum
            .get_or_init(|| {
                let config = Config::default();
                let r = reference::optimize(self.p, &config);
                if let Ok(b) = brute::optimize(self.p, &config)
                    && b != r
                {
                    return Err(format!(
                        "WITNESSES DISAGREE on the optimum: brute force {}, reference {}",
                        self.optimum_text(&b),
                        self.optimum_text(&r)
                    ));
                }
                Ok(r)
            })
            .as_ref()
            .map_err(Clone::clone)
    }

    /// Judges the native `run` of `task`: `Ok` or the first disagreement, explained.
    pub fn judge(&self, task: Task, run: &Run) -> Result<(), String> {
        if let Some(e) = run.nonground.first() {
            return Err(e.clone());
        }
        if !matches!(task, Task::Brave | Task::Cautious | Task::Plain) {
            self.check_models(task, run)?;
        }
        match task {
            Task::Brave | Task::Cautious => {
                let outputs = self.shown_outputs()?;
                let expected = match outputs.split_first() {
                    None => None,
                    Some((first, rest)) => {
                        let mut acc = first.clone();
                        for o in rest {
                            if task == Task::Brave {
                                acc.extend(o.iter().cloned());
                                acc.sort();
                                acc.dedup();
                            } else {
                                acc.retain(|x| o.contains(x));
                            }
                        }
                        Some(acc)
                    }
                };
                let found = run.shown.last().cloned();
                if found != expected {
                    return Err(format!(
                        "consequences: expected {expected:?}, found {found:?}"
                    ));
                }
                Ok(())
            }
            Task::ProjectShow => {
                let mut expected = self.shown_outputs()?;
                expected.dedup();
                let mut found = run.shown.clone();
                found.sort();
                if let Some(w) = found.windows(2).find(|w| w[0] == w[1]) {
                    return Err(format!("the projection {:?} is reported twice", w[0]));
                }
                if found != expected {
                    return Err(format!(
                        "projected outputs: expected {expected:?}, found {found:?}"
                    ));
                }
                Ok(())
            }
            Task::Plain => {
                let expected = self.shown_outputs()?;
                let mut found = run.shown.clone();
                found.sort();
                if found != expected {
                    return Err(format!(
                        "without --verify's mode the outputs differ: expected {expected:?}, found {found:?}"
                    ));
                }
                Ok(())
            }
            Task::Enumerate => {
                let found = self.distinct(run.models.iter().map(|m| m.atoms.clone()))?;
                self.same_sets(self.answer_sets(false)?, &found)
            }
            Task::Project => {
                let proj = self.p.projections.clone().unwrap_or_default();
                let found = self.distinct(run.models.iter().map(|m| {
                    m.atoms
                        .iter()
                        .copied()
                        .filter(|a| proj.contains(a))
                        .collect()
                }))?;
                self.same_sets(self.answer_sets(true)?, &found)
            }
            Task::CrSubset => {
                let all = self.answer_sets(false)?;
                let expected = outcome::subset_minimal(all, &outcome::cr_atoms(self.p));
                let found = self.distinct(run.models.iter().map(|m| m.atoms.clone()))?;
                self.same_sets(&expected, &found)
            }
            Task::OptN(_) => {
                let expected = self.optimum()?;
                let optimal: Vec<_> = run.models.iter().filter(|m| m.optimal).collect();
                let found = match optimal.first() {
                    None => None,
                    Some(first) => {
                        if let Some(m) = optimal.iter().find(|m| m.costs != first.costs) {
                            return Err(format!(
                                "optimal models with different costs: {:?} and {:?}",
                                first.costs, m.costs
                            ));
                        }
                        Some(Optimum {
                            priorities: first.priorities.clone(),
                            cost: first.costs.clone(),
                            models: self.distinct(optimal.iter().map(|m| m.atoms.clone()))?,
                        })
                    }
                };
                if run.models.is_empty() != expected.is_none() || &found != expected {
                    return Err(format!(
                        "optimum: expected {}, found {}",
                        self.optimum_text(expected),
                        self.optimum_text(&found)
                    ));
                }
                if found.is_some()
                    && run.summary.costs != expected.as_ref().map_or(vec![], |o| o.cost.clone())
                {
                    return Err(format!(
                        "summary cost {:?}, optimum {:?}",
                        run.summary.costs,
                        expected.as_ref().map(|o| &o.cost)
                    ));
                }
                Ok(())
            }
            Task::Opt(_) => {
                let expected = self.optimum()?;
                match (run.models.last(), expected) {
                    (None, None) => Ok(()),
                    (Some(m), Some(o)) if m.costs == o.cost && o.models.contains(&m.atoms) => {
                        Ok(())
                    }
                    (last, _) => Err(format!(
                        "opt: the last model is {} with cost {:?}; expected an optimum {}",
                        last.map_or("none".to_string(), |m| self.set_text(&m.atoms)),
                        last.map(|m| &m.costs),
                        self.optimum_text(expected)
                    )),
                }
            }
        }
    }

    /// The shown output of every answer set (printed, sorted), sorted, with repeats.
    fn shown_outputs(&self) -> Result<Vec<Vec<String>>, String> {
        let mut v: Vec<Vec<String>> = self
            .answer_sets(false)?
            .iter()
            .map(|a| aspire_verify::show::shown_strings(self.p, self.symbols, a))
            .collect();
        v.sort();
        Ok(v)
    }

    /// Every reported model is an answer set with the costs the program gives it.
    fn check_models(&self, task: Task, run: &Run) -> Result<(), String> {
        let checker = self.checker.get_or_init(|| Checker::new(self.p));
        let costed = matches!(task, Task::OptN(_) | Task::Opt(_));
        for m in &run.models {
            if let Err(why) = checker.check(&m.atoms) {
                return Err(format!(
                    "reported {} is not an answer set: {}",
                    self.set_text(&m.atoms),
                    why.describe(self.p, self.symbols)
                ));
            }
            if costed {
                let x = Interpretation::from_atoms(self.p.atom_count, &m.atoms);
                let cost = outcome::cost(self.p, &x);
                if cost != m.costs {
                    return Err(format!(
                        "reported {} with cost {:?}; its cost is {cost:?}",
                        self.set_text(&m.atoms),
                        m.costs
                    ));
                }
            }
        }
        Ok(())
    }

    /// The sorted sets of `sets`, or an error naming one reported twice.
    fn distinct(&self, sets: impl Iterator<Item = AnswerSet>) -> Result<Vec<AnswerSet>, String> {
        let mut v: Vec<AnswerSet> = sets
            .map(|mut s| {
                s.sort_unstable();
                s
            })
            .collect();
        v.sort();
        if let Some(w) = v.windows(2).find(|w| w[0] == w[1]) {
            return Err(format!("{} is reported twice", self.set_text(&w[0])));
        }
        Ok(v)
    }

    fn same_sets(&self, expected: &[AnswerSet], found: &[AnswerSet]) -> Result<(), String> {
        let missing: Vec<AnswerSet> = expected
            .iter()
            .filter(|s| found.binary_search(s).is_err())
            .cloned()
            .collect();
        let extra: Vec<AnswerSet> = found
            .iter()
            .filter(|s| expected.binary_search(s).is_err())
            .cloned()
            .collect();
        if missing.is_empty() && extra.is_empty() {
            return Ok(());
        }
        let mut msg = format!(
            "{} answer sets expected, {} found",
            expected.len(),
            found.len()
        );
        if !missing.is_empty() {
            msg.push_str(&format!("; MISSING {}", self.sets_text(&missing)));
        }
        if !extra.is_empty() {
            msg.push_str(&format!("; EXTRA {}", self.sets_text(&extra)));
        }
        Err(msg)
    }

    fn set_text(&self, s: &[Atom]) -> String {
        let names = Names::new(self.p, self.symbols);
        let atoms: Vec<String> = s.iter().map(|&a| names.atom(a)).collect();
        format!("{{{}}}", atoms.join(", "))
    }

    fn sets_text(&self, sets: &[AnswerSet]) -> String {
        const SHOWN: usize = 6;
        let mut parts: Vec<String> = sets.iter().take(SHOWN).map(|s| self.set_text(s)).collect();
        if sets.len() > SHOWN {
            parts.push(format!("... ({} in all)", sets.len()));
        }
        format!("[{}]", parts.join(" "))
    }

    fn optimum_text(&self, o: &Option<Optimum>) -> String {
        match o {
            None => "no answer set".to_string(),
            Some(o) => format!(
                "cost {:?} at priorities {:?}, optimal models {}",
                o.cost,
                o.priorities,
                self.sets_text(&o.models)
            ),
        }
    }
}
