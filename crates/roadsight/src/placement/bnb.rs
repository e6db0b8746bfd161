//! Exact maximum coverage by branch and bound over the candidates' item bitmaps, for models too
//! large for a MILP (real LO sets have 10^5 to 10^6 distinct elements).
//!
//! A node is a partial selection `S`. Every candidate still allowed gets its marginal gain over
//! `S` (a compressed-bitmap difference); by submodularity, the best completion of `S` covers at
//! most `f(S)` plus the largest sum of gains the constraints allow ([`Constraints::gain_bound`]).
//! Children take the allowed candidates in order of gain, each excluding those before it, and
//! a child whose bound does not beat the incumbent is cut. Started from the greedy answer, the
//! search proves it optimal or improves it. With a time limit, the bound of everything left
//! open is returned.

use std::time::Instant;

use rayon::prelude::*;
use roaring::RoaringBitmap;

use super::sets::Constraints;

/// What the search found.
#[derive(Debug, Clone, PartialEq)]
pub struct BnbResult {
    /// The best selection, ascending.
    pub chosen: Vec<usize>,
    /// Its value.
    pub value: u64,
    /// No selection covers more.
    pub bound: f64,
    /// Whether the search completed (the answer is optimal).
    pub optimal: bool,
    /// Nodes expanded.
    pub nodes: u64,
    /// The best selections found, best first (at most the `keep` asked for; the first is
    /// `chosen`): starting points for refinement.
    pub top: Vec<Selection>,
}

/// A selection and its value (one of [`BnbResult::top`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Selection {
    /// What it covers.
    pub value: u64,
    /// The sets chosen, ascending.
    pub chosen: Vec<usize>,
}

struct Search<'a> {
    items: &'a [RoaringBitmap],
    cons: &'a Constraints,
    best: Vec<usize>,
    best_value: u64,
    deadline: Instant,
    nodes: u64,
    /// The largest bound of a subtree left unexplored at the deadline.
    open_bound: f64,
    /// The best selections seen, best first, at most `keep`.
    top: Vec<Selection>,
    keep: usize,
}

impl Search<'_> {
    /// Subtrees that cannot beat this are cut: the best value, or with `keep` selections to
    /// remember, the worst of them once there are that many.
    fn cut(&self) -> f64 {
        match self.top.last() {
            _ if self.keep <= 1 => self.best_value as f64,
            Some(worst) if self.top.len() >= self.keep => worst.value as f64,
            _ => f64::NEG_INFINITY,
        }
    }

    fn remember(&mut self, value: u64, chosen: &[usize]) {
        if self.keep <= 1 || chosen.is_empty() {
            return;
        }
        let mut sel = chosen.to_vec();
        sel.sort_unstable();
        if self.top.iter().any(|t| t.chosen == sel) {
            return;
        }
        let at = self
            .top
            .iter()
            .position(|t| t.value < value)
            .unwrap_or(self.top.len());
        if at < self.keep {
            self.top.insert(at, Selection { value, chosen: sel });
            self.top.truncate(self.keep);
        }
    }

    /// Explores the selections extending `chosen` (covering `union`) with candidates from
    /// `allowed`.
    fn node(
        &mut self,
        chosen: &mut Vec<usize>,
        union: &RoaringBitmap,
        counts: &mut [usize],
        spent: f64,
        allowed: &[usize],
    ) {
        self.nodes += 1;
        let value = union.len();
        if value > self.best_value {
            self.best_value = value;
            self.best = chosen.clone();
        }
        self.remember(value, chosen);
        let cons = self.cons;
        let items = self.items;
        let mut scored: Vec<(u64, usize)> = allowed
            .par_iter()
            .filter(|&&c| cons_fits(cons, counts, spent, c))
            .map(|&c| (items[c].difference_len(union), c))
            .filter(|(g, _)| *g > 0)
            .collect();
        scored.sort_by(|a, b| b.0.cmp(&a.0).then_with(|| a.1.cmp(&b.1)));
        for p in 0..scored.len() {
            let (g, c) = scored[p];
            let bound =
                value as f64 + g as f64 + rest_bound(cons, &scored[p + 1..], counts, spent, c);
            if bound <= self.cut() {
                continue;
            }
            if Instant::now() >= self.deadline {
                if bound > self.best_value as f64 {
                    self.open_bound = self.open_bound.max(bound);
                }
                continue;
            }
            let rest: Vec<usize> = scored[p + 1..].iter().map(|x| x.1).collect();
            let child_union = union | &items[c];
            chosen.push(c);
            counts[cons.group[c]] += 1;
            self.node(chosen, &child_union, counts, spent + cons.cost[c], &rest);
            counts[cons.group[c]] -= 1;
            chosen.pop();
        }
    }
}

fn cons_fits(cons: &Constraints, counts: &[usize], spent: f64, c: usize) -> bool {
    counts[cons.group[c]] < cons.max_per_group[cons.group[c]]
        && cons
            .budget
            .is_none_or(|b| spent + cons.cost[c] <= b + 1e-9 * b.abs().max(1.0))
}

/// The largest sum of gains the candidates `rest` (sorted by gain, largest first) may add once
/// `c` has joined a selection with `counts` per group that spent `spent`.
fn rest_bound(
    cons: &Constraints,
    rest: &[(u64, usize)],
    counts: &[usize],
    spent: f64,
    c: usize,
) -> f64 {
    let mut left: Vec<usize> = cons
        .max_per_group
        .iter()
        .enumerate()
        .map(|(g, &cap)| cap.saturating_sub(counts[g] + usize::from(cons.group[c] == g)))
        .collect();
    if cons.budget.is_none() {
        // Per group, its largest gains: the first ones met in `rest`.
        let mut open: usize = left.iter().sum();
        let mut sum = 0u64;
        for &(g, d) in rest {
            if open == 0 {
                break;
            }
            let grp = cons.group[d];
            if left[grp] > 0 {
                left[grp] -= 1;
                open -= 1;
                sum += g;
            }
        }
        return sum as f64;
    }
    let sub = Constraints {
        group: rest.iter().map(|x| cons.group[x.1]).collect(),
        max_per_group: left,
        cost: rest.iter().map(|x| cons.cost[x.1]).collect(),
        budget: cons.budget.map(|b| (b - spent - cons.cost[c]).max(0.0)),
    };
    let gains: Vec<u64> = rest.iter().map(|x| x.0).collect();
    sub.gain_bound(&gains)
}

/// The best selection of `items` under `cons`, starting from the feasible `incumbent`, within
/// `time_limit_s`.
pub fn max_coverage(
    items: &[RoaringBitmap],
    cons: &Constraints,
    incumbent: &[usize],
    time_limit_s: f64,
) -> BnbResult {
    max_coverage_top(items, cons, incumbent, time_limit_s, 1)
}

/// As [`max_coverage`], also remembering the `keep` best selections it meets (fewer subtrees
/// are cut, so the search is slower): several starting points for refinement.
pub fn max_coverage_top(
    items: &[RoaringBitmap],
    cons: &Constraints,
    incumbent: &[usize],
    time_limit_s: f64,
    keep: usize,
) -> BnbResult {
    let mut start = RoaringBitmap::new();
    for &c in incumbent {
        start |= &items[c];
    }
    let mut s = Search {
        items,
        cons,
        best: incumbent.to_vec(),
        best_value: start.len(),
        deadline: Instant::now() + std::time::Duration::from_secs_f64(time_limit_s.max(0.0)),
        nodes: 0,
        open_bound: f64::NEG_INFINITY,
        top: Vec::new(),
        keep,
    };
    s.remember(s.best_value, incumbent);
    let all: Vec<usize> = (0..items.len()).collect();
    let mut counts = vec![0usize; cons.max_per_group.len()];
    s.node(
        &mut Vec::new(),
        &RoaringBitmap::new(),
        &mut counts,
        0.0,
        &all,
    );
    let optimal = s.open_bound == f64::NEG_INFINITY;
    let mut chosen = s.best;
    chosen.sort_unstable();
    let mut top = s.top;
    if top.is_empty() {
        top.push(Selection {
            value: s.best_value,
            chosen: chosen.clone(),
        });
    }
    BnbResult {
        chosen,
        value: s.best_value,
        bound: s.open_bound.max(s.best_value as f64),
        optimal,
        nodes: s.nodes,
        top,
    }
}
