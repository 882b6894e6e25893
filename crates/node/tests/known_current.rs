//! A current published to the node on `eompc/current` reaches the controller's model: the
//! inbox takes the message, the cycle hands it to the law, and the command is the one an
//! `mpc::Controller` told the same current gives — not the still-water one.

use mpc::{Controller, ControllerConfig, Hold, Variant};
use node::config::NodeConfig;
use node::cycle::CycleCore;
use node::inbox::Inbox;
use node::rosmsg::{Header, Time, Twist, TwistWithCovariance, TwistWithCovarianceStamped, Vector3};
use node::state_gate::{StateGate, StateSample};
use node::MpcLaw;
use std::time::{Duration, Instant};
use uuv::VehicleParams;

fn controller() -> Controller {
    let text = mpc::PAPER_CONFIGS
        .iter()
        .find(|(x, _)| *x == Variant::EoMpc1)
        .unwrap()
        .1;
    let cfg = ControllerConfig::with_overrides(text, "test", &[]).unwrap();
    Controller::new(cfg, &VehicleParams::rexrov2().unwrap()).unwrap()
}

fn current_message(c: [f64; 3]) -> TwistWithCovarianceStamped {
    TwistWithCovarianceStamped {
        header: Header::new(Time { sec: 1, nanosec: 0 }, "world"),
        twist: TwistWithCovariance {
            twist: Twist {
                linear: Vector3::from_array(c),
                angular: Vector3::default(),
            },
            covariance: [0.0; 36],
        },
    }
}

#[test]
fn a_published_current_reaches_the_controllers_model() {
    let current = [0.0, 0.6, 0.0];
    let mut inbox = Inbox::new(StateGate::new(&NodeConfig::default()), 1e-3);
    inbox.offer_current(&current_message([f64::NAN, 0.0, 0.0]));
    inbox.offer_current(&current_message(current));
    let snapshot = inbox.snapshot();
    assert_eq!(snapshot.current, Some(current));
    assert_eq!(snapshot.currents_rejected, 1);
    assert_eq!(inbox.snapshot().current, None, "taken once");

    let params = VehicleParams::rexrov2().unwrap();
    let law = Box::new(MpcLaw::new(controller()));
    let mut core = CycleCore::new(law, &params, Duration::from_millis(500)).unwrap();
    core.take_current(snapshot.current);
    let mut state = [0.0; 12];
    state[0] = 33.75;
    state[2] = -5.0;
    let sample = StateSample {
        state,
        stamp: Time { sec: 1, nanosec: 0 },
        received: Instant::now(),
    };
    let hold = Hold(state);
    let from_node = core.cycle(Instant::now(), Some(&sample), 0.0, &hold).thrust;

    let mut told = controller();
    told.set_known_current(Some(current)).unwrap();
    let expected = told.step(&state, 0.0, &hold).thrust;
    assert!(told
        .disturbance_thrust()
        .is_some_and(|d| d.iter().any(|f| f.abs() > 1.0)));
    let still = controller().step(&state, 0.0, &hold).thrust;
    assert_eq!(from_node, expected);
    let moved = (0..6)
        .map(|j| (from_node[j] - still[j]).abs())
        .fold(0.0, f64::max);
    assert!(
        moved > 10.0,
        "the current moved the command by only {moved} N"
    );
}
