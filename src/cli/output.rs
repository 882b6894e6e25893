//! What the subcommands write: files atomically, a run's folder, a ROS 2 bag, progress on stderr.

use std::io::IsTerminal;
use std::path::Path;

use indicatif::{ProgressBar, ProgressStyle};
use sim::closed_loop::{Log, Metrics};

use super::CliError;

/// Write `text` to `path` through a temporary file in the same folder, renamed into place, so
/// that a reader never sees half a file and an old file survives a failed write.
pub fn write_atomically(path: &Path, text: &str) -> Result<(), CliError> {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, text).map_err(|e| CliError::context(tmp.display(), e))?;
    std::fs::rename(&tmp, path).map_err(|e| CliError::context(path.display(), e))
}

/// Create the folder `path` is to be written in, if it names one.
pub fn create_parent_dir(path: &Path) -> Result<(), CliError> {
    match path.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(dir) => std::fs::create_dir_all(dir).map_err(|e| CliError::context(dir.display(), e)),
        None => Ok(()),
    }
}

/// `value` as pretty JSON with a final newline.
pub fn json<T: serde::Serialize>(value: &T) -> Result<String, CliError> {
    serde_json::to_string_pretty(value)
        .map(|s| s + "\n")
        .map_err(|e| CliError(e.to_string()))
}

/// A run's folder: `log.csv` and `run.toml` (the log, [`Log::write`]), `metrics.json`, and the
/// controller's whole configuration as `controller.toml` when there is one.
pub fn write_run(
    dir: &Path,
    log: &Log,
    metrics: &Metrics,
    controller: Option<&mpc::ControllerConfig>,
) -> Result<(), CliError> {
    log.write(dir)
        .map_err(|e| CliError::context(dir.display(), e))?;
    write_atomically(&dir.join("metrics.json"), &json(metrics)?)?;
    if let Some(config) = controller {
        let text = toml::to_string(config).map_err(|e| CliError(e.to_string()))?;
        write_atomically(
            &dir.join("controller.toml"),
            &format!("# the controller of this run, every field as it was used\n{text}"),
        )?;
    }
    Ok(())
}

/// The folder of a finished run ([`write_run`] of its log, metrics and configuration).
pub fn write_result(dir: &Path, result: &sim::experiment::RunResult) -> Result<(), CliError> {
    write_run(
        dir,
        &result.log,
        &result.metrics,
        result.controller_config(),
    )
}

/// Write the run as a ROS 2 bag folder at `path` (its parent created), rotor speeds with
/// `params`' C_T, run time 0 at `start_time_ns` on the bag's clock.
pub fn write_run_bag(
    path: &Path,
    log: &Log,
    params: &uuv::VehicleParams,
    start_time_ns: u64,
) -> Result<(), CliError> {
    create_parent_dir(path)?;
    let options = sim::record::RecorderOptions {
        rotor_coefficient: Some(params.thrusters.rotor_coefficient),
        start_time_ns,
        ..Default::default()
    };
    sim::record::write_log(path, log, options).map_err(|e| CliError::context(path.display(), e))?;
    Ok(())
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
