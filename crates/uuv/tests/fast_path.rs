//! The hand-derived f64 path of the controllers' model against the generic dual-number code
//! (values, Jacobians, Hessians) and against finite differences, over a wide range of states.

mod common;

use common::{assert_close, Rng};
use nalgebra::SMatrix;
use uuv::rk4::generic;
use uuv::{
    interval, interval_hessian, interval_jacobian, interval_jacobian_hessian, AddedMass, Model,
    ModelOptions, VehicleParams,
};

fn controller() -> Model {
    Model::controller(&VehicleParams::rexrov2().unwrap()).unwrap()
}

/// States beyond the controller's usual range: any roll and yaw, pitch up to ±1.25 rad,
/// velocities of both signs and, often, near zero where the smooth |x| bends most.
fn wide_state(rng: &mut Rng) -> [f64; 12] {
    let mut x = [0.0; 12];
    for (i, xi) in x.iter_mut().enumerate() {
        *xi = match i {
            0..=2 => rng.uniform(-40.0, 40.0),
            3 => rng.uniform(-3.1, 3.1),
            4 => rng.uniform(-1.25, 1.25),
            5 => rng.uniform(-7.0, 7.0),
            _ => {
                let big = if i < 9 { 1.6 } else { 0.9 };
                if rng.uniform(0.0, 1.0) < 0.3 {
                    rng.uniform(-3e-3, 3e-3)
                } else {
                    rng.uniform(-big, big)
                }
            }
        };
    }
    x
}

fn thrust(rng: &mut Rng) -> [f64; 6] {
    core::array::from_fn(|_| rng.uniform(-1540.0, 1540.0))
}

/// Entries of `got` within `rel` of `want`, relative to the largest |entry| of `want`.
fn close_matrix<const R: usize, const C: usize>(
    what: &str,
    got: &SMatrix<f64, R, C>,
    want: &SMatrix<f64, R, C>,
    rel: f64,
) {
    let scale = want.abs().max().max(1e-300);
    let err = (got - want).abs().max();
    assert!(
        err <= rel * scale,
        "{what}: max error {err:e} against scale {scale:e}\ngot {got}\nwant {want}"
    );
}

#[test]
fn the_controllers_model_takes_the_fast_path_and_others_do_not() {
    let params = VehicleParams::rexrov2().unwrap();
    assert!(controller().has_analytic_derivatives());
    assert!(!Model::plant(&params).unwrap().has_analytic_derivatives());
    let exact_abs = Model::new(
        &params,
        ModelOptions {
            added_mass: AddedMass::Diagonal,
            abs_eps: 0.0,
        },
    )
    .unwrap();
    assert!(!exact_abs.has_analytic_derivatives());
    // a full M_A that happens to be diagonal is a controllers' model
    let mut diagonal = params.clone();
    let a = diagonal.hydrodynamics.added_mass;
    diagonal.hydrodynamics.added_mass =
        core::array::from_fn(|r| core::array::from_fn(|c| if r == c { a[r][c] } else { 0.0 }));
    let full_diagonal = Model::new(
        &diagonal,
        ModelOptions {
            added_mass: AddedMass::Full,
            abs_eps: 1e-6,
        },
    )
    .unwrap();
    assert!(full_diagonal.has_analytic_derivatives());
}

#[test]
fn fast_state_derivative_matches_the_generic_model() {
    let model = controller();
    let plant = Model::plant(&VehicleParams::rexrov2().unwrap()).unwrap();
    let mut rng = Rng(31);
    for trial in 0..500 {
        let x = wide_state(&mut rng);
        let u = thrust(&mut rng);
        let fast = model.state_derivative_fast(&x, &u);
        let generic = model.state_derivative(&x, &u, &[0.0; 3]);
        let scale = generic.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for i in 0..12 {
            assert_close(
                &format!("trial {trial} h[{i}]"),
                fast[i],
                generic[i],
                1e-13,
                scale,
            );
        }
        // the plant falls back to the generic model exactly
        assert_eq!(
            plant.state_derivative_fast(&x, &u),
            plant.state_derivative(&x, &u, &[0.0; 3])
        );
    }
}

#[test]
fn fast_interval_and_jacobian_match_the_generic_path() {
    let model = controller();
    let mut rng = Rng(32);
    for trial in 0..300 {
        let x = wide_state(&mut rng);
        let u = thrust(&mut rng);
        let n = [4, 1, 3, 4, 5, 9][trial % 6];
        let dt = if trial % 7 == 0 { 0.5 } else { 0.2 };
        let value = interval(&model, &x, &u, dt, n);
        let reference = generic::interval(&model, &x, &u, dt, n);
        for i in 0..12 {
            assert_close(
                &format!("trial {trial} F[{i}]"),
                value[i],
                reference[i],
                1e-12,
                1.0,
            );
        }
        let jac = interval_jacobian(&model, &x, &u, dt, n);
        let want = generic::interval_jacobian(&model, &x, &u, dt, n);
        // the Jacobian's value is the value path's, bit for bit
        assert_eq!(jac.x_next, value, "trial {trial}");
        close_matrix(&format!("trial {trial} A"), &jac.a, &want.a, 1e-11);
        close_matrix(&format!("trial {trial} B"), &jac.b, &want.b, 1e-11);
    }
}

#[test]
fn fast_hessian_matches_the_generic_path() {
    let model = controller();
    let mut rng = Rng(33);
    for trial in 0..60 {
        let x = wide_state(&mut rng);
        let u = thrust(&mut rng);
        let lambda: [f64; 12] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        // 5 and 9 substeps sweep more than one block of kept nodes
        let n = [4, 1, 2, 5, 9, 4][trial % 6];
        let hess = interval_hessian(&model, &x, &u, 0.2, n, &lambda);
        let want = generic::interval_hessian(&model, &x, &u, 0.2, n, &lambda);
        close_matrix(&format!("trial {trial} (n {n}) H"), &hess, &want, 1e-10);
        assert_eq!(hess, hess.transpose(), "exactly symmetric");
        // one multiplier at a time: every output's curvature is right, not only their sum
        for k in 0..12 {
            let mut e = [0.0; 12];
            e[k] = 1.0;
            let hk = interval_hessian(&model, &x, &u, 0.2, n, &e);
            let wk = generic::interval_hessian(&model, &x, &u, 0.2, n, &e);
            close_matrix(
                &format!("trial {trial} (n {n}) H of F[{k}]"),
                &hk,
                &wk,
                1e-10,
            );
        }
    }
}

#[test]
fn combined_call_equals_the_separate_ones() {
    let model = controller();
    let mut rng = Rng(34);
    for n in [1, 4, 6] {
        let x = wide_state(&mut rng);
        let u = thrust(&mut rng);
        let lambda: [f64; 12] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        let (jac, hess) = interval_jacobian_hessian(&model, &x, &u, 0.2, n, &lambda);
        assert_eq!(jac, interval_jacobian(&model, &x, &u, 0.2, n));
        assert_eq!(hess, interval_hessian(&model, &x, &u, 0.2, n, &lambda));
    }
}

/// Central differences of the fast Jacobian (λᵀ ∂F/∂w) against the fast Hessian, at states
/// the generic comparison does not reach either (near-zero twist, steep pitch).
#[test]
fn fast_hessian_matches_finite_differences_at_extreme_states() {
    let model = controller();
    let mut rng = Rng(35);
    for trial in 0..12 {
        let mut x = wide_state(&mut rng);
        if trial % 3 == 0 {
            x[4] = if trial % 2 == 0 { 1.2 } else { -1.2 };
        }
        if trial % 4 == 1 {
            for v in &mut x[6..] {
                *v *= 1e-3;
            }
        }
        let u = thrust(&mut rng);
        let lambda: [f64; 12] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
        let hess = interval_hessian(&model, &x, &u, 0.2, 4, &lambda);
        let grad = |x: &[f64; 12], u: &[f64; 6]| -> [f64; 18] {
            let j = interval_jacobian(&model, x, u, 0.2, 4);
            common::lambda_gradient(&j, &lambda)
        };
        for c in 0..18 {
            let (mut xp, mut xm, mut up, mut um) = (x, x, u, u);
            let step = if c < 12 {
                // the damping's curvature scale at tiny velocities is √ε
                let s = 1e-6 * x[c].abs().max(1.0);
                if c >= 6 {
                    s.min(1e-7)
                } else {
                    s
                }
            } else {
                1e-3 * u[c - 12].abs().max(1.0)
            };
            if c < 12 {
                xp[c] += step;
                xm[c] -= step;
            } else {
                up[c - 12] += step;
                um[c - 12] -= step;
            }
            let (gp, gm) = (grad(&xp, &up), grad(&xm, &um));
            let fd: Vec<f64> = (0..18).map(|r| (gp[r] - gm[r]) / (2.0 * step)).collect();
            let scale = fd
                .iter()
                .chain((0..18).map(|r| hess[(r, c)]).collect::<Vec<_>>().iter())
                .fold(0.0f64, |m, v| m.max(v.abs()))
                .max(1e-9);
            for (r, f) in fd.iter().enumerate() {
                assert_close(
                    &format!("trial {trial} H[{r}][{c}]"),
                    hess[(r, c)],
                    *f,
                    1e-5,
                    scale,
                );
            }
        }
    }
}
