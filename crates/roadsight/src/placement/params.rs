//! The placement methods' settings, from a scenario's `[optimize]` table.
//!
//! ```toml
//! [optimize]
//! method = "exact"           # "greedy", "exact" or "auto"
//! candidate_step = { x = 4.0, y = 4.0, z = 1.5, roll_deg = 10.0, pitch_deg = 10.0, yaw_deg = 45.0 }
//! max_candidates = 20000
//! solver = "highs"           # or "microlp"; HiGHS when built in
//! time_limit_s = 60.0        # for the MILP; the best answer and bound are returned
//! budget = 30000.0           # optional: the most the chosen sensors may cost (their `price`)
//! goal_lo = 150000           # optional: the cheapest set reaching this LO instead
//! refine = true              # joint coordinate search from the discrete answer
//! refine_evaluations = 400
//! refine_halvings = 4
//! refine_first_step = 0.5    # the refinement's first steps, as a fraction of the lattice's
//! refine_starts = 4          # race the 4 best discrete selections by successive halving
//! seed = 1                   # shifts the candidate lattice within a step
//! max_poses = 5561           # auto: the most poses walked in all (default 5,000 per searched lidar)
//! screen_azimuths = 2        # auto: the screen walks every 2nd azimuth (1: full resolution)
//! ```

use super::candidates::DEFAULT_STEPS;
use super::exact::MilpSolver;
use crate::optimize::search::COMPONENTS;
use crate::{Error, Result};

/// The placement settings.
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct PlacementParams {
    /// Lattice steps per pose component.
    pub candidate_step: [f64; 6],
    /// The most candidates a lattice may hold.
    pub max_candidates: usize,
    /// The MILP solver.
    pub solver: MilpSolver,
    /// The MILP's time limit in seconds.
    pub time_limit_s: f64,
    /// The most the chosen sensors may cost.
    pub budget: Option<f64>,
    /// Find the cheapest set whose LO reaches this, instead of the best set of `count`.
    pub goal_lo: Option<u64>,
    /// Whether to refine the discrete answer's poses.
    pub refine: bool,
    /// The refinement's budget of poses.
    pub refine_evaluations: usize,
    /// How many times the refinement halves its steps.
    pub refine_halvings: u32,
    /// The refinement's first steps, as a fraction of the lattice's.
    pub refine_first_step: f64,
    /// How many of the best discrete selections the refinement starts from (branch and bound
    /// remembers them); the best refined one is kept.
    pub refine_starts: usize,
    /// The seed of the lattice's offsets.
    pub seed: u64,
    /// `auto`'s budget: the most poses it walks in all, a screened pose counted at its cost
    /// ([`super::auto::screen_cost`]); `None`: [`super::auto::POSES_PER_SENSOR`] per searched
    /// lidar.
    pub max_poses: Option<usize>,
    /// `auto`'s screen walks every `screen_azimuths`-th azimuth of its lidars (1: all).
    pub screen_azimuths: usize,
    /// The most memory the candidates' coverage sets may take (the command line's
    /// `--max-memory-mb`); see [`super::check_sets_memory`].
    #[serde(skip)]
    pub memory_limit_bytes: u64,
}

impl Default for PlacementParams {
    fn default() -> PlacementParams {
        PlacementParams {
            candidate_step: DEFAULT_STEPS,
            max_candidates: 20_000,
            solver: MilpSolver::best_available(),
            time_limit_s: 60.0,
            budget: None,
            goal_lo: None,
            refine: true,
            refine_evaluations: 400,
            refine_halvings: 4,
            refine_first_step: 0.5,
            refine_starts: 4,
            seed: 1,
            max_poses: None,
            screen_azimuths: 2,
            memory_limit_bytes: u64::MAX,
        }
    }
}

fn number(v: &toml::Value) -> Option<f64> {
    v.as_float().or_else(|| v.as_integer().map(|i| i as f64))
}

impl PlacementParams {
    /// Reads the settings from `[optimize]`, the defaults for what it leaves out. Keys of the
    /// other methods (GA, ES) are ignored.
    ///
    /// # Errors
    /// [`Error::InvalidField`] naming the key for a value of the wrong type or range.
    pub fn from_table(t: Option<&toml::Table>) -> Result<PlacementParams> {
        let mut p = PlacementParams::default();
        let Some(t) = t else { return Ok(p) };
        let positive = |k: &str| -> Result<Option<f64>> {
            t.get(k)
                .map(|v| {
                    number(v)
                        .filter(|x| x.is_finite() && *x >= 0.0)
                        .ok_or_else(|| {
                            Error::field(
                                format!("optimize.{k}"),
                                "must be a finite, non-negative number",
                            )
                        })
                })
                .transpose()
        };
        let integer = |k: &str, min: i64| -> Result<Option<i64>> {
            t.get(k)
                .map(|v| {
                    v.as_integer().filter(|i| *i >= min).ok_or_else(|| {
                        Error::field(
                            format!("optimize.{k}"),
                            format!("must be an integer of at least {min}"),
                        )
                    })
                })
                .transpose()
        };
        if let Some(v) = t.get("candidate_step") {
            let table = v.as_table().ok_or_else(|| {
                Error::field(
                    "optimize.candidate_step",
                    "must be a table such as { x = 4.0, y = 4.0, z = 1.5 }",
                )
            })?;
            for (k, v) in table {
                let Some(c) = COMPONENTS.iter().position(|n| n == k) else {
                    return Err(Error::field(
                        format!("optimize.candidate_step.{k}"),
                        format!("is not a pose component; use {}", COMPONENTS.join(", ")),
                    ));
                };
                p.candidate_step[c] =
                    number(v)
                        .filter(|x| x.is_finite() && *x > 0.0)
                        .ok_or_else(|| {
                            Error::field(
                                format!("optimize.candidate_step.{k}"),
                                "must be a positive number",
                            )
                        })?;
            }
        }
        if let Some(n) = integer("max_candidates", 1)? {
            p.max_candidates = n as usize;
        }
        if let Some(v) = t.get("solver") {
            let name = v.as_str().ok_or_else(|| {
                Error::field("optimize.solver", "must be \"microlp\" or \"highs\"")
            })?;
            p.solver = MilpSolver::from_name(name)?;
        }
        if let Some(v) = positive("time_limit_s")? {
            p.time_limit_s = v;
        }
        p.budget = positive("budget")?;
        p.goal_lo = integer("goal_lo", 1)?.map(|g| g as u64);
        if let Some(v) = t.get("refine") {
            p.refine = v
                .as_bool()
                .ok_or_else(|| Error::field("optimize.refine", "must be true or false"))?;
        }
        if let Some(n) = integer("refine_evaluations", 0)? {
            p.refine_evaluations = n as usize;
        }
        if let Some(n) = integer("refine_halvings", 0)? {
            p.refine_halvings = n.min(30) as u32;
        }
        if let Some(v) = positive("refine_first_step")? {
            p.refine_first_step = v;
        }
        if let Some(n) = integer("refine_starts", 1)? {
            p.refine_starts = n.min(64) as usize;
        }
        if let Some(n) = integer("seed", 0)? {
            p.seed = n as u64;
        }
        if let Some(n) = integer("max_poses", 1)? {
            p.max_poses = Some(n as usize);
        }
        if let Some(n) = integer("screen_azimuths", 1)? {
            p.screen_azimuths = n.min(64) as usize;
        }
        Ok(p)
    }
}

/// A lattice fitted to a budget of walked poses (see [`PlacementParams::fit_budget`]).
#[derive(Debug, Clone)]
pub struct Fitted {
    /// The settings to run: the lattice's steps widened to fit, the rest of the budget given
    /// to refinement.
    pub params: PlacementParams,
    /// The lattice's size as the settings gave it (`None`: it did not build, e.g. above
    /// `max_candidates`).
    pub given: Option<usize>,
    /// Its size as run.
    pub run: usize,
}

impl PlacementParams {
    /// Fits the lattice to `budget` walked poses, as `compare` gives greedy and exact the GA's
    /// budget: a lattice above it (or one that does not build, above `max_candidates`) is
    /// coarsened, its steps widened by a quarter at a time (at most 40 times), and what it
    /// leaves of the budget goes to refinement, which climbs from the discrete answer and races
    /// up to 63 more starts. `size` builds the lattice of a setting and counts its candidates.
    ///
    /// # Errors
    /// `size`'s error when no widening builds a lattice.
    pub fn fit_budget(
        self,
        budget: usize,
        size: impl Fn(&PlacementParams) -> Result<usize>,
    ) -> Result<Fitted> {
        let wider = |p: &PlacementParams| {
            let mut q = p.clone();
            q.candidate_step = q.candidate_step.map(|d| d * 1.25);
            q
        };
        let mut p = self;
        let given = size(&p);
        let mut run = match &given {
            Ok(n) => *n,
            Err(_) => {
                let mut q = wider(&p);
                let mut found = None;
                for _ in 0..40 {
                    if let Ok(n) = size(&q) {
                        found = Some(n);
                        break;
                    }
                    q = wider(&q);
                }
                let Some(n) = found else {
                    return Err(given
                        .err()
                        .unwrap_or_else(|| Error::Input("no lattice".into())));
                };
                p = q;
                n
            }
        };
        for _ in 0..40 {
            if run <= budget {
                break;
            }
            let q = wider(&p);
            match size(&q) {
                Ok(n) => {
                    p = q;
                    run = n;
                }
                // A coarser lattice that leaves a group no pose: keep the last that built.
                Err(_) => break,
            }
        }
        p.refine_evaluations = budget.saturating_sub(run);
        p.refine = p.refine_evaluations > 0;
        p.refine_starts = 64;
        Ok(Fitted {
            params: p,
            given: given.ok(),
            run,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_keys_and_names_a_bad_one() {
        let t: toml::Table = toml::from_str(
            "candidate_step = { x = 2.0, pitch_deg = 5 }\nbudget = 100\nrefine = false\nseed = 4",
        )
        .unwrap();
        let p = PlacementParams::from_table(Some(&t)).unwrap();
        assert_eq!(p.candidate_step[0], 2.0);
        assert_eq!(p.candidate_step[4], 5.0);
        assert_eq!(p.candidate_step[1], DEFAULT_STEPS[1]);
        assert_eq!(p.budget, Some(100.0));
        assert!(!p.refine);
        assert_eq!(p.seed, 4);
        let t: toml::Table = toml::from_str("candidate_step = { height = 2.0 }").unwrap();
        let e = PlacementParams::from_table(Some(&t))
            .unwrap_err()
            .to_string();
        assert!(e.contains("optimize.candidate_step.height"), "{e}");
    }
}
