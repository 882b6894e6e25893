//! The lever table: the plan's energy as the inspection's freedoms are given one at a time,
//! each step's plan the previous one's problem with one limit widened (or the vehicle trimmed),
//! so each difference is what that lever is worth given the ones before it (the split depends
//! on the order; the order here is the one of `../shared/energy-levers.md`):
//!
//! 1. on the path: free timing within the time budget and the study's speed cap, thrust costed
//!    per thruster, the corridor narrowed to [`LeverSteps::on_path_m`] and the heading on the
//!    path's;
//! 2. the corridor (the configuration's cross-track limit, 0.5 m by default);
//! 3. a heading band of [`LeverSteps::band_deg`];
//! 4. a speed cap of [`LeverSteps::speed_cap_mps`];
//! 5. trim: ballast to [`LeverSteps::net_buoyancy_n`] of net buoyancy.

use serde::Serialize;

use crate::trim::ballasted;
use crate::{check_plan, plan, Mission, PlanConfig, PlanError};

/// The widened limits of the lever table's steps.
#[derive(Clone, Debug, Serialize)]
pub struct LeverSteps {
    /// The first step's corridor (m): "on the path".
    pub on_path_m: f64,
    /// The heading band of step 3 (°).
    pub band_deg: f64,
    /// The speed cap of step 4 (m/s).
    pub speed_cap_mps: f64,
    /// The net buoyancy of step 5 (N).
    pub net_buoyancy_n: f64,
}

impl Default for LeverSteps {
    fn default() -> Self {
        LeverSteps {
            on_path_m: 0.05,
            band_deg: 30.0,
            speed_cap_mps: 0.4,
            net_buoyancy_n: 20.0,
        }
    }
}

/// One step of the table, planned.
#[derive(Clone, Debug, Serialize)]
pub struct LeverRow {
    /// The lever this step adds.
    pub lever: &'static str,
    /// The problem's limits at this step, as `eompc plan --set` takes them (the trim as
    /// `eompc analyze trim` makes it: ballast at the centre of gravity).
    pub options: String,
    /// The plan's energy (Wh).
    pub energy_wh: f64,
    /// Its duration (s).
    pub duration_s: f64,
    /// The solver's status.
    pub status: String,
    /// Whether the solve converged (else the energy is not an optimum, and the step's
    /// difference is not the lever's worth).
    pub converged: bool,
    /// The limits the plan's independent check finds broken (none: within every limit).
    pub violations: Vec<String>,
    /// Its KKT residual ([`crate::summary::kkt_residual`]).
    pub kkt_residual: f64,
    /// Wall time of the plan (s).
    pub solve_time_s: f64,
    /// The plan itself, for a closed loop to follow (not in the table's JSON).
    #[serde(skip)]
    pub plan: Option<mpc::inspection::Plan>,
}

/// Plan each step of the lever table for `mission` (its current included). Every step's
/// limits are checked before the first plan starts; the error names the field.
pub fn levers(
    config: &PlanConfig,
    mission: &Mission,
    steps: &LeverSteps,
) -> Result<Vec<LeverRow>, PlanError> {
    let problems = step_problems(config, mission, steps)?;
    problems
        .iter()
        .map(|(lever, options, config, mission)| plan_row(lever, options.clone(), config, mission))
        .collect()
}

/// Plan `mission` and check the plan independently of the solver: one row of the table.
pub fn plan_row(
    lever: &'static str,
    options: String,
    config: &PlanConfig,
    mission: &Mission,
) -> Result<LeverRow, PlanError> {
    let out = plan(config, mission)?;
    let model =
        uuv::Model::controller(&mission.params).map_err(|e| PlanError::Mission(e.to_string()))?;
    let check = check_plan(
        &out.solved.plan,
        &mission.geometry,
        &model,
        &mission.current_world,
        config.grid.substeps,
    );
    Ok(LeverRow {
        lever,
        options,
        energy_wh: out.solved.energy_wh,
        duration_s: out.solved.duration_s,
        status: format!("{:?}", out.solved.info.status),
        converged: out.solved.converged(),
        violations: check.violations(&config.inspection, mission.time_budget_s, 1e-6),
        kkt_residual: crate::summary::kkt_residual(&out.solved.kkt),
        solve_time_s: out.solve_time_s,
        plan: Some(out.solved.plan),
    })
}

/// Each step's lever, its options as `eompc plan` takes them, and its problem, validated.
fn step_problems(
    config: &PlanConfig,
    mission: &Mission,
    steps: &LeverSteps,
) -> Result<Vec<(&'static str, String, PlanConfig, Mission)>, PlanError> {
    let corridor = config.inspection.cross_track_m;
    let mut config = config.clone();
    let mut mission = mission.clone();
    let mut options = vec![format!("inspection.cross_track_m={}", steps.on_path_m)];
    let mut problems = Vec::new();
    for step in 0..5 {
        let lever = match step {
            0 => {
                config.inspection.cross_track_m = steps.on_path_m;
                "timing and per-thruster power, on the path"
            }
            1 => {
                config.inspection.cross_track_m = corridor;
                options[0] = format!("inspection.cross_track_m={corridor}");
                "the corridor"
            }
            2 => {
                config.inspection.heading_band_deg = steps.band_deg;
                options.push(format!("inspection.heading_band_deg={}", steps.band_deg));
                "the heading band"
            }
            3 => {
                config.inspection.max_ground_speed_mps = steps.speed_cap_mps;
                options.push(format!(
                    "inspection.max_ground_speed_mps={}",
                    steps.speed_cap_mps
                ));
                "the speed cap"
            }
            _ => {
                let (params, _) = ballasted(&mission.params, steps.net_buoyancy_n);
                if !(params.rigid_body.mass > 0.0) {
                    return Err(PlanError::Mission(format!(
                        "a net buoyancy of {} N needs more ballast than the vehicle's mass",
                        steps.net_buoyancy_n
                    )));
                }
                mission.params = params;
                options.push(format!("net buoyancy {} N", steps.net_buoyancy_n));
                "trim"
            }
        };
        config
            .validate()
            .map_err(|(f, m)| PlanError::Mission(format!("{f}: {m}")))?;
        problems.push((lever, options.join(", "), config.clone(), mission.clone()));
    }
    Ok(problems)
}

/// The table as Markdown: each step's energy, what it saves against the step before, and
/// (given `baseline`: a name and its energy in Wh, e.g. CO-MPC1's closed loop) against that.
/// A step whose solve did not converge, or whose plan breaks a limit, says so in its row, and
/// its difference is marked as no lever's worth.
pub fn lever_markdown(rows: &[LeverRow], baseline: Option<(&str, f64)>) -> String {
    let mut s = String::new();
    let against = baseline.map_or(String::new(), |(name, _)| format!(" vs {name} |"));
    s += &format!("| step | lever added | plan options | energy [Wh] | saves vs the step before |{against} duration [s] | solve |\n");
    s += &format!(
        "|---|---|---|---|---|{}---|---|\n",
        if baseline.is_some() { "---|" } else { "" }
    );
    let mut previous: Option<&LeverRow> = None;
    for (i, r) in rows.iter().enumerate() {
        let sound = |r: &LeverRow| r.converged && r.violations.is_empty();
        let step = match previous {
            Some(p) if sound(p) && sound(r) => format!(
                "{:.2} Wh ({:+.1} %)",
                p.energy_wh - r.energy_wh,
                100.0 * (r.energy_wh / p.energy_wh - 1.0)
            ),
            Some(_) => "– (a step not converged or outside its limits)".into(),
            None => "–".into(),
        };
        let vs = baseline.map_or(String::new(), |(_, e)| {
            format!(" {:+.1} % |", 100.0 * (r.energy_wh / e - 1.0))
        });
        let solve = if r.violations.is_empty() {
            format!("{} ({:.0} s)", r.status, r.solve_time_s)
        } else {
            format!(
                "{} ({:.0} s); breaks {}",
                r.status,
                r.solve_time_s,
                r.violations.join(", ")
            )
        };
        s += &format!(
            "| {} | {} | `{}` | {:.2} | {} |{} {:.1} | {} |\n",
            i + 1,
            r.lever,
            r.options,
            r.energy_wh,
            step,
            vs,
            r.duration_s,
            solve
        );
        previous = Some(r);
    }
    if let Some(largest) = rows
        .windows(2)
        .filter(|w| w.iter().all(|r| r.converged && r.violations.is_empty()))
        .max_by(|a, b| {
            (a[0].energy_wh - a[1].energy_wh).total_cmp(&(b[0].energy_wh - b[1].energy_wh))
        })
    {
        s += &format!(
            "\nThe largest step is {} ({:.2} Wh). Each step keeps the ones before it, so a \
             lever's worth here depends on the order.\n",
            largest[1].lever,
            largest[0].energy_wh - largest[1].energy_wh
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(lever: &'static str, energy_wh: f64, converged: bool) -> LeverRow {
        LeverRow {
            lever,
            options: String::new(),
            energy_wh,
            duration_s: 423.0,
            status: "Solved".into(),
            converged,
            violations: Vec::new(),
            kkt_residual: 1e-9,
            solve_time_s: 1.0,
            plan: None,
        }
    }

    #[test]
    fn the_table_gives_each_step_s_saving_and_marks_an_unsound_one() {
        let rows = [
            row("a", 80.0, true),
            row("b", 70.0, true),
            row("c", 60.0, false),
            row("d", 59.0, true),
        ];
        let md = lever_markdown(&rows, Some(("CO-MPC1", 100.0)));
        assert!(
            md.contains("| 2 | b | `` | 70.00 | 10.00 Wh (-12.5 %) | -30.0 % |"),
            "{md}"
        );
        // c did not converge: neither its step nor the next is a lever's worth
        assert_eq!(md.matches("– (a step not converged").count(), 2, "{md}");
        assert!(md.contains("The largest step is b (10.00 Wh)"), "{md}");
        let md = lever_markdown(&rows, None);
        assert!(
            !md.contains("vs CO-MPC1") && md.contains("| 1 | a |"),
            "{md}"
        );
    }

    #[test]
    fn a_bad_step_is_refused_before_any_plan() {
        let traj = trajectory::preset("blue-endeavour")
            .unwrap()
            .trajectory()
            .unwrap();
        let mission = Mission {
            geometry: trajectory::PathGeometry::from_trajectory(&traj).unwrap(),
            params: uuv::VehicleParams::rexrov2().unwrap(),
            current_world: [0.0; 3],
            time_budget_s: traj.duration(),
        };
        let config = PlanConfig::from_toml_str(crate::config::PLAN_TOML, "plan.toml").unwrap();
        let steps = LeverSteps {
            speed_cap_mps: -1.0,
            ..LeverSteps::default()
        };
        let err = step_problems(&config, &mission, &steps)
            .unwrap_err()
            .to_string();
        assert!(err.contains("max_ground_speed_mps"), "{err}");
    }
}
