//! Which way the robot heads in a shown execution. A counterstrategy answers every command
//! the robot may take, so an execution must also say which command the robot took; the
//! helpful choice is the one that heads for the goal the environment is blocking (the robot
//! trying its best, and the environment still winning).
//!
//! The rings are the positions from which the goal can be reached in `k` steps if the
//! environment cooperated: `R_0 = ∃v'. T ∧ Js_i` and `R_{k+1} = R_k ∨ ∃v'. T ∧ R_k'`, with
//! `T = ρe ∧ ρs ∧ avail ∧ δa` the whole step of the three-move game.

use crate::game::{GameError, SymbolicGame};
use crate::strategy::valuations::point;
use biodivine_lib_bdd::{Bdd, BddVariable};
use std::collections::HashMap;
use std::sync::Arc;

/// Rings beyond this many are not computed (the goal counts as out of reach).
const MAX_RINGS: usize = 1_000;

/// The cooperative distance to each system goal, computed for a goal when first asked.
pub struct Guide {
    g: Arc<SymbolicGame>,
    step: Bdd,
    next_bits: Vec<BddVariable>,
    rings: HashMap<usize, Vec<Bdd>>,
}

impl Guide {
    /// # Errors
    /// The node budget (building `T`).
    pub fn new(g: Arc<SymbolicGame>) -> Result<Guide, GameError> {
        let ops = &g.ops;
        let mut step = ops.and(&g.rho_e()?, &g.rho_s()?)?;
        if let Some(m) = &g.motion {
            step = ops.and(&step, &ops.and(&m.avail, &m.delta)?)?;
        }
        let next_bits = g.enc.vars.iter().flat_map(|v| v.next.clone()).collect();
        Ok(Guide {
            g,
            step,
            next_bits,
            rings: HashMap::new(),
        })
    }

    /// The least `k` with the position `values` in `R_k` of goal `goal`; `None` when the goal
    /// is out of reach even with the environment's help.
    ///
    /// # Errors
    /// The node budget.
    pub fn distance(&mut self, goal: usize, values: &[u32]) -> Result<Option<usize>, GameError> {
        let here = point(&self.g.enc, values, None);
        Ok(self.rings(goal)?.iter().position(|r| r.eval_in(&here)))
    }

    fn rings(&mut self, goal: usize) -> Result<&[Bdd], GameError> {
        if !self.rings.contains_key(&goal) {
            let (g, ops) = (&self.g, &self.g.ops);
            let mut ring = match g.sys_live.get(goal) {
                Some(live) => ops.and_exists(&self.step, live, &self.next_bits)?,
                None => g.enc.set.mk_true(),
            };
            let mut rings = vec![ring.clone()];
            while rings.len() < MAX_RINGS {
                let back = ops.and_exists(&self.step, &g.enc.prime(&ring), &self.next_bits)?;
                let grown = ops.or(&ring, &back)?;
                if grown == ring {
                    break;
                }
                ring = grown;
                rings.push(ring.clone());
            }
            self.rings.insert(goal, rings);
        }
        Ok(&self.rings[&goal])
    }
}
