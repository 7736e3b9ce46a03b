//! `--verify`: every printed answer set is re-checked by the independent checkers.
//!
//! Two checks, both in `aspire-verify`, which shares no code with the solver:
//!
//! - against the ground program (`Checker`): the reduct's least model, minimality,
//!   externals;
//! - against the non-ground program (`nonground::NonGround`), which shares nothing
//!   with the grounder either: the statements as parsed, instantiated over the model's
//!   atoms, the answer-set definition, the shown symbols and the cost vector. For it the
//!   session keeps its parsed programs and names every fact (`Control::keep_programs`).
//!   What it cannot decide (aspif input, incremental mode, an external function call,
//!   …) is said once on standard error; the ground check still runs.
//!
//! A failure is a loud error and exit code 65.

use aspire_engine::{Control, Model, ModelKind};

/// `--verify`: every printed answer set is checked by the independent checker of
/// `aspire-verify` (the reduct's least model, minimality, externals), and no answer set
/// may be printed twice (improving models of an optimisation may repeat, as clingo's
/// `optN` does, so there only the optimal ones are compared).
pub(crate) struct Verifier {
    checker: aspire_verify::Checker,
    /// The non-ground check, unless it cannot check this program.
    nonground: Option<aspire_verify::nonground::NonGround>,
    seen: aspire_base::HashSet<Vec<aspire_engine::Atom>>,
    optimizing: bool,
    pub(crate) checked: u64,
}

impl Verifier {
    pub(crate) fn new(ctl: &Control, optimizing: bool) -> Verifier {
        Verifier {
            checker: aspire_verify::Checker::new(ctl.program()),
            nonground: nonground(ctl),
            seen: aspire_base::HashSet::new(),
            optimizing,
            checked: 0,
        }
    }

    pub(crate) fn check(&mut self, ctl: &Control, m: &Model) -> Result<(), String> {
        if m.kind != ModelKind::AnswerSet {
            return Ok(());
        }
        self.checked += 1;
        if let Err(why) = self.checker.check(&m.atoms) {
            return Err(format!(
                "model {} is not an answer set: {why:?}\n  {}",
                m.number,
                ctl.shown_strings(m).join(" ")
            ));
        }
        if let Some(ng) = &mut self.nonground {
            let atoms = ctl.model_atoms(m);
            let shown = ctl.shown(m);
            let costs: Vec<(i32, i64)> = m
                .priorities
                .iter()
                .copied()
                .zip(m.costs.iter().copied())
                .collect();
            let claim = aspire_verify::nonground::Claim {
                atoms: &atoms,
                shown: Some(&shown),
                costs: (self.optimizing && !m.costs.is_empty()).then_some(&costs[..]),
            };
            match ng.check(&claim) {
                Ok(()) => {}
                Err(aspire_verify::nonground::NgError::Rejected(why)) => {
                    return Err(format!(
                        "model {} is not an answer set of the non-ground program: {why}\n  {}",
                        m.number,
                        ctl.shown_strings(m).join(" ")
                    ));
                }
                Err(e) => {
                    crate::eout!("*** Info : (aspire): --verify: {e}; only the ground check runs");
                    self.nonground = None;
                }
            }
        }
        let key = if ctl.options().solve.projection == aspire_solve::Projection::None {
            m.atoms.clone()
        } else {
            let mut shown: Vec<aspire_engine::Atom> = m
                .atoms
                .iter()
                .copied()
                .filter(|a| self.projected(ctl, *a))
                .collect();
            shown.sort();
            shown
        };
        if (!self.optimizing || m.optimal) && !self.seen.insert(key) {
            return Err(format!("model {} was printed twice", m.number));
        }
        Ok(())
    }

    /// Whether the non-ground check runs.
    pub(crate) fn nonground_on(&self) -> bool {
        self.nonground.is_some()
    }

    fn projected(&self, ctl: &Control, a: aspire_engine::Atom) -> bool {
        match &ctl.options().solve.projection {
            aspire_solve::Projection::Atoms(v) => v.binary_search(&a).is_ok(),
            aspire_solve::Projection::Program => ctl
                .program()
                .projections
                .as_ref()
                .is_none_or(|p| p.contains(&a)),
            aspire_solve::Projection::None => true,
        }
    }
}

/// The non-ground check of the session's program, or `None` (said on standard error)
/// when it has no parsed program (aspif input) or the check cannot read it.
fn nonground(ctl: &Control) -> Option<aspire_verify::nonground::NonGround> {
    if ctl.kept_programs().is_empty() {
        return None;
    }
    match aspire_verify::nonground::NonGround::new(
        ctl.kept_programs(),
        &ctl.options().consts,
        ctl.symbols(),
    ) {
        Ok(mut ng) => {
            ng.set_cr_costs(!ctl.options().cr_subset);
            Some(ng)
        }
        Err(e) => {
            crate::eout!("*** Info : (aspire): --verify: {e}; only the ground check runs");
            None
        }
    }
}
