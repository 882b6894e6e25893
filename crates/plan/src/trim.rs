//! The trim advisor: the plan's energy against the vehicle's net buoyancy. Ballast of Δm kg
//! at the centre of gravity adds Δm to the mass and Δm·g to the weight, so the net buoyancy
//! B − W falls by Δm·g; each trim is planned as the mission is, and the ballast recommended
//! is the one of least energy among the trims that keep at least a minimum net buoyancy (the
//! vehicle must still surface on its own when it fails).

use serde::Serialize;
use uuv::VehicleParams;

use crate::{plan, Mission, PlanConfig, PlanError};

/// One trim, planned.
#[derive(Clone, Debug, Serialize)]
pub struct TrimRow {
    /// Net buoyancy B − W (N).
    pub net_buoyancy_n: f64,
    /// Ballast added to the vehicle as given (kg; negative: removed).
    pub ballast_kg: f64,
    /// The current's speed (m/s).
    pub current_mps: f64,
    /// The plan's energy (Wh).
    pub energy_wh: f64,
    /// Its duration (s).
    pub duration_s: f64,
    /// The solver's status.
    pub status: String,
    /// Whether the solve converged (else the energy is not an optimum).
    pub converged: bool,
    /// Wall time of the plan (s).
    pub solve_time_s: f64,
}

/// `params` with ballast that leaves `net` N of net buoyancy, and the ballast (kg).
pub fn ballasted(params: &VehicleParams, net: f64) -> (VehicleParams, f64) {
    let g = params.hydrostatics.weight / params.rigid_body.mass;
    let ballast = (params.hydrostatics.buoyancy - params.hydrostatics.weight - net) / g;
    let mut p = params.clone();
    p.rigid_body.mass += ballast;
    p.hydrostatics.weight += ballast * g;
    (p, ballast)
}

/// Plan `mission` at each net buoyancy of `nets` (N) in each current of `currents`
/// (world-frame velocity, m/s).
pub fn sweep(
    config: &PlanConfig,
    mission: &Mission,
    nets: &[f64],
    currents: &[[f64; 3]],
) -> Result<Vec<TrimRow>, PlanError> {
    let mut rows = Vec::new();
    for current in currents {
        for &net in nets {
            let (params, ballast_kg) = ballasted(&mission.params, net);
            if params.rigid_body.mass <= 0.0 {
                return Err(PlanError::Mission(format!(
                    "a net buoyancy of {net} N would need {ballast_kg:.1} kg of ballast, more than the vehicle's mass"
                )));
            }
            let m = Mission {
                params,
                current_world: *current,
                ..mission.clone()
            };
            let out = plan(config, &m)?;
            rows.push(TrimRow {
                net_buoyancy_n: net,
                ballast_kg,
                current_mps: current.iter().map(|v| v * v).sum::<f64>().sqrt(),
                energy_wh: out.solved.energy_wh,
                duration_s: out.solved.duration_s,
                status: format!("{:?}", out.solved.info.status),
                converged: out.solved.converged(),
                solve_time_s: out.solve_time_s,
            });
        }
    }
    Ok(rows)
}

/// Per current, the converged trim of least energy with at least `min_net` N of net buoyancy.
pub fn recommended(rows: &[TrimRow], min_net: f64) -> Vec<&TrimRow> {
    let mut best: Vec<&TrimRow> = Vec::new();
    for row in rows
        .iter()
        .filter(|r| r.converged && r.net_buoyancy_n >= min_net)
    {
        match best.iter_mut().find(|b| b.current_mps == row.current_mps) {
            Some(b) if row.energy_wh < b.energy_wh => *b = row,
            Some(_) => {}
            None => best.push(row),
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ballast_sets_the_net_buoyancy_and_adds_its_mass() {
        let p = VehicleParams::rexrov2().unwrap();
        let (b, kg) = ballasted(&p, 20.0);
        let net = b.hydrostatics.buoyancy - b.hydrostatics.weight;
        assert!((net - 20.0).abs() < 1e-9, "{net}");
        assert!((b.rigid_body.mass - p.rigid_body.mass - kg).abs() < 1e-12);
        let before = p.hydrostatics.buoyancy - p.hydrostatics.weight;
        assert!(
            kg > 0.0
                && (kg * p.hydrostatics.weight / p.rigid_body.mass - (before - 20.0)).abs() < 1e-9
        );
    }

    #[test]
    fn the_recommendation_respects_the_minimum_and_convergence() {
        let row = |net: f64, e: f64, converged: bool| TrimRow {
            net_buoyancy_n: net,
            ballast_kg: 0.0,
            current_mps: 0.0,
            energy_wh: e,
            duration_s: 1.0,
            status: String::new(),
            converged,
            solve_time_s: 0.0,
        };
        let rows = [
            row(270.0, 66.0, true),
            row(20.0, 30.0, true),
            row(0.0, 20.0, true),
            row(50.0, 10.0, false),
        ];
        let best = recommended(&rows, 20.0);
        assert_eq!(best.len(), 1);
        assert_eq!(best[0].net_buoyancy_n, 20.0);
    }
}
