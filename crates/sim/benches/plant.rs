//! Plant speed: one 2 ms RK4 step (12 vehicle + 6 rotor states + energy) and a 7-minute
//! passive run (210 000 steps). Run: `cargo bench -p sim --bench plant`.

use criterion::{criterion_group, criterion_main, Criterion};
use sim::current::OceanCurrent;
use sim::plant::{Plant, PlantConfig};
use std::hint::black_box;
use uuv::VehicleParams;

fn bench(c: &mut Criterion) {
    let params = VehicleParams::rexrov2().expect("preset");
    let config = PlantConfig {
        current: OceanCurrent::horizontal(0.5, 90.0),
        ..PlantConfig::default()
    };
    let mut start = [0.0; 12];
    start[0] = 33.75;
    start[2] = -5.0;
    let cmd = [100.0, -50.0, 200.0, -200.0, 80.0, 60.0];
    let mut plant = Plant::new(&params, config, start).expect("plant");
    c.bench_function("plant step (2 ms, lag, current)", |b| {
        b.iter(|| plant.step(black_box(&cmd)).expect("finite"))
    });
    let mut group = c.benchmark_group("plant run");
    group.sample_size(10);
    group.bench_function("passive 420 s at 2 ms (210000 steps)", |b| {
        b.iter(|| {
            let mut p = Plant::new(&params, config, start).expect("plant");
            p.advance(&[0.0; 6], 420.0).expect("finite");
            black_box(p.state())
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
