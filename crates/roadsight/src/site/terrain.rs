//! Sites from meshes and city models, and the terrain under them.
//!
//! A mesh or a city model is sampled into points, class by class (see
//! [`super::cityjson`] for the classes of city objects; a plain mesh is class 6), so the rest
//! of the pipeline reads it as it reads a lidar scan. The terrain is one of:
//! - **flat**: a plane at a given height, or at the lowest vertex, over the site's footprint;
//! - **the ground class (2) of a LAS/LAZ file**, taken as it is (cropped to the site);
//! - **a TIN**: a terrain mesh (CityJSON `TINRelief`, or any mesh file), sampled like the rest.

use std::path::PathBuf;

use super::Site;
use super::mesh::Mesh;
use crate::{Error, Result};

/// The terrain of a site built from meshes.
#[derive(Debug, Clone, PartialEq)]
pub enum Ground {
    /// No terrain added.
    None,
    /// A flat plane at this height; `None`: at the lowest vertex of the site.
    Flat(Option<f64>),
    /// The class-2 points of a LAS/LAZ file.
    Las(PathBuf),
    /// A terrain mesh.
    Tin(Mesh),
}

impl Ground {
    /// Parses `--ground`: `none`, `flat`, `flat:Z`, or a path (`.las`/`.laz`: its ground class;
    /// a mesh: a TIN).
    ///
    /// # Errors
    /// [`Error::InvalidField`] for a `flat:` height that is not a number; as
    /// [`super::mesh::read_mesh`] for a mesh file.
    pub fn parse(s: &str) -> Result<Ground> {
        match s {
            "none" => Ok(Ground::None),
            "flat" => Ok(Ground::Flat(None)),
            _ => {
                if let Some(z) = s.strip_prefix("flat:") {
                    let z = z
                        .trim()
                        .parse::<f64>()
                        .ok()
                        .filter(|z| z.is_finite())
                        .ok_or_else(|| {
                            Error::field(
                                "--ground",
                                format!("`{s}`: flat:Z takes a height in metres"),
                            )
                        })?;
                    return Ok(Ground::Flat(Some(z)));
                }
                let path = PathBuf::from(s);
                let ext = path
                    .extension()
                    .and_then(|e| e.to_str())
                    .unwrap_or_default()
                    .to_ascii_lowercase();
                if ext == "las" || ext == "laz" {
                    Ok(Ground::Las(path))
                } else {
                    super::mesh::read_mesh(&path).map(Ground::Tin)
                }
            }
        }
    }
}

/// One part of a site: a mesh and its LAS class.
#[derive(Debug, Clone, Copy)]
pub struct Part<'a> {
    /// The surfaces.
    pub mesh: &'a Mesh,
    /// Their LAS class.
    pub class: u8,
}

/// Samples `parts` every `spacing_m`, keeps what lies inside `crop` (x, y bounds; `None`:
/// everything), and adds the terrain over the crop (or over the parts' footprint).
///
/// Buildings (class 6) are listed with their footprint (half the area of their surfaces seen
/// from above: the footprint of a closed solid) and height.
///
/// # Errors
/// [`Error::InvalidField`] for a non-positive spacing or an empty crop; [`Error::Io`] /
/// [`Error::Parse`] when the LAS terrain cannot be read or holds no class-2 point inside the
/// site.
pub fn from_meshes(
    parts: &[Part<'_>],
    ground: &Ground,
    spacing_m: f64,
    crop: Option<([f64; 2], [f64; 2])>,
) -> Result<Site> {
    if !(spacing_m.is_finite() && spacing_m > 0.0) {
        return Err(Error::field(
            "--spacing",
            "must be a positive number of metres",
        ));
    }
    let keep = |p: &[f64; 3]| {
        crop.is_none_or(|(lo, hi)| p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1])
    };
    let mut site = Site::default();
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    let mut add = |site: &mut Site, points: Vec<[f64; 3]>, class: u8| {
        for p in points.into_iter().filter(keep) {
            for a in 0..3 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
            site.points.push(p);
            site.classes.push(class);
        }
    };
    for part in parts {
        let before = site.points.len();
        add(&mut site, part.mesh.sample(spacing_m), part.class);
        if part.class == 6 && site.points.len() > before {
            let (mut zlo, mut zhi, mut seen) = (f64::INFINITY, f64::NEG_INFINITY, 0.0);
            for v in &part.mesh.vertices {
                zlo = zlo.min(v[2]);
                zhi = zhi.max(v[2]);
            }
            for t in &part.mesh.triangles {
                let [a, b, c] = t.map(|i| part.mesh.vertices[i]);
                seen += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])).abs();
            }
            // A closed solid's roofs and floor both project onto its footprint.
            site.buildings.push((seen / 2.0, zhi - zlo));
        }
    }
    if site.points.is_empty() {
        return Err(Error::field(
            "--bbox",
            "no surface lies inside the crop; check the box against the model's coordinates (`roadsight site from-cityjson` prints them)",
        ));
    }
    let (flo, fhi) = match crop {
        Some((a, b)) => (a, b),
        None => ([lo[0], lo[1]], [hi[0], hi[1]]),
    };
    let ground_points = match ground {
        Ground::None => Vec::new(),
        Ground::Flat(z) => {
            let z = z.unwrap_or(lo[2]);
            let (nx, ny) = (
                ((fhi[0] - flo[0]) / spacing_m).floor() as usize,
                ((fhi[1] - flo[1]) / spacing_m).floor() as usize,
            );
            let mut g = Vec::with_capacity((nx + 1) * (ny + 1));
            for i in 0..=nx {
                for j in 0..=ny {
                    g.push([
                        flo[0] + i as f64 * spacing_m,
                        flo[1] + j as f64 * spacing_m,
                        z,
                    ]);
                }
            }
            g
        }
        Ground::Las(path) => {
            let cloud = crate::map::read_map(path)?;
            let Some(classes) = &cloud.classification else {
                return Err(Error::parse(
                    path,
                    None,
                    "has no classification; classify its ground first (PDAL filters.smrf or filters.pmf, class 2)",
                ));
            };
            let g: Vec<[f64; 3]> = cloud
                .points
                .iter()
                .zip(classes)
                .filter(|(p, c)| {
                    **c == 2 && p[0] >= flo[0] && p[0] <= fhi[0] && p[1] >= flo[1] && p[1] <= fhi[1]
                })
                .map(|(p, _)| *p)
                .collect();
            if g.is_empty() {
                return Err(Error::parse(
                    path,
                    None,
                    format!(
                        "holds no ground point (class 2) inside the site ({:.1}, {:.1}) to ({:.1}, {:.1}); check that it covers the site in the same CRS, or use --ground flat",
                        flo[0], flo[1], fhi[0], fhi[1]
                    ),
                ));
            }
            g
        }
        Ground::Tin(mesh) => mesh
            .sample(spacing_m)
            .into_iter()
            .filter(|p| p[0] >= flo[0] && p[0] <= fhi[0] && p[1] >= flo[1] && p[1] <= fhi[1])
            .collect(),
    };
    site.classes
        .extend(std::iter::repeat_n(2u8, ground_points.len()));
    site.points.extend(ground_points);
    Ok(site)
}
