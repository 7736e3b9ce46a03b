//! Prints a generated `.lp` program:
//! `cargo run --example lp_seed -- SEED [cr] [extended] [domain=N] [rules=N]`
//! (with `cr`, CR-rules are generated and the clingo translation is printed too; with
//! `extended`, the generator's optional classes are on; `domain` and `rules` set
//! `LpConfig::domain` and `LpConfig::max_rules`).

use aspire_verify::generate::{LpConfig, lp_program};

fn main() {
    let mut args = std::env::args().skip(1);
    let seed: u64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(0);
    let mut config = LpConfig::default();
    for a in args {
        match a.split_once('=') {
            Some(("domain", n)) => config.domain = n.parse().unwrap_or(config.domain),
            Some(("rules", n)) => config.max_rules = n.parse().unwrap_or(config.max_rules),
            _ if a == "cr" => config.cr_rules = true,
            _ if a == "extended" => {
                config = LpConfig {
                    negated_conditions: true,
                    nested_terms: true,
                    show_conditions: true,
                    ..config
                }
            }
            _ => eprintln!("unknown argument {a}"),
        }
    }
    let p = lp_program(seed, &config);
    print!("{}", p.text);
    if config.cr_rules {
        println!("% clingo translation:");
        print!("{}", p.clingo_text);
    }
}
