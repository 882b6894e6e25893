//! EO-PF's own progress schedule, when no plan is given: the path at a constant cruise speed,
//! reached from rest at a constant acceleration in [`RAMP_S`]. The cruise speed is the one of
//! least energy per metre of a steady level surge on the controllers' model, P(v)/v (the hold
//! power of the net buoyancy over v, plus the drag's), within the speed cap, and no slower than
//! finishing the path [`MARGIN_S`] before the time budget. With the study's RexROV 2 (270 N of
//! net buoyancy) the least energy per metre is at ≈ 0.42 m/s, above the study's 0.28 m/s cap
//! and the 0.4 m/s of a wider one, so the schedule is the cap, the soonest finish; trimmed to
//! little net buoyancy, slower is cheaper and the budget sets the speed.

use uuv::power::{cruise_thrust, total_power};
use uuv::Model;

/// The schedule reaches its cruise speed from rest in this time (s): a schedule at speed from
/// t = 0 leaves a vehicle that starts at rest behind from the first step, and it sprints to
/// catch up.
pub const RAMP_S: f64 = 5.0;

/// The schedule finishes the path this long before the time budget (s): the closed loop lags
/// its schedule (on the preset by about 1.6 s at the end).
pub const MARGIN_S: f64 = 5.0;

/// Speeds the search of the least energy per metre looks at, from cap / this to the cap.
const SPEED_STEPS: usize = 200;

/// The own schedule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OwnSchedule {
    /// The cruise speed (m/s).
    pub speed_mps: f64,
    /// The path's length (m).
    pub length_m: f64,
}

impl OwnSchedule {
    /// The schedule for a path of `length_m` with the speed cap `cap_mps` and, if given, the
    /// time budget `budget_s`.
    pub fn new(model: &Model, length_m: f64, cap_mps: f64, budget_s: Option<f64>) -> OwnSchedule {
        let economic = economic_speed(model, cap_mps).unwrap_or(cap_mps);
        let in_time = budget_s
            .map(|t| length_m / (t - MARGIN_S - 0.5 * RAMP_S).max(f64::MIN_POSITIVE))
            .unwrap_or(0.0);
        OwnSchedule {
            speed_mps: economic.max(in_time).min(cap_mps),
            length_m,
        }
    }

    /// σ* at `t` s since the start.
    pub fn at(&self, t: f64) -> f64 {
        let v = self.speed_mps;
        let s = if t < RAMP_S {
            0.5 * v / RAMP_S * t * t
        } else {
            v * (t - 0.5 * RAMP_S)
        };
        s.clamp(0.0, self.length_m)
    }
}

/// The speed in (0, `cap_mps`] of least electrical energy per metre, P(v)/v, of a steady level
/// surge through still water ([`cruise_thrust`], Eq. 34): a scan of [`SPEED_STEPS`] speeds.
/// `None` if the allocation is singular.
pub fn economic_speed(model: &Model, cap_mps: f64) -> Option<f64> {
    let mut best: Option<(f64, f64)> = None;
    for k in 1..=SPEED_STEPS {
        let v = cap_mps * k as f64 / SPEED_STEPS as f64;
        let per_metre = total_power(model.power(), &cruise_thrust(model, v)?) / v;
        if best.is_none_or(|(_, e)| per_metre < e) {
            best = Some((v, per_metre));
        }
    }
    best.map(|(v, _)| v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use uuv::VehicleParams;

    fn model(net_n: f64) -> Model {
        let mut p = VehicleParams::rexrov2().unwrap();
        p.hydrostatics.weight = p.hydrostatics.buoyancy - net_n;
        Model::controller(&p).unwrap()
    }

    #[test]
    fn the_cruise_thrust_holds_the_surge_steady() {
        let m = model(270.0);
        let f = cruise_thrust(&m, 0.3).unwrap();
        let mut zeta = [0.0; 12];
        zeta[2] = -10.0;
        zeta[6] = 0.3;
        let rate = m.state_derivative(&zeta, &f, &[0.0; 3]);
        assert!(rate[6..].iter().all(|a| a.abs() < 1e-9), "{rate:?}");
        // at rest it is the hover thrust
        let hover = m.hover_thrust().unwrap();
        let rest = cruise_thrust(&m, 0.0).unwrap();
        assert!(
            (0..6).all(|j| (hover[j] - rest[j]).abs() < 1e-6),
            "{rest:?} {hover:?}"
        );
    }

    #[test]
    fn holding_the_buoyancy_makes_faster_cheaper_and_trim_slower() {
        // 270 N costs ≈ 418 W whatever the speed: the least energy per metre is fast
        let buoyant = economic_speed(&model(270.0), 1.0).unwrap();
        // with no net buoyancy only the drag is paid, P ∝ v³ at low speed: slow is cheap
        let trimmed = economic_speed(&model(0.0), 1.0).unwrap();
        assert!(buoyant > 0.3 && buoyant < 1.0, "{buoyant}");
        assert!(trimmed < 0.5 * buoyant, "{trimmed} vs {buoyant}");
    }

    #[test]
    fn the_schedule_keeps_the_cap_and_the_budget() {
        let m = model(270.0);
        let s = OwnSchedule::new(&m, 117.34, 0.28, Some(423.07));
        assert_eq!(s.speed_mps, 0.28);
        // trimmed, slow is cheaper: the budget binds, done MARGIN_S before it
        let slow = OwnSchedule::new(&model(0.0), 117.34, 0.28, Some(600.0));
        let done = 117.34 / slow.speed_mps + 0.5 * RAMP_S;
        assert!((done - (600.0 - MARGIN_S)).abs() < 1e-9, "{done}");
        assert_eq!(slow.at(1e6), 117.34);
        assert_eq!(slow.at(0.0), 0.0);
    }
}
