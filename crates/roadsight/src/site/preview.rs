//! A top-view preview of a site as a PNG: buildings by height, trees, roads to cover, mount
//! candidates, with a legend, a scale bar and a north arrow (north is up) beside the picture.

use std::path::Path;

use super::Site;
use crate::Result;
use crate::objective::coverage::inside;

/// Renders `site` (a square of side `2 radius_m` around `centre`) at `px_per_m` and writes it
/// to `path` atomically.
///
/// # Errors
/// [`Error::Io`](crate::Error::Io) when the file cannot be written.
pub fn write_preview(
    site: &Site,
    centre: [f64; 2],
    radius_m: f64,
    px_per_m: f64,
    path: &Path,
) -> Result<()> {
    let [cx, cy] = centre;
    let size = ((2.0 * radius_m * px_per_m).ceil() as usize).clamp(16, 4096);
    let scale = size as f64 / (2.0 * radius_m);
    let to_px = |x: f64, y: f64| -> Option<(usize, usize)> {
        let px = ((x - cx + radius_m) * scale).floor();
        let py = ((radius_m - y + cy) * scale).floor();
        (px >= 0.0 && py >= 0.0 && (px as usize) < size && (py as usize) < size)
            .then_some((px as usize, py as usize))
    };
    let mut img = crate::results::Raster::new(size, size, [235, 235, 235]);
    // Roads: each polygon over the pixels of its bounding box.
    for r in &site.roads {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in r {
            for a in 0..2 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        let px0 = ((lo[0] - cx + radius_m) * scale).floor().max(0.0) as usize;
        let px1 = (((hi[0] - cx + radius_m) * scale).ceil().max(0.0) as usize).min(size);
        let py0 = ((radius_m - hi[1] + cy) * scale).floor().max(0.0) as usize;
        let py1 = (((radius_m - lo[1] + cy) * scale).ceil().max(0.0) as usize).min(size);
        for py in py0..py1 {
            for px in px0..px1 {
                let x = cx + (px as f64 + 0.5) / scale - radius_m;
                let y = cy + radius_m - (py as f64 + 0.5) / scale;
                if inside(r, [x, y]) {
                    img.put(px, py, [250, 222, 140]);
                }
            }
        }
    }
    // The highest point per pixel decides its colour.
    let mut top = vec![f64::NEG_INFINITY; size * size];
    let mut class = vec![0u8; size * size];
    for (p, &c) in site.points.iter().zip(&site.classes) {
        if c == 2 {
            continue;
        }
        if let Some((px, py)) = to_px(p[0], p[1])
            && p[2] > top[py * size + px]
        {
            top[py * size + px] = p[2];
            class[py * size + px] = c;
        }
    }
    let hmax = top.iter().copied().fold(1.0f64, f64::max);
    let mut shown = [false; 256];
    for i in 0..size * size {
        let c = match class[i] {
            6 => {
                let v = (200.0 - 140.0 * (top[i] / hmax)).clamp(40.0, 200.0) as u8;
                [v, v, v.saturating_add(10)]
            }
            17 => [150, 130, 120],
            5 => [70, 150, 70],
            9 => [120, 160, 220],
            11 => [250, 222, 140],
            64 => [110, 70, 40],
            _ => continue,
        };
        shown[usize::from(class[i])] = true;
        img.put(i % size, i / size, c);
    }
    // Mount candidates as red squares.
    let r = ((0.8 * scale).ceil() as isize).max(2);
    for m in &site.mounts {
        if let Some((px, py)) = to_px(m.position[0], m.position[1]) {
            for dy in -r..=r {
                for dx in -r..=r {
                    let (x, y) = (px as isize + dx, py as isize + dy);
                    if x >= 0 && y >= 0 && (x as usize) < size && (y as usize) < size {
                        img.put(x as usize, y as usize, [220, 20, 20]);
                    }
                }
            }
        }
    }
    // The legend: what the picture shows, each with its swatch.
    let mut entries = vec![("ground", [235, 235, 235])];
    for (class, label, c) in [
        (6, "building (darker is taller)", [120, 120, 130]),
        (17, "bridge", [150, 130, 120]),
        (5, "tree", [70, 150, 70]),
        (9, "water", [120, 160, 220]),
        (64, "pole or other object", [110, 70, 40]),
    ] {
        if shown[class] {
            entries.push((label, c));
        }
    }
    if !site.roads.is_empty() || shown[11] {
        entries.push(("road", [250, 222, 140]));
    }
    if !site.mounts.is_empty() {
        entries.push(("mount candidate", [220, 20, 20]));
    }
    // The legend, a north arrow and a scale bar in a margin beside the picture.
    img.framed(scale, "legend", &entries).write_png(path)
}
