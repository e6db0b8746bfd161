//! Ground coverage (AutoSCOOP, Hermann et al.): a target area on the ground, cut into square
//! cells, is covered where a sensor's rays hit it densely enough.
//!
//! Each ray is walked through the occupancy space to its first hit (the exact walk, in packets
//! of 8 rays on CPUs with AVX2 or AVX-512, with the same hits and distances); the hit
//! point (where the ray enters the hit voxel) is projected vertically onto the ground plane, and
//! counted in the cell of the ground grid under it. The sensor's **field of view** is the alpha
//! shape of those points ([`Fov`]). A target cell is **covered** ([`CoverageTest`]) when its
//! centre lies inside the field of view (the paper's test, the default), or when its hit
//! density, hits / cell area, reaches the detection threshold `chi` (hits per square metre).
//! Rays that meet nothing count for no cell.
//!
//! # Units
//! Metres in the site frame; densities in hits per square metre.

use crate::grid::OccupancySpace;
use crate::raycast::Kernel;
use crate::raycast::Ray;
use crate::raycast::packet::{self, LANES, Packet};
use crate::sensor::Beams;
use crate::sensor::{Pose, rotate};
use crate::{Error, Result};

/// A square grid on the ground plane with the cells of the target area marked.
#[derive(Debug, Clone, PartialEq)]
pub struct GroundGrid {
    /// The lower-left corner (x, y) in site metres.
    pub origin: [f64; 2],
    /// The cell edge in metres.
    pub cell_m: f64,
    /// Cells along x and y.
    pub dims: [usize; 2],
    /// Per cell (x fastest): whether it belongs to the target area.
    pub target: Vec<bool>,
}

impl GroundGrid {
    /// The grid over the bounding box of `polygons` (site x, y), a cell belonging to the target
    /// when its centre lies inside one of them.
    ///
    /// # Errors
    /// [`Error::InvalidField`] (`objective.cell_m`, `target_areas`) for a cell that is not
    /// positive, no polygon, a polygon with fewer than three corners, or a grid of more than
    /// 10^8 cells.
    pub fn from_polygons(polygons: &[Vec<[f64; 2]>], cell_m: f64) -> Result<GroundGrid> {
        if !(cell_m.is_finite() && cell_m > 0.0) {
            return Err(Error::field(
                "objective.cell_m",
                format!("must be a positive length, got {cell_m}"),
            ));
        }
        if polygons.is_empty() || polygons.iter().any(|p| p.len() < 3) {
            return Err(Error::field(
                "target_areas",
                "give at least one polygon of three or more corners",
            ));
        }
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in polygons.iter().flatten() {
            for a in 0..2 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        let origin = [
            (lo[0] / cell_m).floor() * cell_m,
            (lo[1] / cell_m).floor() * cell_m,
        ];
        let dims = [
            ((hi[0] - origin[0]) / cell_m).ceil().max(1.0) as usize,
            ((hi[1] - origin[1]) / cell_m).ceil().max(1.0) as usize,
        ];
        if dims[0].saturating_mul(dims[1]) > 100_000_000 {
            return Err(Error::field(
                "objective.cell_m",
                "the target grid would exceed 10^8 cells; use larger cells",
            ));
        }
        let mut target = vec![false; dims[0] * dims[1]];
        for j in 0..dims[1] {
            for i in 0..dims[0] {
                let c = [
                    origin[0] + (i as f64 + 0.5) * cell_m,
                    origin[1] + (j as f64 + 0.5) * cell_m,
                ];
                target[i + dims[0] * j] = polygons.iter().any(|p| inside(p, c));
            }
        }
        Ok(GroundGrid {
            origin,
            cell_m,
            dims,
            target,
        })
    }

    /// The number of target cells.
    pub fn target_cells(&self) -> usize {
        self.target.iter().filter(|&&t| t).count()
    }

    /// The cell under site point (x, y), if the grid has one there.
    pub fn cell_of(&self, x: f64, y: f64) -> Option<usize> {
        let i = ((x - self.origin[0]) / self.cell_m).floor();
        let j = ((y - self.origin[1]) / self.cell_m).floor();
        (i >= 0.0 && j >= 0.0 && i < self.dims[0] as f64 && j < self.dims[1] as f64)
            .then(|| i as usize + self.dims[0] * j as usize)
    }
}

/// Where one sensor's rays hit, projected onto the ground.
#[derive(Debug, Clone, PartialEq)]
pub struct GroundHits {
    /// Hits per cell of the ground grid.
    pub counts: Vec<u32>,
    /// The hit points (site x, y) of every ray that hit, in ray order.
    pub points: Vec<[f64; 2]>,
}

impl GroundHits {
    /// The cells this sensor covers by `test`: those whose centre lies inside its field of
    /// view ([`CoverageTest::Alpha`]), or whose hit density reaches `chi` hits per square metre
    /// ([`CoverageTest::Density`]).
    pub fn covered(&self, grid: &GroundGrid, chi: f64, test: CoverageTest) -> Vec<bool> {
        match test {
            CoverageTest::Density => {
                let need = chi * grid.cell_m * grid.cell_m;
                self.counts
                    .iter()
                    .map(|&n| n as f64 >= need - 1e-9)
                    .collect()
            }
            CoverageTest::Alpha => self.fov(grid).cells_of(grid),
        }
    }

    /// Its field of view: the alpha shape of its hits with alpha [`FOV_ALPHA_CELLS`] cells
    /// of `grid`.
    pub fn fov(&self, grid: &GroundGrid) -> Fov {
        Fov::of(&self.points, FOV_ALPHA_CELLS * grid.cell_m)
    }

    /// The covered target area in square metres, by `test`.
    pub fn covered_target_m2(&self, grid: &GroundGrid, chi: f64, test: CoverageTest) -> f64 {
        target_m2(grid, &self.covered(grid, chi, test))
    }
}

/// The area of the target cells marked in `covered`, in square metres.
pub fn target_m2(grid: &GroundGrid, covered: &[bool]) -> f64 {
    let n = covered
        .iter()
        .zip(&grid.target)
        .filter(|(c, t)| **c && **t)
        .count();
    n as f64 * grid.cell_m * grid.cell_m
}

/// Casts `beams` from `pose` through `space` and counts their ground-projected hits in `grid`.
pub fn ground_hits(
    space: &OccupancySpace,
    beams: &Beams,
    pose: &Pose,
    grid: &GroundGrid,
) -> GroundHits {
    // `ROADSIGHT_KERNEL=plain` or `portable` walks without SIMD, as everywhere else.
    ground_hits_with(space, beams, pose, grid, Kernel::from_env().simd())
}

/// As [`ground_hits`], in SIMD packets when `simd` is set (and the CPU has them), else one ray
/// at a time; the same hits either way.
pub fn ground_hits_with(
    space: &OccupancySpace,
    beams: &Beams,
    pose: &Pose,
    grid: &GroundGrid,
    simd: bool,
) -> GroundHits {
    let inv = 1.0 / space.voxel_m();
    let origin = space.grid_point([pose.x, pose.y, pose.z]);
    let r = pose.world_from_sensor();
    let mut counts = vec![0u32; grid.dims[0] * grid.dims[1]];
    let mut points = Vec::new();
    let mut pk = Packet::default();
    let mut rays = Vec::with_capacity(LANES);
    for chunk in beams.dirs.chunks(LANES) {
        rays.clear();
        rays.extend(chunk.iter().map(|d| Ray {
            origin,
            dir: rotate(&r, *d),
            t_max: beams.range_m * inv,
            t_min_hit: beams.min_range_m * inv,
        }));
        packet::walk(space, &rays, false, simd, &mut pk);
        for (l, ray) in rays.iter().enumerate() {
            if pk.hits[l].is_none() {
                continue;
            }
            let t = pk.hit_t[l];
            let x = pose.x + ray.dir[0] * t * space.voxel_m();
            let y = pose.y + ray.dir[1] * t * space.voxel_m();
            points.push([x, y]);
            if let Some(c) = grid.cell_of(x, y) {
                counts[c] += 1;
            }
        }
    }
    GroundHits { counts, points }
}

/// The alpha of the field-of-view outline, in target cells (AutoSCOOP gives none: three cells
/// bridge the gaps between neighbouring rays of the shipped models at their far edge).
pub const FOV_ALPHA_CELLS: f64 = 3.0;

/// How a target cell counts as covered by one sensor (`[objective] coverage_test`).
#[derive(
    Debug,
    Clone,
    Copy,
    Default,
    PartialEq,
    Eq,
    serde::Serialize,
    serde::Deserialize,
    schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum CoverageTest {
    /// The paper's: the cell's centre lies inside the sensor's field of view, the alpha shape
    /// of its ground hits ([`Fov`], alpha [`FOV_ALPHA_CELLS`] cells), gaps between rays
    /// included.
    #[default]
    Alpha,
    /// The cell's own hit density reaches the detection threshold chi (hits per m^2).
    Density,
}

/// A sensor's field of view on the ground: the alpha shape (Edelsbrunner) of its ground hits,
/// as the triangles of their Delaunay triangulation whose circumradius is at most alpha (the
/// alpha complex). Hits are first merged onto a lattice of `alpha / 2`, which keeps the outline
/// to within `alpha / 4` and the work small. Its area, centroid, outline and the cells it
/// holds are exact for any shape: several pieces, holes and pinched corners included.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Fov {
    points: Vec<[f64; 2]>,
    /// Counter-clockwise triangles, indices into `points`.
    triangles: Vec<[usize; 3]>,
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

impl Fov {
    /// The field of view of ground hits `points` (site x, y) with `alpha` in metres; empty
    /// for fewer than three points, collinear points or an `alpha` that is not positive.
    pub fn of(points: &[[f64; 2]], alpha: f64) -> Fov {
        if !(alpha.is_finite() && alpha > 0.0) || points.len() < 3 {
            return Fov::default();
        }
        let q = alpha / 2.0;
        let mut seen: std::collections::HashSet<(i64, i64)> = std::collections::HashSet::new();
        let mut merged: Vec<[f64; 2]> = Vec::new();
        for p in points {
            let key = ((p[0] / q).round() as i64, (p[1] / q).round() as i64);
            if seen.insert(key) {
                merged.push([key.0 as f64 * q, key.1 as f64 * q]);
            }
        }
        if merged.len() < 3 {
            return Fov::default();
        }
        let input: Vec<delaunator::Point> = merged
            .iter()
            .map(|p| delaunator::Point { x: p[0], y: p[1] })
            .collect();
        let t = delaunator::triangulate(&input);
        let mut triangles = Vec::new();
        for tri in t.triangles.chunks_exact(3) {
            let (a, b, c) = (merged[tri[0]], merged[tri[1]], merged[tri[2]]);
            let area2 = cross(a, b, c);
            if area2.abs() < 1e-12 * q * q {
                continue;
            }
            // Circumradius = |ab| |bc| |ca| / (4 area).
            let d =
                |u: [f64; 2], v: [f64; 2]| ((u[0] - v[0]).powi(2) + (u[1] - v[1]).powi(2)).sqrt();
            let r = d(a, b) * d(b, c) * d(c, a) / (2.0 * area2.abs());
            if r <= alpha * (1.0 + 1e-9) {
                triangles.push(if area2 > 0.0 {
                    [tri[0], tri[1], tri[2]]
                } else {
                    [tri[0], tri[2], tri[1]]
                });
            }
        }
        Fov {
            points: merged,
            triangles,
        }
    }

    /// Whether it holds no area.
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }

    fn corners(&self, t: &[usize; 3]) -> [[f64; 2]; 3] {
        [self.points[t[0]], self.points[t[1]], self.points[t[2]]]
    }

    /// Its area in square metres.
    pub fn area_m2(&self) -> f64 {
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = self.corners(t);
                cross(a, b, c) / 2.0
            })
            .sum()
    }

    /// The centroid of its area (site x, y); `None` when it is empty.
    pub fn centroid(&self) -> Option<[f64; 2]> {
        let (mut w, mut x, mut y) = (0.0, 0.0, 0.0);
        for t in &self.triangles {
            let [a, b, c] = self.corners(t);
            let area = cross(a, b, c) / 2.0;
            w += area;
            x += area * (a[0] + b[0] + c[0]) / 3.0;
            y += area * (a[1] + b[1] + c[1]) / 3.0;
        }
        (w > 0.0).then(|| [x / w, y / w])
    }

    /// Calls `mark(i, j)` for every cell `(i, j)` of the lattice of `cell_m` from `origin`,
    /// `dims` cells along x and y, whose centre lies inside (on an edge counts; a cell may be
    /// marked more than once).
    pub fn cells(
        &self,
        origin: [f64; 2],
        cell_m: f64,
        dims: [usize; 2],
        mut mark: impl FnMut(usize, usize),
    ) {
        let eps = 1e-9 * cell_m;
        for t in &self.triangles {
            let [a, b, c] = self.corners(t);
            let lo = |k: usize| a[k].min(b[k]).min(c[k]);
            let hi = |k: usize| a[k].max(b[k]).max(c[k]);
            let first = |k: usize| (((lo(k) - origin[k]) / cell_m - 0.5).ceil().max(0.0)) as usize;
            let last = |k: usize| {
                let v = ((hi(k) - origin[k]) / cell_m - 0.5).floor();
                if v < 0.0 {
                    None
                } else {
                    Some((v as usize).min(dims[k].saturating_sub(1)))
                }
            };
            let (Some(ix), Some(jx)) = (last(0), last(1)) else {
                continue;
            };
            for j in first(1)..=jx {
                let y = origin[1] + (j as f64 + 0.5) * cell_m;
                for i in first(0)..=ix {
                    let p = [origin[0] + (i as f64 + 0.5) * cell_m, y];
                    if cross(a, b, p) >= -eps && cross(b, c, p) >= -eps && cross(c, a, p) >= -eps {
                        mark(i, j);
                    }
                }
            }
        }
    }

    /// The cells of `grid` whose centre lies inside.
    pub fn cells_of(&self, grid: &GroundGrid) -> Vec<bool> {
        let mut inside = vec![false; grid.dims[0] * grid.dims[1]];
        self.cells(grid.origin, grid.cell_m, grid.dims, |i, j| {
            inside[i + grid.dims[0] * j] = true;
        });
        inside
    }

    /// Its outline: the closed rings of its boundary (outer rings counter-clockwise, holes
    /// clockwise, the first point not repeated), the largest area first. At a corner where two
    /// pieces touch, each ring keeps to its own piece.
    pub fn outline(&self) -> Vec<Vec<[f64; 2]>> {
        use std::collections::{HashMap, HashSet};
        let directed: HashSet<(usize, usize)> = self
            .triangles
            .iter()
            .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
            .collect();
        let mut from: HashMap<usize, Vec<usize>> = HashMap::new();
        let mut boundary: Vec<(usize, usize)> = directed
            .iter()
            .filter(|(a, b)| !directed.contains(&(*b, *a)))
            .copied()
            .collect();
        boundary.sort_unstable();
        for &(a, b) in &boundary {
            from.entry(a).or_default().push(b);
        }
        let angle = |o: usize, p: usize| {
            let (o, p) = (self.points[o], self.points[p]);
            (p[1] - o[1]).atan2(p[0] - o[0])
        };
        let mut used: HashSet<(usize, usize)> = HashSet::new();
        let mut rings = Vec::new();
        for &(a0, b0) in &boundary {
            if used.contains(&(a0, b0)) {
                continue;
            }
            let mut ring = vec![self.points[a0]];
            let (mut a, mut b) = (a0, b0);
            used.insert((a, b));
            while b != a0 {
                ring.push(self.points[b]);
                // The interior lies left of a -> b: at b, the next edge is the first one met
                // turning clockwise from the way back to a.
                let back = angle(b, a);
                // Every vertex of the boundary has as many edges out as in.
                let Some(outs) = from.get(&b) else { break };
                let next = outs
                    .iter()
                    .filter(|&&c| !used.contains(&(b, c)))
                    .map(|&c| {
                        let turn = (back - angle(b, c)).rem_euclid(std::f64::consts::TAU);
                        (
                            if turn <= 1e-12 {
                                std::f64::consts::TAU
                            } else {
                                turn
                            },
                            c,
                        )
                    })
                    .min_by(|x, y| x.0.total_cmp(&y.0));
                let Some((_, c)) = next else { break };
                used.insert((b, c));
                (a, b) = (b, c);
            }
            if b == a0 && ring.len() >= 3 {
                rings.push(ring);
            }
        }
        rings.sort_by(|a, b| ring_area(b).total_cmp(&ring_area(a)));
        rings
    }
}

/// The alpha shape of `points`: the outline of their [`Fov`] with this `alpha`, its rings the
/// largest area first.
pub fn alpha_shape(points: &[[f64; 2]], alpha: f64) -> Vec<Vec<[f64; 2]>> {
    Fov::of(points, alpha).outline()
}

/// The area enclosed by a ring (shoelace formula), in square metres.
pub fn ring_area(ring: &[[f64; 2]]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|i| {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
        .abs()
        / 2.0
}

/// Even-odd point-in-polygon test.
pub(crate) fn inside(poly: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut c = false;
    let mut j = poly.len() - 1;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[j]);
        if (a[1] > p[1]) != (b[1] > p[1])
            && p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0]
        {
            c = !c;
        }
        j = i;
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::SpaceSpec;
    use crate::sensor::preset;

    /// Flat ground: the bottom layer (0 .. 0.2 m) of a 100 x 100 x 12 m space of 0.2 m voxels.
    fn flat() -> OccupancySpace {
        let spec = SpaceSpec {
            min: [0.0, -50.0, 0.0],
            max: [100.0, 50.0, 12.0],
            voxel_m: 0.2,
        };
        let mut s = OccupancySpace::empty(spec).unwrap();
        let [w, d, _] = s.dims();
        for i in 0..w {
            for j in 0..d {
                s.set_weighted([i, j, 0]);
            }
        }
        s
    }

    #[test]
    fn a_pitched_camera_covers_the_analytic_trapezoid_on_flat_ground() {
        // The AutoSCOOP camera (80 x 80 deg) at 7 m, pitched 50 deg down, looking along +x.
        // Hits lie on the ground's top face, z = 0.2: height above it h = 6.8 m. The near edge
        // is at h / tan(50 + 40) = 0, the far edge at h / tan(50 - 40) = 38.6 m; at distance
        // x along the view the half-width is x' tan(40) / cos(...) for a pinhole image, so we
        // check the footprint's extent and that every hit lies inside the analytic trapezoid.
        let space = flat();
        let cam = Beams::new(&preset("autoscoop-camera").unwrap());
        let pose = Pose {
            pitch_deg: 50.0,
            ..Pose::at(1.0, 0.0, 7.0)
        };
        let grid = GroundGrid::from_polygons(
            &[vec![
                [0.0, -50.0],
                [100.0, -50.0],
                [100.0, 50.0],
                [0.0, 50.0],
            ]],
            1.0,
        )
        .unwrap();
        let hits = ground_hits(&space, &cam, &pose, &grid);
        let h = 6.8f64;
        let far = h / (10f64).to_radians().tan();
        let max_x = hits
            .points
            .iter()
            .map(|p| p[0] - 1.0)
            .fold(f64::MIN, f64::max);
        let min_x = hits
            .points
            .iter()
            .map(|p| p[0] - 1.0)
            .fold(f64::MAX, f64::min);
        // The outermost rays pass a half-pixel inside the image edge.
        assert!((max_x - far).abs() < 1.5, "far edge {max_x} vs {far}");
        assert!(min_x.abs() < 0.3, "near edge {min_x}");
        // Pinhole geometry: a ray through image point (u, v) (tangents, u left, v up) meets the
        // ground where the camera's forward axis, tilted by the pitch, gives it. Every hit's
        // lateral offset is within the image's horizontal half-angle as seen along its ray.
        let (sp, cp) = 50f64.to_radians().sin_cos();
        let tan_h = 40f64.to_radians().tan();
        for p in &hits.points {
            let (dx, dy) = (p[0] - 1.0, p[1]);
            // Camera-frame coordinates of the ground point (x forward, y left, z up).
            let fwd = dx * cp + h * sp;
            assert!(fwd > 0.0);
            assert!(
                (dy / fwd).abs() <= tan_h + 0.02,
                "{p:?} outside the field of view"
            );
        }
        assert_eq!(
            hits.points.len(),
            cam.dirs.len(),
            "every ray meets the ground"
        );
    }

    /// The packet kernels give the plain walk's hit points to the bit, on the sample site with
    /// a camera at seeded random poses.
    #[test]
    fn packets_and_the_plain_walk_give_the_same_ground_hits() {
        use rand::{RngExt, SeedableRng};
        let points = crate::synth::intersection(1).points;
        let spec = SpaceSpec {
            min: [-40.0, -20.0, -1.0],
            max: [40.0, 20.0, 9.0],
            voxel_m: 0.4,
        };
        let space = OccupancySpace::from_points(spec, &points).unwrap();
        let grid = GroundGrid::from_polygons(
            &[vec![[-40.0, -7.0], [40.0, -7.0], [40.0, 7.0], [-40.0, 7.0]]],
            1.0,
        )
        .unwrap();
        let cam = Beams::new(&preset("autoscoop-camera").unwrap());
        let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
        for _ in 0..6 {
            let pose = Pose {
                roll_deg: rng.random_range(-5.0..5.0),
                pitch_deg: rng.random_range(20.0..70.0),
                yaw_deg: rng.random_range(-180.0..180.0),
                ..Pose::at(
                    rng.random_range(-30.0..30.0),
                    rng.random_range(-10.0..10.0),
                    rng.random_range(3.0..8.0),
                )
            };
            let plain = ground_hits_with(&space, &cam, &pose, &grid, false);
            let simd = ground_hits_with(&space, &cam, &pose, &grid, true);
            assert!(plain.points.len() > 1000);
            assert_eq!(plain.counts, simd.counts, "{pose:?}");
            let bits = |h: &GroundHits| -> Vec<[u64; 2]> {
                h.points.iter().map(|p| p.map(f64::to_bits)).collect()
            };
            assert_eq!(bits(&plain), bits(&simd), "{pose:?}");
        }
    }

    #[test]
    fn covered_area_on_flat_ground_matches_the_analytic_footprint() {
        // A solid-state lidar pointing straight down from 10.2 m: 40 x 40 deg, 400 x 400 beams.
        // On the ground's top (h = 10 m) a beam of row angle e and column angle a lands at
        // x = h tan e, y = sqrt(h^2 + x^2) tan a: the footprint is
        // |x| <= h tan 20, |y| <= sqrt(h^2 + x^2) tan 20, of area
        // integral over x of 2 tan 20 sqrt(h^2 + x^2).
        let text = "name='down'\nkind='solid_state_lidar'\nrange_m=50\nhorizontal_fov_deg=40\n\
                    vertical_fov_deg=40\nrows=400\ncolumns=400\n";
        let beams = Beams::new(
            &crate::sensor::SensorModel::from_toml_str(text, std::path::Path::new("d.toml"))
                .unwrap(),
        );
        let space = flat();
        let pose = Pose {
            pitch_deg: 90.0,
            ..Pose::at(50.0, 0.0, 10.2)
        };
        let grid = GroundGrid::from_polygons(
            &[vec![
                [30.0, -20.0],
                [70.0, -20.0],
                [70.0, 20.0],
                [30.0, 20.0],
            ]],
            0.1,
        )
        .unwrap();
        let hits = ground_hits(&space, &beams, &pose, &grid);
        let (h, t) = (10.0f64, 20f64.to_radians().tan());
        let n = 10_000;
        let dx = 2.0 * h * t / n as f64;
        let analytic: f64 = (0..n)
            .map(|i| {
                let x = -h * t + (i as f64 + 0.5) * dx;
                2.0 * t * (h * h + x * x).sqrt() * dx
            })
            .sum();
        // About 2,700 hits per m^2: a threshold of 4 per m^2 (one hit in a 0.1 m cell) covers
        // the footprint; its boundary cells, partly covered, make the difference.
        let area = hits.covered_target_m2(&grid, 4.0, CoverageTest::Density);
        assert!(
            (area - analytic).abs() / analytic < 0.05,
            "{area} vs {analytic}"
        );
        // A threshold above any cell's density covers nothing.
        assert_eq!(
            hits.covered_target_m2(&grid, 1e6, CoverageTest::Density),
            0.0
        );
        // The alpha test, whatever the threshold: the footprint's outline.
        let inside = hits.covered_target_m2(&grid, 1e6, CoverageTest::Alpha);
        assert!(
            (inside - analytic).abs() / analytic < 0.05,
            "{inside} vs {analytic}"
        );
    }

    #[test]
    fn the_alpha_shape_of_a_filled_square_is_its_outline() {
        let pts: Vec<[f64; 2]> = (0..=20)
            .flat_map(|i| (0..=20).map(move |j| [i as f64, j as f64]))
            .collect();
        let rings = alpha_shape(&pts, 1.0);
        assert_eq!(rings.len(), 1, "{rings:?}");
        assert_eq!(
            rings[0].len(),
            80,
            "the 80 lattice points on the square's edge"
        );
        assert!((ring_area(&rings[0]) - 400.0).abs() < 1e-9);
        // An L shape keeps its notch, which a convex hull would fill (400 - 100 + 50 for a hull
        // over the notch): only the inner corner's lattice point falls inside, cut by the
        // diagonal edge whose empty circle of radius 1 lies in the notch: 300 + 0.5.
        let l: Vec<[f64; 2]> = pts
            .iter()
            .copied()
            .filter(|p| p[0] <= 10.0 || p[1] <= 10.0)
            .collect();
        let rings = alpha_shape(&l, 1.0);
        assert!(
            (ring_area(&rings[0]) - 300.5).abs() < 1e-9,
            "{}",
            ring_area(&rings[0])
        );
        assert!(alpha_shape(&pts[..2], 1.0).is_empty());
    }

    /// A lattice of `step` over [x0, x1] x [y0, y1].
    fn lattice(x0: f64, x1: f64, y0: f64, y1: f64, step: f64) -> Vec<[f64; 2]> {
        let (nx, ny) = (
            ((x1 - x0) / step).round() as i64,
            ((y1 - y0) / step).round() as i64,
        );
        (0..=nx)
            .flat_map(|i| (0..=ny).map(move |j| [x0 + i as f64 * step, y0 + j as f64 * step]))
            .collect()
    }

    #[test]
    fn the_alpha_test_covers_the_cells_inside_a_hand_made_outline() {
        // A 10 x 10 m square of hits every 0.5 m: its field of view is the square, and the
        // cells of a 1 m grid over [-2, 12] whose centre is inside are its 100.
        let square = lattice(0.0, 10.0, 0.0, 10.0, 0.5);
        let fov = Fov::of(&square, 1.0);
        assert!((fov.area_m2() - 100.0).abs() < 1e-9, "{}", fov.area_m2());
        let c = fov.centroid().unwrap();
        assert!(
            (c[0] - 5.0).abs() < 1e-9 && (c[1] - 5.0).abs() < 1e-9,
            "{c:?}"
        );
        let grid = GroundGrid::from_polygons(
            &[vec![[-2.0, -2.0], [12.0, -2.0], [12.0, 12.0], [-2.0, 12.0]]],
            1.0,
        )
        .unwrap();
        let inside = fov.cells_of(&grid);
        assert_eq!(inside.iter().filter(|c| **c).count(), 100);
        assert!(
            inside[2 + 14 * 2] && !inside[1 + 14 * 2],
            "the square's first cell is (2, 2)"
        );
        // Hits every 1.5 m over a 9 x 9 m square, one per cell at most: the density test (2
        // hits per m^2) covers nothing, the alpha test (alpha 3 cells, so no hit moves onto
        // the lattice of alpha / 2) the 81 cells of the square between the rays.
        let sparse = lattice(0.0, 9.0, 0.0, 9.0, 1.5);
        let mut counts = vec![0u32; 14 * 14];
        for p in &sparse {
            if let Some(c) = grid.cell_of(p[0], p[1]) {
                counts[c] += 1;
            }
        }
        let hits = GroundHits {
            counts,
            points: sparse,
        };
        let n = |test| {
            hits.covered(&grid, 2.0, test)
                .iter()
                .filter(|c| **c)
                .count()
        };
        assert_eq!(n(CoverageTest::Density), 0);
        assert_eq!(n(CoverageTest::Alpha), 81);
        assert_eq!(
            hits.covered_target_m2(&grid, 2.0, CoverageTest::Alpha),
            81.0
        );
    }

    #[test]
    fn an_outline_keeps_each_piece_where_two_touch_at_a_corner() {
        // Two triangles meeting at (0, 0), a bow tie: the triangles across its waist have a
        // circumradius of 2.5 > alpha 2, its wings 1.25. Two rings of 2 m^2, not one figure of
        // eight (which the earlier edge chaining could leave open, dropping the outline).
        let tie = [
            [0.0, 0.0],
            [-2.0, 1.0],
            [-2.0, -1.0],
            [2.0, 1.0],
            [2.0, -1.0],
        ];
        let fov = Fov::of(&tie, 2.0);
        let rings = fov.outline();
        assert_eq!(rings.len(), 2, "{rings:?}");
        for r in &rings {
            assert_eq!(r.len(), 3, "{r:?}");
            assert!((ring_area(r) - 2.0).abs() < 1e-9, "{}", ring_area(r));
        }
        assert!((fov.area_m2() - 4.0).abs() < 1e-9);
        // A ring with a hole: a square frame 1 m wide around a 4 x 4 m hole.
        let frame: Vec<[f64; 2]> = lattice(0.0, 6.0, 0.0, 6.0, 0.5)
            .into_iter()
            .filter(|p| p[0] <= 1.0 || p[0] >= 5.0 || p[1] <= 1.0 || p[1] >= 5.0)
            .collect();
        // Each of the hole's four corners gets the lattice's half-cell triangle across it (as
        // the L's notch above): 20 + 4 x 0.125 m^2, the hole 16 - 0.5.
        let fov = Fov::of(&frame, 0.5);
        assert!((fov.area_m2() - 20.5).abs() < 1e-9, "{}", fov.area_m2());
        let rings = fov.outline();
        assert_eq!(rings.len(), 2);
        assert!(
            (ring_area(&rings[0]) - 36.0).abs() < 1e-9,
            "{}",
            ring_area(&rings[0])
        );
        assert!(
            (ring_area(&rings[1]) - 15.5).abs() < 1e-9,
            "{}",
            ring_area(&rings[1])
        );
        // Collinear hits hold no area.
        assert!(Fov::of(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [3.0, 0.0]], 1.0).is_empty());
    }

    #[test]
    fn target_cells_are_those_whose_centre_is_inside() {
        let g =
            GroundGrid::from_polygons(&[vec![[0.0, 0.0], [4.0, 0.0], [0.0, 4.0]]], 1.0).unwrap();
        assert_eq!(g.dims, [4, 4]);
        // Centres (i + 0.5, j + 0.5) with i + j + 1 < 4: 6 cells.
        assert_eq!(g.target_cells(), 6);
        assert_eq!(g.cell_of(3.5, 0.5), Some(3));
        assert_eq!(g.cell_of(-0.1, 0.5), None);
        assert!(GroundGrid::from_polygons(&[], 1.0).is_err());
        assert!(
            GroundGrid::from_polygons(&[vec![[0.0, 0.0], [1.0, 1.0], [0.0, 1.0]]], 0.0).is_err()
        );
    }
}
