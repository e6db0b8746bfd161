//! Beam walks through the occupancy space.
//!
//! Two traversals, chosen at the call site with [`Traversal`]:
//! - [`Traversal::Exact`] (the default): every voxel the beam's segment passes through, in order
//!   (Amanatides & Woo 1987), see [`exact`].
//! - [`Traversal::Bresenham`]: the paper's 26-connected 3D Bresenham line between the start voxel
//!   and the exit voxel, see [`bresenham`].
//!
//! A beam starts at the sensor (or where it enters the space when the sensor is outside), ends at
//! the space's boundary or the sensor's range, and stops at its first *hit*: the first weighted
//! voxel that is neither the sensor's own voxel nor entered nearer than the minimum range. The
//! walks write the voxels they traverse, hit included, into a reused buffer; nothing is
//! allocated per beam.

pub mod bresenham;
pub mod exact;
pub mod fan;
pub mod horizon;
pub mod packet;

use crate::grid::OccupancySpace;

/// Which voxels a beam traverses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[cfg_attr(feature = "cli", value(rename_all = "snake_case"))]
#[serde(rename_all = "snake_case")]
pub enum Traversal {
    /// Every voxel the segment passes through (Amanatides & Woo).
    #[default]
    Exact,
    /// The paper's 26-connected Bresenham line from the start voxel to the exit voxel.
    Bresenham,
}

impl Traversal {
    /// The name used in scenario files and JSON output.
    pub fn name(self) -> &'static str {
        match self {
            Traversal::Exact => "exact",
            Traversal::Bresenham => "bresenham",
        }
    }
}

/// One beam in grid coordinates: positions in voxel units relative to the space's `min`
/// corner, so voxel `(i, j, k)` spans `[i, i + 1) x [j, j + 1) x [k, k + 1)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// The sensor position in voxel units.
    pub origin: [f64; 3],
    /// The unit direction.
    pub dir: [f64; 3],
    /// The range in voxel units: the beam ends there.
    pub t_max: f64,
    /// The minimum range in voxel units: weighted voxels entered nearer are passed through.
    pub t_min_hit: f64,
}

impl Ray {
    /// The part of the ray inside the grid `[0, dims)`, as `(t_enter, t_exit)`, or `None` when
    /// it misses the grid or has no length inside it.
    #[inline]
    pub fn clip(&self, dims: [usize; 3]) -> Option<(f64, f64)> {
        let mut t0: f64 = 0.0;
        let mut t1 = self.t_max;
        for a in 0..3 {
            let o = self.origin[a];
            let d = self.dir[a];
            let n = dims[a] as f64;
            if d == 0.0 {
                if !(o >= 0.0 && o < n) {
                    return None;
                }
            } else {
                let inv = 1.0 / d;
                let (mut ta, mut tb) = (-o * inv, (n - o) * inv);
                if ta > tb {
                    std::mem::swap(&mut ta, &mut tb);
                }
                t0 = t0.max(ta);
                t1 = t1.min(tb);
            }
        }
        (t0 < t1).then_some((t0, t1))
    }
}

/// The voxel holding grid point `p`, clamped into the grid (for points on its faces).
#[inline]
pub(crate) fn clamped_voxel(p: [f64; 3], dims: [usize; 3]) -> [usize; 3] {
    let mut v = [0usize; 3];
    for a in 0..3 {
        // Truncation is the floor for positive values (and no call into libm); the rest,
        // NaN included, is voxel 0.
        v[a] = if p[a] > 0.0 {
            (p[a] as usize).min(dims[a] - 1)
        } else {
            0
        };
    }
    v
}

/// Which implementation walks the beams. Every kernel gives identical results; they differ in
/// speed only.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Kernel {
    /// The fastest kernel for the traversal and this CPU: for `exact`, the fan walk for level
    /// spinning lidars and packets of 8 beams (AVX-512, or AVX2) for the rest where the CPU
    /// has them, each beam only as far as it can still meet a weighted voxel
    /// ([`crate::raycast::horizon`]), else the plain walk.
    #[default]
    Auto,
    /// The fast walks of [`Kernel::Auto`] without SIMD: the fan's layer walk for level
    /// spinning lidars, the plain walk for the rest (the portable fallback of the AVX-512 and
    /// AVX2 kernels, as on a CPU without them).
    Portable,
    /// The plain voxel-by-voxel walks of [`exact`] and [`bresenham`], one
    /// beam at a time (the scalar fallback and the oracle).
    Plain,
}

impl Kernel {
    /// The kernel the environment asks for, from the one variable `ROADSIGHT_KERNEL`:
    /// `plain` forces the plain scalar walk, `portable` the fast walks without SIMD (CI runs
    /// the tests both ways too); `auto`, nothing or anything else is [`Kernel::Auto`] (an
    /// unknown value is said once on standard error).
    ///
    /// Read once per process, so that every part (the Evaluator, ground coverage, simulated
    /// scans, the report) walks with the same kernel.
    pub fn from_env() -> Kernel {
        static KERNEL: std::sync::OnceLock<Kernel> = std::sync::OnceLock::new();
        *KERNEL.get_or_init(|| {
            let v = std::env::var("ROADSIGHT_KERNEL").unwrap_or_default();
            Kernel::parse(&v).unwrap_or_else(|| {
                eprintln!(
                    "roadsight: ROADSIGHT_KERNEL={v} is not a kernel (auto, portable or plain); walking with auto"
                );
                Kernel::Auto
            })
        })
    }

    /// The kernel named `name` (`auto`, `portable`, `plain`; empty: `auto`).
    pub fn parse(name: &str) -> Option<Kernel> {
        match name {
            "" | "auto" => Some(Kernel::Auto),
            "portable" => Some(Kernel::Portable),
            "plain" => Some(Kernel::Plain),
            _ => None,
        }
    }

    /// Whether the kernel may use the CPU's SIMD instructions.
    pub fn simd(self) -> bool {
        self == Kernel::Auto
    }

    /// What actually runs `traversal` on this CPU: `plain`; `avx512` (the fan walk for level
    /// spinning lidars, 8-beam AVX-512 packets for the rest); `avx2` (the fan walk's layer
    /// walk for level spinning lidars, packets of two 4-beam AVX2 halves for the rest); or
    /// `portable` (the layer walk for level spinning lidars, the plain walk for the rest).
    pub fn resolved(self, traversal: Traversal) -> &'static str {
        match (self, traversal) {
            (_, Traversal::Bresenham) | (Kernel::Plain, _) => "plain",
            (Kernel::Portable, _) => "portable",
            (Kernel::Auto, _) => match packet::Isa::best() {
                packet::Isa::Avx512 => "avx512",
                packet::Isa::Avx2 => "avx2",
                packet::Isa::Scalar => "portable",
            },
        }
    }
}

/// Walks `ray` with `traversal`; see [`exact::walk`] and [`bresenham::walk`].
#[inline]
pub fn walk(
    traversal: Traversal,
    space: &OccupancySpace,
    ray: &Ray,
    path: &mut Vec<u32>,
) -> Option<u32> {
    match traversal {
        Traversal::Exact => exact::walk(space, ray, path),
        Traversal::Bresenham => bresenham::walk(space, ray, path),
    }
}
