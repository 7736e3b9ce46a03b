//! The native side of the differential test: aspire's grounder and solver.
//!
//! Two entry points, one per kind of input:
//!
//! - [`ground_lp`] and [`solve_lp`] run a non-ground program through
//!   `aspire_engine::Control`, exactly the path of the `aspire` CLI (grounder, then
//!   solver; `--cr-mode=subset` through `Control::solve_subset_minimal`; brave and
//!   cautious consequences and `--project` onto the shown output configured as the CLI
//!   configures them), with the session keeping its parsed programs and naming every
//!   fact (`Control::keep_programs`, the mode of `--verify`), so that every answer set
//!   is also checked against the non-ground program (`verify::nonground`), its shown
//!   symbols and costs included; [`Task::Plain`] enumerates without that mode, so the
//!   ordinary path is compared too;
//! - [`solve_ground`] hands a ground program straight to `aspire_solve::Solver`.
//!
//! Every solve call has a time limit ([`TIME_LIMIT`]): a program that makes the solver
//! loop is reported as a failure, not a hung test. A model is kept whole (all true
//! atoms, with its costs and whether the solver called it optimal), so the judge can
//! check it against the independent checker.

use aspire_engine::{Control, Options};
use aspire_program::{GroundProgram, SymbolTable};
use aspire_solve::{
    EnumMode, Model, ModelKind, OptMode, OptStrategy, Projection, SolveConfig, SolveSummary, Solver,
};
use aspire_verify::nonground::{Claim, NgError, NonGround};
use std::time::Duration;

/// The longest a single solve call may take on these tiny programs.
pub const TIME_LIMIT: Duration = Duration::from_secs(20);

/// The most models a call may report before the test calls it runaway.
pub const MAX_MODELS: usize = 200_000;

/// What a solve call should do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Task {
    /// Enumerate every answer set, minimize statements ignored (`--opt-mode=ignore`).
    Enumerate,
    /// Enumerate one representative per projected answer set (`--project`).
    Project,
    /// Find the optimum and enumerate the optimal models (`--opt-mode=optN`).
    OptN(OptStrategy),
    /// Find one optimal model (`--opt-mode=opt`).
    Opt(OptStrategy),
    /// `--cr-mode=subset`: the answer sets whose applied CR-rules are ⊆-minimal.
    CrSubset,
    /// `--enum-mode=brave`: the shown symbols of some answer set.
    Brave,
    /// `--enum-mode=cautious`: the shown symbols of every answer set.
    Cautious,
    /// `--project` without `#project`: one answer set per distinct shown output.
    ProjectShow,
    /// Enumerate every answer set without `--verify`'s mode (facts not numbered).
    Plain,
}

impl Task {
    /// The task as CLI options, for failure reports.
    pub fn flags(self) -> &'static str {
        match self {
            Task::Enumerate => "0 --opt-mode=ignore",
            Task::Project => "0 --opt-mode=ignore --project",
            Task::OptN(OptStrategy::Bb) => "0 --opt-mode=optN --opt-strategy=bb",
            Task::OptN(OptStrategy::Usc) => "0 --opt-mode=optN --opt-strategy=usc",
            Task::Opt(OptStrategy::Bb) => "1 --opt-mode=opt --opt-strategy=bb",
            Task::Opt(OptStrategy::Usc) => "1 --opt-mode=opt --opt-strategy=usc",
            Task::CrSubset => "0 --cr-mode=subset",
            Task::Brave => "0 --enum-mode=brave --opt-mode=ignore",
            Task::Cautious => "0 --enum-mode=cautious --opt-mode=ignore",
            Task::ProjectShow => "0 --project=show --opt-mode=ignore",
            Task::Plain => "0 --opt-mode=ignore (without --verify)",
        }
    }

    fn config(self) -> SolveConfig {
        let mut c = SolveConfig {
            models: 0,
            ..SolveConfig::default()
        };
        match self {
            Task::Enumerate | Task::CrSubset | Task::Plain | Task::ProjectShow => {
                c.opt_mode = OptMode::Ignore
            }
            Task::Brave => {
                c.opt_mode = OptMode::Ignore;
                c.enum_mode = EnumMode::Brave;
            }
            Task::Cautious => {
                c.opt_mode = OptMode::Ignore;
                c.enum_mode = EnumMode::Cautious;
            }
            Task::Project => {
                c.opt_mode = OptMode::Ignore;
                c.projection = Projection::Program;
            }
            Task::OptN(s) => {
                c.opt_mode = OptMode::OptN;
                c.opt_strategy = s;
            }
            Task::Opt(s) => {
                c.opt_mode = OptMode::Opt;
                c.opt_strategy = s;
            }
        }
        c
    }
}

/// The models and summary of one solve call.
#[derive(Clone, Debug)]
pub struct Run {
    /// Every reported model, in order.
    pub models: Vec<Model>,
    /// The solver's summary.
    pub summary: SolveSummary,
    /// The shown symbols of each model, printed and sorted.
    pub shown: Vec<Vec<String>>,
    /// What the non-ground check said about the models it rejected.
    pub nonground: Vec<String>,
    /// Why the non-ground check could not decide this program, if it could not.
    pub undecided: Option<String>,
}

/// Grounds `text` with aspire's grounder (in `--verify`'s mode, as [`solve_lp`]): the
/// ground program and its symbols, or the rendered diagnostics.
pub fn ground_lp(text: &str) -> Result<(GroundProgram, SymbolTable), String> {
    let mut ctl = Control::new(Options {
        models: 0,
        ..Options::default()
    });
    ctl.keep_programs();
    ctl.add_text("differential.lp", text);
    match ctl.ground() {
        Ok(_) => Ok((ctl.program().clone(), ctl.symbols().clone())),
        Err(e) => Err(format!(
            "grounding failed ({e}):\n{}",
            ctl.diagnostics().render(ctl.sources())
        )),
    }
}

/// Runs `text` through `Control` (ground, then solve) for `task`, checking every
/// answer set against the non-ground program (but for [`Task::Plain`]).
pub fn solve_lp(text: &str, task: Task) -> Result<Run, String> {
    let config = task.config();
    let mut ctl = Control::new(Options {
        models: 0,
        solve: config,
        cr_subset: task == Task::CrSubset,
        ..Options::default()
    });
    ctl.set_time_limit(Some(TIME_LIMIT));
    if task != Task::Plain {
        ctl.keep_programs();
    }
    ctl.add_text("differential.lp", text);
    ctl.ground().map_err(|e| format!("grounding failed: {e}"))?;
    // The atoms of the program the judge's witnesses see ([`ground_lp`] makes the same
    // one). `shown_atoms` below gives every compound output condition an atom of its
    // own after these, defined by one rule each: a conservative extension, so what a
    // model says about the grounded atoms must still be an answer set of that program,
    // and the shown outputs (which the judge compares too) say whether the new atoms
    // were right.
    let grounded = ctl.program().atom_count;
    // What the CLI configures once the output table is known.
    let mut config = ctl.options().solve.clone();
    match task {
        Task::Brave | Task::Cautious => config.consequence_atoms = Some(ctl.shown_atoms()),
        Task::ProjectShow => config.projection = Projection::Atoms(ctl.shown_atoms()),
        _ => {}
    }
    ctl.set_solve_config(config);
    // A program the non-ground check cannot decide is said so in the run (and counted
    // by the family's summary), not failed: the ground check still judges it.
    let mut undecided = None;
    let mut nonground = match task {
        Task::Plain => None,
        _ => match NonGround::new(ctl.kept_programs(), &[], ctl.symbols()) {
            Ok(ng) => Some(ng),
            Err(e) => {
                undecided = Some(e.to_string());
                None
            }
        },
    };
    if let Some(ng) = &mut nonground {
        ng.set_cr_costs(task != Task::CrSubset);
    }
    let costed = matches!(task, Task::OptN(_) | Task::Opt(_));
    let mut models = Vec::new();
    let mut shown = Vec::new();
    let mut rejected = Vec::new();
    let mut on_model = |ctl: &Control, m: &Model| {
        models.push(m.clone());
        let mut s = ctl.shown_strings(m);
        s.sort();
        if let Some(ng) = &mut nonground
            && m.kind == ModelKind::AnswerSet
        {
            let atoms = ctl.model_atoms(m);
            let symbols = ctl.shown(m);
            let costs: Vec<(i32, i64)> = m
                .priorities
                .iter()
                .copied()
                .zip(m.costs.iter().copied())
                .collect();
            let claim = Claim {
                atoms: &atoms,
                shown: Some(&symbols),
                costs: costed.then_some(&costs[..]),
            };
            match ng.check(&claim) {
                Ok(()) => {}
                Err(NgError::Rejected(why)) => rejected.push(format!(
                    "the non-ground check rejects {{{}}}: {why}",
                    atoms
                        .iter()
                        .map(|&a| ctl.symbols().to_string(a))
                        .filter(|a| !a.starts_with('#'))
                        .collect::<Vec<_>>()
                        .join(" ")
                )),
                Err(e) => undecided = Some(e.to_string()),
            }
        }
        shown.push(s);
        models.len() < MAX_MODELS
    };
    let summary = if task == Task::CrSubset {
        let atoms = ctl.cr_atoms();
        ctl.solve_subset_minimal(&atoms, &[], &mut on_model)
    } else {
        ctl.solve(&[], &mut on_model)
    }
    .map_err(|e| format!("solving failed: {e}"))?;
    let mut run = finish(models, summary, task)?;
    for m in &mut run.models {
        m.atoms.retain(|a| a.get() <= grounded);
    }
    run.shown = shown;
    run.nonground = rejected;
    run.undecided = undecided;
    Ok(run)
}

/// Solves the ground program `p` with `aspire_solve::Solver` for `task`.
pub fn solve_ground(p: &GroundProgram, task: Task) -> Result<Run, String> {
    let mut solver = Solver::new(p, &task.config()).map_err(|e| format!("Solver::new: {e}"))?;
    solver.set_time_limit(Some(TIME_LIMIT));
    let mut models = Vec::new();
    let summary = solver.solve(&[], &mut |m| {
        models.push(m.clone());
        models.len() < MAX_MODELS
    });
    finish(models, summary, task)
}

fn finish(models: Vec<Model>, summary: SolveSummary, task: Task) -> Result<Run, String> {
    if summary.interrupted {
        return Err(format!(
            "the solver did not finish within {TIME_LIMIT:?} ({} models so far)",
            models.len()
        ));
    }
    if models.len() >= MAX_MODELS {
        return Err(format!("more than {MAX_MODELS} models"));
    }
    let complete = match task {
        Task::Opt(_) => summary.optimum_proven || models.is_empty(),
        _ => summary.exhausted,
    };
    if !complete {
        return Err(format!(
            "the solver stopped without exhausting the search: {summary:?}"
        ));
    }
    Ok(Run {
        models,
        summary,
        shown: Vec::new(),
        nonground: Vec::new(),
        undecided: None,
    })
}
