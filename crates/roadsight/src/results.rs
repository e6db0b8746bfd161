//! Results people open in their own tools: coverage clouds (PLY, PCD) for CloudCompare, top-view
//! PNG maps, sensors as GeoJSON (QGIS) and CSV, and ROS 2 static transforms.
//!
//! **Coverage** is the number of sensors whose beams traverse each voxel (the voxels LO counts),
//! saturating at 255. Colours by that count `k`: grey for a weighted voxel no sensor reaches,
//! then yellow (1), green (2), blue (3) and purple (4 or more) — [`k_colour`].

use std::fmt::Write as _;
use std::path::Path;

use rayon::prelude::*;

use crate::geo::Origin;
use crate::grid::{BitGrid, OccupancySpace};
use crate::objective::{Beams, Evaluator};
use crate::sensor::Pose;
use crate::{Error, Result};

/// One placed sensor, as every output describes it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SensorOut {
    /// Its label (unique within a result).
    pub label: String,
    /// The sensor model.
    pub model: String,
    /// Its pose in the site frame.
    pub pose: Pose,
    /// The model's range, metres.
    pub range_m: f64,
    /// The model's horizontal field of view, degrees.
    pub hfov_deg: f64,
    /// What it scores alone (LO voxels, or covered cells).
    pub alone: f64,
    /// What it adds to the others.
    pub gain: f64,
    /// Its mast, when sensors share masts.
    pub mast: Option<usize>,
}

/// Per voxel, how many of `sensors` traverse it (saturating at 255), and each sensor's own set.
pub fn coverage_counts(
    eval: &Evaluator<'_>,
    sensors: &[(&Beams, Pose)],
) -> (Vec<u8>, Vec<BitGrid>) {
    let sets: Vec<BitGrid> = sensors.par_iter().map(|(b, p)| eval.cover(b, p)).collect();
    let mut counts = vec![0u8; eval.space.voxel_count()];
    for s in &sets {
        for i in s.ones() {
            counts[i] = counts[i].saturating_add(1);
        }
    }
    (counts, sets)
}

/// The colour of a voxel or column seen by `k` sensors.
pub fn k_colour(k: u8) -> [u8; 3] {
    match k {
        0 => [150, 150, 150],
        1 => [255, 200, 0],
        2 => [60, 180, 75],
        3 => [0, 130, 200],
        _ => [145, 30, 180],
    }
}

/// The voxels a coverage cloud holds: every covered voxel and every weighted one, with its
/// centre and count.
fn cloud_voxels(space: &OccupancySpace, counts: &[u8]) -> Vec<([f64; 3], u8)> {
    let spec = space.spec();
    let v = spec.voxel_m;
    (0..counts.len())
        .filter(|&i| counts[i] > 0 || space.is_weighted(i))
        .map(|i| {
            let [a, b, c] = space.voxel(i);
            (
                [
                    spec.min[0] + (a as f64 + 0.5) * v,
                    spec.min[1] + (b as f64 + 0.5) * v,
                    spec.min[2] + (c as f64 + 0.5) * v,
                ],
                counts[i],
            )
        })
        .collect()
}

/// Writes the coverage as a binary PLY of voxel centres: `double x y z`, `uchar red green blue`,
/// `uchar count` (CloudCompare shows `count` as a scalar field). Atomic.
///
/// # Errors
/// [`Error::Io`] when the file cannot be written.
pub fn write_coverage_ply(path: &Path, space: &OccupancySpace, counts: &[u8]) -> Result<()> {
    let vox = cloud_voxels(space, counts);
    let mut bytes = format!(
        "ply\nformat binary_little_endian 1.0\ncomment written by roadsight: voxel centres, \
         colour and count = sensors that see the voxel\nelement vertex {}\nproperty double x\n\
         property double y\nproperty double z\nproperty uchar red\nproperty uchar green\n\
         property uchar blue\nproperty uchar count\nend_header\n",
        vox.len()
    )
    .into_bytes();
    bytes.reserve(vox.len() * 28);
    for (p, k) in &vox {
        for c in p {
            bytes.extend_from_slice(&c.to_le_bytes());
        }
        bytes.extend_from_slice(&k_colour(*k));
        bytes.push(*k);
    }
    crate::fsutil::write_file(path, &bytes)
}

/// Writes the coverage as a binary PCD: `x y z` (double, so map coordinates such as UTM keep
/// their millimetres), `rgb` (packed as PCL does) and `count` (uchar). Atomic.
///
/// # Errors
/// [`Error::Io`] when the file cannot be written.
pub fn write_coverage_pcd(path: &Path, space: &OccupancySpace, counts: &[u8]) -> Result<()> {
    let vox = cloud_voxels(space, counts);
    let mut bytes = format!(
        "# .PCD v0.7 - written by roadsight: voxel centres, colour, count = sensors that see the voxel\n\
         VERSION 0.7\nFIELDS x y z rgb count\nSIZE 8 8 8 4 1\nTYPE F F F U U\nCOUNT 1 1 1 1 1\n\
         WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA binary\n",
        n = vox.len()
    )
    .into_bytes();
    for (p, k) in &vox {
        for c in p {
            bytes.extend_from_slice(&c.to_le_bytes());
        }
        let [r, g, b] = k_colour(*k);
        let rgb = (u32::from(r) << 16) | (u32::from(g) << 8) | u32::from(b);
        bytes.extend_from_slice(&rgb.to_le_bytes());
        bytes.push(*k);
    }
    crate::fsutil::write_file(path, &bytes)
}

/// A 3 x 5 pixel font: digits, `m`, `+`, `k`, `=`, `N`, `-`.
fn glyph(c: char) -> [u8; 5] {
    match c {
        '0' => [7, 5, 5, 5, 7],
        '1' => [2, 6, 2, 2, 7],
        '2' => [7, 1, 7, 4, 7],
        '3' => [7, 1, 7, 1, 7],
        '4' => [5, 5, 7, 1, 1],
        '5' => [7, 4, 7, 1, 7],
        '6' => [7, 4, 7, 5, 7],
        '7' => [7, 1, 1, 1, 1],
        '8' => [7, 5, 7, 5, 7],
        '9' => [7, 5, 7, 1, 7],
        'm' => [0, 0, 7, 7, 5],
        '+' => [0, 2, 7, 2, 0],
        'k' => [4, 5, 6, 5, 5],
        '=' => [0, 7, 0, 7, 0],
        'N' => [6, 5, 5, 5, 5],
        '-' => [0, 0, 7, 0, 0],
        _ => [0; 5],
    }
}

/// An RGB image with the drawing every map needs.
pub struct Raster {
    /// Width, pixels.
    pub w: usize,
    /// Height, pixels.
    pub h: usize,
    /// RGB bytes, row-major from the top.
    pub rgb: Vec<u8>,
}

impl Raster {
    /// A `w` x `h` image filled with `c`.
    pub fn new(w: usize, h: usize, c: [u8; 3]) -> Raster {
        Raster {
            w,
            h,
            rgb: c.iter().copied().cycle().take(w * h * 3).collect(),
        }
    }

    /// Sets one pixel (ignored outside).
    pub fn put(&mut self, x: usize, y: usize, c: [u8; 3]) {
        if x < self.w && y < self.h {
            let i = 3 * (y * self.w + x);
            self.rgb[i..i + 3].copy_from_slice(&c);
        }
    }

    /// Fills a rectangle.
    pub fn rect(&mut self, x: usize, y: usize, w: usize, h: usize, c: [u8; 3]) {
        for yy in y..y + h {
            for xx in x..x + w {
                self.put(xx, yy, c);
            }
        }
    }

    /// Writes `text` with its top left at `(x, y)`, each font pixel `s` x `s`.
    pub fn text(&mut self, x: usize, y: usize, s: usize, text: &str, c: [u8; 3]) {
        for (n, ch) in text.chars().enumerate() {
            let g = glyph(ch);
            for (row, bits) in g.iter().enumerate() {
                for col in 0..3 {
                    if bits >> (2 - col) & 1 == 1 {
                        self.rect(x + (4 * n + col) * s, y + row * s, s, s, c);
                    }
                }
            }
        }
    }

    /// A scale bar of a round length at the bottom left (labelled in metres) and a north arrow
    /// at the top right; `px_per_m` is the image's scale.
    pub fn scale_and_north(&mut self, px_per_m: f64) {
        let size = self.w.min(self.h);
        let bar_m = [100.0, 50.0, 20.0, 10.0, 5.0]
            .into_iter()
            .find(|m| m * px_per_m <= self.w as f64 / 3.0)
            .unwrap_or(2.0);
        let len = (bar_m * px_per_m) as usize;
        let (x0, y0) = (self.w / 20, self.h - self.h / 20);
        let s = (size / 200).max(2);
        // A white panel under the bar and its label.
        self.rect(
            x0.saturating_sub(2 * s),
            y0.saturating_sub(10 * s),
            len + 30 * s,
            13 * s,
            [255, 255, 255],
        );
        self.rect(x0, y0.saturating_sub(3 * s), len, 3 * s, [0, 0, 0]);
        for k in 0..=2 {
            self.rect(
                x0 + k * len / 2,
                y0.saturating_sub(7 * s),
                s.max(2),
                7 * s,
                [0, 0, 0],
            );
        }
        self.text(
            x0 + len + 3 * s,
            y0.saturating_sub(6 * s),
            s,
            &format!("{bar_m}m"),
            [0, 0, 0],
        );
        let (ax, ay, ah) = (self.w - self.w / 12, self.h / 12, (size / 15).max(8));
        for k in 0..ah {
            for dx in 0..=k / 3 {
                self.put(ax + dx, ay + k, [0, 0, 0]);
                self.put(ax.saturating_sub(dx), ay + k, [0, 0, 0]);
            }
        }
        self.text(ax.saturating_sub(s), ay + ah + 2 * s, s, "N", [0, 0, 0]);
    }

    /// Encodes the image as PNG and writes it atomically.
    ///
    /// # Errors
    /// [`Error::Io`] when the file cannot be written.
    pub fn write_png(&self, path: &Path) -> Result<()> {
        let bytes = self
            .png()
            .map_err(|e| Error::io(path, std::io::Error::other(e.to_string())))?;
        crate::fsutil::write_file(path, &bytes)
    }

    /// The image encoded as PNG.
    ///
    /// # Errors
    /// The encoder's error (an image too large for PNG).
    pub fn png(&self) -> std::result::Result<Vec<u8>, png::EncodingError> {
        let mut bytes = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut bytes, self.w as u32, self.h as u32);
            enc.set_color(png::ColorType::Rgb);
            enc.set_depth(png::BitDepth::Eight);
            enc.write_header()?.write_image_data(&self.rgb)?;
        }
        Ok(bytes)
    }
}

/// A top view of coverage: each column coloured by the most sensors that see any of its voxels;
/// columns holding weighted voxels that no sensor reaches are blind spots (dark red); sensors
/// as black squares; a legend (`k` = 0 for blind, 1, 2, 3, 4+), a scale bar and a north arrow.
pub fn coverage_map(space: &OccupancySpace, counts: &[u8], sensors: &[Pose]) -> Raster {
    let [w, d, h] = space.dims();
    let v = space.voxel_m();
    let scale = (900 / w.max(d)).clamp(1, 8);
    let mut img = Raster::new(w * scale, d * scale, [255, 255, 255]);
    for j in 0..d {
        for i in 0..w {
            let (mut k, mut weighted) = (0u8, false);
            for z in 0..h {
                let idx = space.index([i, j, z]);
                k = k.max(counts[idx]);
                weighted |= space.is_weighted(idx);
            }
            let c = if k > 0 {
                k_colour(k)
            } else if weighted {
                [140, 20, 20]
            } else {
                continue;
            };
            img.rect(i * scale, (d - 1 - j) * scale, scale, scale, c);
        }
    }
    let spec = space.spec();
    let px = scale as f64 / v;
    let r = (scale * 2).max(3);
    for p in sensors {
        let x = ((p.x - spec.min[0]) * px) as isize;
        let y = (img.h as f64 - (p.y - spec.min[1]) * px) as isize;
        if x >= r as isize && y >= r as isize {
            img.rect(x as usize - r, y as usize - r, 2 * r, 2 * r, [0, 0, 0]);
        }
    }
    // Legend: k = blind 0, 1, 2, 3, 4+, on a white panel with a border, so that every swatch
    // shows whatever lies beneath.
    let s = (img.w.min(img.h) / 200).max(2);
    let (lx, ly) = (img.w / 40, img.h / 40);
    let (pw, ph) = (22 * s, 50 * s);
    img.rect(
        lx.saturating_sub(2 * s),
        ly.saturating_sub(2 * s),
        pw,
        ph,
        [0, 0, 0],
    );
    img.rect(
        lx.saturating_sub(s),
        ly.saturating_sub(s),
        pw - 2 * s,
        ph - 2 * s,
        [255, 255, 255],
    );
    img.text(lx, ly, s, "k=", [0, 0, 0]);
    for (n, (label, c)) in [
        ("0", [140, 20, 20]),
        ("1", k_colour(1)),
        ("2", k_colour(2)),
        ("3", k_colour(3)),
        ("4+", k_colour(4)),
    ]
    .iter()
    .enumerate()
    {
        let y = ly + (n + 1) * 8 * s;
        img.rect(lx, y, 5 * s, 5 * s, [0, 0, 0]);
        img.rect(lx + 1, y + 1, 5 * s - 2, 5 * s - 2, *c);
        img.text(lx + 7 * s, y, s, label, [0, 0, 0]);
    }
    img.scale_and_north(px);
    img
}

/// The rotation of `pose` as a unit quaternion `[x, y, z, w]` (ROS order): the same
/// `Rz(yaw) Ry(pitch) Rx(roll)` as [`Pose::world_from_sensor`], which is ROS's roll-pitch-yaw.
pub fn quaternion(pose: &Pose) -> [f64; 4] {
    let (sr, cr) = (pose.roll_deg.to_radians() / 2.0).sin_cos();
    let (sp, cp) = (pose.pitch_deg.to_radians() / 2.0).sin_cos();
    let (sy, cy) = (pose.yaw_deg.to_radians() / 2.0).sin_cos();
    [
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    ]
}

/// A ROS frame name from a label: lower case, `[a-z0-9_]` only.
pub fn frame_name(label: &str) -> String {
    let mut s: String = label
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    while s.contains("__") {
        s = s.replace("__", "_");
    }
    let s = s.trim_matches('_').to_string();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        format!("sensor_{s}")
    } else {
        s
    }
}

/// A ROS 2 launch file (Python) that publishes every sensor's `world_from_sensor` static
/// transform with `tf2_ros static_transform_publisher`.
pub fn ros2_launch(sensors: &[SensorOut]) -> String {
    let mut s = String::from(
        "# Written by roadsight: the placed sensors as static transforms world -> sensor.\n\
         #   ros2 launch ./static_transforms.launch.py\n\
         from launch import LaunchDescription\nfrom launch_ros.actions import Node\n\n\n\
         def generate_launch_description():\n    return LaunchDescription([\n",
    );
    for o in sensors {
        let p = &o.pose;
        let q = quaternion(p);
        let _ = writeln!(
            s,
            "        Node(package='tf2_ros', executable='static_transform_publisher', name='tf_{f}',\n             \
             arguments=['--x', '{:.4}', '--y', '{:.4}', '--z', '{:.4}', '--qx', '{:.9}', '--qy', '{:.9}', \
             '--qz', '{:.9}', '--qw', '{:.9}', '--frame-id', 'world', '--child-frame-id', '{f}']),",
            p.x,
            p.y,
            p.z,
            q[0],
            q[1],
            q[2],
            q[3],
            f = frame_name(&o.label)
        );
    }
    s += "    ])\n";
    s
}

/// The same transforms as YAML (a `geometry_msgs/TransformStamped` list, as `tf2_msgs/TFMessage`
/// holds them), for tools that read transforms from a parameter file.
pub fn ros2_yaml(sensors: &[SensorOut]) -> String {
    let mut s =
        String::from("# Written by roadsight: world -> sensor static transforms.\ntransforms:\n");
    for o in sensors {
        let p = &o.pose;
        let q = quaternion(p);
        let _ = write!(
            s,
            "  - header:\n      frame_id: world\n    child_frame_id: {}\n    transform:\n      translation: {{x: {:.4}, y: {:.4}, z: {:.4}}}\n      rotation: {{x: {:.9}, y: {:.9}, z: {:.9}, w: {:.9}}}\n",
            frame_name(&o.label),
            p.x,
            p.y,
            p.z,
            q[0],
            q[1],
            q[2],
            q[3]
        );
    }
    s
}

/// The sensors as CSV, one line each.
pub fn sensors_csv(sensors: &[SensorOut]) -> String {
    let mut s = String::from("label,model,x,y,z,roll_deg,pitch_deg,yaw_deg,alone,gain,mast\n");
    for o in sensors {
        let p = &o.pose;
        let label = if o.label.contains([',', '"']) {
            format!("\"{}\"", o.label.replace('"', "\"\""))
        } else {
            o.label.clone()
        };
        let _ = writeln!(
            s,
            "{label},{},{:.4},{:.4},{:.4},{:.3},{:.3},{:.3},{},{},{}",
            o.model,
            p.x,
            p.y,
            p.z,
            p.roll_deg,
            p.pitch_deg,
            p.yaw_deg,
            o.alone,
            o.gain,
            o.mast.map_or(String::new(), |m| (m + 1).to_string())
        );
    }
    s
}

/// The sensors as GeoJSON: a point per sensor (its properties), its field of view on a
/// horizontal plane as a polygon (the sector of its horizontal field of view at its range), and
/// a point per mast. In WGS84 when `origin` geo-references the site, else in site coordinates
/// with a `crs` member that says so.
pub fn sensors_geojson(
    sensors: &[SensorOut],
    origin: Option<&Origin>,
    crs: Option<&str>,
) -> serde_json::Value {
    let ll = |x: f64, y: f64| -> [f64; 2] {
        match origin {
            Some(o) => {
                let [lon, lat] = o.to_wgs84(x, y);
                [lon, lat]
            }
            None => [x, y],
        }
    };
    let mut features = Vec::new();
    for o in sensors {
        let p = &o.pose;
        features.push(serde_json::json!({
            "type": "Feature",
            "properties": {
                "kind": "sensor", "label": o.label, "model": o.model,
                "x": p.x, "y": p.y, "z": p.z, "roll_deg": p.roll_deg, "pitch_deg": p.pitch_deg, "yaw_deg": p.yaw_deg,
                "alone": o.alone, "gain": o.gain, "mast": o.mast.map(|m| m + 1),
            },
            "geometry": {"type": "Point", "coordinates": ll(p.x, p.y)},
        }));
        let full = o.hfov_deg >= 359.9;
        let n = 48;
        let mut ring = Vec::new();
        if !full {
            ring.push(ll(p.x, p.y));
        }
        for k in 0..=n {
            let a = if full {
                std::f64::consts::TAU * k as f64 / n as f64
            } else {
                (p.yaw_deg + o.hfov_deg * (k as f64 / n as f64 - 0.5)).to_radians()
            };
            ring.push(ll(p.x + o.range_m * a.cos(), p.y + o.range_m * a.sin()));
        }
        if !full {
            ring.push(ll(p.x, p.y));
        }
        features.push(serde_json::json!({
            "type": "Feature",
            "properties": {"kind": "field_of_view", "label": o.label, "range_m": o.range_m, "hfov_deg": o.hfov_deg},
            "geometry": {"type": "Polygon", "coordinates": [ring]},
        }));
    }
    let mut masts: Vec<(usize, [f64; 2], usize)> = Vec::new();
    for o in sensors {
        if let Some(m) = o.mast {
            match masts.iter_mut().find(|x| x.0 == m) {
                Some(x) => x.2 += 1,
                None => masts.push((m, [o.pose.x, o.pose.y], 1)),
            }
        }
    }
    for (m, p, n) in masts {
        features.push(serde_json::json!({
            "type": "Feature",
            "properties": {"kind": "mast", "mast": m + 1, "sensors": n},
            "geometry": {"type": "Point", "coordinates": ll(p[0], p[1])},
        }));
    }
    let mut v = serde_json::json!({"type": "FeatureCollection", "features": features});
    if origin.is_none() {
        v["crs"] = serde_json::json!({"type": "name", "properties": {"name": crs.unwrap_or("site frame (metres); the scenario states no [site] origin")}});
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quaternions_match_the_rotation_matrix() {
        for (r, p, y) in [(0.0, 0.0, 0.0), (10.0, -20.0, 135.0), (-5.0, 30.0, -80.0)] {
            let pose = Pose {
                roll_deg: r,
                pitch_deg: p,
                yaw_deg: y,
                ..Pose::default()
            };
            let [x, yq, z, w] = quaternion(&pose);
            let m = pose.world_from_sensor();
            let q = [
                [
                    1.0 - 2.0 * (yq * yq + z * z),
                    2.0 * (x * yq - z * w),
                    2.0 * (x * z + yq * w),
                ],
                [
                    2.0 * (x * yq + z * w),
                    1.0 - 2.0 * (x * x + z * z),
                    2.0 * (yq * z - x * w),
                ],
                [
                    2.0 * (x * z - yq * w),
                    2.0 * (yq * z + x * w),
                    1.0 - 2.0 * (x * x + yq * yq),
                ],
            ];
            for a in 0..3 {
                for b in 0..3 {
                    assert!((m[a][b] - q[a][b]).abs() < 1e-12, "{r} {p} {y}");
                }
            }
        }
    }

    #[test]
    fn frame_names_are_ros_names() {
        assert_eq!(frame_name("GA #1"), "ga_1");
        assert_eq!(frame_name("on a pole (2)"), "on_a_pole_2");
        assert_eq!(frame_name("1st"), "sensor_1st");
        assert_eq!(frame_name("##"), "sensor_");
    }
}
