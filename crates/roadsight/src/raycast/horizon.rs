//! How far a beam from one sensor position can still meet a weighted voxel: the beams that
//! cannot meet one any more are stopped there, the ones that never can are not walked.
//!
//! A beam that meets no weighted voxel counts for nothing (LO counts the paths of beams that
//! hit, `surface` their hits), so cutting it short changes no result, only the work: on the
//! sample site a third of a lidar's walk is spent on beams that leave the space without a hit,
//! most of them rising over the roofs or skimming the street out to the space's edge.
//!
//! The table is built once per sensor position from the space's *tiles* (squares of
//! [`TILE`] x [`TILE`] columns) and the top of the highest weighted voxel in each. A beam from
//! the sensor at horizontal slope `s` (rise over horizontal run) can meet a weighted voxel of a
//! tile only if it passes at or below the tile's top somewhere over the tile's square, that is
//! only if `s <= (top - z0) / r` for some horizontal distance `r` between the square's nearest
//! and farthest points, and only if its horizontal direction lies within the square's angular
//! extent. So for each of [`ANGLE_BINS`] direction bins and [`SLOPE_BINS`] slope bins the table
//! holds the farthest distance of a tile the bin's beams might meet (bins are widened where
//! rounding could matter, so the bound only errs towards walking more). A beam is walked up to
//! that distance, or not at all when no tile qualifies.

use crate::grid::{TILE, TileTops};

/// Direction bins around the circle (of the "diamond angle", a monotone stand-in for the angle
/// that needs no trigonometry).
pub const ANGLE_BINS: usize = 360;

/// Slope bins over `[-1, 1)` (steeper beams share the end bins).
pub const SLOPE_BINS: usize = 128;

/// The table of one sensor position; reused from pose to pose.
#[derive(Debug, Clone, Default)]
pub struct Horizon {
    /// `far[a * SLOPE_BINS + j]`: the farthest horizontal distance (voxel units) of a tile that
    /// beams of direction bin `a` and slope bin `j` might meet; negative: none.
    far: Vec<f32>,
}

/// The diamond angle of `(x, y)`, in `[0, 4)`: 0 along +x, 1 along +y, 2 along -x, 3 along -y,
/// increasing with the angle. `(0, 0)` gives NaN.
#[inline]
fn diamond(x: f64, y: f64) -> f64 {
    if y >= 0.0 {
        if x >= 0.0 {
            y / (x + y)
        } else {
            1.0 - x / (y - x)
        }
    } else if x < 0.0 {
        2.0 - y / (-x - y)
    } else {
        3.0 + x / (x - y)
    }
}

/// The slope bin of `s`: monotone in `s` (the bound rests on that); NaN in the first bin (the
/// one every tile counts for).
#[inline]
fn slope_bin(s: f64) -> usize {
    let b = (s + 1.0) * (SLOPE_BINS as f64 / 2.0);
    // Truncation is the floor here (no call into libm); negatives and NaN go to 0.
    if b >= 0.0 {
        (b as usize).min(SLOPE_BINS - 1)
    } else {
        0
    }
}

/// The direction bin of diamond angle `p` in `[0, 4)`.
#[inline]
fn angle_bin(p: f64) -> usize {
    ((p * (ANGLE_BINS as f64 / 4.0)) as usize).min(ANGLE_BINS - 1)
}

/// The bin, counted from one turn below, of diamond angle `p` in `[-4, 8)` (a corner's angle
/// about a centre's): truncation of a positive number, the floor.
#[inline]
fn unwrapped_bin(p: f64) -> usize {
    ((p + 4.0) * (ANGLE_BINS as f64 / 4.0)) as usize
}

/// Slack added to distances and heights, in voxels: far more than any rounding.
const MARGIN: f64 = 1.0;

impl Horizon {
    /// The table for a sensor at `origin` (voxel units of `space`, as [`super::Ray::origin`]).
    pub fn build(&mut self, tiles: &TileTops, origin: [f64; 3]) {
        self.far.clear();
        self.far.resize(ANGLE_BINS * SLOPE_BINS, -1.0);
        let t = TILE as f64;
        for (i, &top) in tiles.tops.iter().enumerate() {
            if top < 0 {
                continue;
            }
            let (x0, y0) = (
                (i % tiles.dims[0]) as f64 * t,
                (i / tiles.dims[0]) as f64 * t,
            );
            let (x1, y1) = (x0 + t, y0 + t);
            // The tile's top, above the sensor.
            let h = top as f64 + 1.0 + MARGIN - origin[2];
            let nx = origin[0].clamp(x0, x1) - origin[0];
            let ny = origin[1].clamp(y0, y1) - origin[1];
            let r_near = (nx * nx + ny * ny).sqrt();
            let corners = [(x0, y0), (x1, y0), (x0, y1), (x1, y1)];
            let mut r_far: f64 = 0.0;
            for (cx, cy) in corners {
                let (dx, dy) = (cx - origin[0], cy - origin[1]);
                r_far = r_far.max((dx * dx + dy * dy).sqrt());
            }
            let far = (r_far + MARGIN) as f32;
            // The steepest slope that still passes at or below the top over the square: at
            // its nearest point when the top is above the sensor, else at its farthest.
            // Distances and heights are widened by the margin, so the slope only errs upwards.
            let near = r_near < 2.0 * MARGIN;
            let j = if near {
                SLOPE_BINS - 1
            } else if h >= 0.0 {
                slope_bin(h / (r_near - MARGIN))
            } else {
                slope_bin(h / (r_far + MARGIN))
            };
            if near {
                // Around the sensor: every direction.
                for a in 0..ANGLE_BINS {
                    let e = &mut self.far[a * SLOPE_BINS + j];
                    *e = e.max(far);
                }
                continue;
            }
            // The square's angular extent: its corners' angles about its centre's.
            let pc = diamond(x0 + t / 2.0 - origin[0], y0 + t / 2.0 - origin[1]);
            let (mut lo, mut hi) = (0.0f64, 0.0f64);
            for (cx, cy) in corners {
                let mut d = diamond(cx - origin[0], cy - origin[1]) - pc;
                if d > 2.0 {
                    d -= 4.0;
                } else if d <= -2.0 {
                    d += 4.0;
                }
                lo = lo.min(d);
                hi = hi.max(d);
            }
            // Widened by a hundredth of a bin on each side.
            let widen = 0.01 * 4.0 / ANGLE_BINS as f64;
            for b in unwrapped_bin(pc + lo - widen)..=unwrapped_bin(pc + hi + widen) {
                let a = b % ANGLE_BINS;
                let e = &mut self.far[a * SLOPE_BINS + j];
                *e = e.max(far);
            }
        }
        // A beam of slope bin j may meet every tile of slope bin j or above.
        for row in self.far.chunks_exact_mut(SLOPE_BINS) {
            for j in (0..SLOPE_BINS - 1).rev() {
                row[j] = row[j].max(row[j + 1]);
            }
        }
    }

    /// How far along the unit direction `dir` (voxel units) a beam of range `t_max` from the
    /// table's sensor can still meet a weighted voxel: at most `t_max`; `None` when it cannot
    /// meet any.
    #[inline]
    pub fn limit(&self, dir: [f64; 3], t_max: f64) -> Option<f64> {
        let run = (dir[0] * dir[0] + dir[1] * dir[1]).sqrt();
        if run.is_nan() || run <= 1e-6 {
            // (Nearly) vertical: every tile's bound would be loose; walk it all.
            return Some(t_max);
        }
        // The reciprocal computed beside the slope's division, not after the table's read
        // (the loop waited on that division's latency); rounded a little differently from a
        // division, which the margin of a voxel covers many times over.
        let per_run = 1.0 / run;
        let a = angle_bin(diamond(dir[0], dir[1]));
        let far = self.far[a * SLOPE_BINS + slope_bin(dir[2] / run)];
        if far < 0.0 {
            None
        } else {
            Some(t_max.min(f64::from(far) * per_run + MARGIN))
        }
    }
}

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};

    use super::*;
    use crate::grid::{OccupancySpace, SpaceSpec};
    use crate::raycast::{Ray, exact};

    /// A beam cut at the limit walks to the same hit (or the same miss) as the whole beam, and
    /// a beam refused meets nothing: on random grids of ground, walls and scattered voxels,
    /// sensors inside and outside them, every direction.
    #[test]
    fn the_limit_changes_no_walk() {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(3);
        let (mut path, mut cut) = (Vec::new(), Vec::new());
        let (mut refused, mut shortened) = (0, 0);
        for case in 0..60 {
            let dims = [
                rng.random_range(1..70usize),
                rng.random_range(1..70usize),
                rng.random_range(1..40usize),
            ];
            let spec = SpaceSpec {
                min: [0.0; 3],
                max: dims.map(|d| d as f64),
                voxel_m: 1.0,
            };
            let mut space = OccupancySpace::empty(spec).unwrap();
            let density = rng.random_range(0.0..0.01);
            for i in 0..dims[0] {
                for j in 0..dims[1] {
                    // Some columns built up to a height, the ground mostly there.
                    let wall = if rng.random_bool(0.03) {
                        rng.random_range(0..dims[2])
                    } else {
                        0
                    };
                    for k in 0..dims[2] {
                        if (k == 0 && rng.random_bool(0.8))
                            || (k > 0 && k <= wall)
                            || rng.random_bool(density)
                        {
                            space.set_weighted([i, j, k]);
                        }
                    }
                }
            }
            let tiles = TileTops::new(&space);
            let origin = [0, 1, 2].map(|a| rng.random_range(-3.0..dims[a] as f64 + 3.0));
            let mut horizon = Horizon::default();
            horizon.build(&tiles, origin);
            for _ in 0..400 {
                let (az, el) = (
                    rng.random_range(-3.2..3.2f64),
                    rng.random_range(-1.6..1.6f64),
                );
                let dir = [el.cos() * az.cos(), el.cos() * az.sin(), el.sin()];
                let ray = Ray {
                    origin,
                    dir,
                    t_max: rng.random_range(1.0..150.0),
                    t_min_hit: 0.3,
                };
                let whole = exact::walk(&space, &ray, &mut path);
                match horizon.limit(dir, ray.t_max) {
                    None => {
                        refused += 1;
                        assert_eq!(whole, None, "case {case}: {ray:?}");
                    }
                    Some(t) => {
                        if t < ray.t_max {
                            shortened += 1;
                        }
                        let part = exact::walk(&space, &Ray { t_max: t, ..ray }, &mut cut);
                        assert_eq!(part, whole, "case {case}: {ray:?} cut at {t}");
                        if whole.is_some() {
                            assert_eq!(cut, path, "case {case}: {ray:?} cut at {t}");
                        }
                    }
                }
            }
        }
        // The test means something only if the limit does cut.
        assert!(refused > 100 && shortened > 1000, "{refused} {shortened}");
    }

    #[test]
    fn the_diamond_angle_increases_with_the_angle() {
        let mut last = -1.0;
        for i in 0..3600 {
            let a = f64::from(i) * std::f64::consts::TAU / 3600.0;
            let p = diamond(a.cos(), a.sin());
            assert!((0.0..4.0).contains(&p), "{a}: {p}");
            assert!(p > last, "{a}: {p} after {last}");
            last = p;
        }
        assert_eq!(diamond(1.0, 0.0), 0.0);
        assert_eq!(diamond(0.0, 1.0), 1.0);
        assert_eq!(diamond(-1.0, 0.0), 2.0);
        assert_eq!(diamond(0.0, -1.0), 3.0);
    }

    #[test]
    fn slope_bins_are_monotone() {
        let mut last = 0;
        for i in -3000..3000 {
            let b = slope_bin(f64::from(i) / 1000.0);
            assert!(b >= last && b < SLOPE_BINS);
            last = b;
        }
        assert_eq!(slope_bin(f64::NAN), 0);
    }
}
