//! Invariants of a layer program, checked when it is loaded and when a runtime is built.

use crate::gradient::boundary_costs;
use crate::labels::normalize;
use crate::program::{
    DirectionalOp, ObjectRule, Params, Program, ProgramError, Speed, VelocityOp, Vocabulary, MAX_ROBOT_RADIUS_M,
    PROGRAM_FORMAT, PROGRAM_VERSION,
};

/// Tolerance when comparing a stored cost with the one the parameters imply (floor or round).
const COST_TOLERANCE: f64 = 1.0;

impl Program {
    /// Checks every invariant the runtime relies on; the first broken one is reported.
    pub fn validate(&self) -> Result<(), ProgramError> {
        if self.format != PROGRAM_FORMAT {
            return Err(ProgramError::Format(self.format.clone()));
        }
        if self.version != PROGRAM_VERSION {
            return Err(ProgramError::Version(self.version));
        }
        self.params.validate()?;
        validate_vocabulary(&self.vocabulary)?;
        validate_objects(self)?;
        match &self.robot.velocity {
            Some(op) => validate_velocity(op, &self.params).map_err(|m| invalid(format!("robot: {m}"))),
            None => Ok(()),
        }
    }
}

impl Params {
    /// Checks ranges and orderings of the parameters.
    pub fn validate(&self) -> Result<(), ProgramError> {
        let p = self;
        let named = [
            ("alpha", p.alpha),
            ("margin", p.margin_m),
            ("tau", p.tau),
            ("c_min", p.c_min),
            ("c_max", p.c_max),
            ("speed.slow", p.speed_slow_mps),
            ("speed.normal", p.speed_normal_mps),
            ("speed.fast", p.speed_fast_mps),
            ("max_speed", p.max_speed_mps),
            ("z_min", p.z_min_m),
            ("h_max", p.h_max_m),
            ("robot_radius", p.robot_radius_m),
        ];
        if let Some((name, v)) = named.iter().find(|(_, v)| !v.is_finite()) {
            return Err(invalid(format!("parameter `{name}` is {v}, not a finite number")));
        }
        check_ranges(p).map_err(invalid)
    }
}

fn check_ranges(p: &Params) -> Result<(), String> {
    // Messages are built only on failure: validation runs every tick and must not allocate.
    let fail = |cond: bool, msg: &dyn Fn() -> String| if cond { Err(msg()) } else { Ok(()) };
    fail(p.alpha <= 0.0, &|| {
        format!("`alpha` must be greater than 0, got {}", p.alpha)
    })?;
    fail(p.margin_m < 0.0, &|| {
        format!("`margin` must not be negative, got {} m", p.margin_m)
    })?;
    fail(p.c_min < 0.0, &|| {
        format!("`c_min` must be at least 0, got {}", p.c_min)
    })?;
    fail(p.c_max > 255.0, &|| {
        format!("`c_max` must be at most 255, got {}", p.c_max)
    })?;
    fail(p.c_min >= p.c_max, &|| {
        format!("`c_min` ({}) must be less than `c_max` ({})", p.c_min, p.c_max)
    })?;
    let speeds = [p.speed_slow_mps, p.speed_normal_mps, p.speed_fast_mps, p.max_speed_mps];
    fail(speeds.iter().any(|s| *s <= 0.0), &|| {
        "speeds must be greater than 0 m/s".to_string()
    })?;
    fail(
        p.speed_slow_mps > p.speed_normal_mps || p.speed_normal_mps > p.speed_fast_mps,
        &|| {
            format!(
                "speeds must satisfy slow <= normal <= fast, got {} / {} / {} m/s",
                p.speed_slow_mps, p.speed_normal_mps, p.speed_fast_mps
            )
        },
    )?;
    fail(p.z_min_m >= p.h_max_m, &|| {
        format!("`z_min` ({} m) must be below `h_max` ({} m)", p.z_min_m, p.h_max_m)
    })?;
    fail(p.robot_radius_m < 0.0, &|| {
        format!("`robot_radius` must not be negative, got {} m", p.robot_radius_m)
    })?;
    fail(p.robot_radius_m > MAX_ROBOT_RADIUS_M, &|| {
        format!(
            "`robot_radius` must be at most {MAX_ROBOT_RADIUS_M} m, got {} m",
            p.robot_radius_m
        )
    })
}

/// Returns the lower-case name of an enum value, as the program's files spell it.
fn lower<T: std::fmt::Debug>(value: T) -> String {
    format!("{value:?}")
        .to_lowercase()
        .replace("softobstacle", "soft_obstacle")
        .replace("solidobstacle", "solid_obstacle")
}

fn invalid(message: String) -> ProgramError {
    ProgramError::Invalid(message)
}

fn validate_vocabulary(vocabulary: &Vocabulary) -> Result<(), ProgramError> {
    for (i, entry) in vocabulary.classes.iter().enumerate() {
        if entry.name.trim().is_empty() {
            return Err(invalid(format!("vocabulary class {i} has an empty name")));
        }
        if let Some(other) = vocabulary.classes.iter().take(i).find(|o| o.name == entry.name) {
            return Err(invalid(format!("vocabulary class `{}` appears twice", other.name)));
        }
    }
    check_label_collisions(vocabulary)
}

/// Rejects a detector label that two classes claim (after case and whitespace folding).
fn check_label_collisions(vocabulary: &Vocabulary) -> Result<(), ProgramError> {
    let mut seen: Vec<(String, &str)> = Vec::new();
    for entry in &vocabulary.classes {
        let names = std::iter::once(&entry.name).chain(entry.labels.iter());
        let mut own: Vec<String> = names.map(|l| normalize(l)).collect();
        own.sort();
        own.dedup();
        for label in own {
            if let Some((_, owner)) = seen.iter().find(|(l, _)| *l == label) {
                return Err(invalid(format!(
                    "label `{label}` resolves to both `{owner}` and `{}`",
                    entry.name
                )));
            }
            seen.push((label, entry.name.as_str()));
        }
    }
    Ok(())
}

fn validate_objects(program: &Program) -> Result<(), ProgramError> {
    for (i, rule) in program.objects.iter().enumerate() {
        let here = |m: String| invalid(format!("objects[{i}] (`{}`): {m}", rule.class));
        if program.objects.iter().take(i).any(|o| o.class == rule.class) {
            return Err(here("the class has two rules".into()));
        }
        validate_rule(rule, program).map_err(here)?;
    }
    Ok(())
}

fn validate_rule(rule: &ObjectRule, program: &Program) -> Result<(), String> {
    let entry = program.vocabulary.classes.iter().find(|e| e.name == rule.class);
    let entry = entry.ok_or_else(|| "the class is not in the vocabulary".to_string())?;
    if entry.kind != rule.kind {
        return Err(format!(
            "kind `{}` differs from the vocabulary's `{}`",
            lower(rule.kind),
            lower(entry.kind)
        ));
    }
    if let Some(op) = &rule.directional {
        validate_directional(op, &program.params)?;
    }
    match &rule.velocity {
        Some(op) => validate_velocity(op, &program.params),
        None => Ok(()),
    }
}

fn validate_directional(op: &DirectionalOp, params: &Params) -> Result<(), String> {
    if !(op.alpha.is_finite() && op.alpha > 0.0) {
        return Err(format!(
            "directional alpha must be a finite number above 0, got {}",
            op.alpha
        ));
    }
    if op.mode != params.mode {
        return Err(format!(
            "directional mode `{}` differs from the program's mode `{}`",
            lower(op.mode),
            lower(params.mode)
        ));
    }
    let (c1, c2, c3) = boundary_costs(op.side, params.c_min, params.c_max);
    let close = |a: f64, b: f64| (a - b).abs() <= COST_TOLERANCE;
    if close(op.c1, c1) && close(op.c2, c2) && close(op.c3, c3) {
        return Ok(());
    }
    Err(format!(
        "boundary costs ({}, {}, {}) do not match side `{}` with c_min {} and c_max {} (expected ({c1}, {c2}, {c3}))",
        op.c1,
        op.c2,
        op.c3,
        lower(op.side),
        params.c_min,
        params.c_max
    ))
}

fn validate_velocity(op: &VelocityOp, params: &Params) -> Result<(), String> {
    if !(op.target_mps.is_finite() && op.target_mps > 0.0) {
        return Err(format!("target speed must be above 0 m/s, got {}", op.target_mps));
    }
    let expected = match op.speed {
        Speed::Slow => params.c_min,
        Speed::Normal => (params.c_min + params.c_max) / 2.0,
        Speed::Fast => params.c_max,
    };
    if (f64::from(op.cost) - expected).abs() <= COST_TOLERANCE {
        return Ok(());
    }
    Err(format!(
        "velocity cost {} does not match speed `{}` (expected {expected})",
        op.cost,
        lower(op.speed)
    ))
}
