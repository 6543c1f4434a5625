//! Where a simulation starts: an initial position of the game (env init ∧ sys init, no
//! command yet) and a continuous state in its cell.

use super::eval::eval_formula;
use super::prng::SplitMix64;
use super::{SimulateError, World};
use crate::ir::logic::Motion;

/// Most inputs whose valuations are enumerated to find initial positions.
pub const MAX_ENUMERATED_INPUTS: usize = 16;

/// The chosen start.
#[derive(Clone, Debug, PartialEq)]
pub struct Start {
    /// `ξ(0)`.
    pub state: Vec<f64>,
    /// The initial position `v_0 = (x_0, none, y_0)`.
    pub position: Vec<u32>,
    /// How it was chosen, for the summary.
    pub how: String,
}

/// The start: at `state` when given (its cell must be an initial position), otherwise the
/// centre of an initial position's cell picked uniformly with `rng`. `inputs` fixes `x_0`
/// (a script's sample 0); otherwise it is picked with `rng` among those that make the
/// position initial.
///
/// Cost: one formula evaluation per candidate (free cells × input valuations; one cell
/// with `state`).
///
/// # Errors
/// A state outside the grid or on an obstacle, no initial position, or too many inputs.
pub fn choose(
    world: &World<'_>,
    state: Option<&[f64]>,
    inputs: Option<&[bool]>,
    rng: &mut SplitMix64,
) -> Result<Start, SimulateError> {
    let Some(motion) = &world.game.motion else {
        return Err(SimulateError::Start("the task has no abstraction".into()));
    };
    let cells: Vec<u32> = match state {
        Some(s) => vec![cell_of_start(world, motion, s)?],
        None => motion.free_cells.clone(),
    };
    let n = world.task.inputs.len();
    let valuations: Vec<Vec<bool>> = match inputs {
        Some(x) => vec![x.to_vec()],
        None if n > MAX_ENUMERATED_INPUTS => {
            return Err(SimulateError::Start(format!(
                "the task has {n} inputs; with more than {MAX_ENUMERATED_INPUTS} give the initial \
                 inputs with --inputs (line `0: ...`)"
            )));
        }
        None => (0..1u32 << n)
            .map(|bits| (0..n).map(|i| (bits >> i) & 1 == 1).collect())
            .collect(),
    };
    let mut chosen: Option<Vec<u32>> = None;
    let mut count: u64 = 0;
    let mut position = vec![0u32; world.game.variables.len()];
    position[world.layout.command] = world.no_command();
    for &cell in &cells {
        position[world.layout.cell] = cell;
        for x in &valuations {
            for (&var, &b) in world.layout.inputs.iter().zip(x) {
                position[var] = u32::from(b);
            }
            let initial = world
                .game
                .env_init
                .iter()
                .chain(&world.game.sys_init)
                .all(|f| eval_formula(f, &position, None));
            if initial {
                count += 1;
                // Reservoir sampling: each candidate is kept with probability 1/count.
                if rng.below(count) == 0 {
                    chosen = Some(position.clone());
                }
            }
        }
    }
    let with_inputs = match inputs {
        Some(x) => format!(
            " with the script's inputs of sample 0 ({})",
            world.inputs_label(x)
        ),
        None => String::new(),
    };
    let Some(position) = chosen else {
        return Err(SimulateError::Start(match state {
            Some(s) => format!(
                "--start {}: its cell {} is not an initial position (env init ∧ sys init){with_inputs}",
                world.state_label(s),
                world.grid.label(cells[0])
            ),
            None => format!("no initial position (env init ∧ sys init){with_inputs}"),
        }));
    };
    if !world.chooser.wins(&position) {
        return Err(SimulateError::Start(format!(
            "the initial position in cell {} is not winning",
            world.grid.label(position[world.layout.cell])
        )));
    }
    let cell = position[world.layout.cell];
    let (state, how) = match state {
        Some(s) => (
            s.to_vec(),
            format!("given by --start, in cell {}", world.grid.label(cell)),
        ),
        None => (
            world.grid.centre(cell),
            format!(
                "the centre of cell {}, one of {count} initial positions{with_inputs}, picked by the seed",
                world.grid.label(cell)
            ),
        ),
    };
    Ok(Start {
        state,
        position,
        how,
    })
}

/// The free cell holding a `--start` state.
fn cell_of_start(world: &World<'_>, motion: &Motion, s: &[f64]) -> Result<u32, SimulateError> {
    let names: Vec<&str> = world.grid.axes.iter().map(|a| a.name).collect();
    if s.len() != names.len() {
        return Err(SimulateError::Start(format!(
            "--start needs {} numbers ({}), found {}",
            names.len(),
            names.join(","),
            s.len()
        )));
    }
    if s.iter().any(|v| !v.is_finite()) {
        return Err(SimulateError::Start("--start needs finite numbers".into()));
    }
    let (w, h) = world.grid.extent;
    let Some(cell) = world.grid.cell_of(s) else {
        return Err(SimulateError::Start(format!(
            "--start {} is outside the state grid (the workspace is {w} m × {h} m, x right and y up \
             from its bottom-left corner)",
            world.state_label(s)
        )));
    };
    if motion.free_cells.binary_search(&cell).is_err() {
        return Err(SimulateError::Start(format!(
            "--start {} is in cell {}, which overlaps an obstacle",
            world.state_label(s),
            world.grid.label(cell)
        )));
    }
    Ok(cell)
}
