//! `eompc reproduce`: the study's experiment end to end — the 4 controllers × 3 currents on the
//! Blue Endeavour preset, in parallel, then tables, figures and a report.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use mpc::{Controller, Variant};
use serde::Serialize;
use sim::closed_loop::{self, Metrics, Policy, RunOutput, Scenario};
use sim::current::OceanCurrent;
use sim::plant::PlantConfig;

use super::closed_loop::{
    controller_config, load_trajectory, progress_bar, write_run, write_run_mcap,
};
use super::{write_atomically, CliError};

/// Arguments of `eompc reproduce`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Output folder.
    #[arg(long, value_name = "DIR", default_value = "out/reproduce")]
    pub out: PathBuf,
    /// Parallel runs (default: the number of cores).
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// Override a field of every controller's configuration, e.g. `--set solver.tol=1e-6`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Current speeds along +y (m/s), comma-separated.
    #[arg(
        long,
        value_name = "LIST",
        default_value = "0.0,0.5,0.9",
        value_delimiter = ','
    )]
    pub currents: Vec<f64>,
    /// Controllers to run (default all four).
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    pub controllers: Vec<String>,
    /// Simulated time of each run (s); default: the whole trajectory.
    #[arg(long, value_name = "S")]
    pub duration: Option<f64>,
    /// Trajectory preset.
    #[arg(long, value_name = "NAME", default_value = "blue-endeavour")]
    pub trajectory: String,
    /// Show progress (default: when standard error is a terminal).
    #[arg(long)]
    pub progress: bool,
    /// Also record each run as `run.mcap` in its folder (ROS 2 messages: Foxglove, `ros2 bag`).
    #[arg(long)]
    pub mcap: bool,
}

/// One object of `summary.json`.
#[derive(Serialize)]
struct SummaryEntry<'a> {
    controller: &'a str,
    current_mps: f64,
    #[serde(flatten)]
    metrics: &'a Metrics,
}

/// One run of the experiment.
pub struct Run {
    /// The controller.
    pub variant: Variant,
    /// Current speed along +y (m/s).
    pub current_mps: f64,
    /// Its log and metrics.
    pub output: RunOutput,
    /// Wall time of the run (s).
    pub wall_s: f64,
}

fn run_dir(out: &Path, v: Variant, current: f64) -> PathBuf {
    out.join("runs")
        .join(format!("{}-current-{current:.1}", v.slug()))
}

/// Run `eompc reproduce`.
pub fn run(args: Args) -> Result<(), CliError> {
    let variants: Vec<Variant> = if args.controllers.is_empty() {
        Variant::ALL.to_vec()
    } else {
        args.controllers
            .iter()
            .map(|s| {
                s.parse::<Variant>()
                    .map_err(|e| CliError(format!("--controllers: {e}")))
            })
            .collect::<Result<_, _>>()?
    };
    if let Some(c) = args
        .currents
        .iter()
        .find(|c| !(c.is_finite() && **c >= 0.0))
    {
        return Err(CliError(format!(
            "--currents: each speed must be ≥ 0 m/s, got {c}"
        )));
    }
    if let Some(d) = args.duration {
        if !(d.is_finite() && d > 0.0) {
            return Err(CliError(format!("--duration must be positive, got {d}")));
        }
    }
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    if jobs == 0 {
        return Err(CliError("--jobs must be at least 1".into()));
    }
    // Everything that can fail on input is checked before the runs start.
    let params = super::vehicle_params(None)?;
    let traj = load_trajectory(&args.trajectory, None)?;
    let configs: Vec<_> = variants
        .iter()
        .map(|v| controller_config(*v, None, &args.set).map(|c| (*v, c)))
        .collect::<Result<_, _>>()?;
    let mut tasks = Vec::new();
    for (v, cfg) in &configs {
        for &c in &args.currents {
            tasks.push((*v, cfg.clone(), c));
        }
    }
    std::fs::create_dir_all(&args.out).map_err(|e| CliError::context(args.out.display(), e))?;
    let steps_each = (args.duration.unwrap_or(traj.end_time() - traj.start_time())
        * configs[0].1.rate_hz)
        .round() as u64;
    let bar = progress_bar(steps_each * tasks.len() as u64, "reproduce", args.progress);
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Result<Run, CliError>>> = Mutex::new(Vec::new());
    let started = Instant::now();
    std::thread::scope(|scope| {
        for _ in 0..jobs.min(tasks.len()) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                let Some((variant, cfg, current)) = tasks.get(i).cloned() else {
                    break;
                };
                let t0 = Instant::now();
                let result = Controller::new(cfg, &params)
                    .map_err(|e| CliError(e.to_string()))
                    .and_then(|c| {
                        let scenario = Scenario {
                            plant: PlantConfig {
                                current: OceanCurrent::horizontal(current, 90.0),
                                ..PlantConfig::default()
                            },
                            duration: args.duration,
                            ..Scenario::default()
                        };
                        let mut policy = Policy::Mpc(Box::new(c));
                        let mut last = 0;
                        closed_loop::run(&mut policy, &traj, &scenario, &params, &mut |k, _| {
                            bar.inc((k - last) as u64);
                            last = k;
                        })
                        .map_err(|e| CliError(format!("{} at {current} m/s: {e}", variant.name())))
                    });
                let run = result.map(|output| Run {
                    variant,
                    current_mps: current,
                    output,
                    wall_s: t0.elapsed().as_secs_f64(),
                });
                results
                    .lock()
                    .expect("no panics while holding the lock")
                    .push(run);
            });
        }
    });
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    let mut runs = Vec::new();
    for r in results.into_inner().expect("no poisoned lock") {
        runs.push(r?);
    }
    runs.sort_by(|a, b| {
        (a.variant as usize, a.current_mps)
            .partial_cmp(&(b.variant as usize, b.current_mps))
            .expect("finite")
    });
    for r in &runs {
        let dir = run_dir(&args.out, r.variant, r.current_mps);
        write_run(&dir, &r.output)?;
        if args.mcap {
            write_run_mcap(&dir.join("run.mcap"), &r.output, &params)?;
        }
    }
    let summary: Vec<SummaryEntry> = runs
        .iter()
        .map(|r| SummaryEntry {
            controller: r.variant.slug(),
            current_mps: r.current_mps,
            metrics: &r.output.metrics,
        })
        .collect();
    write_atomically(
        &args.out.join("summary.json"),
        &(serde_json::to_string_pretty(&summary).map_err(|e| CliError(e.to_string()))? + "\n"),
    )?;
    let report_path = write_report(&args, &runs, &params, &configs, &traj, wall, jobs)?;
    println!(
        "{} runs in {wall:.1} s wall time ({jobs} jobs) → {}",
        runs.len(),
        report_path.display()
    );
    for r in &runs {
        let m = &r.output.metrics;
        println!(
            "  {:8} {:.1} m/s: position MAE {:.3} m, energy {:7.2} Wh, peak {:5.0} W, solve median {:6.0} µs p99 {:6.0} µs, failures {} ({:.1} s)",
            r.variant.name(),
            r.current_mps,
            m.position_mae_m,
            m.energy_wh,
            m.peak_power_w,
            m.solve_time_median_us,
            m.solve_time_p99_us,
            m.failures,
            r.wall_s
        );
    }
    Ok(())
}

/// Tables, figures, the convexity test, the findings and `report.md`.
fn write_report(
    args: &Args,
    runs: &[Run],
    params: &uuv::VehicleParams,
    configs: &[(Variant, mpc::ControllerConfig)],
    traj: &trajectory::Trajectory,
    wall: f64,
    jobs: usize,
) -> Result<PathBuf, CliError> {
    use report::findings::{findings, hold_power, RunView};
    let err = |e: &dyn std::fmt::Display| CliError(e.to_string());
    let views: Vec<RunView> = runs
        .iter()
        .map(|r| RunView {
            variant: r.variant,
            current_mps: r.current_mps,
            metrics: &r.output.metrics,
            rows: &r.output.rows,
        })
        .collect();
    let found = findings(&views, hold_power(params).unwrap_or(f64::NAN));
    let data: Vec<report::RunData> = runs
        .iter()
        .map(|r| report::RunData::new(r.variant, r.current_mps, r.output.clone()))
        .collect();
    let site = trajectory::Site::blue_endeavour().map_err(|e| err(&e))?;
    let repro = report::Reproduction::new(
        data,
        site.net_pen,
        report::reproduction::BLUE_ENDEAVOUR_NOTE,
    )
    .map_err(|e| err(&e))?;
    let tables =
        report::tables::write_tables(&repro, &args.out.join("tables")).map_err(|e| err(&e))?;
    let power_bound = configs
        .first()
        .map_or(500.0, |(_, c)| c.constraints.power_max);
    let options = report::figures::FigureOptions {
        power_bound_w: power_bound,
    };
    let figures =
        report::figures::write_figures(&repro, params, &args.out.join("figures"), &options)
            .map_err(|e| err(&e))?;
    let model = uuv::Model::controller(params).map_err(|e| err(&e))?;
    let convexity = report::convexity::convexity_test(&model.allocation()).map_err(|e| err(&e))?;
    write_atomically(&args.out.join("convexity.md"), &convexity.markdown())?;
    write_atomically(
        &args.out.join("convexity.json"),
        &(serde_json::to_string_pretty(&convexity).map_err(|e| err(&e))? + "\n"),
    )?;
    write_atomically(
        &args.out.join("findings.json"),
        &(serde_json::to_string_pretty(&found).map_err(|e| err(&e))? + "\n"),
    )?;
    let summary = traj.summary();
    let c0 = &configs[0].1;
    // The configuration files' spelling of an option, e.g. "gauss-newton".
    fn name<T: serde::Serialize>(v: &T) -> String {
        serde_json::to_value(v)
            .ok()
            .and_then(|j| j.as_str().map(str::to_string))
            .unwrap_or_default()
    }
    let names = configs
        .iter()
        .map(|(v, _)| v.name())
        .collect::<Vec<_>>()
        .join(", ");
    let overrides = if args.set.is_empty() {
        "none".to_string()
    } else {
        args.set
            .iter()
            .map(|s| format!("`{s}`"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let currents = args
        .currents
        .iter()
        .map(|c| format!("{c}"))
        .collect::<Vec<_>>()
        .join(", ");
    let setup = format!(
        "- Vehicle: RexROV 2 (`configs/vehicles/rexrov2.toml`). Controller model: diagonal added mass, \
         no current, |·| smoothed with ε = 1e-6. Plant: full 6×6 added mass, current through the relative \
         velocity, rotor lag τ = 0.05 s, thrust saturated at ±1540 N, RK4 at 2 ms, Gazebo's partial \
         submersion; no sensor noise.\n\
         - Trajectory: `{}` — **our reconstruction** of the Blue Endeavour path (the paper's 88 waypoints \
         are not public): {} waypoints, {:.1} m, {:.1} s, at most {:.3} m/s.\n\
         - Controllers: {names} with the paper's values (`configs/controllers/*.toml`): N_p = {}, N_c = {}, \
         Δt = {} s with {} RK4 substeps, Q, R as §6.3, γ₁ = {}, γ₂ = {}, γ₃ = {}, |f| ≤ {} N, |pos| ≤ {} m, \
         p ∈ [{}, {}] W for EO-MPC1/3; terminal constraint `{}`.\n\
         - Options the paper leaves open: target = reference at t + {} s (0 is the paper), `{}` target \
         over the horizon, Δf_T(0) against `{}` (the paper: zero); `{}` Hessian, tolerance {:e}; warm start \
         `{}`; no computation delay.\n\
         - Overrides: {overrides}.\n\
         - Currents: {currents} m/s along +y. Energy in Table 7 is Eq. 35 with the commanded thrust held \
         over each 0.2 s, as the paper; the plant's energy from the actual (lagged) thrust is listed at the end.",
        args.trajectory,
        summary.waypoints,
        summary.length_m,
        summary.duration_s,
        summary.max_speed_mps,
        c0.horizon.prediction,
        c0.horizon.control,
        c0.interval(),
        c0.horizon.substeps,
        c0.weights.gamma1,
        c0.weights.gamma2,
        c0.weights.gamma3,
        c0.constraints.thrust_bound,
        c0.constraints.position_bound,
        c0.constraints.power_min,
        c0.constraints.power_max,
        name(&c0.constraints.terminal),
        c0.reference.lookahead_s,
        name(&c0.reference.mode),
        name(&c0.reference.rate_reference),
        name(&c0.solver.hessian),
        c0.solver.tol,
        name(&c0.solver.warm_start),
    );
    let context = report::reproduction_report::ReportContext {
        command: std::env::args().collect::<Vec<_>>().join(" "),
        setup_markdown: setup,
        wall_s: wall,
        jobs,
    };
    report::reproduction_report::write_report(
        &args.out, &repro, &tables, &figures, &convexity, &found, &context,
    )
    .map_err(|e| err(&e))
}
