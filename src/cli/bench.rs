//! `eompc bench solver`: time the MPC solver on the closed loop of the CasADi baseline
//! (`../shared/peers/casadi/bench.py`), so the two can be compared as a ratio on one machine.

use mpc::bench::{self, BenchOptions};
use mpc::{Variant, WarmStart};
use ocp::HessianMode;

use super::CliError;

/// Arguments of `eompc bench`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(subcommand)]
    what: What,
}

#[derive(clap::Subcommand, Debug)]
enum What {
    /// Warm-started closed loop of the paper's NLP (bench.py's arc, start offset, 1.6 s lookahead).
    Solver(SolverArgs),
}

#[derive(clap::Args, Debug)]
struct SolverArgs {
    /// Variant(s) to run: CO-MPC1, EO-MPC1, EO-MPC2, EO-MPC3, `all`, or EO-PF (the path
    /// follower on the Blue Endeavour inspection from its start, the controllers' model as
    /// the plant; of the options below only --steps, --json and --hessian apply to it).
    #[arg(long, default_value = "EO-MPC1")]
    variant: Vec<String>,
    /// Control steps (0.2 s each).
    #[arg(long, default_value_t = 300)]
    steps: usize,
    /// Print a JSON array, one object per variant.
    #[arg(long)]
    json: bool,
    /// Warm start: shift the primal point only (as the CasADi baseline) or primal and dual.
    #[arg(long, value_enum, default_value = "primal-dual")]
    warm: WarmArg,
    /// Second derivatives of the dynamics: exact or dropped (Gauss–Newton).
    #[arg(long, value_enum, default_value = "exact")]
    hessian: HessianArg,
    /// Target lookahead in seconds.
    #[arg(long, default_value_t = 1.6)]
    lookahead: f64,
    /// Real-time iteration: one Newton step per control instant (after a full first solve).
    #[arg(long)]
    rti: bool,
    /// Initial barrier parameter of warm starts (the solver's `mu_warm`).
    #[arg(long)]
    mu_warm: Option<f64>,
    /// Print the solver's iteration log of this control step (to standard error).
    #[arg(long, value_name = "STEP")]
    verbose_step: Option<usize>,
    /// Threads for the stages' derivatives: 1, or 2 (half the stages on a helper thread).
    #[arg(long, default_value_t = 1)]
    stage_threads: usize,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum WarmArg {
    Primal,
    PrimalDual,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum HessianArg {
    Exact,
    GaussNewton,
}

/// Run `eompc bench`.
pub fn run(args: Args) -> Result<(), CliError> {
    match args.what {
        What::Solver(a) => solver(a),
    }
}

fn solver(a: SolverArgs) -> Result<(), CliError> {
    let mut variants = Vec::new();
    let mut path_follower = false;
    for v in &a.variant {
        if v.eq_ignore_ascii_case("eo-pf") {
            path_follower = true;
        } else if v.eq_ignore_ascii_case("all") {
            variants.extend(Variant::ALL);
        } else {
            variants.push(
                v.parse::<Variant>()
                    .map_err(|e| CliError(format!("--variant: {e}")))?,
            );
        }
    }
    if a.steps == 0 {
        return Err(CliError("--steps must be at least 1".into()));
    }
    if !(a.lookahead.is_finite() && a.lookahead >= 0.0) {
        return Err(CliError(format!(
            "--lookahead must be a time ≥ 0 in seconds, got {}",
            a.lookahead
        )));
    }
    let params = super::load::vehicle_params(None)?;
    let model = uuv::Model::controller(&params).map_err(|e| CliError(e.to_string()))?;
    let power = uuv::power::PowerModel::from_params(&params);
    let mut reports = Vec::new();
    if path_follower {
        let r = eo_pf(&a, &params)?;
        if !a.json {
            print_line(&r);
        }
        reports.push(r);
    }
    for v in variants {
        let mut opts = BenchOptions::paper(v);
        opts.steps = a.steps;
        opts.lookahead = a.lookahead;
        opts.verbose_step = a.verbose_step;
        opts.settings.real_time_iteration = a.rti;
        opts.settings.stage_threads = a.stage_threads;
        opts.settings
            .validate()
            .map_err(|e| CliError(format!("--stage-threads: {e}")))?;
        if let Some(mu) = a.mu_warm {
            opts.settings.mu_warm = mu;
            opts.settings
                .validate()
                .map_err(|e| CliError(format!("--mu-warm: {e}")))?;
        }
        opts.warm = match a.warm {
            WarmArg::Primal => WarmStart::ShiftPrimal,
            WarmArg::PrimalDual => WarmStart::ShiftPrimalDual,
        };
        opts.settings.hessian = match a.hessian {
            HessianArg::Exact => HessianMode::Exact,
            HessianArg::GaussNewton => HessianMode::GaussNewton,
        };
        let r = bench::run(&model, &power, &opts).map_err(|e| CliError(e.to_string()))?;
        if !a.json {
            print_line(&r);
        }
        reports.push(r);
    }
    if a.json {
        println!(
            "{}",
            serde_json::to_string(&reports).map_err(|e| CliError(e.to_string()))?
        );
    }
    Ok(())
}

/// EO-PF on the Blue Endeavour inspection (its configuration with `--hessian`).
fn eo_pf(a: &SolverArgs, params: &uuv::VehicleParams) -> Result<bench::BenchReport, CliError> {
    let hessian = match a.hessian {
        HessianArg::Exact => "exact",
        HessianArg::GaussNewton => "gauss-newton",
    };
    let config = mpc::PathFollowerConfig::with_overrides(
        mpc::path_follower::EO_PF_TOML,
        "configs/controllers/eo-pf.toml",
        &[format!("solver.hessian=\"{hessian}\"")],
    )
    .map_err(|e| CliError(e.to_string()))?;
    let reference = sim::scenario::ReferenceSpec::Preset("blue-endeavour".into())
        .load()
        .map_err(|e| CliError(e.to_string()))?;
    let traj = reference
        .trajectory()
        .ok_or_else(|| CliError("the preset is not a path".into()))?;
    let geometry =
        trajectory::PathGeometry::from_trajectory(traj).map_err(|e| CliError(e.to_string()))?;
    mpc::bench_path::run_path_follower(params, config, geometry, a.steps)
        .map_err(|e| CliError(e.to_string()))
}

fn print_line(r: &bench::BenchReport) {
    println!(
                "{:8} median {:8.1} µs  p90 {:8.1}  p99 {:8.1}  max {:8.1}  it med {:4.1} max {:3}  fail {}  \
                 [deriv {:.1} / fact {:.1} / ls {:.1} µs, memo hits {:.0} %]  E {:.3} Wh  final err {:.4} m",
                r.variant, r.median_us, r.p90_us, r.p99_us, r.max_us, r.iterations_median, r.iterations_max,
                r.failures, r.derivatives_median_us, r.factorization_median_us, r.line_search_median_us,
                100.0 * r.interval_memo_hit_rate, r.energy_wh, r.final_position_error_m
            );
}
