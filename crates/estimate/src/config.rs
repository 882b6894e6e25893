//! The `[estimator]` section of a controller's TOML: which disturbances are estimated, the
//! filter's noise model, validated field by field.

use serde::{Deserialize, Serialize};

/// Which components of the world-frame current the filter estimates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CurrentComponents {
    /// None: the current is left to the bias.
    None,
    /// The horizontal current (x, y in {I}); the usual case at a net pen.
    Horizontal,
    /// All three components.
    ThreeD,
}

impl CurrentComponents {
    /// Whether world axis `i` (0 x, 1 y, 2 z) is estimated.
    pub fn includes(self, i: usize) -> bool {
        match self {
            CurrentComponents::None => false,
            CurrentComponents::Horizontal => i < 2,
            CurrentComponents::ThreeD => i < 3,
        }
    }
}

/// A degree of freedom of the generalised force bias (body frame, FLU).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Dof {
    /// X (N).
    Surge,
    /// Y (N).
    Sway,
    /// Z (N).
    Heave,
    /// K (N m).
    Roll,
    /// M (N m).
    Pitch,
    /// N (N m).
    Yaw,
}

impl Dof {
    /// Its index in τ = (X, Y, Z, K, M, N).
    pub fn index(self) -> usize {
        self as usize
    }
}

/// Standard deviations of the process noise, per √s (a random walk for the disturbances).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ProcessNoise {
    /// Position (m/√s).
    pub position: f64,
    /// Euler angles (rad/√s).
    pub angle: f64,
    /// Linear velocity: the model's force error (m/s/√s).
    pub linear_velocity: f64,
    /// Angular velocity (rad/s/√s).
    pub angular_velocity: f64,
    /// Current (m/s/√s): how fast the sea may change.
    pub current: f64,
    /// Force bias (N/√s).
    pub force: f64,
    /// Moment bias (N m/√s).
    pub moment: f64,
}

/// Standard deviations of the measured state (what USBL/INS/DVL deliver).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MeasurementNoise {
    /// Position (m).
    pub position: f64,
    /// Euler angles (rad).
    pub angle: f64,
    /// Linear velocity over ground, body frame (m/s).
    pub linear_velocity: f64,
    /// Angular velocity (rad/s).
    pub angular_velocity: f64,
}

/// Standard deviations of the disturbances at the start (the state starts at its first
/// measurement with the measurement's).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct InitialUncertainty {
    /// Current (m/s).
    pub current: f64,
    /// Force bias (N).
    pub force: f64,
    /// Moment bias (N m).
    pub moment: f64,
}

/// The estimator of a controller.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EstimatorConfig {
    /// Off: the controller plans from the measurement in still water (the study).
    pub enabled: bool,
    /// The current components estimated.
    pub current: CurrentComponents,
    /// The degrees of freedom of the generalised force bias.
    pub bias: Vec<Dof>,
    /// Plan from the filtered state instead of the raw measurement.
    pub filtered_state: bool,
    /// Offset-free target: the thrust cost penalises f_T − f_s, f_s the thrust that holds the
    /// target in the estimated sea, instead of f_T (whose pull toward zero thrust leaves a
    /// steady offset against any steady force, the buoyancy as well as a current).
    pub input_target: bool,
    /// RK4 substeps of the filter's prediction over one control period.
    pub substeps: usize,
    /// Process noise.
    pub process: ProcessNoise,
    /// Measurement noise.
    pub measurement: MeasurementNoise,
    /// Initial uncertainty of the disturbances.
    pub initial: InitialUncertainty,
}

impl Default for ProcessNoise {
    fn default() -> Self {
        ProcessNoise {
            position: 0.002,
            angle: 0.001,
            linear_velocity: 0.01,
            angular_velocity: 0.005,
            current: 0.003,
            force: 10.0,
            moment: 5.0,
        }
    }
}

impl Default for MeasurementNoise {
    /// What a USBL-aided INS and a DVL give at a pen: 2 cm, 0.2°, 1 cm/s, 0.1°/s.
    fn default() -> Self {
        MeasurementNoise {
            position: 0.02,
            angle: 0.0035,
            linear_velocity: 0.01,
            angular_velocity: 0.002,
        }
    }
}

impl Default for InitialUncertainty {
    fn default() -> Self {
        InitialUncertainty {
            current: 0.5,
            force: 300.0,
            moment: 100.0,
        }
    }
}

impl Default for EstimatorConfig {
    /// Off; when turned on: the horizontal current and a bias in heave, roll, pitch and yaw
    /// (six disturbances for the six twist rows they enter, so the pair is detectable).
    fn default() -> Self {
        EstimatorConfig {
            enabled: false,
            current: CurrentComponents::Horizontal,
            bias: vec![Dof::Heave, Dof::Roll, Dof::Pitch, Dof::Yaw],
            filtered_state: true,
            input_target: true,
            substeps: 2,
            process: ProcessNoise::default(),
            measurement: MeasurementNoise::default(),
            initial: InitialUncertainty::default(),
        }
    }
}

/// `(field, message)` naming what is wrong.
pub type ConfigError = (String, String);

fn positive(field: &str, v: f64) -> Result<(), ConfigError> {
    if v.is_finite() && v > 0.0 && v <= 1e6 {
        Ok(())
    } else {
        Err((
            format!("estimator.{field}"),
            format!("must be finite, > 0 and ≤ 1e6, got {v}"),
        ))
    }
}

impl EstimatorConfig {
    /// Every standard deviation finite and positive, substeps 1–100, no bias DOF twice.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let p = &self.process;
        for (f, v) in [
            ("process.position", p.position),
            ("process.angle", p.angle),
            ("process.linear_velocity", p.linear_velocity),
            ("process.angular_velocity", p.angular_velocity),
            ("process.current", p.current),
            ("process.force", p.force),
            ("process.moment", p.moment),
            ("measurement.position", self.measurement.position),
            ("measurement.angle", self.measurement.angle),
            (
                "measurement.linear_velocity",
                self.measurement.linear_velocity,
            ),
            (
                "measurement.angular_velocity",
                self.measurement.angular_velocity,
            ),
            ("initial.current", self.initial.current),
            ("initial.force", self.initial.force),
            ("initial.moment", self.initial.moment),
        ] {
            positive(f, v)?;
        }
        if !(1..=100).contains(&self.substeps) {
            return Err((
                "estimator.substeps".into(),
                format!("must be 1–100, got {}", self.substeps),
            ));
        }
        for (i, d) in self.bias.iter().enumerate() {
            if self.bias[..i].contains(d) {
                return Err(("estimator.bias".into(), format!("lists {d:?} twice")));
            }
        }
        Ok(())
    }
}
