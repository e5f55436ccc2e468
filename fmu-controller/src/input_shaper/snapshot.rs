//! A plain byte encoding of a state: a fixed magic, then every field as little-endian bytes in the
//! order one `visit` function walks them. Saving and loading share that function, so the two orders
//! cannot drift apart.

/// Walks the fields of a state; [`Saver`] reads them, [`Loader`] overwrites them.
pub(crate) trait Visitor {
    fn real(&mut self, x: &mut f64);
    fn count(&mut self, x: &mut u64);
}

const MAGIC: &[u8; 16] = b"InputShaper\0st01";

/// Appends each visited field to `out`.
pub(crate) struct Saver<'a> {
    out: &'a mut Vec<u8>,
}

impl<'a> Saver<'a> {
    pub(crate) fn new(out: &'a mut Vec<u8>) -> Self {
        out.extend_from_slice(MAGIC);
        Saver { out }
    }
}

impl Visitor for Saver<'_> {
    fn real(&mut self, x: &mut f64) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }
    fn count(&mut self, x: &mut u64) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }
}

/// Overwrites each visited field from `bytes`; [`Loader::finish`] reports a short, long or foreign
/// buffer.
pub(crate) struct Loader<'a> {
    bytes: &'a [u8],
    pos: usize,
    short: bool,
}

impl<'a> Loader<'a> {
    pub(crate) fn new(bytes: &'a [u8]) -> Result<Self, String> {
        if bytes.get(..MAGIC.len()) != Some(MAGIC.as_slice()) {
            return Err("not an InputShaper state (bad magic)".into());
        }
        Ok(Loader {
            bytes,
            pos: MAGIC.len(),
            short: false,
        })
    }

    fn take8(&mut self) -> [u8; 8] {
        let chunk = self
            .pos
            .checked_add(8)
            .and_then(|end| self.bytes.get(self.pos..end))
            .and_then(|s| <[u8; 8]>::try_from(s).ok());
        match chunk {
            Some(c) => {
                self.pos += 8;
                c
            }
            None => {
                self.short = true;
                [0; 8]
            }
        }
    }

    pub(crate) fn finish(self) -> Result<(), String> {
        if self.short {
            Err(format!(
                "InputShaper state too short ({} bytes)",
                self.bytes.len()
            ))
        } else if self.pos != self.bytes.len() {
            Err(format!(
                "InputShaper state has {} bytes, expected {}",
                self.bytes.len(),
                self.pos
            ))
        } else {
            Ok(())
        }
    }
}

impl Visitor for Loader<'_> {
    fn real(&mut self, x: &mut f64) {
        *x = f64::from_le_bytes(self.take8());
    }
    fn count(&mut self, x: &mut u64) {
        *x = u64::from_le_bytes(self.take8());
    }
}

/// Visits the components of a vector.
pub(crate) fn vector3(v: &mut dyn Visitor, x: &mut nalgebra::Vector3<f64>) {
    for c in x.iter_mut() {
        v.real(c);
    }
}
