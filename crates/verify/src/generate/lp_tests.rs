//! Tests of the `.lp` generator: determinism and coverage of every construct.

use super::*;

#[test]
fn deterministic() {
    let c = LpConfig {
        cr_rules: true,
        ..LpConfig::default()
    };
    for seed in 0..50 {
        assert_eq!(lp_program(seed, &c), lp_program(seed, &c));
    }
}

#[test]
fn the_extended_classes_appear() {
    let c = LpConfig::extended();
    let mut seen: Vec<&str> = (0..500).flat_map(|s| lp_program(s, &c).features).collect();
    seen.sort_unstable();
    seen.dedup();
    for f in ["negated-condition", "nested-term", "show-condition"] {
        assert!(seen.contains(&f), "no program uses {f}");
    }
    for seed in 0..50 {
        assert_eq!(lp_program(seed, &c), lp_program(seed, &c));
    }
}

#[test]
fn covers_every_construct() {
    let c = LpConfig {
        cr_rules: true,
        ..LpConfig::default()
    };
    let mut seen: Vec<&str> = (0..500).flat_map(|s| lp_program(s, &c).features).collect();
    seen.sort_unstable();
    seen.dedup();
    for f in [
        "#const",
        "#count",
        "#defined",
        "#external",
        "#inf/#sup",
        "#max",
        "#maximize",
        "#min",
        "#minimize",
        "#show",
        "#sum",
        "#sum+",
        "#true/#false",
        "aggregate",
        "anonymous-variable",
        "arithmetic",
        "choice",
        "choice-bounds",
        "classical-negation",
        "comparison",
        "conditional-literal",
        "constraint",
        "cr-rule",
        "disjunction",
        "function",
        "head-aggregate",
        "interval",
        "normal",
        "not",
        "not-not",
        "pool",
        "string",
        "tuple",
        "undefined-arithmetic",
        "weak-constraint",
    ] {
        assert!(seen.contains(&f), "no program uses {f}");
    }
}
