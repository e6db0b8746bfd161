//! The files people open, written next to `result.json` by `optimize` (and skipped with
//! `--no-report`): `report.html` (self-contained: summary, sensor table, convergence, coverage
//! map, 3D view; with `[traffic]` the road users seen, per frame and in a 3D view of the
//! frame that lost the most), `coverage.png` and `sensor_N.png`, `traffic.png` (p(v)), `coverage.ply` and `coverage.pcd`,
//! `sensors.geojson`, `sensors.csv`, and the ROS 2 static transforms
//! (`static_transforms.launch.py`, `static_transforms.yaml`).

use std::fmt::Write as _;
use std::path::Path;

use crate::grid::OccupancySpace;
use crate::objective::{Beams, Evaluator};
use crate::results::{self, SensorOut};
use crate::scenario::Scenario;
use crate::{Error, Result};
use base64::Engine as _;

use super::text::thousands;

/// The 3D viewer: three.js and orbit controls, bundled once by esbuild from `viewer/`
/// (`npm ci && npm run build`); committed, so `cargo build` never runs npm.
const VIEWER_JS: &str = include_str!("../../assets/viewer.js");

/// The most voxels the 3D view draws (every n-th beyond it).
const VIEW_POINTS: usize = 400_000;

/// What a report shows.
pub struct Report<'a> {
    /// The command, e.g. `optimize examples/helsinki/kim.toml`.
    pub title: String,
    /// Summary lines.
    pub summary: Vec<String>,
    /// The sensors, with their beams.
    pub sensors: Vec<(SensorOut, &'a Beams)>,
    /// Convergence: per searched sensor, its label and (best, mean) per generation or epoch.
    pub series: Vec<(String, Vec<(f64, f64)>)>,
    /// The score's name: "LO", "covered m2".
    pub value_name: &'static str,
    /// The convergence plot's axes: its steps ("generation", "sensors added") and what it
    /// plots ("LO", "target covered, %").
    pub axes: [&'static str; 2],
    /// More HTML after the sensor table (the sweep's or the comparison's tables).
    pub extra_html: String,
}

/// Markdown with pipe tables (as `sweep.md` and `compare.md` are written) as HTML: `#`
/// headings, tables, and paragraphs.
pub fn markdown_tables(md: &str) -> String {
    let mut html = String::new();
    let mut in_table = false;
    for line in md.lines() {
        let t = line.trim();
        if t.starts_with('|') {
            let cells: Vec<&str> = t.trim_matches('|').split('|').map(str::trim).collect();
            if cells
                .iter()
                .all(|c| c.chars().all(|ch| ch == '-' || ch == ':') && !c.is_empty())
            {
                continue;
            }
            let tag = if in_table { "td" } else { "th" };
            if !in_table {
                html += "<table>";
                in_table = true;
            }
            html += "<tr>";
            for c in cells {
                let _ = write!(html, "<{tag}>{}</{tag}>", escape(c));
            }
            html += "</tr>";
            continue;
        }
        if in_table {
            html += "</table>\n";
            in_table = false;
        }
        if let Some(h) = t.strip_prefix('#') {
            let _ = writeln!(
                html,
                "<h3>{}</h3>",
                escape(h.trim_start_matches('#').trim())
            );
        } else if !t.is_empty() {
            let _ = writeln!(html, "<p>{}</p>", escape(t));
        }
    }
    if in_table {
        html += "</table>\n";
    }
    html
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The 3D view's legend: a bordered swatch for every class. (The coverage map carries its own,
/// drawn into the PNG, so that it travels with the file.)
fn legend() -> String {
    let hex = |c: [u8; 3]| format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]);
    let classes = [
        (
            hex(results::k_colour(0)),
            "k = 0: a map voxel no sensor reaches",
        ),
        (hex(results::k_colour(1)), "k = 1: seen by one sensor"),
        (hex(results::k_colour(2)), "k = 2"),
        (hex(results::k_colour(3)), "k = 3"),
        (hex(results::k_colour(4)), "k = 4 or more"),
        (
            "#d01010".to_string(),
            "a sensor (sphere) and its range (ring)",
        ),
    ];
    let mut s = String::from("<ul style=\"list-style:none;padding:0;font-size:14px\">");
    for (colour, what) in classes {
        let _ = write!(
            s,
            "<li><span style=\"display:inline-block;width:14px;height:14px;border:1px solid #333;\
             background:{colour};vertical-align:middle;margin-right:8px\"></span>{}</li>",
            escape(what)
        );
    }
    s += "</ul>";
    s
}

/// Round steps for `n` ticks over `lo ..= hi`: 1, 2 or 5 times a power of ten.
fn nice_step(lo: f64, hi: f64, n: f64) -> f64 {
    let raw = ((hi - lo) / n).max(f64::MIN_POSITIVE);
    let p = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|k| k * p)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * p)
}

/// A tick label: thousands separated, with the decimals `step` needs.
fn tick_label(v: f64, step: f64) -> String {
    if step >= 1.0 {
        thousands(v.round().max(0.0) as usize)
    } else {
        let d = (-step.log10()).ceil().clamp(1.0, 6.0) as usize;
        format!("{v:.d$}")
    }
}

/// An SVG line plot of each series' best (solid) and, where it differs, mean (dashed): ticks
/// and labels on both axes, the axes' titles, and the legend below the plot, outside the data.
fn convergence_svg(series: &[(String, Vec<(f64, f64)>)], axes: [&str; 2]) -> String {
    let [x_name, y_name] = axes;
    let two_lines = series.iter().any(|s| s.1.iter().any(|p| p.0 != p.1));
    let (w, right, top, plot_h) = (760.0, 20.0, 14.0, 250.0);
    let legend_top = top + plot_h + 52.0;
    let h = legend_top + 18.0 * series.len() as f64 + 8.0;
    let n = series.iter().map(|s| s.1.len()).max().unwrap_or(0);
    let values = || {
        series
            .iter()
            .flat_map(|s| s.1.iter().flat_map(|p| [p.0, p.1]))
    };
    let (mut lo, mut hi) = (
        values().fold(f64::INFINITY, f64::min),
        values().fold(f64::NEG_INFINITY, f64::max),
    );
    if !(lo.is_finite() && hi.is_finite()) {
        (lo, hi) = (0.0, 1.0);
    }
    if hi - lo < 1e-9 {
        (lo, hi) = (lo - 1.0, hi + 1.0);
    }
    let step = nice_step(lo, hi, 5.0);
    let (lo, hi) = ((lo / step).floor() * step, (hi / step).ceil() * step);
    // The left margin holds the widest tick label (7.5 px a character at 13 px) beside the
    // axis name, so that "2,260,000" does not run into "LO".
    let widest = (0..)
        .map(|k| lo + k as f64 * step)
        .take_while(|v| *v <= hi + step * 1e-6)
        .map(|v| tick_label(v, step).chars().count())
        .max()
        .unwrap_or(1);
    let left = (34.0 + 7.5 * widest as f64).max(60.0);
    let bottom = top + plot_h;
    let last = (n.max(2) - 1) as f64;
    let x = |i: f64| left + (w - left - right) * i / last;
    let y = |v: f64| bottom - plot_h * (v - lo) / (hi - lo);
    let colours = [
        "#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
    ];
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" role=\"img\" \
         font-family=\"system-ui, sans-serif\" font-size=\"13\">\
         <rect width=\"{w}\" height=\"{h}\" fill=\"#fff\"/>"
    );
    // The y axis: gridlines and labels at round values.
    let mut v = lo;
    while v <= hi + step * 1e-6 {
        let _ = write!(
            s,
            "<line x1=\"{left}\" y1=\"{yv:.1}\" x2=\"{}\" y2=\"{yv:.1}\" stroke=\"#e4e4e4\"/>\
             <text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>",
            w - right,
            left - 6.0,
            y(v) + 4.0,
            tick_label(v, step),
            yv = y(v),
        );
        v += step;
    }
    // The x axis: integer steps.
    let xstep = nice_step(0.0, last, 8.0).max(1.0);
    let mut i = 0.0;
    while i <= last + 1e-9 {
        let _ = write!(
            s,
            "<line x1=\"{xi:.1}\" y1=\"{bottom}\" x2=\"{xi:.1}\" y2=\"{}\" stroke=\"#000\"/>\
             <text x=\"{xi:.1}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
            bottom + 5.0,
            bottom + 20.0,
            i as usize,
            xi = x(i),
        );
        i += xstep;
    }
    let _ = write!(
        s,
        "<line x1=\"{left}\" y1=\"{bottom}\" x2=\"{}\" y2=\"{bottom}\" stroke=\"#000\"/>\
         <line x1=\"{left}\" y1=\"{top}\" x2=\"{left}\" y2=\"{bottom}\" stroke=\"#000\"/>\
         <text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\
         <text transform=\"translate(16 {}) rotate(-90)\" text-anchor=\"middle\">{}</text>",
        w - right,
        (left + w - right) / 2.0,
        bottom + 40.0,
        escape(x_name),
        top + plot_h / 2.0,
        escape(y_name),
    );
    for (k, (label, pts)) in series.iter().enumerate() {
        let c = colours[k % colours.len()];
        let lines: &[(usize, &str)] = if two_lines {
            &[(0, ""), (1, " stroke-dasharray=\"5 4\"")]
        } else {
            &[(0, "")]
        };
        for &(which, dash) in lines {
            let line: Vec<String> = pts
                .iter()
                .enumerate()
                .map(|(i, p)| {
                    let v = if which == 0 { p.0 } else { p.1 };
                    format!("{:.1},{:.1}", x(i as f64), y(v))
                })
                .collect();
            let _ = write!(
                s,
                "<polyline fill=\"none\" stroke=\"{c}\" stroke-width=\"1.8\"{dash} points=\"{}\"/>",
                line.join(" ")
            );
        }
        let ly = legend_top + 18.0 * k as f64;
        let _ = write!(
            s,
            "<line x1=\"{left}\" y1=\"{ly}\" x2=\"{}\" y2=\"{ly}\" stroke=\"{c}\" stroke-width=\"2.5\"/>\
             <text x=\"{}\" y=\"{}\">{}{}</text>",
            left + 26.0,
            left + 34.0,
            ly + 4.5,
            escape(label),
            if two_lines {
                ": best so far (solid), population mean (dashed)"
            } else {
                ""
            }
        );
    }
    s += "</svg>";
    s
}

/// The 3D view's data: the weighted voxels (coloured by how many sensors see them, grey for
/// none), every `n`-th past [`VIEW_POINTS`], relative to the site's centre; and the sensors.
fn view_data(space: &OccupancySpace, counts: &[u8], sensors: &[(SensorOut, &Beams)]) -> ViewData {
    let weighted = space.weighted_count();
    let step = weighted.div_ceil(VIEW_POINTS).max(1);
    let voxels = (0..space.voxel_count())
        .filter(|&i| space.is_weighted(i))
        .enumerate()
        .filter(|(n, _)| n % step == 0)
        .map(|(_, i)| (space.centre(space.voxel(i)), results::k_colour(counts[i])));
    view_json(space, voxels, sensors)
}

/// The 3D viewer's data for `points` (site metres, each with its colour), relative to the
/// site's centre, and the sensors.
fn view_json(
    space: &OccupancySpace,
    points: impl Iterator<Item = ([f64; 3], [u8; 3])>,
    sensors: &[(SensorOut, &Beams)],
) -> ViewData {
    let spec = space.spec();
    let v = spec.voxel_m;
    let [w, d, _] = space.dims();
    let centre = [
        spec.min[0] + 0.5 * w as f64 * v,
        spec.min[1] + 0.5 * d as f64 * v,
    ];
    let (mut pos, mut col) = (Vec::new(), Vec::new());
    let (mut zlo, mut zhi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (q, colour) in points {
        let p = [q[0] - centre[0], q[1] - centre[1], q[2]];
        zlo = zlo.min(p[2]);
        zhi = zhi.max(p[2]);
        for q in p {
            pos.extend_from_slice(&(q as f32).to_le_bytes());
        }
        col.extend_from_slice(&colour);
    }
    let b64 = |b: &[u8]| base64::engine::general_purpose::STANDARD.encode(b);
    let span = (w.max(d) as f64 * v).max(10.0);
    let zc = if zlo.is_finite() {
        0.5 * (zlo + zhi)
    } else {
        0.0
    };
    ViewData {
        positions: b64(&pos),
        colours: b64(&col),
        voxel: v,
        centre: [0.0, 0.0, zc],
        span,
        sensors: sensors
            .iter()
            .map(|(s, _)| ViewSensor {
                label: s.label.clone(),
                x: s.pose.x - centre[0],
                y: s.pose.y - centre[1],
                z: s.pose.z,
                ground: space.ground_z(s.pose.x, s.pose.y),
                yaw: s.pose.yaw_deg,
                hfov: s.hfov_deg,
                range: s.range_m.min(span),
            })
            .collect(),
    }
}

/// What the report's 3D viewer (its script) reads: the points, relative to the site's centre,
/// and the sensors.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ViewData {
    /// The points' x, y, z as little-endian `f32`, base64.
    pub positions: String,
    /// Their colours, RGB bytes, base64.
    pub colours: String,
    /// The voxel edge, m (the points' size).
    pub voxel: f64,
    /// Where the camera looks: the points' middle height over the site's centre.
    pub centre: [f64; 3],
    /// The site's larger side, m (at least 10).
    pub span: f64,
    /// The sensors.
    pub sensors: Vec<ViewSensor>,
}

impl ViewData {
    /// As JSON for a `<script>` element (`</` escaped).
    pub fn to_script(&self) -> String {
        serde_json::to_string(self)
            .unwrap_or_default()
            .replace("</", "<\\/")
    }
}

/// A sensor in [`ViewData`].
#[derive(Debug, Clone, serde::Serialize)]
pub struct ViewSensor {
    /// Its label.
    pub label: String,
    /// Its position relative to the site's centre, m.
    pub x: f64,
    /// y, m.
    pub y: f64,
    /// Its height, m.
    pub z: f64,
    /// The ground's height below it, m (its mast's foot).
    pub ground: f64,
    /// Its yaw, degrees.
    pub yaw: f64,
    /// Its horizontal field of view, degrees.
    pub hfov: f64,
    /// Its range, m, at most the span.
    pub range: f64,
}

/// The colours of the sensors' simulated points in the frame view (none green or red, the
/// colours of the road users seen and missed).
const SENSOR_COLOURS: [[u8; 3]; 6] = [
    [31, 119, 180],
    [255, 127, 14],
    [148, 103, 189],
    [140, 86, 75],
    [23, 190, 207],
    [227, 119, 194],
];

/// The colours of the traffic heat map, by p(v): its bins' upper ends and colours.
const P_BINS: [(f64, [u8; 3], &str); 4] = [
    (0.01, [254, 224, 139], "p up to 1 %"),
    (0.05, [253, 174, 97], "1 to 5 %"),
    (0.2, [244, 109, 67], "5 to 20 %"),
    (1.0, [165, 0, 38], "over 20 %"),
];

/// The top view of p(v) over all classes: each column coloured by its largest p, light grey
/// where the map has a surface and no road user came, and the sensors.
fn traffic_map(
    space: &OccupancySpace,
    p: &[f64],
    sensors: &[crate::sensor::Pose],
) -> results::Raster {
    let [w, d, h] = space.dims();
    let scale = (900 / w.max(d)).clamp(1, 8);
    let mut img = results::Raster::new(w * scale, d * scale, [255, 255, 255]);
    for j in 0..d {
        for i in 0..w {
            let c = match p[j * w + i] {
                q if q > 0.0 => P_BINS
                    .iter()
                    .find(|b| q <= b.0)
                    .map_or(P_BINS[3].1, |b| b.1),
                _ if (0..h).any(|z| space.is_weighted(space.index([i, j, z]))) => [215, 215, 215],
                _ => continue,
            };
            img.rect(i * scale, (d - 1 - j) * scale, scale, scale, c);
        }
    }
    let px = scale as f64 / space.voxel_m();
    results::mark_sensors(&mut img, space, px, sensors);
    let mut entries: Vec<(&str, [u8; 3])> = P_BINS.iter().map(|b| (b.2, b.1)).collect();
    entries.push(("no road user", [215, 215, 215]));
    entries.push(("a sensor", [0, 0, 0]));
    img.framed(px, "frames occupied, p(v)", &entries)
}

/// Per frame, the road users seen (green) and missed (red) as stacked bars.
fn per_frame_svg(per_frame: &[super::outputs::FrameSeen]) -> String {
    let (w, left, right, top, plot_h) = (760.0, 60.0, 20.0, 14.0, 200.0);
    let bottom = top + plot_h;
    let most = per_frame.iter().map(|f| f.pairs).max().unwrap_or(0).max(1) as f64;
    let step = nice_step(0.0, most, 4.0);
    let hi = (most / step).ceil() * step;
    let n = per_frame.len().max(1) as f64;
    let bar = (w - left - right) / n;
    let y = |v: f64| bottom - plot_h * v / hi;
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{}\" font-size=\"13\">",
        bottom + 60.0
    );
    let mut t = 0.0;
    while t <= hi + 1e-9 {
        let _ = write!(
            s,
            "<line x1=\"{left}\" x2=\"{}\" y1=\"{0:.1}\" y2=\"{0:.1}\" stroke=\"#ddd\"/><text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>",
            w - right,
            left - 6.0,
            y(t) + 4.0,
            tick_label(t, step),
        );
        t += step;
    }
    for (k, f) in per_frame.iter().enumerate() {
        let (all, seen) = (f.pairs, f.seen);
        let x = left + bar * k as f64;
        let _ = write!(
            s,
            "<rect x=\"{x:.2}\" y=\"{:.2}\" width=\"{:.2}\" height=\"{:.2}\" fill=\"#2ca02c\"/><rect x=\"{x:.2}\" y=\"{:.2}\" width=\"{:.2}\" height=\"{:.2}\" fill=\"#d62728\"/>",
            y(seen as f64),
            bar.max(0.5),
            bottom - y(seen as f64),
            y(all as f64),
            bar.max(0.5),
            y(seen as f64) - y(all as f64),
        );
    }
    let first = per_frame.first().map_or(0, |f| f.frame);
    let last = per_frame.last().map_or(0, |f| f.frame);
    let _ = write!(
        s,
        "<line x1=\"{left}\" x2=\"{right_x}\" y1=\"{bottom}\" y2=\"{bottom}\" stroke=\"#444\"/>\
         <text x=\"{left}\" y=\"{ticks}\">frame {first}</text><text x=\"{right_x}\" y=\"{ticks}\" text-anchor=\"end\">frame {last}</text>\
         <text x=\"{mid}\" y=\"{ticks}\" text-anchor=\"middle\">frame</text>\
         <rect x=\"{left}\" y=\"{key}\" width=\"12\" height=\"12\" fill=\"#2ca02c\"/><text x=\"{seen_x}\" y=\"{key_text}\">seen</text>\
         <rect x=\"{missed_box}\" y=\"{key}\" width=\"12\" height=\"12\" fill=\"#d62728\"/><text x=\"{missed_x}\" y=\"{key_text}\">missed</text>\
         <text transform=\"translate(14 {axis_y}) rotate(-90)\" text-anchor=\"middle\">road users</text></svg>",
        right_x = w - right,
        ticks = bottom + 16.0,
        mid = 0.5 * (left + w - right),
        key = bottom + 30.0,
        key_text = bottom + 40.0,
        seen_x = left + 16.0,
        missed_box = left + 70.0,
        missed_x = left + 86.0,
        axis_y = top + 0.5 * plot_h,
    );
    s
}

/// The report's traffic section and its file, when the scenario has `[traffic]`: the heat
/// map of p(v), the road users seen and missed per frame, and a 3D view of the frame that
/// lost the most, its boxes coloured seen or missed.
fn traffic_section(
    out: &Path,
    sc: &Scenario,
    space: &OccupancySpace,
    sensors: &[(SensorOut, &Beams)],
) -> Result<Option<(String, Vec<u8>, String)>> {
    let Some(model) = super::traffic::load(sc, space)? else {
        return Ok(None);
    };
    let pairs: Vec<(&Beams, crate::sensor::Pose)> =
        sensors.iter().map(|(s, b)| (*b, s.pose)).collect();
    let t = super::traffic::summarize(sc.traversal, Some(sc), space, &model, &pairs);
    let poses: Vec<crate::sensor::Pose> = sensors.iter().map(|(s, _)| s.pose).collect();
    let png = traffic_map(space, &model.occupancy.top_view(space), &poses)
        .png()
        .map_err(|e| {
            Error::io(
                out.join("traffic.png"),
                std::io::Error::other(e.to_string()),
            )
        })?;
    let scene = &model.scene;
    // The frame that lost the most road users (the first of equals).
    let worst = (0..t.per_frame.len()).fold(None::<usize>, |best, f| {
        let missed = |f: usize| t.per_frame[f].pairs - t.per_frame[f].seen;
        match best {
            Some(b) if missed(b) >= missed(f) => Some(b),
            _ => Some(f),
        }
    });
    let r = &t.road_users;
    let mut html = format!(
        "<h2>Road users</h2><p>{} of {} (frame, road user) pairs seen ({:.1} %), {} by two or more sensors, over {} frames of <code>{}</code>; traffic entropy covered: {:.1} of {:.1} bits.</p>",
        thousands(r.seen),
        thousands(r.pairs),
        100.0 * r.seen_fraction,
        thousands(r.seen_by_two_or_more),
        t.frames,
        escape(&t.source.display().to_string()),
        t.traffic_entropy_bits,
        t.traffic_entropy_total_bits,
    );
    html += "<table><tr><th>class</th><th>pairs</th><th>seen</th><th>seen %</th></tr>";
    for (c, v) in &r.by_class {
        let _ = write!(
            html,
            "<tr><td>{c}</td><td>{}</td><td>{}</td><td>{:.1}</td></tr>",
            thousands(v.pairs),
            thousands(v.seen),
            100.0 * v.seen as f64 / v.pairs.max(1) as f64
        );
    }
    html += "</table>";
    let _ = write!(
        html,
        "<h3>Where road users are</h3><p>Top view, north up: each column coloured by the largest fraction of frames in which a road user's box holds one of its voxels (all classes).</p>         <img alt=\"traffic occupancy map\" src=\"data:image/png;base64,{}\">\
         <h3>Seen and missed, per frame</h3>{}",
        base64::engine::general_purpose::STANDARD.encode(&png),
        per_frame_svg(&t.per_frame),
    );
    let mut frame_data = String::new();
    if let Some(f) = worst {
        let super::outputs::FrameSeen {
            frame,
            pairs: all,
            seen,
        } = t.per_frame[f];
        let _ = write!(
            html,
            "<p>Frame {frame} lost the most: {} of its {all} road users missed.</p>\
             <h3>3D view of frame {frame}</h3><p>What the sensors' beams would return in this frame              (<code>roadsight simulate</code>): each sensor's points in its colour ({legend}); the frame's road users'              voxels green where seen and red where missed.</p><div id=\"frame-view\" class=\"view\"></div>",
            all - seen,
            legend = sensors
                .iter()
                .enumerate()
                .map(|(k, (o, _))| {
                    let [r, g, b] = SENSOR_COLOURS[k % SENSOR_COLOURS.len()];
                    format!(
                        "<span style=\"color:rgb({r},{g},{b})\">&#9632;</span> {}",
                        escape(&o.label)
                    )
                })
                .collect::<Vec<_>>()
                .join(", "),
        );
        let first = scene.first_pair[f];
        let boxes = &scene.traffic.frames[f].boxes;
        let mut points: Vec<([f64; 3], [u8; 3])> = Vec::new();
        for (k, (o, beams)) in sensors.iter().enumerate() {
            let pose = &o.pose;
            let mut bufs = crate::traffic::seen::prepared(
                space,
                sc.traversal,
                crate::raycast::Kernel::from_env(),
                beams,
                pose,
            );
            let mut scan = crate::simulate::Scan::default();
            crate::simulate::scan_frame(boxes, beams, pose, &mut bufs, &mut scan, None, None);
            let r = pose.world_from_sensor();
            let colour = SENSOR_COLOURS[k % SENSOR_COLOURS.len()];
            let step = (scan.xyz.len() * sensors.len())
                .div_ceil(VIEW_POINTS / 2)
                .max(1);
            for (n, (p, l)) in scan.xyz.iter().zip(&scan.label).enumerate() {
                // Every point on a road user; the static ones thinned to fit.
                if *l == 0 && n % step != 0 {
                    continue;
                }
                let d =
                    crate::sensor::rotate(&r, [f64::from(p[0]), f64::from(p[1]), f64::from(p[2])]);
                points.push(([pose.x + d[0], pose.y + d[1], pose.z + d[2]], colour));
            }
        }
        let mut inside = Vec::new();
        for (k, b) in boxes.iter().enumerate() {
            inside.clear();
            crate::traffic::occupancy::voxels_in(space, b, &mut inside);
            let c = if t.pair_seen[first + k] {
                [30, 160, 60]
            } else {
                [215, 40, 40]
            };
            points.extend(
                inside
                    .iter()
                    .map(|&v| (space.centre(space.voxel(v as usize)), c)),
            );
        }
        frame_data = view_json(space, points.into_iter(), sensors).to_script();
    }
    Ok(Some((html, png, frame_data)))
}

/// The beams of the scenario's model called `name` (a preset when no entry has it).
pub fn beams_of(sc: &Scenario, name: &str) -> Result<Beams> {
    match sc.sensors.iter().find(|s| s.model.name == name) {
        Some(s) => Ok(Beams::new(&s.model)),
        None => Ok(Beams::new(&crate::sensor::preset(name)?)),
    }
}

/// A [`SensorOut`] with the range and field of view of the scenario's model called `model`.
pub fn sensor_out(
    sc: &Scenario,
    label: &str,
    model: &str,
    pose: crate::sensor::Pose,
    alone: f64,
    gain: f64,
    mast: Option<usize>,
) -> SensorOut {
    let m = sc
        .sensors
        .iter()
        .find(|s| s.model.name == model)
        .map(|s| &s.model);
    SensorOut {
        label: label.to_string(),
        model: model.to_string(),
        pose,
        range_m: m.map_or(100.0, |m| m.range_m),
        hfov_deg: m.map_or(360.0, |m| m.horizontal_fov_deg()),
        alone,
        gain,
        mast,
    }
}

/// Sensors scored by LO (or surface): each `(label, model, pose)` with what it sees alone and
/// its gain (`r.alone[i]`, `r.gain[i]`), beside its beams.
pub fn scored<'a, 'b>(
    sc: &Scenario,
    sensors: impl Iterator<Item = (&'b str, &'b str, crate::sensor::Pose)>,
    alone: &[usize],
    gain: &[usize],
    beams: &'a [Beams],
) -> Vec<(SensorOut, &'a Beams)> {
    sensors
        .enumerate()
        .map(|(i, (label, model, pose))| {
            let s = sensor_out(
                sc,
                label,
                model,
                pose,
                alone[i] as f64,
                gain[i] as f64,
                None,
            );
            (s, &beams[i])
        })
        .collect()
}

/// Writes the report unless the context turns reports off (`--no-report`), and says where it
/// is.
pub fn write_and_say(
    ctx: &super::Ctx<'_>,
    out: &Path,
    sc: &Scenario,
    space: &OccupancySpace,
    rep: &Report<'_>,
) -> Result<String> {
    if !ctx.reports {
        return Ok(String::new());
    }
    let files = write(out, sc, space, rep, ctx.clouds)?;
    let (geojson, note) = if sc.origin.is_some() {
        ("sensors.geojson/.csv", "")
    } else {
        ("sensors.csv", NO_GEOJSON)
    };
    let clouds = if ctx.clouds {
        "coverage.ply/.pcd, "
    } else {
        ""
    };
    Ok(format!(
        "wrote {} ({} more files: maps, {clouds}{geojson}, ROS 2 transforms)\n{note}",
        out.join("report.html").display(),
        files.len() - 1
    ))
}

/// Why a report without a geo-reference has no `sensors.geojson`, and how to get one: GeoJSON
/// is WGS84 (RFC 7946), and GDAL and QGIS read any other coordinates as degrees.
pub const NO_GEOJSON: &str = "note: no sensors.geojson: the scenario states no [site] origin, and GeoJSON is WGS84 (QGIS would read site metres as degrees). Add `[site] origin = { lat = .., lon = .. }` (the WGS84 point of the site frame's (0, 0)) to get it; sensors.csv holds the poses in site metres\n";

/// Writes every file of the report into `out`, walking the sensors as the scenario's
/// traversal and metric say; returns the files' names. Without `clouds`, no coverage clouds
/// and no 3D views (a light report: tables, maps, convergence, the sensors' files).
pub fn write(
    out: &Path,
    sc: &Scenario,
    space: &OccupancySpace,
    rep: &Report<'_>,
    clouds: bool,
) -> Result<Vec<String>> {
    let eval = Evaluator::new(space, sc.traversal, sc.metric);
    let pairs: Vec<(&Beams, crate::sensor::Pose)> =
        rep.sensors.iter().map(|(s, b)| (*b, s.pose)).collect();
    let (counts, sets) = results::coverage_counts(&eval, &pairs);
    let poses: Vec<crate::sensor::Pose> = rep.sensors.iter().map(|(s, _)| s.pose).collect();
    let mut written = Vec::new();
    let mut file = |name: &str, bytes: &[u8]| -> Result<()> {
        crate::fsutil::write_file(&out.join(name), bytes)?;
        written.push(name.to_string());
        Ok(())
    };
    let png = results::coverage_map(space, &counts, &poses)
        .png()
        .map_err(|e| {
            Error::io(
                out.join("coverage.png"),
                std::io::Error::other(e.to_string()),
            )
        })?;
    file("coverage.png", &png)?;
    let mut sensor_pngs = Vec::new();
    for (n, set) in sets.iter().enumerate() {
        let mut own = vec![0u8; space.voxel_count()];
        for i in set.ones() {
            own[i] = 1;
        }
        let name = format!("sensor_{}.png", n + 1);
        results::coverage_map(space, &own, &poses[n..=n]).write_png(&out.join(&name))?;
        sensor_pngs.push(name);
    }
    if clouds {
        results::write_coverage_ply(&out.join("coverage.ply"), space, &counts)?;
        results::write_coverage_pcd(&out.join("coverage.pcd"), space, &counts)?;
    }
    let outs: Vec<SensorOut> = rep.sensors.iter().map(|(s, _)| s.clone()).collect();
    if let Some(origin) = sc.origin.as_ref() {
        let geo = results::sensors_geojson(&outs, origin);
        file("sensors.geojson", geo.to_text().as_bytes())?;
    }
    file("sensors.csv", results::sensors_csv(&outs).as_bytes())?;
    file(
        "static_transforms.launch.py",
        results::ros2_launch(&outs).as_bytes(),
    )?;
    file(
        "static_transforms.yaml",
        results::ros2_yaml(&outs).as_bytes(),
    )?;
    let mut rows = String::new();
    for (s, _) in &rep.sensors {
        let p = &s.pose;
        let _ = write!(
            rows,
            "<tr><td>{}</td><td>{}</td><td>{:.2}</td><td>{:.2}</td><td>{:.2}</td><td>{:.1}</td><td>{:.1}</td><td>{:.1}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&s.label),
            escape(&s.model),
            p.x,
            p.y,
            p.z,
            p.roll_deg,
            p.pitch_deg,
            p.yaw_deg,
            thousands(s.alone.round() as usize),
            thousands(s.gain.round() as usize),
            s.mast.map_or("-".into(), |m| (m + 1).to_string()),
        );
    }
    let b64 = |b: &[u8]| base64::engine::general_purpose::STANDARD.encode(b);
    // The 3D view: its section, and the viewer with its data (last, after the page's HTML).
    let (view_html, view_script) = if clouds {
        let data = view_data(space, &counts, &rep.sensors).to_script();
        (
            format!(
                "<h2>3D view</h2><p>The map's weighted voxels, grey where no sensor reaches them and coloured by k where \
                 sensors do; red markers: sensors, with their range. Drag to turn, wheel to zoom, right-drag to pan.</p>\
                 <div id=\"view\"></div>{}\n",
                legend()
            ),
            format!(
                "<script>{VIEWER_JS}</script>\n<script>roadsightView(document.getElementById('view'), {data});</script>\n"
            ),
        )
    } else {
        (String::new(), String::new())
    };
    let traffic = traffic_section(out, sc, space, &rep.sensors)?;
    let (traffic_html, frame_view) = match &traffic {
        Some((html, png, data)) => {
            file("traffic.png", png)?;
            let view = if data.is_empty() || !clouds {
                String::new()
            } else {
                format!(
                    "<script>roadsightView(document.getElementById('frame-view'), {data});</script>\n"
                )
            };
            (html.clone(), view)
        }
        None => (String::new(), String::new()),
    };
    let convergence = if rep.series.iter().any(|s| s.1.len() > 1) {
        format!(
            "<h2>Convergence</h2>{}",
            convergence_svg(&rep.series, rep.axes)
        )
    } else {
        String::new()
    };
    let html = format!(
        "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>roadsight: {title}</title>\n\
         <style>body{{font:14px system-ui,sans-serif;margin:24px;max-width:1100px;color:#222}}\
         table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:3px 8px;text-align:right}}\
         td:first-child,td:nth-child(2),th{{text-align:left}}#view,.view{{width:100%;height:560px;border:1px solid #ccc}}\
         img{{max-width:100%;border:1px solid #ccc}}code{{background:#f3f3f3;padding:1px 4px}}</style></head><body>\n\
         <script>window.addEventListener('error', function (e) {{ document.documentElement.setAttribute('data-error', String(e.message)); }});\
         (function () {{ var err = console.error; console.error = function () {{ document.documentElement.setAttribute('data-error', Array.prototype.join.call(arguments, ' ')); err.apply(console, arguments); }}; }})();</script>\n\
         <h1>roadsight: {title}</h1>\n<ul>{summary}</ul>\n\
         <h2>Sensors</h2><table><tr><th>sensor</th><th>model</th><th>x</th><th>y</th><th>z</th><th>roll</th>\
         <th>pitch</th><th>yaw</th><th>{value} alone</th><th>gain</th><th>mast</th></tr>{rows}</table>\n\
         <p>Coordinates in metres in the site frame (x east, y north, z up); angles in degrees, \
         rotation R<sub>z</sub>(yaw) R<sub>y</sub>(pitch) R<sub>x</sub>(roll).</p>\n\
         {extra}\n{convergence}\n{traffic_html}\n\
         <h2>Coverage</h2><p>Top view, north up, {extent}: each column coloured by the most sensors that see any of its \
         voxels (white: no map surface in the space there, open ground outside the map or a roof above the space's top). One map per sensor: {sensor_pngs}.</p><img alt=\"coverage map\" src=\"data:image/png;base64,{png}\">\n\
         {view_html}\
         <h2>Files</h2><p>{cloud_files}{geojson}<code>sensors.csv</code>, \
         <code>static_transforms.launch.py</code> (<code>ros2 launch</code>) and <code>static_transforms.yaml</code>, \
         <code>result.json</code>.</p>\n\
         {view_script}{frame_view}\
         <script>document.documentElement.setAttribute('data-rendered', 'yes');</script>\n\
         </body></html>\n",
        title = escape(&rep.title),
        summary = rep
            .summary
            .iter()
            .map(|l| format!("<li>{}</li>", escape(l)))
            .collect::<String>(),
        value = escape(rep.value_name),
        extra = rep.extra_html,
        sensor_pngs = sensor_pngs.join(", "),
        cloud_files = if clouds {
            "<code>coverage.ply</code> and <code>coverage.pcd</code> (CloudCompare: scalar field \
             <code>count</code>; the PCD's float coordinates are relative to the offset in its header), "
        } else {
            ""
        },
        geojson = if sc.origin.is_some() {
            "<code>sensors.geojson</code> (QGIS), "
        } else {
            ""
        },
        extent = {
            let [w, d, _] = space.dims();
            format!(
                "{:.0} m x {:.0} m",
                w as f64 * space.voxel_m(),
                d as f64 * space.voxel_m()
            )
        },
        png = b64(&png),
    );
    file("report.html", html.as_bytes())?;
    written.extend(sensor_pngs);
    if clouds {
        written.extend(["coverage.ply".to_string(), "coverage.pcd".to_string()]);
    }
    Ok(written)
}
