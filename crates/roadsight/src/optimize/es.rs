//! AutoSCOOP (Hermann et al.): cameras, radars or lidars are added one at a time by a
//! (mu, lambda) evolution strategy until the target area is covered to the goal rho, then
//! clustered onto masts.
//!
//! **Individual.** `(x, y, pitch, yaw)`; `z` is the local ground under (x, y) plus the model's
//! mount height (7 m when the model states none); roll is 0.
//!
//! **How this reads the paper.** Each element as published, and where the paper is silent the
//! choice made here, with its key (defaults in [`EsParams`]).
//!
//! **Field of view and coverage test.** A sensor's field of view v_s is the alpha shape of its
//! ground hits ([`Fov`]: the Delaunay triangles of circumradius at most alpha, alpha three
//! target cells, [`crate::objective::coverage::FOV_ALPHA_CELLS`]); its area, centroid, outline
//! and cells hold for any shape. `coverage_test = "alpha"` (the default, the paper's): a target
//! cell is covered by a sensor when its centre lies inside v_s, gaps between rays included.
//! `coverage_test = "density"` (the earlier reading): when the cell's own hit density reaches
//! the detection threshold `chi` (hits per m^2; the model's, else `objective.chi_per_m2`).
//! Greedy, exact and `auto` covers use the same test, so the methods' covers and overlap
//! factors compare.
//!
//! **Fitness** of a new sensor `s` beside the `z` sensors already placed, `fitness = "paper"`
//! (the default):
//! - `f_ca`: over the target cells `s` covers, chi(i) for a cell no placed sensor
//!   covers and `zeta` for one already covered, plus tau over the ground outside the target.
//!   - chi(i) "scores areas with a high point cloud density higher". *Choice* (the paper gives
//!     no formula): `chi_score = "log"`, log2(1 + n / n_chi), n the cell's hits and n_chi the
//!     threshold's hits in a cell (chi times its area): 1 at the threshold, 0 for a cell in a
//!     gap between rays, higher for denser cells without a cap. It is concave, so the same hits
//!     spread over more cells score more than piled under the mast (x log2(1 + N / x) grows
//!     with x): the steepest view does not win by density alone. On the shipped cameras its
//!     median over the covered cells is 1.5 to 3.6 (BENCHMARKS.md), about the 1.6 to 9.2
//!     per covered m^2 of the paper's Table III with the factors below. `chi_score =
//!     "capped"` is the earlier min(n / n_chi, `chi_cap`), at its cap (2) in about 98 % of the
//!     covered cells of the shipped cameras, so it scored little but the cell count.
//!   - zeta (the paper: "penalizing covering same areas with several sensors"): a penalty, at
//!     most 0. *Choice:* -0.25 (the paper gives no value): a re-covered cell costs a quarter of a
//!     new one at the threshold, so a duplicate of a placed view scores below a view of fresh
//!     ground. Near the goal a view that reaches the last gaps may re-cover so many cells that
//!     it scores below one that covers nothing: the run then stops short of the goal, and says
//!     so (a sensor that adds no cell is not placed).
//!   - tau (the paper: over "each grid point h within the sensor coverage and outside b_t"):
//!     `tau = "grid"` (the default) sums exp(-d^2 / 2 theta^2) over the cells of the target's
//!     lattice that `s` covers (by the coverage test) outside the target, d the cell centre's
//!     distance to the nearest target cell centre (an exact distance transform over the target
//!     grid and a margin of 8 theta, beyond which tau is under 1e-13). A covered cell at the
//!     target's edge is worth about one at the threshold inside it, so a view is pulled
//!     towards the target. `tau = "mean"` (the earlier reading) averages tau over all rays, at
//!     most one cell's worth; `tau = "sum"` sums it per hit outside, each hit the share of a
//!     cell at the threshold.
//! - `f_ds` (Eq. 3) = (f_ca / z) sum_k exp(-d_k^2 / 2 theta_ds^2), d_k the distance from `s` to
//!   placed sensor k: near ones share masts.
//! - `f_sc` (Eq. 4) = (f_ca / z) sum_k exp(-c_k^2 / 2 theta_sc^2), c_k the distance from the
//!   centroid of `s`'s field of view to placed sensor k: "for seamless coverage", a view that
//!   continues next to the placed ones. The paper measures from the "centroid of gravity of the
//!   FoV area": `centroid = "area"` (the default) is the centroid of v_s's area; `centroid =
//!   "hits"` the density-weighted centroid of the ground hits (the earlier reading, 6 to 14 m
//!   from the mast, which made f_sc a second "stay near" term). `seamless = "fov"` measures
//!   c_k to sensor k's own centroid instead of its position. theta_ds and theta_sc are 10 m
//!   (`theta_ds_m`, `theta_sc_m`; the paper gives no value). The paper: "the dependence in (3)
//!   and (4) on f_ca is for prioritization"; a negative (penalised) f_ca scales them by 0.
//! - `f_s = w_ca f_ca` for the first sensor, `w_ca f_ca + w_ds f_ds + w_sc f_sc` after it
//!   (w_ca 1, w_ds 0.5, w_sc 2.5; theta_ds = theta_sc = 10 m).
//!
//! `fitness = "threshold"` is the earlier reading, kept for comparison: every covered cell 1
//! (zeta, by default +0.1, for one covered already), tau averaged over the rays, and
//! `f_ds = exp(-d^2 / 2 theta_ds^2)` and `f_sc = 1 - exp(-c^2 / 2 theta_sc^2)` with d and c to the
//! nearest placed sensor, added unscaled (tie-breakers of at most 1 and 2.5).
//!
//! **Evolution strategy.** A population of `mu` individuals drawn uniformly in the sensor areas
//! and pitch limits. Each epoch, `selection = "paper"` (the paper "mutates the n_mu = 40 and a
//! random n_lambda = 20 and keeps the k best"): every one of the `mu` individuals is mutated once
//! and a random `lambda` of them (drawn without replacement from the run's seeded generator)
//! once more, and the `mu` best of those `mu + lambda` offspring are the next population (comma
//! selection: parents do not survive; the best individual ever seen is kept apart as the
//! answer). `selection = "best"` mutates the `lambda` best again (the earlier reading: stronger
//! exploitation); `selection = "truncation"` makes `mu` offspring of random parents among the
//! `lambda` best. A mutation is Gaussian with widths sigma(t) = sigma(0) `sigma_decay`^t
//! (`sigma_xy_m`, `sigma_pitch_deg`, `sigma_yaw_deg`; *choice:* the paper writes sigma(t) but
//! gives no schedule; 0.9 an epoch shrinks them tenfold in 22 epochs); a step that would leave
//! every sensor area is halved until it stays inside (the parent's position after 8 halvings),
//! pitch is clamped to its limits: the width saturates at the borders.
//!
//! **Convergence.** The paper: "The convergence depends on the individuals with the best and
//! worst fitness values" (epsilon 0.2; 26.96 epochs a sensor on average). *Choice:*
//! `convergence = "relative"` (the default) stops when (f_best - f_worst) / |f_best| over the
//! `mu` survivors falls under `epsilon`: scale-free, since fitness counts cells in the hundreds.
//! `convergence = "absolute"` is the earlier reading (f_best - f_worst over the offspring, in
//! fitness units), which with a fixed sigma hardly ever fires. Either way at most
//! `max_epochs` (100).
//!
//! **CMA-ES instead** (`inner_search = "cmaes"`, not the paper's): each added sensor's pose
//! (x, y over the sensor areas' bounding box, pitch, yaw) is searched by
//! [`crate::optimize::cmaes`] with IPOP restarts within `inner_evaluations` poses (1,000),
//! maximising the same fitness; a position outside every sensor area ranks below all inside
//! by its distance to the nearest. Its generations are reported as the sensor's epochs. The
//! checkpoint is written before each added sensor (its search, seeded by `seed` plus the
//! sensor's number, runs again whole on resume).
//!
//! **Criteria** (the paper's definitions, [`EsResult`]): the overlap factor is the sum of the
//! sensors' covered target areas over the whole target area (`overlap_of_covered` divides by the
//! covered union instead); the relative sensor coverage is the mean area of the sensors' fields
//! of view over the *maximum* coverage of one sensor on flat terrain: the largest field of view
//! of the model on a flat, empty ground at its mount height, at every whole degree of its
//! pitch range and both limits (`flat_fov_m2`, `flat_fov_pitch_deg`), within the same space.
//! A sensor whose hits hold no field of view counts as 0 m^2 and is named in `warnings`.
//! `relative_coverage_per_pose` is the mean of each sensor's covered cells over the same
//! sensor's on flat ground at its own pose. The cluster ratio is masts per sensor.
//!
//! **Masts.** Sensors within `mast_radius_m` of each other, transitively (single linkage), share
//! a mast at their centroid.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use rayon::prelude::*;

use crate::grid::OccupancySpace;
use crate::objective::Beams;
use crate::objective::coverage::{
    CoverageTest, Fov, GroundGrid, GroundHits, ground_hits, inside, target_m2,
};
use crate::sensor::Pose;
use crate::{Error, Result};

/// The parameters of AutoSCOOP; the defaults are the paper's where it gives them.
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct EsParams {
    /// Population size (paper: 40).
    pub mu: usize,
    /// Parents per epoch (paper: 20).
    pub lambda: usize,
    /// The fitness: the paper's terms (the default) or the earlier threshold reading.
    pub fitness: EsFitness,
    /// Which individuals make the next epoch (see the module docs).
    pub selection: EsSelection,
    /// How convergence is measured against `epsilon`.
    pub convergence: Convergence,
    /// Stop an ES run when the spread of fitness falls under this (paper: 0.2), measured as
    /// `convergence` says.
    pub epsilon: f64,
    /// The mutation widths shrink by this factor every epoch: sigma(t) = sigma(0) decay^t
    /// (1 keeps them fixed).
    pub sigma_decay: f64,
    /// How a target cell counts as covered by one sensor: inside its field of view (the
    /// paper's) or by its own hit density.
    pub coverage_test: CoverageTest,
    /// How the paper's fitness scores a covered cell's hit density, chi(i).
    pub chi_score: ChiScore,
    /// `chi_score = "capped"`: the density score's cap (1 scores every covered cell 1).
    pub chi_cap: f64,
    /// How the paper's fitness weighs the ground outside the target.
    pub tau: Tau,
    /// Which centroid of the new view `f_sc` measures from.
    pub centroid: Centroid,
    /// What `f_sc` measures the new view's centroid against.
    pub seamless: Seamless,
    /// An ES run's epoch limit.
    pub max_epochs: usize,
    /// Stop adding sensors at this covered fraction of the target (paper: 0.97).
    pub goal: f64,
    /// Stop adding sensors at this count.
    pub max_sensors: usize,
    /// Detection threshold chi in hits per m^2, when the model states none.
    pub chi_per_m2: f64,
    /// The score of a cell already covered by a placed sensor (zeta): a penalty (at most 0) in
    /// the paper's fitness.
    pub zeta: f64,
    /// Fall-off of hits outside the target in metres (theta).
    pub theta_m: f64,
    /// Fall-off of `f_ds` in metres.
    pub theta_ds_m: f64,
    /// Fall-off of `f_sc` in metres.
    pub theta_sc_m: f64,
    /// Weights of the terms.
    pub w_ca: f64,
    /// Weight of `f_ds`.
    pub w_ds: f64,
    /// Weight of `f_sc`.
    pub w_sc: f64,
    /// Mutation widths.
    pub sigma_xy_m: f64,
    /// Mutation width of pitch.
    pub sigma_pitch_deg: f64,
    /// Mutation width of yaw.
    pub sigma_yaw_deg: f64,
    /// Sensors closer than this share a mast.
    pub mast_radius_m: f64,
    /// Mount height above the ground when the model states none.
    pub mount_height_m: f64,
    /// Pitch limits when the model states none.
    pub pitch_range_deg: [f64; 2],
    /// The per-sensor search: the paper's (mu, lambda) ES, or CMA-ES (see the module docs).
    pub inner_search: InnerSearch,
    /// CMA-ES's budget of poses per added sensor (`inner_search = "cmaes"`).
    pub inner_evaluations: usize,
    /// The seed.
    pub seed: u64,
}

/// How AutoSCOOP searches each added sensor's pose.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum InnerSearch {
    /// The paper's (mu, lambda) evolution strategy.
    Es,
    /// CMA-ES with IPOP restarts over (x, y, pitch, yaw).
    Cmaes,
}

impl Default for EsParams {
    fn default() -> Self {
        EsParams {
            mu: 40,
            lambda: 20,
            fitness: EsFitness::Paper,
            selection: EsSelection::Paper,
            convergence: Convergence::Relative,
            epsilon: 0.2,
            sigma_decay: 0.9,
            coverage_test: CoverageTest::Alpha,
            chi_score: ChiScore::Log,
            chi_cap: 2.0,
            tau: Tau::Grid,
            centroid: Centroid::Area,
            seamless: Seamless::Sensor,
            max_epochs: 100,
            goal: 0.97,
            max_sensors: 50,
            chi_per_m2: 1.0,
            zeta: -0.25,
            theta_m: 5.0,
            theta_ds_m: 10.0,
            theta_sc_m: 10.0,
            w_ca: 1.0,
            w_ds: 0.5,
            w_sc: 2.5,
            sigma_xy_m: 2.0,
            sigma_pitch_deg: 5.0,
            sigma_yaw_deg: 20.0,
            mast_radius_m: 1.5,
            mount_height_m: 7.0,
            pitch_range_deg: [31.0, 70.0],
            inner_search: InnerSearch::Es,
            inner_evaluations: 1000,
            seed: 1,
        }
    }
}

/// AutoSCOOP's fitness (module docs).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum EsFitness {
    /// The paper's terms: density-scored cells, an overlap penalty zeta, and `f_ds` and `f_sc`
    /// scaled by `f_ca`.
    Paper,
    /// The earlier reading: every covered cell 1 (zeta for one covered already), `f_ds` and
    /// `1 - exp(...)` for `f_sc` added as tie-breakers of at most 1 each.
    Threshold,
}

/// Which individuals make the next epoch (module docs).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum EsSelection {
    /// The paper's: all `mu` individuals mutated once and a random `lambda` of them once more;
    /// the `mu` best of those `mu + lambda` offspring survive.
    Paper,
    /// As `Paper`, but the `lambda` best mutated again (the earlier reading).
    Best,
    /// The earlier reading: `mu` offspring of random parents among the `lambda` best.
    Truncation,
}

/// How an ES run decides it has converged (module docs).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum Convergence {
    /// `(f_best - f_worst) / |f_best|` over the survivors under `epsilon`: scale-free.
    Relative,
    /// `f_best - f_worst` over the offspring, in fitness units, under `epsilon` (the earlier
    /// reading; it rarely fires, since fitness counts cells).
    Absolute,
}

/// How the paper's fitness weighs hits outside the target (module docs).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum Tau {
    /// The paper's: tau summed over the grid points the sensor covers outside the target.
    Grid,
    /// The mean of tau over all rays: at most one cell's worth (the earlier reading).
    Mean,
    /// The sum of tau over the hits outside, each hit counted as the share of a cell at the
    /// detection threshold that it would be inside.
    Sum,
}

/// How the paper's fitness scores a covered cell's hit density (module docs).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum ChiScore {
    /// `log2(1 + n / n_chi)`: 1 at the threshold, 0 for a cell no ray reached, higher for
    /// denser cells without a cap, and concave, so spreading hits over more cells scores more.
    Log,
    /// `min(n / n_chi, chi_cap)` (the earlier reading).
    Capped,
}

/// Which centroid of a new view `f_sc` measures (module docs).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum Centroid {
    /// The paper's: the centroid of the field of view's area.
    Area,
    /// The centroid of the view's ground hits, weighted by their density (the earlier reading).
    Hits,
}

/// What `f_sc` measures the centroid of a new view against (module docs).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum Seamless {
    /// The placed sensors' positions.
    Sensor,
    /// The centroids of the placed sensors' ground hits.
    Fov,
}

impl EsParams {
    /// Reads `[objective]` (`cell_m` is the caller's; `goal`, `chi_per_m2`, `zeta`, `theta_m`,
    /// `mast_radius_m`, `max_sensors`) and `[optimize]` (`mu`, `lambda`, `epsilon`,
    /// `max_epochs`, `seed`, the sigmas) over the defaults.
    ///
    /// # Errors
    /// [`Error::InvalidField`] naming the key for a value of the wrong type or range.
    pub fn from_tables(
        objective: Option<&toml::Table>,
        optimize: Option<&toml::Table>,
    ) -> Result<EsParams> {
        let mut p = EsParams::default();
        let num = |t: Option<&toml::Table>,
                   table: &str,
                   k: &str,
                   min: f64,
                   max: f64|
         -> Result<Option<f64>> {
            let Some(v) = t.and_then(|t| t.get(k)) else {
                return Ok(None);
            };
            v.as_float()
                .or_else(|| v.as_integer().map(|i| i as f64))
                .filter(|x| x.is_finite() && *x >= min && *x <= max)
                .map(Some)
                .ok_or_else(|| {
                    Error::field(
                        format!("{table}.{k}"),
                        format!("must be a number from {min} to {max}"),
                    )
                })
        };
        let o = objective;
        let z = optimize;
        macro_rules! set {
            ($t:expr, $table:expr, $k:literal, $field:ident, $min:expr, $max:expr) => {
                if let Some(v) = num($t, $table, $k, $min, $max)? {
                    p.$field = v;
                }
            };
            ($t:expr, $table:expr, $k:literal, $field:ident as usize, $min:expr, $max:expr) => {
                if let Some(v) = num($t, $table, $k, $min, $max)? {
                    p.$field = v as usize;
                }
            };
        }
        set!(o, "objective", "goal", goal, 0.0, 1.0);
        set!(o, "objective", "chi_per_m2", chi_per_m2, 1e-9, 1e9);
        if let Some(w) = word(o, "objective", "fitness", &["paper", "threshold"])? {
            p.fitness = if w == "paper" {
                EsFitness::Paper
            } else {
                // The earlier reading's own zeta, unless the table gives one below.
                p.zeta = 0.1;
                EsFitness::Threshold
            };
        }
        if let Some(v) = choice(z, "optimize", "inner_search", &["es", "cmaes"])? {
            p.inner_search = v;
        }
        set!(
            z,
            "optimize",
            "inner_evaluations",
            inner_evaluations as usize,
            1.0,
            1e9
        );
        if let Some(v) = choice(o, "objective", "tau", &["grid", "mean", "sum"])? {
            p.tau = v;
        }
        if let Some(v) = choice(o, "objective", "coverage_test", &["alpha", "density"])? {
            p.coverage_test = v;
        }
        if let Some(v) = choice(o, "objective", "chi_score", &["log", "capped"])? {
            p.chi_score = v;
        }
        if let Some(v) = choice(o, "objective", "centroid", &["area", "hits"])? {
            p.centroid = v;
        }
        if let Some(v) = choice(o, "objective", "seamless", &["sensor", "fov"])? {
            p.seamless = v;
        }
        set!(o, "objective", "theta_ds_m", theta_ds_m, 1e-9, 1e6);
        set!(o, "objective", "theta_sc_m", theta_sc_m, 1e-9, 1e6);
        if let Some(v) = choice(z, "optimize", "selection", &["paper", "best", "truncation"])? {
            p.selection = v;
        }
        if let Some(v) = choice(z, "optimize", "convergence", &["relative", "absolute"])? {
            p.convergence = v;
        }
        set!(o, "objective", "zeta", zeta, -1e6, 1.0);
        if p.fitness == EsFitness::Paper && p.zeta > 0.0 {
            return Err(Error::field(
                "objective.zeta",
                format!(
                    "is a penalty in the paper's fitness and must be 0 or below, got {}; use fitness = \"threshold\" for a positive weight",
                    p.zeta
                ),
            ));
        }
        set!(o, "objective", "chi_cap", chi_cap, 1.0, 1e6);
        set!(o, "objective", "theta_m", theta_m, 1e-9, 1e6);
        set!(o, "objective", "mast_radius_m", mast_radius_m, 0.0, 1e6);
        set!(
            o,
            "objective",
            "max_sensors",
            max_sensors as usize,
            1.0,
            10_000.0
        );
        set!(z, "optimize", "mu", mu as usize, 2.0, 100_000.0);
        set!(z, "optimize", "lambda", lambda as usize, 1.0, 100_000.0);
        set!(z, "optimize", "epsilon", epsilon, 0.0, 1e9);
        set!(z, "optimize", "sigma_decay", sigma_decay, 1e-3, 1.0);
        set!(z, "optimize", "max_epochs", max_epochs as usize, 1.0, 1e6);
        set!(z, "optimize", "sigma_xy_m", sigma_xy_m, 0.0, 1e6);
        set!(
            z,
            "optimize",
            "sigma_pitch_deg",
            sigma_pitch_deg,
            0.0,
            180.0
        );
        set!(z, "optimize", "sigma_yaw_deg", sigma_yaw_deg, 0.0, 360.0);
        if let Some(v) = num(z, "optimize", "seed", 0.0, 9.0e15)? {
            p.seed = v as u64;
        }
        if p.lambda > p.mu {
            return Err(Error::field("optimize.lambda", "must not exceed mu"));
        }
        Ok(p)
    }

    /// The poses one ES run walks in `epochs` epochs: `mu` for the first population, then
    /// `mu + lambda` (paper's selection) or `mu` (truncation) an epoch.
    pub fn walked(&self, epochs: usize) -> usize {
        let per_epoch = match self.selection {
            EsSelection::Paper | EsSelection::Best => self.mu + self.lambda.min(self.mu),
            EsSelection::Truncation => self.mu,
        };
        if epochs == 0 {
            0
        } else {
            self.mu + (epochs - 1) * per_epoch
        }
    }
}

/// The key `k` of `table` (`t`) as the enum `T` whose variants are the words `allowed` (their
/// serde names); `None` when the table leaves it out.
fn choice<T: serde::de::DeserializeOwned>(
    t: Option<&toml::Table>,
    table: &str,
    k: &str,
    allowed: &[&str],
) -> Result<Option<T>> {
    use serde::de::IntoDeserializer;
    let Some(w) = word(t, table, k, allowed)? else {
        return Ok(None);
    };
    let de: serde::de::value::StrDeserializer<'_, serde::de::value::Error> =
        w.as_str().into_deserializer();
    T::deserialize(de)
        .map(Some)
        .map_err(|e| Error::field(format!("{table}.{k}"), e.to_string()))
}

/// The word `k` of `table` (`t`), one of `allowed`; `None` when the table leaves it out.
fn word(t: Option<&toml::Table>, table: &str, k: &str, allowed: &[&str]) -> Result<Option<String>> {
    let Some(v) = t.and_then(|t| t.get(k)) else {
        return Ok(None);
    };
    match v.as_str() {
        Some(w) if allowed.contains(&w) => Ok(Some(w.to_string())),
        _ => Err(Error::field(
            format!("{table}.{k}"),
            format!(
                "must be one of {}",
                allowed
                    .iter()
                    .map(|a| format!("\"{a}\""))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )),
    }
}

/// One placed sensor of AutoSCOOP.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EsSensor {
    /// Its pose.
    pub pose: Pose,
    /// Its fitness `f_s` when it was placed.
    pub fitness: f64,
    /// The target area it covers alone, in m^2.
    pub covered_m2: f64,
    /// Epochs its ES ran.
    pub epochs: usize,
    /// Its mast (an index into [`EsResult::masts`]).
    pub mast: usize,
    /// The fraction of the target covered by the sensors up to and including this one.
    pub coverage_after: f64,
    /// The outline of its field of view on the ground: the ring of largest area of the alpha
    /// shape of its ground hits, with alpha three target cells (site x, y).
    pub fov_outline: Vec<[f64; 2]>,
    /// The area of its field of view (every piece of the alpha shape), in m^2.
    #[serde(default)]
    pub fov_m2: f64,
    /// The centroid `f_sc` measured from when it was placed (site x, y): its field of view's
    /// area centroid (`centroid = "area"`), else its ground hits'.
    #[serde(default)]
    pub fov_centroid: [f64; 2],
    /// The median of chi(i) over the target cells it covers (0 when it covers none).
    #[serde(default)]
    pub chi_median: f64,
    /// The share of the target cells it covers whose chi(i) is at its cap (`chi_score =
    /// "capped"`; 0 for the uncapped `"log"`).
    #[serde(default)]
    pub chi_at_cap: f64,
    /// The ground area of the grid it covers on the site over what the same sensor covers over
    /// a flat, empty ground at its local ground height (AutoSCOOP's relative sensor coverage).
    pub relative_coverage: f64,
}

/// The outcome of AutoSCOOP.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct EsResult {
    /// The sensors in the order they were added.
    pub sensors: Vec<EsSensor>,
    /// Mast positions (site x, y).
    pub masts: Vec<[f64; 2]>,
    /// The fraction of target cells covered by all sensors together.
    pub coverage: f64,
    /// Masts per sensor.
    pub cluster_ratio: f64,
    /// The paper's overlap factor: the sum of each sensor's covered target area over the whole
    /// target area.
    pub overlap_factor: f64,
    /// The sum of each sensor's covered target area over the area covered by all together
    /// (1 when no two sensors share a cell).
    pub overlap_of_covered: f64,
    /// The mean epochs per sensor.
    pub epochs_per_sensor: f64,
    /// The paper's relative sensor coverage: the mean area of the sensors' fields of view
    /// (their alpha shapes) on the site over the maximum field of view of one sensor of the
    /// model on a flat, empty ground (at its mount height, over its pitch range).
    pub relative_coverage: f64,
    /// That maximum field of view on flat ground, in m^2, and the pitch it is reached at.
    pub flat_fov_m2: f64,
    /// The pitch of [`EsResult::flat_fov_m2`], in degrees.
    pub flat_fov_pitch_deg: f64,
    /// The mean over the sensors of each one's [`EsSensor::relative_coverage`] (against a flat
    /// ground at its own pose).
    pub relative_coverage_per_pose: f64,
    /// The number of target cells.
    pub target_cells: usize,
    /// Whether it stopped short of the goal because the best new sensor added no target cell
    /// (not for the goal or `max_sensors`).
    pub stalled: bool,
    /// What the criteria could not measure (a sensor without a field of view), in words.
    pub warnings: Vec<String>,
}

/// What one pose sees on the ground, as the fitness needs it.
#[derive(Clone)]
struct View {
    hits: GroundHits,
    fov: Fov,
    /// The grid cells it covers (by the coverage test).
    covered: Vec<bool>,
    /// tau over the ground outside the target (by the `tau` reading).
    tau: f64,
    /// The centroid `f_sc` measures from.
    centroid: Option<[f64; 2]>,
}

/// tau per grid point of the paper's `tau = "grid"`: the target grid widened by `margin` cells
/// on each side (where tau falls under 1e-13, 8 theta), its target cells those of the target
/// grid, and per cell exp(-d^2 / 2 theta^2) for a cell outside the target, d its centre's
/// distance to the nearest target cell centre, and 0 for a target cell.
struct TauField {
    grid: GroundGrid,
    margin: usize,
    weight: Vec<f64>,
}

/// The most cells the field of `tau = "grid"` holds; beyond it the margin shrinks.
const TAU_FIELD_CELLS: usize = 40_000_000;

impl TauField {
    fn new(grid: &GroundGrid, theta_m: f64) -> TauField {
        let mut margin = (8.0 * theta_m / grid.cell_m).ceil() as usize;
        while margin > 0
            && (grid.dims[0] + 2 * margin).saturating_mul(grid.dims[1] + 2 * margin)
                > TAU_FIELD_CELLS
        {
            margin /= 2;
        }
        let dims = [grid.dims[0] + 2 * margin, grid.dims[1] + 2 * margin];
        let origin = [
            grid.origin[0] - margin as f64 * grid.cell_m,
            grid.origin[1] - margin as f64 * grid.cell_m,
        ];
        let mut target = vec![false; dims[0] * dims[1]];
        for j in 0..grid.dims[1] {
            for i in 0..grid.dims[0] {
                target[(i + margin) + dims[0] * (j + margin)] = grid.target[i + grid.dims[0] * j];
            }
        }
        let d2 = squared_distance_transform(&target, dims);
        let s = grid.cell_m * grid.cell_m / (2.0 * theta_m * theta_m);
        let weight = d2
            .iter()
            .zip(&target)
            .map(|(&d, &t)| if t { 0.0 } else { (-d * s).exp() })
            .collect();
        TauField {
            grid: GroundGrid {
                origin,
                cell_m: grid.cell_m,
                dims,
                target,
            },
            margin,
            weight,
        }
    }

    /// The cells of the target grid `g` among the field's cells `on`.
    fn inner(&self, on: &[bool], g: &GroundGrid) -> Vec<bool> {
        let w = self.grid.dims[0];
        let mut c = vec![false; g.dims[0] * g.dims[1]];
        for j in 0..g.dims[1] {
            for i in 0..g.dims[0] {
                c[i + g.dims[0] * j] = on[(i + self.margin) + w * (j + self.margin)];
            }
        }
        c
    }
}

/// The squared distance, in cells, from each cell of a `dims` lattice to the nearest cell set
/// in `on` (Felzenszwalb and Huttenlocher's exact transform, one axis after the other);
/// infinity everywhere when none is set.
fn squared_distance_transform(on: &[bool], dims: [usize; 2]) -> Vec<f64> {
    fn pass(f: &[f64], out: &mut [f64]) {
        // The lower envelope of the parabolas (q - v)^2 + f(v) over the finite f(v).
        let n = f.len();
        let mut v = vec![0usize; n];
        let mut z = vec![0.0f64; n + 1];
        let mut top: Option<usize> = None;
        for q in 0..n {
            if !f[q].is_finite() {
                continue;
            }
            let Some(mut k) = top else {
                v[0] = q;
                z[0] = f64::NEG_INFINITY;
                z[1] = f64::INFINITY;
                top = Some(0);
                continue;
            };
            let s = loop {
                let p = v[k];
                let s = ((f[q] + (q * q) as f64) - (f[p] + (p * p) as f64))
                    / (2.0 * (q as f64 - p as f64));
                // z[0] is minus infinity: k never goes below 0.
                if s <= z[k] {
                    k -= 1;
                } else {
                    break s;
                }
            };
            k += 1;
            v[k] = q;
            z[k] = s;
            z[k + 1] = f64::INFINITY;
            top = Some(k);
        }
        if top.is_none() {
            out.fill(f64::INFINITY);
            return;
        }
        let mut k = 0usize;
        for (q, o) in out.iter_mut().enumerate() {
            while z[k + 1] < q as f64 {
                k += 1;
            }
            let d = q as f64 - v[k] as f64;
            *o = d * d + f[v[k]];
        }
    }
    let [w, h] = dims;
    let mut rows = vec![f64::INFINITY; w * h];
    let mut f = vec![0.0; w.max(h)];
    let mut out = vec![0.0; w.max(h)];
    for j in 0..h {
        for i in 0..w {
            f[i] = if on[i + w * j] { 0.0 } else { f64::INFINITY };
        }
        pass(&f[..w], &mut out[..w]);
        rows[w * j..w * (j + 1)].copy_from_slice(&out[..w]);
    }
    let mut d2 = vec![0.0; w * h];
    for i in 0..w {
        for j in 0..h {
            f[j] = rows[i + w * j];
        }
        pass(&f[..h], &mut out[..h]);
        for j in 0..h {
            d2[i + w * j] = out[j];
        }
    }
    d2
}

/// What AutoSCOOP places and where.
pub struct Problem<'a> {
    /// The occupancy space.
    pub space: &'a OccupancySpace,
    /// The ground model under the sensors: the height of the ground at (x, y).
    pub ground_z: &'a (dyn Fn(f64, f64) -> f64 + Sync),
    /// The target grid.
    pub grid: &'a GroundGrid,
    /// Where masts may stand.
    pub sensor_areas: &'a [Vec<[f64; 2]>],
    /// The model added.
    pub beams: &'a Beams,
    /// The model's mount height, pitch limits and chi, where it states them.
    pub mount_height_m: Option<f64>,
    /// Pitch limits of the model.
    pub pitch_range_deg: Option<[f64; 2]>,
    /// Detection threshold of the model.
    pub chi_per_m2: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
struct Individual {
    x: f64,
    y: f64,
    pitch: f64,
    yaw: f64,
}

impl Problem<'_> {
    fn pose(&self, i: &Individual, p: &EsParams) -> Pose {
        let h = self.mount_height_m.unwrap_or(p.mount_height_m);
        Pose {
            x: i.x,
            y: i.y,
            z: (self.ground_z)(i.x, i.y) + h,
            roll_deg: 0.0,
            pitch_deg: i.pitch,
            yaw_deg: i.yaw,
        }
    }

    fn in_areas(&self, x: f64, y: f64) -> bool {
        self.sensor_areas.iter().any(|a| inside(a, [x, y]))
    }

    /// The bounding box of the sensor areas: its lowest and highest (x, y).
    fn areas_box(&self) -> ([f64; 2], [f64; 2]) {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for c in self.sensor_areas.iter().flatten() {
            for a in 0..2 {
                lo[a] = lo[a].min(c[a]);
                hi[a] = hi[a].max(c[a]);
            }
        }
        (lo, hi)
    }

    fn random(&self, rng: &mut Pcg64, p: &EsParams) -> Result<Individual> {
        let (lo, hi) = self.areas_box();
        let [pl, ph] = self.pitch_range_deg.unwrap_or(p.pitch_range_deg);
        for _ in 0..100_000 {
            let x = rng.random_range(lo[0]..=hi[0]);
            let y = rng.random_range(lo[1]..=hi[1]);
            if self.in_areas(x, y) {
                return Ok(Individual {
                    x,
                    y,
                    pitch: rng.random_range(pl..=ph),
                    yaw: rng.random_range(-180.0..180.0),
                });
            }
        }
        Err(Error::field(
            "sensor_areas",
            "no point found inside the sensor areas; check the polygons",
        ))
    }

    fn mutate(
        &self,
        parent: &Individual,
        rng: &mut Pcg64,
        p: &EsParams,
        sigma_scale: f64,
    ) -> Individual {
        let gauss = |rng: &mut Pcg64| -> f64 {
            // Box-Muller.
            let u: f64 = rng.random_range(f64::EPSILON..1.0);
            let v: f64 = rng.random_range(0.0..1.0);
            (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
        };
        let sxy = p.sigma_xy_m * sigma_scale;
        let (mut dx, mut dy) = (gauss(rng) * sxy, gauss(rng) * sxy);
        let mut x = parent.x + dx;
        let mut y = parent.y + dy;
        let mut tries = 0;
        while !self.in_areas(x, y) {
            tries += 1;
            if tries > 8 {
                x = parent.x;
                y = parent.y;
                break;
            }
            dx /= 2.0;
            dy /= 2.0;
            x = parent.x + dx;
            y = parent.y + dy;
        }
        let [pl, ph] = self.pitch_range_deg.unwrap_or(p.pitch_range_deg);
        let pitch = (parent.pitch + gauss(rng) * p.sigma_pitch_deg * sigma_scale).clamp(pl, ph);
        let mut yaw = parent.yaw + gauss(rng) * p.sigma_yaw_deg * sigma_scale;
        yaw = (yaw + 180.0).rem_euclid(360.0) - 180.0;
        Individual { x, y, pitch, yaw }
    }

    /// Hits per cell at the detection threshold (at least a tiny positive count).
    fn need(&self, p: &EsParams) -> f64 {
        let chi = self.chi_per_m2.unwrap_or(p.chi_per_m2);
        (chi * self.grid.cell_m * self.grid.cell_m).max(1e-12)
    }

    /// chi(i) of a covered cell with `n` hits (module docs).
    fn chi_of(&self, n: u32, p: &EsParams) -> f64 {
        let r = n as f64 / self.need(p);
        match p.chi_score {
            ChiScore::Log => (1.0 + r).log2(),
            ChiScore::Capped => r.min(p.chi_cap),
        }
    }

    /// What a sensor at `pose` sees: its ground hits, field of view, the grid cells it covers
    /// by the coverage test, tau over the ground outside the target and the centroid `f_sc`
    /// measures from. `field` is tau's lattice, there exactly for `tau = "grid"` in the paper's
    /// fitness (else tau is the earlier readings', per hit).
    fn view(&self, pose: &Pose, p: &EsParams, field: Option<&TauField>) -> View {
        let g = self.grid;
        let hits = ground_hits(self.space, self.beams, pose, g);
        let fov = hits.fov(g);
        let need = self.need(p);
        let alpha = p.coverage_test == CoverageTest::Alpha;
        let chi = self.chi_per_m2.unwrap_or(p.chi_per_m2);
        // tau per grid point: the field's cells the view covers by the coverage test.
        let on_field = field.map(|f| {
            let on = if alpha {
                fov.cells_of(&f.grid)
            } else {
                let mut counts = vec![0u32; f.weight.len()];
                for h in &hits.points {
                    if let Some(c) = f.grid.cell_of(h[0], h[1]) {
                        counts[c] += 1;
                    }
                }
                counts.iter().map(|&n| n as f64 >= need - 1e-9).collect()
            };
            (f, on)
        });
        let covered = match &on_field {
            Some((f, on)) if alpha => f.inner(on, g),
            _ if alpha => fov.cells_of(g),
            _ => hits.covered(g, chi, CoverageTest::Density),
        };
        let tau = match &on_field {
            Some((f, on)) => on
                .iter()
                .zip(&f.weight)
                .filter(|(c, _)| **c)
                .map(|(_, w)| w)
                .sum(),
            // The earlier readings, per hit outside the target.
            None => {
                let mut sum = 0.0;
                for h in &hits.points {
                    let inside_target = g.cell_of(h[0], h[1]).is_some_and(|c| g.target[c]);
                    if !inside_target {
                        // Beyond 8 theta, tau is under 1e-13: not searched.
                        let d = distance_to_target(g, *h, 8.0 * p.theta_m);
                        sum += (-d * d / (2.0 * p.theta_m * p.theta_m)).exp();
                    }
                }
                if p.fitness == EsFitness::Paper && p.tau == Tau::Sum {
                    sum / need
                } else {
                    sum / self.beams.dirs.len().max(1) as f64
                }
            }
        };
        let centroid = match p.centroid {
            Centroid::Area => fov.centroid(),
            Centroid::Hits => hits_centroid(&hits.points),
        };
        View {
            hits,
            fov,
            covered,
            tau,
            centroid,
        }
    }

    /// `f_s` of a sensor at `pose` that sees `view`, beside the placed sensors.
    fn fitness(
        &self,
        view: &View,
        pose: &Pose,
        covered: &[bool],
        placed: &[EsSensor],
        p: &EsParams,
    ) -> f64 {
        let g = self.grid;
        let paper = p.fitness == EsFitness::Paper;
        // Cells: a new one scores chi(i) (paper) or 1, one covered already zeta.
        let (mut fresh, mut again) = (0.0, 0.0);
        for (c, &n) in view.hits.counts.iter().enumerate() {
            if !g.target[c] || !view.covered[c] {
                continue;
            }
            if covered[c] {
                again += p.zeta;
            } else if paper {
                fresh += self.chi_of(n, p);
            } else {
                fresh += 1.0;
            }
        }
        // The ground outside the target: tau, towards it.
        let f_ca = fresh + again + view.tau;
        if placed.is_empty() {
            return p.w_ca * f_ca;
        }
        let kernel = |d2: f64, theta: f64| (-d2 / (2.0 * theta * theta)).exp();
        let dist2 = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2);
        let d2 = |s: &EsSensor, q: [f64; 2]| dist2([s.pose.x, s.pose.y], q);
        let centroid = view.centroid;
        let at = [pose.x, pose.y];
        if paper {
            // Eqs. 3 and 4: each kernel averaged over the z placed sensors, scaled by f_ca (a
            // penalised f_ca scales nothing).
            let z = placed.len() as f64;
            let scale = f_ca.max(0.0) / z;
            let f_ds = scale
                * placed
                    .iter()
                    .map(|s| kernel(d2(s, at), p.theta_ds_m))
                    .sum::<f64>();
            let f_sc = centroid.map_or(0.0, |c| {
                scale
                    * placed
                        .iter()
                        .map(|s| {
                            let to = match p.seamless {
                                Seamless::Sensor => [s.pose.x, s.pose.y],
                                Seamless::Fov => s.fov_centroid,
                            };
                            kernel(dist2(to, c), p.theta_sc_m)
                        })
                        .sum::<f64>()
            });
            return p.w_ca * f_ca + p.w_ds * f_ds + p.w_sc * f_sc;
        }
        let nearest = |q: [f64; 2]| {
            placed
                .iter()
                .map(|s| d2(s, q))
                .fold(f64::INFINITY, f64::min)
        };
        let f_ds = kernel(nearest(at), p.theta_ds_m);
        let f_sc = centroid.map_or(0.0, |c| 1.0 - kernel(nearest(c), p.theta_sc_m));
        p.w_ca * f_ca + p.w_ds * f_ds + p.w_sc * f_sc
    }

    /// One added sensor's pose by CMA-ES (`inner_search = "cmaes"`): (x, y) over the sensor
    /// areas' bounding box and pitch over its range by reflection at the bounds, yaw periodic;
    /// a position outside every sensor area ranks below every one inside, by its distance. The
    /// first run starts at a uniform point of the areas (from `rng`), restarts (IPOP) anywhere
    /// in the box. Returns the best, its hits, and the generations run (its "epochs").
    #[allow(clippy::type_complexity)]
    fn cmaes_sensor(
        &self,
        p: &EsParams,
        field: Option<&TauField>,
        covered: &[bool],
        placed: &[EsSensor],
        rng: &mut Pcg64,
    ) -> Result<(Option<(f64, Individual, View)>, usize)> {
        use crate::optimize::cmaes::{self, CmaesOutcome, CmaesParams, Restarts, reflect01};
        let (lo, hi) = self.areas_box();
        let [pl, ph] = self.pitch_range_deg.unwrap_or(p.pitch_range_deg);
        let ind_of = |u: &[f64]| Individual {
            x: lo[0] + (hi[0] - lo[0]) * reflect01(u[0]),
            y: lo[1] + (hi[1] - lo[1]) * reflect01(u[1]),
            pitch: pl + (ph - pl) * reflect01(u[2]),
            yaw: 360.0 * u[3].rem_euclid(1.0) - 180.0,
        };
        let start = self.random(rng, p)?;
        let unit = |v: f64, a: f64, b: f64| if b > a { (v - a) / (b - a) } else { 0.5 };
        let x0 = vec![
            unit(start.x, lo[0], hi[0]),
            unit(start.y, lo[1], hi[1]),
            unit(start.pitch, pl, ph),
            (start.yaw + 180.0) / 360.0,
        ];
        let f = |xs: &[Vec<f64>]| -> Vec<f64> {
            xs.par_iter()
                .map(|u| {
                    let ind = ind_of(u);
                    if !self.in_areas(ind.x, ind.y) {
                        let d = crate::optimize::pose_cmaes::distance_to_areas(
                            self.sensor_areas,
                            [ind.x, ind.y],
                        );
                        return 1e12 + d;
                    }
                    let pose = self.pose(&ind, p);
                    let view = self.view(&pose, p, field);
                    -self.fitness(&view, &pose, covered, placed, p)
                })
                .collect()
        };
        let params = CmaesParams {
            population: None,
            sigma0: 0.3,
            restarts: Restarts::Ipop,
            evaluations: p.inner_evaluations,
            ftarget: None,
            // Fitness is counted in cells: a hundredth of one is flat.
            tolfun: 0.01,
            tolx: 1e-6,
            restart_box: [0.0, 1.0],
            restart_at_best: false,
            active: true,
            seed: p.seed.wrapping_add(placed.len() as u64),
        };
        let r = match cmaes::minimize(&x0, &params, None, f, |_| {}, |_| true) {
            CmaesOutcome::Done(r) => r,
            CmaesOutcome::Stopped(_) => return Ok((None, 0)),
        };
        let ind = ind_of(&r.x);
        if r.f >= 1e12 || !self.in_areas(ind.x, ind.y) {
            return Ok((None, r.history.len()));
        }
        let pose = self.pose(&ind, p);
        let view = self.view(&pose, p, field);
        Ok((Some((-r.f, ind, view)), r.history.len()))
    }

    fn evaluate(
        &self,
        pop: &[Individual],
        field: Option<&TauField>,
        covered: &[bool],
        placed: &[EsSensor],
        p: &EsParams,
    ) -> Vec<(f64, View)> {
        pop.par_iter()
            .map(|i| {
                let pose = self.pose(i, p);
                let view = self.view(&pose, p, field);
                (self.fitness(&view, &pose, covered, placed, p), view)
            })
            .collect()
    }

    /// The largest field of view of one sensor of the model on a flat, empty ground, mounted
    /// at its height over the ground at the middle of the target grid: its area (the alpha
    /// shape of its ground hits) at every whole degree of its pitch range and at both limits,
    /// the largest kept (the paper's one reference for relative coverage). Returns the area
    /// in m^2 and its pitch.
    fn flat_reference_fov_m2(&self, p: &EsParams) -> Result<(f64, f64)> {
        let g = self.grid;
        let (cx, cy) = (
            g.origin[0] + g.dims[0] as f64 * g.cell_m / 2.0,
            g.origin[1] + g.dims[1] as f64 * g.cell_m / 2.0,
        );
        let [pl, ph] = self.pitch_range_deg.unwrap_or(p.pitch_range_deg);
        let mut pitches: Vec<f64> = (pl.ceil() as i64..=ph.floor() as i64)
            .map(|d| d as f64)
            .collect();
        pitches.extend([pl, ph]);
        let pose = |pitch: f64| {
            self.pose(
                &Individual {
                    x: cx,
                    y: cy,
                    pitch,
                    yaw: 0.0,
                },
                p,
            )
        };
        let flat = self.flat_ground(&pose(pl))?;
        let best = pitches
            .par_iter()
            .map(|&pitch| {
                let hits = ground_hits(&flat, self.beams, &pose(pitch), g);
                (hits.fov(g).area_m2(), pitch)
            })
            .collect::<Vec<_>>()
            .into_iter()
            .fold((0.0, pl), |a, b| if b.0 > a.0 { b } else { a });
        Ok(best)
    }

    /// Covered grid area on the site over covered grid area on a flat empty ground at the
    /// sensor's local ground height.
    fn relative_coverage(&self, view: &View, pose: &Pose, p: &EsParams) -> Result<f64> {
        let chi = self.chi_per_m2.unwrap_or(p.chi_per_m2);
        let flat = self.flat_ground(pose)?;
        let on_flat = ground_hits(&flat, self.beams, pose, self.grid);
        let count = |c: &[bool]| c.iter().filter(|c| **c).count() as f64;
        let flat_area = count(&on_flat.covered(self.grid, chi, p.coverage_test));
        Ok(if flat_area > 0.0 {
            count(&view.covered) / flat_area
        } else {
            0.0
        })
    }

    /// The median of chi(i) over the target cells `view` covers, and the share of them at the
    /// cap of `chi_score = "capped"` (0 for `"log"`, which has none).
    fn chi_stats(&self, view: &View, p: &EsParams) -> (f64, f64) {
        let mut chis: Vec<f64> = (0..view.covered.len())
            .filter(|&c| view.covered[c] && self.grid.target[c])
            .map(|c| self.chi_of(view.hits.counts[c], p))
            .collect();
        if chis.is_empty() {
            return (0.0, 0.0);
        }
        chis.sort_by(f64::total_cmp);
        let at_cap = match p.chi_score {
            ChiScore::Log => 0.0,
            ChiScore::Capped => {
                chis.iter().filter(|&&c| c >= p.chi_cap - 1e-12).count() as f64 / chis.len() as f64
            }
        };
        (chis[chis.len() / 2], at_cap)
    }

    /// The site's space emptied but for one layer of ground at the local ground height under
    /// `pose`.
    fn flat_ground(&self, pose: &Pose) -> Result<OccupancySpace> {
        let mut flat = OccupancySpace::empty(*self.space.spec())?;
        let ground = (self.ground_z)(pose.x, pose.y) - self.space.voxel_m() / 2.0;
        let [w, d, _] = flat.dims();
        if let Some(v) =
            self.space
                .voxel_of([self.space.spec().min[0], self.space.spec().min[1], ground])
        {
            for i in 0..w {
                for j in 0..d {
                    flat.set_weighted([i, j, v[2]]);
                }
            }
        }
        Ok(flat)
    }

    /// Adds sensors until the goal or the sensor limit, then clusters them onto masts.
    /// `progress(sensors_placed, coverage)` is called after each sensor.
    ///
    /// # Errors
    /// [`Error::InvalidField`] when there is no sensor area or target cell.
    pub fn run(&self, p: &EsParams, progress: impl FnMut(usize, f64)) -> Result<EsResult> {
        self.run_resumable(p, None, progress, |_| true)?
            .ok_or_else(|| Error::field("optimize", "the run stopped before its end"))
    }

    /// [`Problem::run`] that hands `on_epoch` its state before every epoch and stops, returning
    /// `None`, when `on_epoch` returns `false`; `resume` continues from such a state. A resumed
    /// run gives exactly the result of the uninterrupted one (the generator's state is part
    /// of the checkpoint; the population's scores are recomputed).
    ///
    /// # Errors
    /// As [`Problem::run`]; [`Error::InvalidField`] (`checkpoint`) when `resume` belongs to
    /// another target grid.
    pub fn run_resumable(
        &self,
        p: &EsParams,
        resume: Option<EsCheckpoint>,
        mut progress: impl FnMut(usize, f64),
        mut on_epoch: impl FnMut(&EsCheckpoint) -> bool,
    ) -> Result<Option<EsResult>> {
        if self.sensor_areas.is_empty() {
            return Err(Error::field(
                "sensor_areas",
                "give at least one polygon where masts may stand",
            ));
        }
        let n_target = self.grid.target_cells();
        if n_target == 0 {
            return Err(Error::field(
                "target_areas",
                "the target polygons hold no cell centre; use smaller cells or larger polygons",
            ));
        }
        let cells = self.grid.target.len();
        let (mut rng, mut covered, mut placed, mut current) = start(p, resume, cells)?;
        let field = (p.fitness == EsFitness::Paper && p.tau == Tau::Grid)
            .then(|| TauField::new(self.grid, p.theta_m));
        let field = field.as_ref();
        let fraction = |covered: &[bool]| {
            covered
                .iter()
                .zip(&self.grid.target)
                .filter(|(c, t)| **c && **t)
                .count() as f64
                / n_target as f64
        };
        loop {
            let resumed = current.is_some();
            // CMA-ES: one checkpoint before each added sensor; its search, seeded by the
            // sensor's number, is run again whole on resume.
            let (best, epochs) = if p.inner_search == InnerSearch::Cmaes {
                if current.take().is_none() {
                    if fraction(&covered) >= p.goal || placed.len() >= p.max_sensors {
                        break;
                    }
                    let state = EsCheckpoint {
                        rng: rng.clone(),
                        cells,
                        covered: (0..cells as u32).filter(|&i| covered[i as usize]).collect(),
                        placed: placed.clone(),
                        pop: Vec::new(),
                        best: None,
                        epochs: 0,
                    };
                    if !on_epoch(&state) {
                        return Ok(None);
                    }
                }
                self.cmaes_sensor(p, field, &covered, &placed, &mut rng)?
            } else {
                let (mut pop, best_so_far, mut epochs) = match current.take() {
                    Some(state) => state,
                    None => {
                        if fraction(&covered) >= p.goal || placed.len() >= p.max_sensors {
                            break;
                        }
                        let pop: Vec<Individual> = (0..p.mu)
                            .map(|_| self.random(&mut rng, p))
                            .collect::<Result<_>>()?;
                        (pop, None, 0)
                    }
                };
                let mut scored = self.evaluate(&pop, field, &covered, &placed, p);
                // The best so far, its hits walked again (the checkpoint keeps its pose only).
                let mut best: Option<(f64, Individual, View)> = match best_so_far {
                    None => None,
                    Some((f, ind)) => self
                        .evaluate(&[ind], field, &covered, &placed, p)
                        .pop()
                        .map(|(_, view)| (f, ind, view)),
                };
                let mut skip_checkpoint = resumed;
                loop {
                    if !skip_checkpoint {
                        let state = EsCheckpoint {
                            rng: rng.clone(),
                            cells,
                            covered: (0..cells as u32).filter(|&i| covered[i as usize]).collect(),
                            placed: placed.clone(),
                            pop: pop.clone(),
                            best: best.as_ref().map(|b| (b.0, b.1)),
                            epochs,
                        };
                        if !on_epoch(&state) {
                            return Ok(None);
                        }
                    }
                    skip_checkpoint = false;
                    epochs += 1;
                    let mut order: Vec<usize> = (0..pop.len()).collect();
                    order.sort_by(|&a, &b| scored[b].0.total_cmp(&scored[a].0));
                    let top = order[0];
                    if best.as_ref().is_none_or(|b| scored[top].0 > b.0) {
                        best = Some((scored[top].0, pop[top], scored[top].1.clone()));
                    }
                    // The survivors: the mu best of the offspring (the whole population when it
                    // holds no more than mu).
                    let fitness: Vec<f64> = order.iter().map(|&i| scored[i].0).collect();
                    if converged(p, &fitness) || epochs >= p.max_epochs {
                        break;
                    }
                    pop = self.offspring(p, &pop, &order, epochs, &mut rng);
                    scored = self.evaluate(&pop, field, &covered, &placed, p);
                }
                (best, epochs)
            };
            let Some((fitness, ind, view)) = best else {
                break;
            };
            let mine = &view.covered;
            let adds = mine
                .iter()
                .zip(&covered)
                .zip(&self.grid.target)
                .any(|((m, c), t)| *m && !*c && *t);
            if !adds {
                // The best new sensor adds no cell: it is not placed, and more would not
                // either.
                break;
            }
            let (chi_median, chi_at_cap) = self.chi_stats(&view, p);
            for (c, m) in covered.iter_mut().zip(mine) {
                *c |= *m;
            }
            let pose = self.pose(&ind, p);
            placed.push(EsSensor {
                pose,
                fitness,
                covered_m2: target_m2(self.grid, &view.covered),
                epochs,
                mast: 0,
                coverage_after: fraction(&covered),
                relative_coverage: self.relative_coverage(&view, &pose, p)?,
                fov_centroid: view.centroid.unwrap_or([ind.x, ind.y]),
                fov_m2: view.fov.area_m2(),
                fov_outline: view.fov.outline().into_iter().next().unwrap_or_default(),
                chi_median,
                chi_at_cap,
            });
            progress(placed.len(), fraction(&covered));
        }
        self.finish(p, placed, fraction(&covered)).map(Some)
    }

    /// The run's result from the sensors it `placed` and the target's share `covered`: the
    /// sensors clustered onto masts, and the paper's criteria.
    fn finish(&self, p: &EsParams, mut placed: Vec<EsSensor>, covered: f64) -> Result<EsResult> {
        let n_target = self.grid.target_cells();
        let positions: Vec<[f64; 2]> = placed.iter().map(|s| [s.pose.x, s.pose.y]).collect();
        let (masts, of) = cluster(&positions, p.mast_radius_m);
        for (s, m) in placed.iter_mut().zip(of) {
            s.mast = m;
        }
        let cell_m2 = self.grid.cell_m * self.grid.cell_m;
        let union_m2 = covered * n_target as f64 * cell_m2;
        let sum_m2: f64 = placed.iter().map(|s| s.covered_m2).sum();
        let n = placed.len().max(1) as f64;
        let (reference_m2, reference_pitch) = self.flat_reference_fov_m2(p)?;
        let fov_m2 = placed.iter().map(|s| s.fov_m2).sum::<f64>() / n;
        let mut warnings: Vec<String> = placed
            .iter()
            .enumerate()
            .filter(|(_, s)| s.fov_m2 <= 0.0)
            .map(|(i, s)| {
                format!(
                    "sensor {} (x {:.2}, y {:.2}, pitch {:.1}): its ground hits hold no field of view (fewer than three, or all in a line); it counts as 0 m^2 in relative_coverage",
                    i + 1,
                    s.pose.x,
                    s.pose.y,
                    s.pose.pitch_deg
                )
            })
            .collect();
        if reference_m2 <= 0.0 && !placed.is_empty() {
            warnings.push(
                "the model has no field of view on flat ground at its mount height over its pitch range (its rays miss the ground): relative_coverage is 0".to_string(),
            );
        }
        Ok(EsResult {
            coverage: covered,
            cluster_ratio: masts.len() as f64 / n,
            overlap_factor: overlap_factor(sum_m2, n_target as f64 * cell_m2),
            overlap_of_covered: overlap_factor(sum_m2, union_m2),
            epochs_per_sensor: placed.iter().map(|s| s.epochs as f64).sum::<f64>() / n,
            relative_coverage: if reference_m2 > 0.0 {
                fov_m2 / reference_m2
            } else {
                0.0
            },
            flat_fov_m2: reference_m2,
            flat_fov_pitch_deg: reference_pitch,
            warnings,
            relative_coverage_per_pose: placed.iter().map(|s| s.relative_coverage).sum::<f64>() / n,
            target_cells: n_target,
            stalled: covered < p.goal && placed.len() < p.max_sensors,
            masts,
            sensors: placed,
        })
    }

    /// The next epoch's population from `pop` ranked best first (`order`): with truncation,
    /// mu children of parents drawn among the lambda best; as the paper has it, the mu
    /// survivors and the lambda best of them again, each mutated once; the step shrinks by
    /// `sigma_decay` an epoch.
    fn offspring(
        &self,
        p: &EsParams,
        pop: &[Individual],
        order: &[usize],
        epochs: usize,
        rng: &mut Pcg64,
    ) -> Vec<Individual> {
        let sigma = p.sigma_decay.powi(epochs as i32);
        match p.selection {
            EsSelection::Truncation => {
                let parents: Vec<Individual> = order[..p.lambda].iter().map(|&i| pop[i]).collect();
                (0..p.mu)
                    .map(|_| {
                        let parent = parents[rng.random_range(0..parents.len())];
                        self.mutate(&parent, rng, p, sigma)
                    })
                    .collect()
            }
            EsSelection::Paper | EsSelection::Best => {
                // The survivors: the mu best of the offspring (the whole population when it
                // holds no more than mu).
                let survivors = &order[..order.len().min(p.mu)];
                let parents: Vec<Individual> = survivors.iter().map(|&i| pop[i]).collect();
                let again = again(p, parents.len(), rng);
                let mut next: Vec<Individual> = parents
                    .iter()
                    .map(|parent| self.mutate(parent, rng, p, sigma))
                    .collect();
                for &k in &again {
                    next.push(self.mutate(&parents[k], rng, p, sigma));
                }
                next
            }
        }
    }
}

/// Which of the `n` survivors (ranked best first) are mutated a second time: a random
/// `lambda` of them, drawn without replacement from `rng` in the order drawn (the paper's
/// selection), or the `lambda` best (`selection = "best"`).
fn again(p: &EsParams, n: usize, rng: &mut Pcg64) -> Vec<usize> {
    let k = p.lambda.min(n);
    if p.selection == EsSelection::Best {
        return (0..k).collect();
    }
    // A partial Fisher-Yates shuffle: the first k of a uniform permutation.
    let mut idx: Vec<usize> = (0..n).collect();
    for i in 0..k {
        let j = rng.random_range(i..n);
        idx.swap(i, j);
    }
    idx.truncate(k);
    idx
}

/// Whether an epoch's `fitness` (best first) has converged: by the paper's absolute rule, the
/// best and the worst of the offspring within epsilon; by the relative rule, the best and the
/// worst of the mu survivors within epsilon of the best.
fn converged(p: &EsParams, fitness: &[f64]) -> bool {
    let top = fitness[0];
    match p.convergence {
        Convergence::Absolute => top - fitness[fitness.len() - 1] < p.epsilon,
        Convergence::Relative => {
            let worst = fitness[fitness.len().min(p.mu) - 1];
            top.abs() > 0.0 && (top - worst) / top.abs() < p.epsilon
        }
    }
}

/// Where a run starts: from the seed with nothing placed, or from checkpoint `resume` (refused
/// when it belongs to a target grid of another size than `cells`): the generator, the cells
/// covered, the sensors placed, and the population of the sensor in progress.
#[allow(clippy::type_complexity)]
fn start(
    p: &EsParams,
    resume: Option<EsCheckpoint>,
    cells: usize,
) -> Result<(
    Pcg64,
    Vec<bool>,
    Vec<EsSensor>,
    Option<(Vec<Individual>, Option<(f64, Individual)>, usize)>,
)> {
    let Some(c) = resume else {
        return Ok((
            Pcg64::seed_from_u64(p.seed),
            vec![false; cells],
            Vec::new(),
            None,
        ));
    };
    if c.cells != cells || c.covered.iter().any(|&i| i as usize >= cells) {
        return Err(Error::field(
            "checkpoint",
            format!(
                "made for a target grid of {} cells, not this one of {cells}; resume with the same scenario",
                c.cells
            ),
        ));
    }
    let mut covered = vec![false; cells];
    for &i in &c.covered {
        covered[i as usize] = true;
    }
    Ok((c.rng, covered, c.placed, Some((c.pop, c.best, c.epochs))))
}

/// Where an AutoSCOOP run stands before an epoch: enough to continue it exactly
/// ([`Problem::run_resumable`]). Serialisable (JSON keeps the generator's 128-bit state when
/// written directly, not through `serde_json::Value`).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EsCheckpoint {
    rng: Pcg64,
    cells: usize,
    covered: Vec<u32>,
    placed: Vec<EsSensor>,
    pop: Vec<Individual>,
    best: Option<(f64, Individual)>,
    epochs: usize,
}

impl EsCheckpoint {
    /// The sensors placed so far.
    pub fn placed(&self) -> &[EsSensor] {
        &self.placed
    }

    /// The epochs the sensor in progress has run.
    pub fn epochs(&self) -> usize {
        self.epochs
    }
}

/// The centroid of ground hits, if any.
fn hits_centroid(points: &[[f64; 2]]) -> Option<[f64; 2]> {
    (!points.is_empty()).then(|| {
        let n = points.len() as f64;
        [
            points.iter().map(|h| h[0]).sum::<f64>() / n,
            points.iter().map(|h| h[1]).sum::<f64>() / n,
        ]
    })
}

/// The overlap factor: the sum of the sensors' covered areas over `area_m2` (the whole target
/// for the paper's; 0 for no area).
pub fn overlap_factor(sum_m2: f64, area_m2: f64) -> f64 {
    if area_m2 > 0.0 { sum_m2 / area_m2 } else { 0.0 }
}

fn distance_to_target(g: &GroundGrid, p: [f64; 2], max_m: f64) -> f64 {
    // The distance to the nearest target cell centre, searched in growing rings of cells, or
    // infinity when none lies within `max_m`.
    let (ci, cj) = (
        ((p[0] - g.origin[0]) / g.cell_m).floor() as i64,
        ((p[1] - g.origin[1]) / g.cell_m).floor() as i64,
    );
    let (w, d) = (g.dims[0] as i64, g.dims[1] as i64);
    let mut best = f64::INFINITY;
    let max_r = (w.max(d) + ci.abs().max(cj.abs())).min((max_m / g.cell_m).ceil() as i64 + 1);
    for r in 0..=max_r {
        if best < (r as f64 - 1.0) * g.cell_m {
            break;
        }
        for i in (ci - r)..=(ci + r) {
            for j in (cj - r)..=(cj + r) {
                if (i - ci).abs() != r && (j - cj).abs() != r {
                    continue;
                }
                if i < 0 || j < 0 || i >= w || j >= d || !g.target[(i + w * j) as usize] {
                    continue;
                }
                let c = [
                    g.origin[0] + (i as f64 + 0.5) * g.cell_m,
                    g.origin[1] + (j as f64 + 0.5) * g.cell_m,
                ];
                best = best.min(((c[0] - p[0]).powi(2) + (c[1] - p[1]).powi(2)).sqrt());
            }
        }
    }
    if best > max_m { f64::INFINITY } else { best }
}

/// Single-linkage clustering: points within `radius` of each other, transitively, share a
/// mast at their centroid. Returns the masts and each point's mast.
pub fn cluster(points: &[[f64; 2]], radius: f64) -> (Vec<[f64; 2]>, Vec<usize>) {
    let n = points.len();
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            p[i] = p[p[i]];
            i = p[i];
        }
        i
    }
    for i in 0..n {
        for j in i + 1..n {
            let d = ((points[i][0] - points[j][0]).powi(2) + (points[i][1] - points[j][1]).powi(2))
                .sqrt();
            if d <= radius {
                let (a, b) = (root(&mut parent, i), root(&mut parent, j));
                if a != b {
                    parent[b.max(a)] = a.min(b);
                }
            }
        }
    }
    let mut mast_of_root = vec![usize::MAX; n];
    let mut masts: Vec<([f64; 2], usize)> = Vec::new();
    let mut of = vec![0; n];
    for i in 0..n {
        let r = root(&mut parent, i);
        if mast_of_root[r] == usize::MAX {
            mast_of_root[r] = masts.len();
            masts.push(([0.0, 0.0], 0));
        }
        let m = mast_of_root[r];
        masts[m].0[0] += points[i][0];
        masts[m].0[1] += points[i][1];
        masts[m].1 += 1;
        of[i] = m;
    }
    (
        masts
            .into_iter()
            .map(|(s, k)| [s[0] / k as f64, s[1] / k as f64])
            .collect(),
        of,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mutants_never_leave_the_sensor_areas_or_pitch_limits() {
        let (space, beams, grid) = small_problem(vec![[10.0, 10.0], [30.0, 10.0], [30.0, 30.0]]);
        // An L-shaped area and a small square apart from it.
        let areas = vec![
            vec![
                [0.0, 0.0],
                [10.0, 0.0],
                [10.0, 2.0],
                [2.0, 2.0],
                [2.0, 10.0],
                [0.0, 10.0],
            ],
            vec![[35.0, 35.0], [37.0, 35.0], [37.0, 37.0], [35.0, 37.0]],
        ];
        let ground = |_: f64, _: f64| 0.0;
        let problem = Problem {
            space: &space,
            ground_z: &ground,
            grid: &grid,
            sensor_areas: &areas,
            beams: &beams,
            mount_height_m: None,
            pitch_range_deg: Some([31.0, 70.0]),
            chi_per_m2: None,
        };
        let p = EsParams {
            sigma_xy_m: 6.0,
            sigma_pitch_deg: 40.0,
            ..EsParams::default()
        };
        let mut rng = Pcg64::seed_from_u64(3);
        for _ in 0..200 {
            let mut ind = problem.random(&mut rng, &p).unwrap();
            for _ in 0..50 {
                ind = problem.mutate(&ind, &mut rng, &p, 1.0);
                assert!(
                    areas.iter().any(|a| inside(a, [ind.x, ind.y])),
                    "({}, {})",
                    ind.x,
                    ind.y
                );
                assert!((31.0..=70.0).contains(&ind.pitch));
                assert!((-180.0..180.0).contains(&ind.yaw));
            }
        }
    }

    #[test]
    fn tau_per_grid_point_on_a_hand_computed_grid() {
        // A target of two 1 m cells, (0..2) x (0..1); theta 1 m, so 8 cells of margin.
        let grid =
            GroundGrid::from_polygons(&[vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]], 1.0)
                .unwrap();
        assert_eq!(grid.target, vec![true, true]);
        let f = TauField::new(&grid, 1.0);
        assert_eq!((f.margin, f.grid.dims), (8, [18, 17]));
        let w = |x: f64, y: f64| f.weight[f.grid.cell_of(x, y).unwrap()];
        // Target cells score 0; the cell right of them 1 m from (1.5, 0.5), the one above and
        // right sqrt 2, the one two above and left of (0.5, 0.5) sqrt 5.
        assert_eq!(w(0.5, 0.5), 0.0);
        assert!((w(2.5, 0.5) - (-0.5f64).exp()).abs() < 1e-12);
        assert!((w(2.5, 1.5) - (-1.0f64).exp()).abs() < 1e-12);
        assert!((w(-0.5, 2.5) - (-2.5f64).exp()).abs() < 1e-12);
        // The distance transform against the brute force, everywhere.
        let [fw, fh] = f.grid.dims;
        for j in 0..fh {
            for i in 0..fw {
                let c = [
                    f.grid.origin[0] + i as f64 + 0.5,
                    f.grid.origin[1] + j as f64 + 0.5,
                ];
                let d2 = [[0.5, 0.5], [1.5, 0.5]]
                    .iter()
                    .map(|t: &[f64; 2]| (t[0] - c[0]).powi(2) + (t[1] - c[1]).powi(2))
                    .fold(f64::INFINITY, f64::min);
                let in_target = c[1] > 0.0 && c[1] < 1.0 && c[0] > 0.0 && c[0] < 2.0;
                let want = if in_target { 0.0 } else { (-d2 / 2.0).exp() };
                assert!((f.weight[i + fw * j] - want).abs() < 1e-12, "({i}, {j})");
            }
        }
        // A field of view over (2..4) x (0..2): its cells (2.5|3.5, 0.5|1.5) are outside the
        // target, at squared distances 1, 2, 4, 5: tau is the sum of their four weights.
        let fov = Fov::of(
            &[[2.0, 0.0], [4.0, 0.0], [4.0, 2.0], [2.0, 2.0], [3.0, 1.0]],
            2.0,
        );
        // (Each of those centres lies on an edge of two of its triangles: marked twice, counted
        // once.)
        let marked = fov.cells_of(&f.grid);
        let tau: f64 = marked
            .iter()
            .zip(&f.weight)
            .filter(|(m, _)| **m)
            .map(|(_, w)| w)
            .sum();
        let want: f64 = [1.0f64, 2.0, 4.0, 5.0]
            .iter()
            .map(|d2| (-d2 / 2.0).exp())
            .sum();
        assert!((tau - want).abs() < 1e-12, "{tau} vs {want}");
    }

    /// An empty 40 x 40 m space, a small camera model and the grid of `target`.
    fn small_problem(target: Vec<[f64; 2]>) -> (OccupancySpace, Beams, GroundGrid) {
        use crate::grid::SpaceSpec;
        let space = OccupancySpace::empty(SpaceSpec {
            min: [0.0, 0.0, 0.0],
            max: [40.0, 40.0, 4.0],
            voxel_m: 0.5,
        })
        .unwrap();
        let text = "name='c'\nkind='camera'\nrange_m=10\nhorizontal_fov_deg=60\nvertical_fov_deg=40\nsample_rays=16\n";
        let beams = Beams::new(
            &crate::sensor::SensorModel::from_toml_str(text, std::path::Path::new("c.toml"))
                .unwrap(),
        );
        let grid = GroundGrid::from_polygons(&[target], 1.0).unwrap();
        (space, beams, grid)
    }

    #[test]
    fn f_sc_measures_from_the_centroid_of_the_fov_area() {
        let (space, beams, grid) =
            small_problem(vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]);
        let areas = vec![vec![[0.0, 0.0], [40.0, 0.0], [40.0, 40.0], [0.0, 40.0]]];
        let ground = |_: f64, _: f64| 0.0;
        let problem = Problem {
            space: &space,
            ground_z: &ground,
            grid: &grid,
            sensor_areas: &areas,
            beams: &beams,
            mount_height_m: None,
            pitch_range_deg: None,
            chi_per_m2: Some(1.0),
        };
        // A hand-made field of view: the triangle (0, 0), (3, 0), (0, 3), whose area's
        // centroid is (1, 1); its hits crowd one corner, so their centroid is elsewhere.
        let points = vec![
            [0.0, 0.0],
            [3.0, 0.0],
            [0.0, 3.0],
            [2.9, 0.1],
            [2.9, 0.05],
            [2.8, 0.1],
        ];
        let fov = Fov::of(&points, 3.0);
        assert_eq!(fov.centroid(), Some([1.0, 1.0]));
        let mut counts = vec![0u32; 16];
        for p in &points {
            counts[grid.cell_of(p[0], p[1]).unwrap()] += 1;
        }
        let covered = fov.cells_of(&grid);
        let view = View {
            hits: GroundHits { counts, points },
            covered: covered.clone(),
            tau: 0.0,
            centroid: fov.centroid(),
            fov,
        };
        // One placed sensor standing on the centroid: f_sc's kernel is 1, so f_sc = f_ca; one
        // 10 m away scales it by exp(-1/2).
        let placed_at = |x: f64, y: f64| EsSensor {
            pose: Pose {
                x,
                y,
                z: 7.0,
                roll_deg: 0.0,
                pitch_deg: 40.0,
                yaw_deg: 0.0,
            },
            fitness: 1.0,
            covered_m2: 1.0,
            epochs: 1,
            mast: 0,
            coverage_after: 0.1,
            fov_outline: Vec::new(),
            fov_m2: 1.0,
            fov_centroid: [x, y],
            chi_median: 1.0,
            chi_at_cap: 0.0,
            relative_coverage: 1.0,
        };
        let p = EsParams::default();
        let none = vec![false; 16];
        let pose = Pose {
            x: 30.0,
            y: 30.0,
            z: 7.0,
            roll_deg: 0.0,
            pitch_deg: 40.0,
            yaw_deg: 0.0,
        };
        let f_ca = problem.fitness(&view, &pose, &none, &[], &p);
        // chi(i) = log2(1 + n): the cells the triangle holds, each by its hits.
        let want: f64 = (0..16)
            .filter(|&c| covered[c])
            .map(|c| (1.0 + view.hits.counts[c] as f64).log2())
            .sum();
        assert!((f_ca - want).abs() < 1e-12, "{f_ca} vs {want}");
        let f_ds = |s: &EsSensor| {
            (-((s.pose.x - 30.0f64).powi(2) + (s.pose.y - 30.0f64).powi(2)) / 200.0).exp()
        };
        let on = placed_at(1.0, 1.0);
        let got = problem.fitness(&view, &pose, &none, std::slice::from_ref(&on), &p);
        let want = f_ca + 0.5 * f_ca * f_ds(&on) + 2.5 * f_ca;
        assert!((got - want).abs() < 1e-9, "{got} vs {want}");
        let off = placed_at(11.0, 1.0);
        let got = problem.fitness(&view, &pose, &none, std::slice::from_ref(&off), &p);
        let want = f_ca + 0.5 * f_ca * f_ds(&off) + 2.5 * f_ca * (-0.5f64).exp();
        assert!((got - want).abs() < 1e-9, "{got} vs {want}");
        // The earlier reading measures from the hits' centroid, not (1, 1).
        let hits_c = hits_centroid(&view.hits.points).unwrap();
        assert!((hits_c[0] - 1.93).abs() < 0.01, "{hits_c:?}");
    }

    #[test]
    fn the_random_lambda_is_seeded_and_drawn_without_replacement() {
        let p = EsParams::default();
        let draw = |seed: u64| again(&p, 40, &mut Pcg64::seed_from_u64(seed));
        let a = draw(7);
        assert_eq!(a, draw(7), "the same seed, the same lambda");
        assert_ne!(a, draw(8));
        assert_eq!(a.len(), 20);
        let mut sorted = a.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), 20, "distinct: {a:?}");
        assert!(a.iter().all(|&k| k < 40));
        assert_ne!(sorted, (0..20).collect::<Vec<_>>(), "not the best 20");
        // Over many epochs every survivor is drawn about lambda / mu = half of the time.
        let mut rng = Pcg64::seed_from_u64(1);
        let mut times = [0usize; 40];
        for _ in 0..4000 {
            for k in again(&p, 40, &mut rng) {
                times[k] += 1;
            }
        }
        assert!(
            times.iter().all(|&t| (1800..2200).contains(&t)),
            "{times:?}"
        );
        // `selection = "best"`: the lambda best; fewer survivors than lambda: all of them.
        let best = EsParams {
            selection: EsSelection::Best,
            ..EsParams::default()
        };
        assert_eq!(again(&best, 40, &mut rng), (0..20).collect::<Vec<_>>());
        assert_eq!(again(&p, 5, &mut rng).len(), 5);
    }

    #[test]
    fn each_reading_is_a_key_and_a_wrong_word_is_refused_by_name() {
        let t = |s: &str| s.parse::<toml::Table>().unwrap();
        let earlier = t(
            "coverage_test = \"density\"\nchi_score = \"capped\"\ntau = \"mean\"\ncentroid = \"hits\"\nseamless = \"fov\"",
        );
        let opt = t("selection = \"best\"\nconvergence = \"absolute\"\ninner_search = \"cmaes\"");
        let p = EsParams::from_tables(Some(&earlier), Some(&opt)).unwrap();
        assert_eq!(
            (p.coverage_test, p.chi_score, p.tau, p.centroid, p.seamless),
            (
                CoverageTest::Density,
                ChiScore::Capped,
                Tau::Mean,
                Centroid::Hits,
                Seamless::Fov
            )
        );
        assert_eq!(
            (p.selection, p.convergence, p.inner_search),
            (EsSelection::Best, Convergence::Absolute, InnerSearch::Cmaes)
        );
        let d = EsParams::default();
        assert_eq!(
            (d.coverage_test, d.chi_score, d.tau, d.centroid, d.selection),
            (
                CoverageTest::Alpha,
                ChiScore::Log,
                Tau::Grid,
                Centroid::Area,
                EsSelection::Paper
            )
        );
        let e = EsParams::from_tables(Some(&t("tau = \"grids\"")), None).unwrap_err();
        assert!(
            e.to_string().contains("objective.tau") && e.to_string().contains("\"grid\""),
            "{e}"
        );
        let e = EsParams::from_tables(Some(&t("coverage_test = 1")), None).unwrap_err();
        assert!(e.to_string().contains("objective.coverage_test"), "{e}");
    }

    #[test]
    fn the_overlap_factor_divides_by_the_whole_target() {
        // The paper's figures: 17,221 m^2 of target, 1.31 -> 22,560 m^2 covered in sum.
        assert!((overlap_factor(22_559.5, 17_221.0) - 1.31).abs() < 1e-4);
        // Two sensors of 300 and 200 m^2 sharing 100 on a target of 800: 500 / 800 of the
        // target, 500 / 400 of the covered union.
        assert_eq!(overlap_factor(500.0, 800.0), 0.625);
        assert_eq!(overlap_factor(500.0, 400.0), 1.25);
        assert_eq!(overlap_factor(1.0, 0.0), 0.0);
    }

    #[test]
    fn clustering_joins_chains_within_the_radius() {
        let pts = [
            [0.0, 0.0],
            [1.0, 0.0],
            [2.0, 0.0],
            [10.0, 0.0],
            [10.5, 0.0],
            [30.0, 0.0],
        ];
        let (masts, of) = cluster(&pts, 1.2);
        assert_eq!(masts.len(), 3);
        assert_eq!(of, vec![0, 0, 0, 1, 1, 2]);
        assert_eq!(masts[0], [1.0, 0.0]);
        assert_eq!(masts[1], [10.25, 0.0]);
        let (m, _) = cluster(&pts, 0.0);
        assert_eq!(m.len(), 6);
        assert!(cluster(&[], 1.0).0.is_empty());
    }
}
