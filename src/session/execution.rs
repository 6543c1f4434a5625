//! The counterstrategy execution shown beside a round ([`Session::execution`]) and the one
//! `specmend trace` prints ([`Session::trace`]).

use super::Session;
use crate::check::Loaded;
use crate::game::SymbolicGame;
use crate::game::counter_solve::EnvSolution;
use crate::strategy::counter::{CounterError, Explorer};
use crate::strategy::trace::{self, Trace};
use std::sync::Arc;

/// A counterstrategy execution, with the explorer it was walked on (the UI's play mode goes
/// on from it).
pub struct Execution {
    pub trace: Option<Trace>,
    /// The task the explorer's states belong to (with the accepted revisions).
    pub loaded: Arc<Loaded>,
    pub explorer: Option<Explorer>,
    /// Why there is no trace, when there is none.
    pub note: Option<String>,
}

/// The counterstrategy of the last round, kept for its execution.
pub(super) struct Kept {
    pub(super) loaded: Arc<Loaded>,
    pub(super) explorer: Option<Explorer>,
    pub(super) note: Option<String>,
}

impl Session {
    /// The execution to show beside the last round: a grid task's shortest path to a
    /// deadlock (or a lasso around a livelock) in its extracted counterstrategy; for a
    /// continuous model, or a counterstrategy over the state budget, one execution walked
    /// on demand after the environment's fixpoint. `None` after a realizable round.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn execution(&mut self) -> Result<Option<Execution>, crate::Error> {
        let Some(kept) = self.kept.take() else {
            return Ok(None);
        };
        let Kept {
            loaded,
            explorer,
            note,
        } = kept;
        if let Some(mut explorer) = explorer {
            let complete = note.is_none();
            let trace = if complete {
                trace::trace(&loaded, &mut explorer)?
            } else {
                trace::explored_trace(&loaded, &mut explorer)?
            };
            return Ok(Some(Execution {
                trace,
                loaded,
                explorer: Some(explorer),
                note,
            }));
        }
        if note.is_some() {
            return Ok(Some(Execution {
                trace: None,
                loaded,
                explorer: None,
                note,
            }));
        }
        let game = self.solve()?.game;
        let env = Arc::new(game.solve_env()?);
        Ok(Some(walked(loaded, game, env)?))
    }

    /// One counterstrategy execution of the task with the accepted revisions, without solving
    /// the GR(1) game first (the environment's fixpoint decides the verdict too: the game is
    /// determined). `None` when realizable. A grid counterstrategy within the state budget is
    /// extracted whole; a larger one, or a continuous model's, is walked on demand.
    ///
    /// # Errors
    /// The node budget, cancellation, or a game without initial positions.
    pub fn trace(&mut self) -> Result<Option<Trace>, crate::Error> {
        let (loaded, game) = self.revised(&self.accepted_revisions())?;
        let env = Arc::new(game.solve_env()?);
        let mut explorer = match Explorer::new(game, env, self.limits.state_budget) {
            Ok(e) => e,
            Err(CounterError::Realizable) => return Ok(None),
            Err(e) => return Err(e.into()),
        };
        if !loaded.is_continuous() {
            match explorer.expand_all() {
                Ok(()) => return trace::trace(&loaded, &mut explorer),
                Err(CounterError::StateBudget(_)) => {}
                Err(e) => return Err(e.into()),
            }
        }
        explorer.set_state_budget(usize::MAX);
        trace::explored_trace(&loaded, &mut explorer)
    }
}

/// One execution walked on demand ([`trace::explored_trace`]).
fn walked(
    loaded: Arc<Loaded>,
    game: Arc<SymbolicGame>,
    env: Arc<EnvSolution>,
) -> Result<Execution, crate::Error> {
    let mut explorer = match Explorer::new(game, env, usize::MAX) {
        Ok(e) => e,
        Err(CounterError::Game(g)) => return Err(g.into()),
        Err(e) => {
            return Ok(Execution {
                trace: None,
                loaded,
                explorer: None,
                note: Some(format!("no counterstrategy: {e}")),
            });
        }
    };
    let trace = trace::explored_trace(&loaded, &mut explorer)?;
    let note = trace
        .is_none()
        .then(|| "no execution found within the walk's limit".to_string());
    Ok(Execution {
        trace,
        loaded,
        explorer: Some(explorer),
        note,
    })
}
