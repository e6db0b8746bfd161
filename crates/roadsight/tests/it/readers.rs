//! The shipped reader fixtures: a real LAZ with a CRS, and a binary_compressed PCD.

use std::path::{Path, PathBuf};

use roadsight::grid::{OccupancySpace, SpaceSpec};
use roadsight::map::{MapFormat, read_map, write_map};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(name)
}

#[test]
fn autzen_laz_keeps_its_crs_units_and_classes() {
    let cloud = read_map(fixture("autzen_small.laz")).unwrap();
    assert_eq!(cloud.info.format, MapFormat::Laz);
    assert_eq!(cloud.points.len(), 2000);
    assert!(cloud.info.crs.as_deref().unwrap().contains("Lambert"));
    assert!(cloud.info.units.as_deref().unwrap().contains("foot"));
    assert_eq!(cloud.classification.as_ref().unwrap().len(), 2000);
    // Lambert coordinates in feet: millions, kept to the file's 0.01 scale.
    let b = cloud.bounds();
    assert!(b.min[0] > 600_000.0 && b.min[1] > 800_000.0, "{b:?}");
    for p in &cloud.points[..50] {
        let cents = p[0] * 100.0;
        assert!((cents - cents.round()).abs() < 1e-4, "{}", p[0]);
    }
}

#[test]
fn compressed_pcd_reads_and_voxelises() {
    let cloud = read_map(fixture("small_compressed.pcd")).unwrap();
    assert_eq!(cloud.info.format, MapFormat::Pcd);
    assert!(cloud.info.variant.contains("binary_compressed"));
    assert_eq!(cloud.points.len(), 1760);
    let spec = SpaceSpec::around(cloud.bounds(), 0.5);
    let space = OccupancySpace::from_cloud(spec, &cloud).unwrap();
    assert!(space.weighted_count() > 0);
    assert_eq!(
        space.point_counts().1,
        0,
        "a space around the bounds holds every point"
    );
}

#[test]
fn every_writer_round_trips_through_its_reader() {
    let dir = tempfile::tempdir().unwrap();
    let points: Vec<[f64; 3]> = (0..500)
        .map(|i| {
            [
                500_000.0 + i as f64 * 0.013,
                6_700_000.0 - i as f64 * 0.007,
                12.5 + (i % 7) as f64,
            ]
        })
        .collect();
    let classes: Vec<u8> = (0..500).map(|i| (i % 3) as u8 + 1).collect();
    for name in ["a.las", "a.laz", "a.ply", "a.pcd"] {
        let path = dir.path().join(name);
        write_map(&path, &points, Some(&classes)).unwrap();
        let back = read_map(&path).unwrap();
        assert_eq!(back.points.len(), points.len(), "{name}");
        for (a, b) in points.iter().zip(&back.points) {
            for k in 0..3 {
                assert!(
                    (a[k] - b[k]).abs() <= 0.0005 + 1e-9,
                    "{name}: {a:?} vs {b:?}"
                );
            }
        }
        if name.starts_with("a.la") {
            assert_eq!(back.classification.as_deref(), Some(&classes[..]));
        }
        // No temporary file is left beside the output.
        let left: Vec<_> = std::fs::read_dir(dir.path())
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().contains(".tmp"))
            .collect();
        assert!(left.is_empty());
    }
    assert!(write_map(dir.path().join("a.obj"), &points, None).is_err());
}
