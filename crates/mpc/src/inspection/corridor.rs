//! The inspection limits as path constraints on a stage (ζ, σ), with exact first and second
//! derivatives: the distance to the path point ‖p − P(σ)‖² ≤ d², the ground speed
//! ‖R v‖² = ‖v‖² ≤ v_max² (R is a rotation), the heading ψ − ψ_path(σ) within the band; and
//! the along-track lag (p − P(σ))·P′(σ), which a cost may penalise so that σ stays the
//! vehicle's own progress (its projection on the path).

use trajectory::{PathGeometry, PathSample};

/// Rows of the corridor constraints, in this order.
pub const ROWS: usize = 3;
/// Row of ‖p − P(σ)‖².
pub const DISTANCE: usize = 0;
/// Row of ‖v‖².
pub const SPEED: usize = 1;
/// Row of ψ − ψ_path(σ).
pub const HEADING: usize = 2;

/// Where a stage keeps ζ and σ.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StageIndex {
    /// Offset of ζ (12 entries) in z_k.
    pub zeta: usize,
    /// Offset of σ in z_k.
    pub sigma: usize,
}

/// The corridor of one stage, evaluated at its σ.
#[derive(Clone, Copy, Debug)]
pub struct CorridorPoint {
    /// The path at σ.
    pub path: PathSample,
    /// p − P(σ).
    pub offset: [f64; 3],
}

impl CorridorPoint {
    /// The corridor at the stage vector `z`.
    pub fn at(geometry: &PathGeometry, idx: StageIndex, z: &[f64]) -> CorridorPoint {
        let path = geometry.at(z[idx.sigma]);
        let offset = core::array::from_fn(|i| z[idx.zeta + i] - path.position[i]);
        CorridorPoint { path, offset }
    }

    /// ‖p − P(σ)‖².
    pub fn distance2(&self) -> f64 {
        dot(&self.offset, &self.offset)
    }

    /// (p − P(σ))·P′(σ), the along-track lag (m).
    pub fn lag(&self) -> f64 {
        dot(&self.offset, &self.path.tangent)
    }

    /// ∂lag/∂p (= P′) and ∂lag/∂σ (= −P′·P′ + (p − P)·P″).
    pub fn lag_gradient(&self) -> ([f64; 3], f64) {
        let t = &self.path.tangent;
        (*t, -dot(t, t) + dot(&self.offset, &self.path.curvature))
    }

    /// The cross-track offset (I − P′P′ᵀ)(p − P(σ)) (P′ of unit length).
    pub fn cross(&self) -> [f64; 3] {
        let lag = self.lag();
        core::array::from_fn(|i| self.offset[i] - lag * self.path.tangent[i])
    }

    /// The heading error ψ − ψ_path(σ) at the stage vector `z`.
    pub fn heading_error(&self, idx: StageIndex, z: &[f64]) -> f64 {
        z[idx.zeta + 5] - self.path.yaw
    }

    /// The three rows g into `g`, and (if given) their Jacobian into `jac` (rows × nz,
    /// column-major, the other columns left as they are).
    pub fn constraints(
        &self,
        idx: StageIndex,
        z: &[f64],
        g: &mut [f64],
        jac: Option<(&mut [f64], usize)>,
    ) {
        let v = [z[idx.zeta + 6], z[idx.zeta + 7], z[idx.zeta + 8]];
        g[DISTANCE] = self.distance2();
        g[SPEED] = dot(&v, &v);
        g[HEADING] = z[idx.zeta + 5] - self.path.yaw;
        if let Some((jac, rows)) = jac {
            let e = &self.offset;
            let t = &self.path.tangent;
            let at = |row: usize, col: usize| col * rows + row;
            for i in 0..3 {
                jac[at(DISTANCE, idx.zeta + i)] = 2.0 * e[i];
                jac[at(SPEED, idx.zeta + 6 + i)] = 2.0 * v[i];
            }
            jac[at(DISTANCE, idx.sigma)] = -2.0 * dot(e, t);
            jac[at(HEADING, idx.zeta + 5)] = 1.0;
            jac[at(HEADING, idx.sigma)] = -self.path.yaw_rate;
        }
    }

    /// Add Σ m_i ∇²g_i to the stage Hessian `hess` (nz × nz, column-major).
    pub fn add_hessian(&self, idx: StageIndex, m: &[f64], hess: &mut [f64], nz: usize) {
        let at = |r: usize, c: usize| c * nz + r;
        let (e, t, c) = (&self.offset, &self.path.tangent, &self.path.curvature);
        let s = idx.sigma;
        // ‖p − P‖²: pp = 2I, pσ = −2P′, σσ = 2P′·P′ − 2(p − P)·P″
        for i in 0..3 {
            let p = idx.zeta + i;
            hess[at(p, p)] += 2.0 * m[DISTANCE];
            hess[at(p, s)] -= 2.0 * m[DISTANCE] * t[i];
            hess[at(s, p)] -= 2.0 * m[DISTANCE] * t[i];
            // ‖v‖²: vv = 2I
            let q = idx.zeta + 6 + i;
            hess[at(q, q)] += 2.0 * m[SPEED];
        }
        hess[at(s, s)] += m[DISTANCE] * (2.0 * dot(t, t) - 2.0 * dot(e, c));
        // ψ − ψ_path(σ): σσ = −ψ″
        hess[at(s, s)] -= m[HEADING] * self.path.yaw_curvature;
    }
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
