//! Dynamic occlusion: which road users a placement sees, frame by frame.
//!
//! In each frame the frame's boxes are occluders beside the static map. A beam ends at the
//! nearest of its first static hit (or its range) and the boxes it meets; a beam that ends on a
//! box puts one point on that road user. A road user is **seen** in a frame when the beams of
//! all sensors together put at least `min_points` of its class on it (`[traffic] min_points`).
//! The elements are the (frame, road user) pairs.
//!
//! The static walk runs once per pose. Each beam's world direction is sorted into azimuth bins
//! by elevation; per frame, a box spans a small window of azimuths and elevations from the
//! sensor (bounded from its corners), and only the beams in that window are tested against it
//! (a slab test on the oriented box).

use super::{Class, Traffic};
use crate::grid::OccupancySpace;
use crate::raycast::packet::{self, LANES, Packet};
use crate::raycast::{self, Kernel, Ray, Traversal};
use crate::sensor::{Beams, Pose, rotate};

/// The road users of a scenario prepared for scoring: every (frame, road user) pair numbered in
/// frame order, with the points it needs to be seen.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// The traffic, boxes outside the space left out.
    pub traffic: Traffic,
    /// The first pair of each frame (and the pair count last).
    pub first_pair: Vec<usize>,
    /// The points each pair needs, by pair.
    pub min_points: Vec<u16>,
    /// Each pair's class.
    pub class: Vec<Class>,
}

impl Scene {
    /// Numbers the pairs of `traffic`; `min_points` by [`Class::index`].
    pub fn new(traffic: Traffic, min_points: &[u32; 6]) -> Scene {
        let mut first_pair = Vec::with_capacity(traffic.frames.len() + 1);
        let mut need = Vec::new();
        let mut class = Vec::new();
        for f in &traffic.frames {
            first_pair.push(need.len());
            for b in &f.boxes {
                need.push(min_points[b.class.index()].min(u32::from(u16::MAX)) as u16);
                class.push(b.class);
            }
        }
        first_pair.push(need.len());
        Scene {
            traffic,
            first_pair,
            min_points: need,
            class,
        }
    }

    /// The number of pairs.
    pub fn pairs(&self) -> usize {
        self.min_points.len()
    }

    /// The pairs seen with `points` per pair (summed over sensors).
    pub fn seen(&self, points: &[u16]) -> usize {
        points
            .iter()
            .zip(&self.min_points)
            .filter(|(p, m)| *p >= *m)
            .count()
    }
}

/// Reused buffers for [`points_on`]: no allocation per pose once warm.
#[derive(Debug, Clone, Default)]
pub struct SeenBuffers {
    dirs: Vec<[f64; 3]>,
    reach: Vec<f64>,
    hit: Vec<bool>,
    hit_voxel: Vec<u32>,
    reachable: Vec<u32>,
    bins: Vec<Vec<(f32, u32)>>,
    best: Vec<(f64, u32)>,
    touched: Vec<u32>,
    packet: Packet,
    rays: Vec<Ray>,
    path: Vec<u32>,
    counts: Vec<u32>,
}

/// Azimuth bins of the beam lookup: 0.5 degrees each.
const BINS: usize = 720;

fn bin_of(az: f64) -> usize {
    let u = (az + std::f64::consts::PI) / std::f64::consts::TAU;
    ((u * BINS as f64) as isize).clamp(0, BINS as isize - 1) as usize
}

/// How far each beam of one sensor at `pose` reaches before the static map stops it: the
/// distance in metres to where it enters its first weighted voxel, else its range.
fn static_reach(
    space: &OccupancySpace,
    traversal: Traversal,
    kernel: Kernel,
    beams: &Beams,
    pose: &Pose,
    bufs: &mut SeenBuffers,
) {
    let inv = 1.0 / space.voxel_m();
    let origin = space.grid_point([pose.x, pose.y, pose.z]);
    let r = pose.world_from_sensor();
    bufs.dirs.clear();
    bufs.dirs.extend(beams.dirs.iter().map(|d| rotate(&r, *d)));
    bufs.reach.clear();
    bufs.reach.resize(beams.dirs.len(), beams.range_m);
    bufs.hit.clear();
    bufs.hit.resize(beams.dirs.len(), false);
    bufs.hit_voxel.clear();
    bufs.hit_voxel.resize(beams.dirs.len(), u32::MAX);
    let ray = Ray {
        origin,
        dir: [0.0; 3],
        t_max: beams.range_m * inv,
        t_min_hit: beams.min_range_m * inv,
    };
    let simd = kernel.simd() && traversal == Traversal::Exact;
    if traversal == Traversal::Exact {
        for start in (0..bufs.dirs.len()).step_by(LANES) {
            let end = (start + LANES).min(bufs.dirs.len());
            bufs.rays.clear();
            bufs.rays
                .extend(bufs.dirs[start..end].iter().map(|d| Ray { dir: *d, ..ray }));
            packet::walk(space, &bufs.rays, false, simd, &mut bufs.packet);
            for l in 0..end - start {
                if let Some(v) = bufs.packet.hits[l] {
                    bufs.reach[start + l] = bufs.packet.hit_t[l] * space.voxel_m();
                    bufs.hit[start + l] = true;
                    bufs.hit_voxel[start + l] = v;
                }
            }
        }
    } else {
        for (i, d) in bufs.dirs.iter().enumerate() {
            let ray = Ray { dir: *d, ..ray };
            if let Some(hit) = raycast::walk(traversal, space, &ray, &mut bufs.path) {
                // Where the beam enters the hit voxel.
                let v = space.voxel(hit as usize);
                let mut t0 = 0.0f64;
                for a in 0..3 {
                    if d[a] != 0.0 {
                        let (lo, hi) = (v[a] as f64, v[a] as f64 + 1.0);
                        let (ta, tb) = ((lo - origin[a]) / d[a], (hi - origin[a]) / d[a]);
                        t0 = t0.max(ta.min(tb));
                    }
                }
                bufs.reach[i] = t0 * space.voxel_m();
                bufs.hit[i] = true;
                bufs.hit_voxel[i] = hit;
            }
        }
    }
}

/// Prepares `bufs` for one sensor at `pose`: each beam's world direction and static reach,
/// and the beams sorted into azimuth bins by elevation (for [`frame_hits`]).
pub fn prepare(
    space: &OccupancySpace,
    traversal: Traversal,
    kernel: Kernel,
    beams: &Beams,
    pose: &Pose,
    bufs: &mut SeenBuffers,
) {
    static_reach(space, traversal, kernel, beams, pose, bufs);
    let n = bufs.dirs.len();
    bufs.bins.resize(BINS, Vec::new());
    for b in &mut bufs.bins {
        b.clear();
    }
    for (i, d) in bufs.dirs.iter().enumerate() {
        let az = d[1].atan2(d[0]);
        let el = d[2].atan2(d[0].hypot(d[1]));
        bufs.bins[bin_of(az)].push((el as f32, i as u32));
    }
    for b in &mut bufs.bins {
        b.sort_unstable_by(|a, c| a.0.total_cmp(&c.0).then(a.1.cmp(&c.1)));
    }
    bufs.best.clear();
    bufs.best.resize(n, (f64::INFINITY, u32::MAX));
    bufs.touched.clear();
}

/// New buffers [`prepare`]d for one sensor at `pose`, walked by `kernel` (the caller's, as
/// [`Kernel::from_env`] resolves it: `ROADSIGHT_KERNEL=plain` reaches simulated scans and the
/// report's traffic view too).
pub fn prepared(
    space: &OccupancySpace,
    traversal: Traversal,
    kernel: Kernel,
    beams: &Beams,
    pose: &Pose,
) -> SeenBuffers {
    let mut bufs = SeenBuffers::default();
    prepare(space, traversal, kernel, beams, pose, &mut bufs);
    bufs
}

/// Where each beam of one sensor ends in one frame, after [`prepare`] for its pose.
pub struct BeamEnds<'a> {
    bufs: &'a SeenBuffers,
}

impl BeamEnds<'_> {
    /// The beam's end: its distance from the sensor in metres, and what stopped it (`Some(k)`:
    /// the frame's box `k`; `None`: the static map), or `None` when nothing did.
    pub fn end(&self, beam: usize) -> Option<(f64, Option<usize>)> {
        let (t, k) = self.bufs.best[beam];
        if k != u32::MAX {
            Some((t, Some(k as usize)))
        } else if self.bufs.hit[beam] {
            Some((self.bufs.reach[beam], None))
        } else {
            None
        }
    }

    /// The voxel a beam's static hit lies in (whether or not a box stopped it first).
    pub fn static_voxel(&self, beam: usize) -> Option<u32> {
        self.bufs.hit[beam].then(|| self.bufs.hit_voxel[beam])
    }

    /// Per box of the frame, the beams that enter it before the static map stops them: what
    /// it would receive without the other road users.
    pub fn reachable(&self) -> &[u32] {
        &self.bufs.reachable
    }

    /// The beams that ended on a box, each once, in no order.
    pub fn on_boxes(&self) -> &[u32] {
        &self.bufs.touched
    }
}

/// The beams of one frame's `boxes` that end on them (sensor at `pose`, `bufs` prepared by
/// [`prepare`]), handed to `then`; `bufs` is reset for the next frame afterwards.
pub fn frame_hits<R>(
    boxes: &[super::RoadBox],
    beams: &Beams,
    pose: &Pose,
    bufs: &mut SeenBuffers,
    then: impl FnOnce(BeamEnds<'_>) -> R,
) -> R {
    let o = [pose.x, pose.y, pose.z];
    let min_t = beams.min_range_m;
    bufs.touched.clear();
    bufs.reachable.clear();
    bufs.reachable.resize(boxes.len(), 0);
    for (bi, b) in boxes.iter().enumerate() {
        let corners = b.corners();
        let mut r_min = f64::INFINITY;
        let mut r_max = 0.0f64;
        let inside = b.contains([o[0], o[1], b.z]);
        // Horizontal distance from the sensor to the footprint: its nearest edge point.
        for k in 0..4 {
            let (p, q) = (corners[k], corners[(k + 1) % 4]);
            let (ex, ey) = (q[0] - p[0], q[1] - p[1]);
            let len2 = ex * ex + ey * ey;
            let s = if len2 > 0.0 {
                (((o[0] - p[0]) * ex + (o[1] - p[1]) * ey) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            r_min = r_min.min((p[0] + s * ex - o[0]).hypot(p[1] + s * ey - o[1]));
            r_max = r_max.max((p[0] - o[0]).hypot(p[1] - o[1]));
        }
        if inside {
            r_min = 0.0;
        }
        if r_min > beams.range_m {
            continue;
        }
        let (dz_bot, dz_top) = (b.z - o[2], b.z + b.height_m - o[2]);
        let el_hi = dz_top.atan2(if dz_top >= 0.0 { r_min } else { r_max });
        let el_lo = dz_bot.atan2(if dz_bot >= 0.0 { r_max } else { r_min });
        // The azimuths of the corners around the centre's: a convex footprint that does not
        // hold the sensor spans less than half a turn.
        let (lo_bin, hi_bin) = if inside || r_min < 1e-9 {
            (0, BINS - 1)
        } else {
            let ac = (b.y - o[1]).atan2(b.x - o[0]);
            let mut dmin = 0.0f64;
            let mut dmax = 0.0f64;
            for p in corners {
                let mut d = (p[1] - o[1]).atan2(p[0] - o[0]) - ac;
                d = (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                    - std::f64::consts::PI;
                dmin = dmin.min(d);
                dmax = dmax.max(d);
            }
            let a0 = ac + dmin;
            let a1 = ac + dmax;
            let w = |a: f64| {
                (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
            };
            let (b0, b1) = (bin_of(w(a0)), bin_of(w(a1)));
            (b0, b1)
        };
        let visit = |bin: usize, bufs: &mut SeenBuffers| {
            let list = &bufs.bins[bin];
            let start = list.partition_point(|e| f64::from(e.0) < el_lo - 1e-6);
            for &(el, i) in &list[start..] {
                if f64::from(el) > el_hi + 1e-6 {
                    break;
                }
                let i = i as usize;
                let Some(t) = b.ray_entry(o, bufs.dirs[i]) else {
                    continue;
                };
                if t < min_t || t >= bufs.reach[i] {
                    continue;
                }
                bufs.reachable[bi] += 1;
                if t >= bufs.best[i].0 {
                    continue;
                }
                if bufs.best[i].1 == u32::MAX {
                    bufs.touched.push(i as u32);
                }
                bufs.best[i] = (t, bi as u32);
            }
        };
        if lo_bin <= hi_bin {
            for bin in lo_bin..=hi_bin {
                visit(bin, bufs);
            }
        } else {
            // The window wraps around the turn.
            for bin in (lo_bin..BINS).chain(0..=hi_bin) {
                visit(bin, bufs);
            }
        }
    }
    let r = then(BeamEnds { bufs });
    for &i in &bufs.touched {
        bufs.best[i as usize] = (f64::INFINITY, u32::MAX);
    }
    bufs.touched.clear();
    r
}

/// Adds to `points` (one entry per pair of `scene`) the beams of one sensor at `pose` that end
/// on each road user, frame by frame; `touched` receives the pairs that got any point.
#[allow(clippy::too_many_arguments)]
pub fn points_on(
    space: &OccupancySpace,
    traversal: Traversal,
    kernel: Kernel,
    scene: &Scene,
    beams: &Beams,
    pose: &Pose,
    bufs: &mut SeenBuffers,
    points: &mut [u16],
    touched: &mut Vec<u32>,
) {
    prepare(space, traversal, kernel, beams, pose, bufs);
    let mut counts = std::mem::take(&mut bufs.counts);
    for (fi, frame) in scene.traffic.frames.iter().enumerate() {
        // Each beam that ended on a box is one point of that box.
        counts.clear();
        counts.resize(frame.boxes.len(), 0);
        frame_hits(&frame.boxes, beams, pose, bufs, |ends| {
            for &i in ends.on_boxes() {
                if let Some((_, Some(k))) = ends.end(i as usize) {
                    counts[k] += 1;
                }
            }
        });
        let first = scene.first_pair[fi];
        for (bi, &c) in counts.iter().enumerate() {
            if c > 0 {
                let p = first + bi;
                if points[p] == 0 {
                    touched.push(p as u32);
                }
                points[p] = points[p].saturating_add(c.min(u32::from(u16::MAX)) as u16);
            }
        }
    }
    bufs.counts = counts;
}
