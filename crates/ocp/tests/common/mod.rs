//! Shared helpers of the solver tests: solve, then check the point independently.
#![allow(dead_code)]

use ocp::{check_kkt, KktReport, OcpProblem, Settings, SolveInfo, Solver, Start};

/// Solve from the given primal guess (flat per stage: x then u) and return the info, the
/// independent KKT report and the solver.
pub fn solve<P: OcpProblem>(
    problem: &P,
    settings: Settings,
    guess: &[Vec<f64>],
) -> (SolveInfo, KktReport, Solver) {
    let mut solver = Solver::new(problem, settings).expect("solver setup");
    let lay = solver.layout().clone();
    for (k, g) in guess.iter().enumerate() {
        solver.iterate_mut().z[lay.z(k)].copy_from_slice(g);
    }
    let info = solver.solve(problem, Start::Cold);
    let kkt = check_kkt(problem, &solver.kkt_point()).expect("kkt evaluation");
    (info, kkt, solver)
}

/// Assert a converged point satisfies the KKT conditions to `tol` (relative stationarity).
pub fn assert_kkt(kkt: &KktReport, tol: f64) {
    assert!(kkt.primal <= tol, "primal residual {} > {tol}", kkt.primal);
    assert!(
        kkt.stationarity_relative <= tol,
        "stationarity {} > {tol}",
        kkt.stationarity_relative
    );
    assert!(
        kkt.complementarity <= tol,
        "complementarity {} > {tol}",
        kkt.complementarity
    );
}
