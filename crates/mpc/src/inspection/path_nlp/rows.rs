//! The path NLP's inequality rows at each stage: the corridor's ([`corridor::ROWS`]: distance,
//! speed, heading, and the two that hold σ to the vehicle's projection) from the first
//! corridor stage on; before it, from the first speed stage, the speed over ground alone
//! (‖v‖² ≤ v_max², v the body-frame linear velocity over ground: the corridor's
//! [`corridor::SPEED`] row), none before that.

use super::{PathNlp, IDX};
use crate::inspection::{corridor, CorridorPoint};

impl PathNlp {
    fn has_corridor(&self, k: usize) -> bool {
        k >= self.first_corridor
    }

    /// Whether stage k has the speed row alone.
    fn speed_only(&self, k: usize) -> bool {
        k >= self.first_speed && !self.has_corridor(k)
    }

    /// The rows at stage k.
    pub(super) fn row_count(&self, k: usize) -> usize {
        if self.has_corridor(k) {
            corridor::ROWS
        } else if self.speed_only(k) {
            1
        } else {
            0
        }
    }

    /// Their bounds.
    pub(super) fn row_bounds(&self, k: usize, lower: &mut [f64], upper: &mut [f64]) {
        let v = self.limits.max_ground_speed_mps;
        if self.speed_only(k) {
            lower[0] = f64::NEG_INFINITY;
            upper[0] = v * v;
            return;
        }
        let d = self.limits.cross_track_m;
        let band = self.heading_band;
        lower[corridor::DISTANCE] = f64::NEG_INFINITY;
        upper[corridor::DISTANCE] = d * d;
        lower[corridor::SPEED] = f64::NEG_INFINITY;
        upper[corridor::SPEED] = v * v;
        lower[corridor::HEADING] = -band;
        upper[corridor::HEADING] = band;
        let (lag, inside) = self.projection_rows.tolerances();
        lower[corridor::LAG] = -lag;
        upper[corridor::LAG] = lag;
        lower[corridor::INSIDE] = f64::NEG_INFINITY;
        upper[corridor::INSIDE] = inside;
    }

    /// Their values at stage k, and their Jacobian (column-major, `g.len()` rows) if asked.
    pub(super) fn rows(
        &self,
        k: usize,
        x: &[f64],
        u: &[f64],
        g: &mut [f64],
        jac: Option<&mut [f64]>,
    ) {
        if self.speed_only(k) {
            let (speed2, dv) = corridor::speed_row(IDX, x);
            g[0] = speed2;
            if let Some(j) = jac {
                j[..x.len() + u.len()].iter_mut().for_each(|c| *c = 0.0);
                j[IDX.zeta + 6..IDX.zeta + 9].copy_from_slice(&dv);
            }
            return;
        }
        if !self.has_corridor(k) {
            return;
        }
        let z = Self::stage_vector(x, u);
        let nz = x.len() + u.len();
        let rows = g.len();
        let c = CorridorPoint::at(&self.geometry, IDX, &z, self.row_curvature);
        let mut jac = jac;
        if let Some(j) = jac.as_deref_mut() {
            j[..rows * nz].iter_mut().for_each(|v| *v = 0.0);
        }
        c.constraints(
            &self.geometry,
            self.heading_rule(),
            IDX,
            &z,
            g,
            jac.map(|j| (j, rows)),
        );
    }

    /// Add Σ mᵢ ∇²gᵢ at stage k to its nz × nz block.
    pub(super) fn add_rows_hessian(
        &self,
        k: usize,
        x: &[f64],
        u: &[f64],
        m: &[f64],
        hess: &mut [f64],
    ) {
        if self.speed_only(k) {
            corridor::add_speed_hessian(IDX, m[0], hess, x.len() + u.len());
            return;
        }
        if !self.has_corridor(k) {
            return;
        }
        let z = Self::stage_vector(x, u);
        let nz = x.len() + u.len();
        CorridorPoint::at(&self.geometry, IDX, &z, self.row_curvature).add_hessian(
            &self.geometry,
            self.heading_rule(),
            IDX,
            &m[..corridor::ROWS],
            hess,
            nz,
        );
    }
}
