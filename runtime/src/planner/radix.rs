//! A radix heap: a monotone priority queue over integer keys.
//!
//! A* with a consistent heuristic pops keys (`f = g + h`) that never decrease, which is
//! all a radix heap asks. Bucket `i > 0` holds the keys that first differ from the last
//! popped key in bit `i - 1`; bucket 0 holds keys equal to it. Popping empties bucket 0
//! first; when it is empty, the lowest non-empty bucket's minimum becomes the new last
//! key and its entries move to lower buckets. Every entry moves at most 64 times and
//! usually once or twice, so a push or pop costs a few operations and no comparison
//! with the other entries.
//!
//! Ties: entries of equal key leave bucket 0 last in, first out, which is deterministic.
//!
//! A coarse heap ([`RadixHeap::coarse`]) buckets by `key >> shift`: entries whose keys
//! agree above the low `shift` bits count as equal (they leave last in, first out);
//! the entries keep their exact keys.

/// Bucket count: key equal to the last popped one, or first differing in one of 64 bits.
const BUCKETS: usize = 65;

/// A monotone min-queue of `(key, item)`.
#[derive(Debug, Clone)]
pub struct RadixHeap<T = u32> {
    last: u64,
    len: usize,
    shift: u32,
    buckets: Vec<Vec<(u64, T)>>,
}

impl<T: Copy> Default for RadixHeap<T> {
    fn default() -> Self {
        Self::coarse(0)
    }
}

impl<T: Copy> RadixHeap<T> {
    /// A heap that orders by `key >> shift` only: entries whose keys agree above the
    /// low `shift` bits leave in any (deterministic) order.
    pub fn coarse(shift: u32) -> Self {
        Self {
            last: 0,
            len: 0,
            shift: shift.min(63),
            buckets: vec![Vec::new(); BUCKETS],
        }
    }

    /// Orders by `key >> shift` from now on; only for an empty heap.
    pub fn set_shift(&mut self, shift: u32) {
        debug_assert!(self.is_empty());
        self.shift = shift.min(63);
        self.last = 0;
    }
}

/// Returns the bucket of a coarse key relative to the last popped one.
#[inline]
fn bucket(coarse: u64, last: u64) -> usize {
    (u64::BITS - (coarse ^ last).leading_zeros()) as usize
}

impl<T: Copy> RadixHeap<T> {
    /// Empties the heap, keeping its buffers.
    pub fn clear(&mut self) {
        for b in &mut self.buckets {
            b.clear();
        }
        self.last = 0;
        self.len = 0;
    }

    /// Returns the number of entries.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Returns whether the heap is empty.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Adds an entry. A key below the last popped one is raised to it (the queue is
    /// monotone; with a consistent heuristic that never happens).
    #[inline]
    pub fn push(&mut self, key: u64, item: T) {
        let key = key.max(self.last << self.shift);
        let b = bucket(key >> self.shift, self.last);
        // `bucket` returns 0..=64 and there are 65 buckets.
        self.buckets[b].push((key, item));
        self.len += 1;
    }

    /// Removes and returns an entry of the lowest key.
    #[inline]
    pub fn pop(&mut self) -> Option<(u64, T)> {
        if self.buckets[0].is_empty() {
            self.refill()?;
        }
        let entry = self.buckets[0].pop()?;
        self.len -= 1;
        Some(entry)
    }

    /// Moves the lowest non-empty bucket down so that bucket 0 holds its minimum.
    fn refill(&mut self) -> Option<()> {
        let i = self.buckets.iter().position(|b| !b.is_empty())?;
        let mut moving = std::mem::take(&mut self.buckets[i]);
        let shift = self.shift;
        self.last = moving.iter().map(|&(k, _)| k >> shift).min()?;
        for &(key, item) in &moving {
            let b = bucket(key >> shift, self.last);
            // Every entry of bucket `i` now falls into a lower bucket.
            self.buckets[b].push((key, item));
        }
        moving.clear();
        // Give the emptied bucket its buffer back, so pushes into it do not allocate.
        self.buckets[i] = moving;
        Some(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pops_in_key_order_with_equal_keys_last_in_first_out() {
        let mut h = RadixHeap::default();
        for (k, i) in [(5, 0), (3, 1), (9, 2), (3, 3), (1 << 40, 4), (7, 5)] {
            h.push(k, i);
        }
        let mut out = Vec::new();
        while let Some(e) = h.pop() {
            out.push(e);
            if e.0 == 5 {
                h.push(6, 6);
            }
        }
        assert_eq!(out, [(3, 3), (3, 1), (5, 0), (6, 6), (7, 5), (9, 2), (1 << 40, 4)]);
        assert!(h.is_empty());
    }

    #[test]
    fn a_coarse_heap_orders_by_the_high_bits_and_keeps_exact_keys() {
        let mut h = RadixHeap::coarse(4);
        for (k, i) in [(40, 0), (17, 1), (31, 2), (16, 3), (100, 4)] {
            h.push(k, i);
        }
        let mut out = Vec::new();
        while let Some(e) = h.pop() {
            out.push(e);
        }
        // 16, 17 and 31 share the coarse key 1 and leave, in some order, before 40 and 100.
        let coarse: Vec<u64> = out.iter().map(|&(k, _)| k >> 4).collect();
        assert_eq!(coarse, [1, 1, 1, 2, 6]);
        let mut keys: Vec<u64> = out.iter().map(|&(k, _)| k).collect();
        keys.sort_unstable();
        assert_eq!(keys, [16, 17, 31, 40, 100]);
        // A key below the floor is raised to it, never lost.
        let mut h = RadixHeap::coarse(4);
        h.push(40, 0);
        assert_eq!(h.pop(), Some((40, 0)));
        h.push(3, 1);
        assert_eq!(h.pop(), Some((32, 1)));
    }
}
