//! Validation (placeholder, being written).
use crate::ModelDescription;

#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    pub message: String,
}

pub fn validate(_md: &ModelDescription) -> Vec<Problem> {
    Vec::new()
}
