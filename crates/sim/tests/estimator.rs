//! The estimator in the closed loop on the plant (full added mass, rotor lag, exact |x|): the
//! current it estimates against the one the plant is given, and offset-free station keeping
//! in a current that turns while the plant's damping is 20 % off the model's.

mod common;

use mpc::{Controller, Variant};
use sim::closed_loop::Log;
use sim::current::CurrentTurn;
use sim::faults::Mismatch;
use sim::plant::noise::SensorNoise;
use sim::scenario::{ReferenceSpec, Scenario};

fn controller(overrides: &[&str]) -> Controller {
    common::controller(Variant::CoMpc1, overrides)
}

fn run_with(scenario: &Scenario, overrides: &[&str]) -> Log {
    common::run_controller(controller(overrides), scenario)
}

fn hold(duration_s: f64) -> Scenario {
    let mut s = Scenario::new(ReferenceSpec::Hold {
        position: [30.0, 0.0, -5.0],
        yaw_deg: 0.0,
    });
    s.start = Some([30.0, 0.0, -5.0]);
    s.duration_s = Some(duration_s);
    s
}

/// The estimator's default measurement noise, given to the plant's sensor.
fn default_noise() -> SensorNoise {
    let m = estimate::EstimatorConfig::default().measurement;
    SensorNoise {
        seed: 11,
        position: m.position,
        angle: m.angle,
        linear_velocity: m.linear_velocity,
        angular_velocity: m.angular_velocity,
    }
}

/// A steady 0.9 m/s current along +y on the study's inspection path with the default
/// sensor noise: from 30 s on, every estimate within 0.05 m/s of the truth.
#[test]
fn the_current_estimate_is_within_5_cm_per_s_after_30_s() {
    let mut s = Scenario::new(ReferenceSpec::Preset("blue-endeavour".into()));
    s.duration_s = Some(60.0);
    s.current.speed_mps = 0.9;
    s.plant.noise = Some(default_noise());
    let log = run_with(&s, &["estimator.enabled=true"]);
    let mut worst: f64 = 0.0;
    for r in log.rows.iter().filter(|r| r.t >= 30.0) {
        let c = r.current_estimate_mps;
        worst = worst.max((c[0] - 0.0).hypot(c[1] - 0.9));
    }
    assert!(worst <= 0.05, "largest error after 30 s: {worst} m/s");
    // without the estimator nothing is estimated
    let off = run_with(&s, &[]);
    assert!(off.rows.iter().all(|r| r.current_estimate_mps[0].is_nan()));
}

/// Mean position and depth error over the run's last 30 s (m).
fn steady_offset(log: &Log) -> (f64, f64) {
    let end = log.rows.last().unwrap().t;
    let tail: Vec<_> = log.rows.iter().filter(|r| r.t >= end - 30.0).collect();
    let n = tail.len() as f64;
    let position = tail.iter().map(|r| r.position_error_m).sum::<f64>() / n;
    let depth = tail
        .iter()
        .map(|r| (r.state[2] - r.reference[2]).abs())
        .sum::<f64>()
        / n;
    (position, depth)
}

/// Station keeping in 0.5 m/s that turns by 90° over 60 s, the plant's damping 20 % above
/// the model's and its net buoyancy 20 % below: once the current is steady again the
/// estimator leaves no steady offset (below 1 cm), where the study's controller without it
/// keeps a lasting one.
#[test]
fn no_steady_offset_after_a_turning_current_with_damping_mismatch() {
    let mut s = hold(170.0);
    s.current.speed_mps = 0.5;
    s.current.direction_deg = 0.0;
    s.current.turn = Some(CurrentTurn {
        start_s: 20.0,
        duration_s: 60.0,
        by_deg: 90.0,
    });
    s.faults.mismatch = Some(Mismatch {
        mass: 0.0,
        added_mass: 0.0,
        damping: 0.2,
        net_buoyancy: -0.2,
    });
    let (position, depth) = steady_offset(&run_with(&s, &["estimator.enabled=true"]));
    assert!(
        position < 0.01 && depth < 0.01,
        "with the estimator: {position} m, depth {depth} m"
    );
    let (position_off, _) = steady_offset(&run_with(&s, &[]));
    assert!(
        position_off > 5.0 * position.max(0.01),
        "without it: {position_off} m"
    );
}
