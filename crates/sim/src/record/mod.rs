//! Runs recorded as ROS 2 bags: a folder with the MCAP file (ROS 2 profile, `ros2msg` schemas,
//! `cdr` messages) and rosbag2's `metadata.yaml`, so that `ros2 bag info/play`, Foxglove and
//! other bag readers open it. The topics ([`topics`]) are those of the ROS 2 node —
//! `/rexrov2/pose_gt` and `/rexrov2/eompc/reference` (nav_msgs/Odometry), the six
//! `/rexrov2/thrusters/id_<i>/input` (FloatStamped rotor speeds), `/rexrov2/eompc/thrust`
//! (Float64MultiArray), `/rexrov2/eompc/diagnostics` (DiagnosticArray) — and for viewing:
//! `/tf` (the vehicle's pose), `/rexrov2/eompc/path` (nav_msgs/Path, once), the thrusters'
//! power, the tracking errors and the cycle's numbers.
//!
//! Log times and header stamps are the run's time t offset by
//! [`RecorderOptions::start_time_ns`] ([`clock`]). The folder is written as `<name>.partial/`
//! and renamed by [`McapRecorder::finish`]; a recorder dropped unfinished, or one whose write
//! failed, keeps what it wrote under the `.partial` name.

mod bag;
pub mod clock;
mod error;
mod log;
pub mod metadata;
mod recorder;
pub mod topics;

pub use bag::{check_replaceable, METADATA_FILE};
pub use error::RecordError;
pub use log::write_log;
pub use recorder::McapRecorder;

use rosmsg::{DiagnosticStatus, Level};

/// Where and how a run is recorded.
#[derive(Debug, Clone, PartialEq)]
pub struct RecorderOptions {
    /// Topic namespace [`/rexrov2`].
    pub namespace: String,
    /// Frame of poses [`world`].
    pub world_frame: String,
    /// Frame of the body [`rexrov2/base_link`].
    pub body_frame: String,
    /// C_T to write each thruster's rotor speed ω = sign(f)√(|f|/C_T); `None`: thrust only.
    pub rotor_coefficient: Option<f64>,
    /// The bag time of run time 0 [ns since the Unix epoch] [0; the CLI's default is the wall
    /// clock at the start of the run].
    pub start_time_ns: u64,
}

impl Default for RecorderOptions {
    /// The RexROV 2 of UUV Simulator (C_T of `configs/vehicles/rexrov2.toml`), clock from 0.
    fn default() -> Self {
        RecorderOptions {
            namespace: "/rexrov2".into(),
            world_frame: "world".into(),
            body_frame: "rexrov2/base_link".into(),
            rotor_coefficient: uuv::VehicleParams::rexrov2()
                .ok()
                .map(|p| p.thrusters.rotor_coefficient),
            start_time_ns: 0,
        }
    }
}

/// One control cycle's report, as the diagnostics topic carries it.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleDiagnostics {
    /// Solver status (`solved`, …).
    pub status: String,
    /// Solver iterations.
    pub iterations: usize,
    /// Solve time [µs].
    pub solve_time_us: f64,
    /// p(f_T, ν) (Eq. 20) [W].
    pub system_power_w: f64,
    /// Σ_j P_j(f_j) (Eq. 35) [W].
    pub thruster_power_w: f64,
    /// Energy so far [Wh].
    pub energy_wh: f64,
    /// Whether the command was the controller's own (false: a fallback).
    pub ok: bool,
}

impl CycleDiagnostics {
    /// As a `diagnostic_msgs/DiagnosticStatus` with the node's key names.
    pub fn to_status(&self, name: &str, hardware_id: &str) -> DiagnosticStatus {
        let level = if self.ok { Level::Ok } else { Level::Warn };
        let mut s = DiagnosticStatus::new(level, name, self.status.clone(), hardware_id);
        s.push("status", &self.status);
        s.push("iterations", self.iterations);
        s.push("solve_time_us", self.solve_time_us);
        s.push("system_power_w", self.system_power_w);
        s.push("thruster_power_w", self.thruster_power_w);
        s.push("energy_wh", self.energy_wh);
        s
    }

    /// The numbers, in the order of [`topics::CYCLE_LABEL`].
    pub fn numbers(&self) -> [f64; 5] {
        [
            self.iterations as f64,
            self.solve_time_us,
            self.system_power_w,
            self.thruster_power_w,
            self.energy_wh,
        ]
    }
}
