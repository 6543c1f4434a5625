//! The `.structuredslugs` reader: infix formulas, integer variables and their arithmetic
//! (compiled as slugs' compiler.py does) into the game IR. Any text must give a game or a
//! located error. Inputs over 64 KiB are skipped (the corpus's largest file is 25 kB).
#![no_main]

use libfuzzer_sys::fuzz_target;
use specmend::slugs::{self, Dialect};
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    if data.len() > 64 * 1024 {
        return;
    }
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = slugs::parse(text, Path::new("fuzz.structuredslugs"), Dialect::Structured);
    }
});
