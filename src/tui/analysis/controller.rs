//! A realizable task's controller on screen: one execution of it against a simple
//! environment (the execution panel and the map), and the robot's answer to inputs the user
//! sets (playing the environment, [`crate::tui::app::Drive`]).
//!
//! Each step is the one `specmend simulate` takes (the environment's inputs within `ρe`, then
//! [`Chooser::command`], then the rank's update), through the same [`Chooser`]; but where the
//! simulation integrates the dynamics, the robot here lands where the abstraction says (the
//! game the rest of the UI shows), and grids are walked too.
//!
//! Cost: a [`Chooser`] (a few BDD primes) and a few BDD operations a step. Measured: 40
//! steps of the revised factory unicycle's controller take 0.1 s and of the door unicycle
//! 0.02 s in a release build; of the revised double-integrator door 0.03 s and of a grid
//! 1 ms in a debug build. So the execution comes with the verdict (no [`super::Deferred`]
//! part), and a play's answer is computed on the UI thread.

use super::PlacedStep;
use crate::check::Loaded;
use crate::game::{Solution, SymbolicGame};
use crate::ir::logic::Owner;
use crate::strategy::controller::{Chooser, ControllerError, initial_states};
use std::sync::Arc;

/// Steps the execution takes at least.
pub const MIN_STEPS: usize = 20;
/// Steps the execution takes at most, while some goal has not been reached yet.
pub const MAX_STEPS: usize = 200;

/// How the environment of [`Controller::run`] sets its inputs, for the execution panel.
pub const POLICY: &str =
    "the environment sets the next of its legal inputs each step (one input: it toggles)";

/// The most legal inputs the controller pane lists at a step.
pub const LEGAL_INPUTS_LISTED: usize = 4096;

/// What an execution says where the environment has no legal input.
pub const ENV_STUCK: &str = "the environment has no legal input here: it is stuck, the robot wins";

/// One position of a controller execution, labelled with the task's names.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerStep {
    /// The game position: one value per game variable (the inputs just set, the command that
    /// moved the robot here, the cell it landed in).
    pub values: Vec<u32>,
    /// The system goal (index of `[sys] liveness`) the controller pursues from here.
    pub rank: usize,
    /// The cell (`x7`, a continuous cell's centre); empty for a slugs file.
    pub cell: String,
    /// A slugs file's system variables (`a=1 b=0`): it has no cell, regions or command.
    pub outputs: Option<String>,
    pub regions: Vec<String>,
    /// The command that moved the robot here (`None` at the start).
    pub command: Option<String>,
    pub inputs: Vec<(String, bool)>,
    /// The goal pursued from here, as written.
    pub pursuing: String,
    /// The goal fulfilled at this step, if any: a goal of one position (`kitchen`) where it
    /// holds, a goal of a move (`kitchen'`) by the move into here.
    pub reached: Option<Fulfilled>,
    /// How many cells the abstraction allowed after the command (1 on a grid).
    pub outcomes: usize,
    /// Which of them the robot landed in.
    pub outcome: usize,
    pub placed: PlacedStep,
}

/// A goal fulfilled at a step of an execution.
#[derive(Clone, Debug, PartialEq)]
pub struct Fulfilled {
    /// The goal's index in `[sys] liveness`.
    pub goal: usize,
    /// The goal as written.
    pub text: String,
    /// Whether the move into the step fulfilled it (a goal that names the next position),
    /// rather than the position itself.
    pub by_move: bool,
}

impl Fulfilled {
    /// "here the robot fulfils GF kitchen" / "the move here fulfilled GF kitchen'".
    pub fn sentence(&self) -> String {
        if self.by_move {
            format!("the move here fulfilled GF {}", self.text)
        } else {
            format!("here the robot fulfils GF {}", self.text)
        }
    }
}

/// An execution of the controller from the first winning initial position.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerRun {
    pub steps: Vec<ControllerStep>,
    /// How it ends, in a sentence.
    pub ending: String,
}

/// The synthesized controller: the solved game it is read from, kept for the play.
pub struct Controller {
    pub loaded: Arc<Loaded>,
    game: Arc<SymbolicGame>,
    solution: Arc<Solution>,
    env_vars: Vec<usize>,
}

impl Controller {
    pub fn new(loaded: Arc<Loaded>, game: Arc<SymbolicGame>, solution: Arc<Solution>) -> Self {
        let env_vars = (0..loaded.game.variables.len())
            .filter(|&v| loaded.game.variables[v].owner == Owner::Env)
            .collect();
        Controller {
            loaded,
            game,
            solution,
            env_vars,
        }
    }

    fn chooser(&self) -> Result<Chooser<'_>, ControllerError> {
        Ok(Chooser::new(&self.game, &self.solution)?)
    }

    /// The first initial position (in value order) the system wins from, pursuing the first
    /// goal; `None` when there is none.
    ///
    /// # Errors
    /// The node budget.
    pub fn start(&self) -> Result<Option<ControllerStep>, ControllerError> {
        let chooser = self.chooser()?;
        Ok(initial_states(&self.game, &self.solution)?
            .into_iter()
            .find(|v| chooser.wins(v))
            .map(|values| {
                let reached = self.fulfilled_at(&chooser, None, &values, 0);
                self.label(values, 0, reached, (1, 0))
            }))
    }

    /// The goal fulfilled at `values` (pursuing `rank` there), reached from `from`
    /// (pursuing `from_rank`; `None` at the start): a goal of one position where it holds —
    /// the fixpoint's rank only moves on after it, on the move out — and a goal of a move by
    /// the move that fulfils it. `None` when the task has no goal.
    fn fulfilled_at(
        &self,
        chooser: &Chooser<'_>,
        from: Option<(&[u32], usize)>,
        values: &[u32],
        rank: usize,
    ) -> Option<Fulfilled> {
        if self.loaded.game.sys_liveness.is_empty() {
            return None;
        }
        let by_position =
            chooser.goal_is_of_a_position(rank) && chooser.goal_holds_at(rank, values);
        let by_move = from.is_some_and(|(from, from_rank)| {
            !chooser.goal_is_of_a_position(from_rank) && chooser.reaches(from, from_rank, values)
        });
        let goal = match (by_position, by_move) {
            (true, _) => rank,
            (false, true) => from.map_or(rank, |(_, r)| r),
            (false, false) => return None,
        };
        Some(Fulfilled {
            goal,
            text: self.goal(goal),
            by_move: !by_position,
        })
    }

    /// The inputs the environment may set at `at` (`ρe`), in value order: each is `at`'s
    /// position with the new inputs written in.
    ///
    /// # Errors
    /// The node budget.
    pub fn legal_inputs(&self, at: &ControllerStep) -> Result<Vec<Vec<u32>>, ControllerError> {
        self.legal_with(&self.chooser()?, at)
    }

    /// At most [`LEGAL_INPUTS_LISTED`]: past it, an error the pane shows.
    fn legal_with(
        &self,
        chooser: &Chooser<'_>,
        at: &ControllerStep,
    ) -> Result<Vec<Vec<u32>>, ControllerError> {
        let mut legal = chooser
            .legal_inputs(&at.values, LEGAL_INPUTS_LISTED)
            .ok_or(ControllerError::TooManyLegalInputs(LEGAL_INPUTS_LISTED))?;
        legal.sort_by_key(|p| self.input_values(p));
        Ok(legal)
    }

    /// The robot's answer at `from` to the environment's `inputs` (one of
    /// [`Self::legal_inputs`]): the controller's command, and the robot in its `outcome`-th
    /// successor cell (counted modulo their number; `None`: the first that leaves the robot's
    /// cell, as the progress assumption has the abstraction do eventually).
    ///
    /// # Errors
    /// The node budget, or a position the controller does not win from.
    pub fn answer(
        &self,
        from: &ControllerStep,
        inputs: &[u32],
        outcome: Option<usize>,
    ) -> Result<ControllerStep, ControllerError> {
        self.answer_with(&self.chooser()?, from, inputs, outcome)
    }

    fn answer_with(
        &self,
        chooser: &Chooser<'_>,
        from: &ControllerStep,
        inputs: &[u32],
        outcome: Option<usize>,
    ) -> Result<ControllerStep, ControllerError> {
        let next = chooser.command(&from.values, from.rank, inputs)?;
        let outcomes = chooser.outcomes(&from.values, &next);
        let cell = self.loaded.task.as_ref().map(|(_, layout)| layout.cell);
        let taken = match outcome {
            Some(i) => i % outcomes.len().max(1),
            None => outcomes
                .iter()
                .position(|o| cell.is_some_and(|c| o[c] != from.values[c]))
                .unwrap_or(0),
        };
        let Some(landed) = outcomes.get(taken).cloned() else {
            return Err(ControllerError::Unrealizable);
        };
        let rank = chooser.next_rank(&from.values, from.rank, &landed);
        let reached = self.fulfilled_at(chooser, Some((&from.values, from.rank)), &landed, rank);
        Ok(self.label(landed, rank, reached, (outcomes.len(), taken)))
    }

    /// The position `last` came from `prev` with, `last`'s inputs in `prev`'s position: what
    /// [`Self::answer`] takes to land the robot elsewhere after the same inputs.
    pub fn inputs_before(&self, prev: &ControllerStep, last: &ControllerStep) -> Vec<u32> {
        let mut inputs = prev.values.clone();
        for &v in &self.env_vars {
            inputs[v] = last.values[v];
        }
        inputs
    }

    /// An execution from [`Self::start`]: the environment follows [`POLICY`], the robot its
    /// controller (landing as [`Self::answer`] does by default). At least [`MIN_STEPS`]
    /// steps, then until every goal has been reached once, at most [`MAX_STEPS`].
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn run(&self) -> Result<ControllerRun, ControllerError> {
        let chooser = self.chooser()?;
        let Some(first) = self.start()? else {
            return Ok(ControllerRun {
                steps: Vec::new(),
                ending: "no initial position to start from".into(),
            });
        };
        let goals = self.game.sys_live.len().max(1);
        // The step each goal was first fulfilled at.
        let mut reached: Vec<Option<usize>> = vec![None; goals];
        if let Some(f) = &first.reached {
            reached[f.goal % goals] = Some(0);
        }
        let mut steps = vec![first];
        let ending = loop {
            let at = &steps[steps.len() - 1];
            let done = steps.len() > MIN_STEPS && reached.iter().all(Option::is_some);
            if done {
                let last = reached.iter().flatten().max().copied().unwrap_or(0);
                break format!("every goal fulfilled once by step {last}");
            }
            if steps.len() > MAX_STEPS {
                let missing: Vec<String> = (0..goals)
                    .filter(|&i| reached[i].is_none())
                    .map(|i| format!("GF {}", self.goal(i)))
                    .collect();
                break format!("not fulfilled in {MAX_STEPS} steps: {}", missing.join(", "));
            }
            let legal = self.legal_with(&chooser, at)?;
            let now = self.input_values(&at.values);
            // The next legal inputs after the current ones in value order, wrapping around.
            let Some(inputs) = legal
                .iter()
                .find(|p| self.input_values(p) > now)
                .or_else(|| legal.first())
            else {
                break ENV_STUCK.into();
            };
            let next = self.answer_with(&chooser, at, inputs, None)?;
            if let Some(f) = &next.reached {
                reached[f.goal % goals].get_or_insert(steps.len());
            }
            steps.push(next);
        };
        Ok(ControllerRun { steps, ending })
    }

    /// The inputs of a position by name: `(name, on)`.
    pub fn inputs_of(&self, values: &[u32]) -> Vec<(String, bool)> {
        let game = &self.loaded.game;
        self.env_vars
            .iter()
            .map(|&v| (game.variables[v].name.clone(), values[v] == 1))
            .collect()
    }

    /// The inputs of a position, in variable order.
    fn input_values(&self, values: &[u32]) -> Vec<u32> {
        self.env_vars.iter().map(|&v| values[v]).collect()
    }

    /// The text of system goal `rank`.
    fn goal(&self, rank: usize) -> String {
        crate::strategy::words::goal_text(&self.loaded, rank)
    }

    /// A position named for the panels and placed on the map.
    fn label(
        &self,
        values: Vec<u32>,
        rank: usize,
        reached: Option<Fulfilled>,
        (outcomes, outcome): (usize, usize),
    ) -> ControllerStep {
        let game = &self.loaded.game;
        let inputs = self.inputs_of(&values);
        let (cell, regions, command, outputs) = match &self.loaded.task {
            Some((task, layout)) => {
                let cell = values[layout.cell];
                (
                    layout.cell_name(cell),
                    layout.regions_at(task, cell),
                    layout.command_name(task, values[layout.command]),
                    None,
                )
            }
            None => {
                let outputs: Vec<String> = (0..game.variables.len())
                    .filter(|&v| game.variables[v].owner == Owner::Sys)
                    .map(|v| game.value_text(v, values[v]))
                    .collect();
                (String::new(), Vec::new(), None, Some(outputs.join(" ")))
            }
        };
        let inputs_on = inputs.iter().any(|(_, on)| *on);
        ControllerStep {
            placed: super::place_values(&self.loaded, &values, inputs_on),
            rank,
            cell,
            outputs,
            regions,
            command,
            inputs,
            pursuing: self.goal(rank),
            reached,
            outcomes,
            outcome,
            values,
        }
    }
}
