//! The symbolic game: BDD encoding of a [`crate::ir::logic::Game`], the controllable predecessor,
//! the GR(1) fixpoint, the initial-position rule and the vacuity check (docs/SEMANTICS.md).

/// A failure of the symbolic engine.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum GameError {
    #[error(
        "the BDD for {what} grew past the node budget of {budget} nodes; the task is too large for this budget (raise it with --node-budget)"
    )]
    NodeBudget { what: String, budget: usize },
    #[error("the game has {0} BDD variables; at most 65535 are supported")]
    TooManyVariables(usize),
    #[error("cancelled")]
    Cancelled,
    #[error(
        "{exceeded} while building the BDD for {what}; the task is too large for this cap (raise it with --memory-cap GIB, or make the task smaller)"
    )]
    Memory {
        what: String,
        exceeded: crate::memory::Exceeded,
    },
}

pub mod cooperative;
pub mod count;
pub mod counter_solve;
mod cpre;
pub mod deadlock;
pub mod encoding;
pub mod formula;
pub mod motion;
pub mod ops;
pub mod order;
pub mod partition;
mod relprod;
pub mod reorder;
mod restrict;
mod sift;
pub mod solve;
pub mod starts;
pub mod symbolic;

pub use solve::{InitialVerdict, Solution};

/// `SPECMEND_TRACE=1` prints the engine's choices and progress on stderr (the candidate
/// variable orders, the fixpoint's sizes and times), for profiling.
pub(crate) fn trace() -> bool {
    static TRACE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *TRACE.get_or_init(|| std::env::var_os("SPECMEND_TRACE").is_some())
}
pub use symbolic::SymbolicGame;
