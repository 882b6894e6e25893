//! `uuv_gazebo_ros_plugins_msgs`: UUV Simulator's (and Plankton's) thruster input.

use crate::cdr::{CdrReader, CdrWriter, DecodeError};
use crate::message::{push_dependency, Message};
use crate::std_msgs::Header;
use serde::{Deserialize, Serialize};

/// `uuv_gazebo_ros_plugins_msgs/msg/FloatStamped`: on `thrusters/id_<i>/input` the
/// commanded rotor angular velocity [rad/s].
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct FloatStamped {
    /// Stamp and frame.
    pub header: Header,
    /// The value.
    pub data: f64,
}

impl Message for FloatStamped {
    const TYPE_NAME: &'static str = "uuv_gazebo_ros_plugins_msgs/msg/FloatStamped";
    const FIELDS: &'static str = "std_msgs/Header header\nfloat64 data\n";
    fn dependencies(out: &mut Vec<(&'static str, &'static str)>) {
        push_dependency::<Header>(out);
    }
    fn encode(&self, w: &mut CdrWriter) {
        self.header.encode(w);
        w.f64(self.data);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
        Ok(FloatStamped {
            header: Header::decode(r)?,
            data: r.f64("data")?,
        })
    }
}
