//! `optimize` and `sweep` on a small site.

use std::path::Path;

use super::*;

fn ga_site() -> tempfile::TempDir {
    let dir = small_site();
    let text = std::fs::read_to_string(dir.path().join("scenario.toml")).unwrap()
        + "[[sensors]]\nname = \"added\"\nmodel = \"vlp16\"\n\
           search = { x = [1.0, 19.0], y = [1.0, 19.0], z = [1.5, 3.0], pitch_deg = [-10.0, 10.0] }\n\
           [optimize]\nmethod = \"ga\"\npopulation = 8\ngenerations = 3\nseed = 5\n";
    std::fs::write(dir.path().join("scenario.toml"), text).unwrap();
    dir
}

#[test]
fn optimize_writes_the_result_and_the_history() {
    let dir = ga_site();
    let out = dir.path().join("out");
    roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(&out)
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .success()
        .stdout(predicates::str::contains("all together"));
    let r = result(&out);
    for key in [
        "sensors",
        "lo",
        "lo_percent",
        "evaluations",
        "robustness",
        "elapsed_s",
        "seed",
        "parameters",
        "version",
    ] {
        assert!(r.get(key).is_some(), "missing {key}");
    }
    assert_eq!(r["seed"], 5);
    assert_eq!(r["parameters"]["population"], 8);
    assert_eq!(r["parameters"]["crossover"], 0.3);
    let s = r["sensors"].as_array().unwrap();
    assert_eq!(s.len(), 2);
    assert_eq!(s[0]["fixed"], true);
    assert_eq!(s[1]["fixed"], false);
    assert!(s[1]["search"][0]["resolution"].as_f64().unwrap() > 0.0);
    let total = r["lo"].as_u64().unwrap();
    assert!(total >= s[0]["lo"].as_u64().unwrap());
    assert_eq!(
        total,
        s[0]["lo"].as_u64().unwrap() + s[1]["gain"].as_u64().unwrap()
    );
    let history = std::fs::read_to_string(out.join("history.csv")).unwrap();
    assert_eq!(history.lines().count(), 1 + 4, "{history}");
    assert!(history.starts_with("sensor,label,generation,best_lo,mean_lo,evaluations"));
    // The same seed, the same placement, on another thread count; another seed differs.
    let out2 = dir.path().join("out2");
    roadsight()
        .args(["--threads", "1", "optimize", "--quiet", "--out"])
        .arg(&out2)
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .success();
    let r2 = result(&out2);
    assert_eq!(r["sensors"][1]["pose"], r2["sensors"][1]["pose"]);
    assert_eq!(r["lo"], r2["lo"]);
    assert_eq!(
        std::fs::read_to_string(out.join("history.csv")).unwrap(),
        std::fs::read_to_string(out2.join("history.csv")).unwrap()
    );
}

#[test]
fn sweep_writes_the_papers_table_layout() {
    let dir = ga_site();
    let out = dir.path().join("sweep");
    roadsight()
        .args([
            "sweep",
            "--crossover",
            "0.3,0.1",
            "--mutation",
            "0.1,0.02",
            "--seeds",
            "2",
            "--out",
        ])
        .arg(&out)
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .success();
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 2 * 2 * 2);
    let md = std::fs::read_to_string(out.join("sweep.md")).unwrap();
    assert!(md.contains("| crossover | mutation | mean LO | max LO |"));
    assert!(md.contains("Max LO by crossover (rows) and mutation (columns)"));
    assert!(
        csv.lines()
            .next()
            .unwrap()
            .ends_with("placed_poses,single_lo,single_lo_percent,single_pose")
    );
    assert!(!md.contains("vls128"), "no --single, no lone column");
}

#[test]
fn sweep_single_places_one_vls128_by_the_same_ga() {
    // Kim et al.'s single VLS-128, like with like: each run also places one alone by its GA
    // (the sampled 2-opt, to keep the test short).
    let dir = ga_site();
    let s = dir.path().join("scenario.toml");
    let text = std::fs::read_to_string(&s).unwrap();
    assert!(text.contains("[optimize]\n"));
    std::fs::write(
        &s,
        text.replace("[optimize]\n", "[optimize]\ntwo_opt = \"sampled\"\n"),
    )
    .unwrap();
    let out = dir.path().join("sweep");
    let run = |out: &std::path::Path| {
        roadsight()
            .args([
                "sweep",
                "--crossover",
                "0.3",
                "--mutation",
                "0.1",
                "--seeds",
                "2",
            ])
            .args(["--single", "vls128", "--out"])
            .arg(out)
            .arg(dir.path().join("scenario.toml"))
            .assert()
            .success();
    };
    run(&out);
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    // A row: ...,"placed poses",single_lo,single_lo_percent,"single pose".
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), 2);
    for r in &rows {
        let quoted: Vec<&str> = r.split('"').collect();
        assert_eq!(quoted.len(), 5, "{r}");
        let lone: Vec<&str> = quoted[2].trim_matches(',').split(',').collect();
        let lo: u64 = lone[0].parse().unwrap();
        let pct: f64 = lone[1].parse().unwrap();
        assert!(lo > 0 && pct > 0.0 && pct < 100.0, "{r}");
        assert!(quoted[3].starts_with('('), "{r}");
    }
    let md = std::fs::read_to_string(out.join("sweep.md")).unwrap();
    assert!(
        md.contains("| 1 x vls128 mean LO | 1 x vls128 max LO |"),
        "{md}"
    );
    // Seeded: the same lone placements again.
    let again = dir.path().join("again");
    run(&again);
    assert_eq!(
        std::fs::read_to_string(again.join("sweep.csv")).unwrap(),
        csv
    );
    // A model that is not a preset is refused by name.
    let bad = roadsight()
        .args([
            "sweep",
            "--crossover",
            "0.3",
            "--mutation",
            "0.1",
            "--single",
            "vls129",
            "--out",
        ])
        .arg(dir.path().join("bad"))
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .code(2);
    assert!(String::from_utf8_lossy(&bad.get_output().stderr).contains("vls129"));
}

#[test]
fn optimize_refuses_bad_settings() {
    let dir = ga_site();
    let s = dir.path().join("scenario.toml");
    let text = std::fs::read_to_string(&s).unwrap();
    std::fs::write(
        &s,
        text.replace("method = \"ga\"", "method = \"annealing\""),
    )
    .unwrap();
    let out = roadsight()
        .args(["optimize", "--out"])
        .arg(dir.path().join("o"))
        .arg(&s)
        .assert()
        .code(2);
    assert!(String::from_utf8_lossy(&out.get_output().stderr).contains("annealing"));
    std::fs::write(
        &s,
        text.replace("population = 8", "population = 8\ncrossover = 1.5"),
    )
    .unwrap();
    let out = roadsight()
        .args(["optimize", "--out"])
        .arg(dir.path().join("o"))
        .arg(&s)
        .assert()
        .code(2);
    assert!(String::from_utf8_lossy(&out.get_output().stderr).contains("optimize.crossover"));
    std::fs::write(
        &s,
        text.replace("pitch_deg = [-10.0, 10.0]", "pitch_deg = [10.0, -10.0]"),
    )
    .unwrap();
    let out = roadsight()
        .args(["optimize", "--out"])
        .arg(dir.path().join("o"))
        .arg(&s)
        .assert()
        .code(2);
    assert!(
        String::from_utf8_lossy(&out.get_output().stderr).contains("sensors[1].search.pitch_deg")
    );
    assert!(!dir.path().join("o").join("result.json").exists());
}

#[test]
fn a_search_that_meets_no_feasible_pose_is_refused_not_placed_outside_its_areas() {
    // Mount areas no sample of the GA or CMA-ES lands in (random search draws inside the
    // areas): they end on an infeasible pose, which must not be placed; the run exits 2 naming
    // the entry, and a fresh run leaves no checkpoint.
    let dir = ga_site();
    let s = dir.path().join("scenario.toml");
    let text = std::fs::read_to_string(&s).unwrap().replace(
        "pitch_deg = [-10.0, 10.0] }",
        "pitch_deg = [-10.0, 10.0], mount_areas = [[[10.0, 10.0], [10.01, 10.0], [10.01, 10.01], [10.0, 10.01]]] }",
    );
    std::fs::write(&s, text).unwrap();
    for method in ["ga", "cmaes"] {
        let out = dir.path().join(method);
        let o = roadsight()
            .args(["optimize", "--quiet", "--no-report", "--evaluations", "30"])
            .args(["--method", method, "--out"])
            .arg(&out)
            .arg(&s)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{method}: {stderr}");
        assert!(
            stderr.contains("sensors[1].search") && stderr.contains("widen the mount areas"),
            "{method}: {stderr}"
        );
        assert!(!out.join("checkpoint.json").exists(), "{method}");
        assert!(!out.join("result.json").exists(), "{method}");
    }
}

fn result_without_timing(dir: &Path) -> serde_json::Value {
    let mut r = result(dir);
    r["elapsed_s"] = serde_json::Value::Null;
    r
}

#[test]
fn a_stopped_run_resumes_to_the_uninterrupted_result() {
    let dir = ga_site();
    let s = dir.path().join("scenario.toml");
    let text = std::fs::read_to_string(&s)
        .unwrap()
        .replace("generations = 3", "generations = 6");
    std::fs::write(&s, text).unwrap();
    let whole = dir.path().join("whole");
    roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(&whole)
        .arg(&s)
        .assert()
        .success();
    assert!(
        !whole.join("checkpoint.json").exists(),
        "a finished run leaves no checkpoint"
    );
    let part = dir.path().join("part");
    roadsight()
        .args(["optimize", "--quiet", "--stop-after", "2", "--out"])
        .arg(&part)
        .arg(&s)
        .assert()
        .success()
        .stderr(predicates::str::contains("--resume"));
    assert!(part.join("checkpoint.json").exists());
    assert!(!part.join("result.json").exists());
    roadsight()
        .args(["--threads", "1", "optimize", "--quiet", "--resume", "--out"])
        .arg(&part)
        .arg(&s)
        .assert()
        .success();
    assert_eq!(result_without_timing(&part), result_without_timing(&whole));
    assert_eq!(
        std::fs::read_to_string(part.join("history.csv")).unwrap(),
        std::fs::read_to_string(whole.join("history.csv")).unwrap()
    );
    // Resuming with other parameters is refused.
    roadsight()
        .args(["optimize", "--quiet", "--stop-after", "1", "--out"])
        .arg(&part)
        .arg(&s)
        .assert()
        .success();
    roadsight()
        .args(["optimize", "--quiet", "--resume", "--seed", "9", "--out"])
        .arg(&part)
        .arg(&s)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("other GA parameters"));
}

/// Starts `optimize` on `s`, sends it SIGTERM once its first checkpoint is written, resumes it
/// and compares the result with an uninterrupted run's.
#[cfg(unix)]
fn sigterm_and_resume(dir: &Path, s: &Path) {
    let out = dir.join("killed");
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("roadsight"))
        .args(["optimize", "--quiet", "--out"])
        .arg(&out)
        .arg(s)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    while !out.join("checkpoint.json").exists() && start.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::thread::sleep(std::time::Duration::from_millis(100));
    std::process::Command::new("kill")
        .arg("-TERM")
        .arg(child.id().to_string())
        .status()
        .unwrap();
    let status = child.wait().unwrap();
    if status.success() {
        // It finished before the signal arrived: nothing to resume.
        assert!(out.join("result.json").exists());
        return;
    }
    assert_eq!(status.code(), Some(130));
    assert!(out.join("checkpoint.json").exists());
    assert!(!out.join("result.json").exists());
    roadsight()
        .args(["optimize", "--quiet", "--resume", "--out"])
        .arg(&out)
        .arg(s)
        .assert()
        .success();
    let whole = dir.join("whole");
    roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(&whole)
        .arg(s)
        .assert()
        .success();
    assert_eq!(result_without_timing(&out), result_without_timing(&whole));
}

#[cfg(unix)]
#[test]
fn sigterm_mid_run_leaves_a_checkpoint_that_resumes() {
    let dir = ga_site();
    let s = dir.path().join("scenario.toml");
    let text = std::fs::read_to_string(&s)
        .unwrap()
        .replace("generations = 3", "generations = 400")
        .replace("population = 8", "population = 30");
    std::fs::write(&s, text).unwrap();
    sigterm_and_resume(dir.path(), &s);
}

/// A ground-coverage scenario on the small flat site: cameras on two strips beside a target.
pub(crate) fn es_scenario(dir: &Path) -> PathBuf {
    std::fs::write(
        dir.join("cam.toml"),
        "name='cam'\nkind='camera'\nrange_m=30\nhorizontal_fov_deg=80\nvertical_fov_deg=60\nsample_rays=1200\n\
         mount_height_m=4.0\npitch_range_deg=[30.0, 70.0]\ndetection_threshold_per_m2=0.5\n",
    )
    .unwrap();
    let s = dir.join("es.toml");
    std::fs::write(
        &s,
        "[map]\npath = \"ground.xyz\"\n[space]\nmin = [0.0, 0.0, 0.0]\nmax = [20.0, 20.0, 8.0]\nvoxel_m = 0.4\n\
         [objective]\nkind = \"ground_coverage\"\ncell_m = 1.0\ngoal = 0.9\nmast_radius_m = 3.0\n\
         [[target_areas]]\npolygon = [[2.0, 6.0], [18.0, 6.0], [18.0, 14.0], [2.0, 14.0]]\n\
         [[sensor_areas]]\npolygon = [[2.0, 1.0], [18.0, 1.0], [18.0, 3.0], [2.0, 3.0]]\n\
         [[sensor_areas]]\npolygon = [[2.0, 17.0], [18.0, 17.0], [18.0, 19.0], [2.0, 19.0]]\n\
         [[sensors]]\nmodel_file = \"cam.toml\"\n[optimize]\nmethod = \"es\"\nmu = 8\nlambda = 4\nmax_epochs = 20\nseed = 2\n",
    )
    .unwrap();
    s
}

#[test]
fn optimize_es_covers_the_target_and_reports_the_papers_metrics() {
    let dir = small_site();
    let s = es_scenario(dir.path());
    let out = dir.path().join("es-out");
    roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(&out)
        .arg(&s)
        .assert()
        .success()
        .stdout(predicates::str::contains("target cells covered"));
    let r = result(&out);
    for key in [
        "coverage",
        "sensors",
        "masts",
        "cluster_ratio",
        "overlap_factor",
        "epochs",
    ] {
        assert!(r.get(key).is_some(), "missing {key}");
    }
    assert!(r["coverage"].as_f64().unwrap() >= 0.9, "{r}");
    let sensors = r["sensors"].as_array().unwrap();
    assert!(!sensors.is_empty());
    for c in sensors {
        assert!(c["covered_m2"].as_f64().unwrap() > 0.0);
        let y = c["pose"]["y"].as_f64().unwrap();
        assert!(
            (1.0..=3.0).contains(&y) || (17.0..=19.0).contains(&y),
            "outside the sensor areas: {c}"
        );
        assert!(c.get("fitness").is_some());
    }
    // Without areas: a clear refusal.
    let text = std::fs::read_to_string(&s).unwrap();
    let cut = text.find("[[sensor_areas]]").unwrap();
    let end = text.find("[[sensors]]").unwrap();
    std::fs::write(&s, format!("{}{}", &text[..cut], &text[end..])).unwrap();
    roadsight()
        .args(["optimize", "--out"])
        .arg(&out)
        .arg(&s)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("sensor_areas"));
}

#[test]
fn compare_puts_the_es_beside_greedy_and_exact_covers() {
    let dir = small_site();
    std::fs::write(
        dir.path().join("cam.toml"),
        "name='cam'\nkind='camera'\nrange_m=30\nhorizontal_fov_deg=80\nvertical_fov_deg=60\nsample_rays=600\n\
         mount_height_m=4.0\npitch_range_deg=[30.0, 70.0]\ndetection_threshold_per_m2=0.5\n",
    )
    .unwrap();
    let s = dir.path().join("es.toml");
    std::fs::write(
        &s,
        "[map]\npath = \"ground.xyz\"\n[space]\nmin = [0.0, 0.0, 0.0]\nmax = [20.0, 20.0, 8.0]\nvoxel_m = 0.4\n\
         [objective]\nkind = \"ground_coverage\"\ncell_m = 1.0\ngoal = 0.9\nmast_radius_m = 3.0\n\
         [[target_areas]]\npolygon = [[2.0, 6.0], [18.0, 6.0], [18.0, 14.0], [2.0, 14.0]]\n\
         [[sensor_areas]]\npolygon = [[2.0, 1.0], [18.0, 1.0], [18.0, 3.0], [2.0, 3.0]]\n\
         [[sensors]]\nmodel_file = \"cam.toml\"\n[optimize]\nmethod = \"es\"\nmu = 8\nlambda = 4\nmax_epochs = 20\n\
         candidate_step = { x = 4.0, y = 2.0, pitch_deg = 20.0, yaw_deg = 60.0 }\n",
    )
    .unwrap();
    let out = dir.path().join("cmp");
    roadsight()
        .args([
            "compare",
            "--quiet",
            "--seeds",
            "2",
            "--population",
            "6",
            "--out",
        ])
        .arg(&out)
        .arg(&s)
        .assert()
        .success()
        .stdout(
            predicates::str::contains("ES mu=6 lambda=4")
                .and(predicates::str::contains("proven minimal")),
        );
    let csv = std::fs::read_to_string(out.join("compare.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    // The ES, greedy, exact and auto, two seeds each.
    assert_eq!(rows.len(), 8, "{csv}");
    for r in &rows {
        let coverage: f64 = r[3].parse().unwrap();
        assert!(coverage >= 0.9, "{csv}");
    }
    // Exact never needs more sensors than greedy on the same lattice (same seed), and holds
    // its bound.
    for seed in ["1", "2"] {
        let get = |m: &str| -> Vec<&str> {
            rows.iter()
                .find(|r| r[0] == m && r[1] == seed)
                .unwrap()
                .clone()
        };
        let (g, e, a) = (get("greedy"), get("exact"), get("auto"));
        let (ng, ne): (usize, usize) = (g[2].parse().unwrap(), e[2].parse().unwrap());
        assert!(ne <= ng, "{csv}");
        // auto: exact's count, its poses refined (coverage never falls).
        assert_eq!(a[2], e[2], "{csv}");
        let cover = |r: &[&str]| -> f64 { r[3].parse().unwrap() };
        assert!(cover(&a) >= cover(&e), "{csv}");
        let bound: f64 = e[7].parse().unwrap();
        assert!(ne as f64 >= bound - 1e-9, "{csv}");
    }
    assert!(out.join("compare.md").exists());
    // Resumed, every run is taken from the journal: the same table, to the recorded seconds.
    roadsight()
        .args(["compare", "--quiet", "--seeds", "2", "--population", "6"])
        .args(["--resume", "--out"])
        .arg(&out)
        .arg(&s)
        .assert()
        .success();
    assert_eq!(
        std::fs::read_to_string(out.join("compare.csv")).unwrap(),
        csv
    );
}

#[test]
fn a_stopped_es_run_resumes_to_the_uninterrupted_result() {
    let dir = small_site();
    let s = es_scenario(dir.path());
    let whole = dir.path().join("whole");
    roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(&whole)
        .arg(&s)
        .assert()
        .success();
    assert!(!whole.join("checkpoint.json").exists());
    // Three epochs per invocation until it is done.
    let part = dir.path().join("part");
    let mut invocations = 0;
    let mut args = ["optimize", "--quiet", "--stop-after", "3", "--out"];
    while !part.join("result.json").exists() {
        roadsight().args(args).arg(&part).arg(&s).assert().success();
        if args[4] == "--out" {
            // Then `--resume DIR`, which names the output folder too.
            assert!(part.join("checkpoint.json").exists());
            args[4] = "--resume";
        }
        invocations += 1;
        assert!(invocations < 100, "no progress");
    }
    assert!(invocations >= 3, "{invocations}");
    assert_eq!(result_without_timing(&part), result_without_timing(&whole));
    // A GA checkpoint does not resume an ES run, nor other ES parameters.
    roadsight()
        .args(["optimize", "--quiet", "--stop-after", "1", "--out"])
        .arg(&part)
        .arg(&s)
        .assert()
        .success();
    roadsight()
        .args(["optimize", "--quiet", "--resume", "--seed", "9", "--out"])
        .arg(&part)
        .arg(&s)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("other ES parameters"));
    let ga = ga_site();
    let gs = ga.path().join("scenario.toml");
    roadsight()
        .args(["optimize", "--quiet", "--resume", "--out"])
        .arg(&part)
        .arg(&gs)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("not of `ga`"));
    roadsight()
        .args([
            "optimize", "--quiet", "--resume", "--method", "greedy", "--out",
        ])
        .arg(&part)
        .arg(&s)
        .assert()
        .code(2)
        .stderr(predicates::str::contains("--resume"));
}

#[cfg(unix)]
#[test]
fn sigterm_mid_es_run_leaves_a_checkpoint_that_resumes() {
    let dir = small_site();
    let s = es_scenario(dir.path());
    let text = std::fs::read_to_string(&s)
        .unwrap()
        .replace("max_epochs = 20", "max_epochs = 60\nepsilon = 0.0")
        .replace("goal = 0.9", "goal = 0.99");
    std::fs::write(&s, text).unwrap();
    sigterm_and_resume(dir.path(), &s);
}

#[test]
fn the_printed_continue_line_resumes_the_run_as_it_was_started() {
    let dir = ga_site();
    let s = dir.path().join("scenario.toml");
    let flags = ["--population", "6", "--generations", "4", "--seed", "3"];
    let whole = dir.path().join("whole");
    roadsight()
        .args(["optimize", "--quiet", "--no-report"])
        .args(flags)
        .arg("--out")
        .arg(&whole)
        .arg(&s)
        .assert()
        .success();
    let part = dir.path().join("part");
    let out = roadsight()
        .args(["optimize", "--quiet", "--no-report", "--stop-after", "2"])
        .args(flags)
        .arg("--out")
        .arg(&part)
        .arg(&s)
        .assert()
        .success()
        .get_output()
        .clone();
    let err = String::from_utf8_lossy(&out.stderr);
    let line = err
        .lines()
        .find_map(|l| l.split_once("Continue with: ").map(|(_, c)| c.to_string()))
        .unwrap_or_else(|| panic!("no `Continue with:` in {err}"));
    assert!(err.contains("best so far LO"), "{err}");
    // Exactly as printed (the paths of a temporary folder hold no spaces).
    let words: Vec<&str> = line.split_whitespace().collect();
    assert_eq!(words[0], "roadsight", "{line}");
    // A flag given again with another value is named.
    roadsight()
        .args(&words[1..])
        .args(["--population", "5"])
        .assert()
        .code(2)
        .stderr(predicates::str::contains("--population 5").and(predicates::str::contains("6")));
    roadsight().args(&words[1..]).assert().success();
    assert_eq!(result_without_timing(&part), result_without_timing(&whole));
}

#[test]
fn an_es_run_writes_one_history_row_per_added_sensor() {
    let dir = small_site();
    let s = es_scenario(dir.path());
    let out = dir.path().join("es");
    roadsight()
        .args(["optimize", "--quiet", "--no-report", "--out"])
        .arg(&out)
        .arg(&s)
        .assert()
        .success();
    let r = result(&out);
    let history = std::fs::read_to_string(out.join("history.csv")).unwrap();
    let mut lines = history.lines();
    assert_eq!(
        lines.next(),
        Some("sensor,coverage_after,fitness,covered_m2,epochs,mast")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let sensors = r["sensors"].as_array().unwrap();
    assert_eq!(rows.len(), sensors.len(), "{history}");
    let last: f64 = rows.last().unwrap()[1].parse().unwrap();
    assert!(
        (last - r["coverage"].as_f64().unwrap()).abs() < 1e-6,
        "{history}"
    );
}

/// The GA site's scenario with CMA-ES and its joint stage instead.
fn cmaes_site() -> tempfile::TempDir {
    let dir = ga_site();
    let s = dir.path().join("scenario.toml");
    let text = std::fs::read_to_string(&s).unwrap().replace(
        "[optimize]\nmethod = \"ga\"\npopulation = 8\ngenerations = 3\nseed = 5\n",
        "[[sensors]]\nname = \"second\"\nmodel = \"vlp16\"\n\
         search = { x = [1.0, 19.0], y = [1.0, 19.0], z = [1.5, 3.0] }\n\
         [optimize]\nmethod = \"cmaes\"\nevaluations = 40\njoint = true\njoint_evaluations = 60\nseed = 5\n",
    );
    std::fs::write(&s, text).unwrap();
    dir
}

/// Off a terminal (here stderr is a pipe) progress is plain lines: each stage's start and end,
/// with the whole run's step over both sensors (40 each) and the joint stage (60 / 2); none
/// with `--quiet`.
#[test]
fn progress_off_a_terminal_is_plain_lines_with_the_whole_runs_step() {
    let dir = cmaes_site();
    let s = dir.path().join("scenario.toml");
    let out = roadsight()
        .args(["optimize", "--no-report", "--out"])
        .arg(dir.path().join("plain"))
        .arg(&s)
        .assert()
        .success();
    let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    for want in [
        "roadsight: added (searched sensor 1): ",
        "roadsight: second (searched sensor 2): 40/40 done",
        "roadsight: joint: 30/30 done",
        "(whole run 110/110",
    ] {
        assert!(err.contains(want), "no `{want}` in\n{err}");
    }
    assert!(
        !err.contains('\r') && !err.contains("\x1b["),
        "terminal codes in a log:\n{err}"
    );
    let quiet = roadsight()
        .args(["optimize", "--quiet", "--no-report", "--out"])
        .arg(dir.path().join("quiet"))
        .arg(&s)
        .assert()
        .success();
    let err = String::from_utf8_lossy(&quiet.get_output().stderr).to_string();
    assert!(!err.contains("whole run"), "{err}");
}

#[test]
fn cmaes_places_then_moves_all_together_and_resumes_from_either_stage() {
    let dir = cmaes_site();
    let s = dir.path().join("scenario.toml");
    let whole = dir.path().join("whole");
    roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(&whole)
        .arg(&s)
        .assert()
        .success()
        .stdout(contains("CMA-ES"))
        .stdout(contains(
            "the joint stage moved all searched sensors together",
        ));
    let r = result_without_timing(&whole);
    assert_eq!(r["method"], "cmaes");
    assert_eq!(r["parameters"]["joint"], true);
    // history.csv: each sensor's generations, then the joint stage's (no sensor index), its
    // best rising to the answer.
    let history = std::fs::read_to_string(whole.join("history.csv")).unwrap();
    let joint: Vec<&str> = history
        .lines()
        .filter(|l| l.starts_with(",joint,"))
        .collect();
    assert!(joint.len() >= 2, "{history}");
    let last_best: u64 = joint
        .last()
        .unwrap()
        .split(',')
        .nth(3)
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(last_best, r["lo"].as_u64().unwrap(), "{history}");
    let (lo, seq) = (
        r["lo"].as_u64().unwrap(),
        r["sequential_lo"].as_u64().unwrap(),
    );
    assert!(lo >= seq, "joint {lo} below the sequential {seq}");
    assert_eq!(r["joint"]["lo"], r["lo"]);
    // 40 a sensor, then the joint stage's 60 walked poses (and its start).
    let evaluations = r["evaluations"].as_u64().unwrap();
    assert!((140..=144).contains(&evaluations), "{evaluations}");
    assert!(
        r["sensors"][1]["runs"]
            .as_array()
            .is_some_and(|a| !a.is_empty())
    );
    // Stopped in the first sensor's search, in the second's and in the joint stage.
    for stop in ["2", "7", "10"] {
        let part = dir.path().join(format!("part{stop}"));
        roadsight()
            .args(["optimize", "--quiet", "--stop-after", stop, "--out"])
            .arg(&part)
            .arg(&s)
            .assert()
            .success()
            .stderr(contains("--resume"));
        let cp = std::fs::read_to_string(part.join("checkpoint.json")).unwrap();
        let stage = if stop == "10" {
            "\"joint\":"
        } else {
            "\"current\":{\"method\":\"cmaes\""
        };
        assert!(
            cp.contains(stage),
            "stopped after {stop}: no {stage} in the checkpoint"
        );
        roadsight()
            .args(["--threads", "1", "optimize", "--quiet", "--resume"])
            .arg(&part)
            .arg(&s)
            .assert()
            .success();
        assert_eq!(
            result_without_timing(&part),
            r,
            "stopped after {stop} generations"
        );
        assert_eq!(
            std::fs::read_to_string(part.join("history.csv")).unwrap(),
            history,
            "stopped after {stop} generations"
        );
    }
    roadsight()
        .args(["optimize", "--quiet", "--stop-after", "1", "--out"])
        .arg(dir.path().join("p"))
        .arg(&s)
        .assert()
        .success();
    roadsight()
        .args(["optimize", "--quiet", "--resume"])
        .arg(dir.path().join("p"))
        .args(["--evaluations", "99"])
        .arg(&s)
        .assert()
        .code(2)
        .stderr(contains("other CMA-ES parameters"));
}

#[test]
fn an_unreachable_goal_is_said_with_the_reachable_maximum() {
    let dir = small_site();
    let s = es_scenario(dir.path());
    // Cameras of 6 m on the two strips leave the middle of the target out of reach.
    let cam = dir.path().join("cam.toml");
    let text = std::fs::read_to_string(&cam)
        .unwrap()
        .replace("range_m=30", "range_m=6");
    std::fs::write(&cam, text).unwrap();
    let text = std::fs::read_to_string(&s)
        .unwrap()
        .replace("goal = 0.9", "goal = 0.99");
    std::fs::write(&s, text).unwrap();
    let out = dir.path().join("o");
    roadsight()
        .args(["optimize", "--no-report", "--out"])
        .arg(&out)
        .arg(&s)
        .assert()
        .success()
        .stdout(contains("is unreachable: the sensor areas reach at most"))
        .stderr(contains("is out of reach"));
    let r = result_without_timing(&out);
    assert_eq!(r["goal_reachable"], false);
    let reach = r["reachable_coverage"].as_f64().unwrap();
    let got = r["coverage"].as_f64().unwrap();
    assert!(
        reach < 0.99 && got <= reach + 1e-12,
        "reach {reach}, covered {got}"
    );
    assert!(r["reachable_candidates"].as_u64().unwrap() > 0);
    // The reachable goal of the scenario as shipped is said to be so.
    let out = dir.path().join("o2");
    let text = std::fs::read_to_string(&cam)
        .unwrap()
        .replace("range_m=6", "range_m=30");
    std::fs::write(&cam, text).unwrap();
    let text = std::fs::read_to_string(&s)
        .unwrap()
        .replace("goal = 0.99", "goal = 0.9");
    std::fs::write(&s, text).unwrap();
    roadsight()
        .args(["optimize", "--quiet", "--no-report", "--out"])
        .arg(&out)
        .arg(&s)
        .assert()
        .success();
    assert_eq!(result_without_timing(&out)["goal_reachable"], true);
}

#[test]
fn autoscoop_with_cmaes_as_its_inner_search_covers_the_target() {
    let dir = small_site();
    let s = es_scenario(dir.path());
    // A goal one camera does not reach (active CMA-ES puts the first on 91 % of the target).
    let text = std::fs::read_to_string(&s)
        .unwrap()
        .replace(
            "method = \"es\"\n",
            "method = \"es\"\ninner_search = \"cmaes\"\ninner_evaluations = 80\n",
        )
        .replace("goal = 0.9\n", "goal = 0.97\n");
    std::fs::write(&s, text).unwrap();
    let out = dir.path().join("o");
    let run = |out: &Path| {
        roadsight()
            .args(["optimize", "--quiet", "--no-report", "--out"])
            .arg(out)
            .arg(&s)
            .assert()
            .success();
        result_without_timing(out)
    };
    let r = run(&out);
    assert_eq!(r["parameters"]["inner_search"], "cmaes");
    assert!(r["coverage"].as_f64().unwrap() >= 0.9, "{}", r["coverage"]);
    // Epochs are CMA-ES's generations: 80 poses at lambda 8 are 10 a sensor.
    for e in r["epochs"].as_array().unwrap() {
        assert_eq!(e.as_u64(), Some(10), "{}", r["epochs"]);
    }
    // Seeded: the same run again gives the same result; stopped before a sensor, it resumes.
    assert!(
        r["sensors"].as_array().unwrap().len() >= 2,
        "{} sensors: the resume below needs a run of two",
        r["sensors"]
    );
    assert_eq!(run(&dir.path().join("again")), r);
    let part = dir.path().join("part");
    roadsight()
        .args([
            "optimize",
            "--quiet",
            "--no-report",
            "--stop-after",
            "1",
            "--out",
        ])
        .arg(&part)
        .arg(&s)
        .assert()
        .success();
    roadsight()
        .args(["optimize", "--quiet", "--no-report", "--resume"])
        .arg(&part)
        .arg(&s)
        .assert()
        .success();
    assert_eq!(result_without_timing(&part), r);
}

#[test]
fn random_search_runs_from_the_command_line_and_resumes_exactly() {
    let dir = ga_site();
    let s = dir.path().join("scenario.toml");
    let whole = dir.path().join("whole");
    roadsight()
        .args([
            "optimize",
            "--quiet",
            "--method",
            "random",
            "--evaluations",
            "150",
        ])
        .arg("--out")
        .arg(&whole)
        .arg(&s)
        .assert()
        .success()
        .stdout(contains("  random  "));
    let report = std::fs::read_to_string(whole.join("report.html")).unwrap();
    assert!(report.contains("random: 150 poses drawn a sensor, seed 5"));
    let r = result_without_timing(&whole);
    assert_eq!(r["method"], "random");
    assert_eq!(r["parameters"]["evaluations"], 150);
    assert_eq!(r["evaluations"], 150);
    assert!(r["lo"].as_u64().unwrap() > 0);
    // Stopped after its first step of 64 poses, resumed on one thread: the same answer.
    let part = dir.path().join("part");
    roadsight()
        .args([
            "optimize",
            "--quiet",
            "--method",
            "random",
            "--evaluations",
            "150",
        ])
        .args(["--stop-after", "1", "--out"])
        .arg(&part)
        .arg(&s)
        .assert()
        .success()
        .stderr(contains("--resume"));
    let cp = std::fs::read_to_string(part.join("checkpoint.json")).unwrap();
    assert!(cp.contains("\"current\":{\"method\":\"random\""), "{cp}");
    // Resumed as another method, it is refused by name.
    roadsight()
        .args(["optimize", "--quiet", "--method", "cmaes", "--resume"])
        .arg(&part)
        .arg(&s)
        .assert()
        .code(2)
        .stderr(contains("not of `cmaes`"));
    roadsight()
        .args([
            "--threads",
            "1",
            "optimize",
            "--quiet",
            "--method",
            "random",
            "--resume",
        ])
        .arg(&part)
        .arg(&s)
        .assert()
        .success();
    assert_eq!(result_without_timing(&part), r);
}
