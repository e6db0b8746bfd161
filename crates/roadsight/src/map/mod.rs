//! Point-cloud maps: readers for LAS/LAZ, PCD, PLY and XYZ/CSV text, and the validated
//! [`PointCloud`] they produce.
//!
//! Coordinates stay `f64` until the occupancy space subtracts its origin, so UTM-sized values keep
//! millimetres.

use std::path::{Path, PathBuf};

use crate::{Error, Result};

mod las;
mod pcd;
pub(crate) mod ply;
mod xyz;

/// The file formats roadsight reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MapFormat {
    /// ASPRS LAS 1.0-1.4.
    Las,
    /// LASzip-compressed LAS.
    Laz,
    /// Point Cloud Library PCD (ascii, binary, binary_compressed).
    Pcd,
    /// Stanford PLY (ascii, binary little and big endian).
    Ply,
    /// Whitespace- or comma-separated text, x y z first (`.xyz`, `.txt`, `.csv`).
    Xyz,
}

impl MapFormat {
    /// The format a file name's extension stands for, if any.
    pub fn from_path(path: &Path) -> Option<MapFormat> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        Some(match ext.as_str() {
            "las" => MapFormat::Las,
            "laz" => MapFormat::Laz,
            "pcd" => MapFormat::Pcd,
            "ply" => MapFormat::Ply,
            "xyz" | "txt" | "csv" | "pts" => MapFormat::Xyz,
            _ => return None,
        })
    }

    /// A short name, as `inspect` prints it.
    pub fn name(self) -> &'static str {
        match self {
            MapFormat::Las => "LAS",
            MapFormat::Laz => "LAZ",
            MapFormat::Pcd => "PCD",
            MapFormat::Ply => "PLY",
            MapFormat::Xyz => "XYZ",
        }
    }
}

/// Axis-aligned bounds of a set of points, in the file's coordinates.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Bounds {
    /// The smallest x, y, z.
    pub min: [f64; 3],
    /// The largest x, y, z.
    pub max: [f64; 3],
}

impl Bounds {
    /// The bounds of `points`, or `None` when there are none.
    pub fn of(points: &[[f64; 3]]) -> Option<Bounds> {
        let first = *points.first()?;
        let mut b = Bounds {
            min: first,
            max: first,
        };
        for p in points {
            for a in 0..3 {
                b.min[a] = b.min[a].min(p[a]);
                b.max[a] = b.max[a].max(p[a]);
            }
        }
        Some(b)
    }
}

/// What a map file says about itself, beyond its points.
#[derive(Debug, Clone, serde::Serialize)]
pub struct MapInfo {
    /// The file that was read.
    pub path: PathBuf,
    /// Its format.
    pub format: MapFormat,
    /// A format detail: LAS version and point format, PCD `DATA` kind, PLY encoding, text
    /// delimiter.
    pub variant: String,
    /// The coordinate reference system where the file states one (WKT or GeoTIFF keys for LAS,
    /// a `comment crs` line for PLY), else `None`.
    pub crs: Option<String>,
    /// Linear units where the file states them (e.g. `metre`, `US survey foot`), else `None`.
    pub units: Option<String>,
}

/// A validated point cloud: every coordinate finite, at least one point.
#[derive(Debug, Clone)]
pub struct PointCloud {
    /// The points, in the file's coordinates (x, y, z).
    pub points: Vec<[f64; 3]>,
    /// Per-point classification (LAS) where the file has one, same length as `points`.
    pub classification: Option<Vec<u8>>,
    /// What the file says about itself.
    pub info: MapInfo,
}

impl PointCloud {
    /// The bounds of the points (never `None`: a `PointCloud` holds at least one point).
    pub fn bounds(&self) -> Bounds {
        Bounds::of(&self.points).unwrap_or(Bounds {
            min: [0.0; 3],
            max: [0.0; 3],
        })
    }

    /// Checks the invariants (at least one point, all coordinates finite) of freshly read points.
    pub(crate) fn validated(
        points: Vec<[f64; 3]>,
        classification: Option<Vec<u8>>,
        info: MapInfo,
    ) -> Result<PointCloud> {
        if points.is_empty() {
            return Err(Error::EmptyMap {
                path: info.path,
                message: "the file holds no point; check that it is the map you meant".into(),
            });
        }
        if let Some(i) = points.iter().position(|p| !p.iter().all(|c| c.is_finite())) {
            let p = points[i];
            return Err(Error::parse(
                info.path,
                None,
                format!(
                    "point {i} has a non-finite coordinate ({}, {}, {}); remove NaN and infinite \
                     points first (e.g. PDAL filters.range or CloudCompare's filter by value)",
                    p[0], p[1], p[2]
                ),
            ));
        }
        Ok(PointCloud {
            points,
            classification,
            info,
        })
    }
}

/// Refuses points with a non-finite coordinate before they are written.
pub(crate) fn check_finite(points: &[[f64; 3]]) -> Result<()> {
    match points.iter().position(|p| !p.iter().all(|c| c.is_finite())) {
        None => Ok(()),
        Some(i) => Err(Error::field(
            format!("points[{i}]"),
            "has a non-finite coordinate; remove it before writing",
        )),
    }
}

/// Reads a map, choosing the reader by the file's extension.
///
/// # Errors
/// [`Error::Io`] when the file cannot be read, [`Error::UnsupportedFormat`] for an unknown
/// extension, [`Error::Parse`] for a malformed file or a non-finite coordinate, and
/// [`Error::EmptyMap`] for a file without points.
pub fn read_map(path: impl AsRef<Path>) -> Result<PointCloud> {
    let path = path.as_ref();
    let format = MapFormat::from_path(path).ok_or_else(|| Error::UnsupportedFormat {
        path: path.to_path_buf(),
        message:
            "unknown extension; roadsight reads .las, .laz, .pcd, .ply, .xyz, .txt, .csv and .pts"
                .into(),
    })?;
    if !path.exists() {
        return Err(Error::io(
            path,
            std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"),
        ));
    }
    match format {
        MapFormat::Las | MapFormat::Laz => las::read(path, format),
        MapFormat::Pcd => pcd::read(path),
        MapFormat::Ply => ply::read(path),
        MapFormat::Xyz => xyz::read(path),
    }
}

/// Writes points to a map file chosen by extension: `.las` / `.laz` (LAS 1.4, millimetre
/// scale, with the classes when given), `.ply` (binary little endian, double x y z) or `.pcd`
/// (binary; float x y z, or double where a coordinate exceeds 65,536). The file is written to a temporary name beside it and renamed, so a
/// failed write never leaves a half-written file.
///
/// # Errors
/// [`Error::UnsupportedFormat`] for another extension, [`Error::Io`] when writing fails.
pub fn write_map(
    path: impl AsRef<Path>,
    points: &[[f64; 3]],
    classification: Option<&[u8]>,
) -> Result<()> {
    let path = path.as_ref();
    match MapFormat::from_path(path) {
        Some(MapFormat::Las | MapFormat::Laz) => las::write(path, points, classification),
        Some(MapFormat::Ply) => ply::write_binary_le(path, points),
        Some(MapFormat::Pcd) => pcd::write_binary(path, points),
        _ => Err(Error::UnsupportedFormat {
            path: path.to_path_buf(),
            message: "roadsight writes maps as .laz, .las, .ply or .pcd".into(),
        }),
    }
}
