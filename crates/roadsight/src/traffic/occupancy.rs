//! The probabilistic occupancy of road users and its entropy, after Hu et al. (CVPR 2022).
//!
//! - p_c(v) is the fraction of frames in which voxel v lies inside a box of class c: its centre
//!   is inside the box (two boxes of one class over the same voxel in one frame count once).
//! - H(v) = sum over classes of w_c (-p log2 p - (1 - p) log2(1 - p)), with w_c the
//!   `[traffic] class_weights` (1 each by default): a voxel always or never occupied carries no
//!   information, one occupied half the time one bit per class.
//! - `traffic_entropy` sums H over the voxels the beams traverse up to their first static hit
//!   (LO's set). It is kept in whole millibits so that sums are exact integers, whatever the
//!   order and the thread count: each voxel's H is rounded once to 1/1000 bit.

use std::collections::HashMap;

use rayon::prelude::*;

use super::{Class, Traffic};
use crate::grid::{BitGrid, OccupancySpace};

/// How often each voxel is occupied by each class.
#[derive(Debug, Clone, PartialEq)]
pub struct Occupancy {
    /// The frames counted.
    pub frames: usize,
    /// By [`Class::index`]: (voxel index, frames in which a box of the class covers it),
    /// ascending by voxel.
    pub counts: Vec<Vec<(u32, u32)>>,
}

/// The voxels whose centre lies inside box `b` of `space`, ascending.
pub fn voxels_in(space: &OccupancySpace, b: &super::RoadBox, out: &mut Vec<u32>) {
    let (lo, hi) = b.bounds();
    let dims = space.dims();
    let min = space.spec().min;
    let v = space.voxel_m();
    let mut range = [(0usize, 0usize); 3];
    for a in 0..3 {
        // Centres at min + (i + 0.5) v inside [lo, hi].
        let first = ((lo[a] - min[a]) / v - 0.5).ceil().max(0.0);
        let last = ((hi[a] - min[a]) / v - 0.5)
            .floor()
            .min(dims[a] as f64 - 1.0);
        if first.is_nan() || last.is_nan() || first > last {
            return;
        }
        range[a] = (first as usize, last as usize);
    }
    for j in range[1].0..=range[1].1 {
        for i in range[0].0..=range[0].1 {
            for k in range[2].0..=range[2].1 {
                let c = space.centre([i, j, k]);
                if b.contains(c) {
                    out.push(space.index([i, j, k]) as u32);
                }
            }
        }
    }
}

impl Occupancy {
    /// Counts, for every voxel and class, the frames in which a box of the class covers it.
    /// Frames are counted in parallel; the result does not depend on the thread count.
    pub fn of(space: &OccupancySpace, traffic: &Traffic) -> Occupancy {
        let counts = Class::ALL
            .par_iter()
            .map(|&class| {
                let mut count: HashMap<u32, u32> = HashMap::new();
                let mut frame_voxels = Vec::new();
                for f in &traffic.frames {
                    frame_voxels.clear();
                    for b in f.boxes.iter().filter(|b| b.class == class) {
                        voxels_in(space, b, &mut frame_voxels);
                    }
                    frame_voxels.sort_unstable();
                    frame_voxels.dedup();
                    for &v in &frame_voxels {
                        *count.entry(v).or_insert(0) += 1;
                    }
                }
                let mut v: Vec<(u32, u32)> = count.into_iter().collect();
                v.sort_unstable();
                v
            })
            .collect();
        Occupancy {
            frames: traffic.frames.len(),
            counts,
        }
    }

    /// p(v) of all classes together for a top view: per (x, y) column, the largest fraction of
    /// frames any voxel of the column is occupied by any class. Row-major, `dims[1]` rows of
    /// `dims[0]` columns.
    pub fn top_view(&self, space: &OccupancySpace) -> Vec<f64> {
        let [w, d, _] = space.dims();
        let mut out = vec![0.0f64; w * d];
        if self.frames == 0 {
            return out;
        }
        for class in &self.counts {
            for &(v, n) in class {
                let [i, j, _] = space.voxel(v as usize);
                let p = f64::from(n) / self.frames as f64;
                let cell = &mut out[j * w + i];
                *cell = cell.max(p);
            }
        }
        out
    }

    /// Each voxel's entropy weight in millibits, with `class_weights` by [`Class::index`].
    pub fn entropy_weights(&self, class_weights: &[f64; 6]) -> VoxelWeights {
        let mut h: HashMap<u32, f64> = HashMap::new();
        if self.frames > 0 {
            for (c, class) in self.counts.iter().enumerate() {
                if class_weights[c] == 0.0 {
                    continue;
                }
                for &(v, n) in class {
                    let p = f64::from(n) / self.frames as f64;
                    *h.entry(v).or_insert(0.0) += class_weights[c] * binary_entropy(p);
                }
            }
        }
        let mut entries: Vec<(u32, u32)> = h
            .into_iter()
            .map(|(v, bits)| (v, (bits * 1000.0).round() as u32))
            .filter(|&(_, w)| w > 0)
            .collect();
        entries.sort_unstable();
        VoxelWeights {
            voxels: entries.iter().map(|e| e.0).collect(),
            weights: entries.iter().map(|e| e.1).collect(),
        }
    }
}

/// -p log2 p - (1 - p) log2(1 - p), 0 at p = 0 and p = 1.
pub fn binary_entropy(p: f64) -> f64 {
    let term = |q: f64| {
        if q <= 0.0 || q >= 1.0 {
            0.0
        } else {
            -q * q.log2()
        }
    };
    term(p) + term(1.0 - p)
}

/// Integer weights on a few voxels (the rest weigh 0): the value of a voxel set is the sum of
/// its voxels' weights.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VoxelWeights {
    /// The weighted voxels, ascending.
    pub voxels: Vec<u32>,
    /// Their weights (millibits for the entropy).
    pub weights: Vec<u32>,
}

impl VoxelWeights {
    /// The sum of the weights of the voxels in `set`.
    pub fn sum_over(&self, set: &BitGrid) -> usize {
        self.voxels
            .iter()
            .zip(&self.weights)
            .filter(|(v, _)| set.get(**v as usize))
            .map(|(_, w)| *w as usize)
            .sum()
    }

    /// The sum of the weights of the voxels in `a` or `b`.
    pub fn sum_over_union(&self, a: &BitGrid, b: &BitGrid) -> usize {
        self.voxels
            .iter()
            .zip(&self.weights)
            .filter(|(v, _)| a.get(**v as usize) || b.get(**v as usize))
            .map(|(_, w)| *w as usize)
            .sum()
    }

    /// The total weight: the value of a set holding every voxel.
    pub fn total(&self) -> usize {
        self.weights.iter().map(|w| *w as usize).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::SpaceSpec;
    use crate::traffic::{Frame, RoadBox};

    #[test]
    fn entropy_is_one_bit_at_one_half() {
        assert_eq!(binary_entropy(0.0), 0.0);
        assert_eq!(binary_entropy(1.0), 0.0);
        assert!((binary_entropy(0.5) - 1.0).abs() < 1e-15);
        // H(1/4) = 0.811278...
        assert!((binary_entropy(0.25) - 0.811_278_124_459_132_8).abs() < 1e-12);
    }

    #[test]
    fn occupancy_and_entropy_of_a_known_sequence() -> crate::Result<()> {
        let spec = SpaceSpec {
            min: [0.0, 0.0, 0.0],
            max: [4.0, 4.0, 2.0],
            voxel_m: 1.0,
        };
        let space = OccupancySpace::empty(spec)?;
        // A 1 x 1 x 1 m car over voxel (1, 1, 0) in frames 0 and 1 of 4; a pedestrian box over
        // the same voxel in frame 0 (another class); a second car over it in frame 1 too (one
        // class counts once per frame).
        let b = |id, class, x: f64| RoadBox {
            id,
            class,
            x,
            y: 1.5,
            z: 0.0,
            length_m: 1.0,
            width_m: 1.0,
            height_m: 1.0,
            yaw_deg: 0.0,
        };
        let t = Traffic {
            frames: vec![
                Frame {
                    frame: 0,
                    boxes: vec![b(1, Class::Car, 1.5), b(2, Class::Pedestrian, 1.5)],
                },
                Frame {
                    frame: 1,
                    boxes: vec![b(1, Class::Car, 1.5), b(3, Class::Car, 1.5)],
                },
                Frame {
                    frame: 2,
                    boxes: vec![],
                },
                Frame {
                    frame: 3,
                    boxes: vec![b(1, Class::Car, 3.5)],
                },
            ],
            ..Traffic::default()
        };
        let occ = Occupancy::of(&space, &t);
        let v = space.index([1, 1, 0]) as u32;
        let u = space.index([3, 1, 0]) as u32;
        assert_eq!(occ.counts[Class::Car.index()], vec![(v, 2), (u, 1)]);
        assert_eq!(occ.counts[Class::Pedestrian.index()], vec![(v, 1)]);
        let w = occ.entropy_weights(&[1.0; 6]);
        // Voxel v: car p = 1/2 (1 bit), pedestrian p = 1/4 (0.811 bit): 1811 millibits.
        // Voxel u: car p = 1/4: 811 millibits.
        let mut by: Vec<(u32, u32)> = w
            .voxels
            .iter()
            .copied()
            .zip(w.weights.iter().copied())
            .collect();
        by.sort_unstable();
        let mut want = vec![(v, 1811), (u, 811)];
        want.sort_unstable();
        assert_eq!(by, want);
        // Pedestrians weighted 2: v = 1000 + 1623.
        let w2 = occ.entropy_weights(&[1.0, 1.0, 1.0, 1.0, 1.0, 2.0]);
        assert_eq!(w2.total(), 1000 + 1623 + 811);
        let mut set = BitGrid::new(space.voxel_count());
        set.set(u as usize);
        assert_eq!(w.sum_over(&set), 811);
        let top = occ.top_view(&space);
        assert_eq!(top[4 + 1], 0.5);
        assert_eq!(top[4 + 3], 0.25);
        Ok(())
    }
}
