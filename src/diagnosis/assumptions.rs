//! The assumptions' side of a diagnosis: assumptions that cannot hold from some start even
//! if the robot helps (a person fixes these first), and the assumptions the robot could make
//! the environment break if the lines of a core that keep them were gone.

use super::core::Search;
use super::lines::{Deletions, Naming, complement, line_of, written};
use super::{Context, CoreLine, Dropping, FalseAssumptions};
use crate::game::GameError;
use crate::game::starts::StartSet;
use crate::ir::logic::{Part, Section};
use std::collections::BTreeSet;

/// The assumption lines a search may leave out: the environment's safety and liveness (its
/// init lines stay, as the robot's do: they say where a play starts).
const LEFT_OUT: [Section; 2] = [Section::EnvSafety, Section::EnvLiveness];

/// Starts from which the environment cannot keep its assumptions even if the robot helps
/// (the two choose inputs and outputs together, the robot free of its own safety and
/// liveness guarantees, the abstraction still adversarial: the cooperative game of
/// [`crate::game::SymbolicGame::cooperative_win`] without them), and a minimal set of
/// assumption lines that already cannot hold from one of them. A start the players lose
/// with no assumption at all (the robot's dynamics alone) is not the assumptions' fault and
/// is not counted. `None` when there are no such starts.
///
/// # Errors
/// The node budget, or cancellation.
pub(super) fn false_assumptions(cx: &Context<'_>) -> Result<Option<FalseAssumptions>, GameError> {
    let game = cx.game;
    let assumptions = written(cx.loaded, game, &LEFT_OUT);
    if assumptions.is_empty() {
        return Ok(None);
    }
    let guarantees: BTreeSet<Part> =
        written(cx.loaded, game, &[Section::SysSafety, Section::SysLiveness])
            .into_iter()
            .collect();
    let mut free = guarantees.clone();
    free.extend(assumptions.iter().copied());
    let open = game.restricted(&free)?;
    let possible = open.starts_in(&open.cooperative_win()?)?;
    let mut solves = 1;
    let mut hopeless = |kept: &[usize]| -> Result<StartSet, GameError> {
        solves += 1;
        let mut dropped = guarantees.clone();
        dropped.extend(complement(&assumptions, kept));
        let kept_game = game.restricted(&dropped)?;
        Ok(possible.minus(&kept_game.starts_in(&kept_game.cooperative_win()?)?))
    };
    let all: Vec<usize> = (0..assumptions.len()).collect();
    let starts = hopeless(&all)?;
    if starts.is_empty() {
        cx.trials.borrow_mut().solves += 2;
        return Ok(None);
    }
    let count = game.count_starts(&starts);
    let mut test = |kept: &[usize]| -> Result<bool, GameError> { Ok(!hopeless(kept)?.is_empty()) };
    let mut search = Search::new(&mut test);
    let core = search.one_core(&all)?;
    let mut deletions = Deletions::new();
    let mut lines: Vec<CoreLine> = core
        .iter()
        .map(|&k| line_of(cx.loaded, assumptions[k], Dropping::Realizable))
        .collect();
    deletions.describe(
        cx.loaded,
        cx.trials,
        &mut search,
        &assumptions,
        &core,
        Naming::Never,
        &mut lines,
    )?;
    drop(search);
    cx.trials.borrow_mut().solves += solves;
    Ok(Some(FalseAssumptions {
        lines,
        starts: count,
    }))
}

/// A minimal set of assumptions the robot could make the environment break, from a start
/// where it cannot now, in the core `core` (indices into `items`, the guarantees the core
/// was searched among) without its lines `keeps`: with only those assumptions (the others
/// deleted) the environment no longer forces them from every start it forces the core's
/// from. Fewer assumptions are easier to keep, so the test is monotone (QuickXplain).
///
/// # Errors
/// The node budget, or cancellation.
pub(super) fn breakable(
    cx: &Context<'_>,
    items: &[Part],
    core: &[usize],
    keeps: &[usize],
) -> Result<Vec<CoreLine>, GameError> {
    let game = cx.game;
    let assumptions = written(cx.loaded, game, &LEFT_OUT);
    if keeps.is_empty() || assumptions.is_empty() {
        return Ok(Vec::new());
    }
    let forced = cx
        .trials
        .borrow_mut()
        .forced_without(&complement(items, core))?;
    let rest: Vec<usize> = core
        .iter()
        .copied()
        .filter(|k| !keeps.contains(k))
        .collect();
    let without_keeps = complement(items, &rest);
    let mut test = |kept: &[usize]| -> Result<bool, GameError> {
        let mut dropped = without_keeps.clone();
        dropped.extend(complement(&assumptions, kept));
        let now = cx.trials.borrow_mut().forced_without(&dropped)?;
        Ok(!forced.within(&now))
    };
    let mut search = Search::new(&mut test);
    let all: Vec<usize> = (0..assumptions.len()).collect();
    if !search.conflicts(&all.iter().copied().collect())? {
        // Cannot happen for a core whose `keeps` lines each shrink the forced starts; said
        // plainly rather than searched.
        return Ok(Vec::new());
    }
    let found = search.one_core(&all)?;
    let mut deletions = Deletions::new();
    let mut lines: Vec<CoreLine> = found
        .iter()
        .map(|&k| line_of(cx.loaded, assumptions[k], Dropping::Realizable))
        .collect();
    deletions.describe(
        cx.loaded,
        cx.trials,
        &mut search,
        &assumptions,
        &found,
        Naming::Never,
        &mut lines,
    )?;
    drop(search);
    Ok(lines)
}
