//! `stage_threads = 2` (half of the stages' derivatives on a helper thread) computes the same
//! numbers as one thread: the same iterations and bit-identical solutions, on cold fixture
//! solves and on the warm-started closed loop (which also exercises the interval memo).

use mpc::bench::{self, BenchOptions};
use mpc::case::{solve_case, CaseConfig, SolveCase};
use mpc::Variant;
use ocp::Settings;
use uuv::{power::PowerModel, Model, VehicleParams};

fn settings(threads: usize) -> Settings {
    Settings {
        stage_threads: threads,
        ..Settings::default()
    }
}

#[test]
fn two_threads_give_the_same_solutions_as_one() {
    let params = VehicleParams::rexrov2().unwrap();
    let model = Model::controller(&params).unwrap();
    let mut s_target = [0.0; 12];
    s_target[..3].copy_from_slice(&[34.0, 1.5, -2.0]);
    s_target[5] = 1.7;
    let mut s_init = [0.0; 12];
    s_init[..3].copy_from_slice(&[33.75, 0.0, -1.0]);
    s_init[5] = 1.57;
    for variant in Variant::ALL {
        for config in [CaseConfig::Default, CaseConfig::Prev] {
            let case = SolveCase {
                variant,
                config,
                s_init,
                s_target,
                f_prev: [50.0, -20.0, 10.0, 0.0, 30.0, -40.0],
            };
            let one = solve_case(&model, &case, settings(1)).unwrap();
            let two = solve_case(&model, &case, settings(2)).unwrap();
            assert_eq!(one.status, two.status, "{variant} {config:?}");
            assert_eq!(one.iterations, two.iterations, "{variant} {config:?}");
            assert_eq!(
                one.objective.to_bits(),
                two.objective.to_bits(),
                "{variant}"
            );
            assert_eq!(one.u, two.u, "{variant} {config:?}");
            assert_eq!(one.x, two.x, "{variant} {config:?}");
        }
    }

    let power = PowerModel::from_params(&params);
    for variant in [Variant::EoMpc1, Variant::EoMpc3] {
        let run = |threads: usize| {
            let mut opts = BenchOptions::paper(variant);
            opts.steps = 40;
            opts.settings.stage_threads = threads;
            bench::run(&model, &power, &opts).unwrap()
        };
        let (one, two) = (run(1), run(2));
        assert_eq!(one.failures, 0);
        assert!(one.interval_memo_hit_rate > 0.1, "the memo is exercised");
        assert_eq!(
            one.energy_wh.to_bits(),
            two.energy_wh.to_bits(),
            "{variant}"
        );
        assert_eq!(
            one.final_position_error_m.to_bits(),
            two.final_position_error_m.to_bits()
        );
        let its =
            |r: &bench::BenchReport| r.records.iter().map(|s| s.iterations).collect::<Vec<_>>();
        assert_eq!(its(&one), its(&two), "{variant}");
    }
}

#[test]
fn stage_threads_is_validated() {
    let err = Settings {
        stage_threads: 3,
        ..Settings::default()
    }
    .validate()
    .unwrap_err();
    assert_eq!(err.field, "stage_threads");
}
