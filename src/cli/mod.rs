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
