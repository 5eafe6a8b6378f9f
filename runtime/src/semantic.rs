//! The semantic layer: stated or inferred traversability written into object boxes, and
//! its fusion with geometry (`I` in the paper).

use crate::cells::{rect_rows, rect_rows_mut, CellRect};
use crate::output::TraversabilitySource;
use crate::program::{Kind, Mode, ObjectRule, SemanticOp};

/// `C_sem` where geometry stands.
pub const NONE: u8 = 0;
/// `C_sem` of a box forced free.
pub const FREE: u8 = 1;
/// `C_sem` of a box forced lethal.
pub const LETHAL: u8 = 2;

/// Returns the mean geometric cost over a rectangle of cells.
pub fn mean_geo(geo: &[u8], width: usize, rect: CellRect) -> f64 {
    let sum: u64 = rect_rows(geo, width, rect)
        .map(|row| row.iter().map(|v| u64::from(*v)).sum::<u64>())
        .sum();
    sum as f64 / rect.len() as f64
}

/// Returns whether an object is traversable at this tick, and how that was decided.
///
/// A stated traversability holds. Otherwise, in the default mode, a solid obstacle or an
/// agent (an unknown class is lowered as a solid obstacle) is non-traversable whatever
/// LiDAR saw; a region or soft obstacle, and every object in the paper mode, is inferred:
/// non-traversable when its mean geometric cost exceeds `tau` (a box covering no cell has
/// no mean and is inferred traversable).
pub fn traversability(
    semantic: &SemanticOp,
    kind: Kind,
    mean: Option<f64>,
    tau: f64,
    mode: Mode,
) -> (bool, TraversabilitySource) {
    match (semantic, mode) {
        (SemanticOp::Stated { value, .. }, _) => (*value, TraversabilitySource::Stated),
        (SemanticOp::Infer, Mode::Default) if kind.is_solid() => (false, TraversabilitySource::Kind),
        (SemanticOp::Infer, _) => (mean.is_none_or(|m| m <= tau), TraversabilitySource::Inferred),
    }
}

/// Returns the `C_sem` value of an object's box (`rule` is `None` for a class no rule names).
///
/// Default mode: 2 when non-traversable, 1 only for a soft obstacle stated traversable,
/// else 0. Paper mode: 1 inside every traversable box, stated or inferred.
pub fn semantic_value(rule: Option<&ObjectRule>, traversable: bool, mode: Mode) -> u8 {
    if !traversable {
        return LETHAL;
    }
    let Some(rule) = rule else {
        // A class no rule names has no effect when it is traversable (geometry stands).
        return NONE;
    };
    let stated_yes = matches!(rule.semantic, SemanticOp::Stated { value: true, .. });
    match mode {
        Mode::Paper => FREE,
        Mode::Default if stated_yes && rule.kind == Kind::SoftObstacle => FREE,
        Mode::Default => NONE,
    }
}

/// Writes a value into a rectangle where it exceeds what is there (2 over 1 over 0).
pub fn paint_max(sem: &mut [u8], width: usize, rect: CellRect, value: u8) {
    for row in rect_rows_mut(sem, width, rect) {
        row.iter_mut().for_each(|c| *c = (*c).max(value));
    }
}

/// Fuses geometry with semantics: `I = C_geo` where `C_sem = 0`, 100 where 1, 255 where 2.
pub fn fuse(geo: &[u8], sem: &[u8], fused: &mut [u8]) {
    for ((i, g), s) in fused.iter_mut().zip(geo).zip(sem) {
        let keep = u8::from(*s == NONE).wrapping_neg();
        let free = u8::from(*s == FREE).wrapping_neg();
        let lethal = u8::from(*s >= LETHAL).wrapping_neg();
        *i = (*g & keep) | (100 & free) | lethal;
    }
}
