//! The fan walk: the exact traversal of a level spinning lidar, one azimuth at a time.
//!
//! When a spinning lidar is not tilted (roll and pitch zero, any yaw), the beams of all its
//! channels at one azimuth lie in one vertical half-plane, so they cross the same columns of
//! voxels, in the same order. The fan walk steps through those columns once per azimuth (a 2D
//! Amanatides & Woo walk on the ground) and, in each column, finds for every channel still
//! walking the run of layers it passes, with one read of the column's bits (the grid's index is
//! z-fastest) and one mask. It traverses exactly the voxels of [`super::exact::walk`] (the same
//! segments cut by the same planes, with the same tie rules: x and y before z), with about
//! `1 / channels` of its 2D steps. LO is then marked a column at a time: the union of the runs of
//! every channel that went on to hit.
//!
//! Requires `H <= 64` and the sensor inside the grid; other cases take the packet or plain walk.

use crate::grid::{BitGrid, OccupancySpace};

/// The largest grid height the fan walk handles: a column of voxels fits one word.
pub const MAX_HEIGHT: usize = 64;

/// The beams of a spinning lidar as channels and azimuths.
#[derive(Debug, Clone, PartialEq)]
pub struct Fan {
    /// Channel elevations in radians.
    pub elevations_rad: Vec<f64>,
    /// Azimuths in radians, in the sensor frame.
    pub azimuths_rad: Vec<f64>,
}

/// Reused buffers of the fan walk.
#[derive(Debug, Clone, Default)]
pub struct FanBuffers {
    /// The AVX-512 kernel's per-column runs of every channel: `runs_all[m * lanes + c]`.
    runs_all: Vec<u64>,
    /// Per column of the current azimuth: its base index, the horizontal distance where the
    /// beam plane leaves it, its occupancy bits, and the union of the runs to mark.
    bases: Vec<u32>,
    s_out: Vec<f64>,
    cols: Vec<u64>,
    marks: Vec<u64>,
    /// One channel's runs in the current azimuth, as masks.
    runs: Vec<u64>,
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

#[inline]
fn run_mask(a: u32, b: u32) -> u64 {
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    (2u64.wrapping_shl(hi).wrapping_sub(1)) & !((1u64 << lo) - 1)
}

/// Whether the fan walk can serve a sensor at grid-unit `origin` on `space`.
pub fn applies(space: &OccupancySpace, origin: [f64; 3]) -> bool {
    let d = space.dims();
    d[2] <= MAX_HEIGHT && (0..3).all(|a| origin[a] >= 0.0 && origin[a] < d[a] as f64)
}

/// Adds what a level lidar at grid-unit `origin`, turned by `yaw_rad`, contributes to `out`:
/// for `lo` (`record_paths`) the voxels traversed up to and including each hit, else the hits.
///
/// `t_max` and `t_min_hit` are the range and the minimum range in voxel units. The caller
/// checks [`applies`].
#[allow(clippy::too_many_arguments)]
pub fn cover(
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
    if simd_available() {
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
    cover_scalar(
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
        std::env::var_os("ROADSIGHT_NO_SIMD").is_none()
            && std::is_x86_feature_detected!("avx512f")
            && std::is_x86_feature_detected!("avx512cd")
            && std::is_x86_feature_detected!("avx512dq")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// The fan walk one channel at a time, in portable code.
#[allow(clippy::too_many_arguments)]
pub fn cover_scalar(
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
    let k0 = layer(oz, h_max);
    let v0 = [ox as usize, oy as usize];
    for &az in &fan.azimuths_rad {
        let (uy, ux) = (az + yaw_rad).sin_cos();
        // The 2D walk over the columns the beam plane crosses, once for all channels.
        let Walk2d {
            mut v,
            step,
            mut s_next,
            s_delta,
        } = Walk2d::new(v0, [ox, oy], [ux, uy]);
        bufs.bases.clear();
        bufs.s_out.clear();
        bufs.cols.clear();
        let mut grid_left = false;
        // Columns are added as the channels need them (most stop long before the boundary).
        let mut next_column = |bufs: &mut FanBuffers| -> bool {
            if grid_left {
                return false;
            }
            let base = h * (v[0] + w * v[1]);
            bufs.bases.push(base as u32);
            bufs.cols.push(weights.bits(base, h));
            let a = if s_next[0] <= s_next[1] { 0 } else { 1 };
            let nv = v[a] as isize + step[a];
            if nv < 0 || nv >= dims[a] as isize {
                bufs.s_out.push(s_next[0].min(s_next[1]));
                grid_left = true;
            } else {
                bufs.s_out.push(s_next[a]);
                v[a] = nv as usize;
                s_next[a] += s_delta[a];
            }
            true
        };
        bufs.marks.clear();
        let mut marked = 0usize;
        for &e in &fan.elevations_rad {
            let Channel { tan, s_end, s_min } = Channel::new(e, t_max, t_min_hit, oz, h);
            if s_end <= 0.0 {
                continue;
            }
            bufs.runs.clear();
            let mut ka = k0;
            let mut s_in = 0.0;
            let mut hit = None;
            let mut m = 0;
            loop {
                if m == bufs.bases.len() && !next_column(bufs) {
                    break;
                }
                let s_col = bufs.s_out[m];
                let sb = s_col.min(s_end);
                let kb = layer(oz + sb * tan, h_max);
                let range = run_mask(ka, kb);
                let mut cand = bufs.cols[m] & range;
                if cand != 0 && (m == 0 || s_in < s_min) {
                    if m == 0 {
                        cand &= !(1u64 << ka);
                    }
                    if s_in < s_min {
                        if sb <= s_min {
                            cand = 0;
                        } else {
                            cand &= !run_mask(ka, layer(oz + s_min * tan, h_max));
                        }
                    }
                }
                if cand != 0 {
                    let k = if tan < 0.0 {
                        63 - cand.leading_zeros()
                    } else {
                        cand.trailing_zeros()
                    };
                    bufs.runs.push(run_mask(ka, k));
                    hit = Some((m, k));
                    break;
                }
                bufs.runs.push(range);
                if sb >= s_end {
                    break;
                }
                ka = kb;
                s_in = s_col;
                m += 1;
            }
            if let Some((m, k)) = hit {
                if record_paths {
                    if bufs.marks.len() < bufs.runs.len() {
                        bufs.marks.resize(bufs.runs.len(), 0);
                    }
                    for (mark, run) in bufs.marks.iter_mut().zip(&bufs.runs) {
                        *mark |= run;
                    }
                    marked = marked.max(m + 1);
                } else {
                    out.set(bufs.bases[m] as usize + k as usize);
                }
            }
        }
        for m in 0..marked {
            out.or_bits(bufs.bases[m] as usize, bufs.marks[m]);
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod avx512 {
    use std::arch::x86_64::*;

    use super::{Fan, FanBuffers, layer};
    use crate::grid::{BitGrid, OccupancySpace};

    /// The fan walk with 8 channels per AVX-512 vector: the same arithmetic as
    /// [`super::cover_scalar`], lane by lane.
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
        let channels = fan.elevations_rad.len();
        let groups = channels.div_ceil(8);
        let lanes = groups * 8;
        // Per channel, padded: tan e, where it ends, its minimum range.
        let mut tan = vec![0.0f64; lanes];
        let mut s_end = vec![-1.0f64; lanes];
        let mut s_min = vec![0.0f64; lanes];
        for (c, &e) in fan.elevations_rad.iter().enumerate() {
            let ch = super::Channel::new(e, t_max, t_min_hit, oz, h);
            (tan[c], s_end[c], s_min[c]) = (ch.tan, ch.s_end, ch.s_min);
        }
        let s_min_max = s_min.iter().copied().fold(0.0, f64::max);
        let start_alive: Vec<u8> = (0..groups)
            .map(|g| (0..8).fold(0u8, |m, l| m | (u8::from(s_end[g * 8 + l] > 0.0) << l)))
            .collect();
        let mut alive = vec![0u8; groups];
        let mut ka = vec![_mm512_setzero_si512(); groups];
        let mut hit_col = vec![_mm512_setzero_si512(); groups];
        let mut hit_k = vec![_mm512_setzero_si512(); groups];
        let one = _mm512_set1_epi64(1);
        let two = _mm512_set1_epi64(2);
        let c63 = _mm512_set1_epi64(63);
        let zero_d = _mm512_setzero_pd();
        let vhmax = _mm512_set1_pd(h_max);
        let voz = _mm512_set1_pd(oz);
        // SAFETY: every load below reads 8 elements of a vector of length `lanes`.
        let ld = |v: &[f64], g: usize| unsafe { _mm512_loadu_pd(v.as_ptr().add(g * 8)) };
        let run = |a: __m512i, b: __m512i| {
            let lo = _mm512_min_epi64(a, b);
            let hi = _mm512_max_epi64(a, b);
            let upto = _mm512_sub_epi64(_mm512_sllv_epi64(two, hi), one);
            let below = _mm512_sub_epi64(_mm512_sllv_epi64(one, lo), one);
            _mm512_andnot_si512(below, upto)
        };
        let layer_v = |s: __m512d, t: __m512d| {
            let z = _mm512_add_pd(_mm512_mul_pd(s, t), voz);
            _mm512_cvttpd_epi64(_mm512_min_pd(_mm512_max_pd(z, zero_d), vhmax))
        };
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
            bufs.runs_all.clear();
            let mut s_in = 0.0f64;
            let mut last_hit: i64 = -1;
            let mut m = 0usize;
            loop {
                let base = h * (v[0] + w * v[1]);
                bufs.bases.push(base as u32);
                let col = _mm512_set1_epi64(weights.bits(base, h) as i64);
                let a = if s_next[0] <= s_next[1] { 0 } else { 1 };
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
                bufs.runs_all.resize((m + 1) * lanes, 0);
                for g in 0..groups {
                    let live = alive[g];
                    if live == 0 {
                        continue;
                    }
                    let t = ld(&tan, g);
                    let end = ld(&s_end, g);
                    let sb = _mm512_min_pd(vs_out, end);
                    let kb = layer_v(sb, t);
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
                            let km = layer_v(smin, t);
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
                    // SAFETY: runs_all holds (m + 1) * lanes elements.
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
            if last_hit < 0 {
                continue;
            }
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
                continue;
            }
            for m in 0..=last_hit as usize {
                let vm = _mm512_set1_epi64(m as i64);
                let mut acc = _mm512_setzero_si512();
                for g in 0..groups {
                    let sel = _mm512_cmp_epi64_mask::<_MM_CMPINT_NLT>(hit_col[g], vm);
                    if sel != 0 {
                        // SAFETY: column m of runs_all was written for every group.
                        let r = unsafe {
                            _mm512_loadu_si512(
                                bufs.runs_all.as_ptr().add(m * lanes + g * 8) as *const _
                            )
                        };
                        acc = _mm512_or_si512(acc, _mm512_maskz_mov_epi64(sel, r));
                    }
                }
                out.or_bits(bufs.bases[m] as usize, _mm512_reduce_or_epi64(acc) as u64);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn masks() {
        assert_eq!(super::run_mask(3, 1), 0b1110);
        assert_eq!(super::layer(-0.5, 24.0), 0);
        assert_eq!(super::layer(30.0, 24.0), 24);
        assert_eq!(super::layer(11.99, 24.0), 11);
        assert_eq!(super::run_mask(0, 63), u64::MAX);
        assert_eq!(super::run_mask(63, 63), 1 << 63);
        assert_eq!(super::run_mask(5, 5), 1 << 5);
    }
}
