//! Reading modelDescription.xml (placeholder, being written).
use crate::ModelDescription;

#[derive(Debug, thiserror::Error)]
#[error("line {line}: {message}")]
pub struct ReadError {
    pub line: usize,
    pub message: String,
}

pub fn from_str(_xml: &str) -> Result<ModelDescription, ReadError> {
    Err(ReadError { line: 0, message: "reader not written yet".into() })
}
