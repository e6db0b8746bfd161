//! `roadsight simulate`: the scans a placement's lidars would deliver, frame by frame, with the
//! road users of `[traffic]` in them, written for detection pipelines.
//!
//! Each beam of each fixed sensor gives one point where it ends: on the static map (where it
//! enters its first weighted voxel: static points lie on the voxel faces the beam meets, so
//! they are quantised to the map's voxels) or on the first road user's box it enters before
//! that. The point lies at that distance along the beam, in the sensor frame (x forward, y
//! left, z up), and is labelled 0 (static) or the road user's id. Frames are streamed: each is
//! written, atomically, before the next is scanned.
//!
//! Layouts (`DIR/<sensor>/`, `<sensor>` the sensor's frame name as in the ROS 2 transforms,
//! files numbered by the frame, six digits):
//! - `kitti`: `velodyne/NNNNNN.bin` (float32 x, y, z, intensity; intensity 0),
//!   `labels/NNNNNN.label` (uint32 per point: the road user's id, 0 static),
//!   `label_2/NNNNNN.txt` (one line per road user the sensor puts a point on, below) and
//!   `calib/NNNNNN.txt` (identity: there is no camera);
//! - `pcd`: `NNNNNN.pcd`, binary, fields `x y z intensity label` (label uint32);
//! - `opencood` (OPV2V, V2XSet): `DIR/-1/`, `DIR/-2/`, ... (OpenCOOD's roadside units are
//!   numbered below 0), `NNNNNN.pcd` (fields `x y z rgb label`: OpenCOOD reads the intensity
//!   from the colours) and `NNNNNN.yaml` ([`opencood_yaml`]).
//!
//! `label_2` lines keep KITTI's 15 fields in a camera-free lidar convention: `type` (Car,
//! Truck, Bus, Cyclist, Motorcyclist, Pedestrian), truncation 0, occlusion (0: at least 80 %
//! of the beams that would reach the box without other road users do, 1: at least 40 %, 2:
//! fewer), alpha -10 and a 2D box of 0 (no image), dimensions `h w l` in metres, the location of
//! the box's bottom centre in the sensor frame (x forward, y left, z up, metres), and
//! `rotation_y` the box's heading in the sensor frame (radians, counter-clockwise about z from
//! x); then a 16th field, the points on the box (which OpenPCDet's KITTI reader takes as a
//! score and ignores for ground truth). The points equal `road_users_seen`'s count for that
//! box, frame and sensor.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use rayon::prelude::*;
use serde::Serialize;

use super::outputs::Outcome;
use super::text::thousands;
use super::{Ctx, Output, Stage};
use crate::objective::Beams;
use crate::scenario::Scenario;
use crate::sensor::Pose;
use crate::traffic::seen::{self, SeenBuffers};
use crate::traffic::{Class, Frame, RoadBox};
use crate::{Error, Result};

/// The files `simulate` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// KITTI's `velodyne/*.bin`, `label_2/*.txt`, `calib/*.txt`, and `labels/*.label`.
    Kitti,
    /// One binary PCD a frame and sensor, with a `label` field.
    Pcd,
    /// OpenCOOD / OPV2V: a folder per sensor (`-1`, `-2`, ...: roadside units), `NNNNNN.pcd` and
    /// `NNNNNN.yaml` (`lidar_pose`, `vehicles`).
    Opencood,
}

impl Layout {
    /// Its name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Layout::Kitti => "kitti",
            Layout::Pcd => "pcd",
            Layout::Opencood => "opencood",
        }
    }
}

/// What `simulate` scans.
#[derive(Debug, Clone)]
pub struct SimulateOpts {
    /// The frames, by number: from the first to before the second (Python's and Rust's
    /// ranges); `None`: all.
    pub frames: Option<(u64, u64)>,
    /// Every n-th of those frames.
    pub every: usize,
    /// The layout.
    pub layout: Layout,
    /// Range noise and dropout from each sensor model's `range_noise_m` and `dropout`, drawn
    /// with this seed (`None`: off).
    pub noise_seed: Option<u64>,
    /// Static returns at the map's own points: in the voxel a beam hits, the map point nearest
    /// to the beam (where the voxel holds points), instead of where the beam enters the voxel.
    pub map_points: bool,
    /// Continue the simulation whose `manifest.json` is in the output folder: the frames it
    /// lists are kept, the others written.
    pub resume: bool,
}

impl SimulateOpts {
    /// The command line that continues a simulation of `scenario` into `out` with these options.
    fn resume_command(&self, scenario: &Path, out: &Path) -> String {
        let mut c = format!(
            "roadsight simulate {} --out {} --format {}",
            scenario.display(),
            out.display(),
            self.layout.name()
        );
        if let Some((a, b)) = self.frames {
            c += &format!(" --frames {a}..{b}");
        }
        if self.every != 1 {
            c += &format!(" --every {}", self.every);
        }
        if let Some(seed) = self.noise_seed {
            c += &format!(" --noise --seed {seed}");
        }
        if self.map_points {
            c += " --map-points";
        }
        c + " --resume"
    }
}

/// The map's points by voxel, for [`SimulateOpts::map_points`].
pub struct MapPoints {
    /// (voxel index, point in site metres), sorted by voxel.
    by_voxel: Vec<(u32, [f64; 3])>,
}

impl MapPoints {
    /// Sorts `points` by their voxel of `space` (points outside it are left out).
    pub fn new(space: &crate::grid::OccupancySpace, points: &[[f64; 3]]) -> MapPoints {
        let mut by_voxel: Vec<(u32, [f64; 3])> = points
            .iter()
            .filter_map(|p| space.voxel_of(*p).map(|v| (space.index(v) as u32, *p)))
            .collect();
        by_voxel.sort_unstable_by(|a, b| {
            a.0.cmp(&b.0)
                .then(a.1[0].total_cmp(&b.1[0]))
                .then(a.1[1].total_cmp(&b.1[1]))
                .then(a.1[2].total_cmp(&b.1[2]))
        });
        MapPoints { by_voxel }
    }

    /// The points in voxel `v`.
    pub fn in_voxel(&self, v: u32) -> &[(u32, [f64; 3])] {
        let a = self.by_voxel.partition_point(|e| e.0 < v);
        let b = self.by_voxel.partition_point(|e| e.0 <= v);
        &self.by_voxel[a..b]
    }
}

/// Range noise and dropout for one sensor's scan of one frame.
pub struct Noise {
    /// The range noise's standard deviation, metres.
    pub sigma_m: f64,
    /// The chance a return is lost.
    pub dropout: f64,
    /// The generator, seeded for this sensor and frame alone.
    pub rng: Pcg64,
}

impl Noise {
    /// The noise of sensor `k` of `model` in frame `frame` with `seed`: the same draws whatever
    /// the thread count, since every (sensor, frame) has a generator of its own.
    pub fn new(model: &crate::sensor::SensorModel, seed: u64, frame: u64, k: usize) -> Noise {
        let mix = seed
            .wrapping_mul(0x9E37_79B9_7F4A_7C15)
            .wrapping_add(frame.wrapping_mul(0xBF58_476D_1CE4_E5B9))
            .wrapping_add((k as u64).wrapping_mul(0x94D0_49BB_1331_11EB));
        Noise {
            sigma_m: model.range_noise_m,
            dropout: model.dropout,
            rng: Pcg64::seed_from_u64(mix),
        }
    }
}

/// One sensor in the manifest.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize, schemars::JsonSchema)]
pub struct SimSensor {
    /// Its label.
    pub label: String,
    /// Its folder below the output.
    pub folder: String,
    /// Its model.
    pub model: String,
    /// Its pose, site frame.
    pub pose: Pose,
    /// Points written over all frames.
    pub points: usize,
    /// Label lines (road users with points) over all frames.
    pub boxes: usize,
}

/// `manifest.json`: what `simulate` wrote.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize, schemars::JsonSchema)]
pub struct SimulateRun {
    /// Whether every frame asked for is written (false while it runs, or after an interrupt:
    /// `--resume` continues it).
    pub complete: bool,
    /// The layout's name.
    pub layout: String,
    /// The seed of `--noise`, when it was on.
    pub noise_seed: Option<u64>,
    /// Whether `--map-points` was on.
    pub map_points: bool,
    /// The frames written, by number.
    pub frames: Vec<u64>,
    /// The sensors.
    pub sensors: Vec<SimSensor>,
    /// Points over all frames and sensors.
    pub points: usize,
    /// Road users over all frames (each once, whether a sensor saw it or not).
    pub road_users: usize,
    /// Wall time, seconds.
    pub elapsed_s: f64,
}

/// One sensor's scan of one frame.
#[derive(Debug, Default)]
pub struct Scan {
    /// Points in the sensor frame.
    pub xyz: Vec<[f32; 3]>,
    /// Each point's label: 0 static, else the road user's id.
    pub label: Vec<u32>,
    /// Per box of the frame: the points on it, and the beams that would reach it without the
    /// other road users.
    pub per_box: Vec<(u32, u32)>,
}

/// Scans `boxes` (one frame) with a sensor at `pose` prepared in `bufs` by
/// [`seen::prepare`], into `scan`; with `noise`, each return is lost with its chance and its
/// range moved by a normal deviate (a lost return on a box is not counted on it).
pub fn scan_frame(
    boxes: &[RoadBox],
    beams: &Beams,
    pose: &Pose,
    bufs: &mut SeenBuffers,
    scan: &mut Scan,
    mut noise: Option<&mut Noise>,
    map: Option<&MapPoints>,
) {
    let r = pose.world_from_sensor();
    scan.xyz.clear();
    scan.label.clear();
    scan.per_box.clear();
    scan.per_box.resize(boxes.len(), (0, 0));
    seen::frame_hits(boxes, beams, pose, bufs, |ends| {
        for (i, d) in beams.dirs.iter().enumerate() {
            let Some((mut t, on)) = ends.end(i) else {
                continue;
            };
            let t0 = t;
            if let Some(n) = noise.as_deref_mut() {
                if n.dropout > 0.0 && n.rng.random::<f64>() < n.dropout {
                    continue;
                }
                if n.sigma_m > 0.0 {
                    t = (t + n.sigma_m * crate::optimize::cmaes::normal(&mut n.rng)).max(0.0);
                }
            }
            // The map's own point nearest to the beam in its hit voxel, in the sensor frame.
            let own = match (map, on, ends.static_voxel(i)) {
                (Some(m), None, Some(v)) => {
                    let w = crate::sensor::rotate(&r, *d);
                    m.in_voxel(v)
                        .iter()
                        .map(|(_, p)| {
                            let q = [p[0] - pose.x, p[1] - pose.y, p[2] - pose.z];
                            let along = q[0] * w[0] + q[1] * w[1] + q[2] * w[2];
                            let off = [
                                q[0] - along * w[0],
                                q[1] - along * w[1],
                                q[2] - along * w[2],
                            ];
                            (off[0] * off[0] + off[1] * off[1] + off[2] * off[2], q)
                        })
                        .min_by(|a, b| a.0.total_cmp(&b.0))
                        .map(|(_, q)| {
                            // Sensor frame = R^T q.
                            [0, 1, 2].map(|k| r[0][k] * q[0] + r[1][k] * q[1] + r[2][k] * q[2])
                        })
                }
                _ => None,
            };
            let p = match own {
                Some(q) => {
                    // Noise moves the point along its own direction by as much.
                    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt().max(1e-12);
                    let k = ((n + t - t0) / n).max(0.0);
                    [q[0] * k, q[1] * k, q[2] * k]
                }
                None => [d[0] * t, d[1] * t, d[2] * t],
            };
            scan.xyz.push([p[0] as f32, p[1] as f32, p[2] as f32]);
            scan.label.push(match on {
                Some(k) => {
                    scan.per_box[k].0 += 1;
                    boxes[k].id
                }
                None => 0,
            });
        }
        for (k, n) in ends.reachable().iter().enumerate() {
            scan.per_box[k].1 = *n;
        }
    });
}

/// KITTI's name of a class.
fn kitti_type(c: Class) -> &'static str {
    match c {
        Class::Car => "Car",
        Class::Truck => "Truck",
        Class::Bus => "Bus",
        Class::Bicycle => "Cyclist",
        Class::Motorcycle => "Motorcyclist",
        Class::Pedestrian => "Pedestrian",
    }
}

/// The `label_2` lines of one sensor's scan of a frame: the boxes with points.
fn kitti_labels(boxes: &[RoadBox], scan: &Scan, pose: &Pose) -> String {
    let r = pose.world_from_sensor();
    // Sensor frame = R^T (world - origin).
    let to_sensor = |v: [f64; 3]| {
        [
            r[0][0] * v[0] + r[1][0] * v[1] + r[2][0] * v[2],
            r[0][1] * v[0] + r[1][1] * v[1] + r[2][1] * v[2],
            r[0][2] * v[0] + r[1][2] * v[1] + r[2][2] * v[2],
        ]
    };
    let mut s = String::new();
    for (b, &(points, reach)) in boxes.iter().zip(&scan.per_box) {
        if points == 0 {
            continue;
        }
        let frac = f64::from(points) / f64::from(reach.max(points));
        let occluded = if frac >= 0.8 {
            0
        } else if frac >= 0.4 {
            1
        } else {
            2
        };
        let p = to_sensor([b.x - pose.x, b.y - pose.y, b.z - pose.z]);
        let (sy, cy) = b.yaw_deg.to_radians().sin_cos();
        let h = to_sensor([cy, sy, 0.0]);
        let yaw = h[1].atan2(h[0]);
        s += &format!(
            "{} 0.00 {occluded} -10.00 0.00 0.00 0.00 0.00 {:.2} {:.2} {:.2} {:.3} {:.3} {:.3} {:.4} {points}\n",
            kitti_type(b.class),
            b.height_m,
            b.width_m,
            b.length_m,
            p[0],
            p[1],
            p[2],
            yaw,
        );
    }
    s
}

/// KITTI's calibration file without a camera: identity projections and transforms.
const KITTI_CALIB: &str = "P0: 1 0 0 0 0 1 0 0 0 0 1 0\nP1: 1 0 0 0 0 1 0 0 0 0 1 0\n\
P2: 1 0 0 0 0 1 0 0 0 0 1 0\nP3: 1 0 0 0 0 1 0 0 0 0 1 0\nR0_rect: 1 0 0 0 1 0 0 0 1\n\
Tr_velo_to_cam: 1 0 0 0 0 1 0 0 0 0 1 0\nTr_imu_to_velo: 1 0 0 0 0 1 0 0 0 0 1 0\n";

/// A binary PCD of a scan: `x y z intensity label`, or with `rgb` for `intensity` (OpenCOOD
/// reads the intensity from the colours' first channel; 0 here, as the intensity).
pub fn pcd_bytes(scan: &Scan, rgb: bool) -> Vec<u8> {
    let n = scan.xyz.len();
    let fourth = if rgb { "rgb" } else { "intensity" };
    let mut out = format!(
        "# .PCD v0.7 - written by roadsight simulate (sensor frame: x forward, y left, z up; label 0 static, else the road user's id)\n\
         VERSION 0.7\nFIELDS x y z {fourth} label\nSIZE 4 4 4 4 4\nTYPE F F F F U\nCOUNT 1 1 1 1 1\n\
         WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA binary\n"
    )
    .into_bytes();
    out.reserve(n * 20);
    for (p, l) in scan.xyz.iter().zip(&scan.label) {
        for v in p {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&0f32.to_le_bytes());
        out.extend_from_slice(&l.to_le_bytes());
    }
    out
}

/// KITTI's `velodyne` bytes of a scan: float32 x, y, z, intensity.
pub fn kitti_bin(scan: &Scan) -> Vec<u8> {
    let mut out = Vec::with_capacity(scan.xyz.len() * 16);
    for p in &scan.xyz {
        for v in p {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&0f32.to_le_bytes());
    }
    out
}

/// OpenCOOD's `NNNNNN.yaml` of one sensor's scan: its `lidar_pose` as OpenCOOD's `x_to_world`
/// reads it (`[x, y, z, roll, yaw, pitch]`, degrees; that matrix is `Rz(yaw) Ry(-pitch)
/// Rx(-roll)`, so roll and pitch are written negated to give roadsight's pose), and every road
/// user of the frame in `vehicles` (`location` the box's bottom centre, `center` the offset to its
/// middle, `extent` half its length, width and height, `angle` `[roll, yaw, pitch]`), with
/// `obj_type` and the sensor's `points` on it.
pub fn opencood_yaml(label: &str, boxes: &[RoadBox], scan: &Scan, pose: &Pose) -> String {
    let lidar = format!(
        "[{:.4}, {:.4}, {:.4}, {:.4}, {:.4}, {:.4}]",
        pose.x,
        pose.y,
        pose.z,
        0.0 - pose.roll_deg,
        pose.yaw_deg,
        0.0 - pose.pitch_deg
    );
    let mut s = format!(
        "# roadsight simulate: sensor {label:?}, a roadside unit. Site frame: x east, y north, z up (right-handed), metres, degrees.\n\
         lidar_pose: {lidar}\ntrue_ego_pos: {lidar}\npredicted_ego_pos: {lidar}\nego_speed: 0.0\nRSU: true\n"
    );
    if boxes.is_empty() {
        s += "vehicles: {}\n";
        return s;
    }
    s += "vehicles:\n";
    for (b, &(points, _)) in boxes.iter().zip(&scan.per_box) {
        s += &format!(
            "  {}:\n    angle: [0.0, {:.4}, 0.0]\n    center: [0.0, 0.0, {:.4}]\n    extent: [{:.4}, {:.4}, {:.4}]\n    location: [{:.4}, {:.4}, {:.4}]\n    obj_type: {}\n    points: {points}\n",
            b.id,
            b.yaw_deg,
            0.5 * b.height_m,
            0.5 * b.length_m,
            0.5 * b.width_m,
            0.5 * b.height_m,
            b.x,
            b.y,
            b.z,
            kitti_type(b.class),
        );
    }
    s
}

/// Writes one sensor's scan of frame `n` in `layout` under `dir`.
fn write_scan(
    dir: &Path,
    label: &str,
    layout: Layout,
    n: u64,
    boxes: &[RoadBox],
    scan: &Scan,
    pose: &Pose,
) -> Result<()> {
    let name = format!("{n:06}");
    let put = |sub: &str, ext: &str, bytes: &[u8]| {
        crate::fsutil::write_file(&dir.join(sub).join(format!("{name}.{ext}")), bytes)
    };
    match layout {
        Layout::Pcd => put("", "pcd", &pcd_bytes(scan, false)),
        Layout::Opencood => {
            put("", "pcd", &pcd_bytes(scan, true))?;
            put(
                "",
                "yaml",
                opencood_yaml(label, boxes, scan, pose).as_bytes(),
            )
        }
        Layout::Kitti => {
            put("velodyne", "bin", &kitti_bin(scan))?;
            let labels: Vec<u8> = scan.label.iter().flat_map(|l| l.to_le_bytes()).collect();
            put("labels", "label", &labels)?;
            put("label_2", "txt", kitti_labels(boxes, scan, pose).as_bytes())?;
            put("calib", "txt", KITTI_CALIB.as_bytes())
        }
    }
}

/// Writes `manifest.json`.
fn write_manifest(path: &Path, run: &SimulateRun) -> Result<()> {
    let mut text = serde_json::to_vec_pretty(run)
        .map_err(|e| Error::Input(format!("{}: {e}", path.display())))?;
    let _ = writeln!(text);
    crate::fsutil::write_file(path, &text)
}

/// The run recorded in `path` to continue, checked against `fresh` (the same layout, options
/// and sensors), or why it cannot be continued.
fn resumed(path: &Path, fresh: SimulateRun) -> Result<SimulateRun> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        Error::Input(format!(
            "{}: {e}: --resume continues a simulation in its output folder; without one, drop --resume",
            path.display()
        ))
    })?;
    let old: SimulateRun = serde_json::from_str(&text).map_err(|e| {
        Error::parse(
            path,
            None,
            format!("not a manifest of roadsight simulate: {e}"),
        )
    })?;
    let same_sensors = old.sensors.len() == fresh.sensors.len()
        && old.sensors.iter().zip(&fresh.sensors).all(|(a, b)| {
            (&a.label, &a.folder, &a.model, a.pose) == (&b.label, &b.folder, &b.model, b.pose)
        });
    if old.layout != fresh.layout
        || old.noise_seed != fresh.noise_seed
        || old.map_points != fresh.map_points
        || !same_sensors
    {
        return Err(Error::Input(format!(
            "{}: another simulation (its layout, noise, map points or sensors differ): give --resume the flags it was started with, or write to another --out",
            path.display()
        )));
    }
    Ok(SimulateRun {
        complete: false,
        ..old
    })
}

/// `roadsight simulate`: scans of the scenario's fixed sensors, frame by frame, written in
/// `opts.layout` under `out`, with `manifest.json`.
///
/// # Errors
/// Bad input (no sensor with a pose, frames that select nothing, the scenario or its traffic),
/// or a file that cannot be written.
pub fn simulate(sc: &Scenario, out: &Path, opts: &SimulateOpts, ctx: &Ctx<'_>) -> Result<Output> {
    let started = Instant::now();
    if opts.every == 0 {
        return Err(Error::Input("--every must be at least 1".into()));
    }
    let (cloud, space) = sc
        .load_space(rayon::current_num_threads(), ctx.limit_bytes)
        .map_err(|e| e.context(format!("scenario {}", sc.path.display())))?;
    let map = opts
        .map_points
        .then(|| MapPoints::new(&space, &cloud.points));
    drop(cloud);
    let f = super::evaluate::fixed_sensors(sc, &space)?;
    if f.is_empty() {
        return Err(Error::Input(format!(
            "{}: simulate scans the sensors with a `pose`, and this scenario has none: place them first (roadsight optimize) and copy the poses in",
            sc.path.display()
        )));
    }
    let models: Vec<crate::sensor::SensorModel> = sc
        .fixed_sensors(&space)?
        .into_iter()
        .map(|(_, s, _)| s.model.clone())
        .collect();
    let model = super::traffic::load(sc, &space)?;
    // Without traffic, one frame of the static map alone.
    let empty = [Frame {
        frame: 0,
        boxes: Vec::new(),
    }];
    let all: &[Frame] = model
        .as_ref()
        .map_or(&empty[..], |m| &m.scene.traffic.frames[..]);
    let frames: Vec<&Frame> = all
        .iter()
        .filter(|fr| {
            opts.frames
                .is_none_or(|(a, b)| fr.frame >= a && fr.frame < b)
        })
        .step_by(opts.every)
        .collect();
    if frames.is_empty() {
        let (a, b) = opts.frames.unwrap_or((0, 0));
        return Err(Error::Input(format!(
            "--frames {a}..{b} selects no frame: the traffic has frames {} to {}",
            all.first().map_or(0, |f| f.frame),
            all.last().map_or(0, |f| f.frame)
        )));
    }
    super::create_dir(out)?;
    // OpenCOOD names its agents by number, roadside units below 0.
    let folders: Vec<String> = f
        .iter()
        .enumerate()
        .map(|(k, s)| match opts.layout {
            Layout::Opencood => format!("-{}", k + 1),
            _ => crate::results::frame_name(&s.label),
        })
        .collect();
    for (k, name) in folders.iter().enumerate() {
        if folders[..k].contains(name) {
            return Err(Error::Input(format!(
                "{}: two sensors would write to the folder {name}: give them distinct names",
                sc.path.display()
            )));
        }
    }
    let subs: &[&str] = match opts.layout {
        Layout::Pcd | Layout::Opencood => &[""],
        Layout::Kitti => &["velodyne", "labels", "label_2", "calib"],
    };
    for folder in &folders {
        for sub in subs {
            super::create_dir(&out.join(folder).join(sub))?;
        }
    }
    let mut bufs: Vec<SeenBuffers> = f
        .par_iter()
        .map(|s| seen::prepared(&space, sc.traversal, &s.beams, &s.pose))
        .collect();
    let mut scans: Vec<Scan> = f.iter().map(|_| Scan::default()).collect();
    let manifest = out.join("manifest.json");
    let mut run = SimulateRun {
        complete: false,
        layout: opts.layout.name().into(),
        noise_seed: opts.noise_seed,
        map_points: opts.map_points,
        frames: Vec::new(),
        sensors: f
            .iter()
            .zip(&folders)
            .map(|(s, folder)| SimSensor {
                label: s.label.clone(),
                folder: folder.clone(),
                model: s.model.clone(),
                pose: s.pose,
                points: 0,
                boxes: 0,
            })
            .collect(),
        points: 0,
        road_users: 0,
        elapsed_s: 0.0,
    };
    if opts.resume {
        run = resumed(&manifest, run)?;
    }
    let done: std::collections::HashSet<u64> = run.frames.iter().copied().collect();
    let mut totals: Vec<(usize, usize)> = run.sensors.iter().map(|s| (s.points, s.boxes)).collect();
    let pb = Stage::new(ctx.observer, "simulate", Some(frames.len() as u64));
    for (n, fr) in frames.iter().enumerate() {
        if done.contains(&fr.frame) {
            continue;
        }
        if ctx.observer.cancelled() {
            return Ok(Output::Stopped {
                checkpoint: manifest.clone(),
                resume: opts.resume_command(&sc.path, out),
                cancelled: true,
                so_far: super::outputs::SoFar {
                    method: "simulate".into(),
                    sensors: run
                        .sensors
                        .iter()
                        .map(|s| super::outputs::SoFarSensor {
                            label: s.label.clone(),
                            model: s.model.clone(),
                            pose: s.pose,
                            fixed: true,
                            in_progress: false,
                        })
                        .collect(),
                    value: run.frames.len() as f64,
                },
            });
        }
        bufs.par_iter_mut()
            .zip(scans.par_iter_mut())
            .zip(f.par_iter().zip(&folders))
            .zip(totals.par_iter_mut())
            .zip(models.par_iter().enumerate())
            .try_for_each(|((((buf, scan), (s, folder)), total), (k, model))| {
                let (beams, pose, label) = (&s.beams, &s.pose, &s.label);
                let mut noise = opts.noise_seed.map(|s| Noise::new(model, s, fr.frame, k));
                scan_frame(
                    &fr.boxes,
                    beams,
                    pose,
                    buf,
                    scan,
                    noise.as_mut(),
                    map.as_ref(),
                );
                total.0 += scan.xyz.len();
                total.1 += scan.per_box.iter().filter(|b| b.0 > 0).count();
                let dir = out.join(folder);
                write_scan(&dir, label, opts.layout, fr.frame, &fr.boxes, scan, pose)
            })?;
        // The manifest after every frame: what an interrupted run keeps.
        run.frames.push(fr.frame);
        run.road_users += fr.boxes.len();
        for (s, t) in run.sensors.iter_mut().zip(&totals) {
            (s.points, s.boxes) = *t;
        }
        run.points = totals.iter().map(|t| t.0).sum();
        run.elapsed_s = started.elapsed().as_secs_f64();
        write_manifest(&manifest, &run)?;
        pb.step(n as u64 + 1, None, None, "");
    }
    pb.done(frames.len() as u64);
    run.complete = true;
    run.frames.sort_unstable();
    run.elapsed_s = started.elapsed().as_secs_f64();
    write_manifest(&manifest, &run)?;
    let summary = format!(
        "{} frames of {} sensors in the {} layout: {} points, {} road users in the frames\nwrote {} ({:.1} s)\n",
        run.frames.len(),
        run.sensors.len(),
        run.layout,
        thousands(run.points),
        thousands(run.road_users),
        out.display(),
        run.elapsed_s
    );
    let files: Vec<PathBuf> = vec![manifest];
    super::done(
        &summary,
        Outcome::Written(super::outputs::Written { files }),
    )
}
