//! A task without initial positions: a minimal set of init lines that contradict each other
//! (under slugs' rule, of `ENV_INIT`: `check` then calls the file realizable, as slugs does).

use super::core::Search;
use super::guarantees::find_cores;
use super::lines::{self, Deletions, Naming, complement, line_of, written};
use super::{Blame, Context, Diagnosis, Dropping, Verdict};
use crate::game::GameError;
use crate::ir::logic::{InitRule, Section};

/// Fills in `d` for a task without initial positions.
///
/// # Errors
/// The node budget, or cancellation.
pub(super) fn diagnose(cx: &Context<'_>, d: &mut Diagnosis) -> Result<(), GameError> {
    let game = cx.game;
    d.verdict = Verdict::NoInitialPosition;
    let sections: &[Section] = match game.init_rule {
        InitRule::Robotics => &[Section::EnvInit, Section::SysInit],
        InitRule::Slugs => &[Section::EnvInit],
    };
    // slugs' rule calls a file without initial inputs realizable (for every input valuation
    // allowed there is nothing to show); `check` says so too, and not vacuous.
    d.realizable = game.init_rule == InitRule::Slugs;
    let items = written(cx.loaded, game, sections);
    let mut test = |kept: &[usize]| -> Result<bool, GameError> {
        Ok(!game
            .restricted(&complement(&items, kept))?
            .has_initial_position()?)
    };
    let mut search = Search::new(&mut test);
    let (cores, complete) = find_cores(&mut search, items.len(), cx.options)?;
    let mut deletions = Deletions::new();
    let mut described = Vec::with_capacity(cores.len());
    for core in &cores {
        let mut core_lines = Vec::with_capacity(core.len());
        for &k in core {
            core_lines.push(line_of(cx.loaded, items[k], Dropping::Conflicting));
        }
        deletions.describe(
            cx.loaded,
            cx.trials,
            &mut search,
            &items,
            core,
            Naming::Always,
            &mut core_lines,
        )?;
        lines::sort(&mut core_lines);
        described.push(core_lines);
    }
    drop(search);
    let robot_line = described
        .first()
        .is_some_and(|core| core.iter().any(|l| l.part.section.is_guarantee()));
    d.blame = Some(if robot_line {
        Blame::Robot
    } else {
        Blame::Environment
    });
    d.record(described, complete, cx.options);
    Ok(())
}
