//! Why a task is not realizable, for any task: who is to blame, a minimal set of the
//! task's lines that conflict, and what dropping each of them gives.
//!
//! - **Blame** ([`Blame`]): the cooperative game of [`SymbolicGame::cooperative_win`]
//!   decides whether a helping environment would let the robot win. If not, no assumption
//!   about the environment can make the task realizable without making it vacuous.
//! - **Core** ([`Core`]): a minimal set of the guarantees (each written formula of a
//!   `sys` section) that is unrealizable with all the assumptions; dropping any one of its
//!   lines makes it realizable (QuickXplain over the monotone "unrealizable" test, each test
//!   an early-stopping solve of the game restricted to the lines kept).
//! - For a **vacuous** task (realizable only because the robot can make the environment
//!   break its assumptions) the core is a minimal set of assumptions the robot can force
//!   false; for a task with **no initial position** it is a minimal set of contradicting
//!   init lines.

pub mod analyses;
mod core;
mod words;

use crate::game::cooperative::Together;
use crate::game::{GameError, Solution, SymbolicGame};
use crate::ir::logic::{InitRule, Part, Section};
use crate::load::Loaded;
use serde::Serialize;
use std::collections::BTreeSet;

pub use words::section_name;

/// What to search for.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// List every core (up to `bound`), not only one.
    pub all: bool,
    /// Most cores listed with `all`.
    pub bound: usize,
    /// Also run slugs' analyses ([`analyses`]): sixteen solves, and one per assumption of a
    /// realizable task.
    pub analyses: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            all: false,
            bound: 20,
            analyses: false,
        }
    }
}

/// The answer to "why".
#[derive(Clone, Debug, Serialize)]
pub struct Diagnosis {
    pub realizable: bool,
    /// Realizable only because the robot can make the environment break its assumptions.
    pub vacuous: bool,
    pub verdict: Verdict,
    /// Who must change for the task to be realizable (absent when it is realizable and not
    /// vacuous).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub blame: Option<Blame>,
    /// One minimal conflicting set of lines (empty when realizable and not vacuous).
    pub core: Vec<CoreLine>,
    /// When the robot is to blame: a minimal set of guarantees that loses even when the
    /// environment helps (the core is searched among them first). `dropping` is not judged
    /// for these lines.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub together_core: Vec<CoreLine>,
    /// With `--all`: every core found, up to the bound.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cores: Option<Vec<Vec<CoreLine>>>,
    /// Whether `cores` lists every core (the bound was not reached).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cores_complete: Option<bool>,
    pub starts: Starts,
    /// The diagnosis in sentences, most important first.
    pub sentences: Vec<String>,
    /// slugs' analyses, with `Options::analyses`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub analyses: Option<analyses::Analyses>,
    /// Realizability solves the search ran.
    pub solves: usize,
}

/// The kind of failure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    Realizable,
    /// Realizable, but only vacuously.
    Vacuous,
    Unrealizable,
    /// No position satisfies the init sections.
    NoInitialPosition,
}

/// Who is to blame for an unrealizable (or vacuous) task.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Blame {
    /// A cooperating environment would let the robot win from every start: assumptions
    /// about the environment (the paper's revisions) can fix the task.
    Environment,
    /// Even a helping environment cannot let the robot win from some start: only a change
    /// to what the robot promises (or to its dynamics) can.
    Robot,
}

impl Blame {
    pub fn word(self) -> &'static str {
        match self {
            Blame::Environment => "environment",
            Blame::Robot => "robot",
        }
    }
}

/// One line of a core.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct CoreLine {
    /// `sys.safety`, … for a TOML task; the slugs section, `SYS_TRANS`, … for a slugs file.
    pub section: String,
    /// 0-based position in that section's list as written.
    pub index: usize,
    /// 1-based line in the file.
    pub line: usize,
    /// The formula as written.
    pub formula: String,
    /// What the core becomes without this line.
    pub dropping: Dropping,
    #[serde(skip)]
    pub part: Part,
}

impl CoreLine {
    /// `line 12 (sys.safety #1): F`.
    pub fn summary(&self) -> String {
        format!(
            "line {} ({} #{}): {}",
            self.line,
            self.section,
            self.index + 1,
            self.formula
        )
    }
}

/// What a core becomes without one of its lines.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Dropping {
    /// Realizable, and the environment can still keep its assumptions: a fix.
    Realizable,
    /// Realizable only because the robot can then make the environment break its
    /// assumptions: no fix.
    Vacuous,
    /// Still failing (only for the init lines of a task with no initial position, where
    /// the test is not realizability).
    Conflicting,
}

/// The initial positions and how many lose.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Starts {
    #[serde(serialize_with = "crate::game::count::serialize")]
    pub total: f64,
    /// Losing in the game as written.
    #[serde(serialize_with = "crate::game::count::serialize")]
    pub losing: f64,
    /// Losing even when the environment helps.
    #[serde(serialize_with = "crate::game::count::serialize")]
    pub losing_together: f64,
    /// Robot tasks: the cells of the starts that lose even when the environment helps (if
    /// any), else of those that lose.
    pub cells: Vec<String>,
}

/// Why `game` (the encoded game of `loaded`) is realizable or not.
///
/// # Errors
/// The node budget, or cancellation.
pub fn diagnose(
    loaded: &Loaded,
    game: &SymbolicGame,
    options: Options,
) -> Result<Diagnosis, GameError> {
    diagnose_solved(loaded, game, &game.solve()?, None, options)
}

/// [`diagnose`] for a game already solved (`solution` is `game.solve()`), and perhaps its
/// cooperative game too (`together` is `game.together()`, as [`blame`] was decided on).
///
/// # Errors
/// The node budget, or cancellation.
pub fn diagnose_solved(
    loaded: &Loaded,
    game: &SymbolicGame,
    solution: &Solution,
    together: Option<&Together>,
    options: Options,
) -> Result<Diagnosis, GameError> {
    let mut d = diagnosis_of(loaded, game, solution, together, options)?;
    if options.analyses {
        let fine = d.verdict == Verdict::Realizable;
        d.analyses = Some(analyses::analyse(loaded, game, fine)?);
    }
    Ok(d)
}

fn diagnosis_of(
    loaded: &Loaded,
    game: &SymbolicGame,
    solution: &Solution,
    together: Option<&Together>,
    options: Options,
) -> Result<Diagnosis, GameError> {
    let mut diagnosis = Diagnosis {
        realizable: false,
        vacuous: false,
        verdict: Verdict::Unrealizable,
        blame: None,
        core: Vec::new(),
        together_core: Vec::new(),
        cores: None,
        cores_complete: None,
        starts: Starts::default(),
        sentences: Vec::new(),
        analyses: None,
        solves: 0,
    };
    if !game.has_initial_position()? {
        return no_initial_position(loaded, game, options, diagnosis);
    }
    let verdict = game.initial_verdict(&solution.win)?;
    diagnosis.starts.total = verdict.initial_positions;
    diagnosis.starts.losing = verdict.initial_positions - verdict.winning_initial;
    if verdict.realizable {
        diagnosis.realizable = true;
        let force = game.env_can_force()?;
        if !game.is_vacuous(&solution.win, &force)? {
            diagnosis.verdict = Verdict::Realizable;
            diagnosis.sentences = vec!["The specification is realizable.".to_string()];
            return Ok(diagnosis);
        }
        return vacuous(loaded, game, solution, options, diagnosis);
    }
    let computed;
    let together = match together {
        Some(t) => &t.win,
        None => {
            computed = game.cooperative_win()?;
            &computed
        }
    };
    let together_verdict = game.initial_verdict(together)?;
    diagnosis.starts.losing_together =
        together_verdict.initial_positions - together_verdict.winning_initial;
    let blame = if together_verdict.realizable {
        Blame::Environment
    } else {
        Blame::Robot
    };
    diagnosis.blame = Some(blame);
    let losing = match blame {
        Blame::Robot => game.ops.and_not(&game.init, together)?,
        Blame::Environment => game.ops.and_not(&game.init, &solution.win)?,
    };
    if let Some((_, layout)) = &loaded.task {
        let cells = crate::strategy::zones::cells_of(game, layout.cell, &losing, CELL_LIMIT)?;
        diagnosis.starts.cells = cells.into_iter().map(|c| layout.cell_name(c)).collect();
    }

    // Under the robotics rule `sys.init` says where the robot starts, a fact of the world:
    // dropping such a line adds starts that must win too (the test would not be monotone),
    // so those lines stay in every subset tried.
    let candidates: &[Section] = match game.init_rule {
        InitRule::Robotics => &[Section::SysSafety, Section::SysLiveness],
        InitRule::Slugs => &Section::GUARANTEES,
    };
    let mut items = written(loaded, game, candidates);
    let mut solves = 0;
    if blame == Blame::Robot {
        // The lines that lose even with a helping environment (a minimal set, by the same
        // search over the cooperative game); the core is then searched with them first, so
        // it is one of their subsets (QuickXplain keeps earlier items in preference).
        let mut together_test = |kept: &[usize]| -> Result<bool, GameError> {
            solves += 1;
            let smaller = game.restricted(&complement(&items, kept))?;
            let together = smaller.cooperative_win()?;
            Ok(!smaller.initial_verdict(&together)?.realizable)
        };
        let (found, _) = search(&items, Options::default(), &mut together_test)?;
        let together_core = found.into_iter().next().unwrap_or_default();
        diagnosis.together_core = lines_of(
            loaded,
            &items,
            std::slice::from_ref(&together_core),
            Dropping::Realizable,
        )
        .remove(0);
        let first = together_core.iter().map(|&k| items[k]);
        let rest = (0..items.len())
            .filter(|k| !together_core.contains(k))
            .map(|k| items[k]);
        items = first.chain(rest).collect();
    }
    let mut test = |kept: &[usize]| -> Result<bool, GameError> {
        solves += 1;
        let dropped = complement(&items, kept);
        Ok(!game.restricted(&dropped)?.decide()?)
    };
    let mut search = core::Search::new(&mut test);
    let (cores, complete) = find_cores(&mut search, items.len(), options)?;
    let mut described = Vec::with_capacity(cores.len());
    for core in &cores {
        described.push(describe_guarantees(
            loaded,
            game,
            &items,
            core,
            &mut search,
        )?);
    }
    drop(search);
    diagnosis.solves = solves;
    diagnosis.record(described, complete, options);
    diagnosis.sentences = words::unrealizable(loaded, &diagnosis);
    Ok(diagnosis)
}

/// The line of `d`'s core to drop when the robot is to blame and its promises must change:
/// the first whose removal from the whole task makes it realizable and not vacuous, else
/// the first whose removal from the core does (the next diagnosis finds the next conflict).
/// `None` when no line of the core is such a fix.
///
/// # Errors
/// The node budget, or cancellation.
pub fn weakening(game: &SymbolicGame, d: &Diagnosis) -> Result<Option<CoreLine>, GameError> {
    for line in &d.core {
        if line.dropping != Dropping::Realizable {
            continue;
        }
        let smaller = game.restricted(&BTreeSet::from([line.part]))?;
        let solution = smaller.solve()?;
        if smaller.initial_verdict(&solution.win)?.realizable
            && !smaller.is_vacuous(&solution.win, &smaller.env_can_force()?)?
        {
            return Ok(Some(line.clone()));
        }
    }
    Ok(d.core
        .iter()
        .find(|l| l.dropping == Dropping::Realizable)
        .cloned())
}

/// Who is to blame for an unrealizable game whose cooperative game is `together`: whether
/// the two players together win from every start.
///
/// # Errors
/// The node budget, or cancellation.
pub fn blame(game: &SymbolicGame, together: &Together) -> Result<Blame, GameError> {
    Ok(if game.initial_verdict(&together.win)?.realizable {
        Blame::Environment
    } else {
        Blame::Robot
    })
}

/// The written formulas of `sections` (a formula a reader added, such as a structuredslugs
/// range constraint, is always kept).
fn written(loaded: &Loaded, game: &SymbolicGame, sections: &[Section]) -> Vec<Part> {
    sections
        .iter()
        .flat_map(|&section| {
            (0..game.formula_count(section)).map(move |index| Part { section, index })
        })
        .filter(|part| loaded.game.origins.contains_key(part))
        .collect()
}

/// The items not in `kept`, as parts to drop.
fn complement(items: &[Part], kept: &[usize]) -> BTreeSet<Part> {
    items
        .iter()
        .enumerate()
        .filter(|(i, _)| !kept.contains(i))
        .map(|(_, p)| *p)
        .collect()
}

/// One core, or every core up to the bound with `options.all`; the items must conflict.
fn search(
    items: &[Part],
    options: Options,
    test: &mut dyn FnMut(&[usize]) -> Result<bool, GameError>,
) -> Result<(Vec<Vec<usize>>, bool), GameError> {
    find_cores(&mut core::Search::new(test), items.len(), options)
}

/// [`search`] on a search whose remembered answers the caller goes on using.
fn find_cores(
    search: &mut core::Search<'_, GameError>,
    items: usize,
    options: Options,
) -> Result<(Vec<Vec<usize>>, bool), GameError> {
    let indices: Vec<usize> = (0..items).collect();
    if options.all {
        search.all_cores(&indices, options.bound.max(1))
    } else {
        Ok((vec![search.one_core(&indices)?], true))
    }
}

/// A guarantee core's lines, each with what the core becomes without it. Whether the rest
/// conflicts is asked of `search` (the core search has usually answered it already); its
/// vacuity needs the environment's forcing fixpoint, and under slugs' rule the winning
/// region too (the robotics rule's starts do not depend on it).
fn describe_guarantees(
    loaded: &Loaded,
    game: &SymbolicGame,
    items: &[Part],
    core: &[usize],
    search: &mut core::Search<'_, GameError>,
) -> Result<Vec<CoreLine>, GameError> {
    let mut lines = Vec::with_capacity(core.len());
    for &k in core {
        let kept: Vec<usize> = core.iter().copied().filter(|&i| i != k).collect();
        let dropping = if search.conflicts(&kept.iter().copied().collect())? {
            Dropping::Conflicting
        } else if rest_is_vacuous(game, &complement(items, &kept))? {
            Dropping::Vacuous
        } else {
            Dropping::Realizable
        };
        lines.push(line_of(loaded, items[k], dropping));
    }
    Ok(lines)
}

/// Whether `game` without `dropped`, known to be realizable, is vacuous.
fn rest_is_vacuous(game: &SymbolicGame, dropped: &BTreeSet<Part>) -> Result<bool, GameError> {
    let smaller = game.restricted(dropped)?;
    let force = smaller.env_can_force()?;
    match smaller.init_rule {
        // The starts are all of `init`: `win` is not read.
        InitRule::Robotics => smaller.is_vacuous(&smaller.init, &force),
        InitRule::Slugs => smaller.is_vacuous(&smaller.solve()?.win, &force),
    }
}

impl Diagnosis {
    /// Keeps the first of `cores` as the core, and all of them with `options.all`.
    fn record(&mut self, cores: Vec<Vec<CoreLine>>, complete: bool, options: Options) {
        self.core = cores.first().cloned().unwrap_or_default();
        if options.all {
            self.cores = Some(cores);
            self.cores_complete = Some(complete);
        }
    }
}

/// Each core (indices into `items`) as its lines, all with the same `dropping`.
fn lines_of(
    loaded: &Loaded,
    items: &[Part],
    cores: &[Vec<usize>],
    dropping: Dropping,
) -> Vec<Vec<CoreLine>> {
    cores
        .iter()
        .map(|core| {
            core.iter()
                .map(|&k| line_of(loaded, items[k], dropping))
                .collect()
        })
        .collect()
}

fn line_of(loaded: &Loaded, part: Part, dropping: Dropping) -> CoreLine {
    let origin = loaded.game.origins.get(&part);
    CoreLine {
        section: section_name(loaded, part.section).to_string(),
        index: part.index,
        line: origin.map_or(0, |o| o.line),
        formula: origin.map(|o| o.text.clone()).unwrap_or_default(),
        dropping,
        part,
    }
}

/// A realizable but vacuous task: a minimal set of assumptions the robot can make the
/// environment break from some start (fewer assumptions are easier to keep, so the test is
/// monotone).
fn vacuous(
    loaded: &Loaded,
    game: &SymbolicGame,
    solution: &Solution,
    options: Options,
    mut diagnosis: Diagnosis,
) -> Result<Diagnosis, GameError> {
    diagnosis.verdict = Verdict::Vacuous;
    diagnosis.blame = Some(Blame::Environment);
    let items = written(loaded, game, &Section::ASSUMPTIONS);
    let mut solves = 0;
    let mut test = |kept: &[usize]| -> Result<bool, GameError> {
        solves += 1;
        let smaller = game.restricted(&complement(&items, kept))?;
        smaller.is_vacuous(&solution.win, &smaller.env_can_force()?)
    };
    let (cores, complete) = search(&items, options, &mut test)?;
    diagnosis.solves = solves;
    let described = lines_of(loaded, &items, &cores, Dropping::Realizable);
    diagnosis.record(described, complete, options);
    diagnosis.sentences = words::vacuous(&diagnosis);
    Ok(diagnosis)
}

/// No position satisfies the init sections: a minimal set of init lines that contradict
/// each other (under slugs' rule, of `ENV_INIT`: the file is then trivially realizable).
fn no_initial_position(
    loaded: &Loaded,
    game: &SymbolicGame,
    options: Options,
    mut diagnosis: Diagnosis,
) -> Result<Diagnosis, GameError> {
    diagnosis.verdict = Verdict::NoInitialPosition;
    let sections: &[Section] = match game.init_rule {
        InitRule::Robotics => &[Section::EnvInit, Section::SysInit],
        InitRule::Slugs => &[Section::EnvInit],
    };
    // slugs' rule calls a file without initial inputs realizable (for every input
    // valuation allowed there is nothing to show): vacuously.
    diagnosis.realizable = game.init_rule == InitRule::Slugs;
    diagnosis.vacuous = diagnosis.realizable;
    let items = written(loaded, game, sections);
    let mut solves = 0;
    let mut test = |kept: &[usize]| -> Result<bool, GameError> {
        solves += 1;
        Ok(!game
            .restricted(&complement(&items, kept))?
            .has_initial_position()?)
    };
    let (cores, complete) = search(&items, options, &mut test)?;
    diagnosis.solves = solves;
    let described = lines_of(loaded, &items, &cores, Dropping::Conflicting);
    let robot_line = described
        .first()
        .is_some_and(|core| core.iter().any(|l| l.part.section.is_guarantee()));
    diagnosis.blame = Some(if robot_line {
        Blame::Robot
    } else {
        Blame::Environment
    });
    diagnosis.record(described, complete, options);
    diagnosis.sentences = words::no_initial_position(&diagnosis);
    Ok(diagnosis)
}

/// Most cells named in a diagnosis.
const CELL_LIMIT: usize = 64;
