//! The paper's walk: a 26-connected 3D Bresenham line between the start voxel and the exit
//! voxel (Kim et al. 2023, after Bresenham 1965).

use super::{Ray, clamped_voxel};
use crate::grid::OccupancySpace;

/// Walks `ray` along the 3D Bresenham line from the voxel where the beam starts (the sensor's,
/// or where it enters the grid) to the voxel where it ends (the grid's boundary or its range),
/// until the first hit.
///
/// `path` is cleared, then receives every voxel of the line up to and including the hit.
/// Returns the hit, or `None` when the line meets no weighted voxel. The start voxel is passed
/// through when the sensor is inside the grid, and so is a weighted voxel whose centre is nearer
/// to the sensor than `ray.t_min_hit` (the line has no entry distance; the centre stands in).
pub fn walk(space: &OccupancySpace, ray: &Ray, path: &mut Vec<u32>) -> Option<u32> {
    path.clear();
    let dims = space.dims();
    let (t0, t1) = ray.clip(dims)?;
    let at = |t: f64| {
        [
            ray.origin[0] + ray.dir[0] * t,
            ray.origin[1] + ray.dir[1] * t,
            ray.origin[2] + ray.dir[2] * t,
        ]
    };
    let from = clamped_voxel(at(t0), dims);
    let to = clamped_voxel(at(t1), dims);
    let mut skip_first = t0 == 0.0;
    let min2 = ray.t_min_hit * ray.t_min_hit;
    let mut visit = |v: [isize; 3], path: &mut Vec<u32>| -> Option<u32> {
        let idx = space.index([v[0] as usize, v[1] as usize, v[2] as usize]);
        path.push(idx as u32);
        let first = std::mem::replace(&mut skip_first, false);
        if first || !space.is_weighted(idx) {
            return None;
        }
        let d2: f64 = (0..3)
            .map(|a| {
                let c = v[a] as f64 + 0.5 - ray.origin[a];
                c * c
            })
            .sum();
        (d2 >= min2).then_some(idx as u32)
    };
    let p0 = from.map(|c| c as isize);
    let p1 = to.map(|c| c as isize);
    line(p0, p1, |v| visit(v, path))
}

/// The 26-connected 3D Bresenham line from `p0` to `p1`, both included; calls `f` on each voxel
/// in order and stops at the first `Some`.
pub fn line<T>(
    p0: [isize; 3],
    p1: [isize; 3],
    mut f: impl FnMut([isize; 3]) -> Option<T>,
) -> Option<T> {
    let d = [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]];
    let s = d.map(|c| c.signum());
    let a = d.map(|c| c.abs());
    // The driving axis moves every step; the others move when their error crosses zero.
    let m = if a[0] >= a[1] && a[0] >= a[2] {
        0
    } else if a[1] >= a[2] {
        1
    } else {
        2
    };
    let (o1, o2) = ((m + 1) % 3, (m + 2) % 3);
    let mut e1 = 2 * a[o1] - a[m];
    let mut e2 = 2 * a[o2] - a[m];
    let mut p = p0;
    for _ in 0..=a[m] {
        if let Some(r) = f(p) {
            return Some(r);
        }
        if e1 > 0 {
            p[o1] += s[o1];
            e1 -= 2 * a[m];
        }
        if e2 > 0 {
            p[o2] += s[o2];
            e2 -= 2 * a[m];
        }
        e1 += 2 * a[o1];
        e2 += 2 * a[o2];
        p[m] += s[m];
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn collect(p0: [isize; 3], p1: [isize; 3]) -> Vec<[isize; 3]> {
        let mut v = Vec::new();
        line::<()>(p0, p1, |p| {
            v.push(p);
            None
        });
        v
    }

    #[test]
    fn known_line() {
        // The classic example: from (0,0,0) to (5,2,1).
        assert_eq!(
            collect([0, 0, 0], [5, 2, 1]),
            vec![
                [0, 0, 0],
                [1, 0, 0],
                [2, 1, 0],
                [3, 1, 1],
                [4, 2, 1],
                [5, 2, 1]
            ]
        );
    }

    #[test]
    fn single_voxel_and_diagonal() {
        assert_eq!(collect([3, 3, 3], [3, 3, 3]), vec![[3, 3, 3]]);
        assert_eq!(
            collect([0, 0, 0], [-2, 2, -2]),
            vec![[0, 0, 0], [-1, 1, -1], [-2, 2, -2]]
        );
    }
}
