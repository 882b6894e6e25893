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
