//! The external corpus (slugs' specs with their verdicts, the paper authors' inputs), which is
//! not part of the project: found at `SPECMEND_CORPUS`, else at `../shared/corpus` beside the
//! project. A test that needs it and does not find it says it was skipped and why; on CI
//! (`CI` set) its absence fails the test, so a CI run never passes by skipping.

use std::path::{Path, PathBuf};

/// The corpus folder `sub` (`slugs`, `paper-code`), present or not.
pub fn path(sub: &str) -> PathBuf {
    std::env::var_os("SPECMEND_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/corpus"))
        .join(sub)
}

/// Whether the test should stop here because the corpus folder `sub` is absent (it says
/// so on stderr). On CI the absence is a failure.
pub fn absent(sub: &str) -> bool {
    let dir = path(sub);
    if dir.is_dir() {
        return false;
    }
    let why = format!(
        "the external corpus folder {} is absent (SPECMEND_CORPUS names the folder that holds slugs/ and paper-code/)",
        dir.display()
    );
    assert!(std::env::var_os("CI").is_none(), "{why}; CI needs it");
    // Straight to the process's stderr: the test harness captures `eprintln!`, and a skip
    // must be seen.
    use std::io::Write;
    let _ = writeln!(std::io::stderr(), "skipped: {why}");
    true
}

/// Every `.spectra` file of the corpus's Spectra folders but the pattern libraries
/// (`patterns/`), sorted; `None` (said on stderr) when the folder is absent, on CI too: a run
/// must be green with and without it.
#[allow(dead_code)] // used by the Spectra tests only
pub fn spectra_files() -> Option<Vec<PathBuf>> {
    let root = path("spectra");
    if !root.is_dir() {
        use std::io::Write;
        let _ = writeln!(
            std::io::stderr(),
            "skipped: no Spectra corpus at {}",
            root.display()
        );
        return None;
    }
    let mut files = Vec::new();
    let mut stack = vec![root];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).ok()?.flatten() {
            let p = entry.path();
            if p.is_dir() && p.file_name().is_some_and(|n| n != "patterns") {
                stack.push(p);
            } else if p.extension().is_some_and(|e| e == "spectra") {
                files.push(p);
            }
        }
    }
    files.sort();
    Some(files)
}
