//! Thrusters in the plant: lag like UUV Simulator, saturation, bad commands, energy; and
//! the plant's errors.

#![allow(clippy::needless_range_loop)] // parallel arrays indexed together read clearer

use sim::plant::noise::SensorNoise;
use sim::plant::{Plant, PlantConfig, PlantError};
use uuv::power::total_power;
use uuv::VehicleParams;

fn deep() -> [f64; 12] {
    let mut s = [0.0; 12];
    s[2] = -20.0;
    s
}

#[test]
fn step_command_follows_the_first_order_rotor_lag() {
    let params = VehicleParams::rexrov2().unwrap();
    let tau = params.thrusters.time_constant;
    let mut plant = Plant::new(&params, PlantConfig::default(), deep()).unwrap();
    let cmd = [500.0, -300.0, 800.0, -800.0, 100.0, 1200.0];
    for k in 1..=150 {
        plant.step(&cmd).unwrap();
        let t = plant.time();
        assert!((t - 0.002 * k as f64).abs() < 1e-12);
        let shape = (1.0 - (-t / tau).exp()).powi(2);
        for j in 0..6 {
            let expected = cmd[j] * shape;
            let got = plant.thrust()[j];
            assert!(
                (got - expected).abs() < 1e-7 * cmd[j].abs(),
                "t = {t}: thruster {j} gives {got}, f*(1-e^(-t/tau))^2 = {expected}"
            );
        }
    }
}

#[test]
fn lag_off_gives_the_command_at_once_and_energy_is_eq34_integrated() {
    let params = VehicleParams::rexrov2().unwrap();
    let config = PlantConfig {
        thruster_lag: false,
        ..PlantConfig::default()
    };
    let mut plant = Plant::new(&params, config, deep()).unwrap();
    let cmd = [200.0, -100.0, 0.0, 50.0, -400.0, 10.0];
    plant.step(&cmd).unwrap();
    assert_eq!(plant.thrust(), cmd);
    plant.advance(&cmd, 9.998).unwrap();
    let expected = total_power(plant.model().power(), &cmd) * 10.0;
    assert!((plant.time() - 10.0).abs() < 1e-9);
    assert!(
        (plant.energy_j() - expected).abs() < 1e-9 * expected,
        "{} J vs {expected} J",
        plant.energy_j()
    );
    assert!((plant.energy_wh() * 3600.0 - plant.energy_j()).abs() < 1e-9);
}

#[test]
fn energy_with_lag_counts_the_actual_thrust() {
    let params = VehicleParams::rexrov2().unwrap();
    let mut lagged = Plant::new(&params, PlantConfig::default(), deep()).unwrap();
    let config = PlantConfig {
        thruster_lag: false,
        ..PlantConfig::default()
    };
    let mut instant = Plant::new(&params, config, deep()).unwrap();
    let cmd = [600.0; 6];
    lagged.advance(&cmd, 0.5).unwrap();
    instant.advance(&cmd, 0.5).unwrap();
    assert!(lagged.energy_j() < instant.energy_j());
    assert!(lagged.energy_j() > 0.5 * instant.energy_j());
}

#[test]
fn saturation_holds() {
    let params = VehicleParams::rexrov2().unwrap();
    let max = params.thrusters.max_thrust;
    let mut plant = Plant::new(&params, PlantConfig::default(), deep()).unwrap();
    let cmd = [5000.0, -5000.0, 1540.0, -1e9, 1541.0, 0.0];
    let flags = plant.advance(&cmd, 1.0).unwrap();
    assert_eq!(flags.saturated, [true, true, false, true, true, false]);
    let thrust = plant.thrust();
    for j in 0..5 {
        assert!(
            thrust[j].abs() <= max * (1.0 + 1e-12),
            "thruster {j}: {}",
            thrust[j]
        );
        assert!(
            thrust[j].abs() > 0.99 * max,
            "thruster {j} reaches the limit: {}",
            thrust[j]
        );
    }
}

#[test]
fn non_finite_commands_are_zero_and_flagged() {
    let params = VehicleParams::rexrov2().unwrap();
    for lag in [true, false] {
        let config = PlantConfig {
            thruster_lag: lag,
            ..PlantConfig::default()
        };
        let mut plant = Plant::new(&params, config, deep()).unwrap();
        let cmd = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            100.0,
            0.0,
            f64::NAN,
        ];
        let flags = plant.advance(&cmd, 0.5).unwrap();
        assert_eq!(flags.non_finite, [true, true, true, false, false, true]);
        assert!(flags.any_non_finite());
        let t = plant.thrust();
        assert_eq!([t[0], t[1], t[2], t[5]], [0.0; 4]);
        assert!(t[3] > 0.0);
        assert!(plant.state().iter().all(|v| v.is_finite()));
        assert!(plant.energy_j().is_finite());
    }
}

#[test]
fn non_finite_state_is_an_error_not_a_panic() {
    let params = VehicleParams::rexrov2().unwrap();
    let mut s = deep();
    s[6] = 1e200; // (1e200)² overflows in the damping
    let mut plant = Plant::new(&params, PlantConfig::default(), s).unwrap();
    let err = plant.step(&[0.0; 6]).unwrap_err();
    assert!(matches!(err, PlantError::NonFiniteState { .. }), "{err}");
    assert_eq!(plant.state(), s, "the last finite state is kept");
}

#[test]
fn bad_settings_are_errors() {
    let params = VehicleParams::rexrov2().unwrap();
    let bad_step = PlantConfig {
        step: 0.0,
        ..PlantConfig::default()
    };
    let err = Plant::new(&params, bad_step, deep()).unwrap_err();
    assert!(err.to_string().contains("step"), "{err}");
    let mut s = deep();
    s[4] = f64::NAN;
    let err = Plant::new(&params, PlantConfig::default(), s).unwrap_err();
    assert_eq!(err, PlantError::NonFiniteInitialState { index: 4 });
    let mut plant = Plant::new(&params, PlantConfig::default(), deep()).unwrap();
    assert!(plant.advance(&[0.0; 6], -1.0).is_err());
    assert!(plant.advance(&[0.0; 6], f64::NAN).is_err());
    let bad_current = PlantConfig {
        current: sim::current::OceanCurrent::horizontal(f64::INFINITY, 90.0),
        ..PlantConfig::default()
    };
    assert!(Plant::new(&params, bad_current, deep()).is_err());
}

#[test]
fn sensor_noise_is_seeded_and_has_the_set_size() {
    let params = VehicleParams::rexrov2().unwrap();
    let noise = SensorNoise {
        seed: 7,
        position: 0.05,
        angle: 0.01,
        linear_velocity: 0.02,
        angular_velocity: 0.003,
    };
    let config = PlantConfig {
        noise: Some(noise),
        ..PlantConfig::default()
    };
    let mut a = Plant::new(&params, config, deep()).unwrap();
    let mut b = Plant::new(&params, config, deep()).unwrap();
    let truth = a.state();
    let mut sum_sq = [0.0; 12];
    let n = 4000;
    for _ in 0..n {
        let (ma, mb) = (a.measured_state(), b.measured_state());
        assert_eq!(ma, mb, "same seed, same noise");
        for i in 0..12 {
            sum_sq[i] += (ma[i] - truth[i]).powi(2);
        }
    }
    for i in 0..12 {
        let sd = (sum_sq[i] / n as f64).sqrt();
        let want = noise.std_dev(i);
        assert!(
            (sd - want).abs() < 0.05 * want,
            "component {i}: sd {sd} vs {want}"
        );
    }
    assert_eq!(a.state(), truth, "noise does not touch the true state");
}
