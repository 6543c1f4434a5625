//! The DDDMP text-BDD reader (`--abstraction FILE`, the paper's `δa`): any text must give a
//! BDD or a located error. Inputs over 64 KiB are skipped (the paper's files are ~10 kB).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if data.len() > 64 * 1024 {
        return;
    }
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = specmend::slugs::dddmp::parse(text, "fuzz.dddmp");
    }
});
