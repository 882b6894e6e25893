//! The closed loop of `../shared/peers/casadi/bench.py`, for timing our solver on the same
//! work as CasADi + IPOPT: an arc of radius 33.75 m at 0.28 m/s descending 0.01 m/s, a start
//! 0.5 m off in x and 0.2 m low at rest, the target = reference 1.6 s ahead, the controller
//! model itself as the plant (4 RK4 substeps per 0.2 s, zero-order hold), warm start by
//! shifting, and Algorithm 5's failure handling as bench.py has it.

use std::time::Instant;

use ocp::Settings;
use serde::Serialize;
use uuv::power::{total_power, PowerModel};
use uuv::Model;

use crate::formulation::Formulation;
use crate::mpc_solver::{MpcError, MpcSolver, WarmStart};
use crate::variant::Variant;
use uuv::{NU, NX};

/// Radius of the reference arc (m).
pub const RADIUS: f64 = 33.75;
/// Speed along the arc (m/s).
pub const SPEED: f64 = 0.28;
/// Descent rate (m/s).
pub const DESCENT: f64 = 0.01;

/// The bench's reference state at time t (bench.py `reference`).
pub fn arc_reference(t: f64) -> [f64; NX] {
    let om = SPEED / RADIUS;
    let a = om * t;
    let mut s = [0.0; NX];
    s[0] = RADIUS * a.cos();
    s[1] = RADIUS * a.sin();
    s[2] = -1.0 - DESCENT * t;
    s[5] = a + std::f64::consts::FRAC_PI_2;
    s[6] = SPEED;
    s[8] = -DESCENT;
    s[11] = om;
    s
}

/// Options of the bench.
#[derive(Clone, Debug)]
pub struct BenchOptions {
    /// Control steps (0.2 s each).
    pub steps: usize,
    /// Target lookahead (s).
    pub lookahead: f64,
    /// Radial start offset (m).
    pub x0_offset: f64,
    /// Warm start.
    pub warm: WarmStart,
    /// Solver settings.
    pub settings: Settings,
    /// The formulation (variant, options); the paper's by default.
    pub formulation: Formulation,
    /// Print the solver's iteration log for this step.
    pub verbose_step: Option<usize>,
}

impl BenchOptions {
    /// bench.py's defaults for a variant: 300 steps, lookahead 1.6 s, offset 0.5 m.
    pub fn paper(variant: Variant) -> Self {
        BenchOptions {
            steps: 300,
            lookahead: 1.6,
            x0_offset: 0.5,
            warm: WarmStart::ShiftPrimalDual,
            settings: Settings::default(),
            formulation: Formulation::paper(variant),
            verbose_step: None,
        }
    }
}

/// Per-step record of the bench.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct BenchStep {
    /// Solve wall time (µs), everything inside the solver.
    pub solve_us: f64,
    /// Of which: derivative evaluation (µs).
    pub derivatives_us: f64,
    /// Of which: Riccati factorisation and solves (µs).
    pub factorization_us: f64,
    /// Of which: line search (µs).
    pub line_search_us: f64,
    /// Interior-point iterations.
    pub iterations: usize,
    /// Whether the solve succeeded.
    pub ok: bool,
}

/// Summary of one variant's bench.
#[derive(Clone, Debug, Serialize)]
pub struct BenchReport {
    /// Variant name.
    pub variant: String,
    /// Steps run.
    pub steps: usize,
    /// Median solve time (µs).
    pub median_us: f64,
    /// 90th percentile (µs).
    pub p90_us: f64,
    /// 99th percentile (µs).
    pub p99_us: f64,
    /// Largest (µs).
    pub max_us: f64,
    /// Median iterations.
    pub iterations_median: f64,
    /// Largest iteration count.
    pub iterations_max: usize,
    /// Failed solves.
    pub failures: usize,
    /// Median of the derivative-evaluation part (µs).
    pub derivatives_median_us: f64,
    /// Median of the factorisation part (µs).
    pub factorization_median_us: f64,
    /// Median of the line-search part (µs).
    pub line_search_median_us: f64,
    /// Thruster energy of the run (Wh, Eq. 35).
    pub energy_wh: f64,
    /// Position error at the end (m).
    pub final_position_error_m: f64,
    /// Wall time of the whole loop (s).
    pub wall_s: f64,
    /// Share of the shooting intervals' derivative requests answered by the memo of exact
    /// inputs (the shifted warm start's stages).
    pub interval_memo_hit_rate: f64,
    /// The per-step records.
    #[serde(skip)]
    pub records: Vec<BenchStep>,
}

/// q-quantile of a sorted slice (linear interpolation, as numpy's default).
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let pos = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
    sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo as f64)
}

/// Run the bench loop.
pub fn run(
    model: &Model,
    power: &PowerModel,
    opts: &BenchOptions,
) -> Result<BenchReport, MpcError> {
    let form = opts.formulation.clone();
    let (dt, substeps) = (form.interval, form.substeps);
    let base_bound = form.thrust_bound;
    let mut mpc = MpcSolver::new(model.clone(), form.clone(), opts.settings.clone())?;
    let mut x = arc_reference(0.0);
    x[6..].iter_mut().for_each(|v| *v = 0.0);
    x[0] += opts.x0_offset;
    x[2] -= 0.2;
    let mut f_prev = [0.0; NU];
    let (mut relax_s, mut relax_c) = (1.0f64, 1.0f64);
    let mut records = Vec::with_capacity(opts.steps);
    let mut energy_j = 0.0;
    let mut warm = WarmStart::Cold;
    let t0 = Instant::now();
    for k in 0..opts.steps {
        let t = k as f64 * dt;
        let target = arc_reference(t + opts.lookahead);
        {
            let nlp = mpc.nlp_mut();
            nlp.set_initial_state(&x);
            nlp.set_constant_target(&target);
            nlp.set_previous_thrust(&f_prev);
            nlp.set_relaxation(relax_s, base_bound * relax_c);
        }
        let verbose = opts.verbose_step == Some(k);
        if verbose || opts.verbose_step.is_some_and(|s| s + 1 == k) {
            let mut st = mpc.solver().settings().clone();
            st.verbose = verbose;
            mpc.solver_mut().set_settings(st).map_err(MpcError::Setup)?;
        }
        let info = mpc.solve(warm);
        let ok = info.status.is_success() || info.status == ocp::Status::RealTimeStep;
        records.push(BenchStep {
            solve_us: info.timing.total * 1e6,
            derivatives_us: info.timing.derivatives * 1e6,
            factorization_us: info.timing.factorization * 1e6,
            line_search_us: info.timing.line_search * 1e6,
            iterations: info.iterations,
            ok,
        });
        let f = if ok {
            relax_s = 1.0;
            relax_c = 1.0;
            warm = opts.warm;
            mpc.thrust(0)
        } else {
            // Algorithm 5 as bench.py: zero thrust, relax the bounds by 5 %, restart cold.
            relax_s = (relax_s * 1.05).min(1.2);
            relax_c = (relax_c * 1.05).min(1540.0 / base_bound);
            mpc.reset();
            warm = WarmStart::Cold;
            [0.0; NU]
        };
        energy_j += total_power(power, &f) * dt;
        x = uuv::interval(model, &x, &f, dt, substeps);
        f_prev = f;
    }
    let wall_s = t0.elapsed().as_secs_f64();
    let reference = arc_reference(opts.steps as f64 * dt);
    let final_position_error_m = ((x[0] - reference[0]).powi(2)
        + (x[1] - reference[1]).powi(2)
        + (x[2] - reference[2]).powi(2))
    .sqrt();
    let memo = {
        let (lookups, hits) = mpc.nlp().interval_cache_stats();
        hits as f64 / (lookups.max(1)) as f64
    };
    Ok(BenchReport::of_records(
        form.variant.name(),
        records,
        RunTotals {
            energy_wh: energy_j / 3600.0,
            final_position_error_m,
            wall_s,
            interval_memo_hit_rate: memo,
        },
    ))
}

/// What a bench run adds to its per-step records.
#[derive(Clone, Copy, Debug)]
pub struct RunTotals {
    /// Thruster energy (Wh).
    pub energy_wh: f64,
    /// Position error at the end (m).
    pub final_position_error_m: f64,
    /// Wall time of the loop (s).
    pub wall_s: f64,
    /// Share of interval-derivative requests the memo answered (NaN without one).
    pub interval_memo_hit_rate: f64,
}

impl BenchReport {
    /// The summary of a run's per-step records (medians, quantiles, failures).
    pub fn of_records(variant: &str, records: Vec<BenchStep>, totals: RunTotals) -> Self {
        let sorted = |f: &dyn Fn(&BenchStep) -> f64| {
            let mut v: Vec<f64> = records.iter().map(f).collect();
            v.sort_by(|a, b| a.total_cmp(b));
            v
        };
        let times = sorted(&|r| r.solve_us);
        let iters = sorted(&|r| r.iterations as f64);
        BenchReport {
            variant: variant.to_string(),
            steps: records.len(),
            median_us: quantile(&times, 0.5),
            p90_us: quantile(&times, 0.9),
            p99_us: quantile(&times, 0.99),
            max_us: *times.last().unwrap_or(&f64::NAN),
            iterations_median: quantile(&iters, 0.5),
            iterations_max: iters.last().copied().unwrap_or(0.0) as usize,
            failures: records.iter().filter(|r| !r.ok).count(),
            derivatives_median_us: quantile(&sorted(&|r| r.derivatives_us), 0.5),
            factorization_median_us: quantile(&sorted(&|r| r.factorization_us), 0.5),
            line_search_median_us: quantile(&sorted(&|r| r.line_search_us), 0.5),
            energy_wh: totals.energy_wh,
            final_position_error_m: totals.final_position_error_m,
            wall_s: totals.wall_s,
            interval_memo_hit_rate: totals.interval_memo_hit_rate,
            records,
        }
    }
}
