//! The path geometry's derivatives against central differences of the lower ones, and its
//! largest heading rate against a dense scan, on the preset (its 0.26 m corners included).

use trajectory::PathGeometry;

fn preset() -> PathGeometry {
    let traj = trajectory::preset("blue-endeavour")
        .unwrap()
        .trajectory()
        .unwrap();
    PathGeometry::from_trajectory(&traj).unwrap()
}

#[test]
fn the_third_derivative_is_the_curvature_s_rate() {
    let g = preset();
    let d = 1e-6;
    let mut worst = 0.0f64;
    // points off the 5 cm knots (the third derivative is constant between them)
    for i in 0..2000 {
        let s = 0.0137 + i as f64 * g.length() / 2000.0;
        let (lo, hi, at) = (g.at(s - d), g.at(s + d), g.at(s));
        for c in 0..3 {
            let fd = (hi.curvature[c] - lo.curvature[c]) / (2.0 * d);
            worst = worst.max((fd - at.jerk[c]).abs() / (1.0 + at.jerk[c].abs()));
        }
    }
    assert!(worst < 1e-5, "worst relative error {worst}");
}

#[test]
fn the_bend_is_the_curvature_at_the_knots_and_smooth_across_them() {
    let g = preset();
    let h = g.length() / (g.length() / trajectory::geometry::KNOT_SPACING_M).round();
    let d = 1e-6;
    let (mut at_knots, mut rate_fd, mut accel_fd) = (0.0f64, 0.0f64, 0.0f64);
    let (mut rate_jump, mut jerk_jump) = (0.0f64, 0.0f64);
    for k in 1..(g.length() / h) as usize {
        let s = k as f64 * h;
        let b = g.bend(s);
        let c = g.at(s).curvature;
        // one-sided values 1 nm either side of the knot
        let (lo, hi) = (g.bend(s - 1e-9), g.bend(s + 1e-9));
        let (jl, jr) = (g.at(s - 1e-9).jerk, g.at(s + 1e-9).jerk);
        for i in 0..3 {
            at_knots = at_knots.max((b.value[i] - c[i]).abs());
            rate_jump = rate_jump.max((hi.rate[i] - lo.rate[i]).abs());
            jerk_jump = jerk_jump.max((jr[i] - jl[i]).abs());
        }
        // between the knots, the derivatives against central differences
        let m = s + 0.37 * h;
        let (lo, hi, b) = (g.bend(m - d), g.bend(m + d), g.bend(m));
        for i in 0..3 {
            let fd1 = (hi.value[i] - lo.value[i]) / (2.0 * d);
            let fd2 = (hi.rate[i] - lo.rate[i]) / (2.0 * d);
            rate_fd = rate_fd.max((fd1 - b.rate[i]).abs() / (1.0 + b.rate[i].abs()));
            accel_fd = accel_fd.max((fd2 - b.accel[i]).abs() / (1.0 + b.accel[i].abs()));
        }
    }
    assert!(at_knots < 1e-9, "bend ≠ P″ at a knot by {at_knots}");
    assert!(rate_fd < 1e-5 && accel_fd < 1e-5, "{rate_fd} {accel_fd}");
    // P‴ jumps at the preset's corners; the bend's rate does not (it moves by 2 nm times the
    // bend's second derivative, ≲ 1e4 m⁻³ at the sharpest corners)
    assert!(jerk_jump > 1.0, "P‴ jumps by {jerk_jump} at most");
    assert!(
        rate_jump < 1e-4 * jerk_jump,
        "the bend's rate jumps by {rate_jump} (P‴ by {jerk_jump})"
    );
}

#[test]
fn the_largest_heading_rate_bounds_a_dense_scan() {
    let g = preset();
    let n = 200_000;
    let scanned = (0..=n)
        .map(|i| g.at(i as f64 * g.length() / n as f64).yaw_rate.abs())
        .fold(0.0, f64::max);
    let max = g.max_yaw_rate();
    assert!(max >= scanned - 1e-12, "{max} < {scanned}");
    assert!(max <= scanned * (1.0 + 1e-3), "{max} ≫ {scanned}");
}

/// The horizontal lag (p − P(σ))_h·P′_h(σ), the row that holds EO-PF's σ.
fn horizontal_lag(g: &PathGeometry, p: &[f64; 3], s: f64) -> f64 {
    let a = g.at(s);
    (0..2).map(|i| (p[i] - a.position[i]) * a.tangent[i]).sum()
}

#[test]
fn the_horizontal_projection_zeroes_the_horizontal_lag_where_the_3d_one_does_not() {
    let g = preset();
    let (mut worst_lag, mut slope_gap, mut level_gap) = (0.0f64, 0.0f64, 0.0f64);
    for i in 0..400 {
        let s = 0.5 + i as f64 * (g.length() - 1.0) / 400.0;
        let a = g.at(s);
        let h = a.tangent[0].hypot(a.tangent[1]);
        if h < 0.2 {
            continue;
        }
        // 0.3 m below the path and 0.2 m to its left in the horizontal plane
        let n = [-a.tangent[1] / h, a.tangent[0] / h];
        let p = [
            a.position[0] + 0.2 * n[0],
            a.position[1] + 0.2 * n[1],
            a.position[2] - 0.3,
        ];
        let (sh, s3) = (g.project_horizontal(&p, s, 1.0), g.project(&p, s, 1.0));
        worst_lag = worst_lag.max(horizontal_lag(&g, &p, sh).abs());
        if a.tangent[2].abs() > 0.5 {
            slope_gap = slope_gap.max((sh - s3).abs());
        } else if a.tangent[2].abs() < 1e-3 && a.yaw_rate.abs() < 1e-3 {
            level_gap = level_gap.max((sh - s3).abs());
        }
    }
    // far inside the lag row's 1 mm
    assert!(
        worst_lag < 1e-4,
        "horizontal lag {worst_lag} m at the horizontal projection"
    );
    // on the preset's steep slopes a 0.3 m depth offset parts the two by decimetres ...
    assert!(
        slope_gap > 0.05,
        "the projections part by only {slope_gap} m on a slope"
    );
    // ... where it is (nearly) level they agree: by about the offset times the slope, < 0.3 mm
    assert!(
        level_gap < 3e-4,
        "the projections part by {level_gap} m on the level"
    );
}
