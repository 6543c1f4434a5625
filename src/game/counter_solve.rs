//! The environment's winning region and the layered sets its counterstrategy is read from (the
//! paper's Section 5.1, with transition-based goals as docs/SEMANTICS.md §7).

use crate::game::GameError;
use crate::game::symbolic::SymbolicGame;
use biodivine_lib_bdd::{Bdd, BddValuation};

/// One pass of the outer `μW1`: the sets computed from `W1 = lower`, kept for extraction.
pub struct EnvLevel {
    /// `W1^m`: where the environment already wins at a lower level (`W1^0 = false`). Invalid
    /// valuations are in every `W1^m` with `m > 0` (see [`SymbolicGame::solve_env`]).
    pub lower: Bdd,
    /// `W1^{m+1} = ¬valid ∨ ∨_i blocking[i]`.
    pub reached: Bdd,
    /// `W2_i^m` per system goal `i`: the `νW2` fixpoint, from which the environment can keep
    /// `Js_i` false (or drop to `lower` when a transition fulfils it) while pursuing all its
    /// goals. Contains `lower`.
    pub blocking: Vec<Bdd>,
    /// `layers[i][j]`: the `μW3` iterates `L^0 = lower ⊆ L^1 ⊆ … ⊆ L^N` of the last `νW2` pass
    /// for system goal `i` and environment goal `j`. From `L^n` (`n ≥ 1`) the environment can
    /// force a transition in `T_{i,j}(L^{n-1})` (see [`EnvLevel::target`]).
    pub layers: Vec<Vec<Vec<Bdd>>>,
}

/// The environment's winning region and the levels of its last pass.
pub struct EnvSolution {
    /// The positions from which the environment wins: `valid ∧ ¬Win`.
    pub lose: Bdd,
    /// `levels[m]` produced `W1^{m+1}` from `W1^m`; `levels.last().reached ∧ valid == lose`.
    pub levels: Vec<EnvLevel>,
    /// Number of `Pre^c` applications.
    pub pre_env_calls: usize,
}

impl EnvLevel {
    /// `T_{i,j}(W3) = (¬Js_i ∨ W1^m') ∧ W2_i^m' ∧ (Je_j ∨ W3')` over `(v, v')`, with `W3 = L^k`:
    /// the transitions the environment forces from `L^{k+1}`.
    ///
    /// # Errors
    /// The node budget.
    pub fn target(&self, g: &SymbolicGame, i: usize, j: usize, k: usize) -> Result<Bdd, GameError> {
        let ops = &g.ops;
        let escape = ops.or(&g.sys_live[i].not(), &g.enc.prime(&self.lower))?;
        let base = ops.and(&escape, &g.enc.prime(&self.blocking[i]))?;
        let progress = ops.or(&g.env_live[j], &g.enc.prime(&self.layers[i][j][k]))?;
        ops.and(&base, &progress)
    }
}

impl EnvSolution {
    /// The least `m` with `v ∈ W1^{m+1}`, for a valid `v` (`None` when the system wins at `v`).
    pub fn level_of(&self, v: &BddValuation) -> Option<usize> {
        self.levels.iter().position(|l| l.reached.eval_in(v))
    }
}

impl SymbolicGame {
    /// The environment's winning region, the exact dual of [`SymbolicGame::solve`]:
    ///
    /// `W1* = μW1. ¬valid ∨ ∨_i νW2. ∧_j μW3. W1 ∨ Pre^c((¬Js_i ∨ W1') ∧ W2' ∧ (Je_j ∨ W3'))`
    ///
    /// This is the paper's `V^c_win = μW1. ∨ νW2. ∧ μW3. N^c` with the three targets inside one
    /// `Pre^c`, the negation of the engine's `CPre((Js_i ∧ Z') ∨ Y' ∨ (¬Je_j ∧ X'))` (transition
    /// -based goals). The terms `¬valid` and `W1 ∨` mirror the engine's `Z ⊆ valid` and
    /// `X ⊆ Z`, so every iterate is the complement of the engine's and `lose = valid ∧ ¬Win`.
    ///
    /// Every pass of `μW1` that grows the region is kept as an [`EnvLevel`] (its `W2_i` and the
    /// `μW3` layers of its last `νW2` iteration): they rank the counterstrategy's progress. In
    /// the final pass every `W2_i` equals `W1*` (as every `Y_i` equals `Z` in the engine's last
    /// pass), so the ranking needs the levels, not only the last pass. Cost: the same number of
    /// predecessor calls as [`SymbolicGame::solve`], and memory for all layers of all levels.
    ///
    /// # Errors
    /// The node budget.
    pub fn solve_env(&self) -> Result<EnvSolution, GameError> {
        let ops = &self.ops;
        let invalid = self.valid.not();
        let mut pre_env_calls = 0;
        let mut w1 = self.enc.set.mk_false();
        let mut levels = Vec::new();
        loop {
            let w1_next = self.enc.prime(&w1);
            let mut new_w1 = invalid.clone();
            let mut blocking = Vec::with_capacity(self.sys_live.len());
            let mut all_layers = Vec::with_capacity(self.sys_live.len());
            for js in &self.sys_live {
                let escape = ops.or(&js.not(), &w1_next)?;
                let mut w2 = self.enc.set.mk_true();
                let layers = loop {
                    let base = ops.and(&escape, &self.enc.prime(&w2))?;
                    let mut meet = self.enc.set.mk_true();
                    let mut per_goal = Vec::with_capacity(self.env_live.len());
                    for je in &self.env_live {
                        let mut w3 = w1.clone();
                        let mut layers = vec![w3.clone()];
                        loop {
                            let progress = ops.or(je, &self.enc.prime(&w3))?;
                            let target = ops.and(&base, &progress)?;
                            let new_w3 = ops.or(&self.pre_env(&target)?, &w1)?;
                            pre_env_calls += 1;
                            if new_w3 == w3 {
                                break;
                            }
                            w3 = new_w3;
                            layers.push(w3.clone());
                        }
                        meet = ops.and(&meet, &w3)?;
                        per_goal.push(layers);
                    }
                    let new_w2 = ops.and(&w2, &meet)?;
                    if new_w2 == w2 {
                        break per_goal;
                    }
                    w2 = new_w2;
                };
                new_w1 = ops.or(&new_w1, &w2)?;
                blocking.push(w2);
                all_layers.push(layers);
            }
            if new_w1 == w1 {
                return Ok(EnvSolution {
                    lose: ops.and(&w1, &self.valid)?,
                    levels,
                    pre_env_calls,
                });
            }
            levels.push(EnvLevel {
                lower: w1,
                reached: new_w1.clone(),
                blocking,
                layers: all_layers,
            });
            w1 = new_w1;
        }
    }
}
