//! The external corpus (slugs' specs with their verdicts, the paper authors' inputs, the Spectra
//! benchmarks), which is not part of the project: found at `SPECMEND_CORPUS`, else at
//! `../shared/corpus` beside the project. A test that needs it and does not find it says on
//! stderr that it was skipped and why; when `SPECMEND_CORPUS` is set but names no folder at
//! all, that is a failure (the run was asked to test a corpus that is not there).
//!
//! A small sample of it is part of the project, `tests/corpus-sample/` (slugs and Spectra files,
//! with their sources, licences and verdicts in its READMEs): the sample tests always run on it,
//! and [`file`] falls back to it for a file the sample holds, so that a fresh clone still tests
//! them.

use std::io::Write;
use std::path::{Path, PathBuf};

/// The corpus folder `sub` (`slugs`, `paper-code`), present or not.
pub fn path(sub: &str) -> PathBuf {
    std::env::var_os("SPECMEND_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/corpus"))
        .join(sub)
}

/// The project's own sample of the corpus folder `sub` (`slugs`, `spectra`).
#[allow(dead_code)] // not every test uses the sample
pub fn sample(sub: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/corpus-sample")
        .join(sub)
}

/// The corpus file `sub/relative`: in the full corpus when it is present, else in the sample
/// (or folder) when the sample holds it, else `None` (said on stderr).
#[allow(dead_code)] // not every test reads single files
pub fn file(sub: &str, relative: &str) -> Option<PathBuf> {
    if path(sub).is_dir() {
        return Some(path(sub).join(relative));
    }
    let in_sample = sample(sub).join(relative);
    if in_sample.exists() {
        return Some(in_sample);
    }
    named_folder_exists();
    let _ = writeln!(
        std::io::stderr(),
        "skipped: {relative}: the external corpus folder {} is absent and the sample {} does not hold it",
        path(sub).display(),
        sample(sub).display()
    );
    None
}

/// Panics when `SPECMEND_CORPUS` names no folder at all: the run asked for a corpus that is
/// not there.
fn named_folder_exists() {
    if let Some(named) = std::env::var_os("SPECMEND_CORPUS") {
        assert!(
            Path::new(&named).is_dir(),
            "SPECMEND_CORPUS names {}, which is no folder",
            Path::new(&named).display()
        );
    }
}

/// Whether the test should stop here because the corpus folder `sub` is absent (it says
/// so on stderr). When `SPECMEND_CORPUS` names no folder at all, that is a failure.
#[allow(dead_code)] // the tests that read single files use `file`
pub fn absent(sub: &str) -> bool {
    let dir = path(sub);
    if dir.is_dir() {
        return false;
    }
    let why = format!(
        "the external corpus folder {} is absent (SPECMEND_CORPUS names the folder that holds slugs/, paper-code/ and spectra/)",
        dir.display()
    );
    named_folder_exists();
    // Straight to the process's stderr: the test harness captures `eprintln!`, and a skip
    // must be seen.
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
        let _ = writeln!(
            std::io::stderr(),
            "skipped: no Spectra corpus at {}",
            root.display()
        );
        return None;
    }
    Some(spectra_files_under(&root))
}

/// Every `.spectra` file under `root` but the pattern libraries (`patterns/`), sorted.
#[allow(dead_code)] // used by the Spectra tests only
pub fn spectra_files_under(root: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for entry in entries.flatten() {
            let p = entry.path();
            if p.is_dir() && p.file_name().is_some_and(|n| n != "patterns") {
                stack.push(p);
            } else if p.extension().is_some_and(|e| e == "spectra") {
                files.push(p);
            }
        }
    }
    files.sort();
    files
}
