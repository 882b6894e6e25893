//! LIPB against small cases computed by hand from plant-notes §2.2–2.3.

use trajectory::segment::Segment;
use trajectory::vec3::Vec3;
use trajectory::{Path, TimeLaw, Trajectory, TrajectoryError, TrajectoryOptions, WaypointSet};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn close3(a: Vec3, b: Vec3, tol: f64) -> bool {
    (0..3).all(|i| close(a[i], b[i], tol))
}

fn lipb(radius: f64) -> TrajectoryOptions {
    TrajectoryOptions {
        radius,
        time_law: TimeLaw::Lipb,
        ..TrajectoryOptions::default()
    }
}

#[test]
fn two_waypoints_make_one_line_timed_by_its_length() {
    let set = WaypointSet::from_points(&[[0.0, 0.0, -1.0], [10.0, 0.0, -1.0]], 0.5).unwrap();
    let traj = Trajectory::new(&set, &lipb(10.0)).unwrap();
    assert_eq!(traj.path().segments().len(), 1);
    assert_eq!(traj.path().knots(), &[0.0, 1.0]);
    // T = 10 m / 0.5 m/s
    assert!(close(traj.duration(), 20.0, 1e-12));
    let r = traj.reference(5.0);
    assert!(close3(r.position(), [2.5, 0.0, -1.0], 1e-12));
    assert!(close3(r.world_velocity, [0.5, 0.0, 0.0], 1e-9));
    assert!(close(r.yaw(), 0.0, 1e-12));
    assert!(close(r.path_parameter, 0.25, 1e-12));
    // body twist of a vehicle heading along +x: u = 0.5, the rest zero
    let nu = r.twist();
    assert!(
        close(nu[0], 0.5, 1e-9) && nu[1..].iter().all(|v| v.abs() < 1e-9),
        "{nu:?}"
    );
    // Before t0: first point at rest; after the end: last point at rest.
    let before = traj.reference(-3.0);
    assert_eq!(before.position(), [0.0, 0.0, -1.0]);
    assert_eq!(before.world_velocity, [0.0; 3]);
    let after = traj.reference(25.0);
    assert_eq!(after.position(), [10.0, 0.0, -1.0]);
    assert_eq!(after.twist(), [0.0; 6]);
    assert_eq!(after.path_parameter, 1.0);
}

#[test]
fn a_right_angle_corner_gets_the_hand_computed_blend() {
    // p0 → p1 → p2 with a 90° left turn at p1; R = 2, both legs 10 m, so r = min(2, 5, 5) = 2.
    let set =
        WaypointSet::from_points(&[[0.0, 0.0, 0.0], [10.0, 0.0, 0.0], [10.0, 10.0, 0.0]], 0.5)
            .unwrap();
    let traj = Trajectory::new(&set, &lipb(2.0)).unwrap();
    let segments = traj.path().segments();
    assert_eq!(segments.len(), 3);
    assert_eq!(
        segments[0],
        Segment::Line {
            start: [0.0, 0.0, 0.0],
            end: [8.0, 0.0, 0.0]
        }
    );
    assert_eq!(
        segments[2],
        Segment::Line {
            start: [10.0, 2.0, 0.0],
            end: [10.0, 10.0, 0.0]
        }
    );
    let Segment::Blend(blend) = segments[1] else {
        panic!("middle segment is not a blend")
    };
    // t0 = (1,0,0), t1 = (0,1,0), b − a = (2,2,0):
    // (256 − 49·2) α² + 420·4 α − 900·8 = 0, i.e. 158 α² + 1680 α − 7200 = 0,
    // α = (−1680 + √7 372 800) / 316 = (−1680 + 2715.290 039 756) / 316.
    let alpha = 3.276_234_303_026_4;
    assert!(close(blend.alpha, alpha, 1e-12), "α = {}", blend.alpha);
    assert!(close(
        158.0 * alpha * alpha + 1680.0 * alpha - 7200.0,
        0.0,
        1e-9
    ));
    let expected = [
        [8.0, 0.0, 0.0],
        [8.0 + 0.2 * alpha, 0.0, 0.0],
        [8.0 + 0.4 * alpha, 0.0, 0.0],
        [10.0, 2.0 - 0.4 * alpha, 0.0],
        [10.0, 2.0 - 0.2 * alpha, 0.0],
        [10.0, 2.0, 0.0],
    ];
    for (k, (got, want)) in blend.control.iter().zip(expected).enumerate() {
        assert!(
            close3(*got, want, 1e-12),
            "P{k} = {got:?}, expected {want:?}"
        );
    }
    // By symmetry the blend's midpoint lies on the corner's bisector x + y = 10.
    let mid = blend.point(0.5);
    assert!(close(mid[0] + mid[1], 10.0, 1e-12), "{mid:?}");
    // Knots: lengths 8, α, 8.
    let total = 16.0 + alpha;
    let knots = traj.path().knots();
    assert_eq!(knots.len(), 4);
    for (got, want) in knots
        .iter()
        .zip([0.0, 8.0 / total, (8.0 + alpha) / total, 1.0])
    {
        assert!(close(*got, want, 1e-12), "{knots:?}");
    }
    // Duration = Σℓ / mean speed = (16 + α) / 0.5 = 38.552 468 606 s.
    assert!(
        close(traj.duration(), 38.552_468_606_052_8, 1e-9),
        "{}",
        traj.duration()
    );
    // s is linear in time: at t = T·s₁ the reference is at the blend's start.
    let t1 = traj.duration() * knots[1];
    assert!(close3(traj.position(t1), [8.0, 0.0, 0.0], 1e-9));
    // Yaw follows the tangent: 0 on the first leg, π/2 on the second.
    assert!(close(traj.yaw(5.0), 0.0, 1e-12));
    assert!(close(traj.yaw(35.0), std::f64::consts::FRAC_PI_2, 1e-12));
}

#[test]
fn a_straight_blend_has_alpha_twice_its_radius() {
    // t0 = t1: 60 α² + 1680 r α − 3600 r² = 0 factors as (α − 2r)(α + 30r) = 0.
    let set = WaypointSet::from_points(&[[0.0, 0.0, 0.0], [4.0, 0.0, 0.0], [8.0, 0.0, 0.0]], 0.3)
        .unwrap();
    let path = Path::lipb(&set.points(), 10.0).unwrap();
    let Segment::Blend(blend) = path.segments()[1] else {
        panic!("no blend")
    };
    assert!(close(blend.alpha, 4.0, 1e-12), "r = 2, α = {}", blend.alpha);
}

#[test]
fn the_blend_radius_is_measured_from_the_end_of_the_previous_blend() {
    // Four collinear points 4 m apart, R = 10: the first blend gets r = 2 and ends 2 m past
    // p1; for p2, L1 = 2 (not 4), so r = min(10, 1, 2) = 1.
    let points = [
        [0.0, 0.0, 0.0],
        [4.0, 0.0, 0.0],
        [8.0, 0.0, 0.0],
        [12.0, 0.0, 0.0],
    ];
    let path = Path::lipb(&points, 10.0).unwrap();
    let s = path.segments();
    assert_eq!(s.len(), 2 * (4 - 2) + 1);
    assert_eq!(
        s[0],
        Segment::Line {
            start: [0.0, 0.0, 0.0],
            end: [2.0, 0.0, 0.0]
        }
    );
    assert_eq!(
        s[2],
        Segment::Line {
            start: [6.0, 0.0, 0.0],
            end: [7.0, 0.0, 0.0]
        }
    );
    assert_eq!(
        s[4],
        Segment::Line {
            start: [9.0, 0.0, 0.0],
            end: [12.0, 0.0, 0.0]
        }
    );
    assert_eq!(path.waypoint_of_segment(), &[1, 1, 2, 2, 3]);
}

#[test]
fn a_set_duration_and_start_time_are_used() {
    let set = WaypointSet::from_points(&[[0.0, 0.0, 0.0], [10.0, 0.0, 0.0]], 0.5).unwrap();
    let options = TrajectoryOptions {
        duration: Some(40.0),
        start_time: 100.0,
        ..lipb(10.0)
    };
    let traj = Trajectory::new(&set, &options).unwrap();
    assert_eq!(traj.end_time(), 140.0);
    assert!(close3(traj.position(120.0), [5.0, 0.0, 0.0], 1e-12));
    assert_eq!(traj.reference(99.0).world_velocity, [0.0; 3]);
}

#[test]
fn the_mean_of_the_max_forward_speeds_sets_the_duration() {
    let mut set = WaypointSet::new(trajectory::Frame::World);
    for (p, v) in [([0.0, 0.0, 0.0], 0.2), ([6.0, 0.0, 0.0], 0.4)] {
        set.push(trajectory::Waypoint::new(p, v)).unwrap();
    }
    let traj = Trajectory::new(&set, &lipb(10.0)).unwrap();
    assert!(close(traj.duration(), 6.0 / 0.3, 1e-12));
}

#[test]
fn heading_offsets_are_added_to_the_tangent() {
    // Two waypoints: the second one's offset is used throughout.
    let mut set = WaypointSet::new(trajectory::Frame::World);
    let mut a = trajectory::Waypoint::new([0.0, 0.0, 0.0], 0.5);
    a.heading = 0.1;
    let mut b = trajectory::Waypoint::new([0.0, 10.0, 0.0], 0.5);
    b.heading = 0.3;
    set.push(a).unwrap();
    set.push(b).unwrap();
    let traj = Trajectory::new(&set, &lipb(10.0)).unwrap();
    assert!(close(
        traj.yaw(7.0),
        std::f64::consts::FRAC_PI_2 + 0.3,
        1e-12
    ));
    // Three waypoints with the same offset: the spline through equal values is constant.
    let mut set = WaypointSet::new(trajectory::Frame::World);
    for p in [[0.0, 0.0, 0.0], [10.0, 0.0, 0.0], [10.0, 10.0, 0.0]] {
        let mut w = trajectory::Waypoint::new(p, 0.5);
        w.heading = -0.2;
        set.push(w).unwrap();
    }
    let traj = Trajectory::new(&set, &lipb(2.0)).unwrap();
    assert!(close(traj.yaw(5.0), -0.2, 1e-12));
    assert!(close(
        traj.yaw(35.0),
        std::f64::consts::FRAC_PI_2 - 0.2,
        1e-12
    ));
}

#[test]
fn impossible_inputs_are_errors_not_panics() {
    let one = WaypointSet::from_points(&[[0.0, 0.0, 0.0]], 0.5).unwrap();
    assert_eq!(
        Trajectory::new(&one, &lipb(10.0)).unwrap_err(),
        TrajectoryError::TooFewWaypoints { count: 1 }
    );
    let back = WaypointSet::from_points(&[[0.0, 0.0, 0.0], [5.0, 0.0, 0.0], [2.0, 0.0, 0.0]], 0.5)
        .unwrap();
    assert_eq!(
        Trajectory::new(&back, &lipb(10.0)).unwrap_err(),
        TrajectoryError::Reversal { index: 1 }
    );
    let two = WaypointSet::from_points(&[[0.0, 0.0, 0.0], [5.0, 0.0, 0.0]], 0.5).unwrap();
    for bad in [
        TrajectoryOptions {
            radius: 0.0,
            ..lipb(1.0)
        },
        TrajectoryOptions {
            duration: Some(-1.0),
            ..lipb(1.0)
        },
        TrajectoryOptions {
            ramp_s: f64::NAN,
            ..lipb(1.0)
        },
    ] {
        let err = Trajectory::new(&two, &bad).unwrap_err();
        assert!(matches!(err, TrajectoryError::Option { .. }), "{err:?}");
    }
}
