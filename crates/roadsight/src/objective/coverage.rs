//! Ground coverage (AutoSCOOP, Hermann et al.): a target area on the ground, cut into square
//! cells, is covered where a sensor's rays hit it densely enough.
//!
//! Each ray is walked through the occupancy space to its first hit (the exact walk, in packets
//! of 8 rays on CPUs with AVX2 or AVX-512, with the same hits and distances); the hit
//! point (where the ray enters the hit voxel) is projected vertically onto the ground plane, and
//! counted in the cell of the ground grid under it. A target cell is **covered** when its hit
//! density, hits / cell area, reaches the detection threshold `chi` (hits per square metre).
//! Rays that meet nothing, or hit outside the ground grid, count for no cell.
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
    /// The cells whose density reaches `chi` hits per square metre.
    pub fn covered(&self, grid: &GroundGrid, chi: f64) -> Vec<bool> {
        let need = chi * grid.cell_m * grid.cell_m;
        self.counts
            .iter()
            .map(|&n| n as f64 >= need - 1e-9)
            .collect()
    }

    /// The covered target area in square metres.
    pub fn covered_target_m2(&self, grid: &GroundGrid, chi: f64) -> f64 {
        let covered = self.covered(grid, chi);
        let n = covered
            .iter()
            .zip(&grid.target)
            .filter(|(c, t)| **c && **t)
            .count();
        n as f64 * grid.cell_m * grid.cell_m
    }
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

/// The alpha shape (Edelsbrunner) of `points`: the edges `pq` no longer than `2 alpha` for which
/// one of the two circles of radius `alpha` through `p` and `q` holds no other point, chained
/// into closed rings, the largest area first. Points are first merged onto a lattice of `alpha / 2`, which
/// keeps the outline to within `alpha / 4` and the work small.
pub fn alpha_shape(points: &[[f64; 2]], alpha: f64) -> Vec<Vec<[f64; 2]>> {
    use std::collections::HashMap;
    if !(alpha.is_finite() && alpha > 0.0) || points.len() < 3 {
        return Vec::new();
    }
    // Merge near-duplicates on a lattice of alpha / 2.
    let q = alpha / 2.0;
    let mut seen: HashMap<(i64, i64), usize> = HashMap::new();
    let mut pts: Vec<[f64; 2]> = Vec::new();
    for p in points {
        let key = ((p[0] / q).round() as i64, (p[1] / q).round() as i64);
        seen.entry(key).or_insert_with(|| {
            pts.push([key.0 as f64 * q, key.1 as f64 * q]);
            pts.len() - 1
        });
    }
    // A spatial hash of cells of 2 alpha.
    let c = 2.0 * alpha;
    let cell = |p: &[f64; 2]| ((p[0] / c).floor() as i64, (p[1] / c).floor() as i64);
    let mut hash: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for (i, p) in pts.iter().enumerate() {
        hash.entry(cell(p)).or_default().push(i);
    }
    let near = |p: &[f64; 2]| {
        let (cx, cy) = cell(p);
        (-1..=1).flat_map(move |dx| (-1..=1).map(move |dy| (cx + dx, cy + dy)))
    };
    let eps = 1e-9 * alpha;
    let mut edges: Vec<(usize, usize)> = Vec::new();
    for (i, p) in pts.iter().enumerate() {
        for key in near(p) {
            let Some(list) = hash.get(&key) else { continue };
            for &j in list {
                if j <= i {
                    continue;
                }
                let r = pts[j];
                let (dx, dy) = (r[0] - p[0], r[1] - p[1]);
                let d2 = dx * dx + dy * dy;
                if d2 > c * c || d2 == 0.0 {
                    continue;
                }
                let h = (alpha * alpha - d2 / 4.0).max(0.0).sqrt();
                let d = d2.sqrt();
                let m = [(p[0] + r[0]) / 2.0, (p[1] + r[1]) / 2.0];
                for sign in [1.0, -1.0] {
                    let centre = [m[0] - sign * h * dy / d, m[1] + sign * h * dx / d];
                    let empty = near(&centre).all(|k| {
                        hash.get(&k).is_none_or(|l| {
                            l.iter().all(|&n| {
                                n == i || n == j || {
                                    let (ex, ey) = (pts[n][0] - centre[0], pts[n][1] - centre[1]);
                                    ex * ex + ey * ey >= alpha * alpha - eps
                                }
                            })
                        })
                    });
                    if empty {
                        edges.push((i, j));
                        break;
                    }
                }
            }
        }
    }
    // Chain the boundary edges into rings.
    let mut adj: HashMap<usize, Vec<usize>> = HashMap::new();
    for &(a, b) in &edges {
        adj.entry(a).or_default().push(b);
        adj.entry(b).or_default().push(a);
    }
    let mut used: std::collections::HashSet<(usize, usize)> = std::collections::HashSet::new();
    let mut rings = Vec::new();
    let mut starts: Vec<usize> = adj.keys().copied().collect();
    starts.sort_unstable();
    for start in starts {
        for &next in &adj[&start] {
            if used.contains(&(start.min(next), start.max(next))) {
                continue;
            }
            let mut ring = vec![pts[start]];
            let (mut prev, mut cur) = (start, next);
            used.insert((start.min(next), start.max(next)));
            while cur != start && ring.len() <= edges.len() {
                ring.push(pts[cur]);
                let Some(&n) = adj[&cur]
                    .iter()
                    .find(|&&n| n != prev && !used.contains(&(cur.min(n), cur.max(n))))
                else {
                    break;
                };
                used.insert((cur.min(n), cur.max(n)));
                (prev, cur) = (cur, n);
            }
            if cur == start && ring.len() >= 3 {
                rings.push(ring);
            }
        }
    }
    rings.sort_by(|a, b| ring_area(b).total_cmp(&ring_area(a)));
    rings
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
        let area = hits.covered_target_m2(&grid, 4.0);
        assert!(
            (area - analytic).abs() / analytic < 0.05,
            "{area} vs {analytic}"
        );
        // A threshold above any cell's density covers nothing.
        assert_eq!(hits.covered_target_m2(&grid, 1e6), 0.0);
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
