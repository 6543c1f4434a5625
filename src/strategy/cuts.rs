//! The paper's cut states (Section 6.2): at each state of an explicit counterstrategy, the
//! legal inputs after which the robot escapes the environment's certificate for its blocked
//! goal, read off the environment's fixpoint point by point. The livelock revisions
//! ([`crate::revision::livelock`]) are built from them.

use crate::game::SymbolicGame;
use crate::game::counter_solve::EnvSolution;
use crate::load::Loaded;
use crate::strategy::counter::{CounterError, CounterStrategy};
use crate::strategy::valuations::point;
use biodivine_lib_bdd::BddValuation;
use std::collections::{BTreeMap, BTreeSet};

/// What the environment's inputs do at one counterstrategy state, by the paper's `M_X(q)`.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Cut {
    /// Legal inputs outside `M_X(q)`: after each, the system has a command all of whose
    /// outcomes keep `ρs` and leave the environment's certificate for the blocked goal.
    pub escapes: BTreeSet<Vec<u32>>,
    /// Inputs `ρe` forbids at the state.
    pub illegal: BTreeSet<Vec<u32>>,
}

/// The most inputs whose valuations are enumerated one by one (at a cut state, or to find
/// the inputs a deadlock needs): 2^16 valuations.
pub const MAX_ENUMERATED_INPUTS: usize = 16;

/// Every input valuation over `n` inputs, in value order (input `i` is bit `i`).
///
/// # Errors
/// More than [`MAX_ENUMERATED_INPUTS`] inputs (a shift by 64 or more would wrap and
/// enumerate almost nothing: a wrong answer, not a slow one).
pub fn all_inputs(n: usize) -> Result<impl Iterator<Item = Vec<u32>>, CounterError> {
    if n > MAX_ENUMERATED_INPUTS {
        return Err(CounterError::TooManyInputs(n));
    }
    Ok((0..1u64 << n).map(move |bits| (0..n).map(|i| u32::from(bits >> i & 1 == 1)).collect()))
}

/// `Q_cut` with the paper's `M_X(q)`: the inputs `x'` after which every available command has
/// an outcome that breaks `ρs` or lies in `N^c` of the state's own level `m` and blocked goal
/// `i` — the environment keeps its certificate: `(¬Js_i ∨ W1^m') ∧ W2_i^m'`. A state is cut
/// when some legal input is outside it (the system can then fulfil the blocked goal or leave
/// the level's `W2_i`, which is progress toward that goal).
///
/// This is finer than [`crate::strategy::counter::CounterState::cut`], which compares with the whole losing region: in
/// a pure livelock the system's winning region is out of reach, so no state is cut by that
/// test (the paper's Example 1 after the deadlock revisions), while the paper's `N^c` cuts
/// exactly the states where the environment has to hold the robot back (x3, x7, x10).
/// Evaluated explicitly, one BDD evaluation per (state, input, command, outcome); `cs` must
/// be read from `g`'s environment fixpoint `env` (its states' `level` index `env.levels`).
///
/// # Errors
/// The node budget.
pub fn paper_cuts(
    loaded: &Loaded,
    g: &SymbolicGame,
    env: &EnvSolution,
    cs: &CounterStrategy,
) -> Result<Vec<Cut>, crate::Error> {
    let Some(motion) = &loaded.game.motion else {
        return Ok(vec![Cut::default(); cs.states.len()]);
    };
    let (rho_e, rho_s) = (g.rho_e()?, g.rho_s()?);
    let mut moves: BTreeMap<u32, Vec<(u32, Vec<u32>)>> = BTreeMap::new();
    let mut out = Vec::with_capacity(cs.states.len());
    for s in &cs.states {
        let mut cut = Cut::default();
        let Some(level) = env.levels.get(s.level) else {
            out.push(cut);
            continue;
        };
        let i = s.blocked_goal;
        let keeps = |v: &BddValuation, next: &[u32]| -> bool {
            let there = point(&g.enc, next, None);
            (!g.sys_live[i].eval_in(v) || level.lower.eval_in(&there))
                && level.blocking[i].eval_in(&there)
        };
        let commands = moves
            .entry(s.values[motion.cell])
            .or_insert_with(|| motion.moves.at(s.values[motion.cell]));
        for x in all_inputs(cs.input_vars.len())? {
            let mut next = s.values.clone();
            for (&var, &value) in cs.input_vars.iter().zip(&x) {
                next[var] = value;
            }
            if !rho_e.eval_in(&point(&g.enc, &s.values, Some(&next))) {
                cut.illegal.insert(x);
                continue;
            }
            let escapes = commands.iter().any(|(command, succ)| {
                succ.iter().all(|&cell| {
                    let mut to = next.clone();
                    to[motion.command] = *command;
                    to[motion.cell] = cell;
                    let v = point(&g.enc, &s.values, Some(&to));
                    rho_s.eval_in(&v) && !keeps(&v, &to)
                })
            });
            if escapes {
                cut.escapes.insert(x);
            }
        }
        out.push(cut);
    }
    Ok(out)
}

/// `Q_cut`: the states with an escape (see [`paper_cuts`]), sorted.
pub fn cut_states(cuts: &[Cut]) -> Vec<usize> {
    (0..cuts.len())
        .filter(|&q| !cuts[q].escapes.is_empty())
        .collect()
}

#[cfg(test)]
mod tests {
    /// Within the bound every valuation comes once; past it (64 inputs wrapped the shift to
    /// one valuation, a wrong answer) the enumeration is refused with the inputs' count.
    #[test]
    fn input_valuations_are_all_listed_or_refused() {
        let all: Vec<Vec<u32>> = super::all_inputs(3).unwrap().collect();
        assert_eq!(all.len(), 8);
        assert_eq!(
            all.iter().collect::<std::collections::BTreeSet<_>>().len(),
            8
        );
        for n in [super::MAX_ENUMERATED_INPUTS + 1, 64, 300] {
            let e = super::all_inputs(n).err().expect("refused");
            assert!(e.to_string().contains(&format!("{n} inputs")), "{e}");
        }
    }
}
