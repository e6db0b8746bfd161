//! `optimize --method greedy|exact|auto` and `compare` on a small site.

use super::*;
use predicates::prelude::PredicateBooleanExt;

fn placement_site(extra: &str) -> tempfile::TempDir {
    let dir = small_site();
    let text = std::fs::read_to_string(dir.path().join("scenario.toml")).unwrap()
        + "[[sensors]]\nname = \"added\"\nmodel = \"vlp16\"\ncount = 2\n\
           search = { x = [1.0, 19.0], y = [1.0, 19.0], z = [1.5, 3.0], pitch_deg = [-10.0, 10.0] }\n"
        + extra;
    std::fs::write(dir.path().join("scenario.toml"), text).unwrap();
    dir
}

#[test]
fn greedy_and_exact_report_a_bound_and_exact_is_never_worse() {
    let dir = placement_site(
        "[optimize]\ncandidate_step = { x = 6.0, y = 6.0, z = 1.5, pitch_deg = 10.0 }\nrefine = false\n",
    );
    let mut lo = Vec::new();
    for method in ["greedy", "exact"] {
        let out = dir.path().join(method);
        roadsight()
            .args(["optimize", "--quiet", "--method", method, "--out"])
            .arg(&out)
            .arg(dir.path().join("scenario.toml"))
            .assert()
            .success()
            .stdout(predicates::str::contains("at most"));
        let r = result(&out);
        for key in [
            "upper_bound",
            "gap",
            "optimal",
            "robustness",
            "candidates",
            "elements",
        ] {
            assert!(r.get(key).is_some(), "{method}: missing {key}");
        }
        let value = r["discrete_lo"].as_f64().unwrap();
        assert!(r["upper_bound"].as_f64().unwrap() >= value);
        assert_eq!(r["sensors"].as_array().unwrap().len(), 3);
        assert_eq!(r["robustness"]["failure_loss"].as_array().unwrap().len(), 3);
        lo.push(value);
    }
    assert!(lo[1] >= lo[0]);
    let r = result(&dir.path().join("exact"));
    assert_eq!(r["optimal"], true);
    assert_eq!(r["gap"].as_f64().unwrap(), 0.0);
}

#[test]
fn a_pole_list_gives_the_candidates() {
    let dir = placement_site("[optimize]\nmethod = \"exact\"\nrefine = false\n");
    let text = std::fs::read_to_string(dir.path().join("scenario.toml"))
        .unwrap()
        .replace(
            "search = { x = [1.0, 19.0], y = [1.0, 19.0], z = [1.5, 3.0], pitch_deg = [-10.0, 10.0] }",
            "candidates = \"poles.csv\"",
        );
    std::fs::write(dir.path().join("scenario.toml"), text).unwrap();
    std::fs::write(
        dir.path().join("poles.csv"),
        "x,y,z,roll_deg,pitch_deg,yaw_deg\n3,3,2,0,0,0\n17,17,2,0,0,0\n10,3,2,0,5,0\n3,17,2.5,0,0,0\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(&out)
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .success();
    let r = result(&out);
    assert_eq!(r["candidates"], 4);
    assert_eq!(r["optimal"], true);
}

#[test]
fn a_bad_pole_list_names_the_line() {
    let dir = placement_site("[optimize]\nmethod = \"greedy\"\n");
    let text = std::fs::read_to_string(dir.path().join("scenario.toml"))
        .unwrap()
        .replace(
            "search = { x = [1.0, 19.0], y = [1.0, 19.0], z = [1.5, 3.0], pitch_deg = [-10.0, 10.0] }",
            "candidates = \"poles.csv\"",
        );
    std::fs::write(dir.path().join("scenario.toml"), text).unwrap();
    std::fs::write(dir.path().join("poles.csv"), "x,y,z\n3,3,2\n3,three,2\n").unwrap();
    roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(dir.path().join("out"))
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .code(2)
        .stderr(predicates::str::contains("poles.csv").and(predicates::str::contains("line 3")));
    assert!(!dir.path().join("out").join("result.json").exists());
}

#[test]
fn too_many_candidates_is_a_clear_error() {
    let dir = placement_site(
        "[optimize]\nmethod = \"greedy\"\ncandidate_step = { x = 0.1, y = 0.1 }\nmax_candidates = 1000\n",
    );
    roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(dir.path().join("out"))
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .code(2)
        .stderr(predicates::str::contains("max_candidates"));
}

#[test]
fn coverage_sets_above_the_memory_limit_are_refused_with_what_fits() {
    let dir = placement_site(
        "[optimize]\nmethod = \"greedy\"\ncandidate_step = { x = 1.0, y = 1.0, z = 1.5, pitch_deg = 10.0 }\nmax_candidates = 5000\n",
    );
    let out = dir.path().join("out");
    let assert = roadsight()
        .args(["--max-memory-mb", "1", "optimize", "--quiet", "--out"])
        .arg(&out)
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .code(2)
        .stderr(predicates::str::contains("coverage sets of"))
        .stderr(predicates::str::contains("candidates would fit"));
    let err = String::from_utf8_lossy(&assert.get_output().stderr).to_string();
    assert!(!err.contains("panicked"), "{err}");
    assert!(!out.join("result.json").exists());
}

#[test]
fn auto_is_the_default_and_keeps_to_its_budget_of_poses() {
    let dir = placement_site("[optimize]\nmax_poses = 300\n");
    let out = dir.path().join("out");
    roadsight()
        .args(["optimize", "--quiet", "--no-report", "--out"])
        .arg(&out)
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .success()
        .stdout(predicates::str::contains("method: auto, the default"))
        .stdout(predicates::str::contains("screened at 1/2 of the azimuths"))
        .stdout(predicates::str::contains("diverse starts raced"));
    let r = result(&out);
    assert_eq!(r["method"], "auto");
    assert_eq!(r["answered_by"], "auto");
    let walked = r["poses_walked"].as_u64().unwrap();
    assert!(walked <= 300, "{walked}");
    // The screen counted at 0.6 of a full pose, the race in the rest.
    let candidates = r["candidates"].as_u64().unwrap();
    assert_eq!(
        walked - r["refine_poses"].as_u64().unwrap(),
        (candidates * 3).div_ceil(5)
    );
    assert!((candidates * 3).div_ceil(5) <= 150, "{candidates}");
    assert!(r["basins"]["starts"].as_u64().unwrap() >= 1);
    assert!(r["upper_bound"].as_f64().is_some());
}

#[test]
fn a_budget_too_small_for_autos_screen_names_the_smallest_that_works() {
    let dir = placement_site("[optimize]\nmethod = \"auto\"\nmax_poses = 5\n");
    let out = dir.path().join("out");
    let assert = roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(&out)
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .code(2)
        .stderr(predicates::str::contains("optimize.max_poses"));
    let err = String::from_utf8_lossy(&assert.get_output().stderr).to_string();
    let smallest: usize = err
        .split("max_poses = ")
        .nth(1)
        .and_then(|t| t.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("{err}"));
    assert!(!out.join("result.json").exists());
    // The budget named works.
    let text = std::fs::read_to_string(dir.path().join("scenario.toml"))
        .unwrap()
        .replace("max_poses = 5\n", &format!("max_poses = {smallest}\n"));
    std::fs::write(dir.path().join("scenario.toml"), text).unwrap();
    roadsight()
        .args(["optimize", "--quiet", "--no-report", "--out"])
        .arg(&out)
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .success();
    // A search space with no candidate inside the space: the same code, what to do.
    let text = std::fs::read_to_string(dir.path().join("scenario.toml"))
        .unwrap()
        .replace("x = [1.0, 19.0]", "x = [30.0, 40.0]");
    std::fs::write(dir.path().join("scenario.toml"), text).unwrap();
    roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(dir.path().join("out2"))
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .code(2)
        .stderr(predicates::str::contains("sensors[1]"));
}

#[test]
fn an_unknown_method_is_refused() {
    let dir = placement_site("[optimize]\nmethod = \"annealing\"\n");
    roadsight()
        .args(["optimize", "--quiet", "--out"])
        .arg(dir.path().join("out"))
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .code(2)
        .stderr(predicates::str::contains("optimize.method"));
}

/// The small site with one vlp16 to add over a lattice of 4 x 4 x 2 candidates: the folder and
/// the scenario `cmp.toml`.
fn compare_site() -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = small_site();
    let text = std::fs::read_to_string(dir.path().join("scenario.toml")).unwrap()
        + "[[sensors]]\nname = \"added\"\nmodel = \"vlp16\"\n\
           search = { x = [1.0, 19.0], y = [1.0, 19.0], z = [1.5, 3.0] }\n\
           [optimize]\ncandidate_step = { x = 6.0, y = 6.0, z = 1.5 }\n";
    let s = dir.path().join("cmp.toml");
    std::fs::write(&s, text).unwrap();
    (dir, s)
}

#[test]
fn compare_runs_the_methods_named_with_their_own_seeds() {
    let (dir, s) = compare_site();
    let out = dir.path().join("cmp");
    roadsight()
        .args(["compare", "--quiet", "--ga-seeds", "1", "--seeds", "2"])
        .args([
            "--methods",
            "ga,exact",
            "--population",
            "4",
            "--generations",
            "2",
        ])
        .arg("--out")
        .arg(&out)
        .arg(&s)
        .assert()
        .success()
        // Its estimate, before it starts.
        .stderr(contains(
            "compare: 16 GA runs and 2 of the other methods, about",
        ));
    let csv = std::fs::read_to_string(out.join("compare.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    // Small flags, a small GA: population 4 x 2 generations is below one round of the
    // exhaustive 2-opt (220 poses here), so the sampled 2-opt (20 a generation) runs, and
    // each run walks at most 4 + 2 x (4 + 20) poses.
    let md = std::fs::read_to_string(out.join("compare.md")).unwrap();
    assert!(
        md.contains("2-opt sampled (20 neighbours a generation)"),
        "{md}"
    );
    for r in rows.iter().filter(|r| r[0].starts_with("GA ")) {
        let walked: usize = r[3].parse().unwrap();
        assert!(walked <= 52, "{csv}");
    }
    // 16 GA settings once each, exact over 2 seeds, no greedy.
    assert_eq!(
        rows.iter().filter(|r| r[0].starts_with("GA ")).count(),
        16,
        "{csv}"
    );
    assert!(
        rows.iter()
            .filter(|r| r[0].starts_with("GA "))
            .all(|r| r[1] == "1"),
        "{csv}"
    );
    assert_eq!(rows.iter().filter(|r| r[0] == "exact").count(), 2, "{csv}");
    assert!(!rows.iter().any(|r| r[0] == "greedy"), "{csv}");
    // Every finished run is in the journal; a resumed comparison takes them instead of running
    // them again (a recorded value shows through), and refuses other flags.
    let journal = out.join("compare-runs.json");
    let mut j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&journal).unwrap()).unwrap();
    assert_eq!(j["runs"].as_object().unwrap().len(), 18, "{j}");
    j["runs"]["exact seed 1"]["lo"] = 1.into();
    std::fs::write(&journal, j.to_string()).unwrap();
    let resume = |seeds: &str| {
        let mut cmd = roadsight();
        cmd.args(["compare", "--quiet", "--ga-seeds", "1", "--seeds", seeds])
            .args(["--methods", "ga,exact", "--population", "4"])
            .args(["--generations", "2", "--resume", "--out"])
            .arg(&out)
            .arg(&s);
        cmd
    };
    resume("2").assert().success();
    let again = std::fs::read_to_string(out.join("compare.csv")).unwrap();
    assert!(again.contains("\nexact,1,1,"), "{again}");
    let kept: Vec<&str> = csv.lines().filter(|l| !l.starts_with("exact,1,")).collect();
    // The other runs as they were, to their recorded seconds.
    for line in kept {
        assert!(
            again.lines().any(|l| l == line),
            "{line} missing from\n{again}"
        );
    }
    resume("3")
        .assert()
        .code(2)
        .stderr(predicates::str::contains("compare-runs.json"));
    // Without the GA, greedy runs on the GA's nominal budget.
    let out = dir.path().join("greedy");
    roadsight()
        .args(["compare", "--quiet", "--seeds", "1", "--methods", "greedy"])
        .args(["--population", "4", "--generations", "2", "--out"])
        .arg(&out)
        .arg(&s)
        .assert()
        .success()
        .stdout(predicates::str::contains(
            "nominal budget of 8 walked poses",
        ));
    let csv = std::fs::read_to_string(out.join("compare.csv")).unwrap();
    assert_eq!(csv.lines().count(), 2, "{csv}");
    // An explicit budget: the lattice and the refinement walk no more than it allows, unless
    // the lattice alone is larger.
    let out = dir.path().join("budget");
    roadsight()
        .args(["compare", "--quiet", "--seeds", "1", "--methods", "exact"])
        .args(["--budget", "40", "--out"])
        .arg(&out)
        .arg(&s)
        .assert()
        .success()
        .stdout(predicates::str::contains("a budget of 40 walked poses"));
    let csv = std::fs::read_to_string(out.join("compare.csv")).unwrap();
    let walked: usize = csv
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .nth(3)
        .unwrap()
        .parse()
        .unwrap();
    assert!(walked <= 40, "{csv}");
    for bad in ["ga,es", "", "exact,,greedy"] {
        roadsight()
            .args(["compare", "--quiet", "--methods", bad, "--out"])
            .arg(dir.path().join("bad"))
            .arg(&s)
            .assert()
            .code(2)
            .stderr(predicates::str::contains("--methods"));
    }
}

#[test]
fn compare_coarsens_a_lattice_above_the_budget_and_a_finished_one_resumes_without_running() {
    // A lattice of 4 x 4 x 2 = 32 candidates against a budget of 12.
    let (dir, s) = compare_site();
    let out = dir.path().join("cmp");
    let run = |resume: bool| {
        let mut cmd = roadsight();
        cmd.args([
            "compare",
            "--quiet",
            "--seeds",
            "1",
            "--methods",
            "greedy,exact",
        ])
        .args(["--budget", "12", "--out"])
        .arg(&out)
        .arg(&s);
        if resume {
            cmd.arg("--resume");
        }
        cmd.assert().success().get_output().clone()
    };
    let first = String::from_utf8_lossy(&run(false).stdout).to_string();
    assert!(first.contains("to fit the budget"), "{first}");
    let csv = std::fs::read_to_string(out.join("compare.csv")).unwrap();
    for line in csv.lines().skip(1) {
        let walked: usize = line.split(',').nth(3).unwrap().parse().unwrap();
        assert!(walked <= 12, "{csv}");
    }
    let again = String::from_utf8_lossy(&run(true).stdout).to_string();
    assert!(again.contains("is the finished comparison's"), "{again}");
    assert_eq!(
        std::fs::read_to_string(out.join("compare.csv")).unwrap(),
        csv
    );
}

#[test]
fn compare_puts_cmaes_and_its_joint_stage_beside_the_ga_at_its_budget() {
    let (dir, s) = compare_site();
    let out = dir.path().join("cmp");
    roadsight()
        .args(["compare", "--quiet", "--ga-seeds", "1", "--seeds", "2"])
        .args(["--methods", "cmaes,joint", "--budget", "60"])
        .arg("--out")
        .arg(&out)
        .arg(&s)
        .assert()
        .success()
        .stdout(contains("cmaes + joint"));
    let csv = std::fs::read_to_string(out.join("compare.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    for name in ["cmaes", "cmaes + joint"] {
        let mine: Vec<&Vec<&str>> = rows.iter().filter(|r| r[0] == name).collect();
        assert_eq!(mine.len(), 2, "{name}: {csv}");
        for r in mine {
            // The budget, and for the joint stage the one scoring of its start per sensor.
            let walked: usize = r[3].parse().unwrap();
            assert!((50..=64).contains(&walked), "{name} walked {walked}: {csv}");
        }
    }
    assert!(
        !rows
            .iter()
            .any(|r| r[0].starts_with("GA ") || r[0] == "greedy"),
        "{csv}"
    );
}

#[test]
fn compare_shows_random_search_first_at_the_budget() {
    let (dir, s) = compare_site();
    let out = dir.path().join("cmp");
    roadsight()
        .args(["compare", "--quiet", "--ga-seeds", "1", "--seeds", "2"])
        .args(["--methods", "random,greedy", "--budget", "60"])
        .arg("--out")
        .arg(&out)
        .arg(&s)
        .assert()
        .success()
        .stdout(contains("random"));
    let csv = std::fs::read_to_string(out.join("compare.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows[0][0], "random", "{csv}");
    let mine: Vec<&Vec<&str>> = rows.iter().filter(|r| r[0] == "random").collect();
    assert_eq!(mine.len(), 2, "{csv}");
    for r in mine {
        let walked: usize = r[3].parse().unwrap();
        assert_eq!(walked, 60, "{csv}");
    }
    assert!(rows.iter().any(|r| r[0] == "greedy"), "{csv}");
}
