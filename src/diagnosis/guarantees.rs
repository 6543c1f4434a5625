//! An unrealizable task: who is to blame, what cannot hold whatever the robot does, and a
//! minimal set of guarantees at fault, each line with its role and what deleting it does to
//! the core and to the file.

use super::core::{Items, Search};
use super::lines::{self, Deletions, Naming, complement, line_of, written};
use super::{
    Blame, Context, CoreLine, CoreRole, Diagnosis, Dropping, InputConstraints, Options, assumptions,
};
use crate::game::cooperative::Together;
use crate::game::starts::StartSet;
use crate::game::{GameError, SymbolicGame};
use crate::ir::logic::{InitRule, Part, Section};

/// Most cells named in a diagnosis.
const CELL_LIMIT: usize = 64;

/// Fills in `d` for an unrealizable task whose cooperative game is `together` (solved here
/// when `None`).
///
/// # Errors
/// The node budget, or cancellation.
pub(super) fn diagnose(
    cx: &Context<'_>,
    together: Option<&Together>,
    d: &mut Diagnosis,
) -> Result<(), GameError> {
    let game = cx.game;
    let computed;
    let together = match together {
        Some(t) => t,
        None => {
            computed = game.together()?;
            &computed
        }
    };
    let together_verdict = game.initial_verdict(&together.win)?;
    d.starts.losing_together =
        together_verdict.initial_positions - together_verdict.winning_initial;
    let blame = if together_verdict.realizable {
        Blame::Environment
    } else {
        Blame::Robot
    };
    d.blame = Some(blame);
    let losing = match blame {
        Blame::Robot => game.ops.and_not(&game.init, &together.win)?,
        Blame::Environment => game.ops.and_not(&game.init, &cx.solution.win)?,
    };
    if let Some((_, layout)) = &cx.loaded.task {
        let cells = crate::strategy::zones::cells_of(game, layout.cell, &losing, CELL_LIMIT)?;
        d.starts.cells = cells.into_iter().map(|c| layout.cell_name(c)).collect();
    }
    d.false_assumptions = assumptions::false_assumptions(cx)?;

    // Under the robotics rule `sys.init` says where the robot starts, a fact of the world:
    // dropping such a line adds starts that must win too (the test would not be monotone),
    // so those lines stay in every subset tried.
    let candidates: &[Section] = match game.init_rule {
        InitRule::Robotics => &[Section::SysSafety, Section::SysLiveness],
        InitRule::Slugs => &Section::GUARANTEES,
    };
    let mut items = written(cx.loaded, game, candidates);
    let together_core: Vec<Part> = if blame == Blame::Robot {
        let core = together_core(cx, &items, together)?;
        core.iter().map(|&k| items[k]).collect()
    } else {
        Vec::new()
    };
    // The core is searched with the cooperative core's lines first, so it is one of their
    // supersets (QuickXplain keeps earlier items in preference).
    let together_parts: Vec<Part> = together_core;
    items.sort_by_key(|p| !together_parts.contains(p));

    let mut test = |kept: &[usize]| -> Result<bool, GameError> {
        Ok(!cx
            .trials
            .borrow_mut()
            .realizable_without(&complement(&items, kept))?)
    };
    let mut search = Search::new(&mut test);
    let (cores, complete) = find_cores(&mut search, items.len(), cx.options)?;
    let mut deletions = Deletions::new();
    let mut described = Vec::with_capacity(cores.len());
    for core in &cores {
        described.push(describe_core(
            cx,
            &items,
            core,
            &mut search,
            &mut deletions,
        )?);
    }
    let first = cores.first().cloned().unwrap_or_default();
    let keeps: Vec<usize> = described
        .first()
        .map(|lines: &Vec<CoreLine>| {
            lines
                .iter()
                .filter(|l| l.role == Some(CoreRole::KeepsAssumptions))
                .filter_map(|l| items.iter().position(|p| *p == l.part))
                .collect()
        })
        .unwrap_or_default();
    let together_lines: Vec<usize> = together_parts
        .iter()
        .filter_map(|p| items.iter().position(|q| q == p))
        .collect();
    d.together_core = describe_together(cx, &items, &together_lines, &mut search, &mut deletions)?;
    drop(search);
    d.breakable_assumptions = assumptions::breakable(cx, &items, &first, &keeps)?;
    for core in &mut described {
        lines::sort(core);
    }
    d.record(described, complete, cx.options);
    d.input_constraints = input_constraints(game, d)?;
    Ok(())
}

/// One core, or every core up to the bound with `options.all`; the items must conflict.
pub(super) fn find_cores(
    search: &mut Search<'_, GameError>,
    items: usize,
    options: Options,
) -> Result<(Vec<Items>, bool), GameError> {
    let indices: Vec<usize> = (0..items).collect();
    if options.all {
        search.all_cores(&indices, options.bound.max(1))
    } else {
        Ok((vec![search.one_core(&indices)?], true))
    }
}

/// The lines of `core` (indices into `items`), each with what the core and the file become
/// without it and its role: a line keeps the assumptions when without it the rest of the
/// core is realizable only vacuously and the starts from which the environment forces its
/// assumptions shrink (the robot could then make it break them where it cannot now).
fn describe_core(
    cx: &Context<'_>,
    items: &[Part],
    core: &[usize],
    search: &mut Search<'_, GameError>,
    deletions: &mut Deletions,
) -> Result<Vec<CoreLine>, GameError> {
    let mut forced_by_core: Option<StartSet> = None;
    let mut lines = Vec::with_capacity(core.len());
    for &k in core {
        let kept: Vec<usize> = core.iter().copied().filter(|&i| i != k).collect();
        let rest = complement(items, &kept);
        let dropping = dropping_of(cx, items, search, &kept)?;
        let mut line = line_of(cx.loaded, items[k], dropping);
        let keeps = if dropping == Dropping::Vacuous {
            let forced = match &forced_by_core {
                Some(f) => f.clone(),
                None => {
                    let f = cx
                        .trials
                        .borrow_mut()
                        .forced_without(&complement(items, core))?;
                    forced_by_core = Some(f.clone());
                    f
                }
            };
            let now = cx.trials.borrow_mut().forced_without(&rest)?;
            !forced.within(&now)
        } else {
            false
        };
        line.role = Some(if keeps {
            CoreRole::KeepsAssumptions
        } else {
            CoreRole::Conflict
        });
        line.constrains_inputs = constrains_inputs(cx.game, line.part)?;
        lines.push(line);
    }
    deletions.describe(
        cx.loaded,
        cx.trials,
        search,
        items,
        core,
        Naming::Unrealizable,
        &mut lines,
    )?;
    Ok(lines)
}

/// What the lines `kept` (indices into `items`, the search's) become on their own: still
/// unrealizable (the search knows), or realizable, vacuously or not.
fn dropping_of(
    cx: &Context<'_>,
    items: &[Part],
    search: &mut Search<'_, GameError>,
    kept: &[usize],
) -> Result<Dropping, GameError> {
    Ok(if search.conflicts(&kept.iter().copied().collect())? {
        Dropping::Conflicting
    } else if cx
        .trials
        .borrow_mut()
        .vacuous_if_realizable(&complement(items, kept))?
    {
        Dropping::Vacuous
    } else {
        Dropping::Realizable
    })
}

/// A minimal set of guarantees (indices into `items`) that loses even when the environment
/// helps, from a start that loses the game as written and the cooperative game (a start the
/// robot wins only by making the environment break its assumptions is not where the task
/// fails; if every start that loses together is one, from any start that loses together).
/// Empty when no start with a position loses together (only inputs without a start do).
/// The search is the cooperative game of each subset, from those starts.
fn together_core(
    cx: &Context<'_>,
    items: &[Part],
    together: &Together,
) -> Result<Items, GameError> {
    let game = cx.game;
    let all = game.all_starts()?;
    let losing_together = all.minus(&game.starts_in(&together.win)?);
    let losing_both = losing_together.minus(&game.starts_in(&cx.solution.win)?);
    let targets = if losing_both.is_empty() {
        losing_together
    } else {
        losing_both
    };
    if targets.is_empty() {
        return Ok(Vec::new());
    }
    let mut solves = 0;
    let mut test = |kept: &[usize]| -> Result<bool, GameError> {
        solves += 1;
        let smaller = game.restricted(&complement(items, kept))?;
        let won = smaller.starts_in(&smaller.cooperative_win()?)?;
        Ok(!targets.within(&won))
    };
    let indices: Vec<usize> = (0..items.len()).collect();
    let core = Search::new(&mut test).one_core(&indices)?;
    cx.trials.borrow_mut().solves += solves;
    Ok(core)
}

/// The cooperative core's lines (indices into `items`), with what the core (in the game as
/// written) and the file become without each.
fn describe_together(
    cx: &Context<'_>,
    items: &[Part],
    core: &[usize],
    search: &mut Search<'_, GameError>,
    deletions: &mut Deletions,
) -> Result<Vec<CoreLine>, GameError> {
    let mut lines = Vec::with_capacity(core.len());
    for &k in core {
        let kept: Vec<usize> = core.iter().copied().filter(|&i| i != k).collect();
        let dropping = dropping_of(cx, items, search, &kept)?;
        let mut line = line_of(cx.loaded, items[k], dropping);
        line.constrains_inputs = constrains_inputs(cx.game, line.part)?;
        lines.push(line);
    }
    deletions.describe(
        cx.loaded,
        cx.trials,
        search,
        items,
        core,
        Naming::Unrealizable,
        &mut lines,
    )?;
    lines::sort(&mut lines);
    Ok(lines)
}

/// Whether `part` is a sys init line that constrains the inputs under slugs' rule.
fn constrains_inputs(game: &SymbolicGame, part: Part) -> Result<bool, GameError> {
    Ok(part.section == Section::SysInit
        && game.init_rule == InitRule::Slugs
        && game.sys_init_constrains_inputs(part.index)?)
}

/// slugs' rule: the inputs env init allows that no output sys init allows goes with, and
/// the sys init lines of `d`'s cores that constrain the inputs; `None` when neither.
fn input_constraints(
    game: &SymbolicGame,
    d: &Diagnosis,
) -> Result<Option<InputConstraints>, GameError> {
    if game.init_rule != InitRule::Slugs {
        return Ok(None);
    }
    let without = game.count_starts(&game.inputs_without_start()?);
    let mut lines: Vec<CoreLine> = Vec::new();
    let cores = d.cores.iter().flatten().chain([&d.core, &d.together_core]);
    for line in cores.flatten() {
        if line.constrains_inputs && !lines.iter().any(|l| l.part == line.part) {
            lines.push(line.clone());
        }
    }
    lines.sort_by_key(|l| l.line);
    Ok(
        (without > 0.0 || !lines.is_empty()).then_some(InputConstraints {
            inputs_without_start: without,
            lines,
        }),
    )
}
