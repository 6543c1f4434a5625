//! A realizable but vacuous task: a minimal set of assumptions the robot can make the
//! environment break from some start (fewer assumptions are easier to keep, so the test is
//! monotone), each line with what the file becomes without it.

use super::core::Search;
use super::guarantees::find_cores;
use super::lines::{self, Deletions, Naming, complement, line_of, written};
use super::{Blame, Context, Diagnosis, Dropping, Verdict, assumptions};
use crate::game::GameError;
use crate::ir::logic::Section;

/// Fills in `d` for a realizable task that is vacuous. The env init lines stay in every
/// subset tried: dropping one adds starts, which can only add starts the robot wins by
/// breaking the assumptions (the test would not be monotone).
///
/// # Errors
/// The node budget, or cancellation.
pub(super) fn diagnose(cx: &Context<'_>, d: &mut Diagnosis) -> Result<(), GameError> {
    d.verdict = Verdict::Vacuous;
    d.blame = Some(Blame::Environment);
    d.false_assumptions = assumptions::false_assumptions(cx)?;
    let game = cx.game;
    let items = written(cx.loaded, game, &[Section::EnvSafety, Section::EnvLiveness]);
    let mut test = |kept: &[usize]| -> Result<bool, GameError> {
        let dropped = complement(&items, kept);
        let force = cx.trials.borrow_mut().force_without(&dropped)?.win;
        game.restricted(&dropped)?
            .is_vacuous(&cx.solution.win, &force)
    };
    let mut search = Search::new(&mut test);
    let (cores, complete) = find_cores(&mut search, items.len(), cx.options)?;
    let mut deletions = Deletions::new();
    let mut described = Vec::with_capacity(cores.len());
    for core in &cores {
        let mut core_lines = Vec::with_capacity(core.len());
        for &k in core {
            core_lines.push(line_of(cx.loaded, items[k], Dropping::Realizable));
        }
        deletions.describe(
            cx.loaded,
            cx.trials,
            &mut search,
            &items,
            core,
            Naming::Never,
            &mut core_lines,
        )?;
        lines::sort(&mut core_lines);
        described.push(core_lines);
    }
    drop(search);
    d.record(described, complete, cx.options);
    Ok(())
}
