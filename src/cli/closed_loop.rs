//! What `simulate` with a controller and `reproduce` share: loading a controller
//! configuration, a trajectory and a scenario, running, and writing a run's files.

use std::io::IsTerminal;
use std::path::Path;

use indicatif::{ProgressBar, ProgressStyle};
use mpc::{Controller, ControllerConfig, Variant, PAPER_CONFIGS};
use sim::closed_loop::{self, Policy, RunOutput, Scenario};
use sim::current::OceanCurrent;
use sim::plant::PlantConfig;
use trajectory::{preset, Trajectory, TrajectoryOptions, WaypointSet};
use uuv::VehicleParams;

use super::simulate::Args;
use super::CliError;

/// The configuration of `variant`: the embedded one (or `file`), with `overrides` applied.
pub fn controller_config(
    variant: Variant,
    file: Option<&Path>,
    overrides: &[String],
) -> Result<ControllerConfig, CliError> {
    let (text, source) = match file {
        Some(p) => (
            std::fs::read_to_string(p)
                .map_err(|e| CliError::context(format!("cannot read {}", p.display()), e))?,
            p.display().to_string(),
        ),
        None => {
            let (_, text) = PAPER_CONFIGS
                .iter()
                .find(|(v, _)| *v == variant)
                .expect("embedded");
            (
                text.to_string(),
                format!("configs/controllers/{}.toml", variant.slug()),
            )
        }
    };
    let cfg = ControllerConfig::with_overrides(&text, &source, overrides)
        .map_err(|e| CliError(e.to_string()))?;
    if file.is_some() && cfg.variant != variant {
        return Err(CliError(format!(
            "{source}: `variant` is {}, but --controller asks for {}",
            cfg.variant, variant
        )));
    }
    Ok(cfg)
}

/// A trajectory from a preset name or a waypoint file.
pub fn load_trajectory(
    preset_name: &str,
    waypoints: Option<&Path>,
) -> Result<Trajectory, CliError> {
    let (set, options, name) = match waypoints {
        Some(p) => (
            WaypointSet::from_path(p).map_err(|e| CliError(e.to_string()))?,
            TrajectoryOptions::default(),
            p.display().to_string(),
        ),
        None => {
            let pr = preset(preset_name).map_err(|e| CliError(e.to_string()))?;
            (
                pr.waypoints().map_err(|e| CliError(e.to_string()))?,
                pr.options,
                pr.name.to_string(),
            )
        }
    };
    Trajectory::new(&set, &options).map_err(|e| CliError::context(name, e))
}

/// A progress bar on standard error, hidden unless asked for or on a terminal.
pub fn progress_bar(len: u64, label: &str, force: bool) -> ProgressBar {
    if !(force || std::io::stderr().is_terminal()) {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(len);
    bar.set_style(
        ProgressStyle::with_template(
            "{prefix:>12} [{bar:30}] {pos}/{len} steps {elapsed_precise} eta {eta}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    bar.set_prefix(label.to_string());
    bar
}

/// Write `log.csv` and `metrics.json` of a run into `dir` (created), each atomically.
pub fn write_run(dir: &Path, out: &RunOutput) -> Result<(), CliError> {
    std::fs::create_dir_all(dir).map_err(|e| CliError::context(dir.display(), e))?;
    closed_loop::write_csv(&dir.join("log.csv"), &out.rows)
        .map_err(|e| CliError::context(dir.join("log.csv").display(), e))?;
    let json = serde_json::to_string_pretty(&out.metrics).map_err(|e| CliError(e.to_string()))?;
    super::write_atomically(&dir.join("metrics.json"), &format!("{json}\n"))
}

/// Write the run as MCAP to `path` (its folder created), rotor speeds with `params`' C_T.
pub fn write_run_mcap(
    path: &Path,
    out: &RunOutput,
    params: &VehicleParams,
) -> Result<(), CliError> {
    super::create_parent_dir(path)?;
    let options = sim::record::RecorderOptions {
        rotor_coefficient: Some(params.thrusters.rotor_coefficient),
        ..Default::default()
    };
    closed_loop::write_mcap(path, &out.rows, options)
        .map_err(|e| CliError::context(path.display(), e))?;
    Ok(())
}

/// `eompc simulate --controller <variant>`.
pub fn simulate(args: &Args) -> Result<(), CliError> {
    let variant = args.controller.variant().expect("a controller");
    let params = super::vehicle_params(args.vehicle.as_deref())?;
    let config = controller_config(variant, args.config.as_deref(), &args.set)?;
    let controller = Controller::new(config, &params).map_err(|e| CliError(e.to_string()))?;
    let traj = load_trajectory(&args.trajectory, args.waypoints.as_deref())?;
    let current = OceanCurrent::horizontal(args.current, args.current_direction);
    let scenario = Scenario {
        plant: PlantConfig {
            step: args.step,
            current,
            thruster_lag: !args.no_thruster_lag,
            partial_submersion: !args.no_partial_submersion,
            noise: None,
        },
        duration: args.duration,
        start: args.start.map(|p| {
            let mut s = traj.reference(traj.start_time()).state;
            s[..3].copy_from_slice(&p);
            s[6..].iter_mut().for_each(|v| *v = 0.0);
            s
        }),
        delay: args.delay,
        ..Scenario::default()
    };
    let mut policy = Policy::Mpc(Box::new(controller));
    let bar = progress_bar(0, variant.slug(), args.progress);
    let out = closed_loop::run(&mut policy, &traj, &scenario, &params, &mut |k, n| {
        if k == 1 {
            bar.set_length(n as u64);
        }
        bar.set_position(k as u64);
    })
    .map_err(|e| CliError(e.to_string()))?;
    bar.finish_and_clear();
    if let Some(dir) = &args.out {
        write_run(dir, &out)?;
    }
    if let Some(path) = &args.mcap {
        write_run_mcap(path, &out, &params)?;
    }
    let m = &out.metrics;
    if args.json {
        println!(
            "{}",
            serde_json::to_string(m).map_err(|e| CliError(e.to_string()))?
        );
    } else {
        println!(
            "{} current {} m/s: {:.1} s, position MAE {:.3} m, orientation MAE {:.2}°, energy {:.2} Wh \
             (command {:.2}), peak power {:.0} W, solve median {:.0} µs p99 {:.0} µs, failures {}",
            m.controller,
            m.current_mps,
            m.duration_s,
            m.position_mae_m,
            m.orientation_mae_deg,
            m.energy_wh,
            m.energy_command_wh,
            m.peak_power_w,
            m.solve_time_median_us,
            m.solve_time_p99_us,
            m.failures
        );
        if let Some(dir) = &args.out {
            println!("wrote {}/log.csv and metrics.json", dir.display());
        }
        if let Some(path) = &args.mcap {
            println!("wrote {}", path.display());
        }
    }
    Ok(())
}
