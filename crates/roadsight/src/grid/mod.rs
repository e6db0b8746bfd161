//! The Lidar Occupancy Space of Kim et al. 2023: a box cut into cubic voxels, each *weighted*
//! when at least one map point falls into it (their Eq. 2), stored as a dense bit grid.
//!
//! # Conventions
//! `W, D, H = round((max - min) / voxel_m)`; the voxel of a point `p` is
//! `floor((p - min) / voxel_m)`; points outside `[min, max)` are ignored, counted and reported.
//! Voxel `(i, j, k)` has the linear index `k + H * (i + W * j)`: z fastest, then x, then y, so
//! a column of voxels is a run of `H` consecutive bits (the column walk reads it at once).

use crate::map::PointCloud;
use crate::{Error, Result};

mod bits;
mod tiles;

pub use bits::{BitGrid, roaring_of};
pub use tiles::{TILE, TileTops};

/// The largest number of voxels a space may have (the linear index is a `u32`).
pub const MAX_VOXELS: u64 = u32::MAX as u64;

/// The extent and resolution of a space, as the user gives it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SpaceSpec {
    /// The lowest corner in world metres.
    pub min: [f64; 3],
    /// The highest corner in world metres.
    pub max: [f64; 3],
    /// The voxel edge in metres.
    pub voxel_m: f64,
}

impl SpaceSpec {
    /// Checks the spec and returns the grid dimensions `[W, D, H]`.
    ///
    /// # Errors
    /// [`Error::InvalidField`] (`space.voxel_m`, `space.min`, `space.max`) for a voxel that is
    /// not positive, corners that are not finite or not ordered, or a grid with no voxel or too
    /// many.
    pub fn dims(&self) -> Result<[usize; 3]> {
        let dims = self.raw_dims()?;
        let total = dims.iter().product::<u64>();
        if total > MAX_VOXELS {
            return Err(Error::field(
                "space",
                format!(
                    "{} x {} x {} = {total} voxels is more than roadsight indexes ({MAX_VOXELS}); \
                     use a larger voxel_m or a smaller box",
                    dims[0], dims[1], dims[2]
                ),
            ));
        }
        Ok(dims.map(|d| d as usize))
    }

    /// Checks the voxel edge and the corners without the limit on the number of voxels (that
    /// comes with [`SpaceSpec::dims`], after the memory guard has had its say).
    ///
    /// # Errors
    /// As [`SpaceSpec::dims`], but for the number of voxels.
    pub fn validate(&self) -> Result<()> {
        self.raw_dims().map(|_| ())
    }

    /// The dimensions without the index limit, for memory estimates.
    fn raw_dims(&self) -> Result<[u64; 3]> {
        if !(self.voxel_m.is_finite() && self.voxel_m > 0.0) {
            return Err(Error::field(
                "space.voxel_m",
                format!(
                    "must be a positive length in metres, got {}; the paper uses 0.4",
                    self.voxel_m
                ),
            ));
        }
        let mut dims = [0u64; 3];
        for a in 0..3 {
            if !(self.min[a].is_finite() && self.max[a].is_finite()) {
                return Err(Error::field(
                    "space.min/max",
                    "corners must be finite numbers",
                ));
            }
            let n = ((self.max[a] - self.min[a]) / self.voxel_m).round();
            if n < 1.0 {
                return Err(Error::field(
                    "space.max",
                    format!(
                        "axis {} spans {} m from min {} to max {}: it must span at least one voxel \
                         ({} m); check that max is above min",
                        ["x", "y", "z"][a],
                        self.max[a] - self.min[a],
                        self.min[a],
                        self.max[a],
                        self.voxel_m
                    ),
                ));
            }
            if n > MAX_VOXELS as f64 {
                return Err(Error::field(
                    "space",
                    "the grid has too many voxels; use a larger voxel_m",
                ));
            }
            dims[a] = n as u64;
        }
        Ok(dims)
    }

    /// A space around `points`' bounds, widened to whole voxels, with `voxel_m` edges.
    pub fn around(bounds: crate::map::Bounds, voxel_m: f64) -> SpaceSpec {
        let mut min = [0.0; 3];
        let mut max = [0.0; 3];
        for a in 0..3 {
            min[a] = (bounds.min[a] / voxel_m).floor() * voxel_m;
            max[a] = ((bounds.max[a] / voxel_m).floor() + 1.0) * voxel_m;
        }
        SpaceSpec { min, max, voxel_m }
    }
}

/// How many bytes a space of `dims` needs: the occupancy bits plus, for each of `threads`
/// workers, two bits of scratch per voxel, plus `sets` result bit sets.
pub fn estimate_bytes(dims: [u64; 3], threads: usize, sets: usize) -> u64 {
    let voxels = dims.iter().product::<u64>();
    let bitset = voxels.div_ceil(64) * 8;
    bitset * (1 + 2 * threads as u64 + sets as u64)
}

/// Refuses a space whose estimate exceeds `limit_bytes`, suggesting the voxel that would fit.
///
/// # Errors
/// [`Error::MemoryLimit`] with the estimate and the smallest voxel edge (in centimetres) that
/// fits the limit.
pub fn check_memory(spec: &SpaceSpec, threads: usize, sets: usize, limit_bytes: u64) -> Result<()> {
    let dims = spec.raw_dims()?;
    let estimate = estimate_bytes(dims, threads, sets);
    if estimate <= limit_bytes {
        return Ok(());
    }
    let mut voxel = spec.voxel_m * (estimate as f64 / limit_bytes as f64).cbrt();
    voxel = (voxel * 100.0).ceil() / 100.0;
    loop {
        let s = SpaceSpec {
            voxel_m: voxel,
            ..*spec
        };
        match s.raw_dims() {
            Ok(d) if estimate_bytes(d, threads, sets) > limit_bytes => voxel += 0.01,
            _ => break,
        }
    }
    Err(Error::MemoryLimit {
        what: format!(
            "an occupancy space of {} x {} x {} voxels at {} m",
            dims[0], dims[1], dims[2], spec.voxel_m
        ),
        estimate_bytes: estimate,
        limit_bytes,
        suggestion: format!(
            "use voxel_m = {voxel:.2} or more, a smaller box, or raise the limit with --max-memory-mb"
        ),
    })
}

/// The tallest run of weighted voxels from the bottom of a column that [`OccupancySpace::ground_z`]
/// still takes as ground (terrain, kerbs, low vegetation), metres.
pub const GROUND_RUN_M: f64 = 1.0;

/// A voxelised map: the weighted voxels of Eq. 2 as a dense bit grid.
#[derive(Debug, Clone)]
pub struct OccupancySpace {
    spec: SpaceSpec,
    dims: [usize; 3],
    weights: BitGrid,
    weighted: usize,
    points_inside: usize,
    points_outside: usize,
    /// The tiles' tops for [`crate::raycast::horizon`], computed on first use.
    tiles: std::sync::OnceLock<TileTops>,
}

impl OccupancySpace {
    /// A space with no weighted voxel.
    ///
    /// # Errors
    /// As [`SpaceSpec::dims`].
    pub fn empty(spec: SpaceSpec) -> Result<OccupancySpace> {
        let dims = spec.dims()?;
        Ok(OccupancySpace {
            spec,
            dims,
            weights: BitGrid::new(dims[0] * dims[1] * dims[2]),
            weighted: 0,
            points_inside: 0,
            points_outside: 0,
            tiles: std::sync::OnceLock::new(),
        })
    }

    /// Voxelises `points` (world coordinates, f64): a voxel is weighted when a point falls in it.
    ///
    /// # Errors
    /// As [`SpaceSpec::dims`].
    pub fn from_points(spec: SpaceSpec, points: &[[f64; 3]]) -> Result<OccupancySpace> {
        let mut space = OccupancySpace::empty(spec)?;
        for p in points {
            match space.voxel_of(*p) {
                Some(v) => {
                    let i = space.index(v);
                    space.weights.set(i);
                    space.points_inside += 1;
                }
                None => space.points_outside += 1,
            }
        }
        space.weighted = space.weights.count_ones();
        Ok(space)
    }

    /// Voxelises a map read from a file, refusing a space with no weighted voxel.
    ///
    /// # Errors
    /// As [`SpaceSpec::dims`], and [`Error::EmptyMap`] when no point of the map falls inside
    /// the space (the message gives the map's bounds and the space's).
    pub fn from_cloud(spec: SpaceSpec, cloud: &PointCloud) -> Result<OccupancySpace> {
        let space = OccupancySpace::from_points(spec, &cloud.points)?;
        if space.weighted == 0 {
            let b = cloud.bounds();
            return Err(Error::EmptyMap {
                path: cloud.info.path.clone(),
                message: format!(
                    "none of its {} points falls inside the space: the map spans {:?} to {:?}, \
                     the space {:?} to {:?}; move [space] min/max over the map (see `roadsight \
                     inspect`)",
                    cloud.points.len(),
                    b.min,
                    b.max,
                    spec.min,
                    spec.max
                ),
            });
        }
        Ok(space)
    }

    /// The spec the space was built from.
    pub fn spec(&self) -> &SpaceSpec {
        &self.spec
    }

    /// The grid dimensions `[W, D, H]`.
    pub fn dims(&self) -> [usize; 3] {
        self.dims
    }

    /// `W * D * H`.
    pub fn voxel_count(&self) -> usize {
        self.dims[0] * self.dims[1] * self.dims[2]
    }

    /// The voxel edge in metres.
    pub fn voxel_m(&self) -> f64 {
        self.spec.voxel_m
    }

    /// The number of weighted voxels.
    pub fn weighted_count(&self) -> usize {
        self.weighted
    }

    /// Points that fell inside, and outside, the space when it was built.
    pub fn point_counts(&self) -> (usize, usize) {
        (self.points_inside, self.points_outside)
    }

    /// The weighted voxels as a bit grid.
    pub fn weights(&self) -> &BitGrid {
        &self.weights
    }

    /// The highest weighted layer of every tile of columns (computed once, on first use).
    pub fn tile_tops(&self) -> &TileTops {
        self.tiles.get_or_init(|| TileTops::new(self))
    }

    /// Whether voxel index `i` is weighted.
    #[inline]
    pub fn is_weighted(&self, i: usize) -> bool {
        self.weights.get(i)
    }

    /// Marks voxel `(i, j, k)` weighted (for building analytic scenes).
    pub fn set_weighted(&mut self, v: [usize; 3]) {
        let i = self.index(v);
        if !self.weights.get(i) {
            self.weights.set(i);
            self.weighted += 1;
            self.tiles = std::sync::OnceLock::new();
        }
    }

    /// The linear index of voxel `(i, j, k)`.
    #[inline]
    pub fn index(&self, v: [usize; 3]) -> usize {
        v[2] + self.dims[2] * (v[0] + self.dims[0] * v[1])
    }

    /// The voxel `(i, j, k)` of linear index `i`.
    pub fn voxel(&self, i: usize) -> [usize; 3] {
        let h = self.dims[2];
        let w = self.dims[0];
        [(i / h) % w, i / (h * w), i % h]
    }

    /// The voxel holding world point `p`, or `None` outside `[min, max)`.
    pub fn voxel_of(&self, p: [f64; 3]) -> Option<[usize; 3]> {
        let mut v = [0usize; 3];
        for a in 0..3 {
            let f = ((p[a] - self.spec.min[a]) / self.spec.voxel_m).floor();
            if !(f >= 0.0 && f < self.dims[a] as f64) {
                return None;
            }
            v[a] = f as usize;
        }
        Some(v)
    }

    /// The centre of voxel `v` in world metres.
    pub fn centre(&self, v: [usize; 3]) -> [f64; 3] {
        let mut c = [0.0; 3];
        for a in 0..3 {
            c[a] = self.spec.min[a] + (v[a] as f64 + 0.5) * self.spec.voxel_m;
        }
        c
    }

    /// Whether world point `p` lies inside `[min, max)`.
    pub fn contains(&self, p: [f64; 3]) -> bool {
        self.voxel_of(p).is_some()
    }

    /// The height of the ground at world (x, y): the top of the lowest run of weighted voxels in
    /// that column, or the space's bottom when the column holds none (or (x, y) is outside).
    /// A run taller than [`GROUND_RUN_M`] is a pole, wall or building standing on the ground:
    /// the ground is then the top of its first voxel (the foot of what stands there).
    pub fn ground_z(&self, x: f64, y: f64) -> f64 {
        let min = self.spec.min;
        let vm = self.spec.voxel_m;
        let (i, j) = (((x - min[0]) / vm).floor(), ((y - min[1]) / vm).floor());
        if !(i >= 0.0 && j >= 0.0 && i < self.dims[0] as f64 && j < self.dims[1] as f64) {
            return min[2];
        }
        let (i, j) = (i as usize, j as usize);
        let h = self.dims[2];
        let Some(first) = (0..h).find(|&k| self.is_weighted(self.index([i, j, k]))) else {
            return min[2];
        };
        let top = (first..h)
            .take_while(|&k| self.is_weighted(self.index([i, j, k])))
            .last()
            .unwrap_or(first);
        let top = if (top - first + 1) as f64 * vm > GROUND_RUN_M {
            first
        } else {
            top
        };
        min[2] + (top + 1) as f64 * vm
    }

    /// A point in world metres in grid units: `(p - min) / voxel_m` (where rays start).
    pub fn grid_point(&self, p: [f64; 3]) -> [f64; 3] {
        let inv = 1.0 / self.spec.voxel_m;
        let min = self.spec.min;
        [
            (p[0] - min[0]) * inv,
            (p[1] - min[1]) * inv,
            (p[2] - min[2]) * inv,
        ]
    }

    /// The highest corner of the grid in world metres (`min + dims * voxel_m`, which may differ
    /// from the spec's `max` by less than half a voxel).
    pub fn grid_max(&self) -> [f64; 3] {
        let mut m = [0.0; 3];
        for a in 0..3 {
            m[a] = self.spec.min[a] + self.dims[a] as f64 * self.spec.voxel_m;
        }
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec() -> SpaceSpec {
        SpaceSpec {
            min: [-1.0, -1.0, 0.0],
            max: [1.0, 1.0, 1.0],
            voxel_m: 0.5,
        }
    }

    #[test]
    fn dims_round_and_points_outside_are_counted() {
        let s = OccupancySpace::from_points(
            spec(),
            &[
                [-1.0, -1.0, 0.0],
                [0.99, 0.99, 0.99],
                [1.0, 0.0, 0.5],
                [0.0, 0.0, -0.01],
            ],
        )
        .unwrap();
        assert_eq!(s.dims(), [4, 4, 2]);
        assert_eq!(s.weighted_count(), 2);
        assert_eq!(s.point_counts(), (2, 2));
        assert!(s.is_weighted(0));
        assert!(s.is_weighted(s.index([3, 3, 1])));
        assert_eq!(s.voxel(s.index([1, 2, 1])), [1, 2, 1]);
        assert_eq!(s.centre([0, 0, 0]), [-0.75, -0.75, 0.25]);
    }

    #[test]
    fn utm_sized_coordinates_keep_their_voxel() {
        let s = OccupancySpace::from_points(
            SpaceSpec {
                min: [500_000.0, 6_000_000.0, 0.0],
                max: [500_010.0, 6_000_010.0, 2.0],
                voxel_m: 0.001,
            },
            &[[500_000.001_5, 6_000_000.002_5, 0.0005]],
        );
        // 10 m x 10 m x 2 m at 1 mm has too many voxels: refused, not overflowed.
        assert!(s.is_err());
        let s = OccupancySpace::from_points(
            SpaceSpec {
                min: [500_000.0, 6_000_000.0, 0.0],
                max: [500_000.1, 6_000_000.1, 0.1],
                voxel_m: 0.001,
            },
            &[[500_000.001_5, 6_000_000.002_5, 0.0005]],
        )
        .unwrap();
        assert!(s.is_weighted(s.index([1, 2, 0])));
    }

    #[test]
    fn ground_is_the_top_of_the_lowest_weighted_run() {
        let mut s = OccupancySpace::empty(spec()).unwrap();
        assert_eq!(s.ground_z(0.1, 0.1), 0.0);
        s.set_weighted([2, 2, 0]);
        assert_eq!(s.ground_z(0.1, 0.1), 0.5);
        s.set_weighted([2, 2, 1]);
        assert_eq!(s.ground_z(0.1, 0.1), 1.0);
        assert_eq!(s.ground_z(50.0, 0.1), 0.0);
        // A pole standing on the ground: the ground is at its foot, not its top.
        let mut s = OccupancySpace::empty(SpaceSpec {
            max: [1.0, 1.0, 5.0],
            ..spec()
        })
        .unwrap();
        s.set_weighted([2, 2, 0]);
        s.set_weighted([2, 2, 1]);
        assert_eq!(s.ground_z(0.1, 0.1), 1.0);
        s.set_weighted([2, 2, 2]);
        assert_eq!(s.ground_z(0.1, 0.1), 0.5);
        for k in 3..8 {
            s.set_weighted([2, 2, k]);
        }
        assert_eq!(s.ground_z(0.1, 0.1), 0.5);
    }

    #[test]
    fn bad_specs_name_the_field() {
        let mut s = spec();
        s.voxel_m = 0.0;
        assert!(s.dims().unwrap_err().to_string().contains("space.voxel_m"));
        s.voxel_m = -0.4;
        assert!(s.dims().unwrap_err().to_string().contains("space.voxel_m"));
        let mut s = spec();
        s.max[2] = -1.0;
        assert!(s.dims().unwrap_err().to_string().contains("space.max"));
    }

    #[test]
    fn memory_guard_suggests_a_voxel_that_fits() {
        let s = SpaceSpec {
            min: [0.0; 3],
            max: [1000.0, 1000.0, 50.0],
            voxel_m: 0.1,
        };
        let e = check_memory(&s, 2, 2, 64 << 20).unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("voxel_m = "), "{msg}");
        let suggested: f64 = msg
            .split("voxel_m = ")
            .nth(1)
            .and_then(|t| t.split_whitespace().next())
            .unwrap()
            .parse()
            .unwrap();
        let fit = SpaceSpec {
            voxel_m: suggested,
            ..s
        };
        assert!(check_memory(&fit, 2, 2, 64 << 20).is_ok());
        let tighter = SpaceSpec {
            voxel_m: suggested - 0.01,
            ..s
        };
        assert!(check_memory(&tighter, 2, 2, 64 << 20).is_err());
    }
}
