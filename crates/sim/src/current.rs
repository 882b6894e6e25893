//! Constant, irrotational ocean current (UUV Simulator's model with its noise switched off).

/// A constant current: speed and direction in the world frame {I} (z up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OceanCurrent {
    /// Speed [m/s], zero or positive.
    pub speed: f64,
    /// Horizontal angle from +x toward +y [rad] (π/2 = the paper's +y current).
    pub horizontal_angle: f64,
    /// Vertical angle, positive up [rad].
    pub vertical_angle: f64,
}

impl OceanCurrent {
    /// No current.
    pub const NONE: OceanCurrent = OceanCurrent {
        speed: 0.0,
        horizontal_angle: 0.0,
        vertical_angle: 0.0,
    };

    /// A horizontal current of `speed` m/s toward `direction_deg` degrees from +x toward +y.
    pub fn horizontal(speed: f64, direction_deg: f64) -> Self {
        OceanCurrent {
            speed,
            horizontal_angle: direction_deg.to_radians(),
            vertical_angle: 0.0,
        }
    }

    /// v_c in {I}: V [cos h cos v, sin h cos v, sin v] (plant-notes §5).
    pub fn velocity_world(&self) -> [f64; 3] {
        let (sh, ch) = self.horizontal_angle.sin_cos();
        let (sv, cv) = self.vertical_angle.sin_cos();
        [self.speed * ch * cv, self.speed * sh * cv, self.speed * sv]
    }

    /// `Err(reason)` unless every number is finite and the speed is not negative.
    pub fn check(&self) -> Result<(), String> {
        if !(self.speed.is_finite() && self.speed >= 0.0) {
            return Err(format!(
                "speed must be zero or positive and finite, got {} (set the direction with the angle)",
                self.speed
            ));
        }
        if !(self.horizontal_angle.is_finite() && self.vertical_angle.is_finite()) {
            return Err("direction angles must be finite".into());
        }
        Ok(())
    }
}

impl Default for OceanCurrent {
    fn default() -> Self {
        Self::NONE
    }
}

/// A current that turns at a constant rate: its direction goes from the scenario's to the
/// scenario's + `by_deg` between `start_s` and `start_s + duration_s`, the speed unchanged.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurrentTurn {
    /// When the turn starts (s).
    pub start_s: f64,
    /// How long it takes (s).
    pub duration_s: f64,
    /// By how much the direction turns (degrees, positive from +x toward +y).
    pub by_deg: f64,
}

impl CurrentTurn {
    /// Start ≥ 0, duration > 0, turn within ±360°; the error names the field.
    pub fn validate(&self) -> Result<(), (String, String)> {
        let check = |f: &str, v: f64, ok: bool| {
            if v.is_finite() && ok {
                Ok(())
            } else {
                Err((f.to_string(), format!("out of range: {v}")))
            }
        };
        check("start_s", self.start_s, self.start_s >= 0.0)?;
        check("duration_s", self.duration_s, self.duration_s > 0.0)?;
        check("by_deg", self.by_deg, self.by_deg.abs() <= 360.0)
    }

    /// `base` turned as far as it has at `t` (s).
    pub fn at(&self, base: &OceanCurrent, t: f64) -> OceanCurrent {
        let done = ((t - self.start_s) / self.duration_s).clamp(0.0, 1.0);
        OceanCurrent {
            horizontal_angle: base.horizontal_angle + done * self.by_deg.to_radians(),
            ..*base
        }
    }
}
