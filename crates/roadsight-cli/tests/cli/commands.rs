use predicates::str::contains;

use super::*;

#[test]
fn sensors_lists_every_preset() {
    roadsight().arg("sensors").assert().success().stdout(
        contains("pandar40p")
            .and(contains("vls128"))
            .and(contains("72,000"))
            .and(contains("230,400"))
            .and(contains("autoscoop-camera")),
    );
    let v = json_of(roadsight().args(["sensors", "--json"]));
    let p40 = v
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "pandar40p")
        .unwrap();
    assert_eq!(p40["channels"], 40);
    assert_eq!(p40["beams_per_revolution"], 72000);
    assert!(p40["source"].as_str().unwrap().contains("Kim et al."));
}

#[test]
fn inspect_reports_format_count_bounds() {
    let dir = small_site();
    let v = json_of(
        roadsight()
            .args(["inspect", "--json"])
            .arg(dir.path().join("ground.xyz")),
    );
    assert_eq!(v["format"], "XYZ");
    assert_eq!(v["points"], 10000);
    assert_eq!(v["bounds"]["max"][0], 19.8);
    roadsight()
        .arg("inspect")
        .arg(repo().join("crates/roadsight/tests/fixtures/autzen_small.laz"))
        .assert()
        .success()
        .stdout(contains("LAZ").and(contains("foot")));
}

#[test]
fn evaluate_json_has_the_stable_keys() {
    let dir = small_site();
    let v = json_of(
        roadsight()
            .args(["evaluate", "--json"])
            .arg(dir.path().join("scenario.toml")),
    );
    for key in [
        "lo",
        "lo_percent",
        "grid",
        "weighted_voxels",
        "traversal",
        "metric",
        "sensors",
        "elapsed_ms",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["grid"], serde_json::json!([50, 50, 20]));
    assert_eq!(v["weighted_voxels"], 2500);
    assert_eq!(v["traversal"], "exact");
    assert_eq!(v["metric"], "lo");
    let lo = v["lo"].as_u64().unwrap();
    assert!(lo > 0);
    let s = &v["sensors"][0];
    assert_eq!(s["model"], "vlp16");
    assert_eq!(s["lo"].as_u64().unwrap(), lo);
    assert_eq!(s["gain"].as_u64().unwrap(), lo);
    assert_eq!(s["pose"]["z"], 2.0);
    // --metric surface: at most one voxel per beam, and only ground voxels.
    let v = json_of(
        roadsight()
            .args(["evaluate", "--json", "--metric", "surface"])
            .arg(dir.path().join("scenario.toml")),
    );
    assert_eq!(v["metric"], "surface");
    let surface = v["lo"].as_u64().unwrap();
    assert!(surface > 0 && surface < lo && surface <= 2500);
}

#[test]
fn evaluate_poses_scores_each_pose_beside_the_fixed_sensors() {
    let dir = small_site();
    std::fs::write(
        dir.path().join("poses.csv"),
        "x,y,z,roll_deg,pitch_deg,yaw_deg\n10.1,10.1,2.0,0,0,0\n3.0,3.0,3.0,0,10,45\n",
    )
    .unwrap();
    let base = json_of(
        roadsight()
            .args(["evaluate", "--json"])
            .arg(dir.path().join("scenario.toml")),
    );
    let v = json_of(
        roadsight()
            .args(["evaluate", "--json", "--poses"])
            .arg(dir.path().join("poses.csv"))
            .arg(dir.path().join("scenario.toml")),
    );
    let r = v["results"].as_array().unwrap();
    assert_eq!(r.len(), 2);
    assert!(v["ms_per_pose"].as_f64().unwrap() > 0.0);
    // The first pose is the fixed sensor's own: it adds nothing.
    assert_eq!(r[0]["lo"], base["lo"]);
    assert_eq!(r[0]["gain"], 0);
    assert!(r[1]["gain"].as_u64().unwrap() > 0);
    assert_eq!(
        r[1]["lo"].as_u64().unwrap(),
        base["lo"].as_u64().unwrap() + r[1]["gain"].as_u64().unwrap()
    );
}

#[test]
fn thread_count_does_not_change_results() {
    let a = json_of(
        roadsight()
            .args(["--threads", "1", "evaluate", "--json"])
            .arg(sample_scenario()),
    );
    let b = json_of(
        roadsight()
            .args(["--threads", "2", "evaluate", "--json"])
            .arg(sample_scenario()),
    );
    assert_eq!(a["lo"], b["lo"]);
    assert_eq!(a["sensors"][2]["gain"], b["sensors"][2]["gain"]);
}

#[test]
fn generate_is_deterministic_and_demo_runs() {
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.laz");
    let b = dir.path().join("b.laz");
    roadsight()
        .args(["generate", "intersection", "--seed", "1", "--out"])
        .arg(&a)
        .assert()
        .success();
    roadsight()
        .args(["generate", "intersection", "--seed", "1", "--out"])
        .arg(&b)
        .assert()
        .success();
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    // The shipped sample is this very site.
    assert_eq!(
        std::fs::read(&a).unwrap(),
        std::fs::read(repo().join("examples/intersection/site.laz")).unwrap()
    );
    let v = json_of(roadsight().args(["demo", "--json"]));
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 5);
    assert_eq!(cases[0]["case"], "1 x VLS-128 (placed by the GA)");
    assert_eq!(
        cases[1]["case"],
        "1 x VLS-128 at the reference pose (extra)"
    );
    assert_eq!(v["site"], "helsinki");
    let lo: Vec<u64> = cases.iter().map(|c| c["lo"].as_u64().unwrap()).collect();
    assert!(
        lo[3] > lo[2] && lo[4] > lo[3],
        "adding Pandar40Ps must add LO: {lo:?}"
    );
    assert_eq!(v["grid"], serde_json::json!([400, 400, 64]));
    // The GA places the VLS-128 better than the reference pose, and the paper's finding holds
    // here too, like with like: two Pandar40P see more than one VLS-128 placed by the same GA.
    assert!(lo[0] > lo[1], "{lo:?}");
    assert!(lo[3] > lo[0], "{lo:?}");
    assert!(
        v["autoscoop"]["coverage"].as_f64().unwrap() >= 0.97,
        "{}",
        v["autoscoop"]
    );
    assert_eq!(v["helsinki"]["optimal"], true);
    // The demo's table (without --json) is checked by .ci/run's step that runs the README's
    // main command: one run of the demo here, not two (it is 90 s of CPU).
}

/// The top-level keys of `v` are properties of the committed schema `name`, and every
/// required one is there.
fn keys_match_schema(v: &serde_json::Value, name: &str) {
    let schema: serde_json::Value =
        serde_json::from_slice(&std::fs::read(repo().join("schema").join(name)).unwrap()).unwrap();
    let obj = if v.is_array() { &v[0] } else { v };
    let node = if v.is_array() {
        &schema["items"]
    } else {
        &schema
    };
    let props = match node.get("$ref").and_then(|r| r.as_str()) {
        Some(r) => &schema["$defs"][r.rsplit('/').next().unwrap()]["properties"],
        None => &node["properties"],
    };
    let want: Vec<&String> = props.as_object().unwrap().keys().collect();
    let got: Vec<&String> = obj.as_object().unwrap().keys().collect();
    for k in &got {
        assert!(
            want.contains(k),
            "{name}: `{k}` is not in the schema ({want:?})"
        );
    }
    // What the schema requires is there; optional keys (`traffic` without `[traffic]`) may
    // be left out.
    let def = match node.get("$ref").and_then(|r| r.as_str()) {
        Some(r) => &schema["$defs"][r.rsplit('/').next().unwrap()],
        None => node,
    };
    for k in def["required"].as_array().into_iter().flatten() {
        let k = k.as_str().unwrap();
        assert!(
            got.iter().any(|g| *g == k),
            "{name}: required `{k}` missing"
        );
    }
    assert!(
        got.len() + 4 >= want.len(),
        "{name}: {got:?} against {want:?}"
    );
}

#[test]
fn every_json_output_has_the_keys_of_its_committed_schema() {
    let dir = small_site();
    let s = dir.path().join("scenario.toml");
    keys_match_schema(
        &json_of(roadsight().args(["evaluate", "--json"]).arg(&s)),
        "evaluate.schema.json",
    );
    std::fs::write(dir.path().join("poses.csv"), "x,y,z\n10.1,10.1,2.0\n").unwrap();
    keys_match_schema(
        &json_of(
            roadsight()
                .args(["evaluate", "--json", "--poses"])
                .arg(dir.path().join("poses.csv"))
                .arg(&s),
        ),
        "evaluate-poses.schema.json",
    );
    keys_match_schema(
        &json_of(
            roadsight()
                .args(["inspect", "--json"])
                .arg(dir.path().join("ground.xyz")),
        ),
        "inspect.schema.json",
    );
    keys_match_schema(
        &json_of(roadsight().args(["sensors", "--json"])),
        "sensors.schema.json",
    );
    let out = dir.path().join("ev");
    roadsight()
        .args(["evaluate", "--out"])
        .arg(&out)
        .arg(&s)
        .assert()
        .success();
    let file = result(&out);
    keys_match_schema(&file, "evaluate-result.schema.json");
}
