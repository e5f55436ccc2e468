//! FMU states (fmi2GetFMUstate and friends): one byte format for in-memory states and serialized
//! ones, so serialization is a copy.
//!
//! Layout: `b"ACTSFMUS"`, format version (u8), GUID length (u32 LE) and bytes, mode (u8), start time,
//! stop-time flag (u8) and value, time, terminated (u8), last successful time (f64 LE each), dirty (u8),
//! then the model's own bytes.

use crate::instance::Clock;
use crate::state::Mode;

const TAG: &[u8; 8] = b"ACTSFMUS";
const VERSION: u8 = 1;

/// An fmi2FMUstate handed to the importer: a box with a marker, so foreign pointers are refused.
pub struct SavedState {
    pub(crate) magic: u64,
    pub(crate) bytes: Vec<u8>,
}

pub(crate) const STATE_MAGIC: u64 = 0x5341_5645_4453_5431; // "SAVEDST1"

pub(crate) fn write_header(out: &mut Vec<u8>, guid: &str, clock: &Clock, dirty: bool) {
    out.extend_from_slice(TAG);
    out.push(VERSION);
    out.extend_from_slice(&u32::try_from(guid.len()).unwrap_or(0).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.push(clock.mode.to_byte());
    out.extend_from_slice(&clock.start_time.to_le_bytes());
    out.push(u8::from(clock.stop_time.is_some()));
    out.extend_from_slice(&clock.stop_time.unwrap_or(0.0).to_le_bytes());
    out.extend_from_slice(&clock.time.to_le_bytes());
    out.push(u8::from(clock.terminated));
    out.extend_from_slice(&clock.last_successful_time.to_le_bytes());
    out.push(u8::from(dirty));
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

    fn u8(&mut self) -> Result<u8, String> {
        self.take(1)?
            .first()
            .copied()
            .ok_or_else(|| "the FMU state is truncated".into())
    }

    fn f64(&mut self) -> Result<f64, String> {
        let b: [u8; 8] = self
            .take(8)?
            .try_into()
            .map_err(|_| "bad f64".to_string())?;
        Ok(f64::from_le_bytes(b))
    }

    fn u32(&mut self) -> Result<u32, String> {
        let b: [u8; 4] = self
            .take(4)?
            .try_into()
            .map_err(|_| "bad u32".to_string())?;
        Ok(u32::from_le_bytes(b))
    }
}

/// Checks tag, version and GUID; returns the clock, the dirty flag and the model's bytes.
pub(crate) fn read_header<'a>(
    bytes: &'a [u8],
    guid: &str,
) -> Result<(Clock, bool, &'a [u8]), String> {
    let mut c = Cursor(bytes);
    if c.take(TAG.len())? != TAG {
        return Err("not an FMU state of this export layer".into());
    }
    let version = c.u8()?;
    if version != VERSION {
        return Err(format!(
            "FMU state format {version} is not supported (expected {VERSION})"
        ));
    }
    let n = usize::try_from(c.u32()?).map_err(|e| e.to_string())?;
    if c.take(n)? != guid.as_bytes() {
        return Err("the FMU state belongs to an FMU with another GUID".into());
    }
    let mode = Mode::from_byte(c.u8()?).ok_or("bad mode in the FMU state")?;
    let start_time = c.f64()?;
    let has_stop = c.u8()? != 0;
    let stop = c.f64()?;
    let time = c.f64()?;
    let terminated = c.u8()? != 0;
    let last_successful_time = c.f64()?;
    let dirty = c.u8()? != 0;
    let clock = Clock {
        mode,
        start_time,
        stop_time: has_stop.then_some(stop),
        time,
        terminated,
        last_successful_time,
    };
    Ok((clock, dirty, c.0))
}
