//! Every exact derivative agrees with central finite differences at seeded random states.

mod common;

use common::{assert_close, fd_step, random_state, random_thrust, Rng};
use uuv::{interval, interval_hessian, interval_jacobian, Dual, Model, Real, VehicleParams};

fn controller() -> Model {
    Model::controller(&VehicleParams::rexrov2().unwrap()).unwrap()
}

fn plant() -> Model {
    Model::plant(&VehicleParams::rexrov2().unwrap()).unwrap()
}

/// z = (x, u) as one 18-vector.
fn split(z: &[f64; 18]) -> ([f64; 12], [f64; 6]) {
    let mut x = [0.0; 12];
    let mut u = [0.0; 6];
    x.copy_from_slice(&z[..12]);
    u.copy_from_slice(&z[12..]);
    (x, u)
}

fn join(x: &[f64; 12], u: &[f64; 6]) -> [f64; 18] {
    let mut z = [0.0; 18];
    z[..12].copy_from_slice(x);
    z[12..].copy_from_slice(u);
    z
}

/// Central differences of g at z, column j = ∂g/∂z_j.
fn central<const M: usize>(z: &[f64; 18], g: impl Fn(&[f64; 18]) -> [f64; M]) -> Vec<[f64; M]> {
    (0..18)
        .map(|j| {
            // thrust (~100 N) needs a larger step than the state: F is nearly linear in it and
            // a tiny step leaves only rounding noise of the ~30 m positions
            let h = if j < 12 {
                fd_step(z[j])
            } else {
                1e-3 * z[j].abs().max(1.0)
            };
            let mut zp = *z;
            let mut zm = *z;
            zp[j] += h;
            zm[j] -= h;
            let (gp, gm) = (g(&zp), g(&zm));
            core::array::from_fn(|i| (gp[i] - gm[i]) / (2.0 * h))
        })
        .collect()
}

/// Relative agreement of a derivative, scaled by the largest entry of its column.
fn check_column(what: &str, exact: &[f64], fd: &[f64]) {
    let scale = fd.iter().chain(exact).fold(0.0f64, |m, v| m.max(v.abs()));
    for (i, (e, f)) in exact.iter().zip(fd).enumerate() {
        assert_close(&format!("{what} row {i}"), *e, *f, 1e-6, scale.max(1e-9));
    }
}

#[test]
fn state_derivative_jacobian_matches_finite_differences() {
    let mut rng = Rng(11);
    for model in [controller(), plant()] {
        for trial in 0..20 {
            let z = join(&random_state(&mut rng), &random_thrust(&mut rng));
            let current = [rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9), 0.0];
            let dz: [Dual<f64, 18>; 18] = core::array::from_fn(|i| Dual::variable(z[i], i));
            let mut xd = [dz[0]; 12];
            xd.copy_from_slice(&dz[..12]);
            let mut ud = [dz[0]; 6];
            ud.copy_from_slice(&dz[12..]);
            let exact = model.state_derivative(&xd, &ud, &current);
            let fd = central(&z, |z| {
                let (x, u) = split(z);
                model.state_derivative(&x, &u, &current)
            });
            let value = {
                let (x, u) = split(&z);
                model.state_derivative(&x, &u, &current)
            };
            for i in 0..12 {
                assert_eq!(exact[i].re, value[i], "dual value = f64 value");
            }
            for (j, col) in fd.iter().enumerate() {
                let e: Vec<f64> = exact.iter().map(|d| d.eps[j]).collect();
                check_column(&format!("trial {trial} dh/dz{j}"), &e, col);
            }
        }
    }
}

#[test]
fn interval_jacobian_matches_finite_differences() {
    let model = controller();
    let mut rng = Rng(12);
    for trial in 0..20 {
        let x = random_state(&mut rng);
        let u = random_thrust(&mut rng);
        let jac = interval_jacobian(&model, &x, &u, 0.2, 4);
        let value = interval(&model, &x, &u, 0.2, 4);
        for (got, want) in jac.x_next.iter().zip(&value) {
            assert_close("x_next", *got, *want, 1e-14, 1e-12);
        }
        let fd = central(&join(&x, &u), |z| {
            let (x, u) = split(z);
            interval(&model, &x, &u, 0.2, 4)
        });
        for (j, col) in fd.iter().enumerate() {
            let exact: Vec<f64> = (0..12)
                .map(|i| {
                    if j < 12 {
                        jac.a[(i, j)]
                    } else {
                        jac.b[(i, j - 12)]
                    }
                })
                .collect();
            check_column(&format!("trial {trial} dF/dz{j}"), &exact, col);
        }
    }
}

#[test]
fn interval_hessian_matches_finite_differences_of_the_jacobian() {
    let model = controller();
    let mut rng = Rng(13);
    for trial in 0..8 {
        let x = random_state(&mut rng);
        let u = random_thrust(&mut rng);
        let lambda: [f64; 12] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
        let substeps = [4, 1, 3, 10][trial % 4];
        let hess = interval_hessian(&model, &x, &u, 0.2, substeps, &lambda);
        // gradient of λᵀF from the exact Jacobian, differenced
        let grad = |z: &[f64; 18]| -> [f64; 18] {
            let (x, u) = split(z);
            let j = interval_jacobian(&model, &x, &u, 0.2, substeps);
            common::lambda_gradient(&j, &lambda)
        };
        let fd = central(&join(&x, &u), grad);
        for (j, col) in fd.iter().enumerate() {
            let exact: Vec<f64> = (0..18).map(|i| hess[(i, j)]).collect();
            check_column(
                &format!("trial {trial} (substeps {substeps}) H col {j}"),
                &exact,
                col,
            );
        }
        let asym = (hess - hess.transpose()).abs().max();
        assert!(
            asym <= 1e-12 * hess.abs().max(),
            "Hessian symmetric, asym {asym}"
        );
    }
}

#[test]
fn jacobian_and_hessian_are_not_trivially_zero() {
    // Guards the FD tests against comparing zeros with zeros.
    let model = controller();
    let mut rng = Rng(14);
    let x = random_state(&mut rng);
    let u = random_thrust(&mut rng);
    let jac = interval_jacobian(&model, &x, &u, 0.2, 4);
    assert!(
        jac.b.abs().max() > 1e-5
            && (jac.a - nalgebra::SMatrix::<f64, 12, 12>::identity())
                .abs()
                .max()
                > 1e-3
    );
    let h = interval_hessian(&model, &x, &u, 0.2, 4, &[1.0; 12]);
    assert!(h.abs().max() > 1e-4, "Hessian {}", h.abs().max());
    // h ignores the position: its rows and columns are exactly zero
    assert_eq!(h.fixed_view::<3, 18>(0, 0).abs().max(), 0.0);
    assert_eq!(h.fixed_view::<18, 3>(0, 0).abs().max(), 0.0);
    // and the thrust enters nonlinearly through the node states (u-u block not zero)
    assert!(h.fixed_view::<6, 6>(12, 12).abs().max() > 0.0);
}

fn check_scalar_function(
    name: &str,
    f: impl Fn(Dual<f64, 1>) -> Dual<f64, 1>,
    g: impl Fn(f64) -> f64,
    xs: &[f64],
) {
    for &x in xs {
        let d = f(Dual::variable(x, 0));
        assert_close(&format!("{name} value at {x}"), d.re, g(x), 1e-15, 1e-300);
        let h = 1e-6 * x.abs().max(1.0);
        let fd = (g(x + h) - g(x - h)) / (2.0 * h);
        assert_close(&format!("{name}' at {x}"), d.eps[0], fd, 1e-7, 1.0);
    }
}

#[test]
fn dual_elementary_functions() {
    let xs = [-1.3, -0.2, 0.4, 1.1];
    check_scalar_function("sin", |d| d.sin(), f64::sin, &xs);
    check_scalar_function("cos", |d| d.cos(), f64::cos, &xs);
    check_scalar_function("tan", |d| d.tan(), f64::tan, &xs);
    check_scalar_function(
        "sqrt",
        |d| (d * d + 0.5).sqrt(),
        |x| (x * x + 0.5).sqrt(),
        &xs,
    );
    check_scalar_function("recip", |d| d.recip(), f64::recip, &xs);
    check_scalar_function(
        "div",
        |d| d.sin() / (d * d + 1.0),
        |x| x.sin() / (x * x + 1.0),
        &xs,
    );
    check_scalar_function("abs", |d| d.abs() * 3.0 - 1.0, |x| x.abs() * 3.0 - 1.0, &xs);
    // Second derivative from nested duals: d²/dx² (x³ sin x)
    let x = 0.7f64;
    let d = Dual::<Dual<f64, 1>, 1> {
        re: Dual::variable(x, 0),
        eps: [Dual::constant(1.0)],
    };
    let y = d * d * d * d.sin();
    let exact2 = 6.0 * x * x.sin() + 6.0 * x * x * x.cos() - x * x * x * x.sin();
    assert_close(
        "nested second derivative",
        y.eps[0].eps[0],
        exact2,
        1e-14,
        1e-12,
    );
}
