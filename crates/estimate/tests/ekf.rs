//! The filter against independent references: its Jacobian against central differences, its
//! estimates against the disturbance a synthetic truth was given, the equivalent thrust
//! against the model it stands in for.

use estimate::augmented::{ProcessModel, BIAS, CURRENT, NZ};
use estimate::{CurrentComponents, Dof, Ekf, EquivalentThrust, EstimatorConfig, EstimatorError};
use uuv::{Model, VehicleParams, NX};

fn model() -> Model {
    Model::controller(&VehicleParams::rexrov2().unwrap()).unwrap()
}

/// A moving, tilted, turning state in a current with a bias.
fn busy_point() -> [f64; NZ] {
    let mut z = [0.0; NZ];
    let x = [
        1.0, -2.0, -3.0, 0.05, -0.08, 0.7, 0.25, -0.1, 0.05, 0.02, -0.03, 0.06,
    ];
    z[..NX].copy_from_slice(&x);
    z[CURRENT..CURRENT + 3].copy_from_slice(&[0.4, -0.6, 0.05]);
    z[BIAS..BIAS + 6].copy_from_slice(&[30.0, -20.0, 150.0, 12.0, -8.0, 5.0]);
    z
}

#[test]
fn transition_jacobian_matches_central_differences() {
    let p = ProcessModel::new(model());
    let z = busy_point();
    let thrust = [120.0, -80.0, 200.0, -150.0, 60.0, 90.0];
    let (value, jac) = p.transition_jacobian(&z, &thrust, 0.2, 4);
    let plain = p.transition(&z, &thrust, 0.2, 4);
    for i in 0..NZ {
        assert!((value[i] - plain[i]).abs() <= 1e-12 * (1.0 + plain[i].abs()));
    }
    let mut worst = 0.0f64;
    for c in 0..NZ {
        let h = 1e-6 * (1.0 + z[c].abs());
        let (mut up, mut down) = (z, z);
        up[c] += h;
        down[c] -= h;
        let (fu, fd) = (
            p.transition(&up, &thrust, 0.2, 4),
            p.transition(&down, &thrust, 0.2, 4),
        );
        for r in 0..NZ {
            let fdiff = (fu[r] - fd[r]) / (2.0 * h);
            worst = worst.max((fdiff - jac[(r, c)]).abs() / (1.0 + jac[(r, c)].abs()));
        }
    }
    assert!(worst < 1e-6, "largest relative difference {worst:e}");
}

/// SplitMix64 + Box–Muller: a seeded normal generator for the test's sensor noise.
struct Normal(u64);
impl Normal {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn sample(&mut self) -> f64 {
        let (u, v) = (self.uniform().max(1e-300), self.uniform());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
}

/// The truth is the process model itself with a fixed current and bias; the filter sees its
/// state with the default measurement noise and knows the commanded thrust.
fn run_synthetic(config: &EstimatorConfig, truth: &[f64; NZ], seconds: f64) -> estimate::Estimate {
    let p = ProcessModel::new(model());
    let mut ekf = Ekf::new(config, model()).unwrap();
    let mut noise = Normal(7);
    let m = &config.measurement;
    let sd = [m.position, m.angle, m.linear_velocity, m.angular_velocity];
    let dt = 0.2;
    let mut z = *truth;
    let mut est = None;
    let mut thrust = [0.0; 6];
    for k in 0..=(seconds / dt).round() as usize {
        let t = k as f64 * dt;
        let measured: [f64; NX] = core::array::from_fn(|i| z[i] + sd[i / 3] * noise.sample());
        est = Some(ekf.step(&measured, t, &thrust));
        // excite every degree of freedom a little, slowly
        thrust = core::array::from_fn(|j| 150.0 * (0.3 * t + j as f64).sin());
        z = p.transition(&z, &thrust, dt, 4);
    }
    est.unwrap()
}

#[test]
fn converges_on_a_constant_current_and_bias() {
    let config = EstimatorConfig {
        enabled: true,
        ..EstimatorConfig::default()
    };
    let mut truth = [0.0; NZ];
    truth[2] = -5.0;
    truth[CURRENT] = 0.35;
    truth[CURRENT + 1] = -0.6;
    truth[BIAS + 2] = 120.0; // heave (N)
    truth[BIAS + 5] = 15.0; // yaw (N m)
    let est = run_synthetic(&config, &truth, 30.0);
    let cerr =
        ((est.current_world[0] - 0.35).powi(2) + (est.current_world[1] + 0.6).powi(2)).sqrt();
    assert!(
        cerr < 0.05,
        "current error {cerr} m/s after 30 s: {:?}",
        est.current_world
    );
    assert!(
        (est.bias[2] - 120.0).abs() < 20.0,
        "heave bias {}",
        est.bias[2]
    );
    assert!((est.bias[5] - 15.0).abs() < 5.0, "yaw bias {}", est.bias[5]);
    assert_eq!(
        est.current_world[2], 0.0,
        "the vertical current is not estimated"
    );
    assert_eq!(est.bias[0], 0.0, "no surge bias is estimated");
}

#[test]
fn an_undetectable_disturbance_model_is_refused() {
    let config = EstimatorConfig {
        current: CurrentComponents::ThreeD,
        bias: vec![Dof::Heave],
        ..EstimatorConfig::default()
    };
    match Ekf::new(&config, model()) {
        Err(e @ EstimatorError::NotDetectable { .. }) => {
            let text = e.to_string();
            assert!(
                text.contains("current z") && text.contains("heave"),
                "{text}"
            );
        }
        other => panic!("expected NotDetectable, got {other:?}"),
    }
    let seven = EstimatorConfig {
        bias: vec![Dof::Surge, Dof::Heave, Dof::Roll, Dof::Pitch, Dof::Yaw],
        ..EstimatorConfig::default()
    };
    assert!(matches!(
        Ekf::new(&seven, model()),
        Err(EstimatorError::NotDetectable { rank: 6, .. })
    ));
    assert!(Ekf::new(&EstimatorConfig::default(), model()).is_ok());
}

#[test]
fn bad_tuning_names_the_field() {
    let mut config = EstimatorConfig::default();
    config.process.current = -1.0;
    let e = Ekf::new(&config, model()).unwrap_err().to_string();
    assert!(e.starts_with("estimator.process.current:"), "{e}");
}

#[test]
fn equivalent_thrust_reproduces_the_disturbed_model() {
    let m = model();
    let z = busy_point();
    let est = estimate::Estimate {
        state: core::array::from_fn(|i| z[i]),
        current_world: [z[CURRENT], z[CURRENT + 1], z[CURRENT + 2]],
        current_std: [0.0; 3],
        bias: core::array::from_fn(|i| z[BIAS + i]),
        bias_std: [0.0; 6],
        skipped_components: 0,
    };
    let fd = EquivalentThrust::new(&m).unwrap().of(&est);
    let thrust = [100.0, 50.0, -20.0, 30.0, -60.0, 10.0];
    let shifted: [f64; 6] = core::array::from_fn(|j| thrust[j] + fd[j]);
    let still = m.state_derivative(&est.state, &shifted, &[0.0; 3]);
    let disturbed = ProcessModel::new(model()).rates(&z, &thrust);
    for i in 0..NX {
        assert!(
            (still[i] - disturbed[i]).abs() < 1e-10 * (1.0 + disturbed[i].abs()),
            "component {i}: {} vs {}",
            still[i],
            disturbed[i]
        );
    }
}

#[test]
fn non_finite_components_are_skipped_and_counted() {
    let config = EstimatorConfig::default();
    let mut ekf = Ekf::new(&config, model()).unwrap();
    let mut y = [0.0; NX];
    ekf.step(&y, 0.0, &[0.0; 6]);
    y[0] = f64::NAN;
    y[7] = f64::INFINITY;
    let est = ekf.step(&y, 0.2, &[0.0; 6]);
    assert_eq!(est.skipped_components, 2);
    assert!(est.state.iter().all(|v| v.is_finite()));
}
