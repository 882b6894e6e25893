//! The Blue Endeavour inspection path — **our reconstruction**. The paper (§6.1) gives only its
//! start and end, 88 waypoints, LIPB, about 7 min, at most 0.28 m/s, sharp turns, a
//! half-circle and upward/downward slopes; its waypoint list is not public.
//!
//! The route, seen from above with the pen axis at the origin (net radius 26.75 m): out
//! counter-clockwise at 7 m standoff (moving with a +y current), descending; a vertical
//! lawn-mower of four passes on the net wall; a close look at the net (four right-angle turns,
//! 4 m from the net); a climb; at 74° a half-circle turn outward; back clockwise at 11 m
//! standoff (against the current) with a descent and a climb; a last right-angle turn in to the
//! end point.

use super::{Landmark, Preset, PresetError};
use crate::options::{TimeLaw, TrajectoryOptions, DEFAULT_RADIUS_M};
use crate::patterns::{DepthKnot, HalfCircle, LawnMower, NetApproach, PenArc, Route, Turn};

/// The preset.
pub const BLUE_ENDEAVOUR: Preset = Preset {
    name: "blue-endeavour",
    title: "Blue Endeavour net-pen inspection",
    description: "Blue Endeavour net-pen inspection, 88 waypoints (our reconstruction, not the paper's waypoints)",
    file: "configs/trajectories/blue-endeavour.yaml",
    text: include_str!("../../../../configs/trajectories/blue-endeavour.yaml"),
    options: TrajectoryOptions {
        radius: DEFAULT_RADIUS_M,
        time_law: TimeLaw::ArcLength,
        ramp_s: 4.0,
        duration: None,
        start_time: 0.0,
    },
    generate: file_text,
    landmarks,
};

/// Pen axis, m (the paper does not place the pen; at the origin the start is 7 m outside).
const CENTRE: [f64; 2] = [0.0, 0.0];
/// Net radius: 53.5 m / 2.
const NET_RADIUS: f64 = 26.75;
/// Outbound standoff radius: the paper's start is at 33.75 m = net + 7 m.
const NEAR: f64 = NET_RADIUS + 7.0;
/// Return-leg radius: net + 11 m.
const FAR: f64 = NET_RADIUS + 11.0;
/// The paper's maximum forward speed, m/s.
const SPEED: f64 = 0.28;

const HEADER: &str = "\
Blue Endeavour net-pen inspection path: OUR RECONSTRUCTION, not the paper's waypoints.
The EO-MPC paper (sec. 6.1) gives only: start [33.75, 0, -1] m, end [33.75, 0, -5] m,
88 waypoints, LIPB interpolation, about 7 min, max forward speed 0.28 m/s, with sharp turns,
a half-circle and upward/downward slopes. Its waypoint list (Tun et al. 2023) is not public.
World frame: x, y horizontal, z up; pen axis at the origin, net radius 26.75 m, depth 15 m.
Route: out counter-clockwise 7 m off the net (with a +y current), descending; a vertical
lawn-mower of 4 passes (2.5-6.5 m deep); a close look 4 m off the net (4 sharp turns); a climb;
a half-circle turn outward at 74 deg; back clockwise 11 m off the net (against the current),
down to 7 m and up to 5 m; a sharp turn in to the end point.
Flown by default with blend radius 10 m (UUV Simulator's) and the arc-length time law at
0.28 m/s with 4 s ramps; LIPB's own time law would reach 0.2807 m/s on the blends.
Written by crates/trajectory/src/presets/blue_endeavour.rs; do not edit by hand, regenerate with
  cargo run -p trajectory --example write_presets";

fn deg(d: f64) -> f64 {
    d.to_radians()
}

/// Where the outbound leg ends and the half-circle turn begins, degrees CCW from +x.
const TURN_AT_DEG: f64 = 74.0;

/// The route through the patterns.
pub fn route() -> Result<Route, PresetError> {
    let knot = |at, z| DepthKnot { at, z };
    let arc = |radius, from: f64, to: f64, depth: Vec<DepthKnot>, segments_per_piece| PenArc {
        centre: CENTRE,
        radius,
        start_angle: deg(from),
        end_angle: deg(to),
        depth,
        segments_per_piece,
    };
    let mut route = Route::start([NEAR, 0.0, -1.0]);
    // Out, counter-clockwise (+y, with the current), sloping down to 2.5 m.
    route.then(
        arc(
            NEAR,
            0.0,
            16.0,
            vec![knot(0.0, -1.0), knot(1.0, -2.5)],
            vec![7],
        )
        .points()?,
    );
    // Vertical lawn-mower on the net wall: down to 6.5 m, up, down, up.
    route.then(
        LawnMower {
            centre: CENTRE,
            radius: NEAR,
            start_angle: deg(16.0),
            pass_sweep: deg(3.0),
            step_sweep: 0.0,
            passes: 4,
            z_top: -2.5,
            z_bottom: -6.5,
            start_down: true,
            segments_per_pass: 4,
        }
        .points()?,
    );
    route.then(
        arc(
            NEAR,
            28.0,
            33.0,
            vec![knot(0.0, -2.5), knot(1.0, -2.5)],
            vec![2],
        )
        .points()?,
    );
    // Close look at the net: in 3 m (4 m from the net), along, and out: four sharp turns.
    route.then(
        NetApproach {
            centre: CENTRE,
            radius: NEAR,
            start_angle: deg(33.0),
            approach: 3.0,
            sweep: deg(6.0),
            z: -2.5,
            segments: 3,
        }
        .points()?,
    );
    // On, with a climb to 1.5 m.
    let climb = vec![
        knot(0.0, -2.5),
        knot(0.3, -2.5),
        knot(0.55, -1.5),
        knot(1.0, -1.5),
    ];
    route.then(arc(NEAR, 39.0, TURN_AT_DEG, climb, vec![4, 4, 7]).points()?);
    // Half-circle turn outward onto the far circle, heading back.
    route.then(
        HalfCircle {
            start: route.end(),
            // Counter-clockwise along the circle, the tangent points 90° ahead of the angle.
            yaw: deg(TURN_AT_DEG + 90.0),
            radius: (FAR - NEAR) / 2.0,
            turn: Turn::Right,
            delta_z: -0.5,
            segments: 8,
        }
        .points()?,
    );
    // Back clockwise (−y, against the current): down a slope to 7 m, along, up to 5 m.
    let back = vec![
        knot(0.0, -2.0),
        knot(0.2, -2.0),
        knot(0.45, -7.0),
        knot(0.7, -7.0),
        knot(1.0, -5.0),
    ];
    route.then(arc(FAR, TURN_AT_DEG, 6.0, back, vec![6, 8, 8, 8]).points()?);
    // Last sharp turn: straight in to the near circle, then on to the end point.
    route.then(
        arc(
            NEAR,
            6.0,
            0.0,
            vec![knot(0.0, -5.0), knot(1.0, -5.0)],
            vec![3],
        )
        .points()?,
    );
    Ok(route)
}

/// The whole waypoint file as the generator writes it.
pub fn file_text() -> Result<String, PresetError> {
    let waypoints = route()?.to_waypoints(SPEED, 3)?;
    Ok(waypoints.to_yaml(HEADER))
}

/// The point on the circle of `radius` at `angle_deg`, at depth `z`.
fn polar(radius: f64, angle_deg: f64, z: f64) -> [f64; 3] {
    let a = deg(angle_deg);
    [
        CENTRE[0] + radius * a.cos(),
        CENTRE[1] + radius * a.sin(),
        z,
    ]
}

/// Where the route's patterns are, for figures.
pub fn landmarks() -> Vec<Landmark> {
    let mark = |label: &str, at| Landmark {
        label: label.into(),
        at,
    };
    // The return arc runs from TURN_AT_DEG back to 6°; `f` is the fraction along it.
    let back = |f: f64| TURN_AT_DEG - f * (TURN_AT_DEG - 6.0);
    vec![
        mark(
            "descent 1 → 2.5 m, with the +y current",
            polar(NEAR, 8.0, -1.75),
        ),
        mark(
            "lawn-mower on the net wall: 4 passes, 2.5–6.5 m",
            polar(NEAR, 22.0, -4.5),
        ),
        mark(
            "close look at the net: 4 sharp turns, 4 m off",
            polar(NEAR - 3.0, 36.0, -2.5),
        ),
        mark(
            "climb 2.5 → 1.5 m",
            polar(NEAR, 39.0 + 0.425 * (TURN_AT_DEG - 39.0), -2.0),
        ),
        mark(
            "half-circle turn outward (r = 2 m)",
            polar(NEAR + 2.0, TURN_AT_DEG + 3.0, -1.75),
        ),
        mark(
            "descent 2 → 7 m, against the current",
            polar(FAR, back(0.325), -4.5),
        ),
        mark("climb 7 → 5 m", polar(FAR, back(0.85), -6.0)),
        mark(
            "sharp turn in to the end point",
            polar(NEAR + 2.0, 6.0, -5.0),
        ),
    ]
}
