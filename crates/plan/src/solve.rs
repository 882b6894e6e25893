//! One solve of the mission's NLP at a fixed duration, and what it gives: the plan, its
//! exact energy (Eq. 34 on the plan's thrust), the solver's report and the KKT residuals
//! recomputed outside the solver.

use mpc::inspection::Plan;
use ocp::{check_kkt, Iterate, KktReport, SolveInfo, Solver, Start};
use uuv::power::{total_power, PowerModel, JOULES_PER_WH};
use uuv::{NU, NX};

use mpc::inspection::path_nlp::{PathNlp, SIGMA, THRUST};

/// A solve at one duration.
#[derive(Clone, Debug)]
pub struct Solved {
    /// The duration T (s).
    pub duration_s: f64,
    /// The plan.
    pub plan: Plan,
    /// Σ_k h Σ_j P_j(f_k) with the exact Eq. 34 (Wh).
    pub energy_wh: f64,
    /// How the solve went.
    pub info: SolveInfo,
    /// The KKT residuals, recomputed from the problem's functions alone.
    pub kkt: KktReport,
}

impl Solved {
    /// Whether the solver met its tolerance (fully or acceptably).
    pub fn converged(&self) -> bool {
        self.info.status.is_success()
    }
}

/// Stage k's z_k with its thrusts in newtons, put into the NLP's unit
/// ([`PathNlp::thrust_unit`]) in place.
pub fn thrust_to_nlp_unit(z: &mut [f64], unit: f64) {
    if z.len() >= THRUST + NU {
        z[THRUST..THRUST + NU].iter_mut().for_each(|f| *f /= unit);
    }
}

/// Copy a starting point into the solver: `guess(k)` is stage k's z_k (owned or borrowed).
pub fn set_primal<G: AsRef<[f64]>>(solver: &mut Solver, stages: usize, guess: impl Fn(usize) -> G) {
    let layout = solver.layout().clone();
    let z = &mut solver.iterate_mut().z;
    for k in 0..=stages {
        let range = layout.z(k);
        let g = guess(k);
        let g = g.as_ref();
        z[range.start..range.start + g.len()].copy_from_slice(g);
    }
}

/// Solve `nlp` (its stage length set to T/N) from the solver's current point.
pub fn solve(
    nlp: &mut PathNlp,
    solver: &mut Solver,
    duration: f64,
    start: Start,
    power: &PowerModel,
) -> Solved {
    let stages = nlp.stages();
    nlp.set_stage_length(duration / stages as f64);
    let info = solver.solve(nlp, start);
    let kkt = check_kkt(nlp, &solver.kkt_point()).unwrap_or(KktReport {
        stationarity: f64::NAN,
        stationarity_relative: f64::NAN,
        primal: f64::NAN,
        complementarity: f64::NAN,
        objective: f64::NAN,
        stationarity_at: (0, 0),
    });
    let plan = extract(nlp, solver, power);
    let h = nlp.stage_length();
    let energy_wh = plan.power_w.iter().map(|p| p * h).sum::<f64>() / JOULES_PER_WH;
    Solved {
        duration_s: duration,
        plan,
        energy_wh,
        info,
        kkt,
    }
}

/// The solver's point as a plan.
pub fn extract(nlp: &PathNlp, solver: &Solver, power: &PowerModel) -> Plan {
    let stages = nlp.stages();
    let h = nlp.stage_length();
    let mut plan = Plan {
        t: Vec::with_capacity(stages + 1),
        sigma: Vec::with_capacity(stages + 1),
        states: Vec::with_capacity(stages + 1),
        thrust: Vec::with_capacity(stages),
        power_w: Vec::with_capacity(stages),
    };
    for k in 0..=stages {
        let x = solver.state(k);
        plan.t.push(k as f64 * h);
        plan.sigma.push(x[SIGMA]);
        plan.states.push(x[..NX].try_into().expect("12 states"));
        if k < stages {
            let u = solver.input(k);
            let f: [f64; NU] = std::array::from_fn(|j| u[j] * nlp.thrust_unit());
            plan.thrust.push(f);
            plan.power_w.push(total_power(power, &f));
        }
    }
    plan
}

/// A copy of the solver's whole point (to warm-start another solve of the same layout).
pub fn snapshot(solver: &Solver) -> Iterate {
    solver.iterate().clone()
}

/// Stage k's z_k of a solved point on `from_stages` stages, resampled for a grid of
/// `to_stages` (linear in the stage index; the inputs held).
pub fn resample(solver: &Solver, from_stages: usize, to_stages: usize, k: usize) -> Vec<f64> {
    let x = k as f64 * from_stages as f64 / to_stages as f64;
    let i = (x.floor() as usize).min(from_stages);
    let j = (i + 1).min(from_stages);
    let w = x - i as f64;
    let (a, b) = (solver.state(i), solver.state(j));
    let mut z: Vec<f64> = a.iter().zip(b).map(|(a, b)| a + w * (b - a)).collect();
    if k < to_stages {
        let u = solver.input(i.min(from_stages - 1));
        z.extend_from_slice(u);
    }
    z
}
