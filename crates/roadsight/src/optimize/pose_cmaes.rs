//! CMA-ES ([`super::cmaes`]) on sensor poses: `method = "cmaes"` places each searched lidar in
//! turn as the GA does (the same [`SearchSpace`], `fixed` values, yaw and mount areas), and
//! `joint = true` then moves all of them together.
//!
//! **The search space.** Each searched component is a coordinate of `[0, 1]` (its bounds
//! `lo`, `hi`: `value = lo + (hi - lo) u`); CMA-ES samples all of `R^n`, and a sample `y` maps
//! into the box by reflection at the bounds (a triangle wave of period 2, [`reflect01`]): the
//! **boundary transformation**, continuous, the identity inside the box, reaching both bounds.
//! The search is continuous: the GA's `bits` do not apply. `sigma0` is a fraction of each box
//! side (0.3), the first run starts at the box's centre and restarts at uniform points in it.
//!
//! **Infeasible poses** (outside every mount area, or outside the occupancy space) are not
//! walked; they score `-(1 + d)` with `d` the distance in metres to the nearest mount area (0
//! outside the space), so they rank below every feasible pose and the ranking leads back into
//! the areas.
//!
//! **The budget** `evaluations` counts the poses scored per searched sensor, infeasible ones
//! too (they are not walked, so the count is at or above the poses walked, where the GA counts
//! only those walked); nothing is memoised (a continuous search rarely meets a pose twice).
//! The `k`-th searched sensor runs with seed `seed + k`.
//!
//! **Joint placement** (`joint = true`): after the sequential answer, one CMA-ES run over the
//! poses of all searched sensors at once (`n` the sum of their searched components), started
//! at the sequential answer with step `joint_sigma0` (0.1 of each side), its fitness the LO of
//! every sensor together, within `joint_evaluations` walked poses (each candidate walks every
//! searched sensor, so it costs `k` of them). A run that converges before the budget restarts
//! at the best answer so far with twice the population (IPOP at the best, not at a random
//! point: the joint stage refines). The sequential answer is scored first and kept unless
//! something better is found, so the joint answer is never worse.

use std::time::Instant;

use rayon::prelude::*;

use super::cmaes::{
    self, CmaesGeneration, CmaesOutcome, CmaesParams, CmaesState, Restarts, reflect01,
};
use super::ga::{GaResult, Generation, Problem};
use super::search::SearchSpace;
use crate::objective::{Beams, Evaluator, Fixed, Scratch};
use crate::sensor::Pose;
use crate::{Error, Result};

/// The keys of `method = "cmaes"` (see the module docs).
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct PoseCmaes {
    /// `population`: lambda; `None` for `4 + floor(3 ln n)`.
    pub population: Option<usize>,
    /// `sigma0`: the initial step, a fraction of each box side.
    pub sigma0: f64,
    /// `restarts`: `ipop` (default), `bipop` or `none`.
    pub restarts: Restarts,
    /// `evaluations`: poses scored per searched sensor.
    pub evaluations: usize,
    /// `joint`: move all searched sensors together after the sequential placement.
    pub joint: bool,
    /// `joint_evaluations`: walked poses of the joint stage (`evaluations` times the searched
    /// sensors by default).
    pub joint_evaluations: Option<usize>,
    /// `joint_sigma0`: the joint stage's initial step.
    pub joint_sigma0: f64,
    /// `seed`.
    pub seed: u64,
}

impl Default for PoseCmaes {
    fn default() -> Self {
        PoseCmaes {
            population: None,
            sigma0: 0.3,
            restarts: Restarts::Ipop,
            evaluations: 3000,
            joint: false,
            joint_evaluations: None,
            joint_sigma0: 0.1,
            seed: 1,
        }
    }
}

impl PoseCmaes {
    /// Reads `[optimize]` over the defaults (`population` is the GA's key too; given, it is
    /// lambda here).
    ///
    /// # Errors
    /// [`Error::InvalidField`] naming `optimize.KEY` for a value of the wrong type or range.
    pub fn from_table(t: Option<&toml::Table>) -> Result<PoseCmaes> {
        let mut p = PoseCmaes::default();
        let Some(t) = t else { return Ok(p) };
        let int = |k: &str, min: i64| -> Result<Option<usize>> {
            t.get(k)
                .map(|v| {
                    v.as_integer()
                        .filter(|&i| i >= min)
                        .map(|i| i as usize)
                        .ok_or_else(|| {
                            Error::field(
                                format!("optimize.{k}"),
                                format!("must be an integer of at least {min}"),
                            )
                        })
                })
                .transpose()
        };
        let frac = |k: &str| -> Result<Option<f64>> {
            t.get(k)
                .map(|v| {
                    v.as_float()
                        .or_else(|| v.as_integer().map(|i| i as f64))
                        .filter(|f| *f > 0.0 && *f <= 1.0)
                        .ok_or_else(|| {
                            Error::field(
                                format!("optimize.{k}"),
                                "must be a fraction of the box side, above 0 and at most 1",
                            )
                        })
                })
                .transpose()
        };
        p.population = int("population", 2)?;
        if let Some(v) = frac("sigma0")? {
            p.sigma0 = v;
        }
        if let Some(v) = frac("joint_sigma0")? {
            p.joint_sigma0 = v;
        }
        if let Some(v) = t.get("restarts") {
            p.restarts = match v.as_str() {
                Some("ipop") => Restarts::Ipop,
                Some("bipop") => Restarts::Bipop,
                Some("none") => Restarts::None,
                _ => {
                    return Err(Error::field(
                        "optimize.restarts",
                        "must be \"ipop\" (the default), \"bipop\" or \"none\"",
                    ));
                }
            };
        }
        if let Some(v) = int("evaluations", 1)? {
            p.evaluations = v;
        }
        p.joint_evaluations = int("joint_evaluations", 1)?;
        if let Some(v) = t.get("joint") {
            p.joint = v
                .as_bool()
                .ok_or_else(|| Error::field("optimize.joint", "must be true or false"))?;
        }
        if let Some(v) = int("seed", 0)? {
            p.seed = v as u64;
        }
        Ok(p)
    }

    /// The core's parameters for `n` dimensions with `seed`.
    fn core(&self, seed: u64, evaluations: usize, sigma0: f64) -> CmaesParams {
        CmaesParams {
            population: self.population,
            sigma0,
            restarts: self.restarts,
            evaluations,
            ftarget: None,
            // LO is a count: a generation whose values all lie within half a voxel is flat.
            tolfun: 0.5,
            // A millionth of each box side.
            tolx: 1e-6,
            restart_box: [0.0, 1.0],
            restart_at_best: false,
            active: true,
            seed,
        }
    }
}

/// The pose of the point `u` (one coordinate per searched component) of `space`.
pub fn pose_of(space: &SearchSpace, u: &[f64]) -> Pose {
    let mut v = space.fixed;
    for (s, &y) in space.sections.iter().zip(u) {
        v[s.component] = s.lo + (s.hi - s.lo) * reflect01(y);
    }
    Pose::from_components(v)
}

/// The point of `space` whose pose is `pose` (clamped into the box).
pub fn unit_of(space: &SearchSpace, pose: &Pose) -> Vec<f64> {
    let v = pose.components();
    space
        .sections
        .iter()
        .map(|s| ((v[s.component] - s.lo) / (s.hi - s.lo)).clamp(0.0, 1.0))
        .collect()
}

/// The penalty of an infeasible pose (`None` for a feasible one): `-(1 + d)`, `d` the distance
/// to the nearest mount area.
fn penalty(space: &SearchSpace, eval: &Evaluator<'_>, pose: &Pose) -> Option<f64> {
    if !space.feasible(pose) {
        let d = distance_to_areas(&space.mount_areas, [pose.x, pose.y]);
        return Some(-(1.0 + d));
    }
    (!eval.space.contains(pose.position())).then_some(-1.0)
}

/// The distance from `p` to the nearest of the rings `areas` (their boundaries).
pub(crate) fn distance_to_areas(areas: &[Vec<[f64; 2]>], p: [f64; 2]) -> f64 {
    areas
        .iter()
        .map(|poly| distance_to_ring(poly, p))
        .fold(f64::INFINITY, f64::min)
}

/// The distance from `p` to the boundary of the ring `poly`.
fn distance_to_ring(poly: &[[f64; 2]], p: [f64; 2]) -> f64 {
    (0..poly.len())
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let len2 = dx * dx + dy * dy;
            let t = if len2 > 0.0 {
                (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
        })
        .fold(f64::INFINITY, f64::min)
}

/// The GA's generation summary of a CMA-ES generation (values are LO, so negated).
fn generation(g: &CmaesGeneration) -> Generation {
    Generation {
        generation: g.generation,
        best_lo: (-g.best).max(0.0) as usize,
        mean_lo: -g.mean,
        evaluations: g.evaluations,
    }
}

/// How a resumable CMA-ES search of poses ended.
#[derive(Debug, Clone, PartialEq)]
pub enum PoseOutcome {
    /// It ran to its end: the result in the GA's terms (`chromosome` the nearest one, for
    /// reference; `memo_hits` 0; `runs` how each CMA-ES run ended).
    Done(GaResult),
    /// Stopped; the state resumes it, `best` is its best pose so far and its LO.
    Stopped(Box<CmaesState>, Pose, usize),
}

/// Places one sensor beside the fixed ones of `problem` with CMA-ES (see the module docs).
pub fn place_one(
    problem: &Problem<'_>,
    p: &PoseCmaes,
    seed: u64,
    start: Option<CmaesState>,
    mut progress: impl FnMut(&Generation, &Instant),
    checkpoint: impl FnMut(&CmaesState) -> bool,
) -> PoseOutcome {
    let started = Instant::now();
    let space = problem.space;
    let eval = problem.evaluator;
    let f = |xs: &[Vec<f64>]| -> Vec<f64> {
        xs.par_iter()
            .map_init(
                || Scratch::new(eval.space),
                |scratch, u| {
                    let pose = pose_of(space, u);
                    let lo = match penalty(space, &eval, &pose) {
                        Some(v) => v,
                        None => {
                            eval.score_with(problem.fixed, problem.beams, &pose, scratch)
                                .total as f64
                        }
                    };
                    -lo
                },
            )
            .collect()
    };
    let x0 = vec![0.5; space.sections.len()];
    let params = p.core(seed, p.evaluations, p.sigma0);
    match cmaes::minimize(
        &x0,
        &params,
        start,
        f,
        |g| progress(&generation(g), &started),
        checkpoint,
    ) {
        CmaesOutcome::Done(r) => {
            let pose = pose_of(space, &r.x);
            let result = GaResult {
                chromosome: space.encode(&pose),
                pose,
                lo: (-r.f).max(0.0) as usize,
                evaluations: r.evaluations,
                memo_hits: 0,
                history: r.history.iter().map(generation).collect(),
                runs: r.runs,
            };
            PoseOutcome::Done(result)
        }
        CmaesOutcome::Stopped(st) => {
            let pose = pose_of(space, &st.best_x);
            let lo = (-st.best_f).max(0.0) as usize;
            PoseOutcome::Stopped(st, pose, lo)
        }
    }
}

/// One searched sensor of a joint placement: its model, search space and starting pose.
pub struct JointSensor<'a> {
    /// Its beams.
    pub beams: &'a Beams,
    /// Its search space.
    pub space: &'a SearchSpace,
    /// Its pose in the sequential answer.
    pub pose: Pose,
}

/// The poses of the point `u` of a joint search: each sensor's coordinates in turn.
pub fn joint_poses(sensors: &[JointSensor<'_>], u: &[f64]) -> Vec<Pose> {
    let mut at = 0;
    sensors
        .iter()
        .map(|s| {
            let d = s.space.sections.len();
            let pose = pose_of(s.space, &u[at..at + d]);
            at += d;
            pose
        })
        .collect()
}

/// The outcome of the joint stage.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize, schemars::JsonSchema)]
pub struct Joint {
    /// The poses, in the order of the searched sensors.
    pub poses: Vec<Pose>,
    /// The LO of all sensors together at those poses.
    pub lo: usize,
    /// The LO of the sequential answer it started from.
    pub sequential_lo: usize,
    /// Poses walked (each candidate walks every searched sensor).
    pub evaluations: usize,
    /// Its generations.
    pub generations: usize,
}

/// How a resumable joint stage ended.
#[derive(Debug, Clone, PartialEq)]
pub enum JointOutcome {
    /// It ran to its end.
    Done(Joint),
    /// Stopped; the state resumes it.
    Stopped(Box<CmaesState>),
}

/// The joint stage (see the module docs): all `sensors` moved together beside the `fixed`
/// union; `sequential_lo` is the LO of the starting poses.
pub fn place_joint(
    eval: Evaluator<'_>,
    fixed: &Fixed,
    sensors: &[JointSensor<'_>],
    p: &PoseCmaes,
    start: Option<CmaesState>,
    mut progress: impl FnMut(&Generation, &Instant),
    checkpoint: impl FnMut(&CmaesState) -> bool,
) -> JointOutcome {
    let started = Instant::now();
    let k = sensors.len().max(1);
    let split = |u: &[f64]| joint_poses(sensors, u);
    let f = |xs: &[Vec<f64>]| -> Vec<f64> {
        xs.par_iter()
            .map_init(
                || Scratch::new(eval.space),
                |scratch, u| {
                    let poses = split(u);
                    let pen: f64 = sensors
                        .iter()
                        .zip(&poses)
                        .filter_map(|(s, pose)| penalty(s.space, &eval, pose))
                        .sum();
                    if pen < 0.0 {
                        return -pen;
                    }
                    let set: Vec<(&Beams, Pose)> = sensors
                        .iter()
                        .zip(&poses)
                        .map(|(s, q)| (s.beams, *q))
                        .collect();
                    -(eval.score_set_with(fixed, &set, scratch) as f64)
                },
            )
            .collect()
    };
    let x0: Vec<f64> = sensors
        .iter()
        .flat_map(|s| unit_of(s.space, &s.pose))
        .collect();
    let budget = p.joint_evaluations.unwrap_or(p.evaluations * k) / k;
    let params = CmaesParams {
        // The start is the sequential answer: a restart elsewhere would search from nothing,
        // so IPOP restarts at the best so far, with a population twice as large each time.
        restarts: Restarts::Ipop,
        restart_at_best: true,
        ..p.core(p.seed, budget.max(1), p.joint_sigma0)
    };
    // The sequential answer, scored first, is the start's value.
    let sequential = -f(std::slice::from_ref(&x0))[0];
    match cmaes::minimize(
        &x0,
        &params,
        start,
        f,
        |g| progress(&generation(g), &started),
        checkpoint,
    ) {
        CmaesOutcome::Done(r) => {
            let better = -r.f > sequential;
            let (poses, lo) = if better {
                (split(&r.x), -r.f)
            } else {
                (sensors.iter().map(|s| s.pose).collect(), sequential)
            };
            JointOutcome::Done(Joint {
                poses,
                lo: lo.max(0.0) as usize,
                sequential_lo: sequential.max(0.0) as usize,
                evaluations: (r.evaluations + 1) * k,
                generations: r.history.len(),
            })
        }
        CmaesOutcome::Stopped(st) => JointOutcome::Stopped(st),
    }
}
