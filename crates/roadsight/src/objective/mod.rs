//! What a placement is worth: the lidar occupancy LO of Kim et al. 2023 and the `surface` metric.
//!
//! - **LO** (Eq. 8) counts the distinct voxels traversed by beams from the sensor up to and
//!   including their first weighted voxel. A beam that leaves the space (or reaches its range)
//!   without meeting a weighted voxel counts nothing. **%LO** (Eq. 9) is LO over `W * D * H`.
//! - **surface** counts the distinct first-hit weighted voxels: what the map's objects receive.
//!
//! For several sensors the value is that of the union of their voxel sets, never a sum; each
//! sensor's *gain* is what it adds to all the others.

pub mod coverage;

use rayon::prelude::*;

use crate::grid::TileTops;
use crate::grid::{BitGrid, OccupancySpace};
pub use crate::raycast::Kernel;
use crate::raycast::fan::{self, FanBuffers};
use crate::raycast::horizon::Horizon;
use crate::raycast::packet::{self, LANES, Packet};
use crate::raycast::{self, Ray, Traversal};
pub use crate::sensor::Beams;
use crate::sensor::{Pose, rotate};
use crate::traffic::TrafficModel;
use crate::traffic::seen::{self, Scene, SeenBuffers};

/// Which voxels a beam contributes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[cfg_attr(feature = "cli", value(rename_all = "snake_case"))]
#[serde(rename_all = "snake_case")]
pub enum Metric {
    /// Every voxel traversed up to and including the first hit (the paper's LO).
    #[default]
    Lo,
    /// The first-hit voxel only.
    Surface,
    /// LO's voxels, each weighted by the entropy of its occupancy by road users (after Hu et
    /// al.'s S-MIG; [`crate::traffic::occupancy`]), in millibits.
    TrafficEntropy,
    /// The (frame, road user) pairs seen, road users hiding one another
    /// ([`crate::traffic::seen`]).
    RoadUsersSeen,
}

impl Metric {
    /// The name used in scenario files and JSON output.
    pub fn name(self) -> &'static str {
        match self {
            Metric::Lo => "lo",
            Metric::Surface => "surface",
            Metric::TrafficEntropy => "traffic_entropy",
            Metric::RoadUsersSeen => "road_users_seen",
        }
    }

    /// Whether the metric scores road users, so that the scenario needs `[traffic]`.
    pub fn needs_traffic(self) -> bool {
        matches!(self, Metric::TrafficEntropy | Metric::RoadUsersSeen)
    }

    /// The metric of the `lo` fields of results: the metric itself for `lo` and `surface`, LO
    /// for the traffic metrics (whose own values are reported beside).
    pub fn static_part(self) -> Metric {
        if self == Metric::Surface {
            Metric::Surface
        } else {
            Metric::Lo
        }
    }

    /// Whether the beams' traversed voxels (LO's set) are walked, rather than their hits only.
    pub fn walks_paths(self) -> bool {
        self != Metric::Surface
    }
}

/// Reused buffers for walking beams: no allocation per beam.
#[derive(Debug, Clone, Default)]
pub struct WalkBuffers {
    path: Vec<u32>,
    packet: Packet,
    rays: Vec<Ray>,
    fan: FanBuffers,
    horizon: Horizon,
}

/// The packet walk stops beams where they can meet no weighted voxel any more (the
/// [`Horizon`] table) when the sensor has at least this many beams per tile of the space: the
/// table's cost grows with the tiles, its gain with the beams.
const HORIZON_BEAMS_PER_TILE: usize = 4;

/// Reused per-thread buffers for scoring poses: no allocation per beam or per pose.
#[derive(Debug, Clone)]
pub struct Scratch {
    bufs: WalkBuffers,
    set: BitGrid,
    seen: SeenBuffers,
    points: Vec<u16>,
    touched: Vec<u32>,
}

impl Scratch {
    /// Buffers for `space`.
    pub fn new(space: &OccupancySpace) -> Scratch {
        Scratch {
            bufs: WalkBuffers::default(),
            set: BitGrid::new(space.voxel_count()),
            seen: SeenBuffers::default(),
            points: Vec::new(),
            touched: Vec::new(),
        }
    }
}

/// Scores sensor poses in one occupancy space with one traversal and one metric.
#[derive(Debug, Clone, Copy)]
pub struct Evaluator<'a> {
    /// The occupancy space.
    pub space: &'a OccupancySpace,
    /// How beams are walked.
    pub traversal: Traversal,
    /// What they contribute.
    pub metric: Metric,
    /// Which implementation walks the beams.
    pub kernel: Kernel,
    /// The road users, for the traffic metrics (without them those count as LO).
    pub traffic: Option<&'a TrafficModel>,
}

/// What the fixed sensors of a sequential placement already give: their voxel set and, for
/// `road_users_seen`, their points on each (frame, road user) pair; `value` is their score.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Fixed {
    /// The union of their voxel sets.
    pub voxels: BitGrid,
    /// Their beams on each pair (`road_users_seen` only; empty otherwise).
    pub points: Vec<u16>,
    /// Their value under the evaluator's metric.
    pub value: usize,
}

/// The result of scoring a set of sensors together.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Evaluation {
    /// The value of all sensors together (the size of the union of their voxel sets).
    pub total: usize,
    /// Each sensor's value alone.
    pub alone: Vec<usize>,
    /// What each sensor adds to all the others: `total - value(all others)`.
    pub gain: Vec<usize>,
}

/// The score of one candidate pose beside fixed sensors.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PoseScore {
    /// The candidate's value alone.
    pub alone: usize,
    /// The value of the candidate together with the fixed sensors.
    pub total: usize,
    /// What the candidate adds: `total - value(fixed sensors)`.
    pub gain: usize,
}

impl<'a> Evaluator<'a> {
    /// An evaluator over `space`.
    pub fn new(space: &'a OccupancySpace, traversal: Traversal, metric: Metric) -> Evaluator<'a> {
        Evaluator {
            space,
            traversal,
            metric,
            kernel: Kernel::from_env(),
            traffic: None,
        }
    }

    /// The same evaluator scoring against `traffic` (for the traffic metrics).
    pub fn with_traffic(self, traffic: Option<&'a TrafficModel>) -> Evaluator<'a> {
        Evaluator { traffic, ..self }
    }

    /// The value of a voxel set under the metric: its size, or its entropy weight.
    pub fn value(&self, set: &BitGrid) -> usize {
        match (self.metric, self.traffic) {
            (Metric::TrafficEntropy, Some(t)) => t.weights.sum_over(set),
            _ => set.count_ones(),
        }
    }

    fn value_union(&self, a: &BitGrid, b: &BitGrid) -> usize {
        match (self.metric, self.traffic) {
            (Metric::TrafficEntropy, Some(t)) => t.weights.sum_over_union(a, b),
            _ => a.count_union(b),
        }
    }

    /// The road users when the metric is `road_users_seen` and they are known.
    fn seen_scene(&self) -> Option<&'a Scene> {
        match (self.metric, self.traffic) {
            (Metric::RoadUsersSeen, Some(t)) => Some(&t.scene),
            _ => None,
        }
    }

    /// Adds one sensor's beams on each (frame, road user) pair to `points` (one per pair of
    /// the traffic), `touched` receiving the pairs that had none; nothing without traffic.
    pub fn points_into(
        &self,
        beams: &Beams,
        pose: &Pose,
        bufs: &mut SeenBuffers,
        points: &mut Vec<u16>,
        touched: &mut Vec<u32>,
    ) {
        let Some(t) = self.traffic else { return };
        points.resize(t.scene.pairs(), 0);
        seen::points_on(
            self.space,
            self.traversal,
            self.kernel,
            &t.scene,
            beams,
            pose,
            bufs,
            points,
            touched,
        );
    }

    /// [`Evaluator::points_into`] into `scratch`'s buffers.
    fn points_scratch(&self, beams: &Beams, pose: &Pose, scratch: &mut Scratch) {
        let Scratch {
            seen,
            points,
            touched,
            ..
        } = scratch;
        self.points_into(beams, pose, seen, points, touched);
    }

    /// Each sensor's beams on each pair (`road_users_seen`), in parallel.
    pub fn points_of(&self, sensors: &[(&Beams, Pose)]) -> Vec<Vec<u16>> {
        sensors
            .par_iter()
            .map(|(b, p)| {
                let mut points = Vec::new();
                self.points_into(
                    b,
                    p,
                    &mut SeenBuffers::default(),
                    &mut points,
                    &mut Vec::new(),
                );
                points
            })
            .collect()
    }

    /// The same evaluator with another kernel.
    pub fn with_kernel(self, kernel: Kernel) -> Evaluator<'a> {
        Evaluator { kernel, ..self }
    }

    /// The name of the kernel that walks the beams.
    pub fn kernel_name(&self) -> &'static str {
        self.kernel.resolved(self.traversal)
    }

    /// Adds the voxels one sensor at `pose` contributes to `out` (which is not cleared, so
    /// calling this for several sensors builds their union).
    pub fn cover_into(
        &self,
        beams: &Beams,
        pose: &Pose,
        bufs: &mut WalkBuffers,
        out: &mut BitGrid,
    ) {
        let inv = 1.0 / self.space.voxel_m();
        let origin = self.space.grid_point([pose.x, pose.y, pose.z]);
        let r = pose.world_from_sensor();
        let mut ray = Ray {
            origin,
            dir: [0.0; 3],
            t_max: beams.range_m * inv,
            t_min_hit: beams.min_range_m * inv,
        };
        let kernel = self.kernel_name();
        if self.kernel != Kernel::Plain
            && self.traversal == Traversal::Exact
            && pose.roll_deg == 0.0
            && pose.pitch_deg == 0.0
            && fan::applies(self.space, origin)
            && let Some(f) = &beams.fan
        {
            let record = self.metric.walks_paths();
            fan::cover(
                self.kernel.simd(),
                self.space,
                f,
                origin,
                pose.yaw_deg.to_radians(),
                ray.t_max,
                ray.t_min_hit,
                record,
                &mut bufs.fan,
                out,
            );
            return;
        }
        if kernel == "avx512" || kernel == "avx2" {
            let record = self.metric.walks_paths();
            // Beams that can meet no weighted voxel any more stop there (horizon.rs): worth its
            // table when the beams far outnumber the tiles it is built from.
            let [tx, ty] = TileTops::dims_of(self.space);
            let clip = beams.dirs.len() >= HORIZON_BEAMS_PER_TILE * tx * ty;
            if clip {
                bufs.horizon.build(self.space.tile_tops(), origin);
            }
            let mut dirs = beams.dirs.iter();
            loop {
                bufs.rays.clear();
                for d in dirs.by_ref() {
                    let dir = rotate(&r, *d);
                    let t_max = if clip {
                        match bufs.horizon.limit(dir, ray.t_max) {
                            Some(t) => t,
                            None => continue,
                        }
                    } else {
                        ray.t_max
                    };
                    bufs.rays.push(Ray { dir, t_max, ..ray });
                    if bufs.rays.len() == LANES {
                        break;
                    }
                }
                if bufs.rays.is_empty() {
                    return;
                }
                packet::walk(self.space, &bufs.rays, record, true, &mut bufs.packet);
                if record {
                    bufs.packet.mark_hit_paths(out);
                } else {
                    for hit in bufs.packet.hits.iter().flatten() {
                        out.set(*hit as usize);
                    }
                }
            }
        }
        let path = &mut bufs.path;
        for d in &beams.dirs {
            ray.dir = rotate(&r, *d);
            if let Some(hit) = raycast::walk(self.traversal, self.space, &ray, path) {
                self.mark(path.iter().copied(), hit, out);
            }
        }
    }

    /// Marks what a beam that hit contributes: its path (LO) or its hit (surface).
    #[inline]
    fn mark(&self, path: impl IntoIterator<Item = u32>, hit: u32, out: &mut BitGrid) {
        if self.metric.walks_paths() {
            for i in path {
                out.set(i as usize);
            }
        } else {
            out.set(hit as usize);
        }
    }

    /// The voxel set of one sensor at `pose`.
    pub fn cover(&self, beams: &Beams, pose: &Pose) -> BitGrid {
        let mut out = BitGrid::new(self.space.voxel_count());
        self.cover_into(beams, pose, &mut WalkBuffers::default(), &mut out);
        out
    }

    /// Scores sensors together: the value of the union, each one's value alone and its gain.
    /// The sensors are walked in parallel; the result does not depend on the thread count.
    pub fn evaluate(&self, sensors: &[(&Beams, Pose)]) -> Evaluation {
        if let Some(scene) = self.seen_scene() {
            let each = self.points_of(sensors);
            let sum = |skip: Option<usize>| -> Vec<u16> {
                let mut out = vec![0u16; scene.pairs()];
                for (j, p) in each.iter().enumerate() {
                    if Some(j) != skip {
                        for (o, v) in out.iter_mut().zip(p) {
                            *o = o.saturating_add(*v);
                        }
                    }
                }
                out
            };
            let total = scene.seen(&sum(None));
            let alone = each.iter().map(|p| scene.seen(p)).collect();
            let gain = (0..each.len())
                .map(|i| total - scene.seen(&sum(Some(i))))
                .collect();
            return Evaluation { total, alone, gain };
        }
        let sets: Vec<BitGrid> = sensors.par_iter().map(|(b, p)| self.cover(b, p)).collect();
        let mut union = BitGrid::new(self.space.voxel_count());
        for s in &sets {
            union.union_with(s);
        }
        let total = self.value(&union);
        let alone = sets.iter().map(|s| self.value(s)).collect();
        let gain = (0..sets.len())
            .into_par_iter()
            .map(|i| {
                let mut others = BitGrid::new(self.space.voxel_count());
                for (j, s) in sets.iter().enumerate() {
                    if j != i {
                        others.union_with(s);
                    }
                }
                total - self.value(&others)
            })
            .collect();
        Evaluation { total, alone, gain }
    }

    /// What `sensors` give together: the fixed part of a sequential placement.
    pub fn union_of(&self, sensors: &[(&Beams, Pose)]) -> Fixed {
        let mut voxels = BitGrid::new(self.space.voxel_count());
        let mut bufs = WalkBuffers::default();
        let mut points = Vec::new();
        let mut seen = SeenBuffers::default();
        let mut touched = Vec::new();
        for (b, p) in sensors {
            self.cover_into(b, p, &mut bufs, &mut voxels);
            if self.seen_scene().is_some() {
                self.points_into(b, p, &mut seen, &mut points, &mut touched);
            }
        }
        let value = match self.seen_scene() {
            Some(scene) => {
                points.resize(scene.pairs(), 0);
                scene.seen(&points)
            }
            None => self.value(&voxels),
        };
        Fixed {
            voxels,
            points,
            value,
        }
    }

    /// The candidate's own points (in `scratch.points`, the touched pairs listed) scored beside
    /// the fixed sensors' points: (alone, total).
    fn seen_with(&self, scene: &Scene, fixed: &Fixed, scratch: &mut Scratch) -> (usize, usize) {
        let mut alone = 0;
        let mut added = 0;
        for &p in &scratch.touched {
            let p = p as usize;
            let need = scene.min_points[p];
            let own = scratch.points[p];
            let before = fixed.points.get(p).copied().unwrap_or(0);
            if own >= need {
                alone += 1;
            }
            if before < need && before.saturating_add(own) >= need {
                added += 1;
            }
            scratch.points[p] = 0;
        }
        scratch.touched.clear();
        (alone, fixed.value + added)
    }

    /// Scores one candidate pose beside the fixed sensors `fixed`.
    pub fn score_with(
        &self,
        fixed: &Fixed,
        beams: &Beams,
        pose: &Pose,
        scratch: &mut Scratch,
    ) -> PoseScore {
        if let Some(scene) = self.seen_scene() {
            self.points_scratch(beams, pose, scratch);
            let (alone, total) = self.seen_with(scene, fixed, scratch);
            return PoseScore {
                alone,
                total,
                gain: total - fixed.value,
            };
        }
        scratch.set.clear();
        self.cover_into(beams, pose, &mut scratch.bufs, &mut scratch.set);
        let alone = self.value(&scratch.set);
        let total = self.value_union(&scratch.set, &fixed.voxels);
        PoseScore {
            alone,
            total,
            gain: total - fixed.value,
        }
    }

    /// The value of several sensors together beside the fixed sensors `fixed`.
    pub fn score_set_with(
        &self,
        fixed: &Fixed,
        sensors: &[(&Beams, Pose)],
        scratch: &mut Scratch,
    ) -> usize {
        if let Some(scene) = self.seen_scene() {
            for (b, p) in sensors {
                self.points_scratch(b, p, scratch);
            }
            return self.seen_with(scene, fixed, scratch).1;
        }
        scratch.set.clear();
        for (b, p) in sensors {
            self.cover_into(b, p, &mut scratch.bufs, &mut scratch.set);
        }
        self.value_union(&scratch.set, &fixed.voxels)
    }

    /// What one candidate adds beyond `fixed`, as items for the placement methods' coverage
    /// sets: for `lo` and `surface` its voxels outside the fixed union; for `traffic_entropy`
    /// those of them with an entropy weight ([`Evaluator::item_weight`]); for
    /// `road_users_seen` the (frame, road user) pairs it brings to `min_points` together with the
    /// fixed sensors (so a pair two new sensors see only together counts for neither: the
    /// methods' values and bounds are of that model, and the chosen placement is then scored
    /// with the full rule, which can only be higher).
    pub fn items(
        &self,
        fixed: &Fixed,
        beams: &Beams,
        pose: &Pose,
        scratch: &mut Scratch,
    ) -> roaring::RoaringBitmap {
        if let Some(scene) = self.seen_scene() {
            self.points_scratch(beams, pose, scratch);
            let Scratch {
                points, touched, ..
            } = scratch;
            let mut out = roaring::RoaringBitmap::new();
            touched.sort_unstable();
            for &p in touched.iter() {
                let i = p as usize;
                let before = fixed.points.get(i).copied().unwrap_or(0);
                let need = scene.min_points[i];
                if before < need && before.saturating_add(points[i]) >= need {
                    out.insert(p);
                }
                points[i] = 0;
            }
            touched.clear();
            return out;
        }
        scratch.set.clear();
        self.cover_into(beams, pose, &mut scratch.bufs, &mut scratch.set);
        let mut out = crate::grid::roaring_of(&scratch.set, Some(&fixed.voxels));
        if let (Metric::TrafficEntropy, Some(t)) = (self.metric, self.traffic) {
            let weighted: roaring::RoaringBitmap = t.weights.voxels.iter().copied().collect();
            out &= weighted;
        }
        out
    }

    /// The weight of one item of [`Evaluator::items`]: a voxel's entropy in millibits for
    /// `traffic_entropy`, else 1.
    pub fn item_weight(&self, item: u32) -> u64 {
        match (self.metric, self.traffic) {
            (Metric::TrafficEntropy, Some(t)) => t
                .weights
                .voxels
                .binary_search(&item)
                .map_or(0, |k| u64::from(t.weights.weights[k])),
            _ => 1,
        }
    }

    /// Scores every candidate pose on its own beside the fixed sensors' union `fixed`, in
    /// parallel (one [`Scratch`] per worker). Results are in the order of `poses` and do not
    /// depend on the thread count.
    pub fn score_all(&self, fixed: &Fixed, beams: &Beams, poses: &[Pose]) -> Vec<PoseScore> {
        poses
            .par_iter()
            .map_init(
                || Scratch::new(self.space),
                |scratch, pose| self.score_with(fixed, beams, pose, scratch),
            )
            .collect()
    }
}
