//! Multi-shot incremental planning: a robot on a line of cells looks for the shortest
//! plan to its goal, grounding one time step more per round (`#program step(t)`), with
//! an external atom per step that switches the goal test on for the current horizon
//! only; then assumptions ask what-if questions of the final program, and the
//! unsatisfiable core of a failed question names the assumptions to blame.
//!
//! ```text
//! cargo run -p aspire-engine --example incremental
//! ```

use aspire_engine::{Control, ExternalValue, Options, Part, Satisfiability, Select, Symbol};
use std::fmt::Write;

/// The planning problem: cells 0..4, the robot at 0, the goal at 3; a door between
/// cells 1 and 2 that is closed unless the external `open` is true.
const PROGRAM: &str = "
    #program base.
    cell(0..4). at(0, 0). goal(3). dir(left; right).
    #external open.
    #program step(t).
    { move(t, D) : dir(D) } 1.
    at(t, P + 1) :- at(t - 1, P), move(t, right), cell(P + 1).
    at(t, P - 1) :- at(t - 1, P), move(t, left), cell(P - 1).
    at(t, P) :- at(t - 1, P), not move(t, left), not move(t, right).
    % The door between cells 1 and 2.
    :- move(t, right), at(t - 1, 1), not open.
    #external query(t).
    :- query(t), goal(G), not at(t, G).
    #show move/2.
";

/// Runs the example and returns what it prints.
fn run() -> Result<String, String> {
    let mut out = String::new();
    let mut ctl = Control::new(Options::default());
    ctl.add("base", &[], PROGRAM).map_err(|e| e.to_string())?;
    ctl.ground().map_err(|e| e.to_string())?;
    let open = ctl.symbols_mut().constant_str("open", false);
    let step = ctl.symbols_mut().strings_mut().intern("step");
    let mut plan = Vec::new();
    let horizon = 'search: {
        for t in 1..=10 {
            let part = Part {
                name: step,
                args: vec![Symbol::int(t)],
            };
            ctl.ground_parts(&[part]).map_err(|e| e.to_string())?;
            // The goal test of the previous horizon is off for good, this one's on.
            if t > 1 {
                let before = ctl
                    .symbols_mut()
                    .function_str("query", &[Symbol::int(t - 1)], false);
                ctl.release_external(before).map_err(|e| e.to_string())?;
            }
            let query = ctl
                .symbols_mut()
                .function_str("query", &[Symbol::int(t)], false);
            ctl.assign_external(query, ExternalValue::True)
                .map_err(|e| e.to_string())?;
            // The door is open in this search.
            ctl.assign_external(open, ExternalValue::True)
                .map_err(|e| e.to_string())?;
            let summary = ctl
                .solve(&[], &mut |ctl, model| {
                    plan = shown(ctl, model);
                    true
                })
                .map_err(|e| e.to_string())?;
            let _ = writeln!(out, "horizon {t}: {:?}", summary.result);
            if summary.result == Satisfiability::Sat {
                break 'search t;
            }
        }
        return Err("no plan within 10 steps".to_string());
    };
    let _ = writeln!(out, "plan of length {horizon}: {}", plan.join(" "));

    // What if the robot may not move at step 1? An assumption holds for one call.
    let first = ctl
        .symbols_mut()
        .parse("move(1,right)")
        .map_err(|e| format!("{e:?}"))?;
    let first = ctl.atom_of(first).ok_or("move(1,right) is an atom")?.neg();
    let summary = ctl
        .solve(&[first], &mut |_, _| true)
        .map_err(|e| e.to_string())?;
    let _ = writeln!(out, "without move(1,right): {:?}", summary.result);

    // With the door closed the goal is out of reach: the core says the door is to
    // blame, not the other assumption.
    ctl.assign_external(open, ExternalValue::Free)
        .map_err(|e| e.to_string())?;
    let open_atom = ctl.atom_of(open).ok_or("open is an atom")?;
    let last = ctl
        .symbols_mut()
        .parse("move(3,right)")
        .map_err(|e| format!("{e:?}"))?;
    let last = ctl.atom_of(last).ok_or("move(3,right) is an atom")?.pos();
    let assumptions = [last, open_atom.neg()];
    let summary = ctl
        .solve(&assumptions, &mut |_, _| true)
        .map_err(|e| e.to_string())?;
    let core = ctl.unsat_core().unwrap_or_default();
    let names: Vec<String> = core
        .iter()
        .map(|l| {
            let name = ctl
                .symbol_of(l.atom())
                .map(|s| ctl.symbols().to_string(s))
                .unwrap_or_else(|| format!("#{}", l.atom().get()));
            if l.is_positive() {
                name
            } else {
                format!("not {name}")
            }
        })
        .collect();
    let _ = writeln!(
        out,
        "door closed: {:?}, core: {}",
        summary.result,
        names.join(", ")
    );
    Ok(out)
}

/// The shown symbols of a model, sorted.
fn shown(ctl: &Control, model: &aspire_engine::Model) -> Vec<String> {
    let mut v: Vec<String> = ctl
        .view(model)
        .symbols(Select::SHOWN)
        .iter()
        .map(|&s| ctl.symbols().to_string(s))
        .collect();
    v.sort();
    v
}

fn main() {
    match run() {
        Ok(out) => print!("{out}"),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn finds_the_shortest_plan_and_the_core() {
        let out = super::run().expect("the example runs");
        assert_eq!(
            out,
            "horizon 1: Unsat\n\
             horizon 2: Unsat\n\
             horizon 3: Sat\n\
             plan of length 3: move(1,right) move(2,right) move(3,right)\n\
             without move(1,right): Unsat\n\
             door closed: Unsat, core: not open\n"
        );
    }
}
