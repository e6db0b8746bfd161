//! Road users as boxes over frames: what a placement is bought to see.
//!
//! A road user in a frame is an oriented box ([`RoadBox`]): centre (x, y) in site metres, `z`
//! its bottom (usually the ground), its length along its heading, width and height, and its yaw
//! in degrees counter-clockwise from +x (east). Boxes come from a CSV file
//! ([`csv::read_csv`], header `frame,id,class,x,y,z,length_m,width_m,height_m,yaw_deg`) or from
//! SUMO's floating car data ([`fcd::read_fcd`], converted from SUMO's front-bumper position and
//! clockwise-from-north angle), and `roadsight traffic` makes them with SUMO on the site's own
//! map ([`sumo`]).
//!
//! Two metrics score placements against them:
//! - `traffic_entropy` ([`occupancy`]), after Hu et al. (CVPR 2022): the entropy of each voxel's
//!   occupancy by each class over the frames, summed over the voxels the beams traverse up to
//!   their first static hit;
//! - `road_users_seen` ([`seen`]): per frame, the frame's boxes hide what is behind them, and a
//!   road user is seen when enough beams of all sensors together end on its box.

pub mod csv;
pub mod fcd;
pub mod occupancy;
pub mod seen;
pub mod sumo;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::grid::OccupancySpace;
use crate::{Error, Result};

/// The class of a road user.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Class {
    /// Passenger cars, vans, taxis.
    Car,
    /// Lorries and delivery trucks.
    Truck,
    /// Buses and coaches (trams too, when SUMO's data has them).
    Bus,
    /// Bicycles with their riders.
    Bicycle,
    /// Motorcycles and mopeds with their riders.
    Motorcycle,
    /// People on foot.
    Pedestrian,
}

impl Class {
    /// Every class, in the order of the CSV's documentation and the JSON output.
    pub const ALL: [Class; 6] = [
        Class::Car,
        Class::Truck,
        Class::Bus,
        Class::Bicycle,
        Class::Motorcycle,
        Class::Pedestrian,
    ];

    /// The name used in files and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Class::Car => "car",
            Class::Truck => "truck",
            Class::Bus => "bus",
            Class::Bicycle => "bicycle",
            Class::Motorcycle => "motorcycle",
            Class::Pedestrian => "pedestrian",
        }
    }

    /// The class called `name`, if any.
    pub fn parse(name: &str) -> Option<Class> {
        Class::ALL.into_iter().find(|c| c.name() == name)
    }

    /// The position in [`Class::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// How many beams must end on a road user of this class for it to count as seen, unless
    /// `[traffic] min_points` says otherwise: 10 for cars, trucks and buses, 5 for the rest.
    pub fn default_min_points(self) -> u32 {
        match self {
            Class::Car | Class::Truck | Class::Bus => 10,
            Class::Bicycle | Class::Motorcycle | Class::Pedestrian => 5,
        }
    }

    /// SUMO's default length, width and height in metres for the vehicle class this class
    /// stands for (its `vClass` defaults: passenger, truck, bus, bicycle, motorcycle,
    /// pedestrian), used when a vType states none.
    pub fn default_dims(self) -> [f64; 3] {
        match self {
            Class::Car => [5.0, 1.8, 1.5],
            Class::Truck => [7.1, 2.4, 2.4],
            Class::Bus => [12.0, 2.5, 3.4],
            Class::Bicycle => [1.6, 0.65, 1.7],
            Class::Motorcycle => [2.2, 0.9, 1.5],
            Class::Pedestrian => [0.215, 0.478, 1.719],
        }
    }
}

/// One road user in one frame: an oriented box.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RoadBox {
    /// The road user's id, the same in every frame it appears in (at least 1: 0 labels the
    /// static map in simulated scans).
    pub id: u32,
    /// Its class.
    pub class: Class,
    /// The box's centre, site metres east and north.
    pub x: f64,
    /// See `x`.
    pub y: f64,
    /// The box's bottom, site metres up.
    pub z: f64,
    /// The box's extent along its heading, metres.
    pub length_m: f64,
    /// Its extent across the heading, metres.
    pub width_m: f64,
    /// Its height, metres.
    pub height_m: f64,
    /// Its heading, degrees counter-clockwise from +x (east).
    pub yaw_deg: f64,
}

impl RoadBox {
    /// The box's four ground corners, counter-clockwise, in site (x, y).
    pub fn corners(&self) -> [[f64; 2]; 4] {
        let (s, c) = self.yaw_deg.to_radians().sin_cos();
        let (hl, hw) = (0.5 * self.length_m, 0.5 * self.width_m);
        let at = |a: f64, b: f64| [self.x + a * c - b * s, self.y + a * s + b * c];
        [at(hl, -hw), at(hl, hw), at(-hl, hw), at(-hl, -hw)]
    }

    /// Whether site point `p` lies inside the box (its faces included).
    pub fn contains(&self, p: [f64; 3]) -> bool {
        if p[2] < self.z || p[2] > self.z + self.height_m {
            return false;
        }
        let (s, c) = self.yaw_deg.to_radians().sin_cos();
        let (dx, dy) = (p[0] - self.x, p[1] - self.y);
        let a = dx * c + dy * s;
        let b = -dx * s + dy * c;
        a.abs() <= 0.5 * self.length_m && b.abs() <= 0.5 * self.width_m
    }

    /// Where a ray from `origin` along the unit direction `dir` (site frame) enters the box:
    /// the distance along the ray, or `None` when it misses or the box lies behind. A ray that
    /// starts inside the box meets it at 0.
    pub fn ray_entry(&self, origin: [f64; 3], dir: [f64; 3]) -> Option<f64> {
        let (s, c) = self.yaw_deg.to_radians().sin_cos();
        let (dx, dy) = (origin[0] - self.x, origin[1] - self.y);
        // The ray in the box's frame: a along the heading, b across, z up from the bottom.
        let o = [dx * c + dy * s, -dx * s + dy * c, origin[2] - self.z];
        let d = [dir[0] * c + dir[1] * s, -dir[0] * s + dir[1] * c, dir[2]];
        let lo = [-0.5 * self.length_m, -0.5 * self.width_m, 0.0];
        let hi = [0.5 * self.length_m, 0.5 * self.width_m, self.height_m];
        let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
        for a in 0..3 {
            if d[a] == 0.0 {
                if o[a] < lo[a] || o[a] > hi[a] {
                    return None;
                }
                continue;
            }
            let inv = 1.0 / d[a];
            let (mut ta, mut tb) = ((lo[a] - o[a]) * inv, (hi[a] - o[a]) * inv);
            if ta > tb {
                std::mem::swap(&mut ta, &mut tb);
            }
            t0 = t0.max(ta);
            t1 = t1.min(tb);
            if t0 > t1 {
                return None;
            }
        }
        Some(t0)
    }

    /// The box's axis-aligned bounds in site metres, `(min, max)`.
    pub fn bounds(&self) -> ([f64; 3], [f64; 3]) {
        let cs = self.corners();
        let mut min = [f64::INFINITY, f64::INFINITY, self.z];
        let mut max = [f64::NEG_INFINITY, f64::NEG_INFINITY, self.z + self.height_m];
        for p in cs {
            for a in 0..2 {
                min[a] = min[a].min(p[a]);
                max[a] = max[a].max(p[a]);
            }
        }
        (min, max)
    }
}

/// The road users of one frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Frame {
    /// The frame's number as the source gives it (CSV `frame`, or the FCD time step's index).
    pub frame: u64,
    /// Its boxes, in source order.
    pub boxes: Vec<RoadBox>,
}

/// Road users over frames, in frame order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Traffic {
    /// The frames, ascending.
    pub frames: Vec<Frame>,
    /// Boxes that lay wholly outside the occupancy space and were left out, by class (see
    /// [`Traffic::keep_inside`]).
    pub outside: BTreeMap<Class, usize>,
}

impl Traffic {
    /// Frames from boxes in any order: grouped by frame, ascending, each frame's boxes in the
    /// order given.
    pub fn from_rows(rows: Vec<(u64, RoadBox)>) -> Traffic {
        let mut by: BTreeMap<u64, Vec<RoadBox>> = BTreeMap::new();
        for (f, b) in rows {
            by.entry(f).or_default().push(b);
        }
        Traffic {
            frames: by
                .into_iter()
                .map(|(frame, boxes)| Frame { frame, boxes })
                .collect(),
            outside: BTreeMap::new(),
        }
    }

    /// The number of (frame, road user) pairs.
    pub fn pairs(&self) -> usize {
        self.frames.iter().map(|f| f.boxes.len()).sum()
    }

    /// The pairs by class.
    pub fn pairs_by_class(&self) -> BTreeMap<Class, usize> {
        let mut out = BTreeMap::new();
        for b in self.frames.iter().flat_map(|f| &f.boxes) {
            *out.entry(b.class).or_insert(0) += 1;
        }
        out
    }

    /// Leaves out the boxes that lie wholly outside `space` (none of their volume inside),
    /// counting them by class in [`Traffic::outside`]; frames left empty stay (they hold no pair).
    pub fn keep_inside(&mut self, space: &OccupancySpace) {
        let lo = space.spec().min;
        let hi = space.grid_max();
        for f in &mut self.frames {
            let outside = &mut self.outside;
            f.boxes.retain(|b| {
                let (bmin, bmax) = b.bounds();
                let inside = (0..3).all(|a| bmax[a] > lo[a] && bmin[a] < hi[a]);
                if !inside {
                    *outside.entry(b.class).or_insert(0) += 1;
                }
                inside
            });
        }
    }

    /// The boxes outside the space, all classes.
    pub fn outside_count(&self) -> usize {
        self.outside.values().sum()
    }

    /// Writes the traffic as CSV (header `frame,id,class,x,y,z,length_m,width_m,height_m,yaw_deg`),
    /// atomically.
    ///
    /// # Errors
    /// [`Error::Write`] when the file cannot be written.
    pub fn write_csv(&self, path: &Path) -> Result<()> {
        use std::fmt::Write as _;
        let mut s = String::from(csv::HEADER);
        s.push('\n');
        for f in &self.frames {
            for b in &f.boxes {
                let _ = writeln!(
                    s,
                    "{},{},{},{:.3},{:.3},{:.3},{:.3},{:.3},{:.3},{:.2}",
                    f.frame,
                    b.id,
                    b.class.name(),
                    b.x,
                    b.y,
                    b.z,
                    b.length_m,
                    b.width_m,
                    b.height_m,
                    b.yaw_deg
                );
            }
        }
        crate::fsutil::write_file(path, s.as_bytes())
    }
}

/// Road users prepared for the metrics: the pairs to see and the voxels' entropy weights.
#[derive(Debug, Clone, PartialEq)]
pub struct TrafficModel {
    /// The (frame, road user) pairs, for `road_users_seen`.
    pub scene: seen::Scene,
    /// How often each voxel is occupied, by class.
    pub occupancy: occupancy::Occupancy,
    /// Each voxel's entropy in millibits, for `traffic_entropy`.
    pub weights: occupancy::VoxelWeights,
}

impl TrafficModel {
    /// Prepares `traffic` (boxes outside `space` already left out) with `spec`'s settings.
    pub fn new(space: &OccupancySpace, traffic: Traffic, spec: &TrafficSpec) -> TrafficModel {
        let occupancy = occupancy::Occupancy::of(space, &traffic);
        let weights = occupancy.entropy_weights(&spec.class_weights);
        TrafficModel {
            scene: seen::Scene::new(traffic, &spec.min_points),
            occupancy,
            weights,
        }
    }
}

/// A weight or a count per class, as `[traffic] class_weights` and `min_points` are written:
/// `{ car = 1.0, pedestrian = 2.0 }`; a class left out keeps its default.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct PerClass<T> {
    car: Option<T>,
    truck: Option<T>,
    bus: Option<T>,
    bicycle: Option<T>,
    motorcycle: Option<T>,
    pedestrian: Option<T>,
}

impl<T: Copy> PerClass<T> {
    fn get(&self, c: Class) -> Option<T> {
        match c {
            Class::Car => self.car,
            Class::Truck => self.truck,
            Class::Bus => self.bus,
            Class::Bicycle => self.bicycle,
            Class::Motorcycle => self.motorcycle,
            Class::Pedestrian => self.pedestrian,
        }
    }
}

/// A scenario's `[traffic]` table as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawTraffic {
    path: Option<PathBuf>,
    fcd: Option<PathBuf>,
    net: Option<PathBuf>,
    #[serde(default)]
    vtypes: Vec<PathBuf>,
    fcd_geo: Option<bool>,
    every: Option<i64>,
    class_weights: Option<PerClass<f64>>,
    min_points: Option<PerClass<i64>>,
}

/// Where a scenario's road users come from.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum TrafficSource {
    /// A CSV file of boxes (`path`).
    Csv {
        /// The file.
        path: PathBuf,
    },
    /// SUMO's FCD output (`fcd`), converted to boxes.
    Fcd(fcd::FcdSource),
}

/// A scenario's `[traffic]` table, checked: the source, the frames to keep, and the metrics'
/// per-class settings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrafficSpec {
    /// Where the boxes come from (paths resolved against the scenario's folder).
    pub source: TrafficSource,
    /// Keep every `every`-th frame (1: all).
    pub every: usize,
    /// The weight of each class's entropy in `traffic_entropy`, by [`Class::index`] (1 each
    /// unless `class_weights` says otherwise).
    pub class_weights: [f64; 6],
    /// The beams that must end on a road user of each class for it to count as seen, by
    /// [`Class::index`] (`min_points`, else [`Class::default_min_points`]).
    pub min_points: [u32; 6],
}

impl TrafficSpec {
    /// Checks a raw `[traffic]` table; relative paths resolve against `dir`.
    pub(crate) fn from_raw(raw: RawTraffic, dir: &Path) -> Result<TrafficSpec> {
        let source = match (raw.path, raw.fcd) {
            (Some(p), None) => {
                if raw.net.is_some() || raw.fcd_geo.is_some() || !raw.vtypes.is_empty() {
                    return Err(Error::field(
                        "traffic",
                        "`net`, `vtypes` and `fcd_geo` belong to an `fcd` source, not to a CSV `path`",
                    ));
                }
                TrafficSource::Csv { path: dir.join(p) }
            }
            (None, Some(f)) => {
                let coordinates = match (raw.net, raw.fcd_geo) {
                    (Some(n), None | Some(false)) => fcd::Coordinates::Net(dir.join(n)),
                    (None, Some(true)) => fcd::Coordinates::Geo,
                    (Some(_), Some(true)) => {
                        return Err(Error::field(
                            "traffic.fcd_geo",
                            "give `net` (the FCD is in the network's metres) or `fcd_geo = true` (it was written with --fcd-output.geo), not both",
                        ));
                    }
                    (None, _) => {
                        return Err(Error::field(
                            "traffic.fcd",
                            "needs `net = \"FILE.net.xml\"` (the SUMO network, for its offset and projection), or `fcd_geo = true` when SUMO wrote longitude and latitude (--fcd-output.geo)",
                        ));
                    }
                };
                TrafficSource::Fcd(fcd::FcdSource {
                    path: dir.join(f),
                    coordinates,
                    vtypes: raw.vtypes.iter().map(|v| dir.join(v)).collect(),
                })
            }
            (Some(_), Some(_)) => {
                return Err(Error::field(
                    "traffic",
                    "give `path = \"traffic.csv\"` or `fcd = \"fcd.xml\"`, not both",
                ));
            }
            (None, None) => {
                return Err(Error::field(
                    "traffic",
                    "needs `path = \"traffic.csv\"` (boxes) or `fcd = \"fcd.xml\"` (SUMO's --fcd-output); `roadsight traffic DIR` makes both",
                ));
            }
        };
        let every = match raw.every {
            None => 1,
            Some(n) if n >= 1 => n as usize,
            Some(n) => {
                return Err(Error::field(
                    "traffic.every",
                    format!("must be at least 1 (1 keeps every frame), got {n}"),
                ));
            }
        };
        let mut class_weights = [1.0; 6];
        let mut min_points = [0u32; 6];
        for c in Class::ALL {
            if let Some(w) = raw.class_weights.and_then(|t| t.get(c)) {
                if !(w.is_finite() && w >= 0.0) {
                    return Err(Error::field(
                        format!("traffic.class_weights.{}", c.name()),
                        format!("must be a finite number of at least 0, got {w}"),
                    ));
                }
                class_weights[c.index()] = w;
            }
            min_points[c.index()] = match raw.min_points.and_then(|t| t.get(c)) {
                None => c.default_min_points(),
                Some(n) if (1..=i64::from(u16::MAX)).contains(&n) => n as u32,
                Some(n) => {
                    return Err(Error::field(
                        format!("traffic.min_points.{}", c.name()),
                        format!("must be a whole number of beams from 1 to 65535, got {n}"),
                    ));
                }
            };
        }
        Ok(TrafficSpec {
            source,
            every,
            class_weights,
            min_points,
        })
    }

    /// The file the boxes come from.
    pub fn file(&self) -> &Path {
        match &self.source {
            TrafficSource::Csv { path } => path,
            TrafficSource::Fcd(f) => &f.path,
        }
    }

    /// Reads the road users, keeps every `every`-th frame and leaves out (counting) the boxes
    /// outside `space`. `origin` is the scenario's `[site] origin`, which geo-referenced FCD
    /// needs.
    ///
    /// # Errors
    /// Those of [`csv::read_csv`] and [`fcd::read_fcd`].
    pub fn load(
        &self,
        origin: Option<&crate::geo::Origin>,
        space: &OccupancySpace,
    ) -> Result<Traffic> {
        let mut t = match &self.source {
            TrafficSource::Csv { path } => csv::read_csv(path)?,
            TrafficSource::Fcd(f) => fcd::read_fcd(f, origin)?.traffic,
        };
        if self.every > 1 {
            t.frames = t.frames.into_iter().step_by(self.every).collect();
        }
        t.keep_inside(space);
        Ok(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn car(x: f64, y: f64, yaw: f64) -> RoadBox {
        RoadBox {
            id: 1,
            class: Class::Car,
            x,
            y,
            z: 0.0,
            length_m: 4.0,
            width_m: 2.0,
            height_m: 1.5,
            yaw_deg: yaw,
        }
    }

    #[test]
    fn a_box_contains_its_inside_along_its_heading() {
        let b = car(10.0, 0.0, 90.0); // heading north: 4 m along y, 2 m along x
        assert!(b.contains([10.0, 1.9, 1.0]));
        assert!(!b.contains([11.5, 0.0, 1.0]));
        assert!(b.contains([10.9, 0.0, 1.0]));
        assert!(!b.contains([10.0, 0.0, 1.6]));
    }

    #[test]
    fn a_ray_enters_a_box_at_its_near_face() {
        let b = car(10.0, 0.0, 0.0);
        let t = b.ray_entry([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]);
        assert!((t.unwrap_or(-1.0) - 8.0).abs() < 1e-12);
        assert_eq!(b.ray_entry([0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]), None);
        assert_eq!(b.ray_entry([0.0, 0.0, 2.0], [1.0, 0.0, 0.0]), None);
        // Turned 90 degrees the box's near face is 1 m from its centre.
        let t = car(10.0, 0.0, 90.0).ray_entry([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]);
        assert!((t.unwrap_or(-1.0) - 9.0).abs() < 1e-12);
    }
}
