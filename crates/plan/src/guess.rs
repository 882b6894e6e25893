//! A starting point for the mission's NLP: a timing law along the path (the speed capped by
//! the cap, by a turn rate at the path's turns and by an acceleration) and the states and
//! thrusts it asks of the model on the path's centre line.

use trajectory::PathGeometry;
use uuv::{NU, NX};

/// Yaw rate the starting point turns at most (rad/s).
const TURN_RATE: f64 = 100.0;
/// Acceleration along the path of the starting point (m/s²).
const ACCELERATION: f64 = 0.2;
/// Resolution of the timing law along the path (m).
const TIMING_STEP: f64 = 0.05;

/// A timing law along the path: the speed capped by `cap`, by the turn rate at the path's
/// heading curvature and by the acceleration (forward and backward passes over σ), at rest at
/// both ends, then scaled uniformly to last `duration` (faster than the cap if it must).
#[derive(Clone, Debug)]
pub struct Timing {
    /// σ_i = i·TIMING_STEP.
    speed: Vec<f64>,
    /// t(σ_i).
    time: Vec<f64>,
}

impl Timing {
    /// The timing along `geometry` at speeds up to about `cap`, lasting `duration`.
    pub fn new(geometry: &PathGeometry, cap: f64, duration: f64) -> Timing {
        let n = ((geometry.length() / TIMING_STEP).ceil() as usize).max(1);
        let ds = geometry.length() / n as f64;
        let mut v: Vec<f64> = (0..=n)
            .map(|i| {
                let rate = geometry.at(i as f64 * ds).yaw_rate.abs();
                cap.min(TURN_RATE / rate.max(1e-9))
            })
            .collect();
        v[0] = 0.0;
        v[n] = 0.0;
        for i in 1..=n {
            v[i] = v[i].min((v[i - 1] * v[i - 1] + 2.0 * ACCELERATION * ds).sqrt());
        }
        for i in (0..n).rev() {
            v[i] = v[i].min((v[i + 1] * v[i + 1] + 2.0 * ACCELERATION * ds).sqrt());
        }
        let mut time = vec![0.0; n + 1];
        for i in 1..=n {
            time[i] = time[i - 1] + 2.0 * ds / (v[i] + v[i - 1]).max(1e-9);
        }
        let scale = duration / time[n];
        time.iter_mut().for_each(|t| *t *= scale);
        v.iter_mut().for_each(|s| *s /= scale);
        Timing { speed: v, time }
    }

    /// σ and σ̇ at time t.
    pub fn at(&self, t: f64, length: f64) -> (f64, f64) {
        let n = self.time.len() - 1;
        let ds = length / n as f64;
        if t <= 0.0 {
            return (0.0, 0.0);
        }
        if t >= self.time[n] {
            return (length, 0.0);
        }
        let i = self.time.partition_point(|x| *x <= t).clamp(1, n) - 1;
        let w = (t - self.time[i]) / (self.time[i + 1] - self.time[i]);
        let speed = self.speed[i] + w * (self.speed[i + 1] - self.speed[i]);
        (ds * (i as f64 + w), speed)
    }
}

/// ζ, σ at time t of `timing`, and σ̇.
pub fn state_at(geometry: &PathGeometry, timing: &Timing, t: f64) -> ([f64; NX], f64, f64) {
    let (sigma, rate) = timing.at(t, geometry.length());
    let p = geometry.at(sigma);
    let (s, c) = p.yaw.sin_cos();
    let world: [f64; 3] = core::array::from_fn(|i| rate * p.tangent[i]);
    let mut zeta = [0.0; NX];
    zeta[..3].copy_from_slice(&p.position);
    zeta[5] = p.yaw;
    // level: body = R_z(ψ)ᵀ world
    zeta[6] = c * world[0] + s * world[1];
    zeta[7] = -s * world[0] + c * world[1];
    zeta[8] = world[2];
    zeta[11] = p.yaw_rate * rate;
    (zeta, sigma, rate)
}

/// A starting point on the path's centre line: stage k's state is [`state_at`] of `timing` at
/// t_k = kT/N (heading on the path's, level), its thrust the one the model needs for the
/// interval's mean acceleration (inverse dynamics at the interval's midpoint, in `current`,
/// clipped to `thrust_bound`), σ and σ̇ from the timing. The intervals' defects are left for
/// the solver: a start inside every inequality (corridor, speed, heading) is what an
/// interior-point method needs, not one that meets the dynamics. Stage k's z_k for k ≤ N.
pub fn kinematic(
    geometry: &PathGeometry,
    model: &uuv::Model,
    timing: &Timing,
    stages: usize,
    duration: f64,
    thrust_bound: f64,
    current: &[f64; 3],
) -> Vec<Vec<f64>> {
    let h = duration / stages as f64;
    let a = nalgebra::Matrix6::from_fn(|r, c| model.thrust_acceleration_matrix()[r][c]);
    let inverse = a.try_inverse();
    (0..=stages)
        .map(|k| {
            let t = k as f64 * h;
            let (zeta, sigma, rate) = state_at(geometry, timing, t);
            let mut z: Vec<f64> = zeta.to_vec();
            z.push(sigma);
            if k < stages {
                let next = state_at(geometry, timing, t + h).0;
                let mid = state_at(geometry, timing, t + 0.5 * h).0;
                let unforced = model.state_derivative(&mid, &[0.0; NU], current);
                let wanted = nalgebra::Vector6::from_fn(|i, _| {
                    (next[6 + i] - zeta[6 + i]) / h - unforced[6 + i]
                });
                let f = inverse.map_or_else(nalgebra::Vector6::zeros, |inv| inv * wanted);
                z.extend(f.iter().map(|v| v.clamp(-thrust_bound, thrust_bound)));
                z.push(rate);
            }
            z
        })
        .collect()
}
