//! The inspection limits (`[inspection]` in a plan's or a path follower's TOML): how far the
//! vehicle may be from the path, how fast over ground, how far its heading may turn from the
//! path's, how far it may roll and pitch, how hard the thrusters may push, and the time
//! budget. The defaults are the study's.

use serde::{Deserialize, Serialize};

/// What a net-pen inspection allows.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct InspectionLimits {
    /// Distance from the vehicle to its point on the path (m) [0.5].
    pub cross_track_m: f64,
    /// Speed over ground, the world-frame velocity's norm (m/s) [0.28, the study's maximum].
    pub max_ground_speed_mps: f64,
    /// |ψ − ψ_path| (degrees) [0: the study's yaw law].
    pub heading_band_deg: f64,
    /// |roll| and |pitch| (degrees) [15].
    pub max_roll_pitch_deg: f64,
    /// |f_j| of each thruster (N) [800, the study's bound].
    pub thrust_bound_n: f64,
    /// The whole inspection within this time (s); absent: the reference's duration.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_budget_s: Option<f64>,
}

impl Default for InspectionLimits {
    fn default() -> Self {
        InspectionLimits {
            cross_track_m: 0.5,
            max_ground_speed_mps: 0.28,
            heading_band_deg: 0.0,
            max_roll_pitch_deg: 15.0,
            thrust_bound_n: 800.0,
            time_budget_s: None,
        }
    }
}

impl InspectionLimits {
    /// Check every value; the error names the field (as `inspection.<field>`).
    pub fn validate(&self) -> Result<(), (String, String)> {
        let field = |f: &str| format!("inspection.{f}");
        let positive = |f: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err((field(f), format!("must be positive and finite, got {v}")))
            }
        };
        positive("cross_track_m", self.cross_track_m)?;
        positive("max_ground_speed_mps", self.max_ground_speed_mps)?;
        positive("thrust_bound_n", self.thrust_bound_n)?;
        if !(self.heading_band_deg.is_finite() && (0.0..=180.0).contains(&self.heading_band_deg)) {
            return Err((
                field("heading_band_deg"),
                format!("must be in [0, 180] degrees, got {}", self.heading_band_deg),
            ));
        }
        if !(self.max_roll_pitch_deg.is_finite()
            && self.max_roll_pitch_deg > 0.0
            && self.max_roll_pitch_deg < 90.0)
        {
            return Err((
                field("max_roll_pitch_deg"),
                format!(
                    "must be in (0, 90) degrees, got {}",
                    self.max_roll_pitch_deg
                ),
            ));
        }
        if let Some(t) = self.time_budget_s {
            positive("time_budget_s", t)?;
        }
        Ok(())
    }

    /// The heading band (rad).
    pub fn heading_band(&self) -> f64 {
        self.heading_band_deg.to_radians()
    }

    /// The roll and pitch limit (rad).
    pub fn max_roll_pitch(&self) -> f64 {
        self.max_roll_pitch_deg.to_radians()
    }
}
