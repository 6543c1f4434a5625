//! Growth bounds: how far a trajectory from anywhere in a cell can end up from the trajectory
//! of the cell's centre (eq. (fc), `|ξ_x(t) − ξ_x'(t)| ≤ β(|x − x'|, t)`).
//!
//! The paper's scalar bound is `β(r, t) = r e^{Lt}` with `L` the Lipschitz constant. The
//! componentwise bound `r(t) = e^{L t} r(0)`, the solution of `ṙ = L r` with `L` the
//! Jacobian bound of [`super::Model::jacobian_bound`] (off-diagonal entries non-negative), is
//! never larger (tested below) and is much tighter when coordinates are decoupled: the
//! unicycle's heading error grows its position error linearly, not exponentially.

use nalgebra::{DMatrix, DVector};

/// The componentwise growth bound `e^{L τ} r0`. `l` is row-major `n × n`.
pub fn componentwise(l: &[f64], r0: &[f64], tau: f64) -> Vec<f64> {
    let n = r0.len();
    let m = DMatrix::from_row_slice(n, n, l) * tau;
    let r = m.exp() * DVector::from_column_slice(r0);
    r.iter().copied().collect()
}

/// The scalar bound `β(r, τ) = r e^{L τ}` for every coordinate, with `r = max r0` and `L`
/// the infinity-norm Lipschitz constant implied by `l` (its largest absolute row sum).
pub fn scalar(l: &[f64], r0: &[f64], tau: f64) -> Vec<f64> {
    let n = r0.len();
    let lipschitz = (0..n)
        .map(|i| (0..n).map(|j| l[i * n + j].abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let r = r0.iter().copied().fold(0.0, f64::max);
    vec![r * (lipschitz * tau).exp(); n]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::abstraction::dynamics::integrate::{STEP, flow};
    use crate::abstraction::dynamics::{DoubleIntegrator, Model, Unicycle};

    #[test]
    fn componentwise_is_never_looser_than_scalar() {
        let models: [(&dyn Model, Vec<f64>, Vec<f64>); 2] = [
            (&Unicycle, vec![0.6, 1.0], vec![0.075, 0.075, 0.075]),
            (
                &DoubleIntegrator,
                vec![1.0, -1.0],
                vec![0.1, 0.1, 0.05, 0.05],
            ),
        ];
        for (model, input, r0) in models {
            let l = model.jacobian_bound(&input);
            for tau in [0.1, 0.35, 1.0] {
                let c = componentwise(&l, &r0, tau);
                let s = scalar(&l, &r0, tau);
                for (a, b) in c.iter().zip(&s) {
                    assert!(a <= &(b + 1e-12), "{}: {c:?} vs {s:?}", model.name());
                }
                assert!(c.iter().zip(&s).any(|(a, b)| a < b), "{}", model.name());
            }
        }
    }

    #[test]
    fn unicycle_bound_is_linear_in_tau() {
        let r = componentwise(&Unicycle.jacobian_bound(&[0.6, 0.0]), &[0.1, 0.1, 0.1], 0.5);
        assert!((r[0] - (0.1 + 0.6 * 0.5 * 0.1)).abs() < 1e-12, "{r:?}");
        assert!((r[2] - 0.1).abs() < 1e-12);
    }

    /// Trajectories from the corners and edges of a cell stay inside the bound around the
    /// centre's trajectory (the property the abstraction depends on).
    #[test]
    fn sampled_trajectories_stay_inside_the_bound() {
        let r0 = [0.075, 0.075, 0.075];
        let centre = [1.0, 1.0, 0.7];
        for input in [[0.6, 1.0], [0.2, -1.0], [0.4, 0.0]] {
            let bound = componentwise(&Unicycle.jacobian_bound(&input), &r0, 0.35);
            let mid = flow(&Unicycle, &centre, &input, 0.35, STEP);
            for k in 0..27 {
                let offset = [
                    (k % 3) as f64 - 1.0,
                    (k / 3 % 3) as f64 - 1.0,
                    (k / 9) as f64 - 1.0,
                ];
                let start: Vec<f64> = (0..3).map(|i| centre[i] + offset[i] * r0[i]).collect();
                let end = flow(&Unicycle, &start, &input, 0.35, STEP);
                for i in 0..3 {
                    assert!(
                        (end[i] - mid[i]).abs() <= bound[i] + 1e-9,
                        "{input:?} {k} {i}"
                    );
                }
            }
        }
    }
}
