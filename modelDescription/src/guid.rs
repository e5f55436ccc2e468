//! The GUID as a hash of the interface.
//!
//! The GUID is the SHA-256 of the description as written with an empty `guid` and no
//! `generationDateAndTime`, formatted as `{8-4-4-4-12}` hex digits. It therefore changes whenever
//! variables, types, units or capabilities change, and never between two builds of the same code.

use sha2::{Digest, Sha256};

use crate::ModelDescription;

/// The interface hash of `md`, ignoring its current `guid` and `generation_date_and_time`.
pub fn interface_guid(md: &ModelDescription) -> String {
    let mut m = md.clone();
    m.guid.clear();
    m.generation_date_and_time = None;
    let digest = Sha256::digest(crate::write::to_string(&m).as_bytes());
    let hex: String = digest.iter().take(16).map(|b| format!("{b:02x}")).collect();
    let part = |a: usize, b: usize| hex.get(a..b).unwrap_or_default().to_string();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        part(0, 8),
        part(8, 12),
        part(12, 16),
        part(16, 20),
        part(20, 32)
    )
}
