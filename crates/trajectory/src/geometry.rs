//! The path by arc length, for path following and planning: the position P(σ) and the
//! heading ψ(σ) as C² natural cubic splines on a uniform grid of σ, with their first and
//! second derivatives. Built from a reference sampled densely along the path (cumulative
//! chord length stands for σ), so any source of a timed reference gives one.

use crate::reference_trajectory::Trajectory;

/// Spacing of the spline knots along the path (m).
pub const KNOT_SPACING_M: f64 = 0.05;
/// Time step of the dense sampling of a trajectory (s).
const SAMPLE_DT_S: f64 = 0.01;

/// A natural cubic spline on knots σ_i = i·h: values and second derivatives at the knots.
#[derive(Debug, Clone, PartialEq)]
struct UniformSpline {
    h: f64,
    y: Vec<f64>,
    m: Vec<f64>,
}

impl UniformSpline {
    /// Natural spline through `y` (at least two values) with knot spacing `h`.
    fn natural(y: Vec<f64>, h: f64) -> UniformSpline {
        let n = y.len();
        let mut m = vec![0.0; n];
        if n > 2 {
            // Tridiagonal system h/6 m_{i-1} + 2h/3 m_i + h/6 m_{i+1} = Δ²y_i / h, m_0 = m_n = 0,
            // by the Thomas algorithm (diagonally dominant).
            let rhs: Vec<f64> = (1..n - 1)
                .map(|i| 6.0 * (y[i + 1] - 2.0 * y[i] + y[i - 1]) / (h * h))
                .collect();
            let k = n - 2;
            let (mut c, mut d) = (vec![0.0; k], vec![0.0; k]);
            for i in 0..k {
                let denom = 4.0 - if i > 0 { c[i - 1] } else { 0.0 };
                c[i] = 1.0 / denom;
                d[i] = (rhs[i] - if i > 0 { d[i - 1] } else { 0.0 }) / denom;
            }
            for i in (0..k).rev() {
                let next = if i + 1 < k { m[i + 2] } else { 0.0 };
                m[i + 1] = d[i] - c[i] * next;
            }
        }
        UniformSpline { h, y, m }
    }

    /// Value and first, second and third derivative at σ (the third constant on each knot
    /// interval); beyond the knots' span, the line of the end's value and slope (C² there too:
    /// a natural spline has no curvature at its ends), so a problem whose σ may overshoot the
    /// path's end stays smooth.
    fn eval(&self, sigma: f64) -> [f64; 4] {
        let n = self.y.len();
        let span = self.h * (n - 1) as f64;
        if sigma < 0.0 || sigma > span {
            let end = sigma.clamp(0.0, span);
            let [v, d1, _, _] = self.eval_inside(end);
            return [v + d1 * (sigma - end), d1, 0.0, 0.0];
        }
        self.eval_inside(sigma)
    }

    /// The largest |first derivative| over the knots' span (on each interval the derivative is
    /// a parabola: its ends and its vertex).
    fn max_abs_slope(&self) -> f64 {
        let h = self.h;
        (0..self.y.len() - 1)
            .map(|i| {
                let (m0, m1) = (self.m[i], self.m[i + 1]);
                let s0 = i as f64 * h;
                let mut best = self.eval_inside(s0)[1]
                    .abs()
                    .max(self.eval_inside(s0 + h)[1].abs());
                if m0 != m1 {
                    let t = m0 * h / (m0 - m1);
                    if t > 0.0 && t < h {
                        best = best.max(self.eval_inside(s0 + t)[1].abs());
                    }
                }
                best
            })
            .fold(0.0, f64::max)
    }

    /// As [`UniformSpline::eval`] for σ in the knots' span.
    fn eval_inside(&self, sigma: f64) -> [f64; 4] {
        let n = self.y.len();
        let span = self.h * (n - 1) as f64;
        let s = sigma.clamp(0.0, span);
        let i = ((s / self.h) as usize).min(n - 2);
        let t = s - i as f64 * self.h;
        let (a, b) = (self.h - t, t);
        let (y0, y1, m0, m1) = (self.y[i], self.y[i + 1], self.m[i], self.m[i + 1]);
        let h = self.h;
        let value = (m0 * a * a * a + m1 * b * b * b) / (6.0 * h)
            + (y0 / h - m0 * h / 6.0) * a
            + (y1 / h - m1 * h / 6.0) * b;
        let d1 = (-m0 * a * a + m1 * b * b) / (2.0 * h) - (y0 / h - m0 * h / 6.0)
            + (y1 / h - m1 * h / 6.0);
        let d2 = (m0 * a + m1 * b) / h;
        [value, d1, d2, (m1 - m0) / h]
    }
}

/// The path at one σ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathSample {
    /// P(σ) (m).
    pub position: [f64; 3],
    /// dP/dσ (unit length up to the spline's error).
    pub tangent: [f64; 3],
    /// d²P/dσ² (1/m).
    pub curvature: [f64; 3],
    /// d³P/dσ³ (1/m², constant between the spline's knots).
    pub jerk: [f64; 3],
    /// ψ(σ) (rad, unwrapped along the path).
    pub yaw: f64,
    /// dψ/dσ (rad/m).
    pub yaw_rate: f64,
    /// d²ψ/dσ² (rad/m²).
    pub yaw_curvature: f64,
}

impl PathSample {
    /// The unit normal to the left of the tangent in the horizontal plane (x, y); on a
    /// vertical stretch (no horizontal tangent) the tangent's horizontal part is kept from
    /// below, so the result stays finite.
    pub fn horizontal_normal(&self) -> [f64; 2] {
        let [tx, ty, _] = self.tangent;
        let norm = tx.hypot(ty).max(1e-9);
        [-ty / norm, tx / norm]
    }
}

/// Why a geometry cannot be built.
#[derive(Debug, Clone, PartialEq)]
pub enum GeometryError {
    /// The samples do not move: the path has no length.
    NoLength,
    /// A sample is not finite.
    NonFinite {
        /// Its index.
        index: usize,
    },
}

impl std::fmt::Display for GeometryError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            GeometryError::NoLength => f.write_str("the path has no length"),
            GeometryError::NonFinite { index } => {
                write!(f, "path sample {index} is not finite")
            }
        }
    }
}

impl std::error::Error for GeometryError {}

/// A C² stand-in for P″ at one σ ([`PathGeometry::bend`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bend {
    /// P̃″(σ) (1/m): equal to P″ at the knots.
    pub value: [f64; 3],
    /// dP̃″/dσ (1/m², continuous, unlike P‴).
    pub rate: [f64; 3],
    /// d²P̃″/dσ² (1/m³).
    pub accel: [f64; 3],
}

/// P(σ) and ψ(σ) for σ ∈ [0, L].
#[derive(Debug, Clone, PartialEq)]
pub struct PathGeometry {
    length: f64,
    channels: [UniformSpline; 4],
    /// Natural cubic splines through P″'s values at the knots (x, y, z).
    bends: [UniformSpline; 3],
}

impl PathGeometry {
    /// From positions and yaws sampled in order along the path (repeated points are skipped),
    /// resampled on knots every `spacing` m of cumulative chord length.
    pub fn from_samples(
        positions: &[[f64; 3]],
        yaws: &[f64],
        spacing: f64,
    ) -> Result<PathGeometry, GeometryError> {
        let n = positions.len().min(yaws.len());
        if let Some(index) = (0..n).find(|&i| {
            positions[i]
                .iter()
                .chain([&yaws[i]])
                .any(|v| !v.is_finite())
        }) {
            return Err(GeometryError::NonFinite { index });
        }
        let mut sigma = Vec::with_capacity(n);
        let mut kept: Vec<usize> = Vec::with_capacity(n);
        let mut total = 0.0;
        for i in 0..n {
            if let Some(&last) = kept.last() {
                let d = distance(&positions[i], &positions[last]);
                if d <= 1e-9 {
                    continue;
                }
                total += d;
            }
            sigma.push(total);
            kept.push(i);
        }
        if total.is_nan() || total <= 0.0 {
            return Err(GeometryError::NoLength);
        }
        let knots = ((total / spacing).round() as usize).max(1);
        let h = total / knots as f64;
        let mut values = [
            Vec::with_capacity(knots + 1),
            Vec::with_capacity(knots + 1),
            Vec::with_capacity(knots + 1),
            Vec::with_capacity(knots + 1),
        ];
        let mut j = 0;
        for k in 0..=knots {
            let s = (k as f64 * h).min(total);
            while j + 2 < sigma.len() && sigma[j + 1] < s {
                j += 1;
            }
            let (s0, s1) = (sigma[j], sigma[(j + 1).min(sigma.len() - 1)]);
            let w = if s1 > s0 {
                ((s - s0) / (s1 - s0)).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let (a, b) = (kept[j], kept[(j + 1).min(kept.len() - 1)]);
            for c in 0..3 {
                values[c].push(positions[a][c] + w * (positions[b][c] - positions[a][c]));
            }
            values[3].push(yaws[a] + w * (yaws[b] - yaws[a]));
        }
        let [x, y, z, yaw] = values.map(|v| UniformSpline::natural(v, h));
        let bends = [&x, &y, &z].map(|c| UniformSpline::natural(c.m.clone(), h));
        Ok(PathGeometry {
            length: total,
            channels: [x, y, z, yaw],
            bends,
        })
    }

    /// The geometry of a trajectory's path (its positions and yaws sampled every 10 ms).
    pub fn from_trajectory(trajectory: &Trajectory) -> Result<PathGeometry, GeometryError> {
        let (t0, t1) = (trajectory.start_time(), trajectory.end_time());
        let n = ((t1 - t0) / SAMPLE_DT_S).ceil() as usize;
        let times = (0..=n).map(|i| (t0 + i as f64 * SAMPLE_DT_S).min(t1));
        let (mut positions, mut yaws) = (Vec::with_capacity(n + 1), Vec::with_capacity(n + 1));
        for t in times {
            let r = trajectory.reference(t);
            positions.push([r.state[0], r.state[1], r.state[2]]);
            yaws.push(r.state[5]);
        }
        PathGeometry::from_samples(&positions, &yaws, KNOT_SPACING_M)
    }

    /// The path's length L (m).
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The largest |dψ/dσ| along the path (rad/m).
    pub fn max_yaw_rate(&self) -> f64 {
        self.channels[3].max_abs_slope()
    }

    /// The path at σ (beyond [0, L], continued along the end's tangent and heading rate).
    pub fn at(&self, sigma: f64) -> PathSample {
        let [x, y, z, yaw] = self.channels.each_ref().map(|c| c.eval(sigma));
        PathSample {
            position: [x[0], y[0], z[0]],
            tangent: [x[1], y[1], z[1]],
            curvature: [x[2], y[2], z[2]],
            jerk: [x[3], y[3], z[3]],
            yaw: yaw[0],
            yaw_rate: yaw[1],
            yaw_curvature: yaw[2],
        }
    }

    /// P̃″(σ): the natural cubic spline through P″'s values at the knots, and its first two
    /// derivatives. P″ of a cubic spline is piecewise linear, so its derivative P‴ jumps at
    /// every knot, and a constraint whose value holds P″ has a Jacobian that jumps there: a
    /// Newton step from one side of a knot lands on the other and back (an interior-point
    /// solve of the plan cycled so, σ on a knot to 1e-5 m). Rows that need a curvature in their
    /// value take this one instead. Beyond [0, L] continued linearly, as P is.
    pub fn bend(&self, sigma: f64) -> Bend {
        let [x, y, z] = self.bends.each_ref().map(|c| c.eval(sigma));
        Bend {
            value: [x[0], y[0], z[0]],
            rate: [x[1], y[1], z[1]],
            accel: [x[2], y[2], z[2]],
        }
    }

    /// The σ within `window` m of `near` whose path point is closest to `p` (a golden-section
    /// search refined from a coarse scan, so a nearby loop of the path is not confused).
    pub fn project(&self, p: &[f64; 3], near: f64, window: f64) -> f64 {
        self.project_weighted(p, near, window, 1.0)
    }

    /// As [`PathGeometry::project`], closest in the horizontal plane: the σ where the
    /// horizontal lag (p − P(σ))_h·P′_h(σ) is zero, the depth weighted by
    /// [`VERTICAL_WEIGHT`] only to keep the point defined where the path is vertical (there
    /// the horizontal lag is (p − P)_z·P′_z·[`VERTICAL_WEIGHT`], at most 0.1 mm m⁻¹ of depth
    /// offset). On a slope it parts from the 3-D projection by about the depth offset times
    /// the slope's tangent.
    pub fn project_horizontal(&self, p: &[f64; 3], near: f64, window: f64) -> f64 {
        self.project_weighted(p, near, window, VERTICAL_WEIGHT)
    }

    fn project_weighted(&self, p: &[f64; 3], near: f64, window: f64, wz: f64) -> f64 {
        let lo = (near - window).max(0.0);
        let hi = (near + window).min(self.length);
        let d2 = |s: f64| {
            let q = self.at(s).position;
            (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + wz * (p[2] - q[2]).powi(2)
        };
        let steps = 64;
        let mut best = lo;
        for k in 0..=steps {
            let s = lo + (hi - lo) * k as f64 / steps as f64;
            if d2(s) < d2(best) {
                best = s;
            }
        }
        let width = (hi - lo) / steps as f64;
        let (mut a, mut b) = ((best - width).max(lo), (best + width).min(hi));
        let g = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..40 {
            let (c, d) = (b - g * (b - a), a + g * (b - a));
            if d2(c) < d2(d) {
                b = d;
            } else {
                a = c;
            }
        }
        0.5 * (a + b)
    }
}

/// The depth's weight in [`PathGeometry::project_horizontal`]'s distance.
pub const VERTICAL_WEIGHT: f64 = 1e-4;

fn distance(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}
