//! The `.spectra` reader: Spectra's language (Maoz and Ringert's GR(1) specification language
//! and synthesizer) read into the game IR, with the located caret errors of the other readers.
//! What is read and how each construct becomes part of the game is in `docs/SPECTRA.md`.
//!
//! A file's `import "…"` lines are read relative to the file (the Dwyer pattern library of
//! the Spectra benchmarks is imported so); their declarations come before the file's own.

mod ast;
mod lexer;
mod lower;
mod parser;
mod values;

use crate::ir::logic::Game;
use std::path::{Path, PathBuf};

/// A Spectra file that cannot be read, located (rendered as every reader's errors are).
pub type SpectraError = crate::diagnostic::SourceError;

/// The most files one specification may import (directly or through other imports).
const MAX_IMPORTS: usize = 64;

/// A problem at a line and column of the file being read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fault {
    pub line: usize,
    pub column: usize,
    pub message: String,
}

impl Fault {
    pub fn at(line: usize, column: usize, message: impl Into<String>) -> Fault {
        Fault {
            line,
            column,
            message: message.into(),
        }
    }

    fn located(self, path: &Path, source: &str) -> SpectraError {
        let raw = source
            .lines()
            .nth(self.line.saturating_sub(1))
            .unwrap_or("");
        SpectraError::at(
            &path.display().to_string(),
            self.line,
            self.column,
            raw,
            self.message,
        )
    }
}

/// Whether `path` names a Spectra file.
pub fn is_spectra(path: &Path) -> bool {
    path.extension().is_some_and(|e| e == "spectra")
}

/// Reads a Spectra file (`source`, read from `path`) and what it imports into a game with
/// Spectra's initial-state rule: for every initial input the environment may choose, the
/// system must have initial values that win.
///
/// # Errors
/// The first problem found, located in the file it is in.
pub fn parse(source: &str, path: &Path) -> Result<Game, SpectraError> {
    let mut module = read(source, path)?;
    let mut seen: Vec<PathBuf> = vec![path.to_path_buf()];
    let mut pending: Vec<(PathBuf, String, usize, usize)> = imports_of(&module, path);
    let mut imported = Vec::new();
    while let Some((file, text_path, line, column)) = pending.pop() {
        let canonical = std::fs::canonicalize(&file).unwrap_or_else(|_| file.clone());
        if seen.contains(&canonical) {
            continue;
        }
        if seen.len() > MAX_IMPORTS {
            return Err(Fault::at(
                line,
                column,
                format!("more than {MAX_IMPORTS} imported files"),
            )
            .located(path, source));
        }
        seen.push(canonical);
        let text = std::fs::read_to_string(&file).map_err(|e| {
            Fault::at(
                line,
                column,
                format!("cannot read the imported file \"{text_path}\": {e}"),
            )
            .located(path, source)
        })?;
        let other = read(&text, &file)?;
        pending.extend(imports_of(&other, &file));
        imported.push(other);
    }
    // Imported declarations first, the deepest import first.
    let mut decls = Vec::new();
    for other in imported.into_iter().rev() {
        decls.extend(other.decls);
    }
    decls.append(&mut module.decls);
    module.decls = decls;
    lower::lower(&module).map_err(|f| f.located(path, source))
}

/// One file's module, without its imports resolved.
fn read(source: &str, path: &Path) -> Result<ast::Module, SpectraError> {
    let tokens = lexer::lex(source).map_err(|f| f.located(path, source))?;
    parser::parse(&tokens, source).map_err(|f| f.located(path, source))
}

/// The files `module` (read from `path`) imports, resolved against `path`'s folder.
fn imports_of(module: &ast::Module, path: &Path) -> Vec<(PathBuf, String, usize, usize)> {
    let folder = path.parent().unwrap_or(Path::new("."));
    module
        .imports
        .iter()
        .map(|(p, at)| (folder.join(p), p.clone(), at.line, at.column))
        .collect()
}
