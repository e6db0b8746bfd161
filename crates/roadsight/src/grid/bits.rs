//! A dense bit set over voxel indices: 1 bit per voxel.

use roaring::RoaringBitmap;

/// A dense bit set of fixed length, stored in 64-bit words.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BitGrid {
    words: Vec<u64>,
    len: usize,
}

impl BitGrid {
    /// `len` bits, all clear.
    pub fn new(len: usize) -> BitGrid {
        BitGrid {
            words: vec![0; len.div_ceil(64)],
            len,
        }
    }

    /// The number of bits.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the set has no bit at all (length zero).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Whether bit `i` is set. Panics when `i >= len` only in debug builds; callers index
    /// within the grid.
    #[inline]
    pub fn get(&self, i: usize) -> bool {
        debug_assert!(i < self.len);
        (self.words[i >> 6] >> (i & 63)) & 1 == 1
    }

    /// Sets bit `i`.
    #[inline]
    pub fn set(&mut self, i: usize) {
        debug_assert!(i < self.len);
        self.words[i >> 6] |= 1 << (i & 63);
    }

    /// Clears every bit, keeping the allocation.
    pub fn clear(&mut self) {
        self.words.fill(0);
    }

    /// The number of set bits.
    pub fn count_ones(&self) -> usize {
        self.words.iter().map(|w| w.count_ones() as usize).sum()
    }

    /// `self |= other`. Both must have the same length.
    pub fn union_with(&mut self, other: &BitGrid) {
        debug_assert_eq!(self.len, other.len);
        for (a, b) in self.words.iter_mut().zip(&other.words) {
            *a |= b;
        }
    }

    /// The number of bits set in `self | other`, without allocating.
    pub fn count_union(&self, other: &BitGrid) -> usize {
        self.words
            .iter()
            .zip(&other.words)
            .map(|(a, b)| (a | b).count_ones() as usize)
            .sum()
    }

    /// The set bits in increasing order.
    pub fn ones(&self) -> impl Iterator<Item = usize> + '_ {
        self.words.iter().enumerate().flat_map(|(wi, &w)| {
            let mut w = w;
            std::iter::from_fn(move || {
                if w == 0 {
                    return None;
                }
                let b = w.trailing_zeros() as usize;
                w &= w - 1;
                Some(wi * 64 + b)
            })
        })
    }

    /// The `len` bits (at most 64) from bit `start`, as the low bits of a word.
    #[inline]
    pub fn bits(&self, start: usize, len: usize) -> u64 {
        debug_assert!((1..=64).contains(&len) && start + len <= self.len);
        let (w, off) = (start >> 6, start & 63);
        let mut v = self.words[w] >> off;
        if off + len > 64 {
            v |= self.words[w + 1] << (64 - off);
        }
        if len == 64 {
            v
        } else {
            v & ((1u64 << len) - 1)
        }
    }

    /// Sets the bits `start ..= end` (at most 64 of them).
    #[inline]
    pub fn set_run(&mut self, start: usize, end: usize) {
        debug_assert!(start <= end && end - start < 64 && end < self.len);
        let n = end - start + 1;
        let mask = if n == 64 { u64::MAX } else { (1u64 << n) - 1 };
        let (w, off) = (start >> 6, start & 63);
        self.words[w] |= mask << off;
        if off + n > 64 {
            self.words[w + 1] |= mask >> (64 - off);
        }
    }

    /// ORs the low bits of `mask` into the bits from `start` on (`start + 64 - mask.leading_zeros()`
    /// must not exceed the length).
    #[inline]
    pub fn or_bits(&mut self, start: usize, mask: u64) {
        if mask == 0 {
            return;
        }
        debug_assert!(start + (64 - mask.leading_zeros() as usize) <= self.len);
        let (w, off) = (start >> 6, start & 63);
        self.words[w] |= mask << off;
        // What spills into the next word, without a branch on whether any does (shifted in two
        // steps: zero when `off` is 0); the last word has no next one and nothing spills.
        let spill = (mask >> 1) >> (63 - off);
        if let Some(next) = self.words.get_mut(w + 1) {
            *next |= spill;
        }
    }

    /// The raw words (bit `i` is bit `i % 64` of word `i / 64`).
    pub fn words(&self) -> &[u64] {
        &self.words
    }

    /// The words, to set bits in bulk (bit `i` is bit `i % 64` of word `i / 64`; bits at or
    /// beyond [`Self::len`] must stay clear).
    pub(crate) fn words_mut(&mut self) -> &mut [u64] {
        &mut self.words
    }

    /// The size of the storage in bytes.
    pub fn bytes(&self) -> usize {
        self.words.len() * 8
    }
}

/// The set bits of `grid` that are not in `except`, as a compressed bitmap.
pub fn roaring_of(grid: &BitGrid, except: Option<&BitGrid>) -> RoaringBitmap {
    let words = grid.words();
    let mut out = RoaringBitmap::new();
    let iter = words.iter().enumerate().flat_map(|(i, &w)| {
        let w = except.map_or(w, |x| w & !x.words()[i]);
        let base = (i * 64) as u32;
        BitIter(w).map(move |b| base + b)
    });
    // The iterator is ascending, so appending cannot fail.
    let _ = out.append(iter);
    out.optimize();
    out
}

/// The positions of the set bits of a word, lowest first.
struct BitIter(u64);

impl Iterator for BitIter {
    type Item = u32;
    fn next(&mut self) -> Option<u32> {
        if self.0 == 0 {
            return None;
        }
        let b = self.0.trailing_zeros();
        self.0 &= self.0 - 1;
        Some(b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_get_count_union() {
        let mut a = BitGrid::new(130);
        a.set(0);
        a.set(64);
        a.set(129);
        assert!(a.get(64) && !a.get(63));
        assert_eq!(a.count_ones(), 3);
        let mut b = BitGrid::new(130);
        b.set(64);
        b.set(1);
        assert_eq!(a.count_union(&b), 4);
        a.union_with(&b);
        assert_eq!(a.ones().collect::<Vec<_>>(), vec![0, 1, 64, 129]);
        a.clear();
        assert_eq!(a.count_ones(), 0);
    }

    #[test]
    fn runs_across_word_boundaries() {
        for start in [0usize, 5, 60, 63, 64, 100] {
            for len in [1usize, 2, 7, 25, 63, 64] {
                let mut a = BitGrid::new(300);
                a.set_run(start, start + len - 1);
                assert_eq!(a.count_ones(), len);
                assert_eq!(a.ones().next(), Some(start));
                let want = if len == 64 { u64::MAX } else { (1 << len) - 1 };
                assert_eq!(a.bits(start, len), want);
                assert_eq!(a.bits(start + 1, len) & 1, u64::from(len > 1));
            }
        }
    }

    #[test]
    fn or_bits_sets_what_single_bits_set() {
        // 190 bits: the last word holds bits 128 .. 189, and masks end at its last bit.
        for start in [0usize, 1, 5, 60, 63, 64, 100, 127, 128, 150, 189] {
            for mask in [1u64, 0b1011, 0x1FF_FFFF, u64::MAX >> 1, u64::MAX] {
                let bits = 64 - mask.leading_zeros() as usize;
                if start + bits > 190 {
                    continue;
                }
                let mut a = BitGrid::new(190);
                a.or_bits(start, mask);
                let mut b = BitGrid::new(190);
                (0..bits)
                    .filter(|i| mask >> i & 1 == 1)
                    .for_each(|i| b.set(start + i));
                assert_eq!(a, b, "start {start} mask {mask:#x}");
            }
        }
    }
}
