//! Which inputs of a deadlock matter: at a counterstrategy's deadlock states, the inputs
//! whose value does not change the outcome (every value is illegal or still a deadlock) are
//! left out of a revision, evaluated point by point on `ρe` and `ρs`.

use crate::game::SymbolicGame;
use crate::strategy::counter::CounterStrategy;
use crate::strategy::valuations::point;
use biodivine_lib_bdd::Bdd;

/// Which inputs of a deadlock valuation `ψ2` matter: an input is left out of `ψ2` when the
/// deadlock happens whatever its value (every such valuation is illegal or still leaves every
/// available command with an outcome that breaks `ρs`). Without this, a deadlock at a station
/// would also name the other station's sensor, and each of its values would take a round.
pub struct Relevance<'a> {
    g: &'a SymbolicGame,
    rho_e: Bdd,
    rho_s: Bdd,
}

impl<'a> Relevance<'a> {
    /// # Errors
    /// The node budget (building `ρe` and `ρs`).
    pub fn new(g: &'a SymbolicGame) -> Result<Self, crate::game::GameError> {
        Ok(Self {
            g,
            rho_e: g.rho_e()?,
            rho_s: g.rho_s()?,
        })
    }

    /// Whether input `x` (over `cs.input_vars`) is illegal or a deadlock at state `q`.
    fn harmless(&self, cs: &CounterStrategy, q: usize, x: &[u32]) -> bool {
        let s = &cs.states[q];
        let mut next = s.values.clone();
        for (&v, &value) in cs.input_vars.iter().zip(x) {
            next[v] = value;
        }
        if !self
            .rho_e
            .eval_in(&point(&self.g.enc, &s.values, Some(&next)))
        {
            return true;
        }
        s.moves.iter().all(|m| {
            let mut after = next.clone();
            for (&v, &value) in cs.command_vars.iter().zip(&m.command) {
                after[v] = value;
            }
            m.outcomes.iter().any(|o| {
                for (&v, &value) in cs.config_vars.iter().zip(&o.config) {
                    after[v] = value;
                }
                !self
                    .rho_s
                    .eval_in(&point(&self.g.enc, &s.values, Some(&after)))
            })
        })
    }

    /// Greedily drops inputs (in order) while every valuation of the dropped ones, with the
    /// others as in `input`, is harmless at every deadlock state of the group.
    pub fn needed_inputs(
        &self,
        cs: &CounterStrategy,
        deadlocks: &[usize],
        input: &[u32],
    ) -> Vec<bool> {
        let mut needed = vec![true; input.len()];
        for i in 0..input.len() {
            needed[i] = false;
            let free: Vec<usize> = (0..input.len()).filter(|&k| !needed[k]).collect();
            if free.len() > crate::strategy::cuts::MAX_ENUMERATED_INPUTS {
                // Too many valuations to weigh one by one: the input stays in `ψ2` (a
                // narrower revision, never a wrong one).
                needed[i] = true;
                continue;
            }
            let all_harmless = (0..1u64 << free.len()).all(|bits| {
                let mut x = input.to_vec();
                for (n, &k) in free.iter().enumerate() {
                    x[k] = u32::from(bits >> n & 1 == 1);
                }
                deadlocks.iter().all(|&q| self.harmless(cs, q, &x))
            });
            if !all_harmless {
                needed[i] = true;
            }
        }
        needed
    }
}
