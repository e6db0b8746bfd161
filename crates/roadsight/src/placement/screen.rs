//! The coarse screen of a placement search: candidate poses scored on a coarser occupancy
//! space (each voxel `voxel_factor` times the edge, built from the same map) and with fewer
//! beams ([`coarse_model`]: `azimuth_factor` times a spinning lidar's azimuth step, a solid-state
//! lidar's columns, a camera's rays or a radar's angular step), and how far that ranking agrees
//! with the full one ([`agreement`]: Spearman's rank correlation over the same poses) at what
//! cost (the time to score them both ways).
//!
//! A screen only ranks: the poses it keeps are scored again at full resolution before anything
//! is chosen, so what it costs is its time, and what it risks is a good pose ranked low. The
//! agreement is what says which factors a site can take (BENCHMARKS.md, "The coarse screen").

use std::time::Instant;

use crate::objective::{Beams, Evaluator, Fixed};
use crate::sensor::{Pose, SensorKind, SensorModel};

/// `model` with `factor` times fewer beams along its rows: a spinning lidar's azimuth step and a
/// radar's angular step times `factor`, a solid-state lidar's columns and a camera's rays
/// divided by it (at least one). Its channels, range and the rest are unchanged.
pub fn coarse_model(model: &SensorModel, factor: usize) -> SensorModel {
    let f = factor.max(1);
    let mut m = model.clone();
    m.kind = match &model.kind {
        SensorKind::SpinningLidar {
            elevations_deg,
            horizontal_resolution_deg,
            horizontal_fov_deg,
        } => SensorKind::SpinningLidar {
            elevations_deg: elevations_deg.clone(),
            horizontal_resolution_deg: horizontal_resolution_deg * f as f64,
            horizontal_fov_deg: *horizontal_fov_deg,
        },
        SensorKind::Camera {
            horizontal_fov_deg,
            vertical_fov_deg,
            sample_rays,
        } => SensorKind::Camera {
            horizontal_fov_deg: *horizontal_fov_deg,
            vertical_fov_deg: *vertical_fov_deg,
            sample_rays: (sample_rays / f).max(1),
        },
        SensorKind::Radar {
            azimuth_fov_deg,
            elevation_fov_deg,
            angular_resolution_deg,
        } => SensorKind::Radar {
            azimuth_fov_deg: *azimuth_fov_deg,
            elevation_fov_deg: *elevation_fov_deg,
            angular_resolution_deg: angular_resolution_deg * f as f64,
        },
        SensorKind::SolidStateLidar {
            horizontal_fov_deg,
            vertical_fov_deg,
            rows,
            columns,
        } => SensorKind::SolidStateLidar {
            horizontal_fov_deg: *horizontal_fov_deg,
            vertical_fov_deg: *vertical_fov_deg,
            rows: *rows,
            columns: (columns / f).max(1),
        },
    };
    m.name = format!("{} (1/{f} of its azimuths)", model.name);
    m
}

/// The ranks of `v` from 1 (smallest), ties given the mean of the ranks they span.
pub fn ranks(v: &[f64]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..v.len()).collect();
    order.sort_by(|&a, &b| v[a].total_cmp(&v[b]).then(a.cmp(&b)));
    let mut out = vec![0.0; v.len()];
    let mut i = 0;
    while i < order.len() {
        let mut j = i;
        while j + 1 < order.len() && v[order[j + 1]] == v[order[i]] {
            j += 1;
        }
        let mean = (i + j) as f64 / 2.0 + 1.0;
        for &k in &order[i..=j] {
            out[k] = mean;
        }
        i = j + 1;
    }
    out
}

/// Spearman's rank correlation of `a` and `b` (the Pearson correlation of their ranks, ties
/// averaged); `None` when they differ in length, have fewer than two values, or one is constant.
pub fn spearman(a: &[f64], b: &[f64]) -> Option<f64> {
    if a.len() != b.len() || a.len() < 2 {
        return None;
    }
    let (ra, rb) = (ranks(a), ranks(b));
    let n = a.len() as f64;
    let mean = (n + 1.0) / 2.0;
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in ra.iter().zip(&rb) {
        sab += (x - mean) * (y - mean);
        saa += (x - mean) * (x - mean);
        sbb += (y - mean) * (y - mean);
    }
    (saa > 0.0 && sbb > 0.0).then(|| sab / (saa * sbb).sqrt())
}

/// One side of a comparison: the evaluator, the fixed sensors' union in its space, and the
/// beams of the sensor scored.
pub struct Side<'a> {
    /// What scores (its space, traversal, metric).
    pub eval: &'a Evaluator<'a>,
    /// The fixed sensors in its space.
    pub fixed: &'a Fixed,
    /// The scored sensor's beams.
    pub beams: &'a Beams,
}

/// How a coarse screen's ranking agrees with the full one.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Agreement {
    /// The poses scored both ways.
    pub poses: usize,
    /// Spearman's rank correlation of the two scores (none when one side is constant).
    pub rho: Option<f64>,
    /// Of the best tenth at full resolution, the share the screen ranks in its own best fifth.
    pub top_kept: f64,
    /// Seconds to score the poses at full resolution.
    pub full_s: f64,
    /// Seconds to score them on the screen.
    pub coarse_s: f64,
}

impl Agreement {
    /// What one screened pose costs against one scored at full resolution (by time).
    pub fn cost_ratio(&self) -> f64 {
        if self.full_s > 0.0 {
            self.coarse_s / self.full_s
        } else {
            1.0
        }
    }
}

/// Scores `poses` beside the fixed sensors on both sides and compares the rankings of their
/// totals (the metric of all sensors together).
pub fn agreement(full: &Side<'_>, coarse: &Side<'_>, poses: &[Pose]) -> Agreement {
    // The totals of `poses` on one side, and the seconds they took.
    let score = |side: &Side<'_>| -> (Vec<f64>, f64) {
        let t = Instant::now();
        let v = side
            .eval
            .score_all(side.fixed, side.beams, poses)
            .iter()
            .map(|s| s.total as f64)
            .collect();
        (v, t.elapsed().as_secs_f64())
    };
    let (a, full_s) = score(full);
    let (b, coarse_s) = score(coarse);
    Agreement {
        poses: poses.len(),
        rho: spearman(&a, &b),
        top_kept: top_kept(&a, &b),
        full_s,
        coarse_s,
    }
}

/// Of the best tenth of `full` (at least one), the share that `coarse` ranks in its best fifth.
fn top_kept(full: &[f64], coarse: &[f64]) -> f64 {
    let n = full.len();
    if n == 0 {
        return 0.0;
    }
    let best = |v: &[f64], k: usize| -> Vec<usize> {
        let mut o: Vec<usize> = (0..n).collect();
        o.sort_by(|&x, &y| v[y].total_cmp(&v[x]).then(x.cmp(&y)));
        o.truncate(k.max(1));
        o
    };
    let top = best(full, n / 10);
    let kept = best(coarse, n / 5);
    top.iter().filter(|i| kept.contains(i)).count() as f64 / top.len() as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranks_average_ties_and_spearman_reads_order_only() {
        assert_eq!(ranks(&[3.0, 1.0, 3.0, 2.0]), vec![3.5, 1.0, 3.5, 2.0]);
        let a = [1.0, 2.0, 3.0, 4.0, 5.0];
        // Any increasing map of the values is a perfect agreement, a reversal a perfect
        // disagreement.
        let b: Vec<f64> = a.iter().map(|v: &f64| v.powi(3) + 7.0).collect();
        assert!((spearman(&a, &b).unwrap() - 1.0).abs() < 1e-12);
        let c: Vec<f64> = a.iter().map(|v| -v).collect();
        assert!((spearman(&a, &c).unwrap() + 1.0).abs() < 1e-12);
        // One swap of neighbours in five: 1 - 6 * 2 / (5 * 24) = 0.9.
        let d = [1.0, 3.0, 2.0, 4.0, 5.0];
        assert!((spearman(&a, &d).unwrap() - 0.9).abs() < 1e-12);
        assert_eq!(spearman(&a, &[1.0; 5]), None);
        assert_eq!(spearman(&a, &a[..3]), None);
    }

    #[test]
    fn the_top_tenth_is_found_in_the_screens_top_fifth() {
        let full: Vec<f64> = (0..20).map(f64::from).collect();
        assert_eq!(top_kept(&full, &full), 1.0);
        let reversed: Vec<f64> = full.iter().map(|v| -v).collect();
        assert_eq!(top_kept(&full, &reversed), 0.0);
    }

    #[test]
    fn a_coarse_model_has_fewer_beams_of_the_same_channels() {
        let m = crate::sensor::preset("pandar40p").unwrap();
        let c = coarse_model(&m, 4);
        let (full, coarse) = (Beams::new(&m), Beams::new(&c));
        assert_eq!(full.dirs.len(), 4 * coarse.dirs.len());
        assert_eq!(coarse_model(&m, 1).kind, m.kind);
    }
}
