//! Optimisation and reading symbols: a small knapsack whose improving models are
//! printed with their costs, then the optimal model taken apart symbol by symbol
//! ([`SymbolRef`]) to total the weight of what was packed.
//!
//! ```text
//! cargo run -p aspire-engine --example optimise
//! ```

use aspire_engine::{Control, OptMode, Options, Select, SymbolRef};
use std::fmt::Write;

/// Items with a weight and a value; a capacity of 10; the value left behind is
/// minimised (the same as maximising the value packed).
const PROGRAM: &str = "
    item(map, 1, 15). item(tent, 6, 40). item(stove, 4, 25). item(food, 3, 30).
    item(camera, 2, 10).
    { pack(I) : item(I, _, _) }.
    :- #sum { W, I : pack(I), item(I, W, _) } > 10.
    #minimize { V, I : item(I, _, V), not pack(I) }.
    #show pack/1.
";

/// Runs the example and returns what it prints.
fn run() -> Result<String, String> {
    let mut options = Options::default();
    options.solve.opt_mode = OptMode::Opt;
    // The facts `item(…)` are symbolic atoms only when the grounder numbers every fact.
    options.ground.emit_all_facts = true;
    let mut ctl = Control::new(options);
    ctl.add("base", &[], PROGRAM).map_err(|e| e.to_string())?;
    ctl.ground().map_err(|e| e.to_string())?;
    let mut out = String::new();
    let mut best = Vec::new();
    let summary = ctl
        .solve(&[], &mut |ctl, model| {
            let view = ctl.view(model);
            best = view.symbols(Select::SHOWN);
            let _ = writeln!(out, "model {} cost {:?}", view.number(), view.cost());
            true
        })
        .map_err(|e| e.to_string())?;
    let _ = writeln!(out, "optimum proven: {}", summary.optimum_proven);

    // Take the optimal model apart: `pack(I)` has one argument, a constant; the
    // weight of `I` is the second argument of the fact `item(I, W, V)`.
    let mut packed = Vec::new();
    for &s in &best {
        if let SymbolRef::Fun { name, args, .. } = ctl.symbols().get(s)
            && ctl.symbols().str(name) == "pack"
            && let [item] = args
        {
            packed.push(*item);
        }
    }
    let mut names: Vec<String> = packed.iter().map(|&i| ctl.symbols().to_string(i)).collect();
    names.sort();
    let weight: i32 = ctl
        .symbolic_atoms()
        .by_signature("item", 3, true)
        .filter_map(|atom| match ctl.symbols().get(atom.symbol) {
            SymbolRef::Fun { args, .. } if packed.contains(&args[0]) => args[1].as_int(),
            _ => None,
        })
        .sum();
    let _ = writeln!(out, "packed {} (weight {weight})", names.join(", "));
    Ok(out)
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
    fn ends_with_the_proven_optimum() {
        let out = super::run().expect("the example runs");
        let lines: Vec<&str> = out.lines().collect();
        // The improving models' costs fall strictly; the last is the optimum: value
        // 120 in all, 85 packed (map, tent, food: weight 10), 35 left behind.
        let costs: Vec<i64> = lines[..lines.len() - 2]
            .iter()
            .map(|l| {
                let c = l.split_once("cost [").expect("a model line").1;
                c.trim_end_matches(']').parse().expect("one level")
            })
            .collect();
        assert!(costs.windows(2).all(|w| w[0] > w[1]), "{out}");
        assert_eq!(costs.last(), Some(&35), "{out}");
        assert_eq!(lines[lines.len() - 2], "optimum proven: true");
        assert_eq!(lines[lines.len() - 1], "packed food, map, tent (weight 10)");
    }
}
