//! The malformed-file corpus (`tests/malformed/`, written by its `make.py`): truncated files,
//! header counts that lie, wrong field types, NaN and infinite coordinates, absurd dimensions,
//! empty files, binary garbage and invalid UTF-8, each fed to the command that reads it. Every
//! one must exit with code 2 and a message naming the file and the cause, without a panic and
//! without leaving an output file.

use super::*;

fn corpus() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/malformed")
}

/// Every file under `dir`, recursively.
fn files_in(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                out.extend(files_in(&p));
            } else {
                out.push(p);
            }
        }
    }
    out
}

/// The commands that read `file` as `fed_as`, run in `dir` (which holds a good `ground.xyz`),
/// each writing into `out` where it writes at all.
fn commands(fed_as: &str, file: &Path, dir: &Path, out: &Path) -> Vec<Command> {
    let name = file.file_name().unwrap().to_str().unwrap();
    let scenario = |extra: &str, map: &str| {
        let s = dir.join(format!("for-{name}.toml"));
        std::fs::write(
            &s,
            format!(
                "[map]\npath = \"{map}\"\n[space]\nmin = [0.0, 0.0, 0.0]\nmax = [20.0, 20.0, 8.0]\nvoxel_m = 0.4\n{extra}"
            ),
        )
        .unwrap();
        s
    };
    let lidar = "[[sensors]]\nmodel = \"vlp16\"\npose = { x = 10.1, y = 10.1, z = 2.0 }\n";
    let evaluate_out = |s: &Path| {
        let mut c = roadsight();
        c.arg("evaluate").arg(s).arg("--out").arg(out);
        c
    };
    match fed_as {
        "map" => {
            let mut inspect = roadsight();
            inspect.arg("inspect").arg(file);
            vec![inspect, evaluate_out(&scenario(lidar, name))]
        }
        "mesh" | "cityjson" => {
            let mut c = roadsight();
            c.args([
                "site",
                if fed_as == "mesh" {
                    "from-mesh"
                } else {
                    "from-cityjson"
                },
            ])
            .arg(file)
            .arg("--out")
            .arg(out);
            vec![c]
        }
        "osm" => {
            let mut c = roadsight();
            c.args(["site", "from-osm"])
                .arg(file)
                .args(["--center", "60.17,24.94", "--radius", "50", "--out"])
                .arg(out);
            vec![c]
        }
        "scenario" => vec![evaluate_out(file)],
        "sensor" => vec![evaluate_out(&scenario(
            &format!(
                "[[sensors]]\nmodel_file = \"{name}\"\npose = {{ x = 10.1, y = 10.1, z = 2.0 }}\n"
            ),
            "ground.xyz",
        ))],
        "poses" => {
            let mut c = roadsight();
            c.arg("evaluate")
                .arg(scenario(lidar, "ground.xyz"))
                .arg("--poses")
                .arg(file);
            vec![c]
        }
        "geojson" => vec![evaluate_out(&scenario(
            &format!(
                "{lidar}[objective]\nkind = \"ground_coverage\"\n[[target_areas]]\ngeojson = \"{name}\"\n\
                 [[sensor_areas]]\npolygon = [[1.0, 1.0], [3.0, 1.0], [3.0, 3.0], [1.0, 3.0]]\n"
            ),
            "ground.xyz",
        ))],
        other => panic!("cases.csv: unknown fed_as `{other}`"),
    }
}

#[test]
fn every_malformed_file_is_refused_with_exit_2_naming_it_and_leaving_no_output() {
    let manifest = std::fs::read_to_string(corpus().join("cases.csv")).unwrap();
    let mut failures = Vec::new();
    let mut cases = 0;
    for line in manifest.lines().skip(1) {
        let [file, fed_as, needle] = line.splitn(3, ',').collect::<Vec<_>>()[..] else {
            panic!("cases.csv: bad line `{line}`");
        };
        let dir = small_site();
        let input = dir.path().join(file);
        std::fs::copy(corpus().join(file), &input).unwrap();
        for mut cmd in commands(fed_as, &input, dir.path(), &dir.path().join("out")) {
            cases += 1;
            let output = cmd.output().unwrap();
            let err = String::from_utf8_lossy(&output.stderr);
            let left = files_in(&dir.path().join("out"));
            if output.status.code() != Some(2)
                || !err.contains(file)
                || !err.contains(needle)
                || err.contains("panicked")
                || !left.is_empty()
            {
                failures.push(format!(
                    "{file} ({fed_as}): exit {:?}, left {left:?}, stderr: {}",
                    output.status.code(),
                    err.trim()
                ));
            }
        }
    }
    assert!(cases >= 75, "{cases}");
    assert!(
        failures.is_empty(),
        "{} of {cases} failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
