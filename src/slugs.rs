//! Import of slugs' `.structuredslugs` and `.slugsin` files (docs/SLUGS.md) into a
//! [`crate::ir::logic::Game`] with slugs' own initial-state rule, and of the paper's own input:
//! `.slugsin` files with motion sections and a DDDMP abstraction ([`parse_with_abstraction`]).

mod arith;
pub mod dddmp;
pub mod export;
mod infix;
mod integers;
mod lexer;
mod lines;
mod motion;
mod prefix;
mod report;
mod scope;
mod slugsin;
mod structured;

use crate::ir::logic::Game;
use std::path::Path;

/// A slugs file that cannot be read, located in the file (rendered as every reader's
/// errors are).
pub type SlugsError = crate::diagnostic::SourceError;

/// Which slugs dialect a file is in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dialect {
    /// `.structuredslugs`: infix formulas, integer variables (compiled as slugs' compiler.py does).
    Structured,
    /// `.slugsin`: prefix formulas with memory buffers.
    Slugsin,
}

impl Dialect {
    /// The dialect of a file by its extension: `.structuredslugs` (and the corpus's
    /// `.structureslugs`) are structured; `.slugsin` and slugs' `.txt` examples are slugsin.
    #[must_use]
    pub fn from_path(path: &Path) -> Option<Dialect> {
        match path.extension()?.to_str()? {
            "structuredslugs" | "structureslugs" => Some(Dialect::Structured),
            "slugsin" | "txt" => Some(Dialect::Slugsin),
            _ => None,
        }
    }
}

/// Parses a slugs file into a game (`motion: None`, `InitRule::Slugs`).
///
/// # Errors
/// The first problem found, located in the file.
pub fn parse(source: &str, path: &Path, dialect: Dialect) -> Result<Game, SlugsError> {
    let path = path.display().to_string();
    match dialect {
        Dialect::Structured => structured::parse(source, &path),
        Dialect::Slugsin => slugsin::parse(source, &path),
    }
}

pub use motion::{MAX_COMMAND_BITS, MAX_STATE_BITS, MAX_TRANSITIONS};

/// Parses a `.slugsin` file with the paper fork's motion sections (`[MOTION STATE OUTPUT]`,
/// `[MOTION CONTROLLER OUTPUT]`, `[OTHER OUTPUT]`) and its abstraction `δa`, a DDDMP text BDD
/// over the current state bits, next command bits and next state bits, into a game with an
/// explicit move table, the progress assumption and slugs' initial rule, as
/// `slugs --nonDeterministicMotion` reads them (the bit numbering and every choice are
/// documented in `src/slugs/motion.rs`).
///
/// # Errors
/// The first problem found, located in the spec or in the abstraction file.
pub fn parse_with_abstraction(
    source: &str,
    path: &Path,
    abstraction: &str,
    abstraction_path: &Path,
) -> Result<Game, SlugsError> {
    parse_with_abstraction_and_warnings(source, path, abstraction, abstraction_path)
        .map(|(game, _)| game)
}

/// [`parse_with_abstraction`], also returning rendered warnings about the pair (an abstraction
/// over a different number of BDD variables than the spec's bits make).
///
/// # Errors
/// As [`parse_with_abstraction`].
pub fn parse_with_abstraction_and_warnings(
    source: &str,
    path: &Path,
    abstraction: &str,
    abstraction_path: &Path,
) -> Result<(Game, Vec<String>), SlugsError> {
    motion::parse(
        source,
        &path.display().to_string(),
        abstraction,
        &abstraction_path.display().to_string(),
    )
}
