//! One module per subcommand. Each exposes `Args` (clap) and `run(Args) -> Result<(), CliError>`.

pub mod analyze;
pub mod bench;
pub mod closed_loop;
pub mod error;
pub mod node;
pub mod reproduce;
pub mod sim_node;
pub mod simulate;
pub mod solve;
pub mod trajectory;

pub use error::CliError;

/// The vehicle parameters: from a TOML file, or the embedded RexROV 2 preset.
pub fn vehicle_params(path: Option<&std::path::Path>) -> Result<uuv::VehicleParams, CliError> {
    match path {
        Some(p) => uuv::VehicleParams::from_toml_file(p).map_err(|e| CliError(e.to_string())),
        None => uuv::VehicleParams::rexrov2().map_err(|e| CliError(e.to_string())),
    }
}

/// Write `text` to `path` through a temporary file in the same folder, renamed into place, so
/// that a reader never sees half a file and an old file survives a failed write.
pub fn write_atomically(path: &std::path::Path, text: &str) -> Result<(), CliError> {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, text).map_err(|e| CliError::context(tmp.display(), e))?;
    std::fs::rename(&tmp, path).map_err(|e| CliError::context(path.display(), e))
}

/// Create the folder `path` is to be written in, if it names one.
pub fn create_parent_dir(path: &std::path::Path) -> Result<(), CliError> {
    match path.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(dir) => std::fs::create_dir_all(dir).map_err(|e| CliError::context(dir.display(), e)),
        None => Ok(()),
    }
}
