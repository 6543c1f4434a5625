//! The double integrator `ẍ = a_x, ÿ = a_y`: state `(x, y, ẋ, ẏ)`, inputs `(a_x, a_y)`.

use super::{Coordinate, CoordinateKind, Model};

/// A point mass with bounded acceleration: the introduction's robot with inertia.
#[derive(Clone, Copy, Debug, Default)]
pub struct DoubleIntegrator;

const COORDINATES: [Coordinate; 4] = [
    Coordinate {
        name: "x",
        kind: CoordinateKind::Position,
    },
    Coordinate {
        name: "y",
        kind: CoordinateKind::Position,
    },
    Coordinate {
        name: "vx",
        kind: CoordinateKind::Bounded,
    },
    Coordinate {
        name: "vy",
        kind: CoordinateKind::Bounded,
    },
];

impl Model for DoubleIntegrator {
    fn name(&self) -> &'static str {
        "double-integrator"
    }

    fn coordinates(&self) -> &'static [Coordinate] {
        &COORDINATES
    }

    fn inputs(&self) -> &'static [&'static str] {
        &["ax", "ay"]
    }

    fn rhs(&self, state: &[f64], input: &[f64], out: &mut [f64]) {
        out[0] = state[2];
        out[1] = state[3];
        out[2] = input[0];
        out[3] = input[1];
    }

    /// `∂ẋ/∂vx = ∂ẏ/∂vy = 1`; the rest is zero.
    fn jacobian_bound(&self, _input: &[f64]) -> Vec<f64> {
        let mut l = vec![0.0; 16];
        l[2] = 1.0; // row x, column vx
        l[4 + 3] = 1.0; // row y, column vy
        l
    }

    /// The speed at a sample is within the velocity bounds; during one period it changes by
    /// at most `max |a| · τ`.
    fn position_speed_bound(
        &self,
        bounds: &[(f64, f64)],
        input_bounds: &[(f64, f64)],
        tau: f64,
    ) -> f64 {
        let biggest = |r: (f64, f64)| r.0.abs().max(r.1.abs());
        let speed = biggest(bounds[2]).max(biggest(bounds[3]));
        let accel = biggest(input_bounds[0]).max(biggest(input_bounds[1]));
        speed + accel * tau
    }
}
