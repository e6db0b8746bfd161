//! The exact walk for packets of 8 beams at once: AVX-512 lanes of `f64` or, on AVX2, two
//! halves of 4 lanes of `f64` or (when paths are recorded, for LO) 8 lanes of `f32`, chosen at
//! run time, with the plain walk of [`super::exact`] as the scalar fallback.
//!
//! Each `f64` lane runs the same Amanatides & Woo steps as [`super::exact::walk`], with the
//! same tie rules, so a packet reports exactly the voxels and hits of the plain walk: the gather
//! of the occupancy words and the choice of the stepping axis are done for 8 (or 4) beams per
//! instruction. The `f32` lanes take the same decisions wherever single precision can prove
//! them (the margin of `avx2::TOO_CLOSE`); a lane that meets a decision too close to call is
//! walked again by the plain walk, so the packet's results are the plain walk's there too.
//! Beams of one channel at neighbouring azimuths (the order of
//! [`crate::sensor::SensorModel::beam_directions`]) have similar lengths, so lanes stay busy.

use super::Ray;
use crate::grid::{BitGrid, OccupancySpace};

/// Beams per packet.
pub const LANES: usize = 8;

/// The results of one packet: per lane the hit and, when asked for, the traversed voxels.
#[derive(Debug, Clone, Default)]
pub struct Packet {
    /// The hit of each lane (`None` for a miss or an unused lane).
    pub hits: [Option<u32>; LANES],
    /// Where each lane's beam enters its hit voxel (voxel units along the beam, as
    /// [`super::exact::walk_to_hit`] gives it); valid for the lanes that hit when the paths
    /// were not recorded (the AVX2 kernel records paths in single precision, without it).
    pub hit_t: [f64; LANES],
    /// The number of voxels each lane traversed (valid when paths were recorded).
    pub lens: [usize; LANES],
    /// The traversed voxels, step by step: the `s`-th voxel of lane `l` is
    /// `paths[s * LANES + l]` for `s < lens[l]`. In this order the SIMD kernels record a step of
    /// all lanes with one store (not a scatter).
    pub paths: Vec<u32>,
    /// The most steps a lane can record: `W + D + H + 1`, the most voxels a segment can cross.
    pub max_steps: usize,
    /// A path of the plain walk, for the lanes it walks.
    plain: Vec<u32>,
    /// Whether a SIMD kernel walked the packet (its paths are then marked with SIMD too).
    simd: bool,
}

impl Packet {
    /// The traversed voxels of lane `l`, hit included, in order.
    pub fn path(&self, l: usize) -> impl ExactSizeIterator<Item = u32> + '_ {
        self.paths[l..]
            .iter()
            .step_by(LANES)
            .take(self.lens[l])
            .copied()
    }

    /// Sets in `out` the traversed voxels of every lane that hit (LO's contribution of the
    /// packet; the paths must have been recorded): step by step across the lanes, as they are
    /// stored.
    pub fn mark_hit_paths(&self, out: &mut BitGrid) {
        let lens = std::array::from_fn::<usize, LANES, _>(|l| {
            if self.hits[l].is_some() {
                self.lens[l]
            } else {
                0
            }
        });
        let steps = lens.iter().copied().max().unwrap_or(0);
        #[cfg(target_arch = "x86_64")]
        if self.simd && Isa::Avx2.supported() && steps * LANES <= self.paths.len() {
            let lens = lens.map(|n| n as i32);
            // SAFETY: the CPU supports AVX2 (checked above), and `steps` rows are inside
            // `paths` (checked above too: the fields are public).
            unsafe { avx2::mark(&self.paths, &lens, steps, out.words_mut()) };
            return;
        }
        for (s, row) in self.paths.chunks_exact(LANES).take(steps).enumerate() {
            for (&i, &len) in row.iter().zip(&lens) {
                if s < len {
                    out.set(i as usize);
                }
            }
        }
    }

    fn prepare(&mut self, space: &OccupancySpace) {
        let d = space.dims();
        let max_steps = d[0] + d[1] + d[2] + 1;
        // The length is checked too: the fields are public, and the SIMD kernels' stores rely
        // on it.
        if self.max_steps != max_steps || self.paths.len() != LANES * max_steps {
            self.max_steps = max_steps;
            self.paths = vec![0; LANES * max_steps];
        }
        self.hits = [None; LANES];
        self.hit_t = [0.0; LANES];
        self.lens = [0; LANES];
    }
}

/// The instruction sets a packet can be walked with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Isa {
    /// 8 lanes of AVX-512 (F and DQ).
    Avx512,
    /// Two halves of 4 AVX2 lanes.
    Avx2,
    /// The plain walk, one lane after the other.
    Scalar,
}

impl Isa {
    /// Whether this CPU runs `self` (the scalar walk runs everywhere), whatever the kernel asked
    /// for, so tests can check every kernel the CPU has.
    pub fn supported(self) -> bool {
        #[cfg(target_arch = "x86_64")]
        {
            match self {
                Isa::Avx512 => {
                    std::is_x86_feature_detected!("avx512f")
                        && std::is_x86_feature_detected!("avx512dq")
                }
                Isa::Avx2 => std::is_x86_feature_detected!("avx2"),
                Isa::Scalar => true,
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            self == Isa::Scalar
        }
    }

    /// The fastest kernel on this CPU.
    pub fn best() -> Isa {
        static BEST: std::sync::OnceLock<Isa> = std::sync::OnceLock::new();
        *BEST.get_or_init(|| {
            if Isa::Avx512.supported() {
                Isa::Avx512
            } else if Isa::Avx2.supported() {
                Isa::Avx2
            } else {
                Isa::Scalar
            }
        })
    }
}

/// Whether this CPU runs a SIMD packet kernel (AVX-512 or AVX2).
pub fn available() -> bool {
    Isa::best() != Isa::Scalar
}

/// Walks up to [`LANES`] rays (as [`super::exact::walk`] would, one by one) into `packet`,
/// recording the traversed voxels when `record` is set. `simd` selects the fastest SIMD kernel
/// of this CPU ([`Isa::best`]); otherwise, or on CPUs without one, each ray takes the plain
/// walk.
pub fn walk(space: &OccupancySpace, rays: &[Ray], record: bool, simd: bool, packet: &mut Packet) {
    let isa = if simd { Isa::best() } else { Isa::Scalar };
    walk_with(space, rays, record, isa, packet);
}

/// As [`walk`], with the kernel `isa`; one this CPU does not support ([`Isa::supported`]) runs
/// the plain walk.
pub fn walk_with(
    space: &OccupancySpace,
    rays: &[Ray],
    record: bool,
    isa: Isa,
    packet: &mut Packet,
) {
    debug_assert!(rays.len() <= LANES);
    packet.prepare(space);
    packet.simd = isa != Isa::Scalar && isa.supported();
    #[cfg(target_arch = "x86_64")]
    match isa {
        Isa::Avx512 if isa.supported() => {
            // SAFETY: the CPU supports AVX-512F and DQ (checked by the guard).
            unsafe { avx512::walk(space, rays, record, packet) };
            return;
        }
        Isa::Avx2 if record && single_precision(space) => {
            // SAFETY: the CPU supports AVX2 and FMA (checked by `single_precision`).
            let unsure = unsafe { avx2::walk_single(space, rays, packet) };
            // The lanes single precision could not decide take the plain walk.
            for (l, ray) in rays.iter().enumerate() {
                if unsure & (1 << l) != 0 {
                    plain_lane(space, ray, l, record, packet);
                }
            }
            return;
        }
        Isa::Avx2 if isa.supported() => {
            for (half, rays) in rays.chunks(avx2::HALF).enumerate() {
                // SAFETY: the CPU supports AVX2 (checked by the guard).
                unsafe { avx2::walk(space, rays, half * avx2::HALF, record, packet) };
            }
            return;
        }
        _ => {}
    }
    let _ = isa;
    for (l, ray) in rays.iter().enumerate() {
        plain_lane(space, ray, l, record, packet);
    }
}

/// Whether the AVX2 kernel may walk this grid's beams in single precision
/// ([`avx2::walk_single`]): the CPU has FMA too, and voxel indices fit `i32` lanes.
#[cfg(target_arch = "x86_64")]
fn single_precision(space: &OccupancySpace) -> bool {
    // The feature checks are cached by `std`.
    std::is_x86_feature_detected!("avx2")
        && std::is_x86_feature_detected!("fma")
        && space.voxel_count() < 1 << 31
}

/// Lane `l` of `packet` by the plain walk.
fn plain_lane(space: &OccupancySpace, ray: &Ray, l: usize, record: bool, packet: &mut Packet) {
    let hit = super::exact::walk_to_hit(space, ray, &mut packet.plain);
    packet.hits[l] = hit.map(|(i, _)| i);
    packet.hit_t[l] = hit.map_or(0.0, |(_, t)| t);
    if record {
        let n = packet.plain.len().min(packet.max_steps);
        for (s, &i) in packet.plain[..n].iter().enumerate() {
            packet.paths[s * LANES + l] = i;
        }
        packet.lens[l] = n;
    }
}

#[cfg(target_arch = "x86_64")]
mod avx512 {
    use std::arch::x86_64::*;

    use super::{LANES, Packet, Ray};
    use crate::grid::OccupancySpace;

    /// Where the lanes start: [`crate::raycast::exact::start`] for 8 rays at once, with the same
    /// operations in the same order (so the same bits), and `active` for the lanes whose ray
    /// meets the grid. Inactive lanes have index 0, so their gathers stay in bounds.
    struct Start {
        active: __mmask8,
        own: __mmask8,
        idx: __m512i,
        t_entry: __m512d,
        t_exit: __m512d,
        t_next: [__m512d; 3],
        t_delta: [__m512d; 3],
        stride: [__m512i; 3],
        left: [__m512i; 3],
    }

    #[target_feature(enable = "avx512f,avx512dq")]
    fn start(space: &OccupancySpace, rays: &[Ray]) -> Option<Start> {
        let dims = space.dims();
        // Unused lanes: a ray of no length (t_max -1), masked out below.
        let mut o = [[0f64; LANES]; 3];
        let mut d = [[0f64; LANES]; 3];
        let mut t_max = [-1f64; LANES];
        for (l, ray) in rays.iter().enumerate() {
            for a in 0..3 {
                o[a][l] = ray.origin[a];
                d[a][l] = ray.dir[a];
            }
            t_max[l] = ray.t_max;
        }
        let lanes = ((1u16 << rays.len()) - 1) as u8;
        // SAFETY: every load reads an array of LANES elements.
        let ld = |a: &[f64; LANES]| unsafe { _mm512_loadu_pd(a.as_ptr()) };
        let (vo, vd) = (
            [ld(&o[0]), ld(&o[1]), ld(&o[2])],
            [ld(&d[0]), ld(&d[1]), ld(&d[2])],
        );
        let zero = _mm512_setzero_pd();
        let one = _mm512_set1_pd(1.0);
        // Ray::clip.
        let mut ok: __mmask8 = lanes;
        let mut t0 = zero;
        let mut t1 = ld(&t_max);
        let mut inv = [zero; 3];
        for a in 0..3 {
            let n = _mm512_set1_pd(dims[a] as f64);
            let flat = _mm512_cmp_pd_mask::<_CMP_EQ_OQ>(vd[a], zero);
            let inside = _mm512_cmp_pd_mask::<_CMP_GE_OQ>(vo[a], zero)
                & _mm512_cmp_pd_mask::<_CMP_LT_OQ>(vo[a], n);
            ok &= !flat | inside;
            inv[a] = _mm512_div_pd(one, vd[a]);
            let neg_o = _mm512_sub_pd(_mm512_set1_pd(-0.0), vo[a]);
            let ta = _mm512_mul_pd(neg_o, inv[a]);
            let tb = _mm512_mul_pd(_mm512_sub_pd(n, vo[a]), inv[a]);
            let swap = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(ta, tb);
            let lo = _mm512_mask_blend_pd(swap, ta, tb);
            let hi = _mm512_mask_blend_pd(swap, tb, ta);
            // max(lo, t0) returns t0 where lo is NaN, as f64::max does.
            t0 = _mm512_mask_max_pd(t0, !flat, lo, t0);
            t1 = _mm512_mask_min_pd(t1, !flat, hi, t1);
        }
        ok &= _mm512_cmp_pd_mask::<_CMP_LT_OQ>(t0, t1);
        if ok == 0 {
            return None;
        }
        let strides = [dims[2] as i64, (dims[2] * dims[0]) as i64, 1i64];
        let mut v = [_mm512_setzero_si512(); 3];
        let mut st = Start {
            active: ok,
            own: ok & _mm512_cmp_pd_mask::<_CMP_EQ_OQ>(t0, zero),
            idx: _mm512_setzero_si512(),
            t_entry: t0,
            t_exit: t1,
            t_next: [_mm512_set1_pd(f64::INFINITY); 3],
            t_delta: [_mm512_set1_pd(f64::INFINITY); 3],
            stride: [_mm512_setzero_si512(); 3],
            left: [_mm512_setzero_si512(); 3],
        };
        for a in 0..3 {
            // clamped_voxel: truncation where positive, at most the last voxel, else 0.
            let p = _mm512_add_pd(vo[a], _mm512_mul_pd(vd[a], t0));
            let last = _mm512_set1_epi64(dims[a] as i64 - 1);
            let positive = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(p, zero);
            v[a] = _mm512_maskz_mov_epi64(positive, _mm512_min_epi64(_mm512_cvttpd_epi64(p), last));
            let vf = _mm512_cvtepi64_pd(v[a]);
            let up = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(vd[a], zero);
            let down = _mm512_cmp_pd_mask::<_CMP_LT_OQ>(vd[a], zero);
            let t_up = _mm512_div_pd(_mm512_sub_pd(_mm512_add_pd(vf, one), vo[a]), vd[a]);
            let t_down = _mm512_div_pd(_mm512_sub_pd(vf, vo[a]), vd[a]);
            st.t_next[a] = _mm512_mask_mov_pd(st.t_next[a], up, t_up);
            st.t_next[a] = _mm512_mask_mov_pd(st.t_next[a], down, t_down);
            st.t_delta[a] = _mm512_mask_mov_pd(st.t_delta[a], up, inv[a]);
            st.t_delta[a] = _mm512_mask_mov_pd(
                st.t_delta[a],
                down,
                _mm512_div_pd(_mm512_set1_pd(-1.0), vd[a]),
            );
            let s = _mm512_set1_epi64(strides[a]);
            st.stride[a] = _mm512_mask_mov_epi64(st.stride[a], up, s);
            st.stride[a] = _mm512_mask_sub_epi64(st.stride[a], down, _mm512_setzero_si512(), s);
            st.left[a] = _mm512_mask_sub_epi64(st.left[a], up, last, v[a]);
            st.left[a] = _mm512_mask_mov_epi64(st.left[a], down, v[a]);
        }
        // GridSpace::index: k + H (i + W j).
        let w = _mm512_set1_epi64(dims[0] as i64);
        let h = _mm512_set1_epi64(dims[2] as i64);
        let ij = _mm512_add_epi64(v[0], _mm512_mullo_epi64(w, v[1]));
        st.idx = _mm512_maskz_mov_epi64(ok, _mm512_add_epi64(v[2], _mm512_mullo_epi64(h, ij)));
        Some(st)
    }

    /// # Safety
    /// The CPU must support AVX-512F and DQ.
    #[target_feature(enable = "avx512f,avx512dq")]
    pub(super) unsafe fn walk(
        space: &OccupancySpace,
        rays: &[Ray],
        record: bool,
        packet: &mut Packet,
    ) {
        let Some(st) = start(space, rays) else {
            return;
        };
        let active = st.active;
        let own = st.own;
        let words = space.weights().words();
        let words_ptr = words.as_ptr() as *const i64;
        let paths_ptr = packet.paths.as_mut_ptr();
        let t_min = rays[0].t_min_hit;
        // SAFETY: the gathers read the grid's words at every lane's voxel (a voxel of the grid,
        // or 0 for a lane that does not walk); the stores stay inside `packet.paths` (see there).
        unsafe {
            let mut vidx = st.idx;
            let mut vt = st.t_entry;
            let vexit = st.t_exit;
            let [mut tx, mut ty, mut tz] = st.t_next;
            let [dx, dy, dz] = st.t_delta;
            let [sx, sy, sz] = st.stride;
            let [mut lx, mut ly, mut lz] = st.left;
            let vtmin = _mm512_set1_pd(t_min);
            let one = _mm512_set1_epi64(1);
            let zero = _mm512_setzero_si512();
            let c63 = _mm512_set1_epi64(63);
            let mut len = zero;
            let mut step = 0usize;
            // `alive`: lanes still inside the grid and their range. The stepping state depends
            // on it alone, not on the hits, so the gather's latency stays off the loop-carried
            // chain: a lane that hit keeps stepping (unrecorded) until the packet is done.
            let mut alive: __mmask8 = active;
            let mut skip: __mmask8 = own;
            let mut hits: __mmask8 = 0;
            let mut hit_idx = zero;
            let mut hit_t = _mm512_setzero_pd();
            loop {
                let walking = alive & !hits;
                if walking == 0 {
                    break;
                }
                if record {
                    // Step `step` of every lane in one store; a lane records from step 0 while
                    // it walks, so its path is the first `len` rows. In bounds: a lane walks at
                    // most `max_steps` voxels, and some lane walks at every step.
                    _mm256_storeu_si256(
                        paths_ptr.add(step * LANES) as *mut _,
                        _mm512_cvtepi64_epi32(vidx),
                    );
                    len = _mm512_mask_add_epi64(len, walking, len, one);
                    step += 1;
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
                hit_t = _mm512_mask_mov_pd(hit_t, hit, vt);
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
            _mm512_storeu_pd(packet.hit_t.as_mut_ptr(), hit_t);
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
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use std::arch::x86_64::*;

    use super::{LANES, Packet, Ray};
    use crate::grid::OccupancySpace;

    /// Lanes per AVX2 vector of `f64`: a packet is walked as two halves.
    pub(super) const HALF: usize = 4;

    /// Where the lanes start, as in the AVX-512 kernel (the same operations in the same order
    /// as [`crate::raycast::exact::start`]); masks are vectors of all-ones or all-zeros lanes.
    struct Start {
        active: __m256i,
        own: __m256i,
        idx: __m256i,
        t_entry: __m256d,
        t_exit: __m256d,
        t_next: [__m256d; 3],
        t_delta: [__m256d; 3],
        stride: [__m256i; 3],
        left: [__m256i; 3],
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    fn mask(m: __m256d) -> __m256i {
        _mm256_castpd_si256(m)
    }

    /// `a` where `m` is clear, `b` where it is set.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn select_pd(m: __m256i, a: __m256d, b: __m256d) -> __m256d {
        _mm256_blendv_pd(a, b, _mm256_castsi256_pd(m))
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    fn select_i(m: __m256i, a: __m256i, b: __m256i) -> __m256i {
        _mm256_blendv_epi8(a, b, m)
    }

    /// `x` where `ax` is set, `y` where `ay` is, `z` where `az` is (the masks exclusive, lanes
    /// of any width), 0 where none is.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn pick(ax: __m256i, ay: __m256i, az: __m256i, x: __m256i, y: __m256i, z: __m256i) -> __m256i {
        _mm256_or_si256(
            _mm256_and_si256(ax, x),
            _mm256_or_si256(_mm256_and_si256(ay, y), _mm256_and_si256(az, z)),
        )
    }

    /// Whole values of `f64` lanes (at most 2^31) as `i64` lanes.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn to_i64(v: __m256d) -> __m256i {
        _mm256_cvtepi32_epi64(_mm256_cvttpd_epi32(v))
    }

    #[target_feature(enable = "avx2")]
    fn start(space: &OccupancySpace, rays: &[Ray]) -> Option<Start> {
        let dims = space.dims();
        // Unused lanes: a ray of no length (t_max -1), masked out below.
        let mut o = [[0f64; HALF]; 3];
        let mut d = [[0f64; HALF]; 3];
        let mut t_max = [-1f64; HALF];
        let mut used = [0i64; HALF];
        for (l, ray) in rays.iter().enumerate() {
            for a in 0..3 {
                o[a][l] = ray.origin[a];
                d[a][l] = ray.dir[a];
            }
            t_max[l] = ray.t_max;
            used[l] = -1;
        }
        // SAFETY: every load reads an array of HALF elements.
        let ld = |a: &[f64; HALF]| unsafe { _mm256_loadu_pd(a.as_ptr()) };
        let (vo, vd) = (
            [ld(&o[0]), ld(&o[1]), ld(&o[2])],
            [ld(&d[0]), ld(&d[1]), ld(&d[2])],
        );
        let zero = _mm256_setzero_pd();
        let one = _mm256_set1_pd(1.0);
        // SAFETY: reads an array of HALF elements.
        let mut ok = unsafe { _mm256_loadu_si256(used.as_ptr() as *const _) };
        // Ray::clip.
        let mut t0 = zero;
        let mut t1 = ld(&t_max);
        let mut inv = [zero; 3];
        for a in 0..3 {
            let n = _mm256_set1_pd(dims[a] as f64);
            let flat = mask(_mm256_cmp_pd::<_CMP_EQ_OQ>(vd[a], zero));
            let inside = mask(_mm256_and_pd(
                _mm256_cmp_pd::<_CMP_GE_OQ>(vo[a], zero),
                _mm256_cmp_pd::<_CMP_LT_OQ>(vo[a], n),
            ));
            // ok &= !flat | inside
            ok = _mm256_andnot_si256(_mm256_andnot_si256(inside, flat), ok);
            inv[a] = _mm256_div_pd(one, vd[a]);
            let neg_o = _mm256_sub_pd(_mm256_set1_pd(-0.0), vo[a]);
            let ta = _mm256_mul_pd(neg_o, inv[a]);
            let tb = _mm256_mul_pd(_mm256_sub_pd(n, vo[a]), inv[a]);
            let swap = mask(_mm256_cmp_pd::<_CMP_GT_OQ>(ta, tb));
            let lo = select_pd(swap, ta, tb);
            let hi = select_pd(swap, tb, ta);
            // max(lo, t0) returns t0 where lo is NaN, as f64::max does; min likewise.
            t0 = select_pd(flat, _mm256_max_pd(lo, t0), t0);
            t1 = select_pd(flat, _mm256_min_pd(hi, t1), t1);
        }
        ok = _mm256_and_si256(ok, mask(_mm256_cmp_pd::<_CMP_LT_OQ>(t0, t1)));
        if _mm256_testz_si256(ok, ok) != 0 {
            return None;
        }
        let strides = [dims[2] as i64, (dims[2] * dims[0]) as i64, 1i64];
        let inf = _mm256_set1_pd(f64::INFINITY);
        let zi = _mm256_setzero_si256();
        let mut v = [zi; 3];
        let mut st = Start {
            active: ok,
            own: _mm256_and_si256(ok, mask(_mm256_cmp_pd::<_CMP_EQ_OQ>(t0, zero))),
            idx: zi,
            t_entry: t0,
            t_exit: t1,
            t_next: [inf; 3],
            t_delta: [inf; 3],
            stride: [zi; 3],
            left: [zi; 3],
        };
        for a in 0..3 {
            // clamped_voxel: truncation where positive, at most the last voxel, else 0 (in
            // f64: the values are whole and small, so the same as the integer clamp).
            let p = _mm256_add_pd(vo[a], _mm256_mul_pd(vd[a], t0));
            let lastf = _mm256_set1_pd((dims[a] - 1) as f64);
            let positive = _mm256_cmp_pd::<_CMP_GT_OQ>(p, zero);
            let trunc = _mm256_round_pd::<{ _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC }>(p);
            let vf = _mm256_and_pd(positive, _mm256_min_pd(trunc, lastf));
            v[a] = to_i64(vf);
            let up = mask(_mm256_cmp_pd::<_CMP_GT_OQ>(vd[a], zero));
            let down = mask(_mm256_cmp_pd::<_CMP_LT_OQ>(vd[a], zero));
            let t_up = _mm256_div_pd(_mm256_sub_pd(_mm256_add_pd(vf, one), vo[a]), vd[a]);
            let t_down = _mm256_div_pd(_mm256_sub_pd(vf, vo[a]), vd[a]);
            st.t_next[a] = select_pd(up, st.t_next[a], t_up);
            st.t_next[a] = select_pd(down, st.t_next[a], t_down);
            st.t_delta[a] = select_pd(up, st.t_delta[a], inv[a]);
            st.t_delta[a] = select_pd(
                down,
                st.t_delta[a],
                _mm256_div_pd(_mm256_set1_pd(-1.0), vd[a]),
            );
            let s = _mm256_set1_epi64x(strides[a]);
            let last = _mm256_set1_epi64x(dims[a] as i64 - 1);
            st.stride[a] = select_i(up, st.stride[a], s);
            st.stride[a] = select_i(down, st.stride[a], _mm256_sub_epi64(zi, s));
            st.left[a] = select_i(up, st.left[a], _mm256_sub_epi64(last, v[a]));
            st.left[a] = select_i(down, st.left[a], v[a]);
        }
        // GridSpace::index: k + H (i + W j), all below 2^32 (the grid's indices are u32).
        let w = _mm256_set1_epi64x(dims[0] as i64);
        let h = _mm256_set1_epi64x(dims[2] as i64);
        let ij = _mm256_add_epi64(v[0], _mm256_mul_epu32(w, v[1]));
        st.idx = _mm256_and_si256(ok, _mm256_add_epi64(v[2], _mm256_mul_epu32(h, ij)));
        Some(st)
    }

    /// Walks up to [`HALF`] rays as lanes `first .. first + rays.len()` of `packet` (already
    /// prepared).
    ///
    /// # Safety
    /// The CPU must support AVX2.
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn walk(
        space: &OccupancySpace,
        rays: &[Ray],
        first: usize,
        record: bool,
        packet: &mut Packet,
    ) {
        debug_assert!(rays.len() <= HALF && first + HALF <= LANES);
        let Some(st) = start(space, rays) else {
            return;
        };
        let words = space.weights().words();
        let words_ptr = words.as_ptr() as *const i64;
        let paths_ptr = packet.paths.as_mut_ptr();
        let t_min = rays[0].t_min_hit;
        // SAFETY: the gathers read the grid's words at every lane's voxel (a voxel of the grid,
        // or 0 for a lane that does not walk); the stores stay inside `packet.paths`: a lane
        // walks at most `max_steps` voxels, and some lane of the half walks at every step.
        unsafe {
            let mut vidx = st.idx;
            let mut vt = st.t_entry;
            let vexit = st.t_exit;
            let [mut tx, mut ty, mut tz] = st.t_next;
            let [dx, dy, dz] = st.t_delta;
            let [sx, sy, sz] = st.stride;
            let [mut lx, mut ly, mut lz] = st.left;
            let vtmin = _mm256_set1_pd(t_min);
            let one = _mm256_set1_epi64x(1);
            let zero = _mm256_setzero_si256();
            let c63 = _mm256_set1_epi64x(63);
            let all = _mm256_set1_epi64x(-1);
            // The low 32 bits of each 64-bit lane, into the low 128 bits.
            let pack = _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6);
            let mut len = zero;
            let mut step = 0usize;
            // Every lane steps at every step, whether or not it is still inside the grid and
            // its range: the crossing times then depend on themselves alone, a chain of one
            // compare, two mask operations and a blend per step (masking the steps with
            // `alive` made that chain twice as long and the kernel latency-bound). A lane
            // that left (`alive` clear) records and gathers nothing more (its gather reads
            // word 0), and one that hit records nothing more.
            let mut alive = st.active;
            let mut skip = st.own;
            let mut hits = zero;
            let mut hit_idx = zero;
            let mut hit_t = _mm256_setzero_pd();
            loop {
                let walking = _mm256_andnot_si256(hits, alive);
                if _mm256_testz_si256(walking, walking) != 0 {
                    break;
                }
                if record {
                    let low = _mm256_permutevar8x32_epi32(vidx, pack);
                    _mm_storeu_si128(
                        paths_ptr.add(step * LANES + first) as *mut _,
                        _mm256_castsi256_si128(low),
                    );
                    // walking is -1 where set.
                    len = _mm256_sub_epi64(len, walking);
                    step += 1;
                }
                let inside_idx = _mm256_and_si256(alive, vidx);
                let w = _mm256_i64gather_epi64::<8>(words_ptr, _mm256_srli_epi64::<6>(inside_idx));
                let bit = _mm256_srlv_epi64(w, _mm256_and_si256(inside_idx, c63));
                let weighted = _mm256_cmpeq_epi64(_mm256_and_si256(bit, one), one);
                let far = mask(_mm256_cmp_pd::<_CMP_GE_OQ>(vt, vtmin));
                let hit = _mm256_andnot_si256(
                    skip,
                    _mm256_and_si256(walking, _mm256_and_si256(weighted, far)),
                );
                hit_idx = select_i(hit, hit_idx, vidx);
                hit_t = select_pd(hit, hit_t, vt);
                hits = _mm256_or_si256(hits, hit);
                skip = zero;
                let x_le_y = mask(_mm256_cmp_pd::<_CMP_LE_OQ>(tx, ty));
                let x_le_z = mask(_mm256_cmp_pd::<_CMP_LE_OQ>(tx, tz));
                let y_le_z = mask(_mm256_cmp_pd::<_CMP_LE_OQ>(ty, tz));
                let ax = _mm256_and_si256(x_le_y, x_le_z);
                let ay = _mm256_andnot_si256(ax, y_le_z);
                let t = select_pd(ax, select_pd(ay, tz, ty), tx);
                let l = select_i(ax, select_i(ay, lz, ly), lx);
                let inside = mask(_mm256_cmp_pd::<_CMP_LT_OQ>(t, vexit));
                alive = _mm256_and_si256(
                    alive,
                    _mm256_andnot_si256(_mm256_cmpeq_epi64(l, zero), inside),
                );
                vt = t;
                let az = _mm256_andnot_si256(_mm256_or_si256(ax, ay), all);
                // The masks are -1 where set: adding one counts a step down.
                lx = _mm256_add_epi64(lx, ax);
                ly = _mm256_add_epi64(ly, ay);
                lz = _mm256_add_epi64(lz, az);
                let ds = pick(ax, ay, az, sx, sy, sz);
                vidx = _mm256_add_epi64(vidx, ds);
                tx = select_pd(ax, tx, _mm256_add_pd(tx, dx));
                ty = select_pd(ay, ty, _mm256_add_pd(ty, dy));
                tz = select_pd(az, tz, _mm256_add_pd(tz, dz));
            }
            let mut out_idx = [0i64; HALF];
            _mm256_storeu_si256(out_idx.as_mut_ptr() as *mut _, hit_idx);
            let mut out_t = [0f64; HALF];
            _mm256_storeu_pd(out_t.as_mut_ptr(), hit_t);
            let mut out_len = [0i64; HALF];
            _mm256_storeu_si256(out_len.as_mut_ptr() as *mut _, len);
            let mut out_hit = [0i64; HALF];
            _mm256_storeu_si256(out_hit.as_mut_ptr() as *mut _, hits);
            for l in 0..rays.len() {
                if out_hit[l] != 0 {
                    packet.hits[first + l] = Some(out_idx[l] as u32);
                    packet.hit_t[first + l] = out_t[l];
                }
                packet.lens[first + l] = out_len[l] as usize;
            }
        }
    }

    /// The relative margin within which two crossing times of the single-precision walk are
    /// too close to call: `2^-21`, 8 times `f32`'s unit roundoff `u = 2^-24`. A time of that
    /// walk is `fma(n, delta, t_next)` from the `f64` start's values rounded to `f32`; it
    /// differs from the plain walk's `f64` time `t` (`n` sums of `delta`) by at most
    /// `u n delta + u t_next + u t` (the roundings of `delta`, `t_next` and the `fma`) plus the
    /// `f64` sums' error (below `n 2^-53 t`), so about `2.1 u t`. When `a < b (1 + c)` is
    /// false in `f32` (the product rounded too), the `f64` times have `a < b` when
    /// `(1 + c)(1 - u) >= (1 + 2.1 u) / (1 - 2.1 u)`, that is `c >= 5.2 u`; the comparisons
    /// with the range and `t_min_hit` need `c >= 4.1 u`.
    const TOO_CLOSE: f32 = 1.0 / 2_097_152.0;

    /// Four `i64` lanes of `a` (whole values below 2^31) and four of `b` as eight `i32` lanes.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn narrow_i(a: __m256i, b: __m256i) -> __m256i {
        let pack = _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6);
        _mm256_set_m128i(
            _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(b, pack)),
            _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(a, pack)),
        )
    }

    /// Four `f64` lanes of `a` and four of `b` as eight `f32` lanes (rounded to nearest).
    #[inline]
    #[target_feature(enable = "avx2")]
    fn narrow_pd(a: __m256d, b: __m256d) -> __m256 {
        _mm256_set_m128(_mm256_cvtpd_ps(b), _mm256_cvtpd_ps(a))
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    fn mask_ps(m: __m256) -> __m256i {
        _mm256_castps_si256(m)
    }

    /// Sets in `words` (a [`crate::grid::BitGrid`]'s) the first `lens[l]` voxels of each lane
    /// `l` of the step-major `paths`: for each step, the words and bits of its 8 voxels at once,
    /// then 8 ORs into memory.
    ///
    /// # Safety
    /// The CPU must support AVX2, and `paths` must hold at least `steps` rows of [`LANES`].
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn mark(paths: &[u32], lens: &[i32; LANES], steps: usize, words: &mut [u64]) {
        debug_assert!(paths.len() >= steps * LANES);
        // SAFETY: every load reads 8 values inside `lens` or inside the first `steps` rows of
        // `paths`; the stores write local arrays of 8.
        unsafe {
            let lens = _mm256_loadu_si256(lens.as_ptr() as *const _);
            let c63 = _mm256_set1_epi32(63);
            let one = _mm256_set1_epi64x(1);
            let mut word = [0u32; LANES];
            let mut bits = [0u64; LANES];
            for s in 0..steps {
                let valid = _mm256_cmpgt_epi32(lens, _mm256_set1_epi32(s as i32));
                let row = _mm256_loadu_si256(paths.as_ptr().add(s * LANES) as *const _);
                // A lane past its length marks nothing: word 0, no bit.
                let idx = _mm256_and_si256(row, valid);
                let bit = _mm256_and_si256(idx, c63);
                let lo = _mm256_sllv_epi64(one, _mm256_cvtepu32_epi64(_mm256_castsi256_si128(bit)));
                let hi = _mm256_sllv_epi64(
                    one,
                    _mm256_cvtepu32_epi64(_mm256_extracti128_si256::<1>(bit)),
                );
                let lo = _mm256_and_si256(lo, _mm256_cvtepi32_epi64(_mm256_castsi256_si128(valid)));
                let hi = _mm256_and_si256(
                    hi,
                    _mm256_cvtepi32_epi64(_mm256_extracti128_si256::<1>(valid)),
                );
                _mm256_storeu_si256(word.as_mut_ptr() as *mut _, _mm256_srli_epi32::<6>(idx));
                _mm256_storeu_si256(bits.as_mut_ptr() as *mut _, lo);
                _mm256_storeu_si256(bits.as_mut_ptr().add(4) as *mut _, hi);
                for (&w, &b) in word.iter().zip(&bits) {
                    words[w as usize] |= b;
                }
            }
        }
    }

    /// A half with no ray: every lane inactive.
    #[target_feature(enable = "avx2")]
    fn inactive() -> Start {
        let zi = _mm256_setzero_si256();
        let inf = _mm256_set1_pd(f64::INFINITY);
        Start {
            active: zi,
            own: zi,
            idx: zi,
            t_entry: _mm256_setzero_pd(),
            t_exit: _mm256_setzero_pd(),
            t_next: [inf; 3],
            t_delta: [inf; 3],
            stride: [zi; 3],
            left: [zi; 3],
        }
    }

    /// Walks up to [`LANES`] rays at once in eight `f32` lanes, recording their paths, and
    /// returns the lanes it could not decide (a bit per lane): where two crossing times, or a
    /// crossing time and the range or `t_min_hit`, are within [`TOO_CLOSE`] of each other,
    /// single precision cannot tell which the plain walk's `f64` takes, and the lane stops
    /// there. Every other lane's hit, length and path are the plain walk's. `hit_t` is not
    /// set. The grid must have fewer than 2^31 voxels.
    ///
    /// # Safety
    /// The CPU must support AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn walk_single(
        space: &OccupancySpace,
        rays: &[Ray],
        packet: &mut Packet,
    ) -> u8 {
        debug_assert!(rays.len() <= LANES && space.voxel_count() < 1 << 31);
        let Some([s0, s1]) = halves(space, rays) else {
            return 0;
        };
        let words = space.weights().words();
        let words_ptr = words.as_ptr() as *const i32;
        let paths_ptr = packet.paths.as_mut_ptr();
        let zero = _mm256_setzero_si256();
        let all = _mm256_set1_epi32(-1);
        let one = _mm256_set1_epi32(1);
        let c31 = _mm256_set1_epi32(31);
        let up = _mm256_set1_ps(1.0 + TOO_CLOSE);
        let down = _mm256_set1_ps(1.0 - TOO_CLOSE);
        let exit = narrow_pd(s0.t_exit, s1.t_exit);
        let (exit_lo, exit_hi) = (_mm256_mul_ps(exit, down), _mm256_mul_ps(exit, up));
        let t_min = _mm256_set1_ps(rays[0].t_min_hit as f32);
        let (t_min_lo, t_min_hi) = (_mm256_mul_ps(t_min, down), _mm256_mul_ps(t_min, up));
        let (t0x, dx, l0x, sx) = axis(&s0, &s1, 0);
        let (t0y, dy, l0y, sy) = axis(&s0, &s1, 1);
        let (t0z, dz, l0z, sz) = axis(&s0, &s1, 2);
        let mut alive = narrow_i(s0.active, s1.active);
        // The lanes whose voxel is in the grid, for the gather's indices: `alive` but for the
        // lanes stopped as undecided, which depends on the gather itself. Masking the indices
        // with `alive` chained each step's gather to the one before (its whole latency).
        let mut in_grid = alive;
        let mut skip = narrow_i(s0.own, s1.own);
        let mut vidx = narrow_i(s0.idx, s1.idx);
        let mut vt = narrow_pd(s0.t_entry, s1.t_entry);
        let (mut tx, mut ty, mut tz) = (t0x, t0y, t0z);
        let (mut lx, mut ly, mut lz) = (l0x, l0y, l0z);
        let mut hits = zero;
        let mut unsure = zero;
        let mut len = zero;
        let mut step = 0usize;
        // SAFETY: the gathers read the grid's 32-bit words at every lane's voxel (a voxel of
        // the grid while `in_grid` holds, else word 0); the stores stay inside
        // `packet.paths`: a lane walks at most `max_steps` voxels, and some lane walks at
        // every step.
        unsafe {
            // Two copies of the step: the first while some walking lane is still within the
            // range where hits do not count (`t_min_hit`) or on the sensor's own voxel, the
            // second once none is (the times only grow, so it lasts): there every weighted
            // voxel is a hit, and the vectors of those tests are free for the rest.
            macro_rules! step {
                ($near:expr, $walk:lifetime) => {{
                    let walking = _mm256_andnot_si256(hits, alive);
                    if _mm256_testz_si256(walking, walking) != 0 {
                        break $walk;
                    }
                    _mm256_storeu_si256(paths_ptr.add(step * LANES) as *mut _, vidx);
                    len = _mm256_sub_epi32(len, walking);
                    step += 1;
                    let inside_idx = _mm256_and_si256(in_grid, vidx);
                    debug_assert!(
                        {
                            let mut v = [0u32; LANES];
                            _mm256_storeu_si256(v.as_mut_ptr() as *mut _, inside_idx);
                            v.iter().all(|&i| (i as usize) < space.voxel_count())
                        },
                        "a lane's voxel left the grid"
                    );
                    let w =
                        _mm256_i32gather_epi32::<4>(words_ptr, _mm256_srli_epi32::<5>(inside_idx));
                    let bit = _mm256_srlv_epi32(w, _mm256_and_si256(inside_idx, c31));
                    let weighted = _mm256_cmpeq_epi32(_mm256_and_si256(bit, one), one);
                    let hit = if $near {
                        let meets = _mm256_andnot_si256(skip, _mm256_and_si256(walking, weighted));
                        let far = mask_ps(_mm256_cmp_ps::<_CMP_GE_OQ>(vt, t_min_hi));
                        let near = mask_ps(_mm256_cmp_ps::<_CMP_LT_OQ>(vt, t_min_lo));
                        unsure = _mm256_or_si256(
                            unsure,
                            _mm256_andnot_si256(_mm256_or_si256(far, near), meets),
                        );
                        skip = zero;
                        _mm256_and_si256(meets, far)
                    } else {
                        _mm256_and_si256(walking, weighted)
                    };
                    hits = _mm256_or_si256(hits, hit);
                    // The next crossing: the axis whose time is the least, if it is the least by
                    // more than the margin; else the lane is undecided.
                    let t = _mm256_min_ps(_mm256_min_ps(tx, ty), tz);
                    let t_up = _mm256_mul_ps(t, up);
                    let ax = mask_ps(_mm256_cmp_ps::<_CMP_LE_OQ>(tx, t_up));
                    let ay = mask_ps(_mm256_cmp_ps::<_CMP_LE_OQ>(ty, t_up));
                    let az = mask_ps(_mm256_cmp_ps::<_CMP_LE_OQ>(tz, t_up));
                    let single =
                        _mm256_cmpeq_epi32(_mm256_add_epi32(_mm256_add_epi32(ax, ay), az), all);
                    // Whether the crossing is still inside the range; undecided near it, unless
                    // the crossing leaves the grid too (the last voxel of that axis), where the
                    // lane stops either way (a beam that ends on the grid's face has its range
                    // there).
                    let inside = mask_ps(_mm256_cmp_ps::<_CMP_LT_OQ>(t, exit_lo));
                    let outside = mask_ps(_mm256_cmp_ps::<_CMP_GE_OQ>(t, exit_hi));
                    let l = pick(ax, ay, az, lx, ly, lz);
                    let edge = _mm256_cmpeq_epi32(l, zero);
                    let decided = _mm256_and_si256(
                        single,
                        _mm256_or_si256(_mm256_or_si256(inside, outside), edge),
                    );
                    let goes_on = _mm256_andnot_si256(hit, walking);
                    unsure = _mm256_or_si256(unsure, _mm256_andnot_si256(decided, goes_on));
                    let stays = _mm256_andnot_si256(edge, inside);
                    alive = _mm256_andnot_si256(unsure, _mm256_and_si256(alive, stays));
                    // An undecided step (not `single`) adds the OR of two axes' strides and counts
                    // a voxel off both: the lane's index is then no voxel of its line, and its
                    // counts no longer say where the grid ends.
                    in_grid = _mm256_and_si256(in_grid, _mm256_and_si256(stays, single));
                    vt = t;
                    // The masks are -1 where set: adding one counts a step down.
                    lx = _mm256_add_epi32(lx, ax);
                    ly = _mm256_add_epi32(ly, ay);
                    lz = _mm256_add_epi32(lz, az);
                    let ds = pick(ax, ay, az, sx, sy, sz);
                    vidx = _mm256_add_epi32(vidx, ds);
                    let crossed = |l0, l| _mm256_cvtepi32_ps(_mm256_sub_epi32(l0, l));
                    tx = _mm256_fmadd_ps(crossed(l0x, lx), dx, t0x);
                    ty = _mm256_fmadd_ps(crossed(l0y, ly), dy, t0y);
                    tz = _mm256_fmadd_ps(crossed(l0z, lz), dz, t0z);
                }};
            }
            'walk: {
                loop {
                    // Past the first step (`skip` cleared), once every walking lane is past
                    // `t_min_hit` (none walking: the second copy stops at once).
                    let walking = _mm256_andnot_si256(hits, alive);
                    let far = mask_ps(_mm256_cmp_ps::<_CMP_GE_OQ>(vt, t_min_hi));
                    if step > 0 && _mm256_testc_si256(far, walking) != 0 {
                        break;
                    }
                    step!(true, 'walk);
                }
                loop {
                    step!(false, 'walk);
                }
            }
            finish(packet, rays.len(), len, hits, unsure)
        }
    }

    /// Axis `a` of both halves' starts, narrowed to 8 lanes: the time of the next crossing, the
    /// time between crossings, the crossings left, the index's stride.
    #[target_feature(enable = "avx2,fma")]
    fn axis(s0: &Start, s1: &Start, a: usize) -> (__m256, __m256, __m256i, __m256i) {
        let t_next = narrow_pd(s0.t_next[a], s1.t_next[a]);
        // A flat axis (never crossed) keeps an infinite time: fma(n, 0, inf).
        let delta = narrow_pd(s0.t_delta[a], s1.t_delta[a]);
        let inf = _mm256_set1_ps(f32::INFINITY);
        let delta = _mm256_andnot_ps(_mm256_cmp_ps::<_CMP_EQ_OQ>(delta, inf), delta);
        let left = narrow_i(s0.left[a], s1.left[a]);
        let stride = narrow_i(s0.stride[a], s1.stride[a]);
        (t_next, delta, left, stride)
    }

    /// The starts of a packet's two halves of 4 lanes (each `f64` walk is 4 lanes wide), a half
    /// without rays inactive; `None` when no ray enters the grid.
    #[target_feature(enable = "avx2,fma")]
    fn halves(space: &OccupancySpace, rays: &[Ray]) -> Option<[Start; 2]> {
        let (lo, hi) = rays.split_at(rays.len().min(HALF));
        let s0 = start(space, lo);
        let s1 = if hi.is_empty() {
            None
        } else {
            start(space, hi)
        };
        if s0.is_none() && s1.is_none() {
            return None;
        }
        Some([
            s0.unwrap_or_else(|| inactive()),
            s1.unwrap_or_else(|| inactive()),
        ])
    }

    /// The single-precision walk's lanes into `packet`: each of the first `n` lanes' path
    /// length (`len`) and hit (the last voxel of its path where `hits` is set); returns the
    /// undecided lanes' bits (`unsure`).
    #[target_feature(enable = "avx2,fma")]
    fn finish(packet: &mut Packet, n: usize, len: __m256i, hits: __m256i, unsure: __m256i) -> u8 {
        let mut out_len = [0i32; LANES];
        // SAFETY: LANES (8) 32-bit lanes into an array of 8.
        unsafe { _mm256_storeu_si256(out_len.as_mut_ptr() as *mut _, len) };
        let hit_bits = _mm256_movemask_ps(_mm256_castsi256_ps(hits)) as u8;
        for l in 0..n {
            packet.lens[l] = out_len[l] as usize;
            // A hit is the last voxel of its lane's path (read back rather than kept in a
            // register a step: the loop has more live vectors than AVX2 has registers).
            if hit_bits & (1 << l) != 0
                && let Some(last) = packet.lens[l].checked_sub(1)
            {
                packet.hits[l] = Some(packet.paths[last * LANES + l]);
            }
        }
        _mm256_movemask_ps(_mm256_castsi256_ps(unsure)) as u8
    }
}
