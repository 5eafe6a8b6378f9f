//! A fast, non-cryptographic hasher for the checker's maps (the multiply-rotate hash
//! used inside rustc). Keys are names from a local file, so resistance to hash
//! flooding is not needed, and hashing short strings is several times faster than
//! with the standard SipHash.

use std::collections::{HashMap, HashSet};
use std::hash::{BuildHasherDefault, Hasher};

const SEED: u64 = 0x51_7c_c1_b7_27_22_0a_95;

/// The hasher state.
#[derive(Debug, Clone, Copy, Default)]
pub struct FxHasher {
    hash: u64,
}

impl FxHasher {
    fn add(&mut self, word: u64) {
        self.hash = (self.hash.rotate_left(5) ^ word).wrapping_mul(SEED);
    }
}

impl Hasher for FxHasher {
    fn write(&mut self, bytes: &[u8]) {
        let mut chunks = bytes.chunks_exact(8);
        for chunk in &mut chunks {
            let mut word = [0u8; 8];
            word.copy_from_slice(chunk);
            self.add(u64::from_le_bytes(word));
        }
        for &b in chunks.remainder() {
            self.add(u64::from(b));
        }
    }

    fn write_u8(&mut self, i: u8) {
        self.add(u64::from(i));
    }

    fn write_u32(&mut self, i: u32) {
        self.add(u64::from(i));
    }

    fn write_u64(&mut self, i: u64) {
        self.add(i);
    }

    fn write_usize(&mut self, i: usize) {
        self.add(i as u64);
    }

    fn finish(&self) -> u64 {
        // The multiply leaves the best-mixed bits at the top; hash tables index with the low bits.
        self.hash.rotate_left(26)
    }
}

/// A hash map with [`FxHasher`].
pub type FxHashMap<K, V> = HashMap<K, V, BuildHasherDefault<FxHasher>>;
/// A hash set with [`FxHasher`].
pub type FxHashSet<K> = HashSet<K, BuildHasherDefault<FxHasher>>;

/// Returns an empty map with room for `n` entries.
pub fn map_with_capacity<K, V>(n: usize) -> FxHashMap<K, V> {
    FxHashMap::with_capacity_and_hasher(n, BuildHasherDefault::default())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_keys_hash_equal_and_maps_work() {
        let mut m: FxHashMap<(Option<&str>, u8), usize> = map_with_capacity(4);
        m.insert((Some("car"), 1), 7);
        m.insert((None, 1), 8);
        assert_eq!(m.get(&(Some("car"), 1)), Some(&7));
        assert_eq!(m.get(&(None, 1)), Some(&8));
        assert_eq!(m.get(&(Some("cars"), 1)), None);
        let hash = |s: &str| {
            let mut h = FxHasher::default();
            h.write(s.as_bytes());
            h.finish()
        };
        assert_eq!(hash("manhole cover"), hash("manhole cover"));
        assert_ne!(hash("manhole cover"), hash("manhole covers"));
    }

    #[test]
    fn low_bits_spread_over_similar_keys() {
        let mut buckets = [0usize; 64];
        for i in 0..6400 {
            let mut h = FxHasher::default();
            h.write(format!("item{i}").as_bytes());
            h.write_u8(0xff);
            h.write_usize(i % 3);
            if let Some(b) = buckets.get_mut((h.finish() % 64) as usize) {
                *b += 1;
            }
        }
        assert!(buckets.iter().all(|&n| (50..=150).contains(&n)), "{buckets:?}");
    }
}
