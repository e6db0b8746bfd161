//! `auto` for LO and the traffic metrics: one answer that does not hang on the seed, within a
//! budget of walked poses ([`PlacementParams::max_poses`]).
//!
//! 1. **Screen**: the candidate lattice of every searched lidar (or its poles), each pose walked
//!    with every `screen_azimuths`-th azimuth ([`super::screen::coarse_model`]; half of them by
//!    default, which ranked poses with Spearman's rho 0.995 to 0.999 against full resolution
//!    on three sites, BENCHMARKS.md "The coarse screen"). A screened pose counts in the budget
//!    at [`screen_cost`] of a full one. The lattice is coarsened until its candidates take at
//!    most [`SCREEN_SHARE`] of the budget and their sets fit in memory ([`fit`]).
//! 2. **Diverse starts**: branch and bound over the screened sets remembers its
//!    [`REMEMBERED`] best selections (with the bound over the screened lattice); of those,
//!    [`diverse`] keeps up to [`STARTS`] whose sensors stand at least a lattice step apart
//!    from every start kept before it ([`min_apart`]), so that different basins are all tried.
//! 3. **Local search, raced**: every start climbs at full resolution, all its lidars moving
//!    together ([`super::refine::refine_race`]), the starts raced by successive halving in half
//!    of what the screen leaves.
//! 4. **The joint stage**: CMA-ES over all searched lidars together
//!    ([`crate::optimize::pose_cmaes::place_joint`], first step [`JOINT_SIGMA0`]) from the
//!    race's winner and from its best finisher in another basin, each in half of the rest.
//! 5. **The answer** with the lattice's bound and gap (both at the screen's resolution) and
//!    which start (basin) won the race, by how much over the best other one.
//!
//! Every choice is seeded or ordered (ties to the earlier candidate), and neither the screen,
//! branch and bound's order nor the race depends on the thread count.

use super::params::PlacementParams;
use crate::sensor::Pose;
use crate::{Error, Result};

/// `auto`'s budget per searched lidar when `max_poses` is not given: about a third of the
/// paper's GA budget for one lidar (population 100 x 167 generations, 16,683 poses).
pub const POSES_PER_SENSOR: usize = 5_000;

/// The most of the budget the screen may take; the rest goes to the race.
pub const SCREEN_SHARE: f64 = 0.5;

/// The joint stage's initial step, a fraction of each search box's side (3.6 m of the sample's
/// 120 m in x): it polishes a basin rather than leaving it.
pub const JOINT_SIGMA0: f64 = 0.03;

/// How many diverse starts race.
pub const STARTS: usize = 8;

/// How many of its best selections branch and bound remembers to choose the starts from.
pub const REMEMBERED: usize = 64;

/// What a pose walked with every `azimuths`-th azimuth costs against a full one: a fixed part
/// (0.2: the voxels near the lidar that every azimuth crosses, and the set's bookkeeping) and
/// the rest in proportion to the beams. It is the highest cost measured on the three sites of
/// BENCHMARKS.md's screen table (0.59 at 2, 0.43 at 4), rounded up, so that the budget holds
/// on a slow site.
pub fn screen_cost(azimuths: usize) -> f64 {
    if azimuths <= 1 {
        1.0
    } else {
        0.2 + 0.8 / azimuths as f64
    }
}

/// `p.max_poses`, else [`POSES_PER_SENSOR`] for each of `searched` lidars.
pub fn budget(p: &PlacementParams, searched: usize) -> usize {
    p.max_poses.unwrap_or(POSES_PER_SENSOR * searched.max(1))
}

/// The screen's cost in full poses of `n` candidates walked with `p`'s screen, rounded up:
/// `n (a + 4) / 5a` for `a` azimuths a pose ([`screen_cost`]), in integers.
pub fn screen_poses(p: &PlacementParams, n: usize) -> usize {
    let a = p.screen_azimuths.max(1);
    if a == 1 {
        n
    } else {
        (n * (a + 4)).div_ceil(5 * a)
    }
}

/// Fits `p`'s lattice to `budget` walked poses: coarsened (as
/// [`PlacementParams::fit_budget`]) until its screen costs at most [`SCREEN_SHARE`] of it; the
/// rest is the race's, over up to [`STARTS`] starts, and to at most `cap` candidates (what
/// fits in memory). `size` builds the lattice of a setting and counts its candidates.
///
/// # Errors
/// [`Error::InvalidField`] on `optimize.max_poses` when even the coarsest lattice (or the list
/// of poles) does not fit, naming the smallest budget that works; `size`'s errors.
pub fn fit(
    p: PlacementParams,
    budget: usize,
    cap: usize,
    size: impl Fn(&PlacementParams) -> Result<usize>,
) -> Result<PlacementParams> {
    let a = p.screen_azimuths.max(1);
    // The screen's share in full poses, and the most candidates it holds (at most `cap`).
    let share = (budget as f64 * SCREEN_SHARE).floor() as usize;
    let most = if a == 1 {
        share
    } else {
        share * 5 * a / (a + 4)
    }
    .min(cap);
    let fitted = p.fit_budget(most.max(1), size)?;
    let mut p = fitted.params;
    let screened = screen_poses(&p, fitted.run);
    if screened > share {
        let smallest = (screened as f64 / SCREEN_SHARE).ceil() as usize;
        return Err(Error::field(
            "optimize.max_poses",
            format!(
                "{budget} poses cannot hold auto's screen: the coarsest lattice that builds has {} candidates, {screened} poses at the screen's cost of {:.2} a pose, and the screen takes at most half of the budget; give max_poses = {smallest} or more (or fewer poles)",
                fitted.run,
                screen_cost(a)
            ),
        ));
    }
    p.refine = true;
    p.refine_evaluations = budget - screened;
    p.refine_starts = STARTS;
    Ok(p)
}

/// How far apart two selections stand: the larger of the two directed distances between their
/// sensors' ground positions (the Hausdorff distance in x, y, metres).
pub fn apart(a: &[Pose], b: &[Pose]) -> f64 {
    let directed = |a: &[Pose], b: &[Pose]| {
        a.iter()
            .map(|p| {
                b.iter()
                    .map(|q| (p.x - q.x).hypot(p.y - q.y))
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max)
    };
    directed(a, b).max(directed(b, a))
}

/// Of `selections` (best first, each its sensors' poses), the indices of up to `n` that stand at
/// least `min_apart` metres ([`apart`]) from every one kept before them; the first is always
/// kept.
pub fn diverse(selections: &[Vec<Pose>], n: usize, min_apart: f64) -> Vec<usize> {
    let mut kept: Vec<usize> = Vec::new();
    for (i, s) in selections.iter().enumerate() {
        if kept.len() >= n {
            break;
        }
        if kept.iter().all(|&k| apart(&selections[k], s) >= min_apart) {
            kept.push(i);
        }
    }
    kept
}

/// The distance that keeps starts apart: one lattice step in x or y (the smaller), so that no
/// two starts share a spot and differ only in height or tilt. The sample's basins lie 3 to
/// 10 m apart (BENCHMARKS.md, "auto on the sample"): two steps kept one start for two of them.
pub fn min_apart(p: &PlacementParams) -> f64 {
    p.candidate_step[0].min(p.candidate_step[1])
}

/// Which start won the race, and by how much over the best start in another basin.
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct Basins {
    /// The starts raced (diverse selections of the screen).
    pub starts: usize,
    /// The winner (0: the screen's best selection).
    pub won: usize,
    /// Each start's value when its climb stopped, in the start order.
    pub values: Vec<u64>,
    /// The winner's margin over the best other start, as a fraction of the winner's value
    /// (0 with one start).
    pub margin: f64,
}

impl Basins {
    /// From the race's per-start values and winner.
    pub fn new(values: Vec<u64>, won: usize) -> Basins {
        let best = values.get(won).copied().unwrap_or(0);
        let other = values
            .iter()
            .enumerate()
            .filter(|(k, _)| *k != won)
            .map(|(_, v)| *v)
            .max();
        Basins {
            starts: values.len(),
            won,
            margin: other.map_or(0.0, |o| {
                if best == 0 {
                    0.0
                } else {
                    (best as f64 - o as f64) / best as f64
                }
            }),
            values,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn starts_are_kept_apart_and_the_best_is_first() {
        let at = |x: f64, y: f64| Pose::at(x, y, 5.0);
        let sel = vec![
            vec![at(0.0, 0.0), at(40.0, 0.0)],
            vec![at(1.0, 0.0), at(40.0, 1.0)],  // beside the first
            vec![at(0.0, 0.0), at(-40.0, 0.0)], // one lidar elsewhere: another basin
            vec![at(-40.5, 0.0), at(0.5, 0.0)], // the third in the other order
            vec![at(20.0, 20.0), at(40.0, 0.0)],
        ];
        assert_eq!(diverse(&sel, 8, 8.0), vec![0, 2, 4]);
        assert_eq!(diverse(&sel, 2, 8.0), vec![0, 2]);
        assert_eq!(apart(&sel[2], &sel[3]), 0.5);
    }

    #[test]
    fn the_budget_is_split_and_a_small_one_is_refused_with_the_smallest_that_works() {
        let p = PlacementParams::default();
        // A lattice of 1,000 candidates that halves with each widening, never below 100.
        let size = |q: &PlacementParams| {
            let widenings = (q.candidate_step[0] / 4.0).log(1.25).round() as i32;
            Ok((1000.0 / 2f64.powi(widenings)).max(100.0) as usize)
        };
        let f = fit(p.clone(), 2000, usize::MAX, size).unwrap();
        // 1,000 screened at 0.6 is 600 of the 1,000 the screen may take.
        assert_eq!(f.refine_evaluations, 2000 - 600);
        assert_eq!(f.refine_starts, STARTS);
        let f = fit(p.clone(), 600, usize::MAX, size).unwrap();
        assert_eq!(f.refine_evaluations, 300);
        // Memory for 250 only: the lattice widened once more.
        let f = fit(p.clone(), 600, 250, size).unwrap();
        assert_eq!(f.refine_evaluations, 600 - 150);
        let f = fit(p.clone(), 600, usize::MAX, size).unwrap();
        // 300 for the screen: 500 candidates (300 poses) fit.
        assert_eq!(f.refine_evaluations, 300);
        let e = fit(p, 100, usize::MAX, size).unwrap_err().to_string();
        assert!(
            e.contains("optimize.max_poses") && e.contains("max_poses = 120"),
            "{e}"
        );
    }

    #[test]
    fn the_margin_is_over_the_best_other_start() {
        let b = Basins::new(vec![90, 100, 95], 1);
        assert_eq!(b.starts, 3);
        assert!((b.margin - 0.05).abs() < 1e-12);
        assert_eq!(Basins::new(vec![7], 0).margin, 0.0);
    }
}
