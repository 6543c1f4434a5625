//! `specmend check`: decide realizability and vacuity of a spec file.

use std::path::Path;

/// What `check` finds out about one file.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CheckReport {
    pub realizable: bool,
    /// Realizable, but the system can make the environment break its assumptions from some
    /// initial position (SEMANTICS.md "Vacuity"). Always false when unrealizable.
    pub vacuous: bool,
    /// Number of initial positions (TOML tasks) or allowed initial input valuations (slugs).
    pub initial_positions: f64,
    /// How many of them are winning.
    pub winning_initial: f64,
    /// Number of positions (valid current-state valuations) in the game.
    pub positions: f64,
    /// Node count of the winning region's BDD.
    pub winning_region_nodes: usize,
    /// Node count of the largest transition-relation BDD.
    pub relation_nodes: usize,
    /// Warnings about the file, rendered.
    pub warnings: Vec<String>,
    pub time_ms: f64,
}

/// Checks the text of a spec file; the format is chosen by `path`'s extension
/// (`.toml` tasks, `.structuredslugs`, `.slugsin`, slugs' `.txt` examples).
///
/// # Errors
/// A located parse error, or a failure of the engine (node budget).
pub fn check_source(source: &str, path: &Path) -> Result<CheckReport, crate::Error> {
    let _ = (source, path);
    todo!("engine")
}

/// Reads and checks a file.
///
/// # Errors
/// As [`check_source`], plus I/O errors.
pub fn check_file(path: &Path) -> Result<CheckReport, crate::Error> {
    let source = std::fs::read_to_string(path).map_err(|source| crate::Error::Io {
        path: path.display().to_string(),
        source,
    })?;
    check_source(&source, path)
}
