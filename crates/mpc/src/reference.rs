//! What a controller steers to, sampled by the controller itself: the caller (the simulator's
//! closed loop, the ROS 2 node) hands over a [`ReferenceSource`] and the time, and the
//! controller's own configuration decides where and how often to sample it (lookahead,
//! constant target or per-stage preview, SPEC §5). So every caller gets the same targets for
//! the same state and time.

use std::f64::consts::{PI, TAU};

use uuv::NX;

use crate::config::{ControllerConfig, ReferenceMode};

/// A reference ζ_d(t), t in seconds since the reference started.
pub trait ReferenceSource {
    /// ζ_d at `t` (s since the start).
    fn reference(&self, t: f64) -> [f64; NX];
}

/// A trajectory's timed reference, from its own start time on.
impl ReferenceSource for trajectory::Trajectory {
    fn reference(&self, t: f64) -> [f64; NX] {
        trajectory::Trajectory::reference(self, self.start_time() + t).state
    }
}

/// One state held for all time: station keeping, or a target received from outside.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hold(pub [f64; NX]);

impl ReferenceSource for Hold {
    fn reference(&self, _t: f64) -> [f64; NX] {
        self.0
    }
}

/// The reference given to one solve.
#[derive(Clone, Copy, Debug)]
pub enum Target<'a> {
    /// One target state for the whole horizon (the paper).
    Constant(&'a [f64; NX]),
    /// A target per stage, k = 0..=N_p (the preview).
    Preview(&'a [[f64; NX]]),
}

impl Target<'_> {
    /// The target of stage 0.
    pub fn first(&self) -> [f64; NX] {
        match self {
            Target::Constant(t) => **t,
            Target::Preview(ts) => ts.first().copied().unwrap_or([f64::NAN; NX]),
        }
    }
}

/// Samples a [`ReferenceSource`] as a controller's configuration says: at t + lookahead, and
/// for a preview at every shooting node t + lookahead + τ_k, k = 0..=N_p (τ_k = kΔt on a
/// uniform grid).
#[derive(Clone, Debug)]
pub(crate) struct ReferenceSampler {
    lookahead_s: f64,
    /// The shooting nodes' times from the horizon's start (s).
    node_times: Vec<f64>,
    preview: bool,
    targets: Vec<[f64; NX]>,
}

impl ReferenceSampler {
    /// A sampler with no buffer, to stand in while the real one is lent out.
    pub(crate) const EMPTY: ReferenceSampler = ReferenceSampler {
        lookahead_s: 0.0,
        node_times: Vec::new(),
        preview: false,
        targets: Vec::new(),
    };

    pub(crate) fn new(config: &ControllerConfig) -> Self {
        let preview = config.reference.mode == ReferenceMode::Preview;
        let len = if preview {
            config.horizon.prediction + 1
        } else {
            1
        };
        let form = config.formulation();
        ReferenceSampler {
            lookahead_s: config.reference.lookahead_s,
            node_times: (0..len).map(|k| form.node_time(k)).collect(),
            preview,
            targets: vec![[0.0; NX]; len],
        }
    }

    /// The targets at time `t` for a vehicle at yaw `yaw`: the reference's yaw moved by whole
    /// turns into the branch of the measured yaw (the reference and the vehicle may count
    /// turns differently, e.g. a ROS pose's yaw in (−π, π]), the same shift at every stage.
    pub(crate) fn sample(&mut self, source: &dyn ReferenceSource, t: f64, yaw: f64) -> Target<'_> {
        let lookahead = self.lookahead_s;
        if self.preview {
            for (target, tau) in self.targets.iter_mut().zip(&self.node_times) {
                *target = source.reference(t + lookahead + tau);
            }
        } else {
            self.targets[0] = source.reference(t + lookahead);
        }
        let turns = TAU * ((yaw - self.targets[0][5] + PI) / TAU).floor();
        if turns != 0.0 && turns.is_finite() {
            self.targets
                .iter_mut()
                .for_each(|target| target[5] += turns);
        }
        if self.preview {
            Target::Preview(&self.targets)
        } else {
            Target::Constant(&self.targets[0])
        }
    }
}
