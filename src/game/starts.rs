//! The starts of a game as the initial rule sees them, for judging regions start by start: a
//! position of `init` under the robotics rule, an input valuation allowed by env init under
//! slugs' rule (the robot then picks the initial outputs that sys init allows).

use crate::game::GameError;
use crate::game::symbolic::SymbolicGame;
use crate::ir::logic::InitRule;
use biodivine_lib_bdd::{Bdd, BddVariable};

/// A set of starts of one game ([`SymbolicGame::starts_in`]): over every current-state bit
/// (robotics rule) or over the inputs' (slugs' rule).
#[derive(Clone)]
pub struct StartSet(Bdd);

impl StartSet {
    pub fn is_empty(&self) -> bool {
        self.0.is_false()
    }

    /// The starts of `self` not in `other` (of a game over the same variables and rule).
    #[must_use]
    pub fn minus(&self, other: &StartSet) -> StartSet {
        StartSet(self.0.and_not(&other.0))
    }

    /// The starts in both.
    #[must_use]
    pub fn and(&self, other: &StartSet) -> StartSet {
        StartSet(self.0.and(&other.0))
    }

    /// Whether every start of `self` is in `other`.
    pub fn within(&self, other: &StartSet) -> bool {
        self.0.and_not(&other.0).is_false()
    }
}

impl SymbolicGame {
    /// The current-state bits that are not inputs: what slugs' rule lets the robot pick.
    fn non_input_bits(&self) -> Vec<BddVariable> {
        self.enc
            .current_bits()
            .iter()
            .copied()
            .filter(|b| !self.x_current.contains(b))
            .collect()
    }

    /// The starts that have a position in `region` (a set over current-state bits): the
    /// positions of `init ∧ region` (robotics rule), or the input valuations for which some
    /// output valuation allowed by sys init lies in `region` (slugs' rule: `∃o. init ∧ region`).
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn starts_in(&self, region: &Bdd) -> Result<StartSet, GameError> {
        let inside = self.ops.and(&self.init, region)?;
        Ok(StartSet(match self.init_rule {
            InitRule::Robotics => inside,
            InitRule::Slugs => self.ops.exists(&inside, &self.non_input_bits())?,
        }))
    }

    /// Every start: [`Self::starts_in`] the valid positions.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn all_starts(&self) -> Result<StartSet, GameError> {
        self.starts_in(&self.valid)
    }

    /// The input valuations env init allows (slugs' rule: what the initial rule quantifies
    /// over, with or without an output sys init allows), or every position of `init`
    /// (robotics rule).
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn quantified_starts(&self) -> Result<StartSet, GameError> {
        Ok(StartSet(match self.init_rule {
            InitRule::Robotics => self.init.clone(),
            InitRule::Slugs => self.ops.exists(
                &self.ops.and(&self.env_init, &self.valid)?,
                &self.non_input_bits(),
            )?,
        }))
    }

    /// The starts of `starts` from which every position the robot may start in lies in
    /// `region`: `starts ∖ starts_in(¬region)`.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn starts_only_in(&self, starts: &StartSet, region: &Bdd) -> Result<StartSet, GameError> {
        Ok(starts.minus(&self.starts_in(&region.not())?))
    }

    /// How many starts `starts` holds (positions, or input valuations under slugs' rule).
    pub fn count_starts(&self, starts: &StartSet) -> f64 {
        match self.init_rule {
            InitRule::Robotics => self.count_current(&starts.0),
            InitRule::Slugs => self.count_over(&starts.0, self.x_current.len()),
        }
    }

    /// The input valuations that env init allows and that no output valuation allowed by
    /// sys init goes with: under slugs' rule such an input makes the file unrealizable
    /// whatever the game (sys init constrains the inputs). Empty under the robotics rule.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn inputs_without_start(&self) -> Result<StartSet, GameError> {
        match self.init_rule {
            InitRule::Robotics => Ok(StartSet(self.enc.set.mk_false())),
            InitRule::Slugs => Ok(self.quantified_starts()?.minus(&self.all_starts()?)),
        }
    }

    /// Whether sys init formula `index` alone constrains the inputs: some input valuation
    /// has no output valuation that satisfies it.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn sys_init_constrains_inputs(&self, index: usize) -> Result<bool, GameError> {
        let Some(line) = self.sys_init_list.get(index) else {
            return Ok(false);
        };
        let some_output = self
            .ops
            .exists(&self.ops.and(line, &self.valid)?, &self.non_input_bits())?;
        let inputs_valid = self.ops.exists(&self.valid, &self.non_input_bits())?;
        Ok(!self.ops.and_not(&inputs_valid, &some_output)?.is_false())
    }
}
