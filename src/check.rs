//! `specmend check`: decide realizability and vacuity of a spec file.

use crate::game::{GameError, SymbolicGame};
use crate::ir::logic::Game;
pub use crate::load::{Loaded, load, load_with_progress, read};
use crate::spec::{self, Task};
use std::path::Path;
use std::time::Instant;

/// What `check` finds out about one file.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CheckReport {
    pub realizable: bool,
    /// Realizable, but the system can make the environment break its assumptions from some
    /// initial position (docs/SEMANTICS.md §8). Always false when unrealizable.
    pub vacuous: bool,
    /// Number of initial positions (TOML tasks) or allowed initial input valuations (slugs).
    #[serde(serialize_with = "crate::game::count::serialize")]
    pub initial_positions: f64,
    /// How many of them are winning.
    #[serde(serialize_with = "crate::game::count::serialize")]
    pub winning_initial: f64,
    /// Number of positions (valid current-state valuations) in the game.
    #[serde(serialize_with = "crate::game::count::serialize")]
    pub positions: f64,
    /// Node count of the winning region's BDD; `None` when `check` stopped before the
    /// fixpoint ended, as soon as no initial position was left (unrealizable).
    pub winning_region_nodes: Option<usize>,
    /// Node count of the largest transition-relation BDD.
    pub relation_nodes: usize,
    /// Warnings about the file, rendered.
    pub warnings: Vec<String>,
    /// Assumptions the model adds to the file's own (the progress assumption).
    pub assumptions: Vec<String>,
    /// The robot's abstraction, for continuous models.
    pub abstraction: Option<AbstractionSummary>,
    /// For the paper authors' motion files (`--abstraction`): the verdict of their tool's
    /// initial-state test ([`SymbolicGame::paper_code_verdict`]).
    pub paper_code_verdict: Option<bool>,
    pub time_ms: f64,
}

/// How large a continuous model's abstraction is and what it cost.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct AbstractionSummary {
    pub model: String,
    /// Abstract states (free cells of `[X]η`).
    pub cells: usize,
    /// Commands (`[U]μ`).
    pub commands: u32,
    /// `(cell, command, successor)` triples of `δa`.
    #[serde(serialize_with = "crate::game::count::serialize")]
    pub transitions: f64,
    /// Nodes of the `δa` BDD.
    pub delta_nodes: usize,
    /// Time to compute the abstraction (integration, growth bounds, successor intervals).
    pub build_ms: f64,
}

/// The built-in progress assumption, as shown to the user.
pub const PROGRESS_ASSUMPTION: &str = "progress (built in): always eventually, the robot leaves its cell whenever its command allows leaving, GF(δa(y,u') ⊆ {y} | y' != y)";

/// Default node budget of one BDD (about 12 bytes a node: 20 M nodes is 240 MB per BDD).
pub const DEFAULT_NODE_BUDGET: usize = 20_000_000;

/// Decides realizability and vacuity of a loaded game.
///
/// # Errors
/// The node budget.
pub fn check_game(game: &Game, node_budget: usize) -> Result<CheckReport, GameError> {
    let started = Instant::now();
    let symbolic = SymbolicGame::new(game, node_budget)?;
    let mut report = report(game, &symbolic, Solve::VerdictOnly)?.0;
    report.time_ms = started.elapsed().as_secs_f64() * 1000.0;
    Ok(report)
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
    let (mut report, solution) = solve(game, &symbolic)?;
    report.time_ms = started.elapsed().as_secs_f64() * 1000.0;
    Ok((report, symbolic, solution))
}

/// Decides realizability and vacuity of `game` encoded as `symbolic` (which may extend it,
/// [`SymbolicGame::extended`]); `time_ms` is the solve's.
///
/// # Errors
/// The node budget, or cancellation.
pub fn solve(
    game: &Game,
    symbolic: &SymbolicGame,
) -> Result<(CheckReport, crate::game::Solution), GameError> {
    report(game, symbolic, Solve::Whole)
}

/// How much of the fixpoint a report needs.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Solve {
    /// The winning region and the rings, for strategies and revisions.
    Whole,
    /// The verdict and its counts: an unrealizable game may stop as soon as no initial
    /// position is left ([`SymbolicGame::solve_for_verdict`]).
    VerdictOnly,
}

/// [`solve`], or with `need` the verdict alone.
fn report(
    game: &Game,
    symbolic: &SymbolicGame,
    need: Solve,
) -> Result<(CheckReport, crate::game::Solution), GameError> {
    let started = Instant::now();
    // The paper code's initial test reads the winning region itself.
    let paper_code = match (&game.motion, game.init_rule) {
        (Some(m), crate::ir::logic::InitRule::Slugs) => m.no_command.is_none(),
        _ => false,
    };
    let (reordered, solution, complete) = match need {
        Solve::VerdictOnly if !paper_code => {
            symbolic.solve_for_verdict(game, &Default::default())?
        }
        _ => (None, symbolic.solve()?, true),
    };
    // The solution is in the encoding of the order the fixpoint ended in; the relations
    // reported are the game's as encoded first.
    let relation_nodes = symbolic.relation_nodes;
    let symbolic = reordered.as_ref().unwrap_or(symbolic);
    let solved_at = started.elapsed();
    let verdict = symbolic.initial_verdict(&solution.win)?;
    let vacuous = if verdict.realizable {
        let force = symbolic.env_can_force()?;
        symbolic.is_vacuous(&solution.win, &force)?
    } else {
        false
    };
    if std::env::var_os("SPECMEND_TRACE").is_some() {
        eprintln!(
            "GR(1) fixpoint {solved_at:?} ({} CPre), vacuity {:?}",
            solution.cpre_calls,
            started.elapsed() - solved_at
        );
    }
    let report = CheckReport {
        realizable: verdict.realizable,
        vacuous,
        initial_positions: verdict.initial_positions,
        winning_initial: verdict.winning_initial,
        positions: symbolic.count_current(&symbolic.valid),
        winning_region_nodes: complete.then(|| solution.win.size()),
        relation_nodes,
        warnings: Vec::new(),
        assumptions: game
            .motion
            .as_ref()
            .filter(|m| m.progress)
            .map(|_| vec![PROGRESS_ASSUMPTION.to_string()])
            .unwrap_or_default(),
        abstraction: abstraction_summary(game, symbolic),
        paper_code_verdict: if paper_code {
            Some(symbolic.paper_code_verdict(&solution.win)?)
        } else {
            None
        },
        time_ms: started.elapsed().as_secs_f64() * 1000.0,
    };
    Ok((report, solution))
}

fn abstraction_summary(game: &Game, g: &SymbolicGame) -> Option<AbstractionSummary> {
    let m = game.motion.as_ref()?;
    let crate::ir::logic::MoveTable::Factored(f) = &m.moves else {
        return None;
    };
    let bdds = g.motion.as_ref()?;
    let (u, y) = (&g.enc.vars[m.command], &g.enc.vars[m.cell]);
    let bits = y.current.len() + u.next.len() + y.next.len();
    Some(AbstractionSummary {
        model: String::new(),
        cells: f.free.len(),
        commands: f.commands,
        transitions: g.count_over(&bdds.delta, bits),
        delta_nodes: bdds.delta.size(),
        build_ms: 0.0,
    })
}

/// Fills in what only the loader knows (the model, the abstraction's build time).
pub fn complete_report(report: &mut CheckReport, loaded: &Loaded) {
    report.warnings = loaded.warnings.clone();
    if let Some(a) = &mut report.abstraction {
        if let Some((
            Task {
                robot: spec::Robot::Continuous(r),
                ..
            },
            _,
        )) = &loaded.task
        {
            a.model = r.model.clone();
        }
        a.build_ms = loaded.abstraction_ms.unwrap_or(0.0);
    }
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

/// The explicit counterstrategy of an unrealizable loaded game (docs/SEMANTICS.md
/// §7): the environment's fixpoint, then every reachable state expanded
/// ([`crate::strategy::counter::Explorer::expand_all`]).
///
/// # Errors
/// The node or state budget, a realizable game, or a game without initial positions.
pub fn counterstrategy(
    loaded: &Loaded,
    node_budget: usize,
    state_budget: usize,
) -> Result<crate::strategy::counter::CounterStrategy, crate::strategy::counter::CounterError> {
    let mut explorer = explorer(loaded, node_budget, state_budget)?;
    explorer.expand_all()?;
    Ok(explorer.into_strategy())
}

/// The counterstrategy to visit on demand ([`Explorer`](crate::strategy::counter::Explorer)):
/// the environment's fixpoint is solved, only the initial states are listed.
///
/// # Errors
/// As [`counterstrategy`].
pub fn explorer(
    loaded: &Loaded,
    node_budget: usize,
    state_budget: usize,
) -> Result<crate::strategy::counter::Explorer, crate::strategy::counter::CounterError> {
    let symbolic = SymbolicGame::new(&loaded.game, node_budget)?;
    let env = symbolic.solve_env()?;
    crate::strategy::counter::Explorer::new(
        std::sync::Arc::new(symbolic),
        std::sync::Arc::new(env),
        state_budget,
    )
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
