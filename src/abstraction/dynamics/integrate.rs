//! Fixed-step fourth-order Runge–Kutta under a constant input (sample and hold), the
//! paper's 0.001 s forward integration.

use super::Model;

/// The paper's integration step, seconds.
pub const STEP: f64 = 0.001;

/// `ξ(τ)` from `state` under the constant `input`, in steps of at most `step`.
pub fn flow(model: &dyn Model, state: &[f64], input: &[f64], tau: f64, step: f64) -> Vec<f64> {
    let mut x = state.to_vec();
    flow_with(model, &mut x, input, tau, step, |_, _| {});
    x
}

/// Integrates `state` in place over `tau`, calling `each(t, state)` after every step (for
/// simulation checks between samples).
pub fn flow_with(
    model: &dyn Model,
    state: &mut [f64],
    input: &[f64],
    tau: f64,
    step: f64,
    mut each: impl FnMut(f64, &[f64]),
) {
    let n = state.len();
    let steps = (tau / step).ceil().max(1.0) as usize;
    let h = tau / steps as f64;
    let (mut k1, mut k2, mut k3, mut k4, mut tmp) = (
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
        vec![0.0; n],
    );
    for s in 0..steps {
        model.rhs(state, input, &mut k1);
        for i in 0..n {
            tmp[i] = state[i] + h / 2.0 * k1[i];
        }
        model.rhs(&tmp, input, &mut k2);
        for i in 0..n {
            tmp[i] = state[i] + h / 2.0 * k2[i];
        }
        model.rhs(&tmp, input, &mut k3);
        for i in 0..n {
            tmp[i] = state[i] + h * k3[i];
        }
        model.rhs(&tmp, input, &mut k4);
        for i in 0..n {
            state[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        each((s + 1) as f64 * h, state);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::abstraction::dynamics::{DoubleIntegrator, Unicycle};

    #[test]
    fn unicycle_matches_its_closed_form() {
        let (v, w, tau) = (0.4, 0.6, 0.35);
        let theta = 0.3;
        let end = flow(&Unicycle, &[1.0, 2.0, theta], &[v, w], tau, STEP);
        let x = 1.0 + v / w * ((theta + w * tau).sin() - theta.sin());
        let y = 2.0 - v / w * ((theta + w * tau).cos() - theta.cos());
        assert!((end[0] - x).abs() < 1e-9, "{} vs {x}", end[0]);
        assert!((end[1] - y).abs() < 1e-9, "{} vs {y}", end[1]);
        assert!((end[2] - (theta + w * tau)).abs() < 1e-12);
    }

    #[test]
    fn double_integrator_matches_its_closed_form() {
        let end = flow(
            &DoubleIntegrator,
            &[0.0, 1.0, 0.2, -0.1],
            &[0.5, 1.0],
            0.4,
            STEP,
        );
        let expect = [
            0.2 * 0.4 + 0.25 * 0.16,
            1.0 - 0.1 * 0.4 + 0.5 * 0.16,
            0.2 + 0.5 * 0.4,
            -0.1 + 0.4,
        ];
        for (a, b) in end.iter().zip(expect) {
            assert!((a - b).abs() < 1e-12, "{end:?}");
        }
    }
}
