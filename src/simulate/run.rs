//! The closed loop, sample by sample: environment, controller, dynamics (see
//! [`crate::simulate`] for one step), and the driver that checks every step.

use super::env::Environment;
use super::eval::eval_formula;
use super::goals::Goals;
use super::inputs::Script;
use super::prng::SplitMix64;
use super::start::{self, Start};
use super::summary::{Final, Summary};
use super::verify::Verifier;
use super::{SimulateError, World};
use crate::abstraction::dynamics::integrate::{STEP, flow_with};

/// One sample of the closed loop: the game position and the continuous state at `t = kτ`.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    pub k: usize,
    pub time: f64,
    /// `ξ(kτ)`, cyclic coordinates wrapped into `[-π, π)`.
    pub state: Vec<f64>,
    /// `v_k = (x_k, u_k, y_k)`: one value per game variable.
    pub position: Vec<u32>,
    /// The system goal the controller pursues from here.
    pub rank: usize,
}

/// One step of the closed loop, from sample `k` to `k + 1`.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    pub from: Sample,
    /// The next sample; its position holds the new inputs, the command, and the cell of its
    /// state (the previous cell when the state left the grid: see `cell`).
    pub to: Sample,
    /// The state after every integration step, `dim` numbers each: point `i` is at
    /// `from.time + (i + 1)·h`; the last one is `to`'s state before wrapping.
    pub path: Vec<f64>,
    pub dim: usize,
    /// The integration step, seconds (`τ` divided into steps of at most [`STEP`]).
    pub h: f64,
    /// The cell holding `to.state`, or `None` when it lies outside the state grid.
    pub cell: Option<u32>,
    /// The cells the abstraction allows after the command ([`crate::strategy::controller::Chooser::outcomes`]).
    pub predicted: Vec<u32>,
}

impl Step {
    /// `(t, ξ(t))` at every integration step.
    pub fn points(&self) -> impl Iterator<Item = (f64, &[f64])> {
        let (t0, h) = (self.from.time, self.h);
        self.path
            .chunks_exact(self.dim.max(1))
            .enumerate()
            .map(move |(i, p)| (t0 + (i + 1) as f64 * h, p))
    }

    /// The command applied during the step.
    pub fn command(&self, world: &World<'_>) -> u32 {
        self.to.position[world.layout.command]
    }
}

/// The closed loop's state between steps.
pub struct Stepper<'w, 'a> {
    world: &'w World<'a>,
    current: Sample,
}

impl<'w, 'a> Stepper<'w, 'a> {
    pub fn new(world: &'w World<'a>, start: &Start) -> Self {
        let mut state = start.state.clone();
        world.wrap(&mut state);
        Stepper {
            world,
            current: Sample {
                k: 0,
                time: 0.0,
                state,
                position: start.position.clone(),
                rank: 0,
            },
        }
    }

    pub fn current(&self) -> &Sample {
        &self.current
    }

    /// One step with the environment's next inputs; `None` when the environment has no legal
    /// input (it is stuck: the system wins, docs/SEMANTICS.md §2).
    ///
    /// After a step that [`Verifier`] faults in the abstraction (a state outside the grid, or
    /// an unpredicted cell) the loop is off the controller's map: [`run`] stops there.
    ///
    /// # Errors
    /// An illegal scripted input, or a controller that has no command (the position left the
    /// winning region: only after an abstraction violation).
    pub fn step(&mut self, env: &mut Environment) -> Result<Option<Step>, SimulateError> {
        let w = self.world;
        let from = &self.current;
        let legal = w.chooser.legal_inputs_of(&from.position, &w.layout.inputs);
        if legal.is_empty() {
            return Ok(None);
        }
        let k = from.k + 1;
        let proposal = env.propose(k, &legal);
        if !legal.contains(&proposal) {
            return Err(self.illegal(env, k, &proposal));
        }
        let mut inputs = from.position.clone();
        for (&var, &on) in w.layout.inputs.iter().zip(&proposal) {
            inputs[var] = u32::from(on);
        }
        let next = w
            .chooser
            .command(&from.position, from.rank, &inputs)
            .map_err(|source| SimulateError::Controller {
                step: from.k,
                source,
            })?;
        let predicted: Vec<u32> = w
            .chooser
            .outcomes(&from.position, &next)
            .iter()
            .map(|p| p[w.layout.cell])
            .collect();
        let command = next[w.layout.command] as usize;
        let input = w.grid.inputs.get(command).cloned().unwrap_or_default();
        let mut state = from.state.clone();
        let dim = state.len();
        let steps_hint = (w.grid.tau / STEP).ceil().max(1.0) as usize;
        let mut path = Vec::with_capacity(steps_hint * dim);
        let mut count = 0usize;
        flow_with(
            w.model.as_ref(),
            &mut state,
            &input,
            w.grid.tau,
            STEP,
            |_, s| {
                path.extend_from_slice(s);
                count += 1;
            },
        );
        let h = w.grid.tau / count.max(1) as f64;
        let cell = w.grid.cell_of(&state);
        w.wrap(&mut state);
        let mut position = next;
        if let Some(c) = cell {
            position[w.layout.cell] = c;
        }
        let rank = w.chooser.next_rank(&from.position, from.rank, &position);
        let to = Sample {
            k,
            time: k as f64 * w.grid.tau,
            state,
            position,
            rank,
        };
        let step = Step {
            from: from.clone(),
            to: to.clone(),
            path,
            dim,
            h,
            cell,
            predicted,
        };
        self.current = to;
        Ok(Some(step))
    }

    /// Why `proposal` is not a legal input at sample `k`: the env safety formulas it breaks.
    fn illegal(&self, env: &Environment, k: usize, proposal: &[bool]) -> SimulateError {
        let w = self.world;
        let from = &self.current.position;
        let mut next = from.clone();
        for (&var, &b) in w.layout.inputs.iter().zip(proposal) {
            next[var] = u32::from(b);
        }
        let broken: Vec<String> = w
            .game
            .env_safety
            .iter()
            .zip(&w.task.env.safety)
            .filter(|(f, _)| !eval_formula(f, from, Some(&next)))
            .map(|(_, l)| format!("`{}`", l.text))
            .collect();
        let why = if broken.is_empty() {
            "the environment's safety assumption forbids it".to_string()
        } else {
            format!("it breaks env safety {}", broken.join(", "))
        };
        let message = format!(
            "sample {k}: the environment may not set {} here: {why} (the robot is in cell {} with \
             inputs {})",
            w.inputs_label(proposal),
            w.grid.label(from[w.layout.cell]),
            w.inputs_label(&w.inputs_of(from)),
        );
        match env {
            Environment::Script(s) => s.error(s.at(k), message).into(),
            Environment::Random { .. } => SimulateError::IllegalInput(message),
        }
    }
}

/// How to run a simulation.
#[derive(Clone, Debug)]
pub struct Options {
    /// Number of steps (samples after the start).
    pub steps: usize,
    /// Seeds the start and the random environment.
    pub seed: u64,
    /// `ξ(0)`; by default the centre of an initial position's cell.
    pub start: Option<Vec<f64>>,
    /// The environment's inputs; random when absent.
    pub script: Option<Script>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            steps: 200,
            seed: 0,
            start: None,
            script: None,
        }
    }
}

/// What the driver reports as it goes.
#[derive(Clone, Copy, Debug)]
pub enum Event<'s> {
    /// The start, before the first step.
    Start(&'s Sample),
    /// A step, after it was checked.
    Step(&'s Step),
}

/// Runs the closed loop for `options.steps` steps, verifying each ([`Verifier`]) and counting
/// the goals ([`Goals`]); `observe` sees the start and every step (for CSV and SVG output).
/// Stops early after the first step with a violation, or when the environment has no legal
/// input.
///
/// Cost per step: one controller choice (a few BDD operations) and `τ / 0.001` RK4 steps,
/// each checked against the workspace and every `[sys] safety` formula.
///
/// # Errors
/// The start, an illegal scripted input, the controller, or `observe`'s own errors.
pub fn run(
    world: &World<'_>,
    options: &Options,
    mut observe: impl FnMut(Event<'_>) -> Result<(), SimulateError>,
) -> Result<Summary, SimulateError> {
    let mut env = match &options.script {
        Some(s) => Environment::Script(s.clone()),
        None => Environment::random(options.seed),
    };
    let mut rng = SplitMix64::new(options.seed);
    let start = start::choose(
        world,
        options.start.as_deref(),
        env.initial().as_deref(),
        &mut rng,
    )?;
    let verifier = Verifier::new(world);
    let mut goals = Goals::new(world);
    let mut stepper = Stepper::new(world, &start);
    observe(Event::Start(stepper.current()))?;
    let mut violations = Vec::new();
    let mut stopped = None;
    let mut done = 0;
    while done < options.steps {
        let Some(step) = stepper.step(&mut env)? else {
            stopped = Some(format!(
                "the environment has no legal input at sample {}: it is stuck, and the robot wins",
                stepper.current().k
            ));
            break;
        };
        goals.count(&step);
        let found = verifier.check(&step);
        observe(Event::Step(&step))?;
        done += 1;
        if !found.is_empty() {
            stopped = Some(format!(
                "stopped after the violation at step {}",
                step.from.k
            ));
            violations = found;
            break;
        }
    }
    let last = stepper.current();
    Ok(Summary {
        task: world.task.name.clone(),
        model: world.grid.model.clone(),
        tau: world.grid.tau,
        integration_step: STEP,
        steps: done,
        requested_steps: options.steps,
        start_state: start.state.clone(),
        start: start.how,
        environment: env.describe(),
        safety_formulas: world.task.sys.safety.len(),
        violations,
        goals: goals.report(),
        last: Final {
            time: last.time,
            state: last.state.clone(),
            cell: world.grid.label(last.position[world.layout.cell]),
            inputs: world.inputs_label(&world.inputs_of(&last.position)),
            rank: last.rank,
        },
        stopped,
    })
}
