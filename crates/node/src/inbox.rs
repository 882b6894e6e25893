//! The controller's inputs, filled by a reader thread as messages arrive and read by the
//! control loop at its own rate. Only the newest accepted state is kept (a burst costs
//! nothing but a count); each message is stamped with its receive time for the latency.

use crate::error::NodeError;
use crate::state_gate::{RejectionCounts, StateGate, StateSample};
use rosio::ros2_client::dds::rustdds::mio1::{Interest, Token};
use rosio::ros2_client::Subscription;
use rosio::{spawn_reader, Reader, MAX_TAKE};
use rosmsg::{state_from_odometry, Empty, Odometry, Time, TwistWithCovarianceStamped};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::Instant;

/// What arrived since the last cycle looked.
#[derive(Debug)]
pub struct Inbox {
    gate: StateGate,
    latest: Option<StateSample>,
    latest_used: bool,
    target: Option<[f64; 12]>,
    targets_rejected: u64,
    current: Option<[f64; 3]>,
    currents_rejected: u64,
    trigger: Option<Instant>,
    quaternion_tolerance: f64,
}

/// What a cycle takes from the inbox.
#[derive(Debug, Clone, Copy)]
pub struct Snapshot {
    /// The newest accepted state.
    pub state: Option<StateSample>,
    /// True if `state` arrived since the previous snapshot.
    pub state_is_new: bool,
    /// A new topic target, if one arrived.
    pub target: Option<[f64; 12]>,
    /// A start trigger, if one arrived (its receive time).
    pub trigger: Option<Instant>,
    /// Counts of refused state messages.
    pub counts: RejectionCounts,
    /// Refused target messages.
    pub targets_rejected: u64,
    /// A new known current (world frame, m/s), if one arrived.
    pub current: Option<[f64; 3]>,
    /// Refused current messages (not finite).
    pub currents_rejected: u64,
}

impl Inbox {
    /// An empty inbox that checks states with `gate`.
    pub fn new(gate: StateGate, quaternion_tolerance: f64) -> Inbox {
        Inbox {
            gate,
            latest: None,
            latest_used: true,
            target: None,
            targets_rejected: 0,
            current: None,
            currents_rejected: 0,
            trigger: None,
            quaternion_tolerance,
        }
    }

    /// Offer a state message received at `received` (our wall clock `now`).
    pub fn offer_state(&mut self, msg: &Odometry, received: Instant, now: Time) {
        if let Ok(sample) = self.gate.offer(msg, received, now) {
            if !self.latest_used {
                self.gate.count_superseded();
            }
            self.latest = Some(sample);
            self.latest_used = false;
        }
    }

    /// Offer a target message.
    pub fn offer_target(&mut self, msg: &Odometry) {
        match state_from_odometry(msg, None, self.quaternion_tolerance) {
            Ok(reading) => self.target = Some(reading.state),
            Err(_) => self.targets_rejected += 1,
        }
    }

    /// Offer a known current: the linear part of the twist, in the world frame (m/s).
    pub fn offer_current(&mut self, msg: &TwistWithCovarianceStamped) {
        let v = &msg.twist.twist.linear;
        let c = [v.x, v.y, v.z];
        if c.iter().all(|x| x.is_finite()) {
            self.current = Some(c);
        } else {
            self.currents_rejected += 1;
        }
    }

    /// A start trigger arrived.
    pub fn offer_trigger(&mut self, received: Instant) {
        self.trigger = Some(received);
    }

    /// Count an undecodable state payload.
    pub fn count_malformed(&mut self) {
        self.gate.count_malformed();
    }

    /// Take what a cycle needs; the state stays (it may be reused until it goes stale).
    pub fn snapshot(&mut self) -> Snapshot {
        let state_is_new = !self.latest_used;
        self.latest_used = true;
        Snapshot {
            state: self.latest,
            state_is_new,
            target: self.target.take(),
            trigger: self.trigger.take(),
            counts: self.gate.counts(),
            targets_rejected: self.targets_rejected,
            current: self.current.take(),
            currents_rejected: self.currents_rejected,
        }
    }
}

/// Lock, recovering from a poisoned lock (the data are plain values).
pub fn lock(inbox: &Mutex<Inbox>) -> MutexGuard<'_, Inbox> {
    inbox.lock().unwrap_or_else(|p| p.into_inner())
}

/// The subscriptions the controller reads.
pub struct Inputs {
    /// `pose_gt`.
    pub state: Subscription<Odometry>,
    /// `eompc/target`.
    pub target: Subscription<Odometry>,
    /// `eompc/start`.
    pub start: Subscription<Empty>,
    /// `eompc/current`.
    pub current: Subscription<TwistWithCovarianceStamped>,
}

/// Start the thread that moves messages from DDS into `inbox` as they arrive.
pub fn spawn_inbox_reader(inputs: Inputs, inbox: Arc<Mutex<Inbox>>) -> Result<Reader, NodeError> {
    spawn_reader(
        "eompc-reader",
        inputs,
        |inputs, registry| {
            registry.register(&mut inputs.state, Token(0), Interest::READABLE)?;
            registry.register(&mut inputs.target, Token(1), Interest::READABLE)?;
            registry.register(&mut inputs.start, Token(2), Interest::READABLE)?;
            registry.register(&mut inputs.current, Token(3), Interest::READABLE)
        },
        move |inputs| drain(inputs, &inbox),
    )
    .map_err(NodeError::from)
}

fn drain(inputs: &Inputs, inbox: &Mutex<Inbox>) {
    for _ in 0..MAX_TAKE {
        match inputs.state.take() {
            Ok(Some((msg, _))) => lock(inbox).offer_state(&msg, Instant::now(), Time::now()),
            Ok(None) => break,
            Err(_) => lock(inbox).count_malformed(),
        }
    }
    for _ in 0..MAX_TAKE {
        match inputs.target.take() {
            Ok(Some((msg, _))) => lock(inbox).offer_target(&msg),
            Ok(None) => break,
            Err(_) => lock(inbox).targets_rejected += 1,
        }
    }
    for _ in 0..MAX_TAKE {
        match inputs.current.take() {
            Ok(Some((msg, _))) => lock(inbox).offer_current(&msg),
            Ok(None) => break,
            Err(_) => lock(inbox).currents_rejected += 1,
        }
    }
    for _ in 0..MAX_TAKE {
        match inputs.start.take() {
            Ok(Some(_)) => lock(inbox).offer_trigger(Instant::now()),
            Ok(None) | Err(_) => break,
        }
    }
}
