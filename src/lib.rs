//! specmend: GR(1) synthesis for robot tasks over discrete abstractions, and explanations of
//! why a task cannot be guaranteed.
//!
//! Data flows one way: spec file ([`spec`]) → [`ir::logic::Game`] ([`ir::lower`], [`slugs`]) →
//! BDD game ([`game`]) → verdict ([`check`]), controller or counterstrategy ([`strategy`]) →
//! revisions ([`revision`]) → sentences ([`explain`]).
//!
//! ```
//! use std::path::Path;
//! let text = include_str!("../specs/paper_example1.toml");
//! let report = specmend::check::check_source(text, Path::new("paper_example1.toml")).unwrap();
//! assert!(!report.realizable); // the paper's Example 1 deadlocks at x5
//! ```

pub mod abstraction;
pub mod check;
pub mod cli;
pub mod diagnosis;
pub mod diagnostic;
pub mod explain;
pub mod game;
pub mod ir;
pub mod load;
pub mod memory;
pub mod revision;
pub mod save;
pub mod session;
pub mod simulate;
pub mod slugs;
pub mod spec;
pub mod spectra;
pub mod strategy;
pub mod tui;

/// Everything that can go wrong in the library, for the CLI to print.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A spec, slugs or DDDMP file that cannot be read, located in it.
    #[error(transparent)]
    Source(#[from] diagnostic::SourceError),
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error(transparent)]
    Game(#[from] game::GameError),
    #[error(transparent)]
    Controller(#[from] strategy::controller::ControllerError),
    #[error(transparent)]
    Counter(#[from] strategy::counter::CounterError),
    #[error(transparent)]
    Apply(#[from] revision::apply::ApplyError),
    #[error("revisions apply to TOML tasks only; a slugs file has no workspace to revise")]
    NotATask,
    #[error("{path}: {source}")]
    Compile {
        path: String,
        source: ir::lower::CompileError,
    },
}
