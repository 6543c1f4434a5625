//! Where the two initial rules can part: the start positions of a robot game counted per
//! input valuation, by evaluating its init formulas on every input valuation and free cell.
//!
//! specmend's TOML rule (docs/SEMANTICS.md §6, [`InitRule::Robotics`]) needs
//! every start position `(x, none, y)` allowed by env init ∧ sys init to win, and one to
//! exist; the fork's (`motion.rs`, point 5) needs, for every input valuation its
//! `[ENV_INIT]` allows, some winning start. They agree exactly when each input valuation
//! `[ENV_INIT]` allows has one start position: then "some" and "every" coincide, and no
//! valuation is left without a start.
//!
//! [`InitRule::Robotics`]: crate::ir::logic::InitRule::Robotics

use crate::ir::logic::{F, Formula, VarId};

/// Largest number of (input valuation, cell) pairs evaluated.
const MAX_PAIRS: u64 = 8_000_000;

/// The start positions of a game per input valuation that the exported `[ENV_INIT]` allows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StartCount {
    /// Input valuations `[ENV_INIT]` allows.
    pub valuations: u64,
    /// Fewest and most start positions of one of them.
    pub fewest: u64,
    pub most: u64,
    /// All start positions.
    pub total: u64,
}

impl StartCount {
    /// The fork's rule and specmend's TOML rule give the same verdict on every game with
    /// these starts (module docs).
    #[must_use]
    pub fn rules_agree(&self) -> bool {
        self.valuations > 0 && self.fewest == 1 && self.most == 1
    }
}

/// What the counter needs of the game.
pub(super) struct Starts<'a> {
    pub(super) inputs: &'a [VarId],
    pub(super) cell: VarId,
    pub(super) command: VarId,
    pub(super) no_command: u32,
    pub(super) free_cells: &'a [u32],
}

impl Starts<'_> {
    /// Counts the starts: `env_inputs` are the formulas of `[ENV_INIT]` (inputs only),
    /// `init` every init formula of the game. `None` when there are too many pairs to
    /// evaluate.
    pub(super) fn count(&self, env_inputs: &[F], init: &[F]) -> Option<StartCount> {
        let k = u32::try_from(self.inputs.len()).ok().filter(|&k| k < 32)?;
        let pairs = (1u64 << k).checked_mul(self.free_cells.len() as u64)?;
        if pairs > MAX_PAIRS {
            return None;
        }
        let mut out = StartCount {
            valuations: 0,
            fewest: u64::MAX,
            most: 0,
            total: 0,
        };
        for x in 0u32..1 << k {
            let value = |cell: u32| {
                move |var: VarId| {
                    if var == self.cell {
                        cell
                    } else if var == self.command {
                        self.no_command
                    } else {
                        let i = self.inputs.iter().position(|&v| v == var).unwrap_or(0);
                        (x >> i) & 1
                    }
                }
            };
            if !env_inputs.iter().all(|f| eval(f, &value(0))) {
                continue;
            }
            let starts = self
                .free_cells
                .iter()
                .filter(|&&cell| init.iter().all(|f| eval(f, &value(cell))))
                .count() as u64;
            out.valuations += 1;
            out.fewest = out.fewest.min(starts);
            out.most = out.most.max(starts);
            out.total += starts;
        }
        if out.valuations == 0 {
            out.fewest = 0;
        }
        Some(out)
    }
}

/// The value of an init formula (no primed names) under `value` (variable → its value).
fn eval(f: &F, value: &dyn Fn(VarId) -> u32) -> bool {
    match &**f {
        Formula::Const(v) => *v,
        Formula::In { var, values, .. } => values.binary_search(&value(*var)).is_ok(),
        Formula::Not(a) => !eval(a, value),
        Formula::And(a, b) => eval(a, value) && eval(b, value),
        Formula::Or(a, b) => eval(a, value) || eval(b, value),
        Formula::Xor(a, b) => eval(a, value) != eval(b, value),
        Formula::Iff(a, b) => eval(a, value) == eval(b, value),
    }
}
