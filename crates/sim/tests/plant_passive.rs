//! A passive vehicle (no thrust): buoyant ascent at the terminal speed, floating at the
//! surface without leaving the water, drifting with the current.

use sim::current::OceanCurrent;
use sim::plant::{Plant, PlantConfig};
use uuv::VehicleParams;

fn start(z: f64) -> [f64; 12] {
    let mut s = [0.0; 12];
    s[0] = 33.75;
    s[2] = z;
    s
}

#[test]
fn ascent_reaches_the_terminal_speed_and_stays_upright() {
    let params = VehicleParams::rexrov2().unwrap();
    // (B − W) = d_l w + d_q w² → w
    let net = params.hydrostatics.buoyancy - params.hydrostatics.weight;
    let (dl, dq) = (
        params.hydrodynamics.linear_damping[2],
        params.hydrodynamics.quadratic_damping[2],
    );
    let terminal = (-dl + (dl * dl + 4.0 * dq * net).sqrt()) / (2.0 * dq);
    assert!(
        (terminal - 0.2337).abs() < 1e-3,
        "terminal speed {terminal}"
    );

    let mut plant = Plant::new(&params, PlantConfig::default(), start(-45.0)).unwrap();
    let mut max_tilt = 0.0f64;
    for _ in 0..600 {
        plant.advance(&[0.0; 6], 0.1).unwrap();
        let s = plant.state();
        max_tilt = max_tilt.max(s[3].abs()).max(s[4].abs());
    }
    let s = plant.state();
    let v = plant.velocity_world();
    assert!(s[2] < -10.0, "still deep: z = {}", s[2]);
    assert!(
        (v[2] - terminal).abs() < 1e-3 * terminal,
        "rise rate {} vs terminal {terminal}",
        v[2]
    );
    assert!(max_tilt < 0.01, "tilt reached {max_tilt} rad");
    assert_eq!(plant.energy_wh(), 0.0);
}

#[test]
fn floats_at_the_surface_without_flying_out() {
    let params = VehicleParams::rexrov2().unwrap();
    let mut plant = Plant::new(&params, PlantConfig::default(), start(-3.0)).unwrap();
    let mut highest = f64::MIN;
    for _ in 0..1200 {
        plant.advance(&[0.0; 6], 0.1).unwrap();
        highest = highest.max(plant.state()[2]);
    }
    // equilibrium where B·(|z| + h/2)/h = W
    let h = params.dimensions.height;
    let z_eq = -(h * params.hydrostatics.weight / params.hydrostatics.buoyancy - 0.5 * h);
    let z = plant.state()[2];
    assert!(
        (z - z_eq).abs() < 1e-3,
        "floats at z = {z}, expected {z_eq}"
    );
    assert!(
        highest < 0.0,
        "the body origin left the water: z = {highest}"
    );
}

#[test]
fn without_partial_submersion_it_keeps_rising() {
    let params = VehicleParams::rexrov2().unwrap();
    let config = PlantConfig {
        partial_submersion: false,
        ..PlantConfig::default()
    };
    let mut plant = Plant::new(&params, config, start(-3.0)).unwrap();
    plant.advance(&[0.0; 6], 30.0).unwrap();
    assert!(plant.state()[2] > 1.0, "z = {}", plant.state()[2]);
}

#[test]
fn horizontal_velocity_tends_to_the_current() {
    let params = VehicleParams::rexrov2().unwrap();
    for (speed, direction) in [(0.5, 90.0), (0.9, 90.0), (0.3, 30.0)] {
        let current = OceanCurrent::horizontal(speed, direction);
        let config = PlantConfig {
            current,
            ..PlantConfig::default()
        };
        let mut plant = Plant::new(&params, config, start(-45.0)).unwrap();
        plant.advance(&[0.0; 6], 120.0).unwrap();
        let v = plant.velocity_world();
        let c = current.velocity_world();
        let err = ((v[0] - c[0]).powi(2) + (v[1] - c[1]).powi(2)).sqrt();
        assert!(
            err < 0.01 * speed,
            "{speed} m/s toward {direction}°: world velocity {v:?}, current {c:?}"
        );
        assert!(plant.state()[2] < -1.0);
    }
}
