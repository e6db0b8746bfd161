//! Bad input: a message naming the file or field, exit code 2, never a panic.

use predicates::str::contains;

use super::*;

fn fails_with(cmd: &mut Command, needle: &str) {
    let out = cmd.assert().code(2).get_output().clone();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(needle), "stderr lacks `{needle}`: {err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn missing_map() {
    let dir = small_site();
    write_scenario(
        dir.path(),
        "nowhere.laz",
        "[0.0, 0.0, 0.0]",
        "[20.0, 20.0, 8.0]",
        "0.4",
        "x = 10.1, y = 10.1, z = 4.5",
    );
    fails_with(
        roadsight()
            .arg("evaluate")
            .arg(dir.path().join("scenario.toml")),
        "nowhere.laz",
    );
}

#[test]
fn missing_scenario() {
    fails_with(
        roadsight().args(["evaluate", "no-such-scenario.toml"]),
        "no-such-scenario.toml",
    );
}

#[test]
fn malformed_maps() {
    let dir = tempfile::tempdir().unwrap();
    let cases: &[(&str, &[u8], &str)] = &[
        ("garbage.laz", b"this is not a laz file at all, just text", "garbage.laz"),
        ("short.las", b"LASF", "short.las"),
        ("bad.pcd", b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 5\nHEIGHT 1\nPOINTS 5\nDATA binary\n\x00\x00", "bad.pcd"),
        ("bad.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\nproperty float y\nproperty float z\nend_header\n\x00\x00\x00", "bad.ply"),
        ("words.xyz", b"1 2 3\n4 five 6\n", "line 2"),
        ("nan.xyz", b"1 2 3\nnan 2 3\n", "non-finite"),
        ("inf.csv", b"x,y,z\n1,2,3\n1,inf,3\n", "non-finite"),
        ("empty.xyz", b"", "empty.xyz"),
        ("utf8.xyz", b"1 2 3\n\xff\xfe 1 2\n", "utf8.xyz"),
        ("map.obj", b"v 1 2 3\n", "unknown extension"),
    ];
    for (name, bytes, needle) in cases {
        let path = dir.path().join(name);
        std::fs::write(&path, bytes).unwrap();
        fails_with(roadsight().arg("inspect").arg(&path), needle);
        write_scenario(
            dir.path(),
            name,
            "[0.0, 0.0, 0.0]",
            "[20.0, 20.0, 8.0]",
            "0.4",
            "x = 10.1, y = 10.1, z = 4.5",
        );
        fails_with(
            roadsight()
                .arg("evaluate")
                .arg(dir.path().join("scenario.toml")),
            needle,
        );
    }
}

#[test]
fn an_empty_crop() {
    let dir = small_site();
    write_scenario(
        dir.path(),
        "ground.xyz",
        "[100.0, 100.0, 0.0]",
        "[120.0, 120.0, 8.0]",
        "0.4",
        "x = 110.1, y = 110.1, z = 4.5",
    );
    fails_with(
        roadsight()
            .arg("evaluate")
            .arg(dir.path().join("scenario.toml")),
        "none of its 10000 points",
    );
}

#[test]
fn an_unknown_preset() {
    let dir = small_site();
    let text = std::fs::read_to_string(dir.path().join("scenario.toml"))
        .unwrap()
        .replace("vlp16", "vlp17");
    std::fs::write(dir.path().join("scenario.toml"), text).unwrap();
    fails_with(
        roadsight()
            .arg("evaluate")
            .arg(dir.path().join("scenario.toml")),
        "sensors[0].model",
    );
    roadsight()
        .arg("evaluate")
        .arg(dir.path().join("scenario.toml"))
        .assert()
        .code(2)
        .stderr(contains("pandar40p"));
}

#[test]
fn a_pose_outside_the_space() {
    let dir = small_site();
    write_scenario(
        dir.path(),
        "ground.xyz",
        "[0.0, 0.0, 0.0]",
        "[20.0, 20.0, 8.0]",
        "0.4",
        "x = 10.1, y = 10.1, z = 45.0",
    );
    fails_with(
        roadsight()
            .arg("evaluate")
            .arg(dir.path().join("scenario.toml")),
        "sensors[0].pose",
    );
    let dir = small_site();
    std::fs::write(dir.path().join("poses.csv"), "1,1,1\n500,1,1\n").unwrap();
    fails_with(
        roadsight()
            .args(["evaluate", "--poses"])
            .arg(dir.path().join("poses.csv"))
            .arg(dir.path().join("scenario.toml")),
        "poses.csv, line 2",
    );
    std::fs::write(dir.path().join("poses.csv"), "1,1,1\n1,1\n").unwrap();
    fails_with(
        roadsight()
            .args(["evaluate", "--poses"])
            .arg(dir.path().join("poses.csv"))
            .arg(dir.path().join("scenario.toml")),
        "line 2",
    );
}

#[test]
fn zero_and_negative_voxels() {
    for voxel in ["0.0", "-0.4", "nan"] {
        let dir = small_site();
        write_scenario(
            dir.path(),
            "ground.xyz",
            "[0.0, 0.0, 0.0]",
            "[20.0, 20.0, 8.0]",
            voxel,
            "x = 10.1, y = 10.1, z = 4.5",
        );
        fails_with(
            roadsight()
                .arg("evaluate")
                .arg(dir.path().join("scenario.toml")),
            "space.voxel_m",
        );
    }
}

#[test]
fn a_space_above_the_memory_limit_is_refused_with_a_voxel_that_fits() {
    let dir = small_site();
    write_scenario(
        dir.path(),
        "ground.xyz",
        "[0.0, 0.0, 0.0]",
        "[2000.0, 2000.0, 100.0]",
        "0.05",
        "x = 10.1, y = 10.1, z = 4.5",
    );
    fails_with(
        roadsight()
            .args(["--max-memory-mb", "256", "evaluate"])
            .arg(dir.path().join("scenario.toml")),
        "use voxel_m = ",
    );
}

#[test]
fn malformed_scenarios() {
    let dir = tempfile::tempdir().unwrap();
    let s = dir.path().join("s.toml");
    for (text, needle) in [
        ("[map\npath = 1", "line 1"),
        (
            "[map]\npath = \"a.laz\"\n[evaluation]\ntraversal = \"dda\"\n",
            "dda",
        ),
        (
            "[map]\npath = \"a.laz\"\n[[sensors]]\nmodel = \"vlp16\"\n",
            "sensors[0]",
        ),
        (
            "[map]\npath = \"a.laz\"\n[[sensors]]\nmodel = \"vlp16\"\npose = { x = 0, y = 0, z = nan }\n",
            "sensors[0].pose",
        ),
        (
            "[map]\npath = \"a.laz\"\n[space]\nmin = [0.0, 0.0, 0.0]\n",
            "space",
        ),
        (
            "[map]\npath = \"a.laz\"\n[[sensors]]\nmodel_file = \"none.toml\"\npose = { x = 0, y = 0, z = 0 }\n",
            "none.toml",
        ),
    ] {
        std::fs::write(&s, text).unwrap();
        fails_with(roadsight().arg("evaluate").arg(&s), needle);
    }
}

#[test]
fn usage_errors_exit_2() {
    roadsight().args(["evaluate"]).assert().code(2);
    roadsight().args(["frobnicate"]).assert().code(2);
}

#[test]
fn the_papers_readings_refuse_a_positive_zeta_and_unknown_variants() {
    let dir = small_site();
    let s = super::optimize::es_scenario(dir.path());
    let text = std::fs::read_to_string(&s).unwrap();
    let cases = [
        (
            "cell_m = 1.0\n",
            "cell_m = 1.0\nzeta = 0.1\n",
            "objective.zeta",
        ),
        (
            "cell_m = 1.0\n",
            "cell_m = 1.0\nfitness = \"papr\"\n",
            "objective.fitness",
        ),
        (
            "seed = 2\n",
            "seed = 2\nconvergence = \"fast\"\n",
            "optimize.convergence",
        ),
        (
            "seed = 2\n",
            "seed = 2\nselection = 3\n",
            "optimize.selection",
        ),
        (
            "seed = 2\n",
            "seed = 2\nsigma_decay = 1.5\n",
            "optimize.sigma_decay",
        ),
    ];
    for (from, to, needle) in cases {
        std::fs::write(&s, text.replacen(from, to, 1)).unwrap();
        fails_with(
            roadsight()
                .args(["optimize", "--quiet", "--out"])
                .arg(dir.path().join("out"))
                .arg(&s),
            needle,
        );
    }
    // The earlier reading takes a positive zeta.
    std::fs::write(
        &s,
        text.replacen(
            "cell_m = 1.0\n",
            "cell_m = 1.0\nfitness = \"threshold\"\nzeta = 0.1\n",
            1,
        )
        .replace("max_epochs = 20", "max_epochs = 2"),
    )
    .unwrap();
    roadsight()
        .args(["optimize", "--quiet", "--no-report", "--out"])
        .arg(dir.path().join("out"))
        .arg(&s)
        .assert()
        .success();
}

#[test]
fn a_misspelt_key_in_objective_or_optimize_names_its_line_and_the_key_meant() {
    let dir = small_site();
    let s = super::optimize::es_scenario(dir.path());
    let text = std::fs::read_to_string(&s).unwrap();
    for (from, to, needle) in [
        (
            "seed = 2\n",
            "seed = 2\nmax_epoch = 5\n",
            "did you mean `max_epochs`?",
        ),
        (
            "cell_m = 1.0\n",
            "cell_m = 1.0\nzetta = -0.5\n",
            "did you mean `zeta`?",
        ),
    ] {
        let edited = text.replacen(from, to, 1);
        let line = edited
            .lines()
            .position(|l| l.starts_with(to.lines().last().unwrap_or_default()))
            .map(|i| i + 1)
            .unwrap_or_default();
        std::fs::write(&s, &edited).unwrap();
        let out = dir.path().join("typo-out");
        fails_with(
            roadsight()
                .args(["optimize", "--quiet", "--out"])
                .arg(&out)
                .arg(&s),
            needle,
        );
        fails_with(
            roadsight()
                .args(["optimize", "--quiet", "--out"])
                .arg(&out)
                .arg(&s),
            &format!("{}, line {line}", s.display()),
        );
        assert!(!out.exists(), "nothing is written for a bad scenario");
    }
}

#[test]
fn an_unknown_two_opt_is_refused() {
    let dir = small_site();
    let s = dir.path().join("ga.toml");
    std::fs::write(
        &s,
        "[map]\npath = \"ground.xyz\"\n[space]\nmin = [0.0, 0.0, 0.0]\nmax = [20.0, 20.0, 8.0]\nvoxel_m = 0.4\n\
         [[sensors]]\nmodel = \"vlp16\"\nsearch = { x = [2.0, 18.0], y = [2.0, 18.0], z = [2.0, 6.0] }\n\
         [optimize]\nmethod = \"ga\"\ntwo_opt = \"all\"\n",
    )
    .unwrap();
    fails_with(
        roadsight()
            .args(["optimize", "--quiet", "--out"])
            .arg(dir.path().join("out"))
            .arg(&s),
        "optimize.two_opt",
    );
}

#[test]
fn a_path_that_cannot_be_written_exits_1_naming_the_target() {
    // Valid as given, but /proc takes no new files: a failure to write (1), not bad input (2),
    // and the message names the file asked for, never its temporary name.
    let dir = small_site();
    let generate = |out: &str| {
        let mut c = roadsight();
        c.args(["generate", "intersection", "--out", out]);
        c
    };
    let mut evaluate = roadsight();
    evaluate
        .args(["evaluate", "--out", "/proc/x"])
        .arg(dir.path().join("scenario.toml"));
    let cases = [
        (generate("/proc/nope.laz"), "/proc/nope.laz"),
        (generate("/proc/nope.pcd"), "/proc/nope.pcd"),
        (generate("/proc/nope.ply"), "/proc/nope.ply"),
        (evaluate, "/proc/x"),
    ];
    for (mut cmd, target) in cases {
        let out = cmd.assert().code(1).get_output().clone();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(target), "stderr lacks `{target}`: {err}");
        assert!(!err.contains(".tmp-"), "a temporary name: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    // A file that is not there is bad input as given (2), as is a folder where a map goes.
    fails_with(
        roadsight().args(["inspect", "/no/such/map.laz"]),
        "/no/such/map.laz",
    );
    fails_with(roadsight().args(["inspect", "/tmp"]), "/tmp");
}

#[test]
fn one_wording_per_error_kind() {
    // A missing file reads `FILE: no such file`, whichever reader looked for it.
    let dir = small_site();
    let gone = |name: &str| dir.path().join(name).display().to_string();
    let s = dir.path().join("scenario.toml");
    let cases: Vec<(Vec<String>, String)> = vec![
        (vec!["inspect".into(), gone("a.laz")], gone("a.laz")),
        (vec!["inspect".into(), gone("a.pcd")], gone("a.pcd")),
        (vec!["evaluate".into(), gone("a.toml")], gone("a.toml")),
        (
            vec![
                "site".into(),
                "from-osm".into(),
                gone("a.osm.pbf"),
                "--center".into(),
                "60,24".into(),
                "--out".into(),
                gone("o"),
            ],
            gone("a.osm.pbf"),
        ),
        (
            vec![
                "site".into(),
                "from-osm".into(),
                gone("a.osm"),
                "--center".into(),
                "60,24".into(),
                "--out".into(),
                gone("o"),
            ],
            gone("a.osm"),
        ),
        (
            vec![
                "site".into(),
                "from-mesh".into(),
                gone("a.obj"),
                "--out".into(),
                gone("o.laz"),
            ],
            gone("a.obj"),
        ),
        (
            vec![
                "site".into(),
                "from-cityjson".into(),
                gone("a.city.json"),
                "--out".into(),
                gone("o"),
            ],
            gone("a.city.json"),
        ),
        (
            vec![
                "evaluate".into(),
                "--poses".into(),
                gone("a.csv"),
                s.display().to_string(),
            ],
            gone("a.csv"),
        ),
    ];
    for (args, file) in cases {
        let out = roadsight()
            .args(&args)
            .assert()
            .code(2)
            .get_output()
            .clone();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.trim_end().ends_with(&format!("{file}: no such file")),
            "{args:?}: {err}"
        );
    }
    // A pose error names the sensor; a CSV error its line.
    let text = std::fs::read_to_string(&s).unwrap();
    std::fs::write(
        &s,
        text.replace(
            "model = \"vlp16\"",
            "model = \"vlp16\"\nname = \"north pole\"",
        )
        .replace("x = 10.1, y = 10.1, z = 2.0", "x = 99.0, y = 10.1, z = 2.0"),
    )
    .unwrap();
    fails_with(roadsight().arg("evaluate").arg(&s), "\"north pole\"");
    std::fs::write(&s, &text).unwrap();
    std::fs::write(
        dir.path().join("poses.csv"),
        "x,y,z\n# a comment\n10.1,10.1,2.0\n99.0,1.0,2.0\n",
    )
    .unwrap();
    fails_with(
        roadsight()
            .args(["evaluate", "--poses"])
            .arg(dir.path().join("poses.csv"))
            .arg(&s),
        "poses.csv, line 4",
    );
}
