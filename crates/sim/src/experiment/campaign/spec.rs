//! A campaign's spec (`configs/campaigns/*.toml`): its controllers, the number of runs, the
//! base scenario, and for each fault whether it is on, in what share of the runs, and the
//! ranges its values are drawn from. Parsed with `deny_unknown_fields` and validated; every
//! error names the field.

use mpc::Variant;
use serde::{Deserialize, Serialize};

pub use super::toggle::Fault;
use crate::scenario::{Scenario, ScenarioError};

/// The default campaign: 1 000 runs of the study's controllers under every fault.
pub const DEFAULT_CAMPAIGN: &str = include_str!("../../../../../configs/campaigns/default.toml");

/// A closed interval `[lo, hi]` a value is drawn from, uniformly.
pub type Range = [f64; 2];

/// Everything a campaign is made of.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CampaignSpec {
    /// A word for reports and folders.
    pub name: String,
    /// What the campaign is, in a line.
    pub description: String,
    /// Runs in all; run k is controller k mod C in drawn scenario ⌊k / C⌋ (C controllers), so
    /// every controller meets the same scenarios.
    pub runs: usize,
    /// The seed every draw derives from.
    pub seed: u64,
    /// A run is complete if it ran its whole duration and ended within this of the
    /// reference's end (m).
    pub completion_distance_m: f64,
    /// The campaign's goals (issue 11 §2).
    #[serde(default)]
    pub goals: Goals,
    /// The controllers, each run in every drawn scenario.
    pub controllers: Vec<ControllerEntry>,
    /// The scenario the faults are drawn into.
    pub scenario: Scenario,
    /// The faults and their ranges.
    #[serde(default)]
    pub faults: FaultRanges,
}

/// One controller of a campaign.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerEntry {
    /// Its name in the records, unique in the campaign (`eo-mpc1-zero`).
    pub label: String,
    /// The study's variant; its embedded configuration is the base.
    pub variant: Variant,
    /// Overrides of the configuration, as `--set` (`failure.fallback="zero"`).
    #[serde(default)]
    pub set: Vec<String>,
}

/// What the campaign must show (issue 11 §2).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Goals {
    /// Runs with a current up to this (m/s) and no stuck thruster …
    pub current_max_mps: f64,
    /// … finish with a position MAE up to this (m) …
    pub position_mae_m: f64,
    /// … in at least this share of them.
    pub share: f64,
    /// No run is in failure longer than this (s of simulated time) without a logged reason.
    pub failure_streak_s: f64,
}

impl Default for Goals {
    fn default() -> Self {
        Goals {
            current_max_mps: 0.9,
            position_mae_m: 1.5,
            share: 0.95,
            failure_streak_s: 1.0,
        }
    }
}

/// The faults a campaign draws from; an absent table is a fault that never happens.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaultRanges {
    /// A current of any horizontal direction, steady or slowly varying.
    pub current: Option<Fault<CurrentRange>>,
    /// The plant's vehicle against the controller's model.
    pub mismatch: Option<Fault<MismatchRange>>,
    /// Gaussian noise on pose and twist.
    pub noise: Option<Fault<NoiseLevels>>,
    /// Samples lost: dropped or NaN.
    pub measurement_loss: Option<Fault<LossRange>>,
    /// One thruster stuck at zero or at half its limit from some time on.
    pub stuck_thruster: Option<Fault<StuckRange>>,
    /// Position glitches of one sample.
    pub pose_jumps: Option<Fault<JumpRange>>,
    /// The computation delay of each command.
    pub delay: Option<Fault<DelayRange>>,
}

/// A current: speed, any horizontal direction, steady or a Gauss–Markov process.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurrentRange {
    /// Its (mean) speed (m/s).
    pub speed_mps: Range,
    /// The share of the currents that vary (the others are steady).
    pub varying_probability: f64,
    /// Correlation time of a varying current (s).
    pub time_constant_s: f64,
    /// Standard deviation of a varying current's speed (m/s); it stays in [0, speed_mps[1]].
    pub speed_std_mps: f64,
    /// Standard deviation of a varying current's direction (degrees).
    pub direction_std_deg: f64,
}

/// Relative plant–model errors (0.1 = the plant's is 10 % larger).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MismatchRange {
    /// Rigid-body mass and inertia.
    pub mass: Range,
    /// Added mass.
    pub added_mass: Range,
    /// Damping.
    pub damping: Range,
    /// Net buoyancy B − W.
    pub net_buoyancy: Range,
}

/// Standard deviations of the sensor noise.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoiseLevels {
    /// Position (m).
    pub position_m: f64,
    /// Euler angles (rad).
    pub angle_rad: f64,
    /// Linear velocity (m/s).
    pub linear_velocity_mps: f64,
    /// Angular velocity (rad/s).
    pub angular_velocity_radps: f64,
}

/// Lost samples.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LossRange {
    /// The share of the samples lost.
    pub rate: Range,
    /// The share of the lost samples delivered as NaN (the others are dropped).
    pub nan_fraction: f64,
}

/// A stuck thruster.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StuckRange {
    /// When it sticks, as a share of the run's duration.
    pub start_fraction: Range,
    /// The share of the stuck thrusters held at half the limit (the others at zero).
    pub half_limit_probability: f64,
}

/// Pose jumps.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JumpRange {
    /// How many in a run (whole numbers).
    pub count: [usize; 2],
    /// How far each jumps (m), in a direction uniform on the sphere.
    pub magnitude_m: Range,
}

/// A computation delay.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DelayRange {
    /// The delay as a share of the control period, in [0, 1).
    pub period_fraction: Range,
}

/// A spec that makes no sense: the file, the field, what is wrong (the experiment layer's one
/// error of a spec file).
pub type SpecError = crate::experiment::SetError;

type Check = Result<(), (String, String)>;

fn fail(field: &str, message: String) -> Check {
    Err((field.into(), message))
}

fn in_range(field: &str, v: f64, lo: f64, hi: f64) -> Check {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(())
    } else {
        fail(field, format!("must be in [{lo}, {hi}], got {v}"))
    }
}

fn range_within(field: &str, r: &Range, lo: f64, hi: f64) -> Check {
    in_range(field, r[0], lo, hi)?;
    in_range(field, r[1], lo, hi)?;
    if r[0] > r[1] {
        return fail(field, format!("[lo, hi] needs lo ≤ hi, got {r:?}"));
    }
    Ok(())
}

impl<T> Fault<T> {
    fn check(&self, table: &str) -> Check {
        in_range(&format!("{table}.probability"), self.probability, 0.0, 1.0)
    }
}

impl FaultRanges {
    fn check(&self) -> Check {
        if let Some(c) = &self.current {
            c.check("faults.current")?;
            range_within("faults.current.speed_mps", &c.values.speed_mps, 0.0, 5.0)?;
            let p = c.values.varying_probability;
            in_range("faults.current.varying_probability", p, 0.0, 1.0)?;
            in_range(
                "faults.current.time_constant_s",
                c.values.time_constant_s,
                1e-3,
                1e6,
            )?;
            in_range(
                "faults.current.speed_std_mps",
                c.values.speed_std_mps,
                0.0,
                5.0,
            )?;
            in_range(
                "faults.current.direction_std_deg",
                c.values.direction_std_deg,
                0.0,
                180.0,
            )?;
        }
        if let Some(m) = &self.mismatch {
            m.check("faults.mismatch")?;
            range_within("faults.mismatch.mass", &m.values.mass, -0.9, 1.0)?;
            range_within(
                "faults.mismatch.added_mass",
                &m.values.added_mass,
                -0.9,
                1.0,
            )?;
            range_within("faults.mismatch.damping", &m.values.damping, -0.9, 1.0)?;
            range_within(
                "faults.mismatch.net_buoyancy",
                &m.values.net_buoyancy,
                -2.0,
                2.0,
            )?;
        }
        if let Some(n) = &self.noise {
            n.check("faults.noise")?;
            in_range("faults.noise.position_m", n.values.position_m, 0.0, 100.0)?;
            in_range("faults.noise.angle_rad", n.values.angle_rad, 0.0, 10.0)?;
            let v = n.values.linear_velocity_mps;
            in_range("faults.noise.linear_velocity_mps", v, 0.0, 100.0)?;
            let w = n.values.angular_velocity_radps;
            in_range("faults.noise.angular_velocity_radps", w, 0.0, 100.0)?;
        }
        if let Some(l) = &self.measurement_loss {
            l.check("faults.measurement_loss")?;
            range_within("faults.measurement_loss.rate", &l.values.rate, 0.0, 1.0)?;
            in_range(
                "faults.measurement_loss.nan_fraction",
                l.values.nan_fraction,
                0.0,
                1.0,
            )?;
        }
        if let Some(s) = &self.stuck_thruster {
            s.check("faults.stuck_thruster")?;
            range_within(
                "faults.stuck_thruster.start_fraction",
                &s.values.start_fraction,
                0.0,
                1.0,
            )?;
            let p = s.values.half_limit_probability;
            in_range("faults.stuck_thruster.half_limit_probability", p, 0.0, 1.0)?;
        }
        if let Some(j) = &self.pose_jumps {
            j.check("faults.pose_jumps")?;
            if j.values.count[0] > j.values.count[1] || j.values.count[1] > 1000 {
                let c = j.values.count;
                return fail(
                    "faults.pose_jumps.count",
                    format!("[lo, hi] needs lo ≤ hi ≤ 1000, got {c:?}"),
                );
            }
            range_within(
                "faults.pose_jumps.magnitude_m",
                &j.values.magnitude_m,
                0.0,
                100.0,
            )?;
        }
        if let Some(d) = &self.delay {
            d.check("faults.delay")?;
            range_within(
                "faults.delay.period_fraction",
                &d.values.period_fraction,
                0.0,
                1.0,
            )?;
            if d.values.period_fraction[0] >= 1.0 {
                return fail(
                    "faults.delay.period_fraction",
                    "a delay must be shorter than the control period (lo < 1)".into(),
                );
            }
        }
        Ok(())
    }
}

impl CampaignSpec {
    /// Parse and validate a spec's text; `source` names it in errors.
    pub fn from_toml_str(text: &str, source: &str) -> Result<Self, SpecError> {
        let err = |field: Option<String>, message: String| SpecError {
            source: source.into(),
            field,
            message,
        };
        let spec: CampaignSpec = mpc::toml_fields::from_str(text)
            .map_err(|e| err(e.field.clone(), e.message_at_line()))?;
        spec.validate()
            .map_err(|(field, message)| err(Some(field), message))?;
        Ok(spec)
    }

    /// The embedded default campaign.
    pub fn default_campaign() -> Self {
        Self::from_toml_str(DEFAULT_CAMPAIGN, "configs/campaigns/default.toml")
            .expect("the embedded default campaign is valid")
    }

    /// The spec as TOML (what each output folder keeps, so that shards can be checked to be
    /// of one campaign).
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// Check every value; the error is (field, message).
    pub fn validate(&self) -> Check {
        if self.runs == 0 || self.runs > 10_000_000 {
            return fail("runs", format!("must be 1 to 10⁷, got {}", self.runs));
        }
        in_range(
            "completion_distance_m",
            self.completion_distance_m,
            0.0,
            1e4,
        )?;
        let g = &self.goals;
        in_range("goals.current_max_mps", g.current_max_mps, 0.0, 10.0)?;
        in_range("goals.position_mae_m", g.position_mae_m, 0.0, 1e4)?;
        in_range("goals.share", g.share, 0.0, 1.0)?;
        in_range("goals.failure_streak_s", g.failure_streak_s, 0.0, 1e6)?;
        if self.controllers.is_empty() {
            return fail("controllers", "names no controller".into());
        }
        for (i, c) in self.controllers.iter().enumerate() {
            let ok = !c.label.is_empty()
                && c.label
                    .chars()
                    .all(|ch| ch.is_ascii_alphanumeric() || "-_.".contains(ch));
            if !ok {
                return fail(
                    &format!("controllers[{i}].label"),
                    format!(
                        "must be letters, digits, '-', '_' or '.', got '{}'",
                        c.label
                    ),
                );
            }
            if self.controllers[..i].iter().any(|o| o.label == c.label) {
                return fail(
                    &format!("controllers[{i}].label"),
                    format!("'{}' is used twice", c.label),
                );
            }
        }
        self.scenario
            .validate()
            .map_err(|ScenarioError { field, message }| (format!("scenario.{field}"), message))?;
        self.faults.check()
    }

    /// The drawn scenario run `run` is in.
    pub fn scenario_of(&self, run: usize) -> usize {
        run / self.controllers.len()
    }

    /// The controller of run `run`.
    pub fn controller_of(&self, run: usize) -> &ControllerEntry {
        &self.controllers[run % self.controllers.len()]
    }
}
