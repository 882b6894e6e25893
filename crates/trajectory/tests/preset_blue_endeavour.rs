//! The Blue Endeavour preset: the properties trajectory.md asks of it, measured on the
//! reference sampled finely, and the shipped file against its generator.

use std::f64::consts::PI;
use trajectory::vec3::{distance, Vec3};
use trajectory::{preset, Reference, Site, Trajectory};

const START: Vec3 = [33.75, 0.0, -1.0];
const END: Vec3 = [33.75, 0.0, -5.0];
/// The MPC's position box, SPEC §5.
const POSITION_BOUND: f64 = 45.25;

fn trajectory() -> Trajectory {
    preset("blue-endeavour").unwrap().trajectory().unwrap()
}

/// References every `dt` seconds over the whole run, with the path distance travelled.
fn sampled(traj: &Trajectory, dt: f64) -> Vec<(f64, Reference)> {
    let refs = traj.sample(dt);
    let mut s = 0.0;
    let mut out = Vec::with_capacity(refs.len());
    for (i, r) in refs.iter().enumerate() {
        if i > 0 {
            s += distance(r.position(), refs[i - 1].position());
        }
        out.push((s, *r));
    }
    out
}

#[test]
fn the_shipped_file_is_what_the_generator_writes() {
    let p = preset("blue-endeavour").unwrap();
    let generated = (p.generate)().unwrap();
    assert!(
        generated == p.text,
        "configs/trajectories/blue-endeavour.yaml differs from its generator; \
         regenerate with `cargo run -p trajectory --example write_presets`"
    );
    assert!(p
        .text
        .lines()
        .next()
        .unwrap()
        .contains("OUR RECONSTRUCTION"));
    assert!(p.description.contains("reconstruction"));
}

#[test]
fn starts_and_ends_exactly_where_the_paper_says() {
    let traj = trajectory();
    assert_eq!(traj.waypoints().points()[0], START);
    assert_eq!(*traj.waypoints().points().last().unwrap(), END);
    assert_eq!(traj.reference(traj.start_time()).position(), START);
    assert_eq!(traj.reference(traj.end_time()).position(), END);
    assert_eq!(traj.summary().start, START);
    assert_eq!(traj.summary().end, END);
}

#[test]
fn has_88_waypoints_lasts_about_7_minutes_and_never_exceeds_0_28_mps() {
    let traj = trajectory();
    let summary = traj.summary();
    assert_eq!(summary.waypoints, 88);
    assert!(
        (summary.duration_s - 420.0).abs() <= 30.0,
        "{} s",
        summary.duration_s
    );
    // Sampled every 2 ms; a 1 ms difference of ~35 m coordinates rounds at ~1e-11 m/s.
    let max = traj.max_speed(0.002);
    assert!(max <= 0.28 + 1e-10, "max speed {max}");
    assert!(
        max > 0.279,
        "the cruise speed should be the paper's 0.28 m/s, got {max}"
    );
    assert!(traj
        .waypoints()
        .waypoints()
        .iter()
        .all(|w| w.max_forward_speed == 0.28));
}

#[test]
fn keeps_clear_of_the_net_inside_the_mpc_box_and_submerged() {
    let site = Site::blue_endeavour().unwrap();
    let pen = site.net_pen;
    assert_eq!(pen.keep_out_radius(), 26.75 + 2.0);
    let traj = trajectory();
    let mut closest = f64::INFINITY;
    for (_, r) in sampled(&traj, 0.05) {
        let [x, y, z] = r.position();
        closest = closest.min(pen.distance_from_axis(x, y));
        assert!(
            x.abs() <= POSITION_BOUND && y.abs() <= POSITION_BOUND && z.abs() <= POSITION_BOUND,
            "{:?}",
            r.position()
        );
        assert!((-15.0..=-0.8).contains(&z), "z = {z} at t = {}", r.t);
    }
    assert!(
        closest >= pen.keep_out_radius(),
        "closest approach {closest} m from the pen axis"
    );
}

#[test]
fn travels_both_with_and_against_a_plus_y_current() {
    let traj = trajectory();
    let refs = sampled(&traj, 0.1);
    let share = |keep: &dyn Fn(f64) -> bool| {
        refs.iter()
            .filter(|(_, r)| keep(r.world_velocity[1]))
            .count() as f64
            / refs.len() as f64
    };
    let with = share(&|vy| vy > 0.1);
    let against = share(&|vy| vy < -0.1);
    assert!(
        with > 0.15 && against > 0.15,
        "with {with:.2}, against {against:.2}"
    );
}

#[test]
fn has_sharp_turns() {
    // A heading change of at least 60° within 3 m of path, at four places or more.
    let refs = sampled(&trajectory(), 0.1);
    let mut sharp_at = vec![];
    let mut i = 0;
    while i < refs.len() {
        let (s0, r0) = refs[i];
        let found = refs[i..]
            .iter()
            .take_while(|(s, _)| s - s0 <= 3.0)
            .find(|(_, r)| (r.yaw() - r0.yaw()).abs() >= 60f64.to_radians());
        match found {
            Some((s, _)) => {
                sharp_at.push(s0);
                // skip past this turn
                i = refs
                    .iter()
                    .position(|(sj, _)| *sj > s + 1.0)
                    .unwrap_or(refs.len());
            }
            None => i += 1,
        }
    }
    assert!(sharp_at.len() >= 4, "sharp turns at {sharp_at:?} m");
}

#[test]
fn has_a_half_circle_turn() {
    // Somewhere the yaw turns monotonically by 180° ± 10° while the path stays on a circle
    // whose diameter joins the turn's two ends (within 10 % of the radius).
    let refs = sampled(&trajectory(), 0.1);
    let found = (0..refs.len()).any(|i| {
        let psi0 = refs[i].1.yaw();
        let Some(j) = (i + 1..refs.len())
            .find(|&j| (refs[j].1.yaw() - psi0).abs() >= PI - 10f64.to_radians())
        else {
            return false;
        };
        let turn = refs[j].1.yaw() - psi0;
        if turn.abs() > PI + 10f64.to_radians() {
            return false;
        }
        let monotone = refs[i..=j]
            .windows(2)
            .all(|w| (w[1].1.yaw() - w[0].1.yaw()) * turn.signum() >= -1e-9);
        let (a, b) = (refs[i].1.position(), refs[j].1.position());
        let centre = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
        let radius = ((a[0] - b[0]).hypot(a[1] - b[1])) / 2.0;
        let on_circle = refs[i..=j].iter().all(|(_, r)| {
            let p = r.position();
            ((p[0] - centre[0]).hypot(p[1] - centre[1]) - radius).abs() <= 0.1 * radius
        });
        monotone && on_circle && radius > 0.5
    });
    assert!(found, "no half-circle turn");
}

#[test]
fn has_upward_and_downward_slopes() {
    // A slope: at least 3 m of path along which z keeps falling (or rising) by more than 10 %
    // of the distance travelled.
    let refs = sampled(&trajectory(), 0.1);
    let sign_of = |k: usize| {
        let ds = refs[k].0 - refs[k - 1].0;
        let dz = refs[k].1.position()[2] - refs[k - 1].1.position()[2];
        if ds > 0.0 && dz.abs() > 0.1 * ds {
            dz.signum()
        } else {
            0.0
        }
    };
    // Runs of equal sign: (sign, path length).
    let mut runs: Vec<(f64, f64)> = vec![];
    for k in 1..refs.len() {
        let (sign, ds) = (sign_of(k), refs[k].0 - refs[k - 1].0);
        match runs.last_mut() {
            Some((last, length)) if *last == sign => *length += ds,
            _ => runs.push((sign, ds)),
        }
    }
    let count = |sign: f64| runs.iter().filter(|(s, l)| *s == sign && *l >= 3.0).count();
    let (downs, ups) = (count(-1.0), count(1.0));
    assert!(
        downs >= 2 && ups >= 2,
        "{downs} downward and {ups} upward slopes"
    );
}
