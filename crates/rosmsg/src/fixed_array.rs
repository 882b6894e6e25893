//! serde for `float64[36]` (serde's own array impls stop at 32): a 36-tuple, which CDR
//! writes as 36 doubles with no length, exactly as the ROS 2 type requires.

use serde::de::{Error, SeqAccess, Visitor};
use serde::ser::SerializeTuple;
use serde::{Deserializer, Serializer};

/// Serialize a 6×6 covariance as a fixed array.
pub fn serialize<S: Serializer>(values: &[f64; 36], serializer: S) -> Result<S::Ok, S::Error> {
    let mut tuple = serializer.serialize_tuple(36)?;
    for v in values {
        tuple.serialize_element(v)?;
    }
    tuple.end()
}

/// Deserialize a 6×6 covariance from a fixed array.
pub fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<[f64; 36], D::Error> {
    struct Covariance;
    impl<'de> Visitor<'de> for Covariance {
        type Value = [f64; 36];
        fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
            f.write_str("36 float64 values")
        }
        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<[f64; 36], A::Error> {
            let mut out = [0.0; 36];
            for (i, v) in out.iter_mut().enumerate() {
                *v = seq
                    .next_element()?
                    .ok_or_else(|| A::Error::invalid_length(i, &self))?;
            }
            Ok(out)
        }
    }
    deserializer.deserialize_tuple(36, Covariance)
}
