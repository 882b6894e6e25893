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

use super::closed_loop::{controller_config, load_trajectory, progress_bar, write_run};
use super::CliError;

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
        write_run(&run_dir(&args.out, r.variant, r.current_mps), &r.output)?;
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
    println!(
        "{} runs in {wall:.1} s wall time ({jobs} jobs) → {}",
        runs.len(),
        args.out.display()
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

/// Write a file through a temporary name, renamed into place.
pub fn write_atomically(path: &Path, text: &str) -> Result<(), CliError> {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, text).map_err(|e| CliError::context(tmp.display(), e))?;
    std::fs::rename(&tmp, path).map_err(|e| CliError::context(path.display(), e))
}
