//! The vacuity guard for candidate revisions (docs/SEMANTICS.md §8): a revision that takes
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

/// `revisions` as formulas over the game of `loaded`, section by section.
///
/// # Errors
/// A formula that does not parse (the proposals write formulas over the task's own names,
/// so this is a bug), or a slugs file's revision that does not carry its formula.
pub(crate) fn extension(
    loaded: &Loaded,
    revisions: &[Revision],
) -> Result<Extension, crate::Error> {
    let mut extension = Extension::default();
    for r in revisions {
        let f = lowered(loaded, r)?;
        match r.kind {
            RevisionKind::EnvSafety => extension.env_safety.push(f),
            RevisionKind::SysSafety => extension.sys_safety.push(f),
            RevisionKind::EnvLiveness => extension.env_liveness.push(f),
        }
    }
    Ok(extension)
}

/// One revision's formula over the game: the one it carries (a slugs file's), or its text
/// resolved against the task and lowered.
///
/// # Errors
/// As [`extension`].
pub(crate) fn lowered(loaded: &Loaded, revision: &Revision) -> Result<F, crate::Error> {
    if let Some(f) = &revision.lowered {
        return Ok(f.clone());
    }
    let Some((task, layout)) = &loaded.task else {
        return Err(crate::Error::NotATask);
    };
    let located = located(task, revision)?;
    Ok(crate::ir::lower::lower(task, layout, &located))
}

/// A TOML task's revision as a formula of the task (names resolved, span in its own text).
///
/// # Errors
/// A formula that does not parse over the task's names (a bug of the proposal).
pub(crate) fn located(
    task: &crate::spec::Task,
    revision: &Revision,
) -> Result<crate::spec::Located, crate::Error> {
    Ok(crate::spec::formula_of(task, &revision.formula)?)
}
