//! `method = "random"`: uniform random search, the floor every placement method is measured
//! against (Kim et al. checked their GA against it). Each searched sensor's poses are drawn
//! uniformly from its search box (each searched component uniform between its bounds, the
//! `fixed` values kept), scored with the fixed sensors and those already placed, and the best
//! is kept.
//!
//! **The budget** `evaluations` (CMA-ES's key, 3000 by default) counts the poses drawn per
//! searched sensor; a pose outside every mount area or outside the occupancy space scores 0
//! and is not walked, as CMA-ES counts its infeasible poses. Poses are drawn in steps of
//! [`BATCH`] (one progress line and one checkpoint each), all of a step drawn from the seeded
//! generator before any is scored, so the answer is the same for any thread count; a tie keeps
//! the first pose drawn. The `k`-th searched sensor runs with seed `seed + k`.

use std::time::Instant;

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use rayon::prelude::*;

use super::ga::{GaResult, Generation, Problem};
use super::pose_cmaes::pose_of;
use super::solver::{Overrides, PoseSolver, Solved, State, state_of, to_state};
use crate::Result;
use crate::objective::Scratch;

/// Poses drawn per step.
pub const BATCH: usize = 64;

/// The keys of `method = "random"`: `evaluations` and `seed` of `[optimize]`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct RandomSearch {
    /// `evaluations`: poses drawn per searched sensor.
    pub evaluations: usize,
    /// `seed`.
    pub seed: u64,
}

/// Where a random search stands after a step.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RandomState {
    /// The generator after the last step.
    pub rng: Pcg64,
    /// Poses drawn so far.
    pub drawn: usize,
    /// The best point so far (one coordinate in `[0, 1)` per searched component).
    pub best: Vec<f64>,
    /// Its LO.
    pub best_lo: usize,
    /// One summary per step.
    pub history: Vec<Generation>,
}

impl RandomSearch {
    /// Reads `evaluations` and `seed` of `[optimize]` over the defaults (CMA-ES's).
    ///
    /// # Errors
    /// [`crate::Error::InvalidField`] naming the key for a value of the wrong type or range.
    pub fn from_table(t: Option<&toml::Table>) -> Result<RandomSearch> {
        let c = super::pose_cmaes::PoseCmaes::from_table(t)?;
        Ok(RandomSearch {
            evaluations: c.evaluations,
            seed: c.seed,
        })
    }

    /// These parameters with the command line's `--seed` and `--evaluations`.
    ///
    /// # Errors
    /// [`crate::Error::Input`] for a budget of 0.
    pub fn with(mut self, o: &Overrides) -> Result<RandomSearch> {
        self.seed = o.seed.unwrap_or(self.seed);
        self.evaluations = o.checked_evaluations()?.unwrap_or(self.evaluations);
        Ok(self)
    }
}

impl PoseSolver for RandomSearch {
    fn name(&self) -> &'static str {
        "random"
    }
    fn label(&self) -> &'static str {
        "random"
    }
    fn title(&self) -> &'static str {
        "uniform random search"
    }
    fn continuous(&self) -> bool {
        true
    }
    fn describe(&self, _dims: &[usize]) -> String {
        format!(
            "random: {} poses drawn a sensor, seed {}",
            self.evaluations, self.seed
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
    fn solve(
        &self,
        problem: &Problem<'_>,
        seed: u64,
        start: Option<State>,
        progress: &mut dyn FnMut(&Generation, &Instant),
        checkpoint: &mut dyn FnMut(State) -> bool,
    ) -> Result<Solved> {
        let started = Instant::now();
        let space = problem.space;
        let eval = problem.evaluator;
        let n = space.sections.len();
        let mut st: RandomState = match start {
            Some(s) => state_of("random", s)?,
            None => RandomState {
                rng: Pcg64::seed_from_u64(seed),
                drawn: 0,
                best: vec![0.5; n],
                best_lo: 0,
                history: Vec::new(),
            },
        };
        while st.drawn < self.evaluations {
            let k = BATCH.min(self.evaluations - st.drawn);
            let us: Vec<Vec<f64>> = (0..k)
                .map(|_| (0..n).map(|_| st.rng.random::<f64>()).collect())
                .collect();
            let scores: Vec<usize> = us
                .par_iter()
                .map_init(
                    || Scratch::new(eval.space),
                    |scratch, u| {
                        let pose = pose_of(space, u);
                        if !space.feasible(&pose) || !eval.space.contains(pose.position()) {
                            return 0;
                        }
                        eval.score_with(problem.fixed, problem.beams, &pose, scratch)
                            .total
                    },
                )
                .collect();
            for (u, &lo) in us.iter().zip(&scores) {
                if lo > st.best_lo {
                    st.best_lo = lo;
                    st.best.clone_from(u);
                }
            }
            st.drawn += k;
            let g = Generation {
                generation: st.history.len(),
                best_lo: st.best_lo,
                mean_lo: scores.iter().sum::<usize>() as f64 / k as f64,
                evaluations: st.drawn,
            };
            st.history.push(g);
            progress(&g, &started);
            if st.drawn < self.evaluations && !checkpoint(to_state(&st)) {
                return Ok(Solved::Stopped {
                    pose: pose_of(space, &st.best),
                    lo: st.best_lo,
                    state: to_state(&st),
                });
            }
        }
        let pose = pose_of(space, &st.best);
        Ok(Solved::Done(GaResult {
            chromosome: space.encode(&pose),
            pose,
            lo: st.best_lo,
            evaluations: st.drawn,
            memo_hits: 0,
            history: st.history,
            runs: Vec::new(),
        }))
    }
}
