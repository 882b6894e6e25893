//! The quintic Bézier blend LIPB puts at each interior waypoint
//! (UUV Simulator `path_generator/bezier_curve.py`, order 5; Biagiotti & Melchiorri 2008).

use crate::vec3::{add_scaled, dot, norm, scale, sub, Vec3};

/// A quintic Bézier curve from `a` to `b` that leaves `a` along the line into the waypoint
/// and reaches `b` along the line out of it, with zero curvature at both ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuinticBlend {
    /// The six control points P0 … P5.
    pub control: [Vec3; 6],
    /// The largest root α of the blend's quadratic; also the segment "length" LIPB uses.
    pub alpha: f64,
}

const BINOMIAL_5: [f64; 6] = [1.0, 5.0, 10.0, 10.0, 5.0, 1.0];
const BINOMIAL_4: [f64; 5] = [1.0, 4.0, 6.0, 4.0, 1.0];

impl QuinticBlend {
    /// The blend through (a, p, b), where a and b lie at the same distance r from the waypoint
    /// p on the incoming and outgoing lines. `None` if the points coincide (r = 0) or the
    /// path reverses exactly (a = b), where no blend exists.
    pub fn new(a: Vec3, p: Vec3, b: Vec3) -> Option<QuinticBlend> {
        let r = norm(sub(p, a));
        if r <= 0.0 || !r.is_finite() {
            return None;
        }
        // Both tangents are divided by ‖p − a‖ = r, as in bezier_curve.py.
        let t0 = scale(1.0 / r, sub(p, a));
        let t1 = scale(1.0 / r, sub(b, p));
        let t_sum = add_scaled(t0, 1.0, t1);
        let chord = sub(b, a);
        let qa = 256.0 - 49.0 * dot(t_sum, t_sum);
        let qb = 420.0 * dot(chord, t_sum);
        let qc = -900.0 * dot(chord, chord);
        let alpha = largest_root(qa, qb, qc)?;
        if alpha.is_nan() || alpha <= 0.0 {
            return None;
        }
        let p0 = a;
        let p5 = b;
        let p1 = add_scaled(a, 0.2 * alpha, t0);
        let p2 = sub(scale(2.0, p1), p0);
        let p4 = add_scaled(b, -0.2 * alpha, t1);
        let p3 = sub(scale(2.0, p4), p5);
        Some(QuinticBlend {
            control: [p0, p1, p2, p3, p4, p5],
            alpha,
        })
    }

    /// B(u) = Σ C(5,k) (1−u)^(5−k) u^k P_k, with u clamped to [0, 1].
    pub fn point(&self, u: f64) -> Vec3 {
        let u = u.clamp(0.0, 1.0);
        let mut p = [0.0; 3];
        for (k, c) in self.control.iter().enumerate() {
            let w = BINOMIAL_5[k] * (1.0 - u).powi(5 - k as i32) * u.powi(k as i32);
            p = add_scaled(p, w, *c);
        }
        p
    }

    /// dB/du: the quartic Bézier on the differences 5 (P_{k+1} − P_k).
    pub fn derivative(&self, u: f64) -> Vec3 {
        let u = u.clamp(0.0, 1.0);
        let mut d = [0.0; 3];
        for (k, (c, pair)) in BINOMIAL_4.iter().zip(self.control.windows(2)).enumerate() {
            let w = c * (1.0 - u).powi(4 - k as i32) * u.powi(k as i32);
            d = add_scaled(d, 5.0 * w, sub(pair[1], pair[0]));
        }
        d
    }
}

/// The largest real root of q_a x² + q_b x + q_c = 0 (`numpy.roots(...).max()`).
fn largest_root(qa: f64, qb: f64, qc: f64) -> Option<f64> {
    if qa.abs() < f64::EPSILON * (qb.abs() + qc.abs()) {
        return (qb != 0.0).then(|| -qc / qb);
    }
    let disc = qb * qb - 4.0 * qa * qc;
    if disc < 0.0 {
        return None;
    }
    let sq = disc.sqrt();
    // Numerically stable pair of roots.
    let q = -0.5 * (qb + qb.signum() * sq);
    let (r1, r2) = if q != 0.0 {
        (q / qa, qc / q)
    } else {
        (0.0, 0.0)
    };
    Some(r1.max(r2))
}
