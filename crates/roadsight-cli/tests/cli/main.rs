//! End-to-end tests of the `roadsight` binary.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use predicates::str::contains;

mod bad_input;
mod city;
mod commands;
mod malformed;
mod optimize;
mod placement;
mod readme;
mod report;
mod site;
mod traffic;
mod typos;

fn roadsight() -> Command {
    Command::cargo_bin("roadsight").unwrap()
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn sample_scenario() -> PathBuf {
    repo().join("examples/intersection/scenario.toml")
}

/// A folder with a small flat-ground map (`ground.xyz`) and a scenario over it.
fn small_site() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let mut text = String::from("x y z\n");
    for i in 0..100 {
        for j in 0..100 {
            text += &format!("{} {} 0.1\n", i as f64 * 0.2, j as f64 * 0.2);
        }
    }
    std::fs::write(dir.path().join("ground.xyz"), text).unwrap();
    write_scenario(
        dir.path(),
        "ground.xyz",
        "[0.0, 0.0, 0.0]",
        "[20.0, 20.0, 8.0]",
        "0.4",
        "x = 10.1, y = 10.1, z = 2.0",
    );
    dir
}

fn write_scenario(dir: &Path, map: &str, min: &str, max: &str, voxel: &str, pose: &str) {
    std::fs::write(
        dir.join("scenario.toml"),
        format!(
            "[map]\npath = \"{map}\"\n[space]\nmin = {min}\nmax = {max}\nvoxel_m = {voxel}\n\
             [[sensors]]\nmodel = \"vlp16\"\npose = {{ {pose} }}\n"
        ),
    )
    .unwrap();
}

/// The `result.json` a job wrote into `out`.
fn result(out: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(out.join("result.json")).unwrap()).unwrap()
}

fn json_of(cmd: &mut Command) -> serde_json::Value {
    let out = cmd.assert().success().get_output().stdout.clone();
    serde_json::from_slice(&out).unwrap()
}

#[test]
fn help_names_the_commands() {
    roadsight().arg("--help").assert().success().stdout(
        contains("evaluate")
            .and(contains("inspect"))
            .and(contains("demo")),
    );
}

use predicates::prelude::PredicateBooleanExt;
