//! Placements with proof: candidate sets, lazy greedy with an optimality bound, exact MILPs,
//! joint refinement, and the robustness of the answer.
//!
//! The pipeline:
//! 1. [`candidates`]: poses on a lattice over a search space or sensor areas, or from a list of
//!    existing poles.
//! 2. [`lo_items`] / [`ground_items`]: what each candidate sees (voxels for LO and surface,
//!    target cells for ground coverage), walked in parallel with the fast engine and stored as
//!    compressed bitmaps; [`sets::CoverageSets`] then merges the items seen by the same
//!    candidates into weighted elements.
//! 3. [`max_coverage`] (the best `count` sensors, or the best within a budget) or
//!    [`min_cost`] (the cheapest set reaching a goal): lazy greedy and swap search with a
//!    data-dependent bound ([`greedy`]), then the MILP ([`exact`]) warm-started from it;
//!    minimum covers first go to a branch and bound with Lagrangian bounds ([`cover_bnb`]).
//! 4. [`refine`]: a coordinate search of the continuous poses from the discrete answer.
//! 5. [`robust`]: k-coverage and the loss when any one sensor fails.
//!
//! Bounds and gaps are over the candidate set: they say how far the answer is from the best
//! choice among the candidates, not from every pose in the continuum.

pub mod auto;
pub mod bnb;
pub mod candidates;
pub mod cover_bnb;
pub mod exact;
pub mod greedy;
pub mod lo;
pub mod params;
pub mod refine;
pub mod robust;
pub mod screen;
pub mod sets;

use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use rayon::prelude::*;
use roaring::RoaringBitmap;

use crate::grid::OccupancySpace;
use crate::objective::coverage::{GroundGrid, ground_hits};
use crate::objective::{Beams, Evaluator, Fixed, Scratch};
use crate::sensor::Pose;
use crate::{Error, Result};
use exact::MilpSolver;
use greedy::Constraints;
use sets::CoverageSets;

/// Refuses to build the coverage sets of `candidates` when they would take more than
/// `limit_bytes`, given the mean size of one set (LO: the mean of a few sets spread over the
/// candidates, see [`sample_indices`] and [`mean_set_bytes`]; ground coverage: the target grid's
/// bits, which bound every set). The sets, their merged elements and the solver's copy take
/// about three times what the sets alone do.
///
/// # Errors
/// [`crate::Error::MemoryLimit`] with the estimate and how many candidates would fit.
pub fn check_sets_memory(
    mean_set_bytes: f64,
    candidates: usize,
    limit_bytes: u64,
) -> crate::Result<()> {
    let per_candidate = 3.0 * mean_set_bytes.max(64.0);
    let estimate = per_candidate * candidates as f64;
    if estimate <= limit_bytes as f64 {
        return Ok(());
    }
    let fit = (limit_bytes as f64 / per_candidate).floor() as u64;
    Err(crate::Error::MemoryLimit {
        what: format!(
            "the coverage sets of {candidates} candidates (about {:.0} KiB each)",
            per_candidate / 1024.0
        ),
        estimate_bytes: estimate as u64,
        limit_bytes,
        suggestion: format!(
            "about {fit} candidates would fit: use larger [optimize] candidate steps or fewer mount areas, or raise the limit with --max-memory-mb"
        ),
    })
}

/// The mean serialised size of `sets` in bytes (0 for none).
pub fn mean_set_bytes(sets: &[RoaringBitmap]) -> f64 {
    if sets.is_empty() {
        return 0.0;
    }
    sets.iter().map(|s| s.serialized_size() as f64).sum::<f64>() / sets.len() as f64
}

/// The distinct `(model, pose)` pairs of `pairs`, the model named by `name`: the index of each
/// one's first occurrence, and for every pair the position of its own in that list. Entries
/// with the same model and search space share their candidates, which are then walked once.
pub fn distinct_poses<B>(
    pairs: &[(B, Pose)],
    name: impl Fn(&B) -> &str,
) -> (Vec<usize>, Vec<usize>) {
    let mut first: std::collections::HashMap<(String, [u64; 6]), usize> = Default::default();
    let mut unique = Vec::new();
    let slot = pairs
        .iter()
        .enumerate()
        .map(|(i, (b, q))| {
            let key = (
                name(b).to_string(),
                [q.x, q.y, q.z, q.roll_deg, q.pitch_deg, q.yaw_deg].map(f64::to_bits),
            );
            *first.entry(key).or_insert_with(|| {
                unique.push(i);
                unique.len() - 1
            })
        })
        .collect();
    (unique, slot)
}

/// One step of [`greedy_order`]: the set taken, what it adds to those before it, and their
/// union's size with it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Step {
    /// The set's index.
    pub index: usize,
    /// What it adds.
    pub gain: usize,
    /// The union's size after it.
    pub total: usize,
}

/// `sets` (over `bits` elements) in greedy order: each the one adding the most to the union of
/// those before it (the first of equals), with its gain and the union's size.
pub fn greedy_order(sets: &[crate::grid::BitGrid], bits: usize) -> Vec<Step> {
    let mut union = crate::grid::BitGrid::new(bits);
    let mut left: Vec<usize> = (0..sets.len()).collect();
    let mut order = Vec::with_capacity(sets.len());
    while !left.is_empty() {
        let before = union.count_ones();
        let (at, gain) = left
            .iter()
            .enumerate()
            .map(|(at, &i)| (at, union.count_union(&sets[i]) - before))
            .max_by(|a, b| a.1.cmp(&b.1).then_with(|| b.0.cmp(&a.0)))
            .unwrap_or((0, 0));
        let index = left.remove(at);
        union.union_with(&sets[index]);
        order.push(Step {
            index,
            gain,
            total: union.count_ones(),
        });
    }
    order
}

/// Up to `n` indices spread evenly over `0 .. len`, for [`check_sets_memory`].
pub fn sample_indices(len: usize, n: usize) -> Vec<usize> {
    let n = n.min(len);
    (0..n).map(|i| i * len / n).collect()
}

/// What each candidate sees beyond `fixed`: its items under the evaluator's metric
/// ([`Evaluator::items`]). `progress(done)` is called as candidates finish. The result does not
/// depend on the thread count.
pub fn lo_items(
    eval: &Evaluator<'_>,
    fixed: &Fixed,
    candidates: &[(&Beams, Pose)],
    progress: impl Fn(usize) + Sync,
) -> Vec<RoaringBitmap> {
    let done = AtomicUsize::new(0);
    candidates
        .par_iter()
        .map_init(
            || Scratch::new(eval.space),
            |scratch, (beams, pose)| {
                let items = eval.items(fixed, beams, pose, scratch);
                progress(done.fetch_add(1, Ordering::Relaxed) + 1);
                items
            },
        )
        .collect()
}

/// The target cells each candidate covers by `test` (inside its field of view, or where its
/// own hits reach `chi` per square metre), as in AutoSCOOP.
pub fn ground_items(
    space: &OccupancySpace,
    grid: &GroundGrid,
    chi: f64,
    test: crate::objective::coverage::CoverageTest,
    candidates: &[(&Beams, Pose)],
    progress: impl Fn(usize) + Sync,
) -> Vec<RoaringBitmap> {
    let done = AtomicUsize::new(0);
    candidates
        .par_iter()
        .map(|(beams, pose)| {
            let hits = ground_hits(space, beams, pose, grid);
            let covered = hits.covered(grid, chi, test);
            let items: RoaringBitmap = (0..covered.len())
                .filter(|&c| covered[c] && grid.target[c])
                .map(|c| c as u32)
                .collect();
            progress(done.fetch_add(1, Ordering::Relaxed) + 1);
            items
        })
        .collect()
}

/// How the selection is made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Lazy greedy, then swap search.
    Greedy,
    /// Greedy, then an exact search warm-started from it: the MILP for models of at most
    /// [`MILP_NONZEROS`] candidate-element pairs with HiGHS ([`MICROLP_NONZEROS`] with
    /// microlp), else branch and bound over the candidates'
    /// bitmaps ([`bnb`]); both within the time limit.
    Exact,
    /// Greedy, then `exact` only when the greedy's gap is above [`AUTO_GAP`].
    Auto,
}

/// The largest model (candidate-element pairs) handed to the MILP with HiGHS; larger ones go
/// to branch and bound.
pub const MILP_NONZEROS: usize = 2_000_000;

/// The largest model handed to the MILP with microlp, which is much slower than HiGHS on
/// LO models (a 1 M-pair model of 18 poles did not close its gap in 60 s; branch and bound
/// proves it in well under a second).
pub const MICROLP_NONZEROS: usize = 100_000;

/// The most bits the dominance check of a cover model may use (32 MiB).
pub const DOMINANCE_BITS: usize = 1 << 28;

/// The greedy gap above which [`Method::Auto`] runs the exact search.
pub const AUTO_GAP: f64 = 0.01;

/// A selection with its proof.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Plan {
    /// The chosen candidates, ascending.
    pub chosen: Vec<usize>,
    /// The weight they cover (beyond the fixed sensors).
    pub value: u64,
    /// Their cost.
    pub cost: f64,
    /// Maximum coverage: an upper bound on any selection's value. Minimum cost: a lower bound
    /// on any cover's cost.
    pub bound: f64,
    /// The relative gap between the answer and the bound: 0 when proven optimal.
    pub gap: f64,
    /// Whether the answer is proven optimal over the candidates.
    pub optimal: bool,
    /// `greedy` or `exact`: what produced the answer.
    pub method: &'static str,
    /// The MILP solver, when one ran.
    pub solver: Option<&'static str>,
    /// Marginal gains and swaps computed by the greedy.
    pub evaluations: u64,
    /// Wall time in seconds.
    pub seconds: f64,
    /// Good selections to refine from, best first (the first is `chosen`).
    pub starts: Vec<Vec<usize>>,
    /// Minimum cost only: the cheaper selection that came nearest the goal in the greedy's
    /// descent (see [`greedy::cover_and_miss`]), when it is still cheaper than the answer.
    pub nearest_miss: Option<Miss>,
    /// Maximum coverage of one group without a budget: entry `k - 1` bounds the value of any
    /// selection of `k` candidates ([`greedy::Selection::prefix_bounds`]; the last is at most
    /// `bound`); empty otherwise.
    pub prefix_bounds: Vec<f64>,
}

impl Plan {
    /// Puts the answer first in [`Plan::starts`], once.
    pub fn lead_with_chosen(&mut self) {
        if self.starts.first() != Some(&self.chosen) {
            let chosen = self.chosen.clone();
            self.starts.retain(|s| *s != chosen);
            self.starts.insert(0, chosen);
        }
    }
}

/// A selection cheaper than a cover's answer, short of its goal.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Miss {
    /// The candidates, ascending.
    pub chosen: Vec<usize>,
    /// The weight they cover, less than the goal.
    pub value: u64,
    /// Their cost, less than the answer's.
    pub cost: f64,
}

/// The most candidate-element pairs a model may have to go to `solver`'s MILP.
fn milp_limit(solver: MilpSolver) -> usize {
    match solver {
        MilpSolver::Microlp => MICROLP_NONZEROS,
        MilpSolver::Highs => MILP_NONZEROS,
    }
}

fn use_exact(method: Method, greedy_gap: f64) -> bool {
    match method {
        Method::Greedy => false,
        Method::Exact => true,
        Method::Auto => greedy_gap > AUTO_GAP,
    }
}

/// The best selection under `cons` (group counts, budget). `items` are the candidates' raw
/// item bitmaps, for branch and bound on models too large for the MILP (without them such
/// models keep the greedy answer).
///
/// # Errors
/// [`Error::InvalidField`] when `cons` does not describe the candidates.
pub fn max_coverage(
    sets: &CoverageSets,
    items: Option<&[RoaringBitmap]>,
    cons: &Constraints,
    method: Method,
    solver: MilpSolver,
    time_limit_s: f64,
) -> Result<Plan> {
    max_coverage_starts(sets, items, cons, method, solver, time_limit_s, 1)
}

/// As [`max_coverage`], with up to `starts` good selections in [`Plan::starts`] (branch and
/// bound remembers them; the other methods give their answer only).
///
/// # Errors
/// As [`max_coverage`].
pub fn max_coverage_starts(
    sets: &CoverageSets,
    items: Option<&[RoaringBitmap]>,
    cons: &Constraints,
    method: Method,
    solver: MilpSolver,
    time_limit_s: f64,
    starts: usize,
) -> Result<Plan> {
    let started = Instant::now();
    let mut sel = greedy::lazy_greedy(sets, cons)?;
    greedy::swap_search(sets, cons, &mut sel);
    let optimal_greedy = sel.value as f64 >= sel.bound;
    let mut plan = Plan {
        chosen: {
            let mut c = sel.chosen.clone();
            c.sort_unstable();
            c
        },
        value: sel.value,
        cost: greedy::cost_of(cons, &sel.chosen),
        bound: sel.bound,
        gap: sel.gap(),
        optimal: optimal_greedy,
        method: "greedy",
        solver: None,
        evaluations: sel.evaluations,
        seconds: 0.0,
        starts: Vec::new(),
        nearest_miss: None,
        prefix_bounds: sel.prefix_bounds.clone(),
    };
    let big = sets.nonzeros() > milp_limit(solver);
    // A proven greedy answer still goes through branch and bound when more starts are asked
    // for: it finds the next best selections for the refinement.
    if use_exact(method, plan.gap) && (!optimal_greedy || starts > 1) && big {
        if let Some(items) = items {
            let left = (time_limit_s - started.elapsed().as_secs_f64()).max(0.0);
            let b = bnb::max_coverage_top(items, cons, &sel.chosen, left, starts.max(1));
            plan.starts = b.top.iter().map(|t| t.chosen.clone()).collect();
            plan.value = sets.value(&b.chosen);
            plan.cost = greedy::cost_of(cons, &b.chosen);
            plan.chosen = b.chosen;
            plan.bound = plan.bound.min(b.bound).max(plan.value as f64);
            plan.optimal = b.optimal || optimal_greedy;
            plan.gap = greedy::relative_gap(plan.value as f64, plan.bound);
            plan.method = "exact";
            plan.solver = Some("branch-and-bound");
        }
    } else if use_exact(method, plan.gap) && !optimal_greedy {
        let ex = exact::max_coverage(sets, cons, solver, time_limit_s, &sel.chosen, sel.bound)?;
        plan.chosen = ex.chosen;
        plan.value = ex.value;
        plan.cost = ex.cost;
        plan.bound = ex.bound;
        plan.optimal = ex.optimal;
        plan.gap = greedy::relative_gap(ex.value as f64, ex.bound);
        plan.method = "exact";
        plan.solver = Some(solver.name());
    }
    plan.lead_with_chosen();
    if let Some(last) = plan.prefix_bounds.last_mut() {
        *last = last.min(plan.bound);
    }
    plan.seconds = started.elapsed().as_secs_f64();
    Ok(plan)
}

/// Subgradient steps of the covers' dual bound ([`greedy::cover_dual_bound`]), at most.
const DUAL_STEPS: usize = 300;

/// The cheapest selection covering at least `goal` under the group caps of `cons`.
///
/// # Errors
/// [`Error::InvalidField`] when the goal cannot be reached with the candidates allowed.
pub fn min_cost(
    sets: &CoverageSets,
    cons: &Constraints,
    goal: u64,
    method: Method,
    solver: MilpSolver,
    time_limit_s: f64,
) -> Result<Plan> {
    let started = Instant::now();
    let (mut sel, miss) = greedy::cover_and_miss(sets, cons, goal)?;
    let cost = greedy::cost_of(cons, &sel.chosen);
    // Fewer steps on models so large that 300 would take more than some seconds (each step
    // reads every pair and sorts the elements).
    let work = sets.nonzeros() + 20 * sets.elements();
    let steps = DUAL_STEPS.min((3_000_000_000 / work.max(1)).max(20));
    sel.bound = sel
        .bound
        .max(greedy::cover_dual_bound(sets, cons, goal, cost, steps));
    // Integral prices (a count): no cover costs less than the bound rounded up, so a greedy
    // cover at that bound is proven and the exact search need not run.
    let integral = cons.cost.iter().all(|c| c.fract() == 0.0);
    if integral {
        sel.bound = (sel.bound - 1e-6).ceil().max(0.0);
    }
    let cover_gap = |cost: f64, bound: f64| {
        if cost <= 0.0 {
            0.0
        } else {
            ((cost - bound) / cost).max(0.0)
        }
    };
    let mut chosen = sel.chosen.clone();
    chosen.sort_unstable();
    let mut plan = Plan {
        chosen,
        value: sel.value,
        cost,
        bound: sel.bound,
        gap: cover_gap(cost, sel.bound),
        optimal: cost <= sel.bound,
        method: "greedy",
        solver: None,
        evaluations: sel.evaluations,
        seconds: 0.0,
        starts: Vec::new(),
        nearest_miss: None,
        prefix_bounds: Vec::new(),
    };
    if use_exact(method, plan.gap) && !plan.optimal {
        // The MILP over the undominated candidates only: the same optimum, a smaller model.
        let (sets, cons, back) = match sets.undominated(&cons.group, &cons.cost, DOMINANCE_BITS) {
            Some(keep) if keep.len() < sets.candidates() => {
                let pick = |v: &[usize]| keep.iter().map(|&c| v[c]).collect::<Vec<_>>();
                let reduced = Constraints {
                    group: pick(&cons.group),
                    max_per_group: cons.max_per_group.clone(),
                    cost: keep.iter().map(|&c| cons.cost[c]).collect(),
                    budget: cons.budget,
                };
                (
                    std::borrow::Cow::Owned(sets.restricted(&keep)),
                    std::borrow::Cow::Owned(reduced),
                    Some(keep),
                )
            }
            _ => (
                std::borrow::Cow::Borrowed(sets),
                std::borrow::Cow::Borrowed(cons),
                None,
            ),
        };
        // The warm start: the greedy cover of the kept candidates (they cover all that every
        // candidate covers, so the goal stays reachable).
        let start = match &back {
            None => sel.chosen.clone(),
            Some(_) => greedy::greedy_cover(&sets, &cons, goal)?.chosen,
        };
        // Branch and bound with Lagrangian bounds first: it proves covers the MILP's root
        // cannot. What it leaves open goes to the MILP, from its best cover, when the model is
        // one the MILP can take (half the time each), and else it has all the time.
        let milp = sets.nonzeros() <= milp_limit(solver);
        let share = if milp { 0.5 } else { 1.0 };
        let left = (time_limit_s - started.elapsed().as_secs_f64()).max(0.0);
        let b = cover_bnb::min_cost(&sets, &cons, goal, &start, left * share);
        let by_search = b.optimal || !milp;
        let ex = if by_search {
            exact::Exact {
                value: sets.value(&b.chosen),
                chosen: b.chosen,
                cost: b.cost,
                bound: b.bound.max(sel.bound).min(b.cost),
                optimal: b.optimal,
                solver,
                seconds: 0.0,
            }
        } else {
            let left = (time_limit_s - started.elapsed().as_secs_f64()).max(1.0);
            let bound = sel.bound.max(b.bound);
            exact::min_cost(&sets, &cons, goal, solver, left, &b.chosen, bound)?
        };
        plan.gap = cover_gap(ex.cost, ex.bound);
        plan.chosen = match &back {
            None => ex.chosen,
            Some(keep) => ex.chosen.iter().map(|&c| keep[c]).collect(),
        };
        plan.value = ex.value;
        plan.cost = ex.cost;
        plan.bound = ex.bound;
        plan.optimal = ex.optimal;
        plan.method = "exact";
        plan.solver = Some(if by_search {
            "branch-and-bound"
        } else {
            solver.name()
        });
    }
    plan.starts = vec![plan.chosen.clone()];
    plan.nearest_miss = miss
        .map(|m| {
            let mut chosen = m.chosen;
            chosen.sort_unstable();
            Miss {
                cost: greedy::cost_of(cons, &chosen),
                value: m.value,
                chosen,
            }
        })
        .filter(|m| m.cost < plan.cost && m.value < goal);
    if integral {
        plan.bound = (plan.bound - 1e-6).ceil().max(0.0);
        plan.gap = cover_gap(plan.cost, plan.bound);
        plan.optimal = plan.optimal || plan.cost <= plan.bound;
    }
    plan.seconds = started.elapsed().as_secs_f64();
    Ok(plan)
}

/// Checks that a goal ratio is a fraction in (0, 1].
///
/// # Errors
/// [`Error::InvalidField`] naming `field` otherwise.
pub fn check_ratio(ratio: f64, field: &str) -> Result<()> {
    if ratio.is_finite() && ratio > 0.0 && ratio <= 1.0 {
        Ok(())
    } else {
        Err(Error::field(
            field,
            format!("must be a fraction above 0 and at most 1 (0.97 for 97 %), got {ratio}"),
        ))
    }
}
