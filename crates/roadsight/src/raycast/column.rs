//! The column walk: the exact traversal, one column of voxels at a time.
//!
//! The grid's linear index is z-fastest, so a column `(i, j)` is a run of `H` consecutive bits.
//! The walk steps through the columns the beam's projection on the ground crosses (a 2D
//! Amanatides & Woo walk) and, in each column, takes the whole range of layers the beam passes
//! between entering and leaving it at once: one read of the column's bits and one mask find the
//! first weighted voxel. It visits exactly the voxels of [`super::exact::walk`] (the same
//! segment, cut by the same planes), in far fewer steps for steep beams, and hands back the
//! traversed voxels as column runs, so marking LO sets whole runs of bits.
//!
//! Requires `H <= 64` (a column fits a word); [`super::exact::walk`] serves taller grids.

use super::{Ray, clamped_voxel};
use crate::grid::OccupancySpace;

/// The voxels of one column a beam traverses: linear indices `base + lo ..= base + hi`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Run {
    /// The linear index of the column's voxel at `k = 0`.
    pub base: u32,
    /// The lowest layer traversed.
    pub lo: u8,
    /// The highest layer traversed.
    pub hi: u8,
}

/// The largest grid height the column walk handles.
pub const MAX_HEIGHT: usize = 64;

#[inline]
fn layer(z: f64, h: usize) -> usize {
    if z <= 0.0 {
        0
    } else {
        (z as usize).min(h - 1)
    }
}

#[inline]
fn run_mask(a: usize, b: usize) -> u64 {
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    let n = hi - lo + 1;
    (if n == 64 { u64::MAX } else { (1u64 << n) - 1 }) << lo
}

/// Walks `ray` column by column until its first hit, its range or the grid's boundary, with the
/// rules of [`super::exact::walk`] (the sensor's own voxel and voxels entered nearer than
/// `ray.t_min_hit` are passed through).
///
/// `runs` is cleared, then receives the traversed voxels as column runs in traversal order, the
/// hit included in the last. Returns the hit's linear index, or `None`.
///
/// The grid must be at most [`MAX_HEIGHT`] voxels tall.
pub fn walk(space: &OccupancySpace, ray: &Ray, runs: &mut Vec<Run>) -> Option<u32> {
    runs.clear();
    let dims = space.dims();
    let h = dims[2];
    debug_assert!(h <= MAX_HEIGHT);
    let (t0, t1) = ray.clip(dims)?;
    let start = [
        ray.origin[0] + ray.dir[0] * t0,
        ray.origin[1] + ray.dir[1] * t0,
        ray.origin[2] + ray.dir[2] * t0,
    ];
    let v3 = clamped_voxel(start, dims);
    let mut v = [v3[0], v3[1]];
    let mut step = [0isize; 2];
    let mut t_next = [f64::INFINITY; 2];
    let mut t_delta = [f64::INFINITY; 2];
    for a in 0..2 {
        let d = ray.dir[a];
        if d > 0.0 {
            step[a] = 1;
            t_next[a] = (v[a] as f64 + 1.0 - ray.origin[a]) / d;
            t_delta[a] = 1.0 / d;
        } else if d < 0.0 {
            step[a] = -1;
            t_next[a] = (v[a] as f64 - ray.origin[a]) / d;
            t_delta[a] = -1.0 / d;
        }
    }
    let (oz, dz) = (ray.origin[2], ray.dir[2]);
    let col_stride = [h, h * dims[0]];
    let mut base = h * (v[0] + dims[0] * v[1]);
    let weights = space.weights();
    let mut t_in = t0;
    let mut ka = v3[2];
    let mut own = t0 == 0.0;
    loop {
        let t_out = t_next[0].min(t_next[1]).min(t1);
        let kb = layer(oz + dz * t_out, h);
        let range = run_mask(ka, kb);
        let mut candidates = weights.bits(base, h) & range;
        if candidates != 0 {
            if own {
                candidates &= !(1u64 << ka);
            }
            if t_in < ray.t_min_hit {
                if t_out <= ray.t_min_hit {
                    candidates = 0;
                } else {
                    candidates &= !run_mask(ka, layer(oz + dz * ray.t_min_hit, h));
                }
            }
            if candidates != 0 {
                let k = if dz < 0.0 {
                    63 - candidates.leading_zeros() as usize
                } else {
                    candidates.trailing_zeros() as usize
                };
                runs.push(Run {
                    base: base as u32,
                    lo: ka.min(k) as u8,
                    hi: ka.max(k) as u8,
                });
                return Some((base + k) as u32);
            }
        }
        runs.push(Run {
            base: base as u32,
            lo: ka.min(kb) as u8,
            hi: ka.max(kb) as u8,
        });
        if t_out >= t1 {
            return None;
        }
        let a = if t_next[0] <= t_next[1] { 0 } else { 1 };
        let nv = v[a] as isize + step[a];
        if nv < 0 || nv >= dims[a] as isize {
            return None;
        }
        v[a] = nv as usize;
        base = (base as isize + step[a] * col_stride[a] as isize) as usize;
        t_in = t_next[a];
        t_next[a] += t_delta[a];
        ka = kb;
        own = false;
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn masks() {
        assert_eq!(super::run_mask(3, 1), 0b1110);
        assert_eq!(super::run_mask(0, 63), u64::MAX);
        assert_eq!(super::run_mask(5, 5), 1 << 5);
    }
}
