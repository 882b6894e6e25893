//! `eompc plan`: the whole inspection as one optimal-control problem (crate `plan`) — its
//! energy is the bound a closed loop is judged against. Prints a summary (or `--json`), and
//! with `--out` writes `plan.csv`, `plan.json`, `plan.toml` (every setting used) and figures.

use std::path::{Path, PathBuf};

use plan::{check_plan, Mission, PlanConfig, PlanSummary};
use sim::scenario::ReferenceSpec;

use super::output::{json, write_atomically};
use super::{parse, CliError};

/// Arguments of `eompc plan`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// A known, constant ocean current the plan uses [m/s] [default 0].
    #[arg(long, value_name = "SPEED", value_parser = parse::non_negative, allow_negative_numbers = true)]
    pub current: Option<f64>,
    /// Direction the current flows toward [degrees from +x toward +y] [default 90, the study's +y].
    #[arg(long, value_name = "DEG", value_parser = parse::finite, allow_negative_numbers = true)]
    pub current_direction: Option<f64>,
    /// The planner's configuration (TOML) instead of the embedded `configs/plan.toml`.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Override one field, e.g. `--set inspection.heading_band_deg=30` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Vehicle parameter file (TOML) instead of the embedded RexROV 2 preset (its net
    /// buoyancy is the trim the plan pays for).
    #[arg(long, value_name = "FILE")]
    pub vehicle: Option<PathBuf>,
    /// Trajectory preset whose path to inspect [default blue-endeavour].
    #[arg(long, value_name = "NAME", conflicts_with = "waypoints")]
    pub trajectory: Option<String>,
    /// Waypoint file (YAML or TOML) whose path to inspect instead of a preset.
    #[arg(long, value_name = "FILE")]
    pub waypoints: Option<PathBuf>,
    /// Also solve on a grid twice as fine, from the plan, and report the change of energy.
    #[arg(long)]
    pub refine: bool,
    /// Write plan.csv, plan.json, plan.toml and figures/ into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print one JSON object instead of the summary.
    #[arg(long)]
    pub json: bool,
}

/// The planner's configuration: the embedded one or `file`, with `overrides`.
pub fn plan_config(file: Option<&Path>, overrides: &[String]) -> Result<PlanConfig, CliError> {
    let (text, source) = match file {
        Some(p) => (
            std::fs::read_to_string(p)
                .map_err(|e| CliError::context(format!("cannot read {}", p.display()), e))?,
            p.display().to_string(),
        ),
        None => (
            plan::config::PLAN_TOML.to_string(),
            "configs/plan.toml".to_string(),
        ),
    };
    PlanConfig::with_overrides(&text, &source, overrides).map_err(|e| CliError(e.to_string()))
}

/// The mission of the command line: the path, the vehicle, the current, the budget.
pub fn mission(
    config: &PlanConfig,
    reference: &ReferenceSpec,
    params: uuv::VehicleParams,
    current: [f64; 2],
) -> Result<(Mission, trajectory::Trajectory), CliError> {
    let loaded = reference.load().map_err(|e| CliError(e.to_string()))?;
    let traj = loaded
        .trajectory()
        .ok_or_else(|| CliError("a plan needs a path, not a held pose".into()))?
        .clone();
    let geometry = trajectory::PathGeometry::from_trajectory(&traj)
        .map_err(|e| CliError::context("path", e))?;
    let current_world =
        sim::current::OceanCurrent::horizontal(current[0], current[1]).velocity_world();
    let mission = Mission {
        geometry,
        params,
        current_world,
        time_budget_s: config.inspection.time_budget_s.unwrap_or(traj.duration()),
    };
    Ok((mission, traj))
}

/// A plan as `eompc plan` makes it: the configuration used, the path, the outcome and its
/// summary. The Python binding's `plan` returns this same computation.
pub struct Planned {
    /// The planner's configuration, every field as used.
    pub config: PlanConfig,
    /// The path's timed reference (for the figures).
    pub trajectory: trajectory::Trajectory,
    /// The solve and how it was found.
    pub outcome: plan::PlanOutcome,
    /// What `--json` prints.
    pub summary: PlanSummary,
    /// The current: speed (m/s) and direction (degrees from +x toward +y).
    pub current: [f64; 2],
}

/// Solve, check (and with `--refine` refine) the plan `args` ask for.
pub fn compute(args: &Args) -> Result<Planned, CliError> {
    let config = plan_config(args.config.as_deref(), &args.set)?;
    let params = super::load::vehicle_params(args.vehicle.as_deref())?;
    let reference = match (&args.waypoints, &args.trajectory) {
        (Some(p), _) => ReferenceSpec::Waypoints(p.clone()),
        (None, Some(name)) => ReferenceSpec::Preset(name.clone()),
        (None, None) => ReferenceSpec::Preset("blue-endeavour".into()),
    };
    let current = [
        args.current.unwrap_or(0.0),
        args.current_direction.unwrap_or(90.0),
    ];
    let (mission, trajectory) = mission(&config, &reference, params, current)?;
    let outcome = plan::plan(&config, &mission).map_err(|e| CliError(e.to_string()))?;
    let model = uuv::Model::controller(&mission.params).map_err(|e| CliError(e.to_string()))?;
    let plan = &outcome.solved.plan;
    let check = check_plan(
        plan,
        &mission.geometry,
        &model,
        &mission.current_world,
        config.grid.substeps,
    );
    let refinement = if args.refine {
        Some(
            plan::refine(&config, &mission, plan, outcome.solved.energy_wh, 2)
                .map_err(|e| CliError(e.to_string()))?,
        )
    } else {
        None
    };
    let summary = PlanSummary::new(&config, &mission, &outcome, &check, refinement.as_ref());
    Ok(Planned {
        config,
        trajectory,
        outcome,
        summary,
        current,
    })
}

/// The error of a plan whose solve did not converge (what it reached is still written).
pub fn not_converged(planned: &Planned) -> Option<CliError> {
    (!planned.outcome.solved.converged()).then(|| {
        CliError(format!(
            "the plan's solve did not converge ({}, {} iterations); what it reached is written \
             but is not an optimum",
            planned.summary.status, planned.summary.iterations
        ))
    })
}

/// Run `eompc plan`.
pub fn run(args: Args) -> Result<(), CliError> {
    let planned = compute(&args)?;
    let summary = &planned.summary;
    if let Some(dir) = &args.out {
        write_plan(
            dir,
            &planned.config,
            summary,
            &planned.outcome.solved.plan,
            &planned.trajectory,
        )?;
    }
    if args.json {
        print!("{}", json(summary)?);
    } else {
        print_summary(summary, planned.current);
    }
    match not_converged(&planned) {
        Some(err) => Err(err),
        None => Ok(()),
    }
}

fn print_summary(s: &PlanSummary, current: [f64; 2]) {
    println!(
        "plan: {:.3} Wh over {:.1} s (budget {:.1} s), {:.2} m of path ({:.4} Wh/m), current {} m/s toward {}°",
        s.energy_wh, s.duration_s, s.time_budget_s, s.path_length_m, s.energy_per_metre_wh, current[0], current[1]
    );
    println!(
        "  solve: {} stages, {} in {} iterations, {:.1} s; KKT residual {:.1e} (stationarity {:.1e}, primal {:.1e}, complementarity {:.1e})",
        s.stages, s.status, s.iterations, s.solve_time_s, s.kkt_residual, s.kkt_stationarity_relative, s.kkt_primal, s.kkt_complementarity
    );
    println!(
        "  limits on the plan: cross-track {:.3} m, speed {:.4} m/s, heading {:.2}°, roll/pitch {:.2}°, thrust {:.0} N; {}",
        s.max_cross_track_m,
        s.max_ground_speed_mps,
        s.max_heading_error_deg,
        s.max_roll_pitch_deg,
        s.max_thrust_n,
        if s.violations.is_empty() { "none broken".to_string() } else { format!("broken: {}", s.violations.join("; ")) }
    );
    if let Some(r) = &s.refinement {
        println!(
            "  grid check: {} stages give {:.3} Wh ({:+.3} %), {}",
            r.stages,
            r.energy_wh,
            100.0 * r.relative_change,
            r.status
        );
    }
}

fn write_plan(
    dir: &Path,
    config: &PlanConfig,
    summary: &PlanSummary,
    plan: &mpc::inspection::Plan,
    traj: &trajectory::Trajectory,
) -> Result<(), CliError> {
    let figures = dir.join("figures");
    std::fs::create_dir_all(&figures).map_err(|e| CliError::context(figures.display(), e))?;
    plan.write_csv(&dir.join("plan.csv"))
        .map_err(|e| CliError::context(dir.join("plan.csv").display(), e))?;
    write_atomically(&dir.join("plan.json"), &json(summary)?)?;
    let text = toml::to_string(config).map_err(|e| CliError(e.to_string()))?;
    write_atomically(
        &dir.join("plan.toml"),
        &format!("# the planner's configuration of this plan, every field as it was used\n{text}"),
    )?;
    let note = format!(
        "{:.2} Wh over {:.1} s, {} stages",
        summary.energy_wh, summary.duration_s, summary.stages
    );
    let pen = trajectory::site::Site::blue_endeavour()
        .map_err(|e| CliError(e.to_string()))?
        .net_pen;
    let path: Vec<[f64; 3]> = traj.sample(0.25).iter().map(|r| r.position()).collect();
    let save = |e: report::ReportError| CliError(e.to_string());
    report::save(
        &report::plan::speed_along_path(plan, config.inspection.max_ground_speed_mps, &note),
        &figures,
        "speed_along_path",
    )
    .map_err(save)?;
    report::save(&report::plan::power(plan, &note), &figures, "power").map_err(save)?;
    report::save(
        &report::plan::top_view(plan, path, &pen, &note),
        &figures,
        "top_view",
    )
    .map_err(save)?;
    Ok(())
}
