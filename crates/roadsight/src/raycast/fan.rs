//! The fan walk: the exact traversal of a level spinning lidar, one azimuth at a time.
//!
//! When a spinning lidar is not tilted (roll and pitch zero, any yaw), the beams of all its
//! channels at one azimuth lie in one vertical half-plane, so they cross the same columns of
//! voxels, in the same order. The fan walk steps through those columns once per azimuth (a 2D
//! Amanatides & Woo walk on the ground) and finds, for every channel, the cells (column, layer)
//! its line crosses in that plane: exactly the voxels of [`super::exact::walk`] (the same
//! segments cut by the same planes, with the same tie rules: x and y before z), with about
//! `1 / channels` of its 2D steps. Two kernels:
//!
//! - with AVX-512 ([`simd_available`]) and up to [`MAX_SIMD_CHANNELS`] channels, 8 channels per
//!   vector, column by column: in each column, the run of layers each channel passes, with one
//!   read of the column's bits (the grid's index is z-fastest) and one mask; LO is marked a
//!   column at a time, the union of the runs of every channel that went on to hit;
//! - otherwise [`cover_layers`], one channel at a time, layer by layer: a channel crosses each
//!   layer once, and the columns it spends in a layer are tested at once in a transposed view of
//!   the azimuth's columns.
//!
//! Requires `H <= 64` and the sensor inside the grid; other cases take the packet or plain walk.

use crate::grid::{BitGrid, OccupancySpace};

/// The largest grid height the fan walk handles: a column of voxels fits one word.
pub const MAX_HEIGHT: usize = 64;

/// The tallest grid whose columns the layer walk moves into and out of its transposed view by a
/// bit transpose (32 layers in each half of a word); taller ones go one set bit at a time.
const TRANSPOSE_HEIGHT: usize = 32;

/// The most channels for which the AVX-512 kernel is used; above, [`cover_layers`] is faster
/// there too. The AVX-512 kernel's work grows with channels x columns, the layer walk's with
/// channels x layers crossed: on the sample site, a Pandar40P (40 channels) takes 6.1 ms with
/// the first and 9.5 ms with the second, a VLS-128 (128 channels) 19.1 ms and 17.1 ms
/// (BENCHMARKS.md).
pub const MAX_SIMD_CHANNELS: usize = 64;

pub use crate::sensor::Fan;

/// Reused buffers of the fan walk.
#[derive(Debug, Clone, Default)]
pub struct FanBuffers {
    /// The AVX-512 kernel's per-column runs of every channel: `runs_all[m * lanes + c]`.
    runs_all: Vec<u64>,
    /// Per column of the current azimuth: its base index and the layers to mark.
    bases: Vec<u32>,
    marks: Vec<u64>,
    /// The layer walk's occupancy and marks of the current azimuth, transposed: word `j` of
    /// layer `k` (`[j * h + k]`) holds columns `64 j .. 64 j + 63` of that layer.
    occ_t: Vec<u64>,
    mark_t: Vec<u64>,
    /// One channel's layer segments in the current azimuth: (layer, first column, last column).
    segs: Vec<(u32, u32, u32)>,
    /// The layer walk's channels: slope, its inverse, where it ends, its minimum range.
    channels: Vec<(f64, f64, f64, f64)>,
}

/// The start of the 2D walk over the columns a vertical half-plane crosses, from the sensor's
/// column `v` at grid point `o` along the unit horizontal direction `u` (distances `s` are
/// horizontal, in voxel units).
struct Walk2d {
    v: [usize; 2],
    step: [isize; 2],
    s_next: [f64; 2],
    s_delta: [f64; 2],
}

impl Walk2d {
    fn new(v: [usize; 2], o: [f64; 2], u: [f64; 2]) -> Walk2d {
        let mut w = Walk2d {
            v,
            step: [0; 2],
            s_next: [f64::INFINITY; 2],
            s_delta: [f64::INFINITY; 2],
        };
        for a in 0..2 {
            if u[a] > 0.0 {
                w.step[a] = 1;
                w.s_next[a] = (v[a] as f64 + 1.0 - o[a]) / u[a];
                w.s_delta[a] = 1.0 / u[a];
            } else if u[a] < 0.0 {
                w.step[a] = -1;
                w.s_next[a] = (v[a] as f64 - o[a]) / u[a];
                w.s_delta[a] = -1.0 / u[a];
            }
        }
        w
    }
}

/// One channel in the beam plane: its slope, and the horizontal distances (voxel units) where it
/// ends (its range, or the top or bottom of the grid) and where its minimum range ends.
struct Channel {
    tan: f64,
    s_end: f64,
    s_min: f64,
}

impl Channel {
    fn new(elevation_rad: f64, t_max: f64, t_min_hit: f64, oz: f64, h: usize) -> Channel {
        let (sin_e, cos_e) = elevation_rad.sin_cos();
        let tan = sin_e / cos_e;
        let mut s_end = t_max * cos_e;
        if tan > 0.0 {
            s_end = s_end.min((h as f64 - oz) / tan);
        } else if tan < 0.0 {
            s_end = s_end.min(-oz / tan);
        }
        Channel {
            tan,
            s_end,
            s_min: t_min_hit * cos_e,
        }
    }
}

#[inline]
fn layer(z: f64, h_max: f64) -> u32 {
    // Clamped in floating point first, so the conversion is a plain truncation.
    z.clamp(0.0, h_max) as u32
}

/// Whether the fan walk can serve a sensor at grid-unit `origin` on `space`.
pub fn applies(space: &OccupancySpace, origin: [f64; 3]) -> bool {
    let d = space.dims();
    d[2] <= MAX_HEIGHT && (0..3).all(|a| origin[a] >= 0.0 && origin[a] < d[a] as f64)
}

/// Adds what a level lidar at grid-unit `origin`, turned by `yaw_rad`, contributes to `out`:
/// for `lo` (`record_paths`) the voxels traversed up to and including each hit, else the hits.
///
/// `t_max` and `t_min_hit` are the range and the minimum range in voxel units; `simd` lets it
/// take the AVX-512 kernel where the CPU has it ([`crate::raycast::Kernel::simd`]). The caller
/// checks [`applies`].
#[allow(clippy::too_many_arguments)]
pub fn cover(
    simd: bool,
    space: &OccupancySpace,
    fan: &Fan,
    origin: [f64; 3],
    yaw_rad: f64,
    t_max: f64,
    t_min_hit: f64,
    record_paths: bool,
    bufs: &mut FanBuffers,
    out: &mut BitGrid,
) {
    let kernel = if simd && simd_available() && fan.elevations_rad.len() <= MAX_SIMD_CHANNELS {
        FanKernel::Avx512
    } else {
        FanKernel::Layers
    };
    cover_with(
        kernel,
        space,
        fan,
        origin,
        yaw_rad,
        t_max,
        t_min_hit,
        record_paths,
        bufs,
        out,
    );
}

/// The fan walk's two kernels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FanKernel {
    /// 8 channels per AVX-512 vector, column by column (up to [`MAX_SIMD_CHANNELS`]).
    Avx512,
    /// [`cover_layers`], portable.
    Layers,
}

impl FanKernel {
    /// Whether this CPU runs `self` (the layer walk runs everywhere), whatever the kernel asked
    /// for, so tests can check every kernel the CPU has.
    pub fn supported(self) -> bool {
        match self {
            #[cfg(target_arch = "x86_64")]
            FanKernel::Avx512 => {
                std::is_x86_feature_detected!("avx512f")
                    && std::is_x86_feature_detected!("avx512cd")
                    && std::is_x86_feature_detected!("avx512dq")
            }
            #[cfg(not(target_arch = "x86_64"))]
            FanKernel::Avx512 => false,
            FanKernel::Layers => true,
        }
    }
}

/// As [`cover`], with the kernel `kernel`; the AVX-512 kernel on a CPU without it
/// ([`FanKernel::supported`]) or for more than [`MAX_SIMD_CHANNELS`] channels runs the layer
/// walk.
#[allow(clippy::too_many_arguments)]
pub fn cover_with(
    kernel: FanKernel,
    space: &OccupancySpace,
    fan: &Fan,
    origin: [f64; 3],
    yaw_rad: f64,
    t_max: f64,
    t_min_hit: f64,
    record_paths: bool,
    bufs: &mut FanBuffers,
    out: &mut BitGrid,
) {
    #[cfg(target_arch = "x86_64")]
    if kernel == FanKernel::Avx512
        && FanKernel::Avx512.supported()
        && fan.elevations_rad.len() <= MAX_SIMD_CHANNELS
    {
        // SAFETY: the CPU has AVX-512F, CD and DQ (checked above).
        unsafe {
            avx512::cover(
                space,
                fan,
                origin,
                yaw_rad,
                t_max,
                t_min_hit,
                record_paths,
                bufs,
                out,
            )
        };
        return;
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = kernel;
    cover_layers(
        space,
        fan,
        origin,
        yaw_rad,
        t_max,
        t_min_hit,
        record_paths,
        bufs,
        out,
    );
}

/// Whether the fan walk runs its AVX-512 kernel on this CPU (8 channels per instruction).
pub fn simd_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        FanKernel::Avx512.supported()
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// The fan walk by layer segments, in portable code: per azimuth and channel, the walk goes from
/// one layer to the next (a channel crosses each layer once, in about five segments on the
/// sample site, against some seventy columns), and a segment's columns are tested at once in a
/// transposed view of the azimuth's columns (one word of bits holds 64 columns of one layer).
///
/// The column at horizontal distance `s` is the number of x and y boundaries crossed before
/// `s`, counted in closed form, so a segment costs the same whatever its length. In path order a
/// channel's cells are its layers' runs of columns one after the other (the line is monotone in
/// both the horizontal distance and the height), so its first hit is the first set bit of the
/// first layer run that has one. In portable code, 2.3 (Pandar40P) to 5.3 (VLS-128) times as fast
/// as the column-by-column walk it replaced (BENCHMARKS.md).
#[allow(clippy::too_many_arguments)]
pub fn cover_layers(
    space: &OccupancySpace,
    fan: &Fan,
    origin: [f64; 3],
    yaw_rad: f64,
    t_max: f64,
    t_min_hit: f64,
    record_paths: bool,
    bufs: &mut FanBuffers,
    out: &mut BitGrid,
) {
    let dims = space.dims();
    let h = dims[2];
    let (ox, oy, oz) = (origin[0], origin[1], origin[2]);
    let k0 = layer(oz, (h - 1) as f64);
    let v0 = [ox as usize, oy as usize];
    // Per channel: slope, its inverse, where it ends, its minimum range (taken out of the
    // buffers while they are lent to the walk, and put back).
    let mut channels = std::mem::take(&mut bufs.channels);
    channels.clear();
    channels.extend(fan.elevations_rad.iter().filter_map(|&e| {
        let Channel { tan, s_end, s_min } = Channel::new(e, t_max, t_min_hit, oz, h);
        (s_end > 0.0).then_some((tan, 1.0 / tan, s_end, s_min))
    }));
    for &az in &fan.azimuths_rad {
        let (uy, ux) = (az + yaw_rad).sin_cos();
        let mut walk = Walk2d::new(v0, [ox, oy], [ux, uy]);
        // The column holding horizontal distance s: the boundaries crossed before it.
        let (sx0, sy0, ax, ay) = (walk.s_next[0], walk.s_next[1], ux.abs(), uy.abs());
        // Boundaries crossed on one axis, as an integer: NaN (an axis the plane does not cross)
        // and anything below 0 give 0 (written as comparisons, which compile to one `maxsd`
        // and one `minsd`; `f64::max` and `min` add NaN checks, and `clamp` keeps the NaN).
        #[allow(clippy::manual_clamp)]
        let crossed = |v: f64| -> i64 {
            let v = if v > 0.0 { v } else { 0.0 };
            let v = if v < 1e15 { v } else { 1e15 };
            // SAFETY: finite, in 0 ..= 1e15.
            unsafe { v.to_int_unchecked::<i64>() }
        };
        let col = |s: f64| -> usize {
            (crossed((s - sx0) * ax + 1.0) + crossed((s - sy0) * ay + 1.0)) as usize
        };
        bufs.bases.clear();
        bufs.occ_t.clear();
        bufs.mark_t.clear();
        // The number of columns inside the grid, once the walk has left it.
        let mut total = usize::MAX;
        let mut marked = 0usize;
        for &(tan, inv_tan, s_end, s_min) in &channels {
            let mut k = k0;
            let mut s_a = 0.0f64;
            let mut m_a = 0usize;
            let mut hit = None;
            bufs.segs.clear();
            // Up, the channel leaves layer k at its top (k + 1) and its last layer is the top
            // one; down, at its bottom and layer 0; level, it stays in the sensor's layer (where
            // it leaves is then never used).
            let (k_exit, k_last, dk) = if tan > 0.0 {
                (1, h as u32 - 1, 1)
            } else if tan < 0.0 {
                (0, 0, u32::MAX)
            } else {
                (0, k0, 0)
            };
            loop {
                // Where the channel leaves layer k, and whether that is its last layer.
                let s_cross = (f64::from(k + k_exit) - oz) * inv_tan;
                let mut last = k == k_last || s_cross >= s_end;
                let s_b = if last { s_end } else { s_cross };
                let mut m_b = col(s_b);
                // The cells that may be hit: not the sensor's own, none entered before s_min.
                let mut m_lo = if k == k0 && m_a == 0 { 1 } else { m_a };
                if s_a < s_min {
                    m_lo = if s_b <= s_min {
                        usize::MAX
                    } else {
                        m_lo.max(col(s_min) + 1)
                    };
                }
                // Tested a word of columns at a time, the columns added as they are needed.
                loop {
                    let have = bufs.bases.len();
                    if have <= m_b.min(m_lo) && total == usize::MAX {
                        grow(&mut walk, space, bufs, &mut total);
                        continue;
                    }
                    if m_b >= total {
                        m_b = total - 1;
                        last = true;
                    }
                    let hi = m_b.min(bufs.bases.len() - 1);
                    if m_lo <= hi
                        && let Some(m) = first_set(&bufs.occ_t, h, k as usize, m_lo, hi)
                    {
                        hit = Some((m, k));
                        break;
                    }
                    if hi == m_b {
                        break;
                    }
                    m_lo = m_lo.max(hi + 1);
                    grow(&mut walk, space, bufs, &mut total);
                }
                if let Some((m, _)) = hit {
                    bufs.segs.push((k, m_a as u32, m as u32));
                    break;
                }
                // Only LO marks the path.
                if record_paths {
                    bufs.segs.push((k, m_a as u32, m_b as u32));
                }
                if last {
                    break;
                }
                k = k.wrapping_add(dk);
                s_a = s_b;
                m_a = m_b;
            }
            let Some((m, k)) = hit else { continue };
            if !record_paths {
                out.set(bufs.bases[m] as usize + k as usize);
                continue;
            }
            marked = marked.max(m + 1);
            for &(k, a, b) in &bufs.segs {
                set_range(&mut bufs.mark_t, h, k as usize, a as usize, b as usize);
            }
        }
        if marked > 0 {
            write_marks(bufs, h, marked, out);
        }
    }
    bufs.channels = channels;
}

/// The layer walk's marks of one azimuth back to columns: the transposed marks of the first
/// `marked` columns (a word of 64 columns per layer) as one word of layers per column, OR-ed
/// into `out` at the columns' bases.
fn write_marks(bufs: &mut FanBuffers, h: usize, marked: usize, out: &mut BitGrid) {
    // Back to columns: 64 columns at a time (a bit transpose up to 32 layers, else every
    // marked cell), then one OR per column.
    bufs.marks.clear();
    bufs.marks.resize(marked.div_ceil(64) * 64, 0);
    for j in 0..marked.div_ceil(64) {
        if h <= TRANSPOSE_HEIGHT {
            let mut a = [0u64; 32];
            a[..h].copy_from_slice(&bufs.mark_t[j * h..j * h + h]);
            transpose_halves(&mut a);
            for (c, &w) in a.iter().enumerate() {
                bufs.marks[j * 64 + c] = w & 0xFFFF_FFFF;
                bufs.marks[j * 64 + 32 + c] = w >> 32;
            }
            continue;
        }
        for k in 0..h {
            let mut bits = bufs.mark_t[j * h + k];
            while bits != 0 {
                bufs.marks[j * 64 + bits.trailing_zeros() as usize] |= 1 << k;
                bits &= bits - 1;
            }
        }
    }
    bufs.marks.truncate(marked);
    for (m, &mark) in bufs.marks.iter().enumerate() {
        out.or_bits(bufs.bases[m] as usize, mark);
    }
}

/// The `h` bits of the column starting at bit `base` of `words`, without a branch on whether
/// they straddle two words.
#[inline]
fn column_bits(words: &[u64], base: usize, h: usize) -> u64 {
    let (j, off) = (base / 64, base % 64);
    let next = words.get(j + 1).copied().unwrap_or(0);
    ((words[j] >> off) | ((next << 1) << (63 - off))) & (u64::MAX >> (64 - h))
}

/// Adds the next word of columns (64, fewer where the walk leaves the grid) to the layer walk's
/// buffers; sets `total` to the number of columns once the walk has left the grid.
#[inline(never)]
fn grow(walk: &mut Walk2d, space: &OccupancySpace, bufs: &mut FanBuffers, total: &mut usize) {
    let dims = space.dims();
    let (w, h) = (dims[0], dims[2]);
    let weights = space.weights();
    let start = bufs.bases.len();
    bufs.occ_t.resize(bufs.occ_t.len() + h, 0);
    bufs.mark_t.resize(bufs.mark_t.len() + h, 0);
    let row = (start / 64) * h;
    // Up to 32 layers, the columns' bits are gathered and transposed at once (the low half of
    // word i holds column i, the high half column 32 + i); above, set one cell at a time.
    let mut cols = [0u64; 32];
    // The walk's state in locals (not indexed by the axis, which would keep it in memory).
    let ([mut vx, mut vy], [mut sx, mut sy]) = (walk.v, walk.s_next);
    let ([step_x, step_y], [dx, dy]) = (walk.step, walk.s_delta);
    for m in start..start + 64 {
        let base = h * (vx + w * vy);
        bufs.bases.push(base as u32);
        let mut bits = column_bits(weights.words(), base, h);
        if h <= TRANSPOSE_HEIGHT {
            cols[m % 32] |= bits << (32 * (m % 64 / 32));
        } else {
            while bits != 0 {
                bufs.occ_t[row + bits.trailing_zeros() as usize] |= 1 << (m % 64);
                bits &= bits - 1;
            }
        }
        // Across y when its boundary comes first, else (ties too) across x; a step below 0
        // wraps to a huge index, outside the grid.
        let along_y = sy < sx;
        let (nx, ny) = if along_y {
            (vx, vy.wrapping_add_signed(step_y))
        } else {
            (vx.wrapping_add_signed(step_x), vy)
        };
        if nx >= dims[0] || ny >= dims[1] {
            *total = m + 1;
            break;
        }
        (vx, vy) = (nx, ny);
        if along_y {
            sy += dy;
        } else {
            sx += dx;
        }
    }
    (walk.v, walk.s_next) = ([vx, vy], [sx, sy]);
    if h <= TRANSPOSE_HEIGHT {
        transpose_halves(&mut cols);
        bufs.occ_t[row..row + h].copy_from_slice(&cols[..h]);
    }
}

/// Transposes two 32 x 32 bit matrices at once, one in the low and one in the high 32 bits of
/// the words: afterwards bit `r` of `a[c]` is what bit `c` of `a[r]` was, in each half (Warren,
/// *Hacker's Delight*, 7-3: five rounds of block swaps, each half the size of the last).
#[inline]
fn transpose_halves(a: &mut [u64; 32]) {
    swap_blocks::<16>(a, 0x0000_FFFF_0000_FFFF);
    swap_blocks::<8>(a, 0x00FF_00FF_00FF_00FF);
    swap_blocks::<4>(a, 0x0F0F_0F0F_0F0F_0F0F);
    swap_blocks::<2>(a, 0x3333_3333_3333_3333);
    swap_blocks::<1>(a, 0x5555_5555_5555_5555);
}

/// One round of [`transpose_halves`]: rows `k` and `k + J` (`k & J == 0`) swap their
/// off-diagonal `J`-bit blocks (`m` selects the low block of every `2 J` bits). `J` is a
/// constant, so the 16 swaps unroll.
#[inline(always)]
fn swap_blocks<const J: usize>(a: &mut [u64; 32], m: u64) {
    for base in (0..32).step_by(2 * J) {
        for k in base..base + J {
            let t = ((a[k] >> J) ^ a[k + J]) & m;
            a[k + J] ^= t;
            a[k] ^= t << J;
        }
    }
}

/// The first column in `a ..= b` whose layer `k` is set in the transposed view `t`.
#[inline]
fn first_set(t: &[u64], h: usize, k: usize, a: usize, b: usize) -> Option<usize> {
    let mut j = a / 64;
    let mut word = t[j * h + k] & (u64::MAX << (a % 64));
    loop {
        if j == b / 64 {
            word &= u64::MAX >> (63 - b % 64);
            return (word != 0).then(|| j * 64 + word.trailing_zeros() as usize);
        }
        if word != 0 {
            return Some(j * 64 + word.trailing_zeros() as usize);
        }
        j += 1;
        word = t[j * h + k];
    }
}

/// Sets columns `a ..= b` of layer `k` in the transposed view `t`.
#[inline]
fn set_range(t: &mut [u64], h: usize, k: usize, a: usize, b: usize) {
    let (ja, jb) = (a / 64, b / 64);
    let (lo, hi) = (u64::MAX << (a % 64), u64::MAX >> (63 - b % 64));
    if ja == jb {
        t[ja * h + k] |= lo & hi;
        return;
    }
    t[ja * h + k] |= lo;
    for j in ja + 1..jb {
        t[j * h + k] = u64::MAX;
    }
    t[jb * h + k] |= hi;
}

#[cfg(target_arch = "x86_64")]
mod avx512 {
    use std::arch::x86_64::*;

    use super::{Fan, FanBuffers, layer};
    use crate::grid::{BitGrid, OccupancySpace};

    /// The fan walk with 8 channels per AVX-512 vector, column by column: in column `m`, a
    /// channel passes the layers from where it enters (`ka`) to where it leaves or ends (`kb`);
    /// its hit is the first set bit of the column's bits in that run, in the channel's direction,
    /// once the sensor's own voxel and the cells entered before the minimum range are left out.
    ///
    /// # Safety
    /// The CPU must support AVX-512F, CD and DQ.
    #[allow(clippy::too_many_arguments)]
    #[target_feature(enable = "avx512f,avx512cd,avx512dq")]
    pub(super) unsafe fn cover(
        space: &OccupancySpace,
        fan: &Fan,
        origin: [f64; 3],
        yaw_rad: f64,
        t_max: f64,
        t_min_hit: f64,
        record_paths: bool,
        bufs: &mut FanBuffers,
        out: &mut BitGrid,
    ) {
        let dims = space.dims();
        let (w, h) = (dims[0], dims[2]);
        let h_max = (h - 1) as f64;
        let weights = space.weights();
        let (ox, oy, oz) = (origin[0], origin[1], origin[2]);
        let k0 = layer(oz, h_max) as i64;
        let v0 = [ox as usize, oy as usize];
        let Lanes {
            groups,
            tan,
            s_end,
            s_min,
            s_min_max,
            start_alive,
        } = Lanes::new(fan, t_max, t_min_hit, oz, h);
        let lanes = groups * 8;
        let mut alive = vec![0u8; groups];
        let mut ka = vec![_mm512_setzero_si512(); groups];
        let mut hit_col = vec![_mm512_setzero_si512(); groups];
        let mut hit_k = vec![_mm512_setzero_si512(); groups];
        let one = _mm512_set1_epi64(1);
        let c63 = _mm512_set1_epi64(63);
        let zero_d = _mm512_setzero_pd();
        let vhmax = _mm512_set1_pd(h_max);
        let voz = _mm512_set1_pd(oz);
        // SAFETY: every load below reads 8 elements of a vector of length `lanes`.
        let ld = |v: &[f64], g: usize| unsafe { _mm512_loadu_pd(v.as_ptr().add(g * 8)) };
        // The columns a vertical plane crosses in a W x D grid: at most W + D - 1.
        let most = (dims[0] + dims[1]) * lanes;
        if bufs.runs_all.len() < most {
            bufs.runs_all.resize(most, 0);
        }
        for &az in &fan.azimuths_rad {
            let (uy, ux) = (az + yaw_rad).sin_cos();
            let super::Walk2d {
                mut v,
                step,
                mut s_next,
                s_delta,
            } = super::Walk2d::new(v0, [ox, oy], [ux, uy]);
            alive.copy_from_slice(&start_alive);
            for g in 0..groups {
                ka[g] = _mm512_set1_epi64(k0);
                hit_col[g] = _mm512_set1_epi64(-1);
            }
            bufs.bases.clear();
            let mut s_in = 0.0f64;
            let mut last_hit: i64 = -1;
            let mut m = 0usize;
            loop {
                let base = h * (v[0] + w * v[1]);
                bufs.bases.push(base as u32);
                let col = _mm512_set1_epi64(super::column_bits(weights.words(), base, h) as i64);
                let a = usize::from(s_next[1] < s_next[0]);
                let nv = v[a] as isize + step[a];
                let leaves = nv < 0 || nv >= dims[a] as isize;
                let s_out = if leaves {
                    s_next[0].min(s_next[1])
                } else {
                    s_next[a]
                };
                let vs_out = _mm512_set1_pd(s_out);
                let near = m == 0 || s_in < s_min_max;
                let vm = _mm512_set1_epi64(m as i64);
                let mut any = 0u8;
                for g in 0..groups {
                    let live = alive[g];
                    if live == 0 {
                        continue;
                    }
                    let t = ld(&tan, g);
                    let end = ld(&s_end, g);
                    let sb = _mm512_min_pd(vs_out, end);
                    let kb = layer_v(sb, t, voz, vhmax);
                    let range = run(ka[g], kb);
                    let mut cand = _mm512_and_si512(col, range);
                    if near {
                        if m == 0 {
                            cand = _mm512_andnot_si512(_mm512_sllv_epi64(one, ka[g]), cand);
                        }
                        let smin = ld(&s_min, g);
                        let inside = _mm512_cmp_pd_mask::<_CMP_LT_OQ>(_mm512_set1_pd(s_in), smin);
                        if inside != 0 {
                            let all_near = _mm512_cmp_pd_mask::<_CMP_LE_OQ>(sb, smin);
                            let km = layer_v(smin, t, voz, vhmax);
                            let passed = run(ka[g], km);
                            let trimmed = _mm512_andnot_si512(passed, cand);
                            cand = _mm512_mask_mov_epi64(cand, inside, trimmed);
                            cand = _mm512_mask_mov_epi64(
                                cand,
                                inside & all_near,
                                _mm512_setzero_si512(),
                            );
                        }
                    }
                    let hit = live & _mm512_test_epi64_mask(cand, cand);
                    let mut r = range;
                    if hit != 0 {
                        let down = _mm512_cmp_pd_mask::<_CMP_LT_OQ>(t, zero_d);
                        let highest = _mm512_sub_epi64(c63, _mm512_lzcnt_epi64(cand));
                        let lowest_bit =
                            _mm512_and_si512(cand, _mm512_sub_epi64(_mm512_setzero_si512(), cand));
                        let lowest = _mm512_sub_epi64(c63, _mm512_lzcnt_epi64(lowest_bit));
                        let k = _mm512_mask_blend_epi64(down, lowest, highest);
                        hit_k[g] = _mm512_mask_mov_epi64(hit_k[g], hit, k);
                        hit_col[g] = _mm512_mask_mov_epi64(hit_col[g], hit, vm);
                        r = _mm512_mask_mov_epi64(r, hit, run(ka[g], k));
                        last_hit = m as i64;
                    }
                    // SAFETY: runs_all holds a run for every lane of every column the plane can
                    // cross (m < W + D).
                    unsafe {
                        _mm512_storeu_si512(
                            bufs.runs_all.as_mut_ptr().add(m * lanes + g * 8) as *mut _,
                            _mm512_maskz_mov_epi64(live, r),
                        );
                    }
                    let going = live & !hit & _mm512_cmp_pd_mask::<_CMP_LT_OQ>(sb, end);
                    alive[g] = going;
                    any |= going;
                    ka[g] = kb;
                }
                if any == 0 || leaves {
                    break;
                }
                v[a] = nv as usize;
                s_next[a] += s_delta[a];
                s_in = s_out;
                m += 1;
            }
            if last_hit >= 0 {
                // SAFETY: the CPU supports what `cover` requires.
                unsafe { emit(bufs, &hit_col, &hit_k, last_hit as usize, record_paths, out) };
            }
        }
    }

    /// Per lane, the layer at horizontal distance `s` of a channel of slope `t` from height
    /// `oz`, clamped to the grid's layers `0..=h_max`.
    #[inline]
    #[target_feature(enable = "avx512f,avx512cd,avx512dq")]
    fn layer_v(s: __m512d, t: __m512d, oz: __m512d, h_max: __m512d) -> __m512i {
        let z = _mm512_add_pd(_mm512_mul_pd(s, t), oz);
        _mm512_cvttpd_epi64(_mm512_min_pd(_mm512_max_pd(z, _mm512_setzero_pd()), h_max))
    }

    /// Per lane, the bits of the layers from `a` to `b` (either way round), both included.
    #[inline]
    #[target_feature(enable = "avx512f,avx512cd,avx512dq")]
    fn run(a: __m512i, b: __m512i) -> __m512i {
        let one = _mm512_set1_epi64(1);
        let lo = _mm512_min_epi64(a, b);
        let hi = _mm512_max_epi64(a, b);
        let upto = _mm512_sub_epi64(_mm512_sllv_epi64(_mm512_set1_epi64(2), hi), one);
        let below = _mm512_sub_epi64(_mm512_sllv_epi64(one, lo), one);
        _mm512_andnot_si512(below, upto)
    }

    /// One azimuth's channels, in vectors of 8 lanes (the last padded with channels that never
    /// start): tan e, where each ends, its minimum range; the greatest minimum range; and which
    /// lanes start alive, a byte a vector.
    struct Lanes {
        groups: usize,
        tan: Vec<f64>,
        s_end: Vec<f64>,
        s_min: Vec<f64>,
        s_min_max: f64,
        start_alive: Vec<u8>,
    }

    impl Lanes {
        fn new(fan: &Fan, t_max: f64, t_min_hit: f64, oz: f64, h: usize) -> Lanes {
            let groups = fan.elevations_rad.len().div_ceil(8);
            let lanes = groups * 8;
            let mut tan = vec![0.0f64; lanes];
            let mut s_end = vec![-1.0f64; lanes];
            let mut s_min = vec![0.0f64; lanes];
            for (c, &e) in fan.elevations_rad.iter().enumerate() {
                let ch = super::Channel::new(e, t_max, t_min_hit, oz, h);
                (tan[c], s_end[c], s_min[c]) = (ch.tan, ch.s_end, ch.s_min);
            }
            let s_min_max = s_min.iter().copied().fold(0.0, f64::max);
            let start_alive = (0..groups)
                .map(|g| (0..8).fold(0u8, |m, l| m | (u8::from(s_end[g * 8 + l] > 0.0) << l)))
                .collect();
            Lanes {
                groups,
                tan,
                s_end,
                s_min,
                s_min_max,
                start_alive,
            }
        }
    }

    /// One azimuth's result into `out`: each channel's hit (its column `hit_col`, layer
    /// `hit_k`; -1 for none), or with `record_paths` every cell its run passed in columns
    /// `0..=last_hit` up to its hit (the runs `cover` stored in `bufs.runs_all`).
    ///
    /// # Safety
    /// The CPU must support AVX-512F, CD and DQ.
    #[target_feature(enable = "avx512f,avx512cd,avx512dq")]
    unsafe fn emit(
        bufs: &FanBuffers,
        hit_col: &[__m512i],
        hit_k: &[__m512i],
        last_hit: usize,
        record_paths: bool,
        out: &mut BitGrid,
    ) {
        let groups = hit_col.len();
        let lanes = groups * 8;
        if !record_paths {
            for g in 0..groups {
                let mut cols = [0i64; 8];
                let mut ks = [0i64; 8];
                // SAFETY: 8-element arrays.
                unsafe {
                    _mm512_storeu_si512(cols.as_mut_ptr() as *mut _, hit_col[g]);
                    _mm512_storeu_si512(ks.as_mut_ptr() as *mut _, hit_k[g]);
                }
                for l in 0..8 {
                    if cols[l] >= 0 {
                        out.set(bufs.bases[cols[l] as usize] as usize + ks[l] as usize);
                    }
                }
            }
            return;
        }
        for m in 0..=last_hit {
            let vm = _mm512_set1_epi64(m as i64);
            let mut acc = _mm512_setzero_si512();
            for g in 0..groups {
                let sel = _mm512_cmp_epi64_mask::<_MM_CMPINT_NLT>(hit_col[g], vm);
                if sel != 0 {
                    // SAFETY: in bounds (m < W + D). Every selected lane hit at column m or
                    // later, so it was live at m and its group wrote column m this azimuth;
                    // the rest of the group's runs are masked out below.
                    let r = unsafe {
                        _mm512_loadu_si512(bufs.runs_all.as_ptr().add(m * lanes + g * 8) as *const _)
                    };
                    acc = _mm512_or_si512(acc, _mm512_maskz_mov_epi64(sel, r));
                }
            }
            out.or_bits(bufs.bases[m] as usize, _mm512_reduce_or_epi64(acc) as u64);
        }
    }
}

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};

    use super::{Fan, FanBuffers};
    use crate::grid::{BitGrid, OccupancySpace, SpaceSpec};
    use crate::raycast::{Ray, exact};

    #[test]
    fn layers() {
        assert_eq!(super::layer(-0.5, 24.0), 0);
        assert_eq!(super::layer(30.0, 24.0), 24);
        assert_eq!(super::layer(11.99, 24.0), 11);
    }

    #[test]
    fn transposed_ranges() {
        let h = 3;
        let mut t = vec![0u64; 3 * h];
        super::set_range(&mut t, h, 1, 60, 130);
        assert_eq!(t[1], 0xF << 60);
        assert_eq!(t[h + 1], u64::MAX);
        assert_eq!(t[2 * h + 1], 0b111);
        assert_eq!(super::first_set(&t, h, 1, 0, 59), None);
        assert_eq!(super::first_set(&t, h, 1, 0, 191), Some(60));
        assert_eq!(super::first_set(&t, h, 1, 131, 191), None);
        assert_eq!(super::first_set(&t, h, 1, 100, 100), Some(100));
        assert_eq!(super::first_set(&t, h, 0, 0, 191), None);
    }

    #[test]
    fn transposes_both_halves() {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
        let before: [u64; 32] = std::array::from_fn(|_| rng.random::<u64>());
        let mut a = before;
        super::transpose_halves(&mut a);
        for r in 0..32 {
            for c in 0..32 {
                for half in [0, 32] {
                    assert_eq!(a[c] >> (half + r) & 1, before[r] >> (half + c) & 1);
                }
            }
        }
    }

    /// The layer walk marks what the plain walk of every beam marks, on random grids, for LO
    /// (the paths of the beams that hit) and for surfaces (the hits). Run here whatever the CPU,
    /// so the portable kernel is checked on machines with AVX-512 too.
    #[test]
    fn the_layer_walk_marks_what_the_plain_walk_marks() {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(29);
        let fan = Fan {
            elevations_rad: [
                -60.0, -30.0, -10.0, -2.0, -0.3, 0.0, 0.5, 3.0, 20.0, 45.0, 89.0,
            ]
            .iter()
            .map(|e: &f64| e.to_radians())
            .collect(),
            azimuths_rad: (0..120).map(|i| f64::from(i) * 3f64.to_radians()).collect(),
        };
        let mut bufs = FanBuffers::default();
        let mut path = Vec::new();
        for case in 0..80 {
            // Wider than 64 columns now and then, so the transposed view spans several words.
            let wide = case % 4 == 0;
            let dims = [
                rng.random_range(2..if wide { 150 } else { 30usize }),
                rng.random_range(2..if wide { 90 } else { 30usize }),
                rng.random_range(1..=64usize),
            ];
            let spec = SpaceSpec {
                min: [0.0; 3],
                max: dims.map(|d| d as f64),
                voxel_m: 1.0,
            };
            let mut space = OccupancySpace::empty(spec).unwrap();
            let density = rng.random_range(0.0..0.15);
            for i in 0..dims[0] {
                for j in 0..dims[1] {
                    for k in 0..dims[2] {
                        if (k == 0 && rng.random_bool(0.9)) || rng.random_bool(density) {
                            space.set_weighted([i, j, k]);
                        }
                    }
                }
            }
            let origin = [
                rng.random_range(0.0..dims[0] as f64),
                rng.random_range(0.0..dims[1] as f64),
                rng.random_range(0.0..dims[2] as f64),
            ];
            let yaw: f64 = rng.random_range(-3.2..3.2);
            let t_max = rng.random_range(1.0..200.0);
            let t_min_hit = if case % 3 == 0 {
                0.0
            } else {
                rng.random_range(0.0..3.0)
            };
            for record in [true, false] {
                let mut want = BitGrid::new(space.voxel_count());
                for &az in &fan.azimuths_rad {
                    let (sa, ca) = (az + yaw).sin_cos();
                    for &e in &fan.elevations_rad {
                        let (se, ce) = e.sin_cos();
                        let ray = Ray {
                            origin,
                            dir: [ce * ca, ce * sa, se],
                            t_max,
                            t_min_hit,
                        };
                        if let Some(hit) = exact::walk(&space, &ray, &mut path) {
                            if record {
                                path.iter().for_each(|&i| want.set(i as usize));
                            } else {
                                want.set(hit as usize);
                            }
                        }
                    }
                }
                let mut got = BitGrid::new(space.voxel_count());
                super::cover_layers(
                    &space, &fan, origin, yaw, t_max, t_min_hit, record, &mut bufs, &mut got,
                );
                assert!(
                    got.words() == want.words(),
                    "case {case} record {record} dims {dims:?} origin {origin:?} yaw {yaw}: \
                     {} voxels, the plain walk {}",
                    got.count_ones(),
                    want.count_ones()
                );
            }
        }
    }
}
