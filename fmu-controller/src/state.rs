//! FMU states (fmi2GetFMUstate / fmi2SetFMUstate, canSerializeFMUstate) of the composite FMUs.
//!
//! Each stateful block returns what it carries from one sample to the next as a plain serde struct
//! (`state()`) and takes it back (`set_state()`, which checks the sizes before it changes anything).
//! The FMU packs its struct as: a 16-byte tag, bincode 1.3 of the struct (f64 as their 8 IEEE-754
//! bytes, so a restore is exact to the bit), then a 64-bit checksum (FNV-1a on words) of everything
//! before it, so a truncated or corrupted buffer is refused before a single field is read.

use serde::de::DeserializeOwned;
use serde::Serialize;

/// FNV-1a, 64 bit, over little-endian 8-byte words (a state is mostly f64) with a rotation to mix
/// high bits down, seeded with the length: not cryptographic, but a changed word or a cut always
/// changes it (xor, multiplication by an odd number and rotation are bijections), at a word per
/// step instead of a byte.
fn checksum(bytes: &[u8]) -> u64 {
    const PRIME: u64 = 0x0000_0100_0000_01b3;
    let mix = |h: u64, w: u64| (h ^ w).wrapping_mul(PRIME).rotate_left(29);
    let chunks = bytes.chunks_exact(8);
    let mut tail = [0u8; 8];
    tail.iter_mut()
        .zip(chunks.remainder())
        .for_each(|(d, s)| *d = *s);
    let seed = 0xcbf2_9ce4_8422_2325 ^ bytes.len() as u64;
    let h = chunks.fold(seed, |h, c| {
        mix(
            h,
            u64::from_le_bytes(<[u8; 8]>::try_from(c).unwrap_or_default()),
        )
    });
    mix(h, u64::from_le_bytes(tail))
}

/// Appends `tag`, the bincode of `value` and the checksum to `out` (which may hold a header).
pub fn encode<T: Serialize>(tag: &[u8; 16], value: &T, out: &mut Vec<u8>) -> Result<(), String> {
    let start = out.len();
    out.extend_from_slice(tag);
    bincode::serialize_into(&mut *out, value).map_err(|e| format!("saving the state: {e}"))?;
    let sum = checksum(out.get(start..).unwrap_or_default());
    out.extend_from_slice(&sum.to_le_bytes());
    Ok(())
}

/// Reads a buffer written by [`encode`] with the same `tag`; refuses a foreign, truncated,
/// corrupted or over-long one.
pub fn decode<T: DeserializeOwned>(tag: &[u8; 16], bytes: &[u8]) -> Result<T, String> {
    let name = String::from_utf8_lossy(tag.split(|b| *b == 0).next().unwrap_or_default());
    let (body, sum) = bytes
        .split_last_chunk::<8>()
        .filter(|(body, _)| body.starts_with(tag))
        .ok_or_else(|| format!("not a {name} state ({} bytes)", bytes.len()))?;
    if checksum(body) != u64::from_le_bytes(*sum) {
        return Err(format!(
            "{name} state of {} bytes is corrupt or truncated (checksum mismatch)",
            bytes.len()
        ));
    }
    let mut rest = body.get(tag.len()..).unwrap_or_default();
    let value = bincode::deserialize_from(&mut rest).map_err(|e| format!("{name} state: {e}"))?;
    if !rest.is_empty() {
        return Err(format!("{name} state: {} bytes left over", rest.len()));
    }
    Ok(value)
}

/// `Err` naming `what` unless a saved vector has the length of the running block's.
pub fn check_len(what: &str, saved: usize, expected: usize) -> Result<(), String> {
    if saved == expected {
        Ok(())
    } else {
        Err(format!(
            "saved state: {what} has {saved} entries, this instance {expected}"
        ))
    }
}
