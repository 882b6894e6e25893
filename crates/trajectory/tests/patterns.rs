//! The net-pen pattern generators: geometry of each, chaining, and bad parameters.

use std::f64::consts::FRAC_PI_2;
use trajectory::patterns::{
    DepthKnot, HalfCircle, Helix, LawnMower, NetApproach, PenArc, Route, Turn,
};
use trajectory::vec3::{distance, Vec3};

fn radius_of(p: Vec3) -> f64 {
    p[0].hypot(p[1])
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

#[test]
fn a_pen_arc_follows_its_depth_profile() {
    let arc = PenArc {
        centre: [0.0, 0.0],
        radius: 30.0,
        start_angle: 0.0,
        end_angle: FRAC_PI_2,
        depth: vec![
            DepthKnot { at: 0.0, z: -1.0 },
            DepthKnot { at: 0.5, z: -1.0 },
            DepthKnot { at: 0.75, z: -3.0 },
            DepthKnot { at: 1.0, z: -3.0 },
        ],
        segments_per_piece: vec![4, 2, 2],
    };
    let p = arc.points().unwrap();
    assert_eq!(p.len(), 9);
    assert!(p.iter().all(|q| close(radius_of(*q), 30.0)));
    assert!(close(p[0][0], 30.0) && close(p[8][1], 30.0));
    // level half, a 2 m slope over the next quarter (a point at each knot), level again
    assert!(p[..5].iter().all(|q| q[2] == -1.0));
    assert!(close(p[5][2], -2.0) && p[6][2] == -3.0 && p[8][2] == -3.0);
    // clockwise when the end angle is below the start angle
    let back = PenArc {
        start_angle: FRAC_PI_2,
        end_angle: 0.0,
        ..arc.clone()
    }
    .points()
    .unwrap();
    assert!(close(back[0][1], 30.0) && close(back[8][0], 30.0));
}

#[test]
fn a_helix_turns_and_descends() {
    let h = Helix {
        centre: [1.0, 2.0, -5.0],
        radius: 8.0,
        start_angle: 0.0,
        turns: 1.5,
        delta_z: -3.0,
        segments: 12,
    };
    let p = h.points().unwrap();
    assert_eq!(p.len(), 13);
    assert!(p.iter().all(|q| close((q[0] - 1.0).hypot(q[1] - 2.0), 8.0)));
    // 1.5 turns end on the opposite side, 3 m lower
    assert!(close(p[12][0], 1.0 - 8.0) && close(p[12][1], 2.0) && close(p[12][2], -8.0));
    // a sixth of the way (a quarter turn) at angle π/2, a third (half a turn) at π
    assert!(close(p[2][0], 1.0) && close(p[2][1], 10.0) && close(p[2][2], -5.5));
    assert!(close(p[4][0], -7.0) && close(p[4][1], 2.0) && close(p[4][2], -6.0));
}

#[test]
fn a_lawn_mower_alternates_passes_along_the_wall() {
    let m = LawnMower {
        centre: [0.0, 0.0],
        radius: 33.0,
        start_angle: 0.0,
        pass_sweep: 0.02,
        step_sweep: 0.0,
        passes: 3,
        z_top: -2.0,
        z_bottom: -8.0,
        start_down: true,
        segments_per_pass: 2,
    };
    let p = m.points().unwrap();
    assert_eq!(p.len(), 7);
    let z: Vec<f64> = p.iter().map(|q| q[2]).collect();
    assert_eq!(z, vec![-2.0, -5.0, -8.0, -5.0, -2.0, -5.0, -8.0]);
    assert!(p.iter().all(|q| close(radius_of(*q), 33.0)));
    let angle = |q: Vec3| q[1].atan2(q[0]);
    assert!(close(angle(p[6]), 0.06));
    // vertical passes joined by level steps
    let columns = LawnMower {
        pass_sweep: 0.0,
        step_sweep: 0.05,
        segments_per_pass: 1,
        ..m
    }
    .points()
    .unwrap();
    assert_eq!(columns.len(), 6);
    assert!(
        close(angle(columns[1]), 0.0)
            && close(angle(columns[2]), 0.05)
            && columns[1][2] == columns[2][2]
    );
    assert!(LawnMower {
        pass_sweep: 0.0,
        step_sweep: 0.0,
        ..m
    }
    .points()
    .is_err());
}

#[test]
fn a_half_circle_reverses_the_direction_two_radii_aside() {
    let start = [10.0, 0.0, -2.0];
    for (turn, side) in [(Turn::Left, 1.0), (Turn::Right, -1.0)] {
        let p = HalfCircle {
            start,
            yaw: FRAC_PI_2,
            radius: 2.0,
            turn,
            delta_z: -1.0,
            segments: 8,
        }
        .points()
        .unwrap();
        assert_eq!(p.len(), 9);
        assert!(distance(p[0], start) < 1e-12);
        // heading +y, a left turn goes round to −x, a right turn to +x
        let end = p[8];
        assert!(
            close(end[0], 10.0 - side * 4.0) && close(end[1], 0.0) && close(end[2], -3.0),
            "{end:?}"
        );
        let mid = p[4];
        assert!(
            close(mid[0], 10.0 - side * 2.0) && close(mid[1], 2.0),
            "{mid:?}"
        );
    }
}

#[test]
fn a_net_approach_goes_in_along_and_out() {
    let p = NetApproach {
        centre: [0.0, 0.0],
        radius: 33.75,
        start_angle: 0.0,
        approach: 3.0,
        sweep: 0.1,
        z: -2.5,
        segments: 3,
    }
    .points()
    .unwrap();
    assert_eq!(p.len(), 6);
    let radii: Vec<f64> = p.iter().map(|q| radius_of(*q)).collect();
    for (r, want) in radii.iter().zip([33.75, 30.75, 30.75, 30.75, 30.75, 33.75]) {
        assert!(close(*r, want), "{radii:?}");
    }
    assert!(close(p[5][1].atan2(p[5][0]), 0.1));
    assert!(NetApproach {
        centre: [0.0, 0.0],
        radius: 3.0,
        start_angle: 0.0,
        approach: 3.0,
        sweep: 0.1,
        z: -2.5,
        segments: 3
    }
    .points()
    .is_err());
}

#[test]
fn a_route_joins_patterns_end_to_end() {
    let mut route = Route::start([0.0, 0.0, -1.0]);
    route.then(vec![[0.0, 0.0, -1.0], [1.0, 0.0, -1.0]]);
    route.then(vec![[2.0, 0.0, -1.0], [3.0, 0.0, -1.0]]);
    assert_eq!(route.points().len(), 4, "a shared end point is kept once");
    assert_eq!(route.end(), [3.0, 0.0, -1.0]);
    let set = route.to_waypoints(0.25, 3).unwrap();
    assert_eq!(set.len(), 4);
    assert!(set.waypoints().iter().all(|w| w.max_forward_speed == 0.25));
    let mut tiny = Route::start([0.0, 0.0, 0.0]);
    tiny.then(vec![[0.0001, 0.0, 0.0]]);
    assert!(
        tiny.to_waypoints(0.25, 3).is_err(),
        "rounding to mm makes a repeated waypoint"
    );
}

#[test]
fn bad_parameters_are_errors_that_name_them() {
    let err = Helix {
        centre: [0.0; 3],
        radius: -1.0,
        start_angle: 0.0,
        turns: 1.0,
        delta_z: 0.0,
        segments: 4,
    }
    .points()
    .unwrap_err();
    assert!(
        err.to_string().contains("helix") && err.to_string().contains("radius"),
        "{err}"
    );
    let err = HalfCircle {
        start: [0.0; 3],
        yaw: f64::NAN,
        radius: 1.0,
        turn: Turn::Left,
        delta_z: 0.0,
        segments: 4,
    }
    .points()
    .unwrap_err();
    assert!(err.to_string().contains("yaw"), "{err}");
    let err = PenArc {
        centre: [0.0, 0.0],
        radius: 5.0,
        start_angle: 0.0,
        end_angle: 1.0,
        depth: vec![DepthKnot { at: 0.0, z: -1.0 }],
        segments_per_piece: vec![],
    }
    .points()
    .unwrap_err();
    assert!(err.to_string().contains("depth"), "{err}");
}
