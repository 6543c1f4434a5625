//! Deadlocks found symbolically, for abstractions too large for an explicit counterstrategy
//! (continuous models): the paper's `Q_dead` and the deadlock-committed set of Algorithm 2 as
//! the environment's attractor to them.
//!
//! - `Dead = ¬Win ∧ ∃x'. ρe ∧ ¬∃u'. avail_safe`: the environment has an input after which no
//!   available command is safe whatever the abstraction does (SEMANTICS.md "deadlock");
//! - `Commit = μC. Dead ∨ (¬Win ∧ Pre^c(C'))`: from here the environment forces a deadlock,
//!   whatever the robot commands (Algorithm 2's backward search, over all positions rather
//!   than those of one counterstrategy, so it contains every counterstrategy's `Q_commit`);
//! - `Forcing(v, x')`: the inputs with which it does so from a committed `v` (the `ψ2` of
//!   eq. envSafety).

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
    /// The inputs `x'` after which every available command has an outcome that breaks `ρs`
    /// or lies in `target` (over `(v, v')`): `Pre^c` before its `∃x'`.
    ///
    /// # Errors
    /// The node budget.
    pub fn forcing_inputs(&self, target: &Bdd) -> Result<Bdd, GameError> {
        let ops = &self.ops;
        let Some(m) = &self.motion else {
            let system = self.rho_s_parts.imp_for_all(target, ops)?;
            return self.rho_e_and(&system);
        };
        let reach = ops.and_exists(&m.delta, target, &self.y_next)?;
        let bad = ops.or(&m.can_break, &reach)?;
        let system = ops.imp_for_all(&m.avail, &bad, &self.u_next)?;
        self.rho_e_and(&system)
    }

    fn rho_e_and(&self, set: &Bdd) -> Result<Bdd, GameError> {
        let rho_e = self.rho_e()?;
        self.ops.and(&rho_e, set)
    }

    /// [`DeadlockRegion`] of the losing region `¬win`.
    ///
    /// # Errors
    /// The node budget.
    pub fn deadlock_region(&self, win: &Bdd) -> Result<DeadlockRegion, GameError> {
        let ops = &self.ops;
        let losing = ops.and_not(&self.valid, win)?;
        let x_next = &self.x_next;
        let (dead, breaking_cells) = match &self.motion {
            Some(m) => {
                let safe = ops.exists(&m.avail_safe, &self.u_next)?;
                let stuck = ops.and_not(&self.rho_e()?, &safe)?;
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
                let stuck = ops.and_not(
                    &self.rho_e()?,
                    &self
                        .rho_s_parts
                        .conjunction(ops, self.enc.set.mk_true())?
                        .exists(&self.u_next),
                )?;
                (
                    ops.and(&losing, &ops.exists(&stuck, x_next)?)?,
                    self.enc.set.mk_false(),
                )
            }
        };
        let mut committed = dead.clone();
        loop {
            let pre = ops.exists(&self.forcing_inputs(&self.enc.prime(&committed))?, x_next)?;
            let next = ops.or(&committed, &ops.and(&losing, &pre)?)?;
            if next == committed {
                break;
            }
            committed = next;
        }
        let forcing = ops.and(
            &committed,
            &self.forcing_inputs(&self.enc.prime(&committed))?,
        )?;
        // Keep only what speaks about the next inputs and the current position.
        let forcing = ops.exists(&forcing, &self.u_next)?;
        let forcing = ops.exists(&forcing, &self.y_next)?;
        Ok(DeadlockRegion {
            dead,
            committed,
            forcing,
            breaking_cells,
        })
    }
}
