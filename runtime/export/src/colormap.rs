//! Colour maps for layer pictures: viridis for costs and speeds (perceptually uniform,
//! readable in grey and by colour-blind viewers), distinct colours for lethal cells, for
//! cells no rule covers, for semantic values and for masks.

use crate::layer::LayerKind;

/// An RGB colour.
pub type Rgb = [u8; 3];

/// Lethal cells (255 in a cost layer, 2 in the semantic layer): red, absent from viridis.
pub const LETHAL: Rgb = [220, 30, 40];
/// Cells no rule covers in `dir`, `vel`, `kin`: neutral grey.
pub const NO_RULE: Rgb = [150, 150, 150];
/// Semantic 0 (geometry stands) and unset mask cells: near white.
pub const EMPTY: Rgb = [236, 236, 236];
/// Semantic 1 (forced free): green.
pub const FORCED_FREE: Rgb = [60, 170, 80];
/// Set mask cells: dark blue.
pub const MASK_SET: Rgb = [30, 70, 160];
/// The robot marker: magenta.
pub const ROBOT: Rgb = [255, 0, 255];
/// The path polyline: orange.
pub const PATH: Rgb = [255, 150, 0];
/// Object box outlines and legend text: white.
pub const WHITE: Rgb = [255, 255, 255];
/// Outline borders: black.
pub const BLACK: Rgb = [0, 0, 0];
/// Legend panel background: dark grey.
pub const PANEL: Rgb = [32, 32, 36];

/// Viridis sampled at t = 0, 1/8, ..., 1 (matplotlib's table).
const VIRIDIS: [Rgb; 9] = [
    [68, 1, 84],
    [71, 44, 122],
    [59, 81, 139],
    [44, 113, 142],
    [33, 144, 141],
    [39, 173, 129],
    [92, 200, 99],
    [170, 220, 50],
    [253, 231, 37],
];

/// Returns viridis at `t` in [0, 1] (clamped), linearly interpolated between samples.
pub fn viridis(t: f64) -> Rgb {
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
    let pos = t * (VIRIDIS.len() - 1) as f64;
    let i = (pos.floor() as usize).min(VIRIDIS.len() - 2);
    let f = pos - i as f64;
    // `i` is at most the second last sample.
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    let ([ar, ag, ab], [br, bg, bb]) = (a, b);
    [mix(ar, br, f), mix(ag, bg, f), mix(ab, bb, f)]
}

/// Returns the channel `a + (b - a) f`, rounded.
fn mix(a: u8, b: u8, f: f64) -> u8 {
    (f64::from(a) + (f64::from(b) - f64::from(a)) * f)
        .round()
        .clamp(0.0, 255.0) as u8
}

/// Returns the colour of a cell value; `ruled` is false where the layer's rule mask is unset.
pub fn color_of(kind: LayerKind, value: u8, ruled: bool) -> Rgb {
    match kind {
        _ if !ruled => NO_RULE,
        LayerKind::Cost if value == 255 => LETHAL,
        LayerKind::Cost => viridis(f64::from(value) / 254.0),
        LayerKind::Speed => viridis(f64::from(value) / 255.0),
        LayerKind::Semantic => match value {
            0 => EMPTY,
            1 => FORCED_FREE,
            _ => LETHAL,
        },
        LayerKind::Mask if value != 0 => MASK_SET,
        LayerKind::Mask => EMPTY,
    }
}
