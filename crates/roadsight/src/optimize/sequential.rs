//! Sequential placement (Kim et al. 2023): the fixed sensors (those with a `pose`, the reference
//! lidar first) stay where they are; the sensors with a `search` are added one at a time, in file
//! order, each placed by a [`PoseSolver`] (the GA, CMA-ES, ...) to maximise the LO of
//! all sensors placed so far together. Each added sensor has its own model, so mixed models are
//! fine.

use std::time::Instant;

use crate::objective::{Beams, Evaluator};
use crate::optimize::cmaes::CmaesState;
use crate::optimize::ga::{GaParams, GaResult, Generation, Problem};
use crate::optimize::pose_cmaes::{
    Joint, JointOutcome, JointSensor, PoseCmaes, joint_poses, place_joint,
};
use crate::optimize::search::SearchSpace;
use crate::optimize::solver::{PoseSolver, Solved, SolverState, State};
use crate::sensor::{Pose, SensorModel};
use crate::{Error, Result};

/// The sensors of a sequential placement, as a scenario gives them, validated once
/// (`Scenario::sequential_sensors` builds them from the file).
#[derive(Debug, Clone)]
pub struct Sensors<'a> {
    /// The fixed sensors (with a `pose`), in file order, the reference lidar first.
    pub fixed: Vec<Slot<'a, Pose>>,
    /// The searched sensors (with a `search`), in file order, each with its search space.
    pub searched: Vec<Slot<'a, SearchSpace>>,
}

/// One sensor of [`Sensors`]: where it is in the file, what it is, and where it goes (`at`: its
/// pose, or the space it is searched in).
#[derive(Debug, Clone)]
pub struct Slot<'a, T> {
    /// The index of its `[[sensors]]` entry.
    pub index: usize,
    /// Its label.
    pub label: &'a str,
    /// Its model.
    pub model: &'a SensorModel,
    /// Its pose, or its search space.
    pub at: T,
}

impl Sensors<'_> {
    /// The model of the `[[sensors]]` entry `index`, fixed or searched.
    pub fn model(&self, index: usize) -> Option<&SensorModel> {
        let fixed = self
            .fixed
            .iter()
            .find(|f| f.index == index)
            .map(|f| f.model);
        fixed.or_else(|| {
            self.searched
                .iter()
                .find(|f| f.index == index)
                .map(|f| f.model)
        })
    }
}

/// One sensor of a placement.
#[derive(Debug, Clone)]
pub struct Placed {
    /// The index of its `[[sensors]]` entry.
    pub index: usize,
    /// Its label.
    pub label: String,
    /// Its model's name.
    pub model: String,
    /// Its pose (fixed, or found by the GA).
    pub pose: Pose,
    /// The GA run that placed it; `None` for a fixed sensor.
    pub ga: Option<GaResult>,
    /// The search space it was placed in; `None` for a fixed sensor.
    pub search: Option<SearchSpace>,
}

/// Where a sequential placement stands: the searched sensors already placed, and the state of
/// the solver placing the next one.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Checkpoint {
    /// The runs of the searched sensors placed so far, in order.
    pub done: Vec<GaResult>,
    /// The solver's run in progress, after its last completed step.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub current: Option<SolverState>,
    /// The state of the joint stage, once every searched sensor is placed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint: Option<CmaesState>,
    /// The joint stage's generations so far (for history.csv and the convergence plot).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub joint_history: Vec<Generation>,
}

/// How a resumable placement ended.
#[derive(Debug, Clone)]
pub enum Placement {
    /// Every searched sensor is placed.
    Done(Vec<Placed>),
    /// The checkpoint callback asked to stop; the checkpoint resumes it.
    Stopped {
        /// Resumes the placement.
        checkpoint: Box<Checkpoint>,
        /// The best answer so far: the fixed sensors, those placed, and last the one in
        /// progress at the best pose of its steps run (its `ga` is `None`, its `search`
        /// given).
        so_far: Vec<Placed>,
        /// The LO of `so_far` together, as the solver in progress scored it.
        lo: usize,
    },
}

/// Places a scenario's searched sensors beside its fixed ones with the GA. `progress(k,
/// generation, start)` is called after each generation of the `k`-th searched sensor (from 0).
/// The `k`-th searched sensor's GA runs with seed `params.seed + k`.
///
/// # Errors
/// [`Error::InvalidField`] when there is no sensor to place.
pub fn place(
    sensors: &Sensors<'_>,
    evaluator: Evaluator<'_>,
    params: &GaParams,
    progress: impl FnMut(usize, &Generation, &Instant),
) -> Result<Vec<Placed>> {
    match place_resumable(sensors, evaluator, params, None, progress, |_| true)? {
        Placement::Done(p) => Ok(p),
        Placement::Stopped { .. } => unreachable!("a placement without stops stopped"),
    }
}

/// One lidar of `model` placed alone by the GA over the search space of the first searched
/// sensor of `sensors`, beside none: Kim et al.'s single VLS-128 (S1), placed by the same GA
/// and budget as the Pandar40Ps so that the comparison is like with like.
///
/// # Errors
/// [`Error::Input`] when `sensors` searches none; as [`place`].
pub fn place_alone(
    sensors: &Sensors<'_>,
    model: &SensorModel,
    label: &str,
    evaluator: Evaluator<'_>,
    params: &GaParams,
) -> Result<Placed> {
    let first = sensors.searched.first().ok_or_else(|| {
        Error::Input(format!(
            "placing one {} alone needs a sensor with a `search` space to take it from",
            model.name
        ))
    })?;
    let alone = Sensors {
        fixed: Vec::new(),
        searched: vec![Slot {
            index: first.index,
            label,
            model,
            at: first.at.clone(),
        }],
    };
    place(&alone, evaluator, params, |_, _, _| {})?
        .pop()
        .ok_or_else(|| Error::Input(format!("the GA placed no {}", model.name)))
}

/// As [`place`], with any solver, from a checkpoint when `resume` has one; after every step
/// `checkpoint` receives where the placement stands and returns whether to go on. A placement
/// resumed from a checkpoint gives exactly the result of one that never stopped.
///
/// # Errors
/// As [`place`], and [`Error::InvalidField`] for a checkpoint that does not fit the scenario or
/// the solver.
pub fn place_resumable(
    sensors: &Sensors<'_>,
    evaluator: Evaluator<'_>,
    solver: &dyn PoseSolver,
    resume: Option<Checkpoint>,
    mut progress: impl FnMut(usize, &Generation, &Instant),
    mut checkpoint: impl FnMut(&Checkpoint) -> bool,
) -> Result<Placement> {
    let mut placed: Vec<Placed> = sensors
        .fixed
        .iter()
        .map(|f| Placed {
            index: f.index,
            label: f.label.to_string(),
            model: f.model.name.clone(),
            pose: f.at,
            ga: None,
            search: None,
        })
        .collect();
    let mut beams: Vec<Beams> = sensors.fixed.iter().map(|f| Beams::new(f.model)).collect();
    let searched = &sensors.searched;
    if searched.is_empty() {
        return Err(Error::field(
            "sensors",
            "no sensor has a `search` space: give one, e.g. search = { x = [-30.0, 30.0], y = [-10.0, 10.0], z = [3.0, 6.0] }",
        ));
    }
    let mut state = resume.unwrap_or(Checkpoint {
        done: Vec::new(),
        current: None,
        joint: None,
        joint_history: Vec::new(),
    });
    if state.done.len() > searched.len()
        || (state.done.len() == searched.len() && state.current.is_some())
    {
        return Err(Error::field(
            "checkpoint",
            "it holds more searched sensors than the scenario: resume with the scenario it was made for",
        ));
    }
    if let Some(c) = &state.current
        && c.method != solver.name()
    {
        return Err(Error::field(
            "checkpoint",
            format!(
                "it is a run of method {}, not {}: resume with --method {}, or start afresh without --resume",
                c.method,
                solver.name(),
                c.method
            ),
        ));
    }
    let params = solver.params();
    for (k, slot) in searched.iter().enumerate() {
        let model = Beams::new(slot.model);
        let result = match state.done.get(k) {
            Some(done) => done.clone(),
            None => {
                let set: Vec<(&Beams, Pose)> = beams
                    .iter()
                    .zip(&placed)
                    .map(|(b, p)| (b, p.pose))
                    .collect();
                let fixed = evaluator.union_of(&set);
                let problem = Problem {
                    evaluator,
                    fixed: &fixed,
                    beams: &model,
                    space: &slot.at,
                };
                let seed = solver.seed().wrapping_add(k as u64);
                let start = state.current.take().map(|c| c.state);
                let done = &state.done;
                let wrap = |s: State| Checkpoint {
                    done: done.clone(),
                    current: Some(SolverState {
                        method: solver.name().to_string(),
                        params: params.clone(),
                        state: s,
                    }),
                    joint: None,
                    joint_history: Vec::new(),
                };
                let solved = solver.solve(
                    &problem,
                    seed,
                    start,
                    &mut |g, t| progress(k, g, t),
                    &mut |s| checkpoint(&wrap(s)),
                )?;
                match solved {
                    Solved::Done(r) => r,
                    Solved::Stopped { state: s, pose, lo } => {
                        let checkpoint = Box::new(wrap(s));
                        placed.push(Placed {
                            index: slot.index,
                            label: slot.label.to_string(),
                            model: slot.model.name.clone(),
                            pose,
                            ga: None,
                            search: Some(slot.at.clone()),
                        });
                        return Ok(Placement::Stopped {
                            checkpoint,
                            so_far: placed,
                            lo,
                        });
                    }
                }
            }
        };
        // A search that met no feasible pose (every one outside the mount areas or the space)
        // ends on its least bad infeasible one: refuse it rather than place it there.
        if !(slot.at.feasible(&result.pose) && evaluator.space.contains(result.pose.position())) {
            return Err(Error::field(
                format!("sensors[{}].search", slot.index),
                format!(
                    "sensor \"{}\": no pose of its {} evaluations lay inside its mount areas and the space; widen the mount areas (or the search bounds), or raise the budget",
                    slot.label, result.evaluations
                ),
            ));
        }
        if state.done.len() == k {
            state.done.push(result.clone());
        }
        placed.push(Placed {
            index: slot.index,
            label: slot.label.to_string(),
            model: slot.model.name.clone(),
            pose: result.pose,
            ga: Some(result),
            search: Some(slot.at.clone()),
        });
        beams.push(model);
    }
    Ok(Placement::Done(placed))
}

/// The LO of the placed sensors together, each one alone and its gain.
pub fn evaluate(
    evaluator: Evaluator<'_>,
    sensors: &Sensors<'_>,
    placed: &[Placed],
) -> crate::objective::Evaluation {
    let beams: Vec<Beams> = placed
        .iter()
        .filter_map(|p| sensors.model(p.index).map(Beams::new))
        .collect();
    let set: Vec<(&Beams, Pose)> = beams.iter().zip(placed).map(|(b, p)| (b, p.pose)).collect();
    evaluator.evaluate(&set)
}

/// The joint stage after a sequential placement `placed` of `sensors` (see
/// [`crate::optimize::pose_cmaes`]): CMA-ES `p` moves every searched sensor together from its
/// sequential pose, beside the fixed ones, from `start` when it resumes. Its result, or,
/// stopped (`checkpoint` returned false), its state and its best poses so far.
///
/// # Errors
/// [`Error::Input`] when `placed` names an entry that `sensors` does not hold.
#[allow(clippy::type_complexity)]
pub fn joint(
    sensors: &Sensors<'_>,
    eval: Evaluator<'_>,
    placed: &[Placed],
    p: &PoseCmaes,
    start: Option<CmaesState>,
    progress: impl FnMut(&Generation, &Instant),
    checkpoint: impl FnMut(&CmaesState) -> bool,
) -> Result<std::result::Result<Joint, (Box<CmaesState>, Vec<Pose>)>> {
    let beams = |s: &Placed| -> Result<Beams> {
        sensors
            .model(s.index)
            .map(Beams::new)
            .ok_or_else(|| Error::Input(format!("the joint stage: no sensor entry {}", s.index)))
    };
    let fixed_set: Vec<(Beams, Pose)> = placed
        .iter()
        .filter(|s| s.search.is_none())
        .map(|s| Ok((beams(s)?, s.pose)))
        .collect::<Result<_>>()?;
    let fixed_refs: Vec<(&Beams, Pose)> = fixed_set.iter().map(|(b, q)| (b, *q)).collect();
    let fixed = eval.union_of(&fixed_refs);
    let searched: Vec<(Beams, &SearchSpace, Pose)> = placed
        .iter()
        .filter_map(|s| s.search.as_ref().map(|space| (s, space)))
        .map(|(s, space)| Ok((beams(s)?, space, s.pose)))
        .collect::<Result<_>>()?;
    let joint_sensors: Vec<JointSensor<'_>> = searched
        .iter()
        .map(|(beams, space, pose)| JointSensor {
            beams,
            space,
            pose: *pose,
        })
        .collect();
    Ok(
        match place_joint(eval, &fixed, &joint_sensors, p, start, progress, checkpoint) {
            JointOutcome::Done(j) => Ok(j),
            JointOutcome::Stopped(st) => {
                let poses = joint_poses(&joint_sensors, &st.best_x);
                Err((st, poses))
            }
        },
    )
}
