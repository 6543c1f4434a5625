//! A resolved [`crate::spec::Task`] → [`crate::ir::logic::Game`]: variables, the abstraction
//! (grid moves, or the abstraction of a continuous model) and the formulas with names
//! replaced by variable predicates.
//!
//! For continuous models, region names are strengthened by eq. (epsformula): in the formula's
//! negation normal form a positive occurrence of a region means its deflated cells
//! `γa(Ř^ε)`, a negative one its inflated cells `γa(R̂^ε)`. A cell name `xK` means "the robot's
//! position is in map square K" (no margin: it names abstract states, as revisions do).

use crate::abstraction::continuous::{self, AbstractionError, Progress, RegionCells, StateGrid};
use crate::abstraction::grid;
use crate::ir::logic::{
    F, Formula, Game, InitRule, Motion, MoveTable, Origins, Owner, VarId, Variable,
};
use crate::spec::{ContinuousRobot, Expr, Located, Robot, Symbol, Task};
use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::Arc;

/// Why a task cannot become a game.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CompileError {
    #[error("the map has no free cell: the robot has nowhere to be")]
    NoFreeCell,
    #[error("the robot's abstraction: {0}")]
    Abstraction(#[from] AbstractionError),
}

/// Where the robot's cells are in the world.
#[derive(Clone, Debug)]
pub enum Geometry {
    /// Cells are the map's squares.
    Grid,
    /// Cells are the abstraction's (position, heading or velocity) cells.
    Continuous(Arc<StateGrid>),
}

/// Where each part of the task lives in the game.
#[derive(Clone, Debug)]
pub struct Layout {
    /// Variable of each env input, in `Task::inputs` order.
    pub inputs: Vec<VarId>,
    pub command: VarId,
    pub cell: VarId,
    pub geometry: Geometry,
    /// A continuous model's cells of each region for eq. (epsformula), in `Workspace::regions`
    /// order (empty on a grid, where a region is its squares).
    pub region_cells: Arc<[RegionCells]>,
}

impl Layout {
    /// How a cell is shown: `x7` on a grid, `(x 1.20, y 0.45, theta 0.30)` (its centre) for a
    /// continuous model.
    pub fn cell_name(&self, cell: u32) -> String {
        match &self.geometry {
            Geometry::Grid => format!("x{}", u64::from(cell) + 1),
            Geometry::Continuous(grid) => grid.label(cell),
        }
    }

    /// How a command value is shown (`E`; `v 0.40, omega -0.20`), `None` for "no command
    /// yet".
    pub fn command_name(&self, task: &Task, value: u32) -> Option<String> {
        match (&task.robot, &self.geometry) {
            (Robot::Grid(g), _) => g.commands.get(value as usize).map(|c| c.name().to_string()),
            (Robot::Continuous(_), Geometry::Continuous(grid)) => grid
                .inputs
                .get(value as usize)
                .map(|_| grid.command_label(value)),
            (Robot::Continuous(_), Geometry::Grid) => None,
        }
    }

    /// The named bit fields of a cell's code, least significant first: `(coordinate, bits)`
    /// for a continuous model (internal coordinates such as `theta` first, then `x`, `y`);
    /// empty on a grid, where the cell is one number.
    pub fn cell_fields(&self) -> Vec<(String, u32)> {
        match &self.geometry {
            Geometry::Grid => Vec::new(),
            Geometry::Continuous(grid) => {
                let mut fields: Vec<(u32, String, u32)> = grid
                    .axes
                    .iter()
                    .zip(&grid.fields)
                    .map(|(a, f)| (f.shift, a.name.to_string(), f.width))
                    .collect();
                fields.sort_unstable();
                fields.into_iter().map(|(_, name, w)| (name, w)).collect()
            }
        }
    }

    /// The regions a cell is in: on a grid its square's; for a continuous model those
    /// holding the cell's centre (the plain regions, without the ε margins).
    pub fn regions_at(&self, task: &Task, cell: u32) -> Vec<String> {
        let ws = &task.workspace;
        let square = match &self.geometry {
            Geometry::Grid => Some(cell),
            Geometry::Continuous(grid) => {
                let c = grid.centre(cell);
                StateGrid::map_square(ws, c[0], c[1])
            }
        };
        ws.regions
            .iter()
            .filter(|r| square.is_some_and(|k| r.cells.binary_search(&k).is_ok()))
            .map(|r| r.name.clone())
            .collect()
    }
}

/// What region and cell names mean as sets of cells.
enum Cells {
    Grid,
    Continuous {
        regions: Vec<RegionCells>,
        grid: Arc<StateGrid>,
    },
}

/// Builds the game of a task: inputs (env), the command `u` (sys, with one extra value for
/// "no command yet"), and the cell `y` (abstraction), in that order (the BDD order).
///
/// # Errors
/// A map without free cells, or an abstraction that fails.
pub fn compile(task: &Task) -> Result<(Game, Layout), CompileError> {
    compile_with_progress(task, &mut |_, _| true)
}

/// [`compile`], reporting the abstraction's progress (continuous models) to `progress`,
/// which can cancel it by returning `false`.
///
/// # Errors
/// As [`compile`], and cancellation.
pub fn compile_with_progress(
    task: &Task,
    progress: Progress<'_>,
) -> Result<(Game, Layout), CompileError> {
    let ws = &task.workspace;
    let (commands, free_cells, cell_domain, moves, cells, progress_assumption) = match &task.robot {
        Robot::Grid(robot) => {
            let free_cells = grid::free_cells(ws);
            let cells = u32::try_from(ws.rows * ws.cols).unwrap_or(u32::MAX);
            let commands = u32::try_from(robot.commands.len()).unwrap_or(u32::MAX);
            let moves = grid::move_table(ws, robot)?;
            (
                commands,
                free_cells,
                cells.max(1),
                moves,
                Cells::Grid,
                false,
            )
        }
        Robot::Continuous(robot) => continuous_parts(task, robot, progress)?,
    };
    if free_cells.is_empty() {
        return Err(CompileError::NoFreeCell);
    }
    let mut variables: Vec<Variable> = task
        .inputs
        .iter()
        .map(|name| Variable::boolean(name.clone(), Owner::Env))
        .collect();
    let inputs: Vec<VarId> = (0..task.inputs.len()).collect();
    let command = variables.len();
    variables.push(Variable {
        name: "u".into(),
        owner: Owner::Sys,
        domain: commands + 1,
    });
    let cell = variables.len();
    variables.push(Variable {
        name: "y".into(),
        owner: Owner::Abstraction,
        domain: cell_domain,
    });
    let (geometry, region_cells) = match cells {
        Cells::Grid => (Geometry::Grid, Arc::from(Vec::new())),
        Cells::Continuous { grid, regions } => (Geometry::Continuous(grid), Arc::from(regions)),
    };
    let layout = Layout {
        inputs,
        command,
        cell,
        geometry,
        region_cells,
    };
    let to =
        |list: &[Located]| -> Vec<F> { list.iter().map(|l| lower(task, &layout, l)).collect() };
    let game = Game {
        variables,
        env_init: to(&task.env.init),
        sys_init: to(&task.sys.init),
        env_safety: to(&task.env.safety),
        sys_safety: to(&task.sys.safety),
        env_liveness: to(&task.env.liveness),
        sys_liveness: to(&task.sys.liveness),
        motion: Some(Motion {
            command,
            no_command: Some(commands),
            cell,
            free_cells,
            moves,
            progress: progress_assumption,
        }),
        init_rule: InitRule::Robotics,
        // The lines are known only with the source text: `load` fills them.
        origins: Origins::new(),
        labels: Default::default(),
    };
    Ok((game, layout))
}

type Parts = (u32, Vec<u32>, u32, MoveTable, Cells, bool);

fn continuous_parts(
    task: &Task,
    robot: &ContinuousRobot,
    progress: Progress<'_>,
) -> Result<Parts, CompileError> {
    let ws = &task.workspace;
    let (grid, factored) = continuous::build(ws, robot, progress)?;
    let regions = ws
        .regions
        .iter()
        .map(|r| continuous::region_cells(ws, &grid, &r.cells, robot.epsilon))
        .collect();
    let commands = factored.commands;
    let free = factored.free.clone();
    let domain = 1u32 << grid.code_bits();
    Ok((
        commands,
        free,
        domain,
        MoveTable::Factored(factored),
        Cells::Continuous {
            regions,
            grid: Arc::new(grid),
        },
        robot.progress,
    ))
}

/// One formula of `task` as a game formula over `layout`'s variables (names replaced by
/// variable predicates, regions ε-strengthened by eq. (epsformula) for continuous models).
/// Revisions are lowered this way too, so an accepted one extends the game in place.
pub fn lower(task: &Task, layout: &Layout, formula: &Located) -> F {
    Names {
        task,
        layout,
        lowered: RefCell::new(HashMap::new()),
    }
    .formula(&formula.expr, false, true)
}

struct Names<'a> {
    task: &'a Task,
    layout: &'a Layout,
    /// Each subformula lowered once per (next, polarity): a continuous model's `<->` needs
    /// both sides in both polarities, and without this a chain of them would double the
    /// work (and the formula) at every `<->`.
    lowered: RefCell<HashMap<(*const Expr, bool, bool), F>>,
}

impl Names<'_> {
    /// One formula; `primed` is set inside `(f)'`; `positive` is false under an odd number
    /// of negations (the polarity in the negation normal form). The result shares the
    /// formulas of subexpressions met again ([`Names::lowered`]).
    fn formula(&self, expr: &Expr, primed: bool, positive: bool) -> F {
        let key = (std::ptr::from_ref(expr), primed, positive);
        if let Some(f) = self.lowered.borrow().get(&key) {
            return f.clone();
        }
        let f = self.lower_node(expr, primed, positive);
        self.lowered.borrow_mut().insert(key, f.clone());
        f
    }

    fn lower_node(&self, expr: &Expr, primed: bool, positive: bool) -> F {
        let go = |e: &Expr, pos: bool| self.formula(e, primed, pos);
        match expr {
            Expr::Const(b, _) => Formula::constant(*b),
            Expr::Name {
                symbol, primed: p, ..
            } => self.name(*symbol, primed || *p, positive),
            Expr::Not(a) => Formula::not(go(a, !positive)),
            Expr::And(a, b) => Formula::and(go(a, positive), go(b, positive)),
            Expr::Or(a, b) => Formula::or(go(a, positive), go(b, positive)),
            Expr::Implies(a, b) => Formula::implies(go(a, !positive), go(b, positive)),
            // `a <-> b` is `(a -> b) & (b -> a)`: each side occurs with both polarities.
            Expr::Iff(a, b) => match self.layout.geometry {
                Geometry::Grid => Formula::iff(go(a, positive), go(b, positive)),
                Geometry::Continuous(_) => Formula::and(
                    Formula::implies(go(a, !positive), go(b, positive)),
                    Formula::implies(go(b, !positive), go(a, positive)),
                ),
            },
            Expr::Next(a, _) => self.formula(a, true, positive),
        }
    }

    fn name(&self, symbol: Symbol, primed: bool, positive: bool) -> F {
        let (task, layout) = (self.task, self.layout);
        match symbol {
            Symbol::Input(i) => Formula::bit(layout.inputs[i], primed),
            Symbol::Region(r) => match &layout.geometry {
                Geometry::Grid => {
                    Formula::is_in(layout.cell, primed, task.workspace.regions[r].cells.clone())
                }
                Geometry::Continuous(_) => {
                    let regions = &layout.region_cells;
                    let cells = if positive {
                        &regions[r].deflated
                    } else {
                        &regions[r].inflated
                    };
                    Formula::is_in(layout.cell, primed, cells.clone())
                }
            },
            Symbol::Command(c) => {
                let index = match &task.robot {
                    Robot::Grid(g) => g.commands.iter().position(|&k| k == c),
                    Robot::Continuous(_) => None,
                };
                match index {
                    Some(i) => Formula::is_in(
                        layout.command,
                        primed,
                        vec![u32::try_from(i).unwrap_or(u32::MAX)],
                    ),
                    // The parser only resolves commands the robot has.
                    None => Formula::constant(false),
                }
            }
            Symbol::Near {
                region,
                millimetres,
            } => {
                let metres = f64::from(millimetres) / 1000.0;
                let squares = &task.workspace.regions[region].cells;
                let cells = match &layout.geometry {
                    Geometry::Grid => grid::cells_near(&task.workspace, squares, metres),
                    Geometry::Continuous(grid) => {
                        continuous::cells_near(&task.workspace, grid, squares, metres)
                    }
                };
                Formula::is_in(layout.cell, primed, cells)
            }
            Symbol::Cell(k) => match &layout.geometry {
                Geometry::Grid => Formula::is_in(layout.cell, primed, vec![k]),
                Geometry::Continuous(grid) => Formula::is_in(
                    layout.cell,
                    primed,
                    continuous::square_cells(&task.workspace, grid, k),
                ),
            },
        }
    }
}
