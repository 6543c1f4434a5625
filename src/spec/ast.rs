//! A task as written in a TOML spec file, with every name resolved and every formula located
//! in its source (docs/FORMAT.md). Produced by [`crate::spec::parse`]; consumed by
//! [`crate::ir::lower`].

use std::collections::BTreeMap;

/// A byte range in the spec file's text.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Span {
    pub start: usize,
    pub end: usize,
}

/// A grid command (docs/FORMAT.md, `[robot]` for a grid).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Command {
    N,
    S,
    E,
    W,
    Stay,
}

impl Command {
    pub const ALL: [Command; 5] = [
        Command::N,
        Command::S,
        Command::E,
        Command::W,
        Command::Stay,
    ];

    /// The name used in spec files and formulas.
    pub fn name(self) -> &'static str {
        match self {
            Command::N => "N",
            Command::S => "S",
            Command::E => "E",
            Command::W => "W",
            Command::Stay => "stay",
        }
    }

    /// Row and column change of one cell in this direction (rows grow downwards).
    pub fn delta(self) -> (i64, i64) {
        match self {
            Command::N => (-1, 0),
            Command::S => (1, 0),
            Command::E => (0, 1),
            Command::W => (0, -1),
            Command::Stay => (0, 0),
        }
    }
}

/// What a name in a formula refers to, resolved by the parser.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Symbol {
    /// Index into [`Task::inputs`].
    Input(usize),
    /// Index into [`Workspace::regions`].
    Region(usize),
    /// A command of [`GridRobot::commands`] (true when it moved the robot into its cell).
    Command(Command),
    /// A cell, 0-based row-major index (`x1` is 0).
    Cell(u32),
    /// `near(region, metres)`: the robot's position is within that distance (Euclidean, in
    /// metres, from the centre of its cell) of the region. Stored in millimetres.
    Near { region: usize, millimetres: u32 },
}

/// A formula with resolved names. `Next` wraps a primed parenthesised formula `(f)'`;
/// a primed name is `Name { primed: true }`.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    Const(bool, Span),
    Name {
        symbol: Symbol,
        primed: bool,
        span: Span,
    },
    Not(Box<Expr>),
    And(Box<Expr>, Box<Expr>),
    Or(Box<Expr>, Box<Expr>),
    Implies(Box<Expr>, Box<Expr>),
    Iff(Box<Expr>, Box<Expr>),
    Next(Box<Expr>, Span),
}

/// One formula string of a section, with its source text.
#[derive(Clone, Debug, PartialEq)]
pub struct Located {
    pub expr: Expr,
    /// The formula exactly as written.
    pub text: String,
    /// Where the formula string's content starts in the file.
    pub span: Span,
}

/// A region: a name and the cells (0-based row-major) it covers.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Region {
    pub name: String,
    /// The map characters that belong to it.
    pub chars: Vec<char>,
    pub cells: Vec<u32>,
}

/// `[workspace]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Workspace {
    /// Metres per map character.
    pub cell_size: f64,
    pub rows: usize,
    pub cols: usize,
    /// The map rows as written (all the same width).
    pub map: Vec<Vec<char>>,
    /// Obstacle cells (`#`), 0-based row-major, sorted.
    pub obstacles: Vec<u32>,
    /// In the file's order.
    pub regions: Vec<Region>,
}

/// `[robot]` for `model = "grid"`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GridRobot {
    /// In the file's order, without duplicates.
    pub commands: Vec<Command>,
    /// A move may overshoot by up to `slip` extra cells (stay never slips).
    pub slip: u32,
    /// `[robot.moves]`: cell (0-based) -> allowed commands. Cells not listed allow all commands.
    pub moves: BTreeMap<u32, Vec<Command>>,
}

/// `[robot]` for a continuous model (`unicycle`, `double-integrator`): the discretisation of
/// the paper's Definition 2 and the region margin of eq. (epsformula).
#[derive(Clone, Debug, PartialEq)]
pub struct ContinuousRobot {
    /// The model's name, as [`crate::abstraction::dynamics::model_named`] knows it.
    pub model: String,
    /// Sampling time `τ`, seconds.
    pub tau: f64,
    /// State grid resolution `η`, one per state coordinate (`x, y, θ` or `x, y, vx, vy`).
    pub eta: Vec<f64>,
    /// Input grid resolution `μ`, one per input.
    pub mu: Vec<f64>,
    /// Input bounds, one `(lo, hi)` per input (`v`, `omega`; or `ax`, `ay`).
    pub input_bounds: Vec<(f64, f64)>,
    /// Bounds of the bounded state coordinates (the double integrator's velocities), one per
    /// state coordinate; `None` for positions (the map gives them) and angles.
    pub state_bounds: Vec<Option<(f64, f64)>>,
    /// Region inflation / deflation `ε`, metres.
    pub epsilon: f64,
    /// The built-in progress assumption (docs/SEMANTICS.md §5).
    pub progress: bool,
}

/// `[robot]`.
#[derive(Clone, Debug, PartialEq)]
pub enum Robot {
    Grid(GridRobot),
    Continuous(ContinuousRobot),
}

/// One player's formulas.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Section {
    pub init: Vec<Located>,
    pub safety: Vec<Located>,
    pub liveness: Vec<Located>,
}

/// A whole task file.
#[derive(Clone, Debug, PartialEq)]
pub struct Task {
    pub name: String,
    pub workspace: Workspace,
    pub robot: Robot,
    /// `[env] inputs`, in the file's order.
    pub inputs: Vec<String>,
    pub env: Section,
    pub sys: Section,
}

/// A non-fatal remark about the file (e.g. an env-safety formula with no primed name).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning {
    /// Already rendered with file, line, column and caret.
    pub message: String,
}
