//! Solves an aspif file with the witnesses: `cargo run --release -p aspire-verify --example witness_aspif --
//! FILE [-n N] [--quiet]`. Prints the program's text form (unless `--quiet`), the first
//! `N` (default all) answer sets of the reference engine with the checker's verdict,
//! the brute force's answer sets when the program is small, and timings.

use aspire_program::{SymbolTable, aspif, text};
use aspire_verify::reference::Engine;
use aspire_verify::{Checker, Config, brute};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = args
        .first()
        .expect("usage: witness_aspif FILE [-n N] [--quiet]");
    let limit: usize = args
        .iter()
        .position(|a| a == "-n")
        .and_then(|i| args.get(i + 1))
        .and_then(|n| n.parse().ok())
        .unwrap_or(usize::MAX);
    let quiet = args.iter().any(|a| a == "--quiet");
    let bytes = std::fs::read(path).expect("the file is readable");
    let mut t = SymbolTable::new();
    let start = Instant::now();
    let a = match aspif::read(&bytes, &mut t) {
        Ok(a) => a,
        Err(e) => {
            eprintln!("{path}:{e}");
            std::process::exit(1);
        }
    };
    eprintln!("read in {:.2?}", start.elapsed());
    for p in &a.steps {
        if !quiet {
            print!("{}", text::to_string(p, &t));
        }
        let config = Config::default();
        let start = Instant::now();
        let mut engine = Engine::new(p);
        eprintln!(
            "completion of {} atoms, {} rules in {:.2?}",
            p.atom_count,
            p.rules.len(),
            start.elapsed()
        );
        let checker = Checker::new(p);
        let mut found = 0;
        while found < limit {
            let Some(m) = engine.next(&config, &[]) else {
                break;
            };
            found += 1;
            let t0 = Instant::now();
            let verdict = checker.check(&m);
            if quiet {
                println!(
                    "answer set {found}: {} atoms, check {:?} in {:.2?}",
                    m.len(),
                    verdict.is_ok(),
                    t0.elapsed()
                );
            } else {
                println!("reference: {m:?} check: {verdict:?}");
            }
        }
        eprintln!(
            "{found} answer sets in {:.2?}, {:?}",
            start.elapsed(),
            engine.stats()
        );
        if p.atom_count <= brute::MAX_ATOMS {
            println!("brute force: {:?}", brute::enumerate(p, &config));
        }
    }
}
