//! The cooperative game that decides who is to blame for an unrealizable task: the
//! environment and the robot choose inputs and commands together (inputs still keeping the
//! environment's safety, commands available and keeping the system's), the abstraction
//! still picks the successor adversarially, and every goal of both sides must recur.
//!
//! If an initial position loses even this game, no assumption about the environment can
//! make the task realizable without making it vacuous: a realizable revision whose
//! environment can force its (stronger) assumptions would give the two players together a
//! play that keeps both safeties and meets every goal, whatever the abstraction does.

use crate::game::GameError;
use crate::game::solve::{Inputs, Objective};
use crate::game::symbolic::SymbolicGame;
use biodivine_lib_bdd::Bdd;

/// The cooperative game's winning region ([`SymbolicGame::together`]), kept so that the
/// blame decision and the diagnosis that follows it solve the game once.
pub struct Together {
    /// Over current-state bits.
    pub win: Bdd,
}

impl SymbolicGame {
    /// Where the two players together win against the abstraction:
    /// `νZ. ∧k μY. ∨j νX. Pre_together((G_k ∧ Z') ∨ Y' ∨ (¬P_j ∧ X'))`, the goals `G_k` being
    /// every environment and system liveness formula, and `P_j` the assumptions about the
    /// abstraction alone (the built-in progress assumption; none for grids and slugs files,
    /// where the `X` iteration is one step). The joint predecessor is
    /// `Pre_together(T) = ∃x'. ρe ∧ ∃u'. avail(y,u') ∧ ∀y' ∈ δa(y,u'). ρs ∧ T` (slugs files:
    /// `∃x'. ρe ∧ ∃u'. ρs ∧ T`): a position where the environment has no legal input is not
    /// in it, since together the players must keep both safeties. It is the game's own
    /// fixpoint ([`Self::fixpoint`]) with [`Inputs::Cooperative`].
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn together(&self) -> Result<Together, GameError> {
        Ok(Together {
            win: self.cooperative_win()?,
        })
    }

    /// The region of [`Self::together`] as a plain set.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn cooperative_win(&self) -> Result<Bdd, GameError> {
        let mut goals = self.own_goals();
        if goals.is_empty() {
            goals.push(self.enc.set.mk_true());
        }
        let not_fair: Vec<Bdd> = match self.built_in_env_goals() {
            [] => vec![self.enc.set.mk_false()],
            fair => fair.iter().map(Bdd::not).collect(),
        };
        let objective = Objective {
            goals,
            not_fair,
            inputs: Inputs::Cooperative,
        };
        Ok(self.fixpoint(&objective, false)?.0.win)
    }
}
