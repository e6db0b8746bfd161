//! Lazy greedy (CELF) with a data-dependent optimality bound, swap search, and greedy set cover
//! with a swap descent.
//!
//! Coverage is monotone and submodular, so a candidate's marginal gain can only shrink as the
//! selection grows. CELF (Leskovec et al. 2007) keeps every candidate's last computed gain as
//! an upper bound and recomputes only the top of the queue.
//!
//! **The bound** (Minoux 1978; Krause & Golovin 2014): for any selection `S` and any feasible
//! `T`, `f(T) <= f(S) + sum over t in T of gain(t | S)`. So the optimum is at most `f(S)` plus
//! the largest sum of gains a feasible set could collect: per group, its `count` largest gains;
//! within a budget, the fractional knapsack of gains over costs (the smaller of the two when
//! both apply). Stale CELF gains are upper bounds of the true gains, so the bound holds at every
//! step of the greedy; the smallest one seen is reported.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use rayon::prelude::*;

use super::sets::CoverageSets;
pub use super::sets::{Constraints, cost_of};
use crate::{Error, Result};

/// A selection and how good it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Selection {
    /// The chosen candidates, in the order they were chosen.
    pub chosen: Vec<usize>,
    /// The weight they cover.
    pub value: u64,
    /// No feasible selection covers more than this (for a cover, no feasible selection costs
    /// less than this).
    pub bound: f64,
    /// Marginal gains computed.
    pub evaluations: u64,
    /// For a single group without a budget: entry `k - 1` bounds the value of any selection of
    /// `k` candidates (`k` up to the group's cap), the least over the greedy's rounds of
    /// `value(S_j) + the k largest gains over S_j` (submodularity); empty otherwise.
    pub prefix_bounds: Vec<f64>,
}

impl Selection {
    /// The relative gap to the bound: 0 when proven optimal.
    pub fn gap(&self) -> f64 {
        relative_gap(self.value as f64, self.bound)
    }
}

/// `(bound - value) / bound` for a maximisation, clamped at 0.
pub fn relative_gap(value: f64, bound: f64) -> f64 {
    if bound <= 0.0 {
        0.0
    } else {
        ((bound - value) / bound).max(0.0)
    }
}

/// A queue entry: a candidate's last computed gain, and in which round it was computed.
#[derive(Debug, Clone, Copy)]
struct Entry {
    key: f64,
    gain: u64,
    cand: usize,
    round: usize,
}

impl PartialEq for Entry {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    /// The larger key first; among equal keys the lower candidate index (determinism).
    fn cmp(&self, other: &Self) -> Ordering {
        self.key
            .total_cmp(&other.key)
            .then_with(|| other.cand.cmp(&self.cand))
    }
}

/// The state of a growing selection: which elements are covered.
struct Cover<'a> {
    sets: &'a CoverageSets,
    covered: Vec<bool>,
    value: u64,
}

impl<'a> Cover<'a> {
    fn new(sets: &'a CoverageSets) -> Cover<'a> {
        Cover {
            sets,
            covered: vec![false; sets.elements()],
            value: 0,
        }
    }

    fn gain(&self, c: usize) -> u64 {
        self.sets.sets[c]
            .iter()
            .filter(|&&e| !self.covered[e as usize])
            .map(|&e| self.sets.weights[e as usize])
            .sum()
    }

    fn add(&mut self, c: usize) {
        for &e in &self.sets.sets[c] {
            if !self.covered[e as usize] {
                self.covered[e as usize] = true;
                self.value += self.sets.weights[e as usize];
            }
        }
    }
}

fn key(gain: u64, cost: f64, by_ratio: bool) -> f64 {
    if !by_ratio {
        gain as f64
    } else if cost > 0.0 {
        gain as f64 / cost
    } else if gain > 0 {
        f64::INFINITY
    } else {
        0.0
    }
}

/// The best selection CELF finds under `cons`, with the bound. Under a budget the greedy picks
/// by gain per cost and the answer is the better of that and the best single candidate
/// (Khuller, Moss & Naor 1999).
///
/// # Errors
/// [`Error::InvalidField`] when `cons` does not describe the candidates.
pub fn lazy_greedy(sets: &CoverageSets, cons: &Constraints) -> Result<Selection> {
    let n = sets.candidates();
    cons.validate(n)?;
    let by_ratio = cons.budget.is_some();
    let alone = sets.alone();
    let mut upper = alone.clone();
    let mut heap: BinaryHeap<Entry> = (0..n)
        .map(|c| Entry {
            key: key(alone[c], cons.cost[c], by_ratio),
            gain: alone[c],
            cand: c,
            round: 0,
        })
        .collect();
    let mut evaluations = n as u64;
    let mut cover = Cover::new(sets);
    let mut counts = vec![0usize; cons.max_per_group.len()];
    let mut spent = 0.0;
    let mut chosen = Vec::new();
    let mut bound = cons.gain_bound(&upper);
    let mut prefix = PrefixBounds::new(cons, n);
    prefix.update(0, &upper);
    while let Some(top) = heap.pop() {
        if !cons.fits(&counts, spent, top.cand) {
            continue;
        }
        if top.round != chosen.len() {
            let g = cover.gain(top.cand);
            evaluations += 1;
            upper[top.cand] = g;
            heap.push(Entry {
                key: key(g, cons.cost[top.cand], by_ratio),
                gain: g,
                round: chosen.len(),
                ..top
            });
            continue;
        }
        if top.gain == 0 {
            break;
        }
        cover.add(top.cand);
        upper[top.cand] = 0;
        counts[cons.group[top.cand]] += 1;
        spent += cons.cost[top.cand];
        chosen.push(top.cand);
        bound = bound.min(cover.value as f64 + cons.gain_bound(&upper));
        prefix.update(cover.value, &upper);
    }
    let mut value = cover.value;
    if by_ratio {
        // The best single feasible candidate can beat a ratio greedy under a budget.
        let none = vec![0usize; cons.max_per_group.len()];
        if let Some(best) = (0..n)
            .filter(|&c| cons.fits(&none, 0.0, c))
            .max_by(|&a, &b| alone[a].cmp(&alone[b]).then_with(|| b.cmp(&a)))
            && alone[best] > value
        {
            chosen = vec![best];
            value = alone[best];
        }
    }
    // The bound at the final selection, with exact gains.
    let mut last = Cover::new(sets);
    for &c in &chosen {
        last.add(c);
    }
    let gains: Vec<u64> = (0..n).into_par_iter().map(|c| last.gain(c)).collect();
    evaluations += n as u64;
    bound = bound.min(value as f64 + cons.gain_bound(&gains));
    prefix.update(last.value, &gains);
    Ok(Selection {
        chosen,
        value,
        bound: bound.max(value as f64),
        evaluations,
        prefix_bounds: prefix.bounds,
    })
}

/// The greedy's bounds on the best selection of each count (see [`Selection::prefix_bounds`]).
struct PrefixBounds {
    bounds: Vec<f64>,
}

impl PrefixBounds {
    fn new(cons: &Constraints, n: usize) -> PrefixBounds {
        let k = match (cons.budget, cons.max_per_group.as_slice()) {
            (None, [k]) => (*k).min(n),
            _ => 0,
        };
        PrefixBounds {
            bounds: vec![f64::INFINITY; k],
        }
    }

    /// The bounds from a selection of value `value` whose candidates gain at most `gains`.
    fn update(&mut self, value: u64, gains: &[u64]) {
        if self.bounds.is_empty() {
            return;
        }
        let mut g = gains.to_vec();
        g.sort_unstable_by(|a, b| b.cmp(a));
        let mut sum = value as f64;
        for (b, gain) in self.bounds.iter_mut().zip(g) {
            sum += gain as f64;
            *b = b.min(sum);
        }
    }
}

/// Swap search: replaces one chosen candidate by one unchosen one while that covers more and
/// `cons` allows it, the best swap for each chosen candidate in turn, until no swap improves.
/// Returns the number of swaps tried. `sel.value` is updated; `sel.bound` is kept (it does not
/// depend on the selection).
pub fn swap_search(sets: &CoverageSets, cons: &Constraints, sel: &mut Selection) -> u64 {
    let n = sets.candidates();
    let mut count = vec![0u32; sets.elements()];
    for &c in &sel.chosen {
        for &e in &sets.sets[c] {
            count[e as usize] += 1;
        }
    }
    let mut in_sel = vec![false; n];
    for &c in &sel.chosen {
        in_sel[c] = true;
    }
    let mut tried = 0u64;
    let mut mark = vec![false; sets.elements()];
    loop {
        let mut improved = false;
        for slot in 0..sel.chosen.len() {
            let out = sel.chosen[slot];
            let loss: u64 = sets.sets[out]
                .iter()
                .filter(|&&e| count[e as usize] == 1)
                .map(|&e| sets.weights[e as usize])
                .sum();
            for &e in &sets.sets[out] {
                mark[e as usize] = true;
            }
            let mut counts = vec![0usize; cons.max_per_group.len()];
            let mut spent = 0.0;
            for &c in &sel.chosen {
                if c != out {
                    counts[cons.group[c]] += 1;
                    spent += cons.cost[c];
                }
            }
            let best = (0..n)
                .into_par_iter()
                .filter(|&c| !in_sel[c] && cons.fits(&counts, spent, c))
                .map(|c| {
                    let gain: u64 = sets.sets[c]
                        .iter()
                        .filter(|&&e| {
                            let k = count[e as usize];
                            k == 0 || (k == 1 && mark[e as usize])
                        })
                        .map(|&e| sets.weights[e as usize])
                        .sum();
                    (gain, c)
                })
                .max_by(|a, b| a.0.cmp(&b.0).then_with(|| b.1.cmp(&a.1)));
            tried += n as u64;
            for &e in &sets.sets[out] {
                mark[e as usize] = false;
            }
            if let Some((gain, into)) = best
                && gain > loss
            {
                for &e in &sets.sets[out] {
                    count[e as usize] -= 1;
                }
                for &e in &sets.sets[into] {
                    count[e as usize] += 1;
                }
                in_sel[out] = false;
                in_sel[into] = true;
                sel.chosen[slot] = into;
                sel.value = sel.value + gain - loss;
                improved = true;
            }
        }
        if !improved {
            break;
        }
    }
    sel.evaluations += tried;
    tried
}

/// The cheapest selection greedy finds that covers at least `goal`: by gain per cost until the
/// goal, then without every chosen candidate (dearest first) the goal can do without, then
/// the cover descent of [`shrink_cover`]. `bound`
/// is a lower bound on the cost of any cover (the fractional knapsack of the candidates'
/// values alone), and `value` the weight covered.
///
/// # Errors
/// [`Error::InvalidField`] when even every allowed candidate together falls short of `goal`.
pub fn greedy_cover(sets: &CoverageSets, cons: &Constraints, goal: u64) -> Result<Selection> {
    cover_and_miss(sets, cons, goal).map(|(sel, _)| sel)
}

/// [`greedy_cover`], and the nearest miss its descent met: of the cheaper selections the last
/// round of [`shrink_cover`] tried (the cover less one candidate, then swaps), the one that
/// covers the most, short of `goal`. `None` when the descent tried none (a cover of one, or
/// of free candidates only). It says how close a cheaper answer comes, not how close any
/// could: a better one may exist.
///
/// # Errors
/// As [`greedy_cover`].
pub fn cover_and_miss(
    sets: &CoverageSets,
    cons: &Constraints,
    goal: u64,
) -> Result<(Selection, Option<Selection>)> {
    let n = sets.candidates();
    cons.validate(n)?;
    let mut cover = Cover::new(sets);
    let mut counts = vec![0usize; cons.max_per_group.len()];
    let mut chosen = Vec::new();
    let mut evaluations = 0u64;
    let mut heap: BinaryHeap<Entry> = (0..n)
        .map(|c| {
            let g = cover.gain(c);
            Entry {
                key: key(g, cons.cost[c], true),
                gain: g,
                cand: c,
                round: 0,
            }
        })
        .collect();
    evaluations += n as u64;
    while cover.value < goal {
        let Some(top) = heap.pop() else { break };
        if !cons.fits(&counts, 0.0, top.cand) {
            continue;
        }
        if top.round != chosen.len() {
            let g = cover.gain(top.cand);
            evaluations += 1;
            heap.push(Entry {
                key: key(g, cons.cost[top.cand], true),
                gain: g,
                round: chosen.len(),
                ..top
            });
            continue;
        }
        if top.gain == 0 {
            break;
        }
        cover.add(top.cand);
        counts[cons.group[top.cand]] += 1;
        chosen.push(top.cand);
    }
    if cover.value < goal {
        return Err(Error::field(
            "optimize.goal",
            format!(
                "cannot be reached: all the candidates allowed together cover {} of the {} asked \
                 for; lower the goal, add candidates or allow more sensors",
                cover.value, goal
            ),
        ));
    }
    let (chosen, dropped) = drop_unneeded(sets, cons, goal, chosen);
    evaluations += dropped;
    let mut sel = Selection {
        bound: cost_lower_bound(sets, cons, goal),
        value: sets.value(&chosen),
        chosen,
        evaluations,
        prefix_bounds: Vec::new(),
    };
    let miss = shrink_cover(sets, cons, goal, &mut sel);
    Ok((sel, miss))
}

/// `chosen` without what the goal can do without, the dearest first, and how many values that
/// took.
fn drop_unneeded(
    sets: &CoverageSets,
    cons: &Constraints,
    goal: u64,
    chosen: Vec<usize>,
) -> (Vec<usize>, u64) {
    let mut order: Vec<usize> = (0..chosen.len()).collect();
    order.sort_by(|&a, &b| {
        cons.cost[chosen[b]]
            .total_cmp(&cons.cost[chosen[a]])
            .then_with(|| b.cmp(&a))
    });
    let mut keep = vec![true; chosen.len()];
    let mut evaluations = 0;
    for i in order {
        keep[i] = false;
        let rest: Vec<usize> = (0..chosen.len())
            .filter(|&j| keep[j])
            .map(|j| chosen[j])
            .collect();
        evaluations += 1;
        if sets.value(&rest) < goal {
            keep[i] = true;
        }
    }
    let chosen = (0..chosen.len())
        .filter(|&j| keep[j])
        .map(|j| chosen[j])
        .collect();
    (chosen, evaluations)
}

/// Cover descent: a cover `sel` (reaching `goal`) loses one candidate, and a swap search over
/// the rest, at no more than the rest's cost, tries to win the goal back; the first that does
/// (the candidates tried in order of the weight only they cover, the least first) is the new,
/// cheaper cover, and the descent goes on from it until no candidate can go. A greedy cover
/// picks early what later picks make redundant; this is where the swaps of the maximum
/// coverage search (see [`swap_search`]) pay for covers. `sel.value` and `sel.evaluations`
/// are updated; `sel.bound` is kept. Returns the best of the last round's tries, all short of
/// the goal (the nearest miss; `None` if there were none).
pub fn shrink_cover(
    sets: &CoverageSets,
    cons: &Constraints,
    goal: u64,
    sel: &mut Selection,
) -> Option<Selection> {
    loop {
        let cost = cost_of(cons, &sel.chosen);
        let mut count = vec![0u32; sets.elements()];
        for &c in &sel.chosen {
            for &e in &sets.sets[c] {
                count[e as usize] += 1;
            }
        }
        let mut order: Vec<(u64, usize)> = sel
            .chosen
            .iter()
            .filter(|&&c| cons.cost[c] > 0.0)
            .map(|&c| {
                let only: u64 = sets.sets[c]
                    .iter()
                    .filter(|&&e| count[e as usize] == 1)
                    .map(|&e| sets.weights[e as usize])
                    .sum();
                (only, c)
            })
            .collect();
        order.sort_unstable();
        let mut smaller = None;
        let mut miss: Option<Selection> = None;
        for (_, out) in order {
            let rest: Vec<usize> = sel.chosen.iter().copied().filter(|&c| c != out).collect();
            let left = cost - cons.cost[out];
            let within = Constraints {
                budget: Some(cons.budget.map_or(left, |b| b.min(left))),
                ..cons.clone()
            };
            let mut tried = Selection {
                value: sets.value(&rest),
                chosen: rest,
                bound: sel.bound,
                evaluations: 0,
                prefix_bounds: Vec::new(),
            };
            swap_search(sets, &within, &mut tried);
            sel.evaluations += tried.evaluations;
            if tried.value >= goal {
                smaller = Some(tried);
                break;
            }
            if miss.as_ref().is_none_or(|m| tried.value > m.value) {
                miss = Some(tried);
            }
        }
        let Some(tried) = smaller else { return miss };
        let (chosen, dropped) = drop_unneeded(sets, cons, goal, tried.chosen);
        sel.evaluations += dropped;
        sel.value = sets.value(&chosen);
        sel.chosen = chosen;
    }
}

/// A lower bound on the cost of covering `goal`: the cheapest fractional choice of candidates
/// whose values alone sum to `goal`.
pub fn cost_lower_bound(sets: &CoverageSets, cons: &Constraints, goal: u64) -> f64 {
    let alone = sets.alone();
    let mut items: Vec<(f64, f64)> = alone
        .iter()
        .zip(&cons.cost)
        .filter(|(a, _)| **a > 0)
        .map(|(&a, &c)| (a as f64, c))
        .collect();
    items.sort_by(|a, b| (b.0 / b.1.max(1e-300)).total_cmp(&(a.0 / a.1.max(1e-300))));
    let (mut need, mut cost) = (goal as f64, 0.0);
    for (a, c) in items {
        if need <= 0.0 {
            break;
        }
        if a <= need {
            cost += c;
            need -= a;
        } else {
            cost += c * need / a;
            need = 0.0;
        }
    }
    cost
}

/// A lower bound on the cost of covering `goal`, from the Lagrangian dual of the cover's LP
/// relaxation (the links "an element counts only if a chosen candidate sees it" priced by
/// `u_e >= 0`), by `iterations` subgradient steps (Held & Karp's rule, the directions smoothed
/// as in the volume algorithm) from prices that share `upper` (a known cover's cost) over the
/// weight. For any prices the relaxed problem splits in two exact parts: the candidates whose
/// price is below what they see (at most each group's count of them, the most negative first),
/// and the cheapest elements per weight, fractionally, up to `goal`; their sum bounds every
/// cover's cost from below, so each step's value is a bound and the best one is returned. The
/// LP's own value is the limit (HiGHS's root relaxation; microlp cannot solve models of this
/// size). This is the root bound of [`super::cover_bnb`]. Deterministic: no step depends on
/// the thread count.
pub fn cover_dual_bound(
    sets: &CoverageSets,
    cons: &Constraints,
    goal: u64,
    upper: f64,
    iterations: usize,
) -> f64 {
    if goal == 0 || sets.total() < goal || sets.elements() == 0 || upper <= 0.0 {
        return 0.0;
    }
    super::cover_bnb::dual_bound(sets, cons, goal, upper, iterations)
}
