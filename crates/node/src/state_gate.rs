//! What the node accepts as a vehicle state: finite, a unit quaternion, an ENU/FLU frame,
//! a fresh stamp that does not go backwards. Every refusal is counted by reason.

use crate::config::{NodeConfig, StampCheck};
use rosmsg::{state_from_odometry, Odometry, StateError, Time};
use std::time::Instant;

/// An accepted state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateSample {
    /// ζ (yaw unwrapped against the previous accepted state).
    pub state: [f64; 12],
    /// Its header stamp.
    pub stamp: Time,
    /// When this process took it from DDS.
    pub received: Instant,
}

/// Why a state message was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum Rejection {
    /// Not a usable pose/twist (NaN, non-unit quaternion, NED frame).
    Content(StateError),
    /// The stamp is older than the state timeout (wall-clock check).
    Stale {
        /// now − stamp [s].
        age_s: f64,
    },
    /// The stamp is ahead of our clock by more than allowed.
    FromTheFuture {
        /// stamp − now [s].
        ahead_s: f64,
    },
    /// The stamp is not after the last accepted one.
    OutOfOrder {
        /// The last accepted stamp.
        last: Time,
        /// This one.
        stamp: Time,
    },
}

impl core::fmt::Display for Rejection {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Rejection::Content(e) => write!(f, "{e}"),
            Rejection::Stale { age_s } => write!(f, "stamp is {age_s:.3} s old"),
            Rejection::FromTheFuture { ahead_s } => {
                write!(f, "stamp is {ahead_s:.3} s ahead of this machine's clock")
            }
            Rejection::OutOfOrder { last, stamp } => write!(
                f,
                "stamp {}.{:09} is not after the last accepted {}.{:09}",
                stamp.sec, stamp.nanosec, last.sec, last.nanosec
            ),
        }
    }
}

/// Counts of refused (and of unused) state messages since the start.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RejectionCounts {
    /// NaN or infinite numbers.
    pub non_finite: u64,
    /// Quaternion norm off by more than the tolerance.
    pub quaternion: u64,
    /// NED frames.
    pub ned_frame: u64,
    /// Stale stamps.
    pub stale: u64,
    /// Stamps from the future.
    pub future: u64,
    /// Stamps that went backwards or repeated.
    pub out_of_order: u64,
    /// Payloads DDS could not decode.
    pub malformed: u64,
    /// Accepted, but replaced by a newer one before a cycle used it (bursts).
    pub superseded: u64,
    /// Accepted.
    pub accepted: u64,
}

impl RejectionCounts {
    /// All refusals (not counting superseded or accepted ones).
    pub fn rejected(&self) -> u64 {
        self.non_finite
            + self.quaternion
            + self.ned_frame
            + self.stale
            + self.future
            + self.out_of_order
            + self.malformed
    }

    fn count(&mut self, r: &Rejection) {
        match r {
            Rejection::Content(StateError::NonFinite { .. }) => self.non_finite += 1,
            Rejection::Content(StateError::QuaternionNorm { .. }) => self.quaternion += 1,
            Rejection::Content(StateError::NedFrame { .. }) => self.ned_frame += 1,
            Rejection::Stale { .. } => self.stale += 1,
            Rejection::FromTheFuture { .. } => self.future += 1,
            Rejection::OutOfOrder { .. } => self.out_of_order += 1,
        }
    }
}

/// Checks state messages in the order they arrive.
#[derive(Debug, Clone)]
pub struct StateGate {
    check: StampCheck,
    timeout_s: f64,
    max_future_s: f64,
    tolerance: f64,
    last_stamp: Option<Time>,
    last_yaw: Option<f64>,
    counts: RejectionCounts,
    last_rejection: Option<Rejection>,
}

impl StateGate {
    /// A gate with the node's limits.
    pub fn new(config: &NodeConfig) -> StateGate {
        StateGate {
            check: config.stamp_check,
            timeout_s: config.state_timeout_s,
            max_future_s: config.max_future_s,
            tolerance: config.quaternion_tolerance,
            last_stamp: None,
            last_yaw: None,
            counts: RejectionCounts::default(),
            last_rejection: None,
        }
    }

    /// Accept or refuse one message received at `received`, our wall clock reading `now`.
    pub fn offer(
        &mut self,
        msg: &Odometry,
        received: Instant,
        now: Time,
    ) -> Result<StateSample, Rejection> {
        let result = self.check(msg, received, now);
        match &result {
            Ok(sample) => {
                self.counts.accepted += 1;
                self.last_stamp = Some(sample.stamp);
                self.last_yaw = Some(sample.state[5]);
            }
            Err(r) => {
                self.counts.count(r);
                self.last_rejection = Some(r.clone());
            }
        }
        result
    }

    fn check(
        &self,
        msg: &Odometry,
        received: Instant,
        now: Time,
    ) -> Result<StateSample, Rejection> {
        let stamp = msg.header.stamp;
        if self.check == StampCheck::Wall {
            let age_s = (now.nanos() - stamp.nanos()) as f64 * 1e-9;
            if age_s > self.timeout_s {
                return Err(Rejection::Stale { age_s });
            }
            if -age_s > self.max_future_s {
                return Err(Rejection::FromTheFuture { ahead_s: -age_s });
            }
        }
        if self.check != StampCheck::Off {
            if let Some(last) = self.last_stamp.filter(|last| stamp <= *last) {
                return Err(Rejection::OutOfOrder { last, stamp });
            }
        }
        let reading =
            state_from_odometry(msg, self.last_yaw, self.tolerance).map_err(Rejection::Content)?;
        Ok(StateSample {
            state: reading.state,
            stamp,
            received,
        })
    }

    /// Count a payload that could not be decoded.
    pub fn count_malformed(&mut self) {
        self.counts.malformed += 1;
    }

    /// Count an accepted state that was replaced before use.
    pub fn count_superseded(&mut self) {
        self.counts.superseded += 1;
    }

    /// The counts so far.
    pub fn counts(&self) -> RejectionCounts {
        self.counts
    }

    /// The most recent refusal, for diagnostics.
    pub fn last_rejection(&self) -> Option<&Rejection> {
        self.last_rejection.as_ref()
    }
}
