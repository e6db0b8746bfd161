//! Candidate poses: lattices over search spaces and sensor areas, and lists of existing poles.

use std::path::Path;

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

use crate::geo::Origin;
use crate::objective::coverage::inside;
use crate::optimize::search::{COMPONENTS, SearchSpace, each_geometry, read_geojson, wgs84_origin};
use crate::sensor::Pose;
use crate::{Error, Result};

/// The lattice steps used when a scenario gives none: x, y 4 m, z 1.5 m, roll and pitch 10
/// degrees, yaw 45 degrees.
pub const DEFAULT_STEPS: [f64; 6] = [4.0, 4.0, 1.5, 10.0, 10.0, 45.0];

/// The offsets of a lattice within one step, one per component, drawn from `seed`: each seed
/// gives another lattice of the same spacing.
pub fn offsets(seed: u64) -> [f64; 6] {
    let mut rng = Pcg64::seed_from_u64(seed);
    std::array::from_fn(|_| rng.random_range(0.0..1.0))
}

/// The values from `lo` to `hi` inclusive, evenly spaced, at most `step` apart: both ends
/// stay candidates (sensors often do best at the top of their height range or tilt limits).
fn span(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    if step <= 0.0 || hi <= lo {
        return vec![lo];
    }
    let n = ((hi - lo) / step - 1e-9).ceil().max(1.0) as usize;
    (0..=n)
        .map(|k| lo + (hi - lo) * k as f64 / n as f64)
        .collect()
}

/// The values `lo + (offset + k) * step` within `[lo, hi]`; the point `offset` of the way
/// along when the step is wider than the range.
fn axis(lo: f64, hi: f64, step: f64, offset: f64) -> Vec<f64> {
    if step <= 0.0 || hi - lo < step {
        return vec![lo + offset * (hi - lo)];
    }
    let mut out = Vec::new();
    let mut k = 0.0;
    loop {
        let v = lo + (offset + k) * step;
        if v > hi + 1e-9 {
            break;
        }
        out.push(v);
        k += 1.0;
    }
    out
}

/// The poses of a lattice over a GA search space: every searched component from its low to its
/// high bound in `steps`, the others at their fixed values, kept where [`SearchSpace::feasible`].
///
/// # Errors
/// [`Error::InvalidField`] (naming `field`) when the lattice would hold more than `max` poses,
/// or none is feasible.
pub fn lattice(
    space: &SearchSpace,
    steps: [f64; 6],
    offsets: [f64; 6],
    max: usize,
    field: &str,
) -> Result<Vec<Pose>> {
    let mut values: Vec<Vec<f64>> = (0..6).map(|c| vec![space.fixed[c]]).collect();
    for s in &space.sections {
        let c = s.component;
        // Positions on a lattice the seed shifts; heights and angles from end to end.
        values[c] = if c < 2 {
            axis(s.lo, s.hi, steps[c], offsets[c])
        } else {
            span(s.lo, s.hi, steps[c])
        };
    }
    let total: usize = values.iter().map(Vec::len).product();
    if total > max {
        let sizes: Vec<String> = (0..6)
            .filter(|&c| values[c].len() > 1)
            .map(|c| format!("{} {}", COMPONENTS[c], values[c].len()))
            .collect();
        return Err(Error::field(
            field,
            format!(
                "the candidate lattice holds {total} poses ({}), more than max_candidates = \
                 {max}; set larger steps in [optimize] candidate_step, or raise max_candidates",
                sizes.join(" x ")
            ),
        ));
    }
    let mut out = Vec::with_capacity(total);
    for &x in &values[0] {
        for &y in &values[1] {
            for &z in &values[2] {
                for &roll_deg in &values[3] {
                    for &pitch_deg in &values[4] {
                        for &yaw_deg in &values[5] {
                            let p = Pose {
                                x,
                                y,
                                z,
                                roll_deg,
                                pitch_deg,
                                yaw_deg,
                            };
                            if space.feasible(&p) {
                                out.push(p);
                            }
                        }
                    }
                }
            }
        }
    }
    if out.is_empty() {
        return Err(Error::field(
            field,
            "no lattice pose lies inside the mount areas; use smaller steps in [optimize] \
             candidate_step or check the polygons",
        ));
    }
    Ok(out)
}

/// Poses on a lattice over sensor areas (AutoSCOOP): x, y every `steps[0]`, `steps[1]` inside
/// the polygons, pitch over `pitch_range_deg` every `steps[4]`, yaw around the circle every
/// `steps[5]`, at height `z_of(x, y)`.
///
/// # Errors
/// [`Error::InvalidField`] when there are no areas, too many poses, or none inside.
pub fn area_lattice(
    areas: &[Vec<[f64; 2]>],
    pitch_range_deg: [f64; 2],
    steps: [f64; 6],
    offsets: [f64; 6],
    max: usize,
    z_of: impl Fn(f64, f64) -> f64,
) -> Result<Vec<Pose>> {
    if areas.is_empty() {
        return Err(Error::field(
            "sensor_areas",
            "give at least one polygon where masts may stand",
        ));
    }
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for c in areas.iter().flatten() {
        for a in 0..2 {
            lo[a] = lo[a].min(c[a]);
            hi[a] = hi[a].max(c[a]);
        }
    }
    let xs = axis(lo[0], hi[0], steps[0], offsets[0]);
    let ys = axis(lo[1], hi[1], steps[1], offsets[1]);
    let pitches = axis(pitch_range_deg[0], pitch_range_deg[1], steps[4], offsets[4]);
    let yaw_step = if steps[5] > 0.0 { steps[5] } else { 360.0 };
    let yaws = axis(-180.0, 180.0 - 1e-6, yaw_step, offsets[5]);
    let spots: Vec<[f64; 2]> = xs
        .iter()
        .flat_map(|&x| ys.iter().map(move |&y| [x, y]))
        .filter(|p| areas.iter().any(|a| inside(a, *p)))
        .collect();
    let total = spots.len() * pitches.len() * yaws.len();
    if total > max {
        return Err(Error::field(
            "optimize.candidate_step",
            format!(
                "the candidate lattice holds {total} poses ({} spots x {} pitches x {} yaws), \
                 more than max_candidates = {max}; set larger steps or raise max_candidates",
                spots.len(),
                pitches.len(),
                yaws.len()
            ),
        ));
    }
    if spots.is_empty() {
        return Err(Error::field(
            "optimize.candidate_step",
            "no lattice point lies inside the sensor areas; use a smaller x, y step",
        ));
    }
    let mut out = Vec::with_capacity(total);
    for s in &spots {
        let z = z_of(s[0], s[1]);
        for &pitch_deg in &pitches {
            for &yaw_deg in &yaws {
                out.push(Pose {
                    x: s[0],
                    y: s[1],
                    z,
                    roll_deg: 0.0,
                    pitch_deg,
                    yaw_deg,
                });
            }
        }
    }
    Ok(out)
}

/// A pole from a list: where it stands, and what the file says of the sensor's pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pole {
    /// Site x, y.
    pub xy: [f64; 2],
    /// The mount height z, when the file gives one (a third coordinate or a `z` property).
    pub z: Option<f64>,
    /// Roll, pitch and yaw in degrees (the `roll_deg`, `pitch_deg`, `yaw_deg` properties; 0
    /// when absent).
    pub angles_deg: [f64; 3],
}

/// The Point and MultiPoint features of a GeoJSON file, as poles in site x, y. WGS84 files are
/// placed through `origin`, as in [`crate::optimize::search::read_geojson_polygons`].
///
/// # Errors
/// [`Error::Io`], or [`Error::Parse`] for a file that is not JSON, holds no point, or is in
/// WGS84 without an origin.
pub fn read_geojson_points(path: &Path, origin: Option<&Origin>) -> Result<Vec<Pole>> {
    let json = read_geojson(path)?;
    let mut poles = Vec::new();
    each_geometry(&json, None, &mut |g, props| {
        let prop = |k: &str| props.and_then(|p| p.get(k)).and_then(|x| x.as_f64());
        let point = |c: &serde_json::Value| -> Option<Pole> {
            let a = c.as_array()?;
            let xy = [a.first()?.as_f64()?, a.get(1)?.as_f64()?];
            let z = a.get(2).and_then(|z| z.as_f64()).or_else(|| prop("z"));
            let angles_deg = [
                prop("roll_deg").unwrap_or(0.0),
                prop("pitch_deg").unwrap_or(0.0),
                prop("yaw_deg").unwrap_or(0.0),
            ];
            let finite =
                xy.iter().chain(&angles_deg).all(|x| x.is_finite()) && z.is_none_or(f64::is_finite);
            finite.then_some(Pole { xy, z, angles_deg })
        };
        match g.get("type").and_then(|t| t.as_str()) {
            Some("Point") => poles.extend(g.get("coordinates").and_then(point)),
            Some("MultiPoint") => {
                for c in g
                    .get("coordinates")
                    .and_then(|c| c.as_array())
                    .into_iter()
                    .flatten()
                {
                    poles.extend(point(c));
                }
            }
            _ => {}
        }
    });
    if poles.is_empty() {
        return Err(Error::parse(
            path,
            None,
            "holds no Point or MultiPoint feature with finite coordinates",
        ));
    }
    let xy: Vec<[f64; 2]> = poles.iter().map(|p| p.xy).collect();
    if let Some(o) = wgs84_origin(&json, &xy, path, origin, "points")? {
        for p in &mut poles {
            p.xy = o.to_site(p.xy[0], p.xy[1]);
        }
    }
    Ok(poles)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lattice_covers_the_bounds_and_keeps_fixed_components() {
        let mut b: [Option<[f64; 2]>; 6] = [None; 6];
        b[0] = Some([0.0, 10.0]);
        b[2] = Some([3.0, 6.0]);
        let space = SearchSpace::new(b).unwrap();
        let poses = lattice(&space, DEFAULT_STEPS, [0.0; 6], 1000, "f").unwrap();
        // x at 0, 4, 8; z at 3, 4.5, 6 (both ends).
        assert_eq!(poses.len(), 9);
        assert!(poses.iter().any(|p| p.z == 6.0));
        assert_eq!(span(-10.0, 10.0, 10.0), vec![-10.0, 0.0, 10.0]);
        assert_eq!(span(3.0, 6.0, 2.0).len(), 3);
        assert!(poses.iter().all(|p| p.y == 0.0 && p.roll_deg == 0.0));
        let e = lattice(&space, [0.1, 0.1, 0.1, 1.0, 1.0, 1.0], [0.0; 6], 100, "f");
        assert!(e.unwrap_err().to_string().contains("max_candidates"));
    }

    #[test]
    fn geojson_points_carry_their_height_and_angles() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("poles.geojson");
        std::fs::write(
            &path,
            r#"{"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "EPSG:28992"}},
               "features": [
                 {"type": "Feature", "properties": {"yaw_deg": 30}, "geometry": {"type": "Point", "coordinates": [1000.0, 2000.0, 6.5]}},
                 {"type": "Feature", "properties": {"z": 4.0}, "geometry": {"type": "MultiPoint", "coordinates": [[1010.0, 2000.0], [1020.0, 2000.0]]}},
                 {"type": "Feature", "properties": {}, "geometry": {"type": "LineString", "coordinates": [[0, 0], [1, 1]]}}
               ]}"#,
        )
        .unwrap();
        let poles = read_geojson_points(&path, None).unwrap();
        assert_eq!(poles.len(), 3);
        assert_eq!(poles[0].z, Some(6.5));
        assert_eq!(poles[0].angles_deg, [0.0, 0.0, 30.0]);
        assert_eq!(poles[2].xy, [1020.0, 2000.0]);
        assert_eq!(poles[2].z, Some(4.0));
        // Longitude and latitude need the site's origin.
        std::fs::write(&path, r#"{"type": "Point", "coordinates": [24.94, 60.17]}"#).unwrap();
        let e = read_geojson_points(&path, None).unwrap_err().to_string();
        assert!(e.contains("origin"), "{e}");
    }

    #[test]
    fn each_seed_shifts_the_lattice_within_a_step() {
        let a = axis(0.0, 10.0, 4.0, offsets(1)[0]);
        let b = axis(0.0, 10.0, 4.0, offsets(2)[0]);
        assert_ne!(a, b);
        assert!(a.iter().chain(&b).all(|v| (0.0..=10.0).contains(v)));
        assert_eq!(offsets(7), offsets(7));
    }
}
