//! `diagnostic_msgs`: the ROS-standard status report (shown by rqt_robot_monitor, Foxglove).

use crate::cdr::{CdrReader, CdrWriter, DecodeError};
use crate::message::{decode_sequence, encode_sequence, push_dependency, Message};
use crate::std_msgs::Header;
use serde::{Deserialize, Serialize};

/// `diagnostic_msgs/msg/KeyValue`.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct KeyValue {
    /// What is measured.
    pub key: String,
    /// Its value, as text.
    pub value: String,
}

impl Message for KeyValue {
    const TYPE_NAME: &'static str = "diagnostic_msgs/msg/KeyValue";
    const FIELDS: &'static str = "string key\nstring value\n";
    fn dependencies(_: &mut Vec<(&'static str, &'static str)>) {}
    fn encode(&self, w: &mut CdrWriter) {
        w.string(&self.key);
        w.string(&self.value);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
        Ok(KeyValue {
            key: r.string("values.key")?,
            value: r.string("values.value")?,
        })
    }
}

/// The `level` of a [`DiagnosticStatus`] (the constants of the ROS message).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Level {
    /// `OK = 0`.
    Ok = 0,
    /// `WARN = 1`.
    Warn = 1,
    /// `ERROR = 2`.
    Error = 2,
    /// `STALE = 3`.
    Stale = 3,
}

/// `diagnostic_msgs/msg/DiagnosticStatus`.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct DiagnosticStatus {
    /// [`Level`] as a byte.
    pub level: u8,
    /// Name of the component, e.g. `rexrov2/eompc: controller`.
    pub name: String,
    /// One line for humans.
    pub message: String,
    /// Which device.
    pub hardware_id: String,
    /// The measurements.
    pub values: Vec<KeyValue>,
}

impl DiagnosticStatus {
    /// A status without values.
    pub fn new(level: Level, name: &str, message: impl Into<String>, hardware_id: &str) -> Self {
        DiagnosticStatus {
            level: level as u8,
            name: name.to_string(),
            message: message.into(),
            hardware_id: hardware_id.to_string(),
            values: Vec::new(),
        }
    }

    /// Add one value (any displayable: numbers print in full precision).
    pub fn push(&mut self, key: &str, value: impl core::fmt::Display) {
        self.values.push(KeyValue {
            key: key.to_string(),
            value: value.to_string(),
        });
    }

    /// The value under `key`, if any.
    pub fn value(&self, key: &str) -> Option<&str> {
        self.values
            .iter()
            .find(|kv| kv.key == key)
            .map(|kv| kv.value.as_str())
    }
}

impl Message for DiagnosticStatus {
    const TYPE_NAME: &'static str = "diagnostic_msgs/msg/DiagnosticStatus";
    const FIELDS: &'static str = "byte OK=0\nbyte WARN=1\nbyte ERROR=2\nbyte STALE=3\n\
byte level\nstring name\nstring message\nstring hardware_id\ndiagnostic_msgs/KeyValue[] values\n";
    fn dependencies(out: &mut Vec<(&'static str, &'static str)>) {
        push_dependency::<KeyValue>(out);
    }
    fn encode(&self, w: &mut CdrWriter) {
        w.u8(self.level);
        w.string(&self.name);
        w.string(&self.message);
        w.string(&self.hardware_id);
        encode_sequence(w, &self.values);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
        let level = r.u8("status.level")?;
        let name = r.string("status.name")?;
        let message = r.string("status.message")?;
        let hardware_id = r.string("status.hardware_id")?;
        // A key-value pair is at least two string lengths: 8 bytes.
        let values = decode_sequence(r, "status.values", 8)?;
        Ok(DiagnosticStatus {
            level,
            name,
            message,
            hardware_id,
            values,
        })
    }
}

/// `diagnostic_msgs/msg/DiagnosticArray`.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct DiagnosticArray {
    /// Stamp.
    pub header: Header,
    /// One status per component.
    pub status: Vec<DiagnosticStatus>,
}

impl Message for DiagnosticArray {
    const TYPE_NAME: &'static str = "diagnostic_msgs/msg/DiagnosticArray";
    const FIELDS: &'static str =
        "std_msgs/Header header\ndiagnostic_msgs/DiagnosticStatus[] status\n";
    fn dependencies(out: &mut Vec<(&'static str, &'static str)>) {
        push_dependency::<Header>(out);
        push_dependency::<DiagnosticStatus>(out);
    }
    fn encode(&self, w: &mut CdrWriter) {
        self.header.encode(w);
        encode_sequence(w, &self.status);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
        let header = Header::decode(r)?;
        // A status is at least a byte and four lengths: 17 bytes.
        let status = decode_sequence(r, "status", 17)?;
        Ok(DiagnosticArray { header, status })
    }
}
