//! Who computes the thrust in a closed loop, and when a command takes effect.

use std::fmt;

use mpc::{Controller, Diagnostics, PathFollower, ReferenceSource};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// Who computes the thrust.
pub enum Policy {
    /// All thrusters off, stepped at the scenario's idle rate.
    Idle,
    /// An MPC controller: it samples the reference itself.
    Mpc(Box<Controller>),
    /// EO-PF: it follows its path by its own progress (the timed reference is not used).
    PathFollower(Box<PathFollower>),
}

/// One control instant's decision.
pub struct Decision {
    /// Thrust of each thruster (N), held until the next instant.
    pub command: [f64; 6],
    /// The controller's diagnostics (none for the idle policy).
    pub diagnostics: Option<Diagnostics>,
}

impl Policy {
    /// The name in logs and reports: `idle` or the variant's slug (`co-mpc1`, …).
    pub fn name(&self) -> String {
        match self {
            Policy::Idle => "idle".into(),
            Policy::Mpc(c) => c.config().variant.slug().into(),
            Policy::PathFollower(_) => crate::experiment::EO_PF.into(),
        }
    }

    /// The control period (s): the controller's, or `1 / idle_rate_hz`.
    pub fn interval(&self, idle_rate_hz: f64) -> f64 {
        match self {
            Policy::Idle => 1.0 / idle_rate_hz,
            Policy::Mpc(c) => c.interval(),
            Policy::PathFollower(c) => c.interval(),
        }
    }

    /// The command at `t` (s since the reference started) for the measured state.
    pub fn decide(
        &mut self,
        measured: &[f64; 12],
        t: f64,
        reference: &dyn ReferenceSource,
    ) -> Decision {
        match self {
            Policy::Idle => Decision {
                command: [0.0; 6],
                diagnostics: None,
            },
            Policy::PathFollower(c) => {
                let cmd = c.step(measured, t);
                Decision {
                    command: cmd.thrust,
                    diagnostics: Some(cmd.diagnostics),
                }
            }
            Policy::Mpc(c) => {
                let cmd = c.step(measured, t, reference);
                Decision {
                    command: cmd.thrust,
                    diagnostics: Some(cmd.diagnostics),
                }
            }
        }
    }
}

/// When a command takes effect after its control instant (SPEC §5, computation delay).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Delay {
    /// At once (the default).
    #[default]
    None,
    /// After a fixed time (s); the previous command holds until then.
    Fixed(f64),
    /// After the measured solve time.
    Measured,
}

impl Delay {
    /// How long the previous command still holds at a step of period `dt` whose solve took
    /// `solve_time_us` (the idle policy has none).
    pub fn at_step(&self, dt: f64, solve_time_us: Option<f64>) -> f64 {
        match self {
            Delay::None => 0.0,
            Delay::Fixed(d) => *d,
            Delay::Measured => solve_time_us.map_or(0.0, |us| (us * 1e-6).min(dt)),
        }
    }
}

impl fmt::Display for Delay {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Delay::None => f.write_str("none"),
            Delay::Measured => f.write_str("measured"),
            Delay::Fixed(d) => write!(f, "{d} s"),
        }
    }
}

impl std::str::FromStr for Delay {
    type Err = String;

    /// `none`, `measured`, or a number of seconds ≥ 0.
    fn from_str(s: &str) -> Result<Self, String> {
        match s.trim() {
            "none" => Ok(Delay::None),
            "measured" => Ok(Delay::Measured),
            other => match other.trim_end_matches('s').trim().parse::<f64>() {
                Ok(v) if v.is_finite() && v >= 0.0 => Ok(Delay::Fixed(v)),
                Ok(v) => Err(format!("a delay must be finite and ≥ 0 s, got {v}")),
                Err(_) => Err(format!("expected none, measured or seconds, got '{other}'")),
            },
        }
    }
}

/// In files: `"none"`, `"measured"` or a number of seconds.
impl Serialize for Delay {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Delay::None => s.serialize_str("none"),
            Delay::Measured => s.serialize_str("measured"),
            Delay::Fixed(d) => s.serialize_f64(*d),
        }
    }
}

impl<'de> Deserialize<'de> for Delay {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Raw {
            Seconds(f64),
            Word(String),
        }
        match Raw::deserialize(d)? {
            Raw::Seconds(v) if v.is_finite() && v >= 0.0 => Ok(Delay::Fixed(v)),
            Raw::Seconds(v) => Err(serde::de::Error::custom(format!(
                "a delay must be finite and ≥ 0 s, got {v}"
            ))),
            Raw::Word(w) => w.parse().map_err(serde::de::Error::custom),
        }
    }
}
