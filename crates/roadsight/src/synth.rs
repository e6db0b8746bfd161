//! A deterministic synthetic intersection, the test and sample site of the core spine.
//!
//! Two crossing roads (a 16 m carriageway along x, a 14 m one along y) meet at the origin, with
//! 4 m sidewalks raised 0.15 m behind kerbs, a gently sloped ground (0.4 % along x, 0.2 % along
//! y), box buildings of 8-25 m in the four corners, traffic-signal poles with mast arms at the
//! corners, street lamps, trees (trunk and crown) and parked cars. Surfaces are sampled every
//! 0.25 m (ground) to 0.3 m (facades) with a small jitter, so every voxel of 0.4 m a surface
//! crosses holds a point. The same seed gives the same points on every machine.
//!
//! Classes follow ASPRS LAS: 2 ground, 6 building, 5 high vegetation, 1 unclassified (poles,
//! cars).

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

/// The site's extent in x and y: `[-HALF_X, HALF_X] x [-HALF_Y, HALF_Y]` metres.
pub const HALF_X: f64 = 90.0;
/// See [`HALF_X`].
pub const HALF_Y: f64 = 45.0;
const ROAD_A: f64 = 8.0; // half-width of the road along x
const ROAD_B: f64 = 7.0; // half-width of the road along y
const WALK: f64 = 4.0; // sidewalk width
const KERB_M: f64 = 0.15;

const GROUND: u8 = 2;
const BUILDING: u8 = 6;
const VEGETATION: u8 = 5;
const OTHER: u8 = 1;

/// A generated site: points in site metres and their LAS classes.
#[derive(Debug, Clone)]
pub struct Site {
    /// The points.
    pub points: Vec<[f64; 3]>,
    /// One ASPRS class per point.
    pub classification: Vec<u8>,
}

/// The height of the bare ground (road level) at `(x, y)`.
pub fn road_level(x: f64, y: f64) -> f64 {
    0.004 * x + 0.002 * y
}

/// The height of the ground surface at `(x, y)`: the road level, plus the kerb on sidewalks.
pub fn ground_level(x: f64, y: f64) -> f64 {
    let on_road = y.abs() < ROAD_A || x.abs() < ROAD_B;
    road_level(x, y) + if on_road { 0.0 } else { KERB_M }
}

struct Builder {
    rng: Pcg64,
    site: Site,
    jitter: f64,
}

impl Builder {
    fn push(&mut self, p: [f64; 3], class: u8) {
        let j = self.jitter;
        let q = [
            p[0] + self.rng.random_range(-j..=j),
            p[1] + self.rng.random_range(-j..=j),
            p[2] + self.rng.random_range(-j..=j),
        ];
        self.site.points.push(q);
        self.site.classification.push(class);
    }

    /// A vertical rectangle from `(x0, y0)` to `(x1, y1)`, `z0` to `z1`.
    fn wall(&mut self, a: [f64; 2], b: [f64; 2], z0: f64, z1: f64, step: f64, class: u8) {
        let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        let nu = (len / step).ceil().max(1.0) as usize;
        let nz = ((z1 - z0) / step).ceil().max(1.0) as usize;
        for i in 0..=nu {
            let t = i as f64 / nu as f64;
            let x = a[0] + (b[0] - a[0]) * t;
            let y = a[1] + (b[1] - a[1]) * t;
            for k in 0..=nz {
                self.push([x, y, z0 + (z1 - z0) * k as f64 / nz as f64], class);
            }
        }
    }

    /// An axis-aligned box's four sides and its top.
    fn block(&mut self, min: [f64; 3], max: [f64; 3], step: f64, class: u8, top: bool) {
        let c = [
            [min[0], min[1]],
            [max[0], min[1]],
            [max[0], max[1]],
            [min[0], max[1]],
        ];
        for s in 0..4 {
            self.wall(c[s], c[(s + 1) % 4], min[2], max[2], step, class);
        }
        if top {
            let nx = ((max[0] - min[0]) / step).ceil() as usize;
            let ny = ((max[1] - min[1]) / step).ceil() as usize;
            for i in 0..=nx {
                for j in 0..=ny {
                    let x = min[0] + (max[0] - min[0]) * i as f64 / nx as f64;
                    let y = min[1] + (max[1] - min[1]) * j as f64 / ny as f64;
                    self.push([x, y, max[2]], class);
                }
            }
        }
    }

    /// A vertical cylinder of radius `r` around `(x, y)`.
    fn cylinder(&mut self, [x, y]: [f64; 2], r: f64, [z0, z1]: [f64; 2], step: f64, class: u8) {
        let around = ((std::f64::consts::TAU * r / step).ceil() as usize).max(6);
        let nz = ((z1 - z0) / step).ceil().max(1.0) as usize;
        for k in 0..=nz {
            let z = z0 + (z1 - z0) * k as f64 / nz as f64;
            for i in 0..around {
                let a = std::f64::consts::TAU * i as f64 / around as f64;
                self.push([x + r * a.cos(), y + r * a.sin(), z], class);
            }
        }
    }

    /// A horizontal bar from `a` to `b` (a signal's mast arm).
    fn bar(&mut self, a: [f64; 3], b: [f64; 3], step: f64, class: u8) {
        let len = (0..3).map(|i| (b[i] - a[i]).powi(2)).sum::<f64>().sqrt();
        let n = (len / step).ceil().max(1.0) as usize;
        for i in 0..=n {
            let t = i as f64 / n as f64;
            self.push(
                [
                    a[0] + (b[0] - a[0]) * t,
                    a[1] + (b[1] - a[1]) * t,
                    a[2] + (b[2] - a[2]) * t,
                ],
                class,
            );
        }
    }

    /// A tree crown: points spread in a sphere shell of radius `r`.
    fn crown(&mut self, c: [f64; 3], r: f64, step: f64) {
        let area = 4.0 * std::f64::consts::PI * r * r;
        let n = (area / (step * step)) as usize;
        for _ in 0..n {
            // Uniform on the sphere, then pulled inwards a little: foliage has depth.
            let z: f64 = self.rng.random_range(-1.0..=1.0);
            let a: f64 = self.rng.random_range(0.0..std::f64::consts::TAU);
            let s = (1.0 - z * z).sqrt();
            let d = r * self.rng.random_range(0.8..=1.0);
            self.push(
                [c[0] + d * s * a.cos(), c[1] + d * s * a.sin(), c[2] + d * z],
                VEGETATION,
            );
        }
    }
}

/// Where the benches and examples stand their level lidar: 4.5 m above the ground at the
/// south-west corner (site metres).
pub const BENCH_SENSOR: [f64; 3] = [-8.6, -9.6, 4.5];

/// The space the benches and examples score poses on: the site of seed 1 (the points of
/// `examples/intersection/site.laz`) in 0.4 m voxels over `[-80, 80] x [-36, 36] x [-1, 9]` m,
/// 400 x 180 x 25 voxels.
///
/// # Errors
/// None in practice: the same errors as [`crate::grid::OccupancySpace::from_points`].
pub fn bench_space() -> crate::Result<crate::grid::OccupancySpace> {
    let spec = crate::grid::SpaceSpec {
        min: [-80.0, -36.0, -1.0],
        max: [80.0, 36.0, 9.0],
        voxel_m: 0.4,
    };
    crate::grid::OccupancySpace::from_points(spec, &intersection(1).points)
}

/// Generates the intersection for `seed`.
pub fn intersection(seed: u64) -> Site {
    let mut b = Builder {
        rng: Pcg64::seed_from_u64(seed),
        site: Site {
            points: Vec::new(),
            classification: Vec::new(),
        },
        jitter: 0.03,
    };
    // Buildings: a row along road A in each quadrant, set back behind the sidewalk.
    let mut footprints: Vec<([f64; 2], [f64; 2])> = Vec::new();
    for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)] {
        let mut along = ROAD_B + WALK + b.rng.random_range(1.0..3.0);
        while along < HALF_X - 8.0 {
            let width = b.rng.random_range(10.0..22.0_f64).min(HALF_X - along);
            let depth = b.rng.random_range(10.0..20.0);
            let setback = ROAD_A + WALK + b.rng.random_range(0.5..2.5);
            let height = b.rng.random_range(8.0..25.0);
            let (x0, x1) = (sx * along, sx * (along + width));
            let (y0, y1) = (sy * setback, sy * (setback + depth));
            let min = [x0.min(x1), y0.min(y1)];
            let max = [x0.max(x1), y0.max(y1)];
            let base = ground_level(min[0], min[1]).min(ground_level(max[0], max[1]));
            b.block(
                [min[0], min[1], base],
                [max[0], max[1], base + height],
                0.3,
                BUILDING,
                false,
            );
            footprints.push((min, max));
            along += width + b.rng.random_range(1.5..5.0);
        }
    }
    // Ground, skipping building footprints; kerbs where a sidewalk meets a road.
    let step = 0.25;
    let nx = (2.0 * HALF_X / step) as usize;
    let ny = (2.0 * HALF_Y / step) as usize;
    for i in 0..=nx {
        let x = -HALF_X + i as f64 * step;
        for j in 0..=ny {
            let y = -HALF_Y + j as f64 * step;
            if footprints
                .iter()
                .any(|(lo, hi)| x > lo[0] && x < hi[0] && y > lo[1] && y < hi[1])
            {
                continue;
            }
            b.push([x, y, ground_level(x, y)], GROUND);
        }
    }
    for sy in [1.0, -1.0] {
        for sx in [1.0, -1.0] {
            let y = sy * ROAD_A;
            let xs = [sx * ROAD_B, sx * HALF_X];
            b.wall(
                [xs[0], y],
                [xs[1], y],
                road_level(0.0, y),
                road_level(0.0, y) + KERB_M,
                0.25,
                GROUND,
            );
            let x = sx * ROAD_B;
            let ys = [sy * ROAD_A, sy * HALF_Y];
            b.wall(
                [x, ys[0]],
                [x, ys[1]],
                road_level(x, 0.0),
                road_level(x, 0.0) + KERB_M,
                0.25,
                GROUND,
            );
        }
    }
    // Traffic signals at the four corners: a 6 m pole with a mast arm over the carriageway.
    for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)] {
        let (x, y) = (sx * (ROAD_B + 1.0), sy * (ROAD_A + 1.0));
        let g = ground_level(x, y);
        b.cylinder([x, y], 0.15, [g, g + 6.0], 0.2, OTHER);
        b.bar([x, y, g + 5.6], [x - sx * 5.0, y, g + 5.6], 0.2, OTHER);
        b.block(
            [x - sx * 5.2 - 0.2, y - 0.2, g + 4.6],
            [x - sx * 5.2 + 0.2, y + 0.2, g + 5.6],
            0.2,
            OTHER,
            true,
        );
    }
    // Street lamps every 25 m along road A, trees between them.
    let mut x = -HALF_X + 10.0;
    while x < HALF_X - 5.0 {
        if x.abs() > ROAD_B + WALK + 2.0 {
            for sy in [1.0, -1.0] {
                let y = sy * (ROAD_A + WALK - 0.6);
                let g = ground_level(x, y);
                b.cylinder([x, y], 0.12, [g, g + 8.0], 0.2, OTHER);
                let tx = x + 12.5;
                if tx.abs() > ROAD_B + WALK + 4.0 && tx < HALF_X - 3.0 {
                    let ty = sy * (ROAD_A + 1.5);
                    let tg = ground_level(tx, ty);
                    let r = b.rng.random_range(1.8..3.0);
                    b.cylinder([tx, ty], 0.2, [tg, tg + 2.6], 0.2, VEGETATION);
                    b.crown([tx, ty, tg + 2.6 + r], r, 0.3);
                }
            }
        }
        x += 25.0;
    }
    // Parked cars in the outer lanes of road A.
    for sy in [1.0, -1.0] {
        let mut x = -HALF_X + 5.0;
        while x < HALF_X - 5.0 {
            let len = b.rng.random_range(4.0..5.0);
            if x.abs() > ROAD_B + 12.0 && (x + len).abs() > ROAD_B + 12.0 && b.rng.random_bool(0.6)
            {
                let y0 = sy * (ROAD_A - 2.4);
                let y1 = sy * (ROAD_A - 0.6);
                let g = road_level(x, y0);
                b.block(
                    [x, y0.min(y1), g],
                    [x + len, y0.max(y1), g + 1.5],
                    0.2,
                    OTHER,
                    true,
                );
            }
            x += len + b.rng.random_range(1.0..6.0);
        }
    }
    b.site
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_site_other_seed_other_site() {
        let a = intersection(7);
        let b = intersection(7);
        assert_eq!(a.points, b.points);
        assert_ne!(a.points, intersection(8).points);
        assert_eq!(a.points.len(), a.classification.len());
        assert!(a.points.len() > 100_000);
    }

    #[test]
    fn buildings_are_8_to_25_m_tall() {
        let s = intersection(1);
        let top = s
            .points
            .iter()
            .zip(&s.classification)
            .filter(|(_, c)| **c == BUILDING)
            .map(|(p, _)| p[2])
            .fold(f64::MIN, f64::max);
        assert!(top > 8.0 && top < 25.5, "{top}");
    }
}
