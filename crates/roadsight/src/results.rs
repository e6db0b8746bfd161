//! Results people open in their own tools: coverage clouds (PLY, PCD) for CloudCompare, top-view
//! PNG maps, sensors as GeoJSON (QGIS) and CSV, and ROS 2 static transforms.
//!
//! **Coverage** is the number of sensors whose beams traverse each voxel (the voxels LO counts),
//! saturating at 255. Colours by that count `k`: grey for a weighted voxel no sensor reaches,
//! then yellow (1), green (2), blue (3) and purple (4 or more) — [`k_colour`].

pub mod features;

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

/// Coordinates a PCD's `F 4` keeps to a millimetre or better: within 8 km of its origin.
const PCD_F32_M: f64 = 8_192.0;

/// The origin of a coverage PCD's coordinates: none (`[0, 0, 0]`, the site frame itself) when
/// every coordinate lies within 8,192 m of zero (`F 4` keeps a millimetre there), else the
/// space's lower corner rounded down to whole metres (as CloudCompare's global shift, which
/// PCL and Open3D do not have).
pub fn pcd_offset(space: &OccupancySpace) -> [f64; 3] {
    let spec = space.spec();
    let near = (0..3).all(|i| spec.min[i].abs() <= PCD_F32_M && spec.max[i].abs() <= PCD_F32_M);
    if near {
        [0.0; 3]
    } else {
        spec.min.map(f64::floor)
    }
}

/// Writes the coverage as a binary PCD that PCL and Open3D (its legacy reader too) read: `x y
/// z` as `F 4` relative to [`pcd_offset`] (stated in the header's comment: add it to get site
/// coordinates), `rgb` (packed as PCL does) and `count` (uchar). Atomic.
///
/// # Errors
/// [`Error::Io`] when the file cannot be written.
pub fn write_coverage_pcd(path: &Path, space: &OccupancySpace, counts: &[u8]) -> Result<()> {
    let vox = cloud_voxels(space, counts);
    let o = pcd_offset(space);
    let mut bytes = format!(
        "# .PCD v0.7 - written by roadsight: voxel centres, colour, count = sensors that see the voxel\n\
         # offset {} {} {}: x y z are site coordinates minus this (add it back)\n\
         VERSION 0.7\nFIELDS x y z rgb count\nSIZE 4 4 4 4 1\nTYPE F F F U U\nCOUNT 1 1 1 1 1\n\
         WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA binary\n",
        o[0],
        o[1],
        o[2],
        n = vox.len()
    )
    .into_bytes();
    bytes.reserve(vox.len() * 17);
    for (p, k) in &vox {
        for (c, o) in p.iter().zip(o) {
            bytes.extend_from_slice(&((c - o) as f32).to_le_bytes());
        }
        let [r, g, b] = k_colour(*k);
        let rgb = (u32::from(r) << 16) | (u32::from(g) << 8) | u32::from(b);
        bytes.extend_from_slice(&rgb.to_le_bytes());
        bytes.push(*k);
    }
    crate::fsutil::write_file(path, &bytes)
}

/// The maps' typeface: DejaVu Sans (Bitstream Vera licence, `assets/fonts/LICENSE`), cut to
/// printable ASCII and a few symbols (`°`, `±`, `×`, `–`, `—`, `≤`, `≥`).
static FONT: &[u8] = include_bytes!("../assets/fonts/DejaVuSans-subset.ttf");

/// The bundled font (parsed on each call: a `FontRef` only indexes the tables).
fn font() -> Option<ab_glyph::FontRef<'static>> {
    ab_glyph::FontRef::try_from_slice(FONT).ok()
}

/// The size of a map's text, pixels: a 40th of its smaller side, 14 px at least, 28 at most.
pub fn text_px(w: usize, h: usize) -> f32 {
    (w.min(h) as f32 / 40.0).clamp(14.0, 28.0)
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

    /// Blends `c` into one pixel with opacity `a` (0 to 1; ignored outside).
    fn blend(&mut self, x: usize, y: usize, c: [u8; 3], a: f32) {
        if x < self.w && y < self.h {
            let i = 3 * (y * self.w + x);
            for k in 0..3 {
                let old = f32::from(self.rgb[i + k]);
                self.rgb[i + k] = (old + (f32::from(c[k]) - old) * a.clamp(0.0, 1.0)).round() as u8;
            }
        }
    }

    /// The width in pixels of `text` at `px` pixels high.
    pub fn text_width(px: f32, text: &str) -> usize {
        use ab_glyph::{Font as _, ScaleFont as _};
        let Some(f) = font() else { return 0 };
        let f = f.as_scaled(px);
        let mut w = 0.0;
        let mut last = None;
        for ch in text.chars() {
            let id = f.glyph_id(ch);
            if let Some(prev) = last {
                w += f.kern(prev, id);
            }
            w += f.h_advance(id);
            last = Some(id);
        }
        w.ceil() as usize
    }

    /// Writes `text` antialiased in the bundled font, `px` pixels high (ascent plus descent),
    /// with its top left at `(x, y)`; returns its width in pixels.
    pub fn text(&mut self, x: usize, y: usize, px: f32, text: &str, c: [u8; 3]) -> usize {
        use ab_glyph::{Font as _, ScaleFont as _, point};
        let Some(f) = font() else { return 0 };
        let f = f.as_scaled(px);
        let mut caret = x as f32;
        let mut last = None;
        for ch in text.chars() {
            let id = f.glyph_id(ch);
            if let Some(prev) = last {
                caret += f.kern(prev, id);
            }
            let glyph = id.with_scale_and_position(px, point(caret, y as f32 + f.ascent()));
            caret += f.h_advance(id);
            last = Some(id);
            if let Some(o) = f.outline_glyph(glyph) {
                let b = o.px_bounds();
                o.draw(|gx, gy, a| {
                    let (px_x, px_y) = (b.min.x + gx as f32, b.min.y + gy as f32);
                    if px_x >= 0.0 && px_y >= 0.0 {
                        self.blend(px_x as usize, px_y as usize, c, a);
                    }
                });
            }
        }
        (caret - x as f32).ceil() as usize
    }

    /// The width of [`Raster::legend`]'s panel.
    pub fn legend_width(px: f32, title: &str, entries: &[(&str, [u8; 3])]) -> usize {
        let (sw, pad) = (px.round() as usize, (px / 2.0).round() as usize);
        entries
            .iter()
            .map(|(l, _)| sw + pad + Raster::text_width(px, l))
            .chain([Raster::text_width(px, title)])
            .max()
            .unwrap_or(0)
            + 2 * pad
    }

    /// A legend panel with its top left at `(x, y)`: a title, then one bordered swatch and label
    /// per entry, on white with a black border, in text `px` high.
    pub fn legend(
        &mut self,
        x: usize,
        y: usize,
        px: f32,
        title: &str,
        entries: &[(&str, [u8; 3])],
    ) {
        let line = (px * 1.35).ceil() as usize;
        let sw = px.round() as usize;
        let pad = (px / 2.0).round() as usize;
        let width = Raster::legend_width(px, title, entries);
        let height = line * (entries.len() + 1) + 2 * pad;
        self.rect(x, y, width, height, [0, 0, 0]);
        self.rect(x + 1, y + 1, width - 2, height - 2, [255, 255, 255]);
        self.text(x + pad, y + pad, px, title, [0, 0, 0]);
        for (n, (label, c)) in entries.iter().enumerate() {
            let ty = y + pad + (n + 1) * line;
            let sy = ty + (line - sw) / 2;
            self.rect(x + pad, sy, sw, sw, [0, 0, 0]);
            self.rect(x + pad + 1, sy + 1, sw - 2, sw - 2, *c);
            self.text(x + 2 * pad + sw, ty, px, label, [0, 0, 0]);
        }
    }

    /// The map with a margin on its right, outside the data, holding (top to bottom) a north
    /// arrow, the legend (`title`, then a swatch and label per entry) and a scale bar of a round
    /// length labelled in metres; `px_per_m` is the map's scale (north up).
    pub fn framed(self, px_per_m: f64, title: &str, entries: &[(&str, [u8; 3])]) -> Raster {
        let px = text_px(self.w, self.h);
        let pad = (px / 2.0).round() as usize;
        let line = (px * 1.35).ceil() as usize;
        let th = px.ceil() as usize;
        let legend_w = Raster::legend_width(px, title, entries);
        let margin = legend_w.max(Raster::text_width(px, "100 m") + 2 * pad) + 2 * pad;
        let bar_m = [100.0, 50.0, 20.0, 10.0, 5.0, 2.0, 1.0, 0.5]
            .into_iter()
            .find(|m| m * px_per_m <= (margin - 2 * pad) as f64)
            .unwrap_or(0.5);
        let bar = ((bar_m * px_per_m) as usize).max(1);
        let arrow = 2 * th;
        let legend_h = line * (entries.len() + 1) + 2 * pad;
        let needed = pad + arrow + pad + th + 2 * pad + legend_h + 2 * pad + th + th + 2 * pad;
        let (w, h) = (self.w + margin, self.h.max(needed));
        let mut img = Raster::new(w, h, [255, 255, 255]);
        for y in 0..self.h {
            let row = 3 * y * self.w;
            img.rgb[3 * y * w..3 * y * w + 3 * self.w]
                .copy_from_slice(&self.rgb[row..row + 3 * self.w]);
        }
        // A thin line between the data and the margin.
        img.rect(self.w, 0, 1, h, [160, 160, 160]);
        let x0 = self.w + pad;
        // The north arrow: a filled triangle over an "N", centred in the margin.
        let ax = self.w + margin / 2;
        let mut y = pad;
        for k in 0..arrow {
            for dx in 0..=k / 3 {
                img.put(ax + dx, y + k, [0, 0, 0]);
                img.put(ax.saturating_sub(dx), y + k, [0, 0, 0]);
            }
        }
        y += arrow + pad / 2;
        let nw = Raster::text_width(px, "N");
        img.text(ax.saturating_sub(nw / 2), y, px, "N", [0, 0, 0]);
        y += th + 2 * pad;
        img.legend(x0, y, px, title, entries);
        y += legend_h + 2 * pad;
        // The scale bar: a bar with ticks at its ends and middle, its length below.
        let t = (px / 5.0).round().max(2.0) as usize;
        img.rect(x0, y + th / 2, bar, t, [0, 0, 0]);
        for k in 0..=2 {
            let tx = (x0 + k * bar / 2).min(x0 + bar - t);
            img.rect(tx, y, t, th / 2 + t, [0, 0, 0]);
        }
        img.text(
            x0,
            y + th / 2 + t + pad / 2,
            px,
            &format!("{bar_m} m"),
            [0, 0, 0],
        );
        img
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
/// as black squares; a legend (`k` = 0 for blind, 1, 2, 3, 4+), a scale bar and a north arrow in
/// a margin on the right, outside the data.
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
    let px = scale as f64 / v;
    mark_sensors(&mut img, space, px, sensors);
    // The legend, the north arrow and the scale bar in a margin beside the data.
    img.framed(
        px,
        "sensors that see it",
        &[
            ("0: blind spot", [140, 20, 20]),
            ("1", k_colour(1)),
            ("2", k_colour(2)),
            ("3", k_colour(3)),
            ("4 or more", k_colour(4)),
            ("no map surface", [255, 255, 255]),
            ("a sensor", [0, 0, 0]),
        ],
    )
}

/// Marks `sensors` on a top view of `space` drawn at `px` pixels a metre: black squares on
/// a white outline, so that a sensor shows on every colour.
pub fn mark_sensors(img: &mut Raster, space: &OccupancySpace, px: f64, sensors: &[Pose]) {
    let spec = space.spec();
    let r = ((px * space.voxel_m()).round() as usize * 2).max(3);
    for p in sensors {
        let x = ((p.x - spec.min[0]) * px) as isize;
        let y = (img.h as f64 - (p.y - spec.min[1]) * px) as isize;
        if x >= r as isize + 2 && y >= r as isize + 2 {
            let (x, y) = (x as usize, y as usize);
            img.rect(x - r - 2, y - r - 2, 2 * r + 4, 2 * r + 4, [255, 255, 255]);
            img.rect(x - r, y - r, 2 * r, 2 * r, [0, 0, 0]);
        }
    }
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
/// a point per mast. In WGS84 (RFC 7946), which `origin` ties the site frame to; every ring
/// closed.
pub fn sensors_geojson(
    sensors: &[SensorOut],
    origin: &Origin,
) -> features::Collection<features::SensorFeature> {
    use features::SensorFeature;
    let ll = |x: f64, y: f64| -> [f64; 2] { origin.to_wgs84(x, y) };
    let mut c = features::Collection::new(None);
    for o in sensors {
        let p = &o.pose;
        let sensor = SensorFeature::sensor(
            &o.label,
            &o.model,
            p,
            o.alone,
            o.gain,
            o.mast.map(|m| m + 1),
        );
        c.point(ll(p.x, p.y), &sensor);
        let full = o.hfov_deg >= 359.9;
        let n = 48;
        let mut ring = Vec::new();
        if !full {
            ring.push(ll(p.x, p.y));
        }
        // A disc: n points, closed by the polygon; a sector: its arc between the centre.
        for k in 0..=n - usize::from(full) {
            let a = if full {
                std::f64::consts::TAU * k as f64 / n as f64
            } else {
                (p.yaw_deg + o.hfov_deg * (k as f64 / n as f64 - 0.5)).to_radians()
            };
            ring.push(ll(p.x + o.range_m * a.cos(), p.y + o.range_m * a.sin()));
        }
        let fov = SensorFeature::FieldOfView {
            label: o.label.clone(),
            range_m: o.range_m,
            hfov_deg: o.hfov_deg,
        };
        c.polygon(ring, &fov);
    }
    // Each mast at its first sensor, with how many it holds.
    let mut masts: Vec<(usize, [f64; 2])> = Vec::new();
    for o in sensors {
        if let Some(m) = o.mast
            && !masts.iter().any(|x| x.0 == m)
        {
            masts.push((m, [o.pose.x, o.pose.y]));
        }
    }
    for (m, p) in masts {
        let on = sensors.iter().filter(|o| o.mast == Some(m)).count();
        c.point(
            ll(p[0], p[1]),
            &SensorFeature::Mast {
                mast: m + 1,
                sensors: on,
            },
        );
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::SpaceSpec;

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
    fn the_bundled_font_has_every_glyph_the_maps_write() {
        use ab_glyph::Font as _;
        let f = font().unwrap();
        for ch in (' '..='~').chain(['°', '±', '×', '–', '—', '≤', '≥']) {
            assert_ne!(f.glyph_id(ch).0, 0, "no glyph for {ch:?}");
        }
    }

    /// Rows and columns of `img` holding a pixel darker than mid grey.
    fn ink(img: &Raster) -> (usize, usize) {
        let dark = |x: usize, y: usize| img.rgb[3 * (y * img.w + x)] < 128;
        let rows = (0..img.h)
            .filter(|&y| (0..img.w).any(|x| dark(x, y)))
            .count();
        let cols = (0..img.w)
            .filter(|&x| (0..img.h).any(|y| dark(x, y)))
            .count();
        (rows, cols)
    }

    #[test]
    fn map_text_is_12_px_or_more_antialiased_in_the_font() {
        for (w, h) in [(16, 16), (200, 300), (900, 900), (4096, 4096)] {
            assert!(text_px(w, h) >= 14.0, "{w} x {h}");
        }
        let mut img = Raster::new(120, 40, [255; 3]);
        let width = img.text(2, 2, 14.0, "N 50 m", [0, 0, 0]);
        assert_eq!(width, Raster::text_width(14.0, "N 50 m"));
        let (rows, cols) = ink(&img);
        // DejaVu Sans' capitals are 0.73 em: 10 px of a 14 px line.
        assert!((9..=12).contains(&rows), "{rows} rows of ink");
        assert!(
            cols > 25 && cols <= width,
            "{cols} columns of ink, width {width}"
        );
        // Antialiased: edge pixels are grey, not only black and white.
        assert!(img.rgb.iter().any(|&v| (40..215).contains(&v)));
    }

    #[test]
    fn every_class_of_the_coverage_map_has_a_swatch_even_when_absent() {
        let spec = SpaceSpec {
            min: [0.0; 3],
            max: [80.0, 80.0, 4.0],
            voxel_m: 0.4,
        };
        let space = OccupancySpace::empty(spec).unwrap();
        let counts = vec![0u8; space.voxel_count()];
        let img = coverage_map(&space, &counts, &[]);
        for c in [
            [140, 20, 20],
            k_colour(1),
            k_colour(2),
            k_colour(3),
            k_colour(4),
        ] {
            let found = img.rgb.chunks(3).any(|p| p == c);
            assert!(found, "no swatch of {c:?}");
        }
    }

    #[test]
    fn the_legend_scale_and_arrow_sit_outside_the_data() {
        let spec = SpaceSpec {
            min: [0.0; 3],
            max: [80.0, 20.0, 4.0],
            voxel_m: 0.4,
        };
        let space = OccupancySpace::empty(spec).unwrap();
        // Every column seen once: the data is yellow wherever nothing is drawn over it.
        let img = coverage_map(&space, &vec![1u8; space.voxel_count()], &[]);
        let (data_w, data_h) = (200 * 4, 50 * 4);
        assert!(img.w > data_w && img.h >= data_h, "{} x {}", img.w, img.h);
        for y in 0..data_h {
            for x in 0..data_w {
                let i = 3 * (y * img.w + x);
                assert_eq!(
                    img.rgb[i..i + 3],
                    k_colour(1),
                    "pixel ({x}, {y}) drawn over"
                );
            }
        }
    }

    #[test]
    fn a_pcd_in_utm_keeps_millimetres_relative_to_its_stated_offset() {
        // A 40 x 40 m space at UTM 35N coordinates (Helsinki): F 4 alone would round to 0.5 m.
        let spec = SpaceSpec {
            min: [385_000.3, 6_672_000.7, 10.0],
            max: [385_040.3, 6_672_040.7, 14.0],
            voxel_m: 0.4,
        };
        let space = OccupancySpace::empty(spec).unwrap();
        assert_eq!(pcd_offset(&space), [385_000.0, 6_672_000.0, 10.0]);
        let mut counts = vec![0u8; space.voxel_count()];
        counts[0] = 1;
        *counts.last_mut().unwrap() = 2;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("c.pcd");
        write_coverage_pcd(&path, &space, &counts).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        let text = String::from_utf8_lossy(&bytes);
        assert!(text.contains("# offset 385000 6672000 10: x y z are site coordinates minus this"));
        let cloud = crate::map::read_map(&path).unwrap();
        assert_eq!(cloud.points.len(), 2);
        let first = [385_000.5, 6_672_000.9, 10.2];
        let last = [385_040.1, 6_672_040.5, 13.8];
        for (p, want) in cloud.points.iter().zip([first, last]) {
            for i in 0..3 {
                let site = p[i] + pcd_offset(&space)[i];
                assert!(
                    (site - want[i]).abs() < 1e-3,
                    "{p:?} + offset against {want:?}"
                );
            }
        }
        // A local frame stays as it is.
        let local = OccupancySpace::empty(SpaceSpec {
            min: [-80.0, -36.0, -1.0],
            max: [80.0, 36.0, 9.0],
            voxel_m: 0.4,
        })
        .unwrap();
        assert_eq!(pcd_offset(&local), [0.0; 3]);
    }

    #[test]
    fn frame_names_are_ros_names() {
        assert_eq!(frame_name("GA #1"), "ga_1");
        assert_eq!(frame_name("on a pole (2)"), "on_a_pole_2");
        assert_eq!(frame_name("1st"), "sensor_1st");
        assert_eq!(frame_name("##"), "sensor_");
    }
}
