//! The inspection limits as path constraints on a stage (ζ, σ), with exact first and second
//! derivatives: the distance to the path point ‖p − P(σ)‖² ≤ d², the ground speed
//! ‖R v‖² = ‖v‖² ≤ v_max² (R is a rotation), the heading ψ − ψ_path(s) within the band; and
//! the two rows that make σ the vehicle's projection on the path in the horizontal plane,
//! where the path's heading turns, so that the heading row judges the heading against the
//! path's at the projection, as every run's metrics judge it (subscript h: the x, y parts):
//!
//! - the horizontal lag (p − P(σ))_h·P′_h(σ) within ±[`LAG_TOLERANCE_M`] (the first-order
//!   condition of the horizontal distance), and
//! - (p − P(σ))_h·P̃″_h(σ) ≤ [`MAX_INSIDE`] (its second-order condition with a margin, on a
//!   level path ½ d²‖(p − P)_h‖²/dσ² = 1 − (p − P)_h·P″_h ≥ 1 − MAX_INSIDE: a strict minimum).
//!   P̃″ is the plan's [`RowCurvature::Bend`] ([`PathGeometry::bend`], P″'s C² interpolation
//!   between the knots): with P″ itself, whose derivative jumps at every knot, the row's
//!   Jacobian jumped there, and the plan's solves cycled with σ on a knot
//!   (docs/measurements/energy-optimal/bend). The heading point's denominator takes it too.
//!   EO-PF keeps [`RowCurvature::Spline`], P″ (with the bend its three attempts inside a sharp
//!   corner all ended in numerical errors, where with P″ the relaxed one solves).
//!   Without it a vehicle may cut a corner whose radius r is below the corridor's width by
//!   more than r, where its projection jumps around the corner and σ, which cannot jump, is
//!   left at a point of zero lag that is no projection.
//!
//! Horizontal, because the heading turns only where the path turns in the horizontal plane: at
//! the V of the preset's slopes (a 0.14 m vertical corner, the heading constant) 3-D rows
//! made the vehicle keep within 7 cm of the path's inside and EO-PF's solves failed there, and
//! a 3-D lag row alone lost the path there. On a turn that is also a slope the horizontal
//! projection and the 3-D one that the metrics use part by about the depth offset times the
//! slope, so the heading row takes the path's heading at one Newton step from σ towards the
//! 3-D projection (`CorridorPoint::heading_point`; with the path's heading at σ, the preset's
//! 0.43 m turn at the end of a slope, t ≈ 394 s, was up to 3° over the band in closed loop
//! and 5° in the plan of a trimmed vehicle; at its first-order point σ + (p − P(σ))·P′(σ),
//! 5.4° in the plan at 0.5 m/s). The distance row is safe whatever σ is: the distance at σ is
//! at least the distance at the projection. With the lag only penalised, σ was free to lag the
//! vehicle: at the preset's 0.26 m corners the plan turned on the spot while σ swept the
//! corner, 57° off the path's heading at its projection.

use trajectory::{Bend, PathGeometry, PathSample};

/// Rows of the corridor constraints, in this order.
pub const ROWS: usize = 5;
/// Row of ‖p − P(σ)‖².
pub const DISTANCE: usize = 0;
/// Row of ‖v‖².
pub const SPEED: usize = 1;
/// Row of ψ − ψ_path(s), s a Newton step from σ towards the 3-D projection.
pub const HEADING: usize = 2;
/// Row of the horizontal lag (p − P(σ))_h·P′_h(σ).
pub const LAG: usize = 3;
/// Row of (p − P(σ))_h·P̃″_h(σ) ([`PathGeometry::bend`]).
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

/// The curvature the corridor's rows hold in their values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RowCurvature {
    /// The path spline's own P″ (piecewise linear in σ; EO-PF).
    Spline,
    /// [`PathGeometry::bend`], C² in σ (the plan).
    Bend,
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
    /// The curvature in the rows' values at σ: P″ (its rate P‴) or the bend.
    pub bend: Bend,
}

impl CorridorPoint {
    /// The corridor at the stage vector `z`, its rows holding `curvature`.
    pub fn at(
        geometry: &PathGeometry,
        idx: StageIndex,
        z: &[f64],
        curvature: RowCurvature,
    ) -> CorridorPoint {
        let sigma = z[idx.sigma];
        let path = geometry.at(sigma);
        let offset = core::array::from_fn(|i| z[idx.zeta + i] - path.position[i]);
        let bend = match curvature {
            RowCurvature::Bend => geometry.bend(sigma),
            RowCurvature::Spline => Bend {
                value: path.curvature,
                rate: path.jerk,
                accel: [0.0; 3],
            },
        };
        CorridorPoint {
            sigma,
            path,
            offset,
            bend,
        }
    }

    /// The heading row's path point s(p, σ) by `rule`, with its gradient and Hessian over
    /// (p, σ). [`HeadingPointRule::Newton`]: s = σ + ℓ/D̃(D), one Newton step from σ towards
    /// the 3-D projection, with ℓ = (p − P(σ))_z P′_z(σ) the depth part of the lag (the
    /// horizontal part is the lag row's, zero within 1 mm) and D = P′·P′ − (p − P)·P̃″ (the
    /// lag's −∂/∂σ; P̃″ the rows' curvature, in the plan the bend, so that ∇D is continuous),
    /// kept from below by [`newton_denominator`] (at the V of the slopes the 3-D
    /// projection jumps and D < 0; the path's heading is constant there); on a level path s = σ.
    /// [`HeadingPointRule::FirstOrder`]: s = σ + (p − P(σ))·P′(σ) (D̃ = 1), which where a turn
    /// ends a slope (D ≈ 0.7) falls short by a third of the step: 3° of the path's heading at
    /// the preset's 0.43 m turn, 5.4° in the plan at 0.5 m/s. The full lag in the Newton step
    /// gives the same point but a row 1/D times steeper inside a level turn: the plan then
    /// stopped at its 500-iteration limit.
    fn heading_point(&self, rule: HeadingPointRule) -> HeadingPoint {
        let (e, t, c, j) = (
            &self.offset,
            &self.path.tangent,
            &self.path.curvature,
            &self.path.jerk,
        );
        // ℓ and D with their derivatives over w = (p, σ) (P⁗ = 0 on a cubic spline)
        let v = |a: &[f64; 3]| match rule {
            HeadingPointRule::Newton => [0.0, 0.0, a[2]],
            HeadingPointRule::FirstOrder => *a,
        };
        let (ev, tv, cv, jv) = (v(e), v(t), v(c), v(j));
        let lag = dot(&ev, &tv);
        let (l_s, l_ss) = lag_sigma_derivatives(&ev, &tv, &cv, &jv);
        let l1 = [tv[0], tv[1], tv[2], l_s];
        let mut l2 = [[0.0; 4]; 4];
        let (b, b1, b2) = (&self.bend.value, &self.bend.rate, &self.bend.accel);
        // D = P′·P′ − e·P̃″: ∂σ = 2 P′·P″ + P′·P̃″ − e·P̃″′
        let d_s = 2.0 * dot(t, c) + dot(t, b) - dot(e, b1);
        let d1 = [-b[0], -b[1], -b[2], d_s];
        let mut d2 = [[0.0; 4]; 4];
        for i in 0..3 {
            l2[i][3] = cv[i];
            l2[3][i] = cv[i];
            d2[i][3] = -b1[i];
            d2[3][i] = -b1[i];
        }
        l2[3][3] = l_ss;
        d2[3][3] = 2.0 * dot(c, c) + 2.0 * dot(t, j) + dot(c, b) + 2.0 * dot(t, b1) - dot(e, b2);
        let (q, q1, q2) = match rule {
            HeadingPointRule::Newton => newton_denominator(dot(t, t) - dot(e, b)),
            HeadingPointRule::FirstOrder => (1.0, 0.0, 0.0),
        };
        // D̃ over w by the chain rule
        let dt1: [f64; 4] = core::array::from_fn(|a| q1 * d1[a]);
        let dt2: [[f64; 4]; 4] =
            core::array::from_fn(|a| core::array::from_fn(|b| q2 * d1[a] * d1[b] + q1 * d2[a][b]));
        // s − σ = ℓ/D̃
        let grad: [f64; 4] = core::array::from_fn(|a| {
            l1[a] / q - lag * dt1[a] / (q * q) + if a == 3 { 1.0 } else { 0.0 }
        });
        let hess = core::array::from_fn(|a| {
            core::array::from_fn(|b| {
                l2[a][b] / q
                    - (l1[a] * dt1[b] + l1[b] * dt1[a]) / (q * q)
                    - lag * dt2[a][b] / (q * q)
                    + 2.0 * lag * dt1[a] * dt1[b] / (q * q * q)
            })
        });
        HeadingPoint {
            s: self.sigma + lag / q,
            grad,
            hess,
        }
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

    /// The horizontal parts of p − P, P′, P″ and P‴.
    fn horizontal(&self) -> [[f64; 3]; 4] {
        let path = &self.path;
        [
            horizontal(&self.offset),
            horizontal(&path.tangent),
            horizontal(&path.curvature),
            horizontal(&path.jerk),
        ]
    }

    /// The horizontal parts of P̃″ and its first two derivatives.
    fn horizontal_bend(&self) -> [[f64; 3]; 3] {
        let b = &self.bend;
        [
            horizontal(&b.value),
            horizontal(&b.rate),
            horizontal(&b.accel),
        ]
    }

    /// The [`ROWS`] rows g into `g`, and (if given) their Jacobian into `jac` (rows × nz,
    /// column-major, the other columns left as they are).
    pub fn constraints(
        &self,
        geometry: &PathGeometry,
        rule: HeadingPointRule,
        idx: StageIndex,
        z: &[f64],
        g: &mut [f64],
        jac: Option<(&mut [f64], usize)>,
    ) {
        let (speed2, dv) = speed_row(idx, z);
        g[DISTANCE] = self.distance2();
        g[SPEED] = speed2;
        let point = self.heading_point(rule);
        let heading = geometry.at(point.s);
        g[HEADING] = z[idx.zeta + 5] - heading.yaw;
        let [eh, th, ch, jh] = self.horizontal();
        let [bh, b1h, _] = self.horizontal_bend();
        g[LAG] = dot(&eh, &th);
        g[INSIDE] = dot(&eh, &bh);
        if let Some((jac, rows)) = jac {
            let (e, t) = (&self.offset, &self.path.tangent);
            let at = |row: usize, col: usize| col * rows + row;
            let yaw_rate = heading.yaw_rate;
            for i in 0..3 {
                jac[at(DISTANCE, idx.zeta + i)] = 2.0 * e[i];
                jac[at(SPEED, idx.zeta + 6 + i)] = dv[i];
                jac[at(HEADING, idx.zeta + i)] = -yaw_rate * point.grad[i];
                jac[at(LAG, idx.zeta + i)] = th[i];
                jac[at(INSIDE, idx.zeta + i)] = bh[i];
            }
            jac[at(DISTANCE, idx.sigma)] = -2.0 * dot(e, t);
            jac[at(HEADING, idx.zeta + 5)] = 1.0;
            jac[at(HEADING, idx.sigma)] = -yaw_rate * point.grad[3];
            jac[at(LAG, idx.sigma)] = lag_sigma_derivatives(&eh, &th, &ch, &jh).0;
            jac[at(INSIDE, idx.sigma)] = -dot(&th, &bh) + dot(&eh, &b1h);
        }
    }

    /// Add Σ m_i ∇²g_i to the stage Hessian `hess` (nz × nz, column-major).
    pub fn add_hessian(
        &self,
        geometry: &PathGeometry,
        rule: HeadingPointRule,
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
        }
        add_speed_hessian(idx, m[SPEED], hess, nz);
        hess[at(s, s)] += m[DISTANCE] * (2.0 * dot(t, t) - 2.0 * dot(e, c));
        // ψ − ψ_path(s(p, σ)): −ψ″(s) ∇s ∇sᵀ − ψ′(s) ∇²s
        let point = self.heading_point(rule);
        let heading = geometry.at(point.s);
        let (y1, y2) = (heading.yaw_rate, heading.yaw_curvature);
        let var = |a: usize| if a < 3 { idx.zeta + a } else { s };
        for a in 0..4 {
            for b in 0..4 {
                hess[at(var(a), var(b))] -=
                    m[HEADING] * (y2 * point.grad[a] * point.grad[b] + y1 * point.hess[a][b]);
            }
        }
        // horizontal lag e_h·P′_h: pσ = P″_h, σσ = −3 P′_h·P″_h + e_h·P‴_h (P⁗ = 0 on a cubic
        // spline); e_h·P̃″_h: pσ = P̃″′_h, σσ = −P″_h·P̃″_h − 2 P′_h·P̃″′_h + e_h·P̃″″_h
        let [eh, th, ch, jh] = self.horizontal();
        let [bh, b1h, b2h] = self.horizontal_bend();
        for i in 0..3 {
            let p = idx.zeta + i;
            let cross = m[LAG] * ch[i] + m[INSIDE] * b1h[i];
            hess[at(p, s)] += cross;
            hess[at(s, p)] += cross;
        }
        hess[at(s, s)] += m[LAG] * lag_sigma_derivatives(&eh, &th, &ch, &jh).1;
        hess[at(s, s)] -= m[INSIDE] * (dot(&ch, &bh) + 2.0 * dot(&th, &b1h) - dot(&eh, &b2h));
    }
}

/// Where the heading row takes the path's heading.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HeadingPointRule {
    /// A Newton step from σ towards the 3-D projection (the plan: judged at the projection).
    Newton,
    /// σ + (p − P(σ))·P′(σ), the projection to first order (EO-PF).
    FirstOrder,
}

/// The heading row's path point: s, ∇s and ∇²s over (p, σ).
struct HeadingPoint {
    s: f64,
    grad: [f64; 4],
    hess: [[f64; 4]; 4],
}

/// The smallest denominator of the heading row's Newton step.
const MIN_DENOMINATOR: f64 = 0.3;
/// How far above D the floor's smoothing reaches.
const DENOMINATOR_SMOOTHING: f64 = 0.05;

/// D̃(D) = D₀ + ½((D − D₀) + √((D − D₀)² + δ²)) and its first two derivatives: a smooth
/// max(D, D₀), D₀ = [`MIN_DENOMINATOR`], within 0.4 % of D above D = 0.6 (δ =
/// [`DENOMINATOR_SMOOTHING`]), so the step is at most |ℓ|/D₀.
fn newton_denominator(d: f64) -> (f64, f64, f64) {
    let x = d - MIN_DENOMINATOR;
    let r = (x * x + DENOMINATOR_SMOOTHING * DENOMINATOR_SMOOTHING).sqrt();
    (
        MIN_DENOMINATOR + 0.5 * (x + r),
        0.5 * (1.0 + x / r),
        0.5 * DENOMINATOR_SMOOTHING * DENOMINATOR_SMOOTHING / (r * r * r),
    )
}

/// The x, y parts of a vector (z zeroed).
fn horizontal(v: &[f64; 3]) -> [f64; 3] {
    [v[0], v[1], 0.0]
}

/// d/dσ and d²/dσ² of e·P′ with e = p − P(σ), from e, P′, P″, P‴ (all three components, or
/// the horizontal ones): −P′·P′ + e·P″ and −3 P′·P″ + e·P‴ (P⁗ = 0 on a cubic spline).
fn lag_sigma_derivatives(e: &[f64; 3], t: &[f64; 3], c: &[f64; 3], j: &[f64; 3]) -> (f64, f64) {
    (-dot(t, t) + dot(e, c), -3.0 * dot(t, c) + dot(e, j))
}

/// The speed row ‖v‖² (v the body-frame linear velocity over ground in z) and its gradient over
/// v (columns `idx.zeta + 6 ..= idx.zeta + 8`).
pub fn speed_row(idx: StageIndex, z: &[f64]) -> (f64, [f64; 3]) {
    let v = [z[idx.zeta + 6], z[idx.zeta + 7], z[idx.zeta + 8]];
    (dot(&v, &v), v.map(|c| 2.0 * c))
}

/// Add m ∇²‖v‖² = 2m I on v's columns to the stage Hessian `hess` (nz × nz, column-major).
pub fn add_speed_hessian(idx: StageIndex, m: f64, hess: &mut [f64], nz: usize) {
    for i in 0..3 {
        let q = idx.zeta + 6 + i;
        hess[q * nz + q] += 2.0 * m;
    }
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
