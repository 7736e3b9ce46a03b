//! aspire's side of the large differential against clingo (`clingo_diff.rs`).
//!
//! A program runs in-process through `aspire_engine::Control` in one of the modes of
//! the comparison, configured as the CLI configures them (`--project`: onto the
//! `#project` atoms if the program has some, else onto the shown atoms; brave and
//! cautious consequences over the shown atoms), and under `--verify`'s checks: every
//! answer set passes the ground checker and the non-ground check (shown symbols and,
//! when optimising, costs included). The result has the shape of clingo's.

use aspire_engine::{Control, Options};
use aspire_solve::{EnumMode, Model, ModelKind, OptMode, Projection, SolveConfig};
use aspire_verify::nonground::{Claim, NgError, NonGround};
use std::time::Duration;

/// The longest one solve call may take.
pub const TIME_LIMIT: Duration = Duration::from_secs(20);

/// The most models one call may report (as clingo's side keeps).
pub const MAX_MODELS: usize = 2000;

/// A mode of the comparison (the clingo options in `clingo_batch.py`).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Mode {
    /// `0 --opt-mode=ignore`
    Enum,
    /// `0 --enum-mode=brave --opt-mode=ignore`
    Brave,
    /// `0 --enum-mode=cautious --opt-mode=ignore`
    Cautious,
    /// `0 --project --opt-mode=ignore`
    Project,
    /// `0 --opt-mode=optN`
    OptN,
}

impl Mode {
    /// The mode's name in `clingo_batch.py`.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Enum => "enum",
            Mode::Brave => "brave",
            Mode::Cautious => "cautious",
            Mode::Project => "project",
            Mode::OptN => "optN",
        }
    }

    /// The mode as command-line options.
    pub fn flags(self) -> &'static str {
        match self {
            Mode::Enum => "0 --opt-mode=ignore",
            Mode::Brave => "0 --enum-mode=brave --opt-mode=ignore",
            Mode::Cautious => "0 --enum-mode=cautious --opt-mode=ignore",
            Mode::Project => "0 --project --opt-mode=ignore",
            Mode::OptN => "0 --opt-mode=optN",
        }
    }
}

/// What one call printed: each model's shown symbols (sorted) and its costs.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Printed {
    /// The shown symbols of each model, in order.
    pub models: Vec<Vec<String>>,
    /// The cost vector of each model.
    pub costs: Vec<Vec<i64>>,
    /// More models than [`MAX_MODELS`].
    pub truncated: bool,
    /// Why the non-ground check could not decide the program, if it could not (not
    /// compared; counted).
    pub undecided: Option<String>,
}

/// Runs `text` in `mode`; `Err` for an error, a timeout, or a model `--verify` rejects.
pub fn run(text: &str, mode: Mode) -> Result<Printed, String> {
    let mut solve = SolveConfig {
        models: 0,
        ..SolveConfig::default()
    };
    solve.opt_mode = if mode == Mode::OptN {
        OptMode::OptN
    } else {
        OptMode::Ignore
    };
    solve.enum_mode = match mode {
        Mode::Brave => EnumMode::Brave,
        Mode::Cautious => EnumMode::Cautious,
        _ => EnumMode::Models,
    };
    let mut ctl = Control::new(Options {
        models: 0,
        solve,
        ..Options::default()
    });
    ctl.set_time_limit(Some(TIME_LIMIT));
    ctl.keep_programs();
    ctl.add_text("diff.lp", text);
    if let Err(e) = ctl.ground() {
        return Err(format!(
            "aspire: {e}: {}",
            ctl.diagnostics().render(ctl.sources()).trim_end()
        ));
    }
    let mut config = ctl.options().solve.clone();
    match mode {
        Mode::Project if ctl.program().projections.is_some() => {
            config.projection = Projection::Program;
        }
        Mode::Project => config.projection = Projection::Atoms(ctl.shown_atoms()),
        Mode::Brave | Mode::Cautious => config.consequence_atoms = Some(ctl.shown_atoms()),
        _ => {}
    }
    ctl.set_solve_config(config);
    let checker = aspire_verify::Checker::new(ctl.program());
    let mut out = Printed::default();
    let mut seen = std::collections::HashSet::new();
    let mut nonground = match NonGround::new(ctl.kept_programs(), &[], ctl.symbols()) {
        Ok(ng) => Some(ng),
        Err(e) => {
            out.undecided = Some(e.to_string());
            None
        }
    };
    let optimizing = mode == Mode::OptN && !ctl.program().minimizes.is_empty();
    let mut rejected: Option<String> = None;
    let mut on_model = |ctl: &Control, m: &Model| {
        let mut shown = ctl.shown_strings(m);
        shown.sort();
        // An answer set printed twice (projection: a projection printed twice) is
        // wrong, as `--verify` says.
        let key = if mode == Mode::Project {
            shown.clone()
        } else {
            ctl.model_atoms(m)
                .iter()
                .map(|&a| ctl.symbols().to_string(a))
                .collect()
        };
        if m.kind == ModelKind::AnswerSet && !(mode == Mode::OptN) && !seen.insert(key) {
            rejected = Some(format!("printed twice: {}", shown.join(" ")));
            return false;
        }
        if m.kind == ModelKind::AnswerSet {
            match verify(ctl, m, &checker, nonground.as_mut(), optimizing) {
                Ok(None) => {}
                Ok(Some(undecided)) => {
                    out.undecided.get_or_insert(undecided);
                    nonground = None;
                }
                Err(why) => {
                    rejected = Some(format!("--verify: {why}\n  {}", shown.join(" ")));
                    return false;
                }
            }
        }
        out.models.push(shown);
        out.costs.push(if optimizing {
            m.costs.clone()
        } else {
            Vec::new()
        });
        out.truncated = out.models.len() > MAX_MODELS;
        !out.truncated
    };
    let summary = ctl
        .solve(&[], &mut on_model)
        .map_err(|e| format!("aspire: {e}"))?;
    if let Some(r) = rejected {
        return Err(r);
    }
    if summary.interrupted {
        return Err(format!("aspire did not finish within {TIME_LIMIT:?}"));
    }
    Ok(out)
}

/// `--verify`'s two checks on one answer set: `Ok(Some(why))` when the non-ground
/// check cannot decide the program.
fn verify(
    ctl: &Control,
    m: &Model,
    checker: &aspire_verify::Checker,
    nonground: Option<&mut NonGround>,
    optimizing: bool,
) -> Result<Option<String>, String> {
    checker.check(&m.atoms).map_err(|why| {
        format!(
            "not an answer set of the ground program: {}",
            why.describe(ctl.program(), ctl.symbols())
        )
    })?;
    let Some(ng) = nonground else {
        return Ok(None);
    };
    let atoms = ctl.model_atoms(m);
    let shown = ctl.shown(m);
    let costs: Vec<(i32, i64)> = m
        .priorities
        .iter()
        .copied()
        .zip(m.costs.iter().copied())
        .collect();
    let claim = Claim {
        atoms: &atoms,
        shown: Some(&shown),
        costs: optimizing.then_some(&costs[..]),
    };
    match ng.check(&claim) {
        Ok(()) => Ok(None),
        Err(NgError::Rejected(why)) => Err(format!(
            "not an answer set of the non-ground program: {why}"
        )),
        Err(e) => Ok(Some(e.to_string())),
    }
}
