//! What every ROS 2 message type here offers: its names, its `.msg` definition and its CDR codec.

use crate::cdr::{CdrReader, CdrWriter, DecodeError};

/// The line of 80 `=` that separates the definitions of nested types (rosbag2's `ros2msg`).
pub const DEFINITION_SEPARATOR: &str =
    "================================================================================";

/// A ROS 2 message type.
pub trait Message: Sized {
    /// The ROS 2 type name, `pkg/msg/Type`.
    const TYPE_NAME: &'static str;
    /// The fields of this type in `.msg` syntax (nested types by `pkg/Type`).
    const FIELDS: &'static str;

    /// The nested message types, each once, depth-first, as (type name, fields) pairs.
    fn dependencies(out: &mut Vec<(&'static str, &'static str)>);

    /// Append this message's fields to a payload.
    fn encode(&self, w: &mut CdrWriter);

    /// Read this message's fields from a payload.
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError>;

    /// The whole payload: encapsulation header and fields.
    fn to_cdr(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        self.encode(&mut w);
        w.into_bytes()
    }

    /// Decode a whole payload. Trailing bytes (alignment padding some writers add) are ignored.
    fn from_cdr(bytes: &[u8]) -> Result<Self, DecodeError> {
        Self::decode(&mut CdrReader::new(bytes)?)
    }

    /// The DDS type name ROS 2 uses on the wire: `pkg::msg::dds_::Type_`.
    fn dds_type_name() -> String {
        dds_type_name(Self::TYPE_NAME)
    }

    /// The complete definition in rosbag2's `ros2msg` encoding: this type's fields, then each
    /// nested type after a separator line and `MSG: pkg/msg/Type`.
    fn definition() -> String {
        let mut deps = Vec::new();
        Self::dependencies(&mut deps);
        let mut text = String::from(Self::FIELDS);
        for (name, fields) in deps {
            text.push_str(DEFINITION_SEPARATOR);
            text.push_str("\nMSG: ");
            text.push_str(name);
            text.push('\n');
            text.push_str(fields);
        }
        text
    }
}

/// `pkg/msg/Type` → `pkg::msg::dds_::Type_` (a name without two slashes is returned as is).
pub fn dds_type_name(type_name: &str) -> String {
    let parts: Vec<&str> = type_name.split('/').collect();
    match parts.as_slice() {
        [pkg, kind, name] => format!("{pkg}::{kind}::dds_::{name}_"),
        _ => type_name.to_string(),
    }
}

/// Add `M` and its own dependencies to `out`, unless already there.
pub fn push_dependency<M: Message>(out: &mut Vec<(&'static str, &'static str)>) {
    if out.iter().any(|(name, _)| *name == M::TYPE_NAME) {
        return;
    }
    out.push((M::TYPE_NAME, M::FIELDS));
    M::dependencies(out);
}

/// Append a sequence of messages (`pkg/Type[]`): the count, then each element.
pub fn encode_sequence<M: Message>(w: &mut CdrWriter, items: &[M]) {
    w.sequence_len(items.len());
    for item in items {
        item.encode(w);
    }
}

/// Read a sequence of messages whose elements take at least `min_element_size` bytes (so a
/// corrupt count is refused before anything is allocated).
pub fn decode_sequence<M: Message>(
    r: &mut CdrReader<'_>,
    field: &'static str,
    min_element_size: usize,
) -> Result<Vec<M>, DecodeError> {
    let n = r.sequence_len(field, min_element_size)?;
    (0..n).map(|_| M::decode(r)).collect()
}
