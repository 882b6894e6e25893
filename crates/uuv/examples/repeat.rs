//! Calls one interval function many times, for `perf stat -e cycles:u` (cycles per call do not
//! depend on how busy the machine is, unlike wall time):
//! `cargo run -p uuv --release --example repeat -- jacobian 100000`.

use std::hint::black_box;
use uuv::rk4::generic;
use uuv::{interval, interval_hessian, interval_jacobian, Model, VehicleParams};

fn main() {
    let mut args = std::env::args().skip(1);
    let what = args.next().unwrap_or_else(|| "jacobian".into());
    let count: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(100_000);
    let model = Model::controller(&VehicleParams::rexrov2().expect("preset")).expect("model");
    let x = [
        30.0, 5.0, -3.0, 0.02, -0.03, 1.2, 0.25, 0.03, -0.02, 0.01, -0.02, 0.008,
    ];
    let u = [120.0, -40.0, 300.0, -280.0, 150.0, 90.0];
    let lambda = [
        1.0, -2.0, 0.5, 3.0, -1.0, 2.0, 0.3, 0.7, -0.4, 1.5, -2.5, 0.9,
    ];
    let mut sink = 0.0;
    for _ in 0..count {
        sink += match what.as_str() {
            "rates" => model.state_derivative_fast(black_box(&x), black_box(&u))[6],
            "rates-generic" => model.state_derivative(black_box(&x), black_box(&u), &[0.0; 3])[6],
            "value" => interval(&model, black_box(&x), black_box(&u), 0.2, 4)[6],
            "value-generic" => generic::interval(&model, black_box(&x), black_box(&u), 0.2, 4)[6],
            "jacobian" => interval_jacobian(&model, black_box(&x), black_box(&u), 0.2, 4).a[(6, 6)],
            "jacobian-generic" => {
                generic::interval_jacobian(&model, black_box(&x), black_box(&u), 0.2, 4).a[(6, 6)]
            }
            "hessian" => {
                interval_hessian(&model, black_box(&x), black_box(&u), 0.2, 4, &lambda)[(6, 6)]
            }
            other => {
                eprintln!("unknown function {other}: rates, rates-generic, value, value-generic, jacobian, jacobian-generic, hessian");
                std::process::exit(2);
            }
        };
    }
    println!("{sink}");
}
