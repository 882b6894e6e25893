//! Fault campaigns below the command line: the spec and its errors, the draw of a run's
//! scenario from (seed, index) alone, a run's record from its log, and the merge of shards.

use mpc::{CommandSource, ControllerConfig, FailureAction, Hold, StepStatus, Variant};
use sim::closed_loop::{Delay, EndState, Log, LogRow, Metrics};
use sim::experiment::campaign::draw::draw;
use sim::experiment::campaign::files::{write_shard, RUNS_FILE, SUMMARY_FILE};
use sim::experiment::campaign::{
    merge, CampaignResults, CampaignSpec, RecordContext, RunRecord, RunTiming, Shard, ShardResults,
};
use sim::experiment::{ControllerSpec, ExperimentError, RunResult, RunSpec};
use sim::faults::Measurement;
use sim::scenario::{ReferenceSpec, Scenario};
use uuv::power::PowerModel;
use uuv::VehicleParams;

/// Every fault in half of the scenarios.
const FAULTS: &str = include_str!("fixtures/every-fault.toml");

/// Two controllers holding a pose for 100 s (the faults appended).
const HEADER: &str = r#"
name = "test"
description = "every fault, half the time"
runs = 800
seed = 42
completion_distance_m = 2.0

[[controllers]]
label = "a"
variant = "eo-mpc1"

[[controllers]]
label = "b"
variant = "eo-mpc1"
set = ["failure.fallback=zero"]

[scenario]
reference = { hold = { position = [30.0, 0.0, -5.0] } }
duration_s = 100.0

"#;

fn spec_text() -> String {
    format!("{HEADER}{FAULTS}")
}

fn spec() -> CampaignSpec {
    CampaignSpec::from_toml_str(&spec_text(), "test").unwrap()
}

#[test]
fn the_default_campaign_and_a_spec_read_back_from_its_own_toml() {
    let d = CampaignSpec::default_campaign();
    assert_eq!(d.runs, 1000);
    let labels: Vec<&str> = d.controllers.iter().map(|c| c.label.as_str()).collect();
    assert_eq!(
        labels,
        ["co-mpc1", "eo-mpc1", "eo-mpc2", "eo-mpc3", "eo-mpc1-zero"]
    );
    for s in [d, spec()] {
        assert_eq!(
            CampaignSpec::from_toml_str(&s.to_toml(), "again").unwrap(),
            s
        );
    }
}

#[test]
fn bad_specs_name_their_field() {
    for (from, to, field) in [
        ("runs = 800", "runs = 0", "runs"),
        (
            "speed_mps = [0.0, 1.2]",
            "speed_mps = [1.2, 0.0]",
            "faults.current.speed_mps",
        ),
        (
            "rate = [0.05, 0.2]",
            "rate = [0.05, 1.5]",
            "faults.measurement_loss.rate",
        ),
        (
            "probability = 0.5\nmass",
            "probability = 1.5\nmass",
            "faults.mismatch.probability",
        ),
        (
            "count = [1, 3]",
            "count = [3, 1]",
            "faults.pose_jumps.count",
        ),
        (
            "period_fraction = [0.0, 1.0]",
            "period_fraction = [1.0, 1.0]",
            "faults.delay.period_fraction",
        ),
        ("label = \"b\"", "label = \"a\"", "controllers[1].label"),
        ("label = \"b\"", "label = \"b c\"", "controllers[1].label"),
        (
            "duration_s = 100.0",
            "duration_s = -1.0",
            "scenario.duration_s",
        ),
    ] {
        let text = spec_text();
        assert!(text.contains(from), "{from}");
        let e = CampaignSpec::from_toml_str(&text.replacen(from, to, 1), "t").unwrap_err();
        assert_eq!(e.field.as_deref(), Some(field), "{to}: {e}");
    }
    for (from, to, word) in [
        ("nan_fraction", "nan_share", "nan_share"),
        ("seed = 42", "seed = 42\nshards = 4", "shards"),
        ("[faults.delay]", "[faults.dealy]", "dealy"),
    ] {
        let e = CampaignSpec::from_toml_str(&spec_text().replacen(from, to, 1), "t").unwrap_err();
        assert!(e.to_string().contains(word), "{to}: {e}");
    }
}

/// Draws of 400 scenarios: each value in its range, each fault in about half of them (a
/// binomial 200 ± 10: the bounds are five standard deviations).
#[test]
fn the_draws_stay_in_their_ranges_at_their_rates() {
    let s = spec();
    let drawn: Vec<Scenario> = (0..400).map(|k| draw(&s, k, 100.0, 0.2)).collect();
    let share = |f: &dyn Fn(&Scenario) -> bool| drawn.iter().filter(|x| f(x)).count();
    let half = 150..=250;
    assert!(half.contains(&share(&|x| x.current.speed_mps > 0.0)));
    assert!(half.contains(&share(&|x| x.faults.mismatch.is_some())));
    assert!(half.contains(&share(&|x| x.plant.noise.is_some())));
    assert!(half.contains(&share(&|x| x.faults.stuck_thruster.is_some())));
    assert!(half.contains(&share(&|x| x.delay != Delay::None)));
    let loss = |x: &Scenario| x.faults.sensor.as_ref().is_some_and(|f| f.loss_rate > 0.0);
    assert!(half.contains(&share(&loss)));
    let mut thrusters = [0; 6];
    for x in &drawn {
        assert!((0.0..1.2).contains(&x.current.speed_mps));
        assert!((0.0..360.0).contains(&x.current.direction_deg));
        if let Some(m) = x.faults.mismatch {
            for v in [m.mass, m.added_mass, m.damping, m.net_buoyancy] {
                assert!((-0.2..0.2).contains(&v), "{m:?}");
            }
        }
        if let Some(f) = &x.faults.sensor {
            assert!(f.loss_rate == 0.0 || (0.05..0.2).contains(&f.loss_rate));
            assert!(f.pose_jumps.len() <= 3);
            for j in &f.pose_jumps {
                let m = j.offset_m.iter().map(|v| v * v).sum::<f64>().sqrt();
                assert!((0.5 - 1e-12..2.0).contains(&m), "{m}");
                assert!((0.0..100.0).contains(&j.t_s));
            }
        }
        if let Some(t) = x.faults.stuck_thruster {
            assert!((10.0..90.0).contains(&t.from_s));
            assert!([0.0, 0.5, -0.5].contains(&t.thrust_fraction));
            thrusters[t.thruster - 1] += 1;
        }
        if let Delay::Fixed(d) = x.delay {
            assert!((0.0..0.2).contains(&d));
        }
        x.validate().unwrap();
    }
    assert!(thrusters.iter().all(|n| *n > 10), "{thrusters:?}");
}

/// Scenario K is the same whatever else is drawn, and one fault's values do not depend on
/// whether another can happen.
#[test]
fn a_scenario_is_a_function_of_the_seed_and_its_index_alone() {
    let s = spec();
    let once: Vec<Scenario> = (0..50).map(|k| draw(&s, k, 100.0, 0.2)).collect();
    let backwards: Vec<Scenario> = (0..50).rev().map(|k| draw(&s, k, 100.0, 0.2)).collect();
    assert!(once.iter().eq(backwards.iter().rev()));
    assert_ne!(once[3], once[4]);
    let mut other_seed = s.clone();
    other_seed.seed = 43;
    assert_ne!(draw(&other_seed, 3, 100.0, 0.2), once[3]);
    let mut no_delay = s.clone();
    no_delay.faults.delay.as_mut().unwrap().enabled = false;
    for (k, x) in once.iter().enumerate() {
        let mut y = draw(&no_delay, k, 100.0, 0.2);
        assert_eq!(y.delay, Delay::None);
        y.delay = x.delay;
        assert_eq!(&y, x, "scenario {k}");
    }
}

fn row(k: usize) -> LogRow {
    LogRow {
        t: 0.2 * k as f64,
        state: [0.0; 12],
        reference: [0.0; 12],
        position_error_m: 0.5,
        orientation_error_deg: 0.0,
        linear_velocity_error_mps: 0.0,
        angular_velocity_error_radps: 0.0,
        command: [100.0; 6],
        thrust: [100.0; 6],
        thruster_power_w: [0.0; 6],
        total_power_w: 0.0,
        system_power_w: 0.0,
        planned_power_max_w: 0.0,
        power_bound_reached: false,
        energy_wh: 0.0,
        status: Some(StepStatus::Solved),
        solver_status: "solved".into(),
        iterations: 3,
        solve_time_us: 100.0,
        predicted_cost: 0.0,
        bounds_relaxed: false,
        source: Some(CommandSource::Solution),
        max_iter: 100,
        deadline_missed: false,
        failure_action: None,
        measurement: Measurement::Fresh,
        current_estimate_mps: [f64::NAN; 3],
    }
}

/// A hand-made log of 40 steps: 6 refused NaN samples in a row (1.2 s, with a reason), 6
/// failed solves in a row of which one has no Algorithm 5 action (1.2 s, one without a
/// reason), a command beyond the limit, a NaN sample the controller solved anyway.
#[test]
fn a_record_counts_what_the_log_says() {
    let mut rows: Vec<LogRow> = (0..40).map(row).collect();
    for r in &mut rows[5..11] {
        r.status = Some(StepStatus::RejectedInput);
        r.measurement = Measurement::Nan;
        r.source = Some(CommandSource::PreviousPlan(1));
    }
    for r in &mut rows[20..26] {
        r.status = Some(StepStatus::Failed);
        r.solver_status = "max_iterations".into();
        r.failure_action = Some(FailureAction::RaiseIterationLimit);
        r.source = Some(CommandSource::Zero);
    }
    rows[22].solver_status = "none".into();
    rows[23].failure_action = None;
    rows[30].command[2] = 2000.0;
    rows[31].measurement = Measurement::Nan;
    rows[32].measurement = Measurement::Jump;
    rows[33].solver_status = "acceptable_solved".into();
    rows[33].iterations = 100;
    rows[34].deadline_missed = true;
    rows[34].status = Some(StepStatus::DeadlineIterate);
    let hold = [30.0, 0.0, -5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let mut scenario = Scenario::new(ReferenceSpec::Hold {
        position: [30.0, 0.0, -5.0],
        yaw_deg: 0.0,
    });
    scenario.duration_s = Some(8.0);
    let params = VehicleParams::rexrov2().unwrap();
    let mut end = hold;
    end[0] += 1.5;
    let log = Log {
        policy: "eo-mpc1".into(),
        interval_s: 0.2,
        power: PowerModel::from_params(&params),
        scenario: scenario.clone(),
        rows,
        end: EndState {
            t: 8.0,
            state: end,
            velocity_world: [0.0; 3],
            energy_wh: 1.0,
        },
    };
    let config = ControllerConfig::paper(Variant::EoMpc1);
    let result = RunResult {
        spec: RunSpec {
            name: "r".into(),
            controller: ControllerSpec::Mpc(Box::new(config.clone())),
            scenario: scenario.clone(),
        },
        metrics: Metrics::of(&log),
        log,
        wall_s: 0.1,
    };
    let s = spec();
    let configs = [config.clone(), config];
    let cx = RecordContext {
        spec: &s,
        configs: &configs,
        max_thrust: 1540.0,
        reference: &Hold(hold),
    };
    let r = RunRecord::of(0, &scenario, &Ok(result), &cx);
    assert_eq!((r.failures, r.rejected_inputs), (6, 6));
    assert_eq!(r.actions.raise_iteration_limit, 5);
    assert_eq!(r.failures_unhandled, 1);
    assert_eq!(r.failed_solver_statuses.get("max_iterations"), Some(&5));
    assert_eq!(
        (r.fallback_commands.previous_plan, r.fallback_commands.zero),
        (6, 6)
    );
    assert_eq!((r.measurements.nan, r.measurements.jump), (7, 1));
    assert_eq!(r.commands_from_nonfinite_state, 1, "row 31");
    assert_eq!((r.out_of_bounds_commands, r.max_abs_command_n), (1, 2000.0));
    assert_eq!(
        (
            r.acceptable_at_iteration_limit,
            r.deadline_misses,
            r.deadline_iterates
        ),
        (1, 1, 1)
    );
    assert!((r.longest_failure_s - 1.2).abs() < 1e-9);
    assert_eq!(
        (r.long_failure_streaks, r.unexplained_failure_streaks),
        (2, 1)
    );
    assert_eq!(r.end_distance_m, Some(1.5));
    assert!(r.completed, "1.5 m from the end, within 2 m");
    assert_eq!(r.position_mae_m, Some(0.5));
    let panicked = Err(ExperimentError::Panicked {
        run: "r".into(),
        message: "boom".into(),
    });
    let p = RunRecord::of(1, &scenario, &panicked, &cx);
    assert!(p.panicked && !p.completed && p.position_mae_m.is_none());
    assert_eq!(
        (p.controller.as_str(), p.fallback.as_str()),
        ("b", "shifted-plan")
    );
}

/// Records of panicked runs: cheap, and every field is there to compare.
fn shard_results(spec: &CampaignSpec, shard: Shard) -> ShardResults {
    let configs = vec![ControllerConfig::paper(Variant::EoMpc1); 2];
    let cx = RecordContext {
        spec,
        configs: &configs,
        max_thrust: 1540.0,
        reference: &Hold([0.0; 12]),
    };
    let runs: Vec<usize> = (0..spec.runs).filter(|k| shard.has(*k)).collect();
    let outcome = |k: usize| -> Result<RunResult, ExperimentError> {
        Err(ExperimentError::Panicked {
            run: format!("run-{k}"),
            message: "test".into(),
        })
    };
    ShardResults {
        records: runs
            .iter()
            .map(|&k| RunRecord::of(k, &draw(spec, k / 2, 100.0, 0.2), &outcome(k), &cx))
            .collect(),
        timings: runs
            .iter()
            .map(|&k| RunTiming::of(k, &outcome(k)))
            .collect(),
        wall_s: 1.0,
    }
}

#[test]
fn shards_merge_in_any_order_into_the_whole_and_refuse_gaps_and_strangers() {
    let mut s = spec();
    s.runs = 10;
    let tmp = std::env::temp_dir().join(format!("eompc-merge-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let shards: Vec<_> = (0..3)
        .map(|i| {
            let shard = Shard::new(i, 3).unwrap();
            write_shard(&tmp.join("shards"), &s, shard, &shard_results(&s, shard), 1).unwrap()
        })
        .collect();
    let whole = CampaignResults::whole(&s, shard_results(&s, Shard::WHOLE));
    let forward = merge(&shards).unwrap();
    let backward = merge(&[shards[2].clone(), shards[0].clone(), shards[1].clone()]).unwrap();
    let parent = merge(&[tmp.join("shards")]).unwrap();
    for m in [&forward, &backward, &parent] {
        assert_eq!(m.records, whole.records);
        assert_eq!((m.execution.shards, m.execution.wall_s), (3, 3.0));
    }
    whole.write(&tmp.join("whole")).unwrap();
    backward.write(&tmp.join("merged")).unwrap();
    let read = |d: &str, f: &str| std::fs::read(tmp.join(d).join(f)).unwrap();
    assert_eq!(read("whole", RUNS_FILE), read("merged", RUNS_FILE));
    let summary = |d: &str| -> serde_json::Value {
        let mut v: serde_json::Value = serde_json::from_slice(&read(d, SUMMARY_FILE)).unwrap();
        for k in sim::experiment::campaign::EXECUTION_KEYS {
            v.as_object_mut().unwrap().remove(k);
        }
        v
    };
    assert_eq!(summary("whole"), summary("merged"));
    // A shard missing, a shard twice, a shard of another campaign.
    let e = merge(&shards[..2]).unwrap_err().to_string();
    assert!(
        e.contains("in no shard") && e.contains("runs 2, 5, 8"),
        "{e}"
    );
    assert!(merge(&[
        shards[0].clone(),
        shards[0].clone(),
        shards[1].clone(),
        shards[2].clone()
    ])
    .is_ok());
    let mut other = s.clone();
    other.seed = 7;
    let stranger = write_shard(
        &tmp.join("other"),
        &other,
        Shard::new(0, 3).unwrap(),
        &shard_results(&other, Shard::new(0, 3).unwrap()),
        1,
    )
    .unwrap();
    let e = merge(&[shards[1].clone(), shards[2].clone(), stranger])
        .unwrap_err()
        .to_string();
    assert!(e.contains("not the spec of"), "{e}");
    std::fs::remove_dir_all(&tmp).ok();
}

/// The fallbacks compared pair by pair, over the scenarios where either sent one.
#[test]
fn the_summary_compares_the_fallbacks_where_they_were_sent() {
    use sim::experiment::campaign::{Execution, Summary};
    let mut s = spec();
    s.runs = 8;
    let base = shard_results(&s, Shard::WHOLE).records;
    // Scenario k: the shifted plan ("a") has MAE 0.5 + k/10, zero thrust ("b") 0.6 + k/10;
    // only in scenarios 1 and 2 was a fallback sent, in 2 by "b" alone, which did not complete.
    let records: Vec<RunRecord> = base
        .into_iter()
        .map(|mut r| {
            let k = r.scenario as f64;
            let zero = r.controller == "b";
            r.fallback = if zero { "zero" } else { "shifted-plan" }.into();
            r.panicked = false;
            r.error = None;
            r.completed = !(zero && r.scenario == 2);
            r.position_mae_m = Some(if zero { 0.6 } else { 0.5 } + k / 10.0);
            r.energy_wh = Some(100.0 + k);
            if r.scenario == 1 {
                r.fallback_commands.previous_plan = usize::from(!zero);
                r.fallback_commands.zero = usize::from(zero);
            }
            if r.scenario == 2 && zero {
                r.fallback_commands.zero = 3;
            }
            r
        })
        .collect();
    let execution = Execution {
        wall_s: 1.0,
        shards: 1,
        slowest_shard_wall_s: 1.0,
    };
    let summary = Summary::of(&s, &records, &[], execution);
    let [c] = summary.fallback_comparison.as_slice() else {
        panic!("one pair: {:?}", summary.fallback_comparison);
    };
    assert_eq!(c.controllers, ["a".to_string(), "b".to_string()]);
    assert_eq!((c.scenarios, c.completed), (4, [4, 3]));
    assert_eq!((c.with_fallbacks, c.completed_with_fallbacks), (2, [2, 1]));
    assert_eq!(c.lower_position_mae, [2, 0]);
    let median = c.position_mae_m[0].median.unwrap();
    assert!(
        (median - 0.65).abs() < 1e-12,
        "median of 0.6 and 0.7: {median}"
    );
    assert_eq!(c.energy_wh[1].max, Some(102.0));
    assert_eq!(summary.by_controller[1].fallback_commands.zero, 4);
}
