//! The vacuity guard for candidate revisions (SEMANTICS.md "Vacuity"): a revision that takes
//! away the environment's ability to keep its assumptions from some initial position is
//! dropped. Candidates extend the round's solved game in place ([`SymbolicGame::extended`]):
//! the task is not read again and the abstraction not rebuilt.

use super::{Revision, RevisionKind};
use crate::game::SymbolicGame;
use crate::game::solve::ForcedStarts;
use crate::game::symbolic::Extension;
use crate::ir::logic::F;
use crate::load::Loaded;

/// Decides whether revisions keep the environment's power to force its assumptions.
pub(crate) struct Judge<'a> {
    /// The round's game (also used to judge which inputs a deadlock needs).
    pub(crate) game: &'a SymbolicGame,
    loaded: &'a Loaded,
    /// Initial positions from which the environment forces its assumptions in the round's
    /// game.
    forced_starts: ForcedStarts,
}

impl<'a> Judge<'a> {
    /// # Errors
    /// The node budget, or cancellation.
    pub(crate) fn new(loaded: &'a Loaded, game: &'a SymbolicGame) -> Result<Self, crate::Error> {
        Ok(Judge {
            game,
            loaded,
            forced_starts: game.forced_starts()?,
        })
    }

    /// The round's game with `revisions` added keeps every such initial position forced.
    ///
    /// # Errors
    /// The node budget, cancellation, or (a bug) a formula that does not parse.
    pub(crate) fn keeps_force(&self, revisions: &[Revision]) -> Result<bool, crate::Error> {
        let extension = extension(self.loaded, revisions)?;
        let revised = self.game.extended(&extension)?;
        Ok(revised.still_forces(&self.forced_starts)?)
    }
}

/// `revisions` as formulas over the game of `loaded` (a TOML task), section by section.
///
/// # Errors
/// A formula that does not parse (the proposals write formulas over the task's own names,
/// so this is a bug), or a slugs file, which has no task to revise.
pub(crate) fn extension(
    loaded: &Loaded,
    revisions: &[Revision],
) -> Result<Extension, crate::Error> {
    let mut extension = Extension::default();
    for r in revisions {
        let (_, f) = lowered(loaded, r)?;
        match r.kind {
            RevisionKind::EnvSafety => extension.env_safety.push(f),
            RevisionKind::SysSafety => extension.sys_safety.push(f),
            RevisionKind::EnvLiveness => extension.env_liveness.push(f),
        }
    }
    Ok(extension)
}

/// One revision's formula, resolved against the task and lowered to the game.
///
/// # Errors
/// As [`extension`].
pub(crate) fn lowered(
    loaded: &Loaded,
    revision: &Revision,
) -> Result<(crate::spec::Located, F), crate::Error> {
    let Some((task, layout)) = &loaded.task else {
        return Err(crate::Error::NotATask);
    };
    let located = crate::spec::formula_of(task, &revision.formula)?;
    let f = crate::ir::lower::lower(task, layout, &located);
    Ok((located, f))
}
