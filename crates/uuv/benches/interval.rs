//! The controller model's shooting interval (dt 0.2 s, 4 RK4 substeps): value, Jacobian,
//! Hessian of λᵀF, by the analytic fast path (what `uuv::interval*` use for a controllers'
//! model) and by the generic dual-number reference, still and in a current. Run: `cargo bench
//! -p uuv --bench interval`.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use uuv::rk4::generic;
use uuv::{
    interval, interval_hessian, interval_jacobian, interval_jacobian_hessian, Model, VehicleParams,
};

fn bench(c: &mut Criterion) {
    let model = Model::controller(&VehicleParams::rexrov2().expect("preset")).expect("model");
    assert!(model.has_analytic_derivatives());
    let x = [
        30.0, 5.0, -3.0, 0.02, -0.03, 1.2, 0.25, 0.03, -0.02, 0.01, -0.02, 0.008,
    ];
    let u = [120.0, -40.0, 300.0, -280.0, 150.0, 90.0];
    let lambda = [
        1.0, -2.0, 0.5, 3.0, -1.0, 2.0, 0.3, 0.7, -0.4, 1.5, -2.5, 0.9,
    ];
    c.bench_function("state_derivative f64", |b| {
        b.iter(|| model.state_derivative(black_box(&x), black_box(&u), &[0.0; 3]))
    });
    c.bench_function("state_derivative_fast", |b| {
        b.iter(|| model.state_derivative_fast(black_box(&x), black_box(&u)))
    });
    c.bench_function("interval value (4 substeps)", |b| {
        b.iter(|| interval(&model, black_box(&x), black_box(&u), 0.2, 4))
    });
    c.bench_function("interval jacobian 12x18 (4 substeps)", |b| {
        b.iter(|| interval_jacobian(&model, black_box(&x), black_box(&u), 0.2, 4))
    });
    c.bench_function("interval hessian 18x18 (4 substeps)", |b| {
        b.iter(|| {
            interval_hessian(
                &model,
                black_box(&x),
                black_box(&u),
                0.2,
                4,
                black_box(&lambda),
            )
        })
    });
    c.bench_function("interval jacobian+hessian (4 substeps)", |b| {
        b.iter(|| {
            interval_jacobian_hessian(
                &model,
                black_box(&x),
                black_box(&u),
                0.2,
                4,
                black_box(&lambda),
            )
        })
    });
    // In a 0.5 m/s current: the water frame (the fast path with the chain rule) against the
    // dual-number reference.
    let current = [0.2, 0.45, 0.05];
    c.bench_function(
        "in current: jacobian+hessian, water frame (4 substeps)",
        |b| {
            b.iter(|| {
                uuv::rk4::interval_jacobian_hessian_in_current(
                    &model,
                    black_box(&x),
                    black_box(&u),
                    0.2,
                    4,
                    black_box(&lambda),
                    &current,
                )
            })
        },
    );
    c.bench_function("in current: jacobian+hessian, generic (4 substeps)", |b| {
        b.iter(|| {
            (
                generic::interval_jacobian_in_current(
                    &model,
                    black_box(&x),
                    black_box(&u),
                    0.2,
                    4,
                    &current,
                ),
                generic::interval_hessian_in_current(
                    &model,
                    black_box(&x),
                    black_box(&u),
                    0.2,
                    4,
                    black_box(&lambda),
                    &current,
                ),
            )
        })
    });
    c.bench_function("generic interval value (4 substeps)", |b| {
        b.iter(|| generic::interval(&model, black_box(&x), black_box(&u), 0.2, 4))
    });
    c.bench_function("generic interval jacobian (4 substeps)", |b| {
        b.iter(|| generic::interval_jacobian(&model, black_box(&x), black_box(&u), 0.2, 4))
    });
    c.bench_function("generic interval hessian (4 substeps)", |b| {
        b.iter(|| {
            generic::interval_hessian(
                &model,
                black_box(&x),
                black_box(&u),
                0.2,
                4,
                black_box(&lambda),
            )
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3)).warm_up_time(std::time::Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
