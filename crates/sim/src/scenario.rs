//! A scenario: the world one closed-loop run happens in — what the vehicle follows, the sea,
//! the plant's fidelity, the start, the time and the computation delay. Read from TOML
//! (`configs/scenarios/*.toml`) or built in code, validated with errors that name the field,
//! and written beside every run's log so the run can be repeated and its metrics recomputed.

use std::fmt;
use std::path::PathBuf;

use mpc::{Hold, ReferenceSource};
use serde::{Deserialize, Serialize};
use trajectory::Trajectory;

use crate::closed_loop::Delay;
use crate::current::{CurrentTurn, OceanCurrent};
use crate::faults::Faults;
use crate::plant::noise::SensorNoise;
use crate::plant::PlantConfig;

/// A held pose's run lasts this long unless told otherwise (s).
pub const HOLD_DURATION_S: f64 = 60.0;
/// The longest run the runner keeps in memory (s of simulated time): 11.6 days.
pub const MAX_DURATION_S: f64 = 1e6;

/// Everything about a run but the controller.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// What the vehicle follows.
    pub reference: ReferenceSpec,
    /// The ocean current.
    #[serde(default)]
    pub current: CurrentSpec,
    /// The plant's fidelity.
    #[serde(default)]
    pub plant: PlantSpec,
    /// Simulated time (s); absent: until the trajectory ends (a held pose: 60 s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub duration_s: Option<f64>,
    /// Start position in {I} (m, z up); absent: the reference's start. The vehicle starts at
    /// rest with the reference's attitude there.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<[f64; 3]>,
    /// When each command takes effect after its control instant.
    #[serde(default)]
    pub delay: Delay,
    /// Control rate of the idle policy (Hz); a controller brings its own.
    #[serde(default = "default_idle_rate")]
    pub idle_rate_hz: f64,
    /// What goes wrong (none by default).
    #[serde(default, skip_serializing_if = "Faults::is_none")]
    pub faults: Faults,
}

fn default_idle_rate() -> f64 {
    5.0
}

/// What the vehicle follows.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum ReferenceSpec {
    /// A named trajectory preset, e.g. `blue-endeavour`.
    Preset(String),
    /// A waypoint file (UUV Simulator's YAML, or the same keys in TOML).
    Waypoints(PathBuf),
    /// Hold one pose: level, at `position` (m) with yaw `yaw_deg`.
    Hold {
        /// Position in {I} (m, z up).
        position: [f64; 3],
        /// Heading (degrees from +x toward +y).
        #[serde(default)]
        yaw_deg: f64,
    },
}

/// A horizontal current.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurrentSpec {
    /// Speed (m/s).
    #[serde(default)]
    pub speed_mps: f64,
    /// Direction it flows toward (degrees from +x toward +y; 90 is the study's +y).
    #[serde(default = "default_direction")]
    pub direction_deg: f64,
    /// A turn of the direction during the run; absent: steady.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub turn: Option<CurrentTurn>,
}

fn default_direction() -> f64 {
    90.0
}

impl Default for CurrentSpec {
    fn default() -> Self {
        CurrentSpec {
            speed_mps: 0.0,
            direction_deg: default_direction(),
            turn: None,
        }
    }
}

/// The plant's fidelity (SPEC §3).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantSpec {
    /// Fixed RK4 step (s; Gazebo's physics runs at 2 ms).
    #[serde(default = "default_step")]
    pub step_s: f64,
    /// First-order lag on the rotor speed (τ from the vehicle file).
    #[serde(default = "yes")]
    pub thruster_lag: bool,
    /// Gazebo's buoyancy that falls off near the surface.
    #[serde(default = "yes")]
    pub partial_submersion: bool,
    /// Gaussian noise on the state the controller sees; absent: exact.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise: Option<SensorNoise>,
}

fn default_step() -> f64 {
    0.002
}

fn yes() -> bool {
    true
}

impl Default for PlantSpec {
    fn default() -> Self {
        PlantSpec {
            step_s: default_step(),
            thruster_lag: true,
            partial_submersion: true,
            noise: None,
        }
    }
}

/// A scenario value that makes no sense, or a reference that cannot be loaded.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioError {
    /// The field (dotted path), e.g. `current.speed_mps`.
    pub field: String,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "scenario `{}`: {}", self.field, self.message)
    }
}

impl std::error::Error for ScenarioError {}

/// A number as a message shows it: in exponent form once it is too long to read.
fn shown(v: f64) -> String {
    if v.abs() >= 1e7 {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

fn bad(field: &str, message: String) -> ScenarioError {
    ScenarioError {
        field: field.into(),
        message,
    }
}

impl Scenario {
    /// Follow `reference` in still water with the default plant.
    pub fn new(reference: ReferenceSpec) -> Self {
        Scenario {
            reference,
            current: CurrentSpec::default(),
            plant: PlantSpec::default(),
            duration_s: None,
            start: None,
            delay: Delay::None,
            idle_rate_hz: default_idle_rate(),
            faults: Faults::default(),
        }
    }

    /// Parse and validate a scenario file's text; `source` names it in errors.
    pub fn from_toml_str(text: &str, source: &str) -> Result<Self, ScenarioError> {
        let scenario: Scenario = mpc::toml_fields::from_str(text).map_err(|e| match &e.field {
            Some(field) => bad(field, format!("{source}: {}", e.message_at_line())),
            None => bad(source, e.message_at_line()),
        })?;
        scenario.validate()?;
        Ok(scenario)
    }

    /// The scenario as TOML (what is written beside a run's log).
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// Check every value; the error names the field.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let c = &self.current;
        if !(c.speed_mps.is_finite() && c.speed_mps >= 0.0) {
            return Err(bad(
                "current.speed_mps",
                format!("must be zero or positive, got {}", c.speed_mps),
            ));
        }
        if !c.direction_deg.is_finite() {
            return Err(bad(
                "current.direction_deg",
                format!("must be finite, got {}", c.direction_deg),
            ));
        }
        if let Some(turn) = &c.turn {
            turn.validate()
                .map_err(|(f, m)| bad(&format!("current.turn.{f}"), m))?;
            if self.faults.current_variation.is_some() {
                return Err(bad(
                    "current.turn",
                    "a turning current and a varying one (faults.current_variation) do not \
                     combine; give one"
                        .into(),
                ));
            }
        }
        // 10 µs to 0.1 s: a step of 1e-300 s made a run of 10^299 plant steps (it hung).
        if !(1e-5..=0.1).contains(&self.plant.step_s) {
            return Err(bad(
                "plant.step_s",
                format!("must be in [1e-5, 0.1] s, got {}", shown(self.plant.step_s)),
            ));
        }
        if let Some(d) = self.duration_s {
            if !(d.is_finite() && d > 0.0 && d <= MAX_DURATION_S) {
                return Err(bad(
                    "duration_s",
                    format!(
                        "must be positive and at most {MAX_DURATION_S:e} s, got {}",
                        shown(d)
                    ),
                ));
            }
        }
        if let Some(p) = self.start {
            if p.iter().any(|v| !v.is_finite()) {
                return Err(bad("start", format!("must be finite, got {p:?}")));
            }
        }
        if let ReferenceSpec::Hold { position, yaw_deg } = &self.reference {
            if position.iter().chain([yaw_deg]).any(|v| !v.is_finite()) {
                return Err(bad(
                    "reference.hold",
                    format!("must be finite, got position {position:?}, yaw {yaw_deg}°"),
                ));
            }
        }
        if let Delay::Fixed(d) = self.delay {
            if !(d.is_finite() && d >= 0.0) {
                return Err(bad("delay", format!("must be ≥ 0 s, got {d}")));
            }
        }
        if let Some(noise) = &self.plant.noise {
            noise
                .validate()
                .map_err(|(field, message)| bad(&format!("plant.noise.{field}"), message))?;
        }
        // The controllers' bounds: a rate of 1e300 Hz made a row count no Vec can hold.
        let (lo, hi) = (mpc::config::MIN_RATE_HZ, mpc::config::MAX_RATE_HZ);
        if !(lo..=hi).contains(&self.idle_rate_hz) {
            return Err(bad(
                "idle_rate_hz",
                format!(
                    "must be a rate in [{lo}, {hi}] Hz, got {}",
                    shown(self.idle_rate_hz)
                ),
            ));
        }
        self.faults.validate()
    }

    /// The ocean current.
    pub fn ocean_current(&self) -> OceanCurrent {
        OceanCurrent::horizontal(self.current.speed_mps, self.current.direction_deg)
    }

    /// The plant's vehicle: `params` with the scenario's mismatch, if any (the controller's
    /// model is built from `params` as they are).
    pub fn plant_params(&self, params: &uuv::VehicleParams) -> uuv::VehicleParams {
        self.faults
            .mismatch
            .map_or_else(|| params.clone(), |m| m.apply(params))
    }

    /// The plant's configuration.
    pub fn plant_config(&self) -> PlantConfig {
        PlantConfig {
            step: self.plant.step_s,
            current: self.ocean_current(),
            thruster_lag: self.plant.thruster_lag,
            partial_submersion: self.plant.partial_submersion,
            noise: self.plant.noise,
            current_variation: self.faults.current_variation,
            current_turn: self.current.turn,
            stuck_thruster: self.faults.stuck_thruster,
        }
    }
}

/// A loaded reference.
#[derive(Clone, Debug)]
pub enum Reference {
    /// A timed trajectory.
    Trajectory(Box<Trajectory>),
    /// A held pose.
    Hold(Hold),
}

impl ReferenceSource for Reference {
    fn reference(&self, t: f64) -> [f64; 12] {
        match self {
            Reference::Trajectory(traj) => ReferenceSource::reference(traj.as_ref(), t),
            Reference::Hold(hold) => hold.reference(t),
        }
    }
}

impl Reference {
    /// How long the reference lasts (s): a trajectory's duration; a held pose, forever.
    pub fn duration(&self) -> Option<f64> {
        match self {
            Reference::Trajectory(traj) => Some(traj.end_time() - traj.start_time()),
            Reference::Hold(_) => None,
        }
    }

    /// The trajectory, if the reference is one.
    pub fn trajectory(&self) -> Option<&Trajectory> {
        match self {
            Reference::Trajectory(traj) => Some(traj),
            Reference::Hold(_) => None,
        }
    }
}

impl ReferenceSpec {
    /// Load the reference: build the preset's or the file's trajectory, or the held pose.
    pub fn load(&self) -> Result<Reference, ScenarioError> {
        let field = "reference";
        match self {
            ReferenceSpec::Preset(name) => {
                let preset = trajectory::preset(name).map_err(|e| bad(field, e.to_string()))?;
                let set = preset.waypoints().map_err(|e| bad(field, e.to_string()))?;
                Trajectory::new(&set, &preset.options)
                    .map(|t| Reference::Trajectory(Box::new(t)))
                    .map_err(|e| bad(field, format!("{name}: {e}")))
            }
            ReferenceSpec::Waypoints(path) => {
                let set = trajectory::WaypointSet::from_path(path)
                    .map_err(|e| bad(field, e.to_string()))?;
                Trajectory::new(&set, &trajectory::TrajectoryOptions::default())
                    .map(|t| Reference::Trajectory(Box::new(t)))
                    .map_err(|e| bad(field, format!("{}: {e}", path.display())))
            }
            ReferenceSpec::Hold { position, yaw_deg } => {
                let mut pose = [0.0; 12];
                pose[..3].copy_from_slice(position);
                pose[5] = yaw_deg.to_radians();
                Ok(Reference::Hold(Hold(pose)))
            }
        }
    }

    /// A preset name, else a waypoint file: how the command line and the node name a path.
    pub fn named(name: &str) -> ReferenceSpec {
        if trajectory::preset(name).is_ok() {
            ReferenceSpec::Preset(name.into())
        } else {
            ReferenceSpec::Waypoints(name.into())
        }
    }

    /// A word for reports: the preset's name, the file, or "hold".
    pub fn label(&self) -> String {
        match self {
            ReferenceSpec::Preset(name) => name.clone(),
            ReferenceSpec::Waypoints(path) => path.display().to_string(),
            ReferenceSpec::Hold { .. } => "hold".into(),
        }
    }
}
