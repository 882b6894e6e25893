//! `std_msgs`: header, empty trigger, multi-arrays.

use crate::builtin_interfaces::Time;
use crate::cdr::{CdrReader, CdrWriter, DecodeError};
use crate::message::{decode_sequence, encode_sequence, push_dependency, Message};
use serde::{Deserialize, Serialize};

/// `std_msgs/msg/Header`: when, and in which frame.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Header {
    /// Time of the data.
    pub stamp: Time,
    /// Coordinate frame of the data.
    pub frame_id: String,
}

impl Header {
    /// A header at `stamp` in `frame_id`.
    pub fn new(stamp: Time, frame_id: impl Into<String>) -> Header {
        Header {
            stamp,
            frame_id: frame_id.into(),
        }
    }
}

impl Message for Header {
    const TYPE_NAME: &'static str = "std_msgs/msg/Header";
    const FIELDS: &'static str = "builtin_interfaces/Time stamp\nstring frame_id\n";
    fn dependencies(out: &mut Vec<(&'static str, &'static str)>) {
        push_dependency::<Time>(out);
    }
    fn encode(&self, w: &mut CdrWriter) {
        self.stamp.encode(w);
        w.string(&self.frame_id);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
        Ok(Header {
            stamp: Time::decode(r)?,
            frame_id: r.string("header.frame_id")?,
        })
    }
}

/// `std_msgs/msg/Empty`: a trigger. Its DDS type has the one byte rosidl adds to empty
/// structures (`structure_needs_at_least_one_member`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Empty {
    /// Always 0; present only because IDL structures cannot be empty.
    pub structure_needs_at_least_one_member: u8,
}

impl Message for Empty {
    const TYPE_NAME: &'static str = "std_msgs/msg/Empty";
    const FIELDS: &'static str = "";
    fn dependencies(_: &mut Vec<(&'static str, &'static str)>) {}
    fn encode(&self, w: &mut CdrWriter) {
        w.u8(self.structure_needs_at_least_one_member);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
        Ok(Empty {
            structure_needs_at_least_one_member: r.u8("structure_needs_at_least_one_member")?,
        })
    }
}

/// `std_msgs/msg/MultiArrayDimension`.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct MultiArrayDimension {
    /// Name of the dimension.
    pub label: String,
    /// Its number of elements.
    pub size: u32,
    /// Elements spanned by one step of the enclosing dimension (`size` × inner strides).
    pub stride: u32,
}

impl Message for MultiArrayDimension {
    const TYPE_NAME: &'static str = "std_msgs/msg/MultiArrayDimension";
    const FIELDS: &'static str = "string label\nuint32 size\nuint32 stride\n";
    fn dependencies(_: &mut Vec<(&'static str, &'static str)>) {}
    fn encode(&self, w: &mut CdrWriter) {
        w.string(&self.label);
        w.u32(self.size);
        w.u32(self.stride);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
        Ok(MultiArrayDimension {
            label: r.string("dim.label")?,
            size: r.u32("dim.size")?,
            stride: r.u32("dim.stride")?,
        })
    }
}

/// `std_msgs/msg/MultiArrayLayout`.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct MultiArrayLayout {
    /// The dimensions, outermost first.
    pub dim: Vec<MultiArrayDimension>,
    /// Elements to skip at the start of `data`.
    pub data_offset: u32,
}

impl Message for MultiArrayLayout {
    const TYPE_NAME: &'static str = "std_msgs/msg/MultiArrayLayout";
    const FIELDS: &'static str = "std_msgs/MultiArrayDimension[] dim\nuint32 data_offset\n";
    fn dependencies(out: &mut Vec<(&'static str, &'static str)>) {
        push_dependency::<MultiArrayDimension>(out);
    }
    fn encode(&self, w: &mut CdrWriter) {
        encode_sequence(w, &self.dim);
        w.u32(self.data_offset);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
        // An element is at least a string length and two u32: 12 bytes.
        Ok(MultiArrayLayout {
            dim: decode_sequence(r, "layout.dim", 12)?,
            data_offset: r.u32("layout.data_offset")?,
        })
    }
}

/// `std_msgs/msg/Float64MultiArray`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Float64MultiArray {
    /// How `data` is laid out.
    pub layout: MultiArrayLayout,
    /// The values.
    pub data: Vec<f64>,
}

impl Float64MultiArray {
    /// A one-dimensional array with a labelled dimension.
    pub fn vector(label: &str, data: &[f64]) -> Float64MultiArray {
        let n = u32::try_from(data.len()).unwrap_or(u32::MAX);
        Float64MultiArray {
            layout: MultiArrayLayout {
                dim: vec![MultiArrayDimension {
                    label: label.to_string(),
                    size: n,
                    stride: n,
                }],
                data_offset: 0,
            },
            data: data.to_vec(),
        }
    }
}

impl Message for Float64MultiArray {
    const TYPE_NAME: &'static str = "std_msgs/msg/Float64MultiArray";
    const FIELDS: &'static str = "std_msgs/MultiArrayLayout layout\nfloat64[] data\n";
    fn dependencies(out: &mut Vec<(&'static str, &'static str)>) {
        push_dependency::<MultiArrayLayout>(out);
    }
    fn encode(&self, w: &mut CdrWriter) {
        self.layout.encode(w);
        w.f64_sequence(&self.data);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
        Ok(Float64MultiArray {
            layout: MultiArrayLayout::decode(r)?,
            data: r.f64_sequence("data")?,
        })
    }
}
