//! `#show` terms under every kind of condition, in every mode that reads the shown
//! symbols rather than the answer sets: brave and cautious consequences and projection.
//!
//! A shown symbol is brave when some answer set shows it, cautious when every one does,
//! and `--project` reports each distinct set of shown symbols once. Consequences and
//! projection are computed over one atom per symbol, so a condition that is not one
//! positive atom (`#show x : not r.`, a conjunction, several statements for one term)
//! must be turned into such an atom; once only the one-positive-atom outputs were kept,
//! and `{r}. #show x : not r.` had `x` as a cautious consequence.
//!
//! Each case is checked against the oracle (the stable models of the program's formula,
//! shown by the conditions' truth) and against clingo when its Python module is
//! installed, for text input and for the same program as aspif (clingo's grounding of
//! it, read by `aspire` as clasp would).

mod oracle;

use oracle::{F, Lit, Mode, Program, Sign, check_all, conj_text, scratch};
use std::process::Command;

/// The conditions a show term gets (one statement per inner list).
fn conditions() -> Vec<Vec<Vec<Lit>>> {
    use Sign::*;
    vec![
        vec![vec![Lit(Pos, "r")]],
        vec![vec![Lit(Not, "r")]],
        vec![vec![Lit(NotNot, "r")]],
        vec![vec![Lit(Pos, "r"), Lit(Pos, "q")]],
        vec![vec![Lit(Pos, "r"), Lit(Not, "q")]],
        vec![vec![Lit(Not, "r"), Lit(Not, "q")]],
        vec![vec![Lit(Pos, "r")], vec![Lit(Not, "r")]],
        vec![vec![Lit(Pos, "r")], vec![Lit(Pos, "q")]],
        vec![vec![Lit(Not, "r")], vec![Lit(Pos, "q"), Lit(Not, "q")]],
        // An empty condition (the term is always shown) and a fact's condition.
        vec![vec![]],
        vec![vec![Lit(Pos, "f")]],
        vec![vec![Lit(Not, "f")], vec![Lit(Not, "r")]],
    ]
}

/// The programs deciding `r` and `q`.
fn background(p: &mut Program, k: usize) {
    let (r, q, f) = (p.atom("r"), p.atom("q"), p.atom("f"));
    let idx = |a: &F| match a {
        F::Atom(i) => *i,
        _ => unreachable!("an atom"),
    };
    p.rule("f.", f);
    match k {
        0 => {
            p.rule("{r}.", F::choice(idx(&r)));
            p.rule("{q}.", F::choice(idx(&q)));
        }
        1 => {
            p.rule("{r}.", F::choice(idx(&r)));
            p.rule("q :- not r.", F::imp(F::not(r), q));
        }
        2 => {
            p.rule("r.", r);
            p.rule("{q}.", F::choice(idx(&q)));
        }
        _ => {
            // No answer set.
            p.rule("{r}.", F::choice(idx(&r)));
            p.rule(":- not r.", F::not(F::not(r.clone())));
            p.rule(":- r.", F::not(r));
        }
    }
}

fn cases() -> Vec<(Program, Mode)> {
    let mut out = Vec::new();
    for conds in conditions() {
        for bg in 0..4 {
            // With `#show q/0.` and without (then only `x` is shown).
            for show_q in [false, true] {
                for mode in [Mode::Models, Mode::Brave, Mode::Cautious, Mode::Project] {
                    let mut p = Program::default();
                    background(&mut p, bg);
                    for c in &conds {
                        if c.is_empty() {
                            p.say("#show x.");
                        } else {
                            p.say(&format!("#show x : {}.", conj_text(c)));
                        }
                        let cf = p.conj(c);
                        p.shows.push(("x".into(), cf));
                    }
                    if show_q {
                        p.say("#show q/0.");
                        let q = p.atom("q");
                        p.shows.push(("q".into(), q));
                        p.hide_atoms = true;
                    }
                    out.push((p, mode));
                }
            }
        }
    }
    out
}

#[test]
fn show_conditions_under_consequences_and_projection() {
    check_all("show-conditions", cases());
}

/// The same programs as aspif, grounded by clingo: the output table of aspif input has
/// arbitrary conditions too.
#[test]
fn show_conditions_from_aspif() {
    let python = Command::new("python3")
        .args(["-c", "import clingo"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !python {
        eprintln!("skipped: the aspif programs come from clingo, and python3 has no clingo module");
        return;
    }
    let Some(binary) = aspire_tests::aspire_binary() else {
        eprintln!("skipped: no built aspire binary (cargo build -p aspire-cli)");
        return;
    };
    let dir = scratch("show-aspif");
    let all = cases();
    // clingo grounds every distinct program once, all in one process.
    let mut programs: Vec<&str> = all.iter().map(|(p, _)| p.text.as_str()).collect();
    programs.dedup();
    for (i, text) in programs.iter().enumerate() {
        std::fs::write(dir.join(format!("p{i}.lp")), text).expect("the program can be written");
    }
    let script = format!(
        "import os, clingo\nfor i in range({n}):\n    \
         fd = os.open(os.path.join({dir:?}, 'p%d.aspif' % i), os.O_WRONLY | os.O_CREAT | os.O_TRUNC)\n    \
         saved = os.dup(1); os.dup2(fd, 1)\n    \
         clingo.clingo_main(type('App', (), {{}})(), \
         ['--mode=gringo', os.path.join({dir:?}, 'p%d.lp' % i)])\n    \
         os.dup2(saved, 1); os.close(fd)\n",
        n = programs.len(),
        dir = dir.to_string_lossy(),
    );
    let grounded = Command::new("python3")
        .args(["-c", &script])
        .output()
        .expect("clingo runs");
    assert!(
        grounded.status.success(),
        "clingo could not ground: {}",
        String::from_utf8_lossy(&grounded.stderr)
    );
    let mut failures = Vec::new();
    for (p, mode) in &all {
        let i = programs
            .iter()
            .position(|t| *t == p.text)
            .expect("every program was grounded");
        let file = dir.join(format!("p{i}.aspif"));
        let out = Command::new(&binary)
            .args(mode.args().split_whitespace())
            .arg(&file)
            .output()
            .expect("aspire runs");
        let got = printed(&String::from_utf8_lossy(&out.stdout), *mode);
        let want = p.oracle(*mode);
        if got != want {
            failures.push(format!(
                "{} ({:?})\n  formula: {want:?}\n  aspire:  {got:?}",
                p.text, mode
            ));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        failures.is_empty(),
        "{} of {} aspif cases disagree; the first:\n{}",
        failures.len(),
        all.len(),
        failures[..failures.len().min(6)].join("\n")
    );
}

/// The outcome of `aspire`'s text output.
fn printed(stdout: &str, mode: Mode) -> oracle::Outcome {
    let lines: Vec<&str> = stdout.lines().collect();
    let models: Vec<Vec<String>> = lines
        .iter()
        .enumerate()
        .filter(|(_, l)| l.starts_with("Answer:"))
        .map(|(i, _)| {
            lines
                .get(i + 1)
                .map(|m| m.split_whitespace().map(str::to_string).collect())
                .unwrap_or_default()
        })
        .collect();
    match mode {
        Mode::Brave | Mode::Cautious => oracle::Outcome::Consequences(models.last().map(|m| {
            let mut m = m.clone();
            m.sort();
            m
        })),
        _ => oracle::Outcome::models(models),
    }
}
