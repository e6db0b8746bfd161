//! `site from-osm` on a hand-written OSM XML extract, then `optimize` on what it wrote.

use super::*;
use predicates::prelude::PredicateBooleanExt;

/// A 60 x 60 m block around 60.17 N, 24.94 E: one building, two signals, a lamp, a road.
fn extract(dir: &Path) -> PathBuf {
    // About 1.1e-5 degrees of latitude and 2.2e-5 of longitude per metre here.
    let (lat0, lon0) = (60.17, 24.94);
    let at = |x: f64, y: f64| (lat0 + y / 111_400.0, lon0 + x / 55_500.0);
    let mut s = String::from("<osm version=\"0.6\">\n");
    let mut node = |id: i64, x: f64, y: f64, tags: &str| {
        let (lat, lon) = at(x, y);
        s += &format!("<node id=\"{id}\" lat=\"{lat:.8}\" lon=\"{lon:.8}\">{tags}</node>\n");
    };
    node(1, 5.0, 5.0, "");
    node(2, 20.0, 5.0, "");
    node(3, 20.0, 20.0, "");
    node(4, 5.0, 20.0, "");
    node(5, -25.0, -2.0, "");
    node(6, 25.0, -2.0, "");
    node(10, -8.0, 3.0, "<tag k=\"highway\" v=\"traffic_signals\"/>");
    node(11, 8.0, -7.0, "<tag k=\"highway\" v=\"traffic_signals\"/>");
    node(12, -15.0, -8.0, "<tag k=\"highway\" v=\"street_lamp\"/>");
    s += "<way id=\"100\"><nd ref=\"1\"/><nd ref=\"2\"/><nd ref=\"3\"/><nd ref=\"4\"/><nd ref=\"1\"/>\
          <tag k=\"building\" v=\"yes\"/><tag k=\"building:levels\" v=\"3\"/></way>\n\
          <way id=\"101\"><nd ref=\"5\"/><nd ref=\"6\"/><tag k=\"highway\" v=\"secondary\"/></way>\n</osm>\n";
    let p = dir.join("block.osm");
    std::fs::write(&p, s).unwrap();
    p
}

#[test]
fn from_osm_writes_a_site_that_optimizes() {
    let dir = tempfile::tempdir().unwrap();
    let osm = extract(dir.path());
    let out = dir.path().join("site");
    roadsight()
        .args(["site", "from-osm"])
        .arg(&osm)
        .args([
            "--center",
            "60.17,24.94",
            "--radius",
            "30",
            "--spacing",
            "0.3",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success()
        .stdout(contains("1 building (").and(contains("3 mount candidates")));
    for f in [
        "site.laz",
        "roads.geojson",
        "poles.csv",
        "poles.geojson",
        "scenario.toml",
        "preview.png",
    ] {
        assert!(out.join(f).exists(), "missing {f}");
    }
    let png = std::fs::read(out.join("preview.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let roads: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("roads.geojson")).unwrap()).unwrap();
    assert_eq!(roads["features"].as_array().unwrap().len(), 1);
    let results = out.join("results");
    roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(&results)
        .arg(out.join("scenario.toml"))
        .assert()
        .success()
        .stdout(contains("proven optimal"));
    let r = result(&results);
    assert_eq!(r["candidates"], 3);
    assert_eq!(r["sensors"].as_array().unwrap().len(), 2);
}

#[test]
fn from_osm_refuses_a_bad_centre() {
    let dir = tempfile::tempdir().unwrap();
    let osm = extract(dir.path());
    roadsight()
        .args(["site", "from-osm"])
        .arg(&osm)
        .args(["--center", "sixty,24", "--out"])
        .arg(dir.path().join("o"))
        .assert()
        .code(2)
        .stderr(contains("LAT,LON"));
    roadsight()
        .args(["site", "from-osm"])
        .arg(&osm)
        .args(["--center", "10.0,10.0", "--out"])
        .arg(dir.path().join("o"))
        .assert()
        .code(2)
        .stderr(contains("--center"));
}

fn example(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
}

#[test]
fn from_cityjson_writes_a_site_that_optimizes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("block");
    roadsight()
        .args(["site", "from-cityjson"])
        .arg(example("examples/cityjson/block.city.json"))
        .args([
            "--spacing",
            "0.5",
            "--voxel",
            "1.0",
            "--count",
            "1",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success()
        .stdout(
            contains("4 objects (2 Building, 1 Road, 1 TINRelief)")
                .and(contains("1 skipped"))
                .and(contains("EPSG/0/7415")),
        );
    for f in ["site.laz", "roads.geojson", "scenario.toml", "preview.png"] {
        assert!(out.join(f).exists(), "missing {f}");
    }
    let map = roadsight::map::read_map(out.join("site.laz")).unwrap();
    let classes = map.classification.unwrap();
    for c in [2u8, 6, 11] {
        assert!(classes.contains(&c), "class {c}");
    }
    assert!(
        map.points
            .iter()
            .all(|p| p[0] > 120_980.0 && p[1] > 486_980.0)
    );
    let roads: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("roads.geojson")).unwrap()).unwrap();
    assert_eq!(roads["features"].as_array().unwrap().len(), 1);
    let results = out.join("results");
    roadsight()
        .args(["optimize", "--quiet", "--method", "greedy", "--out"])
        .arg(&results)
        .arg(out.join("scenario.toml"))
        .assert()
        .success();
    let r = result(&results);
    let s = &r["sensors"][0]["pose"];
    assert!(
        s["x"].as_f64().unwrap() > 120_990.0 && s["y"].as_f64().unwrap() > 486_990.0,
        "{r}"
    );
    assert!(r["lo"].as_u64().unwrap() > 0);
    // The refinement raced its starts (the default 4 at most) and spent its budget.
    assert!(
        r["lo"].as_u64().unwrap() >= r["discrete_lo"].as_u64().unwrap(),
        "{r}"
    );
    let survivors = r["refine_survivors"].as_array().unwrap();
    assert!((1..=4).contains(&survivors[0].as_u64().unwrap()), "{r}");
    assert!(r["refine_from_start"].as_u64().unwrap() < survivors[0].as_u64().unwrap());
    assert!(r["refine_poses"].as_u64().unwrap() <= 400, "{r}");
    // The same model with only LOD1, into one cloud.
    let cloud = dir.path().join("lod1.ply");
    roadsight()
        .args(["site", "from-cityjson"])
        .arg(example("examples/cityjson/block.city.json"))
        .args([
            "--lod",
            "1.2",
            "--bbox",
            "120990,486990,121015,487015",
            "--out",
        ])
        .arg(&cloud)
        .assert()
        .success()
        .stdout(contains("wrote"));
    let c = roadsight::map::read_map(&cloud).unwrap();
    let top = c.points.iter().map(|p| p[2]).fold(0.0, f64::max);
    assert!((top - 9.0).abs() < 1e-6, "{top}");
    assert!(c.points.iter().all(|p| p[0] <= 121_015.0));
}

#[test]
fn from_cityjson_and_from_mesh_refuse_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    roadsight()
        .args(["site", "from-cityjson"])
        .arg(example("examples/cityjson/block.city.json"))
        .args(["--bbox", "1,2,3", "--out"])
        .arg(dir.path().join("o"))
        .assert()
        .code(2)
        .stderr(contains("MINX,MINY,MAXX,MAXY"));
    roadsight()
        .args(["site", "from-cityjson"])
        .arg(example("examples/cityjson/block.city.json"))
        .args(["--bbox", "0,0,10,10", "--out"])
        .arg(dir.path().join("o"))
        .assert()
        .code(2)
        .stderr(contains("crop"));
    let bad = dir.path().join("m.glb");
    std::fs::write(&bad, b"glTF\x02\0\0\0junk").unwrap();
    roadsight()
        .args(["site", "from-mesh"])
        .arg(&bad)
        .args(["--out"])
        .arg(dir.path().join("m"))
        .assert()
        .code(2)
        .stderr(contains("m.glb"));
    assert!(!dir.path().join("m").exists());
}
