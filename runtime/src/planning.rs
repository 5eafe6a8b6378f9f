//! The planning space: cells within the robot radius of a lethal cell, as Nav2's inflation
//! layer marks them (a cell is blocked when its centre is at most `R + 1e-9` from the
//! centre of a 255 cell).
//!
//! A disk is the union of horizontal spans, one per row offset, so the dilation works on
//! bit rows: each row's lethal bits are dilated sideways one cell at a time, and every
//! row offset whose span has reached its half-width ORs them into its target row.

/// Distance slack of the inflation test, in metres.
pub const RADIUS_SLACK: f64 = 1e-9;

/// Reusable state of the planning-space inflation.
#[derive(Debug, Clone, Default)]
pub struct Inflation {
    /// `(radius, resolution)` the kernel was built for.
    key: Option<(f64, f64)>,
    /// Half-width in cells of the disk's span at each row offset `0..=k`.
    half_widths: Vec<usize>,
    /// Lethal bits, dilated in place, one row of `words` words per grid row.
    dilated: Vec<u64>,
    /// Blocked bits.
    blocked: Vec<u64>,
}

impl Inflation {
    /// Returns the kernel's half-widths per row offset (rebuilt only when radius or resolution change).
    pub fn kernel(&mut self, radius: f64, resolution: f64) -> &[usize] {
        if self.key != Some((radius, resolution)) {
            self.half_widths.clear();
            self.half_widths.extend(disk_half_widths(radius, resolution));
            self.key = Some((radius, resolution));
        }
        &self.half_widths
    }

    /// Marks `blocked` wherever a lethal cell (value 255 in `spat`) lies within the radius.
    pub fn inflate(&mut self, spat: &[u8], width: usize, radius: f64, resolution: f64, blocked: &mut [bool]) {
        let words = width.div_ceil(64).max(1);
        let height = spat.len() / width.max(1);
        self.kernel(radius, resolution);
        pack_lethal(spat, width, words, &mut self.dilated);
        self.blocked.clear();
        self.blocked.resize(self.dilated.len(), 0);
        let max_half = self.half_widths.first().copied().unwrap_or(0);
        for level in 0..=max_half {
            if level > 0 {
                self.dilated.chunks_exact_mut(words).for_each(dilate_row);
            }
            for (dy, _) in self.half_widths.iter().enumerate().filter(|(_, w)| **w == level) {
                or_shifted(&mut self.blocked, &self.dilated, dy * words, height * words);
            }
        }
        unpack(&self.blocked, width, words, blocked);
    }
}

/// Returns, for each row offset `dy = 0..=k`, the largest `dx` with the cell centre within the radius.
fn disk_half_widths(radius: f64, resolution: f64) -> impl Iterator<Item = usize> {
    let limit = radius + RADIUS_SLACK;
    let within = move |dx: usize, dy: usize| (dx as f64 * resolution).hypot(dy as f64 * resolution) <= limit;
    let reach = (limit / resolution).floor().clamp(0.0, 1e6) as usize + 1;
    (0..=reach).take_while(move |dy| within(0, *dy)).map(move |dy| {
        let mut dx = 0;
        while dx < reach && within(dx + 1, dy) {
            dx += 1;
        }
        dx
    })
}

/// Packs `spat == 255` into bit rows.
fn pack_lethal(spat: &[u8], width: usize, words: usize, bits: &mut Vec<u64>) {
    bits.clear();
    bits.resize(spat.len().div_ceil(width.max(1)) * words, 0);
    for (row, out) in spat.chunks_exact(width.max(1)).zip(bits.chunks_exact_mut(words)) {
        pack_row(row, out);
    }
}

/// Sets bit `k` of a zeroed bit row where cell `k` is 255, sixteen cells at a time.
fn pack_row(row: &[u8], out: &mut [u64]) {
    let (chunks, rest) = row.as_chunks::<16>();
    for (k, chunk) in chunks.iter().enumerate() {
        if let Some(word) = out.get_mut(k / 4) {
            *word |= u64::from(lethal16(chunk)) << (16 * (k % 4));
        }
    }
    let done = row.len() - rest.len();
    for (j, v) in rest.iter().enumerate() {
        if let Some(word) = out.get_mut((done + j) / 64) {
            *word |= u64::from(*v == 255) << ((done + j) % 64);
        }
    }
}

/// Returns sixteen bits, bit `k` set when cell `k` is 255 (SSE2: one compare, one mask).
#[cfg(target_arch = "x86_64")]
fn lethal16(cells: &[u8; 16]) -> u16 {
    use safe_arch::{cmp_eq_mask_i8_m128i, m128i, move_mask_i8_m128i, set_splat_i8_m128i};
    let lethal = cmp_eq_mask_i8_m128i(m128i::from(*cells), set_splat_i8_m128i(-1));
    move_mask_i8_m128i(lethal) as u16
}

/// Returns sixteen bits, bit `k` set when cell `k` is 255.
#[cfg(not(target_arch = "x86_64"))]
fn lethal16(cells: &[u8; 16]) -> u16 {
    let (lo, hi) = cells.split_at(8);
    u16::from(pack_word(lo) as u8) | (u16::from(pack_word(hi) as u8) << 8)
}

/// Packs up to 64 cells into a word, bit `k` set when cell `k` is 255.
#[cfg(any(test, not(target_arch = "x86_64")))]
fn pack_word(cells: &[u8]) -> u64 {
    let mut word = 0u64;
    let mut octets = cells.chunks_exact(8);
    for (j, octet) in octets.by_ref().enumerate() {
        let mut bytes = [0u8; 8];
        bytes.copy_from_slice(octet);
        word |= u64::from(lethal_byte(u64::from_le_bytes(bytes))) << (8 * j);
    }
    let done = cells.len() - octets.remainder().len();
    for (k, v) in octets.remainder().iter().enumerate() {
        word |= u64::from(*v == 255) << (done + k);
    }
    word
}

/// Returns a byte whose bit `j` says whether byte `j` of `x` is 255.
#[cfg(any(test, not(target_arch = "x86_64")))]
fn lethal_byte(x: u64) -> u8 {
    let mut t = x & (x >> 4);
    t &= t >> 2;
    t &= t >> 1;
    let lows = t & 0x0101_0101_0101_0101;
    (lows.wrapping_mul(0x0102_0408_1020_4080) >> 56) as u8
}

/// Dilates one bit row by one cell to each side.
fn dilate_row(row: &mut [u64]) {
    let mut prev = 0u64;
    for j in 0..row.len() {
        let next = row.get(j + 1).copied().unwrap_or(0);
        if let Some(w) = row.get_mut(j) {
            let cur = *w;
            *w = cur | (cur << 1) | (prev >> 63) | (cur >> 1) | (next << 63);
            prev = cur;
        }
    }
}

/// ORs `src` into `dst` shifted by `offset` words up and down (rows `iy + dy` and `iy - dy`).
fn or_shifted(dst: &mut [u64], src: &[u64], offset: usize, len: usize) {
    if offset >= len {
        return;
    }
    let up = dst.iter_mut().skip(offset).zip(src.iter());
    up.for_each(|(d, s)| *d |= *s);
    if offset > 0 {
        let down = dst.iter_mut().zip(src.iter().skip(offset));
        down.for_each(|(d, s)| *d |= *s);
    }
}

/// Expands bit rows into one flag per cell.
fn unpack(bits: &[u64], width: usize, words: usize, blocked: &mut [bool]) {
    for (row, row_bits) in blocked.chunks_exact_mut(width.max(1)).zip(bits.chunks_exact(words)) {
        let bytes = row_bits.iter().flat_map(|w| w.to_le_bytes());
        let mut octets = row.chunks_exact_mut(8);
        let mut bytes = bytes.peekable();
        for (octet, byte) in octets.by_ref().zip(bytes.by_ref()) {
            octet.copy_from_slice(SPREAD.get(usize::from(byte)).unwrap_or(&[false; 8]));
        }
        if let Some(byte) = bytes.next() {
            let rest = octets.into_remainder();
            let flags = SPREAD.get(usize::from(byte)).unwrap_or(&[false; 8]);
            rest.iter_mut().zip(flags).for_each(|(b, f)| *b = *f);
        }
    }
}

/// The flags of every byte, bit 0 first.
static SPREAD: [[bool; 8]; 256] = spread_table();

const fn spread_table() -> [[bool; 8]; 256] {
    let mut table = [[false; 8]; 256];
    let mut byte = 0;
    while byte < 256 {
        let mut k = 0;
        while k < 8 {
            // Evaluated at compile time: an out-of-range index would fail the build, not a tick.
            table[byte][k] = (byte >> k) & 1 == 1;
            k += 1;
        }
        byte += 1;
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bit_tricks_pack_and_spread_every_byte() {
        for byte in 0..=255u8 {
            let cells: Vec<u8> = (0..8).map(|k| if byte >> k & 1 == 1 { 255 } else { 254 }).collect();
            assert_eq!(pack_word(&cells), u64::from(byte));
            let flags: Vec<bool> = (0..8).map(|k| byte >> k & 1 == 1).collect();
            assert_eq!(SPREAD[usize::from(byte)].to_vec(), flags);
        }
        let cells: Vec<u8> = (0..61).map(|k| if k % 3 == 0 { 255 } else { 100 }).collect();
        let expected = (0..61).filter(|k| k % 3 == 0).fold(0u64, |w, k| w | 1 << k);
        assert_eq!(pack_word(&cells), expected);
        for width in [1, 15, 16, 17, 61, 64, 65, 200] {
            let row: Vec<u8> = (0..width).map(|k| [255, 254, 0, 255, 100][k % 5]).collect();
            let mut out = vec![0u64; width.div_ceil(64)];
            pack_row(&row, &mut out);
            let expected: Vec<u64> = row.chunks(64).map(pack_word).collect();
            assert_eq!(out, expected, "width {width}");
        }
    }

    #[test]
    fn kernel_of_the_scout_radius() {
        let widths: Vec<usize> = disk_half_widths(0.35, 0.05).collect();
        assert_eq!(widths, vec![7, 6, 6, 6, 5, 4, 3, 0]);
        let none: Vec<usize> = disk_half_widths(0.0, 0.05).collect();
        assert_eq!(none, vec![0]);
    }

    #[test]
    fn inflation_matches_a_brute_force_disk() {
        let (w, h) = (70, 9);
        let mut spat = vec![100u8; w * h];
        for i in [0, 63, 64, 65, 130, 280, w * h - 1] {
            spat[i] = 255;
        }
        let mut blocked = vec![false; w * h];
        Inflation::default().inflate(&spat, w, 0.12, 0.05, &mut blocked);
        for (i, cell) in blocked.iter().enumerate() {
            let (x, y) = ((i % w) as f64, (i / w) as f64);
            let near = (0..w * h).filter(|j| spat[*j] == 255).any(|j| {
                let (u, v) = ((j % w) as f64, (j / w) as f64);
                ((x - u) * 0.05).hypot((y - v) * 0.05) <= 0.12 + RADIUS_SLACK
            });
            assert_eq!(*cell, near, "cell {i}");
        }
    }
}
