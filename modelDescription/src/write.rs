//! Writing modelDescription.xml (placeholder, being written).
use crate::ModelDescription;

pub fn to_string(md: &ModelDescription) -> String {
    format!("{md:?}")
}
