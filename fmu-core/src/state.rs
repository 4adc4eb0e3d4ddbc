//! Versioned serialisation of an FMU state.
//!
//! Layout (all integers little-endian):
//!
//! | bytes | field |
//! |---|---|
//! | 8 | magic `b"HXFMUST\0"` |
//! | 2 | format version of this layout ([`FORMAT_VERSION`]) |
//! | 2 | the model's own state version ([`ModelInfo::state_version`](crate::ModelInfo)) |
//! | 8 | first 8 bytes of SHA-256 of the model's GUID |
//! | 8 | payload length `n` |
//! | n | payload: the whole instance state (machine state, time, every variable value, the model struct with its integrator and adaptive states), `postcard`-encoded |
//! | 8 | first 8 bytes of SHA-256 of the payload |
//!
//! Truncated, corrupted or foreign bytes are rejected with a message, never a crash: the reader
//! checks every length before it reads, and the payload checksum catches flipped bits that
//! would otherwise decode into wrong but plausible numbers.

use serde::{de::DeserializeOwned, Serialize};
use sha2::{Digest, Sha256};

/// First bytes of every serialised FMU state.
pub const MAGIC: &[u8; 8] = b"HXFMUST\0";
/// Version of the serialised state's header layout.
pub const FORMAT_VERSION: u16 = 1;
const HEADER: usize = 8 + 2 + 2 + 8 + 8;
const TRAILER: usize = 8;

fn hash8(bytes: &[u8]) -> [u8; 8] {
    let h = Sha256::digest(bytes);
    let mut out = [0u8; 8];
    out.copy_from_slice(&h[..8]);
    out
}

/// Encodes `value` for the model with the given GUID and state version.
pub fn encode<T: Serialize>(value: &T, guid: &str, state_version: u16) -> Result<Vec<u8>, String> {
    let payload =
        postcard::to_allocvec(value).map_err(|e| format!("cannot encode the state: {e}"))?;
    let mut out = Vec::with_capacity(HEADER + payload.len() + TRAILER);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&state_version.to_le_bytes());
    out.extend_from_slice(&hash8(guid.as_bytes()));
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    out.extend_from_slice(&hash8(&payload));
    Ok(out)
}

/// Decodes bytes written by [`encode`] for the same model (GUID) and state version.
pub fn decode<T: DeserializeOwned>(
    bytes: &[u8],
    guid: &str,
    state_version: u16,
) -> Result<T, String> {
    if bytes.len() < HEADER + TRAILER {
        return Err(format!(
            "the serialized state has {} bytes, fewer than the {} of an empty state",
            bytes.len(),
            HEADER + TRAILER
        ));
    }
    if &bytes[..8] != MAGIC {
        return Err("the serialized state does not start with this layer's magic bytes".into());
    }
    let u16_at = |i: usize| u16::from_le_bytes([bytes[i], bytes[i + 1]]);
    let format = u16_at(8);
    if format != FORMAT_VERSION {
        return Err(format!(
            "the serialized state has format version {format}; this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let version = u16_at(10);
    if version != state_version {
        return Err(format!(
            "the serialized state has model state version {version}; this FMU reads version {state_version}"
        ));
    }
    if bytes[12..20] != hash8(guid.as_bytes()) {
        return Err("the serialized state belongs to another model (GUID hash differs)".into());
    }
    let mut len8 = [0u8; 8];
    len8.copy_from_slice(&bytes[20..28]);
    let len = u64::from_le_bytes(len8);
    let available = (bytes.len() - HEADER - TRAILER) as u64;
    if len != available {
        return Err(format!(
            "the serialized state announces {len} payload bytes but holds {available} (truncated or padded)"
        ));
    }
    let payload = &bytes[HEADER..HEADER + len as usize];
    if bytes[HEADER + len as usize..] != hash8(payload) {
        return Err("the serialized state is corrupted (payload checksum differs)".into());
    }
    postcard::from_bytes(payload)
        .map_err(|e| format!("the serialized state cannot be decoded: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: &str = "{01234567-89ab-cdef-0123-456789abcdef}";

    #[test]
    fn round_trip_is_exact() {
        let v = (
            vec![1.0f64, -0.0, f64::MIN_POSITIVE / 3.0, 1e300],
            String::from("x"),
            7u32,
        );
        let b = encode(&v, G, 3).unwrap();
        let back: (Vec<f64>, String, u32) = decode(&b, G, 3).unwrap();
        assert_eq!(
            v.0.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            back.0.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
        assert_eq!((v.1, v.2), (back.1, back.2));
    }

    #[test]
    fn every_truncation_and_every_flipped_byte_is_rejected() {
        let b = encode(&vec![1.5f64; 16], G, 1).unwrap();
        for n in 0..b.len() {
            assert!(
                decode::<Vec<f64>>(&b[..n], G, 1).is_err(),
                "truncated to {n}"
            );
        }
        for i in 0..b.len() {
            let mut c = b.clone();
            c[i] ^= 0x10;
            assert!(decode::<Vec<f64>>(&c, G, 1).is_err(), "flipped byte {i}");
        }
    }

    #[test]
    fn foreign_states_are_rejected() {
        let b = encode(&1u8, G, 1).unwrap();
        assert!(decode::<u8>(&b, "{other}", 1)
            .unwrap_err()
            .contains("another model"));
        assert!(decode::<u8>(&b, G, 2)
            .unwrap_err()
            .contains("state version"));
        assert!(decode::<u8>(b"not a state at all, really not", G, 1).is_err());
    }
}
