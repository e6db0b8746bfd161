//! Coverage sets: what each candidate sees, over merged, weighted elements.
//!
//! A candidate's raw items are voxel indices (LO, surface) or ground-cell indices (coverage).
//! Items seen by exactly the same candidates can never be told apart by any selection, so they
//! are merged into one *element* whose weight is their number. This shrinks the greedy and the
//! MILP by orders of magnitude (each element is one row of the MILP) without changing any
//! objective value.
//!
//! Items are grouped by a 128-bit signature: the XOR of two seeded 64-bit keys per candidate
//! that sees them. Two different candidate sets share a signature with probability about
//! `2^-128` per pair.

use std::collections::HashMap;

use rayon::prelude::*;
use roaring::RoaringBitmap;

use crate::grid::BitGrid;

/// Every candidate's elements, and each element's weight.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct CoverageSets {
    /// How many raw items (voxels or cells) each element stands for.
    pub weights: Vec<u64>,
    /// Each candidate's elements, ascending.
    pub sets: Vec<Vec<u32>>,
}

/// SplitMix64: the keys of a candidate's signature.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl CoverageSets {
    /// Merges the raw item sets of candidates into weighted elements. Element ids follow the
    /// order of each element's lowest item, so the result depends only on `items`.
    pub fn from_items(items: &[RoaringBitmap]) -> CoverageSets {
        CoverageSets::from_weighted_items(items, |_| 1)
    }

    /// As [`CoverageSets::from_items`], each raw item weighing `weight(item)` (an element weighs
    /// the sum of its items').
    pub fn from_weighted_items(
        items: &[RoaringBitmap],
        weight: impl Fn(u32) -> u64,
    ) -> CoverageSets {
        let universe = items
            .iter()
            .filter_map(RoaringBitmap::max)
            .max()
            .map_or(0, |m| m as usize + 1);
        let mut sig = vec![[0u64; 2]; universe];
        for (c, set) in items.iter().enumerate() {
            let key = [mix(2 * c as u64), mix(2 * c as u64 + 1)];
            for v in set {
                let s = &mut sig[v as usize];
                s[0] ^= key[0];
                s[1] ^= key[1];
            }
        }
        let mut seen = RoaringBitmap::new();
        for set in items {
            seen |= set;
        }
        let mut element_of = vec![u32::MAX; universe];
        let mut ids: HashMap<[u64; 2], u32> = HashMap::new();
        let mut weights: Vec<u64> = Vec::new();
        for v in &seen {
            let next = weights.len() as u32;
            let e = *ids.entry(sig[v as usize]).or_insert(next);
            if e == next {
                weights.push(0);
            }
            weights[e as usize] += weight(v);
            element_of[v as usize] = e;
        }
        let sets = items
            .par_iter()
            .map(|set| {
                let mut s: Vec<u32> = set.iter().map(|v| element_of[v as usize]).collect();
                s.sort_unstable();
                s.dedup();
                s
            })
            .collect();
        CoverageSets { weights, sets }
    }

    /// The number of candidates.
    pub fn candidates(&self) -> usize {
        self.sets.len()
    }

    /// The number of merged elements.
    pub fn elements(&self) -> usize {
        self.weights.len()
    }

    /// The weight every candidate together covers: the most any selection can reach.
    pub fn total(&self) -> u64 {
        self.weights.iter().sum()
    }

    /// The number of (candidate, element) pairs: the size of the MILP's matrix.
    pub fn nonzeros(&self) -> usize {
        self.sets.iter().map(Vec::len).sum()
    }

    /// The weight the `chosen` candidates cover together.
    pub fn value(&self, chosen: &[usize]) -> u64 {
        let mut covered = vec![false; self.elements()];
        let mut v = 0;
        for &c in chosen {
            for &e in &self.sets[c] {
                if !covered[e as usize] {
                    covered[e as usize] = true;
                    v += self.weights[e as usize];
                }
            }
        }
        v
    }

    /// The candidates no other one dominates: `d` dominates `c` when it is of the same group,
    /// costs no more, and covers every element `c` covers (among equals, the lowest index
    /// stays). Any selection can trade a dominated candidate for one that dominates it without
    /// losing value or breaking a group count or budget, so the optimum over the candidates
    /// kept is the optimum over all. `None` when the check would need more than `max_bits`
    /// bits of memory.
    pub fn undominated(
        &self,
        group: &[usize],
        cost: &[f64],
        max_bits: usize,
    ) -> Option<Vec<usize>> {
        let n = self.candidates();
        let words = self.elements().div_ceil(64);
        if n.checked_mul(words.max(1) * 64)? > max_bits {
            return None;
        }
        let bits: Vec<Vec<u64>> = self
            .sets
            .par_iter()
            .map(|set| {
                let mut b = vec![0u64; words];
                for &e in set {
                    b[e as usize / 64] |= 1 << (e % 64);
                }
                b
            })
            .collect();
        let dominated = |c: usize| {
            let sc = &self.sets[c];
            (0..n).any(|d| {
                if d == c || group[d] != group[c] || cost[d] > cost[c] {
                    return false;
                }
                let sd = &self.sets[d];
                if sd.len() < sc.len()
                    || sc.first().is_some_and(|f| sd.first().is_none_or(|g| g > f))
                    || sc.last().is_some_and(|l| sd.last().is_none_or(|g| g < l))
                {
                    return false;
                }
                if !sc
                    .iter()
                    .all(|&e| bits[d][e as usize / 64] >> (e % 64) & 1 == 1)
                {
                    return false;
                }
                // Equal sets at equal cost: the lower index dominates.
                sd.len() > sc.len() || cost[d] < cost[c] || d < c
            })
        };
        let flags: Vec<bool> = (0..n).into_par_iter().map(dominated).collect();
        Some((0..n).filter(|&c| !flags[c]).collect())
    }

    /// The sets of the `keep` candidates only (in that order), with elements that the kept
    /// candidates cannot tell apart merged again (their weights summed); elements none of
    /// them covers are dropped.
    pub fn restricted(&self, keep: &[usize]) -> CoverageSets {
        let mut sig = vec![[0u64; 2]; self.elements()];
        let mut covered = vec![false; self.elements()];
        for (k, &c) in keep.iter().enumerate() {
            let key = [mix(2 * k as u64), mix(2 * k as u64 + 1)];
            for &e in &self.sets[c] {
                let s = &mut sig[e as usize];
                s[0] ^= key[0];
                s[1] ^= key[1];
                covered[e as usize] = true;
            }
        }
        let mut ids: HashMap<[u64; 2], u32> = HashMap::new();
        let mut weights: Vec<u64> = Vec::new();
        let mut new_of = vec![u32::MAX; self.elements()];
        for e in (0..self.elements()).filter(|&e| covered[e]) {
            let next = weights.len() as u32;
            let id = *ids.entry(sig[e]).or_insert(next);
            if id == next {
                weights.push(0);
            }
            weights[id as usize] += self.weights[e];
            new_of[e] = id;
        }
        let sets = keep
            .iter()
            .map(|&c| {
                let mut s: Vec<u32> = self.sets[c].iter().map(|&e| new_of[e as usize]).collect();
                s.sort_unstable();
                s.dedup();
                s
            })
            .collect();
        CoverageSets { weights, sets }
    }

    /// Each candidate's value alone.
    pub fn alone(&self) -> Vec<u64> {
        self.sets
            .iter()
            .map(|s| s.iter().map(|&e| self.weights[e as usize]).sum())
            .collect()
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
    fn merges_items_seen_by_the_same_candidates() {
        let items = vec![
            RoaringBitmap::from_iter([1u32, 2, 3, 10]),
            RoaringBitmap::from_iter([2u32, 3, 4]),
            RoaringBitmap::from_iter([10u32]),
        ];
        let s = CoverageSets::from_items(&items);
        // {1}: a only; {2, 3}: a and b; {4}: b only; {10}: a and c.
        assert_eq!(s.elements(), 4);
        assert_eq!(s.total(), 5);
        assert_eq!(s.alone(), vec![4, 3, 1]);
        assert_eq!(s.value(&[0, 1]), 5);
        assert_eq!(s.value(&[1, 2]), 4);
        assert_eq!(s.weights.iter().copied().max(), Some(2));
    }

    #[test]
    fn roaring_of_skips_excluded_bits() {
        let mut g = BitGrid::new(200);
        let mut x = BitGrid::new(200);
        for i in [0, 5, 63, 64, 130, 199] {
            g.set(i);
        }
        x.set(5);
        x.set(130);
        let r = roaring_of(&g, Some(&x));
        assert_eq!(r.iter().collect::<Vec<_>>(), vec![0, 63, 64, 199]);
    }
}
