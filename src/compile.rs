//! A resolved [`crate::spec::Task`] → [`crate::logic::Game`]: variables, the grid abstraction
//! and the formulas with names replaced by variable predicates.

use crate::abstraction::grid;
use crate::logic::{F, Formula, Game, InitRule, Motion, Owner, VarId, Variable};
use crate::spec::{Expr, Located, Robot, Symbol, Task};

/// Why a task cannot become a game (yet).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CompileError {
    #[error(
        "model `{0}` is not supported yet: only `grid` tasks can be synthesized in this version"
    )]
    UnsupportedModel(String),
    #[error("the map has no free cell: the robot has nowhere to be")]
    NoFreeCell,
}

/// Where each part of the task lives in the game.
#[derive(Clone, Debug)]
pub struct Layout {
    /// Variable of each env input, in `Task::inputs` order.
    pub inputs: Vec<VarId>,
    pub command: VarId,
    pub cell: VarId,
}

/// Builds the game of a grid task: inputs (env), the command `u` (sys, with one extra value
/// for "no command yet"), and the cell `y` (abstraction), in that order (the BDD order).
///
/// # Errors
/// A continuous model (not yet supported), or a map without free cells.
pub fn compile(task: &Task) -> Result<(Game, Layout), CompileError> {
    let robot = match &task.robot {
        Robot::Grid(g) => g,
        Robot::Continuous { model } => return Err(CompileError::UnsupportedModel(model.clone())),
    };
    let ws = &task.workspace;
    let free_cells = grid::free_cells(ws);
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
    let no_command = u32::try_from(robot.commands.len()).unwrap_or(u32::MAX);
    variables.push(Variable {
        name: "u".into(),
        owner: Owner::Sys,
        domain: no_command + 1,
    });
    let cell = variables.len();
    let cells = u32::try_from(ws.rows * ws.cols).unwrap_or(u32::MAX);
    variables.push(Variable {
        name: "y".into(),
        owner: Owner::Abstraction,
        domain: cells.max(1),
    });
    let layout = Layout {
        inputs,
        command,
        cell,
    };

    let to = |list: &[Located]| -> Vec<F> {
        list.iter()
            .map(|l| formula(task, &layout, &l.expr, false))
            .collect()
    };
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
            no_command: Some(no_command),
            cell,
            free_cells,
            moves: grid::move_table(ws, robot),
            progress: false,
        }),
        init_rule: InitRule::Robotics,
    };
    Ok((game, layout))
}

/// One formula; `primed` is set inside `(f)'`.
fn formula(task: &Task, layout: &Layout, expr: &Expr, primed: bool) -> F {
    let go = |e: &Expr| formula(task, layout, e, primed);
    match expr {
        Expr::Const(b, _) => Formula::constant(*b),
        Expr::Name {
            symbol, primed: p, ..
        } => {
            let primed = primed || *p;
            match *symbol {
                Symbol::Input(i) => Formula::bit(layout.inputs[i], primed),
                Symbol::Region(r) => {
                    Formula::is_in(layout.cell, primed, task.workspace.regions[r].cells.clone())
                }
                Symbol::Command(c) => {
                    let index = match &task.robot {
                        Robot::Grid(g) => g.commands.iter().position(|&k| k == c),
                        Robot::Continuous { .. } => None,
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
                Symbol::Cell(k) => Formula::is_in(layout.cell, primed, vec![k]),
            }
        }
        Expr::Not(a) => Formula::not(go(a)),
        Expr::And(a, b) => Formula::and(go(a), go(b)),
        Expr::Or(a, b) => Formula::or(go(a), go(b)),
        Expr::Implies(a, b) => Formula::implies(go(a), go(b)),
        Expr::Iff(a, b) => Formula::iff(go(a), go(b)),
        Expr::Next(a, _) => formula(task, layout, a, true),
    }
}
