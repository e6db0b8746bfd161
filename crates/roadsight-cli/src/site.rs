//! `roadsight site from-osm`: a site (map, roads, mount candidates, scenario, preview) from
//! OpenStreetMap.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, Result};
use roadsight::geo::Origin;
use roadsight::site::{self, SiteOptions};
use serde_json::json;

use crate::commands::{BadInput, stdout_text};
use crate::output::thousands;

/// Parses `LAT,LON`.
pub fn parse_center(s: &str) -> Result<Origin> {
    let parts: Vec<f64> = s
        .split(',')
        .map(|p| p.trim().parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| BadInput(format!("--center takes LAT,LON in degrees, got `{s}`")))?;
    let [lat, lon] = parts[..] else {
        return Err(BadInput(format!("--center takes LAT,LON in degrees, got `{s}`")).into());
    };
    let o = Origin {
        lat,
        lon,
        height_m: 0.0,
    };
    o.validate()?;
    Ok(o)
}

/// Writes the site's files into `out`.
#[allow(clippy::too_many_arguments)]
pub fn from_osm(
    file: &Path,
    origin: Origin,
    radius_m: f64,
    spacing_m: f64,
    voxel_m: f64,
    model: &str,
    count: usize,
    out: &Path,
) -> Result<()> {
    roadsight::sensor::preset(model)?;
    if !(voxel_m.is_finite() && voxel_m > 0.0) {
        return Err(BadInput("--voxel must be a positive number of metres".into()).into());
    }
    let started = std::time::Instant::now();
    let osm = site::osm::read_osm(file)?;
    let opts = SiteOptions {
        origin,
        radius_m,
        spacing_m,
    };
    let s = site::from_osm(&osm, &opts)?;
    std::fs::create_dir_all(out)
        .with_context(|| format!("creating the output folder {}", out.display()))?;
    roadsight::map::write_map(out.join("site.laz"), &s.points, Some(&s.classes))?;
    let ll = |p: &[f64; 2]| origin.to_wgs84(p[0], p[1]);
    let roads = json!({
        "type": "FeatureCollection",
        "features": s.roads.iter().map(|r| {
            let mut ring: Vec<[f64; 2]> = r.iter().map(ll).collect();
            if let Some(first) = ring.first().copied() { ring.push(first); }
            json!({"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [ring]}})
        }).collect::<Vec<_>>(),
    });
    roadsight::fsutil::write_file(&out.join("roads.geojson"), format!("{roads}\n").as_bytes())?;
    let poles = json!({
        "type": "FeatureCollection",
        "features": s.mounts.iter().map(|m| json!({
            "type": "Feature",
            "properties": {"kind": m.kind, "osm_id": m.osm_id, "z": m.position[2]},
            "geometry": {"type": "Point", "coordinates": ll(&[m.position[0], m.position[1]])},
        })).collect::<Vec<_>>(),
    });
    roadsight::fsutil::write_file(&out.join("poles.geojson"), format!("{poles}\n").as_bytes())?;
    let mut csv = String::from("x,y,z,roll_deg,pitch_deg,yaw_deg\n");
    for m in &s.mounts {
        let _ = writeln!(
            csv,
            "{:.3},{:.3},{:.3},0,0,0",
            m.position[0], m.position[1], m.position[2]
        );
    }
    roadsight::fsutil::write_file(&out.join("poles.csv"), csv.as_bytes())?;
    let top = s.points.iter().map(|p| p[2]).fold(0.0f64, f64::max);
    let sensors_toml = if s.mounts.is_empty() {
        eprintln!(
            "roadsight: note: the extract maps no traffic signal, street lamp, pole or mast within {radius_m} m; the scenario places the sensors on a lattice over the site instead (edit its search space, or add poles to poles.csv)"
        );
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
        "# Built by `roadsight site from-osm {}` (OpenStreetMap data, (c) OpenStreetMap contributors,\n\
         # ODbL 1.0). Site frame: east-north-up metres around the centre below.\n\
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
        -radius_m,
        -radius_m,
        radius_m,
        radius_m,
        zmax,
        sensors = sensors_toml,
    );
    roadsight::fsutil::write_file(&out.join("scenario.toml"), scenario.as_bytes())?;
    site::preview::write_preview(&s, radius_m, 4.0, &out.join("preview.png"))?;
    let volume: f64 = s.buildings.iter().map(|(a, h)| a * h).sum();
    stdout_text(&format!(
        "site of {:.0} x {:.0} m around {:.6}, {:.6}: {} buildings ({} m3), {} trees, {} mount candidates, {} road polygons; {} points\n\
         wrote site.laz, roads.geojson, poles.csv, poles.geojson, scenario.toml and preview.png in {} ({:.1} s)\n\
         next: roadsight optimize {} --out {}\n",
        2.0 * radius_m,
        2.0 * radius_m,
        origin.lat,
        origin.lon,
        s.buildings.len(),
        thousands(volume.round() as usize),
        s.trees,
        s.mounts.len(),
        s.roads.len(),
        thousands(s.points.len()),
        out.display(),
        started.elapsed().as_secs_f64(),
        out.join("scenario.toml").display(),
        out.join("results").display(),
    ))
}

/// `roadsight site from-mesh`: the mesh's surfaces as a point cloud.
pub fn from_mesh(file: &Path, spacing_m: f64, out: &Path) -> Result<()> {
    if !(spacing_m.is_finite() && spacing_m > 0.0) {
        return Err(BadInput("--spacing must be a positive number of metres".into()).into());
    }
    let mesh = site::mesh::read_obj(file)?;
    let points = mesh.sample(spacing_m);
    roadsight::map::write_map(out, &points, None)?;
    let b = roadsight::map::Bounds::of(&points).context("the mesh has no point")?;
    stdout_text(&format!(
        "{} triangles ({}) sampled every {spacing_m} m into {} points, {:.1} x {:.1} x {:.1} m; wrote {}\n",
        thousands(mesh.triangles.len()),
        if mesh.is_closed() { "closed" } else { "open" },
        thousands(points.len()),
        b.max[0] - b.min[0],
        b.max[1] - b.min[1],
        b.max[2] - b.min[2],
        out.display()
    ))
}
