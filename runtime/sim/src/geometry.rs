//! Plane geometry of scenario worlds: polygons, axis-aligned boxes, the robot's oriented
//! rectangle, and the tests between them. Coordinates are metres in the world frame
//! (REP-103: x forward, y left).

/// A point `[x, y]`.
pub type P2 = [f64; 2];

fn sub(a: P2, b: P2) -> P2 {
    [a[0] - b[0], a[1] - b[1]]
}

fn cross(a: P2, b: P2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

fn dot(a: P2, b: P2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// Returns the Euclidean distance between two points.
pub fn distance(a: P2, b: P2) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Returns the distance from `p` to the segment `[a, b]`.
pub fn segment_distance(p: P2, a: P2, b: P2) -> f64 {
    let ab = sub(b, a);
    let len2 = dot(ab, ab);
    let t = if len2 > 0.0 {
        (dot(sub(p, a), ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    distance(p, [a[0] + t * ab[0], a[1] + t * ab[1]])
}

/// Returns whether the closed segments `[a, b]` and `[c, d]` share a point.
pub fn segments_intersect(a: P2, b: P2, c: P2, d: P2) -> bool {
    let (d1, d2) = (cross(sub(b, a), sub(c, a)), cross(sub(b, a), sub(d, a)));
    let (d3, d4) = (cross(sub(d, c), sub(a, c)), cross(sub(d, c), sub(b, c)));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)) {
        return true;
    }
    let on = |p: P2, q: P2, r: P2, side: f64| {
        side == 0.0
            && r[0] >= p[0].min(q[0])
            && r[0] <= p[0].max(q[0])
            && r[1] >= p[1].min(q[1])
            && r[1] <= p[1].max(q[1])
    };
    on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4)
}

/// A simple polygon, its vertices in order (either orientation), not closed explicitly.
#[derive(Debug, Clone, PartialEq)]
pub struct Polygon {
    /// The vertices.
    pub points: Vec<P2>,
}

impl Polygon {
    /// A polygon of these vertices.
    pub fn new(points: Vec<P2>) -> Self {
        Self { points }
    }

    /// The edges `(a, b)`, the last one closing the polygon.
    pub fn edges(&self) -> impl Iterator<Item = (P2, P2)> + '_ {
        let n = self.points.len();
        (0..n).map(move |i| (self.points[i], self.points[(i + 1) % n]))
    }

    /// Signed area (positive counter-clockwise).
    pub fn signed_area(&self) -> f64 {
        self.edges().map(|(a, b)| cross(a, b)).sum::<f64>() / 2.0
    }

    /// Whether `p` lies inside (even-odd rule; a point on an edge may go either way).
    pub fn contains(&self, p: P2) -> bool {
        let mut inside = false;
        for (a, b) in self.edges() {
            if (a[1] > p[1]) != (b[1] > p[1]) {
                let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if p[0] < x {
                    inside = !inside;
                }
            }
        }
        inside
    }

    /// The first pair of edges `(i, j)` that cross or touch although they are not
    /// neighbours, if any (edge `i` runs from vertex `i` to vertex `i + 1`).
    pub fn self_crossing(&self) -> Option<(usize, usize)> {
        let edges: Vec<(P2, P2)> = self.edges().collect();
        let n = edges.len();
        for i in 0..n {
            for j in i + 2..n {
                if i == 0 && j == n - 1 {
                    continue;
                }
                let ((a, b), (c, d)) = (edges[i], edges[j]);
                if segments_intersect(a, b, c, d) {
                    return Some((i, j));
                }
            }
        }
        None
    }

    /// Distance from `p` to the polygon: 0 inside, else to the nearest edge.
    pub fn distance(&self, p: P2) -> f64 {
        if self.contains(p) {
            return 0.0;
        }
        self.edges()
            .map(|(a, b)| segment_distance(p, a, b))
            .fold(f64::INFINITY, f64::min)
    }

    /// The bounding box.
    pub fn bbox(&self) -> Aabb {
        let init = Aabb::new(f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
        self.points.iter().fold(init, |b, p| {
            Aabb::new(
                b.min[0].min(p[0]),
                b.min[1].min(p[1]),
                b.max[0].max(p[0]),
                b.max[1].max(p[1]),
            )
        })
    }

    /// The chord of the line `p + t dir` through the polygon that contains `p`: the
    /// parameters `(t_low, t_high)` of the two boundary crossings around `t = 0`, `None`
    /// when `p` is outside. `dir` need not be a unit vector.
    pub fn chord(&self, p: P2, dir: P2) -> Option<(f64, f64)> {
        if !self.contains(p) {
            return None;
        }
        let mut ts: Vec<f64> = Vec::new();
        for (a, b) in self.edges() {
            let e = sub(b, a);
            let denom = cross(dir, e);
            if denom.abs() < 1e-15 {
                continue;
            }
            let w = sub(a, p);
            let t = cross(w, e) / denom;
            let u = cross(w, dir) / denom;
            if (0.0..1.0).contains(&u) {
                ts.push(t);
            }
        }
        let low = ts
            .iter()
            .copied()
            .filter(|t| *t <= 0.0)
            .fold(f64::NEG_INFINITY, f64::max);
        let high = ts.iter().copied().filter(|t| *t > 0.0).fold(f64::INFINITY, f64::min);
        (low.is_finite() && high.is_finite()).then_some((low, high))
    }
}

/// An axis-aligned box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    /// `[xmin, ymin]`.
    pub min: P2,
    /// `[xmax, ymax]`.
    pub max: P2,
}

impl Aabb {
    /// The box `[xmin, xmax] x [ymin, ymax]`.
    pub fn new(xmin: f64, ymin: f64, xmax: f64, ymax: f64) -> Self {
        Self {
            min: [xmin, ymin],
            max: [xmax, ymax],
        }
    }

    /// The box of `[xmin, ymin, xmax, ymax]`.
    pub fn of(b: [f64; 4]) -> Self {
        Self::new(b[0], b[1], b[2], b[3])
    }

    /// Whether `p` lies inside or on the box.
    pub fn contains(&self, p: P2) -> bool {
        p[0] >= self.min[0] && p[0] <= self.max[0] && p[1] >= self.min[1] && p[1] <= self.max[1]
    }

    /// Distance from `p` to the box (0 inside).
    pub fn distance(&self, p: P2) -> f64 {
        let dx = (self.min[0] - p[0]).max(0.0).max(p[0] - self.max[0]);
        let dy = (self.min[1] - p[1]).max(0.0).max(p[1] - self.max[1]);
        dx.hypot(dy)
    }

    /// The four corners, counter-clockwise from `min`.
    pub fn corners(&self) -> [P2; 4] {
        [
            self.min,
            [self.max[0], self.min[1]],
            self.max,
            [self.min[0], self.max[1]],
        ]
    }

    /// The centre.
    pub fn center(&self) -> P2 {
        [(self.min[0] + self.max[0]) / 2.0, (self.min[1] + self.max[1]) / 2.0]
    }

    /// The box as a polygon.
    pub fn polygon(&self) -> Polygon {
        Polygon::new(self.corners().to_vec())
    }
}

/// A rectangle of `length x width` centred at `center`, its length along `yaw`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrientedRect {
    /// Centre.
    pub center: P2,
    /// Heading of the length axis, rad.
    pub yaw: f64,
    /// Along the heading, m.
    pub length: f64,
    /// Across the heading, m.
    pub width: f64,
}

impl OrientedRect {
    /// The corners, counter-clockwise from the rear right.
    pub fn corners(&self) -> [P2; 4] {
        let (s, c) = self.yaw.sin_cos();
        let (hl, hw) = (self.length / 2.0, self.width / 2.0);
        let at = |u: f64, v: f64| [self.center[0] + u * c - v * s, self.center[1] + u * s + v * c];
        [at(-hl, -hw), at(hl, -hw), at(hl, hw), at(-hl, hw)]
    }

    /// Whether a point lies inside or on the rectangle.
    pub fn contains(&self, p: P2) -> bool {
        let (s, c) = self.yaw.sin_cos();
        let d = sub(p, self.center);
        let (u, v) = (d[0] * c + d[1] * s, -d[0] * s + d[1] * c);
        u.abs() <= self.length / 2.0 + 1e-12 && v.abs() <= self.width / 2.0 + 1e-12
    }

    /// Whether the rectangle and a polygon share a point (boundary included).
    pub fn intersects_polygon(&self, poly: &Polygon) -> bool {
        let corners = self.corners();
        if corners.iter().any(|c| poly.contains(*c)) || poly.points.iter().any(|p| self.contains(*p)) {
            return true;
        }
        let edges = (0..4).map(|i| (corners[i], corners[(i + 1) % 4]));
        edges
            .into_iter()
            .any(|(a, b)| poly.edges().any(|(c, d)| segments_intersect(a, b, c, d)))
    }

    /// Whether the rectangle and a box share a point (boundary included).
    pub fn intersects_aabb(&self, b: &Aabb) -> bool {
        let corners = self.corners();
        let xs = corners.map(|c| c[0]);
        let ys = corners.map(|c| c[1]);
        let lo = |v: [f64; 4]| v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = |v: [f64; 4]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let (x0, x1) = (lo(xs), hi(xs));
        let (y0, y1) = (lo(ys), hi(ys));
        if x1 < b.min[0] || x0 > b.max[0] || y1 < b.min[1] || y0 > b.max[1] {
            return false;
        }
        // The rectangle's own axes (the box's are the world's, tested above).
        let (s, c) = self.yaw.sin_cos();
        for (axis, half) in [([c, s], self.length / 2.0), ([-s, c], self.width / 2.0)] {
            let centre = dot(self.center, axis);
            let proj = b.corners().map(|p| dot(p, axis));
            let (p0, p1) = (lo(proj), hi(proj));
            if p1 < centre - half || p0 > centre + half {
                return false;
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Polygon {
        Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])
    }

    #[test]
    fn containment_area_and_distance() {
        let s = square();
        assert!(s.contains([1.0, 1.0]) && !s.contains([3.0, 1.0]));
        assert_eq!(s.signed_area(), 4.0);
        assert_eq!(s.distance([3.0, 1.0]), 1.0);
        assert_eq!(s.distance([1.0, 1.0]), 0.0);
    }

    #[test]
    fn a_bow_tie_crosses_itself_and_a_square_does_not() {
        assert_eq!(square().self_crossing(), None);
        let bow = Polygon::new(vec![[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]]);
        assert_eq!(bow.self_crossing(), Some((0, 2)));
    }

    #[test]
    fn the_chord_across_a_square() {
        let (lo, hi) = square().chord([0.5, 1.0], [0.0, 1.0]).unwrap();
        assert!((lo + 1.0).abs() < 1e-12 && (hi - 1.0).abs() < 1e-12);
        // An L shape: the chord stops at the notch.
        let l = Polygon::new(vec![
            [0.0, 0.0],
            [4.0, 0.0],
            [4.0, 1.0],
            [1.0, 1.0],
            [1.0, 3.0],
            [0.0, 3.0],
        ]);
        let (lo, hi) = l.chord([2.0, 0.5], [1.0, 0.0]).unwrap();
        assert!((lo + 2.0).abs() < 1e-12 && (hi - 2.0).abs() < 1e-12);
        assert_eq!(l.chord([2.0, 2.0], [1.0, 0.0]), None);
    }

    #[test]
    fn a_turned_rectangle_against_boxes_and_polygons() {
        let r = OrientedRect {
            center: [0.0, 0.0],
            yaw: std::f64::consts::FRAC_PI_4,
            length: 2.0,
            width: 0.2,
        };
        // Its tip reaches (0.707, 0.707) plus the half width.
        assert!(r.intersects_aabb(&Aabb::new(0.6, 0.6, 1.0, 1.0)));
        // Inside the axis-aligned hull but off the rectangle itself: only its own axes tell.
        assert!(!r.intersects_aabb(&Aabb::new(0.5, -0.9, 0.9, -0.5)));
        assert!(r.intersects_polygon(&Aabb::new(0.6, 0.6, 1.0, 1.0).polygon()));
        assert!(!r.intersects_polygon(&Aabb::new(0.5, -0.9, 0.9, -0.5).polygon()));
        // A polygon that surrounds the rectangle.
        assert!(r.intersects_polygon(&Aabb::new(-5.0, -5.0, 5.0, 5.0).polygon()));
    }
}
