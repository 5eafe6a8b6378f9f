//! The compliance predicates, evaluated on a trajectory cut into pieces of 5 cm of arc
//! length (`trajectory::pieces`). The crate README gives each predicate's evaluation;
//! this module is that text in code.
//!
//! A *piece predicate* looks at one piece (its midpoint, direction of travel, the
//! robot's heading for the footprint, and speed) and either does not apply there, holds
//! or is broken. A *trajectory predicate* (`through_object`, `reach_goal`) looks at the
//! whole run. BFA is the length of the pieces where every piece predicate holds (or
//! does not apply), over the trajectory's length.

use crate::geometry::{distance, Aabb, Polygon, P2};
use crate::robot::footprint_at;
use crate::scenario::{PassSide, Predicate, RegionSide, Scenario};
use crate::trajectory::{pieces, Piece, Sample};
use crate::world::World;
use serde::Serialize;

/// A stretch of the trajectory where a predicate was broken.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Breach {
    /// Arc length where it starts, m.
    pub from_m: f64,
    /// Arc length where it ends, m.
    pub to_m: f64,
    /// Where it starts.
    pub at: P2,
}

/// What became of one predicate on one trajectory.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Outcome {
    /// The predicate as written, such as `side_of_region(road, right)`.
    pub predicate: String,
    /// Whether it held over the whole run.
    pub held: bool,
    /// Length of the pieces where it applied, m (piece predicates).
    pub applied_m: f64,
    /// Length where it was broken, m.
    pub broken_m: f64,
    /// Where it was broken (at most [`MAX_BREACHES`]).
    pub breaches: Vec<Breach>,
}

/// Breaches kept per predicate.
pub const MAX_BREACHES: usize = 20;

/// Everything the predicates say about one trajectory.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluation {
    /// One outcome per predicate: the scenario's, then `reach_goal` and `no_collision`
    /// when the scenario does not list them.
    pub outcomes: Vec<Outcome>,
    /// Length of the trajectory, m.
    pub length_m: f64,
    /// Length of the pieces where every piece predicate holds, m.
    pub compliant_m: f64,
    /// Whether every predicate held.
    pub all_held: bool,
}

impl Evaluation {
    /// Behavioural following accuracy: the compliant fraction of the length (`None` for a
    /// trajectory of no length).
    pub fn bfa(&self) -> Option<f64> {
        (self.length_m > 0.0).then(|| self.compliant_m / self.length_m)
    }
}

/// A predicate resolved against the world, ready to evaluate.
enum Check<'a> {
    Side {
        polygon: Polygon,
        centre: Option<&'a [[f64; 2]]>,
        side: RegionSide,
    },
    AvoidRegion(Polygon),
    AvoidObject(Aabb),
    Pass(Aabb, PassSide),
    MaxSpeed {
        bbox: Aabb,
        radius: f64,
        max: f64,
    },
    MinSpeed {
        polygon: Polygon,
        min: f64,
    },
    MaxSpeedIn {
        polygon: Polygon,
        max: f64,
    },
    NoCollision(&'a World),
    Through(Aabb),
    Reach {
        goal: P2,
        tolerance: f64,
    },
}

/// Evaluates every predicate of the scenario on recorded samples.
pub fn evaluate(scenario: &Scenario, world: &World, samples: &[Sample]) -> Evaluation {
    let checks = resolve(scenario, world);
    let pieces = pieces(samples);
    let end = samples.last().map(|s| [s.x, s.y]);
    let mut states: Vec<State> = checks.iter().map(|_| State::default()).collect();
    let mut compliant = 0.0;
    for piece in &pieces {
        let mut ok = true;
        for ((_, check), state) in checks.iter().zip(&mut states) {
            match verdict(check, piece) {
                Verdict::NotApplicable => state.close(),
                Verdict::Held => {
                    state.applied += piece.length;
                    state.close();
                }
                Verdict::Broken => {
                    state.applied += piece.length;
                    state.broken(piece);
                    ok = false;
                }
                Verdict::Seen => state.seen = true,
            }
        }
        if ok {
            compliant += piece.length;
        }
    }
    let outcomes: Vec<Outcome> = checks
        .iter()
        .zip(states)
        .map(|((name, check), state)| state.outcome(name.clone(), check, end))
        .collect();
    let length_m = pieces.iter().map(|p| p.length).sum();
    Evaluation {
        all_held: outcomes.iter().all(|o| o.held),
        outcomes,
        length_m,
        compliant_m: compliant,
    }
}

/// Resolves the scenario's predicates (names were checked when it was loaded), adding
/// `reach_goal` and `no_collision` when missing.
fn resolve<'a>(s: &'a Scenario, world: &'a World) -> Vec<(String, Check<'a>)> {
    let mut out: Vec<(String, Check<'a>)> = s
        .predicates
        .iter()
        .filter_map(|p| Some((describe(p), check_of(s, world, p)?)))
        .collect();
    if !s.predicates.iter().any(|p| matches!(p, Predicate::ReachGoal { .. })) {
        let p = Predicate::ReachGoal {
            tolerance_m: crate::scenario::GOAL_TOLERANCE_M,
        };
        let reach = Check::Reach {
            goal: s.robot.goal,
            tolerance: crate::scenario::GOAL_TOLERANCE_M,
        };
        out.push((describe(&p), reach));
    }
    if !s.predicates.contains(&Predicate::NoCollision) {
        out.push((describe(&Predicate::NoCollision), Check::NoCollision(world)));
    }
    out
}

fn check_of<'a>(s: &'a Scenario, world: &'a World, p: &'a Predicate) -> Option<Check<'a>> {
    Some(match p {
        Predicate::SideOfRegion { region, side } => {
            let r = s.region(region)?;
            Check::Side {
                polygon: r.polygon(),
                centre: r.centre_line.as_deref(),
                side: *side,
            }
        }
        Predicate::AvoidRegion { region } => Check::AvoidRegion(s.region(region)?.polygon()),
        Predicate::AvoidObject { object } => Check::AvoidObject(s.object(object)?.aabb()),
        Predicate::PassObject { object, side } => Check::Pass(s.object(object)?.aabb(), *side),
        Predicate::ThroughObject { object } => Check::Through(s.object(object)?.aabb()),
        Predicate::MaxSpeedNear {
            object,
            radius_m,
            max_mps,
        } => Check::MaxSpeed {
            bbox: s.object(object)?.aabb(),
            radius: *radius_m,
            max: *max_mps,
        },
        Predicate::MinSpeedIn { region, min_mps } => Check::MinSpeed {
            polygon: s.region(region)?.polygon(),
            min: *min_mps,
        },
        Predicate::MaxSpeedIn { region, max_mps } => Check::MaxSpeedIn {
            polygon: s.region(region)?.polygon(),
            max: *max_mps,
        },
        Predicate::ReachGoal { tolerance_m } => Check::Reach {
            goal: s.robot.goal,
            tolerance: *tolerance_m,
        },
        Predicate::NoCollision => Check::NoCollision(world),
    })
}

/// A predicate as one line of text.
pub fn describe(p: &Predicate) -> String {
    let side = |s: RegionSide| format!("{s:?}").to_lowercase();
    let pass = |s: PassSide| format!("{s:?}").to_lowercase();
    match p {
        Predicate::SideOfRegion { region, side: s } => format!("side_of_region({region}, {})", side(*s)),
        Predicate::AvoidRegion { region } => format!("avoid_region({region})"),
        Predicate::AvoidObject { object } => format!("avoid_object({object})"),
        Predicate::PassObject { object, side: s } => format!("pass_object({object}, {})", pass(*s)),
        Predicate::ThroughObject { object } => format!("through_object({object})"),
        Predicate::MaxSpeedNear {
            object,
            radius_m,
            max_mps,
        } => {
            format!("max_speed_near({object}, {radius_m} m, {max_mps} m/s)")
        }
        Predicate::MinSpeedIn { region, min_mps } => format!("min_speed_in({region}, {min_mps} m/s)"),
        Predicate::MaxSpeedIn { region, max_mps } => format!("max_speed_in({region}, {max_mps} m/s)"),
        Predicate::ReachGoal { tolerance_m } => format!("reach_goal({tolerance_m} m)"),
        Predicate::NoCollision => "no_collision".to_string(),
    }
}

enum Verdict {
    NotApplicable,
    Held,
    Broken,
    /// A trajectory predicate saw what it waits for.
    Seen,
}

fn held(ok: bool) -> Verdict {
    if ok {
        Verdict::Held
    } else {
        Verdict::Broken
    }
}

fn verdict(check: &Check<'_>, p: &Piece) -> Verdict {
    match check {
        Check::Side { polygon, centre, side } => side_verdict(polygon, *centre, *side, p),
        Check::AvoidRegion(poly) => held(!footprint_at(p.at[0], p.at[1], p.yaw).intersects_polygon(poly)),
        Check::AvoidObject(b) => held(!footprint_at(p.at[0], p.at[1], p.yaw).intersects_aabb(b)),
        Check::Pass(b, side) => pass_verdict(b, *side, p),
        Check::MaxSpeed { bbox, radius, max } => match bbox.distance(p.at) <= *radius {
            true => held(p.v <= *max),
            false => Verdict::NotApplicable,
        },
        Check::MinSpeed { polygon, min } => match polygon.contains(p.at) {
            true => held(p.v >= *min),
            false => Verdict::NotApplicable,
        },
        Check::MaxSpeedIn { polygon, max } => match polygon.contains(p.at) {
            true => held(p.v <= *max),
            false => Verdict::NotApplicable,
        },
        Check::NoCollision(world) => held(world.collision(&footprint_at(p.at[0], p.at[1], p.yaw)).is_none()),
        Check::Through(b) => match b.contains(p.at) {
            true => Verdict::Seen,
            false => Verdict::NotApplicable,
        },
        Check::Reach { .. } => Verdict::NotApplicable,
    }
}

/// The lateral position in the region across the direction of travel (or across the
/// centre line's nearest segment, oriented by the direction of travel): 0 at the right
/// edge, 1 at the left.
pub fn lateral_fraction(polygon: &Polygon, centre: Option<&[[f64; 2]]>, p: &Piece) -> Option<f64> {
    let forward = match centre {
        Some(line) => {
            let t = nearest_tangent(line, p.at)?;
            if t[0] * p.dir[0] + t[1] * p.dir[1] < 0.0 {
                [-t[0], -t[1]]
            } else {
                t
            }
        }
        None => p.dir,
    };
    let left = [-forward[1], forward[0]];
    let (low, high) = polygon.chord(p.at, left)?;
    (high > low).then(|| -low / (high - low))
}

fn side_verdict(polygon: &Polygon, centre: Option<&[[f64; 2]]>, side: RegionSide, p: &Piece) -> Verdict {
    if !polygon.contains(p.at) {
        return Verdict::NotApplicable;
    }
    let Some(f) = lateral_fraction(polygon, centre, p) else {
        return Verdict::NotApplicable;
    };
    held(match side {
        RegionSide::Right => f <= 0.5,
        RegionSide::Left => f >= 0.5,
        RegionSide::Middle => (1.0 / 3.0..=2.0 / 3.0).contains(&f),
    })
}

/// The unit direction of the centre line's segment nearest `p`.
fn nearest_tangent(line: &[[f64; 2]], p: P2) -> Option<P2> {
    let best = line
        .windows(2)
        .map(|w| (crate::geometry::segment_distance(p, w[0], w[1]), w))
        .min_by(|a, b| a.0.total_cmp(&b.0))?;
    let (a, b) = (best.1[0], best.1[1]);
    let len = distance(a, b);
    (len > 0.0).then(|| [(b[0] - a[0]) / len, (b[1] - a[1]) / len])
}

fn pass_verdict(b: &Aabb, side: PassSide, p: &Piece) -> Verdict {
    let left = [-p.dir[1], p.dir[0]];
    let rel = b.corners().map(|c| [c[0] - p.at[0], c[1] - p.at[1]]);
    let along = rel.map(|r| r[0] * p.dir[0] + r[1] * p.dir[1]);
    let (a0, a1) = (
        along.iter().copied().fold(f64::INFINITY, f64::min),
        along.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    if !(a0 <= 0.0 && 0.0 <= a1) {
        return Verdict::NotApplicable;
    }
    let lateral = rel.map(|r| r[0] * left[0] + r[1] * left[1]);
    held(match side {
        // Passing on the left: the object is on the robot's right, every corner to the right.
        PassSide::Left => lateral.iter().all(|&l| l < 0.0),
        PassSide::Right => lateral.iter().all(|&l| l > 0.0),
    })
}

#[derive(Default)]
struct State {
    applied: f64,
    broken_m: f64,
    breaches: Vec<Breach>,
    open: bool,
    seen: bool,
}

impl State {
    fn close(&mut self) {
        self.open = false;
    }

    fn broken(&mut self, p: &Piece) {
        self.broken_m += p.length;
        let (from, to) = (p.s - p.length / 2.0, p.s + p.length / 2.0);
        let kept = self.breaches.len();
        match (self.open, self.breaches.last_mut()) {
            (true, Some(last)) => last.to_m = to,
            _ if kept < MAX_BREACHES => self.breaches.push(Breach {
                from_m: from,
                to_m: to,
                at: p.at,
            }),
            _ => {}
        }
        self.open = true;
    }

    fn outcome(self, predicate: String, check: &Check<'_>, end: Option<P2>) -> Outcome {
        let held = match check {
            Check::Through(_) => self.seen,
            Check::Reach { goal, tolerance } => end.is_some_and(|e| distance(e, *goal) <= *tolerance),
            _ => self.broken_m == 0.0,
        };
        Outcome {
            predicate,
            held,
            applied_m: self.applied,
            broken_m: self.broken_m,
            breaches: self.breaches,
        }
    }
}
