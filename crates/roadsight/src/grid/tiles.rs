//! The tiles of a space (squares of [`TILE`] x [`TILE`] columns) and the top of the highest
//! weighted voxel in each: what [`crate::raycast::horizon`] bounds a beam's walk with.

use super::OccupancySpace;

/// Columns per tile edge.
pub const TILE: usize = 4;

/// The highest weighted layer of each tile of a space (`-1` where the tile has none).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TileTops {
    /// Tiles along x and y.
    pub dims: [usize; 2],
    /// `tops[ty * dims[0] + tx]`.
    pub tops: Vec<i32>,
}

impl TileTops {
    /// The tiles of `space`.
    pub fn new(space: &OccupancySpace) -> TileTops {
        let dims = TileTops::dims_of(space);
        let mut tops = vec![-1i32; dims[0] * dims[1]];
        for i in space.weights().ones() {
            let [x, y, k] = space.voxel(i);
            let t = &mut tops[(y / TILE) * dims[0] + x / TILE];
            *t = (*t).max(k as i32);
        }
        TileTops { dims, tops }
    }

    /// The tiles along x and y of `space`, without reading its voxels.
    pub fn dims_of(space: &OccupancySpace) -> [usize; 2] {
        let [w, d, _] = space.dims();
        [w.div_ceil(TILE), d.div_ceil(TILE)]
    }
}
