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
    walk_to_hit(space, ray, path).map(|(i, _)| i)
}

/// As [`walk`], returning with the hit its entry distance along the beam (voxel units): the hit
/// point is `ray.origin + ray.dir * t`.
pub fn walk_to_hit(space: &OccupancySpace, ray: &Ray, path: &mut Vec<u32>) -> Option<(u32, f64)> {
    path.clear();
    let Start {
        mut idx,
        t_entry: mut t,
        t_exit,
        mut t_next,
        t_delta,
        stride,
        mut left,
        own,
    } = start(space, ray)?;
    // The sensor's own voxel is passed through.
    let mut skip_first = own;
    loop {
        path.push(idx as u32);
        if !skip_first && t >= ray.t_min_hit && space.is_weighted(idx as usize) {
            return Some((idx as u32, t));
        }
        skip_first = false;
        let a = if t_next[0] <= t_next[1] {
            if t_next[0] <= t_next[2] { 0 } else { 2 }
        } else if t_next[1] <= t_next[2] {
            1
        } else {
            2
        };
        t = t_next[a];
        if t >= t_exit || left[a] == 0 {
            return None;
        }
        left[a] -= 1;
        idx += stride[a];
        t_next[a] += t_delta[a];
    }
}

/// Where a walk starts: the first voxel, the crossing times and steps per axis, and how many
/// steps each axis has left inside the grid. Shared by the plain walk and the packet lanes, so
/// both do the same arithmetic.
#[derive(Clone, Copy)]
pub(crate) struct Start {
    pub(crate) idx: i64,
    pub(crate) t_entry: f64,
    pub(crate) t_exit: f64,
    pub(crate) t_next: [f64; 3],
    pub(crate) t_delta: [f64; 3],
    pub(crate) stride: [i64; 3],
    pub(crate) left: [i64; 3],
    pub(crate) own: bool,
}

pub(crate) fn start(space: &OccupancySpace, ray: &Ray) -> Option<Start> {
    let dims = space.dims();
    let (t0, t1) = ray.clip(dims)?;
    let start = [
        ray.origin[0] + ray.dir[0] * t0,
        ray.origin[1] + ray.dir[1] * t0,
        ray.origin[2] + ray.dir[2] * t0,
    ];
    let v = clamped_voxel(start, dims);
    let strides = [dims[2] as i64, (dims[2] * dims[0]) as i64, 1i64];
    let mut l = Start {
        idx: space.index(v) as i64,
        t_entry: t0,
        t_exit: t1,
        t_next: [f64::INFINITY; 3],
        t_delta: [f64::INFINITY; 3],
        stride: [0; 3],
        left: [0; 3],
        own: t0 == 0.0,
    };
    for a in 0..3 {
        let d = ray.dir[a];
        if d > 0.0 {
            l.t_next[a] = (v[a] as f64 + 1.0 - ray.origin[a]) / d;
            l.t_delta[a] = 1.0 / d;
            l.stride[a] = strides[a];
            l.left[a] = (dims[a] - 1 - v[a]) as i64;
        } else if d < 0.0 {
            l.t_next[a] = (v[a] as f64 - ray.origin[a]) / d;
            l.t_delta[a] = -1.0 / d;
            l.stride[a] = -strides[a];
            l.left[a] = v[a] as i64;
        }
    }
    Some(l)
}
