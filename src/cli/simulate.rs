//! `eompc simulate`: run the plant with a controller; `--controller idle` is a passive run
//! (all thrusters off) that shows buoyancy and drift. Writes `log.csv` and `metrics.json`.

use super::{create_parent_dir, write_atomically, CliError};
use serde::Serialize;
use sim::current::OceanCurrent;
use sim::plant::{Plant, PlantConfig};
use std::path::{Path, PathBuf};

/// Who computes the thrust.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Controller {
    /// All thrusters off: the vehicle floats up and drifts with the current.
    Idle,
    /// Conventional MPC (Eq. 19).
    #[value(name = "co-mpc1")]
    CoMpc1,
    /// Energy-optimal MPC with the system-level power term and constraint (Eq. 21).
    #[value(name = "eo-mpc1")]
    EoMpc1,
    /// Energy-optimal MPC with the thrust-rate term (Eq. 24).
    #[value(name = "eo-mpc2")]
    EoMpc2,
    /// Both (Eq. 25).
    #[value(name = "eo-mpc3")]
    EoMpc3,
}

impl Controller {
    fn name(self) -> &'static str {
        match self {
            Controller::Idle => "idle",
            Controller::CoMpc1 => "co-mpc1",
            Controller::EoMpc1 => "eo-mpc1",
            Controller::EoMpc2 => "eo-mpc2",
            Controller::EoMpc3 => "eo-mpc3",
        }
    }

    /// The MPC variant, or None for idle.
    pub fn variant(self) -> Option<mpc::Variant> {
        match self {
            Controller::Idle => None,
            Controller::CoMpc1 => Some(mpc::Variant::CoMpc1),
            Controller::EoMpc1 => Some(mpc::Variant::EoMpc1),
            Controller::EoMpc2 => Some(mpc::Variant::EoMpc2),
            Controller::EoMpc3 => Some(mpc::Variant::EoMpc3),
        }
    }
}

/// Arguments of `eompc simulate`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The controller.
    #[arg(long, value_enum)]
    pub controller: Controller,
    /// Ocean current speed [m/s] (the paper: 0, 0.5, 0.9).
    #[arg(long, value_name = "SPEED", default_value_t = 0.0, value_parser = non_negative, allow_negative_numbers = true)]
    pub current: f64,
    /// Current direction in the horizontal plane [deg from +x toward +y] (90 = the paper's +y).
    #[arg(long, value_name = "DEG", default_value_t = 90.0, value_parser = finite, allow_negative_numbers = true)]
    pub current_direction: f64,
    /// Simulated time [s] (idle: 60 s; a controller: until the trajectory ends).
    #[arg(long, value_name = "S", value_parser = positive, allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Start position in the world frame [m] (z up, depth negative); level, at rest
    /// (idle: 33.75,0,-5; a controller: the trajectory's start).
    #[arg(long, value_name = "X,Y,Z", value_parser = position, allow_hyphen_values = true)]
    pub start: Option<[f64; 3]>,
    /// Folder for log.csv and metrics.json (created if missing).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print metrics.json to stdout (one JSON object) instead of a summary.
    #[arg(long)]
    pub json: bool,
    /// Vehicle parameter file (TOML) instead of the embedded RexROV 2 preset.
    #[arg(long, value_name = "FILE")]
    pub vehicle: Option<PathBuf>,
    /// Rows per second in log.csv.
    #[arg(long, value_name = "HZ", default_value_t = 10.0, value_parser = positive, allow_negative_numbers = true)]
    pub log_rate: f64,
    /// Plant integration step [s].
    #[arg(long, value_name = "S", default_value_t = 0.002, value_parser = positive, allow_negative_numbers = true)]
    pub step: f64,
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
    /// Trajectory preset to follow.
    #[arg(
        long,
        value_name = "NAME",
        default_value = "blue-endeavour",
        conflicts_with = "waypoints"
    )]
    pub trajectory: String,
    /// Waypoint file (YAML or TOML) to follow instead of a preset.
    #[arg(long, value_name = "FILE")]
    pub waypoints: Option<PathBuf>,
    /// Computation delay of each command: `none`, `measured` (the solve time) or seconds.
    #[arg(long, value_name = "DELAY", default_value = "none", value_parser = delay)]
    pub delay: sim::closed_loop::Delay,
    /// Show a progress bar (default: when standard error is a terminal).
    #[arg(long)]
    pub progress: bool,
    /// Also record the run as MCAP (ROS 2 messages: opens in Foxglove and `ros2 bag`).
    #[arg(long, value_name = "FILE")]
    pub mcap: Option<PathBuf>,
}

fn delay(s: &str) -> Result<sim::closed_loop::Delay, String> {
    use sim::closed_loop::Delay;
    match s {
        "none" => Ok(Delay::None),
        "measured" => Ok(Delay::Measured),
        other => {
            let v = finite(other)
                .map_err(|_| format!("expected none, measured or seconds, got '{other}'"))?;
            if v < 0.0 {
                return Err(format!("a delay must be ≥ 0 s, got {v}"));
            }
            Ok(Delay::Fixed(v))
        }
    }
}

fn number(s: &str) -> Result<f64, String> {
    s.trim()
        .parse::<f64>()
        .map_err(|_| format!("'{s}' is not a number"))
}

pub(crate) fn finite(s: &str) -> Result<f64, String> {
    let v = number(s)?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("must be finite, got {v}"))
    }
}

pub(crate) fn non_negative(s: &str) -> Result<f64, String> {
    let v = finite(s)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("must be zero or positive, got {v}"))
    }
}

pub(crate) fn positive(s: &str) -> Result<f64, String> {
    let v = finite(s)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("must be positive, got {v}"))
    }
}

pub(crate) fn position(s: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(format!(
            "expected three comma-separated numbers X,Y,Z, got {}",
            parts.len()
        ));
    }
    let mut p = [0.0; 3];
    for (v, part) in p.iter_mut().zip(&parts) {
        *v = finite(part)?;
    }
    Ok(p)
}

/// What a run reports (`metrics.json`).
#[derive(Debug, Serialize)]
struct Metrics {
    controller: &'static str,
    vehicle: String,
    duration_s: f64,
    plant_step_s: f64,
    thruster_lag: bool,
    partial_submersion: bool,
    current_speed: f64,
    current_direction_deg: f64,
    current_velocity_world: [f64; 3],
    start: [f64; 3],
    final_state: [f64; 12],
    final_velocity_world: [f64; 3],
    energy_wh: f64,
    energy_j: f64,
    max_abs_roll_rad: f64,
    max_abs_pitch_rad: f64,
    highest_z: f64,
    non_finite_commands: bool,
    saturated_commands: bool,
    log_rows: usize,
}

const CSV_HEADER: &str = "time,x,y,z,roll,pitch,yaw,u,v,w,p,q,r,vx_world,vy_world,vz_world,\
thrust_1,thrust_2,thrust_3,thrust_4,thrust_5,thrust_6,energy_wh";

fn csv_row(out: &mut String, plant: &Plant) {
    use std::fmt::Write;
    let _ = write!(out, "{}", plant.time());
    let values = plant
        .state()
        .into_iter()
        .chain(plant.velocity_world())
        .chain(plant.thrust())
        .chain([plant.energy_wh()]);
    for v in values {
        let _ = write!(out, ",{v}");
    }
    out.push('\n');
}

/// The `--mcap` recording: the measured state and the thrust command of each log row.
struct McapLog(sim::record::McapRecorder, PathBuf);

impl McapLog {
    fn create(path: &Path) -> Result<McapLog, CliError> {
        create_parent_dir(path)?;
        let rec =
            sim::record::McapRecorder::create(path).map_err(|e| CliError::context("--mcap", e))?;
        Ok(McapLog(rec, path.to_path_buf()))
    }

    fn row(&mut self, plant: &Plant, thrust: &[f64; 6]) -> Result<(), CliError> {
        let t = plant.time();
        self.0
            .record_odometry(t, &plant.state())
            .and_then(|_| self.0.record_thrust(t, thrust))
            .map_err(|e| CliError::context("--mcap", e))
    }

    fn finish(self) -> Result<(), CliError> {
        self.0
            .finish()
            .map_err(|e| CliError::context(self.1.display(), e))?;
        Ok(())
    }
}

/// Run `eompc simulate`.
pub fn run(args: Args) -> Result<(), CliError> {
    if args.controller.variant().is_some() {
        return super::closed_loop::simulate(&args);
    }
    let duration = args.duration.unwrap_or(60.0);
    let start = args.start.unwrap_or([33.75, 0.0, -5.0]);
    let params = super::vehicle_params(args.vehicle.as_deref())?;
    let current = OceanCurrent::horizontal(args.current, args.current_direction);
    let config = PlantConfig {
        step: args.step,
        current,
        thruster_lag: !args.no_thruster_lag,
        partial_submersion: !args.no_partial_submersion,
        noise: None,
    };
    let mut initial = [0.0; 12];
    initial[..3].copy_from_slice(&start);
    let mut plant = Plant::new(&params, config, initial).map_err(|e| CliError(e.to_string()))?;

    let mut log = String::from(CSV_HEADER);
    log.push('\n');
    csv_row(&mut log, &plant);
    let mut rows = 1;
    let (mut max_roll, mut max_pitch, mut highest_z) = (0.0f64, 0.0f64, start[2]);
    let mut flags = sim::plant::thrusters::CommandFlags::default();
    let mut mcap = match &args.mcap {
        Some(path) => Some(McapLog::create(path)?),
        None => None,
    };
    if let Some(m) = &mut mcap {
        m.row(&plant, &[0.0; 6])?;
    }
    let log_dt = 1.0 / args.log_rate;
    let total_rows = (duration / log_dt - 1e-9).ceil().max(1.0) as u64;
    for k in 1..=total_rows {
        let until = (k as f64 * log_dt).min(duration);
        let thrust = [0.0; 6];
        let f = plant
            .advance(&thrust, until - plant.time())
            .map_err(|e| CliError(e.to_string()))?;
        flags.merge(&f);
        let s = plant.state();
        max_roll = max_roll.max(s[3].abs());
        max_pitch = max_pitch.max(s[4].abs());
        highest_z = highest_z.max(s[2]);
        csv_row(&mut log, &plant);
        rows += 1;
        if let Some(m) = &mut mcap {
            m.row(&plant, &thrust)?;
        }
    }
    if let Some(m) = mcap {
        m.finish()?;
    }

    let metrics = Metrics {
        controller: args.controller.name(),
        vehicle: params.name.clone(),
        duration_s: plant.time(),
        plant_step_s: args.step,
        thruster_lag: config.thruster_lag,
        partial_submersion: config.partial_submersion,
        current_speed: args.current,
        current_direction_deg: args.current_direction,
        current_velocity_world: plant.current_world(),
        start,
        final_state: plant.state(),
        final_velocity_world: plant.velocity_world(),
        energy_wh: plant.energy_wh(),
        energy_j: plant.energy_j(),
        max_abs_roll_rad: max_roll,
        max_abs_pitch_rad: max_pitch,
        highest_z,
        non_finite_commands: flags.any_non_finite(),
        saturated_commands: flags.any_saturated(),
        log_rows: rows,
    };
    let json =
        serde_json::to_string_pretty(&metrics).map_err(|e| CliError::context("metrics.json", e))?;

    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).map_err(|e| CliError::context(dir.display(), e))?;
        write_atomically(&dir.join("log.csv"), &log)?;
        write_atomically(&dir.join("metrics.json"), &format!("{json}\n"))?;
    }
    if args.json {
        println!("{json}");
    } else {
        let s = &metrics.final_state;
        let v = &metrics.final_velocity_world;
        println!(
            "simulated {:.1} s ({}, current {} m/s toward {}°): final position [{:.3}, {:.3}, {:.3}] m, \
             world velocity [{:.3}, {:.3}, {:.3}] m/s, energy {:.3} Wh",
            metrics.duration_s,
            metrics.controller,
            args.current,
            args.current_direction,
            s[0],
            s[1],
            s[2],
            v[0],
            v[1],
            v[2],
            metrics.energy_wh
        );
        if let Some(dir) = &args.out {
            println!(
                "wrote {} and {}",
                dir.join("log.csv").display(),
                dir.join("metrics.json").display()
            );
        }
    }
    Ok(())
}
