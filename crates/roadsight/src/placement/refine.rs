//! Joint refinement: a coordinate (pattern) search over every free sensor's continuous pose,
//! from the best discrete answer, scored with the exact metric.
//!
//! One pass takes each free sensor in turn and tries, for each of its searched components,
//! one step up and one step down with the other sensors held where they are; it keeps the best
//! neighbour if it covers more. When a whole pass improves nothing, every step is halved. The
//! search stops when the steps have been halved `halvings` times or the evaluation budget is
//! spent. Neighbours are scored in parallel; the result does not depend on the thread count.
//! Coordinate search was chosen over CMA-ES because coverage is piecewise constant in the pose:
//! a pattern search needs no gradient or covariance and never accepts a worse placement.

use rayon::prelude::*;
use roaring::RoaringBitmap;

use crate::sensor::Pose;

/// How far the refinement searches.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RefineParams {
    /// First step of each component (x, y, z in metres; roll, pitch, yaw in degrees); 0 keeps
    /// the component where it is.
    pub steps: [f64; 6],
    /// How many times the steps are halved before the search stops.
    pub halvings: u32,
    /// At most this many poses scored.
    pub max_evaluations: usize,
}

/// The refined placement.
#[derive(Debug, Clone, PartialEq)]
pub struct Refined {
    /// Every sensor's pose, free and fixed, in the order given.
    pub poses: Vec<Pose>,
    /// The items they see together (with the base).
    pub value: u64,
    /// The value before refinement.
    pub start_value: u64,
    /// Poses scored.
    pub evaluations: usize,
}

fn moved(p: &Pose, component: usize, delta: f64) -> Pose {
    let mut q = *p;
    match component {
        0 => q.x += delta,
        1 => q.y += delta,
        2 => q.z += delta,
        3 => q.roll_deg += delta,
        4 => q.pitch_deg += delta,
        _ => q.yaw_deg = (q.yaw_deg + delta + 180.0).rem_euclid(360.0) - 180.0,
    }
    q
}

/// Refines the `free` sensors among `poses`. `cover(i, pose)` gives the items sensor `i` sees
/// at `pose`; `feasible(i, pose)` whether it may stand there; `base` is what is seen anyway.
pub fn refine(
    poses: &[Pose],
    free: &[bool],
    params: &RefineParams,
    base: &RoaringBitmap,
    feasible: impl Fn(usize, &Pose) -> bool + Sync,
    cover: impl Fn(usize, &Pose) -> RoaringBitmap + Sync,
) -> Refined {
    let mut poses = poses.to_vec();
    let mut sets: Vec<RoaringBitmap> = poses
        .par_iter()
        .enumerate()
        .map(|(i, p)| cover(i, p))
        .collect();
    let union = |sets: &[RoaringBitmap], skip: Option<usize>| {
        let mut u = base.clone();
        for (j, s) in sets.iter().enumerate() {
            if Some(j) != skip {
                u |= s;
            }
        }
        u
    };
    let start_value = union(&sets, None).len();
    let mut value = start_value;
    let mut evaluations = poses.len();
    let mut steps = params.steps;
    let mut halvings = 0;
    'search: while halvings <= params.halvings {
        let mut improved = false;
        for i in (0..poses.len()).filter(|&i| free[i]) {
            let others = union(&sets, Some(i));
            let neighbours: Vec<Pose> = (0..6)
                .filter(|&c| steps[c] > 0.0)
                .flat_map(|c| {
                    [
                        moved(&poses[i], c, steps[c]),
                        moved(&poses[i], c, -steps[c]),
                    ]
                })
                .filter(|q| feasible(i, q))
                .collect();
            if neighbours.is_empty() {
                continue;
            }
            if evaluations + neighbours.len() > params.max_evaluations {
                break 'search;
            }
            evaluations += neighbours.len();
            let scored: Vec<(u64, RoaringBitmap)> = neighbours
                .par_iter()
                .map(|q| {
                    let s = cover(i, q);
                    (others.union_len(&s), s)
                })
                .collect();
            let mut best: Option<usize> = None;
            for (k, (v, _)) in scored.iter().enumerate() {
                if *v > best.map_or(value, |b| scored[b].0) {
                    best = Some(k);
                }
            }
            if let Some(b) = best {
                value = scored[b].0;
                poses[i] = neighbours[b];
                sets[i] = scored
                    .into_iter()
                    .nth(b)
                    .map(|(_, s)| s)
                    .unwrap_or_default();
                improved = true;
            }
        }
        if !improved {
            halvings += 1;
            for s in &mut steps {
                *s /= 2.0;
            }
        }
    }
    Refined {
        poses,
        value,
        start_value,
        evaluations,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn climbs_to_the_best_spot_and_never_gets_worse() {
        // A sensor on a line sees the integers within 5 of its x; items 20..30 are worth seeing.
        let cover = |_: usize, p: &Pose| -> RoaringBitmap {
            let lo = (p.x.round() as i64 - 5).max(20);
            let hi = (p.x.round() as i64 + 5).min(29);
            (lo..=hi).filter(|v| *v >= 0).map(|v| v as u32).collect()
        };
        let params = RefineParams {
            steps: [4.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            halvings: 3,
            max_evaluations: 1000,
        };
        let r = refine(
            &[Pose::at(16.0, 0.0, 0.0)],
            &[true],
            &params,
            &RoaringBitmap::new(),
            |_, p| p.x >= 0.0 && p.x <= 40.0,
            cover,
        );
        assert_eq!(r.start_value, 2);
        assert_eq!(r.value, 10);
        assert!((20.0..=29.0).contains(&r.poses[0].x));
    }
}
