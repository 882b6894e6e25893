//! The path NLP's regularisation: w_l lag² + w_c ‖e_⊥‖² + w_ψ (ψ − ψ_path)², with its gradient
//! and a Gauss–Newton Hessian, over the columns of z_k it depends on (x, y, z, ψ, σ).

use super::path_nlp::SIGMA;
use super::CorridorPoint;

/// The regularisation's weights, per second (W per unit²).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Regularisation {
    /// Along-track lag (W/m²).
    pub lag: f64,
    /// Cross-track offset (W/m²).
    pub cross: f64,
    /// Heading error (W/rad²).
    pub heading: f64,
}

/// The columns of z_k the regularisation depends on: x, y, z, ψ, σ.
pub(crate) const REG_COLS: [usize; 5] = [0, 1, 2, 5, SIGMA];

impl Regularisation {
    /// Value, gradient over [`REG_COLS`] and a Gauss–Newton Hessian (PSD) of
    /// w_l lag² + w_c ‖e_⊥‖² + w_ψ (ψ − ψ_path)² at `c`.
    pub(crate) fn eval(
        &self,
        c: &CorridorPoint,
        heading_error: f64,
    ) -> (f64, [f64; 5], [[f64; 5]; 5]) {
        let t = &c.path.tangent;
        let lag = c.lag();
        let (dl_dp, dl_ds) = c.lag_gradient();
        let cross = c.cross();
        let tt = t[0] * t[0] + t[1] * t[1] + t[2] * t[2];
        let cross2 = cross.iter().map(|v| v * v).sum::<f64>();
        let mut value = self.lag * lag * lag + self.cross * cross2;
        let mut grad = [0.0; 5];
        let mut hess = [[0.0; 5]; 5];
        let dl = [dl_dp[0], dl_dp[1], dl_dp[2], 0.0, dl_ds];
        for a in 0..5 {
            grad[a] += 2.0 * self.lag * lag * dl[a];
            for b in 0..5 {
                hess[a][b] += 2.0 * self.lag * dl[a] * dl[b];
            }
        }
        let ec: f64 = (0..3).map(|i| c.offset[i] * c.path.curvature[i]).sum();
        for i in 0..3 {
            grad[i] += 2.0 * self.cross * cross[i];
            for j in 0..3 {
                let proj = if i == j { 1.0 } else { 0.0 } - t[i] * t[j] / tt.max(1e-12);
                hess[i][j] += 2.0 * self.cross * proj;
            }
        }
        grad[4] += -2.0 * self.cross * lag * (1.0 - tt + ec);
        let dh = [0.0, 0.0, 0.0, 1.0, -c.path.yaw_rate];
        value += self.heading * heading_error * heading_error;
        for a in 0..5 {
            grad[a] += 2.0 * self.heading * heading_error * dh[a];
            for b in 0..5 {
                hess[a][b] += 2.0 * self.heading * dh[a] * dh[b];
            }
        }
        (value, grad, hess)
    }
}
