//! `nav_msgs`: odometry, the vehicle state UUV Simulator publishes on `pose_gt`.

use crate::cdr::{CdrReader, CdrWriter, DecodeError};
use crate::geometry_msgs::{PoseWithCovariance, TwistWithCovariance};
use crate::message::{push_dependency, Message};
use crate::std_msgs::Header;
use serde::{Deserialize, Serialize};

/// `nav_msgs/msg/Odometry` (REP-105): `pose` is the pose of `child_frame_id` in
/// `header.frame_id`; `twist` is expressed in `child_frame_id`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Odometry {
    /// Stamp, and the frame of the pose (the world).
    pub header: Header,
    /// The frame of the twist (the body).
    pub child_frame_id: String,
    /// Pose of the body in the world.
    pub pose: PoseWithCovariance,
    /// Twist of the body, in the body frame.
    pub twist: TwistWithCovariance,
}

impl Message for Odometry {
    const TYPE_NAME: &'static str = "nav_msgs/msg/Odometry";
    const FIELDS: &'static str = "std_msgs/Header header\nstring child_frame_id\n\
geometry_msgs/PoseWithCovariance pose\ngeometry_msgs/TwistWithCovariance twist\n";
    fn dependencies(out: &mut Vec<(&'static str, &'static str)>) {
        push_dependency::<Header>(out);
        push_dependency::<PoseWithCovariance>(out);
        push_dependency::<TwistWithCovariance>(out);
    }
    fn encode(&self, w: &mut CdrWriter) {
        self.header.encode(w);
        w.string(&self.child_frame_id);
        self.pose.encode(w);
        self.twist.encode(w);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
        Ok(Odometry {
            header: Header::decode(r)?,
            child_frame_id: r.string("child_frame_id")?,
            pose: PoseWithCovariance::decode(r)?,
            twist: TwistWithCovariance::decode(r)?,
        })
    }
}
