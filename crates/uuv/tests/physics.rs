//! Physical properties of the model: skew-symmetric Coriolis, restoring sign, kinematics,
//! thruster allocation from the thruster poses, power.

mod common;

use common::{assert_close, Rng};
use uuv::kinematics::{body_twist_from_world_rates, rotation_body_to_world, world_rates};
use uuv::power::{thruster_power, total_power};
use uuv::{rk4, AddedMass, Model, ModelOptions, VehicleParams};

/// RexROV 2 without damping and restoring (and, for the full M_A, exactly symmetric M_A).
fn conservative(added_mass: AddedMass) -> Model {
    let mut p = VehicleParams::rexrov2().unwrap();
    p.hydrodynamics.linear_damping = [0.0; 6];
    p.hydrodynamics.quadratic_damping = [0.0; 6];
    p.hydrostatics.weight = 0.0;
    p.hydrostatics.buoyancy = 0.0;
    let a = p.hydrodynamics.added_mass;
    p.hydrodynamics.added_mass =
        core::array::from_fn(|r| core::array::from_fn(|c| 0.5 * (a[r][c] + a[c][r])));
    Model::new(
        &p,
        ModelOptions {
            added_mass,
            abs_eps: 0.0,
        },
    )
    .unwrap()
}

fn twist(x: &[f64; 12]) -> [f64; 6] {
    core::array::from_fn(|i| x[6 + i])
}

#[test]
fn coriolis_does_no_work() {
    let mut rng = Rng(21);
    for added_mass in [AddedMass::Diagonal, AddedMass::Full] {
        let model = conservative(added_mass);
        let m = model.mass_matrix();
        for _ in 0..50 {
            let x = common::random_state(&mut rng);
            let xdot = model.state_derivative(&x, &[0.0; 6], &[0.0; 3]);
            // dE/dt = νᵀ M ν̇ for symmetric M
            let nu = nalgebra::Vector6::from_column_slice(&x[6..]);
            let nu_dot = nalgebra::Vector6::from_column_slice(&xdot[6..]);
            let power = nu.dot(&(m * nu_dot));
            let scale = model.kinetic_energy(&twist(&x));
            assert!(
                power.abs() <= 1e-12 * scale,
                "{added_mass:?}: dE/dt = {power} (E = {scale})"
            );
        }
    }
}

#[test]
fn rk4_energy_drift_is_small_and_shrinks_like_h4() {
    let model = conservative(AddedMass::Full);
    let x0 = [
        0.0, 0.0, -5.0, 0.1, -0.1, 0.3, 0.8, -0.4, 0.3, 0.5, -0.6, 0.7,
    ];
    let e0 = model.kinetic_energy(&twist(&x0));
    let drift = |h: f64| {
        let mut x = x0;
        for _ in 0..(2.0 / h).round() as usize {
            x = rk4::step(&model, &x, &[0.0; 6], &[0.0; 3], h);
        }
        (model.kinetic_energy(&twist(&x)) - e0).abs() / e0
    };
    let (coarse, fine) = (drift(0.04), drift(0.02));
    assert!(coarse < 1e-6, "drift at h = 0.04 s: {coarse:e}");
    let order = (coarse / fine).log2();
    assert!(
        order > 3.5 && order < 5.5,
        "drift ratio 2^{order} (coarse {coarse:e}, fine {fine:e})"
    );
}

#[test]
fn restoring_lifts_and_rights_the_vehicle() {
    let model = Model::controller(&VehicleParams::rexrov2().unwrap()).unwrap();
    let (w, b) = model.weight_and_buoyancy();
    // at rest and level: heave acceleration (B − W) / (m + A33), up
    let xdot = model.state_derivative(&[0.0; 12], &[0.0; 6], &[0.0; 3]);
    let m33 = model.mass_matrix()[(2, 2)];
    assert_close("heave acceleration", xdot[8], (b - w) / m33, 1e-12, 1e-12);
    assert!(xdot[8] > 0.04);
    // rolled / pitched: the moment turns it back
    let mut x = [0.0; 12];
    x[3] = 0.1;
    let roll = model.state_derivative(&x, &[0.0; 6], &[0.0; 3]);
    assert!(roll[9] < 0.0, "roll acceleration {} opposes roll", roll[9]);
    x[3] = 0.0;
    x[4] = 0.1;
    let pitch = model.state_derivative(&x, &[0.0; 6], &[0.0; 3]);
    assert!(
        pitch[10] < 0.0,
        "pitch acceleration {} opposes pitch",
        pitch[10]
    );
}

#[test]
fn kinematics_inverse_and_rotation_is_orthonormal() {
    let mut rng = Rng(22);
    for _ in 0..50 {
        let x = common::random_state(&mut rng);
        let eta: [f64; 6] = core::array::from_fn(|i| x[i]);
        let nu = twist(&x);
        let back = body_twist_from_world_rates(&eta, &world_rates(&eta, &nu));
        for i in 0..6 {
            assert_close("J⁻¹ J ν", back[i], nu[i], 1e-12, 1.0);
        }
        let r = rotation_body_to_world(&[x[3], x[4], x[5]]);
        for a in 0..3 {
            for b in 0..3 {
                let dot: f64 = (0..3).map(|k| r[k][a] * r[k][b]).sum();
                assert_close("RᵀR", dot, if a == b { 1.0 } else { 0.0 }, 1e-14, 1.0);
            }
        }
    }
    // ZYX: a pure yaw of 90° maps body x to world y
    let r = rotation_body_to_world(&[0.0, 0.0, std::f64::consts::FRAC_PI_2]);
    assert_close("R[1][0]", r[1][0], 1.0, 1e-15, 1.0);
}

type M3 = [[f64; 3]; 3];

fn matmul(a: &M3, b: &M3) -> M3 {
    core::array::from_fn(|i| core::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

/// Rz(yaw) Ry(pitch) Rx(roll) applied to x̂.
fn thrust_axis(rpy_deg: [f64; 3]) -> [f64; 3] {
    let [r, p, y] = rpy_deg.map(f64::to_radians);
    let rx = [
        [1.0, 0.0, 0.0],
        [0.0, r.cos(), -r.sin()],
        [0.0, r.sin(), r.cos()],
    ];
    let ry = [
        [p.cos(), 0.0, p.sin()],
        [0.0, 1.0, 0.0],
        [-p.sin(), 0.0, p.cos()],
    ];
    let rz = [
        [y.cos(), -y.sin(), 0.0],
        [y.sin(), y.cos(), 0.0],
        [0.0, 0.0, 1.0],
    ];
    let rot = matmul(&rz, &matmul(&ry, &rx));
    [rot[0][0], rot[1][0], rot[2][0]]
}

#[test]
fn allocation_matches_the_thruster_poses() {
    // plant-notes §3.3 (rexrov2_actuators.xacro): joint origin xyz [m], rpy [deg]; Eqs. 9–11
    let poses: [([f64; 3], [f64; 3]); 6] = [
        ([0.4878, 0.0, 0.2373], [0.0, 0.0, 90.0]),
        ([-0.8217, 0.0, 0.589], [0.0, -75.0, 0.0]),
        ([0.8654, -0.5322, 0.5332], [0.0, -67.5, 90.0]),
        ([0.8654, 0.5322, 0.5332], [0.0, 67.5, 90.0]),
        ([-0.7076, 0.5129, 0.2404], [0.0, 0.0, 25.0]),
        ([-0.7076, -0.5129, 0.2404], [0.0, 0.0, -25.0]),
    ];
    let model = Model::controller(&VehicleParams::rexrov2().unwrap()).unwrap();
    let b = model.allocation();
    for (j, (r, rpy)) in poses.iter().enumerate() {
        let f = thrust_axis(*rpy);
        let m = [
            r[1] * f[2] - r[2] * f[1],
            r[2] * f[0] - r[0] * f[2],
            r[0] * f[1] - r[1] * f[0],
        ];
        let column = [f[0], f[1], f[2], m[0], m[1], m[2]];
        for i in 0..6 {
            // the preset's B_T is printed to 4 decimals
            assert!(
                (b[(i, j)] - column[i]).abs() < 1e-4,
                "B_T[{i}][{j}] = {} vs pose {}",
                b[(i, j)],
                column[i]
            );
        }
    }
}

#[test]
fn thruster_power_eq34() {
    let params = VehicleParams::rexrov2().unwrap();
    let model = Model::controller(&params).unwrap();
    let pm = model.power();
    assert_close("C_p", pm.power_coefficient, 0.0006 / 0.0268, 1e-15, 1.0);
    // P(1540 N) ≈ 8.3 kW (SPEC §4)
    let p = thruster_power(pm, -1540.0);
    assert_close(
        "P(1540)",
        p,
        0.0006 / 0.0268 * 1540.0 * (1540.0f64 / 0.0268).sqrt(),
        1e-14,
        1.0,
    );
    assert!((8200.0..8400.0).contains(&p), "{p}");
    assert_eq!(thruster_power(pm, 0.0), 0.0);
    assert_close(
        "total",
        total_power(pm, &[100.0, -100.0, 0.0, 0.0, 0.0, 400.0]),
        2.0 * thruster_power(pm, 100.0) + thruster_power(pm, 400.0),
        1e-14,
        1.0,
    );
}
