//! The obstacle world shared by the controller (obstacle avoidance, Eq. 27-28) and the plant
//! (collision geometry): a JSON document, all lengths in m, angles in rad, coordinates in F_W.
//!
//! ```json
//! { "description": "two walls",
//!   "start": { "position": [0.0, 0.0, 2.0], "yaw": 0.0 },
//!   "obstacles": [
//!     { "type": "box", "centre": [0, 2, 1], "half_extents": [3, 0.2, 1], "yaw": 0.0 },
//!     { "type": "cylinder", "centre": [2, 0, 1.5], "radius": 0.3, "height": 3.0 },
//!     { "type": "sphere", "centre": [0, 0, 5], "radius": 0.5 } ],
//!   "task": { "goal": { "position": [4, 0, 2], "half_extents": [0.5, 0.5, 0.3] } } }
//! ```
//! The optional `task` is what the operator intends (waypoints, goal: [`crate::task`]).
//! A box's yaw rotates it about the vertical axis through its centre; a cylinder is vertical with
//! its centre at mid-height. Unknown fields are errors, so that typos are not silently ignored.
//!
//! Both FMUs name their world with the same String parameter `world`, resolved by
//! [`World::resolve`] under one rule (see [`Spec`]); both default to [`DEFAULT_WORLD`].

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::task::Task;

/// The default world: the paper's translation task (Section 5.1.1), a narrow passage.
pub const DEFAULT_WORLD_JSON: &str = include_str!("../worlds/default.json");
/// The paper's rotation task (Section 5.1.2): columns around the payload.
pub const COLUMNS_WORLD_JSON: &str = include_str!("../worlds/columns.json");

/// The `world` both FMUs load when the importer leaves it alone: the paper's translation task,
/// starting at rest at (15, 0, 4) m, its obstacles 5 m away or more.
pub const DEFAULT_WORLD: &str = "default.json";

/// The files of interface/worlds (shipped in both FMUs' resources) and their embedded copies, the
/// fallback when an FMU is driven without a resources directory (tests, tools).
pub const SHIPPED_WORLDS: [(&str, &str); 2] = [
    (DEFAULT_WORLD, DEFAULT_WORLD_JSON),
    ("columns.json", COLUMNS_WORLD_JSON),
];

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

/// A world: the start pose and the obstacles.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct World {
    #[serde(default)]
    pub description: String,
    #[serde(default)]
    pub start: Start,
    pub obstacles: Vec<Obstacle>,
    /// What the operator means to do here (the Operator FMU's intention); absent in a world that
    /// only places obstacles.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub task: Option<Task>,
}

/// Why a world was refused.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum WorldError {
    /// Not valid JSON or not the expected shape; the message names the field, line and column.
    #[error("world is not valid: {0}")]
    Syntax(String),
    /// Valid JSON, impossible geometry.
    #[error("world obstacle {index} ({kind}): {problem}")]
    Invalid {
        index: usize,
        kind: &'static str,
        problem: String,
    },
    #[error("world start pose: {0}")]
    InvalidStart(String),
    /// The operator's task names an impossible waypoint.
    #[error("world task: {0}")]
    InvalidTask(String),
    /// A world file could not be read.
    #[error("world file {}: {message}", path.display())]
    Unreadable { path: PathBuf, message: String },
    /// A relative file name, no resources directory to look in, and not a shipped world.
    #[error("world file {}: no resources directory to read it from (shipped without one: {})", name.display(), shipped_names())]
    NoResources { name: PathBuf },
    /// A world file was read but refused.
    #[error("world file {}: {error}", path.display())]
    InFile {
        path: PathBuf,
        error: Box<WorldError>,
    },
}

fn shipped_names() -> String {
    SHIPPED_WORLDS.map(|(name, _)| name).join(", ")
}

/// What a `world` parameter names, after trimming white space:
/// - empty: no world, i.e. no obstacles and [`Start::default`] (the plant replaces that start by
///   its `start.p`/`start.yaw` parameters);
/// - starting with `{`: the world itself, inline JSON;
/// - anything else: a file; an absolute path as it is, a relative one inside the FMU's resources/
///   directory; without a resources directory, only a shipped name ([`SHIPPED_WORLDS`]), read
///   from the copy embedded in this crate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Spec<'a> {
    None,
    Inline(&'a str),
    File(&'a Path),
}

impl<'a> Spec<'a> {
    pub fn parse(spec: &'a str) -> Self {
        let text = spec.trim();
        if text.is_empty() {
            Spec::None
        } else if text.starts_with('{') {
            Spec::Inline(text)
        } else {
            Spec::File(Path::new(text))
        }
    }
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

impl World {
    /// Parses and validates a world document.
    pub fn from_json(text: &str) -> Result<Self, WorldError> {
        let world: World =
            serde_json::from_str(text).map_err(|e| WorldError::Syntax(e.to_string()))?;
        world.validate()?;
        Ok(world)
    }

    /// Checks that every number is finite and every size positive.
    pub fn validate(&self) -> Result<(), WorldError> {
        let s = &self.start;
        if !(s.position.iter().all(|x| x.is_finite()) && s.yaw.is_finite()) {
            return Err(WorldError::InvalidStart(
                "position and yaw must be finite numbers".into(),
            ));
        }
        for (index, o) in self.obstacles.iter().enumerate() {
            o.check().map_err(|problem| WorldError::Invalid {
                index,
                kind: o.kind(),
                problem,
            })?;
        }
        if let Some(task) = &self.task {
            task.validate().map_err(WorldError::InvalidTask)?;
        }
        Ok(())
    }

    /// The world as pretty JSON (round-trips through [`World::from_json`]).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// The default world ([`DEFAULT_WORLD_JSON`]).
    pub fn default_world() -> Result<Self, WorldError> {
        Self::from_json(DEFAULT_WORLD_JSON)
    }

    /// The world named by a `world` parameter ([`Spec`] gives the rule); `resources` is the
    /// FMU's unpacked resources/ directory, `None` when driven outside an importer.
    pub fn resolve(spec: &str, resources: Option<&Path>) -> Result<Self, WorldError> {
        match Spec::parse(spec) {
            Spec::None => Ok(Self::empty(Start::default())),
            Spec::Inline(json) => Self::from_json(json),
            Spec::File(name) => Self::load(name, resources),
        }
    }

    /// A world file: absolute, inside `resources`, or (no resources) a shipped one.
    fn load(name: &Path, resources: Option<&Path>) -> Result<Self, WorldError> {
        let path = match resources {
            _ if name.is_absolute() => name.to_path_buf(),
            Some(dir) => dir.join(name),
            None => {
                let json = SHIPPED_WORLDS
                    .iter()
                    .find(|(shipped, _)| Path::new(shipped) == name)
                    .map(|(_, json)| *json)
                    .ok_or_else(|| WorldError::NoResources {
                        name: name.to_path_buf(),
                    })?;
                return Self::from_json(json).map_err(|e| in_file(name.to_path_buf(), e));
            }
        };
        let text = std::fs::read_to_string(&path).map_err(|e| WorldError::Unreadable {
            path: path.clone(),
            message: e.to_string(),
        })?;
        Self::from_json(&text).map_err(|e| in_file(path, e))
    }

    /// A world without obstacles, starting at `start`.
    pub fn empty(start: Start) -> Self {
        World {
            description: "no obstacles".into(),
            start,
            obstacles: Vec::new(),
            task: None,
        }
    }
}

fn in_file(path: PathBuf, error: WorldError) -> WorldError {
    WorldError::InFile {
        path,
        error: Box::new(error),
    }
}

#[cfg(test)]
#[allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod resolve_tests {
    use super::*;

    /// A fresh directory under the system's temp dir, removed on drop.
    struct TempDir(PathBuf);

    impl TempDir {
        fn new(tag: &str) -> Self {
            let dir = std::env::temp_dir().join(format!("acts-world-{tag}-{}", std::process::id()));
            std::fs::create_dir_all(&dir).unwrap();
            TempDir(dir)
        }
    }

    impl Drop for TempDir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    const ONE_SPHERE: &str = r#"{"start": {"position": [1, 2, 3], "yaw": 0.5},
        "obstacles": [{"type": "sphere", "centre": [0, 0, 0], "radius": 0.5}]}"#;

    #[test]
    fn empty_is_no_obstacles_at_the_default_start() {
        for spec in ["", "  \n\t"] {
            let s = World::resolve(spec, None).unwrap();
            assert!(s.obstacles.is_empty());
            assert_eq!(s.start, Start::default());
            assert_eq!(Spec::parse(spec), Spec::None);
        }
    }

    #[test]
    fn inline_json_starts_with_a_brace() {
        let s = World::resolve(&format!("  {ONE_SPHERE}\n"), None).unwrap();
        assert_eq!(s.start.position, [1.0, 2.0, 3.0]);
        assert_eq!(s.obstacles.len(), 1);
        let e = World::resolve("{\"obstacles\": [", None).unwrap_err();
        assert!(matches!(e, WorldError::Syntax(_)), "{e}");
    }

    #[test]
    fn relative_names_are_read_inside_resources() {
        let dir = TempDir::new("relative");
        std::fs::write(dir.0.join("one.json"), ONE_SPHERE).unwrap();
        let s = World::resolve("one.json", Some(&dir.0)).unwrap();
        assert_eq!(s.obstacles.len(), 1);
        // A shipped name is read from resources too when they are known, not from the embedded copy.
        std::fs::write(dir.0.join(DEFAULT_WORLD), ONE_SPHERE).unwrap();
        let s = World::resolve(DEFAULT_WORLD, Some(&dir.0)).unwrap();
        assert_eq!(s.start.position, [1.0, 2.0, 3.0]);
    }

    #[test]
    fn absolute_paths_ignore_resources() {
        let dir = TempDir::new("absolute");
        let path = dir.0.join("one.json");
        std::fs::write(&path, ONE_SPHERE).unwrap();
        let spec = path.to_str().unwrap();
        for resources in [None, Some(Path::new("/nonexistent"))] {
            assert_eq!(World::resolve(spec, resources).unwrap().obstacles.len(), 1);
        }
    }

    #[test]
    fn shipped_names_fall_back_to_the_embedded_copies_without_resources() {
        for (name, json) in SHIPPED_WORLDS {
            assert_eq!(
                World::resolve(name, None).unwrap(),
                World::from_json(json).unwrap()
            );
        }
        let d = World::resolve(DEFAULT_WORLD, None).unwrap();
        assert_eq!(d.start.position, [15.0, 0.0, 4.0]);
    }

    #[test]
    fn the_embedded_copies_are_the_shipped_files() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("worlds");
        let mut names: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        names.sort();
        let mut shipped: Vec<String> = SHIPPED_WORLDS.iter().map(|(n, _)| n.to_string()).collect();
        shipped.sort();
        assert_eq!(names, shipped, "every file of interface/worlds is embedded");
        for (name, json) in SHIPPED_WORLDS {
            assert_eq!(std::fs::read_to_string(dir.join(name)).unwrap(), json);
            assert_eq!(
                World::resolve(name, Some(&dir)).unwrap(),
                World::resolve(name, None).unwrap()
            );
        }
    }

    #[test]
    fn a_missing_file_names_its_path() {
        let dir = TempDir::new("missing");
        let e = World::resolve("missing.json", Some(&dir.0)).unwrap_err();
        let path = dir.0.join("missing.json");
        assert!(
            matches!(&e, WorldError::Unreadable { path: p, .. } if *p == path),
            "{e}"
        );
        assert!(e.to_string().contains(&path.display().to_string()), "{e}");
        // Even a shipped name, when the resources lack it: a packaging error, not a silent default.
        let e = World::resolve(DEFAULT_WORLD, Some(&dir.0)).unwrap_err();
        assert!(e.to_string().contains("default.json"), "{e}");
    }

    #[test]
    fn an_unknown_name_without_resources_is_refused() {
        let e = World::resolve("mine.json", None).unwrap_err();
        assert_eq!(
            e,
            WorldError::NoResources {
                name: PathBuf::from("mine.json")
            }
        );
        let text = e.to_string();
        assert!(
            text.contains("mine.json") && text.contains("columns.json"),
            "{text}"
        );
    }

    #[test]
    fn a_bad_file_names_its_path_and_the_problem() {
        let dir = TempDir::new("bad");
        std::fs::write(
            dir.0.join("bad.json"),
            r#"{"obstacles": [{"type": "sphere", "centre": [0, 0, 0], "radius": -1}]}"#,
        )
        .unwrap();
        let e = World::resolve("bad.json", Some(&dir.0)).unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("bad.json") && text.contains("obstacle 0") && text.contains("radius"),
            "{text}"
        );
    }
}
