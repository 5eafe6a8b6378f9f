//! A small line chart drawn on the export crate's canvas: linear axes with ticks and
//! grid lines, solid or dashed lines with optional square markers, a legend, in the
//! built-in 5 x 7 font. Enough for the benchmark's figures; no plotting crate.

use export::colormap::Rgb;
use export::draw::Canvas;
use export::font;

/// Background.
pub const PAPER: Rgb = [255, 255, 255];
/// Axes and text.
pub const INK: Rgb = [30, 30, 30];
/// Grid lines.
pub const GRID: Rgb = [225, 225, 225];
/// Font scale of labels.
pub const TEXT_SCALE: u32 = 2;

/// A linear axis from `lo` to `hi` with labelled ticks.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The value at the start of the axis.
    pub lo: f64,
    /// The value at its end.
    pub hi: f64,
    /// Where the ticks are, with their labels.
    pub ticks: Vec<(f64, String)>,
    /// The axis' name.
    pub label: String,
}

impl Axis {
    /// The axis from 0 to a "nice" value at least `max` (1, 2, 2.5 or 5 times a power of
    /// ten per step, about `target` steps), its ticks labelled with the step's decimals.
    pub fn nice_from_zero(max: f64, target: usize, label: &str) -> Self {
        let max = if max.is_finite() && max > 0.0 { max } else { 1.0 };
        let step = nice_step(max / target.max(1) as f64);
        let n = (max / step - 1e-9).ceil().max(1.0) as usize;
        let decimals = decimals(step);
        let ticks = (0..=n)
            .map(|k| {
                let v = k as f64 * step;
                (v, format!("{v:.decimals$}"))
            })
            .collect();
        Self {
            lo: 0.0,
            hi: n as f64 * step,
            ticks,
            label: label.to_string(),
        }
    }

    /// Where `v` falls between `a` (at `lo`) and `b` (at `hi`), in pixels.
    pub fn map(&self, v: f64, a: f64, b: f64) -> f64 {
        let span = self.hi - self.lo;
        let f = if span == 0.0 { 0.0 } else { (v - self.lo) / span };
        a + f * (b - a)
    }
}

/// The smallest of 1, 2, 2.5, 5 x 10^k at least `raw`.
pub fn nice_step(raw: f64) -> f64 {
    let raw = if raw.is_finite() && raw > 0.0 { raw } else { 1.0 };
    let power = 10f64.powf(raw.log10().floor());
    let m = [1.0, 2.0, 2.5, 5.0, 10.0]
        .into_iter()
        .find(|m| m * power >= raw * (1.0 - 1e-9))
        .unwrap_or(10.0);
    m * power
}

fn decimals(step: f64) -> usize {
    (0..4)
        .find(|&d| {
            let scaled = step * 10f64.powi(d as i32);
            (scaled - scaled.round()).abs() < 1e-6
        })
        .unwrap_or(4)
}

/// How a line is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    /// Unbroken.
    Solid,
    /// 10 pixels on, 6 off.
    Dashed,
}

/// One line of a chart. A point with a NaN coordinate breaks the line there.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Its name in the legend.
    pub label: String,
    /// Its colour.
    pub colour: Rgb,
    /// Its points `[x, y]` in axis units.
    pub points: Vec<[f64; 2]>,
    /// How the line is drawn.
    pub stroke: Stroke,
    /// Line width, pixels.
    pub width: i64,
    /// Whether each point gets a square marker.
    pub markers: bool,
}

/// Side of a point's square marker, pixels.
pub const MARKER_PX: i64 = 9;

/// A chart: title, axes and lines.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// Above the plot.
    pub title: String,
    /// The horizontal axis.
    pub x: Axis,
    /// The vertical axis.
    pub y: Axis,
    /// The lines, drawn widest first, then in order (the last on top).
    pub series: Vec<Series>,
}

/// Where a chart's plot area lies on the canvas, pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Area {
    /// Left edge.
    pub left: f64,
    /// Top edge.
    pub top: f64,
    /// Right edge.
    pub right: f64,
    /// Bottom edge.
    pub bottom: f64,
}

/// Room around a plot area for the title, tick labels and axis names, pixels.
pub const MARGIN_LEFT: i64 = 80;
/// See [`MARGIN_LEFT`].
pub const MARGIN_TOP: i64 = 60;
/// See [`MARGIN_LEFT`].
pub const MARGIN_RIGHT: i64 = 24;
/// See [`MARGIN_LEFT`].
pub const MARGIN_BOTTOM: i64 = 64;

impl Chart {
    /// The plot area of the chart drawn in the box `(x, y, w, h)`.
    pub fn area(x: i64, y: i64, w: i64, h: i64) -> Area {
        Area {
            left: (x + MARGIN_LEFT) as f64,
            top: (y + MARGIN_TOP) as f64,
            right: (x + w - MARGIN_RIGHT) as f64,
            bottom: (y + h - MARGIN_BOTTOM) as f64,
        }
    }

    /// The pixel of a point `[x, y]` in the plot area `a` (`y` grows downwards).
    pub fn pixel(&self, a: &Area, p: [f64; 2]) -> (f64, f64) {
        (self.x.map(p[0], a.left, a.right), self.y.map(p[1], a.bottom, a.top))
    }

    /// Draws the chart in the box `(x, y, w, h)` and returns its plot area.
    pub fn draw(&self, canvas: &mut Canvas, x: i64, y: i64, w: i64, h: i64) -> Area {
        let a = Self::area(x, y, w, h);
        let s = i64::from(TEXT_SCALE);
        let text_h = i64::from(font::GLYPH_H) * s;
        let (l, t, r, b) = (a.left as i64, a.top as i64, a.right as i64, a.bottom as i64);
        for (v, label) in &self.y.ticks {
            let py = self.y.map(*v, a.bottom, a.top).round() as i64;
            canvas.fill_rect(l, py, r - l, 1, GRID);
            canvas.fill_rect(l - 6, py, 6, 1, INK);
            let tw = i64::from(font::text_width(label)) * s;
            canvas.text(l - 10 - tw, py - text_h / 2, label, TEXT_SCALE, INK);
        }
        for (v, label) in &self.x.ticks {
            let px = self.x.map(*v, a.left, a.right).round() as i64;
            canvas.fill_rect(px, t, 1, b - t, GRID);
            canvas.fill_rect(px, b, 1, 6, INK);
            let tw = i64::from(font::text_width(label)) * s;
            canvas.text(px - tw / 2, b + 10, label, TEXT_SCALE, INK);
        }
        canvas.fill_rect(l, t, 2, b - t + 1, INK);
        canvas.fill_rect(l, b, r - l + 1, 2, INK);
        let x_label_w = i64::from(font::text_width(&self.x.label)) * s;
        canvas.text(
            (l + r) / 2 - x_label_w / 2,
            b + 16 + text_h,
            &self.x.label,
            TEXT_SCALE,
            INK,
        );
        canvas.text(x + 8, t - 16 - text_h, &self.y.label, TEXT_SCALE, INK);
        let title_w = i64::from(font::text_width(&self.title)) * s;
        canvas.text((l + r) / 2 - title_w / 2, y + 6, &self.title, TEXT_SCALE, INK);
        // Wider lines first, so a thin line on the same values stays visible on top.
        let mut order: Vec<&Series> = self.series.iter().collect();
        order.sort_by_key(|s| std::cmp::Reverse(s.width));
        for series in order {
            self.draw_series(canvas, &a, series);
        }
        a
    }

    fn draw_series(&self, canvas: &mut Canvas, a: &Area, series: &Series) {
        let finite = |p: &[f64; 2]| p[0].is_finite() && p[1].is_finite();
        for pair in series.points.windows(2) {
            if finite(&pair[0]) && finite(&pair[1]) {
                let (p, q) = (self.pixel(a, pair[0]), self.pixel(a, pair[1]));
                match series.stroke {
                    Stroke::Solid => canvas.line(p, q, series.width, series.colour),
                    Stroke::Dashed => dashed(canvas, p, q, series.width, series.colour),
                }
            }
        }
        if series.markers {
            for p in series.points.iter().filter(|p| finite(p)) {
                let (px, py) = self.pixel(a, *p);
                let half = MARKER_PX / 2;
                let (cx, cy) = (px.round() as i64, py.round() as i64);
                canvas.fill_rect(cx - half, cy - half, MARKER_PX, MARKER_PX, series.colour);
            }
        }
    }
}

/// A dashed segment: 10 pixels drawn, 6 skipped, from `p`.
fn dashed(canvas: &mut Canvas, p: (f64, f64), q: (f64, f64), width: i64, colour: Rgb) {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let length = dx.hypot(dy);
    if length == 0.0 || !length.is_finite() {
        return;
    }
    let (on, period) = (10.0, 16.0);
    let mut s = 0.0;
    while s < length {
        let e = (s + on).min(length);
        let at = |u: f64| (p.0 + dx * u / length, p.1 + dy * u / length);
        canvas.line(at(s), at(e), width, colour);
        s += period;
    }
}

/// Draws a legend: one line per series (a short stroke in its colour, then its label),
/// from `(x, y)` downwards; returns the height used.
pub fn legend(canvas: &mut Canvas, x: i64, y: i64, series: &[&Series]) -> i64 {
    let s = i64::from(TEXT_SCALE);
    let row = i64::from(font::GLYPH_H) * s + 10;
    for (k, series) in series.iter().enumerate() {
        let cy = y + k as i64 * row + row / 2;
        let (a, b) = ((x as f64, cy as f64), ((x + 30) as f64, cy as f64));
        match series.stroke {
            Stroke::Solid => canvas.line(a, b, series.width.max(2), series.colour),
            Stroke::Dashed => dashed(canvas, a, b, series.width.max(2), series.colour),
        }
        if series.markers {
            canvas.fill_rect(
                x + 15 - MARKER_PX / 2,
                cy - MARKER_PX / 2,
                MARKER_PX,
                MARKER_PX,
                series.colour,
            );
        }
        let th = i64::from(font::GLYPH_H) * s;
        canvas.text(x + 40, cy - th / 2, &series.label, TEXT_SCALE, INK);
    }
    series.len() as i64 * row
}

/// The width in pixels of the widest legend entry.
pub fn legend_width(series: &[&Series]) -> i64 {
    let s = i64::from(TEXT_SCALE);
    let widest = series.iter().map(|x| font::text_width(&x.label)).max().unwrap_or(0);
    40 + i64::from(widest) * s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_steps_are_one_two_two_and_a_half_or_five_times_a_power_of_ten() {
        assert_eq!(nice_step(0.3), 0.5);
        assert_eq!(nice_step(0.25), 0.25);
        assert_eq!(nice_step(1.0), 1.0);
        assert_eq!(nice_step(1.2), 2.0);
        assert_eq!(nice_step(3.7), 5.0);
        assert_eq!(nice_step(7.0), 10.0);
        assert_eq!(nice_step(42.0), 50.0);
    }

    #[test]
    fn an_axis_from_zero_covers_the_maximum_with_round_ticks() {
        let a = Axis::nice_from_zero(1.5, 6, "v");
        assert_eq!(a.hi, 1.5);
        assert_eq!(a.ticks.first().unwrap(), &(0.0, "0.00".to_string()));
        assert_eq!(a.ticks.last().unwrap(), &(1.5, "1.50".to_string()));
        let d = Axis::nice_from_zero(23.4, 5, "s");
        assert_eq!((d.hi, d.ticks.len()), (25.0, 6));
        assert_eq!(d.ticks[1], (5.0, "5".to_string()));
        let empty = Axis::nice_from_zero(0.0, 5, "nothing");
        assert!(empty.hi > 0.0);
    }

    #[test]
    fn axis_values_map_linearly_onto_pixels() {
        let a = Axis {
            lo: 0.0,
            hi: 5.5,
            ticks: Vec::new(),
            label: String::new(),
        };
        assert_eq!(a.map(0.0, 100.0, 650.0), 100.0);
        assert_eq!(a.map(5.5, 100.0, 650.0), 650.0);
        assert_eq!(a.map(2.75, 100.0, 650.0), 375.0);
        // A vertical axis runs from the bottom up.
        assert_eq!(a.map(5.5, 400.0, 50.0), 50.0);
    }

    #[test]
    fn markers_land_on_the_points_in_the_series_colour() {
        let chart = Chart {
            title: "t".into(),
            x: Axis::nice_from_zero(4.0, 4, "x"),
            y: Axis::nice_from_zero(1.0, 5, "y"),
            series: vec![Series {
                label: "a".into(),
                colour: [200, 10, 10],
                points: vec![[1.0, 0.2], [3.0, f64::NAN], [4.0, 0.9]],
                stroke: Stroke::Dashed,
                width: 2,
                markers: true,
            }],
        };
        let mut canvas = Canvas::new(500, 400, PAPER);
        let area = chart.draw(&mut canvas, 0, 0, 500, 400);
        let colour = |(x, y): (f64, f64)| {
            let i = (y.round() as usize * 500 + x.round() as usize) * 3;
            [canvas.rgb[i], canvas.rgb[i + 1], canvas.rgb[i + 2]]
        };
        assert_eq!(colour(chart.pixel(&area, [1.0, 0.2])), [200, 10, 10]);
        assert_eq!(colour(chart.pixel(&area, [4.0, 0.9])), [200, 10, 10]);
        // The NaN point breaks the line: nothing is drawn halfway between 1 and 4.
        assert_ne!(colour(chart.pixel(&area, [2.5, 0.55])), [200, 10, 10]);
        assert_eq!(chart.pixel(&area, [0.0, 0.0]), (area.left, area.bottom));
        assert_eq!(chart.pixel(&area, [4.0, 1.0]), (area.right, area.top));
    }
}
