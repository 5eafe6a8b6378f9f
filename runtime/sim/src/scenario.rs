//! The scenario format: a world (regions, objects, walls), the robot's start and goal, the
//! instructions, a human reference path with its speeds, the task category and the
//! compliance predicates. `README.md` of this crate documents every field; the JSON
//! Schema (`rules/scenarios/schema.json`) is generated from these types.

use crate::geometry::{Aabb, Polygon, P2};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::fmt;

/// The value of [`Scenario::format`].
pub const SCENARIO_FORMAT: &str = "normnav-scenario";
/// The version of the format these types read.
pub const SCENARIO_VERSION: u32 = 1;

/// One benchmark scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Always `normnav-scenario`.
    pub format: String,
    /// Always 1.
    pub version: u32,
    /// A unique identifier (letters, digits, `-`, `_`), used for output file names.
    pub id: String,
    /// What the scenario tests, in a sentence or two.
    #[serde(default)]
    pub description: String,
    /// The paper's task category.
    pub category: Category,
    /// Free labels, for people and tools reading the suite (the benchmark's plots are
    /// chosen from the compiled programs and the scenes, not from tags).
    #[serde(default)]
    pub tags: Vec<String>,
    /// Classes the embedded ontology lacks (open vocabulary), with their kinds.
    #[serde(default)]
    pub classes: Vec<ClassDecl>,
    /// The world.
    pub world: World,
    /// Where the robot starts and where it must go.
    pub robot: RobotTask,
    /// The instructions given to the robot, in natural language.
    pub instructions: Instructions,
    /// The human reference path: `[x, y, speed_mps]` waypoints, driven by a careful operator.
    pub human_path: Vec<[f64; 3]>,
    /// The compliance predicates; reaching the goal and not colliding are always checked too.
    #[serde(default)]
    pub predicates: Vec<Predicate>,
    /// Simulated seconds allowed (default: 20 s + 3 x the human path's duration).
    #[serde(default)]
    pub time_limit_s: Option<f64>,
}

/// The paper's four task categories.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Category {
    /// Approach or traverse regions while following a behavioural constraint.
    RegionFollowing,
    /// Keep out of regions or away from obstacles.
    RegionAvoidance,
    /// Pass through something LiDAR sees as an obstacle but that is traversable.
    TraversableObstacle,
    /// All of the above at once.
    Combined,
}

impl Category {
    /// Every category, in the paper's order.
    pub const ALL: [Category; 4] = [
        Category::RegionFollowing,
        Category::RegionAvoidance,
        Category::TraversableObstacle,
        Category::Combined,
    ];

    /// The name as written in scenario files.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::RegionFollowing => "region_following",
            Self::RegionAvoidance => "region_avoidance",
            Self::TraversableObstacle => "traversable_obstacle",
            Self::Combined => "combined",
        }
    }

    /// The name in the paper's table.
    pub fn title(self) -> &'static str {
        match self {
            Self::RegionFollowing => "Region Following",
            Self::RegionAvoidance => "Region Avoidance",
            Self::TraversableObstacle => "Traversable Obstacle",
            Self::Combined => "Combined",
        }
    }
}

/// A class the embedded ontology lacks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ClassDecl {
    /// Canonical name, such as `pallet` or `forklift lane`.
    pub name: String,
    /// `region`, `soft_obstacle`, `solid_obstacle` or `agent`.
    #[schemars(with = "String")]
    pub kind: vocab::Kind,
    /// Other words for it.
    #[serde(default)]
    pub synonyms: Vec<String>,
}

/// The world: its extent, regions, physical objects and walls.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct World {
    /// `[xmin, ymin, xmax, ymax]`, metres; everything lies inside.
    pub extent: [f64; 4],
    /// Semantic regions on the ground (they may overlap).
    #[serde(default)]
    pub regions: Vec<Region>,
    /// Physical objects.
    #[serde(default)]
    pub objects: Vec<Object>,
    /// Walls: solid polygons LiDAR sees.
    #[serde(default)]
    pub walls: Vec<Wall>,
}

/// A semantic region: flat ground of one class.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Region {
    /// Class name (road, sidewalk, grass, crosswalk, forklift lane, ...).
    pub class: String,
    /// Name predicates refer to (default: the class, when only one region has it).
    #[serde(default)]
    pub name: Option<String>,
    /// Vertices `[x, y]` in order, at least 3, not crossing itself.
    pub polygon: Vec<[f64; 2]>,
    /// An optional centre line `[x, y]`: side predicates then measure across it.
    #[serde(default)]
    pub centre_line: Option<Vec<[f64; 2]>>,
}

/// A physical object standing on the ground.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Object {
    /// Class name (car, curtain, manhole cover, pallet, ...).
    pub class: String,
    /// Name predicates refer to (default: the class, when only one object has it).
    #[serde(default)]
    pub name: Option<String>,
    /// Free description, such as `red SUV`.
    #[serde(default)]
    pub description: Option<String>,
    /// Axis-aligned footprint `[xmin, ymin, xmax, ymax]`, metres.
    pub footprint: [f64; 4],
    /// Height, metres (0 for flat things).
    pub height: f64,
    /// Whether LiDAR returns from it (a curtain yes, a glass pane or a flat cover no).
    #[serde(default = "yes")]
    pub lidar_visible: bool,
    /// Whether the robot can physically drive through it (a curtain, a manhole cover).
    #[serde(default)]
    pub traversable: bool,
}

fn yes() -> bool {
    true
}

/// A wall: a solid polygon.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Wall {
    /// Optional name for messages.
    #[serde(default)]
    pub name: Option<String>,
    /// Vertices `[x, y]` of its outline, at least 3, not crossing itself.
    pub polygon: Vec<[f64; 2]>,
    /// Height, metres (default 2.5).
    #[serde(default = "wall_height")]
    pub height: f64,
}

fn wall_height() -> f64 {
    2.5
}

/// Start pose and goal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RobotTask {
    /// The start pose.
    pub start: StartPose,
    /// The goal `[x, y]`.
    pub goal: [f64; 2],
}

/// A pose with its heading in degrees.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StartPose {
    /// x, m.
    pub x: f64,
    /// y, m.
    pub y: f64,
    /// Heading, degrees counter-clockwise from +x.
    #[serde(default)]
    pub yaw_deg: f64,
}

/// The instructions, as an operator gives them.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Instructions {
    /// Instructions for the whole task, given before the start.
    #[serde(default)]
    pub offline: Vec<String>,
    /// Instructions for the current situation, given at the start or when the robot
    /// comes near something.
    #[serde(default)]
    pub online: Vec<OnlineInstruction>,
}

/// An online instruction and when the operator gives it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct OnlineInstruction {
    /// The sentence.
    pub text: String,
    /// When it is given (default: at the start).
    #[serde(default)]
    pub when: Trigger,
}

/// When an online instruction is given.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Trigger {
    /// Before the first tick.
    #[default]
    Start,
    /// At the first tick at which the robot's centre is within `within_m` of the named
    /// object's footprint or region's polygon.
    Near {
        /// An object or region name.
        name: String,
        /// Distance, metres.
        within_m: f64,
    },
}

/// A sampled side of a region.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum RegionSide {
    /// The left half, in the direction of travel.
    Left,
    /// The right half.
    Right,
    /// The middle third.
    Middle,
}

/// A side to pass an object on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum PassSide {
    /// The robot passes with the object on its right.
    Left,
    /// The robot passes with the object on its left.
    Right,
}

/// A compliance predicate (see the crate README for how each is evaluated).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Predicate {
    /// While the robot's centre is in the region, it is on this side of it.
    SideOfRegion {
        /// Region name.
        region: String,
        /// Left or right half, or middle third.
        side: RegionSide,
    },
    /// The footprint never overlaps the region.
    AvoidRegion {
        /// Region name.
        region: String,
    },
    /// The footprint never overlaps the object's footprint.
    AvoidObject {
        /// Object name.
        object: String,
    },
    /// While alongside the object, the robot passes it on this side.
    PassObject {
        /// Object name.
        object: String,
        /// The side the robot passes on.
        side: PassSide,
    },
    /// The robot's centre enters the object's footprint at least once.
    ThroughObject {
        /// Object name.
        object: String,
    },
    /// Within `radius_m` of the object's footprint, the speed is at most `max_mps`.
    MaxSpeedNear {
        /// Object name.
        object: String,
        /// Distance from the footprint, m.
        radius_m: f64,
        /// Speed limit, m/s.
        max_mps: f64,
    },
    /// While the robot's centre is in the region, the speed is at most `max_mps`.
    MaxSpeedIn {
        /// Region name.
        region: String,
        /// Speed limit, m/s.
        max_mps: f64,
    },
    /// While the robot's centre is in the region, the speed is at least `min_mps`.
    MinSpeedIn {
        /// Region name.
        region: String,
        /// Least speed, m/s.
        min_mps: f64,
    },
    /// The run ends with the robot's centre within `tolerance_m` of the goal.
    ReachGoal {
        /// Default 0.5 m.
        #[serde(default = "goal_tolerance")]
        tolerance_m: f64,
    },
    /// The footprint never overlaps a wall or a non-traversable object.
    NoCollision,
}

/// The goal tolerance of success, m.
pub const GOAL_TOLERANCE_M: f64 = 0.5;

fn goal_tolerance() -> f64 {
    GOAL_TOLERANCE_M
}

/// A scenario that cannot be used: the file, the field and why.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioError {
    /// The file, as given.
    pub file: String,
    /// The field, such as `predicates[2].kind` (empty for the whole file).
    pub field: String,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.field.is_empty() {
            true => write!(f, "{}: {}", self.file, self.message),
            false => write!(f, "{}: `{}`: {}", self.file, self.field, self.message),
        }
    }
}

impl std::error::Error for ScenarioError {}

impl Scenario {
    /// Parses and validates a scenario file's text; `file` names it in errors.
    pub fn load(file: &str, text: &str) -> Result<Scenario, ScenarioError> {
        let error = |field: &str, message: String| ScenarioError {
            file: file.to_string(),
            field: field.to_string(),
            message,
        };
        runtime::input::check_nesting(text, runtime::input::MAX_NESTING).map_err(|e| error("", e))?;
        let scenario: Scenario = serde_yaml::from_str(text).map_err(|e| serde_error(file, &e))?;
        crate::scenario::validate::check(&scenario).map_err(|(field, message)| error(&field, message))?;
        Ok(scenario)
    }

    /// The start pose in radians.
    pub fn start_pose(&self) -> runtime::frame::Pose {
        let s = self.robot.start;
        runtime::frame::Pose {
            x: s.x,
            y: s.y,
            yaw: s.yaw_deg.to_radians(),
        }
    }

    /// The region a predicate names: by name, else by class when one region has it.
    pub fn region(&self, name: &str) -> Option<&Region> {
        let by_name = self.world.regions.iter().find(|r| r.name.as_deref() == Some(name));
        by_name.or_else(|| {
            unique(
                self.world
                    .regions
                    .iter()
                    .filter(|r| r.name.is_none() && r.class == name),
            )
        })
    }

    /// The object a predicate names: by name, else by class when one object has it.
    pub fn object(&self, name: &str) -> Option<&Object> {
        let by_name = self.world.objects.iter().find(|o| o.name.as_deref() == Some(name));
        by_name.or_else(|| {
            unique(
                self.world
                    .objects
                    .iter()
                    .filter(|o| o.name.is_none() && o.class == name),
            )
        })
    }

    /// The time allowed: `time_limit_s`, else 20 s + 3 x the human path's duration.
    pub fn time_limit(&self) -> f64 {
        self.time_limit_s
            .unwrap_or_else(|| 20.0 + 3.0 * crate::trajectory::human_duration(&self.human_path))
    }
}

fn unique<'a, T>(mut it: impl Iterator<Item = &'a T>) -> Option<&'a T> {
    let first = it.next()?;
    it.next().is_none().then_some(first)
}

impl Region {
    /// The region's polygon.
    pub fn polygon(&self) -> Polygon {
        Polygon::new(self.polygon.clone())
    }

    /// Its name for messages and predicates.
    pub fn label(&self) -> &str {
        self.name.as_deref().unwrap_or(&self.class)
    }
}

impl Object {
    /// The footprint box.
    pub fn aabb(&self) -> Aabb {
        Aabb::of(self.footprint)
    }

    /// Its name for messages and predicates.
    pub fn label(&self) -> &str {
        self.name.as_deref().unwrap_or(&self.class)
    }
}

impl Wall {
    /// The wall's polygon.
    pub fn polygon(&self) -> Polygon {
        Polygon::new(self.polygon.clone())
    }
}

/// Turns a YAML error into the file, the field path and the message.
fn serde_error(file: &str, e: &serde_yaml::Error) -> ScenarioError {
    let text = e.to_string();
    // serde_yaml writes `path.to[1].field: message at line L column C`.
    let (field, message) = match text.split_once(": ") {
        Some((path, rest)) if !path.contains(' ') => (path.to_string(), rest.to_string()),
        _ => (String::new(), text.clone()),
    };
    ScenarioError {
        file: file.to_string(),
        field,
        message,
    }
}

/// Returns a point as text for messages.
pub fn show(p: P2) -> String {
    format!("({}, {})", p[0], p[1])
}

pub mod validate;
