//! Why a task is not realizable, for any task: who is to blame, a minimal set of the
//! task's lines that conflict, and what deleting each of them does to the core and to the
//! whole file.
//!
//! - **Blame** ([`Blame`]): the cooperative game of [`SymbolicGame::cooperative_win`]
//!   decides whether a helping environment would let the robot win. If not, no assumption
//!   about the environment can make the task realizable without making it vacuous.
//! - **Assumptions that cannot hold** ([`FalseAssumptions`]): starts from which the
//!   environment cannot keep its assumptions even if the robot helps, with a minimal set of
//!   assumption lines responsible. A person fixes these first.
//! - **Core** ([`CoreLine`]): a minimal set of the guarantees (each written formula of a
//!   `sys` section) that is unrealizable with all the assumptions; dropping any one of its
//!   lines makes it realizable (QuickXplain over the monotone "unrealizable" test, each test
//!   an early-stopping solve of the game restricted to the lines kept). Each line is a
//!   [`CoreRole::Conflict`] or only [`CoreRole::KeepsAssumptions`], and says what the core
//!   ([`Dropping`]) and the whole file ([`FileVerdict`]) become without it.
//! - For a **vacuous** task (realizable only because the robot can make the environment
//!   break its assumptions) the core is a minimal set of assumptions the robot can force
//!   false; for a task with **no initial position** it is a minimal set of contradicting
//!   init lines.
//!
//! Every sentence and label a user reads about a diagnosis is written in [`words`].

pub mod analyses;
mod assumptions;
mod core;
mod guarantees;
mod lines;
mod no_start;
mod trials;
mod vacuous;
pub mod words;

use crate::game::cooperative::Together;
use crate::game::{GameError, Solution, SymbolicGame};
use crate::ir::logic::{InitRule, Part};
use crate::load::Loaded;
use serde::Serialize;
use std::cell::RefCell;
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
    /// Realizable only because the robot can make the environment break its assumptions
    /// (what `check` computes: false when unrealizable, and when there is no start).
    pub vacuous: bool,
    pub verdict: Verdict,
    /// The verdict in a few words ([`words::headline`]).
    pub headline: String,
    /// How the initial positions were quantified.
    pub sys_init: SysInit,
    /// Who must change for the task to be realizable (absent when it is realizable and not
    /// vacuous).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub blame: Option<Blame>,
    /// Assumptions that cannot hold from some start even if the robot helps (what to fix
    /// first), when there are such starts.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub false_assumptions: Option<FalseAssumptions>,
    /// slugs' rule: input valuations that env init allows and no output valuation allowed by
    /// sys init goes with (each makes the file unrealizable by itself), and the sys init
    /// lines that constrain the inputs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub input_constraints: Option<InputConstraints>,
    /// One minimal conflicting set of lines (empty when realizable and not vacuous), the
    /// lines whose deletion fixes the file first.
    pub core: Vec<CoreLine>,
    /// When the robot is to blame: a minimal set of guarantees that loses even when the
    /// environment helps, from a start that loses the game (the core is searched among them
    /// first).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub together_core: Vec<CoreLine>,
    /// When some lines of the core only keep the assumptions: a minimal set of assumptions
    /// the robot could make the environment break without them.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub breakable_assumptions: Vec<CoreLine>,
    /// With `--all`: every core found, up to the bound.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cores: Option<Vec<Vec<CoreLine>>>,
    /// Whether `cores` lists every core (the bound was not reached).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cores_complete: Option<bool>,
    pub starts: Starts,
    /// The diagnosis in sentences, most important first.
    pub sentences: Vec<String>,
    /// What deleting each line of the core from the file does, in sentences: the fixes
    /// first, then the lines that leave another conflict, grouped by it.
    pub deletions: Vec<String>,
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

/// How the initial positions are quantified (`--sys-init` for slugs files).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SysInit {
    /// slugs' default: every input valuation allowed by env init has an output valuation
    /// allowed by sys init that wins.
    Slugs,
    /// Every position allowed by env init and sys init wins (TOML tasks; slugs'
    /// `--sysInitRoboticsSemantics`).
    Robotics,
}

impl From<InitRule> for SysInit {
    fn from(rule: InitRule) -> Self {
        match rule {
            InitRule::Slugs => SysInit::Slugs,
            InitRule::Robotics => SysInit::Robotics,
        }
    }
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
    /// What the whole file becomes without this line alone: the verdict `check` gives of
    /// the file with the line deleted.
    pub dropping_from_file: FileVerdict,
    /// When the file without this line still fails the same way (still unrealizable, still
    /// without a start): the lines of a conflicting set it keeps, the rest of the core with
    /// what takes this line's place (not always minimal), in the file's order.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub another_conflict: Vec<LineRef>,
    /// In the core of an unrealizable task: whether the line is part of the conflict or only
    /// keeps the robot from making the environment break its assumptions.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub role: Option<CoreRole>,
    /// A sys init line of a slugs file that constrains the inputs: some input valuation has
    /// no output valuation it allows.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub constrains_inputs: bool,
    #[serde(skip)]
    pub part: Part,
}

/// Where a formula is: its section, its 0-based position there, its 1-based line (a TOML
/// list may hold several formulas on one line).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
pub struct LineRef {
    pub line: usize,
    pub section: String,
    pub index: usize,
}

/// What a core becomes without one of its lines.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Dropping {
    /// Realizable, and the environment can still keep its assumptions (for a core of
    /// assumptions: the environment can keep the rest).
    Realizable,
    /// Realizable only because the robot can then make the environment break its
    /// assumptions.
    Vacuous,
    /// Still failing: the init lines of a task with no initial position (where the test is
    /// not realizability), and the lines of a core that loses only with a helping
    /// environment and stays unrealizable without one of them.
    Conflicting,
}

/// What `check` says of a file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FileVerdict {
    /// Realizable and not vacuous (also a slugs file without initial inputs, which `check`
    /// calls realizable as slugs does).
    Realizable,
    /// Realizable only vacuously.
    Vacuous,
    /// Unrealizable (also a task without a start under the robotics rule).
    Unrealizable,
}

/// The part a line plays in the core of an unrealizable task.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CoreRole {
    /// Not a [`CoreRole::KeepsAssumptions`] line: part of what cannot be met.
    Conflict,
    /// Without it the rest of the core is realizable only vacuously, and the robot could
    /// make the environment break its assumptions from a start where it cannot now.
    KeepsAssumptions,
}

/// Assumptions that cannot hold from some starts whatever the robot does.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FalseAssumptions {
    /// A minimal set of assumption lines that already cannot hold from some start, even if
    /// the robot helps (`dropping` is `realizable`: without any one the rest can hold).
    pub lines: Vec<CoreLine>,
    /// The starts from which the assumptions cannot hold (positions; input valuations under
    /// slugs' rule).
    #[serde(serialize_with = "crate::game::count::serialize")]
    pub starts: f64,
}

/// slugs' rule: what sys init says about the inputs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct InputConstraints {
    /// Input valuations env init allows with no output valuation sys init allows.
    #[serde(serialize_with = "crate::game::count::serialize")]
    pub inputs_without_start: f64,
    /// The sys init lines of the cores that constrain the inputs.
    pub lines: Vec<CoreLine>,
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
        headline: String::new(),
        sys_init: game.init_rule.into(),
        blame: None,
        false_assumptions: None,
        input_constraints: None,
        core: Vec::new(),
        together_core: Vec::new(),
        breakable_assumptions: Vec::new(),
        cores: None,
        cores_complete: None,
        starts: Starts::default(),
        sentences: Vec::new(),
        deletions: Vec::new(),
        analyses: None,
        solves: 0,
    };
    let trials = RefCell::new(trials::Trials::new(game, solution)?);
    let context = Context {
        loaded,
        game,
        solution,
        options,
        trials: &trials,
    };
    if !game.has_initial_position()? {
        no_start::diagnose(&context, &mut diagnosis)?;
    } else {
        let verdict = game.initial_verdict(&solution.win)?;
        diagnosis.starts.total = verdict.initial_positions;
        diagnosis.starts.losing = verdict.initial_positions - verdict.winning_initial;
        if verdict.realizable {
            diagnosis.realizable = true;
            let force = trials.borrow_mut().force_without(&BTreeSet::new())?.win;
            diagnosis.vacuous = game.is_vacuous(&solution.win, &force)?;
            if diagnosis.vacuous {
                vacuous::diagnose(&context, &mut diagnosis)?;
            } else {
                diagnosis.verdict = Verdict::Realizable;
            }
        } else {
            guarantees::diagnose(&context, together, &mut diagnosis)?;
        }
    }
    diagnosis.solves += trials.borrow().solves;
    diagnosis.headline = words::headline(&diagnosis);
    diagnosis.sentences = words::sentences(loaded, &diagnosis);
    diagnosis.deletions = words::deletions(&diagnosis);
    Ok(diagnosis)
}

/// What every part of one diagnosis reads.
struct Context<'a> {
    loaded: &'a Loaded,
    game: &'a SymbolicGame,
    solution: &'a Solution,
    options: Options,
    trials: &'a RefCell<trials::Trials<'a>>,
}

/// The line of `d`'s core to drop when the robot is to blame and its promises must change:
/// the first whose deletion from the whole file makes it realizable and not vacuous
/// ([`CoreLine::dropping_from_file`]), else the first whose removal from the core does
/// (the next diagnosis finds the next conflict). `None` when no line of the core is such a
/// fix. `game` is the game `d` diagnosed; its verdicts are already in `d`.
///
/// # Errors
/// None any more (the verdicts of the file without each line are part of the diagnosis);
/// the `Result` stays for the callers.
pub fn weakening(_game: &SymbolicGame, d: &Diagnosis) -> Result<Option<CoreLine>, GameError> {
    Ok(d.core
        .iter()
        .find(|l| l.dropping_from_file == FileVerdict::Realizable)
        .or_else(|| d.core.iter().find(|l| l.dropping == Dropping::Realizable))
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
