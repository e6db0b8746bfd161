//! `roadsight site from-osm`: a site (map, roads, mount candidates, scenario, preview) from
//! OpenStreetMap.

use std::fmt::Write as _;
use std::path::Path;

use crate::geo::Origin;
use crate::results::features::{self, Collection};
use crate::site::{self, SiteOptions};
use crate::{Error, Result};

use super::outputs::{Outcome, Written};
use super::text::{counted, thousands};
use super::{Ctx, Output, done};

/// Parses `LAT,LON`.
pub fn parse_center(s: &str) -> Result<Origin> {
    let parts: Vec<f64> = s
        .split(',')
        .map(|p| p.trim().parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| Error::Input(format!("--center takes LAT,LON in degrees, got `{s}`")))?;
    let [lat, lon] = parts[..] else {
        return Err(Error::Input(format!(
            "--center takes LAT,LON in degrees, got `{s}`"
        )));
    };
    let o = Origin {
        lat,
        lon,
        height_m: 0.0,
    };
    o.validate()?;
    Ok(o)
}

/// How far beyond the site `site.osm` reaches, metres on every side.
pub const CUT_MARGIN_M: f64 = 150.0;

/// `roadsight site from-osm`'s settings: the cut and its points, and the scenario's voxel and
/// sensors.
#[derive(Debug, Clone, PartialEq)]
pub struct OsmSite {
    /// The centre, half side of the crop square and point spacing.
    pub site: SiteOptions,
    /// The scenario's voxel edge, metres.
    pub voxel_m: f64,
    /// The sensor model the scenario places on the poles.
    pub model: String,
    /// How many of it.
    pub count: usize,
    /// The scenario's `[[sensors]]` and `[optimize]` tables, as TOML, instead of those it
    /// writes for the site's poles (or, without poles, a lattice): the city's searched sites.
    pub sensors_toml: Option<String>,
}

impl OsmSite {
    /// Half the side of the square cut around the centre by default, metres.
    pub const RADIUS_M: f64 = 80.0;
    /// The point spacing on every surface by default, metres.
    pub const SPACING_M: f64 = 0.2;
    /// The scenario's voxel edge by default, metres.
    pub const VOXEL_M: f64 = 0.4;
    /// The sensor model by default.
    pub const MODEL: &'static str = "pandar40p";
    /// The number of sensors by default.
    pub const COUNT: usize = 2;

    /// The defaults around `origin`.
    pub fn new(origin: Origin) -> OsmSite {
        OsmSite {
            site: SiteOptions {
                origin,
                radius_m: Self::RADIUS_M,
                spacing_m: Self::SPACING_M,
            },
            voxel_m: Self::VOXEL_M,
            model: Self::MODEL.into(),
            count: Self::COUNT,
            sensors_toml: None,
        }
    }

    /// Checks the voxel, the count and the model (the cut is checked when it is built).
    ///
    /// # Errors
    /// [`Error::Input`] naming the flag, or an unknown model.
    pub fn validate(&self) -> Result<()> {
        crate::sensor::preset(&self.model)?;
        if !(self.voxel_m.is_finite() && self.voxel_m > 0.0) {
            return Err(Error::Input(
                "--voxel must be a positive number of metres".into(),
            ));
        }
        if self.count == 0 {
            return Err(Error::Input("--count must be at least 1".into()));
        }
        Ok(())
    }
}

/// Writes the site's files into `out`.
///
/// # Errors
/// Bad input (the extract, the settings), or a file that cannot be written.
pub fn from_osm(file: &Path, opts: &OsmSite, out: &Path, ctx: &Ctx<'_>) -> Result<Output> {
    opts.validate()?;
    let osm = site::osm::read_osm(file)?;
    from_osm_parsed(&osm, file, opts, out, ctx)
}

/// [`from_osm`] on an extract already read (`file` names it in the scenario's header): the city
/// runner reads its extract once for all its sites.
///
/// # Errors
/// As [`from_osm`].
pub fn from_osm_parsed(
    osm: &site::osm::Osm,
    file: &Path,
    opts: &OsmSite,
    out: &Path,
    ctx: &Ctx<'_>,
) -> Result<Output> {
    opts.validate()?;
    let SiteOptions {
        origin, radius_m, ..
    } = opts.site;
    let (voxel_m, model, count) = (opts.voxel_m, opts.model.as_str(), opts.count);
    let started = std::time::Instant::now();
    let s = site::from_osm(osm, &opts.site)?;
    super::create_dir(out)?;
    crate::map::write_map(out.join("site.laz"), &s.points, Some(&s.classes))?;
    let ll = |p: &[f64; 2]| origin.to_wgs84(p[0], p[1]);
    let mut roads = Collection::new(None);
    for r in &s.roads {
        roads.polygon(r.iter().map(ll).collect(), &features::Road {});
    }
    crate::fsutil::write_file(&out.join("roads.geojson"), roads.to_text().as_bytes())?;
    let mut poles = Collection::new(None);
    for m in &s.mounts {
        let pole = features::Pole {
            kind: m.kind.clone(),
            osm_id: m.osm_id,
            z: m.position[2],
        };
        poles.point(ll(&[m.position[0], m.position[1]]), &pole);
    }
    crate::fsutil::write_file(&out.join("poles.geojson"), poles.to_text().as_bytes())?;
    let mut csv = String::from("x,y,z,roll_deg,pitch_deg,yaw_deg\n");
    for m in &s.mounts {
        let _ = writeln!(
            csv,
            "{:.3},{:.3},{:.3},0,0,0",
            m.position[0], m.position[1], m.position[2]
        );
    }
    crate::fsutil::write_file(&out.join("poles.csv"), csv.as_bytes())?;
    // The OpenStreetMap cut, as XML, for `roadsight traffic` (netconvert reads XML, not PBF):
    // the site widened by CUT_MARGIN_M, so that traffic enters it from the streets around.
    site::osm::write_cut_xml(osm, &origin, radius_m + CUT_MARGIN_M, &out.join("site.osm"))?;
    let top = s.points.iter().map(|p| p[2]).fold(0.0f64, f64::max);
    let sensors_toml = if let Some(given) = &opts.sensors_toml {
        given.clone()
    } else if s.mounts.is_empty() {
        ctx.observer.note(&format!(
            "roadsight: note: the extract maps no traffic signal, street lamp, pole or mast within {radius_m} m; the scenario places the sensors on a lattice over the site instead (edit its search space, or add poles to poles.csv)"
        ));
        format!(
            "# The extract maps no street furniture here: {count} x {model} on a lattice over the site,\n\
             # 3 to 6 m up (add a `candidates = \"poles.csv\"` list of real poles if you have one).\n\
             [[sensors]]\nname = \"new\"\nmodel = \"{model}\"\ncount = {count}\n\
             search = {{ x = [{:.1}, {:.1}], y = [{:.1}, {:.1}], z = [3.0, 6.0], pitch_deg = [-10.0, 10.0] }}\n\n\
             [optimize]\nmethod = \"exact\"\ncandidate_step = {{ x = {step:.1}, y = {step:.1}, z = 3.0, pitch_deg = 10.0 }}\nrefine = true\nrefine_evaluations = 300\n",
            -radius_m * 0.9,
            radius_m * 0.9,
            -radius_m * 0.9,
            radius_m * 0.9,
            step = (radius_m / 8.0).max(2.0),
        )
    } else {
        format!(
            "# {count} x {model} on the existing poles (signals, lamps, masts): poles.csv.\n\
             [[sensors]]\nname = \"on a pole\"\nmodel = \"{model}\"\ncount = {count}\ncandidates = \"poles.csv\"\n\n\
             [optimize]\nmethod = \"exact\"\n# Refinement turns the chosen sensors on their poles (positions stay).\n\
             candidate_step = {{ roll_deg = 10.0, pitch_deg = 10.0, yaw_deg = 45.0 }}\nrefine = true\nrefine_evaluations = 200\n"
        )
    };
    // At most 64 layers, so the fan walk serves level lidars.
    let zmax = (top + 1.0).min(-1.0 + 64.0 * voxel_m);
    let scenario = format!(
        "# Built by `roadsight site from-osm {} --center {:.5},{:.5} --radius {radius_m}`\n\
         # (OpenStreetMap data, (c) OpenStreetMap contributors, ODbL 1.0).\n\
         # Site frame: east-north-up metres around the centre below.\n\
         #   roadsight optimize scenario.toml --out results/\n\n\
         [site]\norigin = {{ lat = {:.7}, lon = {:.7}, height_m = 0.0 }}\n\n\
         [map]\npath = \"site.laz\"\n\n\
         [space]\nmin = [{:.1}, {:.1}, -1.0]\nmax = [{:.1}, {:.1}, {:.1}]\nvoxel_m = {voxel_m}\n\n\
         [evaluation]\ntraversal = \"exact\"\nmetric = \"lo\"\n\n\
         # The roads within the radius (carriageways), for coverage objectives.\n\
         [[target_areas]]\ngeojson = \"roads.geojson\"\n\n\
         {sensors}",
        file.display(),
        origin.lat,
        origin.lon,
        origin.lat,
        origin.lon,
        -radius_m,
        -radius_m,
        radius_m,
        radius_m,
        zmax,
        sensors = sensors_toml,
    );
    crate::fsutil::write_file(&out.join("scenario.toml"), scenario.as_bytes())?;
    site::preview::write_preview(&s, [0.0, 0.0], radius_m, 4.0, &out.join("preview.png"))?;
    let volume: f64 = s.buildings.iter().map(|(a, h)| a * h).sum();
    let summary = format!(
        "site of {:.0} x {:.0} m around {:.6}, {:.6}: {} ({} m3), {}, {}, {}; {} points\n\
         wrote site.laz, roads.geojson, poles.csv, poles.geojson, site.osm, scenario.toml and preview.png in {} ({:.1} s)\n\
         next: roadsight optimize {} --out {}\n",
        2.0 * radius_m,
        2.0 * radius_m,
        origin.lat,
        origin.lon,
        counted(s.buildings.len(), "building", "buildings"),
        thousands(volume.round() as usize),
        counted(s.trees, "tree", "trees"),
        counted(s.mounts.len(), "mount candidate", "mount candidates"),
        counted(s.roads.len(), "road polygon", "road polygons"),
        thousands(s.points.len()),
        out.display(),
        started.elapsed().as_secs_f64(),
        out.join("scenario.toml").display(),
        out.join("results").display(),
    );
    let files = written(
        out,
        &[
            "site.laz",
            "roads.geojson",
            "poles.csv",
            "poles.geojson",
            "site.osm",
            "scenario.toml",
            "preview.png",
        ],
    );
    done(&summary, files)
}

/// The one map file written at `out`.
fn map_written(out: &Path) -> Outcome {
    Outcome::Written(Written {
        files: vec![out.to_path_buf()],
    })
}

/// The files `names` written into `out`.
fn written(out: &Path, names: &[&str]) -> Outcome {
    Outcome::Written(Written {
        files: names.iter().map(|n| out.join(n)).collect(),
    })
}

/// What `site from-mesh` and `site from-cityjson` put in their scenario.
#[derive(Debug, Clone, Copy)]
pub struct LocalSite<'a> {
    /// The command line that built it, for the scenario's header.
    pub source: &'a str,
    /// The model's CRS, when it states one.
    pub crs: Option<&'a str>,
    /// The scenario's voxel edge.
    pub voxel_m: f64,
    /// The sensor model and how many.
    pub model: &'a str,
    /// How many of it.
    pub count: usize,
}

impl<'a> LocalSite<'a> {
    /// What `source` (the command line) puts in its scenario: `count` x `model` in voxels of
    /// `voxel_m`, without a CRS.
    pub fn new(source: &'a str, voxel_m: f64, model: &'a str, count: usize) -> LocalSite<'a> {
        LocalSite {
            source,
            crs: None,
            voxel_m,
            model,
            count,
        }
    }
}

fn map_output(out: &Path) -> bool {
    crate::map::MapFormat::from_path(out).is_some()
}

/// Writes a site built from a mesh or a city model: `site.laz`, `roads.geojson` (when it has
/// roads), `scenario.toml` (a lattice of candidates over the site) and `preview.png`.
fn write_local(s: &site::Site, how: &LocalSite<'_>, out: &Path) -> Result<(String, Outcome)> {
    crate::sensor::preset(how.model)?;
    if how.count == 0 {
        return Err(Error::Input("--count must be at least 1".into()));
    }
    if !(how.voxel_m.is_finite() && how.voxel_m > 0.0) {
        return Err(Error::Input(
            "--voxel must be a positive number of metres".into(),
        ));
    }
    let b = crate::map::Bounds::of(&s.points)
        .ok_or_else(|| Error::Input("the site has no point".into()))?;
    super::create_dir(out)?;
    crate::map::write_map(out.join("site.laz"), &s.points, Some(&s.classes))?;
    let mut targets = String::new();
    if !s.roads.is_empty() {
        let mut roads = Collection::new(Some(how.crs.unwrap_or("local site frame (metres)")));
        for r in &s.roads {
            roads.polygon(r.clone(), &features::Road {});
        }
        crate::fsutil::write_file(&out.join("roads.geojson"), roads.to_text().as_bytes())?;
        targets = "# The road surfaces of the model, for coverage objectives.\n[[target_areas]]\ngeojson = \"roads.geojson\"\n\n".into();
    }
    let ground = s
        .points
        .iter()
        .zip(&s.classes)
        .filter(|(_, c)| **c == 2 || **c == 11)
        .map(|(p, _)| p[2])
        .fold(f64::INFINITY, f64::min);
    let ground = if ground.is_finite() { ground } else { b.min[2] };
    let (w, d) = (b.max[0] - b.min[0], b.max[1] - b.min[1]);
    let (cx, cy) = (0.5 * (b.min[0] + b.max[0]), 0.5 * (b.min[1] + b.max[1]));
    let zmin = b.min[2].min(ground) - 1.0;
    // At most 64 layers, so the fan walk serves level lidars.
    let zmax = (b.max[2] + 1.0).min(zmin + 64.0 * how.voxel_m);
    let step = (w.max(d) / 16.0).max(2.0);
    let scenario = format!(
        "# Built by `{}`.\n\
         # Coordinates: {} (x, y, z in metres, z up).\n\
         #   roadsight optimize scenario.toml --out results/\n\n\
         [map]\npath = \"site.laz\"\n\n\
         [space]\nmin = [{:.2}, {:.2}, {zmin:.2}]\nmax = [{:.2}, {:.2}, {zmax:.2}]\nvoxel_m = {}\n\n\
         [evaluation]\ntraversal = \"exact\"\nmetric = \"lo\"\n\n\
         {targets}\
         # {} x {} on a lattice over the site, 3 to 6 m above the lowest ground (narrow the\n\
         # search to your mount areas, or give a `candidates = \"poles.csv\"` list of real poles).\n\
         [[sensors]]\nname = \"new\"\nmodel = \"{}\"\ncount = {}\n\
         search = {{ x = [{:.1}, {:.1}], y = [{:.1}, {:.1}], z = [{:.1}, {:.1}], pitch_deg = [-10.0, 10.0] }}\n\n\
         [optimize]\nmethod = \"exact\"\ncandidate_step = {{ x = {step:.1}, y = {step:.1}, z = 3.0, pitch_deg = 10.0 }}\nrefine = true\nrefine_evaluations = 300\n",
        how.source,
        how.crs.unwrap_or("the mesh's own frame"),
        b.min[0],
        b.min[1],
        b.max[0],
        b.max[1],
        how.voxel_m,
        how.count,
        how.model,
        how.model,
        how.count,
        cx - 0.45 * w,
        cx + 0.45 * w,
        cy - 0.45 * d,
        cy + 0.45 * d,
        ground + 3.0,
        ground + 6.0,
    );
    crate::fsutil::write_file(&out.join("scenario.toml"), scenario.as_bytes())?;
    let radius = 0.5 * w.max(d);
    let px = (1024.0 / (2.0 * radius)).clamp(0.5, 4.0);
    site::preview::write_preview(s, [cx, cy], radius, px, &out.join("preview.png"))?;
    let names: &[&str] = if s.roads.is_empty() {
        &["site.laz", "scenario.toml", "preview.png"]
    } else {
        &["site.laz", "roads.geojson", "scenario.toml", "preview.png"]
    };
    let text = format!(
        "site of {w:.0} x {d:.0} m ({:.1} to {:.1} m high): {}, {}; {} points\n\
         wrote site.laz, {}scenario.toml and preview.png in {}\n\
         next: roadsight optimize {} --out {}\n",
        b.min[2],
        b.max[2],
        counted(s.buildings.len(), "building", "buildings"),
        counted(s.roads.len(), "road polygon", "road polygons"),
        thousands(s.points.len()),
        if s.roads.is_empty() {
            ""
        } else {
            "roads.geojson, "
        },
        out.display(),
        out.join("scenario.toml").display(),
        out.join("results").display(),
    );
    Ok((text, written(out, names)))
}

/// `roadsight site from-mesh`: the mesh's surfaces as a point cloud (when `out` is a map file)
/// or as a site folder.
pub fn from_mesh(
    file: &Path,
    spacing_m: f64,
    ground: &str,
    how: &LocalSite<'_>,
    out: &Path,
) -> Result<Output> {
    if !(spacing_m.is_finite() && spacing_m > 0.0) {
        return Err(Error::Input(
            "--spacing must be a positive number of metres".into(),
        ));
    }
    let mesh = site::mesh::read_mesh(file)?;
    let ground = site::terrain::Ground::parse(ground)?;
    let part = site::terrain::Part {
        mesh: &mesh,
        class: 6,
    };
    let s = site::terrain::from_meshes(&[part], &ground, spacing_m, None)?;
    let b = crate::map::Bounds::of(&s.points)
        .ok_or_else(|| Error::Input(format!("{}: the mesh has no point", file.display())))?;
    let head = format!(
        "{} triangles ({}) sampled every {spacing_m} m into {} points, {:.1} x {:.1} x {:.1} m\n",
        thousands(mesh.triangles.len()),
        if mesh.is_closed() { "closed" } else { "open" },
        thousands(s.points.len()),
        b.max[0] - b.min[0],
        b.max[1] - b.min[1],
        b.max[2] - b.min[2],
    );
    if map_output(out) {
        crate::map::write_map(out, &s.points, Some(&s.classes))?;
        return done(
            &format!("{head}wrote {}\n", out.display()),
            map_written(out),
        );
    }
    let (tail, files) = write_local(&s, how, out)?;
    done(&format!("{head}{tail}"), files)
}

/// Parses `MINX,MINY,MAXX,MAXY`.
pub fn parse_bbox(s: &str) -> Result<([f64; 2], [f64; 2])> {
    let [a, b, c, d] = crate::geo::parse_corners(s, "MINX,MINY,MAXX,MAXY in the model's CRS")?;
    Ok(([a, b], [c, d]))
}

/// `roadsight site from-cityjson`.
pub fn from_cityjson(
    file: &Path,
    lod: Option<f64>,
    bbox: Option<&str>,
    spacing_m: f64,
    ground: &str,
    how: &LocalSite<'_>,
    out: &Path,
) -> Result<Output> {
    let crop = bbox.map(parse_bbox).transpose()?;
    let started = std::time::Instant::now();
    let model = site::cityjson::read_cityjson(file, lod)?;
    let tins: Vec<&site::cityjson::CityObject> = model
        .objects
        .iter()
        .filter(|o| o.kind == "TINRelief")
        .collect();
    let ground = match ground {
        "auto" if tins.is_empty() => site::terrain::Ground::Flat(None),
        "auto" => site::terrain::Ground::None,
        other => site::terrain::Ground::parse(other)?,
    };
    let parts: Vec<site::terrain::Part<'_>> = model
        .objects
        .iter()
        .map(|o| site::terrain::Part {
            mesh: &o.mesh,
            class: o.class(),
        })
        .collect();
    let mut s = site::terrain::from_meshes(&parts, &ground, spacing_m, crop)?;
    let keep = |p: &[f64; 2]| {
        crop.is_none_or(|(lo, hi)| p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1])
    };
    for o in model.objects.iter().filter(|o| o.class() == 11) {
        for r in &o.rings {
            let ring: Vec<[f64; 2]> = r.iter().map(|p| [p[0], p[1]]).collect();
            if ring.iter().any(keep) && crate::objective::coverage::ring_area(&ring).abs() > 0.5 {
                s.roads.push(ring);
            }
        }
    }
    let mut kinds: std::collections::BTreeMap<&str, usize> = std::collections::BTreeMap::new();
    for o in &model.objects {
        *kinds.entry(o.kind.as_str()).or_default() += 1;
    }
    let head = format!(
        "CityJSON {} ({}): {} objects ({}), {} skipped (no surface at the LOD asked, or templates); {} TIN terrain; {:.1} s\n",
        model.version,
        model.crs.as_deref().unwrap_or("no CRS stated"),
        model.objects.len(),
        kinds
            .iter()
            .map(|(k, n)| format!("{n} {k}"))
            .collect::<Vec<_>>()
            .join(", "),
        model.skipped,
        if tins.is_empty() { "no" } else { "with" },
        started.elapsed().as_secs_f64(),
    );
    if map_output(out) {
        crate::map::write_map(out, &s.points, Some(&s.classes))?;
        return done(
            &format!(
                "{head}wrote {} ({} points)\n",
                out.display(),
                thousands(s.points.len())
            ),
            map_written(out),
        );
    }
    let how = LocalSite {
        crs: model.crs.as_deref(),
        ..*how
    };
    let (tail, files) = write_local(&s, &how, out)?;
    done(&format!("{head}{tail}"), files)
}
