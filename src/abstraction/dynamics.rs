//! Robot dynamics `ξ̇ = f(ξ, ν)` (the paper's eq. (sys)): the models, a fixed-step integrator
//! and the growth bound that over-approximates how neighbouring trajectories diverge
//! (eq. (fc)).
//!
//! A model is a [`Model`]: its state layout (which coordinates are the position `x, y`, which
//! are cyclic), its right-hand side, and a componentwise bound on its Jacobian. Every model
//! here is translation-invariant in `x, y` (`f` does not read them); the abstraction relies on
//! that, and a third model is one more file implementing the trait.

mod double_integrator;
pub mod growth;
pub mod integrate;
mod unicycle;

pub use double_integrator::DoubleIntegrator;
pub use unicycle::Unicycle;

/// What one state coordinate is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CoordinateKind {
    /// `x` or `y` in metres: bounded by the workspace, and `f` does not depend on it.
    Position,
    /// An angle on `[-π, π)` that wraps around.
    Cyclic,
    /// A bounded coordinate (a velocity); leaving its bounds leaves the state space.
    Bounded,
}

/// One state coordinate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Coordinate {
    pub name: &'static str,
    pub kind: CoordinateKind,
}

/// A robot model. State coordinates 0 and 1 are `x` and `y` ([`CoordinateKind::Position`]).
pub trait Model: Send + Sync {
    /// The model's name in spec files (`unicycle`).
    fn name(&self) -> &'static str;
    /// The state layout.
    fn coordinates(&self) -> &'static [Coordinate];
    /// The input names (`v`, `omega`).
    fn inputs(&self) -> &'static [&'static str];
    /// `f(state, input)` into `out`.
    fn rhs(&self, state: &[f64], input: &[f64], out: &mut [f64]);
    /// A matrix `L` (row-major, `n × n`) with `|∂f_i/∂ξ_j| ≤ L_ij` for `i ≠ j` and
    /// `∂f_i/∂ξ_i ≤ L_ii` over the whole state space, under the constant input `input`: the
    /// growth bound is then `ṙ = L r` (see [`growth`]).
    fn jacobian_bound(&self, input: &[f64]) -> Vec<f64>;
    /// The bound `b` of eq. (bound) on the position part of `f` (infinity norm), over states
    /// whose bounded coordinates lie in `bounds` (one `(lo, hi)` per coordinate; position and
    /// cyclic entries are ignored) and inputs in `input_bounds`, during one sampling period
    /// `tau`.
    fn position_speed_bound(
        &self,
        bounds: &[(f64, f64)],
        input_bounds: &[(f64, f64)],
        tau: f64,
    ) -> f64;
}

/// The model called `name` in spec files.
pub fn model_named(name: &str) -> Option<Box<dyn Model>> {
    match name {
        "unicycle" => Some(Box::new(Unicycle)),
        "double-integrator" => Some(Box::new(DoubleIntegrator)),
        _ => None,
    }
}
