//! Enumeration of answer sets, projected answer sets, and consequences.
//!
//! **Answer sets** are enumerated without blocking clauses by the core's decision
//! flipping (Gebser, Kaufmann, Neumann, Schaub, "Conflict-driven answer set
//! enumeration", LPNMR 2007): after a model, the deepest decision is flipped and becomes
//! part of the enumeration floor, so every model is found once and memory stays flat
//! even for millions of models.
//!
//! **Projection** (Gebser, Kaufmann, Schaub, "Solution enumeration for projected
//! Boolean search problems", CPAIOR 2009): the projected atoms are put in a higher
//! decision class, so they are all assigned before any other decision. After a model,
//! the deepest decision *on a projected atom* is flipped: the decisions below it only
//! choose among extensions of the same projection, which must not be reported twice.
//!
//! **Brave and cautious consequences** (clasp's `CBConsequences`): after each model, a
//! clause asks for a model that changes the current estimate: brave, some atom not yet
//! known brave is true; cautious, some atom still cautious is false. When no such model
//! exists the estimate is final. The clause is violated by the model just found, so the
//! search resumes from there with a conflict instead of starting again.

use aspire_cdcl::{Lit, SolveResult, Value};
use aspire_program::Atom;

use crate::config::EnumMode;
use crate::model::{Model, ModelKind, Satisfiability, SolveSummary};
use crate::solver::Solver;

impl Solver {
    fn summary(&self, models: u64, r: SolveResult) -> SolveSummary {
        SolveSummary {
            result: if models > 0 {
                Satisfiability::Sat
            } else if r == SolveResult::Unknown {
                Satisfiability::Unknown
            } else {
                Satisfiability::Unsat
            },
            models,
            exhausted: r == SolveResult::Unsat,
            optimum_proven: false,
            optimal_models: 0,
            costs: Vec::new(),
            interrupted: r == SolveResult::Unknown,
        }
    }

    /// Sets the decision classes for projection onto `atoms` (class 1), or clears them.
    pub(crate) fn set_projection_classes(&mut self, atoms: Option<&[Atom]>) -> Vec<bool> {
        let mut projected = vec![false; self.sat.num_vars()];
        for v in 0..self.sat.num_vars() {
            self.sat
                .set_decision_class(aspire_cdcl::Var::new(v as u32), 0);
        }
        if let Some(atoms) = atoms {
            for &a in atoms {
                if let Some(&l) = self.atom_lit.get(a.get() as usize)
                    && l != Lit::UNDEF
                {
                    projected[l.var().index()] = true;
                    self.sat.set_decision_class(l.var(), 1);
                }
            }
        }
        projected
    }

    /// Flips the deepest decision above the assumptions (on a projected variable when
    /// projecting). Returns `false` when there is none: the enumeration is complete.
    pub(crate) fn next_branch(&mut self, projected: Option<&[bool]>) -> bool {
        let floor = self.sat.assumption_levels();
        let dl = self.sat.assignment().decision_level();
        let mut level = dl;
        while level > floor {
            let d = self.sat.assignment().decision(level);
            if d != Lit::UNDEF && projected.is_none_or(|p| p[d.var().index()]) {
                self.sat.flip_decision(level);
                return true;
            }
            level -= 1;
        }
        false
    }

    /// Enumerates up to `limit` models (0: all) under `lits`.
    pub(crate) fn enumerate(
        &mut self,
        lits: &[Lit],
        limit: u64,
        optimal: Option<bool>,
        on_model: &mut dyn FnMut(&Model) -> bool,
    ) -> SolveSummary {
        let mut proj = self.projection_atoms();
        // Decision flipping reports one model per assignment of the decision
        // variables; the variables an earlier optimisation call left behind are not all
        // fixed by the atoms, so the answer sets are enumerated projected onto the atoms
        // then (each once; a reused solver is the multi-shot case). Within the call that
        // adds them they are fixed by the atoms and the bound, and enumeration stays
        // plain.
        if proj.is_none() && self.enumerate_atoms {
            proj = Some((1..self.atom_lit.len() as u32).map(Atom::new).collect());
        }
        if let Some(p) = &mut proj {
            p.sort_unstable();
            p.dedup();
        }
        let projected = self.set_projection_classes(proj.as_deref());
        let projected = proj.as_ref().map(|_| projected);
        let mut count = 0u64;
        let mut r = self.sat_solve(lits);
        let mut stopped = false;
        while r == SolveResult::Sat {
            count += 1;
            let mut m = self.model(count, ModelKind::AnswerSet);
            m.optimal = optimal.unwrap_or(false);
            // Under projection the model is one representative answer set, reported
            // whole (so that it can be checked); consumers project it themselves.
            if !on_model(&m) {
                stopped = true;
                break;
            }
            if limit != 0 && count >= limit {
                // A model that needed no decision of its own (above the assumptions) is
                // the only one: the search space is exhausted, as clasp reports (`a.`
                // gives "Models : 1" and exit 30, `{a}.` gives "1+" and exit 10).
                if self.sat.assignment().decision_level() > self.sat.assumption_levels() {
                    stopped = true;
                } else {
                    r = SolveResult::Unsat;
                }
                break;
            }
            if !self.next_branch(projected.as_deref()) {
                r = SolveResult::Unsat;
                break;
            }
            r = self.sat.resume();
        }
        let mut s = self.summary(count, if stopped { SolveResult::Sat } else { r });
        if stopped {
            s.exhausted = false;
        }
        s
    }

    /// Brave or cautious consequences under `lits`.
    pub(crate) fn consequences(
        &mut self,
        lits: &[Lit],
        on_model: &mut dyn FnMut(&Model) -> bool,
    ) -> SolveSummary {
        let brave = self.config.enum_mode == EnumMode::Brave;
        let candidates: Vec<Atom> = match &self.config.consequence_atoms {
            Some(a) => a.clone(),
            None => (1..self.atom_lit.len() as u32).map(Atom::new).collect(),
        };
        self.set_projection_classes(None);
        // `estimate[i]`: candidate i is currently brave (resp. cautious).
        let mut estimate: Option<Vec<bool>> = None;
        let mut count = 0;
        // The clauses that ask for a change of the estimate hold under one activation
        // literal, retired at the end, so that later calls are not restricted by them.
        let act = self.sat.new_var().pos();
        self.consequence_acts.push(act);
        let mut all = lits.to_vec();
        all.push(act);
        let mut r = self.sat_solve(&all);
        while r == SolveResult::Sat {
            count += 1;
            let truth: Vec<bool> = candidates
                .iter()
                .map(|a| self.sat.value(self.atom_lit[a.get() as usize]) == Value::True)
                .collect();
            let est = match estimate.take() {
                None => truth,
                Some(e) => e
                    .iter()
                    .zip(&truth)
                    .map(|(&e, &t)| if brave { e || t } else { e && t })
                    .collect(),
            };
            let atoms: Vec<Atom> = candidates
                .iter()
                .zip(&est)
                .filter(|&(_, &e)| e)
                .map(|(&a, _)| a)
                .collect();
            let mut m = self.model(
                count,
                if brave {
                    ModelKind::Brave
                } else {
                    ModelKind::Cautious
                },
            );
            m.atoms = atoms;
            m.atoms.sort_unstable();
            if !on_model(&m) {
                let mut s = self.summary(count, SolveResult::Sat);
                s.exhausted = false;
                return s;
            }
            // Ask for a model that changes the estimate.
            let clause: Vec<Lit> = candidates
                .iter()
                .zip(&est)
                .filter(|&(_, &e)| if brave { !e } else { e })
                .map(|(a, _)| {
                    let l = self.atom_lit[a.get() as usize];
                    if brave { l } else { !l }
                })
                .collect();
            estimate = Some(est);
            if clause.is_empty() {
                r = SolveResult::Unsat;
                break;
            }
            // The clause is false under the current model: the search resumes from it
            // with a conflict, keeping its state (clingo narrows one constraint the same
            // way instead of solving again from the root).
            let mut c = clause;
            c.push(!act);
            self.sat.add_clause(&c);
            r = self.sat.resume();
        }
        for act in std::mem::take(&mut self.consequence_acts) {
            self.sat.add_clause(&[!act]);
        }
        self.summary(count, r)
    }
}
