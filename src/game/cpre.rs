//! The two one-step predecessors of the three-move game (docs/SEMANTICS.md §2).

use crate::game::GameError;
use crate::game::symbolic::SymbolicGame;
use biodivine_lib_bdd::Bdd;

impl SymbolicGame {
    /// The system's controllable predecessor (the paper's `Pre`, (CPre) of docs/SEMANTICS.md):
    ///
    /// `CPre(T) = ∀x'. ρe → ∃u'. avail(y,u') ∧ ∀y' ∈ δa(y,u'). ρs ∧ T`
    ///
    /// With the constant factor `avail ∧ ∀y'. δa → ρs` precomputed, this is three fused
    /// relational products: `∀y'` (abstraction), `∃u'` (system), `∀x'` (environment).
    /// Without an abstraction (slugs files) it is slugs' `cox`: `∀x'. ρe → ∃u'. ρs ∧ T`.
    ///
    /// # Errors
    /// The node budget.
    pub fn cpre(&self, target: &Bdd) -> Result<Bdd, GameError> {
        let system = self.system_step(target)?;
        self.environment_step(&system)
    }

    /// The system's and the abstraction's half of [`Self::cpre`]:
    /// `∃u'. avail ∧ ∀y' ∈ δa. ρs ∧ T` (slugs: `∃u'. ρs ∧ T`, or the same cut to the
    /// environment's moves, `∃u'. ρe ∧ ρs ∧ T`, where [`SymbolicGame::joint_relation`]
    /// pays), over `(v, x')`. Without an abstraction it distributes over `∨` of targets,
    /// which the fixpoint uses.
    ///
    /// # Errors
    /// The node budget.
    pub fn system_step(&self, target: &Bdd) -> Result<Bdd, GameError> {
        self.ops.control.step();
        let ops = &self.ops;
        match &self.motion {
            Some(m) => {
                let abstraction = ops.imp_for_all(&m.delta, target, &self.y_next)?;
                ops.and_exists(&m.avail_safe, &abstraction, &self.u_next)
            }
            None => match &self.joint_parts {
                Some(joint) => joint.and_exists(target, ops),
                None => self.rho_s_parts.and_exists(target, ops),
            },
        }
    }

    /// The environment's half of [`Self::cpre`]: `∀x'. ρe → S`.
    ///
    /// # Errors
    /// The node budget.
    pub fn environment_step(&self, system: &Bdd) -> Result<Bdd, GameError> {
        self.rho_e_parts.imp_for_all(system, &self.ops)
    }

    /// The environment's predecessor (docs/SEMANTICS.md §7):
    ///
    /// `Pre^c(T) = ∃x'. ρe ∧ ∀u'. avail(y,u') → ∃y' ∈ δa(y,u'). ¬ρs ∨ T`
    ///
    /// # Errors
    /// The node budget.
    pub fn pre_env(&self, target: &Bdd) -> Result<Bdd, GameError> {
        let system = self.system_cannot_avoid(target)?;
        self.rho_e_parts.and_exists(&system, &self.ops)
    }

    /// The system's half of [`Self::pre_env`], over `(v, x')`: every available command has
    /// an outcome that breaks `ρs` or lies in `target`.
    ///
    /// # Errors
    /// The node budget.
    pub fn system_cannot_avoid(&self, target: &Bdd) -> Result<Bdd, GameError> {
        self.ops.control.step();
        let ops = &self.ops;
        match &self.motion {
            Some(m) => {
                let reach = ops.and_exists(&m.delta, target, &self.y_next)?;
                let bad = ops.or(&m.can_break, &reach)?;
                ops.imp_for_all(&m.avail, &bad, &self.u_next)
            }
            None => self.rho_s_parts.imp_for_all(target, ops),
        }
    }
}
