//! The non-ground checker against clingo: on generated programs it accepts exactly
//! clingo's answer sets.
//!
//! For each seed, `generate::lp` makes a program (its clingo text: CR-rules are
//! translated into plain rules there; every other seed with the extended classes). clingo grounds it (its symbolic atoms are the
//! universe U) and enumerates every answer set with its shown symbols and costs. Then
//! the checker judges candidate models, all atoms given:
//!
//! - with |U| ≤ [`ALL_SUBSETS`], every subset of U, and it must accept exactly
//!   clingo's answer sets;
//! - otherwise clingo's answer sets (accepted) and every set one atom away from one
//!   (accepted iff it is an answer set too);
//! - every answer set again with clingo's shown symbols and cost vector (accepted),
//!   and with its cost changed (rejected).
//!
//! Nothing is shared with aspire's grounder or solver, so this tests the checker
//! alone. Skips, saying why, without clingo. `ASPIRE_VERIFY_NG_SEEDS=N` sets the count
//! (default 400), `ASPIRE_VERIFY_NG_FIRST_SEED=S` the first seed.

use aspire_program::{Symbol, SymbolTable};
use aspire_verify::generate::{LpConfig, lp_program};
use aspire_verify::nonground::{Claim, NgError, NonGround};
use serde_json::{Value, json};
use std::collections::BTreeSet;
use std::io::{BufRead, BufReader, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};

/// Up to this many atoms every subset of the universe is tried.
const ALL_SUBSETS: usize = 10;

struct Oracle {
    child: Child,
    stdin: ChildStdin,
    stdout: BufReader<ChildStdout>,
}

impl Oracle {
    fn start() -> Option<Oracle> {
        let ok = Command::new("python3")
            .args(["-c", "import clingo"])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        if !ok {
            eprintln!("skipping: `python3 -c 'import clingo'` fails (clingo is not installed)");
            return None;
        }
        let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/support/ng_oracle.py");
        let mut child = Command::new("python3")
            .arg(&script)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("python3 runs");
        let stdin = child.stdin.take().expect("piped");
        let stdout = BufReader::new(child.stdout.take().expect("piped"));
        Some(Oracle {
            child,
            stdin,
            stdout,
        })
    }

    fn ask(&mut self, text: &str) -> Value {
        writeln!(self.stdin, "{}", json!({"text": text})).expect("the oracle reads");
        self.stdin.flush().expect("the oracle reads");
        let mut line = String::new();
        self.stdout
            .read_line(&mut line)
            .expect("the oracle answers");
        serde_json::from_str(&line).expect("the oracle answers JSON")
    }
}

impl Drop for Oracle {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn strings(v: &Value) -> Vec<String> {
    v.as_array()
        .map(|a| {
            a.iter()
                .map(|x| x.as_str().unwrap_or_default().to_string())
                .collect()
        })
        .unwrap_or_default()
}

fn ints(v: &Value) -> Vec<i64> {
    v.as_array()
        .map(|a| a.iter().map(|x| x.as_i64().unwrap_or_default()).collect())
        .unwrap_or_default()
}

/// An answer set from clingo: all atoms, shown symbols, `(priority, cost)` pairs.
type OracleModel = (Vec<Symbol>, Vec<Symbol>, Vec<(i32, i64)>);

struct Tally {
    programs: u64,
    candidates: u64,
    answer_sets: u64,
    unparsed: u64,
    failures: Vec<String>,
}

fn env(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[test]
fn the_checker_accepts_exactly_clingos_answer_sets() {
    let Some(mut clingo) = Oracle::start() else {
        return;
    };
    let first = env("ASPIRE_VERIFY_NG_FIRST_SEED", 0);
    let count = env("ASPIRE_VERIFY_NG_SEEDS", 400);
    let mut t = Tally {
        programs: 0,
        candidates: 0,
        answer_sets: 0,
        unparsed: 0,
        failures: Vec::new(),
    };
    for seed in first..first + count {
        // Every other program has the extended classes (negated conditions, nested
        // terms, show conditions).
        let base = if seed % 2 == 0 {
            LpConfig::extended()
        } else {
            LpConfig::default()
        };
        let config = LpConfig {
            cr_rules: seed % 3 == 1,
            domain: if seed % 4 == 3 { 3 } else { 2 },
            ..base
        };
        let text = lp_program(seed, &config).clingo_text;
        let answer = clingo.ask(&text);
        if answer["ok"].as_bool() != Some(true) || answer["truncated"].as_bool() == Some(true) {
            continue;
        }
        t.programs += 1;
        if let Err(e) = judge_program(&text, &answer, &mut t) {
            t.failures.push(format!("seed {seed}: {e}\n{text}"));
        }
        if t.failures.len() >= 10 {
            break;
        }
    }
    eprintln!(
        "nonground vs clingo: {} programs ({} that aspire's parser rejects skipped), \
         {} candidate models ({} answer sets), {} failures",
        t.programs,
        t.unparsed,
        t.candidates,
        t.answer_sets,
        t.failures.len()
    );
    assert!(t.failures.is_empty(), "{}", t.failures.join("\n\n"));
}

fn judge_program(text: &str, answer: &Value, t: &mut Tally) -> Result<(), String> {
    let mut symbols = SymbolTable::new();
    let (_, parse) = aspire_syntax::parse_str("t.lp", text, symbols.strings_mut());
    if parse.diagnostics.has_errors() {
        // The checker reads what aspire's parser reads; a program it cannot parse is
        // a parser question (its own tests), not the checker's.
        t.unparsed += 1;
        return Ok(());
    }
    let parse_all = |symbols: &mut SymbolTable, v: &[String]| -> Vec<Symbol> {
        v.iter()
            .map(|a| symbols.parse(a).expect("clingo prints terms"))
            .collect()
    };
    let universe = parse_all(&mut symbols, &strings(&answer["universe"]));
    let models: Vec<OracleModel> = answer["models"]
        .as_array()
        .cloned()
        .unwrap_or_default()
        .iter()
        .map(|m| {
            let atoms = parse_all(&mut symbols, &strings(&m["atoms"]));
            let shown = parse_all(&mut symbols, &strings(&m["shown"]));
            let costs = ints(&m["priority"])
                .into_iter()
                .map(|p| p as i32)
                .zip(ints(&m["cost"]))
                .collect();
            (atoms, shown, costs)
        })
        .collect();
    let mut ng = NonGround::new(&[parse.program], &[], &symbols).map_err(|e| e.to_string())?;
    let key = |atoms: &[Symbol]| -> BTreeSet<u64> { atoms.iter().map(|s| s.to_bits()).collect() };
    let answer_sets: BTreeSet<BTreeSet<u64>> = models.iter().map(|(a, _, _)| key(a)).collect();
    let mut candidates: Vec<Vec<Symbol>> = Vec::new();
    if universe.len() <= ALL_SUBSETS {
        for mask in 0u32..1 << universe.len() {
            candidates.push(
                (0..universe.len())
                    .filter(|i| mask >> i & 1 == 1)
                    .map(|i| universe[i])
                    .collect(),
            );
        }
    } else {
        for (a, _, _) in &models {
            candidates.push(a.clone());
            for &x in &universe {
                let mut c: Vec<Symbol> = a.iter().copied().filter(|&y| y != x).collect();
                if c.len() == a.len() {
                    c.push(x);
                }
                candidates.push(c);
            }
        }
    }
    let name = |v: &[Symbol]| {
        let mut s: Vec<String> = v.iter().map(|&x| symbols.to_string(x)).collect();
        s.sort();
        format!("{{{}}}", s.join(" "))
    };
    for c in &candidates {
        t.candidates += 1;
        let expected = answer_sets.contains(&key(c));
        let got = ng.check(&Claim {
            atoms: c,
            shown: None,
            costs: None,
        });
        match (&got, expected) {
            (Ok(()), true) | (Err(NgError::Rejected(_)), false) => {}
            (Ok(()), false) => return Err(format!("accepts {}, not an answer set", name(c))),
            (Err(e), _) => return Err(format!("on {} (answer set: {expected}): {e}", name(c))),
        }
    }
    for (atoms, shown, costs) in &models {
        t.answer_sets += 1;
        let claim = Claim {
            atoms,
            shown: Some(shown),
            costs: Some(costs),
        };
        ng.check(&claim)
            .map_err(|e| format!("on the answer set {} with output: {e}", name(atoms)))?;
        if let Some(&(p, c)) = costs.first() {
            let mut wrong = costs.clone();
            wrong[0] = (p, c + 1);
            let r = ng.check(&Claim {
                costs: Some(&wrong),
                ..claim
            });
            if !matches!(r, Err(NgError::Rejected(_))) {
                return Err(format!("accepts a wrong cost for {}", name(atoms)));
            }
        }
    }
    Ok(())
}
