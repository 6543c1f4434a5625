//! The vacuity guard for candidate revisions (SEMANTICS.md "Vacuity"): a revision that takes
//! away the environment's ability to keep its assumptions from some initial position is
//! dropped.

use super::Revision;
use super::apply::with_revisions;
use crate::check::{self, Loaded};
use crate::game::SymbolicGame;
use biodivine_lib_bdd::Bdd;
use std::path::Path;

/// Decides whether revised spec texts keep the environment's power to force its assumptions.
pub(crate) struct Judge {
    /// The original game (also used to judge which inputs a deadlock needs).
    pub(crate) game: SymbolicGame,
    /// Initial positions from which the environment forces its assumptions in the original.
    forced_starts: Bdd,
}

impl Judge {
    pub(crate) fn new(loaded: &Loaded) -> Result<Judge, crate::Error> {
        let game = SymbolicGame::new(&loaded.game, check::DEFAULT_NODE_BUDGET)?;
        let forced_starts = game.forced_starts()?;
        Ok(Judge {
            game,
            forced_starts,
        })
    }

    /// The text with `revisions` added keeps every such initial position forced. Revisions
    /// change formulas only, so the revised game has the same variables and encoding (grid
    /// games use the declared order).
    pub(crate) fn keeps_force(
        &self,
        source: &str,
        revisions: &[Revision],
    ) -> Result<bool, crate::Error> {
        let text = with_revisions(source, revisions)?;
        let loaded = check::load(&text, Path::new("candidate.toml"))?;
        let g = SymbolicGame::new(&loaded.game, check::DEFAULT_NODE_BUDGET)?;
        if g.enc.num_vars() != self.game.enc.num_vars() {
            return Ok(false);
        }
        Ok(g.still_forces(&self.forced_starts)?)
    }
}
