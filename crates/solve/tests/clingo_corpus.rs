//! The conformance corpus, grounded by clingo and solved by aspire-solve: every answer
//! set, optimum and optimal-model set must equal clingo's.
//!
//! Skips with a printed reason when `../shared` or the clingo module is absent.

mod support;

use std::path::{Path, PathBuf};

use aspire_program::{Atom, GroundProgram};
use aspire_solve::{OptMode, OptStrategy, Projection, SolveConfig};
use support::{Reference, read_aspif, references, shared_dir, solve_all};

fn lp_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            lp_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "lp") {
            out.push(p);
        }
    }
}

fn cmd_args(lp: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(lp.with_extension("cmd")).unwrap_or_default();
    let words: Vec<&str> = text.split_whitespace().collect();
    let mut out = Vec::new();
    for (i, w) in words.iter().enumerate() {
        if (*w == "-c" || *w == "--const") && i + 1 < words.len() {
            out.push("-c".to_string());
            out.push(words[i + 1].to_string());
        } else if w.starts_with("--const=") || *w == "--project" {
            out.push(w.to_string());
        }
    }
    out
}

fn projection(p: &GroundProgram, args: &[String]) -> Projection {
    if !args.iter().any(|a| a == "--project") {
        return Projection::None;
    }
    if p.projections.is_some() {
        return Projection::Program;
    }
    let mut atoms: Vec<Atom> = p
        .outputs
        .iter()
        .flat_map(|o| o.condition.iter().map(|l| l.atom()))
        .collect();
    atoms.sort_unstable();
    atoms.dedup();
    Projection::Atoms(atoms)
}

fn check_models(r: &Reference, args: &[String], failures: &mut Vec<String>) -> Option<bool> {
    let (p, symbols) = read_aspif(r.aspif.as_ref()?)?;
    if std::env::var("ASPIRE_TRACE").is_ok() {
        eprintln!("checking {}", r.file);
    }
    if !r.exhausted {
        return None;
    }
    let has_min = !p.minimizes.is_empty();
    let config = SolveConfig {
        models: 0,
        projection: projection(&p, args),
        opt_mode: OptMode::Enum,
        ..SolveConfig::default()
    };
    let (mut got, _, summary) = solve_all(&p, &symbols, &config);
    got.sort();
    if got != r.models || !summary.exhausted {
        failures.push(format!(
            "{}: {} models, clingo {}",
            r.file,
            got.len(),
            r.models.len()
        ));
    }
    Some(has_min)
}

/// Checks the optimal models under `strategy`; `budgets.0` 1 makes core-guided search
/// finish every level by branch-and-bound right after its first core (the
/// core-boosted path); a small `budgets.1` (the level's budget) switches after a few
/// cores.
fn check_optn(
    r: &Reference,
    strategy: OptStrategy,
    budgets: (u64, u64),
    failures: &mut Vec<String>,
) {
    let (core_budget, core_level_budget) = budgets;
    let Some((p, symbols)) = r.aspif.as_ref().and_then(|a| read_aspif(a)) else {
        return;
    };
    let config = SolveConfig {
        models: 0,
        opt_mode: OptMode::OptN,
        opt_strategy: strategy,
        core_budget,
        core_level_budget,
        ..SolveConfig::default()
    };
    let (got, models, summary) = solve_all(&p, &symbols, &config);
    let mut optimal: Vec<Vec<String>> = got
        .iter()
        .zip(&models)
        .filter(|(_, m)| m.optimal)
        .map(|(g, _)| g.clone())
        .collect();
    optimal.sort();
    let costs = models.last().map(|m| m.costs.clone());
    if optimal != r.models
        || (r.costs.is_some() && costs != r.costs)
        || (r.models.is_empty() != (summary.models == 0))
    {
        failures.push(format!(
            "{} ({strategy:?}, budgets {core_budget}/{core_level_budget}): {} optimal models with costs {costs:?}, clingo {} with {:?}",
            r.file,
            optimal.len(),
            r.models.len(),
            r.costs
        ));
    }
}

#[test]
fn corpus_answer_sets_and_optima_equal_clingos() {
    let Some(shared) = shared_dir() else { return };
    if !support::have_clingo() {
        return;
    }
    let mut files = Vec::new();
    lp_files(&shared.join("conformance/clingo-tests"), &mut files);
    let jobs: Vec<(String, &str, Vec<String>)> = files
        .iter()
        .map(|f| (f.display().to_string(), "models", cmd_args(f)))
        .collect();
    let refs = references(&jobs);
    let mut failures = Vec::new();
    let mut checked = 0;
    let mut opt_jobs = Vec::new();
    for (r, job) in refs.iter().zip(&jobs) {
        if let Some(has_min) = check_models(r, &job.2, &mut failures) {
            checked += 1;
            if has_min && !job.2.iter().any(|a| a == "--project") {
                opt_jobs.push((job.0.clone(), "optn", job.2.clone()));
            }
        }
    }
    let opt_refs = references(&opt_jobs);
    for r in &opt_refs {
        if r.exhausted {
            let d = SolveConfig::default();
            check_optn(r, OptStrategy::Bb, (0, 0), &mut failures);
            check_optn(
                r,
                OptStrategy::Usc,
                (d.core_budget, d.core_level_budget),
                &mut failures,
            );
            check_optn(r, OptStrategy::Usc, (1, 0), &mut failures);
            check_optn(r, OptStrategy::Usc, (d.core_budget, 8), &mut failures);
        }
    }
    eprintln!(
        "checked {checked} programs ({} with optimisation)",
        opt_refs.len()
    );
    assert!(
        failures.is_empty(),
        "{} differences:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(checked > 150, "most of the corpus is checked ({checked})");
}
