//! Unit tests of the aspif reader and writer (clingo cross-checks are in `tests/`).

use super::*;
use crate::{
    Atom, Body, Edge, ExternalValue, GroundProgram, HeadKind, Heuristic, HeuristicModifier,
    SymbolTable, WeightedLit,
};

/// What `clingo --mode=gringo` writes for a program using every statement kind (the
/// program is in the comment; `#heuristic`, `#edge`, `#project`, two externals).
const GRINGO: &str = "asp 1 0 0 incremental
1 0 1 1 0 0
1 1 2 2 3 0 0
1 0 2 4 5 0 1 2
1 0 1 6 0 1 4
1 0 1 7 0 1 3
8 0 1 1 2
7 0 2 1 0 0
3 1 2
5 8 1
5 9 2
1 0 1 10 1 2 2 3 1 4 1
1 0 1 11 0 1 10
1 0 0 0 2 6 7
2 1 1 3 -2
2 2 1 2 1
4 1 b 1 2
4 11 x(1,\"s\\\"q\") 1 3
0
";

#[test]
fn reads_gringo_output() {
    let mut t = SymbolTable::new();
    let f = read_str(GRINGO, &mut t).unwrap();
    assert!(f.incremental);
    assert_eq!(f.steps.len(), 1);
    let p = &f.steps[0];
    assert_eq!(p.atom_count, 11);
    assert_eq!(p.rules.len(), 8);
    assert_eq!(p.rules[1].kind, HeadKind::Choice);
    assert_eq!(
        p.rules[5].body,
        Body::Weight {
            bound: 2,
            lits: vec![
                WeightedLit::new(Atom::new(3).pos(), 1),
                WeightedLit::new(Atom::new(4).pos(), 1)
            ]
        }
    );
    assert!(p.rules[7].is_constraint());
    assert_eq!(p.minimizes[0].priority, 1);
    assert_eq!(p.minimizes[0].lits[0].weight, -2);
    assert_eq!(p.projections, Some(vec![Atom::new(2)]));
    assert_eq!(
        p.externals.iter().map(|e| e.value).collect::<Vec<_>>(),
        [ExternalValue::True, ExternalValue::False]
    );
    assert_eq!(
        p.heuristics,
        [Heuristic {
            modifier: HeuristicModifier::Level,
            atom: Atom::new(2),
            bias: 1,
            priority: 0,
            condition: vec![]
        }]
    );
    assert_eq!(
        p.edges,
        [Edge {
            u: 0,
            v: 1,
            condition: vec![Atom::new(2).pos()]
        }]
    );
    assert_eq!(t.to_string(p.outputs[1].symbol), "x(1,\"s\\\"q\")");
    let names: Vec<_> = p
        .atom_names
        .iter()
        .map(|&(a, s)| format!("{}={}", a.get(), t.to_string(s)))
        .collect();
    assert_eq!(names, ["2=b", "3=x(1,\"s\\\"q\")"]);
}

#[test]
fn write_read_is_identity() {
    let mut t = SymbolTable::new();
    let f = read_str(GRINGO, &mut t).unwrap();
    let text = to_string(&f.steps, &t).unwrap();
    let g = read_str(&text, &mut t).unwrap();
    assert_eq!(f.steps, g.steps);
    // Writing is deterministic and a fixpoint after one round.
    assert_eq!(to_string(&g.steps, &t).unwrap(), text);
}

#[test]
fn several_steps() {
    let mut t = SymbolTable::new();
    let text = "asp 1 0 0 incremental\n1 1 1 1 0 0\n4 1 a 1 1\n0\n1 1 1 2 0 1 -1\n6 1 2\n0\n\n";
    let f = read_str(text, &mut t).unwrap();
    assert_eq!(f.steps.len(), 2);
    assert_eq!(f.steps[0].atom_count, 1);
    assert_eq!(f.steps[1].atom_count, 2);
    assert_eq!(f.steps[1].assumptions, [Atom::new(2).pos()]);
    assert_eq!(
        to_string(&f.steps, &t).unwrap(),
        text.trim_end().to_string() + "\n"
    );
    // Without the tag, a second step is an error, on the line where it starts.
    let e = read_str(&text.replace(" incremental", ""), &mut t).unwrap_err();
    assert_eq!((e.line, e.column), (5, 1), "{e}");
    // An incremental file may have no step.
    assert_eq!(
        read_str("asp 1 0 0 incremental\n", &mut t).unwrap().steps,
        []
    );
}

#[test]
fn comments_zero_weights_and_blank_runs() {
    let mut t = SymbolTable::new();
    let text = "asp 1 0 0\n10 a comment with 4 1 x 0 inside\n1  0 1 1\t1 1 2 2 0 3 1\r\n0\n";
    let p = &read_str(text, &mut t).unwrap().steps[0];
    assert_eq!(
        p.rules[0].body,
        Body::Weight {
            bound: 1,
            lits: vec![WeightedLit::new(Atom::new(3).pos(), 1)]
        }
    );
    assert_eq!(p.atom_count, 3);
}

#[test]
fn precise_errors() {
    let mut t = SymbolTable::new();
    for (text, line, column, needle) in [
        ("", 1, 1, "expected 'asp'"),
        ("asp 2 0 0\n0\n", 1, 5, "version 2"),
        ("asp 1 0 0 fancy\n0\n", 1, 11, "unknown aspif tag"),
        ("asp 1 0 0\n", 2, 1, "found the end of the input"),
        ("asp 1 0 0\n1 0 1 0 0 0\n0\n", 2, 7, "expected an atom"),
        ("asp 1 0 0\n1 0 1 1 0 1 0\n0\n", 2, 13, "non-zero"),
        ("asp 1 0 0\n1 2 0 0 0\n0\n", 2, 3, "head type"),
        ("asp 1 0 0\n1 0 0 2 0\n0\n", 2, 7, "body type"),
        (
            "asp 1 0 0\n1 0 0 0 2 1\n0\n",
            2,
            12,
            "found the end of the line",
        ),
        ("asp 1 0 0\n1 0 0 0 0 7\n0\n", 2, 11, "end of the line"),
        (
            "asp 1 0 0\n1 0 0 1 1 1 1 -3\n0\n",
            2,
            15,
            "non-negative weight",
        ),
        ("asp 1 0 0\n4 3 a b 0\n0\n", 2, 7, "not a symbol"),
        ("asp 1 0 0\n4 1 A 0\n0\n", 2, 5, "not a symbol"),
        ("asp 1 0 0\n4 7 abc 0\n0\n", 2, 10, "end of the line"),
        ("asp 1 0 0\n4 9 abc 0\n0\n", 2, 5, "end of the input"),
        ("asp 1 0 0\n5 1 4\n0\n", 2, 5, "external value"),
        ("asp 1 0 0\n7 6 1 0 0 0\n0\n", 2, 3, "heuristic type"),
        ("asp 1 0 0\n9 0 1 1\n0\n", 2, 1, "theory statements"),
        ("asp 1 0 0\n11\n0\n", 2, 1, "statement type"),
        ("asp 1 0 0\nx\n0\n", 2, 1, "statement type"),
        (
            "asp 1 0 0\n1 0 1 99999999999 0 0\n0\n",
            2,
            7,
            "expected an atom",
        ),
        (
            "asp 1 0 0\n1 0 4000000000 1\n0\n",
            2,
            5,
            "number of head atoms",
        ),
        ("asp 1 0 0\n2 0 1 1 5000000000\n0\n", 2, 9, "weight"),
    ] {
        let e = read_str(text, &mut t).expect_err(text);
        assert!(
            e.line == line && e.column == column && e.message.contains(needle),
            "{text:?}: got {e}, expected {line}:{column} containing {needle:?}"
        );
    }
}

/// A tiny deterministic generator (splitmix64), so the garbage test needs no crate.
fn next(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[test]
fn garbage_never_panics() {
    let mut t = SymbolTable::new();
    let alphabet = b" 0123456789-\n\n\nasp x\"()";
    let mut s = 7u64;
    for _ in 0..20_000 {
        // Mutations of a valid file, and short random strings.
        let mut bytes = GRINGO.as_bytes().to_vec();
        for _ in 0..(next(&mut s) % 4 + 1) {
            let i = (next(&mut s) as usize) % bytes.len();
            match next(&mut s) % 3 {
                0 => bytes[i] = alphabet[(next(&mut s) as usize) % alphabet.len()],
                1 => {
                    bytes.remove(i);
                }
                _ => bytes.insert(i, alphabet[(next(&mut s) as usize) % alphabet.len()]),
            }
        }
        if let Ok(f) = read(&bytes, &mut t) {
            for p in &f.steps {
                assert_eq!(p.validate(), Ok(()));
            }
            // Whatever was read can be written and read back to the same thing.
            let text = to_string(&f.steps, &t).unwrap();
            let g = read_str(&text, &mut t).unwrap();
            assert_eq!(f.steps, g.steps);
        }
        let n = (next(&mut s) % 30) as usize;
        let junk: Vec<u8> = (0..n)
            .map(|_| alphabet[(next(&mut s) as usize) % alphabet.len()])
            .collect();
        let mut with_header = b"asp 1 0 0 incremental\n".to_vec();
        with_header.extend_from_slice(&junk);
        let _ = read(&junk, &mut t);
        let _ = read(&with_header, &mut t);
    }
}

#[test]
fn writer_rejects_what_aspif_cannot_carry() {
    let t = SymbolTable::new();
    let mut p = GroundProgram::new();
    let a = p.new_atom();
    p.add_minimize(0, vec![WeightedLit::new(a.pos(), 1 << 40)]);
    assert!(to_string(std::slice::from_ref(&p), &t).is_err());
    let mut w = AspifWriter::new(Vec::new(), false).unwrap();
    w.write_step(&GroundProgram::new(), &t).unwrap();
    assert!(w.write_step(&GroundProgram::new(), &t).is_err());
}

#[test]
fn sparse_atoms_are_renumbered_by_rank() {
    let mut t = SymbolTable::new();
    // 30 bytes naming atom 2147483647: one atom, not two billion.
    let f = read_str("asp 1 0 0\n1 0 1 2147483647 0 0\n0\n", &mut t).unwrap();
    assert_eq!(f.steps[0].atom_count, 1);
    assert_eq!(f.steps[0].rules[0].head, [Atom::new(1)]);
    // Ranking keeps the order and the signs, in every kind of statement and across
    // steps; each step counts the atoms of its own and the earlier steps.
    let text = "asp 1 0 0 incremental
1 1 1 900000 0 1 -70000
4 1 a 1 900000
5 70000 1
0
1 0 1 5 1 1 2 900000 1 -3000000 2
2 0 1 -5 3
3 1 70000
6 1 -900000
7 1 5 1 0 1 900000
8 0 1 1 3000000
0
";
    let f = read_str(text, &mut t).unwrap();
    let [s1, s2] = f.steps.as_slice() else {
        panic!("two steps")
    };
    assert_eq!((s1.atom_count, s2.atom_count), (3, 4));
    assert_eq!(
        to_string(&f.steps, &t).unwrap(),
        "asp 1 0 0 incremental
1 1 1 3 0 1 -2
4 1 a 1 3
5 2 1
0
1 0 1 1 1 1 2 3 1 -4 2
2 0 1 -1 3
3 1 2
6 1 -3
7 1 1 1 0 1 3
8 0 1 1 4
0
"
    );
    assert_eq!(s1.atom_names, [(Atom::new(3), t.constant_str("a", false))]);
}

#[test]
fn a_zero_weight_literal_names_no_atom() {
    let mut t = SymbolTable::new();
    let p = &read_str("asp 1 0 0\n1 0 1 1 1 1 2 2 1 7 0\n0\n", &mut t)
        .unwrap()
        .steps[0];
    assert_eq!(p.atom_count, 2);
}

/// Whether atoms are renumbered depends on the program, not on its layout: padding
/// found by the fuzz target once made the written text (shorter than the input) read
/// back with other atom numbers.
#[test]
fn renumbering_ignores_the_layout() {
    let mut t = SymbolTable::new();
    let padded = b"asp 1 0 0\n2 \r4  00 \n5 44  00 \n2 4 00\n2 \r4  00\n  00\n";
    let f = read(&padded[..], &mut t).unwrap();
    assert_eq!(f.steps[0].externals[0].atom, Atom::new(44));
    let text = to_string(&f.steps, &t).unwrap();
    let g = read_str(&text, &mut t).unwrap();
    assert_eq!(g.steps, f.steps);
    // Above the bound, a sparse program is renumbered whatever its layout.
    let big = 1u32 << 21;
    let text = format!("asp 1 0 0\n1 0 1 1 0 0\n1 0 1 {big} 0 0\n0\n");
    let padded = text.replace(' ', "      ");
    for input in [&text, &padded] {
        let f = read_str(input, &mut t).unwrap();
        assert_eq!(f.steps[0].atom_count, 2);
    }
}
