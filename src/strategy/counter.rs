//! The environment's counterstrategy as an explicit graph (the paper's Section 5.1), read off
//! the levels of [`SymbolicGame::solve_env`], with deadlock states and `M_X(q)`.
//!
//! A state `q` is a position `v = (γX(q), γU(q), γY(q))` (`γU` is the command that moved the
//! robot into `q`), the index of the system goal the environment keeps false and of the
//! environment goal it is fulfilling, and the one input `x'` the environment plays next. Its
//! moves list every command the system may answer with and every abstraction outcome of it:
//!
//! - an outcome that breaks `ρs` ends the play (a system loss) and is not followed; a command
//!   with such an outcome is *unsafe* and the abstraction, the environment's ally, takes it;
//! - of a safe command, the outcomes that keep the environment's certificate are successors;
//!   the others are outcomes the abstraction avoids (it never has to pick them);
//! - when every available command is unsafe (or none is available) the state is a
//!   **deadlock**: its input is stored, it has no successors (slugs' `--counterStrategy`
//!   deadlock form, docs/SLUGS.md §3.3, folded into the state that picks the input).
//!
//! Every play that follows the successors satisfies every environment goal infinitely often
//! and, from some point on, never fulfils one system goal (or ends in a deadlock).

mod explorer;
mod json;
mod step;

pub use explorer::Explorer;
pub use json::to_json;

use crate::game::GameError;
use crate::ir::logic::VarId;

/// At most this many valuations are listed in [`CounterState::winning_inputs`]: a list is
/// made at every state, so its cost is multiplied by the states (4096 rows at each of 32,768
/// states of Example 1 with ten unused inputs took minutes).
pub const WINNING_INPUTS_LIMIT: usize = 64;

/// An explicit counterstrategy.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct CounterStrategy {
    /// The environment's variables (`Owner::Env`, game order): the order of
    /// [`CounterState::input`] and of each entry of [`CounterState::winning_inputs`].
    pub input_vars: Vec<VarId>,
    /// The system's variables: the order of [`CounterMove::command`].
    pub command_vars: Vec<VarId>,
    /// The abstraction's variables (the cell; none for slugs files): the order of
    /// [`Outcome::config`].
    pub config_vars: Vec<VarId>,
    pub states: Vec<CounterState>,
    /// slugs' initial rule: losing input valuations for which sys init allows no output at
    /// all (the system cannot start; they have no initial state).
    pub unstartable_inputs: usize,
}

/// One counterstrategy state.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct CounterState {
    pub id: usize,
    /// Current value of every game variable, in [`Game::variables`] order.
    pub values: Vec<u32>,
    pub initial: bool,
    /// Index of the system liveness guarantee the environment keeps false (`i_s(q)`).
    pub blocked_goal: usize,
    /// Index of the environment liveness assumption being fulfilled (`i_e(q)`).
    pub pursued_assumption: usize,
    /// The `μW1` level of the position ([`EnvSolution::level_of`]): it never grows along a
    /// transition, and while it stays `blocked_goal` stays and is not fulfilled.
    pub level: usize,
    /// The least `n ≥ 1` with the position in `L^n` of `layers[blocked_goal][pursued_assumption]`
    /// at its level: the environment's distance to its target (a deadlock input at 1).
    #[serde(skip)]
    pub layer: usize,
    /// The environment's next input `x'`, over [`CounterStrategy::input_vars`].
    pub input: Vec<u32>,
    /// After `input` the system has no safe move; `moves` say why and nothing is followed.
    pub deadlock: bool,
    /// Every command available at the cell (slugs: every output `ρs` allows after `input`).
    pub moves: Vec<CounterMove>,
    /// `M_X(q)`: the legal inputs after which, whatever available command the system takes,
    /// some outcome breaks `ρs` or stays in the environment's winning region (the paper's
    /// `N^c` of the last pass, which is `Pre^c(lose')`). `None` when it has more than
    /// [`WINNING_INPUTS_LIMIT`] valuations.
    pub winning_inputs: Option<Vec<Vec<u32>>>,
    /// Some legal input is not in `M_X(q)`: after it the system has a move into its winning
    /// region (the paper's `Q_cut`). Exact even when `winning_inputs` is `None`.
    pub cut: bool,
    /// `input`, `deadlock`, `moves`, `winning_inputs` and `cut` are computed (an
    /// [`Explorer`] computes them when a state is first visited).
    #[serde(skip)]
    pub expanded: bool,
}

/// One system command at a state, after the state's input.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct CounterMove {
    /// Values of [`CounterStrategy::command_vars`].
    pub command: Vec<u32>,
    /// Some outcome breaks `ρs`: taking this command loses the play for the system.
    pub breaks_safety: bool,
    /// One per abstraction successor `y' ∈ δa(y, u')`, in value order (one outcome with an
    /// empty `config` for slugs files).
    pub outcomes: Vec<Outcome>,
}

/// One abstraction outcome of a command.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Outcome {
    /// Values of [`CounterStrategy::config_vars`].
    pub config: Vec<u32>,
    pub kind: OutcomeKind,
}

/// What the counterstrategy does with an outcome.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum OutcomeKind {
    /// Followed: the play continues in this state.
    Successor(usize),
    /// Breaks `ρs`: the system loses; not followed.
    BreaksSafety,
    /// The abstraction does not pick it (another outcome of the command is taken).
    Avoided,
}

impl CounterState {
    /// The followed successor states, sorted and deduplicated.
    pub fn successors(&self) -> Vec<usize> {
        let mut out: Vec<usize> = self
            .moves
            .iter()
            .flat_map(CounterMove::successors)
            .collect();
        out.sort_unstable();
        out.dedup();
        out
    }
}

impl CounterMove {
    /// The followed successor states of this command, in outcome order.
    pub fn successors(&self) -> impl Iterator<Item = usize> + '_ {
        self.outcomes.iter().filter_map(|o| match o.kind {
            OutcomeKind::Successor(s) => Some(s),
            _ => None,
        })
    }
}

/// Why no counterstrategy was produced.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CounterError {
    #[error(transparent)]
    Game(#[from] GameError),
    /// The budget counts states and the outcomes of their moves (each an edge a walk
    /// could follow), so a state with 2^k moves costs 2^k of it.
    #[error("the counterstrategy has more than {0} states and moves; raise --state-budget")]
    StateBudget(usize),
    #[error("the specification is realizable: there is no counterstrategy")]
    Realizable,
    #[error(
        "no position satisfies env init and sys init: the specification is unrealizable, but there is no play to counter"
    )]
    NoInitialPositions,
    #[error("internal error in the counterstrategy extraction (a bug in specmend): {0}")]
    Inconsistent(String),
}
