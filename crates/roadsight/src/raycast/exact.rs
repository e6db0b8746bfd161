//! The exact walk: every voxel a segment passes through, in order (Amanatides & Woo 1987).

use super::{Ray, clamped_voxel};
use crate::grid::OccupancySpace;

/// Walks `ray` voxel by voxel from where it starts in the grid until its first hit, its range or
/// the grid's boundary.
///
/// `path` is cleared, then receives the linear index of every voxel traversed, in order, the
/// hit included. Returns the hit voxel's index, or `None` when the beam meets no weighted voxel
/// (then `path` holds the voxels it crossed, which count for nothing in LO).
///
/// The sensor's own voxel (when the sensor is inside the grid) is always passed through, and so
/// is a weighted voxel whose entry distance along the beam is below `ray.t_min_hit`. A voxel is
/// traversed when the segment's length inside it is positive, except that a beam leaving exactly
/// through an edge or corner steps one axis at a time (ties go to x, then y, then z).
pub fn walk(space: &OccupancySpace, ray: &Ray, path: &mut Vec<u32>) -> Option<u32> {
    path.clear();
    let dims = space.dims();
    let (t0, t1) = ray.clip(dims)?;
    let start = [
        ray.origin[0] + ray.dir[0] * t0,
        ray.origin[1] + ray.dir[1] * t0,
        ray.origin[2] + ray.dir[2] * t0,
    ];
    let mut v = clamped_voxel(start, dims);
    let strides = [dims[2] as isize, (dims[2] * dims[0]) as isize, 1isize];
    let mut step = [0isize; 3];
    let mut t_next = [f64::INFINITY; 3];
    let mut t_delta = [f64::INFINITY; 3];
    for a in 0..3 {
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
    let mut idx = space.index(v) as isize;
    // The sensor's own voxel is passed through.
    let mut skip_first = t0 == 0.0;
    let mut t_entry = t0;
    loop {
        path.push(idx as u32);
        if !skip_first && t_entry >= ray.t_min_hit && space.is_weighted(idx as usize) {
            return Some(idx as u32);
        }
        skip_first = false;
        let a = if t_next[0] <= t_next[1] {
            if t_next[0] <= t_next[2] { 0 } else { 2 }
        } else if t_next[1] <= t_next[2] {
            1
        } else {
            2
        };
        t_entry = t_next[a];
        if t_entry >= t1 {
            return None;
        }
        let nv = v[a] as isize + step[a];
        if nv < 0 || nv >= dims[a] as isize {
            return None;
        }
        v[a] = nv as usize;
        idx += step[a] * strides[a];
        t_next[a] += t_delta[a];
    }
}
