//! The receding-horizon shift with the last state simulated: after a solve, every stage takes
//! its successor's values and the new last state is F_{N−1}(x_{N−1}, u_{N−1}) — checked here
//! against the dynamics evaluated outside the solver, on a pendulum whose motion does not stop
//! (so the plain shift's repeated last state misses it).

use ocp::{EvalError, OcpProblem, Settings, Solver, StageDims, Start};

/// θ̈ = −sin θ + u, explicit Euler at h; cost Σ θ² + ω² + 0.1 u² (the stages' only cost, so the
/// optimum still moves at the horizon's end).
struct Pendulum {
    n: usize,
    h: f64,
}

impl Pendulum {
    fn step(&self, x: &[f64], u: f64) -> [f64; 2] {
        [x[0] + self.h * x[1], x[1] + self.h * (-x[0].sin() + u)]
    }
}

impl OcpProblem for Pendulum {
    fn horizon(&self) -> usize {
        self.n
    }
    fn dims(&self, k: usize) -> StageDims {
        StageDims {
            nx: 2,
            nu: if k < self.n { 1 } else { 0 },
            ng: 0,
        }
    }
    fn initial_state(&self, x0: &mut [f64]) {
        x0.copy_from_slice(&[1.0, 0.0]);
    }
    fn bounds(&self, _k: usize, _lo: &mut [f64], _hi: &mut [f64]) {}
    fn dynamics(
        &self,
        _k: usize,
        x: &[f64],
        u: &[f64],
        next: &mut [f64],
        jac: Option<&mut [f64]>,
    ) -> Result<(), EvalError> {
        next.copy_from_slice(&self.step(x, u[0]));
        if let Some(j) = jac {
            // column-major 2 × 3: [∂/∂θ ∂/∂ω ∂/∂u]
            j.copy_from_slice(&[1.0, -self.h * x[0].cos(), self.h, 1.0, 0.0, self.h]);
        }
        Ok(())
    }
    fn cost(
        &self,
        k: usize,
        x: &[f64],
        u: &[f64],
        grad: Option<&mut [f64]>,
    ) -> Result<f64, EvalError> {
        let uu = if k < self.n { u[0] } else { 0.0 };
        if let Some(g) = grad {
            g[0] = 2.0 * x[0];
            g[1] = 2.0 * x[1];
            if k < self.n {
                g[2] = 0.2 * uu;
            }
        }
        Ok(x[0] * x[0] + x[1] * x[1] + 0.1 * uu * uu)
    }
    fn add_cost_hessian(
        &self,
        k: usize,
        _x: &[f64],
        _u: &[f64],
        h: &mut [f64],
    ) -> Result<(), EvalError> {
        let nz = if k < self.n { 3 } else { 2 };
        h[0] += 2.0;
        h[nz + 1] += 2.0;
        if k < self.n {
            h[2 * nz + 2] += 0.2;
        }
        Ok(())
    }
    fn add_dynamics_hessian(
        &self,
        _k: usize,
        x: &[f64],
        _u: &[f64],
        pi: &[f64],
        h: &mut [f64],
    ) -> Result<bool, EvalError> {
        // ∂²(ω + h(−sin θ + u))/∂θ² = −h sin θ, weighted by the ω row's multiplier
        h[0] -= pi[1] * self.h * x[0].sin();
        Ok(true)
    }
}

fn solved(p: &Pendulum) -> Solver {
    let mut solver = Solver::new(p, Settings::default()).unwrap();
    let info = solver.solve(p, Start::Cold);
    assert!(info.status.is_success(), "{info:?}");
    solver
}

#[test]
fn the_simulated_shift_moves_every_stage_and_simulates_the_last_state() {
    let p = Pendulum { n: 8, h: 0.5 };
    let before = solved(&p);
    let n = p.n;
    let mut simulated = before.clone();
    simulated.shift_stages_simulated(&p);
    for k in 0..n {
        assert_eq!(simulated.state(k), before.state(k + 1), "x_{k}");
    }
    for k in 0..n - 1 {
        assert_eq!(simulated.input(k), before.input(k + 1), "u_{k}");
    }
    // the last interval: u_{N−1} repeated, x_N its successor under the dynamics
    assert_eq!(simulated.input(n - 1), before.input(n - 1));
    let expected = p.step(before.state(n), before.input(n - 1)[0]);
    let last = simulated.state(n);
    for i in 0..2 {
        assert!(
            (last[i] - expected[i]).abs() < 1e-15,
            "{last:?} vs {expected:?}"
        );
    }
    // the plain shift repeats x_N, which the still-moving optimum leaves a defect at
    let mut plain = before.clone();
    plain.shift_stages();
    let defect: f64 = (0..2)
        .map(|i| (plain.state(n)[i] - expected[i]).abs())
        .sum();
    assert!(defect > 1e-3, "defect {defect}");
}
