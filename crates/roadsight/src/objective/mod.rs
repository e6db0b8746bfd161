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

use crate::grid::{BitGrid, OccupancySpace};
use crate::raycast::fan::{self, Fan, FanBuffers};
use crate::raycast::horizon::{Horizon, TileTops};
use crate::raycast::packet::{self, LANES, Packet};
use crate::raycast::{self, Ray, Traversal};
use crate::sensor::{Pose, SensorKind, SensorModel, rotate};

/// Which voxels a beam contributes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Metric {
    /// Every voxel traversed up to and including the first hit (the paper's LO).
    #[default]
    Lo,
    /// The first-hit voxel only.
    Surface,
}

impl Metric {
    /// The name used in scenario files and JSON output.
    pub fn name(self) -> &'static str {
        match self {
            Metric::Lo => "lo",
            Metric::Surface => "surface",
        }
    }
}

/// A sensor model prepared for walking: its unit beam directions in the sensor frame and its
/// ranges.
#[derive(Debug, Clone)]
pub struct Beams {
    /// The model's name.
    pub name: String,
    /// Unit directions in the sensor frame, channel-major.
    pub dirs: Vec<[f64; 3]>,
    /// Maximum range in metres.
    pub range_m: f64,
    /// Minimum range in metres.
    pub min_range_m: f64,
    /// The channels and azimuths of a spinning lidar, for the fan walk.
    pub fan: Option<Fan>,
}

impl Beams {
    /// Prepares `model`'s beams.
    pub fn new(model: &SensorModel) -> Beams {
        let fan = match (&model.kind, model.azimuths_deg()) {
            (SensorKind::SpinningLidar { elevations_deg, .. }, Some(az)) => Some(Fan {
                elevations_rad: elevations_deg.iter().map(|e| e.to_radians()).collect(),
                azimuths_rad: az.iter().map(|a| a.to_radians()).collect(),
            }),
            _ => None,
        };
        Beams {
            name: model.name.clone(),
            dirs: model.beam_directions(),
            range_m: model.range_m,
            min_range_m: model.min_range_m,
            fan,
        }
    }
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
    /// The plain voxel-by-voxel walks of [`raycast::exact`] and [`raycast::bresenham`], one
    /// beam at a time (the scalar fallback and the oracle).
    Plain,
}

impl Kernel {
    /// The kernel the environment asks for: `ROADSIGHT_KERNEL=plain` forces the plain scalar
    /// walk (CI runs the tests so too); anything else, or nothing, is [`Kernel::Auto`].
    pub fn from_env() -> Kernel {
        match std::env::var("ROADSIGHT_KERNEL").as_deref() {
            Ok("plain") => Kernel::Plain,
            _ => Kernel::Auto,
        }
    }

    /// What actually runs `traversal` on this CPU: `plain`; `avx512` (the fan walk for level
    /// spinning lidars, 8-beam AVX-512 packets for the rest); `avx2` (the fan walk's layer
    /// walk for level spinning lidars, packets of two 4-beam AVX2 halves for the rest); or
    /// `portable` (the layer walk for level spinning lidars, the plain walk for the rest).
    pub fn resolved(self, traversal: Traversal) -> &'static str {
        match (self, traversal) {
            (_, Traversal::Bresenham) | (Kernel::Plain, _) => "plain",
            _ => match packet::Isa::best() {
                packet::Isa::Avx512 => "avx512",
                packet::Isa::Avx2 => "avx2",
                packet::Isa::Scalar => "portable",
            },
        }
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
}

impl Scratch {
    /// Buffers for `space`.
    pub fn new(space: &OccupancySpace) -> Scratch {
        Scratch {
            bufs: WalkBuffers::default(),
            set: BitGrid::new(space.voxel_count()),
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
        }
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
        let min = self.space.spec().min;
        let origin = [
            (pose.x - min[0]) * inv,
            (pose.y - min[1]) * inv,
            (pose.z - min[2]) * inv,
        ];
        let r = pose.world_from_sensor();
        let mut ray = Ray {
            origin,
            dir: [0.0; 3],
            t_max: beams.range_m * inv,
            t_min_hit: beams.min_range_m * inv,
        };
        let kernel = self.kernel_name();
        if self.kernel == Kernel::Auto
            && self.traversal == Traversal::Exact
            && pose.roll_deg == 0.0
            && pose.pitch_deg == 0.0
            && fan::applies(self.space, origin)
            && let Some(f) = &beams.fan
        {
            let record = self.metric == Metric::Lo;
            fan::cover(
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
            let record = self.metric == Metric::Lo;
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
        match self.metric {
            Metric::Lo => {
                for i in path {
                    out.set(i as usize);
                }
            }
            Metric::Surface => out.set(hit as usize),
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
        let sets: Vec<BitGrid> = sensors.par_iter().map(|(b, p)| self.cover(b, p)).collect();
        let mut union = BitGrid::new(self.space.voxel_count());
        for s in &sets {
            union.union_with(s);
        }
        let total = union.count_ones();
        let alone = sets.iter().map(BitGrid::count_ones).collect();
        let gain = (0..sets.len())
            .into_par_iter()
            .map(|i| {
                let mut others = BitGrid::new(self.space.voxel_count());
                for (j, s) in sets.iter().enumerate() {
                    if j != i {
                        others.union_with(s);
                    }
                }
                total - others.count_ones()
            })
            .collect();
        Evaluation { total, alone, gain }
    }

    /// The union of the voxel sets of `sensors`: the fixed part of a sequential placement.
    pub fn union_of(&self, sensors: &[(&Beams, Pose)]) -> BitGrid {
        let mut union = BitGrid::new(self.space.voxel_count());
        let mut bufs = WalkBuffers::default();
        for (b, p) in sensors {
            self.cover_into(b, p, &mut bufs, &mut union);
        }
        union
    }

    /// Scores one candidate pose beside the fixed sensors whose union is `fixed`.
    pub fn score_with(
        &self,
        fixed: &BitGrid,
        beams: &Beams,
        pose: &Pose,
        scratch: &mut Scratch,
    ) -> PoseScore {
        scratch.set.clear();
        self.cover_into(beams, pose, &mut scratch.bufs, &mut scratch.set);
        let alone = scratch.set.count_ones();
        let total = scratch.set.count_union(fixed);
        PoseScore {
            alone,
            total,
            gain: total - fixed.count_ones(),
        }
    }

    /// The value of several sensors together beside the fixed sensors' union `fixed`.
    pub fn score_set_with(
        &self,
        fixed: &BitGrid,
        sensors: &[(&Beams, Pose)],
        scratch: &mut Scratch,
    ) -> usize {
        scratch.set.clear();
        for (b, p) in sensors {
            self.cover_into(b, p, &mut scratch.bufs, &mut scratch.set);
        }
        scratch.set.count_union(fixed)
    }

    /// Scores every candidate pose on its own beside the fixed sensors' union `fixed`, in
    /// parallel (one [`Scratch`] per worker). Results are in the order of `poses` and do not
    /// depend on the thread count.
    pub fn score_all(&self, fixed: &BitGrid, beams: &Beams, poses: &[Pose]) -> Vec<PoseScore> {
        poses
            .par_iter()
            .map_init(
                || Scratch::new(self.space),
                |scratch, pose| self.score_with(fixed, beams, pose, scratch),
            )
            .collect()
    }
}
