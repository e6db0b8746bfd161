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
        .stdout(contains("1 buildings").and(contains("3 mount candidates")));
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
    let r: serde_json::Value =
        serde_json::from_slice(&std::fs::read(results.join("result.json")).unwrap()).unwrap();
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
