//! `eompc node`: the fixed-rate control loop of Alg. 7 over ROS 2. Each cycle reads the
//! newest state and the target, runs the law, publishes the thrusts and integrates the energy;
//! on a signal or at the end of `duration_s` it publishes zero thrust and returns.

use crate::config::NodeConfig;
use crate::control::ControlLaw;
use crate::cycle::{Condition, CycleCore};
use crate::diagnostics::{cycle_diagnostics, CycleReport, CycleTiming};
use crate::error::NodeError;
use crate::inbox::{lock, spawn_inbox_reader, Inbox, Inputs};
use crate::outputs::Outputs;
use crate::reference::References;
use crate::state_gate::{RejectionCounts, StateGate};
use mpc::ReferenceSource;
use rosio::{sleep_until, FixedRate, Percentiles, RosNode, Samples, Topics};
use rosmsg::Time;
use serde::Serialize;
use std::sync::atomic::AtomicBool;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use uuv::VehicleParams;

/// What a run of the node did, printed at its end.
#[derive(Debug, Clone, Serialize)]
pub struct RunSummary {
    /// The law.
    pub controller: String,
    /// R_c [Hz].
    pub rate_hz: f64,
    /// Wall time run [s].
    pub duration_s: f64,
    /// Cycles run (the shutdown's not counted).
    pub cycles: u64,
    /// Cycles that sent the law's command.
    pub tracking_cycles: u64,
    /// Cycles that sent zero thrust for want of a fresh state.
    pub zero_thrust_cycles: u64,
    /// Deadlines skipped because a cycle overran.
    pub missed_deadlines: u64,
    /// Woke − deadline.
    pub jitter: Percentiles,
    /// Command published − receive time of the state it used (first use of each state).
    pub latency: Percentiles,
    /// Command published − woke (read inputs, solve, publish).
    pub compute: Percentiles,
    /// State messages refused and superseded.
    pub states: RejectionCountsSummary,
    /// Energy of the commands [Wh].
    pub energy_wh: f64,
    /// Publications that failed.
    pub publish_errors: u64,
}

/// [`RejectionCounts`] for the summary.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct RejectionCountsSummary {
    /// Accepted.
    pub accepted: u64,
    /// Accepted but replaced before use.
    pub superseded: u64,
    /// Refused, all reasons.
    pub rejected: u64,
    /// Refused: NaN/inf.
    pub non_finite: u64,
    /// Refused: quaternion norm.
    pub quaternion: u64,
    /// Refused: stale stamp.
    pub stale: u64,
    /// Refused: stamp from the future.
    pub future: u64,
    /// Refused: stamp not increasing.
    pub out_of_order: u64,
    /// Refused: NED frame.
    pub ned_frame: u64,
    /// Refused: undecodable.
    pub malformed: u64,
}

impl From<RejectionCounts> for RejectionCountsSummary {
    fn from(c: RejectionCounts) -> Self {
        RejectionCountsSummary {
            accepted: c.accepted,
            superseded: c.superseded,
            rejected: c.rejected(),
            non_finite: c.non_finite,
            quaternion: c.quaternion,
            stale: c.stale,
            future: c.future,
            out_of_order: c.out_of_order,
            ned_frame: c.ned_frame,
            malformed: c.malformed,
        }
    }
}

struct Stats {
    jitter: Samples,
    latency: Samples,
    compute: Samples,
    cycles: u64,
    tracking: u64,
    zero: u64,
}

/// Run the controller node until `stop` is set or `config.duration_s` has passed; the law
/// follows `reference` (started as `config.start` says) unless a target arrives on its topic.
pub fn run_controller(
    config: &NodeConfig,
    law: Box<dyn ControlLaw>,
    params: &VehicleParams,
    reference: Box<dyn ReferenceSource + Send>,
    stop: Arc<AtomicBool>,
) -> Result<RunSummary, NodeError> {
    config.validate()?;
    if let Some(interval_s) = law.interval() {
        if (interval_s * config.rate_hz - 1.0).abs() > 1e-9 {
            return Err(NodeError::RateMismatch {
                rate_hz: config.rate_hz,
                interval_s,
            });
        }
    }
    let timeout = Duration::from_secs_f64(config.state_timeout_s);
    let mut core = CycleCore::new(law, params, timeout).map_err(NodeError::Params)?;
    let topics = Topics::new(&config.namespace);
    let body_frame = config.body_frame();
    let mut ros = RosNode::new(&config.namespace, &config.node_name, config.domain_id)?;
    let mut outputs = Outputs::new(&mut ros, &topics, &config.world_frame, &body_frame)?;
    let inputs = Inputs {
        state: ros.subscription(&topics.pose_gt())?,
        target: ros.subscription(&topics.target())?,
        start: ros.subscription(&topics.start())?,
        current: ros.subscription(&topics.current())?,
    };
    let inbox = Arc::new(Mutex::new(Inbox::new(
        StateGate::new(config),
        config.quaternion_tolerance,
    )));
    let _reader = spawn_inbox_reader(inputs, inbox.clone())?;
    let mut refs = References::new(reference, config.start);
    let name = format!(
        "{}/{}: controller",
        config.namespace.trim_start_matches('/'),
        config.node_name
    );
    let diagnostics = |cycle, stamp, result: &_, target_kind, inputs: &_, timing| {
        cycle_diagnostics(&CycleReport {
            name: &name,
            hardware_id: &config.namespace,
            cycle,
            stamp,
            result,
            target_kind,
            inputs,
            timing,
            timeout_s: config.state_timeout_s,
        })
    };

    let period = Duration::from_secs_f64(config.period_s());
    let started = Instant::now();
    let end = config
        .duration_s
        .map(|d| started + Duration::from_secs_f64(d));
    let mut clock = FixedRate::new(started, period);
    let mut stats = Stats {
        jitter: Samples::default(),
        latency: Samples::default(),
        compute: Samples::default(),
        cycles: 0,
        tracking: 0,
        zero: 0,
    };
    loop {
        let deadline = clock.next_deadline(Instant::now());
        if end.is_some_and(|e| deadline >= e) {
            let _ = sleep_until(end.unwrap_or(deadline), &stop);
            break;
        }
        if !sleep_until(deadline, &stop) {
            break;
        }
        let woke = Instant::now();
        let inputs = lock(&inbox).snapshot();
        if let Some(at) = inputs.trigger {
            refs.on_trigger(at);
        }
        if let Some(t) = inputs.target {
            refs.on_target(t);
        }
        core.take_current(inputs.current);
        if let Some(s) = inputs.state {
            refs.on_state(s.received);
        }
        let (following, kind) = refs.at(woke);
        let result = core.cycle(
            woke,
            inputs.state.as_ref(),
            following.t(),
            following.source(),
        );
        let stamp = Time::now();
        outputs.publish_command(stamp, &result);
        let published = Instant::now();
        // State in → command out: for the first command computed from each state.
        let latency_us = match (&result.condition, result.state) {
            (Condition::Tracking, Some(s)) if inputs.state_is_new => {
                published
                    .saturating_duration_since(s.received)
                    .as_secs_f64()
                    * 1e6
            }
            _ => f64::NAN,
        };
        let timing = CycleTiming {
            jitter_us: woke.saturating_duration_since(deadline).as_secs_f64() * 1e6,
            latency_us,
            missed_deadlines: clock.missed(),
        };
        stats.jitter.push(timing.jitter_us);
        stats.latency.push(latency_us);
        stats
            .compute
            .push(published.saturating_duration_since(woke).as_secs_f64() * 1e6);
        if result.condition.is_zero_thrust() {
            stats.zero += 1;
        } else {
            stats.tracking += 1;
        }
        outputs.publish_reference(stamp, &result.target);
        outputs.publish_current_estimate(stamp, &result);
        outputs.publish_diagnostics(diagnostics(
            stats.cycles,
            stamp,
            &result,
            kind,
            &inputs,
            timing,
        ));
        stats.cycles += 1;
    }

    // Alg. 7 Shut_Down: zero thrust on every thruster, then give reliable readers time.
    let now = Instant::now();
    let (following, kind) = refs.at(now);
    let target = following.source().reference(following.t());
    let result = core.shut_down(now, &target);
    let stamp = Time::now();
    outputs.publish_command(stamp, &result);
    let inputs = lock(&inbox).snapshot();
    let timing = CycleTiming {
        jitter_us: f64::NAN,
        latency_us: f64::NAN,
        missed_deadlines: clock.missed(),
    };
    outputs.publish_diagnostics(diagnostics(
        stats.cycles,
        stamp,
        &result,
        kind,
        &inputs,
        timing,
    ));
    std::thread::sleep(Duration::from_secs_f64(config.linger_s));

    Ok(RunSummary {
        controller: core.law_name().to_string(),
        rate_hz: config.rate_hz,
        duration_s: started.elapsed().as_secs_f64(),
        cycles: stats.cycles,
        tracking_cycles: stats.tracking,
        zero_thrust_cycles: stats.zero,
        missed_deadlines: clock.missed(),
        jitter: stats.jitter.percentiles(),
        latency: stats.latency.percentiles(),
        compute: stats.compute.percentiles(),
        states: inputs.counts.into(),
        energy_wh: result.energy_wh,
        publish_errors: outputs.errors(),
    })
}
