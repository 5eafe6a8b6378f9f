//! Binning with SSE2, which every x86-64 CPU has: two points per instruction.
//!
//! The range tests are the scalar ones, lane by lane. The cell comes from truncating
//! `f = (p - origin) / resolution` to a 32-bit integer, which is the floor wherever the
//! range tests pass (`0 <= f < size`, sizes below `2^31`); elsewhere the conversion
//! yields some value the masks discard.

use super::{Binning, Counts, OBSTACLE};
use safe_arch::{
    add_i64_m128i, add_m128d, bitand_m128d, bitand_m128i, bitandnot_m128i, bitor_m128i, cast_to_m128i_from_m128d,
    cmp_le_mask_m128d, cmp_lt_mask_m128d, m128d, m128i, min_m128d, mul_m128d, mul_widen_u32_odd_m128i,
    set_splat_i64_m128i, set_splat_m128d, sub_i64_m128i, sub_m128d, truncate_m128d_to_m128i, unpack_low_i32_m128i,
    zeroed_m128d, zeroed_m128i,
};

/// A [`Binning`] with every constant splat into both lanes.
#[derive(Debug, Clone, Copy)]
pub struct Wide {
    origin: [m128d; 2],
    inv: m128d,
    size: [m128d; 2],
    band: [m128d; 2],
    width: m128i,
}

/// Per-lane counters and the running sum.
struct Acc {
    on_grid: m128i,
    obstacles: m128i,
    sum: m128d,
}

impl Wide {
    /// Returns the wide binning, or `None` for a grid with a side of `2^31` cells or more.
    pub fn new(b: &Binning) -> Option<Self> {
        let fits = |v: f64| v < f64::from(i32::MAX);
        (fits(b.size[0]) && fits(b.size[1])).then(|| Self {
            origin: b.origin.map(set_splat_m128d),
            inv: set_splat_m128d(b.inv),
            size: b.size.map(set_splat_m128d),
            band: b.band.map(set_splat_m128d),
            width: set_splat_i64_m128i(b.width as i64),
        })
    }

    /// Marks the obstacle cells of every point in `geo`, four per step; every other
    /// point stores 255 into `sink`, which must already hold it.
    pub fn mark(&self, geo: &mut [u8], quads: &[[[f64; 3]; 4]], sink: usize) -> Counts {
        let mut acc = Acc {
            on_grid: zeroed_m128i(),
            obstacles: zeroed_m128i(),
            sum: zeroed_m128d(),
        };
        let sink = set_splat_i64_m128i(sink as i64);
        for [p0, p1, p2, p3] in quads {
            self.pair(geo, p0, p1, sink, &mut acc);
            self.pair(geo, p2, p3, sink, &mut acc);
        }
        let lanes = |v: m128i| <[i64; 2]>::from(v).iter().map(|n| *n as usize).sum();
        let [s0, s1] = <[f64; 2]>::from(acc.sum);
        Counts {
            on_grid: lanes(acc.on_grid),
            obstacles: lanes(acc.obstacles),
            sum: s0 + s1,
        }
    }

    /// Bins two points, marks their obstacle cells and counts them.
    #[inline(always)]
    fn pair(&self, geo: &mut [u8], p: &[f64; 3], q: &[f64; 3], sink: m128i, acc: &mut Acc) {
        let [x, y, z] = [0, 1, 2].map(|k| m128d::from([p[k], q[k]]));
        let fx = mul_m128d(sub_m128d(x, self.origin[0]), self.inv);
        let fy = mul_m128d(sub_m128d(y, self.origin[1]), self.inv);
        // minpd yields its second operand when either is NaN: a NaN `fx` passes the
        // lower test here but fails `fx < width`, and a NaN `fy` fails both.
        let above = cmp_le_mask_m128d(zeroed_m128d(), min_m128d(fx, fy));
        let below = bitand_m128d(cmp_lt_mask_m128d(fx, self.size[0]), cmp_lt_mask_m128d(fy, self.size[1]));
        let on = bitand_m128d(above, below);
        let band = bitand_m128d(cmp_lt_mask_m128d(self.band[0], z), cmp_lt_mask_m128d(z, self.band[1]));
        let obstacle = cast_to_m128i_from_m128d(bitand_m128d(on, band));
        // `f` is finite wherever the point is, unless it overflows (then the exact count runs).
        acc.sum = add_m128d(acc.sum, add_m128d(add_m128d(fx, fy), z));
        acc.on_grid = sub_i64_m128i(acc.on_grid, cast_to_m128i_from_m128d(on));
        acc.obstacles = sub_i64_m128i(acc.obstacles, obstacle);
        let [ix, iy] = [fx, fy].map(|f| unpack_low_i32_m128i(truncate_m128d_to_m128i(f), zeroed_m128i()));
        let cell = add_i64_m128i(mul_widen_u32_odd_m128i(iy, self.width), ix);
        let cell = bitor_m128i(bitand_m128i(cell, obstacle), bitandnot_m128i(obstacle, sink));
        for cell in <[i64; 2]>::from(cell) {
            if let Some(c) = geo.get_mut(cell as usize) {
                *c = OBSTACLE;
            }
        }
    }
}
