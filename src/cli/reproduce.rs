//! `eompc reproduce`: the study's experiment end to end — its scenario set
//! (`configs/scenarios/study.toml`: 4 controllers × 3 currents on the Blue Endeavour preset)
//! run in parallel, then tables, figures, findings and a report.

use std::path::{Path, PathBuf};
use std::time::Instant;

use mpc::Variant;
use sim::experiment::{run_all, ControllerSpec, FollowerSpec, RunResult, RunSpec, ScenarioSet};

use super::load::{controller_config, vehicle_params};
use super::output::{json, progress_bar, write_atomically, write_run, write_run_bag};
use super::parse;
use super::CliError;

/// The bag folder of a run in its folder (`--mcap`).
const BAG_DIR: &str = "bag";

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
    /// Current speeds (m/s), comma-separated [default: the set's, 0,0.5,0.9].
    #[arg(long, value_name = "LIST", value_delimiter = ',', value_parser = parse::non_negative, allow_negative_numbers = true)]
    pub currents: Vec<f64>,
    /// Controllers to run [default: the set's, all four].
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    pub controllers: Vec<String>,
    /// Simulated time of each run (s) [default: the whole trajectory].
    #[arg(long, value_name = "S", value_parser = parse::positive, allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Trajectory preset [default: the set's, blue-endeavour].
    #[arg(long, value_name = "NAME")]
    pub trajectory: Option<String>,
    /// Show progress (default: when standard error is a terminal).
    #[arg(long)]
    pub progress: bool,
    /// Also record each run as a ROS 2 bag, the folder `bag/` in its folder (`bag_0.mcap`,
    /// `metadata.yaml`: `ros2 bag info/play`, Foxglove).
    #[arg(long)]
    pub mcap: bool,
    /// Leave out the report's "Beyond the study" section (EO-PF at each current on its own
    /// schedule and, on the whole mission, the plan's bound and EO-PF guided by that plan).
    #[arg(long)]
    pub no_beyond: bool,
    /// The bag time of every run's start, so the runs' bags play side by side: nanoseconds
    /// since the Unix epoch or an RFC 3339 date-time [default: the wall clock at the start].
    #[arg(long, value_name = "TIME", value_parser = parse::start_time)]
    pub start_time: Option<u64>,
}

/// The study's set, narrowed by the flags.
fn scenario_set(args: &Args) -> Result<ScenarioSet, CliError> {
    let mut set = ScenarioSet::study();
    if !args.controllers.is_empty() {
        set.controllers = args
            .controllers
            .iter()
            .map(|s| {
                s.parse::<Variant>()
                    .map_err(|e| CliError(format!("--controllers: {e}")))
            })
            .collect::<Result<_, _>>()?;
    }
    if !args.currents.is_empty() {
        set.currents_mps = args.currents.clone();
    }
    if let Some(d) = args.duration {
        set.scenario.duration_s = Some(d);
    }
    if let Some(name) = &args.trajectory {
        set.scenario.reference = sim::scenario::ReferenceSpec::Preset(name.clone());
    }
    set.scenario
        .validate()
        .map_err(|e| CliError(e.to_string()))?;
    set.check()
        .map_err(|(field, message)| CliError(format!("{field}: {message}")))?;
    Ok(set)
}

fn run_dir(out: &Path, run: &RunResult) -> PathBuf {
    out.join("runs").join(&run.spec.name)
}

/// How long EO-PF's whole-mission runs go on past the reference's end (s): its time budget is
/// the reference's duration, and a run that stopped there could not say how late it covered
/// the path. Its energy is counted to the path's end, so the extra time costs it nothing.
const FOLLOWER_OVERRUN_S: f64 = 20.0;

/// EO-PF's configuration in the report: its embedded one with the report's
/// [`report::study::beyond::FOLLOWER_OVERRIDES`].
fn follower_config() -> Result<mpc::PathFollowerConfig, CliError> {
    mpc::PathFollowerConfig::with_overrides(
        mpc::path_follower::EO_PF_TOML,
        "configs/controllers/eo-pf.toml",
        &report::study::beyond::FOLLOWER_OVERRIDES.map(String::from),
    )
    .map_err(|e| CliError(e.to_string()))
}

/// EO-PF (its [`follower_config`], its own schedule) at each current of the set; on the
/// whole mission, [`FOLLOWER_OVERRUN_S`] longer than the study's runs.
fn follower_specs(set: &ScenarioSet) -> Result<Vec<RunSpec>, CliError> {
    let config = follower_config()?;
    let mut base = set.scenario.clone();
    if base.duration_s.is_none() {
        let reference = base.reference.load().map_err(|e| CliError(e.to_string()))?;
        base.duration_s = reference.duration().map(|d| d + FOLLOWER_OVERRUN_S);
    }
    Ok(set
        .currents_mps
        .iter()
        .map(|&speed| {
            let mut scenario = base.clone();
            scenario.current.speed_mps = speed;
            RunSpec {
                name: format!("eo-pf-current-{speed:.1}"),
                controller: ControllerSpec::PathFollower(Box::new(FollowerSpec {
                    config: config.clone(),
                    plan: None,
                })),
                scenario,
            }
        })
        .collect())
}

/// EO-PF with `config` guided by `plan`, in the scenario of the own-schedule run `own`.
fn guided_spec(
    own: &RunResult,
    config: &mpc::PathFollowerConfig,
    plan: mpc::inspection::Plan,
) -> RunSpec {
    RunSpec {
        name: format!("eo-pf-guided-current-{:.1}", own.current_mps()),
        controller: ControllerSpec::PathFollower(Box::new(FollowerSpec {
            config: config.clone(),
            plan: Some(plan),
        })),
        scenario: own.spec.scenario.clone(),
    }
}

/// The plan's row as the report's bound at `current_mps`.
fn bound_of(current_mps: f64, row: &plan::levers::LeverRow) -> report::study::beyond::PlanBound {
    report::study::beyond::PlanBound {
        current_mps,
        energy_wh: row.energy_wh,
        duration_s: row.duration_s,
        status: row.status.clone(),
        kkt_residual: row.kkt_residual,
        violations: row.violations.clone(),
    }
}

/// The report's "Beyond the study": CO-MPC1 against EO-PF, and when the runs are the whole
/// mission the plan's bound in each of their currents and EO-PF guided by that plan (run here,
/// `jobs` at a time, and written beside the other runs); with the number of guided runs.
fn beyond_section(
    args: &Args,
    study: &[RunResult],
    followers: &[RunResult],
    params: &uuv::VehicleParams,
    jobs: usize,
    start_time_ns: u64,
) -> Result<(String, usize), CliError> {
    let co: Vec<(f64, &sim::closed_loop::Metrics)> = study
        .iter()
        .filter(|r| r.variant() == Some(Variant::CoMpc1))
        .map(|r| (r.current_mps(), &r.metrics))
        .collect();
    let pf: Vec<(f64, &sim::closed_loop::Metrics)> = followers
        .iter()
        .map(|r| (r.current_mps(), &r.metrics))
        .collect();
    let mut bounds = Vec::new();
    let mut guided_specs = Vec::new();
    let follower = follower_config()?;
    let mut levers = None;
    let whole = args.duration.is_none();
    // the plans with the study's limits
    let config = super::plan::plan_config(None, &[])?;
    let still = followers.iter().find(|r| r.current_mps() == 0.0);
    if let (true, Some(own)) = (whole, still) {
        // the lever table's second step is the plan with the study's limits: the bound
        let reference = own.spec.scenario.reference.clone();
        let (mission, _) = super::plan::mission(&config, &reference, params.clone(), [0.0, 90.0])?;
        let mut rows =
            plan::levers::levers(&config, &mission, &plan::levers::LeverSteps::default())
                .map_err(|e| CliError(e.to_string()))?;
        bounds.push(bound_of(0.0, &rows[1]));
        if let Some(plan) = rows[1].plan.take() {
            guided_specs.push(guided_spec(own, &follower, plan));
        }
        let baseline = co
            .iter()
            .find(|(c, _)| *c == 0.0)
            .and_then(|(_, m)| m.path.as_ref().filter(|p| p.completed))
            .map(|p| ("CO-MPC1 at 0 m/s", p.energy_to_completion_wh));
        levers = Some(format!(
            "### The levers, one at a time (plans at 0 m/s)\n\n\
             Each step is `eompc plan` with the step before's limits and one more freedom \
             (`eompc analyze levers` prints the same table); the energies are the plans' bounds \
             on the controllers' model, not closed-loop runs.\n\n{}",
            plan::levers::lever_markdown(&rows, baseline)
        ));
    }
    if whole {
        // the bound in each current the followers ran in
        for r in followers.iter().filter(|r| r.current_mps() != 0.0) {
            let current = &r.spec.scenario.current;
            let (mission, _) = super::plan::mission(
                &config,
                &r.spec.scenario.reference,
                params.clone(),
                [current.speed_mps, current.direction_deg],
            )?;
            let mut row = plan::levers::plan_row("bound", String::new(), &config, &mission)
                .map_err(|e| CliError(e.to_string()))?;
            bounds.push(bound_of(current.speed_mps, &row));
            if let Some(plan) = row.plan.take() {
                guided_specs.push(guided_spec(r, &follower, plan));
            }
        }
    }
    let guided: Vec<RunResult> = run_all(&guided_specs, params, jobs, &|| {})
        .into_iter()
        .collect::<Result<_, _>>()
        .map_err(|e| CliError(e.to_string()))?;
    for r in &guided {
        let dir = run_dir(&args.out, r);
        write_run(&dir, &r.log, &r.metrics, None)?;
        if args.mcap {
            write_run_bag(&dir.join(BAG_DIR), &r.log, params, start_time_ns)?;
        }
    }
    let pf_guided: Vec<(f64, &sim::closed_loop::Metrics)> = guided
        .iter()
        .map(|r| (r.current_mps(), &r.metrics))
        .collect();
    let note = if whole {
        "not planned"
    } else {
        "not planned: the runs are shortened by --duration"
    };
    let corridor = match &followers.first().map(|r| &r.spec.controller) {
        Some(ControllerSpec::PathFollower(f)) => f.config.inspection.cross_track_m,
        _ => f64::INFINITY,
    };
    let budget = study
        .first()
        .and_then(|r| r.spec.scenario.reference.load().ok())
        .and_then(|r| r.duration())
        .unwrap_or(f64::INFINITY);
    let mut section = report::study::beyond::beyond_markdown(
        &co, &pf, &pf_guided, &bounds, note, corridor, budget,
    );
    if let Some(levers) = levers {
        section.push('\n');
        section.push_str(&levers);
    }
    Ok((section, guided.len()))
}

/// Run `eompc reproduce`.
pub fn run(args: Args) -> Result<(), CliError> {
    let start_time_ns = args
        .start_time
        .unwrap_or_else(sim::record::clock::wall_clock_ns);
    let jobs = parse::jobs(args.jobs)?;
    // Everything that can fail on input is checked before the runs start.
    let params = vehicle_params(None)?;
    let set = scenario_set(&args)?;
    let mut specs = set.runs(|v| controller_config(v, None, &args.set))?;
    let beyond = !args.no_beyond && set.controllers.contains(&Variant::CoMpc1);
    let study_runs = specs.len();
    if beyond {
        specs.extend(follower_specs(&set)?);
    }
    let steps: usize = specs
        .iter()
        .map(|s| {
            s.planned_steps().ok_or_else(|| {
                CliError(format!(
                    "{}: the scenario's reference cannot be loaded",
                    s.name
                ))
            })
        })
        .sum::<Result<usize, CliError>>()?;
    std::fs::create_dir_all(&args.out).map_err(|e| CliError::context(args.out.display(), e))?;
    let bar = progress_bar(steps as u64, "reproduce", args.progress);
    let started = Instant::now();
    let outcomes = run_all(&specs, &params, jobs, &|| bar.inc(1));
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();
    let mut runs: Vec<RunResult> = outcomes
        .into_iter()
        .collect::<Result<_, _>>()
        .map_err(|e| CliError(e.to_string()))?;
    let followers = runs.split_off(study_runs);
    let follower_count = followers.len();
    for r in &followers {
        let dir = run_dir(&args.out, r);
        write_run(&dir, &r.log, &r.metrics, None)?;
        if args.mcap {
            write_run_bag(&dir.join(BAG_DIR), &r.log, &params, start_time_ns)?;
        }
    }
    // the study's runs are written before the plans start, so that a plan's error loses none
    for r in &runs {
        let dir = run_dir(&args.out, r);
        write_run(&dir, &r.log, &r.metrics, r.controller_config())?;
        if args.mcap {
            write_run_bag(&dir.join(BAG_DIR), &r.log, &params, start_time_ns)?;
        }
    }
    let beyond_started = Instant::now();
    let (beyond_markdown, guided_count) = if beyond {
        let (section, guided) =
            beyond_section(&args, &runs, &followers, &params, jobs, start_time_ns)?;
        (Some(section), guided)
    } else {
        (None, 0)
    };
    let beyond_wall = beyond_started.elapsed().as_secs_f64();
    let metrics: Vec<_> = runs.iter().map(|r| &r.metrics).collect();
    write_atomically(&args.out.join("summary.json"), &json(&metrics)?)?;
    let lines: Vec<String> = runs
        .iter()
        .map(|r| {
            let m = &r.metrics;
            format!(
                "  {:8} {:.1} m/s: position MAE {:.3} m, energy {:7.2} Wh, peak {:5.0} W, solve median {:6.0} µs p99 {:6.0} µs, failures {} ({:.1} s)",
                r.variant().map_or("idle", |v| v.name()),
                r.current_mps(),
                m.position_mae_m,
                m.energy_wh,
                m.peak_power_w,
                m.solve_time_median_us,
                m.solve_time_p99_us,
                m.failures,
                r.wall_s
            )
        })
        .collect();
    let n = runs.len();
    let context = report::study::write::RunContext {
        command: std::env::args().collect::<Vec<_>>().join(" "),
        overrides: args.set.clone(),
        wall_s: wall + beyond_wall,
        jobs,
        beyond_markdown,
    };
    let report_path = report::study::write::write_study(&args.out, runs, &params, &context)
        .map_err(|e| CliError(e.to_string()))?;
    println!(
        "{n} runs of the study{} in {wall:.1} s wall time ({jobs} jobs){} → {}",
        if follower_count > 0 {
            format!(" and {follower_count} of EO-PF")
        } else {
            String::new()
        },
        if guided_count > 0 {
            format!(
                "; \"Beyond the study\"'s plans and {guided_count} runs of EO-PF guided by them \
                 in {beyond_wall:.1} s"
            )
        } else {
            String::new()
        },
        report_path.display()
    );
    for line in lines {
        println!("{line}");
    }
    Ok(())
}
