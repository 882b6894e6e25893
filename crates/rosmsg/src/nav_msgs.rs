//! `nav_msgs`: odometry, the vehicle state UUV Simulator publishes on `pose_gt`, and paths.

use crate::cdr::{CdrReader, CdrWriter, DecodeError};
use crate::geometry_msgs::{PoseStamped, PoseWithCovariance, TwistWithCovariance};
use crate::message::{decode_sequence, encode_sequence, push_dependency, Message};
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

/// `nav_msgs/msg/Path`: a sequence of poses for a robot to follow (RViz and Foxglove draw it).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Path {
    /// Stamp, and the frame of the poses.
    pub header: Header,
    /// The poses, in order along the path.
    pub poses: Vec<PoseStamped>,
}

impl Message for Path {
    const TYPE_NAME: &'static str = "nav_msgs/msg/Path";
    const FIELDS: &'static str = "std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n";
    fn dependencies(out: &mut Vec<(&'static str, &'static str)>) {
        push_dependency::<Header>(out);
        push_dependency::<PoseStamped>(out);
    }
    fn encode(&self, w: &mut CdrWriter) {
        self.header.encode(w);
        encode_sequence(w, &self.poses);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
        let header = Header::decode(r)?;
        // A pose is at least a stamp, a string length and seven float64: 68 bytes.
        Ok(Path {
            header,
            poses: decode_sequence(r, "poses", 68)?,
        })
    }
}
