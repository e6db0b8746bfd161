//! The search space of one added sensor: bounds per pose component, bits per section of the
//! chromosome, and the areas where a mast may stand.
//!
//! In a scenario, a sensor with `search` is placed by the optimizer:
//!
//! ```toml
//! [[sensors]]
//! model = "pandar40p"
//! search = { x = [-35.0, 115.0], y = [-30.0, 30.0], z = [2.0, 6.0], roll_deg = [-10.0, 10.0], pitch_deg = [-10.0, 10.0] }
//! # optional:
//! # search.bits = { x = 10, y = 10, z = 6, roll_deg = 6, pitch_deg = 6, yaw_deg = 8 }
//! # search.yaw_deg = [-180.0, 180.0]          # off by default, as in the paper (yaw 0)
//! # search.fixed = { yaw_deg = 30.0 }          # a component held at a value instead of 0
//! # search.mount_areas = [[[0.0, -12.0], [40.0, -12.0], [40.0, -9.0], [0.0, -9.0]]]
//! # search.mount_areas_file = "poles.geojson"  # Polygon / MultiPolygon features, site x, y
//! ```
//!
//! A `mount_areas_file` is GeoJSON whose coordinates are in the site's frame (the map's CRS, as
//! QGIS writes GeoJSON with a `crs` member): the outer ring of every Polygon and MultiPolygon
//! is a mount area. A file in WGS84 longitude and latitude (RFC 7946) is refused with a message,
//! since the site frame is not geo-referenced here.
//!
//! A component without bounds is not searched: it is held at its `fixed` value (default 0).
//! Each searched component is a section of `bits` bits of a binary chromosome (at most 64 bits
//! in all); section value `n` decodes to `lo + (hi - lo) n / (2^bits - 1)`, so the bounds are
//! reachable and the resolution is `(hi - lo) / (2^bits - 1)`.
//!
//! **Mount areas.** When `mount_areas` (polygons in site x, y) are given, a decoded pose whose
//! (x, y) lies in none of them is infeasible. Infeasible poses are *penalised*, not repaired:
//! they score 0 without being walked, so remainder stochastic sampling never selects them while
//! a feasible one exists. A pose outside the occupancy space is infeasible too.

use std::path::Path;

use crate::geo::Origin;
use crate::objective::coverage::inside;
use crate::sensor::Pose;
use crate::{Error, Result};

/// The pose components, in chromosome order.
pub const COMPONENTS: [&str; 6] = ["x", "y", "z", "roll_deg", "pitch_deg", "yaw_deg"];
const DEFAULT_BITS: [u32; 6] = [10, 10, 6, 6, 6, 8];

/// One searched component: a section of the chromosome.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Section {
    /// Which component (an index into [`COMPONENTS`]).
    pub component: usize,
    /// The lowest value.
    pub lo: f64,
    /// The highest value.
    pub hi: f64,
    /// Bits of the section.
    pub bits: u32,
    /// The section's first bit in the chromosome.
    pub offset: u32,
}

impl Section {
    /// The step between neighbouring values, in metres or degrees.
    pub fn resolution(&self) -> f64 {
        (self.hi - self.lo) / ((1u64 << self.bits) - 1) as f64
    }

    /// The mask of the section's bits in a chromosome.
    pub fn mask(&self) -> u64 {
        ((1u64 << self.bits) - 1) << self.offset
    }
}

/// A search space for one sensor's pose.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SearchSpace {
    /// The searched components, in chromosome order.
    pub sections: Vec<Section>,
    /// The values of components that are not searched.
    pub fixed: [f64; 6],
    /// Polygons (site x, y) where the sensor may stand; empty for anywhere.
    pub mount_areas: Vec<Vec<[f64; 2]>>,
}

impl SearchSpace {
    /// A search space from explicit bounds (`None` for components held at 0), default bits.
    ///
    /// # Errors
    /// As [`SearchSpace::from_table`].
    pub fn new(bounds: [Option<[f64; 2]>; 6]) -> Result<SearchSpace> {
        let mut t = toml::Table::new();
        for (c, b) in bounds.iter().enumerate() {
            if let Some([lo, hi]) = b {
                t.insert(
                    COMPONENTS[c].into(),
                    toml::Value::Array(vec![(*lo).into(), (*hi).into()]),
                );
            }
        }
        SearchSpace::from_table(&t, "search")
    }

    /// Parses a scenario's `search` table; `field` names it in errors (`sensors[1].search`).
    ///
    /// # Errors
    /// [`Error::InvalidField`] for unknown keys, bounds that are not two finite ordered numbers,
    /// bits outside 1..=32, more than 64 bits in all, no searched component, or a polygon with
    /// fewer than three corners.
    pub fn from_table(table: &toml::Table, field: &str) -> Result<SearchSpace> {
        SearchSpace::from_table_in(table, field, Path::new("."), None)
    }

    /// As [`SearchSpace::from_table`], with `mount_areas_file` resolved against `dir` (the
    /// scenario's folder) and WGS84 files projected with the site's `origin`.
    ///
    /// # Errors
    /// As [`SearchSpace::from_table`], and [`Error::Io`] / [`Error::Parse`] for a mount-area
    /// file that cannot be read or is not GeoJSON polygons in site coordinates.
    pub fn from_table_in(
        table: &toml::Table,
        field: &str,
        dir: &Path,
        origin: Option<&Origin>,
    ) -> Result<SearchSpace> {
        let mut sections = Vec::new();
        let mut fixed = [0.0; 6];
        let bits_table = match table.get("bits") {
            None => None,
            Some(toml::Value::Table(t)) => {
                if let Some(k) = t.keys().find(|k| !COMPONENTS.contains(&k.as_str())) {
                    return Err(Error::field(
                        format!("{field}.bits.{k}"),
                        format!("unknown key; use {}", COMPONENTS.join(", ")),
                    ));
                }
                Some(t)
            }
            Some(_) => {
                return Err(Error::field(
                    format!("{field}.bits"),
                    "must be a table like { x = 10 }",
                ));
            }
        };
        if let Some(t) = table.get("fixed") {
            let t = t.as_table().ok_or_else(|| {
                Error::field(
                    format!("{field}.fixed"),
                    "must be a table like { yaw_deg = 30.0 }",
                )
            })?;
            for (k, v) in t {
                let c = component(k, &format!("{field}.fixed"))?;
                fixed[c] = number(v).ok_or_else(|| {
                    Error::field(format!("{field}.fixed.{k}"), "must be a number")
                })?;
            }
        }
        for key in table.keys() {
            if !(COMPONENTS.contains(&key.as_str())
                || ["bits", "fixed", "mount_areas", "mount_areas_file"].contains(&key.as_str()))
            {
                return Err(Error::field(
                    format!("{field}.{key}"),
                    format!(
                        "unknown key; use {}, bits, fixed, mount_areas or mount_areas_file",
                        COMPONENTS.join(", ")
                    ),
                ));
            }
        }
        let mut offset = 0u32;
        for (c, name) in COMPONENTS.iter().enumerate() {
            let Some(v) = table.get(*name) else { continue };
            let f = format!("{field}.{name}");
            let pair = v
                .as_array()
                .filter(|a| a.len() == 2)
                .and_then(|a| Some([number(&a[0])?, number(&a[1])?]))
                .ok_or_else(|| Error::field(&f, "must be two numbers [lo, hi]"))?;
            if !(pair[0].is_finite() && pair[1].is_finite() && pair[0] <= pair[1]) {
                return Err(Error::field(
                    &f,
                    format!("needs finite bounds with lo <= hi, got {pair:?}"),
                ));
            }
            if pair[0] == pair[1] {
                fixed[c] = pair[0];
                continue;
            }
            let bits = match bits_table.and_then(|t| t.get(*name)) {
                None => DEFAULT_BITS[c],
                Some(b) => b
                    .as_integer()
                    .filter(|b| (1..=32).contains(b))
                    .ok_or_else(|| {
                        Error::field(
                            format!("{field}.bits.{name}"),
                            "must be an integer from 1 to 32",
                        )
                    })? as u32,
            };
            sections.push(Section {
                component: c,
                lo: pair[0],
                hi: pair[1],
                bits,
                offset,
            });
            offset += bits;
        }
        if offset > 64 {
            return Err(Error::field(
                format!("{field}.bits"),
                format!(
                    "the chromosome would have {offset} bits; at most 64 fit, so use fewer bits"
                ),
            ));
        }
        if sections.is_empty() {
            return Err(Error::field(
                field,
                "searches nothing: give bounds such as x = [lo, hi]",
            ));
        }
        let mount_areas = mount_areas(table, field, dir, origin)?;
        Ok(SearchSpace {
            sections,
            fixed,
            mount_areas,
        })
    }

    /// The number of chromosome bits.
    pub fn bits(&self) -> u32 {
        self.sections.iter().map(|s| s.bits).sum()
    }

    /// The mask of all chromosome bits.
    pub fn mask(&self) -> u64 {
        let b = self.bits();
        if b == 64 { u64::MAX } else { (1u64 << b) - 1 }
    }

    /// The pose a chromosome stands for.
    pub fn decode(&self, chromosome: u64) -> Pose {
        let mut v = self.fixed;
        for s in &self.sections {
            let n = (chromosome & s.mask()) >> s.offset;
            v[s.component] = s.lo + (s.hi - s.lo) * n as f64 / ((1u64 << s.bits) - 1) as f64;
        }
        Pose::from_components(v)
    }

    /// The chromosome whose pose is nearest to `pose` in every searched component.
    pub fn encode(&self, pose: &Pose) -> u64 {
        let v = pose.components();
        self.sections.iter().fold(0u64, |acc, s| {
            let max = ((1u64 << s.bits) - 1) as f64;
            let n = ((v[s.component] - s.lo) / (s.hi - s.lo) * max)
                .round()
                .clamp(0.0, max) as u64;
            acc | (n << s.offset)
        })
    }

    /// Whether a pose may be used: inside a mount area, when there are any.
    pub fn feasible(&self, pose: &Pose) -> bool {
        self.mount_areas.is_empty() || self.mount_areas.iter().any(|p| inside(p, [pose.x, pose.y]))
    }
}

/// The mount areas of a search table: its `mount_areas` polygons and those of its
/// `mount_areas_file` (GeoJSON, read against the scenario's folder `dir` and `origin`).
fn mount_areas(
    table: &toml::Table,
    field: &str,
    dir: &Path,
    origin: Option<&Origin>,
) -> Result<Vec<Vec<[f64; 2]>>> {
    let mut mount_areas = Vec::new();
    if let Some(v) = table.get("mount_areas") {
        let f = format!("{field}.mount_areas");
        let polys = v
            .as_array()
            .ok_or_else(|| Error::field(&f, "must be a list of polygons"))?;
        for (i, p) in polys.iter().enumerate() {
            let corners: Option<Vec<[f64; 2]>> = p.as_array().and_then(|cs| {
                cs.iter()
                    .map(|c| {
                        let a = c.as_array()?;
                        (a.len() == 2).then_some(())?;
                        Some([number(&a[0])?, number(&a[1])?])
                    })
                    .collect()
            });
            match corners {
                Some(c)
                    if c.len() >= 3 && c.iter().all(|p| p[0].is_finite() && p[1].is_finite()) =>
                {
                    mount_areas.push(c)
                }
                _ => {
                    return Err(Error::field(
                        format!("{f}[{i}]"),
                        "a polygon is a list of at least three [x, y] corners",
                    ));
                }
            }
        }
    }
    if let Some(v) = table.get("mount_areas_file") {
        let name = v.as_str().ok_or_else(|| {
            Error::field(format!("{field}.mount_areas_file"), "must be a file name")
        })?;
        mount_areas.extend(read_geojson_polygons(&dir.join(name), origin)?);
    }
    Ok(mount_areas)
}

/// The outer rings of the Polygon and MultiPolygon geometries of a GeoJSON file, in site x, y.
///
/// A file in WGS84 (RFC 7946; a `crs` naming CRS84 or EPSG:4326, or no `crs` and every
/// coordinate within longitude and latitude ranges) is projected into the site frame with
/// `origin` (see [`crate::geo`]); any other file is taken to be in site coordinates already
/// (the map's CRS, as QGIS writes GeoJSON with a `crs` member).
///
/// # Errors
/// [`Error::Io`] when the file cannot be read; [`Error::Parse`] when it is not JSON, holds no
/// polygon, or is in WGS84 while the scenario states no `[site] origin`.
pub fn read_geojson_polygons(path: &Path, origin: Option<&Origin>) -> Result<Vec<Vec<[f64; 2]>>> {
    let json = read_geojson(path)?;
    let mut rings = Vec::new();
    let ring = |r: &serde_json::Value| -> Option<Vec<[f64; 2]>> {
        let pts: Option<Vec<[f64; 2]>> = r
            .as_array()?
            .iter()
            .map(|p| {
                let a = p.as_array()?;
                Some([a.first()?.as_f64()?, a.get(1)?.as_f64()?])
            })
            .collect();
        pts.filter(|p| p.len() >= 3 && p.iter().all(|c| c[0].is_finite() && c[1].is_finite()))
    };
    each_geometry(
        &json,
        None,
        &mut |g, _| match g.get("type").and_then(|t| t.as_str()) {
            Some("Polygon") => rings.extend(g.pointer("/coordinates/0").and_then(ring)),
            Some("MultiPolygon") => {
                for p in g
                    .get("coordinates")
                    .and_then(|c| c.as_array())
                    .into_iter()
                    .flatten()
                {
                    rings.extend(p.get(0).and_then(ring));
                }
            }
            _ => {}
        },
    );
    if rings.is_empty() {
        return Err(Error::parse(
            path,
            None,
            "holds no Polygon or MultiPolygon with three or more corners",
        ));
    }
    let all: Vec<[f64; 2]> = rings.iter().flatten().copied().collect();
    if let Some(o) = wgs84_origin(&json, &all, path, origin, "polygons")? {
        return Ok(rings
            .into_iter()
            .map(|r| r.into_iter().map(|p| o.to_site(p[0], p[1])).collect())
            .collect());
    }
    Ok(rings)
}

/// Reads a GeoJSON file as JSON.
///
/// # Errors
/// [`Error::Io`], or [`Error::Parse`] naming the line for text that is not JSON.
pub(crate) fn read_geojson(path: &Path) -> Result<serde_json::Value> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    serde_json::from_str(&text)
        .map_err(|e| Error::parse(path, Some(e.line()), format!("not GeoJSON: {e}")))
}

/// Calls `f(geometry, properties)` for every geometry of a GeoJSON object: the features of a
/// FeatureCollection, a Feature's geometry (with its properties), the members of a
/// GeometryCollection, or a bare geometry.
pub(crate) fn each_geometry(
    v: &serde_json::Value,
    props: Option<&serde_json::Value>,
    f: &mut dyn FnMut(&serde_json::Value, Option<&serde_json::Value>),
) {
    let list = |k: &str| v.get(k).and_then(|x| x.as_array()).into_iter().flatten();
    match v.get("type").and_then(|t| t.as_str()) {
        Some("FeatureCollection") => {
            for feature in list("features") {
                each_geometry(feature, None, f);
            }
        }
        Some("Feature") => {
            if let Some(g) = v.get("geometry") {
                each_geometry(g, v.get("properties"), f);
            }
        }
        Some("GeometryCollection") => {
            for g in list("geometries") {
                each_geometry(g, props, f);
            }
        }
        Some(_) => f(v, props),
        None => {}
    }
}

/// The origin to project a GeoJSON file's coordinates `coords` with, when the file is WGS84
/// (RFC 7946; a `crs` naming CRS84 or EPSG:4326, or no `crs` and every coordinate within
/// longitude and latitude ranges); `None` when it is in site coordinates already.
///
/// # Errors
/// [`Error::Parse`] for a WGS84 file and no `origin`.
pub(crate) fn wgs84_origin<'a>(
    json: &serde_json::Value,
    coords: &[[f64; 2]],
    path: &Path,
    origin: Option<&'a Origin>,
    what: &str,
) -> Result<Option<&'a Origin>> {
    let crs84 = json
        .pointer("/crs/properties/name")
        .and_then(|n| n.as_str())
        .is_some_and(|n| n.contains("CRS84") || n.ends_with("4326"));
    let lon_lat = coords
        .iter()
        .all(|p| p[0].abs() <= 180.0 && p[1].abs() <= 90.0);
    if !(crs84 || (json.get("crs").is_none() && lon_lat)) {
        return Ok(None);
    }
    match origin {
        Some(o) => Ok(Some(o)),
        None => Err(Error::parse(
            path,
            None,
            format!(
                "the {what} are WGS84 longitude and latitude, but the scenario states no \
                 `[site] origin = {{ lat = .., lon = .. }}` to place them in the site frame; add \
                 one, or export them in the map's CRS (QGIS: Export > Save Features As)"
            ),
        )),
    }
}

fn number(v: &toml::Value) -> Option<f64> {
    v.as_float().or_else(|| v.as_integer().map(|i| i as f64))
}

fn component(name: &str, field: &str) -> Result<usize> {
    COMPONENTS.iter().position(|c| *c == name).ok_or_else(|| {
        Error::field(
            format!("{field}.{name}"),
            format!("unknown component; use {}", COMPONENTS.join(", ")),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn space() -> SearchSpace {
        let t: toml::Table = toml::from_str(
            "x = [-35.0, 115.0]\ny = [-30.0, 30.0]\nz = [2.0, 6.0]\nroll_deg = [-10.0, 10.0]\npitch_deg = [-10.0, 10.0]",
        )
        .unwrap();
        SearchSpace::from_table(&t, "search").unwrap()
    }

    #[test]
    fn decoding_reaches_both_bounds() {
        let s = space();
        assert_eq!(s.bits(), 38);
        let lo = s.decode(0);
        assert_eq!(
            (lo.x, lo.y, lo.z, lo.roll_deg, lo.pitch_deg, lo.yaw_deg),
            (-35.0, -30.0, 2.0, -10.0, -10.0, 0.0)
        );
        let hi = s.decode(s.mask());
        assert_eq!(
            (hi.x, hi.y, hi.z, hi.roll_deg, hi.pitch_deg),
            (115.0, 30.0, 6.0, 10.0, 10.0)
        );
        assert!((s.sections[0].resolution() - 150.0 / 1023.0).abs() < 1e-12);
        let p = s.decode(0x1234_5678 & s.mask());
        assert_eq!(s.decode(s.encode(&p)), p);
    }

    #[test]
    fn bad_tables_name_the_field() {
        let err = |t: &str| {
            let t: toml::Table = toml::from_str(t).unwrap();
            SearchSpace::from_table(&t, "sensors[1].search")
                .unwrap_err()
                .to_string()
        };
        assert!(err("x = [1.0]").contains("sensors[1].search.x"));
        assert!(err("x = [2.0, 1.0]").contains("lo <= hi"));
        assert!(err("w = [0.0, 1.0]").contains("sensors[1].search.w"));
        assert!(err("x = [0.0, 1.0]\nbits = { x = 40 }").contains("bits.x"));
        assert!(
            err("x = [0.0, 1.0]\ny = [0.0, 1.0]\nz = [0.0, 1.0]\nbits = { x = 32, y = 32, z = 1 }")
                .contains("64")
        );
        assert!(
            err("x = [0.0, 1.0]\nmount_areas = [[[0.0, 0.0], [1.0, 1.0]]]")
                .contains("mount_areas[0]")
        );
    }

    #[test]
    fn mount_areas_from_geojson_in_site_coordinates() {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("areas.geojson");
        std::fs::write(
            &f,
            r#"{"type":"FeatureCollection","crs":{"type":"name","properties":{"name":"urn:ogc:def:crs:EPSG::28992"}},
               "features":[{"type":"Feature","properties":{},"geometry":{"type":"Polygon","coordinates":[[[120000,487000],[120010,487000],[120010,487010],[120000,487000]]]}},
                           {"type":"Feature","properties":{},"geometry":{"type":"MultiPolygon","coordinates":[[[[0,0],[1,0],[1,1],[0,0]]]]}}]}"#,
        )
        .unwrap();
        let t: toml::Table =
            toml::from_str("x = [0.0, 10.0]\nmount_areas_file = \"areas.geojson\"").unwrap();
        let s = SearchSpace::from_table_in(&t, "search", dir.path(), None).unwrap();
        assert_eq!(s.mount_areas.len(), 2);
        assert!(s.feasible(&Pose::at(120008.0, 487002.0, 3.0)));
        std::fs::write(&f, r#"{"type":"Polygon","coordinates":[[[24.9,60.1],[24.95,60.1],[24.95,60.2],[24.9,60.1]]]}"#).unwrap();
        let e = SearchSpace::from_table_in(&t, "search", dir.path(), None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("WGS84") && e.contains("[site] origin"), "{e}");
        // With an origin the WGS84 polygon lands in the site frame around it.
        let o = Origin {
            lat: 60.1,
            lon: 24.9,
            height_m: 0.0,
        };
        let s = SearchSpace::from_table_in(&t, "search", dir.path(), Some(&o)).unwrap();
        let ring = &s.mount_areas[0];
        assert!(
            ring[0][0].abs() < 1e-6 && ring[0][1].abs() < 1e-6,
            "{ring:?}"
        );
        // 0.05 deg of longitude at 60.1 N is about 2.78 km east; the parallel curves away from
        // the tangent plane by x^2 tan(lat) / 2R, about 1 m, to the north.
        assert!(
            (ring[1][0] - 2780.0).abs() < 20.0 && (ring[1][1] - 1.05).abs() < 0.1,
            "{ring:?}"
        );
        std::fs::write(&f, "not json").unwrap();
        let e = SearchSpace::from_table_in(&t, "search", dir.path(), None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("areas.geojson") && e.contains("line 1"), "{e}");
    }

    #[test]
    fn mount_areas_decide_feasibility() {
        let t: toml::Table = toml::from_str(
            "x = [0.0, 10.0]\nmount_areas = [[[0.0, -1.0], [5.0, -1.0], [5.0, 1.0], [0.0, 1.0]]]",
        )
        .unwrap();
        let s = SearchSpace::from_table(&t, "search").unwrap();
        assert!(s.feasible(&Pose::at(2.0, 0.0, 3.0)));
        assert!(!s.feasible(&Pose::at(7.0, 0.0, 3.0)));
    }
}
