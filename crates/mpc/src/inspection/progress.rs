//! What keeps a receding horizon's progress σ moving: the pull to a schedule ([`Guidance`]:
//! its σ*_k, and with a plan its positions) and the time budget ([`Deadline`]). All are costs
//! per second of a stage, on σ_k (the position pull on p_k).
//!
//! The pull is quadratic, so it weakens as σ nears the schedule: where moving on costs much
//! (holding the last metres against a strong current) the horizon may find lagging cheaper
//! than keeping up, and with the schedule at the path's end it would stop short of it for
//! good. The deadline is the budget's own limit ("done within T_budget") as an exact penalty:
//! linear in the shortfall, so its pull does not fade near the end, and a cost rather than a
//! row, so a vehicle too late to make it still has a solvable problem.

/// A schedule of progress to keep up with: stage k ≥ 1 costs `weight` (W/m²) × (σ_k − σ*_k)²,
/// and, if `positions` holds stage k's, `depth_weight` (W/m²) × (z_k − z*_k)² +
/// `lateral_weight` (W/m²) × ((p_k − p*_k)·n_k)², n_k the path's horizontal normal at σ*_k: the
/// plan's use of the corridor, whose worth a 5 s horizon cannot see (going deep early on a
/// descent, then letting the buoyancy lift the vehicle up the next slope; its line through a
/// corner). Across the path only: along it the pull on σ_k and the rows that hold σ_k to the
/// vehicle's projection already keep the schedule.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Guidance {
    /// σ*_k for k = 0..=N (m).
    pub sigma: Vec<f64>,
    /// The weight (W/m²).
    pub weight: f64,
    /// p*_k for k = 0..=N (world frame, z up, m), or none.
    pub positions: Vec<[f64; 3]>,
    /// n_k for k = 0..=N: unit, horizontal (x, y).
    pub normals: Vec<[f64; 2]>,
    /// The weight of the depth (W/m²).
    pub depth_weight: f64,
    /// The weight of the offset across the path (W/m²).
    pub lateral_weight: f64,
}

impl Guidance {
    /// Whether positions are pulled to at all.
    pub fn pulls_position(&self) -> bool {
        self.depth_weight > 0.0 || self.lateral_weight > 0.0
    }
}

/// The time budget as a cost: every stage k ≥ `from_stage` (those at or past the budget)
/// costs `weight` (W/m) × hinge(`sigma_min` − σ_k), the hinge ½(e + √(e² + δ²)) with δ =
/// [`HINGE_WIDTH_M`]: ≈ e when short by more than δ, ≈ 0 when past by more than δ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Deadline {
    /// The first stage at or past the budget (≥ 1).
    pub from_stage: usize,
    /// The progress the budget asks for (m).
    pub sigma_min: f64,
    /// W per metre short of it.
    pub weight: f64,
}

/// The path follower's deadline asks for the path's end less this (m): half the 0.1 m within
/// which a run counts the path as covered.
pub const END_MARGIN_M: f64 = 0.05;

/// The hinge's width δ (m): its corner is smoothed over a centimetre.
pub const HINGE_WIDTH_M: f64 = 0.01;

/// ½(e + √(e² + δ²)) and its first two derivatives in e.
fn hinge(e: f64) -> (f64, f64, f64) {
    let d = HINGE_WIDTH_M;
    let r = (e * e + d * d).sqrt();
    (
        0.5 * (e + r),
        0.5 * (1.0 + e / r),
        0.5 * d * d / (r * r * r),
    )
}

/// The progress terms of stage `k` at σ = `sigma`, times `scale`: their value and its first
/// two derivatives in σ.
pub(crate) fn terms(
    guidance: Option<&Guidance>,
    deadline: Option<&Deadline>,
    k: usize,
    sigma: f64,
    scale: f64,
) -> (f64, f64, f64) {
    let (mut v, mut d1, mut d2) = (0.0, 0.0, 0.0);
    if let Some(g) = guidance.filter(|_| k > 0) {
        if let Some(target) = g.sigma.get(k) {
            let sw = scale * g.weight;
            let e = sigma - target;
            v += sw * e * e;
            d1 += 2.0 * sw * e;
            d2 += 2.0 * sw;
        }
    }
    if let Some(dl) = deadline.filter(|d| k >= d.from_stage.max(1)) {
        let sw = scale * dl.weight;
        let (h, h1, h2) = hinge(dl.sigma_min - sigma);
        v += sw * h;
        d1 -= sw * h1;
        d2 += sw * h2;
    }
    (v, d1, d2)
}

/// The position pull of stage `k` at p = `p`, times `scale`: its value, its gradient in p and
/// its Hessian (3 × 3, symmetric).
pub(crate) fn position_terms(
    guidance: Option<&Guidance>,
    k: usize,
    p: &[f64],
    scale: f64,
) -> Option<(f64, [f64; 3], [[f64; 3]; 3])> {
    let g = guidance.filter(|g| k > 0 && g.pulls_position())?;
    let target = g.positions.get(k)?;
    let e: [f64; 3] = core::array::from_fn(|i| p[i] - target[i]);
    let (mut v, mut d1, mut d2) = (0.0, [0.0; 3], [[0.0; 3]; 3]);
    let sw = scale * g.depth_weight;
    v += sw * e[2] * e[2];
    d1[2] = 2.0 * sw * e[2];
    d2[2][2] = 2.0 * sw;
    if let (Some(n), true) = (g.normals.get(k), g.lateral_weight > 0.0) {
        let sw = scale * g.lateral_weight;
        let across = e[0] * n[0] + e[1] * n[1];
        v += sw * across * across;
        for a in 0..2 {
            d1[a] = 2.0 * sw * across * n[a];
            for b in 0..2 {
                d2[a][b] = 2.0 * sw * n[a] * n[b];
            }
        }
    }
    Some((v, d1, d2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hinge_is_the_shortfall_away_from_its_corner_and_smooth_at_it() {
        let (v, d1, _) = hinge(1.0);
        assert!((v - 1.0).abs() < 1e-4 && (d1 - 1.0).abs() < 1e-4);
        let (v, d1, _) = hinge(-1.0);
        assert!(v < 1e-4 && d1 < 1e-4);
        for e in [-0.03, -0.005, 0.0, 0.004, 0.02] {
            let (v, d1, d2) = hinge(e);
            let s = 1e-6;
            let fd1 = (hinge(e + s).0 - hinge(e - s).0) / (2.0 * s);
            let fd2 = (hinge(e + s).1 - hinge(e - s).1) / (2.0 * s);
            assert!((d1 - fd1).abs() < 1e-6, "{e}: {d1} vs {fd1}");
            assert!((d2 - fd2).abs() < 1e-4 * d2.max(1.0), "{e}: {d2} vs {fd2}");
            assert!(v > 0.0 && v >= e);
        }
    }

    #[test]
    fn the_deadline_binds_only_from_its_stage_and_pulls_forward() {
        let d = Deadline {
            from_stage: 3,
            sigma_min: 100.0,
            weight: 1000.0,
        };
        assert_eq!(terms(None, Some(&d), 2, 99.0, 1.0), (0.0, 0.0, 0.0));
        let (v, d1, _) = terms(None, Some(&d), 3, 99.0, 1.0);
        assert!((v - 1000.0).abs() < 0.1 && d1 < -999.0, "{v} {d1}");
        let (v, _, _) = terms(None, Some(&d), 4, 101.0, 1.0);
        assert!(v < 0.1, "{v}");
    }
}
