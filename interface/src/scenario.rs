//! The obstacle scenario shared by the controller (obstacle avoidance, Eq. 27-28) and the plant
//! (collision geometry): a JSON document, all lengths in m, angles in rad, coordinates in F_W.
//!
//! ```json
//! { "description": "two walls",
//!   "start": { "position": [0.0, 0.0, 2.0], "yaw": 0.0 },
//!   "obstacles": [
//!     { "type": "box", "centre": [0, 2, 1], "half_extents": [3, 0.2, 1], "yaw": 0.0 },
//!     { "type": "cylinder", "centre": [2, 0, 1.5], "radius": 0.3, "height": 3.0 },
//!     { "type": "sphere", "centre": [0, 0, 5], "radius": 0.5 } ] }
//! ```
//! A box's yaw rotates it about the vertical axis through its centre; a cylinder is vertical with
//! its centre at mid-height. Unknown fields are errors, so that typos are not silently ignored.

use serde::{Deserialize, Serialize};

/// The default scenario: the paper's translation task (Section 5.1.1), a narrow passage.
pub const DEFAULT_SCENARIO_JSON: &str = include_str!("../scenarios/default.json");
/// The paper's rotation task (Section 5.1.2): columns around the payload.
pub const COLUMNS_SCENARIO_JSON: &str = include_str!("../scenarios/columns.json");

/// Initial payload pose: both FMUs start from it (the plant places the system, the controller
/// initialises its references from the measured state, which must match).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Start {
    /// Payload position p (m), F_W.
    pub position: [f64; 3],
    /// Payload yaw psi (rad); roll and pitch start at 0.
    #[serde(default)]
    pub yaw: f64,
}

impl Default for Start {
    fn default() -> Self {
        Start {
            position: [0.0, 0.0, 2.0],
            yaw: 0.0,
        }
    }
}

/// One static obstacle O_k.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
pub enum Obstacle {
    Box {
        centre: [f64; 3],
        half_extents: [f64; 3],
        #[serde(default)]
        yaw: f64,
    },
    Cylinder {
        centre: [f64; 3],
        radius: f64,
        height: f64,
    },
    Sphere {
        centre: [f64; 3],
        radius: f64,
    },
}

/// A scenario: the start pose and the obstacles.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    #[serde(default)]
    pub description: String,
    #[serde(default)]
    pub start: Start,
    pub obstacles: Vec<Obstacle>,
}

/// Why a scenario was refused.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ScenarioError {
    /// Not valid JSON or not the expected shape; the message names the field, line and column.
    #[error("scenario is not valid: {0}")]
    Syntax(String),
    /// Valid JSON, impossible geometry.
    #[error("scenario obstacle {index} ({kind}): {problem}")]
    Invalid {
        index: usize,
        kind: &'static str,
        problem: String,
    },
    #[error("scenario start pose: {0}")]
    InvalidStart(String),
}

impl Obstacle {
    /// The obstacle kind as written in the file.
    pub fn kind(&self) -> &'static str {
        match self {
            Obstacle::Box { .. } => "box",
            Obstacle::Cylinder { .. } => "cylinder",
            Obstacle::Sphere { .. } => "sphere",
        }
    }

    fn check(&self) -> Result<(), String> {
        let finite = |name: &str, v: &[f64]| {
            if v.iter().all(|x| x.is_finite()) {
                Ok(())
            } else {
                Err(format!("{name} must be finite numbers"))
            }
        };
        let positive = |name: &str, v: f64| {
            if v > 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(format!("{name} must be > 0 (got {v})"))
            }
        };
        match self {
            Obstacle::Box {
                centre,
                half_extents,
                yaw,
            } => {
                finite("centre", centre)?;
                finite("yaw", &[*yaw])?;
                for (axis, h) in ["x", "y", "z"].iter().zip(half_extents) {
                    positive(&format!("half_extents {axis}"), *h)?;
                }
                Ok(())
            }
            Obstacle::Cylinder {
                centre,
                radius,
                height,
            } => {
                finite("centre", centre)?;
                positive("radius", *radius)?;
                positive("height", *height)
            }
            Obstacle::Sphere { centre, radius } => {
                finite("centre", centre)?;
                positive("radius", *radius)
            }
        }
    }
}

impl Scenario {
    /// Parses and validates a scenario document.
    pub fn from_json(text: &str) -> Result<Self, ScenarioError> {
        let scenario: Scenario =
            serde_json::from_str(text).map_err(|e| ScenarioError::Syntax(e.to_string()))?;
        scenario.validate()?;
        Ok(scenario)
    }

    /// Checks that every number is finite and every size positive.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let s = &self.start;
        if !(s.position.iter().all(|x| x.is_finite()) && s.yaw.is_finite()) {
            return Err(ScenarioError::InvalidStart(
                "position and yaw must be finite numbers".into(),
            ));
        }
        for (index, o) in self.obstacles.iter().enumerate() {
            o.check().map_err(|problem| ScenarioError::Invalid {
                index,
                kind: o.kind(),
                problem,
            })?;
        }
        Ok(())
    }

    /// The scenario as pretty JSON (round-trips through [`Scenario::from_json`]).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// The default scenario ([`DEFAULT_SCENARIO_JSON`]).
    pub fn default_scenario() -> Result<Self, ScenarioError> {
        Self::from_json(DEFAULT_SCENARIO_JSON)
    }

    /// A scenario without obstacles, starting at `start`.
    pub fn empty(start: Start) -> Self {
        Scenario {
            description: "no obstacles".into(),
            start,
            obstacles: Vec::new(),
        }
    }
}
