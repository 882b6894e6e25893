//! The vehicle state ζ = [x, y, z, φ, θ, ψ, u, v, w, p, q, r] as a `nav_msgs/Odometry`.
//!
//! ROS REP-103/105: `pose.pose` is the pose of `child_frame_id` (the body, x forward, y left,
//! z up: FLU) in `header.frame_id` (the world, x east, y north, z up: ENU), its orientation a
//! unit quaternion; `twist.twist` is the body's velocity expressed in the body frame. Our ζ
//! uses the same ENU world and FLU body, so the conversion is the position as is,
//! quaternion ↔ ZYX Euler angles (R = Rz(ψ) Ry(θ) Rx(φ)), and the body twist copied
//! (`linear` = [u, v, w], `angular` = [p, q, r]). The quaternion gives ψ in (−π, π]; the MPC
//! takes plain yaw differences, so the caller passes the previous yaw and ψ is unwrapped to
//! the equivalent angle nearest to it, keeping it continuous over any number of turns.
//! UUV Simulator's NED frames (`world_ned`, `*base_link_ned`) are refused, not converted.

use crate::builtin_interfaces::Time;
use crate::geometry_msgs::{
    Point, Pose, PoseWithCovariance, Quaternion, Twist, TwistWithCovariance, Vector3,
};
use crate::nav_msgs::Odometry;
use crate::std_msgs::Header;
use core::f64::consts::{PI, TAU};
use core::fmt;

/// The unit quaternion of ZYX Euler angles [φ, θ, ψ] (roll, pitch, yaw) [rad].
pub fn quaternion_from_euler(rpy: [f64; 3]) -> Quaternion {
    let (sr, cr) = (0.5 * rpy[0]).sin_cos();
    let (sp, cp) = (0.5 * rpy[1]).sin_cos();
    let (sy, cy) = (0.5 * rpy[2]).sin_cos();
    Quaternion {
        w: cr * cp * cy + sr * sp * sy,
        x: sr * cp * cy - cr * sp * sy,
        y: cr * sp * cy + sr * cp * sy,
        z: cr * cp * sy - sr * sp * cy,
    }
}

/// ZYX Euler angles [φ, θ, ψ] of a unit quaternion: φ, ψ in (−π, π], θ in [−π/2, π/2].
pub fn euler_from_quaternion(q: &Quaternion) -> [f64; 3] {
    let (w, x, y, z) = (q.w, q.x, q.y, q.z);
    let roll = (2.0 * (w * x + y * z)).atan2(1.0 - 2.0 * (x * x + y * y));
    let pitch = (2.0 * (w * y - z * x)).clamp(-1.0, 1.0).asin();
    let yaw = (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z));
    [roll, pitch, yaw]
}

/// The angle equal to `angle` modulo 2π that is nearest to `near`.
pub fn unwrap_near(angle: f64, near: f64) -> f64 {
    angle + TAU * ((near - angle + PI) / TAU).floor()
}

/// The Odometry of state ζ at `stamp`: pose of `body_frame` in `world_frame`, body twist,
/// zero covariances (ground truth).
pub fn odometry_from_state(
    stamp: Time,
    world_frame: &str,
    body_frame: &str,
    state: &[f64; 12],
) -> Odometry {
    let v = |i: usize| Vector3::from_array([state[i], state[i + 1], state[i + 2]]);
    Odometry {
        header: Header::new(stamp, world_frame),
        child_frame_id: body_frame.to_string(),
        pose: PoseWithCovariance {
            pose: Pose {
                position: Point::from_array([state[0], state[1], state[2]]),
                orientation: quaternion_from_euler([state[3], state[4], state[5]]),
            },
            covariance: [0.0; 36],
        },
        twist: TwistWithCovariance {
            twist: Twist {
                linear: v(6),
                angular: v(9),
            },
            covariance: [0.0; 36],
        },
    }
}

/// Why an Odometry cannot be a vehicle state.
#[derive(Debug, Clone, PartialEq)]
pub enum StateError {
    /// A NaN or infinite number.
    NonFinite {
        /// Which field, e.g. `pose.position.x`.
        field: &'static str,
    },
    /// The orientation's norm is off 1 by more than the tolerance.
    QuaternionNorm {
        /// |q|.
        norm: f64,
        /// The allowed |1 − |q||.
        tolerance: f64,
    },
    /// A NED frame (UUV Simulator's `world_ned`, `base_link_ned`): we take ENU world / FLU body.
    NedFrame {
        /// The frame id.
        frame: String,
    },
}

impl fmt::Display for StateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StateError::NonFinite { field } => write!(f, "odometry field {field} is not finite"),
            StateError::QuaternionNorm { norm, tolerance } => write!(
                f,
                "orientation quaternion has norm {norm}, not 1 within {tolerance}"
            ),
            StateError::NedFrame { frame } => write!(
                f,
                "frame `{frame}` is NED; give the pose in an ENU world frame and the twist in the FLU body frame"
            ),
        }
    }
}

impl std::error::Error for StateError {}

/// A state read from an Odometry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateReading {
    /// ζ, yaw unwrapped.
    pub state: [f64; 12],
    /// |1 − |q|| of the orientation before it was normalised.
    pub quaternion_norm_error: f64,
}

fn is_ned(frame: &str) -> bool {
    frame.to_ascii_lowercase().ends_with("_ned")
}

/// ζ of an Odometry. The quaternion is normalised if its norm is within `tolerance` of 1
/// and refused otherwise; ψ is unwrapped near `previous_yaw` when given.
pub fn state_from_odometry(
    msg: &Odometry,
    previous_yaw: Option<f64>,
    tolerance: f64,
) -> Result<StateReading, StateError> {
    for frame in [&msg.header.frame_id, &msg.child_frame_id] {
        if is_ned(frame) {
            return Err(StateError::NedFrame {
                frame: frame.clone(),
            });
        }
    }
    let p = &msg.pose.pose.position;
    let q = &msg.pose.pose.orientation;
    let t = &msg.twist.twist;
    let fields: [(&'static str, f64); 13] = [
        ("pose.pose.position.x", p.x),
        ("pose.pose.position.y", p.y),
        ("pose.pose.position.z", p.z),
        ("pose.pose.orientation.x", q.x),
        ("pose.pose.orientation.y", q.y),
        ("pose.pose.orientation.z", q.z),
        ("pose.pose.orientation.w", q.w),
        ("twist.twist.linear.x", t.linear.x),
        ("twist.twist.linear.y", t.linear.y),
        ("twist.twist.linear.z", t.linear.z),
        ("twist.twist.angular.x", t.angular.x),
        ("twist.twist.angular.y", t.angular.y),
        ("twist.twist.angular.z", t.angular.z),
    ];
    if let Some((field, _)) = fields.iter().find(|(_, v)| !v.is_finite()) {
        return Err(StateError::NonFinite { field });
    }
    let norm = (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w).sqrt();
    let norm_error = (1.0 - norm).abs();
    // NaN tolerance or norm: refuse.
    if norm_error.is_nan() || norm_error > tolerance || tolerance.is_nan() {
        return Err(StateError::QuaternionNorm { norm, tolerance });
    }
    let unit = Quaternion {
        x: q.x / norm,
        y: q.y / norm,
        z: q.z / norm,
        w: q.w / norm,
    };
    let [roll, pitch, mut yaw] = euler_from_quaternion(&unit);
    if let Some(prev) = previous_yaw.filter(|y| y.is_finite()) {
        yaw = unwrap_near(yaw, prev);
    }
    Ok(StateReading {
        state: [
            p.x,
            p.y,
            p.z,
            roll,
            pitch,
            yaw,
            t.linear.x,
            t.linear.y,
            t.linear.z,
            t.angular.x,
            t.angular.y,
            t.angular.z,
        ],
        quaternion_norm_error: norm_error,
    })
}
