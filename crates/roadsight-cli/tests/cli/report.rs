//! The files `optimize` writes for people: report.html (opened in headless Chromium when it is
//! installed), maps, coverage clouds, GeoJSON, CSV and ROS 2 transforms.

use super::*;

/// A GA run on the small site: one fixed VLP-16, one placed, with a geo-referenced frame.
fn run(dir: &Path, extra_args: &[&str]) -> PathBuf {
    let text = std::fs::read_to_string(dir.join("scenario.toml")).unwrap();
    std::fs::write(
        dir.join("ga.toml"),
        format!(
            "[site]\norigin = {{ lat = 60.17, lon = 24.94, height_m = 0.0 }}\n{text}\
             [[sensors]]\nname = \"GA #1\"\nmodel = \"vlp16\"\n\
             search = {{ x = [1.0, 19.0], y = [1.0, 19.0], z = [1.5, 3.0], pitch_deg = [-10.0, 10.0] }}\n\
             [optimize]\nmethod = \"ga\"\npopulation = 6\ngenerations = 3\nseed = 3\n"
        ),
    )
    .unwrap();
    let out = dir.join("out");
    roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(&out)
        .args(extra_args)
        .arg(dir.join("ga.toml"))
        .assert()
        .success();
    out
}

const FILES: [&str; 11] = [
    "report.html",
    "coverage.png",
    "sensor_1.png",
    "sensor_2.png",
    "coverage.ply",
    "coverage.pcd",
    "sensors.geojson",
    "sensors.csv",
    "static_transforms.launch.py",
    "static_transforms.yaml",
    "result.json",
];

#[test]
fn optimize_writes_what_gis_cloudcompare_and_ros_open() {
    let dir = small_site();
    let out = run(dir.path(), &[]);
    for f in FILES {
        assert!(out.join(f).exists(), "missing {f}");
    }
    // The clouds read back, with the same voxels.
    let ply = roadsight::map::read_map(out.join("coverage.ply")).unwrap();
    let pcd = roadsight::map::read_map(out.join("coverage.pcd")).unwrap();
    assert_eq!(ply.points.len(), pcd.points.len());
    assert!(ply.points.len() > 1000);
    // The PCD's F 4 coordinates: the site frame here (offset 0, stated in its header).
    let head = String::from_utf8_lossy(&std::fs::read(out.join("coverage.pcd")).unwrap()[..400])
        .to_string();
    assert!(
        head.contains("# offset 0 0 0:") && head.contains("SIZE 4 4 4 4 1"),
        "{head}"
    );
    for (a, b) in ply.points.iter().zip(&pcd.points) {
        for i in 0..3 {
            assert!((a[i] - b[i]).abs() < 1e-4, "{a:?} against {b:?}");
        }
    }
    // Open3D's legacy reader (`o3d.io.read_point_cloud`, the one PCL users reach for) reads
    // the PCD's points and colours, and the PLY's, alike.
    if let Some(python) = crate::traffic::python_with_open3d() {
        let check = std::process::Command::new(python)
            .args([
                "-c",
                "import sys, numpy as np, open3d as o3d\n\
                 a = o3d.io.read_point_cloud(sys.argv[1]); b = o3d.io.read_point_cloud(sys.argv[2])\n\
                 p, q = np.asarray(a.points), np.asarray(b.points)\n\
                 assert len(p) == len(q) > 1000, (len(p), len(q))\n\
                 assert np.abs(p).max() > 1.0, 'all zeros'\n\
                 assert np.abs(p - q).max() < 1e-4, np.abs(p - q).max()\n\
                 assert a.has_colors() and np.abs(np.asarray(a.colors) - np.asarray(b.colors)).max() < 1e-6\n\
                 print(len(p))",
            ])
            .arg(out.join("coverage.pcd"))
            .arg(out.join("coverage.ply"))
            .output()
            .unwrap();
        assert!(
            check.status.success(),
            "Open3D: {}{}",
            String::from_utf8_lossy(&check.stdout),
            String::from_utf8_lossy(&check.stderr)
        );
    } else {
        eprintln!("note: python3 with open3d is not installed (pip install open3d): skipped");
    }
    // GeoJSON: WGS84 points near the origin, closed field-of-view rings.
    let g: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("sensors.geojson")).unwrap()).unwrap();
    assert_eq!(g["type"], "FeatureCollection");
    let features = g["features"].as_array().unwrap();
    let points: Vec<&serde_json::Value> = features
        .iter()
        .filter(|f| f["properties"]["kind"] == "sensor")
        .collect();
    assert_eq!(points.len(), 2);
    // Every feature's properties are those its kind has in the committed schema.
    let schema: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../schema/sensors.geojson.schema.json"),
        )
        .unwrap(),
    )
    .unwrap();
    let kinds = schema["$defs"]["SensorFeature"]["oneOf"]
        .as_array()
        .unwrap();
    for f in features {
        let props = f["properties"].as_object().unwrap();
        let kind = kinds
            .iter()
            .find(|k| k["properties"]["kind"]["const"] == f["properties"]["kind"])
            .unwrap_or_else(|| panic!("no kind in the schema for {f}"));
        let mut want: Vec<&String> = kind["properties"].as_object().unwrap().keys().collect();
        let mut got: Vec<&String> = props.keys().collect();
        want.sort();
        got.sort();
        assert_eq!(got, want, "{f}");
        let ring = &f["geometry"]["coordinates"][0];
        if f["geometry"]["type"] == "Polygon" {
            assert_eq!(ring[0], ring[ring.as_array().unwrap().len() - 1], "{f}");
        }
    }
    for p in &points {
        let c = p["geometry"]["coordinates"].as_array().unwrap();
        let (lon, lat) = (c[0].as_f64().unwrap(), c[1].as_f64().unwrap());
        assert!(
            (lon - 24.94).abs() < 0.01 && (lat - 60.17).abs() < 0.01,
            "{p}"
        );
    }
    for f in features
        .iter()
        .filter(|f| f["geometry"]["type"] == "Polygon")
    {
        let ring = f["geometry"]["coordinates"][0].as_array().unwrap();
        assert!(ring.len() >= 4);
        assert_eq!(ring.first(), ring.last());
    }
    assert!(
        g.get("crs").is_none(),
        "WGS84 GeoJSON carries no crs member"
    );
    // GDAL (QGIS's reader) opens it as WGS84, near the origin, with no warning.
    if let Some(info) = ogrinfo(&out.join("sensors.geojson")) {
        assert!(
            info.contains("EPSG\",4326") && info.contains("Feature Count: 4"),
            "{info}"
        );
        assert!(
            !info.contains("Warning") && !info.contains("Non closed ring"),
            "{info}"
        );
        let extent = info.lines().find(|l| l.starts_with("Extent:")).unwrap();
        assert!(
            extent.contains("(24.9") && extent.contains(", 60.1"),
            "{extent}"
        );
    }
    // The CSV and the transforms.
    let csv = std::fs::read_to_string(out.join("sensors.csv")).unwrap();
    insta::assert_snapshot!("sensors_csv", csv);
    let yaml = std::fs::read_to_string(out.join("static_transforms.yaml")).unwrap();
    insta::assert_snapshot!("static_transforms_yaml", yaml);
    let launch = std::fs::read_to_string(out.join("static_transforms.launch.py")).unwrap();
    assert_eq!(launch.matches("static_transform_publisher").count(), 2);
    assert!(launch.contains("'--child-frame-id', 'ga_1'"));
    let result = result(&out);
    insta::assert_json_snapshot!("result_json", result, {
        ".scenario" => "[path]",
        ".map" => "[path]",
        ".elapsed_s" => "[seconds]",
        ".version" => "[version]",
    });
    // The maps are PNGs of the grid's shape.
    let png = std::fs::read(out.join("coverage.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
}

/// `ogrinfo -ro -al -so FILE`'s output (stdout and stderr), or `None` where GDAL is not
/// installed (a refusal when `ROADSIGHT_REQUIRE_GDAL` is set, as `.ci/run` sets it).
fn ogrinfo(file: &Path) -> Option<String> {
    match std::process::Command::new("ogrinfo")
        .args(["-ro", "-al", "-so"])
        .arg(file)
        .output()
    {
        Ok(o) => {
            assert!(
                o.status.success(),
                "ogrinfo {}: {}",
                file.display(),
                String::from_utf8_lossy(&o.stderr)
            );
            Some(format!(
                "{}{}",
                String::from_utf8_lossy(&o.stdout),
                String::from_utf8_lossy(&o.stderr)
            ))
        }
        Err(_) => {
            assert!(
                std::env::var_os("ROADSIGHT_REQUIRE_GDAL").is_none(),
                "ROADSIGHT_REQUIRE_GDAL is set but ogrinfo is not installed (apt install gdal-bin)"
            );
            eprintln!("note: ogrinfo is not installed (apt install gdal-bin): skipped");
            None
        }
    }
}

#[test]
fn no_report_writes_only_the_result() {
    let dir = small_site();
    let out = run(dir.path(), &["--no-report"]);
    assert!(out.join("result.json").exists());
    for f in &FILES[..FILES.len() - 1] {
        assert!(!out.join(f).exists(), "{f} written despite --no-report");
    }
}

/// The report in headless Chromium: no script or console error, the 3D view drawn (not blank). Skipped
/// with a note when Chromium is not installed, unless `ROADSIGHT_REQUIRE_BROWSER` is set (as
/// `.ci/run` does).
/// Chromium, where it is installed; without it, a refusal when `ROADSIGHT_REQUIRE_BROWSER` is
/// set (CI), else `None`.
fn chromium() -> Option<&'static str> {
    let found = ["/usr/bin/chromium", "/usr/bin/chromium-browser"]
        .into_iter()
        .find(|p| Path::new(p).exists());
    assert!(
        found.is_some() || std::env::var_os("ROADSIGHT_REQUIRE_BROWSER").is_none(),
        "ROADSIGHT_REQUIRE_BROWSER is set but Chromium is not installed (apt install chromium)"
    );
    found
}

#[test]
fn the_report_opens_in_headless_chromium() {
    let Some(chromium) = chromium() else {
        eprintln!("note: Chromium is not installed; the browser test is skipped");
        return;
    };
    let dir = small_site();
    let out = run(dir.path(), &[]);
    let profile = tempfile::tempdir().unwrap();
    let url = format!("file://{}", out.join("report.html").display());
    let flags = [
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--virtual-time-budget=8000",
    ];
    let dom = std::process::Command::new(chromium)
        .args(flags)
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .arg("--dump-dom")
        .arg(&url)
        .output()
        .unwrap();
    let dom = String::from_utf8_lossy(&dom.stdout);
    // The page marks its <html> element: data-rendered once the view is up, data-error on any
    // uncaught script error or console error.
    let html_tag = dom
        .find("<html")
        .and_then(|a| dom[a..].find('>').map(|b| &dom[a..a + b]))
        .unwrap_or_default();
    assert!(
        html_tag.contains("data-rendered=\"yes\""),
        "the 3D view did not finish: {html_tag}"
    );
    assert!(
        !html_tag.contains("data-error"),
        "a script error: {html_tag}"
    );
    // A screenshot of the page's top, where the view is drawn below the tables and maps: the
    // canvas must not be one flat colour.
    let shot = dir.path().join("shot.png");
    let status = std::process::Command::new(chromium)
        .args(flags)
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .arg("--window-size=1200,2400")
        .arg(format!("--screenshot={}", shot.display()))
        .arg(&url)
        .output()
        .unwrap();
    assert!(
        shot.exists(),
        "no screenshot: {}",
        String::from_utf8_lossy(&status.stderr)
    );
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&shot).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let (w, h) = (info.width as usize, info.height as usize);
    let ch = info.line_size / w;
    // The view's background is #f4f4f4; count other colours in the lower part of the page.
    let mut colours = std::collections::HashSet::new();
    for y in (h / 2..h).step_by(3) {
        for x in (0..w).step_by(3) {
            let i = y * info.line_size + x * ch;
            colours.insert([buf[i], buf[i + 1], buf[i + 2]]);
        }
    }
    assert!(
        colours.len() > 20,
        "the 3D view looks blank ({} colours)",
        colours.len()
    );
}

#[test]
fn evaluate_out_reports_the_scenarios_sensors() {
    let dir = small_site();
    let out = dir.path().join("eval");
    roadsight()
        .args(["evaluate", "--out"])
        .arg(&out)
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .success()
        .stdout(predicates::str::contains("report.html"))
        // No origin in this scenario: no WGS84 to write GeoJSON in, and how to get one.
        .stdout(contains(
            "no sensors.geojson: the scenario states no [site] origin",
        ))
        .stdout(contains("[site] origin = { lat = .., lon = .. }"));
    for f in [
        "report.html",
        "coverage.ply",
        "sensors.csv",
        "static_transforms.yaml",
        "result.json",
    ] {
        assert!(out.join(f).exists(), "missing {f}");
    }
    assert!(!out.join("sensors.geojson").exists());
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(
        !html.contains("<code>sensors.geojson</code>"),
        "the report lists a file it did not write"
    );
    roadsight()
        .args(["evaluate", "--poses", "x.csv", "--out"])
        .arg(&out)
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .code(2)
        .stderr(predicates::str::contains("without --poses"));
}

/// The page Chromium renders from `report` (its DOM after the scripts ran), or `None` without
/// Chromium (refused when `ROADSIGHT_REQUIRE_BROWSER` is set).
pub fn rendered(report: &Path) -> Option<String> {
    let chromium = chromium()?;
    let profile = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--no-first-run",
            "--disable-background-networking",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            "--virtual-time-budget=8000",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .arg("--dump-dom")
        .arg(format!("file://{}", report.display()))
        .output()
        .unwrap();
    Some(String::from_utf8_lossy(&out.stdout).into_owned())
}

#[test]
fn each_report_kind_renders_readable_figures_without_console_errors() {
    let dir = small_site();
    let ga = run(dir.path(), &[]);
    let es_dir = small_site();
    let es = es_dir.path().join("es");
    roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(&es)
        .arg(super::optimize::es_scenario(es_dir.path()))
        .assert()
        .success();
    for (out, y_title, dashed) in [(&ga, "LO", true), (&es, "target covered, %", false)] {
        let Some(dom) = rendered(&out.join("report.html")) else {
            eprintln!("note: Chromium is not installed; the figures are not checked");
            return;
        };
        let html = &dom[dom.find("<html").unwrap()..];
        let tag = &html[..html.find('>').unwrap()];
        assert!(tag.contains("data-rendered=\"yes\""), "{tag}");
        assert!(
            !tag.contains("data-error"),
            "a console or script error: {tag}"
        );
        // The convergence plot: labelled ticks on the y axis, its title, a dashed mean only
        // where there is one, text of 13 px.
        let svg = &dom[dom.find("<svg").unwrap()..dom.find("</svg>").unwrap()];
        assert!(svg.contains("font-size=\"13\""), "{svg}");
        assert!(svg.matches("text-anchor=\"end\"").count() >= 3, "{svg}");
        assert!(svg.contains(&format!(">{y_title}</text>")), "{svg}");
        assert_eq!(svg.contains("stroke-dasharray"), dashed, "{svg}");
        // The 3D view's legend, with a swatch for every class; the coverage map's is in its
        // PNG only (not drawn twice).
        assert!(
            !dom.contains("k = 0: a surface no sensor reaches"),
            "the top view's legend drawn in the page too"
        );
        assert!(
            dom.contains("k = 0: a map voxel no sensor reaches"),
            "3D legend"
        );
        // The y axis' title clear of its widest tick label.
        let ticks: Vec<f64> = svg
            .split("text-anchor=\"end\"")
            .skip(1)
            .filter_map(|t| t.split('>').nth(1)?.split('<').next())
            .map(|t| t.chars().count() as f64)
            .collect();
        let widest = ticks.iter().copied().fold(0.0, f64::max);
        let tick_x: f64 = svg
            .split("text-anchor=\"end\"")
            .next()
            .and_then(|h| h.rsplit("<text x=\"").next())
            .and_then(|t| t.split('"').next())
            .and_then(|t| t.parse().ok())
            .unwrap();
        assert!(
            tick_x - 7.5 * widest >= 22.0,
            "ticks of {widest} characters end at {tick_x}: {svg}"
        );
        assert!(
            dom.contains("no map surface in the space there"),
            "white explained"
        );
    }
}
