//! Sites from open data: OpenStreetMap becomes a point cloud of the same kind a lidar scan gives
//! (so the rest of the pipeline is unchanged), road polygons to cover, and the street furniture
//! sensors are mounted on.
//!
//! **Frame.** The site frame is the east-north-up plane tangent to WGS84 at the chosen centre
//! ([`crate::geo::Origin`]): x east, y north, metres, z up from the ground at 0.
//!
//! **What is built** (every choice documented here and in the README):
//! - the ground: a flat plane at z = 0 over the crop square (class 2);
//! - buildings (closed ways tagged `building`, and the outer rings of multipolygon relations
//!   tagged `building`; inner rings, courtyards, are not cut out): walls and a flat roof at `height` (metres, a
//!   trailing ` m` allowed), else `building:levels` x 3 m, else 9 m (three levels); surfaces
//!   only, since beams stop at the first occupied voxel (class 6);
//! - street furniture as vertical poles: `highway=traffic_signals` 6 m, `highway=street_lamp`
//!   8 m, `power=pole` 10 m, `man_made=mast` its `height` or 15 m (class 64); each is also a
//!   mount candidate, 0.5 m above its top;
//! - trees (`natural=tree`): a trunk to 3 m and a spherical crown of radius 3 m (or half of
//!   `diameter_crown`) around 6 m, or `height` less the radius (class 5);
//! - roads to cover: `area:highway` polygons, and the centrelines of carriageway `highway`
//!   ways buffered by `lanes` (default 2, 1 for links and service roads, and 1 per direction on
//!   one-way roads) x 3.25 m;
//! - Lanelet2 HD maps (OSM XML with Lanelet2 tags): `type=traffic_light` ways as 6 m poles and
//!   `type=traffic_sign` ways as 3 m posts at their middle (mount candidates, as above);
//!   `type=wall` (3 m), `fence` (1.5 m) and `guard_rail` (0.8 m) ways as walls, or their
//!   `height`; the lanelets of subtype `road`, `highway`, `bus_lane`, `emergency_lane` and
//!   `play_street` (between their left and right bounds) as roads to cover.
//!
//! Surfaces are sampled every `spacing_m` (default 0.2 m, half the paper's voxel), so that every
//! voxel a surface crosses holds a point.

pub mod cityjson;
pub mod mesh;
pub mod osm;
pub mod preview;
pub mod terrain;

use crate::geo::Origin;
use crate::objective::coverage::inside;
use crate::{Error, Result};
use osm::{Osm, Tags};

/// How a site is cut and built from OSM.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SiteOptions {
    /// The centre (WGS84): the origin of the site frame.
    pub origin: Origin,
    /// Half the side of the crop square, metres.
    pub radius_m: f64,
    /// Point spacing on every surface, metres.
    pub spacing_m: f64,
}

/// A mount candidate: a pole of the street furniture.
#[derive(Debug, Clone, PartialEq)]
pub struct Mount {
    /// Site x, y, and the mount height (0.5 m above the pole).
    pub position: [f64; 3],
    /// What it is (`traffic_signals`, `street_lamp`, `mast`, `pole`).
    pub kind: String,
    /// The OSM node id.
    pub osm_id: i64,
}

/// A site built from OSM.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Site {
    /// Sampled surface points, site frame.
    pub points: Vec<[f64; 3]>,
    /// Their LAS classes (2 ground, 5 high vegetation, 6 building, 64 pole).
    pub classes: Vec<u8>,
    /// Road polygons to cover, site x, y.
    pub roads: Vec<Vec<[f64; 2]>>,
    /// Mount candidates.
    pub mounts: Vec<Mount>,
    /// Buildings kept, with their footprint area and height: `(area_m2, height_m)`.
    pub buildings: Vec<(f64, f64)>,
    /// Trees kept.
    pub trees: usize,
}

/// The default building height when OSM gives neither `height` nor `building:levels`.
pub const DEFAULT_BUILDING_HEIGHT_M: f64 = 9.0;
/// Metres per building level.
pub const LEVEL_HEIGHT_M: f64 = 3.0;
/// The width of one lane.
pub const LANE_WIDTH_M: f64 = 3.25;

/// A length tag in metres (`12`, `12.5`, `12 m`); `None` for anything else.
pub fn metres(v: &str) -> Option<f64> {
    let v = v.trim().trim_end_matches('m').trim();
    v.parse::<f64>().ok().filter(|x| x.is_finite() && *x > 0.0)
}

/// The height of a building from its tags.
pub fn building_height(t: &Tags) -> f64 {
    if let Some(h) = t.get("height").and_then(|v| metres(v)) {
        return h;
    }
    if let Some(l) = t
        .get("building:levels")
        .and_then(|v| v.trim().parse::<f64>().ok())
        .filter(|l| l.is_finite() && *l > 0.0)
    {
        return l * LEVEL_HEIGHT_M;
    }
    DEFAULT_BUILDING_HEIGHT_M
}

/// The shoelace area of a ring.
fn area(ring: &[[f64; 2]]) -> f64 {
    crate::objective::coverage::ring_area(ring).abs()
}

struct Builder {
    site: Site,
    half: f64,
    spacing: f64,
}

impl Builder {
    fn keep(&self, p: [f64; 3]) -> bool {
        p[0].abs() <= self.half && p[1].abs() <= self.half
    }

    fn push(&mut self, p: [f64; 3], class: u8) {
        if self.keep(p) {
            self.site.points.push(p);
            self.site.classes.push(class);
        }
    }

    /// Points along a segment, every `spacing` (both ends included).
    fn line(&mut self, a: [f64; 3], b: [f64; 3], class: u8) {
        let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt();
        let n = (len / self.spacing).ceil().max(1.0) as usize;
        for k in 0..=n {
            let t = k as f64 / n as f64;
            self.push(
                [
                    a[0] + t * (b[0] - a[0]),
                    a[1] + t * (b[1] - a[1]),
                    a[2] + t * (b[2] - a[2]),
                ],
                class,
            );
        }
    }

    /// A wall from z = 0 to `h` along a line.
    fn wall(&mut self, line: &[[f64; 2]], h: f64, class: u8) {
        let levels = (h / self.spacing).ceil().max(1.0) as usize;
        for w in line.windows(2) {
            for k in 0..=levels {
                let z = h * k as f64 / levels as f64;
                self.line([w[0][0], w[0][1], z], [w[1][0], w[1][1], z], class);
            }
        }
    }

    /// A pole from the ground to `h`, and a mount candidate 0.5 m above its top.
    fn pole(&mut self, p: [f64; 2], h: f64, kind: &str, osm_id: i64) {
        self.line([p[0], p[1], 0.0], [p[0], p[1], h], 64);
        self.site.mounts.push(Mount {
            position: [p[0], p[1], h + 0.5],
            kind: kind.to_string(),
            osm_id,
        });
    }

    /// Walls from z = 0 to `h` along the ring, and a flat roof at `h`.
    fn prism(&mut self, ring: &[[f64; 2]], h: f64, class: u8) {
        self.wall(ring, h, class);
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in ring {
            for a in 0..2 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        let mut x = lo[0];
        while x <= hi[0] {
            let mut y = lo[1];
            while y <= hi[1] {
                if inside(ring, [x, y]) {
                    self.push([x, y, h], class);
                }
                y += self.spacing;
            }
            x += self.spacing;
        }
    }

    fn sphere(&mut self, c: [f64; 3], r: f64, class: u8) {
        let rings = (std::f64::consts::PI * r / self.spacing).ceil().max(2.0) as usize;
        for i in 0..=rings {
            let phi = std::f64::consts::PI * i as f64 / rings as f64;
            let (rz, rr) = (r * phi.cos(), r * phi.sin());
            let around = (std::f64::consts::TAU * rr / self.spacing).ceil().max(1.0) as usize;
            for j in 0..around {
                let th = std::f64::consts::TAU * j as f64 / around as f64;
                self.push(
                    [c[0] + rr * th.cos(), c[1] + rr * th.sin(), c[2] + rz],
                    class,
                );
            }
        }
    }
}

/// The carriageway `highway` values, with their default lane count.
fn carriageway_lanes(kind: &str) -> Option<f64> {
    match kind {
        "motorway" | "trunk" | "primary" | "secondary" | "tertiary" | "unclassified"
        | "residential" | "living_street" => Some(2.0),
        "motorway_link" | "trunk_link" | "primary_link" | "secondary_link" | "tertiary_link"
        | "service" => Some(1.0),
        _ => None,
    }
}

/// The lanes a road way carries.
pub fn lanes(t: &Tags) -> Option<f64> {
    let kind = t.get("highway")?;
    let default = carriageway_lanes(kind)?;
    let oneway = t.get("oneway").is_some_and(|v| v == "yes" || v == "1");
    Some(
        t.get("lanes")
            .and_then(|v| v.trim().parse::<f64>().ok())
            .filter(|l| l.is_finite() && *l > 0.0)
            .unwrap_or(if oneway { 1.0 } else { default }),
    )
}

/// A polygon around the segment `a`-`b`, `half` metres to each side.
fn buffer(a: [f64; 2], b: [f64; 2], half: f64) -> Option<Vec<[f64; 2]>> {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len = (dx * dx + dy * dy).sqrt();
    if len < 1e-6 {
        return None;
    }
    let (nx, ny) = (-dy / len * half, dx / len * half);
    Some(vec![
        [a[0] + nx, a[1] + ny],
        [b[0] + nx, b[1] + ny],
        [b[0] - nx, b[1] - ny],
        [a[0] - nx, a[1] - ny],
    ])
}

/// `poly` clipped to the crop square `|x|, |y| <= half` (Sutherland and Hodgman: the square is
/// convex), without repeated corners; fewer than three corners when it lies outside.
fn clip_to_square(poly: &[[f64; 2]], half: f64) -> Vec<[f64; 2]> {
    let mut out: Vec<[f64; 2]> = poly.to_vec();
    if out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    for (axis, sign) in [(0, 1.0), (0, -1.0), (1, 1.0), (1, -1.0)] {
        let input = std::mem::take(&mut out);
        let inside = |p: &[f64; 2]| sign * p[axis] <= half;
        for (i, a) in input.iter().enumerate() {
            let b = input[(i + 1) % input.len()];
            if inside(a) {
                out.push(*a);
            }
            if inside(a) != inside(&b) {
                let t = (sign * half - a[axis]) / (b[axis] - a[axis]);
                out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
            }
        }
    }
    let same =
        |a: &[f64; 2], b: &[f64; 2]| (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9;
    out.dedup_by(|a, b| same(a, b));
    while out.len() > 1 && same(&out[0], &out[out.len() - 1]) {
        out.pop();
    }
    out
}

/// Builds the site around `opts.origin` from `osm`.
///
/// # Errors
/// [`Error::InvalidField`] for a non-positive radius or spacing, or when the crop holds no
/// building, furniture or road (the centre is probably wrong).
pub fn from_osm(osm: &Osm, opts: &SiteOptions) -> Result<Site> {
    if !(opts.radius_m.is_finite() && opts.radius_m > 0.0) {
        return Err(Error::field(
            "--radius",
            "must be a positive number of metres",
        ));
    }
    if !(opts.spacing_m.is_finite() && opts.spacing_m > 0.0) {
        return Err(Error::field(
            "--spacing",
            "must be a positive number of metres",
        ));
    }
    let mut b = Builder {
        site: Site::default(),
        half: opts.radius_m,
        spacing: opts.spacing_m,
    };
    let crop = Crop {
        origin: opts.origin,
        half: opts.radius_m,
    };
    // Ground.
    let n = (2.0 * opts.radius_m / opts.spacing_m).floor() as usize;
    for i in 0..=n {
        for j in 0..=n {
            let x = -opts.radius_m + i as f64 * opts.spacing_m;
            let y = -opts.radius_m + j as f64 * opts.spacing_m;
            b.push([x, y, 0.0], 2);
        }
    }
    for w in &osm.ways {
        b.way(osm, w, &crop);
    }
    b.lanelets(osm, &crop);
    b.multipolygons(osm, &crop);
    let mut ids: Vec<&i64> = osm.node_tags.keys().collect();
    ids.sort_unstable();
    for id in ids {
        if let Some(&ll) = osm.nodes.get(id) {
            b.node(*id, &osm.node_tags[id], crop.xy(ll), &crop);
        }
    }
    if b.site.buildings.is_empty() && b.site.mounts.is_empty() && b.site.roads.is_empty() {
        let o = &opts.origin;
        return Err(Error::field(
            "--center",
            format!(
                "no building, road or street furniture within {} m of {:.6}, {:.6}; check the \
                 centre (LAT,LON) lies inside the OSM extract",
                opts.radius_m, o.lat, o.lon
            ),
        ));
    }
    Ok(b.site)
}

/// The crop square of a site: its centre and half side.
struct Crop {
    origin: Origin,
    half: f64,
}

impl Crop {
    /// A (lon, lat) in the site frame.
    fn xy(&self, p: [f64; 2]) -> [f64; 2] {
        self.origin.to_site(p[0], p[1])
    }

    /// Whether a point of `r` lies in the crop widened by `margin`.
    fn near(&self, r: &[[f64; 2]], margin: f64) -> bool {
        r.iter()
            .any(|p| p[0].abs() <= self.half + margin && p[1].abs() <= self.half + margin)
    }

    /// Whether the bounding box of `r` meets the crop widened by `margin` (a way may cross the
    /// crop with every node outside it).
    fn meets(&self, r: &[[f64; 2]], margin: f64) -> bool {
        let reach = self.half + margin;
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in r {
            for a in 0..2 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        (0..2).all(|a| lo[a] <= reach && hi[a] >= -reach)
    }

    /// A road polygon cut to the crop, kept when something of it is inside.
    fn clipped(&self, poly: &[[f64; 2]]) -> Option<Vec<[f64; 2]>> {
        let c = clip_to_square(poly, self.half);
        (c.len() >= 3 && area(&c) > 1e-6).then_some(c)
    }
}

impl Builder {
    /// One way: a Lanelet2 light, sign, wall, fence or guard rail; a building; a road area;
    /// or a road of so many lanes, buffered.
    fn way(&mut self, osm: &Osm, w: &osm::Way, crop: &Crop) {
        let ring: Vec<[f64; 2]> = osm.way_coords(w).into_iter().map(|p| crop.xy(p)).collect();
        if ring.len() < 2 || !crop.meets(&ring, 100.0) {
            return;
        }
        let closed = ring.len() >= 4 && w.refs.first() == w.refs.last();
        let lanelet2 = w.tags.get("type").map(String::as_str);
        if let Some(kind @ ("traffic_light" | "traffic_sign")) = lanelet2 {
            // Lanelet2: the light or sign as a line where it hangs; its pole at the middle.
            let n = ring.len() as f64;
            let c = [
                ring.iter().map(|p| p[0]).sum::<f64>() / n,
                ring.iter().map(|p| p[1]).sum::<f64>() / n,
            ];
            if c[0].abs() <= crop.half && c[1].abs() <= crop.half {
                let h = if kind == "traffic_light" { 6.0 } else { 3.0 };
                self.pole(c, h, kind, w.id);
            }
        } else if let Some(kind @ ("wall" | "fence" | "guard_rail")) = lanelet2 {
            let h = w
                .tags
                .get("height")
                .and_then(|v| metres(v))
                .unwrap_or(match kind {
                    "wall" => 3.0,
                    "fence" => 1.5,
                    _ => 0.8,
                });
            self.wall(&ring, h, 6);
        } else if closed && w.tags.contains_key("building") {
            let h = building_height(&w.tags);
            self.prism(&ring, h, 6);
            if crop.near(&ring, 0.0) {
                self.site.buildings.push((area(&ring), h));
            }
        } else if closed && w.tags.contains_key("area:highway") {
            if let Some(c) = crop.clipped(&ring) {
                self.site.roads.push(c);
            }
        } else if let Some(l) = lanes(&w.tags) {
            for s in ring.windows(2) {
                if let Some(poly) = buffer(s[0], s[1], l * LANE_WIDTH_M / 2.0)
                    && let Some(c) = crop.clipped(&poly)
                {
                    self.site.roads.push(c);
                }
            }
        }
    }

    /// Lanelet2 lanelets for vehicles: the area between their bounds is road to cover.
    fn lanelets(&mut self, osm: &Osm, crop: &Crop) {
        let ways: std::collections::HashMap<i64, &osm::Way> = if osm.lanelets.is_empty() {
            Default::default()
        } else {
            osm.ways.iter().map(|w| (w.id, w)).collect()
        };
        for l in &osm.lanelets {
            let sub = l.tags.get("subtype").map_or("road", String::as_str);
            if !matches!(
                sub,
                "road" | "highway" | "play_street" | "emergency_lane" | "bus_lane"
            ) {
                continue;
            }
            let (Some(left), Some(right)) = (ways.get(&l.left), ways.get(&l.right)) else {
                continue;
            };
            let side = |w: &osm::Way| -> Vec<[f64; 2]> {
                osm.way_coords(w).into_iter().map(|p| crop.xy(p)).collect()
            };
            let mut poly = side(left);
            let mut other = side(right);
            // Bounds are stored in either direction: join them into a ring without a twist.
            if let (Some(a), Some(b), Some(c), Some(d)) =
                (poly.first(), poly.last(), other.first(), other.last())
            {
                let dist = |p: &[f64; 2], q: &[f64; 2]| (p[0] - q[0]).hypot(p[1] - q[1]);
                if dist(a, c) + dist(b, d) <= dist(a, d) + dist(b, c) {
                    other.reverse();
                }
            }
            poly.extend(other);
            if poly.len() >= 3
                && area(&poly) > 0.5
                && let Some(c) = crop.clipped(&poly)
            {
                self.site.roads.push(c);
            }
        }
    }

    /// Buildings mapped as multipolygons: each outer ring extruded.
    fn multipolygons(&mut self, osm: &Osm, crop: &Crop) {
        for m in &osm.multipolygons {
            let Some(tags) = Some(&m.tags).filter(|t| t.contains_key("building")) else {
                continue;
            };
            for refs in osm.outer_rings(m) {
                let ring: Vec<[f64; 2]> = refs
                    .iter()
                    .filter_map(|r| osm.nodes.get(r).copied())
                    .map(|p| crop.xy(p))
                    .collect();
                if ring.len() < 4 || !crop.near(&ring, 100.0) {
                    continue;
                }
                let h = building_height(tags);
                self.prism(&ring, h, 6);
                if crop.near(&ring, 0.0) {
                    self.site.buildings.push((area(&ring), h));
                }
            }
        }
    }

    /// A tagged node at site `p` inside the crop: a pole (signals, lamp, pole, mast) or a tree
    /// (trunk and crown).
    fn node(&mut self, id: i64, t: &Tags, p: [f64; 2], crop: &Crop) {
        if !(p[0].abs() <= crop.half && p[1].abs() <= crop.half) {
            return;
        }
        let pole = match (
            t.get("highway").map(String::as_str),
            t.get("power").map(String::as_str),
            t.get("man_made").map(String::as_str),
        ) {
            (Some("traffic_signals"), _, _) => Some(("traffic_signals", 6.0)),
            (Some("street_lamp"), _, _) => Some(("street_lamp", 8.0)),
            (_, Some("pole"), _) => Some(("pole", 10.0)),
            (_, _, Some("mast")) => Some((
                "mast",
                t.get("height").and_then(|v| metres(v)).unwrap_or(15.0),
            )),
            _ => None,
        };
        if let Some((kind, h)) = pole {
            self.pole(p, h, kind, id);
        } else if t.get("natural").is_some_and(|v| v == "tree") {
            let r = t
                .get("diameter_crown")
                .and_then(|v| metres(v))
                .map_or(3.0, |d| d / 2.0);
            let centre = t
                .get("height")
                .and_then(|v| metres(v))
                .map_or(6.0, |h| (h - r).max(r));
            self.line([p[0], p[1], 0.0], [p[0], p[1], (centre - r).max(0.0)], 5);
            self.sphere([p[0], p[1], centre], r, 5);
            self.site.trees += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heights_from_tags() {
        let t = |k: &str, v: &str| -> Tags { [(k.to_string(), v.to_string())].into() };
        assert_eq!(building_height(&t("height", "12.5 m")), 12.5);
        assert_eq!(building_height(&t("building:levels", "4")), 12.0);
        assert_eq!(building_height(&t("building", "yes")), 9.0);
        assert_eq!(lanes(&t("highway", "primary")), Some(2.0));
        assert_eq!(lanes(&t("highway", "footway")), None);
    }
}
