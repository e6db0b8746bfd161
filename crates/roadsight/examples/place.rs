//! Places one Pandar40P beside the reference lidar of the shipped Helsinki site with Kim et
//! al.'s GA, through the library's job API, and prints its typed result as JSON (the `result.json`
//! that `roadsight optimize` writes): `cargo run --release -p roadsight --example place`.
use roadsight::jobs::optimize::{Resume, optimize, params};
use roadsight::jobs::outputs::to_json_file;
use roadsight::jobs::{Ctx, Output, Silent};
use roadsight::optimize::ga::TwoOpt;
use roadsight::scenario::Scenario;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/helsinki/kim.toml"
    );
    let mut sc = Scenario::from_file(path)?;
    sc.sensors.retain(|s| s.label != "GA #2"); // the reference and one lidar to place
    // The demo's budget, seconds: population 24, 12 generations, 2-opt sampled (the scenario's
    // is the paper's: 100 x 300, 2-opt to a local optimum).
    let mut p = params(&sc, None, Some(24), Some(12))?;
    p.two_opt = TwoOpt::Sampled;
    let out = std::env::temp_dir().join(format!("roadsight-place-{}", std::process::id()));
    let ctx = Ctx {
        reports: false, // result.json and history.csv only
        ..Ctx::new(&Silent)
    };
    // The typed result is what result.json holds.
    if let Output::Done { summary, result } = optimize(&sc, &out, &p, &Resume::default(), &ctx)? {
        eprint!("{summary}");
        print!("{}", to_json_file(&result)?);
    }
    // The folder was for this example only: its files are gone, the JSON above is what they held.
    std::fs::remove_dir_all(&out)?;
    eprintln!("(removed {}: this example keeps no files)", out.display());
    Ok(())
}
