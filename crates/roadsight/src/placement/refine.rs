//! Joint refinement: a coordinate (pattern) search over every free sensor's continuous pose,
//! from the best discrete answers, scored with the exact metric.
//!
//! One pass takes each free sensor in turn and tries, for each of its searched components,
//! one step up and one step down with the other sensors held where they are; it keeps the best
//! neighbour if it covers more. When a whole pass improves nothing, every step is halved. The
//! search stops when the steps have been halved `halvings` times or the evaluation budget is
//! spent. Neighbours are scored in parallel; the result does not depend on the thread count.
//! Coordinate search was chosen over CMA-ES because coverage is piecewise constant in the pose:
//! a pattern search needs no gradient or covariance and never accepts a worse placement.
//!
//! What the coordinate search leaves of the budget goes to random-direction steps around the
//! best placement (a seeded (1 + 16) search in the manner of Luus and Jaakola): for each free
//! sensor in turn, 16 poses with every searched component moved at once by a uniform amount
//! of up to `scale` times the last step size; the best is kept if it covers more, and the scale
//! (4 at first) shrinks by 0.8 after each round that improves nothing, starting again at 4
//! once below 0.01 (tuned on two seeds of the sample site's `compare`: BENCHMARKS.md).
//! Coverage is rugged at the scale of a voxel seen from afar (a hundredth of a degree moves a
//! beam's far end by a voxel), and moves along one axis at a time stall on its ridges.
//!
//! [`refine_race`] refines several starting selections by successive halving: every start
//! climbs at the first step size, the better half goes on to the next, and so on, so the
//! budget goes to the most promising starts instead of to whichever come first.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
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
    /// The seed of the random-direction steps that spend what the coordinate search leaves
    /// of the budget.
    pub seed: u64,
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

/// The outcome of [`refine_race`].
#[derive(Debug, Clone, PartialEq)]
pub struct Raced {
    /// Which start the best placement came from.
    pub start: usize,
    /// The best placement; its `evaluations` are the poses its own climb scored.
    pub best: Refined,
    /// Poses scored over all starts.
    pub evaluations: usize,
    /// How many starts climbed at each step size (the first entry: all that were scored).
    pub survivors: Vec<usize>,
    /// Each scored start's value when its climb stopped, in the start order.
    pub values: Vec<u64>,
    /// Each scored start's poses when its climb stopped, in the start order.
    pub finals: Vec<Vec<Pose>>,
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

/// What one pass of a climb did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Pass {
    Improved,
    Flat,
    OutOfBudget,
}

/// One start's coordinate search, resumable step size by step size.
struct Climb {
    poses: Vec<Pose>,
    sets: Vec<RoaringBitmap>,
    value: u64,
    start_value: u64,
    steps: [f64; 6],
    evaluations: usize,
}

impl Climb {
    fn new(
        poses: &[Pose],
        steps: [f64; 6],
        base: &RoaringBitmap,
        cover: impl Fn(usize, &Pose) -> RoaringBitmap + Sync,
    ) -> Climb {
        let sets: Vec<RoaringBitmap> = poses
            .par_iter()
            .enumerate()
            .map(|(i, p)| cover(i, p))
            .collect();
        let mut u = base.clone();
        for s in &sets {
            u |= s;
        }
        let value = u.len();
        Climb {
            poses: poses.to_vec(),
            sets,
            value,
            start_value: value,
            steps,
            evaluations: poses.len(),
        }
    }

    fn others(&self, base: &RoaringBitmap, skip: usize) -> RoaringBitmap {
        let mut u = base.clone();
        for (j, s) in self.sets.iter().enumerate() {
            if j != skip {
                u |= s;
            }
        }
        u
    }

    /// One pass over the free sensors at the current steps, scoring at most `left` poses.
    fn pass(
        &mut self,
        free: &[bool],
        base: &RoaringBitmap,
        left: usize,
        feasible: &(impl Fn(usize, &Pose) -> bool + Sync),
        cover: &(impl Fn(usize, &Pose) -> RoaringBitmap + Sync),
    ) -> Pass {
        let mut improved = false;
        let mut spent = 0;
        for i in (0..self.poses.len()).filter(|&i| free[i]) {
            let neighbours: Vec<Pose> = (0..6)
                .filter(|&c| self.steps[c] > 0.0)
                .flat_map(|c| {
                    [
                        moved(&self.poses[i], c, self.steps[c]),
                        moved(&self.poses[i], c, -self.steps[c]),
                    ]
                })
                .filter(|q| feasible(i, q))
                .collect();
            if neighbours.is_empty() {
                continue;
            }
            if spent + neighbours.len() > left {
                return Pass::OutOfBudget;
            }
            spent += neighbours.len();
            self.evaluations += neighbours.len();
            if self.take_best(i, base, &neighbours, cover) {
                improved = true;
            }
        }
        if improved { Pass::Improved } else { Pass::Flat }
    }

    /// Climbs at the current steps until a pass improves nothing, then halves them. False when
    /// the budget ran out first.
    fn finish_level(
        &mut self,
        free: &[bool],
        base: &RoaringBitmap,
        budget: &mut usize,
        feasible: &(impl Fn(usize, &Pose) -> bool + Sync),
        cover: &(impl Fn(usize, &Pose) -> RoaringBitmap + Sync),
    ) -> bool {
        loop {
            let before = self.evaluations;
            let pass = self.pass(free, base, *budget, feasible, cover);
            *budget -= self.evaluations - before;
            match pass {
                Pass::Improved => {}
                Pass::Flat => {
                    for s in &mut self.steps {
                        *s /= 2.0;
                    }
                    return true;
                }
                Pass::OutOfBudget => return false,
            }
        }
    }

    /// Random-direction steps (module docs) until the budget is spent, after the last
    /// coordinate level.
    fn polish(
        &mut self,
        free: &[bool],
        base: &RoaringBitmap,
        budget: &mut usize,
        seed: u64,
        feasible: &(impl Fn(usize, &Pose) -> bool + Sync),
        cover: &(impl Fn(usize, &Pose) -> RoaringBitmap + Sync),
    ) {
        const ROUND: usize = 16;
        const FIRST_SCALE: f64 = 4.0;
        // The step of the last level: it was halved once more when that level ended.
        let last = self.steps.map(|s| s * 2.0);
        let searched: Vec<usize> = (0..6).filter(|&c| last[c] > 0.0).collect();
        if searched.is_empty() || !free.iter().any(|&f| f) {
            return;
        }
        let mut rng = Pcg64::seed_from_u64(seed);
        let mut scale = FIRST_SCALE;
        // Rounds in a row that found no feasible move: where no move of any size stays inside
        // (a sensor held on its pole, say), stop instead of drawing for ever.
        let mut idle = 0;
        while *budget >= ROUND && idle < 64 {
            let mut improved = false;
            idle += 1;
            for i in (0..self.poses.len()).filter(|&i| free[i]) {
                if *budget < ROUND {
                    break;
                }
                let here = self.poses[i];
                let mut neighbours = Vec::with_capacity(ROUND);
                // Every draw is made whether or not its pose is kept: the stream of draws, and
                // so the result, does not depend on which poses are feasible.
                for _ in 0..ROUND {
                    let mut q = here;
                    for &c in &searched {
                        let d = scale * last[c] * rng.random_range(-1.0..=1.0);
                        // A component that would leave the space is mirrored, or held if
                        // both ways leave it.
                        if let Some(m) = [d, -d]
                            .map(|d| moved(&q, c, d))
                            .into_iter()
                            .find(|m| feasible(i, m))
                        {
                            q = m;
                        }
                    }
                    if q != here && feasible(i, &q) {
                        neighbours.push(q);
                    }
                }
                if neighbours.is_empty() {
                    continue;
                }
                idle = 0;
                *budget -= neighbours.len();
                self.evaluations += neighbours.len();
                if self.take_best(i, base, &neighbours, cover) {
                    improved = true;
                }
            }
            if !improved {
                scale *= 0.8;
                if scale < 0.01 {
                    scale = FIRST_SCALE;
                }
            }
        }
    }

    /// Scores `neighbours` of sensor `i` in parallel and moves it to the best if that covers
    /// more (ties to the earlier neighbour).
    fn take_best(
        &mut self,
        i: usize,
        base: &RoaringBitmap,
        neighbours: &[Pose],
        cover: &(impl Fn(usize, &Pose) -> RoaringBitmap + Sync),
    ) -> bool {
        let others = self.others(base, i);
        let mut scored: Vec<(u64, RoaringBitmap)> = neighbours
            .par_iter()
            .map(|q| {
                let s = cover(i, q);
                (others.union_len(&s), s)
            })
            .collect();
        let mut best: Option<usize> = None;
        for (k, (v, _)) in scored.iter().enumerate() {
            if *v > best.map_or(self.value, |b| scored[b].0) {
                best = Some(k);
            }
        }
        match best {
            Some(b) => {
                let (v, s) = scored.swap_remove(b);
                self.value = v;
                self.poses[i] = neighbours[b];
                self.sets[i] = s;
                true
            }
            None => false,
        }
    }

    fn into_refined(self) -> Refined {
        Refined {
            poses: self.poses,
            value: self.value,
            start_value: self.start_value,
            evaluations: self.evaluations,
        }
    }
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
    race(
        poses,
        &[],
        free,
        params,
        base,
        |_, i, q| feasible(i, q),
        |_, i, q| cover(i, q),
    )
    .best
}

/// Refines several starting placements (each a pose per sensor, `free` as in [`refine`])
/// within one budget of `params.max_evaluations` poses. The first start (the discrete answer)
/// climbs through every step size first, so a budget too small for a race refines it as far as
/// [`refine`] would. The others then race by successive halving in what is left: all climb at
/// the first steps, the better half of them (ties to the earlier start) at the halved steps,
/// and so on until the steps have been halved `params.halvings` times. The best placement then
/// spends the rest on random-direction steps (module docs). `feasible(k, i, pose)` and
/// `cover(k, i, pose)` are those of start `k`. `None` for no starts. The result does not depend
/// on the thread count.
pub fn refine_race(
    starts: &[Vec<Pose>],
    free: &[bool],
    params: &RefineParams,
    base: &RoaringBitmap,
    feasible: impl Fn(usize, usize, &Pose) -> bool + Sync,
    cover: impl Fn(usize, usize, &Pose) -> RoaringBitmap + Sync,
) -> Option<Raced> {
    let (first, rest) = starts.split_first()?;
    Some(race(first, rest, free, params, base, feasible, cover))
}

/// [`refine_race`] from `first` and the `rest` (start `k` is `rest[k - 1]`).
fn race(
    first: &[Pose],
    rest: &[Vec<Pose>],
    free: &[bool],
    params: &RefineParams,
    base: &RoaringBitmap,
    feasible: impl Fn(usize, usize, &Pose) -> bool + Sync,
    cover: impl Fn(usize, usize, &Pose) -> RoaringBitmap + Sync,
) -> Raced {
    let climb = |c: &mut Climb, k: usize, budget: &mut usize| {
        c.finish_level(free, base, budget, &|i, q| feasible(k, i, q), &|i, q| {
            cover(k, i, q)
        })
    };
    let mut climbs = vec![Climb::new(first, params.steps, base, |i, q| cover(0, i, q))];
    let mut budget = params.max_evaluations.saturating_sub(climbs[0].evaluations);
    let mut finished = (0..=params.halvings).all(|_| climb(&mut climbs[0], 0, &mut budget));
    let mut survivors = vec![1; params.halvings as usize + 1];
    if finished {
        for (k, poses) in (1..).zip(rest) {
            if budget < poses.len() {
                break;
            }
            let c = Climb::new(poses, params.steps, base, |i, q| cover(k, i, q));
            budget -= c.evaluations;
            climbs.push(c);
        }
        let mut alive: Vec<usize> = (1..climbs.len()).collect();
        'race: for (level, n) in survivors.iter_mut().enumerate() {
            *n += alive.len();
            for &k in &alive {
                if !climb(&mut climbs[k], k, &mut budget) {
                    finished = false;
                    break 'race;
                }
            }
            alive.sort_by(|&a, &b| climbs[b].value.cmp(&climbs[a].value).then(a.cmp(&b)));
            if level < params.halvings as usize {
                alive.truncate(alive.len().div_ceil(2));
            }
        }
    }
    // Values never fall, so the best is among the survivors; ties go to the earlier start.
    let start = (1..climbs.len()).fold(0, |b, k| {
        if climbs[k].value > climbs[b].value {
            k
        } else {
            b
        }
    });
    if finished {
        climbs[start].polish(
            free,
            base,
            &mut budget,
            params.seed,
            &|i, q| feasible(start, i, q),
            &|i, q| cover(start, i, q),
        );
    }
    let evaluations = climbs.iter().map(|c| c.evaluations).sum();
    let values = climbs.iter().map(|c| c.value).collect();
    let finals = climbs.iter().map(|c| c.poses.clone()).collect();
    let best = climbs.swap_remove(start).into_refined();
    Raced {
        start,
        best,
        evaluations,
        survivors,
        values,
        finals,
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
            seed: 1,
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

    /// A sensor on a line sees the integers within 5 of its x; only `worth` counts.
    fn line_cover(
        worth: &'static [std::ops::RangeInclusive<i64>],
    ) -> impl Fn(usize, usize, &Pose) -> RoaringBitmap + Sync {
        move |_, _, p: &Pose| {
            let x = p.x.round() as i64;
            (x - 5..=x + 5)
                .filter(|v| worth.iter().any(|w| w.contains(v)))
                .map(|v| v as u32)
                .collect()
        }
    }

    #[test]
    fn the_race_keeps_the_start_that_climbs_highest_within_its_budget() {
        // Start 0 sits on a small hill (0..=4) it cannot leave; start 1 climbs the big one.
        let cover = line_cover(&[0..=4, 40..=59]);
        let params = RefineParams {
            steps: [4.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            halvings: 2,
            max_evaluations: 60,
            seed: 1,
        };
        // Start 1 sees nothing worth seeing and drops out after the first step size.
        let starts = vec![
            vec![Pose::at(2.0, 0.0, 0.0)],
            vec![Pose::at(20.0, 0.0, 0.0)],
            vec![Pose::at(38.0, 0.0, 0.0)],
        ];
        let r = refine_race(
            &starts,
            &[true],
            &params,
            &RoaringBitmap::new(),
            |_, _, p| (0.0..=80.0).contains(&p.x),
            cover,
        )
        .unwrap();
        assert_eq!(r.start, 2);
        assert_eq!(r.best.start_value, 4);
        assert_eq!(r.best.value, 11);
        assert!(r.evaluations <= params.max_evaluations, "{}", r.evaluations);
        assert_eq!(r.survivors, vec![3, 2, 2]);
        // A budget that the first start's climb takes whole: the race gives what refine gives.
        let tight = RefineParams {
            max_evaluations: 7,
            ..params
        };
        let raced = refine_race(
            &starts[1..],
            &[true],
            &tight,
            &RoaringBitmap::new(),
            |_, _, p| (0.0..=80.0).contains(&p.x),
            line_cover(&[0..=4, 40..=59]),
        )
        .unwrap();
        let alone = refine(
            &starts[1],
            &[true],
            &tight,
            &RoaringBitmap::new(),
            |_, p| (0.0..=80.0).contains(&p.x),
            |_, p| line_cover(&[0..=4, 40..=59])(0, 0, p),
        );
        assert_eq!((raced.start, raced.survivors), (0, vec![1, 1, 1]));
        assert_eq!(raced.best, alone);
        assert!(
            refine_race(
                &[],
                &[true],
                &params,
                &RoaringBitmap::new(),
                |_, _, _| true,
                line_cover(&[])
            )
            .is_none()
        );
    }

    /// Two sensors' worth: items only on the ridge x = y (within 0.05), more the farther out.
    fn ridge(_: usize, _: usize, p: &Pose) -> RoaringBitmap {
        if (p.x - p.y).abs() < 0.05 {
            (0..((p.x + p.y) * 10.0) as u32).collect()
        } else {
            RoaringBitmap::new()
        }
    }

    #[test]
    fn random_directions_climb_a_ridge_that_axis_steps_cannot() {
        let params = |max_evaluations| RefineParams {
            steps: [1.0, 1.0, 0.0, 0.0, 0.0, 0.0],
            halvings: 2,
            max_evaluations,
            seed: 3,
        };
        let inside = |_: usize, _: usize, p: &Pose| {
            (0.0..=10.0).contains(&p.x) && (0.0..=10.0).contains(&p.y)
        };
        let start = vec![vec![Pose::at(2.0, 2.0, 0.0)]];
        let race = |n| {
            refine_race(
                &start,
                &[true],
                &params(n),
                &RoaringBitmap::new(),
                inside,
                ridge,
            )
            .unwrap()
        };
        // The coordinate search alone (1 + 3 levels of 4 neighbours): every axis step leaves it.
        let axes = race(13);
        assert_eq!(axes.best.value, 40);
        assert_eq!(axes.best.poses[0], Pose::at(2.0, 2.0, 0.0));
        let polished = race(2000);
        assert!(polished.best.value > 60, "{}", polished.best.value);
        assert!(polished.evaluations <= 2000);
        assert!((polished.best.poses[0].x - polished.best.poses[0].y).abs() < 0.05);
        // The same seed gives the same placement on any number of threads.
        for threads in [1, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            assert_eq!(pool.install(|| race(2000)), polished);
        }
    }

    #[test]
    fn a_sensor_that_cannot_move_ends_the_random_steps() {
        let params = RefineParams {
            steps: [1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            halvings: 1,
            max_evaluations: 1000,
            seed: 1,
        };
        let at = Pose::at(3.0, 0.0, 0.0);
        let r = refine(
            &[at],
            &[true],
            &params,
            &RoaringBitmap::new(),
            |_, p| p.x == 3.0,
            |_, _| RoaringBitmap::from_iter([1u32, 2]),
        );
        assert_eq!((r.value, r.evaluations, r.poses[0]), (2, 1, at));
    }
}
