//! What this crate's tests share (the benches include the files they need by path):
//!
//! - [`random`]: seeded generators and random cable formations;
//! - [`measured`]: a measured system that follows the shared controller's references;
//! - here: the FMUs through the export layer's FMI functions ([`fmi_export::harness::Harness`]):
//!   steps that must complete, FMU states kept as an importer keeps them (serialized bytes), and
//!   damaged copies of them that only the model can refuse.
#![allow(dead_code)]

pub mod blocks;
pub mod measured;
pub mod random;

use fmi_export::ffi::Fmi2Status;
use fmi_export::harness::{Harness, Step};
use fmi_export::Model;

/// fmi2DoStep from `t` over `dt` (s), which must complete.
pub fn step<M: Model>(h: &mut Harness<M>, t: f64, dt: f64) {
    assert_eq!(h.do_step(t, dt).unwrap(), Step::Completed);
}

/// fmi2GetFMUstate, fmi2SerializeFMUstate, fmi2FreeFMUstate: the bytes an importer stores.
pub fn serialized_state<M: Model>(h: &mut Harness<M>) -> Vec<u8> {
    let state = h.get_state().unwrap();
    let bytes = h.serialize_state(&state).unwrap();
    h.free_state(state).unwrap();
    bytes
}

/// fmi2DeSerializeFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate; `Err` is what the layer logged.
pub fn restore<M: Model>(h: &mut Harness<M>, bytes: &[u8]) -> Result<(), String> {
    let state = h.deserialize_state(bytes)?;
    let restored = h.set_state(&state);
    h.free_state(state)?;
    restored
}

/// Restoring `bytes` (`what`) into `h` fails with fmi2Error, every message it logged with that
/// status (not fmi2Fatal: the instance lives on); returns what the layer said.
pub fn refused<M: Model>(h: &mut Harness<M>, bytes: &[u8], what: &str) -> String {
    let from = h.log().len();
    let said = match restore(h, bytes) {
        Ok(()) => panic!("the {what} state was accepted"),
        Err(said) => said,
    };
    let logged = h.log().split_off(from);
    assert!(!logged.is_empty(), "the {what} state was refused silently");
    for m in &logged {
        assert_eq!(m.status, Fmi2Status::Error as i32, "{what}: {m:?}");
    }
    said
}

/// `good` with its model part edited by `edit`, framed again with a valid checksum: a state the
/// layer accepts, so that only the model can refuse what it holds.
pub fn reframed(good: &[u8], edit: impl FnOnce(&mut Vec<u8>)) -> Vec<u8> {
    let mut body = good[..good.len() - 8].to_vec();
    edit(&mut body);
    let sum = fmi_export::fmu_state::checksum(&body);
    body.extend_from_slice(&sum.to_le_bytes());
    body
}
