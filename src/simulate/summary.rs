//! What a simulation reports: plain data, serialised for `--json`, rendered by the CLI.

use super::goals::GoalCount;
use super::verify::Violation;

/// The end of a simulation.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Final {
    pub time: f64,
    pub state: Vec<f64>,
    /// The abstract cell, labelled.
    pub cell: String,
    pub inputs: String,
    /// The goal the controller pursues.
    pub rank: usize,
}

/// The outcome of one simulation.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Summary {
    pub task: String,
    pub model: String,
    /// Sampling time, seconds.
    pub tau: f64,
    /// Integration step, seconds.
    pub integration_step: f64,
    /// Steps simulated.
    pub steps: usize,
    /// Steps asked for (more than `steps` when the run stopped early).
    pub requested_steps: usize,
    /// `ξ(0)`.
    pub start_state: Vec<f64>,
    /// How the start was chosen.
    pub start: String,
    /// Where the inputs came from.
    pub environment: String,
    /// Number of `[sys] safety` formulas checked on the true trajectory.
    pub safety_formulas: usize,
    /// Empty when every check held.
    pub violations: Vec<Violation>,
    /// One per `[sys] liveness` formula.
    pub goals: Vec<GoalCount>,
    #[serde(rename = "final")]
    pub last: Final,
    /// Why the run stopped before `requested_steps`, if it did.
    pub stopped: Option<String>,
}
