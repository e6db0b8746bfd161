//! The pose solvers: one trait, [`PoseSolver`], for every method that places one searched
//! sensor beside fixed ones (the GA, CMA-ES, ...); [`super::registry`] maps a method
//! name to its solver. The [`sequential`](super::sequential)
//! driver runs any of them, sensor after sensor, and owns the checkpoint: one tagged
//! [`SolverState`] `{method, params, state}` for the run in progress, whatever the method.
//!
//! A solver is built once from the scenario's `[optimize]` table (its keys are checked when the
//! scenario is read) and the command line's [`Overrides`]; its `solve` runs one placement from
//! its start or from a state it handed back, calling `progress` after every step and
//! `checkpoint` with its state (returning `false` stops it).
//!
//! **Adding a method** is one file: a type implementing [`PoseSolver`], a `from_table`
//! reading its keys, and one line in [`super::registry::SOLVERS`]. `method = "NAME"` then works in a scenario,
//! as `--method NAME`, in `compare` (one row) and from Python.

use std::time::Instant;

use super::ga::{GaParams, GaResult, GaState, Generation, Outcome, Problem};
use super::pose_cmaes::{self, PoseCmaes, PoseOutcome};
use crate::sensor::Pose;
use crate::{Error, Result};

/// What the command line gives over a scenario's `[optimize]` (`--seed`, `--population`,
/// `--generations`, `--evaluations`); a solver takes those its method has.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Overrides {
    /// `--seed`.
    pub seed: Option<u64>,
    /// `--population`.
    pub population: Option<usize>,
    /// `--generations`.
    pub generations: Option<usize>,
    /// `--evaluations`.
    pub evaluations: Option<usize>,
}

impl Overrides {
    /// `--population`, refused under 2.
    ///
    /// # Errors
    /// [`Error::Input`] naming the flag.
    pub fn checked_population(&self) -> Result<Option<usize>> {
        self.population
            .map(|n| at_least("population", n, 2))
            .transpose()
    }

    /// `--evaluations`, refused at 0.
    ///
    /// # Errors
    /// [`Error::Input`] naming the flag.
    pub fn checked_evaluations(&self) -> Result<Option<usize>> {
        self.evaluations
            .map(|n| at_least("evaluations", n, 1))
            .transpose()
    }
}

/// How a solver's run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Solved {
    /// It ran to its end (in the GA's terms: the best pose, its LO, the history).
    Done(GaResult),
    /// `checkpoint` asked it to stop.
    Stopped {
        /// Resumes the run (the solver's own state, serialised).
        state: State,
        /// The best pose so far.
        pose: Pose,
        /// Its LO with the fixed sensors.
        lo: usize,
    },
}

/// The state of a solver's run in progress, as the checkpoint holds it.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SolverState {
    /// The method's name (`ga`, `cmaes`, ...: its registry name).
    pub method: String,
    /// Its parameters, as [`PoseSolver::params`] gives them.
    pub params: serde_json::Value,
    /// Its state, as its `solve` handed it to `checkpoint`.
    pub state: State,
}

/// A solver's state, serialised as JSON text: kept as the solver wrote it (a
/// `serde_json::Value` cannot hold the generators' 128-bit state).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
#[serde(transparent)]
pub struct State(Box<serde_json::value::RawValue>);

impl PartialEq for State {
    fn eq(&self, other: &State) -> bool {
        self.0.get() == other.0.get()
    }
}

/// A method that places one searched sensor beside fixed ones (see the module docs).
pub trait PoseSolver: Send + Sync {
    /// Its name in files and on the command line.
    fn name(&self) -> &'static str;
    /// Its name in tables (`GA`).
    fn label(&self) -> &'static str;
    /// Its name in a report's title (`Kim et al.'s GA`).
    fn title(&self) -> &'static str {
        self.label()
    }
    /// Its parameters in a sentence (`GA: population 100, 300 generations, ..., seed 1`), for
    /// searched sensors of `dims` components each (a default that depends on them is given as
    /// its value).
    fn describe(&self, dims: &[usize]) -> String;
    /// What its evaluations count: `walked` (poses whose beams were walked) or `scored` (poses
    /// drawn, infeasible ones too).
    fn counted(&self) -> &'static str {
        "scored"
    }
    /// The base seed (the `k`-th searched sensor runs with `seed + k`).
    fn seed(&self) -> u64;
    /// Its budget in steps (the GA's generations, the poses CMA-ES scores).
    fn budget(&self) -> usize;
    /// How far `g` is into [`budget`](Self::budget).
    fn step_of(&self, g: &Generation) -> usize;
    /// Its parameters, as results and checkpoints record them.
    fn params(&self) -> serde_json::Value;
    /// CMA-ES's parameters when the joint stage follows the sequential one.
    fn joint(&self) -> Option<&PoseCmaes> {
        None
    }
    /// Whether it searches the space continuously (CMA-ES, random search), not on the GA's
    /// chromosome of so many bits a component; results then give no bits or resolution.
    fn continuous(&self) -> bool {
        false
    }
    /// Places the sensor of `problem`, with `seed`, from `start` (a state it handed back) or
    /// afresh. A run resumed from a state gives exactly the result of one that never stopped.
    ///
    /// # Errors
    /// [`Error::InvalidField`] for a `start` that is not this solver's state.
    fn solve(
        &self,
        problem: &Problem<'_>,
        seed: u64,
        start: Option<State>,
        progress: &mut dyn FnMut(&Generation, &Instant),
        checkpoint: &mut dyn FnMut(State) -> bool,
    ) -> Result<Solved>;
}

/// `state` as a solver's own state type.
///
/// # Errors
/// [`Error::InvalidField`] naming the checkpoint when it is not.
pub fn state_of<T: serde::de::DeserializeOwned>(method: &str, state: State) -> Result<T> {
    serde_json::from_str(state.0.get()).map_err(|e| {
        Error::field(
            "checkpoint",
            format!(
                "its state is not a {method} state ({e}): resume with the method it was made with, or start afresh without --resume"
            ),
        )
    })
}

/// `value` serialised, for a checkpoint. (The solvers' states are numbers, lists and
/// generators, which always serialise; one that did not would be `null`, which no solver
/// resumes from, with the error of [`state_of`].)
pub fn to_state<T: serde::Serialize>(value: &T) -> State {
    State(
        serde_json::value::to_raw_value(value)
            .unwrap_or_else(|_| serde_json::value::RawValue::NULL.to_owned()),
    )
}

/// The error of a population under 2 or a budget of 0 given on the command line.
fn at_least(flag: &str, given: usize, min: usize) -> Result<usize> {
    if given < min {
        return Err(Error::Input(format!("--{flag} must be at least {min}")));
    }
    Ok(given)
}

impl GaParams {
    /// These parameters with the command line's overrides.
    ///
    /// # Errors
    /// [`Error::Input`] for a population under 2.
    pub fn with(mut self, o: &Overrides) -> Result<GaParams> {
        self.seed = o.seed.unwrap_or(self.seed);
        self.population = o.checked_population()?.unwrap_or(self.population);
        self.generations = o.generations.unwrap_or(self.generations);
        Ok(self)
    }
}

impl PoseSolver for GaParams {
    fn name(&self) -> &'static str {
        "ga"
    }
    fn label(&self) -> &'static str {
        "GA"
    }
    fn title(&self) -> &'static str {
        "Kim et al.'s GA"
    }
    fn describe(&self, _dims: &[usize]) -> String {
        format!(
            "GA: population {}, {} generations, crossover {}, mutation {}, seed {}",
            self.population, self.generations, self.crossover, self.mutation, self.seed
        )
    }
    fn counted(&self) -> &'static str {
        "walked"
    }
    fn seed(&self) -> u64 {
        self.seed
    }
    fn budget(&self) -> usize {
        self.generations
    }
    fn step_of(&self, g: &Generation) -> usize {
        g.generation
    }
    fn params(&self) -> serde_json::Value {
        serde_json::to_value(self).unwrap_or_default()
    }
    fn solve(
        &self,
        problem: &Problem<'_>,
        seed: u64,
        start: Option<State>,
        progress: &mut dyn FnMut(&Generation, &Instant),
        checkpoint: &mut dyn FnMut(State) -> bool,
    ) -> Result<Solved> {
        let start: Option<GaState> = start.map(|s| state_of("ga", s)).transpose()?;
        let params = GaParams {
            seed,
            ..self.clone()
        };
        Ok(
            match problem.run_resumable(&params, start, progress, |st| checkpoint(to_state(st))) {
                Outcome::Done(r) => Solved::Done(r),
                Outcome::Stopped(st) => Solved::Stopped {
                    pose: problem.space.decode(st.best),
                    lo: st.best_lo,
                    state: to_state(&st),
                },
            },
        )
    }
}

impl PoseCmaes {
    /// These parameters with the command line's overrides.
    ///
    /// # Errors
    /// [`Error::Input`] for a population under 2 or a budget of 0.
    pub fn with(mut self, o: &Overrides) -> Result<PoseCmaes> {
        self.seed = o.seed.unwrap_or(self.seed);
        self.population = o.checked_population()?.or(self.population);
        self.evaluations = o.checked_evaluations()?.unwrap_or(self.evaluations);
        Ok(self)
    }
}

impl PoseSolver for PoseCmaes {
    fn name(&self) -> &'static str {
        "cmaes"
    }
    fn label(&self) -> &'static str {
        "CMA-ES"
    }
    fn describe(&self, dims: &[usize]) -> String {
        let population = match self.population {
            Some(n) => n.to_string(),
            None => {
                // pycma's default, 4 + floor(3 ln n), of each sensor's n components.
                let mut each: Vec<usize> = dims
                    .iter()
                    .map(|&n| crate::optimize::cmaes::default_population(n))
                    .collect();
                each.dedup();
                let values: Vec<String> = each.iter().map(usize::to_string).collect();
                format!("{} (4 + floor(3 ln n), n components)", values.join(", "))
            }
        };
        format!(
            "CMA-ES: population {}, sigma0 {}, restarts {}, {} evaluations a sensor, seed {}",
            population,
            self.sigma0,
            self.restarts.name(),
            self.evaluations,
            self.seed
        )
    }
    fn seed(&self) -> u64 {
        self.seed
    }
    fn budget(&self) -> usize {
        self.evaluations
    }
    fn step_of(&self, g: &Generation) -> usize {
        g.evaluations
    }
    fn params(&self) -> serde_json::Value {
        serde_json::to_value(self).unwrap_or_default()
    }
    fn joint(&self) -> Option<&PoseCmaes> {
        self.joint.then_some(self)
    }
    fn continuous(&self) -> bool {
        true
    }
    fn solve(
        &self,
        problem: &Problem<'_>,
        seed: u64,
        start: Option<State>,
        progress: &mut dyn FnMut(&Generation, &Instant),
        checkpoint: &mut dyn FnMut(State) -> bool,
    ) -> Result<Solved> {
        let start = start.map(|s| state_of("cmaes", s)).transpose()?;
        Ok(
            match pose_cmaes::place_one(problem, self, seed, start, progress, |st| {
                checkpoint(to_state(st))
            }) {
                PoseOutcome::Done(r) => Solved::Done(r),
                PoseOutcome::Stopped(st, pose, lo) => Solved::Stopped {
                    state: to_state(&st),
                    pose,
                    lo,
                },
            },
        )
    }
}
