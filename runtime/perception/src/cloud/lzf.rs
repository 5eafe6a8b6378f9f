//! LZF decompression, as PCL writes `binary_compressed` data (liblzf's format).
//!
//! A compressed stream is a sequence of chunks. A control byte `c < 32` starts a literal
//! run of `c + 1` bytes copied as they are; any other control byte is a back reference:
//! its top three bits are the length minus 2 (7 means a further length byte follows),
//! and its low five bits with the next byte give the offset minus 1 back from the end of
//! the output. Every read and every reference is checked, so corrupt input is an error.

use std::fmt;

/// Why an LZF stream cannot be decompressed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum LzfError {
    /// The stream ends inside a chunk.
    Truncated {
        /// Offset in the compressed stream of the chunk that is cut short.
        at: usize,
    },
    /// A back reference points before the start of the output.
    BadReference {
        /// Offset in the compressed stream of the reference.
        at: usize,
        /// How far back it points.
        offset: usize,
        /// How many bytes had been written.
        written: usize,
    },
    /// The output would exceed the announced size.
    TooLong {
        /// The announced size.
        expected: usize,
    },
    /// The stream ended before the announced size was reached.
    TooShort {
        /// The announced size.
        expected: usize,
        /// What the stream gave.
        found: usize,
    },
}

impl fmt::Display for LzfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Truncated { at } => write!(f, "LZF data ends inside the chunk at byte {at}"),
            Self::BadReference { at, offset, written } => write!(
                f,
                "LZF back reference at byte {at} points {offset} bytes back, but only {written} bytes were written"
            ),
            Self::TooLong { expected } => {
                write!(f, "LZF data decompresses to more than the announced {expected} bytes")
            }
            Self::TooShort { expected, found } => write!(
                f,
                "LZF data decompresses to {found} bytes, but {expected} were announced"
            ),
        }
    }
}

impl std::error::Error for LzfError {}

/// Decompresses `input` into exactly `expected` bytes.
pub fn decompress(input: &[u8], expected: usize) -> Result<Vec<u8>, LzfError> {
    let mut out = Vec::with_capacity(expected);
    let mut at = 0;
    while let Some(&control) = input.get(at) {
        let chunk = at;
        at += 1;
        if control < 32 {
            let len = usize::from(control) + 1;
            let literal = input.get(at..at + len).ok_or(LzfError::Truncated { at: chunk })?;
            if out.len() + len > expected {
                return Err(LzfError::TooLong { expected });
            }
            out.extend_from_slice(literal);
            at += len;
        } else {
            let mut len = usize::from(control >> 5);
            if len == 7 {
                len += usize::from(*input.get(at).ok_or(LzfError::Truncated { at: chunk })?);
                at += 1;
            }
            len += 2;
            let low = usize::from(*input.get(at).ok_or(LzfError::Truncated { at: chunk })?);
            at += 1;
            let offset = ((usize::from(control & 0x1f) << 8) | low) + 1;
            copy_back(&mut out, offset, len, expected, chunk)?;
        }
    }
    if out.len() != expected {
        return Err(LzfError::TooShort {
            expected,
            found: out.len(),
        });
    }
    Ok(out)
}

/// Appends `len` bytes copied from `offset` bytes back; the ranges may overlap.
fn copy_back(out: &mut Vec<u8>, offset: usize, len: usize, expected: usize, at: usize) -> Result<(), LzfError> {
    let written = out.len();
    let start = written
        .checked_sub(offset)
        .ok_or(LzfError::BadReference { at, offset, written })?;
    if written + len > expected {
        return Err(LzfError::TooLong { expected });
    }
    for i in start..start + len {
        // `i < out.len()` always: `start + k` trails the growing end by `offset >= 1`.
        let byte = out[i];
        out.push(byte);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_and_overlapping_references_decode() {
        // "abc" as a literal, then a reference of length 6 one byte back ("cccccc").
        let data = [2, b'a', b'b', b'c', (4 << 5), 0];
        assert_eq!(decompress(&data, 9).unwrap(), b"abccccccc");
    }

    #[test]
    fn long_references_read_the_extra_length_byte() {
        // Literal "x", then length 7 + 3 + 2 = 12 one byte back.
        let data = [0, b'x', 0xe0, 3, 0];
        assert_eq!(decompress(&data, 13).unwrap(), vec![b'x'; 13]);
    }

    #[test]
    fn corrupt_streams_are_errors() {
        assert_eq!(decompress(&[5, b'a'], 6), Err(LzfError::Truncated { at: 0 }));
        assert!(matches!(
            decompress(&[0, b'a', 0x20, 4], 10),
            Err(LzfError::BadReference { offset: 5, .. })
        ));
        assert_eq!(decompress(&[1, b'a', b'b'], 1), Err(LzfError::TooLong { expected: 1 }));
        assert_eq!(
            decompress(&[1, b'a', b'b'], 3),
            Err(LzfError::TooShort { expected: 3, found: 2 })
        );
        assert_eq!(decompress(&[0xe0], 10), Err(LzfError::Truncated { at: 0 }));
    }
}
