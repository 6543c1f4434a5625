//! The `.slugsin` reader: prefix formulas with memory buffers, into the game IR. Any text
//! must give a game or a located error. Inputs over 64 KiB are skipped.
#![no_main]

use libfuzzer_sys::fuzz_target;
use specmend::slugs::{self, Dialect};
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    if data.len() > 64 * 1024 {
        return;
    }
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = slugs::parse(text, Path::new("fuzz.slugsin"), Dialect::Slugsin);
    }
});
