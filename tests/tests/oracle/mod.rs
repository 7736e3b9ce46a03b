//! Two referees for small programs that share no code with aspire's grounder.
//!
//! - [`stable_models`]: the answer sets of a propositional formula by definition
//!   (Ferraris, "Answer sets for propositional theories", LPNMR 2005): `X` is stable for
//!   `F` when `X` satisfies `F` and no proper subset of `X` satisfies the reduct `F^X`,
//!   which replaces every maximal subformula that `X` falsifies by `⊥`. The test writes
//!   each program twice, as clingo text and as the formula its construct means (a body
//!   conditional literal `l : c` is `c → l`, an aggregate is Ferraris' conjunction over
//!   the element sets that violate it, and so on), so a grounder that simplifies a
//!   construct wrongly cannot agree with the formula by sharing the mistake.
//! - [`clingo_batch`]: clingo 5's answers for many programs in one `python3` process
//!   (the clingo module; `None` when it is not installed, and the callers skip with a
//!   printed reason).
//!
//! Both report an [`Outcome`]: the sorted list of models (shown atoms, sorted), the
//! optimal ones with their cost under `--opt-mode=optN`, or the one consequence set under
//! `--enum-mode=brave|cautious`, so that the order in which a solver finds models does
//! not matter.

#![allow(dead_code)]

use std::io::Write;
use std::process::{Command, Stdio};

/// A propositional formula over atoms numbered `0..n` (at most 20).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum F {
    /// An atom.
    Atom(u8),
    /// `⊤`.
    Top,
    /// `⊥`.
    Bot,
    /// A conjunction (`⊤` when empty).
    And(Vec<F>),
    /// A disjunction (`⊥` when empty).
    Or(Vec<F>),
    /// An implication.
    Imp(Box<F>, Box<F>),
}

impl F {
    /// `¬f`, that is `f → ⊥`.
    pub fn not(f: F) -> F {
        F::Imp(Box::new(f), Box::new(F::Bot))
    }

    /// `f → g`.
    pub fn imp(f: F, g: F) -> F {
        F::Imp(Box::new(f), Box::new(g))
    }

    /// `a ∨ ¬a`: the choice of `a`.
    pub fn choice(a: u8) -> F {
        F::Or(vec![F::Atom(a), F::not(F::Atom(a))])
    }

    /// Whether the interpretation `x` (a bit set of true atoms) satisfies the formula.
    pub fn sat(&self, x: u32) -> bool {
        match self {
            F::Atom(a) => x & (1 << a) != 0,
            F::Top => true,
            F::Bot => false,
            F::And(fs) => fs.iter().all(|f| f.sat(x)),
            F::Or(fs) => fs.iter().any(|f| f.sat(x)),
            F::Imp(f, g) => !f.sat(x) || g.sat(x),
        }
    }

    /// The reduct with respect to `x`.
    fn reduct(&self, x: u32) -> F {
        if !self.sat(x) {
            return F::Bot;
        }
        match self {
            F::Atom(_) | F::Top | F::Bot => self.clone(),
            F::And(fs) => F::And(fs.iter().map(|f| f.reduct(x)).collect()),
            F::Or(fs) => F::Or(fs.iter().map(|f| f.reduct(x)).collect()),
            F::Imp(f, g) => F::imp(f.reduct(x), g.reduct(x)),
        }
    }
}

/// Ferraris' formula for an aggregate whose elements are `(weight, condition)` (distinct
/// tuples) and whose guards are the test `holds` on the sum of the weights: the
/// conjunction, over the sets `I` of elements whose sum violates the guards, of
/// `∧ I → ∨ (E \ I)`.
pub fn aggregate(elems: &[(i64, F)], holds: impl Fn(i64) -> bool) -> F {
    assert!(
        elems.len() <= 10,
        "an aggregate of the oracle has few elements"
    );
    let mut parts = Vec::new();
    for set in 0u32..(1 << elems.len()) {
        let sum: i64 = (0..elems.len())
            .filter(|i| set & (1 << i) != 0)
            .map(|i| elems[i].0)
            .sum();
        if holds(sum) {
            continue;
        }
        let (inside, outside): (Vec<_>, Vec<_>) =
            (0..elems.len()).partition(|i| set & (1 << i) != 0);
        let premise = F::And(inside.iter().map(|&i| elems[i].1.clone()).collect());
        let conclusion = F::Or(outside.iter().map(|&i| elems[i].1.clone()).collect());
        parts.push(F::imp(premise, conclusion));
    }
    F::And(parts)
}

/// The stable models of `f` over `n` atoms, as bit sets in increasing order.
pub fn stable_models(f: &F, n: usize) -> Vec<u32> {
    assert!(n <= 20, "the oracle enumerates 2^n interpretations");
    let mut out = Vec::new();
    for x in 0u32..(1 << n) {
        if !f.sat(x) {
            continue;
        }
        let r = f.reduct(x);
        // A proper subset of `x` that satisfies the reduct refutes stability.
        let mut y = x;
        let mut minimal = true;
        while y != 0 {
            y = (y - 1) & x;
            if r.sat(y) {
                minimal = false;
                break;
            }
        }
        if minimal {
            out.push(x);
        }
    }
    out
}

/// What a solver reports for one program, independent of the order of its models.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The models (each its shown atoms, sorted), sorted.
    Models(Vec<Vec<String>>),
    /// `--opt-mode=optN`: the optimal cost and the optimal models, sorted (no models:
    /// unsatisfiable).
    Optimal(Vec<i64>, Vec<Vec<String>>),
    /// `--enum-mode=brave|cautious`: the consequences (`None`: unsatisfiable).
    Consequences(Option<Vec<String>>),
    /// An error, with its first line.
    Error(String),
}

impl Outcome {
    /// The models outcome of unsorted models.
    pub fn models(mut ms: Vec<Vec<String>>) -> Outcome {
        for m in &mut ms {
            m.sort();
        }
        ms.sort();
        Outcome::Models(ms)
    }
}

const CLINGO_BATCH: &str = r#"
import json, sys
import clingo
out = []
for prog, args in json.load(sys.stdin):
    try:
        ctl = clingo.Control(["0", "-Wnone"] + args, logger=lambda c, m: None)
        ctl.add("base", [], prog)
        ctl.ground([("base", [])])
        models = []
        with ctl.solve(yield_=True) as h:
            for m in h:
                models.append((sorted(str(s) for s in m.symbols(shown=True)),
                               list(m.cost), m.optimality_proven))
            unsat = h.get().unsatisfiable
        if "--opt-mode=optN" in args:
            best = [m for m in models if m[2]]
            cost = best[0][1] if best else []
            out.append(["optimal", cost, sorted(m[0] for m in best)])
        elif any(a.startswith("--enum-mode=") for a in args):
            out.append(["consequences", None if unsat else models[-1][0]])
        else:
            out.append(["models", sorted(m[0] for m in models)])
    except Exception as e:
        out.append(["error", str(e).splitlines()[0] if str(e) else "error"])
print(json.dumps(out))
"#;

/// clingo's outcome for each `(program, arguments)`, or `None` when `python3` with the
/// clingo module is not available (the caller prints why it skips).
pub fn clingo_batch(cases: &[(String, Vec<String>)]) -> Option<Vec<Outcome>> {
    let ok = Command::new("python3")
        .args(["-c", "import clingo"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        return None;
    }
    let input = serde_json::to_string(
        &cases
            .iter()
            .map(|(p, a)| (p.as_str(), a))
            .collect::<Vec<_>>(),
    )
    .expect("the cases serialise");
    let mut child = Command::new("python3")
        .args(["-c", CLINGO_BATCH])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("python3 starts");
    child
        .stdin
        .take()
        .expect("stdin is piped")
        .write_all(input.as_bytes())
        .expect("the cases are written");
    let out = child.wait_with_output().expect("python3 finishes");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("the batch prints JSON");
    let strings = |v: &serde_json::Value| -> Vec<String> {
        v.as_array()
            .map(|a| {
                a.iter()
                    .filter_map(|s| s.as_str().map(str::to_string))
                    .collect()
            })
            .unwrap_or_default()
    };
    let models = |v: &serde_json::Value| -> Vec<Vec<String>> {
        v.as_array()
            .map(|a| a.iter().map(strings).collect())
            .unwrap_or_default()
    };
    Some(
        v.as_array()
            .expect("a list of outcomes")
            .iter()
            .map(|o| match o[0].as_str() {
                Some("models") => Outcome::models(models(&o[1])),
                Some("optimal") => {
                    let cost = o[1]
                        .as_array()
                        .map(|a| a.iter().filter_map(|c| c.as_i64()).collect())
                        .unwrap_or_default();
                    let Outcome::Models(ms) = Outcome::models(models(&o[2])) else {
                        unreachable!("models() gives models")
                    };
                    Outcome::Optimal(cost, ms)
                }
                Some("consequences") => Outcome::Consequences(if o[1].is_null() {
                    None
                } else {
                    let mut s = strings(&o[1]);
                    s.sort();
                    Some(s)
                }),
                _ => Outcome::Error(o[1].as_str().unwrap_or("").to_string()),
            })
            .collect(),
    )
}

/// aspire's outcome (grounder and solver through the engine, as `aspire ARGS FILE`
/// runs) for `program`, written to `dir/name.lp`.
pub fn aspire_outcome(dir: &std::path::Path, name: &str, program: &str, args: &str) -> Outcome {
    use aspire_tests::{Invocation, run_engine};
    let path = dir.join(format!("{name}.lp"));
    std::fs::write(&path, program).expect("the program can be written");
    let inv = Invocation::parse(args);
    let run = match run_engine(&path, &inv) {
        Ok(run) => run,
        Err(e) => return Outcome::Error(e.lines().next().unwrap_or("").to_string()),
    };
    let atoms = |m: &aspire_tests::RawModel| {
        let mut a = m.atoms.clone();
        a.sort();
        a
    };
    if args.contains("--enum-mode=") {
        return Outcome::Consequences(if run.sat == Some(false) {
            None
        } else {
            run.models.last().map(atoms)
        });
    }
    if args.contains("--opt-mode=optN") {
        let Outcome::Models(ms) =
            Outcome::models(run.models.iter().filter(|m| m.optimal).map(atoms).collect())
        else {
            unreachable!("models() gives models")
        };
        let cost = if ms.is_empty() {
            Vec::new()
        } else {
            run.costs.clone()
        };
        return Outcome::Optimal(cost, ms);
    }
    Outcome::models(run.models.iter().map(atoms).collect())
}

/// A fresh directory for the programs of one test.
pub fn scratch(test: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("aspire-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("the scratch directory can be created");
    dir
}

/// A default-negation sign.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sign {
    /// No sign.
    Pos,
    /// `not`.
    Not,
    /// `not not`.
    NotNot,
}

/// A literal over a named atom.
#[derive(Clone, Copy, Debug)]
pub struct Lit(pub Sign, pub &'static str);

/// A program written twice: as clingo text and as the formula it means.
#[derive(Default)]
pub struct Program {
    /// The clingo text.
    pub text: String,
    /// The atoms' names, by number.
    pub names: Vec<String>,
    /// The formula, as a conjunction of rules.
    pub rules: Vec<F>,
    /// `#show` statements: `(term, condition)`.
    pub shows: Vec<(String, F)>,
    /// Whether a `#show.` or `#show p/n.` hides the atoms that no statement shows
    /// (show terms alone do not, as in clingo).
    pub hide_atoms: bool,
    /// Weak constraints `(body, weight)` at one priority.
    pub weak: Vec<(F, i64)>,
}

impl Program {
    pub fn atom(&mut self, name: &str) -> F {
        let i = match self.names.iter().position(|n| n == name) {
            Some(i) => i,
            None => {
                self.names.push(name.to_string());
                self.names.len() - 1
            }
        };
        F::Atom(i as u8)
    }

    pub fn lit(&mut self, l: Lit) -> F {
        let a = self.atom(l.1);
        match l.0 {
            Sign::Pos => a,
            Sign::Not => F::not(a),
            Sign::NotNot => F::not(F::not(a)),
        }
    }

    pub fn conj(&mut self, c: &[Lit]) -> F {
        F::And(c.iter().map(|&l| self.lit(l)).collect())
    }

    pub fn say(&mut self, text: &str) {
        self.text.push_str(text);
        self.text.push(' ');
    }

    pub fn rule(&mut self, text: &str, f: F) {
        self.say(text);
        self.rules.push(f);
    }

    /// The oracle's outcome: the stable models, shown, with their optimum when the
    /// program has weak constraints.
    pub fn oracle(&self, mode: Mode) -> Outcome {
        let all = F::And(self.rules.clone());
        let models = stable_models(&all, self.names.len());
        let shown = |x: u32| -> Vec<String> {
            let mut s: Vec<String> = self
                .shows
                .iter()
                .filter(|(_, c)| c.sat(x))
                .map(|(t, _)| t.clone())
                .collect();
            if !self.hide_atoms {
                s.extend(
                    (0..self.names.len())
                        .filter(|&i| x & (1 << i) != 0)
                        .map(|i| self.names[i].clone()),
                );
            }
            s.sort();
            s.dedup();
            s
        };
        match mode {
            Mode::Models => return Outcome::models(models.into_iter().map(shown).collect()),
            Mode::Project => {
                let mut sets: Vec<Vec<String>> = models.into_iter().map(shown).collect();
                sets.sort();
                sets.dedup();
                return Outcome::models(sets);
            }
            Mode::Brave | Mode::Cautious => {
                let sets: Vec<Vec<String>> = models.into_iter().map(shown).collect();
                let Some(first) = sets.first() else {
                    return Outcome::Consequences(None);
                };
                let mut out: Vec<String> = if mode == Mode::Brave {
                    sets.iter().flatten().cloned().collect()
                } else {
                    first
                        .iter()
                        .filter(|s| sets.iter().all(|m| m.contains(s)))
                        .cloned()
                        .collect()
                };
                out.sort();
                out.dedup();
                return Outcome::Consequences(Some(out));
            }
            Mode::OptN => {}
        }
        let cost = |x: u32| -> i64 {
            self.weak
                .iter()
                .filter(|(b, _)| b.sat(x))
                .map(|(_, w)| w)
                .sum()
        };
        let Some(best) = models.iter().map(|&x| cost(x)).min() else {
            return Outcome::Optimal(Vec::new(), Vec::new());
        };
        let Outcome::Models(ms) = Outcome::models(
            models
                .into_iter()
                .filter(|&x| cost(x) == best)
                .map(shown)
                .collect(),
        ) else {
            unreachable!("models() gives models")
        };
        Outcome::Optimal(vec![best], ms)
    }
}

/// The clingo text of a literal.
pub fn text(l: Lit) -> String {
    match l.0 {
        Sign::Pos => l.1.to_string(),
        Sign::Not => format!("not {}", l.1),
        Sign::NotNot => format!("not not {}", l.1),
    }
}

/// The clingo text of a conjunction.
pub fn conj_text(c: &[Lit]) -> String {
    c.iter().map(|&l| text(l)).collect::<Vec<_>>().join(", ")
}

/// What a case asks the solvers for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// All answer sets.
    Models,
    /// The optimal answer sets (`--opt-mode=optN`).
    OptN,
    /// Brave consequences.
    Brave,
    /// Cautious consequences.
    Cautious,
    /// All answer sets projected onto the shown symbols (`--project`).
    Project,
}

impl Mode {
    /// The command line of the mode (clingo's and aspire's).
    pub fn args(self) -> &'static str {
        match self {
            Mode::Models => "0",
            Mode::OptN => "0 --opt-mode=optN",
            Mode::Brave => "0 --enum-mode=brave",
            Mode::Cautious => "0 --enum-mode=cautious",
            Mode::Project => "0 --project",
        }
    }
}

/// Runs every case through aspire and the two referees; panics with the first
/// disagreements.
pub fn check_all(test: &str, cases: Vec<(Program, Mode)>) {
    let dir = scratch(test);
    let mut failures = Vec::new();
    let mut got_all = Vec::with_capacity(cases.len());
    for (i, (p, mode)) in cases.iter().enumerate() {
        let got = aspire_outcome(&dir, &format!("c{i}"), &p.text, mode.args());
        let want = p.oracle(*mode);
        if got != want {
            failures.push(format!(
                "{}\n  formula: {want:?}\n  aspire:  {got:?}",
                p.text
            ));
        }
        got_all.push(got);
    }
    let batch: Vec<(String, Vec<String>)> = cases
        .iter()
        .map(|(p, mode)| {
            let a: Vec<String> = mode
                .args()
                .split_whitespace()
                .skip(1)
                .map(str::to_string)
                .collect();
            (p.text.clone(), a)
        })
        .collect();
    match clingo_batch(&batch) {
        None => eprintln!("{test}: skipped the clingo comparison: python3 has no clingo module"),
        Some(clingo) => {
            for ((p, _), (want, got)) in cases.iter().zip(clingo.iter().zip(&got_all)) {
                if want != got {
                    failures.push(format!("{}\n  clingo: {want:?}\n  aspire: {got:?}", p.text));
                }
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        failures.is_empty(),
        "{} of {} cases disagree; the first:\n{}",
        failures.len(),
        cases.len(),
        failures
            .iter()
            .take(8)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}
