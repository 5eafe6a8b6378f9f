//! Binning with AVX2, where the CPU has it (checked at run time): four points per instruction.
//!
//! The same tests and truncation as the SSE2 kernel, on four lanes. The kernel is compiled
//! for AVX2 alone and reached only through [`Wide`], which exists only on a CPU that
//! reports the feature; that check is what makes the one `unsafe` call sound.

use super::{Binning, Counts, OBSTACLE};
use std::arch::x86_64::{
    __m256d, __m256i, _mm256_add_epi64, _mm256_add_pd, _mm256_and_pd, _mm256_blendv_epi8, _mm256_castpd_si256,
    _mm256_cmp_pd, _mm256_cvtepu32_epi64, _mm256_cvttpd_epi32, _mm256_extract_epi64, _mm256_min_pd, _mm256_mul_epu32,
    _mm256_mul_pd, _mm256_set1_epi64x, _mm256_set1_pd, _mm256_set_pd, _mm256_setzero_pd, _mm256_setzero_si256,
    _mm256_shuffle_pd, _mm256_sub_epi64, _mm256_sub_pd, _CMP_LE_OQ, _CMP_LT_OQ,
};

/// A [`Binning`] for the AVX2 kernel; only [`Wide::new`] makes one, on a CPU with AVX2.
#[derive(Debug, Clone, Copy)]
pub struct Wide {
    binning: Binning,
}

impl Wide {
    /// Returns the kernel when this CPU has AVX2 and the grid's sides are below `2^31` cells.
    pub fn new(binning: &Binning) -> Option<Self> {
        let fits = |v: f64| v < f64::from(i32::MAX);
        let usable = std::is_x86_feature_detected!("avx2") && fits(binning.size[0]) && fits(binning.size[1]);
        usable.then_some(Self { binning: *binning })
    }

    /// Marks the obstacle cells of every point in `geo`, four per step; every other
    /// point stores 255 into `sink`, which must already hold it.
    pub fn mark(&self, geo: &mut [u8], quads: &[[[f64; 3]; 4]], sink: usize) -> Counts {
        // SAFETY: a `Wide` exists only where `is_x86_feature_detected!("avx2")` held, so the
        // CPU runs every instruction of this AVX2 function. It reads and writes memory only
        // through the safe slices it is given.
        unsafe { mark(&self.binning, geo, quads, sink) }
    }
}

/// Per-lane counters and the running sum.
struct Acc {
    on_grid: __m256i,
    obstacles: __m256i,
    sum: __m256d,
}

/// The binning's constants, one per lane.
struct Splat {
    origin: [__m256d; 2],
    inv: __m256d,
    size: [__m256d; 2],
    band: [__m256d; 2],
    width: __m256i,
    sink: __m256i,
}

#[target_feature(enable = "avx2")]
fn mark(b: &Binning, geo: &mut [u8], quads: &[[[f64; 3]; 4]], sink: usize) -> Counts {
    let k = Splat {
        origin: b.origin.map(|v| _mm256_set1_pd(v)),
        inv: _mm256_set1_pd(b.inv),
        size: b.size.map(|v| _mm256_set1_pd(v)),
        band: b.band.map(|v| _mm256_set1_pd(v)),
        width: _mm256_set1_epi64x(b.width as i64),
        sink: _mm256_set1_epi64x(sink as i64),
    };
    let mut acc = Acc {
        on_grid: _mm256_setzero_si256(),
        obstacles: _mm256_setzero_si256(),
        sum: _mm256_setzero_pd(),
    };
    for quad in quads {
        quad_step(&k, geo, quad, &mut acc);
    }
    let lanes = |v: __m256i| lanes_i64(v).iter().map(|n| *n as usize).sum();
    Counts {
        on_grid: lanes(acc.on_grid),
        obstacles: lanes(acc.obstacles),
        sum: lanes_f64(acc.sum).iter().sum(),
    }
}

/// Bins four points, marks their obstacle cells and counts them.
#[target_feature(enable = "avx2")]
#[inline]
fn quad_step(k: &Splat, geo: &mut [u8], [p0, p1, p2, p3]: &[[f64; 3]; 4], acc: &mut Acc) {
    // Halves [x0 y0 | x2 y2], [z0 x1 | z2 x3], [y1 z1 | y3 z3], shuffled into x, y and z.
    let m03 = _mm256_set_pd(p2[1], p2[0], p0[1], p0[0]);
    let m14 = _mm256_set_pd(p3[0], p2[2], p1[0], p0[2]);
    let m25 = _mm256_set_pd(p3[2], p3[1], p1[2], p1[1]);
    let x = _mm256_shuffle_pd::<0b1010>(m03, m14);
    let y = _mm256_shuffle_pd::<0b0101>(m03, m25);
    let z = _mm256_shuffle_pd::<0b1010>(m14, m25);
    let fx = _mm256_mul_pd(_mm256_sub_pd(x, k.origin[0]), k.inv);
    let fy = _mm256_mul_pd(_mm256_sub_pd(y, k.origin[1]), k.inv);
    // minpd yields its second operand when either is NaN: a NaN `fx` passes the lower
    // test here but fails `fx < width`, and a NaN `fy` fails both.
    let above = _mm256_cmp_pd::<_CMP_LE_OQ>(_mm256_setzero_pd(), _mm256_min_pd(fx, fy));
    let below_x = _mm256_cmp_pd::<_CMP_LT_OQ>(fx, k.size[0]);
    let below_y = _mm256_cmp_pd::<_CMP_LT_OQ>(fy, k.size[1]);
    let on = _mm256_and_pd(above, _mm256_and_pd(below_x, below_y));
    let low = _mm256_cmp_pd::<_CMP_LT_OQ>(k.band[0], z);
    let band = _mm256_and_pd(low, _mm256_cmp_pd::<_CMP_LT_OQ>(z, k.band[1]));
    let obstacle = _mm256_castpd_si256(_mm256_and_pd(on, band));
    acc.sum = _mm256_add_pd(acc.sum, _mm256_add_pd(_mm256_add_pd(fx, fy), z));
    acc.on_grid = _mm256_sub_epi64(acc.on_grid, _mm256_castpd_si256(on));
    acc.obstacles = _mm256_sub_epi64(acc.obstacles, obstacle);
    let ix = _mm256_cvtepu32_epi64(_mm256_cvttpd_epi32(fx));
    let iy = _mm256_cvtepu32_epi64(_mm256_cvttpd_epi32(fy));
    let cell = _mm256_add_epi64(_mm256_mul_epu32(iy, k.width), ix);
    for cell in lanes_i64(_mm256_blendv_epi8(k.sink, cell, obstacle)) {
        if let Some(c) = geo.get_mut(cell as usize) {
            *c = OBSTACLE;
        }
    }
}

#[target_feature(enable = "avx2")]
#[inline]
fn lanes_i64(v: __m256i) -> [i64; 4] {
    [
        _mm256_extract_epi64::<0>(v),
        _mm256_extract_epi64::<1>(v),
        _mm256_extract_epi64::<2>(v),
        _mm256_extract_epi64::<3>(v),
    ]
}

#[target_feature(enable = "avx2")]
#[inline]
fn lanes_f64(v: __m256d) -> [f64; 4] {
    let bits = lanes_i64(_mm256_castpd_si256(v));
    bits.map(|b| f64::from_bits(b as u64))
}
