//! Binary image masks and COCO run-length encoding, exactly as pycocotools writes it.
//!
//! A mask is stored column-major, one bit per pixel (pixel `(col, row)` is bit
//! `col * height + row`), the order COCO's run lengths walk. A COCO RLE lists the
//! lengths of alternating runs of 0s and 1s in that order, starting with 0s; the
//! compressed string form writes each length (from the fourth on, as the difference to
//! the length two before it) in 5-bit groups, least significant first, each group
//! offset by 48 and marked with 0x20 when another group follows, the last group's 0x10
//! bit carrying the sign (pycocotools `rleToString` / `rleFrString`).

use serde::{Deserialize, Serialize};
use std::fmt;

/// The largest mask accepted (pixels), so a corrupt size cannot exhaust memory.
pub const MAX_PIXELS: u64 = 1 << 28;

/// Why a mask cannot be decoded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MaskError {
    /// The size is empty or larger than [`MAX_PIXELS`].
    Size {
        /// Width in pixels.
        width: u64,
        /// Height in pixels.
        height: u64,
    },
    /// A character of a compressed RLE string is outside `'0'..='o'`.
    RleChar {
        /// Byte offset in the string.
        at: usize,
        /// The character.
        found: char,
    },
    /// A run length is negative or too large, or the string ends inside a length.
    RleValue {
        /// Index of the run.
        run: usize,
    },
    /// The runs do not cover the mask's size exactly.
    RleLength {
        /// `height * width` from the RLE's `size`.
        expected: u64,
        /// The sum of the run lengths.
        found: u64,
    },
}

impl fmt::Display for MaskError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Size { width, height } => write!(
                f,
                "mask size {width} x {height} is empty or larger than {MAX_PIXELS} pixels"
            ),
            Self::RleChar { at, found } => write!(
                f,
                "RLE counts: character {found:?} at byte {at} is not a compressed RLE digit ('0' to 'o')"
            ),
            Self::RleValue { run } => write!(f, "RLE counts: run {run} is negative, too long, or cut short"),
            Self::RleLength { expected, found } => write!(
                f,
                "RLE runs cover {found} pixels but its size [h, w] has {expected}; the RLE does not belong to an image of that size"
            ),
        }
    }
}

impl std::error::Error for MaskError {}

/// A COCO RLE as JSON holds it: `size` is `[height, width]`; `counts` is the compressed
/// string (pycocotools `encode`) or the plain list of run lengths.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rle {
    /// `[height, width]`.
    pub size: [u64; 2],
    /// The run lengths.
    pub counts: Counts,
}

/// The run lengths of an [`Rle`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Counts {
    /// Compressed string form.
    Compressed(String),
    /// Plain list.
    Plain(Vec<u64>),
}

/// A binary mask over an image, one bit per pixel, column-major.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Mask {
    width: u32,
    height: u32,
    bits: Vec<u64>,
}

impl Mask {
    /// An empty (all false) mask of `width x height` pixels.
    pub fn new(width: u32, height: u32) -> Result<Self, MaskError> {
        let pixels = u64::from(width) * u64::from(height);
        if pixels == 0 || pixels > MAX_PIXELS {
            return Err(MaskError::Size {
                width: width.into(),
                height: height.into(),
            });
        }
        // At most MAX_PIXELS / 64 words.
        let words = pixels.div_ceil(64) as usize;
        Ok(Self {
            width,
            height,
            bits: vec![0; words],
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The bit index of a pixel, `None` outside the mask.
    pub fn index(&self, col: u32, row: u32) -> Option<u32> {
        (col < self.width && row < self.height).then(|| col * self.height + row)
    }

    /// Whether a pixel is set; `false` outside the mask.
    pub fn get(&self, col: u32, row: u32) -> bool {
        self.index(col, row).is_some_and(|i| self.get_index(i))
    }

    /// Whether the pixel of bit index `index` (see [`Mask::index`]) is set.
    pub fn get_index(&self, index: u32) -> bool {
        let word = self.bits.get((index >> 6) as usize).copied().unwrap_or(0);
        word >> (index & 63) & 1 == 1
    }

    /// Sets a pixel; outside the mask nothing happens and `false` is returned.
    pub fn set(&mut self, col: u32, row: u32) -> bool {
        let Some(i) = self.index(col, row) else {
            return false;
        };
        if let Some(word) = self.bits.get_mut((i >> 6) as usize) {
            *word |= 1 << (i & 63);
        }
        true
    }

    /// The number of set pixels.
    pub fn count(&self) -> u64 {
        self.bits.iter().map(|w| u64::from(w.count_ones())).sum()
    }

    /// Whether no pixel is set.
    pub fn is_empty(&self) -> bool {
        self.bits.iter().all(|&w| w == 0)
    }

    /// Sets bits `start..end` (column-major indices, `end <= pixels`).
    fn fill(&mut self, start: u64, end: u64) {
        let mut i = start;
        while i < end {
            let (word, bit) = ((i >> 6) as usize, i & 63);
            let n = (64 - bit).min(end - i);
            let ones = if n == 64 { u64::MAX } else { ((1u64 << n) - 1) << bit };
            if let Some(w) = self.bits.get_mut(word) {
                *w |= ones;
            }
            i += n;
        }
    }

    /// Decodes a COCO RLE (compressed or plain).
    pub fn from_rle(rle: &Rle) -> Result<Self, MaskError> {
        let [height, width] = rle.size;
        let too_big = || MaskError::Size { width, height };
        let (w, h) = (
            u32::try_from(width).map_err(|_| too_big())?,
            u32::try_from(height).map_err(|_| too_big())?,
        );
        let mut mask = Self::new(w, h)?;
        let runs = match &rle.counts {
            Counts::Compressed(s) => decode_counts(s)?,
            Counts::Plain(v) => v.clone(),
        };
        let expected = width * height;
        let mut at = 0u64;
        for (i, &run) in runs.iter().enumerate() {
            let end = at
                .checked_add(run)
                .filter(|&e| e <= expected)
                .ok_or(MaskError::RleLength {
                    expected,
                    found: runs.iter().fold(0u64, |a, &r| a.saturating_add(r)),
                })?;
            if i % 2 == 1 {
                mask.fill(at, end);
            }
            at = end;
        }
        if at != expected {
            return Err(MaskError::RleLength { expected, found: at });
        }
        Ok(mask)
    }

    /// Encodes the mask as pycocotools does (compressed counts).
    pub fn to_rle(&self) -> Rle {
        let total = u64::from(self.width) * u64::from(self.height);
        let mut runs = Vec::new();
        let (mut value, mut run) = (false, 0u64);
        for i in 0..total {
            // `i < width * height <= u32::MAX` by construction.
            let bit = self.get_index(i as u32);
            if bit != value {
                runs.push(run);
                (value, run) = (bit, 0);
            }
            run += 1;
        }
        runs.push(run);
        Rle {
            size: [self.height.into(), self.width.into()],
            counts: Counts::Compressed(encode_counts(&runs)),
        }
    }
}

/// Decodes a compressed RLE string into run lengths (pycocotools `rleFrString`).
pub fn decode_counts(s: &str) -> Result<Vec<u64>, MaskError> {
    let mut runs: Vec<u64> = Vec::with_capacity(s.len());
    let bytes = s.as_bytes();
    let mut at = 0;
    while at < bytes.len() {
        let run = runs.len();
        let (mut x, mut k, mut more) = (0i64, 0u32, true);
        while more {
            let byte = *bytes.get(at).ok_or(MaskError::RleValue { run })?;
            let c = byte.wrapping_sub(48);
            if c > 63 {
                let found = s.get(at..).and_then(|t| t.chars().next()).unwrap_or('?');
                return Err(MaskError::RleChar { at, found });
            }
            if k >= 12 {
                return Err(MaskError::RleValue { run });
            }
            x |= i64::from(c & 0x1f) << (5 * k);
            more = c & 0x20 != 0;
            at += 1;
            k += 1;
            if !more && c & 0x10 != 0 {
                x |= -1i64 << (5 * k);
            }
        }
        if run > 2 {
            let base = runs.get(run - 2).copied().unwrap_or(0);
            x = x.checked_add(base as i64).ok_or(MaskError::RleValue { run })?;
        }
        runs.push(
            u64::try_from(x)
                .ok()
                .filter(|&v| v <= u64::from(u32::MAX))
                .ok_or(MaskError::RleValue { run })?,
        );
    }
    Ok(runs)
}

/// Encodes run lengths as a compressed RLE string (pycocotools `rleToString`).
pub fn encode_counts(runs: &[u64]) -> String {
    let mut out = String::new();
    for (i, &run) in runs.iter().enumerate() {
        let mut x = run as i64;
        if i > 2 {
            x -= runs.get(i - 2).copied().unwrap_or(0) as i64;
        }
        loop {
            let mut c = (x & 0x1f) as u8;
            x >>= 5;
            let more = if c & 0x10 != 0 { x != -1 } else { x != 0 };
            if more {
                c |= 0x20;
            }
            out.push(char::from(c + 48));
            if !more {
                break;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fill_sets_exactly_the_range_across_words() {
        let mut m = Mask::new(10, 20).unwrap();
        m.fill(60, 131);
        for i in 0..200 {
            assert_eq!(m.get_index(i), (60..131).contains(&i), "bit {i}");
        }
        assert_eq!(m.count(), 71);
    }

    #[test]
    fn encoding_round_trips() {
        let mut m = Mask::new(7, 5).unwrap();
        for (c, r) in [(0, 0), (0, 1), (3, 4), (4, 0), (6, 4)] {
            m.set(c, r);
        }
        let rle = m.to_rle();
        assert_eq!(Mask::from_rle(&rle).unwrap(), m);
    }

    #[test]
    fn bad_strings_and_sizes_are_errors() {
        let rle = |counts: &str, size| Rle {
            size,
            counts: Counts::Compressed(counts.into()),
        };
        assert!(matches!(
            Mask::from_rle(&rle("0 1", [2, 2])),
            Err(MaskError::RleChar { at: 1, .. })
        ));
        assert!(matches!(
            Mask::from_rle(&rle("9", [2, 2])),
            Err(MaskError::RleLength { expected: 4, found: 9 })
        ));
        assert!(matches!(
            Mask::from_rle(&rle("`", [2, 2])),
            Err(MaskError::RleValue { run: 0 })
        ));
        assert!(matches!(Mask::from_rle(&rle("4", [0, 2])), Err(MaskError::Size { .. })));
        assert!(matches!(
            Mask::from_rle(&rle("4", [1 << 20, 1 << 20])),
            Err(MaskError::Size { .. })
        ));
        assert!(matches!(
            Mask::from_rle(&rle("ooooooooooooo0", [2, 2])),
            Err(MaskError::RleValue { .. })
        ));
    }
}
