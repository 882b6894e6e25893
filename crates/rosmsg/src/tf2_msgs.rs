//! `tf2_msgs`: the transforms tf2 carries on `/tf`.

use crate::cdr::{CdrReader, CdrWriter, DecodeError};
use crate::geometry_msgs::TransformStamped;
use crate::message::{decode_sequence, encode_sequence, push_dependency, Message};
use serde::{Deserialize, Serialize};

/// `tf2_msgs/msg/TFMessage`: the message of `/tf` and `/tf_static`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TFMessage {
    /// One transform per parent–child pair.
    pub transforms: Vec<TransformStamped>,
}

impl Message for TFMessage {
    const TYPE_NAME: &'static str = "tf2_msgs/msg/TFMessage";
    const FIELDS: &'static str = "geometry_msgs/TransformStamped[] transforms\n";
    fn dependencies(out: &mut Vec<(&'static str, &'static str)>) {
        push_dependency::<TransformStamped>(out);
    }
    fn encode(&self, w: &mut CdrWriter) {
        encode_sequence(w, &self.transforms);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
        // A transform is at least a stamp, two string lengths and seven float64: 72 bytes.
        Ok(TFMessage {
            transforms: decode_sequence(r, "transforms", 72)?,
        })
    }
}
