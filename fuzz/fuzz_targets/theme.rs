//! The theme loader (`--theme FILE`, `themes/*.toml`): TOML syntax, roles, colours, glyphs.
//! Any text must give a theme or an error message. Inputs over 64 KiB are skipped.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if data.len() > 64 * 1024 {
        return;
    }
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = specmend::tui::theme::parse(text, "fuzz");
    }
});
