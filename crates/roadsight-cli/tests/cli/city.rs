//! `roadsight city plan` and `city merge` on a corner of the shipped Helsinki extract: the
//! outputs, shards and merge against one run, resume after a kill, the budget, bad input.

use std::path::{Path, PathBuf};

use super::{repo, roadsight};

const BBOX: &str = "24.9395,60.1700,24.9428,60.1707";

fn extract() -> PathBuf {
    repo().join("examples/helsinki/helsinki-center.osm.pbf")
}

fn plan(out: &Path, extra: &[&str]) -> assert_cmd::assert::Assert {
    roadsight()
        .args(["city", "plan"])
        .arg(extract())
        .args(["--bbox", BBOX, "--site-radius", "30", "--out"])
        .arg(out)
        .args(extra)
        .assert()
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn a_plan_writes_every_output_and_renders() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("city");
    plan(&out, &["--budget", "5"])
        .success()
        .stdout(predicates::str::contains(
            "4 junctions, 5 sensors of a budget of 5",
        ));
    let csv = read(&out.join("city.csv"));
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(
        rows[0],
        "junction,lat,lon,signals,sensors,lo,bound,bound_given,gains"
    );
    assert_eq!(rows.len(), 5, "{csv}");
    let run: serde_json::Value = serde_json::from_str(&read(&out.join("city.json"))).unwrap();
    assert_eq!(run["sensors"], 5);
    assert_eq!(run["junctions"], 4);
    let total = run["total_lo"].as_u64().unwrap();
    let bound = run["bound"].as_f64().unwrap();
    assert!(total > 0 && bound >= total as f64);
    let sites = run["sites"].as_array().unwrap();
    assert_eq!(
        sites.iter().map(|s| s["lo"].as_u64().unwrap()).sum::<u64>(),
        total
    );
    let geo: serde_json::Value = serde_json::from_str(&read(&out.join("city.geojson"))).unwrap();
    let features = geo["features"].as_array().unwrap();
    assert_eq!(features.len(), 5);
    for f in features {
        let site = f["properties"]["site"].as_str().unwrap();
        assert!(
            out.join("sites")
                .join(site)
                .join("report/report.html")
                .exists()
        );
        let [lon, lat] = [0, 1].map(|i| f["geometry"]["coordinates"][i].as_f64().unwrap());
        assert!((24.93..24.95).contains(&lon) && (60.16..60.18).contains(&lat));
        assert!(f["properties"]["gain"].as_u64().unwrap() > 0);
    }
    // Every site's usual outputs, and its greedy order: gains that do not grow.
    for s in sites {
        let id = s["junction"].as_str().unwrap();
        let site: serde_json::Value =
            serde_json::from_str(&read(&out.join("sites").join(id).join("site.json"))).unwrap();
        let gains: Vec<u64> = site["sensors"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x["gain"].as_u64().unwrap())
            .collect();
        assert_eq!(gains.len(), 2);
        assert!(gains[0] >= gains[1]);
        // The csv's bound is the site's (site.json's), whatever the city gave it; the bound at
        // the count given is beside it.
        let bounds = site["bounds"].as_array().unwrap();
        assert_eq!(s["bound"], bounds[1], "{id}");
        let k = s["sensors"].as_u64().unwrap() as usize;
        let given = if k == 0 {
            0.0
        } else {
            bounds[k - 1].as_f64().unwrap()
        };
        assert_eq!(s["bound_given"].as_f64().unwrap(), given, "{id}");
        // The site's report shows the sensors the city gave it, and none for none; light: no
        // coverage clouds, no 3D view.
        let report = out.join("sites").join(id).join("report");
        if k == 0 {
            assert!(
                !report.exists(),
                "{id} was given no sensor but has a report"
            );
        } else {
            let r: serde_json::Value =
                serde_json::from_str(&read(&report.join("result.json"))).unwrap();
            assert_eq!(r["sensors"].as_array().unwrap().len(), k, "{id}");
            assert_eq!(r["lo"], s["lo"], "{id}");
            assert!(!report.join("coverage.ply").exists() && !report.join("coverage.pcd").exists());
            assert!(!read(&report.join("report.html")).contains("id=\"view\""));
        }
        assert!(
            !out.join("sites")
                .join(id)
                .join("results/coverage.ply")
                .exists()
        );
        for f in [
            "site.laz",
            "scenario.toml",
            "results/result.json",
            "preview.png",
        ] {
            assert!(out.join("sites").join(id).join(f).exists(), "{id}/{f}");
        }
    }
    let html = read(&out.join("city.html"));
    assert_eq!(html.matches("class=\"site\"").count(), 4);
    assert!(html.contains("<polyline"), "no roads drawn");
    // Nothing to fetch when it is viewed: no script, no remote image or tile.
    assert!(
        !html.contains("<script") && !html.contains("src=\"http") && !html.contains("href=\"http")
    );
    let Some(dom) = super::report::rendered(&out.join("city.html")) else {
        eprintln!("note: Chromium is not installed; city.html is not rendered");
        return;
    };
    assert_eq!(
        dom.matches("class=\"site\"").count(),
        4,
        "Chromium did not draw the markers"
    );
    assert!(dom.contains("sites/j25413711/report/report.html"));
}

/// A `--polygon` area is drawn as its polygon, not its bounding box; a `--bbox` as its box.
#[test]
fn city_html_draws_the_area_as_given() {
    let dir = tempfile::tempdir().unwrap();
    let poly = dir.path().join("area.geojson");
    std::fs::write(
        &poly,
        r#"{"type":"Polygon","coordinates":[[[24.9395,60.1700],[24.9428,60.1700],[24.9428,60.1707],[24.9410,60.1710],[24.9395,60.1707],[24.9395,60.1700]]]}"#,
    )
    .unwrap();
    let out = dir.path().join("poly");
    roadsight()
        .args(["city", "plan"])
        .arg(extract())
        .args(["--site-radius", "30", "--no-report", "--polygon"])
        .arg(&poly)
        .arg("--out")
        .arg(&out)
        .assert()
        .success();
    let html = read(&out.join("city.html"));
    assert_eq!(html.matches("<polygon class=\"area\"").count(), 1, "{html}");
    let ring = html
        .split("<polygon class=\"area\" points=\"")
        .nth(1)
        .unwrap();
    assert_eq!(ring.split('"').next().unwrap().split(' ').count(), 6);
    assert!(!html.contains("<rect class=\"area\""));
    let boxed = dir.path().join("box");
    plan(&boxed, &["--no-report"]).success();
    let html = read(&boxed.join("city.html"));
    assert!(html.contains("<rect class=\"area\"") && !html.contains("<polygon class=\"area\""));
}

/// `--no-report` writes no site reports; `--clouds` the full ones; a merge with a smaller
/// budget rewrites them for the sensors it gives.
#[test]
fn a_plans_site_reports_are_light_none_or_full_as_asked() {
    let dir = tempfile::tempdir().unwrap();
    let none = dir.path().join("none");
    plan(&none, &["--no-report"]).success();
    let full = dir.path().join("full");
    plan(&full, &["--clouds"]).success();
    assert_eq!(read(&none.join("city.csv")), read(&full.join("city.csv")));
    for id in std::fs::read_dir(none.join("sites")).unwrap() {
        let id = id.unwrap().file_name();
        assert!(!none.join("sites").join(&id).join("report").exists());
        let report = full.join("sites").join(&id).join("report");
        assert!(report.join("coverage.ply").exists() && report.join("coverage.pcd").exists());
        assert!(read(&report.join("report.html")).contains("id=\"view\""));
    }
    assert!(!read(&none.join("city.html")).contains("report.html"));
    roadsight()
        .args(["city", "merge", "--budget", "1"])
        .arg(&full)
        .assert()
        .success();
    let with_report: Vec<_> = std::fs::read_dir(full.join("sites"))
        .unwrap()
        .filter(|d| d.as_ref().unwrap().path().join("report").exists())
        .collect();
    assert_eq!(
        with_report.len(),
        1,
        "a budget of 1 gives one site a sensor"
    );
}

#[test]
fn shards_and_merge_give_the_one_runs_result_and_resume_skips_finished_sites() {
    let dir = tempfile::tempdir().unwrap();
    let one = dir.path().join("one");
    plan(&one, &[]).success();
    // Two shards into one folder, then the merge.
    let two = dir.path().join("two");
    plan(&two, &["--shard", "0/2"])
        .success()
        .stdout(predicates::str::contains("roadsight city merge"));
    assert!(!two.join("city.csv").exists());
    roadsight()
        .args(["city", "merge"])
        .arg(&two)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("2 of 4 sites are not finished"));
    plan(&two, &["--shard", "1/2"]).success();
    roadsight()
        .args(["city", "merge"])
        .arg(&two)
        .assert()
        .success();
    let merged = read(&two.join("city.csv"));
    assert_eq!(read(&one.join("city.csv")), merged);
    // The budget of the merge instead of the plan's.
    roadsight()
        .args(["city", "merge"])
        .arg(&two)
        .args(["--budget", "3"])
        .assert()
        .success()
        .stdout(predicates::str::contains("3 sensors of a budget of 3"));
    // A second plan into the folder needs --resume; with it the finished sites are kept as
    // they are (a site removed is placed again, to the same result).
    plan(&one, &[])
        .code(2)
        .stderr(predicates::str::contains("--resume"));
    let site = one.join("sites/j25413711/site.json");
    let kept = one.join("sites/j314765526/site.json");
    let before = std::fs::metadata(&kept).unwrap().modified().unwrap();
    let first = read(&site);
    std::fs::remove_file(&site).unwrap();
    plan(&one, &["--resume"]).success();
    assert_eq!(
        std::fs::metadata(&kept).unwrap().modified().unwrap(),
        before
    );
    assert_eq!(
        read(&site),
        first.replace(&elapsed(&first), &elapsed(&read(&site)))
    );
    assert_eq!(read(&one.join("city.csv")), merged);
    // Other settings for the same folder are refused, naming the setting.
    plan(&one, &["--resume", "--sensors-per-site", "3"])
        .code(2)
        .stderr(predicates::str::contains("sensors_per_site"));
}

/// The `elapsed_s` line of a site.json (the one value a rerun changes).
fn elapsed(site: &str) -> String {
    site.lines()
        .find(|l| l.contains("\"elapsed_s\""))
        .unwrap_or_default()
        .to_string()
}

#[test]
fn a_killed_plan_resumes_to_the_same_result() {
    let dir = tempfile::tempdir().unwrap();
    let whole = dir.path().join("whole");
    plan(&whole, &[]).success();
    let cut = dir.path().join("cut");
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin!("roadsight"))
        .args(["city", "plan"])
        .arg(extract())
        .args(["--bbox", BBOX, "--site-radius", "30", "--out"])
        .arg(&cut)
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Killed once the first site is finished.
    let started = std::time::Instant::now();
    while std::fs::read_dir(cut.join("sites"))
        .map(|d| d.flatten().all(|e| !e.path().join("site.json").exists()))
        .unwrap_or(true)
        && started.elapsed().as_secs() < 60
    {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(
        !cut.join("city.csv").exists()
            || read(&cut.join("city.csv")) == read(&whole.join("city.csv"))
    );
    plan(&cut, &["--resume"]).success();
    assert_eq!(read(&cut.join("city.csv")), read(&whole.join("city.csv")));
    assert_eq!(
        read(&cut.join("city.geojson")),
        read(&whole.join("city.geojson"))
    );
}

#[test]
fn bad_city_input_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x");
    for (args, says) in [
        (&["--bbox", "24.94,60.17"][..], "--bbox"),
        (
            &["--bbox", "24.0,59.0,24.001,59.001"][..],
            "lies outside the extract",
        ),
        // Latitude first: the message gives the box the right way round.
        (
            &["--bbox", "60.1665,24.9390,60.1720,24.9500"][..],
            "would meet it with latitude and longitude swapped",
        ),
        // Inside the extract, no signal.
        (
            &["--bbox", "24.9360,60.1650,24.93601,60.16501"][..],
            "no node tagged highway=traffic_signals inside the area; the extract has",
        ),
        // Western longitudes parse (and miss this extract).
        (
            &["--bbox", "-8.6212,41.1247,-8.5937,41.1561"][..],
            "lies outside the extract",
        ),
        (&["--bbox", BBOX, "--shard", "3/2"][..], "--shard"),
        (&["--bbox", BBOX, "--shard", "one"][..], "--shard"),
        (
            &["--bbox", BBOX, "--sensors-per-site", "0"][..],
            "--sensors-per-site",
        ),
        (&["--bbox", BBOX, "--radius", "0"][..], "--radius"),
        (&["--bbox", BBOX, "--method", "es"][..], "--method"),
        (
            &["--bbox", BBOX, "--budget-price", "100", "--price", "0"][..],
            "--price",
        ),
    ] {
        roadsight()
            .args(["city", "plan"])
            .arg(extract())
            .args(args)
            .arg("--out")
            .arg(&out)
            .assert()
            .code(2)
            .stderr(predicates::str::contains(says));
    }
    roadsight()
        .args(["city", "merge"])
        .arg(dir.path().join("nothing"))
        .assert()
        .code(2)
        .stderr(predicates::str::contains("run `roadsight city plan"));
    // A budget in money: as many sensors as it buys.
    plan(&out, &["--budget-price", "25000", "--price", "10000"])
        .success()
        .stdout(predicates::str::contains("2 sensors of a budget of 2"));
}

#[test]
fn ga_and_cmaes_sites_search_their_square() {
    let dir = tempfile::tempdir().unwrap();
    for method in ["ga", "cmaes"] {
        let out = dir.path().join(method);
        plan(
            &out,
            &[
                "--method",
                method,
                "--sensors-per-site",
                "1",
                "--budget",
                "3",
            ],
        )
        .success()
        .stdout(predicates::str::contains("no bound"));
        let run: serde_json::Value = serde_json::from_str(&read(&out.join("city.json"))).unwrap();
        assert_eq!(run["sensors"], 3);
        assert!(run["bound"].is_null() && run["gap"].is_null());
        let site = out.join("sites/j25413711");
        let sc = read(&site.join("scenario.toml"));
        assert!(
            sc.contains(&format!("method = \"{method}\"")) && sc.contains("search = "),
            "{sc}"
        );
        assert!(!sc.contains("candidates = \"poles.csv\""));
        let s: serde_json::Value = serde_json::from_str(&read(&site.join("site.json"))).unwrap();
        assert_eq!(s["answered_by"], method);
        // The sensor stands in the site's square, 3 to 8 m up.
        let p = &s["sensors"][0]["pose"];
        assert!(
            p["x"].as_f64().unwrap().abs() <= 27.0
                && (3.0..=8.0).contains(&p["z"].as_f64().unwrap())
        );
    }
}
