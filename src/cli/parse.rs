//! Value parsers of the command line, and the controller choices derived from `mpc::Variant`.

use clap::builder::PossibleValue;
use mpc::Variant;

fn number(s: &str) -> Result<f64, String> {
    s.trim()
        .parse::<f64>()
        .map_err(|_| format!("'{s}' is not a number"))
}

/// A finite number.
pub fn finite(s: &str) -> Result<f64, String> {
    let v = number(s)?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("must be finite, got {v}"))
    }
}

/// A finite number ≥ 0.
pub fn non_negative(s: &str) -> Result<f64, String> {
    let v = finite(s)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("must be zero or positive, got {v}"))
    }
}

/// A finite number > 0.
pub fn positive(s: &str) -> Result<f64, String> {
    let v = finite(s)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("must be positive, got {v}"))
    }
}

/// A bag's start time: nanoseconds since the Unix epoch or an RFC 3339 date-time
/// ([`sim::record::clock::parse_start_time`]).
pub fn start_time(s: &str) -> Result<u64, String> {
    sim::record::clock::parse_start_time(s)
}

/// `X,Y,Z`, three finite numbers.
pub fn position(s: &str) -> Result<[f64; 3], String> {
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

/// The parallel runs of `--jobs`: the flag (at least 1), else the number of cores.
pub fn jobs(flag: Option<usize>) -> Result<usize, super::CliError> {
    match flag {
        Some(0) => Err(super::CliError("--jobs must be at least 1".into())),
        Some(n) => Ok(n),
        None => Ok(std::thread::available_parallelism().map_or(1, |n| n.get())),
    }
}

/// `none`, `measured` or seconds ≥ 0.
pub fn delay(s: &str) -> Result<sim::closed_loop::Delay, String> {
    s.parse()
}

/// `--sensor-noise`: `none`, `default` (the estimator's default measurement noise: what a
/// USBL-aided INS and a DVL give at a pen) or four standard deviations `P,A,V,W` (position m,
/// angles rad, linear velocity m/s, angular velocity rad/s), each finite and ≥ 0.
pub fn sensor_noise(s: &str) -> Result<SensorNoiseArg, String> {
    sensor_noise_values(s).map(SensorNoiseArg)
}

/// The value of `--sensor-noise`: four standard deviations, or none.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorNoiseArg(pub Option<[f64; 4]>);

fn sensor_noise_values(s: &str) -> Result<Option<[f64; 4]>, String> {
    match s.trim() {
        "none" => Ok(None),
        "default" => {
            let m = estimate::EstimatorConfig::default().measurement;
            Ok(Some([
                m.position,
                m.angle,
                m.linear_velocity,
                m.angular_velocity,
            ]))
        }
        other => {
            let parts: Vec<&str> = other.split(',').collect();
            if parts.len() != 4 {
                return Err(format!(
                    "expected none, default or four standard deviations P,A,V,W, got '{other}'"
                ));
            }
            let mut out = [0.0; 4];
            for (o, p) in out.iter_mut().zip(&parts) {
                *o = match p.trim().parse::<f64>() {
                    Ok(v) if v.is_finite() && v >= 0.0 => v,
                    _ => {
                        return Err(format!(
                            "'{}' is not a finite standard deviation ≥ 0",
                            p.trim()
                        ))
                    }
                };
            }
            Ok(Some(out))
        }
    }
}

/// The study's variants as command-line values: their slugs, with their summaries as help.
fn variant_value(v: Variant) -> PossibleValue {
    PossibleValue::new(v.slug()).help(v.summary())
}

const N: usize = Variant::ALL.len();

/// Who computes the thrust in `eompc simulate`: idle or one of the study's variants.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SimController {
    /// All thrusters off: the vehicle floats up and drifts with the current.
    Idle,
    /// An MPC variant.
    Mpc(Variant),
    /// EO-PF, the energy-optimal path follower.
    EoPf,
}

const SIM_CONTROLLERS: [SimController; N + 2] = {
    let mut all = [SimController::Idle; N + 2];
    let mut i = 0;
    while i < N {
        all[i + 1] = SimController::Mpc(Variant::ALL[i]);
        i += 1;
    }
    all[N + 1] = SimController::EoPf;
    all
};

impl clap::ValueEnum for SimController {
    fn value_variants<'a>() -> &'a [Self] {
        &SIM_CONTROLLERS
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(match self {
            SimController::Idle => PossibleValue::new("idle")
                .help("All thrusters off: the vehicle floats up and drifts with the current"),
            SimController::Mpc(v) => variant_value(*v),
            SimController::EoPf => PossibleValue::new("eo-pf").help(
                "The energy-optimal path follower (configs/controllers/eo-pf.toml), guided by --plan",
            ),
        })
    }
}

/// The law `eompc node` runs: one of the study's variants, or the PD stand-in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NodeController {
    /// An MPC variant.
    Mpc(Variant),
    /// PD + restoring feed-forward (a simple law for testing the wiring).
    StandIn,
}

const NODE_CONTROLLERS: [NodeController; N + 1] = {
    let mut all = [NodeController::StandIn; N + 1];
    let mut i = 0;
    while i < N {
        all[i] = NodeController::Mpc(Variant::ALL[i]);
        i += 1;
    }
    all
};

impl clap::ValueEnum for NodeController {
    fn value_variants<'a>() -> &'a [Self] {
        &NODE_CONTROLLERS
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(match self {
            NodeController::Mpc(v) => variant_value(*v),
            NodeController::StandIn => PossibleValue::new("stand-in")
                .help("PD + restoring feed-forward, clipped to ±800 N (for testing the wiring)"),
        })
    }
}
