//! Spec files (SPEC_FORMAT.md): TOML in, a resolved [`Task`] out, with caret errors.

pub mod ast;

pub use ast::*;

use std::path::Path;

/// A spec file that cannot be read: where, and what was expected.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{rendered}")]
pub struct SpecError {
    pub path: String,
    /// 1-based.
    pub line: usize,
    /// 1-based, in characters.
    pub column: usize,
    /// One line: what is wrong and what was expected.
    pub message: String,
    /// `path:line:column: error: message`, the source line, a caret under the offending
    /// text, and any notes (known names, ...).
    pub rendered: String,
}

/// Reads a task from the text of a spec file; `path` is only used in messages.
///
/// # Errors
/// The first problem found, located in the file.
pub fn parse(source: &str, path: &Path) -> Result<(Task, Vec<Warning>), SpecError> {
    let _ = (source, path);
    todo!("spec parser: owned by the parser work item")
}
