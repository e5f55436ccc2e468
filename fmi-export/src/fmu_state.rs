//! FMU states (fmi2GetFMUstate and friends): one byte format for every FMU of this project, for
//! in-memory states and serialized ones alike, so serialization is a copy.
//!
//! A model writes its state as serde values ([`StateWriter::put`], bincode 1.3: f64 as their 8
//! IEEE-754 bytes, so a restore is exact to the bit) and reads them back ([`StateReader::get`]); this
//! module frames them:
//!
//! | bytes | what |
//! |---|---|
//! | 8 | tag `b"ACTSFMUS"` |
//! | 1 | format version of this frame ([`VERSION`]) |
//! | 4 + n | build identity (u32 LE length, UTF-8): model name, version, state format, layout size |
//! | 4 + n | the FMU's GUID |
//! | 38 | the layer's clock and flags ([`Frame`]) |
//! | ... | the model's serde values |
//! | 8 | checksum of everything before it |
//!
//! A buffer that is truncated, corrupted, from another model, another interface (GUID) or another
//! build is refused with a message saying which, before any field reaches the model.

use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::state::{Clock, Mode};

const TAG: &[u8; 8] = b"ACTSFMUS";
/// Version of the frame above; bump it when the frame changes.
pub const VERSION: u8 = 2;
const CHECKSUM_LEN: usize = 8;

/// An fmi2FMUstate handed to the importer: a box with a marker, so foreign pointers are refused.
pub struct SavedState {
    pub(crate) magic: u64,
    pub(crate) bytes: Vec<u8>,
}

pub(crate) const STATE_MAGIC: u64 = 0x5341_5645_4453_5431; // "SAVEDST1"

/// What the export layer itself keeps in a state besides the model's values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Frame {
    pub clock: Clock,
    /// Outputs are stale (inputs or parameters set since they were computed).
    pub dirty: bool,
    /// A fixed parameter changed since the model was last rebuilt.
    pub rebuild_pending: bool,
    /// A tunable parameter changed since the model last took it in.
    pub retune_pending: bool,
}

/// Where a model writes its state: serde values, one after the other.
pub struct StateWriter<'a> {
    out: &'a mut Vec<u8>,
}

impl<'a> StateWriter<'a> {
    /// A writer appending the model's values to `out`, without a frame.
    pub(crate) fn unframed(out: &'a mut Vec<u8>) -> Self {
        StateWriter { out }
    }

    /// Appends `value` (bincode). Allocation-free once the buffer has grown to a state's size.
    pub fn put<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), String> {
        bincode::serialize_into(&mut *self.out, value).map_err(|e| format!("saving the state: {e}"))
    }
}

/// Where a model reads its state back, in the order it wrote it.
pub struct StateReader<'a> {
    rest: &'a [u8],
}

impl<'a> StateReader<'a> {
    /// A reader of values written by [`StateWriter::unframed`].
    pub(crate) fn unframed(rest: &'a [u8]) -> Self {
        StateReader { rest }
    }

    /// Reads the next value written by [`StateWriter::put`]. A length in the bytes larger than
    /// what is left is refused before anything is allocated (the fuzzer's find: bincode sized a
    /// string's buffer from its length prefix, and a state claiming 4 EiB aborted the importer).
    pub fn get<T: DeserializeOwned>(&mut self) -> Result<T, String> {
        use bincode::Options;
        // The format of `bincode::serialize_into` (fixed-width integers), bounded by the input.
        bincode::DefaultOptions::new()
            .with_fixint_encoding()
            .allow_trailing_bytes()
            .with_limit(self.rest.len() as u64)
            .deserialize_from(&mut self.rest)
            .map_err(|e| format!("restoring the state: {e}"))
    }

    /// `Err` unless every byte was read (a longer state belongs to another layout). A model calls
    /// it after reading its last value and before changing anything; the layer calls it again after.
    pub fn at_end(&self) -> Result<(), String> {
        if self.rest.is_empty() {
            Ok(())
        } else {
            Err(format!(
                "the FMU state has {} bytes the model did not read",
                self.rest.len()
            ))
        }
    }

    /// As [`StateReader::at_end`], consuming the reader.
    pub fn finish(self) -> Result<(), String> {
        self.at_end()
    }
}

/// FNV-1a, 64 bit, over little-endian 8-byte words (a state is mostly f64) with a rotation to mix
/// high bits down, seeded with the length: not cryptographic, but a changed word or a cut always
/// changes it (xor, multiplication by an odd number and rotation are bijections), at a word per
/// step instead of a byte.
pub fn checksum(bytes: &[u8]) -> u64 {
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

fn put_str(out: &mut Vec<u8>, s: &str) {
    out.extend_from_slice(&u32::try_from(s.len()).unwrap_or(u32::MAX).to_le_bytes());
    out.extend_from_slice(s.as_bytes());
}

/// Replaces `out` with a framed state: header, whatever `model` writes, checksum. Reuses `out`'s
/// capacity, so saving into a state saved before allocates nothing.
pub(crate) fn write(
    out: &mut Vec<u8>,
    identity: &str,
    guid: &str,
    frame: &Frame,
    model: impl FnOnce(&mut StateWriter<'_>) -> Result<(), String>,
) -> Result<(), String> {
    out.clear();
    out.extend_from_slice(TAG);
    out.push(VERSION);
    put_str(out, identity);
    put_str(out, guid);
    let c = &frame.clock;
    out.push(c.mode.to_byte());
    out.extend_from_slice(&c.start_time.to_le_bytes());
    out.push(u8::from(c.stop_time.is_some()));
    out.extend_from_slice(&c.stop_time.unwrap_or(0.0).to_le_bytes());
    out.extend_from_slice(&c.time.to_le_bytes());
    out.push(u8::from(c.terminated));
    out.extend_from_slice(&c.last_successful_time.to_le_bytes());
    out.push(u8::from(frame.dirty));
    out.push(u8::from(frame.rebuild_pending));
    out.push(u8::from(frame.retune_pending));
    model(&mut StateWriter { out: &mut *out })?;
    let sum = checksum(out);
    out.extend_from_slice(&sum.to_le_bytes());
    Ok(())
}

struct Cursor<'a>(&'a [u8]);

impl<'a> Cursor<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if self.0.len() < n {
            return Err("the FMU state is truncated".into());
        }
        let (head, tail) = self.0.split_at(n);
        self.0 = tail;
        Ok(head)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        self.take(N)?
            .try_into()
            .map_err(|_| "the FMU state is truncated".to_string())
    }

    fn u8(&mut self) -> Result<u8, String> {
        Ok(u8::from_le_bytes(self.array()?))
    }

    fn flag(&mut self) -> Result<bool, String> {
        Ok(self.u8()? != 0)
    }

    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array()?))
    }

    fn str(&mut self) -> Result<&'a [u8], String> {
        let n = usize::try_from(u32::from_le_bytes(self.array()?)).map_err(|e| e.to_string())?;
        self.take(n)
    }
}

/// Checks a framed state against this instance's identity and GUID; returns the layer's frame and
/// a reader over the model's values.
pub(crate) fn read<'a>(
    bytes: &'a [u8],
    identity: &str,
    guid: &str,
) -> Result<(Frame, StateReader<'a>), String> {
    if !bytes.starts_with(TAG) {
        return Err(format!(
            "not an FMU state of this export layer ({} bytes without its tag)",
            bytes.len()
        ));
    }
    let (body, sum) = bytes
        .split_last_chunk::<CHECKSUM_LEN>()
        .ok_or("the FMU state is truncated")?;
    if checksum(body) != u64::from_le_bytes(*sum) {
        return Err(format!(
            "the FMU state of {} bytes is corrupt or truncated (checksum mismatch)",
            bytes.len()
        ));
    }
    let mut c = Cursor(body.get(TAG.len()..).unwrap_or_default());
    let version = c.u8()?;
    if version != VERSION {
        return Err(format!(
            "FMU state format {version} is not supported (expected {VERSION})"
        ));
    }
    let saved_identity = c.str()?;
    if saved_identity != identity.as_bytes() {
        return Err(format!(
            "the FMU state comes from another build or model ('{}'; this is '{identity}')",
            String::from_utf8_lossy(saved_identity)
        ));
    }
    if c.str()? != guid.as_bytes() {
        return Err("the FMU state belongs to an FMU with another GUID".into());
    }
    let mode = Mode::from_byte(c.u8()?).ok_or("bad mode in the FMU state")?;
    let start_time = c.f64()?;
    let has_stop = c.flag()?;
    let stop = c.f64()?;
    let clock = Clock {
        mode,
        start_time,
        stop_time: has_stop.then_some(stop),
        time: c.f64()?,
        terminated: c.flag()?,
        last_successful_time: c.f64()?,
    };
    let frame = Frame {
        clock,
        dirty: c.flag()?,
        rebuild_pending: c.flag()?,
        retune_pending: c.flag()?,
    };
    Ok((frame, StateReader { rest: c.0 }))
}

/// The build identity written into every state of model `M`: a state from another model, another
/// version of it, another state format or another memory layout of the model is refused.
pub(crate) fn identity<M: crate::Model>() -> String {
    let info = M::info();
    format!(
        "{} {} state {} size {}",
        info.model_name,
        info.provenance.version,
        M::STATE_FORMAT,
        std::mem::size_of::<M>()
    )
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// Before the limit, this aborted the process (an allocation of 2^62 bytes).
    #[test]
    fn a_length_beyond_the_bytes_is_refused_before_allocating() {
        let mut bytes = (1u64 << 62).to_le_bytes().to_vec();
        bytes.extend_from_slice(b"short");
        let mut r = StateReader { rest: &bytes };
        let e = r.get::<String>().unwrap_err();
        assert!(e.contains("restoring the state"), "{e}");
        let mut r = StateReader { rest: &bytes };
        assert!(r.get::<Vec<f64>>().is_err());
    }

    #[test]
    fn values_read_back_as_written() {
        let mut out = Vec::new();
        let mut w = StateWriter { out: &mut out };
        w.put(&(String::from("world"), vec![1.5f64, -0.0], [7u8; 3]))
            .unwrap();
        let mut r = StateReader { rest: &out };
        let v: (String, Vec<f64>, [u8; 3]) = r.get().unwrap();
        assert_eq!(v, (String::from("world"), vec![1.5, -0.0], [7; 3]));
        r.finish().unwrap();
    }
}
