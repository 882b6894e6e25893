//! The inspection limits as path constraints on a stage (ζ, σ), with exact first and second
//! derivatives: the distance to the path point ‖p − P(σ)‖² ≤ d², the ground speed
//! ‖R v‖² = ‖v‖² ≤ v_max² (R is a rotation), the heading ψ − ψ_path(s) within the band; and
//! the two rows that make σ the vehicle's projection on the path in the horizontal plane,
//! where the path's heading turns, so that the heading row judges the heading against the
//! path's at the projection, as every run's metrics judge it (subscript h: the x, y parts):
//!
//! - the horizontal lag (p − P(σ))_h·P′_h(σ) within ±[`LAG_TOLERANCE_M`] (the first-order
//!   condition of the horizontal distance), and
//! - (p − P(σ))_h·P″_h(σ) ≤ [`MAX_INSIDE`] (its second-order condition with a margin, on a
//!   level path ½ d²‖(p − P)_h‖²/dσ² = 1 − (p − P)_h·P″_h ≥ 1 − MAX_INSIDE: a strict minimum).
//!   Without it a vehicle may cut a corner whose radius r is below the corridor's width by
//!   more than r, where its projection jumps around the corner and σ, which cannot jump, is
//!   left at a point of zero lag that is no projection.
//!
//! Horizontal, because the heading turns only where the path turns in the horizontal plane: at
//! the V of the preset's slopes (a 0.14 m vertical corner, the heading constant) 3-D rows
//! made the vehicle keep within 7 cm of the path's inside and EO-PF's solves failed there, and
//! a 3-D lag row alone lost the path there. On a turn that is also a slope the horizontal
//! projection and the 3-D one that the metrics use part by about the depth offset times the
//! slope, so the heading row takes the path's heading at s = σ + (p − P(σ))·P′(σ), the 3-D
//! projection to first order (with the path's heading at σ, the preset's 0.43 m turn at the end
//! of a slope, t ≈ 394 s, was up to 3° over the band in closed loop and 5° in the plan of a
//! trimmed vehicle). The distance row is safe whatever σ is: the distance at σ is at least the
//! distance at the projection. With the lag only penalised, σ was free to lag the vehicle: at
//! the preset's 0.26 m corners the plan turned on the spot while σ swept the corner, 57° off
//! the path's heading at its projection.

use trajectory::{PathGeometry, PathSample};

/// Rows of the corridor constraints, in this order.
pub const ROWS: usize = 5;
/// Row of ‖p − P(σ)‖².
pub const DISTANCE: usize = 0;
/// Row of ‖v‖².
pub const SPEED: usize = 1;
/// Row of ψ − ψ_path(s), s = σ + (p − P(σ))·P′(σ).
pub const HEADING: usize = 2;
/// Row of the horizontal lag (p − P(σ))_h·P′_h(σ).
pub const LAG: usize = 3;
/// Row of (p − P(σ))_h·P″_h(σ).
pub const INSIDE: usize = 4;

/// How far σ may be from the vehicle's projection along the path (m): at the preset's sharpest
/// corners (ψ′ = 3.8 rad/m) 1 mm of σ moves the path's heading by 0.2°. Narrower costs the
/// interior-point solver iterations (it crawls along a boundary that close to an equality),
/// wider costs the heading band its margin ([`super::heading::enforced_heading_band`]).
pub const LAG_TOLERANCE_M: f64 = 0.001;
/// The largest (p − P(σ))_h·P″_h(σ): inside a level turn of radius r the vehicle keeps
/// within r/2 of the path, where its projection is a strict local minimum of the distance and
/// moves at most twice as fast as the vehicle.
pub const MAX_INSIDE: f64 = 0.5;

/// Which of the rows that hold σ to the vehicle's projection bind (the others get infinite
/// bounds: the problem's structure stays).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProjectionRows {
    /// The lag and the inside-of-a-turn rows (the default).
    Both,
    /// The lag row only: σ a stationary point of the distance, not necessarily a minimum.
    LagOnly,
    /// Neither: σ free, its lag only penalised.
    Neither,
}

impl ProjectionRows {
    /// The lag row's tolerance (m) and the inside-of-a-turn row's upper bound: infinite for a
    /// row that does not bind.
    pub fn tolerances(self) -> (f64, f64) {
        match self {
            ProjectionRows::Both => (LAG_TOLERANCE_M, MAX_INSIDE),
            ProjectionRows::LagOnly => (LAG_TOLERANCE_M, f64::INFINITY),
            ProjectionRows::Neither => (f64::INFINITY, f64::INFINITY),
        }
    }
}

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
    /// σ.
    pub sigma: f64,
    /// The path at σ.
    pub path: PathSample,
    /// p − P(σ).
    pub offset: [f64; 3],
}

impl CorridorPoint {
    /// The corridor at the stage vector `z`.
    pub fn at(geometry: &PathGeometry, idx: StageIndex, z: &[f64]) -> CorridorPoint {
        let sigma = z[idx.sigma];
        let path = geometry.at(sigma);
        let offset = core::array::from_fn(|i| z[idx.zeta + i] - path.position[i]);
        CorridorPoint {
            sigma,
            path,
            offset,
        }
    }

    /// The path at the heading row's point s = σ + (p − P(σ))·P′(σ), the 3-D projection to
    /// first order (σ has zero horizontal lag, so s − σ is about the depth offset times the
    /// slope): the row judges the heading against the path's there, where the runs' metrics
    /// judge it. Only the rows need it, so it is not part of the point.
    fn heading_sample(&self, geometry: &PathGeometry) -> PathSample {
        geometry.at(self.sigma + self.lag())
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
        let path = &self.path;
        let (d1, _) =
            lag_sigma_derivatives(&self.offset, &path.tangent, &path.curvature, &path.jerk);
        (path.tangent, d1)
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

    /// ∂s/∂p (= P′) and ∂s/∂σ (= 1 − P′·P′ + (p − P)·P″) of the heading row's path point
    /// s = σ + (p − P(σ))·P′(σ).
    fn heading_point_gradient(&self) -> ([f64; 3], f64) {
        let (dp, dsigma) = self.lag_gradient();
        (dp, 1.0 + dsigma)
    }

    /// The horizontal parts of p − P, P′, P″ and P‴.
    fn horizontal(&self) -> [[f64; 3]; 4] {
        let h = |v: &[f64; 3]| [v[0], v[1], 0.0];
        let path = &self.path;
        [
            h(&self.offset),
            h(&path.tangent),
            h(&path.curvature),
            h(&path.jerk),
        ]
    }

    /// The [`ROWS`] rows g into `g`, and (if given) their Jacobian into `jac` (rows × nz,
    /// column-major, the other columns left as they are).
    pub fn constraints(
        &self,
        geometry: &PathGeometry,
        idx: StageIndex,
        z: &[f64],
        g: &mut [f64],
        jac: Option<(&mut [f64], usize)>,
    ) {
        let v = [z[idx.zeta + 6], z[idx.zeta + 7], z[idx.zeta + 8]];
        g[DISTANCE] = self.distance2();
        g[SPEED] = dot(&v, &v);
        let heading = self.heading_sample(geometry);
        g[HEADING] = z[idx.zeta + 5] - heading.yaw;
        let [eh, th, ch, jh] = self.horizontal();
        g[LAG] = dot(&eh, &th);
        g[INSIDE] = dot(&eh, &ch);
        if let Some((jac, rows)) = jac {
            let (e, t) = (&self.offset, &self.path.tangent);
            let at = |row: usize, col: usize| col * rows + row;
            let (ds_dp, ds_dsigma) = self.heading_point_gradient();
            let yaw_rate = heading.yaw_rate;
            for i in 0..3 {
                jac[at(DISTANCE, idx.zeta + i)] = 2.0 * e[i];
                jac[at(SPEED, idx.zeta + 6 + i)] = 2.0 * v[i];
                jac[at(HEADING, idx.zeta + i)] = -yaw_rate * ds_dp[i];
                jac[at(LAG, idx.zeta + i)] = th[i];
                jac[at(INSIDE, idx.zeta + i)] = ch[i];
            }
            jac[at(DISTANCE, idx.sigma)] = -2.0 * dot(e, t);
            jac[at(HEADING, idx.zeta + 5)] = 1.0;
            jac[at(HEADING, idx.sigma)] = -yaw_rate * ds_dsigma;
            jac[at(LAG, idx.sigma)] = lag_sigma_derivatives(&eh, &th, &ch, &jh).0;
            jac[at(INSIDE, idx.sigma)] = -dot(&th, &ch) + dot(&eh, &jh);
        }
    }

    /// Add Σ m_i ∇²g_i to the stage Hessian `hess` (nz × nz, column-major).
    pub fn add_hessian(
        &self,
        geometry: &PathGeometry,
        idx: StageIndex,
        m: &[f64],
        hess: &mut [f64],
        nz: usize,
    ) {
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
        // ψ − ψ_path(s(p, σ)): −ψ″(s) ∇s ∇sᵀ − ψ′(s) ∇²s, with s = σ + e·P′: ∇²s has
        // pσ = P″ and σσ = −3 P′·P″ + e·P‴ (pp = 0)
        let (ds_dp, ds_dsigma) = self.heading_point_gradient();
        let heading = self.heading_sample(geometry);
        let (y1, y2) = (heading.yaw_rate, heading.yaw_curvature);
        let grad = [ds_dp[0], ds_dp[1], ds_dp[2], ds_dsigma];
        let var = |a: usize| if a < 3 { idx.zeta + a } else { s };
        for a in 0..4 {
            for b in 0..4 {
                hess[at(var(a), var(b))] -= m[HEADING] * y2 * grad[a] * grad[b];
            }
        }
        for i in 0..3 {
            let p = idx.zeta + i;
            hess[at(p, s)] -= m[HEADING] * y1 * c[i];
            hess[at(s, p)] -= m[HEADING] * y1 * c[i];
        }
        hess[at(s, s)] -= m[HEADING] * y1 * lag_sigma_derivatives(e, t, c, &self.path.jerk).1;
        // horizontal lag e_h·P′_h: pσ = P″_h, σσ = −3 P′_h·P″_h + e_h·P‴_h (P⁗ = 0 on a cubic
        // spline); e_h·P″_h: pσ = P‴_h, σσ = −‖P″_h‖² − 2 P′_h·P‴_h
        let [eh, th, ch, jh] = self.horizontal();
        for i in 0..3 {
            let p = idx.zeta + i;
            let cross = m[LAG] * ch[i] + m[INSIDE] * jh[i];
            hess[at(p, s)] += cross;
            hess[at(s, p)] += cross;
        }
        hess[at(s, s)] += m[LAG] * lag_sigma_derivatives(&eh, &th, &ch, &jh).1;
        hess[at(s, s)] -= m[INSIDE] * (dot(&ch, &ch) + 2.0 * dot(&th, &jh));
    }
}

/// d/dσ and d²/dσ² of e·P′ with e = p − P(σ), from e, P′, P″, P‴ (all three components, or
/// the horizontal ones): −P′·P′ + e·P″ and −3 P′·P″ + e·P‴ (P⁗ = 0 on a cubic spline).
fn lag_sigma_derivatives(e: &[f64; 3], t: &[f64; 3], c: &[f64; 3], j: &[f64; 3]) -> (f64, f64) {
    (-dot(t, t) + dot(e, c), -3.0 * dot(t, c) + dot(e, j))
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
