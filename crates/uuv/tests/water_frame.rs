//! The controllers' interval in a current, integrated in the water's frame: the same motion
//! as the model's equations on the twist over ground (both integrated finely), and exact
//! derivatives (central differences of its own value and Jacobian).

mod common;

use common::{assert_close, central_pair, lambda_gradient, Rng};
use uuv::rk4::{
    generic, interval_hessian_in_current, interval_in_current,
    interval_jacobian_hessian_in_current, interval_jacobian_in_current,
};
use uuv::{interval, interval_hessian, interval_jacobian, Model, VehicleParams};

fn controller() -> Model {
    Model::controller(&VehicleParams::rexrov2().unwrap()).unwrap()
}

/// Angles up to ±1 rad (any yaw), twists of both signs, thrust within the hardware's limit.
fn point(rng: &mut Rng) -> ([f64; 12], [f64; 6], [f64; 3]) {
    let mut x = common::random_state(rng);
    x[3] = rng.uniform(-1.0, 1.0);
    x[4] = rng.uniform(-1.0, 1.0);
    x[5] = rng.uniform(-7.0, 7.0);
    let u = core::array::from_fn(|_| rng.uniform(-1540.0, 1540.0));
    let c = core::array::from_fn(|_| rng.uniform(-1.0, 1.0));
    (x, u, c)
}

#[test]
fn the_water_frame_integrates_the_models_equations_in_the_current() {
    let model = controller();
    let mut rng = Rng(41);
    for trial in 0..20 {
        let (x, u, c) = point(&mut rng);
        // 400 RK4 steps of 0.5 ms: both discretisations are at the flow to rounding
        let water = interval_in_current(&model, &x, &u, 0.2, 400, &c);
        let ground = generic::interval_in_current(&model, &x, &u, 0.2, 400, &c);
        for i in 0..12 {
            assert_close(
                &format!("trial {trial} F[{i}]"),
                water[i],
                ground[i],
                1e-11,
                1.0,
            );
        }
        // and at the controllers' 4 steps they differ by RK4's error only
        let water = interval_in_current(&model, &x, &u, 0.2, 4, &c);
        let ground = generic::interval_in_current(&model, &x, &u, 0.2, 4, &c);
        let moved = (0..12).map(|i| (water[i] - x[i]).abs()).fold(0.0, f64::max);
        for i in 0..12 {
            assert_close(
                &format!("trial {trial} F4[{i}]"),
                water[i],
                ground[i],
                1e-5,
                moved,
            );
        }
    }
}

#[test]
fn without_a_current_it_is_the_still_water_interval() {
    let model = controller();
    let mut rng = Rng(42);
    let (x, u, _) = point(&mut rng);
    let lambda: [f64; 12] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
    let z = [0.0; 3];
    assert_eq!(
        interval_in_current(&model, &x, &u, 0.2, 4, &z),
        interval(&model, &x, &u, 0.2, 4)
    );
    assert_eq!(
        interval_jacobian_in_current(&model, &x, &u, 0.2, 4, &z),
        interval_jacobian(&model, &x, &u, 0.2, 4)
    );
    assert_eq!(
        interval_hessian_in_current(&model, &x, &u, 0.2, 4, &lambda, &z),
        interval_hessian(&model, &x, &u, 0.2, 4, &lambda)
    );
}

#[test]
fn water_frame_jacobian_matches_central_differences() {
    let model = controller();
    let mut rng = Rng(43);
    for trial in 0..40 {
        let (x, u, c) = point(&mut rng);
        let n = [4, 1, 2][trial % 3];
        let jac = interval_jacobian_in_current(&model, &x, &u, 0.2, n, &c);
        assert_eq!(jac.x_next, interval_in_current(&model, &x, &u, 0.2, n, &c));
        for col in 0..18 {
            let ((xp, up), (xm, um), step) = central_pair(&x, &u, col, 1e-3);
            let fp = interval_in_current(&model, &xp, &up, 0.2, n, &c);
            let fm = interval_in_current(&model, &xm, &um, 0.2, n, &c);
            for r in 0..12 {
                let fd = (fp[r] - fm[r]) / (2.0 * step);
                let got = if col < 12 {
                    jac.a[(r, col)]
                } else {
                    jac.b[(r, col - 12)]
                };
                let floor = if col < 12 { 1.0 } else { 1e-4 };
                assert_close(
                    &format!("trial {trial} J[{r}][{col}]"),
                    got,
                    fd,
                    1e-6,
                    floor,
                );
            }
        }
    }
}

#[test]
fn water_frame_hessian_matches_central_differences_of_the_jacobian() {
    let model = controller();
    let mut rng = Rng(44);
    for trial in 0..30 {
        let (x, u, c) = point(&mut rng);
        let n = [4, 1, 3][trial % 3];
        let lambda: [f64; 12] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
        let (jac, hess) = interval_jacobian_hessian_in_current(&model, &x, &u, 0.2, n, &lambda, &c);
        assert_eq!(
            jac,
            interval_jacobian_in_current(&model, &x, &u, 0.2, n, &c)
        );
        assert_eq!(
            hess,
            interval_hessian_in_current(&model, &x, &u, 0.2, n, &lambda, &c)
        );
        assert_eq!(hess, hess.transpose(), "exactly symmetric");
        let grad = |x: &[f64; 12], u: &[f64; 6]| {
            lambda_gradient(
                &interval_jacobian_in_current(&model, x, u, 0.2, n, &c),
                &lambda,
            )
        };
        for col in 0..18 {
            let ((xp, up), (xm, um), step) = central_pair(&x, &u, col, 1e-4);
            let (gp, gm) = (grad(&xp, &up), grad(&xm, &um));
            let fd: Vec<f64> = (0..18).map(|r| (gp[r] - gm[r]) / (2.0 * step)).collect();
            let scale = fd
                .iter()
                .map(|v| v.abs())
                .chain((0..18).map(|r| hess[(r, col)].abs()))
                .fold(1e-9, f64::max);
            for (r, f) in fd.iter().enumerate() {
                assert_close(
                    &format!("trial {trial} H[{r}][{col}]"),
                    hess[(r, col)],
                    *f,
                    1e-5,
                    scale,
                );
            }
        }
    }
}
