//! What the node steers to: the trajectory's reference at t + lookahead (the clock started on
//! the first state or on a trigger), or a target state received on a topic.

use crate::config::StartOn;
use std::time::Instant;
use trajectory::Trajectory;

/// Where this cycle's target came from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TargetKind {
    /// The trajectory at this time since its start [s].
    Trajectory {
        /// Trajectory time (without the lookahead).
        t: f64,
    },
    /// The trajectory is not started yet: its first point at rest.
    AwaitingStart,
    /// A target from the target topic.
    Topic,
}

impl TargetKind {
    /// A word for diagnostics.
    pub fn name(&self) -> &'static str {
        match self {
            TargetKind::Trajectory { .. } => "trajectory",
            TargetKind::AwaitingStart => "trajectory-start",
            TargetKind::Topic => "topic",
        }
    }
}

/// The target of each cycle.
#[derive(Debug, Clone)]
pub struct References {
    trajectory: Trajectory,
    lookahead_s: f64,
    start_on: StartOn,
    started: Option<Instant>,
    topic_target: Option<[f64; 12]>,
}

impl References {
    /// Follow `trajectory`, looking `lookahead_s` ahead, started as `start_on` says.
    pub fn new(trajectory: Trajectory, lookahead_s: f64, start_on: StartOn) -> References {
        References {
            trajectory,
            lookahead_s,
            start_on,
            started: None,
            topic_target: None,
        }
    }

    /// An accepted state arrived at `at`.
    pub fn on_state(&mut self, at: Instant) {
        if self.start_on == StartOn::FirstState && self.started.is_none() {
            self.started = Some(at);
        }
    }

    /// The start trigger arrived: (re)start the trajectory and drop any topic target.
    pub fn on_trigger(&mut self, at: Instant) {
        self.started = Some(at);
        self.topic_target = None;
    }

    /// A target state arrived on the topic: hold it from now on.
    pub fn on_target(&mut self, target: [f64; 12]) {
        self.topic_target = Some(target);
    }

    /// The target at `now`.
    pub fn target(&self, now: Instant) -> ([f64; 12], TargetKind) {
        if let Some(t) = self.topic_target {
            return (t, TargetKind::Topic);
        }
        let t0 = self.trajectory.start_time();
        match self.started {
            None => (
                self.trajectory.reference(t0).state,
                TargetKind::AwaitingStart,
            ),
            Some(start) => {
                let t = now.saturating_duration_since(start).as_secs_f64();
                (
                    self.trajectory.reference(t0 + t + self.lookahead_s).state,
                    TargetKind::Trajectory { t },
                )
            }
        }
    }

    /// The trajectory followed.
    pub fn trajectory(&self) -> &Trajectory {
        &self.trajectory
    }
}
