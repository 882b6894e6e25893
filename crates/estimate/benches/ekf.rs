//! One filter step (prediction over 0.2 s with its 21-direction Jacobian, then the twelve
//! scalar corrections): what the estimator adds to a control step.

use criterion::{criterion_group, criterion_main, Criterion};
use estimate::{Ekf, EstimatorConfig};
use std::hint::black_box;
use uuv::{Model, VehicleParams};

fn bench(c: &mut Criterion) {
    let model = Model::controller(&VehicleParams::rexrov2().expect("preset")).expect("model");
    let mut ekf = Ekf::new(&EstimatorConfig::default(), model).expect("filter");
    let mut y = [0.0; 12];
    y[0] = 33.75;
    y[2] = -5.0;
    y[6] = 0.2;
    let thrust = [100.0, -50.0, 200.0, -200.0, 80.0, 60.0];
    let mut t = 0.0;
    ekf.step(&y, t, &thrust);
    c.bench_function("ekf step (0.2 s, 2 substeps)", |b| {
        b.iter(|| {
            t += 0.2;
            black_box(ekf.step(black_box(&y), t, &thrust))
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
