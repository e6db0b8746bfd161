//! Scores the benches' level Pandar40P pose on the sample site three times with the fastest
//! kernel, for counting the walk's instructions (`lo` by default, or `surface`):
//!
//! `cargo build --release -p roadsight --example levelpose`
//! `valgrind --tool=cachegrind --cache-sim=no target/release/examples/levelpose [lo|surface]`
use roadsight::grid::{BitGrid, OccupancySpace, SpaceSpec};
use roadsight::objective::{Beams, Evaluator, Kernel, Metric, Scratch};
use roadsight::raycast::Traversal;
use roadsight::sensor::{Pose, preset};

fn main() -> roadsight::Result<()> {
    let metric = match std::env::args().nth(1).as_deref() {
        Some("surface") => Metric::Surface,
        _ => Metric::Lo,
    };
    let points = roadsight::synth::intersection(1).points;
    let spec = SpaceSpec {
        min: [-80.0, -36.0, -1.0],
        max: [80.0, 36.0, 9.0],
        voxel_m: 0.4,
    };
    let space = OccupancySpace::from_points(spec, &points)?;
    let beams = Beams::new(&preset("pandar40p")?);
    let pose = Pose::at(-8.6, -9.6, 4.5);
    let fixed = BitGrid::new(space.voxel_count());
    let eval = Evaluator::new(&space, Traversal::Exact, metric).with_kernel(Kernel::Auto);
    let mut scratch = Scratch::new(&space);
    for _ in 0..3 {
        let score = eval.score_with(&fixed, &beams, &pose, &mut scratch);
        println!("{} {}", metric.name(), score.alone);
    }
    Ok(())
}
