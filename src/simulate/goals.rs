//! How often each `[sys] liveness` goal was met during a simulation.
//!
//! Two counts per goal, over the steps `k → k+1`: `visits`, the file's formula on the true
//! positions at the two samples (unprimed names at `ξ(kτ)`, primed at `ξ((k+1)τ)`; inputs and
//! abstract names as in [`super::verify`]); and `fulfilled`, the steps where the controller
//! reached the goal it was pursuing (its ε-strengthened form, into the winning region: what
//! advances its rank).

use super::World;
use super::eval::{eval_expr, eval_formula, names_of};
use super::run::Step;
use crate::spec::Symbol;

/// One goal's counts.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct GoalCount {
    /// The formula as written.
    pub formula: String,
    pub visits: u64,
    pub fulfilled: u64,
}

/// Counts goals step by step.
pub struct Goals<'w, 'a> {
    world: &'w World<'a>,
    symbols: Vec<(Symbol, bool)>,
    counts: Vec<GoalCount>,
}

impl<'w, 'a> Goals<'w, 'a> {
    pub fn new(world: &'w World<'a>) -> Self {
        let goals = &world.task.sys.liveness;
        let mut symbols = Vec::new();
        for g in goals {
            for key in names_of(&g.expr) {
                if !symbols.contains(&key) {
                    symbols.push(key);
                }
            }
        }
        Goals {
            world,
            symbols,
            counts: goals
                .iter()
                .map(|g| GoalCount {
                    formula: g.text.clone(),
                    visits: 0,
                    fulfilled: 0,
                })
                .collect(),
        }
    }

    /// Counts one step.
    pub fn count(&mut self, step: &Step) {
        let w = self.world;
        let values = w.step_values(&step.from, &step.to, &self.symbols);
        for (i, g) in w.task.sys.liveness.iter().enumerate() {
            if eval_expr(&g.expr, &mut |s, primed| values.get(s, primed)) {
                self.counts[i].visits += 1;
            }
        }
        let rank = step.from.rank;
        let reached = w
            .game
            .sys_liveness
            .get(rank)
            .is_some_and(|f| eval_formula(f, &step.from.position, Some(&step.to.position)))
            && w.chooser.wins(&step.to.position);
        if reached && let Some(c) = self.counts.get_mut(rank) {
            c.fulfilled += 1;
        }
    }

    /// The counts, in the file's order.
    pub fn report(&self) -> Vec<GoalCount> {
        self.counts.clone()
    }
}
