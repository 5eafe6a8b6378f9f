//! A circular bucket queue (Dial's algorithm) over coarse integer keys.
//!
//! A* with a consistent heuristic pushes keys no lower than the one it last popped and
//! at most one move's weight plus one heuristic step above it. Ordered by
//! `key >> shift`, every live key then falls within a window of `span` coarse values
//! from the current one, so `span` buckets used round-robin hold them all: a push is an
//! index and a `Vec::push`, a pop a `Vec::pop`, and nothing is ever moved between
//! buckets (a radix heap moves every entry once or twice). Entries of one coarse key
//! leave last in, first out, which is deterministic.

/// A monotone min-queue of `(key, item)` ordered by `key >> shift`.
#[derive(Debug, Clone)]
pub struct BucketQueue<T> {
    buckets: Vec<Vec<(u64, T)>>,
    /// `buckets.len() - 1`; the length is a power of two.
    mask: u64,
    shift: u32,
    /// Coarse key of the bucket popped from.
    current: u64,
    /// Whether anything was pushed since the last reset (the first push sets `current`).
    started: bool,
    len: usize,
}

impl<T: Copy> BucketQueue<T> {
    /// A queue for coarse keys `key >> shift` that stay below `current + span`; `span`
    /// is rounded up to a power of two.
    pub fn new(shift: u32, span: u64) -> Self {
        let count = span.max(1).next_power_of_two();
        Self {
            buckets: (0..count).map(|_| Vec::new()).collect(),
            mask: count - 1,
            shift: shift.min(63),
            current: 0,
            started: false,
            len: 0,
        }
    }

    /// Returns the number of buckets.
    pub fn span(&self) -> u64 {
        self.mask + 1
    }

    /// Empties the queue and orders by `key >> shift` from now on, keeping the buffers.
    pub fn reset(&mut self, shift: u32) {
        for b in &mut self.buckets {
            b.clear();
        }
        self.shift = shift.min(63);
        self.current = 0;
        self.started = false;
        self.len = 0;
    }

    /// Returns whether the queue is empty.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Adds an entry whose coarse key is below `current + span`. The first push after a
    /// reset sets the current key. A key below the current one goes into the current
    /// bucket and keeps its exact value (the queue is monotone; with a consistent
    /// heuristic that never happens). The current key stays where the last pop left it,
    /// also when the queue runs empty: A* then pushes the popped cell's neighbours, whose
    /// keys are at least the popped one.
    #[inline]
    pub fn push(&mut self, key: u64, item: T) {
        if !self.started {
            self.current = key >> self.shift;
            self.started = true;
        }
        let coarse = (key >> self.shift).max(self.current);
        debug_assert!(coarse - self.current <= self.mask, "a key beyond the queue's span");
        // The mask keeps the index below the bucket count.
        self.buckets[(coarse & self.mask) as usize].push((key, item));
        self.len += 1;
    }

    /// Removes and returns an entry of the lowest coarse key.
    #[inline]
    pub fn pop(&mut self) -> Option<(u64, T)> {
        if self.len == 0 {
            return None;
        }
        loop {
            if let Some(entry) = self.buckets[(self.current & self.mask) as usize].pop() {
                self.len -= 1;
                return Some(entry);
            }
            self.current += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pops_by_coarse_key_round_the_ring_and_keeps_exact_keys() {
        let mut q = BucketQueue::new(2, 4);
        assert_eq!(q.span(), 4);
        // Coarse keys 25, 25, 26 and 28: all within 4 of the first.
        for (k, i) in [(100, 0), (103, 1), (105, 2), (112, 3)] {
            q.push(k, i);
        }
        let mut out = Vec::new();
        while let Some(e) = q.pop() {
            out.push(e);
            if e.1 == 2 {
                // Coarse 29 wraps onto the bucket coarse 25 used.
                q.push(116, 4);
            }
        }
        assert_eq!(out, [(103, 1), (100, 0), (105, 2), (112, 3), (116, 4)]);
        assert!(q.is_empty());
        assert_eq!(q.pop(), None);
        // Run empty, the queue keeps its current key: a lower key leaves before a higher one.
        q.push(121, 5);
        q.push(117, 6);
        q.push(122, 7);
        assert_eq!(q.pop(), Some((117, 6)));
        assert_eq!(q.pop(), Some((122, 7)));
        assert_eq!(q.pop(), Some((121, 5)));
    }

    #[test]
    fn a_key_below_the_current_one_is_kept_exact_and_leaves_next() {
        let mut q = BucketQueue::new(0, 8);
        q.push(10, 'a');
        q.push(12, 'b');
        assert_eq!(q.pop(), Some((10, 'a')));
        assert_eq!(q.pop(), Some((12, 'b')));
        q.push(15, 'c');
        q.push(11, 'd');
        assert_eq!(q.pop(), Some((11, 'd')));
        assert_eq!(q.pop(), Some((15, 'c')));
        // After a reset the first push sets the current key anew.
        q.reset(0);
        q.push(1000, 'e');
        assert_eq!(q.pop(), Some((1000, 'e')));
    }
}
