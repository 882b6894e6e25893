//! The ROS 2 message types eompc speaks, their CDR (XCDR1 little-endian) codec and their
//! `.msg` definitions (for MCAP's `ros2msg` schemas), and the conventions that turn a
//! `nav_msgs/Odometry` into the vehicle state ζ and back.
//!
//! No DDS here: the node sends these types through ros2-client (serde, so every type
//! also derives `Serialize`/`Deserialize` in field order, which is the CDR layout) and the
//! MCAP recorder writes [`Message::to_cdr`]. The node's tests check that both give the same
//! bytes.

#![deny(missing_docs)]

pub mod builtin_interfaces;
pub mod cdr;
pub mod diagnostic_msgs;
mod fixed_array;
pub mod geometry_msgs;
pub mod message;
pub mod nav_msgs;
pub mod std_msgs;
pub mod tf2_msgs;
pub mod uuv_msgs;
pub mod vehicle_state;

pub use builtin_interfaces::Time;
pub use cdr::{CdrReader, CdrWriter, DecodeError};
pub use diagnostic_msgs::{DiagnosticArray, DiagnosticStatus, KeyValue, Level};
pub use geometry_msgs::{
    Point, Pose, PoseStamped, PoseWithCovariance, Quaternion, Transform, TransformStamped, Twist,
    TwistWithCovariance, TwistWithCovarianceStamped, Vector3, Wrench, WrenchStamped,
};
pub use message::{dds_type_name, Message};
pub use nav_msgs::{Odometry, Path};
pub use std_msgs::{Empty, Float64MultiArray, Header, MultiArrayDimension, MultiArrayLayout};
pub use tf2_msgs::TFMessage;
pub use uuv_msgs::FloatStamped;
pub use vehicle_state::{
    euler_from_quaternion, odometry_from_state, quaternion_from_euler, state_from_odometry,
    unwrap_near, StateError, StateReading,
};
