//! Plans of a straight level path, where the optimum is known from the physics: with no net
//! buoyancy the energy only falls with the duration (drag work falls with speed), so the plan
//! takes the whole budget and cruises at one speed; with the study's 270 N of buoyancy to hold
//! (≈ 418 W whatever the speed), the plan is over soonest, cruising at the speed cap. The
//! limits, the dynamics and the KKT residuals are checked outside the solver.

use plan::{check_plan, plan, refine, Mission, PlanConfig, PlanOutcome};

const LENGTH: f64 = 20.0;
const BUDGET: f64 = 100.0;

fn config() -> PlanConfig {
    PlanConfig::with_overrides(
        plan::config::PLAN_TOML,
        "plan.toml",
        &["grid.stage_s=0.5".into()],
    )
    .expect("the embedded configuration")
}

fn mission(net_buoyancy: f64) -> Mission {
    let n = 400;
    let positions: Vec<[f64; 3]> = (0..=n)
        .map(|i| [LENGTH * i as f64 / n as f64, 0.0, -5.0])
        .collect();
    let yaws = vec![0.0; n + 1];
    let geometry = trajectory::PathGeometry::from_samples(&positions, &yaws, 0.05).unwrap();
    let mut params = uuv::VehicleParams::rexrov2().unwrap();
    params.hydrostatics.buoyancy = params.hydrostatics.weight + net_buoyancy;
    Mission {
        geometry,
        params,
        current_world: [0.0; 3],
        time_budget_s: BUDGET,
    }
}

fn solved(config: &PlanConfig, mission: &Mission) -> PlanOutcome {
    let out = plan(config, mission).expect("a plan");
    let s = &out.solved;
    assert!(
        s.converged(),
        "{:?} after {} iterations",
        s.info.status,
        s.info.iterations
    );
    assert!(
        s.kkt.stationarity_relative < 1e-6,
        "stationarity {:e}",
        s.kkt.stationarity_relative
    );
    assert!(s.kkt.primal < 1e-8, "primal {:e}", s.kkt.primal);
    assert!(
        s.kkt.complementarity < 1e-6,
        "complementarity {:e}",
        s.kkt.complementarity
    );
    let model = uuv::Model::controller(&mission.params).unwrap();
    let check = check_plan(
        &s.plan,
        &mission.geometry,
        &model,
        &mission.current_world,
        config.grid.substeps,
    );
    assert_eq!(
        check.violations(&config.inspection, BUDGET, 1e-6),
        Vec::<String>::new(),
        "{check:?}"
    );
    assert!(
        check.max_defect < 1e-8,
        "the plan is not a motion of the model: {check:?}"
    );
    out
}

/// Speeds over ground of the middle half of the plan.
fn middle_speeds(out: &PlanOutcome) -> Vec<f64> {
    let states = &out.solved.plan.states;
    let n = states.len();
    states[n / 4..3 * n / 4]
        .iter()
        .map(|x| (x[6] * x[6] + x[7] * x[7] + x[8] * x[8]).sqrt())
        .collect()
}

#[test]
fn without_buoyancy_the_plan_takes_the_whole_budget_at_one_speed() {
    let config = config();
    let out = solved(&config, &mission(0.0));
    assert!(
        (out.solved.duration_s - BUDGET).abs() <= config.search.time_tolerance_s,
        "{}",
        out.solved.duration_s
    );
    let v = middle_speeds(&out);
    let (lo, hi) = v
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), s| (a.min(*s), b.max(*s)));
    // Not exactly flat: the cost is in the thrust, which pays for acceleration too, so the
    // optimum lets the speed sag a little as it spends its momentum (measured: 1.3 %).
    assert!(hi - lo < 0.02 * hi, "cruise not flat: {lo}..{hi} m/s");
    // faster than L/T by what speeding up and slowing down take, not more
    assert!(
        lo > LENGTH / BUDGET && hi < 1.2 * LENGTH / BUDGET,
        "cruise {lo}..{hi} m/s, L/T {}",
        LENGTH / BUDGET
    );
}

#[test]
fn holding_buoyancy_the_plan_cruises_at_the_cap_and_ends_early() {
    let config = config();
    let out = solved(&config, &mission(270.0));
    let cap = config.inspection.max_ground_speed_mps;
    for s in middle_speeds(&out) {
        assert!((s - cap).abs() < 0.005 * cap, "cruise {s} m/s, cap {cap}");
    }
    assert!(
        out.solved.duration_s < BUDGET - 10.0,
        "{}",
        out.solved.duration_s
    );
    // and it costs more than the buoyancy-free plan by about the hold power over the duration
    let free = solved(&config, &mission(0.0)).solved.energy_wh;
    assert!(out.solved.energy_wh > free + 0.8 * 418.0 * out.solved.duration_s / 3600.0);
}

#[test]
fn the_thrusts_unit_in_the_nlp_does_not_move_the_optimum() {
    // 270 N of buoyancy, so that every thruster works; the thrusts held in hundreds of
    // newtons scale the NLP's variables, not its problem.
    let in_unit = |unit: &str| {
        PlanConfig::with_overrides(
            plan::config::PLAN_TOML,
            "plan.toml",
            &[
                "grid.stage_s=0.5".into(),
                format!("solver.thrust_unit_n={unit}"),
            ],
        )
        .unwrap()
    };
    let newtons = solved(&in_unit("1"), &mission(270.0));
    let scaled = solved(&in_unit("100"), &mission(270.0));
    let (a, b) = (newtons.solved.energy_wh, scaled.solved.energy_wh);
    assert!((a - b).abs() < 1e-6 * a, "{a} Wh against {b} Wh");
    assert!((newtons.solved.duration_s - scaled.solved.duration_s).abs() < 1e-6);
    let f = |o: &PlanOutcome| o.solved.plan.thrust[o.solved.plan.thrust.len() / 2];
    for (x, y) in f(&newtons).iter().zip(f(&scaled)) {
        assert!(
            (x - y).abs() < 1e-3,
            "{:?} N against {:?} N",
            f(&newtons),
            f(&scaled)
        );
    }
}

#[test]
fn a_finer_grid_moves_the_energy_by_less_than_one_percent() {
    let config = config();
    let mission = mission(270.0);
    let out = solved(&config, &mission);
    let r = refine(&config, &mission, &out.solved.plan, out.solved.energy_wh, 2).unwrap();
    assert!(r.solved.converged(), "{:?}", r.solved.info.status);
    assert!(r.relative_change.abs() < 0.01, "{:+.4}", r.relative_change);
}

#[test]
fn bad_limits_are_named() {
    for (set, field) in [
        ("inspection.cross_track_m=-1", "inspection.cross_track_m"),
        (
            "inspection.max_ground_speed_mps=0",
            "inspection.max_ground_speed_mps",
        ),
        ("cost.objective_scale=0", "cost.objective_scale"),
        ("grid.stage_s=nan", "grid.stage_s"),
        ("solver.hessian=\"newton\"", "solver.hessian"),
        ("solver.thrust_unit_n=0", "solver.thrust_unit_n"),
        ("search.shortest_fraction=1.2", "search.shortest_fraction"),
        ("search.min_gain=-1", "search.min_gain"),
        ("search.max_iter=0", "search.max_iter"),
    ] {
        let e = PlanConfig::with_overrides(plan::config::PLAN_TOML, "plan.toml", &[set.into()])
            .expect_err(set)
            .to_string();
        assert!(e.contains(field), "{set}: {e}");
    }
}

#[test]
fn too_many_stages_is_an_error_not_an_allocation() {
    let config = config();
    let mut m = mission(0.0);
    m.time_budget_s = 1e9;
    let e = plan(&config, &m).expect_err("1e9 s").to_string();
    assert!(e.contains("stages"), "{e}");
}

/// The mid-path cruise speed of a plan of a straight level path without net buoyancy of
/// `length` m in `budget` s, on stages of 1 s.
fn cruise(length: f64, budget: f64) -> f64 {
    let config = PlanConfig::with_overrides(
        plan::config::PLAN_TOML,
        "plan.toml",
        &["grid.stage_s=1.0".into()],
    )
    .unwrap();
    let n = (length / 0.05) as usize;
    let positions: Vec<[f64; 3]> = (0..=n)
        .map(|i| [length * i as f64 / n as f64, 0.0, -5.0])
        .collect();
    let geometry =
        trajectory::PathGeometry::from_samples(&positions, &vec![0.0; n + 1], 0.05).unwrap();
    let mut params = uuv::VehicleParams::rexrov2().unwrap();
    params.hydrostatics.buoyancy = params.hydrostatics.weight;
    let mission = Mission {
        geometry,
        params,
        current_world: [0.0; 3],
        time_budget_s: budget,
    };
    let out = plan(&config, &mission).unwrap();
    assert!(out.solved.converged(), "{:?}", out.solved.info.status);
    let v = middle_speeds(&out);
    v.iter().sum::<f64>() / v.len() as f64
}

#[test]
fn without_buoyancy_the_cruise_is_l_over_t_but_for_the_ramps() {
    // The cruise is L/T but for what speeding up and slowing down cost: the distance the
    // ramps lose against cruising all the time, v_c·T − L, is the same whatever the length
    // (the same ramps), so the cruise tends to L/T as the path grows (measured: 10 % above
    // L/T on 20 m in 100 s, 1.1 % above on 180 m in 900 s, ≈ 2 m lost both times).
    let (short, long) = (cruise(20.0, 100.0), cruise(180.0, 900.0));
    let (lost_short, lost_long) = (short * 100.0 - 20.0, long * 900.0 - 180.0);
    assert!(
        lost_short > 0.0 && lost_long > 0.0,
        "{lost_short} {lost_long}"
    );
    assert!(
        (lost_long / lost_short - 1.0).abs() < 0.05,
        "ramps lose {lost_short} m and {lost_long} m"
    );
    println!("ramps lose {lost_short:.3} m and {lost_long:.3} m; cruise {short:.4}, {long:.4} m/s");
}
