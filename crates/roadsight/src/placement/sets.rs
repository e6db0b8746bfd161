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

pub use crate::grid::roaring_of;
use crate::{Error, Result};

/// What a selection may hold.
#[derive(Debug, Clone, PartialEq)]
pub struct Constraints {
    /// The group (sensor model entry) of each candidate.
    pub group: Vec<usize>,
    /// At most this many candidates of each group.
    pub max_per_group: Vec<usize>,
    /// The price of each candidate.
    pub cost: Vec<f64>,
    /// At most this much in all, if set.
    pub budget: Option<f64>,
}

impl Constraints {
    /// Choose at most `k` of `n` candidates of one group, each of cost 1.
    pub fn cardinality(n: usize, k: usize) -> Constraints {
        Constraints {
            group: vec![0; n],
            max_per_group: vec![k],
            cost: vec![1.0; n],
            budget: None,
        }
    }

    /// Checks that the constraints describe `n` candidates.
    ///
    /// # Errors
    /// [`Error::InvalidField`] for lengths that differ, a group without a cap, or a negative or
    /// non-finite cost or budget.
    pub fn validate(&self, n: usize) -> Result<()> {
        if self.group.len() != n || self.cost.len() != n {
            return Err(Error::field(
                "candidates",
                format!(
                    "{n} candidates but {} groups and {} costs",
                    self.group.len(),
                    self.cost.len()
                ),
            ));
        }
        if self.group.iter().any(|&g| g >= self.max_per_group.len()) {
            return Err(Error::field(
                "candidates",
                "a candidate's group has no count",
            ));
        }
        if self.cost.iter().any(|c| !(c.is_finite() && *c >= 0.0)) {
            return Err(Error::field(
                "sensors.price",
                "prices must be finite and not negative",
            ));
        }
        if let Some(b) = self.budget
            && !(b.is_finite() && b >= 0.0)
        {
            return Err(Error::field(
                "optimize.budget",
                "must be a finite, non-negative number",
            ));
        }
        Ok(())
    }

    /// Whether `c` may join a selection with `counts` per group that spent `spent`.
    pub(crate) fn fits(&self, counts: &[usize], spent: f64, c: usize) -> bool {
        counts[self.group[c]] < self.max_per_group[self.group[c]]
            && self
                .budget
                .is_none_or(|b| spent + self.cost[c] <= b + 1e-9 * b.abs().max(1.0))
    }

    /// The largest sum of `gains` a feasible selection could collect (see the module docs).
    pub fn gain_bound(&self, gains: &[u64]) -> f64 {
        let mut per_group: Vec<Vec<u64>> = vec![Vec::new(); self.max_per_group.len()];
        for (c, &g) in gains.iter().enumerate() {
            per_group[self.group[c]].push(g);
        }
        let mut by_groups = 0.0;
        for (g, mut v) in per_group.into_iter().enumerate() {
            v.sort_unstable_by(|a, b| b.cmp(a));
            by_groups += v.iter().take(self.max_per_group[g]).sum::<u64>() as f64;
        }
        let Some(budget) = self.budget else {
            return by_groups;
        };
        let mut items: Vec<(f64, f64)> = gains
            .iter()
            .zip(&self.cost)
            .filter(|(g, _)| **g > 0)
            .map(|(&g, &c)| (g as f64, c))
            .collect();
        // Free candidates first, then by gain per cost.
        items.sort_by(|a, b| {
            let ra = if a.1 > 0.0 { a.0 / a.1 } else { f64::INFINITY };
            let rb = if b.1 > 0.0 { b.0 / b.1 } else { f64::INFINITY };
            rb.total_cmp(&ra)
        });
        let (mut left, mut knapsack) = (budget, 0.0);
        for (g, c) in items {
            if c <= left {
                knapsack += g;
                left -= c;
            } else {
                knapsack += g * left / c;
                break;
            }
        }
        by_groups.min(knapsack)
    }
}

/// The cost of a selection.
pub fn cost_of(cons: &Constraints, chosen: &[usize]) -> f64 {
    chosen.iter().map(|&c| cons.cost[c]).sum()
}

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::BitGrid;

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
