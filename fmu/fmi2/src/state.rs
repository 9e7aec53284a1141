//! The serialized FMU state: everything an instance is (FMI mode, times, every variable value
//! and the model's own state), versioned and checksummed so that a truncated or corrupted
//! buffer is refused with a message instead of being half-applied.
//!
//! Layout: `MAGIC` (8 bytes) · bincode(`SavedInstance`) · CRC-32 of all preceding bytes (LE).

use serde::{de::DeserializeOwned, Deserialize, Serialize};

const MAGIC: &[u8; 8] = b"FMI2STAT";
/// Bumped whenever `SavedInstance` or a model's saved state changes shape.
pub const FORMAT_VERSION: u32 = 1;
/// Refuse absurd sizes before allocating (corrupted length fields).
const MAX_STATE_BYTES: u64 = 1 << 30;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SavedInstance {
    pub format_version: u32,
    pub guid: String,
    pub mode: u8,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub values: Vec<f64>,
    pub model: Vec<u8>,
}

pub fn encode_instance(saved: &SavedInstance) -> Vec<u8> {
    let mut out = MAGIC.to_vec();
    bincode::serialize_into(&mut out, saved).expect("serializing to memory cannot fail");
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

pub fn decode_instance(bytes: &[u8], guid: &str) -> Result<SavedInstance, String> {
    if bytes.len() < MAGIC.len() + 4 {
        return Err(format!(
            "serialized FMU state is {} bytes: too short (truncated?)",
            bytes.len()
        ));
    }
    if &bytes[..MAGIC.len()] != MAGIC {
        return Err("serialized FMU state does not start with the FMI2STAT marker: not a state of this FMU".into());
    }
    let (body, crc) = bytes.split_at(bytes.len() - 4);
    let crc = u32::from_le_bytes(crc.try_into().expect("4 bytes"));
    if crc32fast::hash(body) != crc {
        return Err(format!(
            "serialized FMU state ({} bytes) fails its checksum: truncated or corrupted",
            bytes.len()
        ));
    }
    let saved: SavedInstance =
        decode(&body[MAGIC.len()..]).map_err(|e| format!("serialized FMU state is malformed: {e}"))?;
    if saved.format_version != FORMAT_VERSION {
        return Err(format!(
            "serialized FMU state has format version {}, this FMU reads version {FORMAT_VERSION}",
            saved.format_version
        ));
    }
    if saved.guid != guid {
        return Err(format!(
            "serialized FMU state belongs to GUID {}, this FMU is {guid}",
            saved.guid
        ));
    }
    Ok(saved)
}

/// Encode a model's own state (any serde type) for [`crate::Model::save`].
pub fn encode<T: Serialize>(value: &T) -> Vec<u8> {
    bincode::serialize(value).expect("serializing to memory cannot fail")
}

/// Decode a model's own state for [`crate::Model::restore`]; refuses trailing bytes.
pub fn decode<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, String> {
    use bincode::Options;
    bincode::options()
        .with_fixint_encoding()
        .with_limit(MAX_STATE_BYTES)
        .reject_trailing_bytes()
        .deserialize(bytes)
        .map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> SavedInstance {
        SavedInstance {
            format_version: FORMAT_VERSION,
            guid: "{g}".into(),
            mode: 2,
            time: 5.0,
            start_time: 0.0,
            stop_time: Some(10.0),
            values: vec![1.0, f64::MIN_POSITIVE, -0.0],
            model: vec![1, 2, 3],
        }
    }

    #[test]
    fn round_trip_is_bit_exact() {
        let bytes = encode_instance(&sample());
        let back = decode_instance(&bytes, "{g}").unwrap();
        assert_eq!(back, sample());
        assert_eq!(back.values[2].to_bits(), (-0.0f64).to_bits());
    }

    #[test]
    fn every_truncation_and_every_flipped_byte_is_refused() {
        let bytes = encode_instance(&sample());
        for n in 0..bytes.len() {
            assert!(decode_instance(&bytes[..n], "{g}").is_err(), "truncated to {n}");
        }
        for i in 0..bytes.len() {
            let mut b = bytes.clone();
            b[i] ^= 0x40;
            assert!(decode_instance(&b, "{g}").is_err(), "byte {i} flipped");
        }
    }

    #[test]
    fn other_guid_is_refused() {
        let bytes = encode_instance(&sample());
        assert!(decode_instance(&bytes, "{other}").unwrap_err().contains("GUID"));
    }
}
