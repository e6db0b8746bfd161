//! CMA-ES, the covariance matrix adaptation evolution strategy (Hansen, "The CMA Evolution
//! Strategy: A Tutorial", arXiv:1604.00772, and his reference `purecma.py`), with IPOP and BIPOP
//! restarts (Auger & Hansen 2005; Hansen 2009), within a budget of evaluations.
//!
//! It minimises `f: R^n -> R`. Each generation samples `lambda` points `x = m + sigma B D z`,
//! `z ~ N(0, I)`, ranks them, and updates:
//!
//! - the mean `m` by the weighted recombination of the `mu = lambda / 2` best;
//! - the evolution paths `p_sigma` (conjugate, through `C^-1/2`) and `p_c` (with the `h_sigma`
//!   stall of a long `p_sigma`);
//! - the covariance `C` by the **rank-one** update (`c_1 p_c p_c^T`) and the **rank-mu**
//!   update (`c_mu sum w_i y_i y_i^T`) over all `lambda` points: **active CMA** (pycma's
//!   default `CMA_active`), in which the worse half has negative weights, each scaled by
//!   `n / |C^-1/2 y_i|^2` (the tutorial's `w°`), so that C shrinks along bad directions;
//! - the step size `sigma` by cumulative step-size adaptation (CSA),
//!   `sigma *= exp(c_sigma / d_sigma (|p_sigma| / E|N(0, I)| - 1))`.
//!
//! The weights and rates are pycma 4.x's (`RecombinationWeights`, `CMAOptions`,
//! `CMAAdaptSigmaCSA`): raw weights `ln((lambda + 1) / 2) - ln i` for `i = 1..lambda`, the
//! positive ones normalised to sum 1, the negative ones scaled to sum `-(1 + c_1 / c_mu)` and
//! limited by `(1 - c_1 - c_mu) / (n c_mu)` and `1 + 2 mu_eff^- / (mu_eff + 2)`;
//! `c_1 = min(1, lambda / 6) 2 / ((n + 1.3)^2 + mu_eff)`,
//! `c_mu = min(1 - c_1, 2 (1/4 + mu_eff + 1 / mu_eff - 2) / ((n + 2)^2 + mu_eff))`,
//! `c_c = (4 + mu_eff / n) / (n + 4 + 2 mu_eff / n)`,
//! `c_sigma = min(1/2, (mu_eff + 2) / (n + mu_eff + 3))`,
//! `d_sigma = 1 + 2 max(0, k sqrt((mu_eff - 1) / (n + 1)) - 1) + c_sigma` with
//! `k = max(1, 3 (1 - 2^(-n / 9)))`; the default population `4 + floor(3 ln n)`. pycma's
//! mirrored sampling applies only below a population of 6 (one dimension) and is left out.
//! `CmaesParams::active = false` gives the non-active update (negative weights zero).
//! `B` and `D` come from an eigendecomposition of `C` (cyclic Jacobi, deterministic) every
//! `lambda / ((c_1 + c_mu) n 10)` evaluations, as `purecma` does.
//!
//! **A run ends** at the first of: the target value (`ftarget`); the budget; `tolfun` (the
//! range of the best values of the last `10 + 30 n / lambda` generations and of the current
//! generation's values below `tolfun`); `tolx` (`sigma` times every `sqrt(C_ii)` and every
//! `|p_c,i|` below `tolx`); a condition number of `C` above 1e14; no effect of a coordinate
//! (adding `0.2 sigma sqrt(C_ii)` leaves `m_i` unchanged); stagnation (the median of the last
//! 20 generations' best values no better than the median of the 20 before them, after
//! `120 + 30 n / lambda` generations). These are pycma's criteria of the same names.
//!
//! **Restarts** (`restarts`): `none` runs once; `ipop` restarts with twice the population
//! after every run that ends before the budget; `bipop` interleaves those large-population runs
//! with small ones (population `lambda_def (lambda_large / (2 lambda_def))^(U^2)`, step size
//! `sigma0 10^(-2U)`, `U` uniform), a small run whenever the small runs have used fewer
//! evaluations than the large ones. The first run starts at `x0`; every restart at a point drawn
//! uniformly in the box `restart_box` (pycma restarts at `x0` unless it is a callable; a random
//! start is what its docs advise for multimodal functions), or with `restart_at_best` at the
//! best point so far.
//!
//! **Determinism.** Every random draw comes from one `Pcg64` seeded with `seed`, in a fixed
//! order (normal deviates by Box-Muller); the caller evaluates a generation's points in any
//! order or in parallel, so a seed gives the same run for any thread count. The whole state
//! serialises ([`CmaesState`]), so a run stopped after any generation resumes exactly.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

/// How CMA-ES restarts (see the module docs).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum Restarts {
    /// One run.
    None,
    /// Restarts with a population twice as large each time.
    Ipop,
    /// Large-population (IPOP) runs interleaved with small ones of smaller step sizes.
    Bipop,
}

impl Restarts {
    /// The name in scenarios: `none`, `ipop`, `bipop`.
    pub fn name(self) -> &'static str {
        match self {
            Restarts::None => "none",
            Restarts::Ipop => "ipop",
            Restarts::Bipop => "bipop",
        }
    }
}

/// CMA-ES parameters.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize, schemars::JsonSchema)]
pub struct CmaesParams {
    /// The first run's population `lambda`; `None` for the default `4 + floor(3 ln n)`.
    pub population: Option<usize>,
    /// The initial step size.
    pub sigma0: f64,
    /// How it restarts.
    pub restarts: Restarts,
    /// The budget of evaluations, all runs together.
    pub evaluations: usize,
    /// Stop when a value at or below this is found.
    pub ftarget: Option<f64>,
    /// The `tolfun` criterion.
    pub tolfun: f64,
    /// The `tolx` criterion.
    pub tolx: f64,
    /// Restarts at a point uniform in this box, per coordinate.
    pub restart_box: [f64; 2],
    /// Restarts at the best point so far instead (a local search that widens its population).
    #[serde(default)]
    pub restart_at_best: bool,
    /// Active CMA: the worse half of each generation enters the covariance update with
    /// negative weights (pycma's `CMA_active`, its default).
    #[serde(default = "active_by_default")]
    pub active: bool,
    /// The seed.
    pub seed: u64,
}

impl Default for CmaesParams {
    fn default() -> Self {
        CmaesParams {
            population: None,
            sigma0: 0.3,
            restarts: Restarts::Ipop,
            evaluations: 1000,
            ftarget: None,
            tolfun: 1e-11,
            tolx: 1e-11,
            restart_box: [0.0, 1.0],
            restart_at_best: false,
            active: true,
            seed: 1,
        }
    }
}

fn active_by_default() -> bool {
    true
}

/// The default population for `n` dimensions, `4 + floor(3 ln n)`.
pub fn default_population(n: usize) -> usize {
    4 + (3.0 * (n.max(1) as f64).ln()).floor() as usize
}

/// One CMA-ES run: the strategy parameters and the state that adapts.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Run {
    n: usize,
    lambda: usize,
    /// A weight per rank, `lambda` of them: positive (summing to 1) for the parents, the first
    /// `lambda / 2`; zero or negative for the rest (zero without active CMA).
    weights: Vec<f64>,
    mueff: f64,
    cc: f64,
    cs: f64,
    c1: f64,
    cmu: f64,
    damps: f64,
    chin: f64,
    /// The mean.
    pub mean: Vec<f64>,
    /// The step size.
    pub sigma: f64,
    /// The covariance, row-major `n x n`.
    c: Vec<f64>,
    pc: Vec<f64>,
    ps: Vec<f64>,
    /// Eigenvectors of `C` (columns, row-major storage) and the square roots of its eigenvalues.
    b: Vec<f64>,
    d: Vec<f64>,
    /// Generations of this run.
    pub generation: usize,
    evals: usize,
    eigen_at: usize,
    /// Each generation's best value.
    bests: Vec<f64>,
}

impl Run {
    /// A run from `x0` with step size `sigma0` and population `lambda`, active (negative
    /// weights for the worse half) or not; the learning rates and weights are pycma's (see the
    /// module docs).
    pub fn new(x0: Vec<f64>, sigma0: f64, lambda: usize, active: bool) -> Run {
        let n = x0.len();
        let nf = n as f64;
        let lambda = lambda.max(2);
        let lf = lambda as f64;
        let mu = lambda / 2;
        // The raw weights ln((lambda + 1) / 2) - ln i, i = 1..lambda: positive for the better
        // half (normalised to sum 1), zero or negative for the rest (normalised alike).
        let raw: Vec<f64> = (1..=lambda)
            .map(|i| ((lf + 1.0) / 2.0).ln() - (i as f64).ln())
            .collect();
        let spos: f64 = raw[..mu].iter().sum();
        let mut weights: Vec<f64> = raw.iter().map(|w| w / spos).collect();
        let mueff = 1.0 / weights[..mu].iter().map(|w| w * w).sum::<f64>();
        let cc = (4.0 + mueff / nf) / (nf + 4.0 + 2.0 * mueff / nf);
        let cs = ((mueff + 2.0) / (nf + mueff + 3.0)).min(0.5);
        let c1 = (lf / 6.0).min(1.0) * 2.0 / ((nf + 1.3).powi(2) + mueff);
        let cmu =
            (1.0 - c1).min(2.0 * (0.25 + mueff + 1.0 / mueff - 2.0) / ((nf + 2.0).powi(2) + mueff));
        let damp_in = (3.0 * (1.0 - 0.5f64.powf(nf / 9.0))).max(1.0);
        let damps = 1.0 + 2.0 * (damp_in * ((mueff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + cs;
        let chin = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        let neg = &mut weights[mu..];
        let sneg: f64 = neg.iter().sum();
        if active && sneg < 0.0 && cmu > 0.0 {
            // pycma's `finalize_negative_weights`: the negative weights sum to -(1 + c1 / cmu)
            // (no decay of C), limited so that C stays positive definite and by
            // 1 + 2 mueff- / (mueff + 2).
            let negs: Vec<f64> = neg.iter().copied().filter(|w| *w < 0.0).collect();
            let mueff_neg =
                negs.iter().sum::<f64>().powi(2) / negs.iter().map(|w| w * w).sum::<f64>();
            let total = (1.0 + c1 / cmu)
                .min((1.0 - c1 - cmu) / cmu / nf)
                .min(1.0 + 2.0 * mueff_neg / (mueff + 2.0));
            let factor = total / sneg.abs();
            neg.iter_mut().for_each(|w| *w *= factor);
        } else {
            neg.iter_mut().for_each(|w| *w = 0.0);
        }
        let mut eye = vec![0.0; n * n];
        for i in 0..n {
            eye[i * n + i] = 1.0;
        }
        Run {
            n,
            lambda,
            weights,
            mueff,
            cc,
            cs,
            c1,
            cmu,
            damps,
            chin,
            mean: x0,
            sigma: sigma0,
            c: eye.clone(),
            pc: vec![0.0; n],
            ps: vec![0.0; n],
            b: eye,
            d: vec![1.0; n],
            generation: 0,
            evals: 0,
            eigen_at: 0,
            bests: Vec::new(),
        }
    }

    /// The population.
    pub fn lambda(&self) -> usize {
        self.lambda
    }

    /// `lambda` new points, drawn from `rng`.
    pub fn ask(&self, rng: &mut Pcg64) -> Vec<Vec<f64>> {
        let n = self.n;
        (0..self.lambda)
            .map(|_| {
                let z: Vec<f64> = (0..n).map(|_| normal(rng)).collect();
                (0..n)
                    .map(|i| {
                        let y: f64 = (0..n).map(|j| self.b[i * n + j] * self.d[j] * z[j]).sum();
                        self.mean[i] + self.sigma * y
                    })
                    .collect()
            })
            .collect()
    }

    /// Updates the run with the values `f` of the points `xs` that [`Run::ask`] gave.
    pub fn tell(&mut self, xs: &[Vec<f64>], f: &[f64]) {
        let n = self.n;
        let mut order: Vec<usize> = (0..xs.len()).collect();
        order.sort_by(|&a, &b| f[a].total_cmp(&f[b]).then(a.cmp(&b)));
        self.evals += xs.len();
        self.generation += 1;
        self.bests.push(f[order[0]]);
        let old = self.mean.clone();
        let mut mean = vec![0.0; n];
        for (w, &k) in self.weights[..self.lambda / 2].iter().zip(&order) {
            for i in 0..n {
                mean[i] += w * xs[k][i];
            }
        }
        self.mean = mean;
        let yw: Vec<f64> = (0..n)
            .map(|i| (self.mean[i] - old[i]) / self.sigma)
            .collect();
        // C^-1/2 y_w = B D^-1 B^T y_w.
        let bty = self.whitened(&yw);
        let cinv_y: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| self.b[i * n + j] * bty[j]).sum())
            .collect();
        let ks = (self.cs * (2.0 - self.cs) * self.mueff).sqrt();
        for i in 0..n {
            self.ps[i] = (1.0 - self.cs) * self.ps[i] + ks * cinv_y[i];
        }
        let ps_norm = self.ps.iter().map(|v| v * v).sum::<f64>().sqrt();
        let hsig =
            ps_norm / (1.0 - (1.0 - self.cs).powi(2 * self.generation as i32)).sqrt() / self.chin
                < 1.4 + 2.0 / (n as f64 + 1.0);
        let h = if hsig { 1.0 } else { 0.0 };
        let kc = (self.cc * (2.0 - self.cc) * self.mueff).sqrt();
        for i in 0..n {
            self.pc[i] = (1.0 - self.cc) * self.pc[i] + h * kc * yw[i];
        }
        let c1a = self.c1 * (1.0 - (1.0 - h) * self.cc * (2.0 - self.cc));
        let keep = 1.0 - c1a - self.cmu * self.weights.iter().sum::<f64>();
        let ys: Vec<Vec<f64>> = order
            .iter()
            .take(self.weights.len())
            .map(|&k| (0..n).map(|i| (xs[k][i] - old[i]) / self.sigma).collect())
            .collect();
        // A negative weight is scaled by n / |C^-1/2 y|^2 (the tutorial's w°, pycma's sampler),
        // which bounds what one bad point can take out of C.
        let scaled: Vec<f64> = self
            .weights
            .iter()
            .zip(&ys)
            .map(|(&w, y)| {
                if w >= 0.0 {
                    return w;
                }
                let bt = self.whitened(y);
                let norm2: f64 = bt.iter().map(|v| v * v).sum();
                w * n as f64 / (norm2.sqrt() + 1e-9).powi(2)
            })
            .collect();
        for i in 0..n {
            for j in 0..=i {
                let mut rank_mu = 0.0;
                for (w, y) in scaled.iter().zip(&ys) {
                    rank_mu += w * y[i] * y[j];
                }
                let v = keep * self.c[i * n + j]
                    + self.c1 * self.pc[i] * self.pc[j]
                    + self.cmu * rank_mu;
                self.c[i * n + j] = v;
                self.c[j * n + i] = v;
            }
        }
        self.sigma *= ((self.cs / self.damps) * (ps_norm / self.chin - 1.0)).exp();
        let every = (self.lambda as f64 / ((self.c1 + self.cmu) * n as f64 * 10.0)).max(1.0);
        if (self.evals - self.eigen_at) as f64 >= every {
            self.eigen_at = self.evals;
            let (vals, vecs) = jacobi_eigen(&self.c, n);
            self.d = vals.iter().map(|v| v.max(1e-300).sqrt()).collect();
            self.b = vecs;
        }
    }

    /// `D^-1 B^T y`: `y` in the eigenbasis of `C`, each coordinate over its standard deviation
    /// (`B` of it gives `C^-1/2 y`; its length is `y`'s Mahalanobis norm).
    fn whitened(&self, y: &[f64]) -> Vec<f64> {
        let n = self.n;
        (0..n)
            .map(|j| (0..n).map(|i| self.b[i * n + j] * y[i]).sum::<f64>() / self.d[j])
            .collect()
    }

    /// Why the run should end, if it should (pycma's criteria; see the module docs).
    pub fn stop(&self, tolfun: f64, tolx: f64, last: &[f64]) -> Option<&'static str> {
        let n = self.n;
        let g = self.bests.len();
        let window = 10 + (30.0 * n as f64 / self.lambda as f64).ceil() as usize;
        if g >= window {
            let recent = self.bests[g - window..].iter().chain(last);
            let (lo, hi) = recent.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
            if hi - lo < tolfun {
                return Some("tolfun");
            }
        }
        let sd = |i: usize| self.sigma * self.c[i * n + i].sqrt();
        if (0..n).all(|i| sd(i) < tolx && self.sigma * self.pc[i].abs() < tolx) {
            return Some("tolx");
        }
        let (dmin, dmax) = self
            .d
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
        if dmax / dmin > 1e7 {
            return Some("conditioncov");
        }
        if (0..n).any(|i| self.mean[i] == self.mean[i] + 0.2 * sd(i)) {
            return Some("noeffectcoord");
        }
        let stag = 120 + (30.0 * n as f64 / self.lambda as f64).ceil() as usize;
        if g >= stag.max(40) {
            let med = |s: &[f64]| {
                let mut v = s.to_vec();
                v.sort_by(f64::total_cmp);
                v[v.len() / 2]
            };
            if med(&self.bests[g - 20..]) >= med(&self.bests[g - 40..g - 20]) {
                return Some("tolstagnation");
            }
        }
        if !self.sigma.is_finite() || self.sigma <= 0.0 {
            return Some("sigma");
        }
        None
    }
}

/// A standard normal deviate by Box-Muller (one of the pair; the order of draws is fixed).
pub(crate) fn normal(rng: &mut Pcg64) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// The eigenvalues and eigenvectors (columns of a row-major `n x n` matrix) of the symmetric
/// matrix `a`, by cyclic Jacobi rotations.
pub fn jacobi_eigen(a: &[f64], n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut m = a.to_vec();
    let mut v = vec![0.0; n * n];
    for i in 0..n {
        v[i * n + i] = 1.0;
    }
    for _sweep in 0..100 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| m[i * n + j] * m[i * n + j])
            .sum();
        let diag: f64 = (0..n).map(|i| m[i * n + i] * m[i * n + i]).sum();
        if off <= 1e-30 * diag.max(1e-300) {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                let apq = m[p * n + q];
                if apq == 0.0 {
                    continue;
                }
                let theta = (m[q * n + q] - m[p * n + p]) / (2.0 * apq);
                let sign = if theta >= 0.0 { 1.0 } else { -1.0 };
                let t = sign / (theta.abs() + (theta * theta + 1.0).sqrt());
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let (mkp, mkq) = (m[k * n + p], m[k * n + q]);
                    m[k * n + p] = c * mkp - s * mkq;
                    m[k * n + q] = s * mkp + c * mkq;
                }
                for k in 0..n {
                    let (mpk, mqk) = (m[p * n + k], m[q * n + k]);
                    m[p * n + k] = c * mpk - s * mqk;
                    m[q * n + k] = s * mpk + c * mqk;
                }
                for k in 0..n {
                    let (vkp, vkq) = (v[k * n + p], v[k * n + q]);
                    v[k * n + p] = c * vkp - s * vkq;
                    v[k * n + q] = s * vkp + c * vkq;
                }
            }
        }
    }
    ((0..n).map(|i| m[i * n + i]).collect(), v)
}

/// One generation's summary.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CmaesGeneration {
    /// Generations so far, all runs together (0 is none).
    pub generation: usize,
    /// The run (0 is the first, then each restart).
    pub run: usize,
    /// Its population.
    pub lambda: usize,
    /// The best value so far.
    pub best: f64,
    /// The mean value of this generation's points.
    pub mean: f64,
    /// The step size after the generation.
    pub sigma: f64,
    /// Evaluations so far.
    pub evaluations: usize,
}

/// How one run ended.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize, schemars::JsonSchema)]
pub struct RunEnd {
    /// Its population.
    pub lambda: usize,
    /// Its generations.
    pub generations: usize,
    /// Its evaluations.
    pub evaluations: usize,
    /// The criterion that ended it (`budget` when the budget ran out).
    pub reason: String,
    /// Its best value.
    pub best: f64,
}

/// Everything a CMA-ES search needs to go on after a generation.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CmaesState {
    /// The random generator.
    pub rng: Pcg64,
    /// The run in progress.
    pub run: Run,
    /// The runs ended so far.
    pub ended: Vec<RunEnd>,
    /// Evaluations so far.
    pub evaluations: usize,
    /// Evaluations of BIPOP's large-population runs and of its small ones.
    pub regime_evaluations: [usize; 2],
    /// Whether the run in progress is a small BIPOP run.
    pub small: bool,
    /// The population of the last large run.
    pub large_lambda: usize,
    /// The best point so far and its value.
    pub best_x: Vec<f64>,
    /// Its value.
    pub best_f: f64,
    /// One entry per generation.
    pub history: Vec<CmaesGeneration>,
}

/// The outcome of a finished search.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CmaesResult {
    /// The best point.
    pub x: Vec<f64>,
    /// Its value.
    pub f: f64,
    /// Evaluations.
    pub evaluations: usize,
    /// How each run ended.
    pub runs: Vec<RunEnd>,
    /// One entry per generation.
    pub history: Vec<CmaesGeneration>,
}

/// How a resumable search ended.
#[derive(Debug, Clone, PartialEq)]
pub enum CmaesOutcome {
    /// It ran to its end.
    Done(CmaesResult),
    /// The checkpoint callback asked it to stop; the state resumes it.
    Stopped(Box<CmaesState>),
}

/// Minimises `f` from `x0` (see the module docs). `f` scores a generation's points (in any
/// order, or in parallel); `progress` is called after every generation, then `checkpoint` with
/// the state, which stops the search when it returns `false`. A search resumed from that state
/// (`start`) gives exactly the result of one that never stopped.
pub fn minimize(
    x0: &[f64],
    params: &CmaesParams,
    start: Option<CmaesState>,
    mut f: impl FnMut(&[Vec<f64>]) -> Vec<f64>,
    mut progress: impl FnMut(&CmaesGeneration),
    mut checkpoint: impl FnMut(&CmaesState) -> bool,
) -> CmaesOutcome {
    let n = x0.len();
    let lambda_def = params.population.unwrap_or_else(|| default_population(n));
    let mut st = start.unwrap_or_else(|| CmaesState {
        rng: Pcg64::seed_from_u64(params.seed),
        run: Run::new(x0.to_vec(), params.sigma0, lambda_def, params.active),
        ended: Vec::new(),
        evaluations: 0,
        regime_evaluations: [0, 0],
        small: false,
        large_lambda: lambda_def,
        best_x: x0.to_vec(),
        best_f: f64::INFINITY,
        history: Vec::new(),
    });
    let reached = |st: &CmaesState| params.ftarget.is_some_and(|t| st.best_f <= t);
    loop {
        let left = params.evaluations.saturating_sub(st.evaluations);
        if left == 0 || reached(&st) {
            let reason = if reached(&st) { "ftarget" } else { "budget" };
            end_run(&mut st, reason);
            return CmaesOutcome::Done(CmaesResult {
                x: st.best_x,
                f: st.best_f,
                evaluations: st.evaluations,
                runs: st.ended,
                history: st.history,
            });
        }
        let mut xs = st.run.ask(&mut st.rng);
        // The last generation evaluates only what the budget leaves, and updates nothing.
        let partial = xs.len() > left;
        xs.truncate(left);
        let fs = f(&xs);
        st.evaluations += xs.len();
        st.regime_evaluations[usize::from(st.small)] += xs.len();
        for (x, &v) in xs.iter().zip(&fs) {
            if v < st.best_f {
                st.best_f = v;
                st.best_x.clone_from(x);
            }
        }
        let reason = if partial {
            None
        } else {
            st.run.tell(&xs, &fs);
            st.run.stop(params.tolfun, params.tolx, &fs)
        };
        st.history.push(CmaesGeneration {
            generation: st.history.len() + 1,
            run: st.ended.len(),
            lambda: st.run.lambda,
            best: st.best_f,
            mean: fs.iter().sum::<f64>() / fs.len().max(1) as f64,
            sigma: st.run.sigma,
            evaluations: st.evaluations,
        });
        progress(&st.history[st.history.len() - 1]);
        if let Some(reason) = reason.filter(|_| !reached(&st)) {
            end_run(&mut st, reason);
            if params.restarts == Restarts::None {
                return CmaesOutcome::Done(CmaesResult {
                    x: st.best_x,
                    f: st.best_f,
                    evaluations: st.evaluations,
                    runs: st.ended,
                    history: st.history,
                });
            }
            restart(&mut st, params, n, lambda_def);
        }
        let over = st.evaluations >= params.evaluations || reached(&st);
        if !over && !checkpoint(&st) {
            return CmaesOutcome::Stopped(Box::new(st));
        }
    }
}

fn end_run(st: &mut CmaesState, reason: &str) {
    let (runs_before, evals_before) = st
        .ended
        .iter()
        .fold((0, 0), |(g, e), r| (g + r.generations, e + r.evaluations));
    let best = st
        .history
        .iter()
        .filter(|h| h.run == st.ended.len())
        .map(|h| h.best)
        .fold(f64::INFINITY, f64::min);
    st.ended.push(RunEnd {
        lambda: st.run.lambda,
        generations: st.history.len() - runs_before,
        evaluations: st.evaluations - evals_before,
        reason: reason.to_string(),
        best,
    });
}

/// The next run of IPOP or BIPOP.
fn restart(st: &mut CmaesState, params: &CmaesParams, n: usize, lambda_def: usize) {
    let [lo, hi] = params.restart_box;
    let best = st.best_x.clone();
    let draw = |rng: &mut Pcg64| -> Vec<f64> {
        if params.restart_at_best {
            return best.clone();
        }
        (0..n)
            .map(|_| lo + (hi - lo) * rng.random::<f64>())
            .collect()
    };
    let [large, small] = st.regime_evaluations;
    if params.restarts == Restarts::Bipop && st.ended.len() >= 2 && small < large {
        let u: f64 = st.rng.random();
        let ratio = (st.large_lambda as f64 / (2.0 * lambda_def as f64)).max(1.0);
        let lambda = ((lambda_def as f64) * ratio.powf(u * u)).floor() as usize;
        let sigma = params.sigma0 * 10f64.powf(-2.0 * u);
        let x0 = draw(&mut st.rng);
        st.run = Run::new(x0, sigma, lambda.max(lambda_def), params.active);
        st.small = true;
    } else {
        st.large_lambda *= 2;
        let x0 = draw(&mut st.rng);
        st.run = Run::new(x0, params.sigma0, st.large_lambda, params.active);
        st.small = false;
    }
}

/// `y` mapped into `[0, 1]` by reflection at the bounds (a triangle wave of period 2): the
/// boundary transformation of the pose searches. It is continuous, the identity inside the
/// box, and reaches both bounds.
pub fn reflect01(y: f64) -> f64 {
    let r = y.rem_euclid(2.0);
    if r <= 1.0 { r } else { 2.0 - r }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere(x: &[f64]) -> f64 {
        x.iter().map(|v| v * v).sum()
    }

    fn rosenbrock(x: &[f64]) -> f64 {
        x.windows(2)
            .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
            .sum()
    }

    fn rastrigin(x: &[f64]) -> f64 {
        10.0 * x.len() as f64
            + x.iter()
                .map(|v| v * v - 10.0 * (std::f64::consts::TAU * v).cos())
                .sum::<f64>()
    }

    /// Evaluations to reach 1e-8 from a uniform start in [-4, 4]^n, sigma0 2, over seeds 1-20:
    /// (how many reached it, the median count).
    fn to_target(f: fn(&[f64]) -> f64, n: usize, restarts: Restarts) -> (usize, usize) {
        to_target_with(f, n, restarts, true)
    }

    fn to_target_with(
        f: fn(&[f64]) -> f64,
        n: usize,
        restarts: Restarts,
        active: bool,
    ) -> (usize, usize) {
        let mut counts = Vec::new();
        for seed in 1..=20 {
            let mut rng = Pcg64::seed_from_u64(1000 + seed);
            let x0: Vec<f64> = (0..n).map(|_| -4.0 + 8.0 * rng.random::<f64>()).collect();
            let p = CmaesParams {
                sigma0: 2.0,
                restarts,
                evaluations: 200_000,
                ftarget: Some(1e-8),
                restart_box: [-4.0, 4.0],
                seed,
                active,
                ..CmaesParams::default()
            };
            let r = match minimize(
                &x0,
                &p,
                None,
                |xs| xs.iter().map(|x| f(x)).collect(),
                |_| {},
                |_| true,
            ) {
                CmaesOutcome::Done(r) => r,
                CmaesOutcome::Stopped(_) => unreachable!(),
            };
            if r.f <= 1e-8 {
                counts.push(r.evaluations);
            }
        }
        counts.sort_unstable();
        let median = counts.get(counts.len() / 2).copied().unwrap_or(usize::MAX);
        (counts.len(), median)
    }

    // pycma 4.6.0 on the same problems, seeds 1-20 (`tools/pycma_reference.py`, output in
    // BENCHMARKS.md): sphere 10-D 20/20, median 1,436 evaluations; Rosenbrock 10-D 18/20, median
    // 5,486; Rastrigin 5-D with IPOP 20/20, median 18,272 (6,835 to 39,167). With active CMA
    // and pycma's rates this implementation takes 1,410, 5,350 (17/20) and 21,176 (BENCHMARKS.md).

    #[test]
    fn sphere_takes_the_evaluations_pycma_takes() {
        let (ok, median) = to_target(sphere, 10, Restarts::None);
        assert_eq!(ok, 20);
        assert!(
            (1_221..=1_651).contains(&median),
            "median {median} (pycma 1,436)"
        );
    }

    #[test]
    fn rosenbrock_takes_about_the_evaluations_pycma_takes() {
        let (ok, median) = to_target(rosenbrock, 10, Restarts::None);
        assert!(ok >= 17, "{ok} of 20 reached 1e-8 (pycma 18)");
        assert!(
            (4_663..=6_309).contains(&median),
            "median {median} (pycma 5,486)"
        );
        // Active CMA is what brings it there: without the negative weights it takes longer.
        let (_, passive) = to_target_with(rosenbrock, 10, Restarts::None, false);
        assert!(
            passive > median,
            "{passive} without active CMA, {median} with"
        );
    }

    #[test]
    fn rastrigin_is_solved_with_restarts_as_pycma_solves_it() {
        for restarts in [Restarts::Ipop, Restarts::Bipop] {
            let (ok, median) = to_target(rastrigin, 5, restarts);
            assert_eq!(ok, 20, "{restarts:?}");
            assert!(
                median <= 2 * 18_272,
                "{restarts:?}: median {median} (pycma IPOP 18,272)"
            );
        }
        // Without restarts CMA-ES with the default population stays in a local optimum.
        let (ok, _) = to_target(rastrigin, 5, Restarts::None);
        assert!(ok < 10, "{ok} of 20 reached 1e-8 without restarts");
    }

    #[test]
    fn a_stopped_search_resumes_to_the_same_result() {
        let p = CmaesParams {
            evaluations: 3_000,
            restart_box: [-4.0, 4.0],
            sigma0: 2.0,
            ..CmaesParams::default()
        };
        let x0 = [3.0, -2.0, 1.0, 0.5];
        let f = |xs: &[Vec<f64>]| xs.iter().map(|x| rastrigin(x)).collect::<Vec<f64>>();
        let whole = minimize(&x0, &p, None, f, |_| {}, |_| true);
        let mut calls = 0;
        let CmaesOutcome::Stopped(st) = minimize(
            &x0,
            &p,
            None,
            f,
            |_| {},
            |_| {
                calls += 1;
                calls < 25
            },
        ) else {
            panic!("did not stop")
        };
        // Through JSON, as a checkpoint file holds it.
        let st: CmaesState = serde_json::from_str(&serde_json::to_string(&st).unwrap()).unwrap();
        let resumed = minimize(&x0, &p, Some(st), f, |_| {}, |_| true);
        assert_eq!(whole, resumed);
        let CmaesOutcome::Done(r) = whole else {
            panic!()
        };
        assert_eq!(r.evaluations, 3_000, "the budget is used exactly");
        assert!(r.runs.len() > 1, "IPOP restarted");
        assert!(r.runs.windows(2).all(|w| w[1].lambda >= w[0].lambda));
    }

    #[test]
    fn reflection_keeps_points_in_the_box_and_reaches_its_bounds() {
        assert_eq!(reflect01(0.25), 0.25);
        assert_eq!(reflect01(1.25), 0.75);
        assert_eq!(reflect01(-0.25), 0.25);
        assert_eq!(reflect01(2.0), 0.0);
        assert_eq!(reflect01(1.0), 1.0);
        for k in -100..100 {
            let v = reflect01(k as f64 * 0.137);
            assert!((0.0..=1.0).contains(&v));
        }
    }

    #[test]
    fn jacobi_diagonalises_a_symmetric_matrix() {
        let a = [4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 1.0];
        let (vals, v) = jacobi_eigen(&a, 3);
        for k in 0..3 {
            for i in 0..3 {
                let av: f64 = (0..3).map(|j| a[i * 3 + j] * v[j * 3 + k]).sum();
                assert!((av - vals[k] * v[i * 3 + k]).abs() < 1e-12);
            }
        }
    }
}
