//! Properties of the 12-state reference, sampled finely: continuity, blends tangent to their
//! lines, the body twist against finite differences of the pose, and a continuous yaw.

use std::f64::consts::{FRAC_PI_2, TAU};
use trajectory::segment::Segment;
use trajectory::vec3::{dot, norm, sub, Vec3};
use trajectory::{preset, TimeLaw, Trajectory, TrajectoryOptions, WaypointSet};

const H: f64 = 0.01;

fn preset_with(time_law: TimeLaw) -> Trajectory {
    let p = preset("blue-endeavour").unwrap();
    p.trajectory_with(&TrajectoryOptions {
        time_law,
        ..p.options
    })
    .unwrap()
}

/// A 3-D test path with turns to both sides, slopes and a tight corner.
fn wiggly(time_law: TimeLaw) -> Trajectory {
    let points = [
        [0.0, 0.0, -1.0],
        [6.0, 0.0, -1.5],
        [9.0, 3.0, -3.0],
        [9.5, 7.0, -3.0],
        [4.0, 8.0, -2.0],
        [3.0, 12.0, -2.0],
        [6.0, 12.5, -4.0],
    ];
    let set = WaypointSet::from_points(&points, 0.3).unwrap();
    let options = TrajectoryOptions {
        radius: 1.5,
        time_law,
        ..TrajectoryOptions::default()
    };
    Trajectory::new(&set, &options).unwrap()
}

fn times(from: f64, to: f64, step: f64) -> Vec<f64> {
    let n = ((to - from) / step).floor() as usize;
    (0..=n).map(|i| from + i as f64 * step).collect()
}

fn cases() -> Vec<(&'static str, Trajectory)> {
    vec![
        ("preset/arc-length", preset_with(TimeLaw::ArcLength)),
        ("preset/lipb", preset_with(TimeLaw::Lipb)),
        ("wiggly/arc-length", wiggly(TimeLaw::ArcLength)),
        ("wiggly/lipb", wiggly(TimeLaw::Lipb)),
    ]
}

#[test]
fn position_and_velocity_are_continuous() {
    for (name, traj) in cases() {
        // LIPB starts and stops at full speed (as UUV Simulator does), so its velocity is
        // continuous only inside (t0, t0 + T); the arc-length law ramps from and to rest.
        let (from, to) = match traj.options().time_law {
            TimeLaw::Lipb => (traj.start_time() + 0.01, traj.end_time() - 0.01),
            TimeLaw::ArcLength => (traj.start_time() - 1.0, traj.end_time() + 1.0),
        };
        let refs: Vec<_> = times(from, to, H)
            .into_iter()
            .map(|t| traj.reference(t))
            .collect();
        let (mut dp_max, mut dv_max) = (0.0f64, 0.0f64);
        for w in refs.windows(2) {
            dp_max = dp_max.max(norm(sub(w[1].position(), w[0].position())));
            dv_max = dv_max.max(norm(sub(w[1].world_velocity, w[0].world_velocity)));
        }
        // Never faster than the waypoints' speed (+0.3 % on LIPB blends), and at most 1 m/s²:
        // no jump anywhere.
        let speed = traj.waypoints().waypoints()[0].max_forward_speed;
        assert!(
            dp_max <= 1.003 * speed * H,
            "{name}: position step {dp_max} m in {H} s"
        );
        assert!(
            dv_max <= 1.0 * H,
            "{name}: velocity step {dv_max} m/s in {H} s"
        );
    }
}

#[test]
fn blends_are_tangent_to_their_lines() {
    for (name, traj) in cases() {
        let segments = traj.path().segments();
        let mut blends = 0;
        for (k, s) in segments.iter().enumerate() {
            let Segment::Blend(blend) = s else { continue };
            blends += 1;
            let (Segment::Line { start: a0, end: a1 }, Segment::Line { start: b0, end: b1 }) =
                (segments[k - 1], segments[k + 1])
            else {
                panic!("{name}: blend {k} is not between two lines");
            };
            assert_eq!(
                blend.point(0.0),
                a1,
                "{name}: blend {k} does not start where its line ends"
            );
            assert!(
                norm(sub(blend.point(1.0), b0)) < 1e-12,
                "{name}: blend {k} end"
            );
            for (d_blend, d_line) in [
                (blend.derivative(0.0), sub(a1, a0)),
                (blend.derivative(1.0), sub(b1, b0)),
            ] {
                let cos = dot(d_blend, d_line) / (norm(d_blend) * norm(d_line));
                assert!(
                    cos > 1.0 - 1e-12,
                    "{name}: blend {k} not tangent, cos = {cos}"
                );
            }
        }
        assert_eq!(blends, traj.waypoints().len() - 2, "{name}");
    }
}

fn rotate_into_body(yaw: f64, v: Vec3) -> Vec3 {
    let (s, c) = yaw.sin_cos();
    [c * v[0] + s * v[1], -s * v[0] + c * v[1], v[2]]
}

#[test]
fn the_body_twist_matches_finite_differences_of_the_pose() {
    let h = 0.002;
    for (name, traj) in cases() {
        let mut checked = 0;
        for t in times(traj.start_time() + 0.1, traj.end_time() - 0.1, 0.37) {
            let r = traj.reference(t);
            let (ahead, behind) = (traj.reference(t + h), traj.reference(t - h));
            let eta_dot: Vec<f64> = (0..6)
                .map(|i| (ahead.state[i] - behind.state[i]) / (2.0 * h))
                .collect();
            let uvw = rotate_into_body(r.yaw(), [eta_dot[0], eta_dot[1], eta_dot[2]]);
            let nu = r.twist();
            for i in 0..3 {
                assert!(
                    (nu[i] - uvw[i]).abs() < 2e-3,
                    "{name} t={t}: ν[{i}] = {} vs {}",
                    nu[i],
                    uvw[i]
                );
            }
            assert_eq!((nu[3], nu[4]), (0.0, 0.0), "{name}: p, q");
            assert!(
                (nu[5] - eta_dot[5]).abs() < 2e-3,
                "{name} t={t}: r = {} vs ψ̇ = {}",
                nu[5],
                eta_dot[5]
            );
            assert_eq!((r.state[3], r.state[4]), (0.0, 0.0), "{name}: roll, pitch");
            checked += 1;
        }
        assert!(checked > 50, "{name}");
    }
}

#[test]
fn yaw_is_continuous_and_follows_the_tangent() {
    for (name, traj) in cases() {
        let refs: Vec<_> = times(traj.start_time() - 1.0, traj.end_time() + 1.0, H)
            .into_iter()
            .map(|t| traj.reference(t))
            .collect();
        let max_step = refs
            .windows(2)
            .map(|w| (w[1].yaw() - w[0].yaw()).abs())
            .fold(0.0, f64::max);
        assert!(
            max_step < 0.02,
            "{name}: yaw jumps by {max_step} rad in {H} s"
        );
        for r in &refs {
            let [vx, vy, _] = r.world_velocity;
            if vx.hypot(vy) > 0.05 {
                let off = (r.yaw() - vy.atan2(vx)).rem_euclid(TAU);
                let off = off.min(TAU - off);
                assert!(
                    off < 5e-3,
                    "{name} t={}: yaw {} vs travel {}",
                    r.t,
                    r.yaw(),
                    vy.atan2(vx)
                );
            }
        }
    }
}

#[test]
fn the_preset_yaw_winds_without_wrapping() {
    // At the close look the route turns to face the net (yaw 33° + 180° = 213°): the unwrapped
    // yaw leaves (−π, π] there instead of jumping by 2π.
    let traj = preset_with(TimeLaw::ArcLength);
    let yaws: Vec<f64> = times(0.0, traj.end_time(), 0.5)
        .into_iter()
        .map(|t| traj.yaw(t))
        .collect();
    let max = yaws.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(max > std::f64::consts::PI, "max yaw {max}");
}

#[test]
fn a_vertical_segment_keeps_the_previous_yaw() {
    let points = [
        [0.0, 0.0, -1.0],
        [10.0, 0.0, -1.0],
        [10.0, 0.0, -9.0],
        [10.0, 10.0, -9.0],
    ];
    let set = WaypointSet::from_points(&points, 0.5).unwrap();
    let traj = Trajectory::new(
        &set,
        &TrajectoryOptions {
            radius: 1.0,
            time_law: TimeLaw::Lipb,
            ..Default::default()
        },
    )
    .unwrap();
    // The vertical line runs from z = −2 to −8; find a time on it.
    let t = times(0.0, traj.end_time(), 0.1)
        .into_iter()
        .find(|&t| (traj.position(t)[2] + 5.0).abs() < 0.1)
        .unwrap();
    let r = traj.reference(t);
    assert!(
        r.world_velocity[0].abs() < 1e-9 && r.world_velocity[1].abs() < 1e-9,
        "not vertical"
    );
    assert_eq!(r.yaw(), 0.0);
    assert!((traj.yaw(traj.end_time() - 1.0) - FRAC_PI_2).abs() < 1e-12);
}

#[test]
fn the_arc_length_law_bounds_the_speed_and_holds_it_constant() {
    for traj in [preset_with(TimeLaw::ArcLength), wiggly(TimeLaw::ArcLength)] {
        let cruise = traj.waypoints().waypoints()[0].max_forward_speed;
        let ramp = traj.options().ramp_s;
        for t in times(traj.start_time(), traj.end_time(), 0.005) {
            let speed = traj.reference(t).speed();
            // Rounding of a 1 ms difference of ~35 m coordinates is ~1e-11 m/s.
            assert!(speed <= cruise + 1e-10, "t={t}: {speed}");
            if t > traj.start_time() + ramp + 0.01 && t < traj.end_time() - ramp - 0.01 {
                // constant along lines and blends alike (LIPB's varies by up to 0.24 % on blends)
                assert!((speed - cruise).abs() < 2e-5 * cruise, "t={t}: {speed}");
            }
        }
    }
}

#[test]
fn lipb_speed_is_exact_on_lines_and_varies_on_blends() {
    let traj = wiggly(TimeLaw::Lipb);
    let nominal = traj.path().nominal_length() / traj.duration();
    assert!((nominal - 0.3).abs() < 1e-12);
    let (mut on_lines, mut on_blends) = (0.0f64, 0.0f64);
    for t in times(0.01, traj.end_time(), 0.01) {
        let (at, _) = traj.path_point(t);
        let (before, _) = traj.path_point(t - 0.001);
        let dev = (traj.reference(t).speed() - nominal).abs();
        if traj.path().segments()[at.segment].is_blend() {
            on_blends = on_blends.max(dev);
        } else if at.segment == before.segment {
            on_lines = on_lines.max(dev);
        }
    }
    assert!(on_lines < 1e-9, "{on_lines}");
    assert!(on_blends > 1e-5, "{on_blends}");
}
