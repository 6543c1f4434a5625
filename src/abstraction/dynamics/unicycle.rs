//! The unicycle `ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω`: inputs `(v, ω)`, state `(x, y, θ)`.

use super::{Coordinate, CoordinateKind, Model};

/// The unicycle (the paper's Example 2 robot). With `v > 0` it cannot stop.
#[derive(Clone, Copy, Debug, Default)]
pub struct Unicycle;

const COORDINATES: [Coordinate; 3] = [
    Coordinate {
        name: "x",
        kind: CoordinateKind::Position,
    },
    Coordinate {
        name: "y",
        kind: CoordinateKind::Position,
    },
    Coordinate {
        name: "theta",
        kind: CoordinateKind::Cyclic,
    },
];

impl Model for Unicycle {
    fn name(&self) -> &'static str {
        "unicycle"
    }

    fn coordinates(&self) -> &'static [Coordinate] {
        &COORDINATES
    }

    fn inputs(&self) -> &'static [&'static str] {
        &["v", "omega"]
    }

    fn rhs(&self, state: &[f64], input: &[f64], out: &mut [f64]) {
        let (v, omega) = (input[0], input[1]);
        let theta = state[2];
        out[0] = v * theta.cos();
        out[1] = v * theta.sin();
        out[2] = omega;
    }

    /// `∂ẋ/∂θ = -v sin θ`, `∂ẏ/∂θ = v cos θ`: both bounded by `|v|`; nothing else depends
    /// on the state.
    fn jacobian_bound(&self, input: &[f64]) -> Vec<f64> {
        let v = input[0].abs();
        vec![0.0, 0.0, v, 0.0, 0.0, v, 0.0, 0.0, 0.0]
    }

    /// `|(v cos θ, v sin θ)|∞ ≤ max |v|`.
    fn position_speed_bound(
        &self,
        _bounds: &[(f64, f64)],
        input_bounds: &[(f64, f64)],
        _tau: f64,
    ) -> f64 {
        let (lo, hi) = input_bounds[0];
        lo.abs().max(hi.abs())
    }
}
