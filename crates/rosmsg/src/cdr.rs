//! Plain CDR (OMG XCDR version 1), as ROS 2 puts it on the wire and into bags.
//!
//! A payload starts with the 4-byte encapsulation header (`00 01 00 00` = CDR little-endian;
//! `00 00 00 00` = big-endian), then the fields in declaration order. Each primitive is
//! aligned to its own size, counted from the first byte **after** the header. Strings are a
//! `u32` length that includes a trailing NUL, the bytes, then the NUL; sequences are a `u32`
//! element count then the elements; fixed arrays (`float64[36]`) are the elements alone.

use core::fmt;

/// The encapsulation header of a little-endian plain-CDR payload.
pub const CDR_LE: [u8; 4] = [0x00, 0x01, 0x00, 0x00];
/// The encapsulation header of a big-endian plain-CDR payload.
pub const CDR_BE: [u8; 4] = [0x00, 0x00, 0x00, 0x00];
const HEADER_LEN: usize = 4;

/// Why a CDR payload could not be decoded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum DecodeError {
    /// Fewer than 4 bytes: no encapsulation header.
    MissingHeader {
        /// Bytes present.
        len: usize,
    },
    /// The encapsulation is not plain CDR (XCDR2 or parameter lists are not supported).
    UnsupportedEncapsulation {
        /// The first two header bytes.
        found: [u8; 2],
    },
    /// The payload ends inside a field.
    UnexpectedEnd {
        /// The field being read.
        field: &'static str,
        /// Offset into the payload (after the header) where it starts.
        offset: usize,
        /// Bytes it needs.
        needed: usize,
    },
    /// A string without its trailing NUL, or not UTF-8.
    BadString {
        /// The field being read.
        field: &'static str,
        /// What is wrong.
        reason: &'static str,
    },
    /// A sequence claims more elements than the remaining bytes can hold.
    SequenceTooLong {
        /// The field being read.
        field: &'static str,
        /// The element count it claims.
        count: u32,
    },
}

impl fmt::Display for DecodeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DecodeError::MissingHeader { len } => {
                write!(
                    f,
                    "CDR payload of {len} bytes has no 4-byte encapsulation header"
                )
            }
            DecodeError::UnsupportedEncapsulation { found } => write!(
                f,
                "encapsulation {:02x} {:02x} is not plain CDR (expected 00 01 or 00 00)",
                found[0], found[1]
            ),
            DecodeError::UnexpectedEnd {
                field,
                offset,
                needed,
            } => write!(
                f,
                "payload ends in field `{field}` at offset {offset} ({needed} more bytes needed)"
            ),
            DecodeError::BadString { field, reason } => write!(f, "string `{field}`: {reason}"),
            DecodeError::SequenceTooLong { field, count } => write!(
                f,
                "sequence `{field}` claims {count} elements, more than the payload holds"
            ),
        }
    }
}

impl std::error::Error for DecodeError {}

/// Writes one little-endian plain-CDR payload, header included.
#[derive(Debug, Clone)]
pub struct CdrWriter {
    bytes: Vec<u8>,
}

impl Default for CdrWriter {
    fn default() -> Self {
        Self::new()
    }
}

impl CdrWriter {
    /// An empty payload: just the little-endian encapsulation header.
    pub fn new() -> Self {
        let mut bytes = Vec::with_capacity(256);
        bytes.extend_from_slice(&CDR_LE);
        CdrWriter { bytes }
    }

    fn align(&mut self, to: usize) {
        let pos = self.bytes.len() - HEADER_LEN;
        let pad = (to - pos % to) % to;
        self.bytes.resize(self.bytes.len() + pad, 0);
    }

    /// `uint8`, `byte`, `char`, `bool` (as 0/1).
    pub fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }

    /// `uint32`.
    pub fn u32(&mut self, v: u32) {
        self.align(4);
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }

    /// `int32`.
    pub fn i32(&mut self, v: i32) {
        self.align(4);
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }

    /// `float64`.
    pub fn f64(&mut self, v: f64) {
        self.align(8);
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }

    /// `string`: length with the NUL, bytes, NUL.
    pub fn string(&mut self, s: &str) {
        // A ROS string longer than 4 GiB cannot be sent; saturate rather than wrap.
        self.u32(u32::try_from(s.len() + 1).unwrap_or(u32::MAX));
        self.bytes.extend_from_slice(s.as_bytes());
        self.bytes.push(0);
    }

    /// The element count of a sequence that follows.
    pub fn sequence_len(&mut self, len: usize) {
        self.u32(u32::try_from(len).unwrap_or(u32::MAX));
    }

    /// `float64[N]`: the elements, no length.
    pub fn f64_array(&mut self, values: &[f64]) {
        for &v in values {
            self.f64(v);
        }
    }

    /// `float64[]`: count, then the elements.
    pub fn f64_sequence(&mut self, values: &[f64]) {
        self.sequence_len(values.len());
        self.f64_array(values);
    }

    /// The payload, header included.
    pub fn into_bytes(self) -> Vec<u8> {
        self.bytes
    }
}

/// Reads one plain-CDR payload (either byte order), header included.
#[derive(Debug, Clone)]
pub struct CdrReader<'a> {
    payload: &'a [u8],
    pos: usize,
    little_endian: bool,
}

impl<'a> CdrReader<'a> {
    /// Check the encapsulation header and start after it.
    pub fn new(bytes: &'a [u8]) -> Result<Self, DecodeError> {
        if bytes.len() < HEADER_LEN {
            return Err(DecodeError::MissingHeader { len: bytes.len() });
        }
        let little_endian = match [bytes[0], bytes[1]] {
            [0x00, 0x01] => true,
            [0x00, 0x00] => false,
            found => return Err(DecodeError::UnsupportedEncapsulation { found }),
        };
        Ok(CdrReader {
            payload: &bytes[HEADER_LEN..],
            pos: 0,
            little_endian,
        })
    }

    /// Bytes not read yet.
    pub fn remaining(&self) -> usize {
        self.payload.len() - self.pos
    }

    fn take<const N: usize>(
        &mut self,
        field: &'static str,
        align: usize,
    ) -> Result<[u8; N], DecodeError> {
        let start = self.pos + (align - self.pos % align) % align;
        let end = start + N;
        if end > self.payload.len() {
            return Err(DecodeError::UnexpectedEnd {
                field,
                offset: start,
                needed: end - self.payload.len(),
            });
        }
        let mut out = [0u8; N];
        out.copy_from_slice(&self.payload[start..end]);
        self.pos = end;
        if !self.little_endian {
            out.reverse();
        }
        Ok(out)
    }

    /// `uint8`.
    pub fn u8(&mut self, field: &'static str) -> Result<u8, DecodeError> {
        Ok(self.take::<1>(field, 1)?[0])
    }

    /// `uint32`.
    pub fn u32(&mut self, field: &'static str) -> Result<u32, DecodeError> {
        Ok(u32::from_le_bytes(self.take::<4>(field, 4)?))
    }

    /// `int32`.
    pub fn i32(&mut self, field: &'static str) -> Result<i32, DecodeError> {
        Ok(i32::from_le_bytes(self.take::<4>(field, 4)?))
    }

    /// `float64`.
    pub fn f64(&mut self, field: &'static str) -> Result<f64, DecodeError> {
        Ok(f64::from_le_bytes(self.take::<8>(field, 8)?))
    }

    /// `string`. A zero length (sent by some writers for "") reads as "".
    pub fn string(&mut self, field: &'static str) -> Result<String, DecodeError> {
        let len = self.u32(field)? as usize;
        if len == 0 {
            return Ok(String::new());
        }
        if len > self.remaining() {
            return Err(DecodeError::UnexpectedEnd {
                field,
                offset: self.pos,
                needed: len - self.remaining(),
            });
        }
        let raw = &self.payload[self.pos..self.pos + len];
        self.pos += len;
        let (text, nul) = raw.split_at(len - 1);
        if nul != [0] {
            return Err(DecodeError::BadString {
                field,
                reason: "no trailing NUL",
            });
        }
        String::from_utf8(text.to_vec()).map_err(|_| DecodeError::BadString {
            field,
            reason: "not UTF-8",
        })
    }

    /// The element count of a sequence of elements of at least `min_element_size` bytes,
    /// checked against the bytes left so that a corrupt count cannot make us allocate.
    pub fn sequence_len(
        &mut self,
        field: &'static str,
        min_element_size: usize,
    ) -> Result<usize, DecodeError> {
        let count = self.u32(field)?;
        if (count as usize).saturating_mul(min_element_size.max(1)) > self.remaining() {
            return Err(DecodeError::SequenceTooLong { field, count });
        }
        Ok(count as usize)
    }

    /// `float64[N]`.
    pub fn f64_array<const N: usize>(
        &mut self,
        field: &'static str,
    ) -> Result<[f64; N], DecodeError> {
        let mut out = [0.0; N];
        for v in &mut out {
            *v = self.f64(field)?;
        }
        Ok(out)
    }

    /// `float64[]`.
    pub fn f64_sequence(&mut self, field: &'static str) -> Result<Vec<f64>, DecodeError> {
        let n = self.sequence_len(field, 8)?;
        (0..n).map(|_| self.f64(field)).collect()
    }
}
