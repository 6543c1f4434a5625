//! `specmend simulate`: the synthesized controller in closed loop with the continuous
//! dynamics it was synthesized for, checked at every sample (the paper's Section 7 and its
//! Figure 6).
//!
//! One step, from sample `k` (position `v_k = (x_k, u_k, y_k)`, continuous state `ξ(kτ)`):
//! the environment picks `x_{k+1}` among the legal inputs (ρe), the controller picks the
//! command `u_{k+1}` ([`Chooser::command`]), the state is integrated for `τ` in steps of
//! [`STEP`](crate::abstraction::dynamics::integrate::STEP) under the command's input vector, and the abstract cell `y_{k+1}` is the cell
//! holding `ξ((k+1)τ)`. [`verify`] then checks that the abstraction predicted that cell, that
//! the state stayed in the workspace and off obstacles at every integration step, and that
//! every `[sys] safety` formula held on the true positions.
//!
//! ```no_run
//! use specmend::simulate::{self, Options, Prepared, World};
//! use std::path::Path;
//! let path = Path::new("task.toml");
//! let text = std::fs::read_to_string(path).unwrap();
//! let prepared = Prepared::new(&text, path).unwrap();
//! let world = World::new(&prepared).unwrap();
//! let summary = simulate::run(&world, &Options::default(), |_| Ok(())).unwrap();
//! assert!(summary.violations.is_empty());
//! ```

pub mod csv;
pub mod env;
pub mod eval;
pub mod goals;
pub mod inputs;
pub mod prng;
pub mod run;
pub mod start;
pub mod summary;
pub mod svg;
pub mod verify;

pub use run::{Event, Options, Sample, Step, run};
pub use summary::Summary;

use crate::abstraction::continuous::StateGrid;
use crate::abstraction::dynamics::{CoordinateKind, Model, model_named};
use crate::check::{CheckReport, Loaded};
use crate::game::{GameError, Solution, SymbolicGame};
use crate::ir::logic::Game;
use crate::ir::lower::{Geometry, Layout};
use crate::session::{Limits, Session};
use crate::spec::{ContinuousRobot, Robot, Symbol, Task};
use crate::strategy::controller::{Chooser, ControllerError};
use std::path::Path;
use std::sync::Arc;

/// Why a grid task is not simulated: it has no dynamics.
const GRID_ROBOT: &str = "this task's robot is a grid";

/// Numerical slack at the workspace's edges and obstacle boundaries, metres.
const TOUCH: f64 = 1e-9;

/// Why a simulation did not run (a violation is not an error: it is in the [`Summary`]).
#[derive(Debug, thiserror::Error)]
pub enum SimulateError {
    /// The spec file did not load.
    #[error(transparent)]
    Load(#[from] crate::Error),
    #[error(
        "{path}: simulation needs a continuous model (`model = \"unicycle\"` or \
         `model = \"double-integrator\"` in [robot]); {what}"
    )]
    NotContinuous { path: String, what: &'static str },
    #[error(
        "{path}: unrealizable: there is no controller to simulate (`specmend trace` shows why, \
         `specmend revise` proposes fixes)"
    )]
    Unrealizable { path: String },
    /// A located problem with the `--inputs` script (syntax, names, or an illegal input).
    #[error(transparent)]
    Script(#[from] inputs::ScriptError),
    /// The start cannot be used (outside the grid, not an initial position, ...).
    #[error("{0}")]
    Start(String),
    /// An input the environment may not set (ρe forbids it).
    #[error("{0}")]
    IllegalInput(String),
    #[error("the controller failed at step {step}: {source}")]
    Controller {
        step: usize,
        source: ControllerError,
    },
    #[error(transparent)]
    Game(#[from] GameError),
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    /// An output file that was not written, and why ([`crate::save::SaveError`]).
    #[error("{path}: {reason}")]
    Write { path: String, reason: String },
}

/// A continuous task, loaded and solved: everything a [`World`] borrows.
pub struct Prepared {
    /// The file's name as shown in messages.
    pub path: String,
    pub loaded: Arc<Loaded>,
    pub report: CheckReport,
    symbolic: Arc<SymbolicGame>,
    solution: Arc<Solution>,
}

impl Prepared {
    /// Loads, checks that the robot is a continuous model, and solves.
    ///
    /// # Errors
    /// A spec error, a grid or slugs task, an unrealizable task, or the node budget.
    pub fn new(source: &str, path: &Path) -> Result<Self, SimulateError> {
        Self::solve(Self::load(source, path, Limits::default())?)
    }

    /// Loads a spec file (building its abstraction) and checks that its robot is a continuous
    /// model, before the (costlier) solve.
    ///
    /// # Errors
    /// A spec error, or a grid or slugs task.
    pub fn load(source: &str, path: &Path, limits: Limits) -> Result<Session, SimulateError> {
        let session = Session::open(
            source.to_string(),
            path.to_path_buf(),
            limits,
            &mut |_, _| {},
        )?;
        let what = match &session.written().task {
            None => "a slugs file has no dynamics",
            Some((_, layout)) if matches!(layout.geometry, Geometry::Grid) => GRID_ROBOT,
            Some(_) => return Ok(session),
        };
        Err(SimulateError::NotContinuous {
            path: path.display().to_string(),
            what,
        })
    }

    /// Solves a loaded continuous task (under the session's budgets).
    ///
    /// # Errors
    /// An unrealizable task, or the node budget.
    pub fn solve(mut session: Session) -> Result<Self, SimulateError> {
        let shown = session.path().display().to_string();
        let crate::session::Solved {
            loaded,
            game: symbolic,
            report,
            solution,
            ..
        } = session.solve()?;
        if !report.realizable {
            return Err(SimulateError::Unrealizable { path: shown });
        }
        Ok(Prepared {
            path: shown,
            loaded,
            report,
            symbolic,
            solution,
        })
    }
}

/// What the simulation runs on: the task, its abstraction, the dynamics and the controller.
pub struct World<'a> {
    pub path: &'a str,
    pub task: &'a Task,
    pub layout: &'a Layout,
    pub grid: &'a StateGrid,
    pub game: &'a Game,
    pub robot: &'a ContinuousRobot,
    pub model: Box<dyn Model>,
    pub chooser: Chooser<'a>,
    /// `membership[square * regions + r]`: map square `square` belongs to region `r`.
    membership: Vec<bool>,
}

impl<'a> World<'a> {
    /// # Errors
    /// The node budget (building the controller's BDDs), or a task that is not continuous.
    pub fn new(p: &'a Prepared) -> Result<Self, SimulateError> {
        let not_continuous = || SimulateError::NotContinuous {
            path: p.path.clone(),
            what: GRID_ROBOT,
        };
        let Some((task, layout)) = &p.loaded.task else {
            return Err(not_continuous());
        };
        let (Geometry::Continuous(grid), Robot::Continuous(robot)) =
            (&layout.geometry, &task.robot)
        else {
            return Err(not_continuous());
        };
        let model = model_named(&robot.model).ok_or_else(not_continuous)?;
        let ws = &task.workspace;
        let regions = ws.regions.len();
        let mut membership = vec![false; ws.rows * ws.cols * regions];
        for (r, region) in ws.regions.iter().enumerate() {
            for &square in &region.cells {
                if let Some(m) = membership.get_mut(square as usize * regions + r) {
                    *m = true;
                }
            }
        }
        Ok(World {
            path: &p.path,
            task,
            layout,
            grid,
            game: &p.loaded.game,
            robot,
            model,
            chooser: Chooser::new(&p.symbolic, &p.solution)?,
            membership,
        })
    }

    /// The env inputs of a position, in `Task::inputs` order.
    pub fn inputs_of(&self, position: &[u32]) -> Vec<bool> {
        self.layout
            .inputs
            .iter()
            .map(|&v| position[v] == 1)
            .collect()
    }

    /// "alarm=1 door=0", or "no inputs".
    pub fn inputs_label(&self, values: &[bool]) -> String {
        if values.is_empty() {
            return "no inputs".into();
        }
        self.task
            .inputs
            .iter()
            .zip(values)
            .map(|(n, &v)| format!("{n}={}", u8::from(v)))
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// The value of "no command yet" in the command variable.
    pub fn no_command(&self) -> u32 {
        u32::try_from(self.grid.inputs.len()).unwrap_or(u32::MAX)
    }

    /// "(x 1.23, y 0.45, theta 0.30)" for a continuous state.
    pub fn state_label(&self, state: &[f64]) -> String {
        let parts: Vec<String> = self
            .grid
            .axes
            .iter()
            .zip(state)
            .map(|(a, v)| format!("{} {v:.3}", a.name))
            .collect();
        format!("({})", parts.join(", "))
    }

    /// Wraps the cyclic coordinates of `state` into `[-π, π)`.
    pub fn wrap(&self, state: &mut [f64]) {
        use std::f64::consts::{PI, TAU};
        for (a, v) in self.grid.axes.iter().zip(state.iter_mut()) {
            if a.kind == CoordinateKind::Cyclic {
                *v = (*v + PI).rem_euclid(TAU) - PI;
            }
        }
    }

    /// Which regions hold the true position `(x, y)` (a region is its map squares; a point
    /// on a shared edge belongs to the square above and to the right).
    pub fn regions_at(&self, x: f64, y: f64) -> Vec<bool> {
        let ws = &self.task.workspace;
        let n = ws.regions.len();
        match StateGrid::map_square(ws, x, y) {
            Some(square) => {
                let at = square as usize * n;
                self.membership
                    .get(at..at + n)
                    .map_or_else(|| vec![false; n], <[bool]>::to_vec)
            }
            None => vec![false; n],
        }
    }

    /// Whether `(x, y)` lies in the workspace (its closed extent).
    pub fn inside(&self, x: f64, y: f64) -> bool {
        let (w, h) = self.grid.extent;
        (-TOUCH..=w + TOUCH).contains(&x) && (-TOUCH..=h + TOUCH).contains(&y)
    }

    /// The obstacle square whose interior holds `(x, y)`, if any (touching is allowed).
    pub fn obstacle_at(&self, x: f64, y: f64) -> Option<u32> {
        let ws = &self.task.workspace;
        let square = StateGrid::map_square(ws, x, y)?;
        ws.obstacles.binary_search(&square).ok()?;
        let s = ws.cell_size;
        let col = f64::from(square % u32::try_from(ws.cols).ok()?);
        let row_from_bottom = (ws.rows - 1 - square as usize / ws.cols) as f64;
        let (x0, y0) = (col * s, row_from_bottom * s);
        let strictly = x > x0 + TOUCH && x < x0 + s - TOUCH && y > y0 + TOUCH && y < y0 + s - TOUCH;
        strictly.then_some(square)
    }

    /// The names' values over the step `from → to` (regions of the instant checked start at
    /// `to`'s sample; the verifier updates them point by point). `symbols` lists the abstract
    /// names to evaluate (see [`eval::names_of`]).
    pub fn step_values(
        &self,
        from: &run::Sample,
        to: &run::Sample,
        symbols: &[(Symbol, bool)],
    ) -> eval::StepValues {
        let ws = &self.task.workspace;
        let cell = |s: &run::Sample| s.position[self.layout.cell];
        let abstract_values = symbols
            .iter()
            .filter_map(|&(symbol, primed)| {
                let code = if primed { cell(to) } else { cell(from) };
                eval::abstract_name(ws, self.grid, symbol, code).map(|v| (symbol, primed, v))
            })
            .collect();
        eval::StepValues {
            inputs: [self.inputs_of(&from.position), self.inputs_of(&to.position)],
            regions: [
                self.regions_at(from.state[0], from.state[1]),
                self.regions_at(to.state[0], to.state[1]),
            ],
            abstract_values,
        }
    }

    /// A name as written in formulas: `alarm'`, `x7`, `near(hazard, 0.8)`.
    pub fn symbol_name(&self, symbol: Symbol, primed: bool) -> String {
        let ws = &self.task.workspace;
        let region = |r: usize| ws.regions.get(r).map_or("?", |r| r.name.as_str());
        let base = match symbol {
            Symbol::Input(i) => self.task.inputs.get(i).cloned().unwrap_or_default(),
            Symbol::Region(r) => region(r).to_string(),
            Symbol::Command(c) => c.name().to_string(),
            Symbol::Cell(k) => format!("x{}", u64::from(k) + 1),
            Symbol::Near {
                region: r,
                millimetres,
            } => format!("near({}, {})", region(r), f64::from(millimetres) / 1000.0),
        };
        if primed { format!("{base}'") } else { base }
    }
}
