//! clingo's incremental mode, driven by `#include <incmode>.`
//!
//! The loop of clingo's built-in incmode script: step 0 grounds `base` and `check(0)`,
//! step t > 0 grounds `step(t)` and `check(t)`; before each solve the external `query(t)`
//! is set true and `query(t-1)` released. Each solve call prints its own `Solving...`
//! block; one result line and one summary (models summed, `Calls`) end the run.

use crate::args::{self, Args};
use crate::output::{ModelOut, Printer, Summary};
use crate::run::{
    EXIT_ERROR, arm, configure_solver, exit_code, ground_stop, ground_stopped, input_error, report,
    say_interrupted, status,
};
use aspire_engine::{Control, Model, Satisfiability, SolveSummary};
use std::process::ExitCode;
use std::time::Instant;

/// clingo's incremental mode (`#include <incmode>.`): step 0 grounds `base` and
/// `check(0)`, step t > 0 grounds `step(t)` and `check(t)`; before each solve the external
/// `query(t)` is set true and `query(t-1)` released. The loop runs while `step < imax`
/// and (`step < imin` or the last result is not `istop`), with clingo's defaults
/// `imin = 1`, no `imax`, `istop = "SAT"`.
pub(crate) fn run(
    args: &Args,
    ctl: &mut Control,
    printer: &mut Printer,
    start: Instant,
) -> ExitCode {
    use aspire_engine::{ExternalValue, Part, Symbol};
    let mut total_models = 0;
    let mut calls = 0;
    let mut last: Option<SolveSummary> = None;
    let mut step: i32 = 0;
    let mut limits: Option<(i64, Option<i64>, String)> = None;
    let mut first_model: Option<f64> = None;
    loop {
        if let Some((imin, imax, istop)) = &limits {
            if imax.is_some_and(|m| step as i64 >= m) {
                break;
            }
            let reached = last.as_ref().is_some_and(|r| match istop.as_str() {
                "SAT" => r.result == Satisfiability::Sat,
                "UNSAT" => r.result == Satisfiability::Unsat,
                _ => r.result == Satisfiability::Unknown,
            });
            if step as i64 >= *imin && reached {
                break;
            }
        }
        let mut parts = Vec::new();
        let check = ctl.symbols_mut().strings_mut().intern("check");
        let query = ctl
            .symbols_mut()
            .function_str("query", &[Symbol::int(step)], false);
        parts.push(Part {
            name: check,
            args: vec![Symbol::int(step)],
        });
        if step > 0 {
            let prev = ctl
                .symbols_mut()
                .function_str("query", &[Symbol::int(step - 1)], false);
            if let Err(e) = ctl.assign_external(prev, ExternalValue::Release) {
                return input_error(printer, start, &e.to_string());
            }
            let name = ctl.symbols_mut().strings_mut().intern("step");
            parts.push(Part {
                name,
                args: vec![Symbol::int(step)],
            });
        } else {
            parts.push(Part::base(ctl.symbols_mut()));
        }
        ctl.set_ground_stop(ground_stop(args, start));
        let grounded = ctl.ground_parts(&parts).map(|_| ());
        let diags = ctl.take_diagnostics();
        report(&diags, ctl.sources(), &args.warnings);
        if let Err(e) = grounded {
            if let Some(code) = ground_stopped(&e, printer, start) {
                return code;
            }
            return input_error(printer, start, &e.to_string());
        }
        if limits.is_none() {
            let imin = ctl
                .constant("imin")
                .and_then(|s| s.as_int())
                .map_or(1, i64::from);
            let imax = ctl.constant("imax").and_then(|s| s.as_int()).map(i64::from);
            let istop = match ctl.constant("istop") {
                Some(s) => match ctl.symbols().get(s) {
                    aspire_engine::SymbolRef::Str(id) => ctl.symbols().str(id).to_string(),
                    _ => ctl.symbols().to_string(s),
                },
                None => "SAT".to_string(),
            };
            limits = Some((imin, imax, istop));
        }
        if let Err(e) = ctl.assign_external(query, ExternalValue::True) {
            return input_error(printer, start, &e.to_string());
        }
        configure_solver(args, ctl);
        if let Err(e) = arm(args, ctl) {
            return input_error(printer, start, &e.to_string());
        }
        let _ = printer.solving();
        let mut io_error = false;
        let r = ctl.solve(&[], &mut |ctl, m: &Model| {
            let t = start.elapsed().as_secs_f64();
            first_model.get_or_insert(t);
            let out = ModelOut {
                symbols: ctl.shown_strings(m),
                costs: m.costs.clone(),
                time: t,
            };
            if printer.model(out).is_err() {
                io_error = true;
                return false;
            }
            true
        });
        let summary = match r {
            Ok(s) => s,
            Err(e) => return input_error(printer, start, &e.to_string()),
        };
        if io_error {
            return ExitCode::from(EXIT_ERROR);
        }
        say_interrupted(&summary);
        calls += 1;
        total_models += summary.models;
        last = Some(summary);
        step += 1;
    }
    let Some(summary) = last else {
        return input_error(printer, start, "the incremental mode solved nothing");
    };
    let optimizing = !ctl.program().minimizes.is_empty() && args.opt_mode != args::OptMode::Ignore;
    let st = status(&summary, optimizing, args.opt_mode == args::OptMode::Enum);
    let _ = printer.result(st);
    let time = start.elapsed().as_secs_f64();
    let s = Summary {
        models: total_models,
        exhausted: summary.exhausted,
        calls,
        time,
        solve_time: time,
        first_model_time: first_model.unwrap_or(0.0),
        cpu_time: crate::cpu::process_seconds(time),
        ..Summary::default()
    };
    let _ = printer.summary(st, &s, false);
    ExitCode::from(exit_code(&summary))
}
