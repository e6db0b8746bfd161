//! Exact minimum-cost covers by branch and bound with Lagrangian bounds.
//!
//! The MILP of a cover of 97 % of some 10,000 cells is at its root after many minutes (HiGHS: a
//! 20-second root relaxation, then cuts and heuristics on a 2 M-nonzero model), while the
//! relaxation is only a fraction of a sensor below the greedy's cover. This search needs no LP
//! solver. A node fixes some candidates in (their cost spent, their elements covered) and some
//! out; its bound is the Lagrangian dual of the rest (as in [`super::greedy::cover_dual_bound`]:
//! the free candidates priced below what they see, at most each group's remaining count of
//! them, plus the cheapest uncovered elements per weight up to the goal still needed),
//! improved by subgradient steps warm-started from the parent's prices. Every step's value is
//! a valid bound, so no tolerance of a solver enters the proof.
//!
//! A node whose bound shows that no cover below it is cheaper than the incumbent is cut. With
//! integral prices (a count of sensors) that is a bound above the incumbent's cost less one
//! price unit, which is what makes proofs of "no cover of 5" possible when the relaxation says
//! 4.9. The same bound fixes candidates out of the node's subtree (reduced-cost fixing: a
//! candidate whose price exceeds what its elements are worth by more than the node's slack
//! cannot be in a cheaper cover), which shrinks the model quickly as the search goes down.
//! Branching takes the free candidate with the most negative reduced cost, in first.
//!
//! Deterministic: the search order depends on the data only; the per-candidate sums run in
//! parallel but each is summed in one order. A time limit returns the incumbent and the lowest
//! bound of the subtrees left open.

use std::time::Instant;

use rayon::prelude::*;

use super::sets::{Constraints, CoverageSets, cost_of};

/// What the search found.
#[derive(Debug, Clone, PartialEq)]
pub struct CoverBnb {
    /// The cheapest cover found (the incumbent given, if nothing cheaper was), ascending.
    pub chosen: Vec<usize>,
    /// Its cost.
    pub cost: f64,
    /// No cover costs less.
    pub bound: f64,
    /// Whether the search completed: `chosen` is a cheapest cover.
    pub optimal: bool,
    /// Nodes bounded.
    pub nodes: u64,
}

/// Subgradient steps at the root and at every other node (warm-started from its parent). The
/// root's bound sets how much reduced-cost fixing cuts, so it gets more steps, a longer first
/// stride and more patience before each halving (Held and Karp's rule, as in
/// [`super::greedy::cover_dual_bound`]); the nodes start near their parent's optimum.
const ROOT_STEPS: usize = 1000;
const NODE_STEPS: usize = 60;

struct Node {
    /// Candidates still allowed.
    free: Vec<bool>,
    /// Elements the fixed candidates cover.
    covered: Vec<bool>,
    /// Weight still needed.
    need: f64,
    /// The fixed candidates, their cost and their count per group.
    fixed: Vec<usize>,
    spent: f64,
    counts: Vec<usize>,
}

struct Search<'a> {
    sets: &'a CoverageSets,
    cons: &'a Constraints,
    w: Vec<f64>,
    /// Whether every price is whole: covers then cost whole numbers.
    integral: bool,
    best: Vec<usize>,
    best_cost: f64,
    deadline: Instant,
    nodes: u64,
    /// The lowest bound of a subtree left open at the deadline.
    open_bound: f64,
}

impl<'a> Search<'a> {
    /// Whether a subtree whose covers all cost at least `bound` can hold none cheaper than the
    /// incumbent.
    fn cut(&self, bound: f64) -> bool {
        if self.integral {
            bound > self.best_cost - 1.0 + 1e-6
        } else {
            bound >= self.best_cost * (1.0 - 1e-9)
        }
    }

    /// The Lagrangian bound of `node` by `steps` subgradient steps from the prices `u` (which
    /// end as the best prices found), and every candidate's reduced cost at them (infinite
    /// for those not free). `None` when the node cannot reach its goal at all.
    fn bound(
        &self,
        node: &Node,
        u: &mut [f64],
        steps: usize,
        root: bool,
    ) -> Option<(f64, Vec<f64>)> {
        let (n, m) = (self.sets.candidates(), self.sets.elements());
        let cons = self.cons;
        // The elements that still count: uncovered and seen by a free candidate.
        let mut active = vec![false; m];
        for c in (0..n).filter(|&c| node.free[c]) {
            for &e in &self.sets.sets[c] {
                active[e as usize] |= !node.covered[e as usize];
            }
        }
        let avail: f64 = (0..m).filter(|&e| active[e]).map(|e| self.w[e]).sum();
        if avail < node.need - 0.5 {
            return None;
        }
        for (ue, &a) in u.iter_mut().zip(&active) {
            if !a {
                *ue = 0.0;
            }
        }
        let mut order: Vec<u32> = (0..m as u32).filter(|&e| active[e as usize]).collect();
        let left: Vec<usize> = cons
            .max_per_group
            .iter()
            .zip(&node.counts)
            .map(|(cap, k)| cap.saturating_sub(*k))
            .collect();
        let mut per_group: Vec<Vec<(f64, usize)>> = vec![Vec::new(); left.len()];
        let (mut best, mut best_u, mut best_rc) = (f64::NEG_INFINITY, u.to_vec(), Vec::new());
        let (mut theta, mut since) = (if root { 2.0f64 } else { 1.0 }, 0);
        let patience = if root { 20 } else { 10 };
        let mut g = vec![0.0f64; m];
        let mut dir = vec![0.0f64; m];
        for step in 0..steps.max(1) {
            let rc: Vec<f64> = (0..n)
                .into_par_iter()
                .map(|c| {
                    if !node.free[c] {
                        return f64::INFINITY;
                    }
                    let seen: f64 = self.sets.sets[c].iter().map(|&e| u[e as usize]).sum();
                    cons.cost[c] - seen
                })
                .collect();
            per_group.iter_mut().for_each(Vec::clear);
            for (c, &r) in rc.iter().enumerate() {
                if r < 0.0 {
                    per_group[cons.group[c]].push((r, c));
                }
            }
            let mut value = node.spent;
            g.iter_mut().for_each(|x| *x = 0.0);
            for (grp, v) in per_group.iter_mut().enumerate() {
                v.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
                for &(r, c) in v.iter().take(left[grp]) {
                    value += r;
                    for &e in &self.sets.sets[c] {
                        g[e as usize] -= 1.0;
                    }
                }
            }
            order.sort_unstable_by(|&a, &b| {
                let (a, b) = (a as usize, b as usize);
                (u[a] / self.w[a])
                    .total_cmp(&(u[b] / self.w[b]))
                    .then(a.cmp(&b))
            });
            let mut need = node.need;
            for &e in &order {
                let e = e as usize;
                if need <= 0.0 {
                    break;
                }
                let y = (need / self.w[e]).min(1.0);
                value += u[e] * y;
                g[e] += y;
                need -= self.w[e] * y;
            }
            if value > best + 1e-12 {
                best = value;
                best_u.copy_from_slice(u);
                best_rc = rc;
                since = 0;
            } else {
                since += 1;
                if since >= patience {
                    theta /= 2.0;
                    since = 0;
                }
            }
            if self.cut(best) || theta < 1e-4 {
                break;
            }
            // The direction: the subgradient, smoothed over the steps (the volume
            // algorithm's average converges faster than the bare subgradient here).
            let mut norm = 0.0;
            for e in 0..m {
                let ge = if active[e] { g[e] } else { 0.0 };
                dir[e] = if step == 0 {
                    ge
                } else {
                    0.3 * ge + 0.7 * dir[e]
                };
                norm += dir[e] * dir[e];
            }
            if norm <= 0.0 {
                break;
            }
            let t = theta * (self.best_cost - value).max(1e-9) / norm;
            for (ue, de) in u.iter_mut().zip(&dir) {
                *ue = (*ue + t * de).max(0.0);
            }
        }
        u.copy_from_slice(&best_u);
        // The sums' rounding, outwards: the bound must not rise above the optimum.
        Some((best - 1e-9 * best.abs().max(1.0), best_rc))
    }

    /// Explores the covers of `node`; `parent` is its parent's bound, `u` the prices to start
    /// from. The child with the branching candidate in recurses; the one with it out is the
    /// next turn of the loop, so the depth of the recursion is at most the size of a cover.
    fn node(&mut self, mut node: Node, mut u: Vec<f64>, mut parent: f64, mut root: bool) {
        loop {
            if node.need <= 0.0 {
                let cost = node.spent;
                if cost < self.best_cost * (1.0 - 1e-12) {
                    self.best_cost = cost;
                    self.best = node.fixed;
                }
                return;
            }
            if Instant::now() >= self.deadline {
                self.open_bound = self.open_bound.min(parent);
                return;
            }
            self.nodes += 1;
            let steps = if root { ROOT_STEPS } else { NODE_STEPS };
            let Some((bound, rc)) = self.bound(&node, &mut u, steps, root) else {
                return;
            };
            if self.cut(bound) {
                return;
            }
            // Reduced-cost fixing: a candidate that would lift the bound past the cut stays
            // out.
            let mut pick: Option<(f64, usize)> = None;
            for (c, &r) in rc.iter().enumerate() {
                if !node.free[c] {
                    continue;
                }
                if r > 0.0 && self.cut(bound + r) {
                    node.free[c] = false;
                } else if pick.is_none_or(|(pr, _)| r < pr) {
                    pick = Some((r, c));
                }
            }
            let Some((_, c)) = pick else { return };
            node.free[c] = false;
            let cons = self.cons;
            let grp = cons.group[c];
            let affordable = cons
                .budget
                .is_none_or(|b| node.spent + cons.cost[c] <= b * (1.0 + 1e-9));
            if affordable && node.counts[grp] < cons.max_per_group[grp] {
                let mut child = Node {
                    free: node.free.clone(),
                    covered: node.covered.clone(),
                    need: node.need,
                    fixed: node.fixed.clone(),
                    spent: node.spent + cons.cost[c],
                    counts: node.counts.clone(),
                };
                for &e in &self.sets.sets[c] {
                    let e = e as usize;
                    if !child.covered[e] {
                        child.covered[e] = true;
                        child.need -= self.w[e];
                    }
                }
                child.fixed.push(c);
                child.counts[grp] += 1;
                if child.counts[grp] >= cons.max_per_group[grp] {
                    for d in 0..child.free.len() {
                        child.free[d] &= cons.group[d] != grp;
                    }
                }
                self.node(child, u.clone(), bound, false);
            }
            parent = bound;
            root = false;
        }
    }

    /// A search from the cover `start`, stopping at `deadline`.
    fn new(
        sets: &'a CoverageSets,
        cons: &'a Constraints,
        start: &[usize],
        upper: f64,
        deadline: Instant,
    ) -> Search<'a> {
        Search {
            sets,
            cons,
            w: sets.weights.iter().map(|&x| x as f64).collect(),
            integral: cons.cost.iter().all(|c| c.fract() == 0.0),
            best: start.to_vec(),
            best_cost: upper,
            deadline,
            nodes: 0,
            open_bound: f64::INFINITY,
        }
    }

    /// The root: nothing fixed, every candidate of a group with a count free; and its first
    /// prices, `upper` shared over the weight.
    fn root(&self, goal: u64) -> (Node, Vec<f64>) {
        let cons = self.cons;
        let n = self.sets.candidates();
        let node = Node {
            free: (0..n)
                .map(|c| cons.max_per_group[cons.group[c]] > 0)
                .collect(),
            covered: vec![false; self.sets.elements()],
            need: goal as f64,
            fixed: Vec::new(),
            spent: 0.0,
            counts: vec![0; cons.max_per_group.len()],
        };
        let share = self.best_cost / self.sets.total().max(1) as f64;
        (node, self.w.iter().map(|x| x * share).collect())
    }
}

/// The root's Lagrangian bound by `steps` subgradient steps: see
/// [`super::greedy::cover_dual_bound`].
pub(crate) fn dual_bound(
    sets: &CoverageSets,
    cons: &Constraints,
    goal: u64,
    upper: f64,
    steps: usize,
) -> f64 {
    let search = Search::new(sets, cons, &[], upper, Instant::now());
    let (root, mut u) = search.root(goal);
    search
        .bound(&root, &mut u, steps, true)
        .map_or(0.0, |(b, _)| b.clamp(0.0, upper))
}

/// The cheapest cover of at least `goal` under the group caps (and budget) of `cons`, by
/// branch and bound from the cover `start` (the greedy's), within `time_limit_s`.
pub fn min_cost(
    sets: &CoverageSets,
    cons: &Constraints,
    goal: u64,
    start: &[usize],
    time_limit_s: f64,
) -> CoverBnb {
    let deadline = Instant::now() + std::time::Duration::from_secs_f64(time_limit_s.max(0.0));
    let mut search = Search::new(sets, cons, start, cost_of(cons, start), deadline);
    let (root, u) = search.root(goal);
    search.node(root, u, 0.0, true);
    let optimal = search.open_bound.is_infinite();
    let mut chosen = search.best;
    chosen.sort_unstable();
    let bound = if optimal {
        search.best_cost
    } else {
        search.open_bound.min(search.best_cost)
    };
    CoverBnb {
        chosen,
        cost: search.best_cost,
        bound,
        optimal,
        nodes: search.nodes,
    }
}
