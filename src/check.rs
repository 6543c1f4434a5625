//! `specmend check`: decide realizability and vacuity of a spec file.

use crate::compile::{self, Layout};
use crate::game::{GameError, SymbolicGame};
use crate::logic::Game;
use crate::slugs;
use crate::spec::{self, Task};
use std::path::Path;
use std::time::Instant;

/// What `check` finds out about one file.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CheckReport {
    pub realizable: bool,
    /// Realizable, but the system can make the environment break its assumptions from some
    /// initial position (SEMANTICS.md "Vacuity"). Always false when unrealizable.
    pub vacuous: bool,
    /// Number of initial positions (TOML tasks) or allowed initial input valuations (slugs).
    pub initial_positions: f64,
    /// How many of them are winning.
    pub winning_initial: f64,
    /// Number of positions (valid current-state valuations) in the game.
    pub positions: f64,
    /// Node count of the winning region's BDD.
    pub winning_region_nodes: usize,
    /// Node count of the largest transition-relation BDD.
    pub relation_nodes: usize,
    /// Warnings about the file, rendered.
    pub warnings: Vec<String>,
    pub time_ms: f64,
}

/// Default node budget of one BDD (about 12 bytes a node: 20 M nodes is 240 MB per BDD).
pub const DEFAULT_NODE_BUDGET: usize = 20_000_000;

/// A spec file turned into a game, whatever its format.
pub struct Loaded {
    pub game: Game,
    pub warnings: Vec<String>,
    /// Present for TOML tasks.
    pub task: Option<(Task, Layout)>,
}

/// Reads a spec file's text into a game; the format is chosen by `path`'s extension
/// (`.toml` tasks, `.structuredslugs`, `.slugsin`, slugs' `.txt` examples).
///
/// # Errors
/// A located parse error, or a task the engine cannot take yet.
pub fn load(source: &str, path: &Path) -> Result<Loaded, crate::Error> {
    if let Some(dialect) = slugs::Dialect::from_path(path) {
        let game = slugs::parse(source, path, dialect)?;
        return Ok(Loaded {
            game,
            warnings: Vec::new(),
            task: None,
        });
    }
    let (task, warnings) = spec::parse(source, path)?;
    let (game, layout) = compile::compile(&task).map_err(|source| crate::Error::Compile {
        path: path.display().to_string(),
        source,
    })?;
    Ok(Loaded {
        game,
        warnings: warnings.into_iter().map(|w| w.message).collect(),
        task: Some((task, layout)),
    })
}

/// Decides realizability and vacuity of a loaded game.
///
/// # Errors
/// The node budget.
pub fn check_game(game: &Game, node_budget: usize) -> Result<CheckReport, GameError> {
    Ok(solved(game, node_budget)?.0)
}

/// [`check_game`], keeping the solved game for strategy extraction and revisions.
///
/// # Errors
/// The node budget.
pub fn solved(
    game: &Game,
    node_budget: usize,
) -> Result<(CheckReport, SymbolicGame, crate::game::Solution), GameError> {
    let started = Instant::now();
    let symbolic = SymbolicGame::new(game, node_budget)?;
    let solution = symbolic.solve()?;
    let verdict = symbolic.initial_verdict(&solution.win)?;
    let vacuous = if verdict.realizable {
        let force = symbolic.env_can_force()?;
        symbolic.is_vacuous(&solution.win, &force)?
    } else {
        false
    };
    let report = CheckReport {
        realizable: verdict.realizable,
        vacuous,
        initial_positions: verdict.initial_positions,
        winning_initial: verdict.winning_initial,
        positions: symbolic.count_current(&symbolic.valid),
        winning_region_nodes: solution.win.size(),
        relation_nodes: symbolic.relation_nodes,
        warnings: Vec::new(),
        time_ms: started.elapsed().as_secs_f64() * 1000.0,
    };
    Ok((report, symbolic, solution))
}

/// The check report and, when realizable, the explicit controller as JSON, from one solve.
///
/// # Errors
/// The node or state budget.
pub fn check_with_controller(
    loaded: &Loaded,
    node_budget: usize,
    state_budget: usize,
) -> Result<(CheckReport, Option<serde_json::Value>), crate::Error> {
    let (report, symbolic, solution) = solved(&loaded.game, node_budget)?;
    let doc = if report.realizable {
        let controller = crate::strategy::controller::extract(&symbolic, &solution, state_budget)?;
        Some(crate::strategy::json::to_json(
            &loaded.game,
            loaded.task.as_ref(),
            &controller,
        ))
    } else {
        None
    };
    Ok((report, doc))
}

/// The explicit controller of a realizable loaded game, as JSON.
///
/// # Errors
/// The node or state budget, or an unrealizable game.
pub fn controller_json(
    loaded: &Loaded,
    node_budget: usize,
    state_budget: usize,
) -> Result<serde_json::Value, crate::Error> {
    check_with_controller(loaded, node_budget, state_budget)?
        .1
        .ok_or_else(|| crate::strategy::controller::ControllerError::Unrealizable.into())
}

/// Checks the text of a spec file (see [`load`] for the formats).
///
/// # Errors
/// A located parse error, or a failure of the engine (node budget).
pub fn check_source(source: &str, path: &Path) -> Result<CheckReport, crate::Error> {
    let loaded = load(source, path)?;
    let mut report = check_game(&loaded.game, DEFAULT_NODE_BUDGET)?;
    report.warnings = loaded.warnings;
    Ok(report)
}

/// Reads and checks a file.
///
/// # Errors
/// As [`check_source`], plus I/O errors.
pub fn check_file(path: &Path) -> Result<CheckReport, crate::Error> {
    check_source(&read(path)?, path)
}

/// Reads a file as text, naming it in the error.
///
/// # Errors
/// I/O errors, and files that are not UTF-8.
pub fn read(path: &Path) -> Result<String, crate::Error> {
    std::fs::read_to_string(path).map_err(|source| crate::Error::Io {
        path: path.display().to_string(),
        source,
    })
}

/// The explicit counterstrategy of an unrealizable loaded game (SEMANTICS.md "The
/// environment's side"): the environment's fixpoint, then the extraction of
/// [`crate::strategy::counter::extract`].
///
/// # Errors
/// The node or state budget, a realizable game, or a game without initial positions.
pub fn counterstrategy(
    loaded: &Loaded,
    node_budget: usize,
    state_budget: usize,
) -> Result<crate::strategy::counter::CounterStrategy, crate::strategy::counter::CounterError> {
    let symbolic = SymbolicGame::new(&loaded.game, node_budget)?;
    let env = symbolic.solve_env()?;
    crate::strategy::counter::extract(&symbolic, &env, state_budget)
}

/// [`counterstrategy`] as JSON, labelled like the controller's.
///
/// # Errors
/// As [`counterstrategy`].
pub fn counterstrategy_json(
    loaded: &Loaded,
    node_budget: usize,
    state_budget: usize,
) -> Result<serde_json::Value, crate::strategy::counter::CounterError> {
    let cs = counterstrategy(loaded, node_budget, state_budget)?;
    Ok(crate::strategy::counter::to_json(
        &loaded.game,
        loaded.task.as_ref(),
        &cs,
    ))
}
