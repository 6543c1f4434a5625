//! What a candidate revision does to the game it targets, decided by solving the revised
//! game, never by reading its text: a proposal is offered only when it makes the task
//! realizable (and not vacuous), or makes positions winning that were losing, or takes away
//! the counterstrategy states it was made from (the deadlock it forbids, the cut states of
//! the livelock it breaks). A revision that keeps every one of them, and wins no position,
//! would be accepted for nothing: "if the robot keeps waiting … from x9" where the robot
//! cannot wait at x9.
//!
//! Two outcomes end the search for a candidate however much it changes: the task realizable
//! only vacuously (the robot could win by making the environment break its assumptions), and
//! a task that even a helping environment can no longer let the robot win (the revision took
//! away moves the fix needs, so no further assumption could repair it without vacuity: the
//! robot would be to blame).

use super::Revision;
use super::judge;
use crate::game::{Solution, SymbolicGame};
use crate::load::Loaded;
use crate::strategy::counter::{CounterError, CounterStrategy, Explorer};
use std::sync::Arc;

/// What a revision does, judged on the revised game.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Effect {
    /// The task becomes realizable and not vacuous.
    Fixes,
    /// More positions win, or the counterstrategy states it targets are gone.
    Progress,
    /// Nothing the revision targets changes: no position wins that lost before, and the
    /// revised game's counterstrategy still has every state it was made from.
    Nothing,
    /// Realizable, but only vacuously.
    Vacuous,
    /// Even a helping environment no longer lets the robot win from every start.
    Blocks,
}

impl Effect {
    /// Whether a proposal with this effect is offered.
    pub fn offered(self) -> bool {
        matches!(self, Effect::Fixes | Effect::Progress)
    }
}

/// A counterstrategy state a revision is meant to take away: its position (every game
/// variable's value) and, for a deadlock, the input after which the robot has no safe move;
/// for a cut state, the goal the environment keeps the robot from there.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Targeted {
    pub values: Vec<u32>,
    pub deadlock_input: Option<Vec<u32>>,
    pub blocked_goal: Option<usize>,
}

impl Targeted {
    /// The deadlock states `states` of `cs`, with their inputs.
    pub fn deadlocks(cs: &CounterStrategy, states: &[usize]) -> Vec<Targeted> {
        states
            .iter()
            .map(|&q| Targeted {
                values: cs.states[q].values.clone(),
                deadlock_input: Some(cs.states[q].input.clone()),
                blocked_goal: None,
            })
            .collect()
    }

    /// The cut states `states` of `cs`.
    pub fn cuts(cs: &CounterStrategy, states: &[usize]) -> Vec<Targeted> {
        states
            .iter()
            .map(|&q| Targeted {
                values: cs.states[q].values.clone(),
                deadlock_input: None,
                blocked_goal: Some(cs.states[q].blocked_goal),
            })
            .collect()
    }

    /// Whether `cs` still reaches this state: a deadlock at the same position after the
    /// same input, or (a cut state) a state at the same position keeping the robot from the
    /// same goal (a livelock broken at one goal may leave the play passing by on its way to
    /// the next: that is progress).
    fn in_strategy(&self, cs: &CounterStrategy) -> bool {
        cs.states.iter().any(|s| {
            s.values == self.values
                && self
                    .deadlock_input
                    .as_ref()
                    .is_none_or(|input| s.deadlock && &s.input == input)
                && self.blocked_goal.is_none_or(|goal| s.blocked_goal == goal)
        })
    }
}

/// The effect of adding `revisions` to `game` (the round's game of `loaded`, whose solution
/// is `solution`), the states it targets being `targeted`. Cost: one solve and one
/// cooperative solve of the revised game; when no position wins that lost before, also its
/// counterstrategy, up to `state_budget` states (beyond it the revision is given the benefit
/// of the doubt: [`Effect::Progress`]).
///
/// # Errors
/// The node budget, cancellation, or (a bug) a formula that does not parse.
pub fn effect(
    loaded: &Loaded,
    game: &SymbolicGame,
    solution: &Solution,
    revisions: &[Revision],
    targeted: &[Targeted],
    state_budget: usize,
) -> Result<Effect, crate::Error> {
    let revised = game.extended(&judge::extension(loaded, revisions)?)?;
    let after = revised.solve()?;
    if revised.initial_verdict(&after.win)?.realizable {
        return Ok(
            if revised.is_vacuous(&after.win, &revised.env_can_force()?)? {
                Effect::Vacuous
            } else {
                Effect::Fixes
            },
        );
    }
    let together = revised.together()?;
    if !revised.initial_verdict(&together.win)?.realizable {
        return Ok(Effect::Blocks);
    }
    if !revised.ops.and_not(&after.win, &solution.win)?.is_false() {
        return Ok(Effect::Progress);
    }
    if targeted.is_empty() {
        return Ok(Effect::Nothing);
    }
    let env = Arc::new(revised.solve_env()?);
    let mut explorer = match Explorer::new(Arc::new(revised), env, state_budget) {
        Ok(e) => e,
        Err(CounterError::Game(g)) => return Err(g.into()),
        Err(_) => return Ok(Effect::Progress),
    };
    match explorer.expand_all() {
        Ok(()) => {}
        Err(CounterError::StateBudget(_)) => return Ok(Effect::Progress),
        Err(e) => return Err(e.into()),
    }
    let cs = explorer.strategy();
    Ok(if targeted.iter().all(|t| t.in_strategy(cs)) {
        Effect::Nothing
    } else {
        Effect::Progress
    })
}
