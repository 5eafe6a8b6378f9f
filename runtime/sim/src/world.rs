//! A scenario's world as the simulator uses it: the boxes the LiDAR and the camera see
//! (objects, and each wall edge as a thin box), the regions painted on the ground, and
//! the solid things the footprint must not touch.

use crate::geometry::{Aabb, OrientedRect, Polygon, P2};
use crate::scenario::Scenario;
use perception::synth::Cuboid;

/// Thickness of the box each wall edge becomes, m.
pub const WALL_SKIN_M: f64 = 0.05;

/// The label the camera gives walls.
pub const WALL_LABEL: &str = "wall";

/// A box with its bounding sphere, for culling.
#[derive(Debug, Clone)]
pub struct Body {
    /// The box.
    pub cuboid: Cuboid,
    /// Radius of its bounding sphere around `cuboid.center`, m.
    pub radius: f64,
}

impl Body {
    fn new(cuboid: Cuboid) -> Self {
        let [a, b, c] = cuboid.size;
        let radius = (a * a + b * b + c * c).sqrt() / 2.0;
        Self { cuboid, radius }
    }
}

/// A region on the ground.
#[derive(Debug, Clone)]
pub struct GroundRegion {
    /// Class name the camera reports.
    pub class: String,
    /// Outline.
    pub polygon: Polygon,
    /// Its bounding box.
    pub bbox: Aabb,
}

/// Something the robot must not touch.
#[derive(Debug, Clone)]
pub enum Solid {
    /// A wall's outline.
    Wall {
        /// Index in `world.walls`.
        index: usize,
        /// Outline.
        polygon: Polygon,
    },
    /// A non-traversable object's footprint.
    Object {
        /// Index in `world.objects`.
        index: usize,
        /// Footprint.
        bbox: Aabb,
    },
}

impl Solid {
    /// Whether the footprint rectangle touches it.
    pub fn touches(&self, footprint: &OrientedRect) -> bool {
        match self {
            Self::Wall { polygon, .. } => footprint.intersects_polygon(polygon),
            Self::Object { bbox, .. } => footprint.intersects_aabb(bbox),
        }
    }

    /// Its name for reports.
    pub fn describe(&self, scenario: &Scenario) -> String {
        match self {
            Self::Wall { index, .. } => {
                let name = scenario.world.walls.get(*index).and_then(|w| w.name.clone());
                name.map_or(format!("wall {index}"), |n| format!("wall `{n}`"))
            }
            Self::Object { index, .. } => {
                let label = scenario.world.objects.get(*index).map_or("?", |o| o.label());
                format!("object `{label}`")
            }
        }
    }
}

/// The world of one scenario, built once.
#[derive(Debug, Clone)]
pub struct World {
    /// What the LiDAR can hit: objects it sees, and walls.
    pub lidar: Vec<Body>,
    /// What the camera can see: every object with a height, and walls.
    pub camera: Vec<Body>,
    /// Flat things the camera sees on the ground: regions, then flat objects.
    pub ground: Vec<GroundRegion>,
    /// What the footprint must not touch.
    pub solids: Vec<Solid>,
    /// The world's extent.
    pub extent: Aabb,
}

/// Objects lower than this are painted on the ground for the camera, m.
pub const FLAT_M: f64 = 0.02;

impl World {
    /// Builds the world of a scenario.
    pub fn new(s: &Scenario) -> Self {
        let walls: Vec<Body> = s
            .world
            .walls
            .iter()
            .flat_map(|w| wall_bodies(&w.polygon(), w.height))
            .collect();
        let object_body = |o: &crate::scenario::Object| {
            let b = o.aabb();
            let [cx, cy] = b.center();
            let size = [b.max[0] - b.min[0], b.max[1] - b.min[1], o.height];
            Body::new(Cuboid::on_ground(&o.class, cx, cy, size))
        };
        let tall = s.world.objects.iter().filter(|o| o.height >= FLAT_M);
        let seen = tall.clone().filter(|o| o.lidar_visible);
        let lidar = seen.map(object_body).chain(walls.iter().cloned()).collect();
        let camera = tall.map(object_body).chain(walls).collect();
        let regions = s.world.regions.iter().map(|r| (r.class.clone(), r.polygon()));
        let flat = s.world.objects.iter().filter(|o| o.height < FLAT_M);
        let flat = flat.map(|o| (o.class.clone(), o.aabb().polygon()));
        let ground = regions
            .chain(flat)
            .map(|(class, polygon)| GroundRegion {
                class,
                bbox: polygon.bbox(),
                polygon,
            })
            .collect();
        Self {
            lidar,
            camera,
            ground,
            solids: solids(s),
            extent: Aabb::of(s.world.extent),
        }
    }

    /// The first solid thing the footprint touches, if any.
    pub fn collision(&self, footprint: &OrientedRect) -> Option<&Solid> {
        self.solids.iter().find(|solid| solid.touches(footprint))
    }
}

fn solids(s: &Scenario) -> Vec<Solid> {
    let walls = s.world.walls.iter().enumerate().map(|(index, w)| Solid::Wall {
        index,
        polygon: w.polygon(),
    });
    let objects = s.world.objects.iter().enumerate().filter(|(_, o)| !o.traversable);
    let objects = objects.map(|(index, o)| Solid::Object { index, bbox: o.aabb() });
    walls.chain(objects).collect()
}

/// One thin box per edge of a wall's outline, lengthened by the skin so corners close.
fn wall_bodies(polygon: &Polygon, height: f64) -> Vec<Body> {
    polygon
        .edges()
        .filter_map(|(a, b): (P2, P2)| {
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let len = dx.hypot(dy);
            (len > 1e-9).then(|| {
                let centre = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0, height / 2.0];
                Body::new(Cuboid {
                    label: WALL_LABEL.to_string(),
                    center: centre,
                    size: [len + WALL_SKIN_M, WALL_SKIN_M, height],
                    yaw: dy.atan2(dx),
                })
            })
        })
        .collect()
}
