//! The exact walk for packets of 8 beams at once: AVX-512 lanes of `f64`, chosen at run time,
//! with the plain walk of [`super::exact`] as the scalar fallback.
//!
//! Each lane runs the same Amanatides & Woo steps as [`super::exact::walk`], in `f64` with the
//! same tie rules, so a packet reports exactly the voxels and hits of the plain walk: the gather
//! of the occupancy words and the choice of the stepping axis are done for 8 beams per
//! instruction. Beams of one channel at neighbouring azimuths (the order of
//! [`crate::sensor::SensorModel::beam_directions`]) have similar lengths, so lanes stay busy.

use super::Ray;
use crate::grid::OccupancySpace;

/// Beams per packet.
pub const LANES: usize = 8;

/// The results of one packet: per lane the hit and, when asked for, the traversed voxels.
#[derive(Debug, Clone, Default)]
pub struct Packet {
    /// The hit of each lane (`None` for a miss or an unused lane).
    pub hits: [Option<u32>; LANES],
    /// The number of voxels each lane traversed (valid when paths were recorded).
    pub lens: [usize; LANES],
    /// The traversed voxels: lane `l` holds `paths[l * stride .. l * stride + lens[l]]`.
    pub paths: Vec<u32>,
    /// The room for one lane's path: `W + D + H + 1`, the most voxels a segment can cross.
    pub stride: usize,
}

impl Packet {
    /// The traversed voxels of lane `l`, hit included.
    pub fn path(&self, l: usize) -> &[u32] {
        &self.paths[l * self.stride..l * self.stride + self.lens[l]]
    }

    fn prepare(&mut self, space: &OccupancySpace) {
        let d = space.dims();
        let stride = d[0] + d[1] + d[2] + 1;
        if self.stride != stride || self.paths.len() != LANES * stride {
            self.stride = stride;
            self.paths = vec![0; LANES * stride];
        }
        self.hits = [None; LANES];
        self.lens = [0; LANES];
    }
}

/// Whether this CPU runs the AVX-512 packet kernel (and `ROADSIGHT_NO_SIMD` is not set).
pub fn available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::env::var_os("ROADSIGHT_NO_SIMD").is_none() && std::is_x86_feature_detected!("avx512f")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Walks up to [`LANES`] rays (as [`super::exact::walk`] would, one by one) into `packet`,
/// recording the traversed voxels when `record` is set. `simd` selects the AVX-512 kernel
/// (when [`available`]); otherwise, or on other CPUs, each ray takes the plain walk.
pub fn walk(space: &OccupancySpace, rays: &[Ray], record: bool, simd: bool, packet: &mut Packet) {
    debug_assert!(rays.len() <= LANES);
    packet.prepare(space);
    #[cfg(target_arch = "x86_64")]
    if simd && available() {
        // SAFETY: the CPU supports AVX-512F (checked above).
        unsafe { avx512::walk(space, rays, record, packet) };
        return;
    }
    let _ = simd;
    let mut path = Vec::new();
    for (l, ray) in rays.iter().enumerate() {
        packet.hits[l] = super::exact::walk(space, ray, &mut path);
        if record {
            let n = path.len().min(packet.stride);
            packet.paths[l * packet.stride..l * packet.stride + n].copy_from_slice(&path[..n]);
            packet.lens[l] = n;
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod avx512 {
    use std::arch::x86_64::*;

    use super::{LANES, Packet, Ray};
    use crate::grid::OccupancySpace;
    use crate::raycast::exact::start as lane;

    /// # Safety
    /// The CPU must support AVX-512F.
    #[target_feature(enable = "avx512f")]
    pub(super) unsafe fn walk(
        space: &OccupancySpace,
        rays: &[Ray],
        record: bool,
        packet: &mut Packet,
    ) {
        let mut idx = [0i64; LANES];
        let mut t_entry = [0f64; LANES];
        let mut t_exit = [0f64; LANES];
        let mut t_next = [[f64::INFINITY; LANES]; 3];
        let mut t_delta = [[f64::INFINITY; LANES]; 3];
        let mut stride = [[0i64; LANES]; 3];
        let mut left = [[0i64; LANES]; 3];
        let mut active: u8 = 0;
        let mut own: u8 = 0;
        for (l, ray) in rays.iter().enumerate() {
            if let Some(s) = lane(space, ray) {
                active |= 1 << l;
                own |= u8::from(s.own) << l;
                idx[l] = s.idx;
                t_entry[l] = s.t_entry;
                t_exit[l] = s.t_exit;
                for a in 0..3 {
                    t_next[a][l] = s.t_next[a];
                    t_delta[a][l] = s.t_delta[a];
                    stride[a][l] = s.stride[a];
                    left[a][l] = s.left[a];
                }
            }
        }
        if active == 0 {
            return;
        }
        let words = space.weights().words();
        let words_ptr = words.as_ptr() as *const i64;
        let paths_ptr = packet.paths.as_mut_ptr() as *mut i32;
        let stride_len = packet.stride as i64;
        let t_min = rays[0].t_min_hit;
        // SAFETY (loads): every array read holds LANES elements.
        unsafe {
            let ld = |a: &[f64; LANES]| _mm512_loadu_pd(a.as_ptr());
            let ldi = |a: &[i64; LANES]| _mm512_loadu_si512(a.as_ptr() as *const _);
            let mut vidx = ldi(&idx);
            let mut vt = ld(&t_entry);
            let vexit = ld(&t_exit);
            let (mut tx, mut ty, mut tz) = (ld(&t_next[0]), ld(&t_next[1]), ld(&t_next[2]));
            let (dx, dy, dz) = (ld(&t_delta[0]), ld(&t_delta[1]), ld(&t_delta[2]));
            let (sx, sy, sz) = (ldi(&stride[0]), ldi(&stride[1]), ldi(&stride[2]));
            let (mut lx, mut ly, mut lz) = (ldi(&left[0]), ldi(&left[1]), ldi(&left[2]));
            let vtmin = _mm512_set1_pd(t_min);
            let one = _mm512_set1_epi64(1);
            let zero = _mm512_setzero_si512();
            let c63 = _mm512_set1_epi64(63);
            let base = _mm512_mullo_epi64_emul(stride_len);
            let mut len = zero;
            // `alive`: lanes still inside the grid and their range. The stepping state depends
            // on it alone, not on the hits, so the gather's latency stays off the loop-carried
            // chain: a lane that hit keeps stepping (unrecorded) until the packet is done.
            let mut alive: __mmask8 = active;
            let mut skip: __mmask8 = own;
            let mut hits: __mmask8 = 0;
            let mut hit_idx = zero;
            loop {
                let walking = alive & !hits;
                if walking == 0 {
                    break;
                }
                if record {
                    let at = _mm512_add_epi64(base, len);
                    _mm512_mask_i64scatter_epi32::<4>(
                        paths_ptr as *mut _,
                        walking,
                        at,
                        _mm512_cvtepi64_epi32(vidx),
                    );
                    len = _mm512_mask_add_epi64(len, walking, len, one);
                }
                let w = _mm512_i64gather_epi64::<8>(
                    _mm512_srli_epi64::<6>(vidx),
                    words_ptr as *const _,
                );
                let bit = _mm512_srlv_epi64(w, _mm512_and_si512(vidx, c63));
                let weighted = _mm512_test_epi64_mask(bit, one);
                let far = _mm512_cmp_pd_mask::<_CMP_GE_OQ>(vt, vtmin);
                let hit = walking & weighted & far & !skip;
                hit_idx = _mm512_mask_mov_epi64(hit_idx, hit, vidx);
                hits |= hit;
                skip = 0;
                let x_le_y = _mm512_cmp_pd_mask::<_CMP_LE_OQ>(tx, ty);
                let x_le_z = _mm512_cmp_pd_mask::<_CMP_LE_OQ>(tx, tz);
                let y_le_z = _mm512_cmp_pd_mask::<_CMP_LE_OQ>(ty, tz);
                let ax = x_le_y & x_le_z;
                let ay = !ax & y_le_z;
                // Blend picks the second operand where the mask is set.
                let t = _mm512_mask_blend_pd(ax, _mm512_mask_blend_pd(ay, tz, ty), tx);
                let l = _mm512_mask_blend_epi64(ax, _mm512_mask_blend_epi64(ay, lz, ly), lx);
                alive &=
                    _mm512_cmp_pd_mask::<_CMP_LT_OQ>(t, vexit) & !_mm512_cmpeq_epi64_mask(l, zero);
                vt = _mm512_mask_mov_pd(vt, alive, t);
                let az = alive & !(ax | ay);
                let ax = alive & ax;
                let ay = alive & ay;
                lx = _mm512_mask_sub_epi64(lx, ax, lx, one);
                ly = _mm512_mask_sub_epi64(ly, ay, ly, one);
                lz = _mm512_mask_sub_epi64(lz, az, lz, one);
                vidx = _mm512_mask_add_epi64(vidx, ax, vidx, sx);
                vidx = _mm512_mask_add_epi64(vidx, ay, vidx, sy);
                vidx = _mm512_mask_add_epi64(vidx, az, vidx, sz);
                tx = _mm512_mask_add_pd(tx, ax, tx, dx);
                ty = _mm512_mask_add_pd(ty, ay, ty, dy);
                tz = _mm512_mask_add_pd(tz, az, tz, dz);
            }
            let mut out_idx = [0i64; LANES];
            _mm512_storeu_si512(out_idx.as_mut_ptr() as *mut _, hit_idx);
            let mut out_len = [0i64; LANES];
            _mm512_storeu_si512(out_len.as_mut_ptr() as *mut _, len);
            for l in 0..LANES {
                if hits & (1 << l) != 0 {
                    packet.hits[l] = Some(out_idx[l] as u32);
                }
                packet.lens[l] = out_len[l] as usize;
            }
        }
    }

    /// `[0, s, 2 s, ..., 7 s]`: each lane's offset into the path buffer.
    #[target_feature(enable = "avx512f")]
    fn _mm512_mullo_epi64_emul(s: i64) -> __m512i {
        _mm512_set_epi64(7 * s, 6 * s, 5 * s, 4 * s, 3 * s, 2 * s, s, 0)
    }
}
