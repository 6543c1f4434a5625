//! Deadlocks found symbolically, for abstractions too large for an explicit counterstrategy
//! (continuous models): the paper's `Q_dead` and the deadlock-committed set of Algorithm 2 as
//! the environment's attractor to them.
//!
//! - `Dead = ¬Win ∧ ∃x'. ρe ∧ ¬∃u'. avail_safe`: the environment has an input after which no
//!   available command is safe whatever the abstraction does (docs/SEMANTICS.md §7);
//! - `Commit = μC. Dead ∨ (¬Win ∧ Pre^c(C'))`: from here the environment forces a deadlock,
//!   whatever the robot commands (Algorithm 2's backward search, over all positions rather
//!   than those of one counterstrategy, so it contains every counterstrategy's `Q_commit`);
//! - `Forcing(v, x')`: the inputs with which it does so from a committed `v` (the `ψ2` of
//!   eq. envSafety): `ρe ∧` [`SymbolicGame::system_cannot_avoid`]`(C')`.

use crate::game::GameError;
use crate::game::symbolic::SymbolicGame;
use biodivine_lib_bdd::Bdd;

/// The sets above, all restricted to valid positions.
pub struct DeadlockRegion {
    /// `Dead`, over current positions.
    pub dead: Bdd,
    /// `Commit ⊇ Dead`, over current positions.
    pub committed: Bdd,
    /// `Forcing(v, x')` for `v ∈ Commit`: over current positions and next inputs.
    pub forcing: Bdd,
    /// The successor cells `y'` through which a dead position's safety breaks, with the
    /// inputs `x'` after which it does: over the next inputs and cell bits only.
    pub breaking_cells: Bdd,
}

impl SymbolicGame {
    /// [`DeadlockRegion`] of the losing region `¬win`.
    ///
    /// # Errors
    /// The node budget.
    pub fn deadlock_region(&self, win: &Bdd) -> Result<DeadlockRegion, GameError> {
        let ops = &self.ops;
        let losing = ops.and_not(&self.valid, win)?;
        let x_next = &self.x_next;
        // `ρe` once: the fixpoint below needs `Pre^c` before its `∃x'` at every step.
        let rho_e = self.rho_e()?;
        let forcing_inputs = |target: &Bdd| -> Result<Bdd, GameError> {
            ops.and(&rho_e, &self.system_cannot_avoid(target)?)
        };
        let (dead, breaking_cells) = match &self.motion {
            Some(m) => {
                let safe = ops.exists(&m.avail_safe, &self.u_next)?;
                let stuck = ops.and_not(&rho_e, &safe)?;
                let dead = ops.and(&losing, &ops.exists(&stuck, x_next)?)?;
                // Successor cells of commands from dead positions (after a stuck input)
                // that break safety.
                let rho_s = self.rho_s()?;
                let broken =
                    ops.and(&ops.and(&m.delta, &rho_s.not())?, &ops.and(&stuck, &dead)?)?;
                let mut keep: Vec<_> = self.y_next.clone();
                keep.extend(&self.x_next);
                let others: Vec<_> = self
                    .enc
                    .set
                    .variables()
                    .into_iter()
                    .filter(|v| !keep.contains(v))
                    .collect();
                (dead, ops.exists(&broken, &others)?)
            }
            None => {
                let rho_s = self.rho_s()?;
                let stuck = ops.and_not(&rho_e, &ops.exists(&rho_s, &self.u_next)?)?;
                (
                    ops.and(&losing, &ops.exists(&stuck, x_next)?)?,
                    self.enc.set.mk_false(),
                )
            }
        };
        // The inputs forcing into the last iterate are those of the fixpoint when it stops.
        let mut committed = dead.clone();
        let forcing = loop {
            let inputs = forcing_inputs(&self.enc.prime(&committed))?;
            let pre = ops.exists(&inputs, x_next)?;
            let next = ops.or(&committed, &ops.and(&losing, &pre)?)?;
            if next == committed {
                break ops.and(&committed, &inputs)?;
            }
            committed = next;
        };
        Ok(DeadlockRegion {
            dead,
            committed,
            forcing,
            breaking_cells,
        })
    }
}
