//! A small RGB canvas with the drawing primitives the pictures need.

use crate::colormap::Rgb;
use crate::font;

/// An RGB image, row-major from the top row.
pub struct Canvas {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width * height * 3` bytes.
    pub rgb: Vec<u8>,
}

impl Canvas {
    /// Creates a canvas filled with one colour.
    pub fn new(width: u32, height: u32, fill: Rgb) -> Self {
        let n = width as usize * height as usize;
        Self {
            width,
            height,
            rgb: fill.iter().copied().cycle().take(n * 3).collect(),
        }
    }

    /// Sets one pixel; pixels outside the canvas are ignored.
    pub fn set(&mut self, x: i64, y: i64, c: Rgb) {
        if x < 0 || y < 0 || x >= i64::from(self.width) || y >= i64::from(self.height) {
            return;
        }
        let i = (y as usize * self.width as usize + x as usize) * 3;
        if let Some(px) = self.rgb.get_mut(i..i + 3) {
            px.copy_from_slice(&c);
        }
    }

    /// Fills the rectangle `[x, x + w) x [y, y + h)`, clipped to the canvas.
    pub fn fill_rect(&mut self, x: i64, y: i64, w: i64, h: i64, c: Rgb) {
        let (x0, y0) = (x.max(0), y.max(0));
        let x1 = (x + w).min(i64::from(self.width));
        let y1 = (y + h).min(i64::from(self.height));
        for yy in y0..y1 {
            for xx in x0..x1 {
                self.set(xx, yy, c);
            }
        }
    }

    /// Draws a rectangle outline `t` pixels thick, inside the rectangle.
    pub fn rect_outline(&mut self, x: i64, y: i64, w: i64, h: i64, t: i64, c: Rgb) {
        self.fill_rect(x, y, w, t, c);
        self.fill_rect(x, y + h - t, w, t, c);
        self.fill_rect(x, y, t, h, c);
        self.fill_rect(x + w - t, y, t, h, c);
    }

    /// Draws a line of square dots `t` pixels wide between two points.
    pub fn line(&mut self, a: (f64, f64), b: (f64, f64), t: i64, c: Rgb) {
        // Only the part on the canvas (widened by the thickness) is drawn, so a segment
        // reaching far off the picture costs no more than one across it.
        let margin = t as f64;
        let bounds = (
            -margin,
            -margin,
            f64::from(self.width) + margin,
            f64::from(self.height) + margin,
        );
        let Some((a, b)) = clip(a, b, bounds) else { return };
        let steps = (b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil().clamp(1.0, 1e6) as i64;
        for s in 0..=steps {
            let f = s as f64 / steps as f64;
            let x = (a.0 + (b.0 - a.0) * f).round() as i64;
            let y = (a.1 + (b.1 - a.1) * f).round() as i64;
            self.fill_rect(x - t / 2, y - t / 2, t, t, c);
        }
    }

    /// Fills a triangle (pixel centres inside or on its edges).
    pub fn fill_triangle(&mut self, p: [(f64, f64); 3], c: Rgb) {
        let xs = p.map(|q| q.0);
        let ys = p.map(|q| q.1);
        let (x0, x1) = (min3(xs).floor() as i64, max3(xs).ceil() as i64);
        let (y0, y1) = (min3(ys).floor() as i64, max3(ys).ceil() as i64);
        for y in y0.max(0)..=y1.min(i64::from(self.height)) {
            for x in x0.max(0)..=x1.min(i64::from(self.width)) {
                if inside(p, (x as f64 + 0.5, y as f64 + 0.5)) {
                    self.set(x, y, c);
                }
            }
        }
    }

    /// Draws a circle outline of radius `r` pixels.
    pub fn circle(&mut self, centre: (f64, f64), r: f64, c: Rgb) {
        let n = (r * 8.0).clamp(16.0, 4096.0) as i64;
        for k in 0..n {
            let a = k as f64 / n as f64 * std::f64::consts::TAU;
            self.set(
                (centre.0 + r * a.cos()).round() as i64,
                (centre.1 + r * a.sin()).round() as i64,
                c,
            );
        }
    }

    /// Draws text with its top-left corner at `(x, y)`, each font pixel `scale` pixels wide.
    pub fn text(&mut self, x: i64, y: i64, text: &str, scale: u32, c: Rgb) {
        let s = i64::from(scale.max(1));
        for (k, ch) in text.chars().enumerate() {
            let rows = font::glyph(ch);
            let gx = x + k as i64 * i64::from(font::ADVANCE) * s;
            for fy in 0..font::GLYPH_H {
                for fx in 0..font::GLYPH_W {
                    if font::pixel(&rows, fx, fy) {
                        self.fill_rect(gx + i64::from(fx) * s, y + i64::from(fy) * s, s, s, c);
                    }
                }
            }
        }
    }

    /// Draws text on a filled background box with a one-pixel margin scaled by `scale`.
    pub fn label(&mut self, x: i64, y: i64, text: &str, scale: u32, fg: Rgb, bg: Rgb) {
        let s = i64::from(scale.max(1));
        let w = i64::from(font::text_width(text)) * s;
        let h = i64::from(font::GLYPH_H) * s;
        self.fill_rect(x - s, y - s, w + 2 * s, h + 2 * s, bg);
        self.text(x, y, text, scale, fg);
    }
}

/// Returns the smallest of three numbers.
fn min3([a, b, c]: [f64; 3]) -> f64 {
    a.min(b).min(c)
}

/// Returns the largest of three numbers.
fn max3([a, b, c]: [f64; 3]) -> f64 {
    a.max(b).max(c)
}

/// Returns whether a point lies inside or on a triangle.
fn inside([p0, p1, p2]: [(f64, f64); 3], q: (f64, f64)) -> bool {
    let edge = |a: (f64, f64), b: (f64, f64)| (b.0 - a.0) * (q.1 - a.1) - (b.1 - a.1) * (q.0 - a.0);
    let d = [edge(p0, p1), edge(p1, p2), edge(p2, p0)];
    d.iter().all(|&v| v >= 0.0) || d.iter().all(|&v| v <= 0.0)
}

/// Clips a segment to a rectangle `(xmin, ymin, xmax, ymax)` (Liang-Barsky); `None` when
/// it misses the rectangle or a coordinate is not finite.
fn clip(a: (f64, f64), b: (f64, f64), r: (f64, f64, f64, f64)) -> Option<((f64, f64), (f64, f64))> {
    if ![a.0, a.1, b.0, b.1].iter().all(|v| v.is_finite()) {
        return None;
    }
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-dx, a.0 - r.0), (dx, r.2 - a.0), (-dy, a.1 - r.1), (dy, r.3 - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
            continue;
        }
        let t = q / p;
        if p < 0.0 {
            t0 = t0.max(t);
        } else {
            t1 = t1.min(t);
        }
        if t0 > t1 {
            return None;
        }
    }
    Some(((a.0 + t0 * dx, a.1 + t0 * dy), (a.0 + t1 * dx, a.1 + t1 * dy)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segments_are_clipped_to_the_canvas() {
        let r = (0.0, 0.0, 10.0, 10.0);
        assert_eq!(clip((-1e12, 5.0), (1e12, 5.0), r), Some(((0.0, 5.0), (10.0, 5.0))));
        assert_eq!(clip((2.0, 2.0), (3.0, 4.0), r), Some(((2.0, 2.0), (3.0, 4.0))));
        assert_eq!(clip((-5.0, -5.0), (-1.0, 20.0), r), None);
        assert_eq!(clip((f64::NAN, 0.0), (1.0, 1.0), r), None);
    }

    #[test]
    fn a_line_far_off_the_canvas_draws_only_its_visible_part() {
        let mut c = Canvas::new(20, 20, [0, 0, 0]);
        c.line((-1e15, 10.0), (1e15, 10.0), 1, [255, 255, 255]);
        let lit = c.rgb.chunks(3).filter(|p| p == &[255, 255, 255]).count();
        assert_eq!(lit, 20, "one row across the canvas");
    }
}
