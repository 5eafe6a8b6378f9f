//! Checks of a parsed scenario beyond its shape: geometry, references, the task.

use super::{show, OnlineInstruction, Predicate, Scenario, Trigger, SCENARIO_FORMAT, SCENARIO_VERSION};
use crate::geometry::{distance, Aabb, Polygon, P2};
use runtime::command::Footprint;

/// A field and what is wrong with it.
pub type Problem = (String, String);

type Check = Result<(), Problem>;

fn fail(field: impl Into<String>, message: impl Into<String>) -> Check {
    Err((field.into(), message.into()))
}

/// Runs every check, the first problem found first.
pub fn check(s: &Scenario) -> Check {
    header(s)?;
    extent(s)?;
    for (i, r) in s.world.regions.iter().enumerate() {
        polygon(&format!("world.regions[{i}].polygon"), &r.polygon)?;
        if let Some(line) = &r.centre_line {
            centre_line(&format!("world.regions[{i}].centre_line"), line)?;
        }
    }
    for (i, w) in s.world.walls.iter().enumerate() {
        polygon(&format!("world.walls[{i}].polygon"), &w.polygon)?;
        positive(&format!("world.walls[{i}].height"), w.height)?;
    }
    for (i, o) in s.world.objects.iter().enumerate() {
        object(i, o)?;
    }
    names(s)?;
    task(s)?;
    human_path(s)?;
    instructions(s)?;
    for (i, p) in s.predicates.iter().enumerate() {
        predicate(s, &format!("predicates[{i}]"), p)?;
    }
    if let Some(t) = s.time_limit_s {
        positive("time_limit_s", t)?;
    }
    for (i, c) in s.classes.iter().enumerate() {
        if vocab::fold(&c.name).is_empty() {
            fail(format!("classes[{i}].name"), "a class needs a name")?;
        }
    }
    Ok(())
}

fn header(s: &Scenario) -> Check {
    if s.format != SCENARIO_FORMAT {
        fail("format", format!("is `{}`, expected `{SCENARIO_FORMAT}`", s.format))?;
    }
    if s.version != SCENARIO_VERSION {
        fail(
            "version",
            format!("version {} is not supported (expected {SCENARIO_VERSION})", s.version),
        )?;
    }
    let ok = |c: char| c.is_ascii_alphanumeric() || c == '-' || c == '_';
    if s.id.is_empty() || !s.id.chars().all(ok) {
        fail(
            "id",
            format!("`{}` must be letters, digits, `-` or `_` (it names output files)", s.id),
        )?;
    }
    Ok(())
}

fn finite_point(field: &str, p: P2) -> Check {
    if !(p[0].is_finite() && p[1].is_finite()) {
        return fail(field, format!("{} is not a finite point", show(p)));
    }
    Ok(())
}

fn positive(field: &str, v: f64) -> Check {
    if !(v.is_finite() && v > 0.0) {
        return fail(field, format!("must be a positive number, found {v}"));
    }
    Ok(())
}

fn extent(s: &Scenario) -> Check {
    let [x0, y0, x1, y1] = s.world.extent;
    if ![x0, y0, x1, y1].iter().all(|v| v.is_finite()) || x0 >= x1 || y0 >= y1 {
        return fail(
            "world.extent",
            "must be [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax",
        );
    }
    if (x1 - x0) * (y1 - y0) > 250_000.0 {
        return fail(
            "world.extent",
            "is larger than 250,000 m^2 (500 m x 500 m), the simulator's limit",
        );
    }
    Ok(())
}

fn polygon(field: &str, points: &[[f64; 2]]) -> Check {
    if points.len() < 3 {
        return fail(
            field,
            format!("a polygon needs at least 3 vertices, found {}", points.len()),
        );
    }
    for (k, p) in points.iter().enumerate() {
        finite_point(&format!("{field}[{k}]"), *p)?;
    }
    let poly = Polygon::new(points.to_vec());
    if let Some((i, j)) = poly.self_crossing() {
        let n = points.len();
        return fail(
            field,
            format!(
                "the polygon crosses itself: edge {i} ({} to {}) meets edge {j} ({} to {}); list the vertices in order around the outline",
                show(points[i]),
                show(points[(i + 1) % n]),
                show(points[j]),
                show(points[(j + 1) % n])
            ),
        );
    }
    if poly.signed_area().abs() < 1e-9 {
        return fail(
            field,
            "the polygon has no area (its vertices are collinear or repeated)",
        );
    }
    Ok(())
}

fn centre_line(field: &str, points: &[[f64; 2]]) -> Check {
    if points.len() < 2 {
        return fail(field, "a centre line needs at least 2 points");
    }
    for (k, p) in points.iter().enumerate() {
        finite_point(&format!("{field}[{k}]"), *p)?;
    }
    if points.windows(2).any(|w| distance(w[0], w[1]) < 1e-6) {
        return fail(field, "two consecutive points of the centre line coincide");
    }
    Ok(())
}

fn object(i: usize, o: &super::Object) -> Check {
    let field = format!("world.objects[{i}]");
    let [x0, y0, x1, y1] = o.footprint;
    if ![x0, y0, x1, y1].iter().all(|v| v.is_finite()) || x0 >= x1 || y0 >= y1 {
        return fail(
            format!("{field}.footprint"),
            "must be [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax",
        );
    }
    if !(o.height.is_finite() && o.height >= 0.0) {
        return fail(
            format!("{field}.height"),
            format!("must be 0 or more metres, found {}", o.height),
        );
    }
    if o.class.trim().is_empty() {
        return fail(format!("{field}.class"), "an object needs a class");
    }
    Ok(())
}

/// Names must be unique among regions and among objects.
fn names(s: &Scenario) -> Check {
    let regions = s.world.regions.iter().filter_map(|r| r.name.as_deref());
    duplicates("world.regions", regions)?;
    let objects = s.world.objects.iter().filter_map(|o| o.name.as_deref());
    duplicates("world.objects", objects)
}

fn duplicates<'a>(field: &str, names: impl Iterator<Item = &'a str>) -> Check {
    let mut seen: Vec<&str> = Vec::new();
    for n in names {
        if seen.contains(&n) {
            return fail(field, format!("two entries are named `{n}`; names must be unique"));
        }
        seen.push(n);
    }
    Ok(())
}

/// A solid thing: `(what, field, shape)`.
enum Solid {
    Wall(Polygon),
    Object(Aabb),
}

fn solids(s: &Scenario) -> Vec<(String, Solid)> {
    let walls = s.world.walls.iter().enumerate().map(|(i, w)| {
        let name = w.name.as_deref().map_or(String::new(), |n| format!(" `{n}`"));
        (format!("wall{name} (world.walls[{i}])"), Solid::Wall(w.polygon()))
    });
    let objects = s.world.objects.iter().enumerate().filter(|(_, o)| !o.traversable);
    let objects = objects.map(|(i, o)| {
        (
            format!("object `{}` (world.objects[{i}])", o.label()),
            Solid::Object(o.aabb()),
        )
    });
    walls.chain(objects).collect()
}

/// Checks that a point lies in the world and clear of every solid thing by the robot's
/// inscribed radius.
fn clear(s: &Scenario, field: &str, what: &str, p: P2) -> Check {
    finite_point(field, p)?;
    if !Aabb::of(s.world.extent).contains(p) {
        return fail(field, format!("the {what} {} lies outside world.extent", show(p)));
    }
    let radius = Footprint::SCOUT_2_0.width_m / 2.0;
    for (name, solid) in solids(s) {
        let (inside, d) = match &solid {
            Solid::Wall(poly) => (poly.contains(p), poly.distance(p)),
            Solid::Object(b) => (b.contains(p), b.distance(p)),
        };
        if inside {
            return fail(field, format!("the {what} {} lies inside {name}", show(p)));
        }
        if d < radius {
            return fail(
                field,
                format!(
                    "the {what} {} is {d:.2} m from {name}: the robot's footprint (0.70 m wide) cannot stand there",
                    show(p)
                ),
            );
        }
    }
    Ok(())
}

fn task(s: &Scenario) -> Check {
    let st = s.robot.start;
    if !st.yaw_deg.is_finite() {
        return fail("robot.start.yaw_deg", "must be a finite number of degrees");
    }
    clear(s, "robot.start", "start", [st.x, st.y])?;
    clear(s, "robot.goal", "goal", s.robot.goal)?;
    if distance([st.x, st.y], s.robot.goal) < 1.0 {
        return fail("robot.goal", "the goal is less than 1 m from the start");
    }
    Ok(())
}

fn human_path(s: &Scenario) -> Check {
    let path = &s.human_path;
    if path.is_empty() {
        return fail(
            "human_path",
            "the human reference path is empty: give the operator's [x, y, speed_mps] waypoints",
        );
    }
    if path.len() < 2 {
        return fail("human_path", "the human reference path needs at least 2 waypoints");
    }
    for (k, w) in path.iter().enumerate() {
        if !w.iter().all(|v| v.is_finite()) || w[2] < 0.0 {
            return fail(
                format!("human_path[{k}]"),
                "a waypoint is [x, y, speed_mps] with finite numbers and a speed of 0 or more",
            );
        }
    }
    let ends = [
        (
            "human_path[0]",
            [path[0][0], path[0][1]],
            [s.robot.start.x, s.robot.start.y],
            "start",
        ),
        (
            "human_path",
            [path[path.len() - 1][0], path[path.len() - 1][1]],
            s.robot.goal,
            "goal",
        ),
    ];
    for (field, p, q, what) in ends {
        if distance(p, q) > super::GOAL_TOLERANCE_M {
            return fail(
                field,
                format!(
                    "the human path must begin at the start and end at the goal: {} is {:.2} m from the {what}",
                    show(p),
                    distance(p, q)
                ),
            );
        }
    }
    if path.iter().skip(1).all(|w| w[2] == 0.0) {
        return fail("human_path", "every speed is 0: the operator never moves");
    }
    Ok(())
}

fn instructions(s: &Scenario) -> Check {
    for (i, t) in s.instructions.offline.iter().enumerate() {
        sentence(&format!("instructions.offline[{i}]"), t)?;
    }
    for (i, OnlineInstruction { text, when }) in s.instructions.online.iter().enumerate() {
        let field = format!("instructions.online[{i}]");
        sentence(&format!("{field}.text"), text)?;
        if let Trigger::Near { name, within_m } = when {
            positive(&format!("{field}.when.near.within_m"), *within_m)?;
            if s.object(name).is_none() && s.region(name).is_none() {
                return fail(format!("{field}.when.near.name"), unknown(s, "object or region", name));
            }
        }
    }
    Ok(())
}

fn sentence(field: &str, text: &str) -> Check {
    if text.trim().is_empty() {
        return fail(field, "an instruction is empty");
    }
    if text.contains(['\n', '[', ']', '#']) {
        return fail(
            field,
            "an instruction is one line without `[`, `]` or `#` (they mean sections and comments)",
        );
    }
    Ok(())
}

/// Says that a name is unknown and lists the known ones.
fn unknown(s: &Scenario, what: &str, name: &str) -> String {
    let mut known: Vec<String> = Vec::new();
    if what.contains("region") {
        known.extend(s.world.regions.iter().map(|r| r.label().to_string()));
    }
    if what.contains("object") {
        known.extend(s.world.objects.iter().map(|o| o.label().to_string()));
    }
    let known = if known.is_empty() {
        "none".to_string()
    } else {
        known.join("`, `")
    };
    format!("no {what} is named `{name}` (a name, or a class only one of them has); known: `{known}`")
}

fn predicate(s: &Scenario, field: &str, p: &Predicate) -> Check {
    let region = |name: &str| match s.region(name) {
        Some(_) => Ok(()),
        None => fail(format!("{field}.region"), unknown(s, "region", name)),
    };
    let object = |name: &str| match s.object(name) {
        Some(_) => Ok(()),
        None => fail(format!("{field}.object"), unknown(s, "object", name)),
    };
    match p {
        Predicate::SideOfRegion { region: r, .. } | Predicate::AvoidRegion { region: r } => region(r),
        Predicate::MinSpeedIn { region: r, min_mps } => {
            region(r)?;
            positive(&format!("{field}.min_mps"), *min_mps)
        }
        Predicate::MaxSpeedIn { region: r, max_mps } => {
            region(r)?;
            positive(&format!("{field}.max_mps"), *max_mps)
        }
        Predicate::AvoidObject { object: o }
        | Predicate::PassObject { object: o, .. }
        | Predicate::ThroughObject { object: o } => object(o),
        Predicate::MaxSpeedNear {
            object: o,
            radius_m,
            max_mps,
        } => {
            object(o)?;
            positive(&format!("{field}.radius_m"), *radius_m)?;
            positive(&format!("{field}.max_mps"), *max_mps)
        }
        Predicate::ReachGoal { tolerance_m } => positive(&format!("{field}.tolerance_m"), *tolerance_m),
        Predicate::NoCollision => Ok(()),
    }
}
