//! Every reader of the library fed raw bytes: the entry point of the fuzz targets in `fuzz/`
//! and of the test that replays their corpora (`tests/it/fuzz_corpus.rs`).
//!
//! The readers take paths (they name the file in their errors and pick the format by its
//! extension), so [`read_bytes`] writes the bytes to a file with the reader's extension in a
//! folder of the system's temporary directory and reads it back with the public reader. A
//! reader may accept the bytes or refuse them with an [`Error`]; anything else (a panic, an
//! abort, an allocation that does not fit) is a bug.

use std::path::{Path, PathBuf};

use crate::{Error, Result};

/// The readers that can be fuzzed: a name (the fuzz target's) and the extension the file is
/// given.
pub const READERS: &[(&str, &str)] = &[
    ("las", "las"),
    ("laz", "laz"),
    ("pcd", "pcd"),
    ("ply", "ply"),
    ("xyz", "xyz"),
    ("csv", "csv"),
    ("osm", "osm"),
    ("pbf", "osm.pbf"),
    ("cityjson", "city.json"),
    ("obj", "obj"),
    ("gltf", "gltf"),
    ("glb", "glb"),
    ("geojson", "geojson"),
    ("scenario", "toml"),
    ("sensor", "toml"),
    ("poses", "csv"),
    ("traffic", "csv"),
    ("fcd", "xml"),
];

/// Feeds `bytes` to the reader named `reader` (one of [`READERS`]).
///
/// # Errors
/// Whatever the reader says of the bytes; [`Error::Io`] when the temporary file cannot be
/// written; [`Error::InvalidField`] for a reader name that is not in [`READERS`].
pub fn read_bytes(reader: &str, bytes: &[u8]) -> Result<()> {
    let Some(&(_, ext)) = READERS.iter().find(|(name, _)| *name == reader) else {
        return read_path(reader, Path::new(""));
    };
    let path = input_path(ext)?;
    std::fs::write(&path, bytes).map_err(|e| Error::io(&path, e))?;
    let result = read_path(reader, &path);
    let _ = std::fs::remove_file(&path);
    result
}

/// The file one thread of this process feeds its reader through.
fn input_path(ext: &str) -> Result<PathBuf> {
    let dir = std::env::temp_dir().join(format!("roadsight-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
    let thread = format!("{:?}", std::thread::current().id())
        .chars()
        .filter(char::is_ascii_digit)
        .collect::<String>();
    Ok(dir.join(format!("input-{thread}.{ext}")))
}

fn read_path(reader: &str, path: &Path) -> Result<()> {
    let helsinki = crate::geo::Origin {
        lat: 60.17,
        lon: 24.94,
        height_m: 0.0,
    };
    match reader {
        "las" | "laz" | "pcd" | "xyz" | "csv" => crate::map::read_map(path).map(drop),
        "ply" => {
            let points = crate::map::read_map(path).map(drop);
            let mesh = crate::site::mesh::read_mesh(path).map(drop);
            points.and(mesh)
        }
        "osm" | "pbf" => crate::site::osm::read_osm(path).map(drop),
        "cityjson" => crate::site::cityjson::read_cityjson(path, None).map(drop),
        "obj" | "gltf" | "glb" => crate::site::mesh::read_mesh(path).map(drop),
        "geojson" => {
            // Without an origin, WGS84 coordinates are refused; the refusal must not panic
            // either, but the result is that of the readers given one.
            let _ = crate::optimize::search::read_geojson_polygons(path, None);
            let polygons =
                crate::optimize::search::read_geojson_polygons(path, Some(&helsinki)).map(drop);
            let points =
                crate::placement::candidates::read_geojson_points(path, Some(&helsinki)).map(drop);
            polygons.and(points)
        }
        "scenario" => crate::scenario::Scenario::from_file(path).map(drop),
        "sensor" => crate::sensor::SensorModel::from_file(path).map(drop),
        "poses" => crate::scenario::read_poses_csv(path).map(drop),
        "traffic" => crate::traffic::csv::read_csv(path).map(drop),
        "fcd" => {
            // The bytes as a SUMO network's location (which must not panic either), then as FCD in
            // longitude and latitude with its own vTypes.
            let source = crate::traffic::fcd::FcdSource {
                path: path.to_path_buf(),
                coordinates: crate::traffic::fcd::Coordinates::Geo,
                vtypes: vec![path.to_path_buf()],
            };
            let _ = crate::traffic::fcd::read_net_location(path);
            crate::traffic::fcd::read_fcd_at(&source, Some(&helsinki), Some(10.0)).map(drop)
        }
        other => Err(Error::field(
            "reader",
            format!("`{other}` is not one of roadsight::fuzz::READERS"),
        )),
    }
}
