//! One Riccati factorisation + solve on the MPC's stage layout (N = 15, 12 or 18 states,
//! 6 or 0 inputs), with random well-conditioned data.

use criterion::{criterion_group, criterion_main, Criterion};
use ocp::layout::Layout;
use ocp::riccati::Riccati;
use ocp::{EvalError, OcpProblem, StageDims};
use std::hint::black_box;

/// Only the dimensions matter here.
struct Dims(Vec<StageDims>);

impl OcpProblem for Dims {
    fn horizon(&self) -> usize {
        self.0.len() - 1
    }
    fn dims(&self, k: usize) -> StageDims {
        self.0[k]
    }
    fn initial_state(&self, _x0: &mut [f64]) {}
    fn bounds(&self, _k: usize, _l: &mut [f64], _u: &mut [f64]) {}
    fn dynamics(
        &self,
        _k: usize,
        _x: &[f64],
        _u: &[f64],
        _n: &mut [f64],
        _j: Option<&mut [f64]>,
    ) -> Result<(), EvalError> {
        Ok(())
    }
    fn cost(
        &self,
        _k: usize,
        _x: &[f64],
        _u: &[f64],
        _g: Option<&mut [f64]>,
    ) -> Result<f64, EvalError> {
        Ok(0.0)
    }
    fn add_cost_hessian(
        &self,
        _k: usize,
        _x: &[f64],
        _u: &[f64],
        _h: &mut [f64],
    ) -> Result<(), EvalError> {
        Ok(())
    }
}

fn mpc_dims() -> Vec<StageDims> {
    (0..=15)
        .map(|k| match k {
            0..=4 => StageDims {
                nx: 12,
                nu: 6,
                ng: 0,
            },
            15 => StageDims {
                nx: 12,
                nu: 0,
                ng: 0,
            },
            _ => StageDims {
                nx: 18,
                nu: 0,
                ng: 0,
            },
        })
        .collect()
}

fn uniform_dims() -> Vec<StageDims> {
    (0..=15)
        .map(|k| StageDims {
            nx: 12,
            nu: if k < 15 { 6 } else { 0 },
            ng: 0,
        })
        .collect()
}

fn filled(layout: &Layout) -> Riccati {
    let mut r = Riccati::new(layout);
    let mut seed = 7u64;
    let mut rnd = move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    };
    for k in 0..=layout.horizon() {
        let nz = layout.dims[k].nz();
        let h = r.hess_mut(k);
        for j in 0..nz {
            for i in 0..nz {
                h[j * nz + i] = if i == j { 10.0 } else { 0.1 * rnd() };
            }
        }
        for j in 0..nz {
            for i in 0..j {
                h[j * nz + i] = h[i * nz + j];
            }
        }
        if k < layout.horizon() {
            let nxn = layout.dims[k + 1].nx;
            let jac = r.jac_mut(k);
            for (i, v) in jac.iter_mut().enumerate() {
                let (row, col) = (i % nxn, i / nxn);
                *v = if row == col { 1.0 } else { 0.05 * rnd() };
            }
        }
    }
    r
}

fn bench(c: &mut Criterion) {
    for (name, dims) in [("mpc layout", mpc_dims()), ("uniform 12x6", uniform_dims())] {
        let layout = Layout::of(&Dims(dims)).unwrap();
        let mut r = filled(&layout);
        let mut dz = vec![0.0; layout.nz_total()];
        let mut pi = vec![0.0; layout.nx_total()];
        c.bench_function(&format!("riccati factor+solve N=15 ({name})"), |b| {
            b.iter(|| {
                r.factor(&layout, 0.0).unwrap();
                r.solve(&layout, black_box(&mut dz), black_box(&mut pi));
            })
        });
        c.bench_function(&format!("riccati re-solve N=15 ({name})"), |b| {
            b.iter(|| r.resolve(&layout, black_box(&mut dz), black_box(&mut pi)))
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
