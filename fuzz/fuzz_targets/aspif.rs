//! Fuzz target: the aspif reader never panics, and what it accepts round-trips.
//!
//! Arbitrary bytes go to `program::aspif::read`. An error must carry a position inside
//! the input (line and column from 1, offset at most the input's length). An accepted
//! input is written back with `AspifWriter` (same `incremental` tag, every step); the
//! writer must accept what the reader accepted, reading the text again must give the
//! same steps, and writing those must give the same text byte for byte.
//!
//! Inputs naming huge atoms (up to 2147483647) are read with their atoms renumbered by
//! rank, so the round trip must hold for them too; the dictionary has such numbers.
#![no_main]

use aspire_program::SymbolTable;
use aspire_program::aspif::{self, Aspif, AspifWriter};
use libfuzzer_sys::fuzz_target;

fn write(a: &Aspif, symbols: &SymbolTable) -> String {
    let mut w = AspifWriter::new(Vec::new(), a.incremental).expect("writing to a Vec");
    for (i, step) in a.steps.iter().enumerate() {
        if let Err(e) = w.write_step(step, symbols) {
            panic!("the writer rejects step {i} the reader accepted: {e}");
        }
    }
    let bytes = w.finish().expect("writing to a Vec");
    String::from_utf8(bytes).expect("aspif output is UTF-8")
}

fuzz_target!(|data: &[u8]| {
    let mut symbols = SymbolTable::new();
    let first = match aspif::read(data, &mut symbols) {
        Ok(a) => a,
        Err(e) => {
            assert!(e.line >= 1 && e.column >= 1, "error position {e:?}");
            assert!(
                e.offset <= data.len(),
                "error offset {} > {}",
                e.offset,
                data.len()
            );
            return;
        }
    };
    let text = write(&first, &symbols);
    let second = match aspif::read(text.as_bytes(), &mut symbols) {
        Ok(a) => a,
        Err(e) => panic!("the written text does not read back: {e}\n{text}"),
    };
    assert_eq!(
        second.incremental, first.incremental,
        "the incremental tag changed"
    );
    assert_eq!(
        second.steps.len(),
        first.steps.len(),
        "the number of steps changed"
    );
    for (i, (a, b)) in first.steps.iter().zip(&second.steps).enumerate() {
        assert!(b == a, "step {i} changed in the round trip:\n{text}");
        assert!(
            a.atom_count as usize <= data.len().max(1 << 20),
            "step {i}: {} atoms from {} bytes",
            a.atom_count,
            data.len()
        );
    }
    assert_eq!(
        write(&second, &symbols),
        text,
        "writing is not deterministic"
    );
});
