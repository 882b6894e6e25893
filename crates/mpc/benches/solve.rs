//! One full solve of the paper's EO-MPC1 NLP: warm-started from the previous step of the
//! bench.py closed loop (the solver's normal work), and cold-started as the IPOPT fixtures.

use criterion::{criterion_group, criterion_main, Criterion};
use mpc::bench::arc_reference;
use mpc::{Formulation, MpcSolver, Variant, WarmStart};
use ocp::{HessianMode, Settings};
use uuv::{Model, VehicleParams};

fn closed_loop_point(mpc: &mut MpcSolver, model: &Model, steps: usize) -> [f64; 12] {
    let mut x = arc_reference(0.0);
    x[6..].iter_mut().for_each(|v| *v = 0.0);
    x[0] += 0.5;
    x[2] -= 0.2;
    for k in 0..steps {
        let t = k as f64 * 0.2;
        mpc.nlp_mut().set_initial_state(&x);
        mpc.nlp_mut().set_constant_target(&arc_reference(t + 1.6));
        let warm = if k == 0 {
            WarmStart::Cold
        } else {
            WarmStart::ShiftPrimalDual
        };
        let info = mpc.solve(warm);
        assert!(info.status.is_success());
        x = uuv::interval(model, &x, &mpc.thrust(0), 0.2, 4);
    }
    x
}

fn bench(c: &mut Criterion) {
    let params = VehicleParams::rexrov2().unwrap();
    let model = Model::controller(&params).unwrap();
    for (name, hessian) in [
        ("exact", HessianMode::Exact),
        ("gauss-newton", HessianMode::GaussNewton),
    ] {
        let settings = Settings {
            hessian,
            ..Settings::default()
        };
        let mut mpc =
            MpcSolver::new(model.clone(), Formulation::paper(Variant::EoMpc1), settings).unwrap();
        // Step 100 of the closed loop, then re-solve that step from the same warm start.
        let x = closed_loop_point(&mut mpc, &model, 100);
        mpc.nlp_mut().set_initial_state(&x);
        mpc.nlp_mut()
            .set_constant_target(&arc_reference(100.0 * 0.2 + 1.6));
        let warm = mpc.solver().iterate().clone();
        c.bench_function(
            &format!("EO-MPC1 warm-started solve ({name} Hessian)"),
            |b| {
                b.iter(|| {
                    *mpc.solver_mut().iterate_mut() = warm.clone();
                    mpc.solve(WarmStart::ShiftPrimalDual)
                })
            },
        );
    }
    let mut mpc = MpcSolver::new(
        model.clone(),
        Formulation::paper(Variant::EoMpc1),
        Settings::default(),
    )
    .unwrap();
    let mut s = arc_reference(0.0);
    s[6..].iter_mut().for_each(|v| *v = 0.0);
    s[0] += 0.5;
    mpc.nlp_mut().set_initial_state(&s);
    mpc.nlp_mut().set_constant_target(&arc_reference(1.6));
    c.bench_function("EO-MPC1 cold solve (exact Hessian)", |b| {
        b.iter(|| {
            mpc.reset();
            mpc.solve(WarmStart::Cold)
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
