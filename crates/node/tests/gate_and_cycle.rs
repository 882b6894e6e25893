//! The node's logic without DDS: what the state gate refuses, what a cycle commands (zero
//! without a fresh state, the law's command otherwise, ω from f), energy bookkeeping, the
//! fixed-rate clock and the configuration.

use mpc::Hold;
use mpc::ReferenceSource;
use node::config::{NodeConfig, StampCheck};
use node::cycle::{Condition, CycleCore};
use node::rosmsg::{odometry_from_state, Time};
use node::state_gate::{Rejection, StateGate, StateSample};
use node::{ControlLaw, StandIn, StandInGains, ThrustCommand};
use rosio::{FixedRate, Samples};
use std::time::{Duration, Instant};
use uuv::power::{total_power, PowerModel};
use uuv::VehicleParams;

fn params() -> VehicleParams {
    VehicleParams::rexrov2().unwrap()
}

fn odom(stamp: Time, state: &[f64; 12]) -> node::rosmsg::Odometry {
    odometry_from_state(stamp, "world", "rexrov2/base_link", state)
}

const NOW: Time = Time {
    sec: 1000,
    nanosec: 0,
};

fn at(ms: i64) -> Time {
    Time::from_nanos(NOW.nanos() + ms * 1_000_000)
}

#[test]
fn gate_refuses_by_reason_and_counts() {
    let config = NodeConfig::default();
    let mut gate = StateGate::new(&config);
    let t = Instant::now();
    let s = [1.0, 2.0, -3.0, 0.0, 0.0, 3.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0];
    assert!(gate.offer(&odom(at(-10), &s), t, NOW).is_ok());
    // Stale (older than the 0.5 s timeout) and from the future (beyond 50 ms).
    assert!(matches!(
        gate.offer(&odom(at(-600), &s), t, NOW),
        Err(Rejection::Stale { .. })
    ));
    assert!(matches!(
        gate.offer(&odom(at(100), &s), t, NOW),
        Err(Rejection::FromTheFuture { .. })
    ));
    // Backwards and repeated stamps.
    assert!(matches!(
        gate.offer(&odom(at(-20), &s), t, NOW),
        Err(Rejection::OutOfOrder { .. })
    ));
    assert!(matches!(
        gate.offer(&odom(at(-10), &s), t, NOW),
        Err(Rejection::OutOfOrder { .. })
    ));
    // NaN, and a quaternion of norm 0.5.
    let mut nan = s;
    nan[7] = f64::NAN;
    assert!(matches!(
        gate.offer(&odom(at(-5), &nan), t, NOW),
        Err(Rejection::Content(_))
    ));
    let mut m = odom(at(-4), &s);
    m.pose.pose.orientation.w *= 0.5;
    m.pose.pose.orientation.z *= 0.5;
    assert!(matches!(gate.offer(&m, t, NOW), Err(Rejection::Content(_))));
    // A good one after all that is accepted, its yaw continuous across ±π.
    let mut s2 = s;
    s2[5] = 3.3; // wraps to 3.3 − 2π in the quaternion
    let ok = gate.offer(&odom(at(-3), &s2), t, NOW).unwrap();
    assert!((ok.state[5] - 3.3).abs() < 1e-12);
    let c = gate.counts();
    assert_eq!(
        (
            c.accepted,
            c.stale,
            c.future,
            c.out_of_order,
            c.non_finite,
            c.quaternion
        ),
        (2, 1, 1, 2, 1, 1)
    );
    assert_eq!(c.rejected(), 6);
}

#[test]
fn monotonic_and_off_stamp_checks() {
    let mut config = NodeConfig {
        stamp_check: StampCheck::Monotonic,
        ..NodeConfig::default()
    };
    let mut gate = StateGate::new(&config);
    let t = Instant::now();
    let s = [0.0; 12];
    // Sim time far from the wall clock is fine; going backwards is not.
    assert!(gate
        .offer(&odom(Time { sec: 5, nanosec: 0 }, &s), t, NOW)
        .is_ok());
    assert!(gate
        .offer(&odom(Time { sec: 4, nanosec: 0 }, &s), t, NOW)
        .is_err());
    config.stamp_check = StampCheck::Off;
    let mut gate = StateGate::new(&config);
    assert!(gate
        .offer(&odom(Time { sec: 5, nanosec: 0 }, &s), t, NOW)
        .is_ok());
    assert!(gate
        .offer(&odom(Time { sec: 4, nanosec: 0 }, &s), t, NOW)
        .is_ok());
}

/// A law that returns whatever it is told to, counting its calls.
struct Scripted {
    thrust: [f64; 6],
    calls: usize,
}

impl ControlLaw for Scripted {
    fn step(&mut self, _: &[f64; 12], t: f64, reference: &dyn ReferenceSource) -> ThrustCommand {
        self.calls += 1;
        ThrustCommand {
            thrust: self.thrust,
            target: reference.reference(t),
            status: "scripted".into(),
            iterations: 1,
            solve_time_us: 1.0,
            system_power_w: 0.0,
            finite_and_bounded: true,
            solver_deadlines_missed: 0,
            current_estimate: None,
        }
    }
    fn name(&self) -> &str {
        "scripted"
    }
}

fn sample(received: Instant) -> StateSample {
    StateSample {
        state: [0.0; 12],
        stamp: NOW,
        received,
    }
}

#[test]
fn no_fresh_state_means_zero_thrust() {
    let thrust = [100.0, -200.0, 300.0, -400.0, 500.0, -600.0];
    let law = Box::new(Scripted { thrust, calls: 0 });
    let mut core = CycleCore::new(law, &params(), Duration::from_millis(500)).unwrap();
    let t0 = Instant::now();
    let r = core.cycle(t0, None, 0.0, &Hold([0.0; 12]));
    assert_eq!(r.condition, Condition::NoState);
    assert_eq!(r.thrust, [0.0; 6]);
    let s = sample(t0);
    let r = core.cycle(
        t0 + Duration::from_millis(400),
        Some(&s),
        0.0,
        &Hold([0.0; 12]),
    );
    assert_eq!(r.condition, Condition::Tracking);
    assert_eq!(r.thrust, thrust);
    let c_t = params().thrusters.rotor_coefficient;
    for (j, (w, f)) in r.rotor_speed.iter().zip(thrust).enumerate() {
        assert!((c_t * w * w.abs() - f).abs() < 1e-9, "ω of thruster {j}");
    }
    let r = core.cycle(
        t0 + Duration::from_millis(600),
        Some(&s),
        0.0,
        &Hold([0.0; 12]),
    );
    assert!(matches!(r.condition, Condition::Stale { age_s } if (age_s - 0.6).abs() < 1e-6));
    assert_eq!(r.thrust, [0.0; 6]);
    assert_eq!(r.rotor_speed, [0.0; 6]);
}

#[test]
fn bad_commands_never_leave_the_node() {
    let p = params();
    let t0 = Instant::now();
    let s = sample(t0);
    let law = Box::new(Scripted {
        thrust: [f64::NAN, 0.0, 0.0, 0.0, 0.0, 1.0],
        calls: 0,
    });
    let mut core = CycleCore::new(law, &p, Duration::from_millis(500)).unwrap();
    let r = core.cycle(t0, Some(&s), 0.0, &Hold([0.0; 12]));
    assert_eq!(r.condition, Condition::NonFiniteCommand);
    assert_eq!(r.thrust, [0.0; 6]);
    let law = Box::new(Scripted {
        thrust: [5000.0, -5000.0, 0.0, 0.0, 0.0, 0.0],
        calls: 0,
    });
    let mut core = CycleCore::new(law, &p, Duration::from_millis(500)).unwrap();
    let r = core.cycle(t0, Some(&s), 0.0, &Hold([0.0; 12]));
    let max = p.thrusters.max_thrust;
    assert!(r.clipped);
    assert_eq!(&r.thrust[..2], &[max, -max]);
}

#[test]
fn energy_integrates_each_command_over_its_period() {
    let p = params();
    let thrust = [300.0; 6];
    let law = Box::new(Scripted { thrust, calls: 0 });
    let mut core = CycleCore::new(law, &p, Duration::from_secs(10)).unwrap();
    let t0 = Instant::now();
    let s = sample(t0);
    for k in 0..=10 {
        core.cycle(
            t0 + Duration::from_millis(200 * k),
            Some(&s),
            0.0,
            &Hold([0.0; 12]),
        );
    }
    let r = core.shut_down(t0 + Duration::from_millis(2200), &[0.0; 12]);
    // 11 periods of 0.2 s at 300 N each, Eq. 35 (independently: P = C_p |f|^1.5 / √C_f).
    let power = PowerModel::from_params(&p);
    let expected_wh = total_power(&power, &thrust) * 2.2 / 3600.0;
    let by_hand = 6.0 * p.thrusters.torque_coefficient / p.thrusters.thrust_coefficient
        * 300f64.powf(1.5)
        / p.thrusters.thrust_coefficient.sqrt();
    assert!((total_power(&power, &thrust) - by_hand).abs() < 1e-9 * by_hand);
    assert!(
        (r.energy_wh - expected_wh).abs() < 1e-12,
        "{} vs {expected_wh}",
        r.energy_wh
    );
    assert_eq!(r.condition, Condition::ShutDown);
    assert_eq!(r.thrust, [0.0; 6]);
}

#[test]
fn target_yaw_is_unwrapped_near_the_state() {
    let p = params();
    let mut law = StandIn::new(&p, StandInGains::default()).unwrap();
    let mut state = [0.0; 12];
    state[5] = 3.1;
    let mut target = [0.0; 12];
    target[5] = -3.1; // 0.083 rad ahead, the short way
    let mut core = CycleCore::new(Box::new(law.clone()), &p, Duration::from_secs(1)).unwrap();
    let t0 = Instant::now();
    let s = StateSample {
        state,
        stamp: NOW,
        received: t0,
    };
    let r = core.cycle(t0, Some(&s), 0.0, &Hold(target));
    assert!((r.target[5] - (2.0 * std::f64::consts::PI - 3.1)).abs() < 1e-12);
    assert_eq!(r.thrust, law.step(&state, 0.0, &Hold(r.target)).thrust);
}

#[test]
fn stand_in_holds_station_against_buoyancy() {
    // At the target and at rest, the stand-in's thrust cancels the restoring wrench exactly.
    let p = params();
    let law = StandIn::new(&p, StandInGains::default()).unwrap();
    let state = [0.0, 0.0, -2.0, 0.0, 0.0, 0.7, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let f = law.thrust(&state, &state);
    let model = uuv::Model::controller(&p).unwrap();
    let tau = model.thrust_wrench(&f);
    let net = p.hydrostatics.buoyancy - p.hydrostatics.weight;
    assert!((tau[2] + net).abs() < 1e-6, "heave {} vs {}", tau[2], -net);
    for i in [0, 1, 3, 4, 5] {
        assert!(tau[i].abs() < 1e-6, "axis {i}: {}", tau[i]);
    }
}

#[test]
fn fixed_rate_skips_missed_deadlines() {
    let t0 = Instant::now();
    let period = Duration::from_millis(100);
    let mut clock = FixedRate::new(t0, period);
    assert_eq!(clock.next_deadline(t0), t0);
    assert_eq!(clock.next_deadline(t0), t0 + period);
    // Woken 350 ms late: the deadlines at 200 and 300 ms are gone.
    let d = clock.next_deadline(t0 + Duration::from_millis(450));
    assert_eq!(d, t0 + Duration::from_millis(400));
    assert_eq!(clock.missed(), 2);
    let mut s = Samples::default();
    for v in 1..=100 {
        s.push(v as f64);
    }
    s.push(f64::NAN);
    let p = s.percentiles();
    assert_eq!(
        (p.count, p.p50_us, p.p99_us, p.max_us),
        (100, 50.0, 99.0, 100.0)
    );
}

#[test]
fn config_from_toml_and_its_errors() {
    let c = NodeConfig::from_toml_str(
        "[vehicle]\nname = \"x\"\n[node]\nrate_hz = 50\nnamespace = \"/rov\"\nstart = \"trigger\"\n",
    )
    .unwrap();
    assert_eq!((c.rate_hz, c.namespace.as_str()), (50.0, "/rov"));
    assert_eq!(c.body_frame(), "rov/base_link");
    assert_eq!(
        NodeConfig::from_toml_str("").unwrap(),
        NodeConfig::default()
    );
    let err = NodeConfig::from_toml_str("[node]\nrate = 5\n").unwrap_err();
    assert!(err.to_string().contains("rate"), "{err}");
    let err = NodeConfig::from_toml_str("[node]\nrate_hz = 0\n").unwrap_err();
    assert!(err.to_string().contains("rate_hz"), "{err}");
    let err = NodeConfig::from_toml_str("[node]\nnamespace = \"rexrov2\"\n").unwrap_err();
    assert!(err.to_string().contains("namespace"), "{err}");
    let err = NodeConfig::from_toml_str("[node]\nrate_hz = 2000\n").unwrap_err();
    assert!(err.to_string().contains("2000"), "{err}");
    // The lookahead is the controller's now: a `[node]` one is refused, pointing there.
    let err = NodeConfig::from_toml_str("[node]\nlookahead_s = 1.6\n").unwrap_err();
    assert!(err.to_string().contains("reference.lookahead_s"), "{err}");
}
