//! clingo's incremental mode, driven by `#include <incmode>.`
//!
//! The loop of clingo's built-in incmode script: step 0 grounds `base` and `check(0)`,
//! step t > 0 grounds `step(t)` and `check(t)`; before each solve the external `query(t)`
//! is set true and `query(t-1)` released. Each solve call prints its own `Solving...`
//! block; one result line and one summary (models summed, `Calls`) end the run.

use crate::args::{self, Args};
use crate::output::{Printer, Shown, Times};
use crate::run::{EXIT_PIPE, input_error, report};
use crate::solve::{
    arm, configure_solver, exit_code, ground_stop, ground_stopped, interrupt_of, summary_of,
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
    let mut interrupt = None;
    let costs_shown = args.opt_mode != args::OptMode::Ignore;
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
        if printer.solving().is_err() {
            return ExitCode::from(EXIT_PIPE);
        }
        let mut io_error = false;
        let mut number = 0;
        let r = ctl.solve(&[], &mut |ctl, m: &Model| {
            let t = start.elapsed().as_secs_f64();
            first_model.get_or_insert(t);
            number += 1;
            let out = Shown {
                number,
                symbols: ctl.shown_strings(m),
                costs: if costs_shown {
                    m.costs.clone()
                } else {
                    Vec::new()
                },
                time: printer.elapsed(),
                ..Shown::default()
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
            return ExitCode::from(EXIT_PIPE);
        }
        interrupt = interrupt_of(&summary);
        if printer.end_call().is_err() {
            return ExitCode::from(EXIT_PIPE);
        }
        calls += 1;
        total_models += summary.models;
        last = Some(summary);
        step += 1;
    }
    let Some(summary) = last else {
        return input_error(printer, start, "the incremental mode solved nothing");
    };
    let costs_shown = costs_shown && !ctl.program().minimizes.is_empty();
    let optimize = costs_shown && args.opt_mode != args::OptMode::Enum;
    let mut s = summary_of(
        &summary,
        costs_shown,
        optimize,
        args.opt_mode == args::OptMode::OptN,
    );
    let time = start.elapsed().as_secs_f64();
    s.models = total_models;
    s.calls = calls;
    s.interrupt = interrupt;
    s.winner = ctl.solver().map_or(0, |solver| solver.winner());
    s.times = Times {
        total: time,
        solve: time,
        model: first_model.unwrap_or(0.0),
        unsat: 0.0,
        cpu: crate::cpu::process_seconds(time),
    };
    if printer.summary(&s).is_err() {
        return ExitCode::from(EXIT_PIPE);
    }
    ExitCode::from(exit_code(&summary))
}
