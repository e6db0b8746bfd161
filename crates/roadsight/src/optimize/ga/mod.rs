//! The genetic algorithm of Kim et al. 2023 for placing one lidar beside fixed ones.
//!
//! A chromosome is a binary string of sections, one per searched pose component (see
//! [`SearchSpace`]); its fitness is the LO of all sensors together (the fixed ones and the
//! decoded pose). Each generation:
//!
//! 1. **selection** by remainder stochastic sampling on fitness
//!    ([`operators::remainder_stochastic_sampling`]);
//! 2. **crossover**: the pool is shuffled into pairs, each pair crosses with probability
//!    `crossover` at a random section boundary;
//! 3. **mutation**: each chromosome, with probability `mutation`, flips one random bit in each
//!    section;
//! 4. the new population is scored; **the best is never lost** (the best so far replaces the
//!    worst when the new population lacks it);
//! 5. **2-opt** on the best chromosome. The paper: it "examines all feasible combinations and
//!    swaps them". `two_opt = "exhaustive"` (the default) reads that as a local search to its
//!    end: every chromosome that differs from the best in exactly two bits of two different
//!    sections ([`operators::two_opt_all`]; 568 for the default 10, 10, 6, 6, 6 bits) whose
//!    pose is feasible is scored, the best of them replaces the best when it is better, and
//!    this repeats from the new best until no neighbour improves (a local optimum of the
//!    neighbourhood). Every pose walked counts in `evaluations`; a memoised one is free, so a
//!    generation whose best did not change costs no walk. `two_opt = "sampled"` is the earlier
//!    reading: `two_opt_samples` neighbours drawn at random, once per generation; `"off"`
//!    skips the step. The improved best replaces the population's worst.
//!
//! The run stops after `generations`, or after `stall_generations` without improvement when
//! that is set. The initial population is random bits. Every random choice comes from one
//! `Pcg64` seeded with `seed`, in the order above, so a seed gives the same result for any
//! thread count (poses are scored in parallel, but a score does not depend on the order).
//! Scores are memoised per chromosome: `evaluations` counts the poses actually walked (2-opt
//! included), `memo_hits` the scores reused.

pub mod operators;

use std::collections::HashMap;
use std::time::Instant;

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use rayon::prelude::*;

use crate::objective::{Beams, Evaluator, Fixed, Scratch};
use crate::optimize::search::SearchSpace;
use crate::sensor::Pose;
use crate::{Error, Result};

/// The GA's parameters; the defaults are the paper's.
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct GaParams {
    /// Chromosomes per generation (paper: 100).
    pub population: usize,
    /// Generations (paper: 300).
    pub generations: usize,
    /// Probability that a pair crosses (paper: 0.3).
    pub crossover: f64,
    /// Probability that a chromosome mutates (paper: 0.1).
    pub mutation: f64,
    /// How 2-opt improves the best each generation (paper: every neighbour, to a local
    /// optimum).
    pub two_opt: TwoOpt,
    /// Neighbours of the best scored each generation by `TwoOpt::Sampled`.
    pub two_opt_samples: usize,
    /// Stop after this many generations without improvement (none by default).
    pub stall_generations: Option<usize>,
    /// The 2-opt's walks counted in a budget: once the run has walked this many poses, the
    /// 2-opt stops descending (the generations go on). None (the paper's, and the default):
    /// no cap. `compare` sets it to the GA's nominal budget, population x generations, so that
    /// small flags give a small run; at the paper's budget the descent walks less than that.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_walks: Option<usize>,
    /// The seed.
    pub seed: u64,
}

impl Default for GaParams {
    fn default() -> Self {
        GaParams {
            population: 100,
            generations: 300,
            crossover: 0.3,
            mutation: 0.1,
            two_opt: TwoOpt::Exhaustive,
            two_opt_samples: 20,
            stall_generations: None,
            max_walks: None,
            seed: 1,
        }
    }
}

/// The GA's 2-opt step (see the module docs).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum TwoOpt {
    /// Every feasible neighbour of the best, repeated until none improves (the paper).
    Exhaustive,
    /// `two_opt_samples` random neighbours once per generation.
    Sampled,
    /// No 2-opt.
    Off,
}

impl GaParams {
    /// Reads the `[optimize]` table of a scenario over the defaults (`method` and other keys
    /// of other methods are left to the caller).
    ///
    /// # Errors
    /// [`Error::InvalidField`] naming `optimize.KEY` for a value of the wrong type or range.
    pub fn from_table(t: Option<&toml::Table>) -> Result<GaParams> {
        let mut p = GaParams::default();
        let Some(t) = t else { return Ok(p) };
        let int = |k: &str, min: i64| -> Result<Option<usize>> {
            match t.get(k) {
                None => Ok(None),
                Some(v) => v
                    .as_integer()
                    .filter(|&i| i >= min)
                    .map(|i| Some(i as usize))
                    .ok_or_else(|| {
                        Error::field(
                            format!("optimize.{k}"),
                            format!("must be an integer of at least {min}"),
                        )
                    }),
            }
        };
        let prob = |k: &str| -> Result<Option<f64>> {
            match t.get(k) {
                None => Ok(None),
                Some(v) => v
                    .as_float()
                    .or_else(|| v.as_integer().map(|i| i as f64))
                    .filter(|f| (0.0..=1.0).contains(f))
                    .map(Some)
                    .ok_or_else(|| {
                        Error::field(format!("optimize.{k}"), "must be a probability from 0 to 1")
                    }),
            }
        };
        if let Some(v) = int("population", 2)? {
            p.population = v;
        }
        if let Some(v) = int("generations", 0)? {
            p.generations = v;
        }
        if let Some(v) = prob("crossover")? {
            p.crossover = v;
        }
        if let Some(v) = prob("mutation")? {
            p.mutation = v;
        }
        if let Some(v) = t.get("two_opt") {
            p.two_opt = match v.as_str() {
                Some("exhaustive") => TwoOpt::Exhaustive,
                Some("sampled") => TwoOpt::Sampled,
                Some("off") => TwoOpt::Off,
                _ => {
                    return Err(Error::field(
                        "optimize.two_opt",
                        "must be \"exhaustive\" (the paper's), \"sampled\" or \"off\"",
                    ));
                }
            };
        }
        if let Some(v) = int("two_opt_samples", 0)? {
            p.two_opt_samples = v;
        }
        p.stall_generations = int("stall_generations", 1)?;
        if let Some(v) = int("seed", 0)? {
            p.seed = v as u64;
        }
        Ok(p)
    }
}

/// One generation's summary.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Generation {
    /// The generation (0 is the initial population).
    pub generation: usize,
    /// The best LO so far.
    pub best_lo: usize,
    /// The mean LO of the population.
    pub mean_lo: f64,
    /// Poses walked so far.
    pub evaluations: usize,
}

/// The outcome of a GA run.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GaResult {
    /// The best chromosome.
    pub chromosome: u64,
    /// Its pose.
    pub pose: Pose,
    /// Its LO together with the fixed sensors.
    pub lo: usize,
    /// Poses walked (2-opt included).
    pub evaluations: usize,
    /// Scores reused from the memo.
    pub memo_hits: usize,
    /// One entry per generation, the initial population first.
    pub history: Vec<Generation>,
    /// How each CMA-ES run ended, when CMA-ES placed the sensor (empty for the GA).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub runs: Vec<crate::optimize::cmaes::RunEnd>,
}

/// Everything a GA run needs to go on after a generation: saved in checkpoints, so that a
/// resumed run gives exactly the result of an uninterrupted one.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GaState {
    /// The last completed generation.
    pub generation: usize,
    /// The random generator, as it stands after that generation.
    pub rng: Pcg64,
    /// The population and its fitness.
    pub pop: Vec<u64>,
    /// The fitness of `pop`.
    pub fit: Vec<usize>,
    /// The best chromosome so far and its LO.
    pub best: u64,
    /// Its LO.
    pub best_lo: usize,
    /// Generations without improvement.
    pub stall: usize,
    /// The summaries so far.
    pub history: Vec<Generation>,
    /// Every score so far, sorted by chromosome.
    pub memo: Vec<(u64, usize)>,
    /// Poses walked so far.
    pub evaluations: usize,
    /// Scores reused so far.
    pub memo_hits: usize,
}

/// How a resumable run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// It ran to its end.
    Done(GaResult),
    /// The checkpoint callback asked it to stop; the state resumes it.
    Stopped(Box<GaState>),
}

/// What the GA needs to score a pose: the evaluator, the fixed sensors' union and the model.
pub struct Problem<'a> {
    /// Walks the beams.
    pub evaluator: Evaluator<'a>,
    /// The union of the fixed sensors' voxel sets.
    pub fixed: &'a Fixed,
    /// The model of the sensor being placed.
    pub beams: &'a Beams,
    /// Its search space.
    pub space: &'a SearchSpace,
}

struct Memo {
    scores: HashMap<u64, usize>,
    evaluations: usize,
    hits: usize,
}

impl Problem<'_> {
    fn score(&self, chromosomes: &[u64], memo: &mut Memo) -> Vec<usize> {
        let mut todo: Vec<u64> = Vec::new();
        for c in chromosomes {
            if memo.scores.contains_key(c) || todo.contains(c) {
                memo.hits += 1;
            } else {
                todo.push(*c);
            }
        }
        let occupancy = self.evaluator.space;
        let scores: Vec<usize> = todo
            .par_iter()
            .map_init(
                || Scratch::new(occupancy),
                |scratch, c| {
                    let pose = self.space.decode(*c);
                    if !self.space.feasible(&pose) || !occupancy.contains(pose.position()) {
                        return 0;
                    }
                    self.evaluator
                        .score_with(self.fixed, self.beams, &pose, scratch)
                        .total
                },
            )
            .collect();
        memo.evaluations += todo.len();
        for (c, s) in todo.into_iter().zip(scores) {
            memo.scores.insert(c, s);
        }
        chromosomes.iter().map(|c| memo.scores[c]).collect()
    }

    /// Whether chromosome `c` decodes to a pose that is walked (feasible and inside the space).
    fn feasible(&self, c: u64) -> bool {
        let pose = self.space.decode(c);
        self.space.feasible(&pose) && self.evaluator.space.contains(pose.position())
    }

    /// The 2-opt step on `best` (see the module docs); whether it improved it.
    fn two_opt(
        &self,
        params: &GaParams,
        best: &mut u64,
        best_lo: &mut usize,
        memo: &mut Memo,
        rng: &mut Pcg64,
    ) -> bool {
        let mut improved = false;
        match params.two_opt {
            TwoOpt::Off => {}
            TwoOpt::Sampled => {
                if params.two_opt_samples > 0 {
                    let neighbours = operators::two_opt_neighbours(
                        *best,
                        self.space,
                        params.two_opt_samples,
                        rng,
                    );
                    let scores = self.score(&neighbours, memo);
                    let (n, n_lo) = best_of(&neighbours, &scores);
                    if n_lo > *best_lo {
                        (*best, *best_lo) = (n, n_lo);
                        improved = true;
                    }
                }
            }
            TwoOpt::Exhaustive => {
                let cap = params.max_walks.unwrap_or(usize::MAX);
                let walked = std::cell::Cell::new(memo.evaluations);
                let (n, n_lo) = operators::two_opt_descent(
                    *best,
                    *best_lo,
                    self.space,
                    |c| self.feasible(c),
                    |cs| {
                        let s = self.score(cs, memo);
                        walked.set(memo.evaluations);
                        s
                    },
                    || walked.get() < cap,
                );
                improved = n_lo > *best_lo;
                (*best, *best_lo) = (n, n_lo);
            }
        }
        improved
    }

    /// Runs the GA, calling `progress` after every generation.
    pub fn run(&self, params: &GaParams, progress: impl FnMut(&Generation, &Instant)) -> GaResult {
        match self.run_resumable(params, None, progress, |_| true) {
            Outcome::Done(r) => r,
            // The callback never stops the run.
            Outcome::Stopped(_) => unreachable!("a run without stops stopped"),
        }
    }

    /// Runs the GA from `start` (or from a new population), calling `progress` after every
    /// generation and then `checkpoint` with the state; when `checkpoint` returns `false` the
    /// run stops and hands the state back. Resuming from that state gives exactly the result of
    /// a run that never stopped.
    pub fn run_resumable(
        &self,
        params: &GaParams,
        start: Option<GaState>,
        mut progress: impl FnMut(&Generation, &Instant),
        mut checkpoint: impl FnMut(&GaState) -> bool,
    ) -> Outcome {
        let started = Instant::now();
        let mask = self.space.mask();
        let mut st = match start {
            Some(st) => st,
            None => {
                let mut rng = Pcg64::seed_from_u64(params.seed);
                let pop: Vec<u64> = (0..params.population)
                    .map(|_| rng.random::<u64>() & mask)
                    .collect();
                let mut memo = Memo {
                    scores: HashMap::new(),
                    evaluations: 0,
                    hits: 0,
                };
                let fit = self.score(&pop, &mut memo);
                let (best, best_lo) = best_of(&pop, &fit);
                let history = vec![summary(0, best_lo, &fit, memo.evaluations)];
                progress(&history[0], &started);
                let st = GaState {
                    generation: 0,
                    rng,
                    pop,
                    fit,
                    best,
                    best_lo,
                    stall: 0,
                    history,
                    memo: memo.sorted(),
                    evaluations: memo.evaluations,
                    memo_hits: memo.hits,
                };
                if !checkpoint(&st) && params.generations > 0 {
                    return Outcome::Stopped(Box::new(st));
                }
                st
            }
        };
        let mut memo = Memo {
            scores: st.memo.iter().copied().collect(),
            evaluations: st.evaluations,
            hits: st.memo_hits,
        };
        let rng = &mut st.rng;
        let (mut pop, mut fit) = (std::mem::take(&mut st.pop), std::mem::take(&mut st.fit));
        let (mut best, mut best_lo, mut stall) = (st.best, st.best_lo, st.stall);
        let mut history = std::mem::take(&mut st.history);
        let stalled = |stall: usize| params.stall_generations.is_some_and(|s| stall >= s);
        let mut g = st.generation;
        while g < params.generations && !stalled(stall) {
            g += 1;
            let mut pool = operators::remainder_stochastic_sampling(&pop, &fit, rng);
            operators::crossover(&mut pool, self.space, params.crossover, rng);
            operators::mutate(&mut pool, self.space, params.mutation, rng);
            pop = pool;
            fit = self.score(&pop, &mut memo);
            keep_best(&mut pop, &mut fit, best, best_lo);
            let (b, b_lo) = best_of(&pop, &fit);
            if b_lo > best_lo {
                (best, best_lo) = (b, b_lo);
            }
            if self.two_opt(params, &mut best, &mut best_lo, &mut memo, rng) {
                keep_best(&mut pop, &mut fit, best, best_lo);
            }
            let improved = best_lo > history.last().map_or(0, |h: &Generation| h.best_lo);
            history.push(summary(g, best_lo, &fit, memo.evaluations));
            progress(&history[history.len() - 1], &started);
            stall = if improved { 0 } else { stall + 1 };
            let done = g >= params.generations || stalled(stall);
            if !done {
                let state = GaState {
                    generation: g,
                    rng: rng.clone(),
                    pop: pop.clone(),
                    fit: fit.clone(),
                    best,
                    best_lo,
                    stall,
                    history: history.clone(),
                    memo: memo.sorted(),
                    evaluations: memo.evaluations,
                    memo_hits: memo.hits,
                };
                if !checkpoint(&state) {
                    return Outcome::Stopped(Box::new(state));
                }
            }
        }
        Outcome::Done(GaResult {
            chromosome: best,
            pose: self.space.decode(best),
            lo: best_lo,
            evaluations: memo.evaluations,
            memo_hits: memo.hits,
            history,
            runs: Vec::new(),
        })
    }

    /// Random search with the same scorer: `n` random chromosomes, the best kept (the baseline
    /// the GA must beat at an equal budget).
    pub fn random_search(&self, n: usize, seed: u64) -> (Pose, usize) {
        let mut rng = Pcg64::seed_from_u64(seed);
        let mask = self.space.mask();
        let pop: Vec<u64> = (0..n).map(|_| rng.random::<u64>() & mask).collect();
        let mut memo = Memo {
            scores: HashMap::new(),
            evaluations: 0,
            hits: 0,
        };
        let fit = self.score(&pop, &mut memo);
        let (b, lo) = best_of(&pop, &fit);
        (self.space.decode(b), lo)
    }
}

fn summary(generation: usize, best_lo: usize, fit: &[usize], evaluations: usize) -> Generation {
    Generation {
        generation,
        best_lo,
        mean_lo: fit.iter().sum::<usize>() as f64 / fit.len().max(1) as f64,
        evaluations,
    }
}

impl Memo {
    fn sorted(&self) -> Vec<(u64, usize)> {
        let mut v: Vec<(u64, usize)> = self.scores.iter().map(|(k, v)| (*k, *v)).collect();
        v.sort_unstable();
        v
    }
}

/// The fittest chromosome, the first of equals.
pub(crate) fn best_of(pop: &[u64], fit: &[usize]) -> (u64, usize) {
    let mut b = 0;
    for i in 1..pop.len() {
        if fit[i] > fit[b] {
            b = i;
        }
    }
    (
        pop.get(b).copied().unwrap_or(0),
        fit.get(b).copied().unwrap_or(0),
    )
}

/// Puts `best` in place of the worst chromosome unless the population holds something as good.
fn keep_best(pop: &mut [u64], fit: &mut [usize], best: u64, best_lo: usize) {
    if fit.iter().any(|&f| f >= best_lo) {
        return;
    }
    let mut w = 0;
    for i in 1..pop.len() {
        if fit[i] < fit[w] {
            w = i;
        }
    }
    pop[w] = best;
    fit[w] = best_lo;
}
