//! The planning space: cells within the robot radius of a lethal cell, as Nav2's inflation
//! layer marks them (a cell is blocked when its centre is at most `R + 1e-9` from the
//! centre of a 255 cell).
//!
//! A disk is the union of horizontal spans, one per row offset, so the dilation works on
//! bit rows: each row's lethal bits are dilated sideways one cell at a time, and every
//! row offset whose span has reached its half-width ORs them into its target row.
//!
//! The bits are stored word-major: word `j` of every row, then word `j + 1` of every row.
//! A sideways dilation then combines whole columns of words lane by lane, and a row
//! offset is a shift within each column, so both run as plain vectorised loops.

/// Distance slack of the inflation test, in metres.
pub const RADIUS_SLACK: f64 = 1e-9;

/// Reusable state of the planning-space inflation.
#[derive(Debug, Clone, Default)]
pub struct Inflation {
    /// `(radius, resolution, bound)` the kernel was built for.
    key: Option<(f64, f64, usize)>,
    /// Half-width in cells of the disk's span at each row offset `0..=k`.
    half_widths: Vec<usize>,
    /// Lethal bits, dilated level by level, word-major.
    dilated: Vec<u64>,
    /// The next level's bits (swapped with `dilated`).
    spare: Vec<u64>,
    /// One column of zero words.
    zeros: Vec<u64>,
    /// Blocked bits, word-major.
    blocked: Vec<u64>,
    /// Words of one row, gathered for unpacking.
    row: Vec<u64>,
}

impl Inflation {
    /// Returns the kernel's half-widths per row offset, at most `cells` wide and tall
    /// (rebuilt only when radius, resolution or bound change).
    ///
    /// An offset of `cells` or more cannot reach from one cell of a grid `cells` wide to
    /// another, so a radius many cells wide (a tiny resolution) costs no more than one as
    /// wide as the grid.
    pub fn kernel(&mut self, radius: f64, resolution: f64, cells: usize) -> &[usize] {
        if self.key != Some((radius, resolution, cells)) {
            self.half_widths.clear();
            self.half_widths.extend(disk_half_widths(radius, resolution, cells));
            self.key = Some((radius, resolution, cells));
        }
        &self.half_widths
    }

    /// Marks `blocked` wherever a lethal cell (value 255 in `spat`) lies within the radius.
    pub fn inflate(&mut self, spat: &[u8], width: usize, radius: f64, resolution: f64, blocked: &mut [bool]) {
        let height = spat.len() / width.max(1);
        if height == 0 {
            return;
        }
        let shape = Shape {
            width,
            words: width.div_ceil(64).max(1),
            height,
        };
        self.kernel(radius, resolution, width.max(height));
        pack_lethal(spat, shape, &mut self.dilated);
        reset(&mut self.blocked, self.dilated.len());
        reset(&mut self.spare, self.dilated.len());
        reset(&mut self.zeros, height);
        // A negative radius has an empty kernel and blocks nothing.
        let max_half = self.half_widths.first().copied().unwrap_or(0);
        for level in 0..=max_half {
            if level > 0 {
                dilate(&self.dilated, &mut self.spare, height, &self.zeros);
                std::mem::swap(&mut self.dilated, &mut self.spare);
            }
            for (dy, _) in self.half_widths.iter().enumerate().filter(|(_, w)| **w == level) {
                let columns = self
                    .blocked
                    .chunks_exact_mut(height)
                    .zip(self.dilated.chunks_exact(height));
                columns.for_each(|(dst, src)| or_shifted(dst, src, dy, height));
            }
        }
        unpack(&self.blocked, shape, &mut self.row, blocked);
    }
}

/// Cells per row, words per row and rows of a bit grid.
#[derive(Debug, Clone, Copy)]
struct Shape {
    width: usize,
    words: usize,
    height: usize,
}

/// Empties a buffer and zeroes `len` words (keeping its allocation).
fn reset(bits: &mut Vec<u64>, len: usize) {
    bits.clear();
    bits.resize(len, 0);
}

/// Returns, for each row offset `dy = 0..=k`, the largest `dx` with the cell centre within
/// the radius, both at most `cells`.
fn disk_half_widths(radius: f64, resolution: f64, cells: usize) -> impl Iterator<Item = usize> {
    let limit = radius + RADIUS_SLACK;
    let within = move |dx: usize, dy: usize| (dx as f64 * resolution).hypot(dy as f64 * resolution) <= limit;
    let reach = ((limit / resolution).floor().clamp(0.0, 1e9) as usize + 1).min(cells);
    (0..=reach).take_while(move |dy| within(0, *dy)).map(move |dy| {
        let mut dx = 0;
        while dx < reach && within(dx + 1, dy) {
            dx += 1;
        }
        dx
    })
}

/// Packs `spat == 255` into word-major bits.
fn pack_lethal(spat: &[u8], shape: Shape, bits: &mut Vec<u64>) {
    reset(bits, shape.words * shape.height);
    for (y, row) in spat.chunks_exact(shape.width.max(1)).enumerate() {
        for (j, cells) in row.chunks(64).enumerate() {
            if let Some(word) = bits.get_mut(j * shape.height + y) {
                *word = lethal64(cells);
            }
        }
    }
}

/// Returns up to 64 cells as a word, bit `k` set when cell `k` is 255.
fn lethal64(cells: &[u8]) -> u64 {
    // Most runs of 64 cells hold no lethal cell; finding that is one vectorised pass.
    if !cells.contains(&255) {
        return 0;
    }
    // Sixteen cells at a time, a shape the compiler turns into one compare and one bit mask.
    let (sixteens, rest) = cells.as_chunks::<16>();
    let mut word = 0u64;
    for (j, chunk) in sixteens.iter().enumerate() {
        word |= u64::from(lethal16(chunk)) << (16 * j);
    }
    let done = 16 * sixteens.len();
    for (k, c) in rest.iter().enumerate() {
        word |= u64::from(*c == 255) << (done + k);
    }
    word
}

/// Returns sixteen bits, bit `k` set when cell `k` is 255.
fn lethal16(cells: &[u8; 16]) -> u16 {
    let mut bits = 0u16;
    for (k, c) in cells.iter().enumerate() {
        bits |= u16::from(*c == 255) << k;
    }
    bits
}

/// Dilates every bit row by one cell to each side: `dst` from `src`, column by column
/// (`zeros`, a column of zero words, stands beyond the first and last columns).
fn dilate(src: &[u64], dst: &mut [u64], height: usize, zeros: &[u64]) {
    let columns = src.chunks_exact(height);
    let prevs = std::iter::once(zeros).chain(columns.clone());
    let nexts = columns.clone().skip(1).chain(std::iter::once(zeros));
    let all = dst.chunks_exact_mut(height).zip(columns).zip(prevs).zip(nexts);
    for (((out, cur), prev), next) in all {
        let words = out.iter_mut().zip(cur).zip(prev).zip(next);
        // Bit 63 of the word to the left is the cell just left of bit 0, and so on.
        words.for_each(|(((o, c), p), n)| *o = c | (c << 1) | (c >> 1) | (p >> 63) | (n << 63));
    }
}

/// ORs `src` into `dst` shifted by `offset` words up and down (rows `iy + dy` and `iy - dy`
/// of one column).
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

/// Expands word-major bits into one flag per cell.
fn unpack(bits: &[u64], shape: Shape, row_bits: &mut Vec<u64>, blocked: &mut [bool]) {
    for (y, row) in blocked.chunks_exact_mut(shape.width.max(1)).enumerate() {
        row_bits.clear();
        // `bits` holds `words` columns of `height` words each.
        row_bits.extend((0..shape.words).map(|j| bits[j * shape.height + y]));
        unpack_row(row_bits, row);
    }
}

/// Expands one bit row into one flag per cell.
fn unpack_row(row_bits: &[u64], row: &mut [bool]) {
    for (cells, &word) in row.chunks_mut(64).zip(row_bits) {
        match word {
            0 => cells.fill(false),
            u64::MAX => cells.fill(true),
            _ => {
                let bytes = word.to_le_bytes();
                for (octet, byte) in cells.chunks_mut(8).zip(bytes) {
                    octet.copy_from_slice(&SPREAD[usize::from(byte)][..octet.len()]);
                }
            }
        }
    }
}

/// The flags of every byte's bits, bit 0 first.
static SPREAD: [[bool; 8]; 256] = spread_table();

const fn spread_table() -> [[bool; 8]; 256] {
    let mut table = [[false; 8]; 256];
    let mut byte = 0;
    while byte < 256 {
        let mut k = 0;
        while k < 8 {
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
    fn packing_and_unpacking_round_trip_at_every_length() {
        for len in [0, 1, 15, 16, 17, 33, 61, 63, 64] {
            let cells: Vec<u8> = (0..len).map(|k| [255, 254, 0, 255, 100][k % 5]).collect();
            let word = lethal64(&cells);
            let mut flags = vec![false; len];
            unpack_row(&[word], &mut flags);
            let expected: Vec<bool> = cells.iter().map(|c| *c == 255).collect();
            assert_eq!(flags, expected, "{len} cells");
        }
    }

    #[test]
    fn kernel_of_the_scout_radius() {
        let widths: Vec<usize> = disk_half_widths(0.35, 0.05, 200).collect();
        assert_eq!(widths, vec![7, 6, 6, 6, 5, 4, 3, 0]);
        let none: Vec<usize> = disk_half_widths(0.0, 0.05, 200).collect();
        assert_eq!(none, vec![0]);
    }

    #[test]
    fn inflation_matches_a_brute_force_disk_at_every_radius() {
        let (w, h) = (130, 23);
        let mut spat = vec![100u8; w * h];
        let mut state = 7u64;
        for cell in spat.iter_mut() {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            if state >> 58 == 0 {
                *cell = 255;
            }
        }
        spat[w * h - 1] = 255;
        spat[63] = 255;
        let mut inflation = Inflation::default();
        for radius in [0.0, 0.05, 0.12, 0.35, 0.6] {
            let mut blocked = vec![false; w * h];
            inflation.inflate(&spat, w, radius, 0.05, &mut blocked);
            for (i, cell) in blocked.iter().enumerate() {
                let (x, y) = ((i % w) as f64, (i / w) as f64);
                let near = (0..w * h).filter(|j| spat[*j] == 255).any(|j| {
                    let (u, v) = ((j % w) as f64, (j / w) as f64);
                    ((x - u) * 0.05).hypot((y - v) * 0.05) <= radius + RADIUS_SLACK
                });
                assert_eq!(*cell, near, "radius {radius}, cell {i}");
            }
        }
        let mut none: Vec<bool> = Vec::new();
        inflation.inflate(&[], 0, 0.35, 0.05, &mut none);
        inflation.inflate(&[], 5, 0.35, 0.05, &mut none);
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
