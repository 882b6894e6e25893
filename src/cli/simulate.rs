//! `eompc simulate`: one closed-loop run against the plant — a controller, or `idle` (all
//! thrusters off: the vehicle floats up and drifts). Every policy goes through the same runner
//! and writes the same log (`log.csv`, `run.toml`) and `metrics.json`.

use std::path::PathBuf;

use sim::closed_loop::{Delay, Metrics};
use sim::experiment::{run_one, ControllerSpec, FollowerSpec, RunSpec};
use sim::scenario::{ReferenceSpec, Scenario};

use super::load::{controller_config, scenario_file, vehicle_params};
use super::output::{json, progress_bar, write_result, write_run_bag};
use super::parse::{self, SimController};
use super::CliError;

/// Where an idle run holds still by default (m): 5 m deep at the pen's edge.
const IDLE_START: [f64; 3] = [33.75, 0.0, -5.0];
/// An idle run's rows per second by default.
const IDLE_LOG_RATE_HZ: f64 = 10.0;

/// Arguments of `eompc simulate`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The controller.
    #[arg(long, value_enum)]
    pub controller: SimController,
    /// A scenario file (TOML, as `configs/scenarios/`): the world of the run; the flags below
    /// override its fields.
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// Ocean current speed [m/s] (the paper: 0, 0.5, 0.9) [default 0].
    #[arg(long, value_name = "SPEED", value_parser = parse::non_negative, allow_negative_numbers = true)]
    pub current: Option<f64>,
    /// Current direction in the horizontal plane [deg from +x toward +y] [default 90, the
    /// paper's +y].
    #[arg(long, value_name = "DEG", value_parser = parse::finite, allow_negative_numbers = true)]
    pub current_direction: Option<f64>,
    /// Simulated time [s] (idle: 60 s; a controller: until the trajectory ends).
    #[arg(long, value_name = "S", value_parser = parse::positive, allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Start position in the world frame [m] (z up, depth negative); at rest with the
    /// reference's attitude (idle: 33.75,0,-5, level; a controller: the trajectory's start).
    #[arg(long, value_name = "X,Y,Z", value_parser = parse::position, allow_hyphen_values = true)]
    pub start: Option<[f64; 3]>,
    /// Folder for log.csv, run.toml, metrics.json (and controller.toml), created if missing.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print metrics.json to stdout (one JSON object) instead of a summary.
    #[arg(long)]
    pub json: bool,
    /// Vehicle parameter file (TOML) instead of the embedded RexROV 2 preset.
    #[arg(long, value_name = "FILE")]
    pub vehicle: Option<PathBuf>,
    /// Rows per second of an idle run (a controller logs each of its control steps) [default 10].
    #[arg(long, value_name = "HZ", value_parser = parse::positive, allow_negative_numbers = true)]
    pub log_rate: Option<f64>,
    /// Plant integration step [s] [default 0.002].
    #[arg(long, value_name = "S", value_parser = parse::positive, allow_negative_numbers = true)]
    pub step: Option<f64>,
    /// Thrust follows the command at once (no rotor lag).
    #[arg(long)]
    pub no_thruster_lag: bool,
    /// Full buoyancy even at the surface (no partial submersion).
    #[arg(long)]
    pub no_partial_submersion: bool,
    /// Controller configuration (TOML) instead of the embedded one of the variant.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Override one configuration field, e.g. `--set solver.tol=1e-6` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// A plan (`eompc plan --out DIR` writes DIR/plan.csv) to guide `--controller eo-pf`.
    #[arg(long, value_name = "FILE")]
    pub plan: Option<PathBuf>,
    /// Trajectory preset to follow [default blue-endeavour].
    #[arg(long, value_name = "NAME", conflicts_with = "waypoints")]
    pub trajectory: Option<String>,
    /// Waypoint file (YAML or TOML) to follow instead of a preset.
    #[arg(long, value_name = "FILE")]
    pub waypoints: Option<PathBuf>,
    /// Gaussian noise on what the controller measures: `none`, `default` (2 cm, 0.2°, 1 cm/s,
    /// 0.1°/s — the estimator's default) or `P,A,V,W` standard deviations (m, rad, m/s, rad/s)
    /// [default: the scenario's, else none].
    #[arg(long, value_name = "NOISE", value_parser = parse::sensor_noise)]
    pub sensor_noise: Option<parse::SensorNoiseArg>,
    /// Computation delay of each command: `none`, `measured` (the solve time) or seconds
    /// [default none].
    #[arg(long, value_name = "DELAY", value_parser = parse::delay)]
    pub delay: Option<Delay>,
    /// Show a progress bar (default: when standard error is a terminal).
    #[arg(long)]
    pub progress: bool,
    /// Also record the run as a ROS 2 bag: the folder DIR with `DIR_0.mcap` and
    /// `metadata.yaml` (opens in `ros2 bag info/play` and Foxglove).
    #[arg(long, value_name = "DIR")]
    pub mcap: Option<PathBuf>,
    /// The bag time of the run's start: nanoseconds since the Unix epoch or an RFC 3339
    /// date-time (2024-05-01T12:00:00Z) [default: the wall clock when the run starts].
    #[arg(long, value_name = "TIME", value_parser = parse::start_time)]
    pub start_time: Option<u64>,
}

/// The run's world: the scenario file or the defaults of the policy, then the flags.
fn scenario(args: &Args) -> Result<Scenario, CliError> {
    let idle = args.controller == SimController::Idle;
    let mut s = match &args.scenario {
        Some(path) => scenario_file(path)?,
        None if idle => {
            let mut s = Scenario::new(ReferenceSpec::Hold {
                position: args.start.unwrap_or(IDLE_START),
                yaw_deg: 0.0,
            });
            s.idle_rate_hz = IDLE_LOG_RATE_HZ;
            s
        }
        None => Scenario::new(ReferenceSpec::Preset("blue-endeavour".into())),
    };
    if let Some(path) = &args.waypoints {
        s.reference = ReferenceSpec::Waypoints(path.clone());
    } else if let Some(name) = &args.trajectory {
        s.reference = ReferenceSpec::Preset(name.clone());
    }
    if let Some(v) = args.current {
        s.current.speed_mps = v;
    }
    if let Some(v) = args.current_direction {
        s.current.direction_deg = v;
    }
    s.duration_s = args.duration.or(s.duration_s);
    s.start = args.start.or(s.start);
    if let Some(v) = args.log_rate {
        s.idle_rate_hz = v;
    }
    if let Some(v) = args.step {
        s.plant.step_s = v;
    }
    if let Some(parse::SensorNoiseArg(noise)) = args.sensor_noise {
        let seed = s.plant.noise.map_or(1, |n| n.seed);
        s.plant.noise = noise.map(|[p, a, v, w]| sim::plant::noise::SensorNoise {
            seed,
            position: p,
            angle: a,
            linear_velocity: v,
            angular_velocity: w,
        });
    }
    s.plant.thruster_lag &= !args.no_thruster_lag;
    s.plant.partial_submersion &= !args.no_partial_submersion;
    if let Some(d) = args.delay {
        s.delay = d;
    }
    s.validate().map_err(|e| CliError(e.to_string()))?;
    Ok(s)
}

/// EO-PF's configuration (embedded or `--config`, with `--set`) and `--plan`.
fn follower(args: &Args) -> Result<FollowerSpec, CliError> {
    let (text, source) = match &args.config {
        Some(p) => (
            std::fs::read_to_string(p)
                .map_err(|e| CliError::context(format!("cannot read {}", p.display()), e))?,
            p.display().to_string(),
        ),
        None => (
            mpc::path_follower::EO_PF_TOML.to_string(),
            "configs/controllers/eo-pf.toml".into(),
        ),
    };
    let config = mpc::PathFollowerConfig::with_overrides(&text, &source, &args.set)
        .map_err(|e| CliError(e.to_string()))?;
    let plan = match &args.plan {
        Some(p) => Some(mpc::inspection::Plan::read_csv(p).map_err(|e| CliError(e.to_string()))?),
        None => None,
    };
    Ok(FollowerSpec { config, plan })
}

/// The run `args` ask for: the vehicle and the spec (who controls, the scenario). The Python
/// binding's `simulate` builds its [`Args`] and runs this same spec.
pub fn run_spec(args: &Args) -> Result<(uuv::VehicleParams, RunSpec), CliError> {
    let params = vehicle_params(args.vehicle.as_deref())?;
    if args.plan.is_some() && args.controller != SimController::EoPf {
        return Err(CliError("--plan guides --controller eo-pf only".into()));
    }
    let controller = match args.controller {
        SimController::Idle => ControllerSpec::Idle,
        SimController::EoPf => ControllerSpec::PathFollower(Box::new(follower(args)?)),
        SimController::Mpc(variant) => ControllerSpec::Mpc(Box::new(controller_config(
            variant,
            args.config.as_deref(),
            &args.set,
        )?)),
    };
    let spec = RunSpec {
        name: controller.name().into(),
        controller,
        scenario: scenario(args)?,
    };
    Ok((params, spec))
}

/// Run `eompc simulate`.
pub fn run(args: Args) -> Result<(), CliError> {
    let start_time_ns = args
        .start_time
        .unwrap_or_else(sim::record::clock::wall_clock_ns);
    if let Some(path) = &args.mcap {
        sim::record::check_replaceable(path).map_err(|e| CliError(format!("--mcap: {e}")))?;
    }
    let (params, spec) = run_spec(&args)?;
    let bar = progress_bar(0, spec.controller.name(), args.progress);
    let result = run_one(&spec, &params, &mut |k, n| {
        bar.set_length(n as u64);
        bar.set_position(k as u64);
    })
    .map_err(|e| CliError(e.to_string()))?;
    bar.finish_and_clear();
    if let Some(dir) = &args.out {
        write_result(dir, &result)?;
    }
    if let Some(path) = &args.mcap {
        write_run_bag(path, &result.log, &params, start_time_ns)?;
    }
    if args.json {
        print!("{}", json(&result.metrics)?);
        return Ok(());
    }
    println!("{}", summary(&result.metrics));
    if let Some(dir) = &args.out {
        println!("wrote {}/log.csv, run.toml and metrics.json", dir.display());
    }
    if let Some(path) = &args.mcap {
        println!("wrote the bag {}", path.display());
    }
    Ok(())
}

/// One line of a run's metrics.
pub fn summary(m: &Metrics) -> String {
    let s = &m.final_state;
    let mut line = format!(
        "{} current {} m/s toward {}°: {:.1} s, position MAE {:.3} m, orientation MAE {:.2}°, \
         energy {:.2} Wh (command {:.2}), peak power {:.0} W, final position [{:.3}, {:.3}, {:.3}] m",
        m.controller,
        m.current_mps,
        m.current_direction_deg,
        m.duration_s,
        m.position_mae_m,
        m.orientation_mae_deg,
        m.energy_wh,
        m.energy_command_wh,
        m.peak_power_w,
        s[0],
        s[1],
        s[2],
    );
    if let Some(p) = &m.path {
        line.push_str(&format!(
            "; along the path: {}, cross-track MAE {:.3} m (max {:.3}), speed max {:.3} m/s, heading error max {:.1}°, {:.4} Wh/m",
            if p.completed { format!("covered in {:.1} s", p.completion_time_s) } else { "not covered".into() },
            p.cross_track_mae_m,
            p.cross_track_max_m,
            p.ground_speed_max_mps,
            p.heading_error_max_deg,
            p.energy_per_metre_wh
        ));
    }
    if m.solve_time_median_us.is_finite() {
        line.push_str(&format!(
            ", solve median {:.0} µs p99 {:.0} µs, failures {}",
            m.solve_time_median_us, m.solve_time_p99_us, m.failures
        ));
    }
    line
}
