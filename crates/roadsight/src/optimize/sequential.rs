//! Sequential placement (Kim et al. 2023): the fixed sensors (those with a `pose`, the reference
//! lidar first) stay where they are; the sensors with a `search` are added one at a time, in file
//! order, each placed by the GA (or by CMA-ES, [`Searcher::Cmaes`]) to maximise the LO of all
//! sensors placed so far together. Each added sensor has its own model, so mixed models are
//! fine.

use std::time::Instant;

use crate::grid::OccupancySpace;
use crate::objective::{Beams, Evaluator};
use crate::optimize::cmaes::CmaesState;
use crate::optimize::ga::{GaParams, GaResult, GaState, Generation, Outcome, Problem};
use crate::optimize::pose_cmaes::{self, PoseCmaes, PoseOutcome};
use crate::optimize::search::SearchSpace;
use crate::scenario::Scenario;
use crate::sensor::Pose;
use crate::{Error, Result};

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
/// the GA placing the next one.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Checkpoint {
    /// The GA runs of the searched sensors placed so far, in order.
    pub done: Vec<GaResult>,
    /// The state of the GA run in progress, after its last completed generation.
    pub current: Option<GaState>,
    /// The state of the CMA-ES run in progress.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cmaes: Option<CmaesState>,
    /// The state of the joint stage, once every searched sensor is placed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint: Option<CmaesState>,
}

/// What places each searched sensor.
#[derive(Debug, Clone, PartialEq)]
pub enum Searcher {
    /// Kim et al.'s GA.
    Ga(GaParams),
    /// CMA-ES.
    Cmaes(PoseCmaes),
}

impl Searcher {
    /// Its method name in files: `ga`, `cmaes`.
    pub fn name(&self) -> &'static str {
        match self {
            Searcher::Ga(_) => "ga",
            Searcher::Cmaes(_) => "cmaes",
        }
    }

    /// Its name in tables: `GA`, `CMA-ES`.
    pub fn label(&self) -> &'static str {
        match self {
            Searcher::Ga(_) => "GA",
            Searcher::Cmaes(_) => "CMA-ES",
        }
    }

    /// The base seed (the `k`-th searched sensor runs with `seed + k`).
    pub fn seed(&self) -> u64 {
        match self {
            Searcher::Ga(p) => p.seed,
            Searcher::Cmaes(p) => p.seed,
        }
    }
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
        /// progress at the best pose of its generations run (its `ga` is `None`, its `search`
        /// given).
        so_far: Vec<Placed>,
        /// The LO of `so_far` together, as the GA in progress scored it.
        lo: usize,
    },
}

/// Places a scenario's searched sensors beside its fixed ones. `progress(k, generation, start)`
/// is called after each generation of the `k`-th searched sensor (from 0). The `k`-th searched
/// sensor's GA runs with seed `params.seed + k`.
///
/// # Errors
/// [`Error::InvalidField`] for a malformed `search` table or a fixed pose outside the space,
/// and when there is no sensor to place.
pub fn place(
    scenario: &Scenario,
    evaluator: Evaluator<'_>,
    params: &GaParams,
    progress: impl FnMut(usize, &Generation, &Instant),
) -> Result<Vec<Placed>> {
    let searcher = Searcher::Ga(params.clone());
    match place_resumable(scenario, evaluator, &searcher, None, progress, |_| true)? {
        Placement::Done(p) => Ok(p),
        Placement::Stopped { .. } => unreachable!("a placement without stops stopped"),
    }
}

/// As [`place`], from a checkpoint when `resume` has one; after every generation `checkpoint`
/// receives where the placement stands and returns whether to go on. A placement resumed from a
/// checkpoint gives exactly the result of one that never stopped.
///
/// # Errors
/// As [`place`], and [`Error::InvalidField`] for a checkpoint that does not fit the scenario.
pub fn place_resumable(
    scenario: &Scenario,
    evaluator: Evaluator<'_>,
    searcher: &Searcher,
    resume: Option<Checkpoint>,
    mut progress: impl FnMut(usize, &Generation, &Instant),
    mut checkpoint: impl FnMut(&Checkpoint) -> bool,
) -> Result<Placement> {
    let space: &OccupancySpace = evaluator.space;
    let mut placed: Vec<Placed> = Vec::new();
    let mut beams: Vec<Beams> = Vec::new();
    for (i, s, pose) in scenario.fixed_sensors(space)? {
        placed.push(Placed {
            index: i,
            label: s.label.clone(),
            model: s.model.name.clone(),
            pose,
            ga: None,
            search: None,
        });
        beams.push(Beams::new(&s.model));
    }
    let dir = scenario.path.parent().unwrap_or(std::path::Path::new("."));
    let searched: Vec<(usize, &crate::scenario::ScenarioSensor, SearchSpace)> = scenario
        .sensors
        .iter()
        .enumerate()
        .filter(|(_, s)| s.pose.is_none())
        .map(|(i, s)| {
            let table = s.search.clone().unwrap_or_default();
            SearchSpace::from_table_in(
                &table,
                &format!("sensors[{i}].search"),
                dir,
                scenario.origin.as_ref(),
            )
            .map(|sp| (i, s, sp))
        })
        .collect::<Result<_>>()?;
    if searched.is_empty() {
        return Err(Error::field(
            "sensors",
            "no sensor has a `search` space: give one, e.g. search = { x = [-30.0, 30.0], y = [-10.0, 10.0], z = [3.0, 6.0] }",
        ));
    }
    let mut state = resume.unwrap_or(Checkpoint {
        done: Vec::new(),
        current: None,
        cmaes: None,
        joint: None,
    });
    if state.done.len() > searched.len()
        || (state.done.len() == searched.len()
            && (state.current.is_some() || state.cmaes.is_some()))
    {
        return Err(Error::field(
            "checkpoint",
            "it holds more searched sensors than the scenario: resume with the scenario it was made for",
        ));
    }
    for (k, (i, s, search)) in searched.into_iter().enumerate() {
        let model = Beams::new(&s.model);
        let result = if let Some(done) = state.done.get(k) {
            done.clone()
        } else {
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
                space: &search,
            };
            let seed = searcher.seed().wrapping_add(k as u64);
            let done_so_far = state.done.clone();
            // The best pose so far of the run in progress, when it stopped, and its LO.
            let stopped: std::result::Result<GaResult, (Checkpoint, Pose, usize)> = match searcher {
                Searcher::Ga(params) => {
                    let run_params = GaParams {
                        seed,
                        ..params.clone()
                    };
                    let start = state.current.take();
                    match problem.run_resumable(
                        &run_params,
                        start,
                        |g, t| progress(k, g, t),
                        |st| {
                            checkpoint(&Checkpoint {
                                done: done_so_far.clone(),
                                current: Some(st.clone()),
                                cmaes: None,
                                joint: None,
                            })
                        },
                    ) {
                        Outcome::Done(r) => Ok(r),
                        Outcome::Stopped(st) => {
                            let (pose, lo) = (search.decode(st.best), st.best_lo);
                            Err((
                                Checkpoint {
                                    done: done_so_far,
                                    current: Some(*st),
                                    cmaes: None,
                                    joint: None,
                                },
                                pose,
                                lo,
                            ))
                        }
                    }
                }
                Searcher::Cmaes(params) => {
                    let start = state.cmaes.take();
                    match pose_cmaes::place_one(
                        &problem,
                        params,
                        seed,
                        start,
                        |g, t| progress(k, g, t),
                        |st| {
                            checkpoint(&Checkpoint {
                                done: done_so_far.clone(),
                                current: None,
                                cmaes: Some(st.clone()),
                                joint: None,
                            })
                        },
                    ) {
                        PoseOutcome::Done(r) => Ok(r),
                        PoseOutcome::Stopped(st, pose, lo) => Err((
                            Checkpoint {
                                done: done_so_far,
                                current: None,
                                cmaes: Some(*st),
                                joint: None,
                            },
                            pose,
                            lo,
                        )),
                    }
                }
            };
            match stopped {
                Ok(r) => {
                    state.done.push(r.clone());
                    r
                }
                Err((checkpoint, pose, lo)) => {
                    placed.push(Placed {
                        index: i,
                        label: s.label.clone(),
                        model: s.model.name.clone(),
                        pose,
                        ga: None,
                        search: Some(search),
                    });
                    return Ok(Placement::Stopped {
                        checkpoint: Box::new(checkpoint),
                        so_far: placed,
                        lo,
                    });
                }
            }
        };
        placed.push(Placed {
            index: i,
            label: s.label.clone(),
            model: s.model.name.clone(),
            pose: result.pose,
            ga: Some(result),
            search: Some(search),
        });
        beams.push(model);
    }
    Ok(Placement::Done(placed))
}

/// The LO of the placed sensors together, each one alone and its gain.
pub fn evaluate(
    evaluator: Evaluator<'_>,
    scenario: &Scenario,
    placed: &[Placed],
) -> crate::objective::Evaluation {
    let beams: Vec<Beams> = placed
        .iter()
        .map(|p| Beams::new(&scenario.sensors[p.index].model))
        .collect();
    let set: Vec<(&Beams, Pose)> = beams.iter().zip(placed).map(|(b, p)| (b, p.pose)).collect();
    evaluator.evaluate(&set)
}
