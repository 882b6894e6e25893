//! The reference the controller tracks at one instant: the full 12-state ζ_d = [η; ν].

use crate::vec3::Vec3;
use serde::Serialize;

/// The reference at time `t`.
///
/// `state` = η = [x, y, z, φ, θ, ψ] (world, z up, ZYX Euler, φ = θ = 0, ψ unwrapped) followed
/// by ν = [u, v, w, p, q, r] = J(η)⁻¹ η̇: with φ = θ = 0 that is the world velocity rotated by
/// −ψ, p = q = 0 and r = ψ̇.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Reference {
    /// Time, s.
    pub t: f64,
    /// ζ_d = [x, y, z, φ, θ, ψ, u, v, w, p, q, r] (m, rad, m/s, rad/s).
    pub state: [f64; 12],
    /// η̇₁: velocity in the world frame, m/s.
    pub world_velocity: Vec3,
    /// Acceleration in the world frame, m/s².
    pub acceleration: Vec3,
    /// Fraction of the path done, in [0, 1] (LIPB's s, or the arc-length fraction).
    pub path_parameter: f64,
}

impl Reference {
    /// Build from a pose, its world-frame rates and an acceleration (roll = pitch = 0).
    pub fn from_motion(
        t: f64,
        position: Vec3,
        yaw: f64,
        world_velocity: Vec3,
        yaw_rate: f64,
        acceleration: Vec3,
        path_parameter: f64,
    ) -> Reference {
        let twist = body_twist(yaw, world_velocity, yaw_rate);
        let [x, y, z] = position;
        Reference {
            t,
            state: [
                x, y, z, 0.0, 0.0, yaw, twist[0], twist[1], twist[2], twist[3], twist[4], twist[5],
            ],
            world_velocity,
            acceleration,
            path_parameter,
        }
    }

    /// η₁ = [x, y, z], m.
    pub fn position(&self) -> Vec3 {
        [self.state[0], self.state[1], self.state[2]]
    }

    /// ψ, rad (unwrapped).
    pub fn yaw(&self) -> f64 {
        self.state[5]
    }

    /// η = [x, y, z, φ, θ, ψ].
    pub fn pose(&self) -> [f64; 6] {
        let mut pose = [0.0; 6];
        pose.copy_from_slice(&self.state[..6]);
        pose
    }

    /// ν = [u, v, w, p, q, r].
    pub fn twist(&self) -> [f64; 6] {
        let mut twist = [0.0; 6];
        twist.copy_from_slice(&self.state[6..]);
        twist
    }

    /// ‖η̇₁‖, m/s.
    pub fn speed(&self) -> f64 {
        crate::vec3::norm(self.world_velocity)
    }
}

/// ν = J(η)⁻¹ η̇ for φ = θ = 0: [u, v, w] = R_z(ψ)ᵀ η̇₁, [p, q, r] = [0, 0, ψ̇] (Eq. 13).
pub fn body_twist(yaw: f64, world_velocity: Vec3, yaw_rate: f64) -> [f64; 6] {
    let (s, c) = yaw.sin_cos();
    let [vx, vy, vz] = world_velocity;
    [c * vx + s * vy, -s * vx + c * vy, vz, 0.0, 0.0, yaw_rate]
}
